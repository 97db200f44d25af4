/* test_thin_occluder.c - curv's slice horizon past a gap
 * (shaders/ao/curv_horizon.glsl, cao_slice_side; docs/DESIGN.md 13.9),
 * against the ray-traced reference. Two rods stand in front of a backdrop
 * far behind (past the falloff): rod A, and beside it, a little nearer the
 * camera, something that occludes A's side facing it.
 *   - a thin rod (narrower than the taps' spacing): from A's side its taps
 *     read the backdrop, the rod, the backdrop again. The depth buffer
 *     holds the rod's front only, and GTAO's slice integral took the whole
 *     arc below its horizon as solid: A's side read up to 0.26 too dark
 *     (1.8x the reference's occlusion over A), where the rod covers a few
 *     degrees;
 *   - a thick slab in the same place: taps past its edge read the slab
 *     too, so its horizon still counts in full and A keeps most of the
 *     reference's occlusion (0.86x).
 * Both at curv's default half size and at full size.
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

/* A pixel is 2 * 2 * tan(10 deg) / 180 = 0.0039 world units wide at rod A
   (depth 2): A is 10 px wide, the thin rod 5 px, R 25 px. */
enum { W = 320, H = 180 };
#define REF_SPP 256

/* Rod A (radius 0.02) at x = 0, the backdrop 1.5 behind it, R = 0.1; the
   neighbour's JSON object follows. */
#define RODS_SCENE(neighbour)                                                  \
    "{\"camera\": {\"eye\": [0, 0.5, 2], \"target\": [0, 0.5, 0], "            \
    "\"fov_y_deg\": 20}, \"ao\": {\"radius\": 0.1}, \"objects\": ["            \
    "{\"type\": \"plane\", \"size\": [8, 8], \"transform\": "                  \
    "{\"translate\": [0, 0, -1.5], \"rotate_deg\": [90, 0, 0]}},"              \
    "{\"type\": \"cylinder\", \"radius\": 0.02, \"height\": 1.2, "             \
    "\"segments\": 96, \"transform\": {\"translate\": [0, 0.5, "               \
    "0]}}," neighbour "]}"

/* The thin rod: radius 0.01, its axis 0.07 right of A's and 0.03 nearer,
   so that from A's right side the taps at a quarter, a half and 0.8 of R
   read the backdrop, the rod and the backdrop. */
#define THIN_ROD                                                               \
    "{\"type\": \"cylinder\", \"radius\": 0.01, \"height\": 1.2, "             \
    "\"segments\": 64, \"transform\": {\"translate\": [0.07, 0.5, 0.03]}}"

/* A slab 0.3 wide whose near edge is where the thin rod's is. */
#define THICK_SLAB                                                             \
    "{\"type\": \"box\", \"size\": [0.3, 1.2, 0.3], \"transform\": "           \
    "{\"translate\": [0.21, 0.5, -0.08]}}"

/* Mean occlusion (1 - AO) over rod A's pixels (world x within A's radius)
   in the middle third of the rows, and the worst |error| there. */
typedef struct rod_reading {
    long n;
    double curv, ref, worst;
} rod_reading;

static const char *const k_specs[] = {"curv", "curv:scale=1"};
enum { SPECS = sizeof k_specs / sizeof k_specs[0] };

/* 1 on rod A's pixels in the middle third of the rows (away from the
   rods' ends), from the view's depth; malloc'd. */
static unsigned char *rod_a_mask(const scene *s, const pipe_view *v,
                                 const float *depth)
{
    unsigned char *mask = calloc((size_t)W * H, 1);
    assert_non_null(mask);
    for (int y = H / 3; y < 2 * H / 3; y++)
        for (int x = 0; x < W; x++) {
            int i = y * W + x;
            if (!(depth[i] > 0) || depth[i] > 2.5f)
                continue; /* the backdrop */
            double ray[3];
            th_pixel_ray_world(v, x, y, ray);
            /* not the neighbour */
            mask[i] = fabs(s->camera.eye[0] + depth[i] * ray[0]) <= 0.025;
        }
    return mask;
}

/* Each of k_specs against one reference render of the scene. */
static void read_rod_a(const char *json, rod_reading out[SPECS])
{
    scene s;
    th_scene(json, &s);
    pipe_view v;
    float *depth = th_view_depth(&s, W, H, &v);
    unsigned char *mask = rod_a_mask(&s, &v, depth);
    ref_image r = th_ref_render(&s, W, H, REF_SPP, 0.0f, 0, 0, NULL);
    const size_t n = (size_t)W * H;
    for (size_t k = 0; k < SPECS; k++) {
        float *ao = th_run(&s, &v, k_specs[k]);
        rod_reading e = {0};
        for (size_t i = 0; i < n; i++)
            if (mask[i]) {
                e.worst = fmax(e.worst, fabs((double)ao[i] - (double)r.ao[i]));
                e.n++;
            }
        e.curv = 1.0 - th_mean(ao, mask, n);
        e.ref = 1.0 - th_mean(r.ao, mask, n);
        out[k] = e;
        free(ao);
    }
    ref_image_free(&r);
    free(mask);
    free(depth);
    pipe_view_destroy(&v);
    scene_free(&s);
}

/* Without the discount (CAO_THIN_OCCLUDER_SHARE 1): 1.78x (half size) and
   1.93x (full) the reference's occlusion, worst |error| 0.262 and 0.333;
   with it: 1.26x and 1.34x, 0.129 and 0.180. The bounds sit between. */
static void test_thin_rod_past_a_gap_is_not_solid(void **state)
{
    (void)state;
    rod_reading readings[SPECS];
    read_rod_a(RODS_SCENE(THIN_ROD), readings);
    for (size_t k = 0; k < SPECS; k++) {
        rod_reading e = readings[k];
        printf("thin rod, %-13s %ld px of rod A: occlusion %.4f, reference "
               "%.4f (%.2fx); worst |error| %.3f\n",
               k_specs[k], e.n, e.curv, e.ref, e.curv / e.ref, e.worst);
        assert_true(e.n > 300);
        assert_true(e.ref > 0.03); /* the rod does occlude A */
        assert_true(e.curv <= 1.5 * e.ref);
        assert_true(e.worst <= 0.2);
    }
}

/* 0.86x and 0.90x the reference's occlusion, with the discount and
   without; the same discount on every tap (no test for gaps) read 0.25x. */
static void test_thick_slab_past_a_gap_still_occludes(void **state)
{
    (void)state;
    rod_reading readings[SPECS];
    read_rod_a(RODS_SCENE(THICK_SLAB), readings);
    for (size_t k = 0; k < SPECS; k++) {
        rod_reading e = readings[k];
        printf("thick slab, %-13s %ld px of rod A: occlusion %.4f, reference "
               "%.4f (%.2fx)\n",
               k_specs[k], e.n, e.curv, e.ref, e.curv / e.ref);
        assert_true(e.n > 300);
        assert_true(e.ref > 0.1);
        assert_true(e.curv >= 0.75 * e.ref);
    }
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_thin_rod_past_a_gap_is_not_solid),
        cmocka_unit_test(test_thick_slab_past_a_gap_still_occludes),
    };
    th_test_filter_from_env();
    return cmocka_run_group_tests(tests, NULL, th_group_teardown);
}
