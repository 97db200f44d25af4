// curv_cap.frag - curvature AO pass, cap model.
//
// Cap model: the paper's sphere cut at depth T_h (section 3, figure 3),
// solved exactly: kappa T_h / 2 per normal slice, averaged over slices
// (docs/DESIGN.md 2). Departs from the paper's eq. (5), which is not this
// share. Curvature per pixel by CAO_ESTIMATOR, or read from the caller's
// texture with CAO_SOURCE_TEXTURE (curvature.glsl). Background pixels: AO = 1
// and no taps. Invalid curvature (no usable neighbour) is flat: AO = 1. The
// library prepends #version and the #defines and expands the includes (one
// level), as cmake/check_shader.cmake does to validate it. C oracle:
// cao_oracle_ao() in src/curvao_math.c.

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
    cao_write_ao(1.0 - cao_occlusion_cap(k.k1, k.k2, u_t_h));
}
