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
// Departure, labelled: the chosen sample sits half a full-size pixel off the
// half-size pixel centre that the method reconstructs it at; its depth is
// moved along its own tangent plane to that centre's ray (exact on planes,
// so a slanted floor stays flat at half size), clamped to the block's depth
// range, and left as it is where the ray grazes the plane
// (CAO_DOWNSAMPLE_GRAZING).
// Writes: location 0 R32F depth (0 = background), location 1 RGBA16F normal
// .xyz, and the
// half-size depth buffer: 0 on geometry, 1 on background, which the
// method's passes test against to skip background (fullscreen.vert).
#include "common.glsl"

// |cos| between the centre's ray and the tangent plane's normal below which
// the plane is not followed: 0.1 is 84 degrees, where half a pixel along
// the plane moves depth by 5 % (docs/DESIGN.md 3's silhouette threshold)
// at typical fields of view.
#define CAO_DOWNSAMPLE_GRAZING 0.1

// CAO_DOWNSAMPLE_TIE and CAO_DOWNSAMPLE_EDGE_MOVE: cao_constants.h.

layout(location = 1) out vec4 o_normal;
uniform ivec2 u_half_size;

void main()
{
    ivec2 h = ivec2(gl_FragCoord.xy);
    float best = 0.0, lo = 0.0, hi = 0.0;
    int count = 0;
    ivec2 best_p = 2 * h;
    for (int i = 0; i < 4; i++) {
        ivec2 q = 2 * h + ivec2(i & 1, i >> 1);
        float dq = cao_depth(q); // 0 outside the image
        if (cao_is_background(dq))
            continue;
        bool first = best == 0.0;
        if (first || dq < best * (1.0 - CAO_DOWNSAMPLE_TIE)) {
            best = dq;
            best_p = q;
        }
        lo = first ? dq : min(lo, dq);
        hi = first ? dq : max(hi, dq);
        count++;
    }
    if (best == 0.0) {
        o_color = vec4(0.0);
        o_normal = vec4(0.0, 0.0, 1.0, 0.0);
        gl_FragDepth = 1.0;
        return;
    }
    gl_FragDepth = 0.0;
    vec3 n = cao_normal(best_p);
    vec3 s = cao_view_pos_at(best_p, best);
    // The half-size pixel centre's view ray, o + t * ray at linear depth t
    // (from the eye, or parallel for an orthographic projection: a first
    // version took every ray from the eye, which put orthographic samples
    // off their planes), in full-size pixel units.
    vec2 centre = (vec2(h) + 0.5) * vec2(u_size) / vec2(u_half_size);
    vec3 o = cao_view_ray_origin(centre), ray = cao_view_ray_dir(centre);
    float cosine = dot(n, ray);
    float t = best;
    // A block with background in it (a silhouette against the sky, the
    // image border) has a depth range that need not hold the plane at the
    // centre: one sample gives lo = hi, and the sample stayed half a pixel
    // off its plane, which the contact term read as a rise of up to 6
    // degrees along the edge (AO 0.987 on an open floor's far edge). There
    // the move may reach CAO_DOWNSAMPLE_EDGE_MOVE of the depth.
    if (count < 4) {
        lo = min(lo, best * (1.0 - CAO_DOWNSAMPLE_EDGE_MOVE));
        hi = max(hi, best * (1.0 + CAO_DOWNSAMPLE_EDGE_MOVE));
    }
    if (abs(cosine) > CAO_DOWNSAMPLE_GRAZING * length(ray))
        t = clamp(dot(n, s - o) / cosine, lo, hi);
    o_color = vec4(t);
    o_normal = vec4(n, 0.0);
}
