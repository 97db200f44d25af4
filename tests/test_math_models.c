/* test_math_models.c - cmocka tests of the CPU oracle's occlusion models
 * (src/lib/curvao_math.c; the curvature estimators: test_math_estimator.c).
 *
 * Ground truth comes from closed forms and brute force, never from the code
 * under test: the occlusion models against docs/DESIGN.md section 2's formulas
 * and table and against numerical slice averaging in double; robustness on a
 * grid of extreme inputs.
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

/* Deterministic uniform [0,1) (xorshift64*), so failures reproduce. */
static uint64_t rng_state = 0x9e3779b97f4a7c15ull;
static double rng_uniform(void)
{
    return th_rng_uniform(&rng_state);
}
static double rng_range(double lo, double hi)
{
    return lo + (hi - lo) * rng_uniform();
}

/* ---- occlusion models: closed forms ------------------------------- */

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
        double ecap = fabs(cap - th_brute_slice_average(fk1, fk2, s, 1));
        double eball = fabs(ball - th_brute_slice_average(fk1, fk2, s, 2));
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
    /* docs/DESIGN.md 2: concave cylinder, R kappa = 2: the slice approximation
       gives 3/8 = 0.375 */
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
    /* docs/DESIGN.md rounds eq. (5) at kappa T_h = 0.1 (0.03946) to 0.040,
       hence the 6e-4 tolerance; test_paper_matches_printed_equations is tighter
     */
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
                       (float)(TH_PI / 20.0), 1e-5f);
    assert_float_equal(cao_occlusion_paper(0.15f, 0.15f, 10.0f), 0.0819f,
                       5e-5f);
    /* beyond eq. (2)'s domain (kappa T_h > 2): clamped, finite */
    assert_float_equal(cao_occlusion_paper(3.0f, 3.0f, 1.0f), 1.0f, 0.0f);
    /* the paper uses the largest principal curvature */
    assert_float_equal(cao_occlusion_paper(0.5f, -4.0f, 1.0f),
                       cao_occlusion_paper(0.5f, 0.5f, 1.0f), 0.0f);
}

/* eq. (2) and (5) evaluated literally against the rewritten form in the
   oracle. */
static void test_paper_matches_printed_equations(void **state)
{
    (void)state;
    for (int i = 0; i < 500; ++i) {
        double t_h = rng_range(0.05, 4.0);
        double kappa = rng_range(1e-3, 2.0) / t_h; /* inside eq. (2)'s domain */
        double l = th_paper_literal(kappa, t_h);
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

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_models_vs_brute_force),
        cmocka_unit_test(test_models_unclamped_closed_forms),
        cmocka_unit_test(test_models_design_table),
        cmocka_unit_test(test_paper_matches_printed_equations),
        cmocka_unit_test(test_models_stability_grid),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
