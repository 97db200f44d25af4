// curv_paper.frag - curvature AO pass, paper model.
//
// Paper model: the paper's eq. (2) (a = T_h) and eq. (5) as printed, on the
// largest principal curvature. Departures (see curvature.glsl): eq. (2)'s
// arccos domain clamp (kappa T_h <= 2) and the result clamped to 1.
// Curvature per pixel by CAO_ESTIMATOR, or read from the caller's texture
// with CAO_SOURCE_TEXTURE (curvature.glsl). Background pixels:
// AO = 1 and no taps. Invalid curvature (no usable neighbour) is flat: AO = 1.
// The library prepends #version and the #defines and expands the includes
// (one level), as cmake/check_shader.cmake does to validate it.
// C oracle: cao_oracle_ao() in src/curvao_math.c.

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
    cao_write_ao(1.0 - cao_occlusion_paper(k.k1, k.k2, u_t_h));
}
