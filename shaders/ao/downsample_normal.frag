// downsample_normal.frag - the half-size normals of resolution_scale 0.5
// (docs/DESIGN.md 13.2, 13.6, 13.7), drawn after downsample_depth.frag and
// depth-tested against the half-size depth buffer it wrote, so that only
// blocks with geometry run it (the target is cleared to (0, 0, 1, 0),
// background's normal, before).
//
// The normal is the mean of the block's normals within
// CAO_DOWNSAMPLE_NORMAL_REL of the nearest depth: the half-size pixel's
// footprint on that surface, box-filtered, where one sample's normal jumps
// whenever a sub-pixel move changes which sample is nearest
// (cao_constants.h, docs/DESIGN.md 10.8).
// The nearest depth is found again from the block's four (one gather), as
// downsample_depth.frag found it: a fetch of what it wrote cost more.
// Where a block straddles a crease the mean mixes its two faces, which the
// horizons want (the normal turns continuously as the block's share of each
// face does) and curv's curvature fit does not (it reads the turn as
// curvature): .w flags such a block for the fit to leave out (curv.frag,
// docs/DESIGN.md 13.7).
// Reads: units 0 and 1 the full-size depth and normals. Writes: location 0
// RGBA16F normal .xyz, .w 1 where it mixes a crease's faces, else 0.
#include "common.glsl"
#include "downsample.glsl"

void main()
{
    ivec2 h = ivec2(gl_FragCoord.xy);
    vec4 depth = cao_block_in_image(2 * h);
    float best = cao_nearest_in(depth);
    // the normals' three channels as cao_depth_block reads depth
    vec2 uv = vec2(2 * h + 1) / vec2(u_size);
    vec4 nx = textureGather(u_normal, uv, 0).wzxy;
    vec4 ny = textureGather(u_normal, uv, 1).wzxy;
    vec4 nz = textureGather(u_normal, uv, 2).wzxy;
    vec3 n = vec3(0.0);
    float kept = 0.0;
    for (int i = 0; i < 4; i++) {
        if (!cao_is_background(depth[i]) &&
            depth[i] <= best * (1.0 + CAO_DOWNSAMPLE_NORMAL_REL)) {
            n += cao_unit_or_z(vec3(nx[i], ny[i], nz[i]));
            kept += 1.0;
        }
    }
    // Whether the mean mixes a crease's two faces: the sum of k unit
    // normals is shorter than k as they spread (Toksvig's measure); k - 1
    // of them equal and one turned by the crease angle leave it
    // k^2 - 2 (k - 1)(1 - CAO_CREASE_COS) long, squared.
    float spread_limit =
        kept * kept - 2.0 * (kept - 1.0) * (1.0 - CAO_CREASE_COS);
    bool mixed = dot(n, n) < spread_limit * (1.0 - 1e-4);
    o_color = vec4(cao_unit_or_z(n), mixed ? 1.0 : 0.0);
}
