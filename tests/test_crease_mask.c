/* test_crease_mask.c - curv's crease and contact pass runs only on the tiles
 * where the G-buffer shows a crease or another surface within reach
 * (docs/DESIGN.md 10.1). Checked:
 *   - the mask leaves the AO almost as it is: curv and curv:mask=off (the
 *     pass on every pixel) differ on at most 0.1 % of the pixels and by an
 *     RMS of at most 1e-3, on built-in scenes and on a scene written here,
 *     where a sphere rests on a floor beside a box (not exactly: a tile's
 *     reach is sampled, and in the room 35 of 57600 px at 320 x 180, by a
 *     wall's corner, lose up to 0.036 of occlusion);
 *   - it does leave work out: a lone smooth sphere and an open floor far
 *     from anything run the pass on no tile, the sphere on a floor only on
 *     part of them, and a crease (the 90-degree wedge) on the tiles along
 *     its edge;
 *   - all of this at full size (curv:scale=1) and at curv's default half
 *     size, where the mask runs on the half-size G-buffer and the two
 *     agree to within HALF_SIZE_RESIDUE: what the unmasked pass still reads
 *     on the half-size floor (a 16-bit normal's plane moved half a pixel,
 *     and the far horizon, where the downsample leaves depth unmoved);
 *     a first downsample left a floor's edge samples off their plane, read
 *     as contacts (AO 0.987 on an open floor's far edge);
 *   - every tile is drawn, also one whose samples saw no geometry.
 */
#include "harness.h"

#include "cao_constants.h"

#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <cmocka.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

enum { W = 320, H = 180 };

/* th_contact_scene_json(): a sphere resting on a floor beside a box, seen
   from above at an angle - contacts, a crease (box on floor) and smooth
   regions far from both. */

static const char k_lone_sphere[] =
    "{\"camera\": {\"eye\": [0, 0, 4], \"target\": [0, 0, 0],"
    " \"fov_y_deg\": 45, \"near\": 0.05, \"far\": 100},"
    " \"ao\": {\"radius\": 0.3},"
    " \"objects\": [{\"type\": \"sphere\", \"radius\": 1, \"segments\": 128}]}";

static const char k_open_floor[] =
    "{\"camera\": {\"eye\": [0, 2, 4], \"target\": [0, 0, 0],"
    " \"fov_y_deg\": 45, \"near\": 0.05, \"far\": 100},"
    " \"ao\": {\"radius\": 0.3},"
    " \"objects\": [{\"type\": \"plane\", \"size\": [40, 40]}]}";

typedef struct compare {
    double max_diff, rms_diff, mask_share;
    long differing, pixels;
    double masked_min_far, unmasked_min_far; /* rows 0..H/3 (far floor) */
} compare;

/* curv (masked) against curv:mask=off on the same view. */
static compare compare_masked(const scene *s, const pipe_view *v,
                              const char *masked, const char *unmasked)
{
    compare c = {0, 0, -1, 0, (long)v->width * v->height, 1, 1};
    float *a = th_run_share(s, v, masked, &c.mask_share);
    float *b = th_run(s, v, unmasked);
    double sum2 = 0;
    for (int i = 0; i < v->width * v->height; i++) {
        double d = fabs((double)a[i] - (double)b[i]);
        c.max_diff = fmax(c.max_diff, d);
        c.differing += d > 1e-6;
        sum2 += d * d;
        if (i < v->width * (v->height / 3)) {
            c.masked_min_far = fmin(c.masked_min_far, a[i]);
            c.unmasked_min_far = fmin(c.unmasked_min_far, b[i]);
        }
    }
    c.rms_diff = sqrt(sum2 / (double)c.pixels);
    free(a);
    free(b);
    return c;
}

static compare compare_json(const char *json, const char *masked,
                            const char *unmasked)
{
    scene s;
    th_scene(json, &s);
    pipe_view v;
    th_view(&s, W, H, &v);
    compare c = compare_masked(&s, &v, masked, unmasked);
    pipe_view_destroy(&v);
    scene_free(&s);
    return c;
}

static compare compare_file(const char *name, const char *const specs[2])
{
    char path[1024];
    snprintf(path, sizeof path, "%s/bench/scenes/%s.json", CURVAO_SOURCE_DIR,
             name);
    scene s;
    scene_error e;
    if (!scene_load(path, &s, &e))
        fail_msg("%s", e.msg);
    pipe_view v;
    th_view(&s, W, H, &v);
    compare c = compare_masked(&s, &v, specs[0], specs[1]);
    pipe_view_destroy(&v);
    scene_free(&s);
    return c;
}

/* The AO is (almost) the same with and without the mask: what it leaves
   out had no crease and no contact to find. */
#define SAME_SHARE 0.001
#define SAME_RMS 1e-3

/* At full size, what the horizon would have read where the mask leaves
   it out: the diagonal slices see the 128-segment sphere's facets
   (measured 2.5e-5; 2.4e-7 with the two axes alone), the open floor
   nothing (2.4e-7). */
#define FULL_SIZE_RESIDUE 5e-5

/* At half size, what mask=off reads on the smooth sphere and the open
   floor: measured one R16F step (4.9e-4). The downsample keeps each
   block's nearest sample as it is, the same corner of every block on a
   plane, so the floor stays a plane to the horizon (docs/DESIGN.md
   13.2). Until the downsample moved its samples along their tangent
   planes, this read up to 0.017 where the view grazes (the floor's far
   edge at 5 degrees, the sphere's rim). */
#define HALF_SIZE_UNMASKED 0.0025

/* At half size: at most 5 steps of the R16F output near 1 (measured: 4 on
   the open floor's far horizon, 1 on the contact scene's floor). */
#define HALF_SIZE_RESIDUE 0.0025

/* The two sizes, as (masked, unmasked) specs: full size, then the
   default. */
static const char *const k_specs[2][2] = {
    {"curv:scale=1", "curv:scale=1,mask=off"},
    {"curv", "curv:mask=off"},
};

static void assert_same(const char *name, int size, const compare *c)
{
    printf("%-10s %s: tiles run %.2f, |masked - unmasked| max %.3g, rms "
           "%.2g, %ld of %ld px\n",
           name, size == 0 ? "full size" : "half size", c->mask_share,
           c->max_diff, c->rms_diff, c->differing, c->pixels);
    if (size == 0)
        assert_true((double)c->differing <= SAME_SHARE * (double)c->pixels);
    else
        assert_true(c->max_diff <= HALF_SIZE_RESIDUE);
    assert_true(c->rms_diff <= SAME_RMS);
}

static void test_mask_keeps_the_ao(void **state)
{
    (void)state;
    static const char *const files[] = {"spheres", "room", "suzanne",
                                        "wedge_90"};
    for (int size = 0; size < 2; size++) {
        for (size_t i = 0; i < sizeof files / sizeof *files; i++) {
            compare c = compare_file(files[i], k_specs[size]);
            assert_same(files[i], size, &c);
            assert_true(c.mask_share > 0.0 && c.mask_share <= 1.0);
        }
        compare c = compare_json(th_contact_scene_json(), k_specs[size][0],
                                 k_specs[size][1]);
        assert_same("contact", size, &c);
        /* the floor far from the sphere and the box needs no pass */
        assert_true(c.mask_share > 0.05 && c.mask_share < 0.9);
    }
}

/* Nothing to find, nothing run. */
static void test_mask_leaves_out_smooth_and_flat(void **state)
{
    (void)state;
    for (int size = 0; size < 2; size++) {
        const char *const *sp = k_specs[size];
        compare sphere = compare_json(k_lone_sphere, sp[0], sp[1]);
        compare floor = compare_json(k_open_floor, sp[0], sp[1]);
        printf("%s: lone sphere tiles run %.2f (max diff %.2g); open floor "
               "%.2f (max diff %.2g)\n",
               sp[0], sphere.mask_share, sphere.max_diff, floor.mask_share,
               floor.max_diff);
        double bar = size == 0 ? FULL_SIZE_RESIDUE : HALF_SIZE_UNMASKED;
        assert_true(sphere.mask_share == 0.0);
        assert_true(floor.mask_share == 0.0);
        assert_true(sphere.max_diff <= bar);
        assert_true(floor.max_diff <= bar);
    }
}

/* Half resolution: the mask at the working size; the open floor far from
   the objects reads no contact, with or without the mask. */
static void test_mask_at_half_resolution(void **state)
{
    (void)state;
    /* filter=off: the mask's effect alone (the footprint's own reading of
       this floor: tests/test_footprint.c) */
    compare c =
        compare_json(th_contact_scene_json(), "curv:scale=0.5,filter=off",
                     "curv:scale=0.5,mask=off,filter=off");
    printf("contact at half size: tiles run %.2f, far floor min AO masked "
           "%.4f, unmasked %.4f\n",
           c.mask_share, c.masked_min_far, c.unmasked_min_far);
    /* 0.995: the curvature term's own reading of the half-size floor; the
       unmasked pass read 0.987 near the floor's far edge, whose samples
       the first downsample left off their plane */
    assert_true(c.masked_min_far >= 0.995);
    assert_true(c.unmasked_min_far >= 0.995);
    assert_true(c.mask_share > 0.05 && c.mask_share < 0.9);
}

/* A method without the pass says so. */
static void test_share_without_pass(void **state)
{
    (void)state;
    scene s;
    th_scene(k_lone_sphere, &s);
    pipe_view v;
    th_view(&s, 64, 48, &v);
    static const char *const specs[] = {
        "gtao", "curv-ball", "curv:crease=off,contact=off", "curv:mask=off"};
    for (size_t i = 0; i < sizeof specs / sizeof *specs; i++) {
        double share = 0;
        free(th_run_share(&s, &v, specs[i], &share));
        assert_true(share == -1.0);
    }
    pipe_view_destroy(&v);
    scene_free(&s);
}

/* Without the caller's depth buffer nothing but the curvature passes
 * writes the output, so every tile must be drawn by one of them, also where
 * the mask's samples (CAO_CREASE_MASK_STEP px apart) saw no geometry: a
 * flat wire one pixel wide, facing the camera, at x = 2 between the
 * samples of the first tile column, on background. Both must come out
 * open (AO 1), written. */
static void test_every_tile_written(void **state)
{
    (void)state;
    enum { WW = 64, WH = 48, WIRE_X = 2 };
    assert_int_not_equal(WIRE_X % CAO_CREASE_MASK_STEP, 0);
    float *depth = calloc((size_t)WW * WH, sizeof *depth);
    float *normal = calloc((size_t)WW * WH * 4, sizeof *normal);
    assert_non_null(depth);
    assert_non_null(normal);
    for (int y = 0; y < WH; y++) {
        depth[y * WW + WIRE_X] = 2.0f;
        for (int x = 0; x < WW; x++)
            normal[4 * (y * WW + x) + 2] = 1.0f;
    }
    float *ao = th_run_arrays_fov(depth, normal, WW, WH, 60.0f, 0.3f, "curv");
    int unwritten = 0;
    float wire_min = 1.0f;
    for (int i = 0; i < WW * WH; i++) {
        if (depth[i] > 0)
            wire_min = fminf(wire_min, ao[i]);
        else
            unwritten += ao[i] != 1.0f;
    }
    printf("wire between the mask's samples: background pixels != 1: %d, "
           "wire AO min %.4f\n",
           unwritten, (double)wire_min);
    assert_int_equal(unwritten, 0);
    assert_true(wire_min >= 0.99f);
    free(ao);
    free(depth);
    free(normal);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_mask_keeps_the_ao),
        cmocka_unit_test(test_mask_leaves_out_smooth_and_flat),
        cmocka_unit_test(test_mask_at_half_resolution),
        cmocka_unit_test(test_share_without_pass),
        cmocka_unit_test(test_every_tile_written),
    };
    int rc = cmocka_run_group_tests(tests, NULL, NULL);
    th_context_release();
    return rc;
}
