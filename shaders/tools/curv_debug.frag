// curv_debug.frag - writes the per-pixel principal curvatures for
// curvature.exr: o_color = (kappa1, kappa2, 0, 1), kappa1 >= kappa2, world
// units^-1, kappa > 0 concave. Background and invalid (no usable neighbour)
// pixels give (0, 0, 0, 1). Not AO; no model applied.
// The library prepends #version and the #defines and expands the includes
// (one level), as cmake/check_shader.cmake does to validate it.
// C oracle: cao_curvature_at() in src/curvao_math.c.

#include "common.glsl"
#include "curvature.glsl"

void main()
{
    ivec2 p = ivec2(gl_FragCoord.xy);
    float d = cao_depth(p);
    if (cao_is_background(d)) {
        o_color = vec4(0.0, 0.0, 0.0, 1.0);
        return;
    }
    cao_curv k = cao_curvature_at(p, d);
    o_color = k.valid ? vec4(k.k1, k.k2, 0.0, 1.0) : vec4(0.0, 0.0, 0.0, 1.0);
}
