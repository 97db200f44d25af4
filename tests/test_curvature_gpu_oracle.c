/* test_curvature_gpu_oracle.c - the curvature AO shaders on the GPU (or
 * llvmpipe) against the C oracle and on bad input:
 *   - every curvature pass against the C oracle (src/lib/curvao_math.c) on
 *     the same rasterised G-buffer;
 *   - finite output in [0,1] and untouched background on corrupted
 *     synthetic G-buffers (NaN/zero/back-facing normals, extreme depths).
 * Not tested here: curvature and AO against closed forms on analytic shapes
 * (test_curvature_gpu_shapes.c), per-vertex curvature (test_vertex_source.c),
 * the SSAO baselines.
 */
#include "harness.h"

#include "curvao_math.h"

#include <cglm/cglm.h>
#include <float.h>
#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <cmocka.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* Oracle agreement of the AO passes; the R16F output alone rounds by up to
   2.4e-4 near 1. */
#define ORACLE_AO_TOLERANCE 1e-3

/* ---- images and masks ------------------------------------------------ */

/* Top-row-first image of w x h with c channels to GL order (row 0 bottom). */
static float *flip_rows(const float *img, int w, int h, int c, int c_out)
{
    float *out = calloc((size_t)w * (size_t)h * (size_t)c_out, sizeof(float));
    assert_non_null(out);
    for (int y = 0; y < h; y++)
        for (int x = 0; x < w; x++)
            for (int k = 0; k < c_out; k++) {
                size_t src =
                    ((size_t)(h - 1 - y) * (size_t)w + (size_t)x) * (size_t)c;
                out[((size_t)y * (size_t)w + (size_t)x) * (size_t)c_out +
                    (size_t)k] = k < c ? img[src + (size_t)k] : 1.0f;
            }
    return out;
}

static double dot3d(const double a[3], const double b[3])
{
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

/* ---- GPU against the C oracle ---------------------------------------- */

/* The mixed scene, finer, with a bowl and an inside-out cylinder. */
static const char *k_mixed_extra =
    ","
    "  {\"type\": \"bowl\", \"radius\": 1.2, \"depth\": 0.9, \"segments\": 128,"
    "   \"transform\": {\"translate\": [2.4, 0, -2.2]}},"
    "  {\"type\": \"cylinder\", \"radius\": 0.9, \"height\": 1.2, "
    "\"segments\": 128,"
    "   \"inside\": true, \"transform\": {\"translate\": [-2.2, 0.6, -2.4]}}";

static void test_gpu_matches_oracle(void **state)
{
    (void)state;
    enum { OW = 192, OH = 144 };
    scene s;
    th_scene(th_mixed_scene_json(128, k_mixed_extra), &s);
    pipe_view v;
    th_view(&s, OW, OH, &v);
    float *depth_top = th_read_depth(&v), *normal_top = th_read_normals(&v);
    float *depth = flip_rows(depth_top, OW, OH, 1, 1);
    float *normal = flip_rows(normal_top, OW, OH, 3, 4);
    cao_gbuffer_view g = {
        depth, normal, 4, OW, OH, {v.proj[0], v.proj[5], v.proj[8], v.proj[9]},
        NULL};
    size_t n = (size_t)OW * OH, covered = 0;
    for (size_t i = 0; i < n; i++)
        covered += depth[i] > 0;
    assert_true(covered > n / 2);

    static const struct {
        const char *name;
        cao_method method;
    } models[] = {
        {"curv-ball", CAO_METHOD_CURV_BALL},
        {"curv-cap", CAO_METHOD_CURV_CAP},
        {"curv-paper", CAO_METHOD_CURV_PAPER},
    };
    static const struct {
        const char *name;
        cao_estimator est;
    } ests[] = {{"fit", CAO_ESTIMATOR_FIT}, {"div", CAO_ESTIMATOR_DIV}};
    float *oracle = malloc(n * sizeof(float));
    assert_non_null(oracle);
    for (size_t mi = 0; mi < 3; mi++)
        for (size_t ei = 0; ei < 2; ei++)
            for (int step = CAO_TAP_STEP_AUTO; step <= 2; step++) {
                if (step == 0)
                    continue;
                char spec[96];
                if (step == CAO_TAP_STEP_AUTO)
                    snprintf(spec, sizeof spec, "%s:est=%s,step=auto",
                             models[mi].name, ests[ei].name);
                else
                    snprintf(spec, sizeof spec, "%s:est=%s,step=%d",
                             models[mi].name, ests[ei].name, step);
                float *gpu_top = th_run(&s, &v, spec);
                float *gpu = flip_rows(gpu_top, OW, OH, 1, 1);
                assert_int_equal(
                    cao_oracle_ao(&g, (int)models[mi].method, (int)ests[ei].est,
                                  step, s.ao_radius, s.ao_radius, oracle),
                    0);
                double worst = 0, occluded = 0;
                size_t at = 0;
                for (size_t i = 0; i < n; i++) {
                    double d = fabs((double)gpu[i] - oracle[i]);
                    if (d > worst) {
                        worst = d;
                        at = i;
                    }
                    occluded += 1.0 - oracle[i];
                }
                printf("%-28s max |gpu - oracle| %.2e (at %zu, %zu)  mean "
                       "occlusion %.4f\n",
                       spec, worst, at % OW, at / OW,
                       occluded / (double)covered);
                assert_true(worst <= ORACLE_AO_TOLERANCE);
                /* Something to agree on: the scene occludes somewhere. */
                assert_true(occluded / (double)covered > 1e-3);
                free(gpu);
                free(gpu_top);
            }

    /* The curvature pass itself, relative to the curvature's size. */
    for (size_t ei = 0; ei < 2; ei++)
        for (int step = 1; step <= 2; step++) {
            float *k_top = th_curvature(&v, (int)ests[ei].est, step);
            float *k = flip_rows(k_top, OW, OH, 2, 2);
            double worst = 0;
            for (int y = 0; y < OH; y++)
                for (int x = 0; x < OW; x++) {
                    cao_curv c =
                        cao_curvature_at(&g, x, y, (int)ests[ei].est, step);
                    const float *kg = k + 2 * ((size_t)y * OW + (size_t)x);
                    double scale = 1.0 + fmax(fabs(c.k1), fabs(c.k2));
                    worst = fmax(worst,
                                 fmax(fabs(kg[0] - c.k1), fabs(kg[1] - c.k2)) /
                                     scale);
                }
            printf("curvature est=%s step=%d: max |gpu - oracle| / (1 + |k|) "
                   "%.2e\n",
                   ests[ei].name, step, worst);
            assert_true(worst <= 1e-3);
            free(k);
            free(k_top);
        }
    free(oracle);
    free(normal);
    free(depth);
    free(normal_top);
    free(depth_top);
    pipe_view_destroy(&v);
    scene_free(&s);
}

/* ---- numerical stability on corrupted G-buffers ---------------------- */

static uint64_t g_rng = 0x2545f4914f6cdd1dull;
static uint32_t rng_next(void)
{
    g_rng ^= g_rng >> 12;
    g_rng ^= g_rng << 25;
    g_rng ^= g_rng >> 27;
    return (uint32_t)((g_rng * 2685821657736338717ull) >> 32);
}

static bool depth_is_background(float d)
{
    return !(d > 0.0f) || isinf(d);
}

enum { SW = 64, SH = 64 };

/* A camera-facing sphere of radius 1 at depth 3 (analytic depth and
   normals), then corrupted: the left half pixel by pixel at random, the
   right half in blocks of one pathology each, and a checkerboard of depth
   jumps of 1e6. */
static void corrupted_gbuffer(const float proj[16], float *depth, float *normal)
{
    static const float bad_depth[] = {
        0.05f,    100.0f,    1e6f, 3e6f,  1e-6f, 1e-40f, FLT_MAX,
        INFINITY, -INFINITY, NAN,  -1.0f, 0.0f,  -0.0f};
    static const float bad_normal[][3] = {
        {NAN, 0, 1}, {NAN, NAN, NAN},  {0, 0, 0},        {1e-30f, 0, 0},
        {0, 0, -1},  {0.6f, 0, -0.8f}, {INFINITY, 0, 0}, {1e30f, 1e30f, 1e30f},
        {0, 1, 0},   {-INFINITY, 1, 1}};
    const int nd = (int)(sizeof bad_depth / sizeof bad_depth[0]);
    const int nn = (int)(sizeof bad_normal / sizeof bad_normal[0]);
    for (int y = 0; y < SH; y++)
        for (int x = 0; x < SW; x++) {
            size_t i = (size_t)y * SW + (size_t)x;
            double ndc_x = (x + 0.5) / SW * 2 - 1,
                   ndc_y = (y + 0.5) / SH * 2 - 1;
            double dir[3] = {ndc_x / proj[0], ndc_y / proj[5], -1},
                   c[3] = {0, 0, -3};
            double a = dot3d(dir, dir), b = dot3d(dir, c),
                   disc = b * b - a * (dot3d(c, c) - 1);
            float d = 0, n[3] = {0, 0, 1};
            if (disc > 0) {
                double t = (b - sqrt(disc)) / a;
                d = (float)t;
                for (int k = 0; k < 3; k++)
                    n[k] = (float)(t * dir[k] - c[k]);
            } else {
                d = (x + y) % 3 == 0 ? 2.0f
                                     : 0.0f; /* some flat geometry around */
            }
            if (x < SW / 2) {
                uint32_t r = rng_next();
                if (r % 3 == 0)
                    d = bad_depth[(r >> 8) % (uint32_t)nd];
                if ((r >> 4) % 3 == 0)
                    memcpy(n, bad_normal[(r >> 16) % (uint32_t)nn], sizeof n);
            } else if (y < SH / 2) {
                int block = (y / 4) * 8 + (x - SW / 2) / 4;
                if (block % 2 == 0)
                    d = bad_depth[(block / 2) % nd];
                else
                    memcpy(n, bad_normal[(block / 2) % nn], sizeof n);
            } else {
                d = ((x + y) % 2 == 0) ? 1.0f : 1e6f;
                if (x % 5 == 0)
                    n[2] = -n[2];
            }
            depth[i] = d;
            normal[4 * i + 0] = n[0];
            normal[4 * i + 1] = n[1];
            normal[4 * i + 2] = n[2];
            normal[4 * i + 3] = 1.0f;
        }
}

static void test_corrupted_gbuffer_is_finite(void **state)
{
    (void)state;
    mat4 pm;
    glm_perspective(glm_rad(45.0f), 1.0f, 0.05f, 100.0f, pm);
    float proj[16];
    memcpy(proj, pm, sizeof proj);
    float *depth = malloc(SW * SH * sizeof(float)),
          *normal = malloc(4 * SW * SH * sizeof(float));
    assert_non_null(depth);
    assert_non_null(normal);
    corrupted_gbuffer(proj, depth, normal);
    size_t background = 0;
    for (size_t i = 0; i < SW * SH; i++)
        background += depth_is_background(depth[i]);
    assert_true(background > 100 && background < SW * SH / 2);

    static const char *const models[] = {"curv-ball", "curv-cap", "curv-paper"};
    static const char *const ests[] = {"fit", "div"};
    static const float radii[] = {0.5f, 1e6f};
    for (int mi = 0; mi < 3; mi++)
        for (int ei = 0; ei < 2; ei++)
            for (int ri = 0; ri < 2; ri++)
                for (int step = 1; step <= 3; step += 2) {
                    char spec[96];
                    snprintf(spec, sizeof spec, "%s:est=%s,step=%d", models[mi],
                             ests[ei], step);
                    float *ao = th_run_arrays(depth, normal, SW, SH, proj,
                                              radii[ri], spec);
                    size_t bad = 0, bad_background = 0;
                    double lo = 1;
                    for (size_t i = 0; i < SW * SH; i++) {
                        if (!(ao[i] >= 0.0f && ao[i] <= 1.0f))
                            bad++;
                        if (depth_is_background(depth[i]) && ao[i] != 1.0f)
                            bad_background++;
                        if (ao[i] == ao[i])
                            lo = fmin(lo, ao[i]);
                    }
                    if (bad || bad_background || ri == 0)
                        printf("%-26s R=%g: %zu non-finite or outside [0,1], "
                               "%zu background != 1,"
                               " min AO %.3f\n",
                               spec, (double)radii[ri], bad, bad_background,
                               lo);
                    assert_int_equal(bad, 0);
                    assert_int_equal(bad_background, 0);
                    free(ao);
                }
    free(normal);
    free(depth);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_gpu_matches_oracle),
        cmocka_unit_test(test_corrupted_gbuffer_is_finite),
    };
    return cmocka_run_group_tests(tests, NULL, th_group_teardown);
}
