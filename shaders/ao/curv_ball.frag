// curv_ball.frag - curvature AO pass, ball model.
//
// Ball model: rays of length R against the osculating sphere of each normal
// slice, (kappa R/2)^2 per slice, averaged over slices (docs/DESIGN.md 2). Not
// in the paper: the exact answer for what the reference measures. Curvature per
// pixel by CAO_ESTIMATOR, or read from the caller's texture with
// CAO_SOURCE_TEXTURE (curvature.glsl). Background pixels: AO = 1 and no taps.
// Invalid curvature (no usable neighbour) is flat: AO = 1. The library prepends
// #version and the #defines and expands the includes (one level), as
// cmake/check_shader.cmake does to validate it. C oracle: cao_oracle_ao() in
// src/curvao_math.c.

#include "common.glsl"
#include "curvature.glsl"

void main()
{
    ivec2 p = ivec2(gl_FragCoord.xy);
    float d = cao_depth(p);
    if (cao_is_background(d)) {
        cao_write_ao(1.0);
        return;
    }
    cao_curv k = cao_curvature_at(p, d);
    cao_write_ao(1.0 - cao_occlusion_ball(k.k1, k.k2, u_radius));
}
