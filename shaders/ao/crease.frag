// crease.frag - curv's crease and contact pass (docs/DESIGN.md 10 and 10.1):
// the occlusion of a second surface that the pixel's own curvature cannot
// see, the wedge closed form of docs/DESIGN.md 2 from taps on another plane
// (crease.glsl). Drawn only on the tiles that crease_dilate.frag marked
// (tiles.vert), after curv.frag wrote the curvature term; the two combine as
// independent occluders, 1 - (1 - o_curv)(1 - o_crease), by blending: this
// pass writes 1 - o_crease and the blend multiplies the AO already there.
// Deterministic, like curv.frag.
// Knobs: CAO_CREASE and CAO_CONTACT (1 on, 2 off), u_tap_step, u_radius.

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
    vec3 pc = cao_view_pos_at(p, d), nc = cao_normal(p);
    // The near taps are the curvature fit's (curv.frag): the same pixels.
    cao_tap near[4];
    cao_read_cross(p, step, near);
    float oc = cao_crease_occlusion(p, pc, nc, near,
                                    cao_crease_tap_distance(p, pc, nc));
    cao_write_ao(1.0 - oc);
}
