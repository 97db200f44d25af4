// gtao.frag - ground-truth-based ambient occlusion, the accuracy anchor.
//
// Implements Jimenez, Wu, Pesce, Jarabo, "Practical Realtime Strategies for
// Accurate Indirect Occlusion", Activision tech. report ATVI-TR-16-01 (2016),
// section 4 and its Algorithm 1; docs/DESIGN.md section 4. Per slice (a plane
// through the view vector V and a screen direction phi):
//   - two horizon angles h1 (-phi side), h2 (+phi side), measured from V,
//     from the highest samples within R on each side, clamped to the normal
//     hemisphere: h1 = n + max(h1 - n, -pi/2), h2 = n + min(h2 - n, pi/2);
//   - n = the angle of the normal projected into the slice, from V;
//   - the analytic cosine-weighted inner integral, eq. (10):
//       a = 1/4 (-cos(2 h1 - n) + cos n + 2 h1 sin n)
//         + 1/4 (-cos(2 h2 - n) + cos n + 2 h2 sin n),
//     weighted by the projected normal's length |n_p|;
//   AO = sum_slices |n_p| a / sum_slices |n_p| a_open (see the departures).
// Slices are rotated per pixel by the noise tile (angles spread over
// [0, pi/CAO_SLICES)), steps jittered per pixel; CAO_STEPS steps per side
// out to the projected radius of R. With CAO_FRAME_NOISE (noise=frame) the
// rotation and jitter also move per frame, as XeGTAO's noise index does
// (ssao_common.glsl, docs/DESIGN.md 4.1).
// Departures, labelled:
//   - falloff: none. Samples within R count fully, beyond R not at all: that
//     is what the reference measures (rays of length R, docs/DESIGN.md 1);
//   - no thickness heuristic (the paper's guess at thin occluders), no
//     multi-bounce and no specular occlusion: plain AO only;
//   - no temporal filter (single frames, no history); the spatial one is
//     optional and off by default (gtao:denoise=N runs XeGTAO's edge-aware
//     3x3 filter, denoise.frag, N times after this pass), so the default
//     GTAO is compared noise-limited; it ignores desc.blur_radius (see
//     src/lib/cao_ssao.c);
//   - the outer integral: the paper averages |n_p| a over slices, which is
//     1 for an open surface only on average over slice angles (it relies on
//     temporal accumulation); with 2 slices and one frame a single pixel
//     reads above or below 1 and the clamp to 1 darkens open planes by ~2 %.
//     Here each pixel is divided by what the same slices give for an open
//     hemisphere, |n_p| (cos n + n sin n): exactly 1 on open surfaces, the
//     same limit with many slices;
//   - the search radius is R projected at the nearest depth a point within
//     R can have, max(d - R, d/2), not at d: a surface curving towards the
//     camera (the inside of a sphere) has occluders within R that project
//     further out than R at d, and missing them biased AO high (0.862 at
//     best instead of 0.840 inside a sphere with R = 0.8 rho);
//   - steps spaced linearly from 1 px to the radius with per-pixel jitter
//     (XeGTAO squares the spacing, crowding steps near the pixel: measured
//     here, that moved the inside of a sphere from 0.866 to 0.877 against
//     0.840 at 4 x 8 and an open plane from 0.998 to 0.989, so it was not
//     taken); radius < 1 px: AO = 1 (no neighbouring pixel lies within R);
//   - no cap on the screen radius (there was one at 100 px, as hbao.frag):
//     far steps read a coarser level of the depth MIP chain instead
//     (cao_far_sample, ssao_common.glsl; docs/DESIGN.md 15), so the cost
//     stays flat as R grows in pixels, as in XeGTAO. The radius is bounded
//     by the image's diagonal only: no step beyond it lands in the image,
//     so no point within R that the image holds is left out, and the
//     steps are spread over the part that can.
// Knobs: CAO_SLICES, CAO_STEPS (#defines), u_radius (R, world units).
#include "common.glsl"
#include "ssao_common.glsl"
#include "horizon.glsl"

#ifndef CAO_SLICES
#define CAO_SLICES 2 // cao_desc default
#endif
#ifndef CAO_STEPS
#define CAO_STEPS 3 // cao_desc default for gtao
#endif

// Cosine of the highest horizon within R along screen direction dir from p,
// starting from the hemisphere boundary cos_start.
float horizon_cos(ivec2 p, vec3 P, vec3 V, vec2 dir, float radius_px,
                  float jitter, float cos_start)
{
    float R2 = u_radius * u_radius;
    float best = cos_start;
    vec2 centre = vec2(p) + 0.5;
    for (int s = 0; s < CAO_STEPS; s++) {
        // From 1 px (never the pixel itself) out to the radius.
        float t =
            1.0 + (radius_px - 1.0) * (float(s) + jitter) / float(CAO_STEPS);
        vec3 q = cao_far_sample(ivec2(floor(centre + dir * t)), t);
        if (cao_is_background(q.x))
            continue;
        vec3 D = cao_view_pos(q.yz, q.x) - P;
        float r2 = dot(D, D);
        if (!(r2 < R2) || !(r2 > 0.0))
            continue;
        best = max(best, dot(D, V) * inversesqrt(r2));
    }
    return best;
}

// (|n_p| a, |n_p| a_open) of the slice along dir (horizon.glsl): each side's
// search starts at its hemisphere boundary, n +- pi/2.
vec2 slice_visibility(ivec2 p, vec3 P, vec3 N, vec3 V, vec2 dir,
                      float radius_px, float jitter)
{
    cao_slice s;
    if (!cao_slice_setup(N, V, dir, s))
        return vec2(0.0); // the normal across the slice: it carries no weight
    float c2 = horizon_cos(p, P, V, dir, radius_px, jitter,
                           cao_slice_open_cos(s, 1.0));
    float c1 = horizon_cos(p, P, V, -dir, radius_px, jitter,
                           cao_slice_open_cos(s, -1.0));
    return cao_slice_arc(s, c1, c2);
}

void main()
{
    ivec2 p = ivec2(gl_FragCoord.xy);
    float d = cao_depth(p);
    if (cao_is_background(d)) {
        cao_write_ao(1.0);
        return;
    }
    float radius_px = min(cao_horizon_radius_px(d), length(vec2(u_size)));
    if (!(radius_px >= 1.0)) {
        cao_write_ao(1.0);
        return;
    }
    vec3 P = cao_view_pos_at(p, d);
    vec3 N = cao_normal(p);
    vec3 V = cao_to_eye_at(p);        // -P/|P|; +Z when orthographic
    vec3 rnd = cao_rotation_noise(p); // this frame's (direction, jitter)
    const float turn = CAO_PI_F / float(CAO_SLICES);
    vec2 turn_cs = vec2(cos(turn), sin(turn));
    vec2 dir = rnd.xy;
    vec2 vis = vec2(0.0);
    for (int i = 0; i < CAO_SLICES; i++) {
        vis += slice_visibility(p, P, N, V, dir, radius_px, rnd.z);
        dir = cao_rotate(dir, turn_cs);
    }
    // Ratio to the open hemisphere seen through the same slices (see the
    // departures above); no slice with weight: nothing occludes.
    cao_write_ao(vis.y > 1e-6 ? vis.x / vis.y : 1.0);
}
