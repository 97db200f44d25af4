/* test_curv_motion.c - curv under a slow sideways pan at an AO radius of a
 * few pixels, the path suite's motion frames' regime (docs/DESIGN.md 12,
 * 13.10): a sphere resting on a floor, 320 x 180, R about three pixels of
 * the half-size working image. The flicker (bench_temporal.h: RMS of each
 * frame against the one before reprojected into it) of the default, half
 * size, is held to that of the same method at full size, where each tap
 * reads depth as the G-buffer wrote it. At half size a slice tap one pixel
 * away read the downsample's estimate of the next texel, whose error moves
 * with the camera (cao_constants.h, CAO_SLICE_TAP_MIN_PX_HALF): with the
 * nearest tap at one pixel the half-size flicker was 1.44x the full
 * size's (0.00280 against 0.00194), with two it is 0.81x.
 */
#include "harness.h"

#include "bench_temporal.h"

#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <cmocka.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

enum { W = 320, H = 180, FRAMES = 9 };

/* A pixel is 2 * 3.4 * tan(20 deg) / 180 = 0.0138 world units wide at the
   sphere (depth about 3.4): R = 0.08 is 5.8 px, 2.9 px at half size. The
   camera moves by a quarter of that pixel a frame. */
static const char k_scene[] =
    "{\"camera\": {\"eye\": [0, 1.4, 3.2], \"target\": [0, 0.4, 0], "
    "\"fov_y_deg\": 40}, \"ao\": {\"radius\": 0.08}, \"objects\": ["
    "{\"type\": \"plane\", \"size\": [6, 6]},"
    "{\"type\": \"sphere\", \"radius\": 0.6, \"segments\": 96, "
    "\"transform\": {\"translate\": [0, 0.6, 0]}}]}";
#define PAN_PER_FRAME (0.25f * 0.0138f)

/* The flicker of "curv" (out[0]) and "curv:scale=1" (out[1]) along the
   pan, both on the same G-buffer of each frame. */
static void pan_flicker(double out[2])
{
    static const char *const specs[2] = {"curv", "curv:scale=1"};
    scene s;
    th_scene(k_scene, &s);
    bench_flicker_acc acc[2];
    memset(acc, 0, sizeof acc);
    float *prev_ao[2] = {NULL, NULL}, *prev_depth = NULL;
    bench_cam prev_cam;
    for (int k = 0; k < FRAMES; k++) {
        s.camera.eye[0] = s.camera.target[0] = (float)k * PAN_PER_FRAME;
        pipe_view v;
        float *depth = th_view_depth(&s, W, H, &v);
        bench_cam cam;
        scene_view_matrix(&s.camera, cam.view);
        scene_proj_matrix(&s.camera, W, H, cam.proj);
        for (int m = 0; m < 2; m++) {
            float *ao = th_run(&s, &v, specs[m]);
            if (prev_depth)
                assert_true(bench_flicker_add(&acc[m], prev_ao[m], NULL,
                                              prev_depth, &prev_cam, ao, NULL,
                                              depth, &cam, W, H));
            free(prev_ao[m]);
            prev_ao[m] = ao;
        }
        free(prev_depth);
        prev_depth = depth;
        prev_cam = cam;
        pipe_view_destroy(&v);
    }
    for (int m = 0; m < 2; m++) {
        free(prev_ao[m]);
        assert_true(acc[m].pixels > (size_t)W * H / 2);
        out[m] = bench_flicker_rms(&acc[m], false);
    }
    free(prev_depth);
    scene_free(&s);
}

static void test_half_size_as_steady_as_full_size(void **state)
{
    (void)state;
    double flicker[2];
    pan_flicker(flicker);
    double half = flicker[0], full = flicker[1];
    printf("pan at R of a few pixels: flicker curv %.5f, curv:scale=1 %.5f "
           "(%.2fx)\n",
           half, full, half / full);
    assert_true(full > 0);
    assert_true(half <= 1.1 * full);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_half_size_as_steady_as_full_size),
    };
    th_test_filter_from_env();
    return cmocka_run_group_tests(tests, NULL, th_group_teardown);
}
