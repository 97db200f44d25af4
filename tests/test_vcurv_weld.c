/* test_vcurv_weld.c - per-vertex curvature (src/tools/vcurv) of meshes
 * welded by position.
 *
 * WHAT IT TESTS
 *   A flat-shaded cube (24 split vertices) gets curvature at its edges only
 *   when welded; a flat-shaded icosphere gets mean curvature near -1/rho
 *   when welded; a shared mesh is left bit for bit as it was, and a sphere
 *   with a split seam (equal normals on both sides) matches the shared
 *   sphere. Meshes from support/vcurv_meshes.c; unwelded input:
 *   test_vcurv.c.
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

/* Flat-shaded copy of t: three vertices per face, each with the face's
 * normal, oriented like the face's given normals. */
static th_mesh flat_shaded(const th_mesh *t)
{
    th_mesh f = {0};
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
            v[c] = th_mesh_vertex(&f, p[c][0], p[c][1], p[c][2], s * cr[0],
                                  s * cr[1], s * cr[2]);
        th_mesh_triangle(&f, v[0], v[1], v[2]);
    }
    return f;
}

/* Unit cube [-1, 1]^3 as 6 quads of 4 own vertices (24), outward normals
 * and winding. */
static th_mesh make_flat_cube(void)
{
    th_mesh t = {0};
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
                v[c] = th_mesh_vertex(&t, p[0], p[1], p[2], n[0], n[1], n[2]);
            }
            if (sign > 0) {
                th_mesh_triangle(&t, v[0], v[1], v[2]);
                th_mesh_triangle(&t, v[0], v[2], v[3]);
            } else {
                th_mesh_triangle(&t, v[0], v[2], v[1]);
                th_mesh_triangle(&t, v[0], v[3], v[2]);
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
    th_mesh t = make_flat_cube();
    assert_int_equal(t.vertex_count, 24);
    vcurv_stats st;
    float *split = th_curvatures_weld(&t, 0.0f, 0, true, &st);
    assert_int_equal(st.welded_vertices, 0);
    for (uint32_t i = 0; i < 2 * t.vertex_count; i++)
        assert_true(split[i] == 0.0f);
    float *welded = th_curvatures(&t, 0.0f, 0, &st);
    th_assert_finite_ordered(welded, t.vertex_count);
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
    th_mesh_free(&t);
}

/* Icosphere of radius rho: an icosahedron with each face subdivided
 * `levels` times, vertices projected onto the sphere, shared, normals p /
 * rho (the caller makes it flat-shaded). */
static th_mesh make_icosphere(double rho, int levels)
{
    th_mesh t = {0};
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
                th_mesh_vertex(&t, rho * p[0] / len, rho * p[1] / len,
                               rho * p[2] / len, p[0] / len, p[1] / len,
                               p[2] / len);
            }
#define GRID(i, j) (first + (i) * (n + 1) - (i) * ((i)-1) / 2 + (j))
        for (uint32_t i = 0; i < n; i++)
            for (uint32_t j = 0; j < n - i; j++) {
                th_mesh_triangle(&t, GRID(i, j), GRID(i + 1, j),
                                 GRID(i, j + 1));
                if (j + 1 < n - i)
                    th_mesh_triangle(&t, GRID(i + 1, j), GRID(i + 1, j + 1),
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
    th_mesh smooth = make_icosphere(rho, 3);
    th_mesh t = flat_shaded(&smooth);
    vcurv_stats st;
    float *split = th_curvatures_weld(&t, 0.0f, 0, true, &st);
    for (uint32_t i = 0; i < 2 * t.vertex_count; i++)
        assert_true(fabsf(split[i]) < 1e-4f);
    float *k = th_curvatures(&t, 0.0f, 0, &st);
    th_assert_finite_ordered(k, t.vertex_count);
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
    th_mesh_free(&t);
    th_mesh_free(&smooth);
}

/* Welding leaves a mesh with nothing to merge as it was (bit for bit, with
 * and without smoothing), and a UV sphere whose seam is split into two
 * copies with equal normals gives the shared sphere's values to rounding. */
static void test_weld_keeps_smooth_meshes(void **state)
{
    (void)state;
    th_mesh t = th_torus_mesh(3.0, 1.0, 96, 48);
    for (int pass = 0; pass < 2; pass++) {
        float r = pass ? 0.2f : 0.0f;
        vcurv_stats st;
        float *a = th_curvatures_weld(&t, r, 0, true, NULL);
        float *b = th_curvatures(&t, r, 0, &st);
        assert_int_equal(st.welded_vertices, 0);
        assert_memory_equal(a, b, sizeof(float) * 2 * t.vertex_count);
        free(a);
        free(b);
    }
    th_mesh_free(&t);

    const double rho = 2.0;
    const uint32_t nu = 48, nv = 24;
    th_mesh shared = th_sphere_mesh(rho, nu, nv, 1.0, false, false);
    /* The same sphere with a seam: ring vertex i = 0 duplicated for the
     * faces that close the ring (i = nu), as a texture seam does. */
    th_mesh seam = {0};
    for (uint32_t v = 0; v < shared.vertex_count; v++) {
        const float *p = shared.positions + 3 * v, *n = shared.normals + 3 * v;
        th_mesh_vertex(&seam, p[0], p[1], p[2], n[0], n[1], n[2]);
    }
    uint32_t copy0 = seam.vertex_count;
    for (uint32_t j = 1; j < nv; j++) {
        uint32_t v = 1 + (j - 1) * nu;
        const float *p = shared.positions + 3 * v, *n = shared.normals + 3 * v;
        th_mesh_vertex(&seam, p[0], p[1], p[2], n[0], n[1], n[2]);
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
        th_mesh_triangle(&seam, idx[0], idx[1], idx[2]);
    }
    vcurv_stats st;
    float *split = th_curvatures_weld(&seam, 0.0f, 0, true, &st);
    /* split: both seam columns and the two poles are on the boundary */
    assert_int_equal(st.boundary_vertices, 2 * (nv - 1) + 2);
    float *a = th_curvatures(&shared, 0.0f, 0, NULL);
    float *b = th_curvatures(&seam, 0.0f, 0, &st);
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
    th_mesh_free(&seam);
    th_mesh_free(&shared);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_flat_cube_needs_welding),
        cmocka_unit_test(test_flat_icosphere_welded_is_a_sphere),
        cmocka_unit_test(test_weld_keeps_smooth_meshes),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
