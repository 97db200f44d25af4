/* test_vcurv.c - per-vertex curvature (src/tools/vcurv) against closed
 * forms.
 *
 * WHAT IT TESTS
 *   Meshes generated here, ground truth from geometry (docs/DESIGN.md
 *   sections 1 and 3): a torus (R = 3, r = 1) with exact normals against
 *   k_minor = -1/r, k_parallel = -cos v / (R + r cos v) (H and K within
 *   0.5 % RMS); spheres with outward normals (-1/rho) and inward normals
 *   (+1/rho); a noisy sphere with and without smoothing; smoothing on the
 *   torus (tensors must be rotated before averaging); a flat patch (0), a
 *   hemisphere with its open rim; degenerate, isolated and non-manifold
 *   input (finite output, right counts); invalid arguments; the same result
 *   on 1 and 2 threads. Welding by position: a flat-shaded cube (24 split
 *   vertices) gets curvature at its edges only when welded; a flat-shaded
 *   icosphere gets mean curvature near -1/rho when welded; a shared mesh
 *   is left bit for bit as it was, and a sphere with a split seam (equal
 *   normals on both sides) matches the shared sphere. The smoothing's work
 *   estimate against a brute-force count of disc vertices on a flat grid
 *   (exact when every vertex is sampled), and a radius over the bound
 *   refused with the output untouched.
 *
 * WHAT IT DOES NOT
 *   Time anything (the dragon timing is a separate throwaway program).
 */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <cmocka.h>
#include <stdint.h>

#include <math.h>
#include <stdbool.h>
#include <stdlib.h>
#include <string.h>

#include "vcurv.h"

#define PI 3.14159265358979323846

typedef struct test_mesh {
    float *positions;
    float *normals;
    uint32_t *indices;
    uint32_t vertex_count, index_count;
    uint32_t vertex_cap, index_cap;
} test_mesh;

static uint32_t add_vertex(test_mesh *t, double x, double y, double z,
                           double nx, double ny, double nz)
{
    if (t->vertex_count == t->vertex_cap) {
        t->vertex_cap = t->vertex_cap ? 2 * t->vertex_cap : 256;
        t->positions = realloc(t->positions, sizeof(float) * 3 * t->vertex_cap);
        t->normals = realloc(t->normals, sizeof(float) * 3 * t->vertex_cap);
        assert_non_null(t->positions);
        assert_non_null(t->normals);
    }
    float *p = t->positions + 3 * (size_t)t->vertex_count;
    float *n = t->normals + 3 * (size_t)t->vertex_count;
    p[0] = (float)x, p[1] = (float)y, p[2] = (float)z;
    n[0] = (float)nx, n[1] = (float)ny, n[2] = (float)nz;
    return t->vertex_count++;
}

static void add_triangle(test_mesh *t, uint32_t a, uint32_t b, uint32_t c)
{
    if (t->index_count + 3 > t->index_cap) {
        t->index_cap = t->index_cap ? 2 * t->index_cap : 768;
        t->indices = realloc(t->indices, sizeof(uint32_t) * t->index_cap);
        assert_non_null(t->indices);
    }
    t->indices[t->index_count++] = a;
    t->indices[t->index_count++] = b;
    t->indices[t->index_count++] = c;
}

static void free_mesh(test_mesh *t)
{
    free(t->positions);
    free(t->normals);
    free(t->indices);
    memset(t, 0, sizeof *t);
}

static vcurv_mesh view_of(const test_mesh *t)
{
    vcurv_mesh m = {t->positions, t->normals, t->indices, t->vertex_count,
                    t->index_count};
    return m;
}

/* Runs vcurv_compute, asserting success; returns a malloc'ed k1k2 array.
 * no_weld false = the default (welded). */
static float *curvatures_weld(const test_mesh *t, float smooth_radius,
                              int threads, bool no_weld, vcurv_stats *st)
{
    vcurv_mesh m = view_of(t);
    vcurv_desc d = {
        .smooth_radius = smooth_radius, .threads = threads, .no_weld = no_weld};
    float *k = malloc(sizeof(float) * 2 * (t->vertex_count + 1u));
    assert_non_null(k);
    char err[256] = "";
    bool ok = vcurv_compute(&m, &d, k, st, err, sizeof err);
    if (!ok)
        print_error("vcurv_compute: %s\n", err);
    assert_true(ok);
    return k;
}

static float *curvatures(const test_mesh *t, float smooth_radius, int threads,
                         vcurv_stats *st)
{
    return curvatures_weld(t, smooth_radius, threads, false, st);
}

static void assert_all_finite_and_ordered(const float *k, uint32_t n)
{
    for (uint32_t i = 0; i < n; i++) {
        assert_true(isfinite(k[2 * i]) && isfinite(k[2 * i + 1]));
        assert_true(k[2 * i] >= k[2 * i + 1]);
    }
}

/* ---- generators ------------------------------------------------------ */

/* Torus about z, (u, v) grid, exact outward normals, outward winding. */
static test_mesh make_torus(double major, double minor, uint32_t nu,
                            uint32_t nv)
{
    test_mesh t = {0};
    for (uint32_t i = 0; i < nu; i++)
        for (uint32_t j = 0; j < nv; j++) {
            double u = 2 * PI * i / nu, v = 2 * PI * j / nv;
            double rr = major + minor * cos(v);
            add_vertex(&t, rr * cos(u), rr * sin(u), minor * sin(v),
                       cos(v) * cos(u), cos(v) * sin(u), sin(v));
        }
    for (uint32_t i = 0; i < nu; i++)
        for (uint32_t j = 0; j < nv; j++) {
            uint32_t a = i * nv + j, b = ((i + 1) % nu) * nv + j;
            uint32_t c = ((i + 1) % nu) * nv + (j + 1) % nv,
                     d = i * nv + (j + 1) % nv;
            add_triangle(&t, a, b, c);
            add_triangle(&t, a, c, d);
        }
    return t;
}

/* Minor angle v of a torus vertex (the generator's parameter). */
static double torus_v(const float *p, double major)
{
    double rr = sqrt((double)p[0] * p[0] + (double)p[1] * p[1]);
    return atan2((double)p[2], rr - major);
}

/* UV sphere of radius rho, centred at the origin, shared seam, one vertex
 * per pole; normals p / rho times normal_sign; outward winding unless
 * flip_winding. When hemisphere, only z >= 0 (open rim at z = 0). */
static test_mesh make_sphere(double rho, uint32_t nu, uint32_t nv,
                             double normal_sign, bool flip_winding,
                             bool hemisphere)
{
    test_mesh t = {0};
    uint32_t rings = hemisphere ? nv / 2 : nv - 1; /* rings between the poles */
    uint32_t north = add_vertex(&t, 0, 0, rho, 0, 0, normal_sign);
    for (uint32_t j = 1; j <= rings; j++) {
        double th = PI * j / nv;
        for (uint32_t i = 0; i < nu; i++) {
            double ph = 2 * PI * i / nu;
            double x = sin(th) * cos(ph), y = sin(th) * sin(ph), z = cos(th);
            add_vertex(&t, rho * x, rho * y, rho * z, normal_sign * x,
                       normal_sign * y, normal_sign * z);
        }
    }
    uint32_t south = hemisphere
                         ? UINT32_MAX
                         : add_vertex(&t, 0, 0, -rho, 0, 0, -normal_sign);
#define RING(j, i) (1u + ((j)-1u) * nu + ((i) % nu))
#define TRI(a, b, c)                                                           \
    (flip_winding ? add_triangle(&t, a, c, b) : add_triangle(&t, a, b, c))
    for (uint32_t i = 0; i < nu; i++)
        TRI(north, RING(1, i), RING(1, i + 1));
    for (uint32_t j = 1; j < rings; j++)
        for (uint32_t i = 0; i < nu; i++) {
            TRI(RING(j, i), RING(j + 1, i), RING(j + 1, i + 1));
            TRI(RING(j, i), RING(j + 1, i + 1), RING(j, i + 1));
        }
    if (!hemisphere)
        for (uint32_t i = 0; i < nu; i++)
            TRI(south, RING(rings, i + 1), RING(rings, i));
#undef TRI
#undef RING
    return t;
}

/* Flat n x n grid patch in z = 0, spacing h, normals +z. */
static test_mesh make_plane(uint32_t n, double h)
{
    test_mesh t = {0};
    for (uint32_t j = 0; j < n; j++)
        for (uint32_t i = 0; i < n; i++)
            add_vertex(&t, h * i, h * j, 0, 0, 0, 1);
    for (uint32_t j = 0; j + 1 < n; j++)
        for (uint32_t i = 0; i + 1 < n; i++) {
            uint32_t a = j * n + i;
            add_triangle(&t, a, a + 1, a + n + 1);
            add_triangle(&t, a, a + n + 1, a + n);
        }
    return t;
}

static double mean_edge_length(const test_mesh *t)
{
    double sum = 0;
    for (uint32_t f = 0; f < t->index_count; f++) {
        const float *a = t->positions + 3 * (size_t)t->indices[f];
        const float *b =
            t->positions + 3 * (size_t)t->indices[f % 3 == 2 ? f - 2 : f + 1];
        double d[3] = {a[0] - b[0], a[1] - b[1], a[2] - b[2]};
        sum += sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
    }
    return sum / t->index_count;
}

/* Deterministic standard normal deviates (xorshift64 + Box-Muller). */
static double gaussian(uint64_t *state)
{
    double u[2];
    for (int i = 0; i < 2; i++) {
        *state ^= *state << 13;
        *state ^= *state >> 7;
        *state ^= *state << 17;
        u[i] = ((double)(*state >> 11) + 0.5) / 9007199254740992.0;
    }
    return sqrt(-2.0 * log(u[0])) * cos(2 * PI * u[1]);
}

/* Moves every vertex along its normal by N(0, sigma^2), then replaces the
 * normals by area-weighted averages of the noisy face normals. */
static void add_normal_noise(test_mesh *t, double sigma, uint64_t seed)
{
    uint64_t state = seed;
    for (uint32_t v = 0; v < t->vertex_count; v++) {
        double g = sigma * gaussian(&state);
        for (uint32_t i = 0; i < 3; i++)
            t->positions[3 * v + i] += (float)(g * t->normals[3 * v + i]);
    }
    double *acc = calloc(3 * (size_t)t->vertex_count, sizeof *acc);
    assert_non_null(acc);
    for (uint32_t f = 0; f + 2 < t->index_count; f += 3) {
        const float *p0 = t->positions + 3 * (size_t)t->indices[f];
        const float *p1 = t->positions + 3 * (size_t)t->indices[f + 1];
        const float *p2 = t->positions + 3 * (size_t)t->indices[f + 2];
        double a[3] = {p1[0] - p0[0], p1[1] - p0[1], p1[2] - p0[2]};
        double b[3] = {p2[0] - p0[0], p2[1] - p0[1], p2[2] - p0[2]};
        double c[3] = {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2],
                       a[0] * b[1] - a[1] * b[0]}; /* length = 2 * area */
        for (int k = 0; k < 3; k++)
            for (int i = 0; i < 3; i++)
                acc[3 * (size_t)t->indices[f + (uint32_t)k] + (size_t)i] +=
                    c[i];
    }
    for (uint32_t v = 0; v < t->vertex_count; v++) {
        double *n = acc + 3 * (size_t)v;
        double len = sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
        for (uint32_t i = 0; i < 3; i++)
            t->normals[3 * v + i] = (float)(n[i] / len);
    }
    free(acc);
}

/* RMS over vertices of (k - expected) for both curvatures, over |expected|. */
static double rms_relative_to_constant(const float *k, uint32_t n,
                                       double expected)
{
    double e2 = 0;
    for (uint32_t i = 0; i < 2 * n; i++)
        e2 += (k[i] - expected) * (k[i] - expected);
    return sqrt(e2 / (2.0 * n)) / fabs(expected);
}

/* ---- tests ------------------------------------------------------------ */

typedef struct torus_errors {
    double h, k; /* RMS error / RMS analytic, mean and Gaussian curvature */
} torus_errors;

static torus_errors torus_error(const test_mesh *t, const float *k,
                                double major, double minor)
{
    double eh = 0, ek = 0, sh = 0, sk = 0;
    for (uint32_t i = 0; i < t->vertex_count; i++) {
        double v = torus_v(t->positions + 3 * i, major);
        double k_minor = -1.0 / minor,
               k_par = -cos(v) / (major + minor * cos(v));
        double h_true = 0.5 * (k_minor + k_par), g_true = k_minor * k_par;
        double h_est = 0.5 * ((double)k[2 * i] + k[2 * i + 1]);
        double g_est = (double)k[2 * i] * k[2 * i + 1];
        eh += (h_est - h_true) * (h_est - h_true);
        ek += (g_est - g_true) * (g_est - g_true);
        sh += h_true * h_true;
        sk += g_true * g_true;
    }
    torus_errors e = {sqrt(eh / sh), sqrt(ek / sk)};
    return e;
}

static void test_torus_matches_analytic(void **state)
{
    (void)state;
    test_mesh t = make_torus(3.0, 1.0, 128, 64);
    vcurv_stats st;
    float *k = curvatures(&t, 0.0f, 0, &st);
    assert_all_finite_and_ordered(k, t.vertex_count);
    torus_errors e = torus_error(&t, k, 3.0, 1.0);
    print_message("torus 128x64: H error %.4f %%, K error %.4f %% (RMS "
                  "relative), %.4f s\n",
                  100 * e.h, 100 * e.k, st.seconds);
    assert_true(e.h < 0.005);
    assert_true(e.k < 0.005);
    assert_int_equal(st.degenerate_faces, 0);
    assert_int_equal(st.isolated_vertices, 0);
    assert_int_equal(st.boundary_vertices, 0);
    free(k);
    free_mesh(&t);
}

/* Averaging tensor components without rotating them into the target frame
 * mixes the torus's two very different principal curvatures wherever the
 * frames of neighbours differ; with the rotation, the only error left is
 * the smoothing bias: Gaussian sigma = radius / 2 = 0.075 on curvature that
 * varies over the minor radius 1 gives a relative bias of order
 * sigma^2 = 0.6 %, so 2 % is a bound with margin. */
static void test_torus_smoothing_keeps_shape(void **state)
{
    (void)state;
    test_mesh t = make_torus(3.0, 1.0, 128, 64);
    vcurv_stats st;
    float *k = curvatures(&t, 0.15f, 2, &st);
    assert_all_finite_and_ordered(k, t.vertex_count);
    torus_errors e = torus_error(&t, k, 3.0, 1.0);
    print_message(
        "torus smoothed r=0.15: H error %.4f %%, K error %.4f %%, %.4f s\n",
        100 * e.h, 100 * e.k, st.seconds);
    assert_true(e.h < 0.02);
    assert_true(e.k < 0.02);
    free(k);
    free_mesh(&t);
}

static void test_threads_give_identical_results(void **state)
{
    (void)state;
    test_mesh t =
        make_torus(3.0, 1.0, 400, 200); /* enough faces for 2 threads */
    float *k1 = curvatures(&t, 0.0f, 1, NULL);
    float *k2 = curvatures(&t, 0.0f, 2, NULL);
    assert_memory_equal(k1, k2, sizeof(float) * 2 * t.vertex_count);
    free(k1);
    free(k2);
    k1 = curvatures(&t, 0.05f, 1, NULL);
    k2 = curvatures(&t, 0.05f, 2, NULL);
    assert_memory_equal(k1, k2, sizeof(float) * 2 * t.vertex_count);
    free(k1);
    free(k2);
    free_mesh(&t);
}

static void check_sphere(double normal_sign, bool flip_winding)
{
    const double rho = 2.5;
    test_mesh t = make_sphere(rho, 64, 32, normal_sign, flip_winding, false);
    vcurv_stats st;
    float *k = curvatures(&t, 0.0f, 0, &st);
    assert_all_finite_and_ordered(k, t.vertex_count);
    /* Exact normals on a sphere make every edge's normal difference exactly
     * e / rho, so the fit is exact up to float rounding. */
    double err =
        rms_relative_to_constant(k, t.vertex_count, -normal_sign / rho);
    print_message("sphere normals %+g winding %s: RMS relative error %.2e\n",
                  normal_sign, flip_winding ? "flipped" : "outward", err);
    assert_true(err < 1e-4);
    assert_int_equal(st.boundary_vertices, 0);
    assert_int_equal(st.degenerate_faces, 0);
    free(k);
    free_mesh(&t);
}

static void test_sphere_outward_is_convex(void **state)
{
    (void)state;
    check_sphere(+1.0, false);
}

static void test_sphere_inward_is_concave(void **state)
{
    (void)state;
    check_sphere(-1.0, false);
    check_sphere(-1.0, true);
}

/* Noise sigma = 5 % of the mean edge length h of a UV sphere (its edges
 * shrink towards the poles, ~10x on the first ring, which only makes the
 * raw estimate noisier there). Curvature noise grows as sigma / h^2
 * (docs/DESIGN.md section 3), so the raw estimate is far off; smoothing over
 * 3 h averages ~30 vertices' tensors and, the sphere's curvature being
 * constant, adds no bias. */
static void test_noisy_sphere_needs_smoothing(void **state)
{
    (void)state;
    const double rho = 1.0;
    test_mesh t = make_sphere(rho, 64, 32, 1.0, false, false);
    double h = mean_edge_length(&t);
    add_normal_noise(&t, 0.05 * h, 12345u);
    float *raw = curvatures(&t, 0.0f, 0, NULL);
    const float radius_in_edges = 3.0f;
    float *smooth = curvatures(&t, radius_in_edges * (float)h, 0, NULL);
    assert_all_finite_and_ordered(raw, t.vertex_count);
    assert_all_finite_and_ordered(smooth, t.vertex_count);
    double e_raw = rms_relative_to_constant(raw, t.vertex_count, -1.0 / rho);
    double e_smooth =
        rms_relative_to_constant(smooth, t.vertex_count, -1.0 / rho);
    print_message(
        "noisy sphere (h = %.4f): raw %.1f %%, smoothed over %.0f h %.1f %%\n",
        h, 100 * e_raw, (double)radius_in_edges, 100 * e_smooth);
    assert_true(e_smooth < 0.10);
    assert_true(e_raw > 3.0 * e_smooth);
    free(raw);
    free(smooth);
    free_mesh(&t);
}

static void test_plane_patch_is_flat(void **state)
{
    (void)state;
    const uint32_t n = 20;
    test_mesh t = make_plane(n, 0.1);
    vcurv_stats st;
    float *k = curvatures(&t, 0.0f, 0, &st);
    for (uint32_t i = 0; i < 2 * t.vertex_count; i++)
        assert_true(fabsf(k[i]) < 1e-4f);
    assert_int_equal(st.boundary_vertices, 4 * (n - 1));
    free(k);
    k = curvatures(&t, 0.35f, 0, &st);
    for (uint32_t i = 0; i < 2 * t.vertex_count; i++)
        assert_true(fabsf(k[i]) < 1e-4f);
    free(k);
    free_mesh(&t);
}

static void test_hemisphere_rim_is_estimated(void **state)
{
    (void)state;
    const double rho = 1.5;
    const uint32_t nu = 48;
    test_mesh t = make_sphere(rho, nu, 24, 1.0, false, true);
    vcurv_stats st;
    float *k = curvatures(&t, 0.0f, 0, &st);
    assert_all_finite_and_ordered(k, t.vertex_count);
    assert_int_equal(st.boundary_vertices, nu); /* the ring at z = 0 */
    /* Each face's fit is exact with exact normals, rim included. */
    assert_true(rms_relative_to_constant(k, t.vertex_count, -1.0 / rho) < 1e-4);
    free(k);
    free_mesh(&t);
}

static void test_degenerate_and_isolated_are_finite(void **state)
{
    (void)state;
    const double rho = 2.0;
    test_mesh t = make_sphere(rho, 32, 16, 1.0, false, false);
    uint32_t sphere_vertices = t.vertex_count;
    add_triangle(&t, 5, 5, 9);                     /* repeated index */
    uint32_t a = add_vertex(&t, 5, 0, 0, 0, 0, 1); /* collinear */
    uint32_t b = add_vertex(&t, 6, 1, 0, 0, 0, 1);
    uint32_t c = add_vertex(&t, 7, 2, 0, 0, 0, 1);
    add_triangle(&t, a, b, c);
    uint32_t d =
        add_vertex(&t, 8, 8, 8, 0, 0, 1); /* three corners at one point */
    uint32_t e = add_vertex(&t, 8, 8, 8, 1, 0, 0);
    uint32_t f = add_vertex(&t, 8, 8, 8, 0, 1, 0);
    add_triangle(&t, d, e, f);
    add_vertex(&t, 1, 2, 3, 0, 0, 1);          /* unreferenced */
    add_vertex(&t, NAN, INFINITY, 0, 0, 0, 0); /* unreferenced garbage */
    add_vertex(&t, 0, 0, 0, NAN, NAN, NAN);
    vcurv_stats st;
    float *k = curvatures(&t, 0.0f, 0, &st);
    assert_all_finite_and_ordered(k, t.vertex_count);
    assert_int_equal(st.degenerate_faces, 3);
    assert_int_equal(st.isolated_vertices, t.vertex_count - sphere_vertices);
    for (uint32_t v = sphere_vertices; v < t.vertex_count; v++) {
        assert_true(k[2 * v] == 0.0f);
        assert_true(k[2 * v + 1] == 0.0f);
    }
    /* The skipped faces must not disturb the sphere. */
    assert_true(rms_relative_to_constant(k, sphere_vertices, -1.0 / rho) <
                1e-4);
    free(k);
    k = curvatures(&t, 0.5f, 0, &st);
    assert_all_finite_and_ordered(k, t.vertex_count);
    free(k);
    free_mesh(&t);
}

static void test_non_manifold_is_finite(void **state)
{
    (void)state;
    test_mesh t = {0};
    /* Three "book pages" on the edge 0-1, normals of the pages' mean. */
    uint32_t v0 = add_vertex(&t, 0, 0, 0, 0, 0, 1);
    uint32_t v1 = add_vertex(&t, 1, 0, 0, 0, 0, 1);
    uint32_t p0 = add_vertex(&t, 0.5, 1, 0, 0, 0, 1);
    uint32_t p1 = add_vertex(&t, 0.5, -0.5, 0.8, 0, -0.8, -0.5);
    uint32_t p2 = add_vertex(&t, 0.5, -0.5, -0.8, 0, 0.8, -0.5);
    add_triangle(&t, v0, v1, p0);
    add_triangle(&t, v1, v0, p1);
    add_triangle(&t, v0, v1, p2);
    /* A bow-tie vertex: two triangles touching only at vertex 5. */
    uint32_t c = add_vertex(&t, 3, 0, 0, 0, 0, 1);
    uint32_t q0 = add_vertex(&t, 4, 1, 0.2f, 0, 0, 1);
    uint32_t q1 = add_vertex(&t, 4, -1, 0.3f, 0, 0, 1);
    uint32_t q2 = add_vertex(&t, 2, 1, -0.2f, 0, 0, 1);
    uint32_t q3 = add_vertex(&t, 2, -1, 0.1f, 0, 0, 1);
    add_triangle(&t, c, q1, q0);
    add_triangle(&t, c, q2, q3);
    vcurv_stats st;
    for (int pass = 0; pass < 2; pass++) {
        float *k = curvatures(&t, pass ? 2.0f : 0.0f, 0, &st);
        assert_all_finite_and_ordered(k, t.vertex_count);
        free(k);
    }
    /* every vertex touches an edge with one face; edge 0-1 has three */
    assert_int_equal(st.boundary_vertices, t.vertex_count);
    assert_int_equal(st.isolated_vertices, 0);
    free_mesh(&t);
}

static void test_invalid_arguments_are_refused(void **state)
{
    (void)state;
    test_mesh t = make_plane(3, 1.0);
    float k[18];
    char err[128];
    vcurv_mesh m = view_of(&t);
    m.index_count = 4;
    err[0] = 0;
    assert_false(vcurv_compute(&m, NULL, k, NULL, err, sizeof err));
    assert_true(strlen(err) > 0);
    m = view_of(&t);
    t.indices[4] = 9; /* vertex_count is 9 */
    err[0] = 0;
    assert_false(vcurv_compute(&m, NULL, k, NULL, err, sizeof err));
    assert_non_null(strstr(err, "out of range"));
    t.indices[4] = 1;
    vcurv_desc d = {.smooth_radius = -1.0f};
    assert_false(vcurv_compute(&m, &d, k, NULL, NULL, 0));
    d = (vcurv_desc){.weld_tolerance = -1.0f};
    assert_false(vcurv_compute(&m, &d, k, NULL, NULL, 0));
    d.weld_tolerance = NAN;
    assert_false(vcurv_compute(&m, &d, k, NULL, NULL, 0));
    assert_false(vcurv_compute(NULL, NULL, k, NULL, err, sizeof err));
    assert_true(vcurv_compute(&m, NULL, k, NULL, err, sizeof err));
    vcurv_mesh empty = {0};
    assert_true(vcurv_compute(&empty, NULL, k, NULL, err, sizeof err));
    free_mesh(&t);
}

/* ---- welding ---------------------------------------------------------- */

/* Flat-shaded copy of t: three vertices per face, each with the face's
 * normal, oriented like the face's given normals. */
static test_mesh flat_shaded(const test_mesh *t)
{
    test_mesh f = {0};
    for (uint32_t i = 0; i + 2 < t->index_count; i += 3) {
        const float *p[3], *n[3];
        for (int c = 0; c < 3; c++) {
            p[c] = t->positions + 3 * (size_t)t->indices[i + (uint32_t)c];
            n[c] = t->normals + 3 * (size_t)t->indices[i + (uint32_t)c];
        }
        double a[3], b[3], cr[3];
        for (int k = 0; k < 3; k++) {
            a[k] = (double)p[1][k] - p[0][k];
            b[k] = (double)p[2][k] - p[0][k];
        }
        cr[0] = a[1] * b[2] - a[2] * b[1];
        cr[1] = a[2] * b[0] - a[0] * b[2];
        cr[2] = a[0] * b[1] - a[1] * b[0];
        double len = sqrt(cr[0] * cr[0] + cr[1] * cr[1] + cr[2] * cr[2]);
        double s = cr[0] * (n[0][0] + n[1][0] + n[2][0]) +
                               cr[1] * (n[0][1] + n[1][1] + n[2][1]) +
                               cr[2] * (n[0][2] + n[1][2] + n[2][2]) <
                           0
                       ? -1.0 / len
                       : 1.0 / len;
        uint32_t v[3];
        for (int c = 0; c < 3; c++)
            v[c] = add_vertex(&f, p[c][0], p[c][1], p[c][2], s * cr[0],
                              s * cr[1], s * cr[2]);
        add_triangle(&f, v[0], v[1], v[2]);
    }
    return f;
}

/* Unit cube [-1, 1]^3 as 6 quads of 4 own vertices (24), outward normals
 * and winding. */
static test_mesh make_flat_cube(void)
{
    test_mesh t = {0};
    for (int axis = 0; axis < 3; axis++)
        for (int sign = -1; sign <= 1; sign += 2) {
            int u = (axis + 1) % 3, w = (axis + 2) % 3;
            uint32_t v[4];
            for (int c = 0; c < 4; c++) {
                double p[3], n[3] = {0, 0, 0};
                p[axis] = sign;
                p[u] = (c == 1 || c == 2) ? 1 : -1;
                p[w] = (c >= 2) ? 1 : -1;
                n[axis] = sign;
                v[c] = add_vertex(&t, p[0], p[1], p[2], n[0], n[1], n[2]);
            }
            if (sign > 0) {
                add_triangle(&t, v[0], v[1], v[2]);
                add_triangle(&t, v[0], v[2], v[3]);
            } else {
                add_triangle(&t, v[0], v[2], v[1]);
                add_triangle(&t, v[0], v[3], v[2]);
            }
        }
    return t;
}

/* Every vertex of the flat cube is a corner: split, each copy sees its own
 * flat face (0, 0); welded, 8 corners whose normal is the mean of three
 * faces and whose faces bend over the edges: convex, so k2 < 0, and every
 * copy of a corner the same values. */
static void test_flat_cube_needs_welding(void **state)
{
    (void)state;
    test_mesh t = make_flat_cube();
    assert_int_equal(t.vertex_count, 24);
    vcurv_stats st;
    float *split = curvatures_weld(&t, 0.0f, 0, true, &st);
    assert_int_equal(st.welded_vertices, 0);
    for (uint32_t i = 0; i < 2 * t.vertex_count; i++)
        assert_true(split[i] == 0.0f);
    float *welded = curvatures(&t, 0.0f, 0, &st);
    assert_all_finite_and_ordered(welded, t.vertex_count);
    assert_int_equal(st.welded_vertices, 24 - 8);
    assert_int_equal(st.boundary_vertices, 0);
    assert_int_equal(st.isolated_vertices, 0);
    for (uint32_t v = 0; v < t.vertex_count; v++) {
        const float *p = t.positions + 3 * v;
        assert_true(welded[2 * v + 1] < -0.1f);
        for (uint32_t u = 0; u < v; u++)
            if (memcmp(p, t.positions + 3 * u, 3 * sizeof(float)) == 0) {
                assert_true(welded[2 * u] == welded[2 * v]);
                assert_true(welded[2 * u + 1] == welded[2 * v + 1]);
            }
    }
    print_message("flat cube welded: corner k1 %.3f k2 %.3f\n",
                  (double)welded[0], (double)welded[1]);
    free(split);
    free(welded);
    free_mesh(&t);
}

/* Icosphere of radius rho: an icosahedron with each face subdivided
 * `levels` times, vertices projected onto the sphere, shared, normals p /
 * rho (the caller makes it flat-shaded). */
static test_mesh make_icosphere(double rho, int levels)
{
    test_mesh t = {0};
    const double g = (1.0 + sqrt(5.0)) / 2.0;
    const double base[12][3] = {{-1, g, 0}, {1, g, 0}, {-1, -g, 0}, {1, -g, 0},
                                {0, -1, g}, {0, 1, g}, {0, -1, -g}, {0, 1, -g},
                                {g, 0, -1}, {g, 0, 1}, {-g, 0, -1}, {-g, 0, 1}};
    static const uint32_t faces[20][3] = {
        {0, 11, 5}, {0, 5, 1},  {0, 1, 7},   {0, 7, 10}, {0, 10, 11},
        {1, 5, 9},  {5, 11, 4}, {11, 10, 2}, {10, 7, 6}, {7, 1, 8},
        {3, 9, 4},  {3, 4, 2},  {3, 2, 6},   {3, 6, 8},  {3, 8, 9},
        {4, 9, 5},  {2, 4, 11}, {6, 2, 10},  {8, 6, 7},  {9, 8, 1}};
    /* Each face as a triangular grid of n + 1 points per side. */
    const uint32_t n = 1u << levels;
    for (int f = 0; f < 20; f++) {
        const double *a = base[faces[f][0]], *b = base[faces[f][1]],
                     *c = base[faces[f][2]];
        uint32_t first = t.vertex_count;
        for (uint32_t i = 0; i <= n; i++)
            for (uint32_t j = 0; j <= n - i; j++) {
                double p[3], len = 0;
                for (int k = 0; k < 3; k++) {
                    p[k] = a[k] + (b[k] - a[k]) * i / n + (c[k] - a[k]) * j / n;
                    len += p[k] * p[k];
                }
                len = sqrt(len);
                add_vertex(&t, rho * p[0] / len, rho * p[1] / len,
                           rho * p[2] / len, p[0] / len, p[1] / len,
                           p[2] / len);
            }
#define GRID(i, j) (first + (i) * (n + 1) - (i) * ((i)-1) / 2 + (j))
        for (uint32_t i = 0; i < n; i++)
            for (uint32_t j = 0; j < n - i; j++) {
                add_triangle(&t, GRID(i, j), GRID(i + 1, j), GRID(i, j + 1));
                if (j + 1 < n - i)
                    add_triangle(&t, GRID(i + 1, j), GRID(i + 1, j + 1),
                                 GRID(i, j + 1));
            }
#undef GRID
    }
    return t;
}

/* A flat-shaded icosphere (3 vertices per face) welded: the face normals'
 * area-weighted mean at each vertex approximates the sphere's normal, the
 * normal differences along edges its curvature. Mean curvature averaged
 * over vertices within 10 % of -1/rho (the discrete estimate is exact only
 * in the limit); split, everything is 0. The grid's duplicates along the
 * icosahedron's edges are welded as well. */
static void test_flat_icosphere_welded_is_a_sphere(void **state)
{
    (void)state;
    const double rho = 1.5;
    test_mesh smooth = make_icosphere(rho, 3);
    test_mesh t = flat_shaded(&smooth);
    vcurv_stats st;
    float *split = curvatures_weld(&t, 0.0f, 0, true, &st);
    for (uint32_t i = 0; i < 2 * t.vertex_count; i++)
        assert_true(fabsf(split[i]) < 1e-4f);
    float *k = curvatures(&t, 0.0f, 0, &st);
    assert_all_finite_and_ordered(k, t.vertex_count);
    assert_int_equal(st.boundary_vertices, 0);
    assert_int_equal(st.welded_vertices, t.vertex_count - (10 * 64 + 2));
    double h_sum = 0, h_min = INFINITY, h_max = -INFINITY;
    for (uint32_t v = 0; v < t.vertex_count; v++) {
        double h = 0.5 * ((double)k[2 * v] + k[2 * v + 1]);
        h_sum += h;
        h_min = fmin(h_min, h);
        h_max = fmax(h_max, h);
    }
    double mean = h_sum / t.vertex_count;
    print_message("flat icosphere (%u faces) welded: mean H %.4f (-1/rho "
                  "%.4f), range [%.4f, %.4f]\n",
                  t.index_count / 3, mean, -1.0 / rho, h_min, h_max);
    assert_true(fabs(mean * rho + 1.0) < 0.10);
    assert_true(h_max < 0.0); /* convex everywhere */
    free(split);
    free(k);
    free_mesh(&t);
    free_mesh(&smooth);
}

/* Welding leaves a mesh with nothing to merge as it was (bit for bit, with
 * and without smoothing), and a UV sphere whose seam is split into two
 * copies with equal normals gives the shared sphere's values to rounding. */
static void test_weld_keeps_smooth_meshes(void **state)
{
    (void)state;
    test_mesh t = make_torus(3.0, 1.0, 96, 48);
    for (int pass = 0; pass < 2; pass++) {
        float r = pass ? 0.2f : 0.0f;
        vcurv_stats st;
        float *a = curvatures_weld(&t, r, 0, true, NULL);
        float *b = curvatures(&t, r, 0, &st);
        assert_int_equal(st.welded_vertices, 0);
        assert_memory_equal(a, b, sizeof(float) * 2 * t.vertex_count);
        free(a);
        free(b);
    }
    free_mesh(&t);

    const double rho = 2.0;
    const uint32_t nu = 48, nv = 24;
    test_mesh shared = make_sphere(rho, nu, nv, 1.0, false, false);
    /* The same sphere with a seam: ring vertex i = 0 duplicated for the
     * faces that close the ring (i = nu), as a texture seam does. */
    test_mesh seam = {0};
    for (uint32_t v = 0; v < shared.vertex_count; v++) {
        const float *p = shared.positions + 3 * v, *n = shared.normals + 3 * v;
        add_vertex(&seam, p[0], p[1], p[2], n[0], n[1], n[2]);
    }
    uint32_t copy0 = seam.vertex_count;
    for (uint32_t j = 1; j < nv; j++) {
        uint32_t v = 1 + (j - 1) * nu;
        const float *p = shared.positions + 3 * v, *n = shared.normals + 3 * v;
        add_vertex(&seam, p[0], p[1], p[2], n[0], n[1], n[2]);
    }
    for (uint32_t f = 0; f < shared.index_count; f += 3) {
        uint32_t idx[3];
        /* a face that uses ring column 0 together with column nu - 1 */
        bool closes = false;
        for (int c = 0; c < 3; c++) {
            uint32_t v = shared.indices[f + (uint32_t)c];
            closes |= v >= 1 && v < 1 + (nv - 1) * nu && (v - 1) % nu == nu - 1;
        }
        for (int c = 0; c < 3; c++) {
            uint32_t v = shared.indices[f + (uint32_t)c];
            idx[c] =
                closes && v >= 1 && v < 1 + (nv - 1) * nu && (v - 1) % nu == 0
                    ? copy0 + (v - 1) / nu
                    : v;
        }
        add_triangle(&seam, idx[0], idx[1], idx[2]);
    }
    vcurv_stats st;
    float *split = curvatures_weld(&seam, 0.0f, 0, true, &st);
    /* split: both seam columns and the two poles are on the boundary */
    assert_int_equal(st.boundary_vertices, 2 * (nv - 1) + 2);
    float *a = curvatures(&shared, 0.0f, 0, NULL);
    float *b = curvatures(&seam, 0.0f, 0, &st);
    assert_int_equal(st.welded_vertices, nv - 1);
    assert_int_equal(st.boundary_vertices, 0);
    double max_diff = 0;
    for (uint32_t v = 0; v < seam.vertex_count; v++) {
        uint32_t s = v < copy0 ? v : 1 + (v - copy0) * nu;
        for (int i = 0; i < 2; i++)
            max_diff = fmax(max_diff, fabs((double)b[2 * v + (uint32_t)i] -
                                           a[2 * s + (uint32_t)i]));
    }
    print_message("seam sphere welded vs shared: max |dk| %.2e\n", max_diff);
    assert_true(max_diff * rho < 1e-6);
    free(split);
    free(a);
    free(b);
    free_mesh(&seam);
    free_mesh(&shared);
}

/* Ground truth for the smoothing's work on a flat grid: the walk from a
 * vertex reaches every grid vertex of its disc (a convex region of the
 * grid), so its visits are the vertices within the radius, counted here by
 * brute force with the same float comparison. */
static double disc_pairs(const test_mesh *t, float radius)
{
    double sum = 0;
    float r2 = radius * radius;
    for (uint32_t a = 0; a < t->vertex_count; a++)
        for (uint32_t b = 0; b < t->vertex_count; b++) {
            const float *p = t->positions + 3 * (size_t)a;
            const float *q = t->positions + 3 * (size_t)b;
            float d[3] = {p[0] - q[0], p[1] - q[1], p[2] - q[2]};
            sum += d[0] * d[0] + d[1] * d[1] + d[2] * d[2] <= r2;
        }
    return sum;
}

static vcurv_stats smooth_work(const test_mesh *t, float radius, double bound)
{
    vcurv_mesh m = view_of(t);
    vcurv_desc d = {.smooth_radius = radius, .max_smooth_visits = bound};
    vcurv_stats st;
    memset(&st, 0xff, sizeof st);
    char err[256] = "";
    assert_true(vcurv_smooth_work(&m, &d, &st, err, sizeof err));
    return st;
}

static void test_smooth_work_estimate(void **state)
{
    (void)state;
    /* 256 vertices: every one is sampled, so the estimate is exact. No
       grid distance equals 3.5 spacings (i^2 + j^2 = 12.25 has no integer
       solution), so the float comparison decides no tie. */
    test_mesh small = make_plane(16, 0.1);
    float r = 0.35f;
    vcurv_stats st = smooth_work(&small, r, 0);
    assert_true(st.smooth_visits == disc_pairs(&small, r));
    assert_int_equal(st.estimated_vertices, 256);
    assert_true(st.smooth_visits_bound == VCURV_MAX_SMOOTH_VISITS);
    assert_false(st.over_bound);
    free_mesh(&small);
    /* 4096 vertices, 256 sampled: within a few percent. */
    test_mesh big = make_plane(64, 0.1);
    r = 0.55f;
    double exact = disc_pairs(&big, r);
    st = smooth_work(&big, r, 0);
    print_message("  smoothing work: estimated %.0f, exact %.0f\n",
                  st.smooth_visits, exact);
    assert_true(fabs(st.smooth_visits / exact - 1) < 0.05);
    /* No smoothing, no work. */
    st = smooth_work(&big, 0, 0);
    assert_true(st.smooth_visits == 0);
    assert_false(st.over_bound);
    free_mesh(&big);
}

static void test_smooth_over_bound_is_refused(void **state)
{
    (void)state;
    test_mesh t = make_plane(64, 0.1);
    float r = 0.55f;
    double exact = disc_pairs(&t, r);
    vcurv_mesh m = view_of(&t);
    float *k = malloc(sizeof(float) * 2 * t.vertex_count);
    assert_non_null(k);
    for (uint32_t i = 0; i < 2 * t.vertex_count; i++)
        k[i] = 42.0f;
    /* Over a bound of half the work: refused, output untouched. */
    vcurv_desc d = {.smooth_radius = r, .max_smooth_visits = exact / 2};
    vcurv_stats st = {0};
    char err[256] = "";
    assert_false(vcurv_compute(&m, &d, k, &st, err, sizeof err));
    print_message("  %s\n", err);
    assert_non_null(strstr(err, "smooth_radius 0.55"));
    assert_non_null(strstr(err, "bound"));
    assert_true(st.over_bound);
    assert_true(st.smooth_visits > exact / 2);
    for (uint32_t i = 0; i < 2 * t.vertex_count; i++)
        assert_true(k[i] == 42.0f);
    /* Under a bound of twice the work: computed. */
    d.max_smooth_visits = 2 * exact;
    assert_true(vcurv_compute(&m, &d, k, &st, err, sizeof err));
    assert_false(st.over_bound);
    assert_true(k[0] != 42.0f);
    d.max_smooth_visits = -1; /* a bad bound is a bad argument */
    assert_false(vcurv_compute(&m, &d, k, &st, err, sizeof err));
    assert_non_null(strstr(err, "max_smooth_visits"));
    free(k);
    free_mesh(&t);
    /* The default bound: a radius covering a 50k-vertex grid means every
       vertex visits every other, 2.5e9 > 1e9. The estimate stops sampling
       once it is over, so this is quick. */
    t = make_plane(224, 0.01);
    vcurv_stats big = smooth_work(&t, 100.0f, 0);
    assert_true(big.over_bound);
    assert_true(big.smooth_visits > VCURV_MAX_SMOOTH_VISITS);
    assert_true(big.smooth_visits <= (double)t.vertex_count * t.vertex_count);
    free_mesh(&t);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_torus_matches_analytic),
        cmocka_unit_test(test_torus_smoothing_keeps_shape),
        cmocka_unit_test(test_threads_give_identical_results),
        cmocka_unit_test(test_sphere_outward_is_convex),
        cmocka_unit_test(test_sphere_inward_is_concave),
        cmocka_unit_test(test_noisy_sphere_needs_smoothing),
        cmocka_unit_test(test_plane_patch_is_flat),
        cmocka_unit_test(test_hemisphere_rim_is_estimated),
        cmocka_unit_test(test_degenerate_and_isolated_are_finite),
        cmocka_unit_test(test_non_manifold_is_finite),
        cmocka_unit_test(test_invalid_arguments_are_refused),
        cmocka_unit_test(test_flat_cube_needs_welding),
        cmocka_unit_test(test_flat_icosphere_welded_is_a_sphere),
        cmocka_unit_test(test_weld_keeps_smooth_meshes),
        cmocka_unit_test(test_smooth_work_estimate),
        cmocka_unit_test(test_smooth_over_bound_is_refused),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
