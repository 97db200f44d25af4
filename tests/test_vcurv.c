/* test_vcurv.c - per-vertex curvature (src/tools/vcurv) against closed
 * forms, unsmoothed.
 *
 * WHAT IT TESTS
 *   Meshes generated here (support/vcurv_meshes.c), ground truth from
 *   geometry (docs/DESIGN.md sections 1 and 3): a torus (R = 3, r = 1) with
 *   exact normals against k_minor = -1/r, k_parallel = -cos v / (R + r cos
 *   v) (H and K within 0.5 % RMS); spheres with outward normals (-1/rho)
 *   and inward normals (+1/rho); a flat patch (0), a hemisphere with its
 *   open rim; degenerate, isolated and non-manifold input (finite output,
 *   right counts); invalid arguments; the same result on 1 and 2 threads.
 *   Smoothing: test_vcurv_smooth.c; welding by position: test_vcurv_weld.c.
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
#include "vcurv_meshes.h"

static void test_torus_matches_analytic(void **state)
{
    (void)state;
    th_mesh t = th_torus_mesh(3.0, 1.0, 128, 64);
    vcurv_stats st;
    float *k = th_curvatures(&t, 0.0f, 0, &st);
    th_assert_finite_ordered(k, t.vertex_count);
    th_torus_errors e = th_torus_error(&t, k, 3.0, 1.0);
    print_message("torus 128x64: H error %.4f %%, K error %.4f %% (RMS "
                  "relative), %.4f s\n",
                  100 * e.h, 100 * e.k, st.seconds);
    assert_true(e.h < 0.005);
    assert_true(e.k < 0.005);
    assert_int_equal(st.degenerate_faces, 0);
    assert_int_equal(st.isolated_vertices, 0);
    assert_int_equal(st.boundary_vertices, 0);
    free(k);
    th_mesh_free(&t);
}

static void test_threads_give_identical_results(void **state)
{
    (void)state;
    th_mesh t =
        th_torus_mesh(3.0, 1.0, 400, 200); /* enough faces for 2 threads */
    float *k1 = th_curvatures(&t, 0.0f, 1, NULL);
    float *k2 = th_curvatures(&t, 0.0f, 2, NULL);
    assert_memory_equal(k1, k2, sizeof(float) * 2 * t.vertex_count);
    free(k1);
    free(k2);
    k1 = th_curvatures(&t, 0.05f, 1, NULL);
    k2 = th_curvatures(&t, 0.05f, 2, NULL);
    assert_memory_equal(k1, k2, sizeof(float) * 2 * t.vertex_count);
    free(k1);
    free(k2);
    th_mesh_free(&t);
}

static void check_sphere(double normal_sign, bool flip_winding)
{
    const double rho = 2.5;
    th_mesh t = th_sphere_mesh(rho, 64, 32, normal_sign, flip_winding, false);
    vcurv_stats st;
    float *k = th_curvatures(&t, 0.0f, 0, &st);
    th_assert_finite_ordered(k, t.vertex_count);
    /* Exact normals on a sphere make every edge's normal difference exactly
     * e / rho, so the fit is exact up to float rounding. */
    double err = th_rms_relative(k, t.vertex_count, -normal_sign / rho);
    print_message("sphere normals %+g winding %s: RMS relative error %.2e\n",
                  normal_sign, flip_winding ? "flipped" : "outward", err);
    assert_true(err < 1e-4);
    assert_int_equal(st.boundary_vertices, 0);
    assert_int_equal(st.degenerate_faces, 0);
    free(k);
    th_mesh_free(&t);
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

static void test_plane_patch_is_flat(void **state)
{
    (void)state;
    const uint32_t n = 20;
    th_mesh t = th_plane_mesh(n, 0.1);
    vcurv_stats st;
    float *k = th_curvatures(&t, 0.0f, 0, &st);
    for (uint32_t i = 0; i < 2 * t.vertex_count; i++)
        assert_true(fabsf(k[i]) < 1e-4f);
    assert_int_equal(st.boundary_vertices, 4 * (n - 1));
    free(k);
    k = th_curvatures(&t, 0.35f, 0, &st);
    for (uint32_t i = 0; i < 2 * t.vertex_count; i++)
        assert_true(fabsf(k[i]) < 1e-4f);
    free(k);
    th_mesh_free(&t);
}

static void test_hemisphere_rim_is_estimated(void **state)
{
    (void)state;
    const double rho = 1.5;
    const uint32_t nu = 48;
    th_mesh t = th_sphere_mesh(rho, nu, 24, 1.0, false, true);
    vcurv_stats st;
    float *k = th_curvatures(&t, 0.0f, 0, &st);
    th_assert_finite_ordered(k, t.vertex_count);
    assert_int_equal(st.boundary_vertices, nu); /* the ring at z = 0 */
    /* Each face's fit is exact with exact normals, rim included. */
    assert_true(th_rms_relative(k, t.vertex_count, -1.0 / rho) < 1e-4);
    free(k);
    th_mesh_free(&t);
}

static void test_degenerate_and_isolated_are_finite(void **state)
{
    (void)state;
    const double rho = 2.0;
    th_mesh t = th_sphere_mesh(rho, 32, 16, 1.0, false, false);
    uint32_t sphere_vertices = t.vertex_count;
    th_mesh_triangle(&t, 5, 5, 9);                     /* repeated index */
    uint32_t a = th_mesh_vertex(&t, 5, 0, 0, 0, 0, 1); /* collinear */
    uint32_t b = th_mesh_vertex(&t, 6, 1, 0, 0, 0, 1);
    uint32_t c = th_mesh_vertex(&t, 7, 2, 0, 0, 0, 1);
    th_mesh_triangle(&t, a, b, c);
    uint32_t d =
        th_mesh_vertex(&t, 8, 8, 8, 0, 0, 1); /* three corners at one point */
    uint32_t e = th_mesh_vertex(&t, 8, 8, 8, 1, 0, 0);
    uint32_t f = th_mesh_vertex(&t, 8, 8, 8, 0, 1, 0);
    th_mesh_triangle(&t, d, e, f);
    th_mesh_vertex(&t, 1, 2, 3, 0, 0, 1);          /* unreferenced */
    th_mesh_vertex(&t, NAN, INFINITY, 0, 0, 0, 0); /* unreferenced garbage */
    th_mesh_vertex(&t, 0, 0, 0, NAN, NAN, NAN);
    vcurv_stats st;
    float *k = th_curvatures(&t, 0.0f, 0, &st);
    th_assert_finite_ordered(k, t.vertex_count);
    assert_int_equal(st.degenerate_faces, 3);
    assert_int_equal(st.isolated_vertices, t.vertex_count - sphere_vertices);
    for (uint32_t v = sphere_vertices; v < t.vertex_count; v++) {
        assert_true(k[2 * v] == 0.0f);
        assert_true(k[2 * v + 1] == 0.0f);
    }
    /* The skipped faces must not disturb the sphere. */
    assert_true(th_rms_relative(k, sphere_vertices, -1.0 / rho) < 1e-4);
    free(k);
    k = th_curvatures(&t, 0.5f, 0, &st);
    th_assert_finite_ordered(k, t.vertex_count);
    free(k);
    th_mesh_free(&t);
}

static void test_non_manifold_is_finite(void **state)
{
    (void)state;
    th_mesh t = {0};
    /* Three "book pages" on the edge 0-1, normals of the pages' mean. */
    uint32_t v0 = th_mesh_vertex(&t, 0, 0, 0, 0, 0, 1);
    uint32_t v1 = th_mesh_vertex(&t, 1, 0, 0, 0, 0, 1);
    uint32_t p0 = th_mesh_vertex(&t, 0.5, 1, 0, 0, 0, 1);
    uint32_t p1 = th_mesh_vertex(&t, 0.5, -0.5, 0.8, 0, -0.8, -0.5);
    uint32_t p2 = th_mesh_vertex(&t, 0.5, -0.5, -0.8, 0, 0.8, -0.5);
    th_mesh_triangle(&t, v0, v1, p0);
    th_mesh_triangle(&t, v1, v0, p1);
    th_mesh_triangle(&t, v0, v1, p2);
    /* A bow-tie vertex: two triangles touching only at vertex 5. */
    uint32_t c = th_mesh_vertex(&t, 3, 0, 0, 0, 0, 1);
    uint32_t q0 = th_mesh_vertex(&t, 4, 1, 0.2f, 0, 0, 1);
    uint32_t q1 = th_mesh_vertex(&t, 4, -1, 0.3f, 0, 0, 1);
    uint32_t q2 = th_mesh_vertex(&t, 2, 1, -0.2f, 0, 0, 1);
    uint32_t q3 = th_mesh_vertex(&t, 2, -1, 0.1f, 0, 0, 1);
    th_mesh_triangle(&t, c, q1, q0);
    th_mesh_triangle(&t, c, q2, q3);
    vcurv_stats st;
    for (int pass = 0; pass < 2; pass++) {
        float *k = th_curvatures(&t, pass ? 2.0f : 0.0f, 0, &st);
        th_assert_finite_ordered(k, t.vertex_count);
        free(k);
    }
    /* every vertex touches an edge with one face; edge 0-1 has three */
    assert_int_equal(st.boundary_vertices, t.vertex_count);
    assert_int_equal(st.isolated_vertices, 0);
    th_mesh_free(&t);
}

static void test_invalid_arguments_are_refused(void **state)
{
    (void)state;
    th_mesh t = th_plane_mesh(3, 1.0);
    float k[18];
    char err[128];
    vcurv_mesh m = th_mesh_view(&t);
    m.index_count = 4;
    err[0] = 0;
    assert_false(vcurv_compute(&m, NULL, k, NULL, err, sizeof err));
    assert_true(strlen(err) > 0);
    m = th_mesh_view(&t);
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
    th_mesh_free(&t);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_torus_matches_analytic),
        cmocka_unit_test(test_threads_give_identical_results),
        cmocka_unit_test(test_sphere_outward_is_convex),
        cmocka_unit_test(test_sphere_inward_is_concave),
        cmocka_unit_test(test_plane_patch_is_flat),
        cmocka_unit_test(test_hemisphere_rim_is_estimated),
        cmocka_unit_test(test_degenerate_and_isolated_are_finite),
        cmocka_unit_test(test_non_manifold_is_finite),
        cmocka_unit_test(test_invalid_arguments_are_refused),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
