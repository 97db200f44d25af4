/* test_sample.c - the integration samples build (against curvao.h alone),
 * run, and write a plausible AO image for each method family: the open
 * floor is white, the box-floor crease is darker, nothing is out of range.
 * The depth-only sample (no normal buffer, normals from depth; also at half
 * resolution) draws the same scene from the same camera as the G-buffer
 * one, so away from edges its AO must be that AO: the scene is flat faces,
 * whose normals the reconstruction gets exactly. */
#include "img.h"

#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <cmocka.h>
#include <stdio.h>
#include <stdlib.h>
#include <math.h>
#include <stdbool.h>
#include <string.h>
#include <sys/wait.h>
#include <unistd.h>

/* Runs a sample binary with method (and extra arguments); returns its AO
   image, 640 x 360, checked for range and plausibility; malloc'd. */
static float *run_binary(const char *binary, const char *method,
                         const char *extra)
{
    char cmd[2048], path[256], err[256];
    const char *name = strrchr(binary, '/');
    snprintf(path, sizeof path, "/tmp/curvao-%s-%d-%s%s.pgm",
             name ? name + 1 : binary, (int)getpid(), method, extra);
    snprintf(cmd, sizeof cmd, "'%s' '%s' %s %s", binary, path, method, extra);
    int status = system(cmd);
    assert_true(WIFEXITED(status) && WEXITSTATUS(status) == 0);
    int w, h, c;
    float *px = NULL;
    if (!img_read(path, &w, &h, &c, &px, err, sizeof err))
        fail_msg("%s", err);
    assert_int_equal(w, 640);
    assert_int_equal(h, 360);
    double sum = 0, lo = 1;
    for (int i = 0; i < w * h; i++) {
        assert_true(px[i] >= 0 && px[i] <= 1);
        sum += px[i];
        lo = px[i] < lo ? px[i] : lo;
    }
    printf("%s %s: mean AO %.3f, min %.3f\n", method, extra, sum / (w * h), lo);
    assert_true(sum / (w * h) > 0.8); /* mostly open */
    assert_true(lo < 0.9); /* the crease and the wall corner occlude */
    remove(path);
    return px;
}

static void run_sample(const char *method)
{
    free(run_binary(CURVAO_SAMPLE_PATH, method, ""));
}

/* Pixels whose 3x3 neighbourhood has no jump of 8/255 in the G-buffer
   sample's AO (edges of the occluded bands, silhouettes of the box) are
   compared; the mean |difference| there is held to 2/255 (the PGM's
   quantisation and the reconstruction's rounding), the share of compared
   pixels off by more than 16/255 to 1 %. */
static void compare_depth_only(const char *method, const char *extra,
                               double mean_tol)
{
    float *gbuf = run_binary(CURVAO_SAMPLE_PATH, method, "");
    float *depth = run_binary(CURVAO_DEPTH_ONLY_SAMPLE_PATH, method, extra);
    enum { SW = 640, SH = 360 };
    double sum = 0;
    int n = 0, far = 0;
    for (int y = 1; y < SH - 1; y++)
        for (int x = 1; x < SW - 1; x++) {
            float c = gbuf[y * SW + x];
            bool flat = true;
            for (int dy = -1; dy <= 1; dy++)
                for (int dx = -1; dx <= 1; dx++)
                    flat = flat &&
                           fabsf(gbuf[(y + dy) * SW + x + dx] - c) < 8 / 255.f;
            if (!flat)
                continue;
            double e = fabs((double)depth[y * SW + x] - c);
            sum += e;
            far += e > 16 / 255.0;
            n++;
        }
    printf("%s %s vs G-buffer normals: %d px, mean |difference| %.4f, %.2f %% "
           "over 16/255\n",
           method, extra, n, sum / n, 100.0 * far / n);
    assert_true(n > SW * SH / 2);
    assert_true(sum / n <= mean_tol);
    assert_true(far <= n / 100);
    free(gbuf);
    free(depth);
}

static void test_depth_only_sample(void **state)
{
    (void)state;
    compare_depth_only("curv", "", 2 / 255.0);
    compare_depth_only("gtao", "", 2 / 255.0);
}

/* Half resolution: coarser sampling, so a looser mean (4/255). */
static void test_depth_only_sample_at_half(void **state)
{
    (void)state;
    compare_depth_only("curv", "half", 4 / 255.0);
}

static void test_curvature_method(void **state)
{
    (void)state;
    run_sample("curv-ball");
}

static void test_baseline_method(void **state)
{
    (void)state;
    run_sample("hbao");
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_curvature_method),
        cmocka_unit_test(test_baseline_method),
        cmocka_unit_test(test_depth_only_sample),
        cmocka_unit_test(test_depth_only_sample_at_half),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
