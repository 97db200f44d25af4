/* curvao_math.h - CPU oracle of the per-pixel curvature estimate and of the
 * three curvature occlusion models (docs/DESIGN.md sections 2-3).
 *
 * WHAT IT DOES
 *   The same algorithm, with the same constants and in the same float
 *   arithmetic, as shaders/ao/curvature.glsl (+ common.glsl), so that GPU
 * output can be compared with it pixel by pixel (within 1e-3):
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

/* ---- closed forms beyond the slice average (src/lib/cao_closed_forms.c,
 * docs/DESIGN.md section 2: "Wedge" and "Two curvatures beyond the slice
 * average"). Float in, float out; any input (NaN, Inf, out of range) gives a
 * finite occlusion in [0,1]. Rays are cosine-weighted, of length R. */

/* Occlusion of a crease: the pixel lies on one face, the edge at distance s,
 * the other face meets it at the interior opening angle beta (radians; pi =
 * flat, pi/2 = floor and wall, below pi/2 an overhang); c = s/R. With
 * gamma = pi - beta, q^2 = 1 - c^2 sin^2 gamma, v = c cos gamma / q:
 *   occlusion = [S(min(c,1)) - cos gamma * q^2 * S(v)] / pi,
 *   S(u) = acos u - u sqrt(1 - u^2) (S = pi for u <= -1, 0 for u >= 1),
 * 0 where q^2 <= 0. At the edge (c = 0): (1 + cos beta)/2.
 * Out of range: c < 0 is taken as 0, NaN or +Inf c gives 0; beta is clamped
 * to [0, pi] (0: a closed wedge, occlusion 1), NaN beta gives 0 (flat).
 * Float arithmetic throughout (acosf, sqrtf, sinf, cosf), GLSL-portable. */
float cao_occlusion_wedge(float c, float beta);

/* Occlusion of the surface k1 x^2 + k2 y^2 + k1 z^2 - 2z = 0 (normal +z at
 * the pixel; sphere for k1 = k2, concave cylinder for k2 = 0, a spheroid only
 * 2/k1 tall for 0 < k2 < k1, a saddle for k2 < 0 < k1) for rays of length R;
 * arguments are k1*R and k2*R in either order (the larger is used as k1).
 * A ray d (d_z > 0) is blocked iff the surface is hit at lambda in (0, R],
 * lambda = 2 d_z / (k1 d_x^2 + k2 d_y^2 + k1 d_z^2): with t = cos(theta) this
 * is (k1 - k(phi)) t^2 - 2 t + k(phi) >= 0, k(phi) = k1 cos^2 + k2 sin^2
 * (times R), solved exactly in t for each azimuth; the azimuth integral is a
 * 256-node midpoint rule on [0, pi/2] in double (error < 3e-4 against
 * 65536 nodes: the integrand is continuous, piecewise smooth).
 * Convex (both <= 0): 0; sphere: (kR/2)^2, 1 from kR = 2 on.
 * NaN arguments are taken as 0, magnitudes are clamped to 1e6.
 * Deterministic; about 256 square roots per call. */
float cao_occlusion_quadric(float k1R, float k2R);

/* The table of cao_occlusion_quadric for a GL_LINEAR 2-D texture.
 *
 * Mapping (per axis, the same for k1 and k2, so order does not matter):
 *   u = (2/pi) atan((kR - C) / W)  in (-1, 1),   kR = C + W tan(pi u / 2),
 * C = CAO_QUADRIC_TABLE_CENTRE (2), W = CAO_QUADRIC_TABLE_WIDTH (0.75):
 * the whole real line is covered, and texels crowd about kR = 2, where the
 * family's apex (2/k1 high) reaches R and the occlusion has an infinite
 * slope (k1R = 2 for every k2R < 2, worst at (2, 1): the spheroid closes).
 * Texture coordinate s = (u + 1)/2 = 0.5 + atan((kR - C)/W) / pi in (0, 1).
 * Texel i (0 <= i < n) has its centre at s_i = (i + 0.5)/n, i.e.
 * u_i = 2 (i + 0.5)/n - 1, and holds
 *   out[j*n + i] = cao_occlusion_quadric(kR(u_i), kR(u_j)):
 * row-major, i along k1 (texture x), j along k2 (texture y, row 0 at t = 0
 * as glTexImage2D uploads it). The table is symmetric.
 * n >= 2 (n < 2 or out NULL: nothing written). With CAO_QUADRIC_TABLE_N
 * (256; 65536 entries, half of them evaluated, ~8M square roots, tens of ms)
 * the lookup is within 0.0064 of direct evaluation over [-6, 6]^2 except
 * within 0.1 of (2, 1) and (1, 2) (0.014 there), mean 0.00005; 0.002 for
 * |kR| up to 16, 0.035 up to 64. Far out, saddles (k1 >> 0 >> k2) depend on
 * k2/k1, which the edge clamp loses (up to 0.67 at (1e4, -100)): callers
 * should not expect the table to hold beyond |kR| ~ 64. 128 texels: 0.013
 * over [-6, 6]^2 outside the corners. tests/test_closed_forms.c prints all
 * of these.
 *
 * GLSL side (GL_R32F or GL_R16F, GL_LINEAR, GL_CLAMP_TO_EDGE, no mipmaps):
 *   vec2 s = 0.5 + atan((vec2(k1, k2) * R - 2.0) / 0.75) / 3.14159265;
 *   float occ = texture(u_quadric, s).r;
 * cao_quadric_table_lookup does exactly that in float: per axis
 * x = s*n - 0.5, i0 = floor(x), f = x - i0, texels i0, i0+1 clamped to
 * [0, n-1], bilinear in (f_x, f_y) (GL adds only its sub-texel rounding).
 * NaN kR is taken as 0; +-Inf gives s = 1 or 0. */
/* CAO_QUADRIC_TABLE_CENTRE, _WIDTH and _N: cao_constants.h (the GLSL
   reads them too). */
void cao_quadric_table(int n, float *out);
float cao_quadric_table_lookup(const float *table, int n, float k1R, float k2R);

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
