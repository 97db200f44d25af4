/* test_math.c - cmocka tests of the CPU curvature/occlusion oracle
 * (src/curvao_math.c).
 *
 * Ground truth comes from closed forms and brute force, never from the code
 * under test: the occlusion models against docs/DESIGN.md section 2's formulas and
 * table and against numerical slice averaging in double; the curvature
 * estimators against analytic principal curvatures of G-buffers ray-cast here
 * in double and stored as fp32 (sphere outside and inside, plane, cylinder,
 * torus; two distances, two resolutions); robustness on a grid of extreme
 * inputs and on corrupted G-buffers.
 * Not tested here: the GLSL (the GPU comparison test does that against this
 * oracle).
 */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <cmocka.h>
#include <stdint.h>

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "curvao_math.h"

#define PI_D 3.14159265358979323846

/* ---- small helpers ------------------------------------------------- */

static int finite_unit(float v)
{
    return isfinite(v) && v >= 0.0f && v <= 1.0f;
}

/* Deterministic uniform [0,1) (xorshift64*), so failures reproduce. */
static uint64_t rng_state = 0x9e3779b97f4a7c15ull;
static double rng_uniform(void)
{
    rng_state ^= rng_state >> 12;
    rng_state ^= rng_state << 25;
    rng_state ^= rng_state >> 27;
    return (double)((rng_state * 2685821657736338717ull) >> 11) /
           9007199254740992.0;
}
static double rng_range(double lo, double hi)
{
    return lo + (hi - lo) * rng_uniform();
}

/* ---- occlusion models: closed forms ------------------------------- */

static double clamp01_d(double v)
{
    return v < 0.0 ? 0.0 : (v > 1.0 ? 1.0 : v);
}

/* (1/2pi) int f(s * kappa(phi)) dphi, Euler kappa(phi) = k1 cos^2 + k2 sin^2,
   by the midpoint rule in double. power 1: cap, 2: ball. */
static double brute_slice_average(double k1, double k2, double s, int power)
{
    const int n = 100000;
    double sum = 0.0;
    for (int i = 0; i < n; ++i) {
        double phi = (i + 0.5) * 2.0 * PI_D / n;
        double c = cos(phi), sn = sin(phi);
        double f = clamp01_d(s * (k1 * c * c + k2 * sn * sn));
        sum += power == 2 ? f * f : f;
    }
    return sum / n;
}

static void test_models_vs_brute_force(void **state)
{
    (void)state;
    const double scales[] = {0.25, 1.0, 2.0}; /* s = R/2 or T_h/2 */
    /* |s k| <= 3, 30, 3000: the textbook antiderivatives lose ~eps d^2 */
    const double spans[3] = {3.0, 30.0, 3000.0};
    double worst_cap[3] = {0.0, 0.0, 0.0}, worst_ball[3] = {0.0, 0.0, 0.0};
    for (int i = 0; i < 270; ++i) {
        int wide = (i / 3) % 3;
        double s = scales[i % 3];
        double span = spans[wide] / s;
        double k1 = rng_range(-span, span), k2 = rng_range(-span, span);
        float fk1 = (float)k1, fk2 = (float)k2;
        double cap = cao_occlusion_cap(fk1, fk2, (float)(2.0 * s));
        double ball = cao_occlusion_ball(fk1, fk2, (float)(2.0 * s));
        double ecap = fabs(cap - brute_slice_average(fk1, fk2, s, 1));
        double eball = fabs(ball - brute_slice_average(fk1, fk2, s, 2));
        worst_cap[wide] = fmax(worst_cap[wide], ecap);
        worst_ball[wide] = fmax(worst_ball[wide], eball);
        /* argument order must not matter */
        assert_true(cao_occlusion_cap(fk2, fk1, (float)(2.0 * s)) ==
                    (float)cap);
        assert_true(cao_occlusion_ball(fk2, fk1, (float)(2.0 * s)) ==
                    (float)ball);
    }
    for (int r = 0; r < 3; ++r) {
        printf("  slice closed form vs brute force, |sk| <= %4.0f: max |err| "
               "cap %.2e ball %.2e\n",
               spans[r], worst_cap[r], worst_ball[r]);
        /* at |sk| ~ 3000 the 0..1 transition spans ~5 samples: the brute
           force's own error is ~2e-6 there (~1e-7 with 10x the samples) */
        double tol = r < 2 ? 1e-6 : 4e-6;
        assert_true(worst_cap[r] < tol && worst_ball[r] < tol);
    }
}

static void test_models_unclamped_closed_forms(void **state)
{
    (void)state;
    for (int i = 0; i < 1000; ++i) {
        double len = rng_range(0.01, 5.0); /* R = T_h */
        double s = len / 2.0;
        double k1 = rng_range(0.0, 1.0) / s, k2 = rng_range(0.0, 1.0) / s;
        float fk1 = (float)k1, fk2 = (float)k2;
        double h = 0.5 * (fk1 + fk2);
        double cap = (double)len * h / 2.0;
        double ball =
            s * s * (3.0 * fk1 * fk1 + 2.0 * fk1 * fk2 + 3.0 * fk2 * fk2) / 8.0;
        assert_true(fabs(cao_occlusion_cap(fk1, fk2, (float)len) - cap) < 3e-6);
        assert_true(fabs(cao_occlusion_ball(fk1, fk2, (float)len) - ball) <
                    3e-6);
    }
    /* docs/DESIGN.md 2: concave cylinder, R kappa = 2: the slice approximation gives
       3/8 = 0.375 */
    assert_float_equal(cao_occlusion_ball(2.0f, 0.0f, 1.0f), 0.375f, 1e-6f);
    /* isotropic = one slice */
    assert_float_equal(cao_occlusion_ball(0.8f, 0.8f, 1.5f),
                       cao_occlusion_ball_1d(0.8f, 1.5f), 1e-7f);
    assert_float_equal(cao_occlusion_cap(0.8f, 0.8f, 1.5f),
                       cao_occlusion_cap_1d(0.8f, 1.5f), 1e-7f);
}

/* docs/DESIGN.md section 2 table, T_h = R = 1. */
static void test_models_design_table(void **state)
{
    (void)state;
    const float kt[] = {0.1f, 0.5f, 1.0f, 1.5f, 2.0f};
    /* docs/DESIGN.md rounds eq. (5) at kappa T_h = 0.1 (0.03946) to 0.040, hence
       the 6e-4 tolerance; test_paper_matches_printed_equations is tighter */
    const float paper[] = {0.040f, 0.208f, 0.464f, 0.819f,
                           1.0f /* 1.571 clamped */};
    const float cap[] = {0.050f, 0.250f, 0.500f, 0.750f, 1.000f};
    const float ball[] = {0.0025f, 0.0625f, 0.250f, 0.5625f, 1.000f};
    for (int i = 0; i < 5; ++i) {
        assert_float_equal(cao_occlusion_paper(kt[i], kt[i], 1.0f), paper[i],
                           6e-4f);
        assert_float_equal(cao_occlusion_cap(kt[i], kt[i], 1.0f), cap[i],
                           1e-6f);
        assert_float_equal(cao_occlusion_cap_1d(kt[i], 1.0f), cap[i], 1e-6f);
        assert_float_equal(cao_occlusion_ball(kt[i], kt[i], 1.0f), ball[i],
                           1e-6f);
        assert_float_equal(cao_occlusion_ball_1d(kt[i], 1.0f), ball[i], 1e-6f);
    }
    /* The leading kappa of eq. (5) scales with units: kappa/10, T_h*10 gives
       L/10, so the value before the clamp (pi/2 at kappa T_h = 2) shows. */
    assert_float_equal(cao_occlusion_paper(0.2f, 0.2f, 10.0f),
                       (float)(PI_D / 20.0), 1e-5f);
    assert_float_equal(cao_occlusion_paper(0.15f, 0.15f, 10.0f), 0.0819f,
                       5e-5f);
    /* beyond eq. (2)'s domain (kappa T_h > 2): clamped, finite */
    assert_float_equal(cao_occlusion_paper(3.0f, 3.0f, 1.0f), 1.0f, 0.0f);
    /* the paper uses the largest principal curvature */
    assert_float_equal(cao_occlusion_paper(0.5f, -4.0f, 1.0f),
                       cao_occlusion_paper(0.5f, 0.5f, 1.0f), 0.0f);
}

/* The paper's eq. (2) and (5) evaluated literally in double, r = 1/kappa,
   a = T_h, inside eq. (2)'s domain (0 < kappa T_h <= 2), before any clamp. */
static double paper_literal(double kappa, double t_h)
{
    double r = 1.0 / kappa, a = t_h;
    double theta = atan(r * sin(acos((r - a) / r)) / t_h);
    return kappa * (PI_D - (theta + 0.5 * sin(2.0 * theta))) / 4.0;
}

/* eq. (2) and (5) evaluated literally against the rewritten form in the
   oracle. */
static void test_paper_matches_printed_equations(void **state)
{
    (void)state;
    for (int i = 0; i < 500; ++i) {
        double t_h = rng_range(0.05, 4.0);
        double kappa = rng_range(1e-3, 2.0) / t_h; /* inside eq. (2)'s domain */
        double l = paper_literal(kappa, t_h);
        double got =
            cao_occlusion_paper((float)kappa, (float)kappa, (float)t_h);
        assert_true(fabs(got - fmin(l, 1.0)) < 2e-5 * fmax(1.0, l));
    }
}

/* Every model finite in [0,1] on a grid of extreme inputs, monotone
   non-decreasing in each curvature, and 0 where every slice is convex. */
static void test_models_stability_grid(void **state)
{
    (void)state;
    const float inf = INFINITY;
    /* ascending, NaN handled separately */
    const float ks[] = {-inf,   -1e8f, -1.0f, -1e-8f, -1e-30f, 0.0f,
                        1e-30f, 1e-8f, 1.0f,  1e8f,   inf};
    const int nk = (int)(sizeof ks / sizeof ks[0]);
    const float lens[] = {0.0f, 1e-30f, 1.0f, 1e30f, inf, -1.0f, NAN};
    const float tol = 1e-6f;
    for (int li = 0; li < (int)(sizeof lens / sizeof lens[0]); ++li) {
        float len = lens[li];
        assert_true(finite_unit(cao_occlusion_ball_1d(NAN, len)));
        assert_true(finite_unit(cao_occlusion_cap_1d(NAN, len)));
        assert_float_equal(cao_occlusion_paper(NAN, NAN, len), 0.0f, 0.0f);
        for (int i = 0; i < nk; ++i) {
            assert_true(finite_unit(cao_occlusion_ball(ks[i], NAN, len)));
            assert_true(finite_unit(cao_occlusion_cap(NAN, ks[i], len)));
            assert_true(finite_unit(cao_occlusion_paper(ks[i], NAN, len)));
            float b1 = cao_occlusion_ball_1d(ks[i], len),
                  c1 = cao_occlusion_cap_1d(ks[i], len);
            float p1 = cao_occlusion_paper(ks[i], ks[i], len);
            assert_true(finite_unit(b1) && finite_unit(c1) && finite_unit(p1));
            if (ks[i] <= 0.0f)
                assert_true(b1 == 0.0f && c1 == 0.0f && p1 == 0.0f);
            if (i + 1 < nk) {
                assert_true(cao_occlusion_ball_1d(ks[i + 1], len) >= b1);
                assert_true(cao_occlusion_cap_1d(ks[i + 1], len) >= c1);
                assert_true(cao_occlusion_paper(ks[i + 1], ks[i + 1], len) >=
                            p1);
            }
            for (int j = 0; j < nk; ++j) {
                float b = cao_occlusion_ball(ks[i], ks[j], len);
                float c = cao_occlusion_cap(ks[i], ks[j], len);
                float p = cao_occlusion_paper(ks[i], ks[j], len);
                assert_true(finite_unit(b) && finite_unit(c) && finite_unit(p));
                if (ks[i] <= 0.0f && ks[j] <= 0.0f)
                    assert_true(b == 0.0f && c == 0.0f && p == 0.0f);
                if (i + 1 < nk) {
                    assert_true(cao_occlusion_ball(ks[i + 1], ks[j], len) >=
                                b - tol);
                    assert_true(cao_occlusion_cap(ks[i + 1], ks[j], len) >=
                                c - tol);
                    assert_true(cao_occlusion_paper(ks[i + 1], ks[j], len) >=
                                p);
                }
                if (j + 1 < nk) {
                    assert_true(cao_occlusion_ball(ks[i], ks[j + 1], len) >=
                                b - tol);
                    assert_true(cao_occlusion_cap(ks[i], ks[j + 1], len) >=
                                c - tol);
                }
            }
        }
    }
    /* dense monotonicity on moderate values, where cancellation would show */
    for (int i = 0; i < 2000; ++i) {
        float k2 = (float)rng_range(-20.0, 20.0);
        float k1 = (float)rng_range(-20.0, 20.0);
        float dk = (float)rng_range(0.0, 0.05);
        assert_true(cao_occlusion_ball(k1 + dk, k2, 1.0f) >=
                    cao_occlusion_ball(k1, k2, 1.0f) - tol);
        assert_true(cao_occlusion_cap(k1 + dk, k2, 1.0f) >=
                    cao_occlusion_cap(k1, k2, 1.0f) - tol);
    }
}

/* ---- synthetic G-buffers -------------------------------------------- */

typedef enum shape_kind {
    SPHERE_OUT,
    SPHERE_IN,
    PLANE,
    CYLINDER,
    TORUS,
    SPHERE_ON_PLANE
} shape_kind;

typedef struct shape {
    shape_kind kind;
    double c[3];        /* centre / point on the plane or axis */
    double u[3];        /* plane normal / cylinder or torus axis (unit) */
    double r_big, r;    /* torus major; sphere/cylinder/torus minor radius */
    double plane_depth; /* SPHERE_ON_PLANE: depth of the far plane z = -depth */
} shape;

typedef struct hit {
    double t, n[3], k1, k2; /* t = linear depth (dir.z = -1); k1 >= k2 */
    int id;
} hit;

static double dot3(const double *a, const double *b)
{
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}
static void normalize3(double *a)
{
    double l = sqrt(dot3(a, a));
    a[0] /= l, a[1] /= l, a[2] /= l;
}

static int hit_sphere(const double *cen, double rho, const double *dir,
                      int inside, hit *h)
{
    /* |t dir - c|^2 = rho^2 */
    double a = dot3(dir, dir), b = -2.0 * dot3(dir, cen),
           c = dot3(cen, cen) - rho * rho;
    double disc = b * b - 4.0 * a * c;
    if (disc < 0.0)
        return 0;
    double t =
        inside ? (-b + sqrt(disc)) / (2.0 * a) : (-b - sqrt(disc)) / (2.0 * a);
    if (t <= 0.0)
        return 0;
    double sgn = inside ? -1.0 : 1.0;
    for (int i = 0; i < 3; ++i)
        h->n[i] = sgn * (t * dir[i] - cen[i]) / rho;
    h->t = t;
    h->k1 = h->k2 = inside ? 1.0 / rho : -1.0 / rho;
    return 1;
}

static int hit_plane(const double *p0, const double *n, const double *dir,
                     hit *h)
{
    double dn = dot3(dir, n);
    if (fabs(dn) < 1e-12)
        return 0;
    double t = dot3(p0, n) / dn;
    if (t <= 0.0)
        return 0;
    memcpy(h->n, n, sizeof h->n);
    h->t = t;
    h->k1 = h->k2 = 0.0;
    return 1;
}

static int hit_cylinder(const shape *s, const double *dir, hit *h)
{
    /* q(t) = t dir - c; radial part q - (q.u)u; |radial|^2 = r^2 */
    double dp = dot3(dir, s->u), cp = dot3(s->c, s->u);
    double dr[3], cr[3];
    for (int i = 0; i < 3; ++i) {
        dr[i] = dir[i] - dp * s->u[i];
        cr[i] = -s->c[i] + cp * s->u[i];
    }
    double a = dot3(dr, dr), b = 2.0 * dot3(dr, cr),
           c = dot3(cr, cr) - s->r * s->r;
    double disc = b * b - 4.0 * a * c;
    if (a < 1e-15 || disc < 0.0)
        return 0;
    double t = (-b - sqrt(disc)) / (2.0 * a);
    if (t <= 0.0)
        return 0;
    for (int i = 0; i < 3; ++i)
        h->n[i] = (t * dr[i] + cr[i]) / s->r;
    h->t = t;
    h->k1 = 0.0;
    h->k2 = -1.0 / s->r;
    return 1;
}

/* Torus in a local frame with the axis s->u: exact signed distance, sphere
   traced in double, then refined by bisection on the sign change. */
static double torus_sdf(const shape *s, const double *p, double *rho_axis,
                        double *height)
{
    double q[3] = {p[0] - s->c[0], p[1] - s->c[1], p[2] - s->c[2]};
    double y = dot3(q, s->u);
    double rx[3] = {q[0] - y * s->u[0], q[1] - y * s->u[1], q[2] - y * s->u[2]};
    double rho = sqrt(dot3(rx, rx));
    *rho_axis = rho;
    *height = y;
    return sqrt((rho - s->r_big) * (rho - s->r_big) + y * y) - s->r;
}

static int hit_torus(const shape *s, const double *dir_in, hit *h)
{
    double dir[3] = {dir_in[0], dir_in[1], dir_in[2]};
    double scale = sqrt(dot3(dir, dir));
    normalize3(dir);
    double t = 0.0, rho, y;
    int found = 0;
    for (int i = 0; i < 2000 && t < 1e3; ++i) {
        double p[3] = {t * dir[0], t * dir[1], t * dir[2]};
        double d = torus_sdf(s, p, &rho, &y);
        if (d < 1e-12) {
            found = 1;
            break;
        }
        t += d;
    }
    if (!found)
        return 0;
    double p[3] = {t * dir[0], t * dir[1], t * dir[2]};
    torus_sdf(s, p, &rho, &y);
    double q[3] = {p[0] - s->c[0], p[1] - s->c[1], p[2] - s->c[2]};
    double rx[3] = {q[0] - y * s->u[0], q[1] - y * s->u[1], q[2] - y * s->u[2]};
    double ring[3]; /* the nearest point of the core circle */
    for (int i = 0; i < 3; ++i)
        ring[i] = s->c[i] + rx[i] / rho * s->r_big;
    for (int i = 0; i < 3; ++i)
        h->n[i] = p[i] - ring[i];
    normalize3(h->n);
    double cos_v = (rho - s->r_big) / s->r;
    double k_tube = -1.0 / s->r, k_ring = -cos_v / (s->r_big + s->r * cos_v);
    h->k1 = fmax(k_tube, k_ring);
    h->k2 = fmin(k_tube, k_ring);
    h->t = t / scale; /* back to linear depth along the unnormalised dir */
    return 1;
}

static int cast(const shape *s, const double *dir, hit *h)
{
    h->id = 1;
    switch (s->kind) {
    case SPHERE_OUT: return hit_sphere(s->c, s->r, dir, 0, h);
    case SPHERE_IN: return hit_sphere(s->c, s->r, dir, 1, h);
    case PLANE: return hit_plane(s->c, s->u, dir, h);
    case CYLINDER: return hit_cylinder(s, dir, h);
    case TORUS: return hit_torus(s, dir, h);
    case SPHERE_ON_PLANE: {
        if (hit_sphere(s->c, s->r, dir, 0, h))
            return 1;
        double p0[3] = {0.0, 0.0, -s->plane_depth}, n[3] = {0.0, 0.0, 1.0};
        h->id = 2;
        return hit_plane(p0, n, dir, h);
    }
    }
    return 0;
}

typedef struct gbuf {
    int w, h;
    float *depth, *normal; /* normal: 3 floats per pixel */
    double *k1, *k2;       /* analytic */
    int *id;               /* 0 background */
    float proj[4];
    cao_gbuffer_view view;
} gbuf;

/* Perspective, vertical field of view 60 degrees, optional off-centre shift. */
static gbuf gbuf_render(const shape *s, int w, int h, float shift_x,
                        float shift_y)
{
    gbuf g;
    memset(&g, 0, sizeof g);
    g.w = w;
    g.h = h;
    size_t n = (size_t)w * (size_t)h;
    g.depth = calloc(n, sizeof *g.depth);
    g.normal = calloc(3 * n, sizeof *g.normal);
    g.k1 = calloc(n, sizeof *g.k1);
    g.k2 = calloc(n, sizeof *g.k2);
    g.id = calloc(n, sizeof *g.id);
    assert_non_null(g.depth);
    assert_non_null(g.normal);
    assert_non_null(g.k1);
    assert_non_null(g.k2);
    assert_non_null(g.id);
    double p11 = 1.0 / tan(PI_D / 6.0);
    g.proj[0] = (float)(p11 * h / w);
    g.proj[1] = (float)p11;
    g.proj[2] = shift_x;
    g.proj[3] = shift_y;
    for (int y = 0; y < h; ++y) {
        for (int x = 0; x < w; ++x) {
            /* the same pixel-centre convention as the oracle, in double */
            double nx = (x + 0.5) / w * 2.0 - 1.0,
                   ny = (y + 0.5) / h * 2.0 - 1.0;
            double dir[3] = {(nx + g.proj[2]) / g.proj[0],
                             (ny + g.proj[3]) / g.proj[1], -1.0};
            hit ht;
            size_t i = (size_t)y * (size_t)w + (size_t)x;
            if (!cast(s, dir, &ht))
                continue;
            g.depth[i] = (float)ht.t;
            for (int c = 0; c < 3; ++c)
                g.normal[3 * i + (size_t)c] = (float)ht.n[c];
            g.k1[i] = ht.k1;
            g.k2[i] = ht.k2;
            g.id[i] = ht.id;
        }
    }
    cao_gbuffer_view v = {.depth = g.depth,
                          .normal = g.normal,
                          .normal_stride = 3,
                          .width = w,
                          .height = h,
                          .proj = {g.proj[0], g.proj[1], g.proj[2], g.proj[3]}};
    g.view = v;
    return g;
}

static void gbuf_free(gbuf *g)
{
    free(g->depth);
    free(g->normal);
    free(g->k1);
    free(g->k2);
    free(g->id);
}

/* Pixel is on a silhouette or occluding edge: background, another object,
   or a depth jump of more than 5 % to a 4-neighbour. */
static int is_edge_pixel(const gbuf *g, int x, int y)
{
    size_t i = (size_t)y * (size_t)g->w + (size_t)x;
    if (!g->id[i])
        return 1;
    const int off[4][2] = {{1, 0}, {-1, 0}, {0, 1}, {0, -1}};
    for (int k = 0; k < 4; ++k) {
        int xx = x + off[k][0], yy = y + off[k][1];
        if (xx < 0 || yy < 0 || xx >= g->w || yy >= g->h)
            continue;
        size_t j = (size_t)yy * (size_t)g->w + (size_t)xx;
        if (g->id[j] != g->id[i] ||
            fabs(g->depth[j] - g->depth[i]) > 0.05 * g->depth[i])
            return 1;
    }
    return 0;
}

/* More than `margin` pixels (Chebyshev) from every edge pixel; the image
   border counts as an edge. */
static int away_from_edges(const gbuf *g, int x, int y, int margin)
{
    for (int dy = -margin; dy <= margin; ++dy)
        for (int dx = -margin; dx <= margin; ++dx) {
            int xx = x + dx, yy = y + dy;
            if (xx < 0 || yy < 0 || xx >= g->w || yy >= g->h ||
                is_edge_pixel(g, xx, yy))
                return 0;
        }
    return 1;
}

typedef struct curv_stats {
    int pixels;
    double worst_rel; /* max |err| / max(|k1|,|k2|) over pixels and both k */
    double worst_abs;
} curv_stats;

static curv_stats compare_curvature(const gbuf *g, int estimator, int tap_step)
{
    curv_stats st = {0, 0.0, 0.0};
    int margin = 2 + tap_step;
    for (int y = 0; y < g->h; ++y)
        for (int x = 0; x < g->w; ++x) {
            if (!away_from_edges(g, x, y, margin))
                continue;
            size_t i = (size_t)y * (size_t)g->w + (size_t)x;
            cao_curv k = cao_curvature_at(&g->view, x, y, estimator, tap_step);
            assert_true(k.valid);
            assert_true(k.k1 >= k.k2);
            double t1 = g->k1[i], t2 = g->k2[i];
            if (estimator == CAO_ESTIMATOR_DIV)
                t1 = t2 = 0.5 * (t1 + t2);
            double e = fmax(fabs(k.k1 - t1), fabs(k.k2 - t2));
            double scale = fmax(fabs(t1), fabs(t2));
            st.worst_abs = fmax(st.worst_abs, e);
            if (scale > 0.0)
                st.worst_rel = fmax(st.worst_rel, e / scale);
            st.pixels++;
        }
    return st;
}

static void check_shape(const char *name, const shape *s, int estimator,
                        int tap_step, float sx, float sy)
{
    const int sizes[2] = {96, 200};
    for (int r = 0; r < 2; ++r) {
        gbuf g = gbuf_render(s, sizes[r], sizes[r] * 3 / 4, sx, sy);
        curv_stats st = compare_curvature(&g, estimator, tap_step);
        printf("  %-10s %s tap %d %3dx%-3d: %5d px, max err %.3f %% of "
               "|kappa|max (abs %.2e)\n",
               name, estimator == CAO_ESTIMATOR_DIV ? "div" : "fit", tap_step,
               g.w, g.h, st.pixels, 100.0 * st.worst_rel, st.worst_abs);
        assert_true(st.pixels >
                    g.w * g.h / 20); /* a real part of the image was checked */
        if (s->kind == PLANE)
            assert_true(st.worst_abs < 1e-6);
        else
            assert_true(st.worst_rel < 0.02);
        gbuf_free(&g);
    }
}

static void test_curvature_sphere_outside(void **state)
{
    (void)state;
    const double dists[2] = {3.0, 8.0};
    for (int i = 0; i < 2; ++i) {
        shape s = {SPHERE_OUT, {0.2, -0.1, -dists[i]}, {0, 0, 0}, 0.0, 1.0,
                   0.0};
        s.r = dists[i] / 3.0; /* fills a similar part of the image at both */
        check_shape("sphere-out", &s, CAO_ESTIMATOR_FIT, 1, 0.0f, 0.0f);
        check_shape("sphere-out", &s, CAO_ESTIMATOR_DIV, 1, 0.0f, 0.0f);
    }
    shape s = {SPHERE_OUT, {0.0, 0.0, -4.0}, {0, 0, 0}, 0.0, 1.5, 0.0};
    check_shape("sphere-out", &s, CAO_ESTIMATOR_FIT, 3, 0.1f, -0.05f);
}

static void test_curvature_sphere_inside(void **state)
{
    (void)state;
    const double radii[2] = {2.0, 6.0};
    for (int i = 0; i < 2; ++i) {
        shape s = {SPHERE_IN, {0.3 * radii[i], -0.2 * radii[i], 0.4 * radii[i]},
                   {0, 0, 0}, 0.0,
                   radii[i],  0.0};
        check_shape("sphere-in", &s, CAO_ESTIMATOR_FIT, 1, 0.0f, 0.0f);
        check_shape("sphere-in", &s, CAO_ESTIMATOR_DIV, 2, 0.0f, 0.0f);
    }
}

static void test_curvature_plane(void **state)
{
    (void)state;
    const double dists[2] = {2.0, 50.0};
    for (int i = 0; i < 2; ++i) {
        shape s = {PLANE, {0.0, 0.0, -dists[i]}, {0.3, 0.5, 0.8}, 0.0, 0.0,
                   0.0};
        normalize3(s.u);
        check_shape("plane", &s, CAO_ESTIMATOR_FIT, 1, 0.0f, 0.0f);
        check_shape("plane", &s, CAO_ESTIMATOR_DIV, 1, 0.0f, 0.0f);
    }
}

static void test_curvature_cylinder(void **state)
{
    (void)state;
    const double dists[2] = {4.0, 12.0};
    for (int i = 0; i < 2; ++i) {
        shape s = {CYLINDER, {0.0, 0.0, -dists[i]}, {0.6, 0.7, 0.3},
                   0.0,      dists[i] / 4.0,        0.0};
        normalize3(s.u);
        check_shape("cylinder", &s, CAO_ESTIMATOR_FIT, 1, 0.0f, 0.0f);
    }
}

static void test_curvature_torus(void **state)
{
    (void)state;
    const double dists[2] = {10.0, 20.0};
    for (int i = 0; i < 2; ++i) {
        double sc = dists[i] / 10.0;
        shape s = {TORUS,           {0.0, 0.0, -dists[i]},
                   {0.0, 0.8, 0.6}, 3.0 * sc,
                   1.0 * sc,        0.0};
        check_shape("torus", &s, CAO_ESTIMATOR_FIT, 1, 0.0f, 0.0f);
    }
}

/* Sign convention (docs/DESIGN.md 1) and what the models make of it. */
static void test_curvature_signs(void **state)
{
    (void)state;
    shape out = {SPHERE_OUT, {0.0, 0.0, -5.0}, {0, 0, 0}, 0.0, 2.0, 0.0};
    shape in = {SPHERE_IN, {0.0, 0.0, 0.0}, {0, 0, 0}, 0.0, 2.0, 0.0};
    gbuf go = gbuf_render(&out, 64, 64, 0.0f, 0.0f),
         gi = gbuf_render(&in, 64, 64, 0.0f, 0.0f);
    cao_curv ko = cao_curvature_at(&go.view, 32, 32, CAO_ESTIMATOR_FIT, 1);
    cao_curv ki = cao_curvature_at(&gi.view, 32, 32, CAO_ESTIMATOR_FIT, 1);
    assert_true(ko.valid && ki.valid);
    assert_float_equal(ko.k1, -0.5f, 1e-3f);
    assert_float_equal(ko.k2, -0.5f, 1e-3f);
    assert_float_equal(ki.k1, 0.5f, 1e-3f);
    assert_float_equal(ki.k2, 0.5f, 1e-3f);

    /* AO of the whole pass: convex -> 1; inside a sphere of radius 2 with
       R = T_h = 1 (kappa = 0.5): ball 1 - 1/16, cap 1 - 1/4, paper 1 - 0.208 */
    size_t n = 64 * 64;
    float *ao = malloc(n * sizeof *ao);
    assert_non_null(ao);
    const int methods[3] = {CAO_METHOD_CURV_BALL, CAO_METHOD_CURV_CAP,
                            CAO_METHOD_CURV_PAPER};
    const float inside_ao[3] = {1.0f - 0.0625f, 0.75f,
                                (float)(1.0 - paper_literal(0.5, 1.0))};
    for (int m = 0; m < 3; ++m) {
        assert_int_equal(cao_oracle_ao(&go.view, methods[m], CAO_ESTIMATOR_FIT,
                                       1, 1.0f, 1.0f, ao),
                         0);
        /* convex or background; rim pixels with one usable axis read as flat
           across it (k1 ~ 1e-4 there), hence not exactly 1 */
        for (size_t i = 0; i < n; ++i)
            assert_float_equal(ao[i], 1.0f, 1e-4f);
        assert_int_equal(cao_oracle_ao(&gi.view, methods[m], CAO_ESTIMATOR_FIT,
                                       1, 1.0f, 1.0f, ao),
                         0);
        for (size_t i = 0; i < n; ++i)
            assert_float_equal(ao[i], inside_ao[m], 2e-4f);
    }
    assert_int_equal(cao_oracle_ao(&gi.view, CAO_METHOD_HBAO, CAO_ESTIMATOR_FIT,
                                   1, 1.0f, 1.0f, ao),
                     -1);
    free(ao);
    gbuf_free(&go);
    gbuf_free(&gi);
}

/* A sphere in front of a far plane: next to the silhouette no spike, with
   either estimator and any tap distance. */
static void test_curvature_occluding_edge(void **state)
{
    (void)state;
    const double rho = 1.0;
    shape s = {SPHERE_ON_PLANE, {0.3, 0.0, -5.0}, {0, 0, 0}, 0.0, rho, 20.0};
    for (int res = 0; res < 2; ++res) {
        gbuf g = gbuf_render(&s, res ? 160 : 64, res ? 120 : 48, 0.0f, 0.0f);
        for (int est = CAO_ESTIMATOR_FIT; est <= CAO_ESTIMATOR_DIV; ++est)
            for (int tap = 1; tap <= 2; ++tap) {
                double worst_sphere = 0.0, worst_plane = 0.0;
                for (int y = 0; y < g.h; ++y)
                    for (int x = 0; x < g.w; ++x) {
                        size_t i = (size_t)y * (size_t)g.w + (size_t)x;
                        cao_curv k = cao_curvature_at(&g.view, x, y, est, tap);
                        double mag = fmax(fabs(k.k1), fabs(k.k2));
                        if (g.id[i] == 1)
                            worst_sphere = fmax(worst_sphere, mag);
                        else if (g.id[i] == 2)
                            worst_plane = fmax(worst_plane, mag);
                    }
                printf("  edge %3dx%-3d %s tap %d: max |kappa| sphere %.4f "
                       "(1/rho = %.1f), plane %.2e\n",
                       g.w, g.h, est == CAO_ESTIMATOR_DIV ? "div" : "fit", tap,
                       worst_sphere, 1.0 / rho, worst_plane);
                assert_true(worst_sphere <= 1.02 / rho);
                assert_true(worst_plane < 1e-6);
            }
        gbuf_free(&g);
    }
}

/* Corrupted G-buffers: AO stays finite in [0,1], background exactly 1,
   curvature finite. */
static void test_extreme_gbuffers(void **state)
{
    (void)state;
    shape s = {SPHERE_OUT, {0.0, 0.0, -3.0}, {0, 0, 0}, 0.0, 1.2, 0.0};
    shape in = {SPHERE_IN, {0.0, 0.0, 0.0}, {0, 0, 0}, 0.0, 2.0, 0.0};
    for (int variant = 0; variant < 3; ++variant) {
        gbuf g = gbuf_render(variant == 1 ? &in : &s, 24, 20, 0.0f, 0.0f);
        size_t n = (size_t)g.w * (size_t)g.h;
        if (variant == 2) /* every normal back-facing */
            for (size_t i = 0; i < 3 * n; ++i)
                g.normal[i] = -g.normal[i];
        /* scatter corruptions over the surface and its silhouette */
        for (size_t i = 0; i < n; i += 3) {
            switch ((i / 3) % 11) {
            case 0: g.normal[3 * i] = NAN; break;
            case 1:
                g.normal[3 * i] = g.normal[3 * i + 1] = g.normal[3 * i + 2] =
                    0.0f;
                break;
            case 2:
                for (int c = 0; c < 3; ++c)
                    g.normal[3 * i + (size_t)c] *= -1.0f;
                break;
            case 3: g.depth[i] *= 1e6f; break;
            case 4: g.depth[i] = 1e-6f; break; /* at a near plane */
            case 5: g.depth[i] = 1e7f; break;  /* at a far plane */
            case 6: g.depth[i] = NAN; break;
            case 7: g.depth[i] = INFINITY; break;
            case 8: g.depth[i] = -1.0f; break;
            case 9: g.normal[3 * i + 1] = INFINITY; break;
            default:
                g.normal[3 * i + 2] = 1e-20f;
                g.normal[3 * i] = g.normal[3 * i + 1] = 0.0f;
                break;
            }
        }
        float *ao = malloc(n * sizeof *ao);
        assert_non_null(ao);
        const float lens[4] = {1.0f, 1e-30f, 1e30f, 0.0f};
        for (int m = CAO_METHOD_CURV_BALL; m <= CAO_METHOD_CURV_PAPER; ++m)
            for (int est = CAO_ESTIMATOR_FIT; est <= CAO_ESTIMATOR_DIV; ++est)
                for (int tap = 0; tap <= 3; tap += 3)
                    for (int l = 0; l < 4; ++l) {
                        assert_int_equal(cao_oracle_ao(&g.view, m, est, tap,
                                                       lens[l], lens[l], ao),
                                         0);
                        for (size_t i = 0; i < n; ++i) {
                            assert_true(finite_unit(ao[i]));
                            float d = g.depth[i];
                            if (!(d > 0.0f) || isinf(d))
                                assert_true(ao[i] == 1.0f);
                        }
                    }
        for (int y = 0; y < g.h; ++y)
            for (int x = 0; x < g.w; ++x)
                for (int est = CAO_ESTIMATOR_FIT; est <= CAO_ESTIMATOR_DIV;
                     ++est) {
                    cao_curv k = cao_curvature_at(&g.view, x, y, est, 1);
                    assert_true(isfinite(k.k1) && isfinite(k.k2) &&
                                k.k1 >= k.k2);
                }
        free(ao);
        gbuf_free(&g);
    }
    /* a lone pixel with no neighbour on its surface is flat, not a spike */
    float depth[9] = {1, 1, 1, 1, 1e6f, 1, 1, 1, 1};
    float normal[27];
    for (int i = 0; i < 9; ++i) {
        normal[3 * i] = 0.0f;
        normal[3 * i + 1] = (float)(i % 3) - 1.0f;
        normal[3 * i + 2] = 1.0f;
    }
    cao_gbuffer_view v = {.depth = depth,
                          .normal = normal,
                          .normal_stride = 3,
                          .width = 3,
                          .height = 3,
                          .proj = {1.0f, 1.0f, 0.0f, 0.0f}};
    cao_curv k = cao_curvature_at(&v, 1, 1, CAO_ESTIMATOR_FIT, 1);
    assert_false(k.valid);
    assert_true(k.k1 == 0.0f && k.k2 == 0.0f);
    k = cao_curvature_at(&v, 1, 1, CAO_ESTIMATOR_DIV, 1);
    assert_false(k.valid);
}

/* CAO_SOURCE_TEXTURE: the caller's curvatures replace the estimate. Inside
   a sphere of radius 2 (kappa = 0.5), R = T_h = 1: the closed forms. */
static void test_curvature_source_texture(void **state)
{
    (void)state;
    shape out = {SPHERE_OUT, {0.0, 0.0, -5.0}, {0, 0, 0}, 0.0, 2.0, 0.0};
    gbuf g =
        gbuf_render(&out, 32, 32, 0.0f, 0.0f); /* its own curvature is convex */
    size_t n = 32 * 32;
    float *k = malloc(2 * n * sizeof *k), *ao = malloc(n * sizeof *ao);
    assert_non_null(k);
    assert_non_null(ao);
    for (size_t i = 0; i < n; ++i) {
        k[2 * i] = i % 2 ? 0.5f : -3.0f; /* order swapped on odd pixels */
        k[2 * i + 1] = i % 2 ? -3.0f : 0.5f;
        if (i % 7 == 0)
            k[2 * i + (i % 2)] = NAN;
    }
    g.view.curvature = k;
    /* k1 = 0.5, k2 = -3: slices with kappa > 0 occlude; paper uses k1 */
    const double cap_exact = brute_slice_average(0.5, -3.0, 0.5, 1);
    const double ball_exact = brute_slice_average(0.5, -3.0, 0.5, 2);
    const double expect[3] = {1.0 - ball_exact, 1.0 - cap_exact,
                              1.0 - paper_literal(0.5, 1.0)};
    for (int m = 0; m < 3; ++m) {
        assert_int_equal(cao_oracle_ao(&g.view, CAO_METHOD_CURV_BALL + m,
                                       CAO_ESTIMATOR_FIT, 1, 1.0f, 1.0f, ao),
                         0);
        for (size_t i = 0; i < n; ++i) {
            if (g.depth[i] <= 0.0f || i % 7 == 0)
                assert_float_equal(ao[i], 1.0f, 0.0f);
            else
                assert_float_equal(ao[i], (float)expect[m], 2e-6f);
        }
    }
    free(k);
    free(ao);
    gbuf_free(&g);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_models_vs_brute_force),
        cmocka_unit_test(test_models_unclamped_closed_forms),
        cmocka_unit_test(test_models_design_table),
        cmocka_unit_test(test_paper_matches_printed_equations),
        cmocka_unit_test(test_models_stability_grid),
        cmocka_unit_test(test_curvature_sphere_outside),
        cmocka_unit_test(test_curvature_sphere_inside),
        cmocka_unit_test(test_curvature_plane),
        cmocka_unit_test(test_curvature_cylinder),
        cmocka_unit_test(test_curvature_torus),
        cmocka_unit_test(test_curvature_signs),
        cmocka_unit_test(test_curvature_occluding_edge),
        cmocka_unit_test(test_extreme_gbuffers),
        cmocka_unit_test(test_curvature_source_texture),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
