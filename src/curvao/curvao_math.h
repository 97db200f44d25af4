/* curvao_math.h - CPU oracle of the per-pixel curvature estimate and of the
 * three curvature occlusion models (docs/DESIGN.md sections 2-3).
 *
 * WHAT IT DOES
 *   The same algorithm, with the same constants and in the same float
 *   arithmetic, as shaders/ao/curvature.glsl (+ common.glsl), so that GPU output
 *   can be compared with it pixel by pixel (within 1e-3):
 *     - cao_curvature_at: principal curvatures kappa1 >= kappa2 of the surface
 *       seen through a pixel, from linear depth and view-space normals, by the
 *       5-tap shape-operator fit or the 3-tap normal-divergence estimate;
 *     - cao_occlusion_ball / _cap / _paper: occlusion (1 - AO) of the local
 *       shape, averaged exactly over the normal slices of Euler's formula;
 *     - cao_oracle_ao: the whole curvature AO pass over a G-buffer.
 *   Sign convention (docs/DESIGN.md section 1): kappa > 0 concave (occludes),
 *   kappa < 0 convex; the outside of a sphere of radius rho is -1/rho.
 *
 * WHAT IT DOES NOT
 *   No GL, no allocation, no I/O, no SSAO baselines. It does not resolve the
 *   library's "0 = default" parameters: callers pass R, T_h and tap_step as
 *   the shader receives them (a tap_step < 1 is taken as 1).
 *
 * Every function returns a finite value for any input (NaN, Inf, zero,
 * huge): occlusions lie in [0,1], AO in [0,1], curvatures are finite.
 */
#ifndef CURVAO_MATH_H
#define CURVAO_MATH_H

#include "cao_constants.h"
#include "curvao.h"

#ifdef __cplusplus
extern "C" {
#endif

/* The tuned constants (CAO_EDGE_REL_DEPTH, CAO_FIT_REG, ...) are the
   shaders' own: cao_constants.h. */
typedef struct cao_curv {
    float k1, k2; /* principal curvatures, k1 >= k2, world units^-1 */
    int valid;    /* 0: no usable neighbour (k1 = k2 = 0, treated as flat) */
} cao_curv;

/* A G-buffer in CPU memory. Rows in GL order: row 0 is the bottom row, the
   pixel (x, y) has its centre at gl_FragCoord (x + 0.5, y + 0.5). */
typedef struct cao_gbuffer_view {
    const float *depth;  /* width*height linear view depth, <= 0 background */
    const float *normal; /* normal_stride floats per pixel, xyz used */
    int normal_stride;   /* 3 or 4 */
    int width, height;
    float proj[4]; /* P[0][0], P[1][1], P[2][0], P[2][1] of the column-major
                      projection (common.glsl's u_proj) */
    const float *curvature; /* optional, 2 floats per pixel (kappa1, kappa2):
                               CAO_SOURCE_TEXTURE, used instead of estimating;
                               NULL: estimate from depth and normals */
} cao_gbuffer_view;

/* The tap distance in pixels for a requested tap_step (>= 1 as given,
   CAO_TAP_STEP_AUTO from the radius projected at linear depth d, anything
   else 1), as the shaders compute it. */
int cao_tap_step_for(const cao_gbuffer_view *g, int tap_step, float radius,
                     float d);

/* Curvature at pixel (x, y); tap_step >= 1 (smaller is taken as 1; resolve
   CAO_TAP_STEP_AUTO with cao_tap_step_for first). estimator: CAO_ESTIMATOR_FIT
   (or _DEFAULT) or CAO_ESTIMATOR_DIV (k1 = k2 = mean curvature); ignored when
   g->curvature is set (its values, ordered; NaN -> flat). Background or outside
   the image: valid = 0, k1 = k2 = 0. */
cao_curv cao_curvature_at(const cao_gbuffer_view *g, int x, int y,
                          int estimator, int tap_step);

/* Slice-averaged occlusion of two principal curvatures (order free). */
float cao_occlusion_ball(float k1, float k2, float radius);
float cao_occlusion_cap(float k1, float k2, float t_h);
/* The paper's eq. (2)+(5) on the largest principal curvature. */
float cao_occlusion_paper(float k1, float k2, float t_h);

/* One slice: (k*R/2)^2 and k*T_h/2, clamped to [0,1]. */
float cao_occlusion_ball_1d(float k, float radius);
float cao_occlusion_cap_1d(float k, float t_h);

/* AO (1 = open) for every pixel of g into ao_out (width*height, GL order):
   background 1, else 1 - occlusion; tap_step may be CAO_TAP_STEP_AUTO
   (from radius, for every model). method: CAO_METHOD_CURV_BALL (or
   _DEFAULT, uses radius), _CURV_CAP or _CURV_PAPER (use t_h). Returns 0, or
   -1 (ao_out untouched) for any other method or a bad argument. */
int cao_oracle_ao(const cao_gbuffer_view *g, int method, int estimator,
                  int tap_step, float radius, float t_h, float *ao_out);

#ifdef __cplusplus
}
#endif
#endif
