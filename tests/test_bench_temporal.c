/* test_bench_temporal.c - the temporal metrics (bench_temporal.h) on
 * motion with a closed form: a still camera reprojects as the identity; a
 * sideways pan over a fronto-parallel plane shifts the image by
 * dx * P00 * W / (2 d) pixels, so a pattern painted on the plane must come
 * back where the current camera sees it; a step in depth is a disocclusion;
 * the noise correction removes known independent noise; still-camera noise
 * is exactly 0 for identical frames and the known deviation otherwise.
 * No GL. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <cmocka.h>
#include <stdint.h>

#include "bench.h"
#include "bench_temporal.h"
#include "scene.h"
#include "synth.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#define W 96
#define H 64
#define N ((size_t)W * (size_t)H)
#define PLANE_D 5.0f /* the plane z = -PLANE_D of the camera at x = 0 */

static bench_cam camera_at(float x)
{
    scene_camera c = {.eye = {x, 0, 0},
                      .target = {x, 0, -1},
                      .up = {0, 1, 0},
                      .fov_y_deg = 60.0f,
                      .near_z = 0.1f,
                      .far_z = 100.0f};
    bench_cam b;
    scene_view_matrix(&c, b.view);
    scene_proj_matrix(&c, W, H, b.proj);
    return b;
}

/* World x of pixel column px on the plane, seen from the camera at cam_x:
 * view x = ndc_x * d / P00 (scene.h's pixel centres). */
static double plane_world_x(const bench_cam *c, double cam_x, int px)
{
    double ndc = (2.0 * px + 1.0) / W - 1.0;
    return cam_x + ndc * PLANE_D / c->proj[0];
}

static double pattern(double wx)
{
    return 0.5 + 0.4 * sin(1.3 * wx);
}

static void paint(const bench_cam *c, double cam_x, float *ao, float *depth)
{
    for (int y = 0; y < H; y++)
        for (int x = 0; x < W; x++) {
            size_t i = (size_t)y * W + (size_t)x;
            ao[i] = (float)pattern(plane_world_x(c, cam_x, x));
            depth[i] = PLANE_D;
        }
}

static void test_still_camera_is_identity(void **state)
{
    (void)state;
    bench_cam c = camera_at(0);
    float *ao = malloc(N * 4), *depth = malloc(N * 4), *out = malloc(N * 4);
    unsigned char *valid = malloc(N);
    paint(&c, 0, ao, depth);
    /* A second surface in a corner: identity must hold there too. */
    for (int y = 0; y < 20; y++)
        for (int x = 0; x < 20; x++)
            depth[(size_t)y * W + (size_t)x] = 2.0f;
    size_t n =
        bench_reproject(ao, NULL, depth, &c, depth, &c, W, H, out, NULL, valid);
    /* Every pixel but the last row and column has its four taps inside. */
    assert_true(n >= (size_t)(W - 2) * (size_t)(H - 2));
    for (size_t i = 0; i < N; i++)
        if (valid[i])
            assert_true(fabsf(out[i] - ao[i]) < 1e-4f);
    free(ao), free(depth), free(out), free(valid);
}

static void test_pan_matches_the_analytic_shift(void **state)
{
    (void)state;
    const float dx = 0.37f; /* world units: several pixels at this depth */
    bench_cam prev = camera_at(0), cur = camera_at(dx);
    double shift_px = dx * prev.proj[0] * W / (2.0 * PLANE_D);
    assert_true(shift_px > 3.0); /* a real move, not sub-pixel only */
    float *a0 = malloc(N * 4), *d0 = malloc(N * 4), *a1 = malloc(N * 4),
          *d1 = malloc(N * 4), *out = malloc(N * 4);
    unsigned char *valid = malloc(N);
    paint(&prev, 0, a0, d0);
    paint(&cur, dx, a1, d1);
    size_t n =
        bench_reproject(a0, NULL, d0, &prev, d1, &cur, W, H, out, NULL, valid);
    int lost = (int)ceil(shift_px) + 1; /* columns the previous frame lacks */
    assert_true(n >= (size_t)(W - lost - 1) * (size_t)(H - 1));
    double worst = 0;
    for (int y = 0; y < H; y++)
        for (int x = 0; x < W; x++) {
            size_t i = (size_t)y * W + (size_t)x;
            if (x >= W - lost) /* out of the previous view */
                continue;
            if (x >= 1 && y >= 1 && y < H - 1) /* away from the border */
                assert_true(valid[i]);
            if (valid[i])
                worst = fmax(worst, fabs((double)out[i] - (double)a1[i]));
        }
    /* Bilinear error of the pattern: |f''| h^2 / 8 with h one pixel. */
    double px_world = 2.0 * PLANE_D / (prev.proj[0] * W);
    double bound = 0.4 * 1.3 * 1.3 * px_world * px_world / 8.0 + 1e-5;
    assert_true(worst <= bound);
    /* And the flicker of the pan is that same error, far below the
       pattern's own frame-to-frame change. */
    bench_flicker_acc acc = {0};
    assert_true(
        bench_flicker_add(&acc, a0, NULL, d0, &prev, a1, NULL, d1, &cur, W, H));
    assert_true(bench_flicker_rms(&acc, false) <= bound);
    free(a0), free(d0), free(a1), free(d1), free(out), free(valid);
}

static void test_depth_step_is_a_disocclusion(void **state)
{
    (void)state;
    bench_cam c = camera_at(0);
    float *ao = malloc(N * 4), *d0 = malloc(N * 4), *d1 = malloc(N * 4),
          *out = malloc(N * 4);
    unsigned char *valid = malloc(N);
    paint(&c, 0, ao, d0);
    memcpy(d1, d0, N * 4);
    /* In the previous frame an object at depth 2 covered the middle. */
    for (int y = 20; y < 40; y++)
        for (int x = 30; x < 60; x++)
            d0[(size_t)y * W + (size_t)x] = 2.0f;
    bench_reproject(ao, NULL, d0, &c, d1, &c, W, H, out, NULL, valid);
    for (int y = 20; y < 40; y++)
        for (int x = 30; x < 60; x++)
            assert_false(valid[(size_t)y * W + (size_t)x]);
    assert_true(valid[(size_t)10 * W + 10]);
    free(ao), free(d0), free(d1), free(out), free(valid);
}

static void test_noise_correction_removes_independent_noise(void **state)
{
    (void)state;
    bench_cam c = camera_at(0);
    const float sigma = 0.05f, truth = 0.7f;
    float *a0 = malloc(N * 4), *a1 = malloc(N * 4), *d = malloc(N * 4),
          *var = malloc(N * 4);
    uint64_t rng = 12345;
    for (size_t i = 0; i < N; i++) {
        /* Uniform noise of standard deviation sigma: width sigma*sqrt(12). */
        float s = sigma * sqrtf(12.0f);
        a0[i] = truth + s * (float)(th_rng_uniform(&rng) - 0.5);
        a1[i] = truth + s * (float)(th_rng_uniform(&rng) - 0.5);
        d[i] = PLANE_D;
        var[i] = sigma * sigma;
    }
    bench_flicker_acc acc = {0};
    assert_true(bench_flicker_add(&acc, a0, var, d, &c, a1, var, d, &c, W, H));
    /* Raw: the difference of two independent noises, sigma * sqrt(2). */
    double raw = bench_flicker_rms(&acc, false);
    assert_true(fabs(raw - sigma * sqrt(2.0)) < 0.1 * sigma);
    /* Corrected: the truth does not change, so ~0 (sampling error of the
       mean square over N pixels only). */
    assert_true(bench_flicker_rms(&acc, true) < 0.25 * sigma);
    free(a0), free(a1), free(d), free(var);
}

static void test_still_noise(void **state)
{
    (void)state;
    enum { F = 16 };
    float *frames[F];
    for (int f = 0; f < F; f++) {
        frames[f] = malloc(N * 4);
        for (size_t i = 0; i < N; i++)
            frames[f][i] = 0.1f * (float)(i % 7) + 0.3f; /* not dyadic */
    }
    double mean, p95;
    assert_true(bench_still_noise((const float *const *)frames, F, N, NULL,
                                  &mean, &p95));
    assert_true(mean == 0.0 && p95 == 0.0); /* exactly */
    /* +-a alternating: the population deviation is a. */
    for (int f = 0; f < F; f++)
        for (size_t i = 0; i < N; i++)
            frames[f][i] = 0.5f + ((f & 1) ? 0.125f : -0.125f);
    assert_true(bench_still_noise((const float *const *)frames, F, N, NULL,
                                  &mean, &p95));
    assert_true(fabs(mean - 0.125) < 1e-9 && fabs(p95 - 0.125) < 1e-9);
    for (int f = 0; f < F; f++)
        free(frames[f]);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_still_camera_is_identity),
        cmocka_unit_test(test_pan_matches_the_analytic_shift),
        cmocka_unit_test(test_depth_step_is_a_disocclusion),
        cmocka_unit_test(test_noise_correction_removes_independent_noise),
        cmocka_unit_test(test_still_noise),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
