// curv.frag - the combined curvature AO method: the surface's own shape
// from its curvature (Hattori, Kubo, Morishima: occlusion of the local shape
// in closed form), and, with CAO_CREASE_TERM, the creases and contacts that
// curvature cannot see. The library runs it on the tiles where the G-buffer
// shows a jump within reach with the term, on the others without
// (crease_classify.frag, crease_dilate.frag, tiles.vert; docs/DESIGN.md
// 10.1). With CAO_HORIZON 1 (horizon=slice, the default) the term is the
// horizon of fixed slices (CAO_CURV_SLICES: 4, the screen axes and
// diagonals, or 2) through GTAO's slice integral (curv_horizon.glsl),
// which reads the surface's own shape too and so replaces the curvature
// on those tiles (docs/DESIGN.md 10.6, 10.7); with
// CAO_HORIZON 2 (horizon=wedge) it is crease.glsl's wedges and contact
// shares from the same near taps plus four far ones, combined with the
// curvature as independent occluders, 1 - (1 - o_curv)(1 - o_crease).
//
// The curvature term: principal curvatures by the shape-operator fit with
// taps at a quarter of R (curvature.glsl), through the two-curvature
// quadric table (CAO_SHAPE 2, below) or the ball model (CAO_SHAPE 1: the
// exact occlusion of each normal slice's osculating sphere for rays of
// length R, averaged over slices, docs/DESIGN.md 2). Departure: with the
// crease term on, taps across a crease (normal turning by more than
// CAO_CREASE_COS) are rejected like taps across a depth edge, so the crease
// is left to the crease term and not counted twice - also on the tiles
// where that term does not run, so that both kinds of tile agree. With
// CAO_HALF_SIZE (half size), a tap or pixel whose half-size normal
// is the mean of a crease's two faces (downsample_normal.frag flags it)
// is left out of the fit too: one sample of four on the other face of a
// right angle turns the mean by 18 degrees, inside the crease angle, and
// the fit read that as curvature, dots along every crease that crawled as
// the blocks' alignment moved (docs/DESIGN.md 13.7).
// Deterministic: no noise texture, no blur, the same AO every frame.
// Knobs: CAO_CREASE (1 on / 2 off: the tap rejection and the crease half),
// CAO_CONTACT (1 on / 2 off), CAO_SHAPE (1 ball, 2 quadric), CAO_HORIZON
// (1 slice, 2 wedge), CAO_CREASE_TERM
// (defined: the crease and contact term runs here), u_tap_step (px or -1 =
// auto), u_radius.

#ifndef CAO_CREASE
#define CAO_CREASE 1
#endif
#ifndef CAO_SHAPE
#define CAO_SHAPE 1
#endif
#ifndef CAO_HORIZON
#define CAO_HORIZON 1
#endif
#if CAO_CREASE == 1
#define CAO_CREASE_REJECT 1
#endif

#include "common.glsl"
#include "curvature.glsl"
#if defined(CAO_FOOTPRINT) && defined(CAO_CREASE_TERM)
#include "footprint.glsl"
#endif
#ifdef CAO_CREASE_TERM
#include "crease.glsl"
#if CAO_HORIZON == 1
#include "horizon.glsl"
#include "curv_horizon.glsl"
#endif
#endif

#if CAO_SHAPE == 2
// The two-curvature table (cao_quadric_table in src/lib/cao_closed_forms.c,
// docs/DESIGN.md 2): occlusion of k1 x^2 + k2 y^2 + k1 z^2 = 2z for rays of
// length R, exact on spheres and cylinders where the slice average is 35 %
// low on a cylinder at kR = 2. Coordinates: the atan mapping of
// curvao_math.h, s = 0.5 + atan((kR - C) / W) / pi per axis.
layout(binding = 3) uniform sampler2D u_quadric;

float cao_occlusion_quadric(float k1, float k2)
{
    vec2 kr = vec2(k1, k2) * u_radius;
    if (any(isnan(kr)))
        return 0.0;
    vec2 s =
        0.5 + atan((kr - CAO_QUADRIC_TABLE_CENTRE) / CAO_QUADRIC_TABLE_WIDTH) /
                  CAO_PI_F;
    return clamp(texture(u_quadric, s).r, 0.0, 1.0);
}
#endif

// A near tap is on the pixel's own surface, usable by the curvature fit:
// within the crease angle of the pixel's tangent plane as seen from the
// pixel, and (crease on) a normal within the crease angle: a tap across a
// crease is left to the crease term, like a tap across a depth edge; at
// half size also a tap whose normal mixes a crease's two faces.
// Departure from curvature.glsl's same-surface test (a relative depth jump,
// CAO_EDGE_REL_DEPTH): at taps a quarter of R apart that test rejects a
// curved wall seen obliquely, and the fit reads it flat (CAO_CREASE_SIN).
bool cao_curv_tap_usable(vec3 pc, vec3 nc, cao_tap t)
{
    if (!t.valid)
        return false;
#ifdef CAO_HALF_SIZE
    if (t.mixed)
        return false;
#endif
    vec3 v = t.pos - pc;
    if (cao_rises_off_plane(nc, v) || cao_rises_off_plane(-nc, v))
        return false;
#ifdef CAO_CREASE_REJECT
    return dot(t.n, nc) >= CAO_CREASE_COS;
#else
    return true;
#endif
}

// One axis of the fit from its two taps: central difference if both are
// usable, one-sided toward the one that is (cao_axis_difference's rule).
bool cao_curv_axis(vec3 pc, vec3 nc, cao_tap hi, cao_tap lo, out vec3 dp,
                   out vec3 dn)
{
    bool ok_hi = cao_curv_tap_usable(pc, nc, hi);
    bool ok_lo = cao_curv_tap_usable(pc, nc, lo);
    dp = (ok_hi ? hi.pos : pc) - (ok_lo ? lo.pos : pc);
    dn = (ok_hi ? hi.n : nc) - (ok_lo ? lo.n : nc);
    return ok_hi || ok_lo;
}

void main()
{
    ivec2 p = ivec2(gl_FragCoord.xy);
    float d = cao_depth(p);
    if (cao_is_background(d)) {
        cao_write_ao(1.0);
        return;
    }
    vec4 n_texel = texelFetch(u_normal, p, 0);
    vec3 pc = cao_view_pos_at(p, d), nc = cao_unit_or_z(n_texel.xyz);
#if defined(CAO_CREASE_TERM) && CAO_HORIZON == 1
    // horizon=slice on a crease tile: the horizon alone, which reads the
    // surface's own shape too, so no curvature is fitted here (not even its
    // tap step).
    cao_write_ao(1.0 - cao_slice_horizon_occlusion(p, d, pc, nc));
    return;
#endif
    int step = cao_tap_step(d);
    cao_tap near[4];
    cao_read_cross(p, step, near);
    vec3 dp0, dn0, dp1, dn1;
    bool have0 = cao_curv_axis(pc, nc, near[0], near[1], dp0, dn0);
    bool have1 = cao_curv_axis(pc, nc, near[2], near[3], dp1, dn1);
#ifdef CAO_HALF_SIZE
    if (n_texel.w > 0.5) // the pixel's own normal mixes a crease's faces
        have0 = have1 = false;
#endif
    cao_curv k = cao_curvature_fit_axes(nc, have0, dp0, dn0, have1, dp1, dn1);
#if CAO_SHAPE == 2
    float occ = cao_occlusion_quadric(k.k1, k.k2);
#else
    float occ = cao_occlusion_ball(k.k1, k.k2, u_radius);
#endif
    float ao = 1.0 - occ;
#if defined(CAO_CREASE_TERM) && CAO_HORIZON != 1
    // The crease half's own plane: the pixel's position and, with
    // filter=on, its normal over its 3 px footprint, which a sub-pixel move
    // changes continuously (footprint.glsl). The contacts' horizon keeps the
    // pixel's own normal: a footprint reaching across a silhouette tilts the
    // plane toward the object in front and lifts the floor behind it into a
    // false contact (docs/DESIGN.md 10.2).
    vec3 nh = nc;
#ifdef CAO_FOOTPRINT
    nc = cao_footprint_normal(p);
#endif
    ao *= 1.0 - cao_crease_occlusion(p, pc, nc, nh, near,
                                     cao_crease_tap_distance(p, pc, nc));
#endif
    cao_write_ao(ao);
}
