/* test_math_estimator.c - cmocka tests of the CPU oracle's curvature
 * estimators (src/lib/curvao_math.c; the occlusion models:
 * test_math_models.c).
 *
 * Ground truth comes from closed forms, never from the code under test: the
 * curvature estimators against analytic principal curvatures of G-buffers
 * ray-cast here in double and stored as fp32 (sphere outside and inside,
 * plane, cylinder, torus; two distances, two resolutions); robustness on
 * extreme and corrupted G-buffers.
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

#include "synth.h"

/* ---- small helpers ------------------------------------------------- */

static int finite_unit(float v)
{
    return isfinite(v) && v >= 0.0f && v <= 1.0f;
}

/* Pixel is on a silhouette or occluding edge: background, another object,
   or a depth jump of more than 5 % to a 4-neighbour. */
static int is_edge_pixel(const th_gbuf *g, int x, int y)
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
static int away_from_edges(const th_gbuf *g, int x, int y, int margin)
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

static curv_stats compare_curvature(const th_gbuf *g, int estimator,
                                    int tap_step)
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

static void check_shape(const char *name, const th_shape *s, int estimator,
                        int tap_step, float sx, float sy)
{
    const int sizes[2] = {96, 200};
    for (int r = 0; r < 2; ++r) {
        th_gbuf g = th_gbuf_render(s, sizes[r], sizes[r] * 3 / 4, sx, sy);
        curv_stats st = compare_curvature(&g, estimator, tap_step);
        printf("  %-10s %s tap %d %3dx%-3d: %5d px, max err %.3f %% of "
               "|kappa|max (abs %.2e)\n",
               name, estimator == CAO_ESTIMATOR_DIV ? "div" : "fit", tap_step,
               g.w, g.h, st.pixels, 100.0 * st.worst_rel, st.worst_abs);
        assert_true(st.pixels >
                    g.w * g.h / 20); /* a real part of the image was checked */
        if (s->kind == TH_PLANE)
            assert_true(st.worst_abs < 1e-6);
        else
            assert_true(st.worst_rel < 0.02);
        th_gbuf_free(&g);
    }
}

static void test_curvature_sphere_outside(void **state)
{
    (void)state;
    const double dists[2] = {3.0, 8.0};
    for (int i = 0; i < 2; ++i) {
        th_shape s = {
            TH_SPHERE_OUT, {0.2, -0.1, -dists[i]}, {0, 0, 0}, 0.0, 1.0, 0.0};
        s.r = dists[i] / 3.0; /* fills a similar part of the image at both */
        check_shape("sphere-out", &s, CAO_ESTIMATOR_FIT, 1, 0.0f, 0.0f);
        check_shape("sphere-out", &s, CAO_ESTIMATOR_DIV, 1, 0.0f, 0.0f);
    }
    th_shape s = {TH_SPHERE_OUT, {0.0, 0.0, -4.0}, {0, 0, 0}, 0.0, 1.5, 0.0};
    check_shape("sphere-out", &s, CAO_ESTIMATOR_FIT, 3, 0.1f, -0.05f);
}

static void test_curvature_sphere_inside(void **state)
{
    (void)state;
    const double radii[2] = {2.0, 6.0};
    for (int i = 0; i < 2; ++i) {
        th_shape s = {
            TH_SPHERE_IN, {0.3 * radii[i], -0.2 * radii[i], 0.4 * radii[i]},
            {0, 0, 0},    0.0,
            radii[i],     0.0};
        check_shape("sphere-in", &s, CAO_ESTIMATOR_FIT, 1, 0.0f, 0.0f);
        check_shape("sphere-in", &s, CAO_ESTIMATOR_DIV, 2, 0.0f, 0.0f);
    }
}

static void test_curvature_plane(void **state)
{
    (void)state;
    const double dists[2] = {2.0, 50.0};
    for (int i = 0; i < 2; ++i) {
        th_shape s = {
            TH_PLANE, {0.0, 0.0, -dists[i]}, {0.3, 0.5, 0.8}, 0.0, 0.0, 0.0};
        th_normalize3(s.u);
        check_shape("plane", &s, CAO_ESTIMATOR_FIT, 1, 0.0f, 0.0f);
        check_shape("plane", &s, CAO_ESTIMATOR_DIV, 1, 0.0f, 0.0f);
    }
}

static void test_curvature_cylinder(void **state)
{
    (void)state;
    const double dists[2] = {4.0, 12.0};
    for (int i = 0; i < 2; ++i) {
        th_shape s = {TH_CYLINDER, {0.0, 0.0, -dists[i]}, {0.6, 0.7, 0.3},
                      0.0,         dists[i] / 4.0,        0.0};
        th_normalize3(s.u);
        check_shape("cylinder", &s, CAO_ESTIMATOR_FIT, 1, 0.0f, 0.0f);
    }
}

static void test_curvature_torus(void **state)
{
    (void)state;
    const double dists[2] = {10.0, 20.0};
    for (int i = 0; i < 2; ++i) {
        double sc = dists[i] / 10.0;
        th_shape s = {TH_TORUS,        {0.0, 0.0, -dists[i]},
                      {0.0, 0.8, 0.6}, 3.0 * sc,
                      1.0 * sc,        0.0};
        check_shape("torus", &s, CAO_ESTIMATOR_FIT, 1, 0.0f, 0.0f);
    }
}

/* Sign convention (docs/DESIGN.md 1) and what the models make of it. */
static void test_curvature_signs(void **state)
{
    (void)state;
    th_shape out = {TH_SPHERE_OUT, {0.0, 0.0, -5.0}, {0, 0, 0}, 0.0, 2.0, 0.0};
    th_shape in = {TH_SPHERE_IN, {0.0, 0.0, 0.0}, {0, 0, 0}, 0.0, 2.0, 0.0};
    th_gbuf go = th_gbuf_render(&out, 64, 64, 0.0f, 0.0f),
            gi = th_gbuf_render(&in, 64, 64, 0.0f, 0.0f);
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
                                (float)(1.0 - th_paper_literal(0.5, 1.0))};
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
    th_gbuf_free(&go);
    th_gbuf_free(&gi);
}

/* A sphere in front of a far plane: next to the silhouette no spike, with
   either estimator and any tap distance. */
static void test_curvature_occluding_edge(void **state)
{
    (void)state;
    const double rho = 1.0;
    th_shape s = {
        TH_SPHERE_ON_PLANE, {0.3, 0.0, -5.0}, {0, 0, 0}, 0.0, rho, 20.0};
    for (int res = 0; res < 2; ++res) {
        th_gbuf g =
            th_gbuf_render(&s, res ? 160 : 64, res ? 120 : 48, 0.0f, 0.0f);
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
        th_gbuf_free(&g);
    }
}

/* Corrupted G-buffers: AO stays finite in [0,1], background exactly 1,
   curvature finite. */
static void test_extreme_gbuffers(void **state)
{
    (void)state;
    th_shape s = {TH_SPHERE_OUT, {0.0, 0.0, -3.0}, {0, 0, 0}, 0.0, 1.2, 0.0};
    th_shape in = {TH_SPHERE_IN, {0.0, 0.0, 0.0}, {0, 0, 0}, 0.0, 2.0, 0.0};
    for (int variant = 0; variant < 3; ++variant) {
        th_gbuf g = th_gbuf_render(variant == 1 ? &in : &s, 24, 20, 0.0f, 0.0f);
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
        th_gbuf_free(&g);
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
    th_shape out = {TH_SPHERE_OUT, {0.0, 0.0, -5.0}, {0, 0, 0}, 0.0, 2.0, 0.0};
    th_gbuf g = th_gbuf_render(&out, 32, 32, 0.0f,
                               0.0f); /* its own curvature is convex */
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
    const double cap_exact = th_brute_slice_average(0.5, -3.0, 0.5, 1);
    const double ball_exact = th_brute_slice_average(0.5, -3.0, 0.5, 2);
    const double expect[3] = {1.0 - ball_exact, 1.0 - cap_exact,
                              1.0 - th_paper_literal(0.5, 1.0)};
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
    th_gbuf_free(&g);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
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
