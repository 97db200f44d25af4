/* test_closed_forms.c - cmocka tests of the closed forms beyond the slice
 * average (src/lib/cao_closed_forms.c): the wedge occlusion, the two-curvature
 * quadric family and its lookup table, and the scene's wedge object.
 *
 * Ground truth never comes from the code under test: docs/DESIGN.md section
 * 2's Monte Carlo tables, the wall closed form, and Monte Carlo run here
 * (stratified cosine-weighted rays with a fixed seed; the wedge by geometric
 * ray / half-plane intersection, the quadric by the ray's exit distance);
 * the table lookup against direct evaluation; robustness on extreme inputs;
 * the wedge object's triangles against its definition.
 * Not tested here: the GLSL side, the reference renders of the wedge scenes
 * (tests/test_reference.c does those).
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
#include "scene.h"
#include "synth.h"

#define PI_D 3.14159265358979323846
#define DEG (PI_D / 180.0)
/* The bar for closed form vs Monte Carlo. */
#define MC_TOL 0.002

#define assert_near(a, b, tol)                                                 \
    assert_true(fabs((double)(a) - (double)(b)) <= (double)(tol))

/* ---- rays ---------------------------------------------------------------- */

static uint64_t rng_state = 0x2545f4914f6cdd1dull;
static double rng_uniform(void)
{
    return th_rng_uniform(&rng_state);
}

/* STRATA^2 jittered cosine-weighted directions about +z (mu = cos^2 theta
 * and phi uniform), shared by every Monte Carlo estimate below. */
#define STRATA 640
static double (*g_dirs)[3];
static const int g_ndirs = STRATA * STRATA;

static int setup_dirs(void **state)
{
    (void)state;
    g_dirs = malloc(sizeof *g_dirs * (size_t)g_ndirs);
    if (!g_dirs)
        return -1;
    rng_state = 0x2545f4914f6cdd1dull;
    for (int j = 0; j < STRATA; j++)
        for (int i = 0; i < STRATA; i++) {
            double mu = (i + rng_uniform()) / STRATA;
            double phi = 2.0 * PI_D * (j + rng_uniform()) / STRATA;
            double st = sqrt(1.0 - mu);
            double *d = g_dirs[j * STRATA + i];
            d[0] = st * cos(phi);
            d[1] = st * sin(phi);
            d[2] = sqrt(mu);
        }
    return 0;
}

static int teardown_dirs(void **state)
{
    (void)state;
    free(g_dirs);
    return 0;
}

/* Wedge by geometry, R = 1: the pixel at the origin on the face z = 0, the
 * edge the line x = c (along y), the second face the half-plane from the
 * edge along w = (-cos beta, 0, sin beta) (x toward the edge). A ray is
 * blocked iff it meets that half-plane (not its continuation) at
 * 0 < lambda <= 1. */
static double mc_wedge(double c, double beta)
{
    const double w[3] = {-cos(beta), 0.0, sin(beta)};
    const double n[3] = {w[2], 0.0, -w[0]}; /* normal of the face's plane */
    c = fmax(c, 1e-9);                      /* the limit c -> 0+ */
    long blocked = 0;
    for (int k = 0; k < g_ndirs; k++) {
        const double *d = g_dirs[k];
        double den = n[0] * d[0] + n[2] * d[2];
        if (den == 0.0)
            continue;
        double lambda = n[0] * c / den; /* n . e / n . d, e = (c, 0, 0) */
        if (!(lambda > 0.0 && lambda <= 1.0))
            continue;
        double tau = (lambda * d[0] - c) * w[0] + lambda * d[2] * w[2];
        blocked += tau >= 0.0;
    }
    return (double)blocked / g_ndirs;
}

/* Quadric k1 x^2 + k2 y^2 + k1 z^2 - 2z = 0, R = 1: the ray lambda d meets
 * it at lambda = 0 and at 2 d_z / (k1 dx^2 + k2 dy^2 + k1 dz^2). */
static double mc_quadric(double k1, double k2)
{
    long blocked = 0;
    for (int k = 0; k < g_ndirs; k++) {
        const double *d = g_dirs[k];
        double den = k1 * d[0] * d[0] + k2 * d[1] * d[1] + k1 * d[2] * d[2];
        if (den <= 0.0)
            continue;
        double lambda = 2.0 * d[2] / den;
        blocked += lambda > 0.0 && lambda <= 1.0;
    }
    return (double)blocked / g_ndirs;
}

static double wall_occlusion(double c)
{
    c = fmin(1.0, c);
    return (acos(c) - c * sqrt(1.0 - c * c)) / PI_D;
}

/* ---- wedge --------------------------------------------------------------- */

static void test_wedge_design_table(void **state)
{
    (void)state;
    /* docs/DESIGN.md section 2, 4e6 rays (+-0.0005) */
    static const double beta[4] = {45, 90, 120, 150};
    static const double c[4] = {0, 0.25, 0.5, 0.75};
    static const double table[4][4] = {{0.8536, 0.7628, 0.6502, 0.5147},
                                       {0.5000, 0.3426, 0.1954, 0.0721},
                                       {0.2502, 0.1430, 0.0632, 0.0145},
                                       {0.0671, 0.0337, 0.0128, 0.0023}};
    double worst = 0.0;
    for (int i = 0; i < 4; i++)
        for (int j = 0; j < 4; j++) {
            double v = cao_occlusion_wedge((float)c[j], (float)(beta[i] * DEG));
            worst = fmax(worst, fabs(v - table[i][j]));
        }
    print_message("wedge vs DESIGN.md table: worst |diff| %.5f\n", worst);
    assert_true(worst <= MC_TOL);
}

static void test_wedge_monte_carlo(void **state)
{
    (void)state;
    double worst = 0.0, wb = 0.0, wc = 0.0;
    for (int b = 20; b <= 170; b += 10)
        for (int ci = 0; ci <= 20; ci++) {
            double c = 0.125 * ci;
            double mc = mc_wedge(c, b * DEG);
            double v = cao_occlusion_wedge((float)c, (float)(b * DEG));
            if (fabs(v - mc) > worst) {
                worst = fabs(v - mc);
                wb = b;
                wc = c;
            }
        }
    print_message("wedge vs Monte Carlo (%d stratified rays, beta 20..170 "
                  "deg, c 0..2.5): worst |diff| %.5f at beta %g c %g\n",
                  g_ndirs, worst, wb, wc);
    assert_true(worst <= MC_TOL);
}

static void test_wedge_special_cases(void **state)
{
    (void)state;
    /* beta = 90 deg: the wall */
    for (int i = 0; i <= 60; i++) {
        double c = 0.025 * i;
        assert_near(cao_occlusion_wedge((float)c, (float)(PI_D / 2)),
                    wall_occlusion(c), 2e-5);
    }
    /* at the edge: (1 + cos beta)/2; flat: 0; reach: 0 beyond c = 1/sin
     * beta (acute) and c = 1 (obtuse) */
    for (int b = 5; b <= 180; b += 5) {
        double beta = b * DEG;
        assert_near(cao_occlusion_wedge(0.0f, (float)beta),
                    (1.0 + cos(beta)) / 2.0, 2e-5);
        double reach = b < 90 ? 1.0 / sin(beta) : 1.0;
        assert_near(cao_occlusion_wedge((float)(reach * 1.0001), (float)beta),
                    0.0, 1e-6);
        /* monotone in c */
        float prev = 1.0f;
        for (int i = 0; i <= 100; i++) {
            float v = cao_occlusion_wedge(0.03f * (float)i, (float)beta);
            assert_true(v <= prev + 1e-6f);
            prev = v;
        }
    }
    for (int i = 0; i <= 40; i++)
        assert_near(cao_occlusion_wedge(0.1f * (float)i, (float)PI_D), 0.0,
                    1e-6);
}

static int finite_unit(float v)
{
    return isfinite(v) && v >= 0.0f && v <= 1.0f;
}

static const float k_extreme[] = {
    0.0f,   -0.0f,       1e-30f,   -1e-30f,  1e-7f,     0.5f, 1.0f,  1.5f,
    2.0f,   3.14159265f, 3.2f,     -1.0f,    -2.0f,     1e6f, -1e6f, 1e30f,
    -1e30f, 3.4e38f,     -3.4e38f, INFINITY, -INFINITY, NAN};
#define N_EXTREME (int)(sizeof k_extreme / sizeof k_extreme[0])

static void test_wedge_robust(void **state)
{
    (void)state;
    for (int i = 0; i < N_EXTREME; i++)
        for (int j = 0; j < N_EXTREME; j++)
            assert_true(
                finite_unit(cao_occlusion_wedge(k_extreme[i], k_extreme[j])));
    assert_near(cao_occlusion_wedge(NAN, 1.0f), 0.0, 0.0);
    assert_near(cao_occlusion_wedge(0.5f, NAN), 0.0, 0.0);
    assert_near(cao_occlusion_wedge(INFINITY, 1.0f), 0.0, 0.0);
    assert_near(cao_occlusion_wedge(-1.0f, (float)(PI_D / 2)), 0.5, 1e-6);
}

/* ---- quadric ---------------------------------------------------------------
 */

static void test_quadric_design_values(void **state)
{
    (void)state;
    /* docs/DESIGN.md section 2, 4e6 rays */
    static const double v[][3] = {
        {1, 0, 0.0994}, {2, 0, 0.5753},  {3, 0, 0.9151},   {1, 0.5, 0.1583},
        {2, 1, 1.0000}, {2, -1, 0.4416}, {1, -0.5, 0.0775}};
    double worst = 0.0;
    for (size_t i = 0; i < sizeof v / sizeof v[0]; i++) {
        double a = cao_occlusion_quadric((float)v[i][0], (float)v[i][1]);
        double b = cao_occlusion_quadric((float)v[i][1], (float)v[i][0]);
        assert_near(a, b, 0.0); /* order free */
        worst = fmax(worst, fabs(a - v[i][2]));
    }
    print_message("quadric vs DESIGN.md values: worst |diff| %.5f\n", worst);
    assert_true(worst <= MC_TOL);
}

static void test_quadric_monte_carlo(void **state)
{
    (void)state;
    /* cylinders, spheres, spheroids, saddles, convex, both orders */
    static const double k[][2] = {
        {0.5, 0},   {1, 0},     {2, 0},     {3, 0},      {5, 0},
        {0.5, 0.5}, {1, 1},     {1.8, 1.8}, {1, 0.5},    {2, 1},
        {1.5, 1},   {2.5, 0.5}, {1.9, 0.8}, {2.1, 0.8},  {2, -1},
        {1, -0.5},  {3, -2},    {0.5, -3},  {4, -4},     {-1, -1},
        {-2, -0.5}, {0, -3},    {0, 0},     {0.3, 0.1},  {-1, 2},
        {0.2, 1.5}, {6, 6},     {2, 2},     {1.99, 1.0}, {2.01, 0.99}};
    double worst = 0.0;
    int wi = 0;
    for (size_t i = 0; i < sizeof k / sizeof k[0]; i++) {
        double mc = mc_quadric(fmax(k[i][0], k[i][1]), fmin(k[i][0], k[i][1]));
        double v = cao_occlusion_quadric((float)k[i][0], (float)k[i][1]);
        if (fabs(v - mc) > worst) {
            worst = fabs(v - mc);
            wi = (int)i;
        }
    }
    print_message("quadric vs Monte Carlo (%d stratified rays): worst |diff| "
                  "%.5f at (%g, %g)\n",
                  g_ndirs, worst, k[wi][0], k[wi][1]);
    assert_true(worst <= MC_TOL);
}

static void test_quadric_sphere_and_convex(void **state)
{
    (void)state;
    for (int i = 0; i <= 300; i++) {
        double kr = 0.01 * i;
        double want = kr >= 2.0 ? 1.0 : (kr / 2) * (kr / 2);
        assert_near(cao_occlusion_quadric((float)kr, (float)kr), want, 1e-6);
        /* a hair off the sphere: continuous */
        assert_near(cao_occlusion_quadric((float)kr, (float)(kr * 0.9999)),
                    want, 2e-3);
    }
    for (int i = 0; i <= 40; i++)
        for (int j = 0; j <= 40; j++)
            assert_near(
                cao_occlusion_quadric(-0.2f * (float)i, -0.2f * (float)j), 0.0,
                0.0);
}

static void test_quadric_robust(void **state)
{
    (void)state;
    for (int i = 0; i < N_EXTREME; i++)
        for (int j = 0; j < N_EXTREME; j++) {
            float a = cao_occlusion_quadric(k_extreme[i], k_extreme[j]);
            assert_true(finite_unit(a));
            assert_near(a, cao_occlusion_quadric(k_extreme[j], k_extreme[i]),
                        0.0);
        }
    assert_near(cao_occlusion_quadric(NAN, 1.0f),
                cao_occlusion_quadric(0.0f, 1.0f), 0.0);
    assert_near(cao_occlusion_quadric(INFINITY, 0.0f), 1.0, 1e-6);
    assert_near(cao_occlusion_quadric(-INFINITY, -INFINITY), 0.0, 0.0);
}

/* The two points where the spheroid closes exactly at height R. */
static int near_corner(float a, float b, float r)
{
    float d1 = (a - 2) * (a - 2) + (b - 1) * (b - 1);
    float d2 = (a - 1) * (a - 1) + (b - 2) * (b - 2);
    return d1 < r * r || d2 < r * r;
}

static void table_errors(int n, double *worst_all, double *worst_far,
                         double *mean, float *wa, float *wb)
{
    float *t = malloc(sizeof *t * (size_t)n * (size_t)n);
    assert_non_null(t);
    cao_quadric_table(n, t);
    for (int j = 0; j < n; j++)
        for (int i = 0; i < n; i++) {
            assert_true(finite_unit(t[j * n + i]));
            assert_near(t[j * n + i], t[i * n + j], 0.0);
        }
    double wall = 0.0, wfar = 0.0, sum = 0.0;
    long cnt = 0;
    /* a regular grid over [-6, 6]^2 that is not aligned with the texels,
     * then random points */
    rng_state = 77;
    for (int s = 0; s < 2; s++)
        for (int ia = 0; ia <= 480; ia++)
            for (int ib = 0; ib <= 480; ib++) {
                float a, b;
                if (s == 0) {
                    a = -6.0f + 0.025f * (float)ia + 0.0007f;
                    b = -6.0f + 0.025f * (float)ib + 0.0003f;
                } else {
                    a = (float)(-6.0 + 12.0 * rng_uniform());
                    b = (float)(-6.0 + 12.0 * rng_uniform());
                }
                double e = fabs(cao_quadric_table_lookup(t, n, a, b) -
                                cao_occlusion_quadric(a, b));
                sum += e;
                cnt++;
                if (e > wall)
                    wall = e;
                if (!near_corner(a, b, 0.1f) && e > wfar) {
                    wfar = e;
                    *wa = a;
                    *wb = b;
                }
            }
    *worst_all = wall;
    *worst_far = wfar;
    *mean = sum / (double)cnt;
    free(t);
}

/* Worst lookup error over [-r, r]^2 outside [-6, 6]^2 (a coarse grid). */
static double table_wide_error(const float *t, int n, float r, float *wa,
                               float *wb)
{
    double worst = 0.0;
    for (int ia = 0; ia <= 400; ia++)
        for (int ib = 0; ib <= 400; ib++) {
            float a = -r + 2.0f * r * (float)ia / 400.0f + 0.0007f;
            float b = -r + 2.0f * r * (float)ib / 400.0f + 0.0003f;
            if (fabsf(a) <= 6.0f && fabsf(b) <= 6.0f)
                continue;
            double e = fabs(cao_quadric_table_lookup(t, n, a, b) -
                            cao_occlusion_quadric(a, b));
            if (e > worst) {
                worst = e;
                *wa = a;
                *wb = b;
            }
        }
    return worst;
}

static void test_quadric_table_lookup(void **state)
{
    (void)state;
    /* texel centres: the lookup returns the texel */
    {
        const int n = 16;
        float t[16 * 16];
        cao_quadric_table(n, t);
        for (int j = 0; j < n; j++)
            for (int i = 0; i < n; i++) {
                float ui = 2.0f * ((float)i + 0.5f) / (float)n - 1.0f;
                float uj = 2.0f * ((float)j + 0.5f) / (float)n - 1.0f;
                float ki = CAO_QUADRIC_TABLE_CENTRE +
                           CAO_QUADRIC_TABLE_WIDTH * tanf(1.5707964f * ui);
                float kj = CAO_QUADRIC_TABLE_CENTRE +
                           CAO_QUADRIC_TABLE_WIDTH * tanf(1.5707964f * uj);
                assert_near(cao_quadric_table_lookup(t, n, ki, kj),
                            t[j * n + i], 2e-4);
                assert_near(t[j * n + i], cao_occlusion_quadric(ki, kj), 1e-6);
            }
        assert_true(finite_unit(cao_quadric_table_lookup(t, n, NAN, NAN)));
        assert_true(
            finite_unit(cao_quadric_table_lookup(t, n, INFINITY, -INFINITY)));
        float guard = 12345.0f;
        cao_quadric_table(1, &guard); /* too small: nothing written */
        assert_near(guard, 12345.0f, 0.0);
        cao_quadric_table(8, NULL);
        assert_near(cao_quadric_table_lookup(NULL, 8, 1.0f, 1.0f), 0.0, 0.0);
    }
    static const int sizes[2] = {128, CAO_QUADRIC_TABLE_N};
    for (int s = 0; s < 2; s++) {
        double wall, wfar, mean;
        float wa = 0, wb = 0;
        table_errors(sizes[s], &wall, &wfar, &mean, &wa, &wb);
        print_message("table %dx%d vs direct over [-6,6]^2: worst %.4f, "
                      "outside 0.1 of (2,1)/(1,2) %.4f at (%.3f, %.3f), mean "
                      "%.5f\n",
                      sizes[s], sizes[s], wall, wfar, wa, wb, mean);
        if (sizes[s] == CAO_QUADRIC_TABLE_N) {
            assert_true(wfar <= 0.01);
            assert_true(wall <= 0.02);
            assert_true(mean <= 0.001);
        }
    }
    /* beyond: the table's outer texels, then the edge clamp. Far saddles
     * depend on k2/k1, which no clamp keeps: reported, bounded loosely. */
    const int n = CAO_QUADRIC_TABLE_N;
    float *t = malloc(sizeof *t * (size_t)n * (size_t)n);
    assert_non_null(t);
    cao_quadric_table(n, t);
    static const float ranges[3] = {16.0f, 64.0f, 1e4f};
    for (int r = 0; r < 3; r++) {
        float wa = 0, wb = 0;
        double e = table_wide_error(t, n, ranges[r], &wa, &wb);
        print_message("table %dx%d, |kR| in (6, %g]: worst %.4f at (%.2f, "
                      "%.2f)\n",
                      n, n, (double)ranges[r], e, wa, wb);
        if (r == 0)
            assert_true(e <= 0.02);
    }
    free(t);
}

/* ---- the scene's wedge object -------------------------------------------- */

static void wedge_json(char *buf, size_t n, const char *obj_extra)
{
    snprintf(buf, n,
             "{\"camera\": {\"eye\": [-2,2,0.3], \"target\": [-0.5,0,0]},"
             " \"ao\": {\"radius\": 0.5}, \"objects\": [{\"type\": "
             "\"wedge\"%s}]}",
             obj_extra);
}

static void test_wedge_object(void **state)
{
    (void)state;
    static const float angles[] = {10, 45, 90, 120, 150, 180};
    for (int a = 0; a < 6; a++) {
        char json[512], extra[128];
        snprintf(extra, sizeof extra, ", \"size\": [8, 3], \"angle_deg\": %g",
                 (double)angles[a]);
        wedge_json(json, sizeof json, extra);
        scene s;
        scene_error e;
        if (!scene_load_string("wedge", json, &s, &e))
            fail_msg("%s", e.msg);
        double beta = angles[a] * DEG;
        const double w[3] = {-cos(beta), sin(beta), 0};
        const double n2[3] = {-sin(beta), -cos(beta), 0};
        double area[2] = {0, 0};
        int edge_verts[2] = {0, 0};
        for (uint32_t t = 0; t < s.mesh.index_count; t += 3) {
            const uint32_t *idx = s.mesh.indices + t;
            const float *p0 = s.mesh.positions + 3 * idx[0];
            const float *nn = s.mesh.normals + 3 * idx[0];
            /* which face: by the flat normal, the same at all 3 vertices */
            int face = fabs(nn[1] - 1.0) < 1e-6 && fabs(nn[0]) < 1e-6 ? 0 : 1;
            if (angles[a] == 180)
                face = p0[0] + s.mesh.positions[3 * idx[1]] +
                                   s.mesh.positions[3 * idx[2]] <
                               0.0f
                           ? 0
                           : 1;
            for (int v = 0; v < 3; v++) {
                const float *p = s.mesh.positions + 3 * idx[v];
                const float *nv = s.mesh.normals + 3 * idx[v];
                for (int k = 0; k < 3; k++)
                    assert_near(nv[k], face ? n2[k] : (k == 1), 1e-6);
                assert_true(fabs(p[2]) <= 4.0f + 1e-5f);
                if (face == 0) {
                    assert_near(p[1], 0.0, 0.0);
                    assert_true(p[0] >= -3.0f - 1e-5f && p[0] <= 0.0f);
                } else {
                    /* on the plane through the edge along w, 0..3 from it */
                    double off = p[0] * n2[0] + p[1] * n2[1];
                    double along = p[0] * w[0] + p[1] * w[1];
                    assert_near(off, 0.0, 1e-5);
                    assert_true(along >= -1e-5 && along <= 3.0 + 1e-5);
                }
                if (p[0] == 0.0f && p[1] == 0.0f)
                    edge_verts[face]++;
            }
            /* counter-clockwise seen from the normal side */
            const float *p1 = s.mesh.positions + 3 * idx[1];
            const float *p2 = s.mesh.positions + 3 * idx[2];
            double u[3], v[3], c[3];
            for (int k = 0; k < 3; k++) {
                u[k] = p1[k] - p0[k];
                v[k] = p2[k] - p0[k];
            }
            c[0] = u[1] * v[2] - u[2] * v[1];
            c[1] = u[2] * v[0] - u[0] * v[2];
            c[2] = u[0] * v[1] - u[1] * v[0];
            double dot = c[0] * nn[0] + c[1] * nn[1] + c[2] * nn[2];
            assert_true(dot > 0.0);
            area[face] += 0.5 * sqrt(c[0] * c[0] + c[1] * c[1] + c[2] * c[2]);
        }
        assert_near(area[0], 24.0, 1e-3);
        assert_near(area[1], 24.0, 1e-3);
        /* both faces reach the edge, with their own (unshared) vertices */
        assert_true(edge_verts[0] > 0 && edge_verts[1] > 0);
        scene_free(&s);
    }

    /* the transform applies as to every object */
    char json[512];
    wedge_json(json, sizeof json,
               ", \"size\": [8, 3], \"angle_deg\": 90, \"transform\": "
               "{\"translate\": [1, 2, 3]}");
    scene s;
    scene_error e;
    if (!scene_load_string("wedge", json, &s, &e))
        fail_msg("%s", e.msg);
    float ymin = 1e30f;
    for (uint32_t v = 0; v < s.mesh.vertex_count; v++)
        ymin = fminf(ymin, s.mesh.positions[3 * v + 1]);
    assert_near(ymin, 2.0, 1e-6);
    scene_free(&s);
}

static void test_wedge_object_errors(void **state)
{
    (void)state;
    static const struct {
        const char *extra, *path, *what;
    } cases[] = {
        {", \"size\": [8, 3], \"angle_deg\": 0", "objects[0].angle_deg",
         "(0, 180]"},
        {", \"size\": [8, 3], \"angle_deg\": 180.5", "objects[0].angle_deg",
         "(0, 180]"},
        {", \"size\": [8, 3], \"angle_deg\": -30", "objects[0].angle_deg",
         "(0, 180]"},
        {", \"size\": [8, 3], \"angle_deg\": \"45\"", "objects[0].angle_deg",
         "number"},
        {", \"size\": [8, 3]", "objects[0].angle_deg", "missing"},
        {", \"angle_deg\": 90", "objects[0].size", "missing"},
        {", \"size\": [8], \"angle_deg\": 90", "objects[0].size", "2"},
        {", \"size\": [8, 0], \"angle_deg\": 90", "objects[0]", "positive"},
        {", \"size\": [8, 3], \"angle_deg\": 90, \"radius\": 1", "objects[0]",
         "radius"},
    };
    for (size_t i = 0; i < sizeof cases / sizeof cases[0]; i++) {
        char json[512];
        wedge_json(json, sizeof json, cases[i].extra);
        scene s;
        scene_error e;
        assert_false(scene_load_string("wedge.json", json, &s, &e));
        print_message("%s\n", e.msg);
        assert_non_null(strstr(e.msg, "wedge.json: "));
        assert_non_null(strstr(e.msg, cases[i].path));
        assert_non_null(strstr(e.msg, cases[i].what));
        assert_null(s.mesh.positions);
    }
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_wedge_design_table),
        cmocka_unit_test(test_wedge_monte_carlo),
        cmocka_unit_test(test_wedge_special_cases),
        cmocka_unit_test(test_wedge_robust),
        cmocka_unit_test(test_quadric_design_values),
        cmocka_unit_test(test_quadric_monte_carlo),
        cmocka_unit_test(test_quadric_sphere_and_convex),
        cmocka_unit_test(test_quadric_robust),
        cmocka_unit_test(test_quadric_table_lookup),
        cmocka_unit_test(test_wedge_object),
        cmocka_unit_test(test_wedge_object_errors),
    };
    return cmocka_run_group_tests(tests, setup_dirs, teardown_dirs);
}
