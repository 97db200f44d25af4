// curvature.glsl - per-pixel principal curvatures from the G-buffer and the
// three curvature occlusion models (ball, cap, paper).
//
// Included after common.glsl (no #version, no main, no includes of its own:
// the library expands includes one level).
// Implements Hattori, Kubo, Morishima: eq. (2) and eq. (5) (the "paper"
// model) and, beside it, the exact occlusions of the same geometry derived
// in docs/DESIGN.md section 2 (cap: kappa*T_h/2, ball: (kappa*R/2)^2 per normal
// slice, averaged over slices by Euler's formula). Curvature per pixel
// follows docs/DESIGN.md section 3. Departures from the paper:
//   - the paper precomputes one curvature per vertex on the CPU; here it is
//     estimated per pixel from depth and normals (CAO_ESTIMATOR: 1 = 5-tap
//     least-squares shape operator, 2 = 3-tap normal divergence, mean
//     curvature only);
//   - the paper uses one curvature; ball and cap use both principal
//     curvatures (slice average), the paper model uses the largest, k1;
//   - eq. (2): its arccos is clamped to its domain (kappa*T_h <= 2) and the
//     undefined symbol `a` is read as T_h; eq. (5) is clamped to 1.
// Inputs: NaN/Inf/<= 0 depth is background and never used as a tap; NaN,
// Inf or zero normals are +Z (common.glsl). Back-facing normals are used as
// given, not flipped: the G-buffer contract is camera-facing normals, and
// flipping a slightly back-facing interpolated normal at a silhouette would
// make a |dN| ~ 2 spike; a wholly back-facing G-buffer reads with the sign
// inverted. Whatever the input, curvatures are finite and AO is in [0,1].
// What it does not: no filtering, and no multi-scale fit (taps are 1 px
// apart by default, or u_tap_step / auto at a quarter of R). The C oracle
// src/lib/curvao_math.c computes the same thing; both read their constants
// from src/curvao/cao_constants.h.
//
// Pass knobs: CAO_ESTIMATOR (#define, default 1), CAO_SOURCE_TEXTURE (#define:
// read kappa1, kappa2 from u_curvature, unit 2, instead of estimating - the
// paper's own per-vertex path), u_tap_step (px, >= 1), u_t_h (T_h, world
// units). Sign: kappa > 0 concave (occludes), < 0 convex.

#ifndef CAO_ESTIMATOR
#define CAO_ESTIMATOR 1
#endif

uniform int
    u_tap_step; // tap distance in pixels; -1: auto (below); else < 1 is 1

// u_tap_step = -1 (CAO_TAP_STEP_AUTO): taps a quarter of R projected at the
// pixel's depth apart (curvature at the scale of the AO, docs/DESIGN.md 3),
// at most CAO_AUTO_TAP_MAX px (cao_constants.h, with the measurements).

int cao_tap_step(float d)
{
    if (u_tap_step >= 1)
        return u_tap_step;
    if (u_tap_step != -1)
        return 1;
    float px = CAO_AUTO_TAP_FRACTION * u_radius * cao_pixels_per_unit(d);
    if (!(px >= 1.0))
        return 1;
    return int(min(px, float(CAO_AUTO_TAP_MAX)) + 0.5);
}
uniform float u_t_h; // the paper's threshold T_h, world units
#ifdef CAO_SOURCE_TEXTURE
layout(binding = 2) uniform sampler2D u_curvature; // RG32F kappa1, kappa2
#endif

// Tuned constants (CAO_EDGE_REL_DEPTH, CAO_FIT_REG, ...): cao_constants.h,
// read by the C oracle as well.

struct cao_curv {
    float k1; // k1 >= k2, world units^-1
    float k2;
    bool valid; // false: no usable neighbour, k1 = k2 = 0 (flat)
};

cao_curv cao_curv_flat()
{
    return cao_curv(0.0, 0.0, false);
}

// ---- curvature estimation (docs/DESIGN.md 3) ------------------------------

// Orthonormal tangent frame of a unit normal (Duff et al. 2017).
void cao_tangent_frame(vec3 n, out vec3 t1, out vec3 t2)
{
    float sgn = n.z >= 0.0 ? 1.0 : -1.0;
    float a = -1.0 / (sgn + n.z);
    float b = n.x * n.y * a;
    t1 = vec3(1.0 + sgn * n.x * n.x * a, sgn * b, -sgn * n.x);
    t2 = vec3(b, sgn + n.y * n.y * a, -n.y);
}

// A tap lies on the centre's surface: inside, not background, within
// CAO_EDGE_REL_DEPTH of the centre depth.
bool cao_same_surface(ivec2 q, float dc, out float dq)
{
    dq = 0.0;
    if (!cao_in_image(q))
        return false;
    dq = cao_depth(q);
    return !cao_is_background(dq) && abs(dq - dc) <= CAO_EDGE_REL_DEPTH * dc;
}

// One screen axis: position and normal differences between taps on the
// centre's surface. central: P+ - P- if both qualify, else one-sided toward
// the one that does (fit). !central: forward P+ - Pc, else backward Pc - P-
// (div; the backward tap is read only when needed).
bool cao_axis_difference(ivec2 p, ivec2 s, float dc, vec3 pc, vec3 nc,
                         bool central, out vec3 dp, out vec3 dn)
{
    float dplus, dminus = 0.0;
    bool ok_plus = cao_same_surface(p + s, dc, dplus);
    bool ok_minus = false;
    if (central || !ok_plus)
        ok_minus = cao_same_surface(p - s, dc, dminus);
    vec3 p_hi = pc, n_hi = nc, p_lo = pc, n_lo = nc;
    if (ok_plus) {
        p_hi = cao_view_pos_at(p + s, dplus);
        n_hi = cao_normal(p + s);
    }
    if (ok_minus) {
        p_lo = cao_view_pos_at(p - s, dminus);
        n_lo = cao_normal(p - s);
    }
    dp = p_hi - p_lo;
    dn = n_hi - n_lo;
    return ok_plus || ok_minus;
}

// Tangent-plane components: unit direction e and length of dP, and dN as g.
bool cao_to_tangent(vec3 dp, vec3 dn, vec3 t1, vec3 t2, out vec2 e,
                    out float len, out vec2 g)
{
    float px = dot(dp, t1), py = dot(dp, t2);
    len = sqrt(px * px + py * py);
    e = vec2(0.0);
    g = vec2(0.0);
    if (!(len >= CAO_TANGENT_MIN && len <= CAO_TANGENT_MAX))
        return false;
    e = vec2(px / len, py / len);
    g = vec2(dot(dn, t1), dot(dn, t2));
    return true;
}

// (M + lambda diag(1,2,1)) s = r, M = [[m00,m01,0],[m01,m11,m12],[0,m12,m22]],
// by the explicit inverse. The penalty lambda |S|_F^2 = lambda (a^2 + 2b^2 +
// c^2) is frame-invariant, so with one usable axis the curvature across it
// is 0 (flat) in any frame - lambda I made false concavities on silhouettes.
// lambda > 0 keeps it positive definite.
vec3 cao_solve_fit_system(float m00, float m01, float m11, float m12, float m22,
                          vec3 r)
{
    float lambda = CAO_FIT_REG * (m00 + m11 + m22) + CAO_FIT_REG_FLOOR;
    m00 += lambda;
    m11 += 2.0 * lambda;
    m22 += lambda;
    float c00 = m11 * m22 - m12 * m12;
    float c01 = -(m01 * m22);
    float c02 = m01 * m12;
    float c11 = m00 * m22;
    float c12 = -(m00 * m12);
    float c22 = m00 * m11 - m01 * m01;
    float det = m00 * c00 + m01 * c01;
    return vec3(c00 * r.x + c01 * r.y + c02 * r.z,
                c01 * r.x + c11 * r.y + c12 * r.z,
                c02 * r.x + c12 * r.y + c22 * r.z) /
           det;
}

// Least-squares shape operator S = [[a,b],[b,c]], dN = -S dP in the tangent
// frame. Each axis gives S e = -g / |dP| (unit direction e), so the fit is
// independent of footprint and foreshortening; g is scaled by h = the
// shortest |dP| and the eigenvalues divided by h, so no square overflows.
// The fit from the two screen axes' differences (dp, dn per axis, have:
// the axis has a usable difference).
cao_curv cao_curvature_fit_axes(vec3 nc, bool have0, vec3 dp0, vec3 dn0,
                                bool have1, vec3 dp1, vec3 dn1)
{
    vec3 t1, t2;
    cao_tangent_frame(nc, t1, t2);
    vec2 e[2], g[2];
    float len[2];
    bool have[2];
    for (int i = 0; i < 2; ++i) {
        e[i] = vec2(0.0);
        g[i] = vec2(0.0);
        len[i] = 1.0;
        have[i] = (i == 0 ? have0 : have1) &&
                  cao_to_tangent(i == 0 ? dp0 : dp1, i == 0 ? dn0 : dn1, t1, t2,
                                 e[i], len[i], g[i]);
    }
    if (!have[0] && !have[1])
        return cao_curv_flat();
    float h =
        have[0] && have[1] ? min(len[0], len[1]) : (have[0] ? len[0] : len[1]);

    float m00 = 0.0, m01 = 0.0, m11 = 0.0, m12 = 0.0, m22 = 0.0;
    vec3 r = vec3(0.0);
    for (int i = 0; i < 2; ++i) {
        if (!have[i])
            continue;
        float ex = e[i].x, ey = e[i].y;
        float w = h / len[i];
        float gx = g[i].x * w, gy = g[i].y * w;
        // rows [ex, ey, 0] . (a,b,c) = -gx and [0, ex, ey] . (a,b,c) = -gy
        m00 += ex * ex;
        m01 += ex * ey;
        m11 += ey * ey + ex * ex;
        m12 += ex * ey;
        m22 += ey * ey;
        r.x -= ex * gx;
        r.y -= ey * gx + ex * gy;
        r.z -= ey * gy;
    }
    vec3 abc = cao_solve_fit_system(m00, m01, m11, m12, m22, r);
    float mean = 0.5 * (abc.x + abc.z);
    float half_diff = 0.5 * (abc.x - abc.z);
    float radius = sqrt(half_diff * half_diff + abc.y * abc.y);
    return cao_curv((mean + radius) / h, (mean - radius) / h, true);
}

cao_curv cao_curvature_fit(ivec2 p, float dc, int step)
{
    vec3 pc = cao_view_pos_at(p, dc);
    vec3 nc = cao_normal(p);
    vec3 dp0, dn0, dp1, dn1;
    bool have0 =
        cao_axis_difference(p, ivec2(step, 0), dc, pc, nc, true, dp0, dn0);
    bool have1 =
        cao_axis_difference(p, ivec2(0, step), dc, pc, nc, true, dp1, dn1);
    return cao_curvature_fit_axes(nc, have0, dp0, dn0, have1, dp1, dn1);
}

// Mean curvature from the normal curvature -(dN . dPt)/|dPt|^2 along each
// available screen axis (forward difference, backward as fallback).
cao_curv cao_curvature_div(ivec2 p, float dc, int step)
{
    vec3 pc = cao_view_pos_at(p, dc);
    vec3 nc = cao_normal(p);
    vec3 t1, t2;
    cao_tangent_frame(nc, t1, t2);

    float sum = 0.0;
    int count = 0;
    for (int i = 0; i < 2; ++i) {
        vec3 dp, dn;
        vec2 e, g;
        float len;
        ivec2 s = i == 0 ? ivec2(step, 0) : ivec2(0, step);
        if (cao_axis_difference(p, s, dc, pc, nc, false, dp, dn) &&
            cao_to_tangent(dp, dn, t1, t2, e, len, g)) {
            sum -= (g.x * e.x + g.y * e.y) / len;
            count += 1;
        }
    }
    if (count == 0)
        return cao_curv_flat();
    float mean = sum / float(count);
    return cao_curv(mean, mean, true);
}

// Curvature at a non-background pixel p of depth d.
cao_curv cao_curvature_at(ivec2 p, float d)
{
#ifdef CAO_SOURCE_TEXTURE
    // The caller's values, ordered; a NaN (nothing rasterised there) is flat.
    vec2 k = texelFetch(u_curvature, p, 0).rg;
    if (isnan(k.x) || isnan(k.y))
        return cao_curv_flat();
    return cao_curv(max(k.x, k.y), min(k.x, k.y), true);
#else
    int step = cao_tap_step(d);
#if CAO_ESTIMATOR == 2
    return cao_curvature_div(p, d, step);
#else
    return cao_curvature_fit(p, d, step);
#endif
#endif
}

// ---- occlusion models (docs/DESIGN.md 2) ----------------------------------

// R or T_h as used: NaN, negative, zero -> 0.
float cao_sanitize_length(float v)
{
    return v > 0.0 ? v : 0.0;
}

// s*kappa with 0*Inf (NaN) taken as 0, magnitude clamped.
float cao_scaled_curvature(float k, float s)
{
    float v = k * s;
    if (isnan(v))
        return 0.0;
    return clamp(v, -CAO_SLICE_LIMIT, CAO_SLICE_LIMIT);
}

// t - sin t without cancellation: Taylor series below 0.5, direct above.
float cao_t_minus_sin(float t)
{
    if (t < 0.5) {
        float t2 = t * t;
        return t * t2 *
               (1.0 / 6.0 - t2 * (1.0 / 120.0 -
                                  t2 * (1.0 / 5040.0 - t2 * (1.0 / 362880.0))));
    }
    return t - sin(t);
}

// int_0^t (1 - cos v)^2 dv = 3t/2 - 2 sin t + sin(2t)/4, by its Taylor series
// below 0.5 where the closed form cancels to zero at order t^3.
float cao_one_minus_cos_sq_integral(float t)
{
    if (t < 0.5) {
        float t2 = t * t;
        return t2 * t2 * t *
               (1.0 / 20.0 -
                t2 * (1.0 / 168.0 -
                      t2 * (1.0 / 2880.0 - t2 * (17.0 / 1330560.0))));
    }
    return 1.5 * t - 2.0 * sin(t) + 0.25 * sin(2.0 * t);
}

// (1/pi) int_0^pi f(x(u)) du, x(u) = m + d cos u, f = clamp(x,0,1) (power
// 1, cap) or its square (power 2, ball), exactly: x >= 1 on [0,u_a], closed
// form on [u_a,u_b], 0 beyond. x1, x2: the extreme slices s*k1, s*k2.
// On [u_a,u_b] the integrand is written about its far end, x = x_b + d w,
// x_b = x(u_b) in [0,1], w = cos u - cos u_b = -c_b (1 - cos v) + s_b sin v,
// v = u_b - u in [0,D], D = u_b - u_a:
//   int x   = x_b D + d J1,                   J1 = s_b (1 - cos D) - c_b (D -
//   sin D) int x^2 = x_b^2 D + 2 x_b d J1 + d^2 J2,  J2 = c_b^2 int(1-cos v)^2
//                                               - c_b s_b (1-cos D)^2 + s_b^2
//                                               (2D - sin 2D)/4
// - the textbook antiderivatives without their cancellation (error ~ eps d^2).
float cao_slice_average(float x1, float x2, int power)
{
    float hi = max(x1, x2), lo = min(x1, x2);
    float m = 0.5 * hi + 0.5 * lo;
    float d = 0.5 * hi - 0.5 * lo;
    if (d <= CAO_SLICE_ISOTROPIC_EPS) {
        float f = clamp(m, 0.0, 1.0);
        return power == 2 ? f * f : f;
    }
    float ca = clamp((1.0 - m) / d, -1.0, 1.0);
    float cb = clamp(-m / d, -1.0, 1.0);
    float ua = acos(ca), ub = acos(cb);
    float sb = sqrt(max(1.0 - cb * cb, 0.0));
    float du = max(ub - ua, 0.0);
    float xb =
        clamp(lo, 0.0, 1.0); // x(u_b): 0 where x crosses 0, else x(pi) = lo
    float half_sin = sin(0.5 * du);
    float one_minus_cos = 2.0 * half_sin * half_sin;
    float j1 = sb * one_minus_cos - cb * cao_t_minus_sin(du);
    float integral;
    if (power == 2) {
        float j2 = cb * cb * cao_one_minus_cos_sq_integral(du) -
                   cb * sb * one_minus_cos * one_minus_cos +
                   0.25 * sb * sb * cao_t_minus_sin(2.0 * du);
        integral = xb * xb * du + 2.0 * xb * d * j1 + d * d * j2;
    } else {
        integral = xb * du + d * j1;
    }
    // 0 <= f <= 1 on [u_a,u_b]
    integral = clamp(integral, 0.0, du);
    return clamp((ua + integral) / CAO_PI_F, 0.0, 1.0);
}

float cao_occlusion_ball_1d(float k, float radius)
{
    float f = clamp(cao_scaled_curvature(k, 0.5 * cao_sanitize_length(radius)),
                    0.0, 1.0);
    return f * f;
}

float cao_occlusion_cap_1d(float k, float t_h)
{
    return clamp(cao_scaled_curvature(k, 0.5 * cao_sanitize_length(t_h)), 0.0,
                 1.0);
}

// Ball: rays of length R against the osculating sphere of every normal
// slice, (kappa R / 2)^2 per slice, averaged over slices.
float cao_occlusion_ball(float k1, float k2, float radius)
{
    if (isnan(k1) || isnan(k2))
        return 0.0;
    float s = 0.5 * cao_sanitize_length(radius);
    return cao_slice_average(cao_scaled_curvature(k1, s),
                             cao_scaled_curvature(k2, s), 2);
}

// Cap: the paper's cut sphere, solved exactly: kappa T_h / 2 per slice.
float cao_occlusion_cap(float k1, float k2, float t_h)
{
    if (isnan(k1) || isnan(k2))
        return 0.0;
    float s = 0.5 * cao_sanitize_length(t_h);
    return cao_slice_average(cao_scaled_curvature(k1, s),
                             cao_scaled_curvature(k2, s), 1);
}

// Paper, eq. (2) with a = T_h and r = 1/kappa, x = kappa T_h:
//   (r - a)/r = 1 - x, sin(arccos(1 - x)) = sqrt(x (2 - x)),
//   theta = arctan(sqrt(x (2 - x)) / x); cos^2 theta = x / 2, so
//   theta = arccos(sqrt(x / 2)) - the same angle without atan's 0/0 at x = 0.
// eq. (5): L = kappa (pi - (theta + sin(2 theta)/2)) / 4.
// Departures: x clamped to [0,2] (eq. 2's arccos domain, r >= T_h/2); L
// clamped to 1 (it reaches pi/2 at x = 2). The leading kappa makes L depend
// on the unit of length - kept as printed. kappa <= 0 or NaN -> 0.
float cao_occlusion_paper(float k1, float k2, float t_h)
{
    float kappa = k1 > k2 ? k1 : k2;
    if (!(kappa > 0.0) || isnan(k1) || isnan(k2))
        return 0.0;
    float x = kappa * cao_sanitize_length(t_h);
    if (isnan(x))
        x = 0.0;
    x = min(x, 2.0);
    float cos_theta = sqrt(0.5 * x);
    float sin_theta = sqrt(max(1.0 - 0.5 * x, 0.0));
    float theta = acos(cos_theta);
    float l = kappa * (CAO_PI_F - (theta + sin_theta * cos_theta)) * 0.25;
    return min(l, 1.0);
}
