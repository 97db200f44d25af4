/* curvao_math.c - CPU oracle of shaders/ao/curvature.glsl: per-pixel principal
 * curvatures from a G-buffer and the ball / cap / paper occlusion models.
 *
 * What it does: the algorithm of docs/DESIGN.md sections 2-3, line for line the
 * same as the GLSL (same function split, the same constants (cao_constants.h),
 * float arithmetic and float math functions), so the shaders can be tested
 * against it. What it does not: no GL, no allocation; it does not fill in the
 * library's defaults. Departures from the paper are documented where they
 * happen (the paper model at the bottom) and in shaders/curvature.glsl. Inputs
 * as in the GLSL: NaN/Inf/<= 0 depth is background, never a tap; NaN, Inf or
 * zero normals are +Z; back-facing normals are used as given (not flipped -
 * flipping a slightly back-facing interpolated normal at a silhouette would be
 * a |dN| ~ 2 spike; a wholly back-facing G-buffer reads with the sign
 * inverted).
 */
#include "curvao_math.h"

#include "cao_internal.h"

#include <math.h>

typedef struct vec3f {
    float x, y, z;
} vec3f;

static vec3f v3(float x, float y, float z)
{
    vec3f v = {x, y, z};
    return v;
}
static vec3f v3_sub(vec3f a, vec3f b)
{
    return v3(a.x - b.x, a.y - b.y, a.z - b.z);
}
static float v3_dot(vec3f a, vec3f b)
{
    return a.x * b.x + a.y * b.y + a.z * b.z;
}

static float clampf(float v, float lo, float hi)
{
    return v < lo ? lo : (v > hi ? hi : v);
}
static float clamp01(float v)
{
    return clampf(v, 0.0f, 1.0f);
}

/* ---- G-buffer access: mirrors common.glsl ---------------------------- */

static int is_background(float d)
{
    return !(d > 0.0f) || isinf(d);
}

static int in_image(const cao_gbuffer_view *g, int x, int y)
{
    return x >= 0 && y >= 0 && x < g->width && y < g->height;
}

static float depth_at(const cao_gbuffer_view *g, int x, int y)
{
    return in_image(g, x, y)
               ? g->depth[(size_t)y * (size_t)g->width + (size_t)x]
               : 0.0f;
}

/* A zero-length, NaN or Inf normal becomes +Z, as cao_normal() does. */
static vec3f normal_at(const cao_gbuffer_view *g, int x, int y)
{
    const float *n = g->normal + ((size_t)y * (size_t)g->width + (size_t)x) *
                                     (size_t)g->normal_stride;
    vec3f v = v3(n[0], n[1], n[2]);
    float l2 = v3_dot(v, v);
    if (!(l2 > 1e-12f) || isinf(l2))
        return v3(0.0f, 0.0f, 1.0f);
    float inv = 1.0f / sqrtf(l2);
    return v3(v.x * inv, v.y * inv, v.z * inv);
}

static vec3f view_pos_at(const cao_gbuffer_view *g, int x, int y, float d)
{
    float ndc_x = ((float)x + 0.5f) / (float)g->width * 2.0f - 1.0f;
    float ndc_y = ((float)y + 0.5f) / (float)g->height * 2.0f - 1.0f;
    return v3((ndc_x + g->proj[2]) * d / g->proj[0],
              (ndc_y + g->proj[3]) * d / g->proj[1], -d);
}

/* ---- curvature estimation (docs/DESIGN.md 3) ------------------------------
 */

/* Orthonormal tangent frame of a unit normal without a branch on a
   near-parallel axis (Duff et al. 2017, "Building an orthonormal basis,
   revisited"). */
static void tangent_frame(vec3f n, vec3f *t1, vec3f *t2)
{
    float sgn = n.z >= 0.0f ? 1.0f : -1.0f;
    float a = -1.0f / (sgn + n.z);
    float b = n.x * n.y * a;
    *t1 = v3(1.0f + sgn * n.x * n.x * a, sgn * b, -sgn * n.x);
    *t2 = v3(b, sgn + n.y * n.y * a, -n.y);
}

/* A tap lies on the centre's surface: inside, not background, and within
   CAO_EDGE_REL_DEPTH of the centre depth. */
static int same_surface(const cao_gbuffer_view *g, int x, int y, float dc,
                        float *dq)
{
    if (!in_image(g, x, y))
        return 0;
    *dq = depth_at(g, x, y);
    return !is_background(*dq) && fabsf(*dq - dc) <= CAO_EDGE_REL_DEPTH * dc;
}

/* One screen axis: the difference of position and normal between taps on
   the centre's surface. central != 0: P+ - P- when both taps qualify, else
   one-sided toward the one that does (fit). central == 0: forward P+ - Pc,
   else backward Pc - P- (div; the backward tap is read only if needed). */
static int axis_difference(const cao_gbuffer_view *g, int x, int y, int sx,
                           int sy, float dc, vec3f pc, vec3f nc, int central,
                           vec3f *dp, vec3f *dn)
{
    float dplus = 0.0f, dminus = 0.0f;
    int ok_plus = same_surface(g, x + sx, y + sy, dc, &dplus);
    int ok_minus = 0;
    if (central || !ok_plus)
        ok_minus = same_surface(g, x - sx, y - sy, dc, &dminus);
    vec3f p_hi = pc, n_hi = nc, p_lo = pc, n_lo = nc;
    if (ok_plus) {
        p_hi = view_pos_at(g, x + sx, y + sy, dplus);
        n_hi = normal_at(g, x + sx, y + sy);
    }
    if (ok_minus) {
        p_lo = view_pos_at(g, x - sx, y - sy, dminus);
        n_lo = normal_at(g, x - sx, y - sy);
    }
    if (!ok_plus && !ok_minus)
        return 0;
    *dp = v3_sub(p_hi, p_lo);
    *dn = v3_sub(n_hi, n_lo);
    return 1;
}

/* Tangent-plane components of an axis difference: dP as a unit direction
   (ex, ey) and its length, dN as (gx, gy). 0 if the length is degenerate. */
typedef struct tangent_diff {
    float ex, ey, len, gx, gy;
} tangent_diff;

static int to_tangent(vec3f dp, vec3f dn, vec3f t1, vec3f t2, tangent_diff *out)
{
    float px = v3_dot(dp, t1), py = v3_dot(dp, t2);
    float len = sqrtf(px * px + py * py);
    if (!(len >= CAO_TANGENT_MIN && len <= CAO_TANGENT_MAX))
        return 0;
    out->ex = px / len;
    out->ey = py / len;
    out->len = len;
    out->gx = v3_dot(dn, t1);
    out->gy = v3_dot(dn, t2);
    return 1;
}

/* Symmetric 3x3 solve (M + lambda diag(1,2,1)) s = r by the explicit
   inverse; M is [[m00,m01,0],[m01,m11,m12],[0,m12,m22]] (the fit's rows
   never couple a and c directly). The penalty is lambda |S|_F^2 = lambda
   (a^2 + 2 b^2 + c^2), invariant under rotation of the tangent frame, so
   with one usable axis the curvature across it comes out 0 (flat) whatever
   the frame; a plain lambda I gave +0.16/unit on the rim of a sphere of
   curvature -0.5 - a false concavity. lambda > 0: positive definite. */
static void solve_fit_system(float m00, float m01, float m11, float m12,
                             float m22, float r0, float r1, float r2, float *a,
                             float *b, float *c)
{
    float lambda = CAO_FIT_REG * (m00 + m11 + m22) + CAO_FIT_REG_FLOOR;
    m00 += lambda;
    m11 += 2.0f * lambda;
    m22 += lambda;
    float c00 = m11 * m22 - m12 * m12;
    float c01 = -(m01 * m22);
    float c02 = m01 * m12;
    float c11 = m00 * m22;
    float c12 = -(m00 * m12);
    float c22 = m00 * m11 - m01 * m01;
    float det = m00 * c00 + m01 * c01;
    *a = (c00 * r0 + c01 * r1 + c02 * r2) / det;
    *b = (c01 * r0 + c11 * r1 + c12 * r2) / det;
    *c = (c02 * r0 + c12 * r1 + c22 * r2) / det;
}

static cao_curv curv_flat(void)
{
    cao_curv k = {0.0f, 0.0f, 0};
    return k;
}

/* Least-squares shape operator S = [[a,b],[b,c]] with dN = -S dP in the
   tangent frame. Each axis gives S e = -g with e its unit tangent direction
   and g = dN / |dP|, so the fit does not depend on the pixel footprint or
   on foreshortening. g is scaled by h = the shortest |dP| (bounded by 2)
   and the eigenvalues divided by h again, so no square can overflow. */
static cao_curv curvature_fit(const cao_gbuffer_view *g, int x, int y, float dc,
                              int step)
{
    vec3f pc = view_pos_at(g, x, y, dc);
    vec3f nc = normal_at(g, x, y);
    vec3f t1, t2;
    tangent_frame(nc, &t1, &t2);

    tangent_diff axis[2];
    int have[2] = {0, 0};
    for (int i = 0; i < 2; ++i) {
        vec3f dp, dn;
        if (axis_difference(g, x, y, i == 0 ? step : 0, i == 0 ? 0 : step, dc,
                            pc, nc, 1, &dp, &dn))
            have[i] = to_tangent(dp, dn, t1, t2, &axis[i]);
    }
    if (!have[0] && !have[1])
        return curv_flat();
    float h = have[0] && have[1] ? fminf(axis[0].len, axis[1].len)
                                 : (have[0] ? axis[0].len : axis[1].len);

    float m00 = 0.0f, m01 = 0.0f, m11 = 0.0f, m12 = 0.0f, m22 = 0.0f;
    float r0 = 0.0f, r1 = 0.0f, r2 = 0.0f;
    for (int i = 0; i < 2; ++i) {
        if (!have[i])
            continue;
        float ex = axis[i].ex, ey = axis[i].ey;
        float w = h / axis[i].len;
        float gx = axis[i].gx * w, gy = axis[i].gy * w;
        /* rows [ex, ey, 0] . (a,b,c) = -gx and [0, ex, ey] . (a,b,c) = -gy */
        m00 += ex * ex;
        m01 += ex * ey;
        m11 += ey * ey + ex * ex;
        m12 += ex * ey;
        m22 += ey * ey;
        r0 -= ex * gx;
        r1 -= ey * gx + ex * gy;
        r2 -= ey * gy;
    }
    float a, b, c;
    solve_fit_system(m00, m01, m11, m12, m22, r0, r1, r2, &a, &b, &c);
    float mean = 0.5f * (a + c);
    float half_diff = 0.5f * (a - c);
    float radius = sqrtf(half_diff * half_diff + b * b);
    cao_curv k = {(mean + radius) / h, (mean - radius) / h, 1};
    return k;
}

/* Mean curvature from the normal curvature -(dN . dPt)/|dPt|^2 along each
   available screen axis (forward difference, backward as fallback). */
static cao_curv curvature_div(const cao_gbuffer_view *g, int x, int y, float dc,
                              int step)
{
    vec3f pc = view_pos_at(g, x, y, dc);
    vec3f nc = normal_at(g, x, y);
    vec3f t1, t2;
    tangent_frame(nc, &t1, &t2);

    float sum = 0.0f;
    int count = 0;
    for (int i = 0; i < 2; ++i) {
        vec3f dp, dn;
        tangent_diff t;
        if (axis_difference(g, x, y, i == 0 ? step : 0, i == 0 ? 0 : step, dc,
                            pc, nc, 0, &dp, &dn) &&
            to_tangent(dp, dn, t1, t2, &t)) {
            sum -= (t.gx * t.ex + t.gy * t.ey) / t.len;
            count += 1;
        }
    }
    if (count == 0)
        return curv_flat();
    float mean = sum / (float)count;
    cao_curv k = {mean, mean, 1};
    return k;
}

/* CAO_SOURCE_TEXTURE: the caller's values, ordered; NaN (nothing
   rasterised there) is flat. */
static cao_curv curvature_from_source(const cao_gbuffer_view *g, int x, int y)
{
    const float *k =
        g->curvature + 2 * ((size_t)y * (size_t)g->width + (size_t)x);
    if (isnan(k[0]) || isnan(k[1]))
        return curv_flat();
    cao_curv c = {fmaxf(k[0], k[1]), fminf(k[0], k[1]), 1};
    return c;
}

cao_curv cao_curvature_at(const cao_gbuffer_view *g, int x, int y,
                          int estimator, int tap_step)
{
    if (!g || !in_image(g, x, y))
        return curv_flat();
    float dc = depth_at(g, x, y);
    if (is_background(dc))
        return curv_flat();
    if (g->curvature)
        return curvature_from_source(g, x, y);
    int step = tap_step < 1 ? 1 : tap_step;
    if (estimator == CAO_ESTIMATOR_DIV)
        return curvature_div(g, x, y, dc, step);
    return curvature_fit(g, x, y, dc, step);
}

/* ---- occlusion models (docs/DESIGN.md 2) ----------------------------------
 */

/* R or T_h as used: NaN, negative or zero -> 0 (nothing is reached). */
static float sanitize_length(float v)
{
    return v > 0.0f ? v : 0.0f;
}

/* s*kappa with 0*Inf (NaN) taken as 0 and magnitudes clamped. */
static float scaled_curvature(float k, float s)
{
    float v = k * s;
    if (isnan(v))
        return 0.0f;
    return clampf(v, -CAO_SLICE_LIMIT, CAO_SLICE_LIMIT);
}

/* t - sin t without cancellation: its Taylor series below 0.5 (truncation
   < 1e-12 relative there), directly above. */
static float t_minus_sin(float t)
{
    if (t < 0.5f) {
        float t2 = t * t;
        return t * t2 *
               (1.0f / 6.0f -
                t2 * (1.0f / 120.0f -
                      t2 * (1.0f / 5040.0f - t2 * (1.0f / 362880.0f))));
    }
    return t - sinf(t);
}

/* int_0^t (1 - cos v)^2 dv = 3t/2 - 2 sin t + sin(2t)/4, by its Taylor series
   below 0.5 where the closed form cancels to zero at order t^3. */
static float one_minus_cos_sq_integral(float t)
{
    if (t < 0.5f) {
        float t2 = t * t;
        return t2 * t2 * t *
               (1.0f / 20.0f -
                t2 * (1.0f / 168.0f -
                      t2 * (1.0f / 2880.0f - t2 * (17.0f / 1330560.0f))));
    }
    return 1.5f * t - 2.0f * sinf(t) + 0.25f * sinf(2.0f * t);
}

/* The slice average (1/pi) int_0^pi f(x(u)) du, x(u) = m + d cos u, of
   f(x) = clamp(x,0,1) (cap, power 1) or clamp(x,0,1)^2 (ball, power 2),
   exactly: x >= 1 on [0, u_a], the closed-form integral on [u_a, u_b], 0
   beyond. x1, x2 are the extreme slices s*k1, s*k2.
   On [u_a, u_b] the integrand is written about its far end, x = x_b + d w
   with x_b = x(u_b) in [0,1] and w = cos u - cos u_b = -c_b (1 - cos v) +
   s_b sin v, v = u_b - u in [0, D], D = u_b - u_a:
     int x   = x_b D + d J1,                     J1 = s_b (1 - cos D) - c_b (D -
   sin D) int x^2 = x_b^2 D + 2 x_b d J1 + d^2 J2,    J2 = c_b^2 int(1-cos v)^2
   - c_b s_b (1-cos D)^2
                                                       + s_b^2 (2D - sin 2D)/4
   which is the same as the textbook antiderivatives (m u + d sin u, m^2 u +
   2 m d sin u + d^2 (u/2 + sin 2u/4)) but free of their cancellation, whose
   error grows like float eps * d^2 while D shrinks like 1/d. */
static float slice_average(float x1, float x2, int power)
{
    float hi = fmaxf(x1, x2), lo = fminf(x1, x2);
    float m = 0.5f * hi + 0.5f * lo;
    float d = 0.5f * hi - 0.5f * lo;
    if (d <= CAO_SLICE_ISOTROPIC_EPS) {
        float f = clamp01(m);
        return power == 2 ? f * f : f;
    }
    float ca = clampf((1.0f - m) / d, -1.0f, 1.0f);
    float cb = clampf(-m / d, -1.0f, 1.0f);
    float ua = acosf(ca), ub = acosf(cb);
    float sb = sqrtf(fmaxf(1.0f - cb * cb, 0.0f));
    float du = fmaxf(ub - ua, 0.0f);
    float xb = clamp01(lo); /* x(u_b): 0 where x crosses 0, else x(pi) = lo */
    float half_sin = sinf(0.5f * du);
    float one_minus_cos = 2.0f * half_sin * half_sin;
    float j1 = sb * one_minus_cos - cb * t_minus_sin(du);
    float integral;
    if (power == 2) {
        float j2 = cb * cb * one_minus_cos_sq_integral(du) -
                   cb * sb * one_minus_cos * one_minus_cos +
                   0.25f * sb * sb * t_minus_sin(2.0f * du);
        integral = xb * xb * du + 2.0f * xb * d * j1 + d * d * j2;
    } else {
        integral = xb * du + d * j1;
    }
    /* 0 <= f <= 1 on [u_a, u_b] */
    integral = clampf(integral, 0.0f, du);
    return clamp01((ua + integral) / CAO_PI_F);
}

float cao_occlusion_ball_1d(float k, float radius)
{
    float f = clamp01(scaled_curvature(k, 0.5f * sanitize_length(radius)));
    return f * f;
}

float cao_occlusion_cap_1d(float k, float t_h)
{
    return clamp01(scaled_curvature(k, 0.5f * sanitize_length(t_h)));
}

float cao_occlusion_ball(float k1, float k2, float radius)
{
    if (isnan(k1) || isnan(k2))
        return 0.0f;
    float s = 0.5f * sanitize_length(radius);
    return slice_average(scaled_curvature(k1, s), scaled_curvature(k2, s), 2);
}

float cao_occlusion_cap(float k1, float k2, float t_h)
{
    if (isnan(k1) || isnan(k2))
        return 0.0f;
    float s = 0.5f * sanitize_length(t_h);
    return slice_average(scaled_curvature(k1, s), scaled_curvature(k2, s), 1);
}

/* The paper's eq. (2) with a = T_h and r = 1/kappa, x = kappa*T_h:
     (r - a)/r = 1 - x,  sin(arccos(1 - x)) = sqrt(x (2 - x)),
     theta = arctan(sqrt(x (2 - x)) / x) = atan2(sqrt(x(2-x)), x),
   and since cos^2 theta = x^2 / (x^2 + x(2-x)) = x/2: theta = arccos(sqrt(x/2))
   - the same angle without atan's 0/0 at x = 0 (limit pi/2).
   eq. (5): L = kappa (pi - (theta + sin(2 theta)/2)) / 4, sin 2theta/2 =
   sin theta cos theta. Departures: x clamped to [0,2] (eq. 2's arccos leaves
   its domain at x > 2, i.e. r < T_h/2); L clamped to 1 (it reaches pi/2 at
   x = 2). The leading kappa makes L depend on the unit of length; kept as
   printed. kappa <= 0 or NaN -> 0. */
float cao_occlusion_paper(float k1, float k2, float t_h)
{
    float kappa = k1 > k2 ? k1 : k2;
    if (!(kappa > 0.0f) || isnan(k1) || isnan(k2))
        return 0.0f;
    float x = kappa * sanitize_length(t_h);
    if (isnan(x))
        x = 0.0f;
    x = fminf(x, 2.0f);
    float cos_theta = sqrtf(0.5f * x);
    float sin_theta = sqrtf(fmaxf(1.0f - 0.5f * x, 0.0f));
    float theta = acosf(cos_theta);
    float l = kappa * (CAO_PI_F - (theta + sin_theta * cos_theta)) * 0.25f;
    return fminf(l, 1.0f);
}

/* ---- the whole pass -------------------------------------------------- */

/* The model the method table names for the method (cao_methods.c). */
static float occlusion_for(cao__model model, cao_curv k, float radius,
                           float t_h)
{
    switch (model) {
    case CAO__MODEL_CAP: return cao_occlusion_cap(k.k1, k.k2, t_h);
    case CAO__MODEL_PAPER: return cao_occlusion_paper(k.k1, k.k2, t_h);
    default: return cao_occlusion_ball(k.k1, k.k2, radius);
    }
}

/* cao_write_ao(): NaN -> 1, else clamped. */
static float write_ao(float ao)
{
    return isnan(ao) ? 1.0f : clamp01(ao);
}

int cao_tap_step_for(const cao_gbuffer_view *g, int tap_step, float radius,
                     float d)
{
    if (tap_step >= 1)
        return tap_step;
    if (tap_step != CAO_TAP_STEP_AUTO || !g)
        return 1;
    /* Same order of float operations as cao_tap_step() in curvature.glsl. */
    float pixels_per_unit = 0.5f * (float)g->height * g->proj[1] / d;
    float px = CAO_AUTO_TAP_FRACTION * radius * pixels_per_unit;
    if (!(px >= 1.0f))
        return 1;
    return (int)(fminf(px, (float)CAO_AUTO_TAP_MAX) + 0.5f);
}

int cao_oracle_ao(const cao_gbuffer_view *g, int method, int estimator,
                  int tap_step, float radius, float t_h, float *ao_out)
{
    if (!g || !ao_out || !g->depth || !g->normal || g->width <= 0 ||
        g->height <= 0 || g->normal_stride < 3)
        return -1;
    const cao__method_def *def =
        cao__method_def_of(method == CAO_METHOD_DEFAULT ? CAO_METHOD_CURV_BALL
                                                        : (cao_method)method);
    if (!def || def->model == CAO__MODEL_NONE)
        return -1;
    for (int y = 0; y < g->height; ++y) {
        for (int x = 0; x < g->width; ++x) {
            size_t i = (size_t)y * (size_t)g->width + (size_t)x;
            if (is_background(g->depth[i])) {
                ao_out[i] = write_ao(1.0f);
                continue;
            }
            int step = cao_tap_step_for(g, tap_step, radius, g->depth[i]);
            cao_curv k = cao_curvature_at(g, x, y, estimator, step);
            ao_out[i] =
                write_ao(1.0f - occlusion_for(def->model, k, radius, t_h));
        }
    }
    return 0;
}
