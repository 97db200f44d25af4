// curv.frag - the combined curvature AO pass: the surface's own shape from
// its curvature (Hattori, Kubo, Morishima: occlusion of the local shape in
// closed form), plus the creases and contacts that curvature cannot see.
//
// Terms (each switchable for the bench's ablation rows):
//   - curvature: principal curvatures by the shape-operator fit with taps at
//     a quarter of R (curvature.glsl), through the ball model (the exact
//     occlusion of each normal slice's osculating sphere for rays of length
//     R, averaged over slices, docs/DESIGN.md 2). Departure: taps across a
//     crease (normal turning by more than CAO_CREASE_COS) are rejected like
//     taps across a depth edge, so the crease is left to the next term and
//     not counted twice.
//   - crease and contact (CAO_CREASE, crease.glsl): the wedge closed form of
//     docs/DESIGN.md 2 from taps that lie on another plane.
// The two combine as independent occluders: 1 - (1 - o_curv)(1 - o_crease).
// Deterministic: no noise texture, no blur, the same AO every frame.
// Knobs: CAO_CREASE (#define 1 on / 2 off), u_tap_step (px or -1 = auto),
// u_radius. C oracle: none yet for the whole pass; the wedge form is
// cao_occlusion_wedge().

#ifndef CAO_CREASE
#define CAO_CREASE 1
#endif
#if CAO_CREASE == 1
#define CAO_CREASE_REJECT 1
#endif

#include "common.glsl"
#include "curvature.glsl"
#include "crease.glsl"

void main()
{
    ivec2 p = ivec2(gl_FragCoord.xy);
    float d = cao_depth(p);
    if (cao_is_background(d)) {
        cao_write_ao(1.0);
        return;
    }
    int step = cao_tap_step(d);
    cao_curv k = cao_curvature_fit(p, d, step);
    float occ = cao_occlusion_ball(k.k1, k.k2, u_radius);
#if CAO_CREASE == 1
    vec3 pc = cao_view_pos_at(p, d), nc = cao_normal(p);
    float oc = cao_crease_occlusion(p, pc, nc, step, cao_crease_tap_distance(p, pc, nc));
    occ = 1.0 - (1.0 - occ) * (1.0 - oc);
#endif
    cao_write_ao(1.0 - occ);
}
