// downsample_depth.frag - the half-size G-buffer of resolution_scale 0.5
// (docs/DESIGN.md 13.2): one sample of each 2x2 block, chosen by depth, with
// its normal.
//
// Implements the nearest-depth (min) downsample of half-resolution SSAO: of
// the four full-size samples the nearest, so that near objects keep their
// silhouettes and the surface behind them is what the upsample falls back
// from. Measured against the checkerboard min/max variant (AMD CACAO's) on
// spheres at 640x360: about the same RMSE (curv 0.1121 against 0.1116,
// gtao 0.0748 against 0.0761), but the alternation of two surfaces where
// they meet at a crease or a contact turns into dotted AO for curvature
// methods, which difference neighbouring normals; min keeps neighbours on
// one surface.
// Departures, labelled: the chosen sample sits half a full-size pixel off
// the half-size pixel centre that the method reconstructs it at, and it is
// left there, at its own depth. On a plane the nearest sample is the same
// corner of every block, so the half-size surface is the same plane
// shifted by that half pixel, still a plane to the methods' horizons. A
// first version moved the depth along the sample's tangent plane to the
// centre's ray. That amplified the shading normal's error where the view
// grazes the surface, and under motion those pixels flickered: Suzanne's
// ears, 0.0126 of curv's flicker excess against 0.0043 unmoved
// (docs/DESIGN.md 13.2). The normal is the mean of the block's normals
// within CAO_DOWNSAMPLE_NORMAL_REL of the nearest depth: the half-size
// pixel's footprint on that surface, box-filtered, where one sample's
// normal jumps whenever a sub-pixel move changes which sample is nearest
// (cao_constants.h).
// Writes: location 0 R32F depth (0 = background), location 1 RGBA16F normal
// .xyz, and the
// half-size depth buffer: 0 on geometry, 1 on background, which the
// method's passes test against to skip background (fullscreen.vert).
#include "common.glsl"

// CAO_DOWNSAMPLE_TIE and CAO_DOWNSAMPLE_NORMAL_REL: cao_constants.h.

layout(location = 1) out vec4 o_normal;

void main()
{
    ivec2 h = ivec2(gl_FragCoord.xy);
    // Texels outside the image (an odd size's last block) are background,
    // as cao_depth reads them.
    vec4 depth = cao_depth_block(2 * h);
    float best = 0.0;
    for (int i = 0; i < 4; i++) {
        if (!cao_in_image(2 * h + ivec2(i & 1, i >> 1)))
            depth[i] = 0.0;
        if (cao_is_background(depth[i]))
            continue;
        if (best == 0.0 || depth[i] < best * (1.0 - CAO_DOWNSAMPLE_TIE))
            best = depth[i];
    }
    if (best == 0.0) {
        o_color = vec4(0.0);
        o_normal = vec4(0.0, 0.0, 1.0, 0.0);
        gl_FragDepth = 1.0;
        return;
    }
    gl_FragDepth = 0.0;
    // the normals' three channels as cao_depth_block reads depth
    vec2 uv = vec2(2 * h + 1) / vec2(u_size);
    vec4 nx = textureGather(u_normal, uv, 0).wzxy;
    vec4 ny = textureGather(u_normal, uv, 1).wzxy;
    vec4 nz = textureGather(u_normal, uv, 2).wzxy;
    vec3 n = vec3(0.0);
    for (int i = 0; i < 4; i++) {
        if (!cao_is_background(depth[i]) &&
            depth[i] <= best * (1.0 + CAO_DOWNSAMPLE_NORMAL_REL))
            n += cao_unit_or_z(vec3(nx[i], ny[i], nz[i]));
    }
    o_color = vec4(best);
    o_normal = vec4(cao_unit_or_z(n), 0.0);
}
