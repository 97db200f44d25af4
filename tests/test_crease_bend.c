/* test_crease_bend.c - curv's crease half hands a far tap's crease over to
 * its contact reading as the surface on the way bends (shaders/ao/
 * crease.glsl, cao_crease_straightness; docs/DESIGN.md 10.3; horizon=wedge), on
 * a synthetic G-buffer: a concave V-groove seen head-on, two planar faces
 * tilted by 45 degrees toward each other (a 90-degree crease), meeting at a
 * vertical edge right of the pixel looked at, so that the pixel's near tap (R /
 * 4) lies on its own face and its far tap (R) on the other. The near tap's
 * normal (all normals between the pixel and the edge) is then turned by alpha
 * toward the edge, 0 to 10 degrees, as a shading normal bending there would be.
 * Checked:
 *   - at alpha = 0 the crease is seen: the AO is below the open face's;
 *   - the AO changes continuously with alpha (the switch at 5 degrees
 *     there was moved it by 0.081 at once, and such switches drew lines
 *     that flickered under camera motion);
 *   - past the hand-over the far tap is read as a contact, not a crease:
 *     the AO at 10 degrees is lighter than at 0 (0.876 against 0.795).
 * filter=off: the footprint normal would mix the turned neighbours into
 * the pixel's own normal; the hand-over does not depend on it.
 */
#include "harness.h"

#include <cglm/cglm.h>
#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <cmocka.h>
#include <stdio.h>
#include <stdlib.h>

enum { W = 96, H = 48, PX = W / 2, PY = H / 2, EDGE_PX = 7 };

static const double k_depth = 2.0;    /* of the edge, linear */
static const double k_fov_deg = 60.0; /* vertical */
static const double k_tilt_deg = 45.0;
static const float k_radius = 1.0f; /* about 20 px at the edge's depth */

static double ndc_x(int x)
{
    return 2.0 * (x + 0.5) / W - 1.0;
}
static double ndc_y(int y)
{
    return 2.0 * (y + 0.5) / H - 1.0;
}

/* The groove's G-buffer (GL order) with the normals of the columns between
   the pixel and the edge turned by alpha_deg toward the edge; the AO at
   the pixel. groove = false: the left face alone, unbounded (no edge). */
static float groove_ao(double alpha_deg, bool groove)
{
    float *depth = malloc((size_t)W * H * sizeof *depth);
    float *normal = calloc((size_t)W * H * 4, sizeof *normal);
    assert_non_null(depth);
    assert_non_null(normal);
    double th = glm_rad((float)k_tilt_deg), al = glm_rad((float)alpha_deg);
    double ty = tan(glm_rad((float)k_fov_deg) / 2.0), tx = ty * W / H;
    /* the edge: world x of column PX + EDGE_PX at depth k_depth */
    double xe = ndc_x(PX + EDGE_PX) * tx * k_depth;
    double nl[3] = {sin(th), 0.0, cos(th)}, nr[3] = {-sin(th), 0.0, cos(th)};
    double cl = nl[0] * xe - nl[2] * k_depth;
    double cr = nr[0] * xe - nr[2] * k_depth;
    for (int y = 0; y < H; y++)
        for (int x = 0; x < W; x++) {
            double dir[3] = {ndc_x(x) * tx, ndc_y(y) * ty, -1.0};
            double tl = cl / (nl[0] * dir[0] + nl[2] * dir[2]);
            double tr = cr / (nr[0] * dir[0] + nr[2] * dir[2]);
            bool left = !groove || tl <= tr;
            size_t i = (size_t)y * W + (size_t)x;
            depth[i] = (float)(left ? tl : tr);
            double a = left ? th : -th;
            if (left && x > PX && x < PX + EDGE_PX)
                a += al;
            normal[4 * i + 0] = (float)sin(a);
            normal[4 * i + 2] = (float)cos(a);
        }
    float *ao = th_run_arrays_fov(depth, normal, W, H, (float)k_fov_deg,
                                  k_radius, "curv:horizon=wedge,filter=off");
    float centre = ao[(size_t)PY * W + PX];
    free(ao);
    free(normal);
    free(depth);
    return centre;
}

static void test_crease_seen(void **state)
{
    (void)state;
    float open = groove_ao(0.0, false), ao = groove_ao(0.0, true);
    printf("pixel on a 45-degree face: alone %.4f, in the groove %.4f\n", open,
           ao);
    assert_true(open > 0.999f);
    assert_true(ao < open - 0.03f);
}

/* alpha 0 to 10 degrees in steps of 0.25: the largest change per step (the
   curvature term moves with alpha too: the near tap's normal turns). */
static void test_bend_hands_over(void **state)
{
    (void)state;
    th_sweep sw = {0};
    for (int k = 0; k <= 40; k++)
        th_sweep_add(&sw, 0.25 * k, groove_ao(0.25 * k, true));
    printf("near tap turned 0 -> 10 degrees: AO %.4f -> %.4f, largest "
           "change per 0.25 degrees %.4f (at %.2f)\n",
           sw.first, sw.last, sw.worst, sw.worst_at);
    assert_true(sw.worst < 0.02);
    assert_true(sw.last - sw.first > 0.03);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_crease_seen),
        cmocka_unit_test(test_bend_hands_over),
    };
    th_test_filter_from_env();
    return cmocka_run_group_tests(tests, NULL, th_group_teardown);
}
