/* test_contact_horizon.c - curv's contact reading with horizon=wedge
 * (shaders/ao/crease.glsl, cao_contact_from_tap; docs/DESIGN.md 10.3) on
 * synthetic G-buffers: a
 * floor facing the camera and, right of the pixel looked at, a raised
 * terrace parallel to it (the same normal, nearer to the camera). Checked:
 *   - a terrace is another surface, read as a horizon: the floor pixel
 *     whose near taps are on the floor and whose far tap lands on the
 *     terrace top within R is occluded (the far tap used to be taken for
 *     the pixel's own plane because its normal is the same, AO 1);
 *   - no step at R: as the terrace rises so that its nearest tap crosses
 *     the distance R, the AO changes continuously (a point crossing R used
 *     to switch a quarter of the horizon on and off at once), and it is
 *     still occluded past R, fading with distance;
 *   - the fade ends: a terrace whose taps are all beyond
 *     CAO_CONTACT_FALLOFF_R x R leaves the floor open;
 *   - horizons in different directions add: at the bottom of a square pit
 *     (the terrace on all four sides) the four quarter-horizon shares sum,
 *     as they cover disjoint quarters of the azimuths; the first version
 *     combined them as independent occluders, 1 - prod(1 - o_i), which
 *     reads a pit too open.
 */
#include "harness.h"

#include "cao_constants.h"

#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <cmocka.h>
#include <stdbool.h>
#include <stdio.h>
#include <stdlib.h>

enum { W = 64, H = 48, PX = W / 2, PY = H / 2 };

/* The floor's linear depth and the vertical field of view: a pixel is
   2 * 2 * tan(30 deg) / 48 = 0.048 world units wide on the floor. */
static const float k_floor_depth = 2.0f;
static const float k_fov_deg = 60.0f;

/* AO at the centre pixel with a terrace of the given height (world units,
   toward the camera) over the columns x >= PX + gap_px, or (all_sides)
   over every pixel gap_px or more from the centre along x or y. */
static float terrace_or_pit_ao(int gap_px, float height, float radius,
                               bool all_sides)
{
    float *depth = malloc((size_t)W * H * sizeof *depth);
    float *normal = calloc((size_t)W * H * 4, sizeof *normal);
    assert_non_null(depth);
    assert_non_null(normal);
    for (int y = 0; y < H; y++)
        for (int x = 0; x < W; x++) {
            size_t i = (size_t)y * W + (size_t)x;
            bool raised = all_sides
                              ? abs(x - PX) >= gap_px || abs(y - PY) >= gap_px
                              : x >= PX + gap_px;
            depth[i] = k_floor_depth - (raised ? height : 0.0f);
            normal[4 * i + 2] = 1.0f;
        }
    float *ao = th_run_arrays_fov(depth, normal, W, H, k_fov_deg, radius,
                                  "curv:horizon=wedge");
    float centre = ao[(size_t)PY * W + PX]; /* GL order; PY is mid-height */
    free(ao);
    free(normal);
    free(depth);
    return centre;
}

static float terrace_ao(int gap_px, float height, float radius)
{
    return terrace_or_pit_ao(gap_px, height, radius, false);
}

/* R = 0.5 (about 10 px on the floor): the near taps (R / 4) stay on the
   floor with the terrace 5 px away, the far tap (R along the pixel's
   plane) lands on its top, 0.2 high: a point 0.49 away at an elevation
   of about 24 degrees, one quarter of the horizon at sin^2(h) / 4 = 0.04. */
static void test_terrace_is_a_contact(void **state)
{
    (void)state;
    float open = terrace_ao(5, 0.0f, 0.5f);
    float ao = terrace_ao(5, 0.2f, 0.5f);
    printf("floor pixel: no terrace %.4f, terrace 0.2 high 5 px away %.4f\n",
           open, ao);
    assert_true(open > 0.999f);
    assert_true(ao < 0.98f && ao > 0.9f);
}

/* R = 0.3 (about 6 px), terrace from the next column on: the near tap on
   +x is on it from the start, at an in-plane distance of about 0.1, so
   it crosses R as the height passes about 0.28. Heights 0.20 to 0.40 in
   steps of 0.004 (0.013 R): the AO may move by little per step; a quarter
   of the horizon switched off at R would be a step of about 0.2. */
static void test_no_step_at_r(void **state)
{
    (void)state;
    const float radius = 0.3f;
    th_sweep sw = {0};
    for (int k = 0; k <= 50; k++) {
        float h = 0.2f + 0.004f * (float)k;
        th_sweep_add(&sw, h, terrace_ao(1, h, radius));
    }
    printf("terrace 0.20 -> 0.40 high: largest change per 0.004 %.4f "
           "(at %.3f), AO at 0.40 %.4f\n",
           sw.worst, sw.worst_at, sw.last);
    assert_true(sw.worst < 0.02);
    /* past R the horizon still counts, fading (its nearest point is at
       about 1.35 R at 0.40 high) */
    assert_true(sw.last < 0.99);
}

/* All of the terrace's taps beyond CAO_CONTACT_FALLOFF_R x R (R = 0.1,
   the terrace 0.5 high, i.e. 5 R): the floor stays open. */
static void test_fade_ends(void **state)
{
    (void)state;
    const float radius = 0.1f, height = 0.5f;
    assert_true(height > CAO_CONTACT_FALLOFF_R * radius);
    float ao = terrace_ao(1, height, radius);
    printf("terrace %.1f high at R = %.1f: AO %.4f\n", (double)height,
           (double)radius, ao);
    assert_true(ao > 0.999f);
}

/* The terrace of test_terrace_is_a_contact on all four sides: each
   direction's taps read the same quarter-horizon share o (to within the
   half-size image's one-pixel asymmetry, 1.2 % of the sum at o = 0.094),
   and the four add up to 4 o; as independent occluders they would make
   1 - (1 - o)^4, 0.05 less at that o. The pit must read within a quarter
   of that gap of the sum. */
static void test_pit_horizons_add(void **state)
{
    (void)state;
    float one = 1.0f - terrace_ao(5, 0.2f, 0.5f);
    float pit = 1.0f - terrace_or_pit_ao(5, 0.2f, 0.5f, true);
    float product = 1.0f - powf(1.0f - one, 4.0f);
    printf("occlusion: one terrace %.4f, pit %.4f (sum %.4f, as independent "
           "occluders %.4f)\n",
           one, pit, 4.0f * one, product);
    assert_true(fabsf(pit - 4.0f * one) < 0.25f * (4.0f * one - product));
    assert_true(pit > product + 0.005f);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_terrace_is_a_contact),
        cmocka_unit_test(test_no_step_at_r),
        cmocka_unit_test(test_fade_ends),
        cmocka_unit_test(test_pit_horizons_add),
    };
    th_test_filter_from_env();
    return cmocka_run_group_tests(tests, NULL, th_group_teardown);
}
