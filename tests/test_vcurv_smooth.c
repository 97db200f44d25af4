/* test_vcurv_smooth.c - per-vertex curvature (src/tools/vcurv) smoothed
 * over a radius, against closed forms.
 *
 * WHAT IT TESTS
 *   A noisy sphere with and without smoothing (smoothing brings it within
 *   10 %, the raw estimate at least 3x worse); smoothing on the torus
 *   (tensors must be rotated before averaging: H and K within 2 %). The
 *   smoothing's work estimate against a brute-force count of disc vertices
 *   on a flat grid (exact when every vertex is sampled), and a radius over
 *   the bound refused with the output untouched. Meshes from
 *   support/vcurv_meshes.c; unsmoothed curvature: test_vcurv.c.
 *
 * WHAT IT DOES NOT
 *   Time anything.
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
#include "vcurv_meshes.h"

#define PI 3.14159265358979323846

static double mean_edge_length(const th_mesh *t)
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
static void add_normal_noise(th_mesh *t, double sigma, uint64_t seed)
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

/* Averaging tensor components without rotating them into the target frame
 * mixes the torus's two very different principal curvatures wherever the
 * frames of neighbours differ; with the rotation, the only error left is
 * the smoothing bias: Gaussian sigma = radius / 2 = 0.075 on curvature that
 * varies over the minor radius 1 gives a relative bias of order
 * sigma^2 = 0.6 %, so 2 % is a bound with margin. */
static void test_torus_smoothing_keeps_shape(void **state)
{
    (void)state;
    th_mesh t = th_torus_mesh(3.0, 1.0, 128, 64);
    vcurv_stats st;
    float *k = th_curvatures(&t, 0.15f, 2, &st);
    th_assert_finite_ordered(k, t.vertex_count);
    th_torus_errors e = th_torus_error(&t, k, 3.0, 1.0);
    print_message(
        "torus smoothed r=0.15: H error %.4f %%, K error %.4f %%, %.4f s\n",
        100 * e.h, 100 * e.k, st.seconds);
    assert_true(e.h < 0.02);
    assert_true(e.k < 0.02);
    free(k);
    th_mesh_free(&t);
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
    th_mesh t = th_sphere_mesh(rho, 64, 32, 1.0, false, false);
    double h = mean_edge_length(&t);
    add_normal_noise(&t, 0.05 * h, 12345u);
    float *raw = th_curvatures(&t, 0.0f, 0, NULL);
    const float radius_in_edges = 3.0f;
    float *smooth = th_curvatures(&t, radius_in_edges * (float)h, 0, NULL);
    th_assert_finite_ordered(raw, t.vertex_count);
    th_assert_finite_ordered(smooth, t.vertex_count);
    double e_raw = th_rms_relative(raw, t.vertex_count, -1.0 / rho);
    double e_smooth = th_rms_relative(smooth, t.vertex_count, -1.0 / rho);
    print_message(
        "noisy sphere (h = %.4f): raw %.1f %%, smoothed over %.0f h %.1f %%\n",
        h, 100 * e_raw, (double)radius_in_edges, 100 * e_smooth);
    assert_true(e_smooth < 0.10);
    assert_true(e_raw > 3.0 * e_smooth);
    free(raw);
    free(smooth);
    th_mesh_free(&t);
}

/* Ground truth for the smoothing's work on a flat grid: the walk from a
 * vertex reaches every grid vertex of its disc (a convex region of the
 * grid), so its visits are the vertices within the radius, counted here by
 * brute force with the same float comparison. */
static double disc_pairs(const th_mesh *t, float radius)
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

static vcurv_stats smooth_work(const th_mesh *t, float radius, double bound)
{
    vcurv_mesh m = th_mesh_view(t);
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
    th_mesh small = th_plane_mesh(16, 0.1);
    float r = 0.35f;
    vcurv_stats st = smooth_work(&small, r, 0);
    assert_true(st.smooth_visits == disc_pairs(&small, r));
    assert_int_equal(st.estimated_vertices, 256);
    assert_true(st.smooth_visits_bound == VCURV_MAX_SMOOTH_VISITS);
    assert_false(st.over_bound);
    th_mesh_free(&small);
    /* 4096 vertices, 256 sampled: within a few percent. */
    th_mesh big = th_plane_mesh(64, 0.1);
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
    th_mesh_free(&big);
}

static void test_smooth_over_bound_is_refused(void **state)
{
    (void)state;
    th_mesh t = th_plane_mesh(64, 0.1);
    float r = 0.55f;
    double exact = disc_pairs(&t, r);
    vcurv_mesh m = th_mesh_view(&t);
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
    th_mesh_free(&t);
    /* The default bound: a radius covering a 50k-vertex grid means every
       vertex visits every other, 2.5e9 > 1e9. The estimate stops sampling
       once it is over, so this is quick. */
    t = th_plane_mesh(224, 0.01);
    vcurv_stats big = smooth_work(&t, 100.0f, 0);
    assert_true(big.over_bound);
    assert_true(big.smooth_visits > VCURV_MAX_SMOOTH_VISITS);
    assert_true(big.smooth_visits <= (double)t.vertex_count * t.vertex_count);
    th_mesh_free(&t);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_torus_smoothing_keeps_shape),
        cmocka_unit_test(test_noisy_sphere_needs_smoothing),
        cmocka_unit_test(test_smooth_work_estimate),
        cmocka_unit_test(test_smooth_over_bound_is_refused),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
