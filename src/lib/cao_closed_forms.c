/* cao_closed_forms.c - occlusion closed forms beyond the slice average:
 * the wedge (a crease at distance s) and the two-curvature quadric family
 * k1 x^2 + k2 y^2 + k1 z^2 - 2z = 0 with its lookup table (curvao_math.h,
 * docs/DESIGN.md section 2).
 *
 * What it does: cao_occlusion_wedge in float arithmetic (portable to GLSL as
 * written); cao_occlusion_quadric exactly in the zenith angle for each
 * azimuth and by a fixed midpoint rule over the azimuth, in double
 * (deterministic: no randomness, no data-dependent node count); the table
 * and its GL_LINEAR-equivalent lookup.
 * What it does not: no GL, no allocation, no I/O.
 *
 * Wedge derivation (pixel frame: z = normal, x toward the edge at x = s,
 * gamma = pi - beta). The second face is the half-plane through the edge
 * with direction (cos gamma, 0, sin gamma) and inward normal
 * n2 = (-sin gamma, 0, cos gamma). A ray lambda*d meets its plane at
 * lambda = s sin gamma / (sin gamma d_x - cos gamma d_z), on the face (not
 * its continuation below the floor) whenever d_z > 0, so d is blocked iff
 * sin gamma d_x - cos gamma d_z >= c sin gamma. Projecting the cosine-
 * weighted hemisphere onto the unit disk (Malley) makes the measure the
 * area / pi of {(x, y): x^2 + y^2 <= 1, sin gamma x - cos gamma z >= c sin
 * gamma} with z = sqrt(1 - x^2 - y^2); the boundary z = (sin gamma / cos
 * gamma)(x - c) is the ellipse (x - c sin^2 gamma)^2 / (cos^2 gamma q^2) +
 * y^2 / q^2 = 1, q^2 = 1 - c^2 sin^2 gamma, inside the disk. The region is
 * the disk segment x >= c minus (obtuse, cos gamma > 0) or plus (acute) the
 * part of the ellipse beyond x = c, whose area is |cos gamma| q^2 S(v) with
 * v = c cos gamma / q the cut in the ellipse's normalised coordinate. The
 * segment area is S(min(c, 1)); together [S(min(c,1)) - cos gamma q^2
 * S(v)] / pi for both signs. tests/test_closed_forms.c checks it against an
 * independent geometric Monte Carlo and docs/DESIGN.md's table.
 */
#include "curvao_math.h"

#include <float.h>
#include <math.h>

#define CF_PI_F 3.14159265358979323846f
#define CF_PI_D 3.14159265358979323846

/* Nodes of the azimuth midpoint rule on [0, pi/2] (the integrand is even
 * and pi-periodic in phi). */
#ifndef QUADRIC_PHI_NODES
#define QUADRIC_PHI_NODES 256
#endif
/* |kR| beyond this is taken as this (the occlusion has long saturated). */
#define QUADRIC_K_MAX 1e6

static float clamp01f(float v)
{
    return v < 0.0f ? 0.0f : (v > 1.0f ? 1.0f : v);
}

/* ---- wedge -------------------------------------------------------------- */

/* Twice the area of the unit-disk segment beyond the chord x = u:
 * acos u - u sqrt(1 - u^2); pi for u <= -1, 0 for u >= 1. */
static float seg_s(float u)
{
    if (u <= -1.0f)
        return CF_PI_F;
    if (u >= 1.0f)
        return 0.0f;
    return acosf(u) - u * sqrtf(fmaxf(0.0f, 1.0f - u * u));
}

float cao_occlusion_wedge(float c, float beta)
{
    if (isnan(c) || isnan(beta))
        return 0.0f;
    c = fminf(fmaxf(c, 0.0f), FLT_MAX); /* +Inf -> FLT_MAX, negative -> 0 */
    beta = fminf(fmaxf(beta, 0.0f), CF_PI_F);
    /* sin gamma = sin beta, cos gamma = -cos beta */
    float sg = fmaxf(sinf(beta), 0.0f), cg = -cosf(beta);
    float cs = c * sg;
    float q2 = 1.0f - cs * cs;
    if (!(q2 > 0.0f))
        return 0.0f; /* the far face is out of reach */
    float q = sqrtf(q2);
    float v = c * cg / q;
    float occ = (seg_s(fminf(c, 1.0f)) - cg * q2 * seg_s(v)) / CF_PI_F;
    return clamp01f(occ);
}

/* ---- two-curvature quadric ----------------------------------------------- */

/* Share of mu = t^2 in [0, 1] (t = cos theta) where
 * A t^2 - 2 t + a >= 0, A = K1 - a >= 0: a ray at zenith cosine t and an
 * azimuth of normal curvature a (times R) is blocked. */
static double blocked_mu(double K1, double a)
{
    double A = K1 - a;
    if (A < 0.0)
        A = 0.0;
    double D = 1.0 - A * a;
    if (D <= 0.0)
        return 1.0; /* the parabola never drops below 0 */
    double sd = sqrt(D);
    double tm = a / (1.0 + sd); /* smaller root, stable also for A -> 0 */
    double lo = tm <= 0.0 ? 0.0 : (tm >= 1.0 ? 1.0 : tm);
    double m = lo * lo;
    if (A > 0.0) {
        double tp = (1.0 + sd) / A; /* larger root, > 0 */
        if (tp < 1.0)
            m += 1.0 - tp * tp;
    }
    return m > 1.0 ? 1.0 : m;
}

static double sanitize_k(float k)
{
    if (isnan(k))
        return 0.0;
    double d = (double)k;
    return d > QUADRIC_K_MAX ? QUADRIC_K_MAX
                             : (d < -QUADRIC_K_MAX ? -QUADRIC_K_MAX : d);
}

float cao_occlusion_quadric(float k1R, float k2R)
{
    double K1 = sanitize_k(k1R), K2 = sanitize_k(k2R);
    if (K2 > K1) {
        double t = K1;
        K1 = K2;
        K2 = t;
    }
    if (K1 <= 0.0)
        return 0.0f; /* convex or flat in every direction */
    if (K1 == K2) {  /* sphere: blocked iff t <= K/2 */
        double h = K1 / 2.0;
        return (float)(h >= 1.0 ? 1.0 : h * h);
    }
    const int n = QUADRIC_PHI_NODES;
    const double h = 0.5 * CF_PI_D / n;
    double sum = 0.0;
    for (int k = 0; k < n; k++) {
        double phi = (k + 0.5) * h, c = cos(phi);
        double c2 = c * c, s2 = 1.0 - c2;
        sum += blocked_mu(K1, K1 * c2 + K2 * s2);
    }
    return clamp01f((float)(sum / n));
}

/* ---- lookup table ----------------------------------------------------------
 */

/* The table coordinate of kR (curvao_math.h): u = (2/pi) atan((kR - c)/w). */
static float table_u(float k)
{
    if (isnan(k))
        return (2.0f / CF_PI_F) *
               atanf(-CAO_QUADRIC_TABLE_CENTRE / CAO_QUADRIC_TABLE_WIDTH);
    return (2.0f / CF_PI_F) *
           atanf((k - CAO_QUADRIC_TABLE_CENTRE) / CAO_QUADRIC_TABLE_WIDTH);
}

/* kR at texel centre i of n. */
static float table_k(int i, int n)
{
    float u = 2.0f * ((float)i + 0.5f) / (float)n - 1.0f;
    return CAO_QUADRIC_TABLE_CENTRE +
           CAO_QUADRIC_TABLE_WIDTH * tanf(0.5f * CF_PI_F * u);
}

void cao_quadric_table(int n, float *out)
{
    if (!out || n < 2)
        return;
    for (int j = 0; j < n; j++) {
        float k2 = table_k(j, n);
        for (int i = 0; i < n; i++)
            out[(size_t)j * (size_t)n + (size_t)i] =
                i < j ? out[(size_t)i * (size_t)n + (size_t)j] /* symmetric */
                      : cao_occlusion_quadric(table_k(i, n), k2);
    }
}

/* One axis of a GL_LINEAR, GL_CLAMP_TO_EDGE fetch: texels i0, i1, weight f
 * of i1. */
static void texel_axis(float u, int n, int *i0, int *i1, float *f)
{
    float x = (0.5f * u + 0.5f) * (float)n - 0.5f; /* u in [-1, 1] */
    float x0 = floorf(x);
    *f = x - x0;
    int a = (int)x0; /* |x| <= n: no overflow */
    *i0 = a < 0 ? 0 : (a > n - 1 ? n - 1 : a);
    *i1 = a + 1 < 0 ? 0 : (a + 1 > n - 1 ? n - 1 : a + 1);
}

float cao_quadric_table_lookup(const float *table, int n, float k1R, float k2R)
{
    if (!table || n < 1)
        return 0.0f;
    int x0, x1, y0, y1;
    float fx, fy;
    texel_axis(table_u(k1R), n, &x0, &x1, &fx);
    texel_axis(table_u(k2R), n, &y0, &y1, &fy);
    const float *r0 = table + (size_t)y0 * (size_t)n;
    const float *r1 = table + (size_t)y1 * (size_t)n;
    float a = r0[x0] + fx * (r0[x1] - r0[x0]);
    float b = r1[x0] + fx * (r1[x1] - r1[x0]);
    float v = a + fy * (b - a);
    return isnan(v) ? 0.0f : clamp01f(v);
}
