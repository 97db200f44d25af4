/* test_overhang.c - curv's hidden underside (overhang=on;
 * shaders/ao/curv_horizon.glsl, cao_underside_cos; docs/DESIGN.md 13.11),
 * against the ray-traced reference. A ball rests on a floor, seen from
 * above: below its lower silhouette the camera sees the floor under the
 * ball, which the ball's underside shades. The depth buffer holds the
 * ball's front only; from those floor pixels the slice taps read the
 * silhouette, a little nearer and past R, and GTAO's slice integral sees
 * nothing over the floor. overhang=on takes the silhouette's surface,
 * seen edge-on and facing the floor, to go on behind it.
 *   - the floor under the ball: overhang=on keeps 0.6x the reference's
 *     occlusion there, the default 0.4x;
 *   - the default is the same AO with or without the knob's code (the
 *     shader's #ifdef), so overhang=off reads what curv reads.
 * At curv's default half size and at full size.
 */
#include "harness.h"
#include "ref_fixtures.h"

#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <cmocka.h>
#include <stdbool.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

enum { W = 320, H = 180 };
#define REF_SPP 256
#define BALL_R 0.3

/* The ball (radius BALL_R) on the floor at the origin, R = 0.1, the camera
   0.9 up and 1.6 in front (30 degrees down): about 9 px of R. */
static const char k_scene[] =
    "{\"camera\": {\"eye\": [0, 0.9, 1.6], \"target\": [0, 0.25, 0], "
    "\"fov_y_deg\": 30}, \"ao\": {\"radius\": 0.1}, \"objects\": ["
    "{\"type\": \"plane\", \"size\": [8, 8]},"
    "{\"type\": \"sphere\", \"radius\": 0.3, \"segments\": 128, "
    "\"transform\": {\"translate\": [0, 0.3, 0]}}]}";

/* 1 on floor pixels under the ball (world y near 0, within 0.9 of the
   ball's radius of the contact, so that the ball is over them); malloc'd. */
static unsigned char *under_ball_mask(const scene *s, const pipe_view *v,
                                      const float *depth)
{
    unsigned char *mask = calloc((size_t)W * H, 1);
    assert_non_null(mask);
    for (int y = 0; y < H; y++)
        for (int x = 0; x < W; x++) {
            int i = y * W + x;
            if (!(depth[i] > 0))
                continue;
            double ray[3], p[3];
            th_pixel_ray_world(v, x, y, ray);
            for (int k = 0; k < 3; k++)
                p[k] = s->camera.eye[k] + depth[i] * ray[k];
            mask[i] = fabs(p[1]) < 1e-3 &&
                      p[0] * p[0] + p[2] * p[2] < 0.81 * BALL_R * BALL_R;
        }
    return mask;
}

typedef struct floor_reading {
    long n;
    double ao_occ, ref_occ; /* mean 1 - AO */
} floor_reading;

static const char *const k_specs[] = {"curv", "curv:overhang=off",
                                      "curv:overhang=on", "curv:scale=1",
                                      "curv:scale=1,overhang=on"};
enum { SPECS = sizeof k_specs / sizeof k_specs[0] };

static floor_reading g_read[SPECS];
static float *g_ao[SPECS];

/* Every spec against one reference render, once for all tests. */
static int read_floor_under_ball(void **state)
{
    (void)state;
    scene s;
    th_scene(k_scene, &s);
    pipe_view v;
    float *depth = th_view_depth(&s, W, H, &v);
    unsigned char *mask = under_ball_mask(&s, &v, depth);
    ref_image r = th_ref_render(&s, W, H, REF_SPP, 0.0f, 0, 0, NULL);
    const size_t n = (size_t)W * H;
    long pixels = 0;
    for (size_t i = 0; i < n; i++)
        pixels += mask[i];
    const double ref_occ = 1.0 - th_mean(r.ao, mask, n);
    for (size_t k = 0; k < SPECS; k++) {
        g_ao[k] = th_run(&s, &v, k_specs[k]);
        floor_reading e = {pixels, 1.0 - th_mean(g_ao[k], mask, n), ref_occ};
        g_read[k] = e;
        printf("%-26s %ld floor px under the ball: occlusion %.4f, reference "
               "%.4f (%.2fx)\n",
               k_specs[k], e.n, e.ao_occ, e.ref_occ, e.ao_occ / e.ref_occ);
    }
    ref_image_free(&r);
    free(mask);
    free(depth);
    pipe_view_destroy(&v);
    scene_free(&s);
    return 0;
}

static int free_readings(void **state)
{
    for (size_t k = 0; k < SPECS; k++)
        free(g_ao[k]);
    return th_group_teardown(state);
}

/* Measured: the default 0.41x and 0.39x (half and full size) the
   reference's occlusion there, overhang=on 0.62x and 0.61x; the bounds
   sit between. */
static void test_floor_under_a_ball_sees_its_underside(void **state)
{
    (void)state;
    const size_t on[] = {2, 4}, off[] = {0, 3};
    for (int j = 0; j < 2; j++) {
        floor_reading a = g_read[on[j]], b = g_read[off[j]];
        assert_true(a.n > 200);
        assert_true(a.ref_occ > 0.3); /* the ball does shade it */
        assert_true(a.ao_occ >= 0.55 * a.ref_occ);
        assert_true(a.ao_occ <= 1.1 * a.ref_occ);
        assert_true(b.ao_occ < 0.48 * b.ref_occ);
    }
}

static void test_off_is_the_default(void **state)
{
    (void)state;
    assert_memory_equal(g_ao[0], g_ao[1], (size_t)W * H * sizeof(float));
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_floor_under_a_ball_sees_its_underside),
        cmocka_unit_test(test_off_is_the_default),
    };
    th_test_filter_from_env();
    return cmocka_run_group_tests(tests, read_floor_under_ball, free_readings);
}
