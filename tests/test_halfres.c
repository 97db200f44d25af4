/* test_halfres.c - the AO at half resolution (cao_desc.resolution_scale =
 * 0.5, docs/DESIGN.md 13.2): an open plane stays open, a sphere on a plane
 * matches the full-resolution AO away from edges, the downsample and
 * upsample and their half-size targets exist only at 0.5, odd sizes and
 * resizes work, and values other than 0, 1 and 0.5 are refused by name. */
#include "harness.h"

#include "composite.h"
#include "cao_constants.h"
#include "glh.h"

#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <cmocka.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

enum { W = 320, H = 240 };

/* The methods that leave an open plane open at full size (>= 0.98; the
   closed form is 1). Not gtao (0.961 at full size where the plane recedes
   to grazing, 0.943 at half) nor crytek (0.61: it darkens open planes by
   design, README): for them "stays open" has nothing to hold to. */
static const char *const k_open_methods[] = {"curv", "curv-ball:step=auto",
                                             "hbao"};
#define OPEN_COUNT (sizeof k_open_methods / sizeof *k_open_methods)
static const char *const k_methods[] = {"curv", "curv-ball:step=auto", "gtao",
                                        "hbao", "crytek"};
#define METHOD_COUNT (sizeof k_methods / sizeof *k_methods)

static void half_spec(const char *spec, char *out, size_t n)
{
    snprintf(out, n, "%s%sscale=0.5", spec, strchr(spec, ':') ? "," : ":");
}

/* No geometry near the plane but the plane: AO 1 at full size for every
   method here, and half size must not darken it (>= 0.98), also depth-only
   and at an odd size, where the last half-size column and row cover one
   full-size pixel. */
static void test_open_plane_stays_open(void **state)
{
    (void)state;
    const int sizes[2][2] = {{W, H}, {W - 1, H - 3}};
    scene s;
    th_open_plane_scene(&s);
    for (int z = 0; z < 2; z++) {
        int w = sizes[z][0], h = sizes[z][1];
        pipe_view v;
        float *depth = th_view_depth(&s, w, h, &v);
        for (size_t m = 0; m < OPEN_COUNT; m++) {
            for (int depth_only = 0; depth_only < 2; depth_only++) {
                char spec[96];
                half_spec(k_open_methods[m], spec, sizeof spec);
                if (depth_only)
                    strcat(spec, ",normals=depth");
                float *ao = th_run(&s, &v, spec);
                double lo = 1;
                long background_dark = 0;
                for (size_t i = 0; i < (size_t)w * h; i++) {
                    if (depth[i] > 0)
                        lo = fmin(lo, ao[i]);
                    else
                        background_dark += ao[i] != 1.0f;
                }
                printf("%dx%d open plane %-40s min AO %.4f\n", w, h, spec, lo);
                assert_true(lo >= 0.98);
                assert_int_equal(background_dark, 0);
                free(ao);
            }
        }
        free(depth);
        pipe_view_destroy(&v);
    }
    scene_free(&s);
}

/* Two planes meeting at a crease (a 90-degree wedge, its edge oblique on
   screen) have no curvature on either face, so curv's curvature term alone
   (contact=off: no horizon) must leave them open at half size. A 2x2
   block that straddles the edge averages the two faces' normals; where
   one of its four samples lies on the other face the mean turns by 18
   degrees, inside the crease angle, and before the fit left such taps
   out (docs/DESIGN.md 13.7) it read them as curvature: dark dots along
   the edge (here min AO 0.80, 1231 px below 0.98), which crawled under
   motion. */
static void test_crease_reads_no_curvature_at_half(void **state)
{
    (void)state;
    scene s;
    th_scene("{\"camera\": {\"eye\": [-2.6, 2.1, 1.7], \"target\": [-0.5, 0, "
             "-0.4], \"fov_y_deg\": 45, \"near\": 0.05, \"far\": 100},"
             " \"ao\": {\"radius\": 0.5}, \"objects\": [{\"type\": "
             "\"wedge\", \"size\": [12, 6], \"angle_deg\": 90}]}",
             &s);
    pipe_view v;
    float *depth = th_view_depth(&s, W, H, &v);
    float *ao = th_run(&s, &v, "curv:contact=off,scale=0.5");
    double lo = 1;
    long dark = 0;
    for (size_t i = 0; i < (size_t)W * H; i++) {
        if (depth[i] > 0) {
            lo = fmin(lo, ao[i]);
            dark += ao[i] < 0.98f;
        }
    }
    printf("90-degree crease, curv:contact=off,scale=0.5: min AO %.4f, %ld "
           "px below 0.98\n",
           lo, dark);
    assert_true(lo >= 0.98);
    free(ao);
    free(depth);
    pipe_view_destroy(&v);
    scene_free(&s);
}

/* Half against full size on a sphere resting on a plane (contact, a
   silhouette, curvature), over pixels at least 4 px from any depth step:
   the upsample is meant to change AO only through the coarser sampling.
   Both images are first averaged over 9x9 windows of such pixels: gtao and
   hbao sample with a 4x4 noise tile, which at half size covers 8x8 pixels,
   so their per-pixel noise differs between the two by design. The
   tolerance (mean |difference| 0.01, RMS 0.025) is a fifth to a half of
   the smallest RMSE the methods have against the reference on the
   built-in scenes (0.045, README), so a half-size run that passes is not
   measurably worse there; a broken upsample (a half-pixel shift, the AO of
   the wrong surface) gives several times more. */
#define HALF_MEAN_TOL 0.01
#define HALF_RMS_TOL 0.025

#define HALF_WINDOW 4

/* The mean of img over the masked pixels within HALF_WINDOW px of i. */
static double window_mean(const float *img, const unsigned char *mask, int x,
                          int y)
{
    double sum = 0;
    int n = 0;
    for (int dy = -HALF_WINDOW; dy <= HALF_WINDOW; dy++)
        for (int dx = -HALF_WINDOW; dx <= HALF_WINDOW; dx++) {
            int u = x + dx, v = y + dy;
            if (u < 0 || v < 0 || u >= W || v >= H || !mask[v * W + u])
                continue;
            sum += img[v * W + u];
            n++;
        }
    return sum / n;
}

static void test_sphere_on_plane_matches_full_size(void **state)
{
    (void)state;
    scene s;
    th_scene("{\"camera\": {\"eye\": [0, 1.4, 3.2], \"target\": [0, 0.4, 0]},"
             " \"ao\": {\"radius\": 0.5}, \"objects\": ["
             " {\"type\": \"plane\", \"size\": [6, 6]},"
             " {\"type\": \"sphere\", \"radius\": 0.6, \"segments\": 128,"
             "  \"transform\": {\"translate\": [0, 0.6, 0]}}]}",
             &s);
    pipe_view v;
    float *depth = th_view_depth(&s, W, H, &v);
    unsigned char *inside = th_interior_mask(depth, W, H, 4);
    for (size_t m = 0; m < METHOD_COUNT; m++) {
        char spec[96];
        half_spec(k_methods[m], spec, sizeof spec);
        float *full = th_run(&s, &v, k_methods[m]);
        float *half = th_run(&s, &v, spec);
        th_stats st = {0};
        double sum = 0;
        for (int y = 0; y < H; y++)
            for (int x = 0; x < W; x++) {
                if (!inside[y * W + x])
                    continue;
                double e = fabs(window_mean(half, inside, x, y) -
                                window_mean(full, inside, x, y));
                th_stats_add(&st, e);
                sum += e;
            }
        double mean = sum / (double)st.n;
        printf("sphere on plane %-32s %ld px: mean |half - full| %.4f, RMS "
               "%.4f, worst %.3f\n",
               spec, st.n, mean, th_stats_rms(&st), st.worst);
        assert_true(st.n > W * H / 3);
        assert_true(mean <= HALF_MEAN_TOL);
        assert_true(th_stats_rms(&st) <= HALF_RMS_TOL);
        free(half);
        free(full);
    }
    free(inside);
    free(depth);
    pipe_view_destroy(&v);
    scene_free(&s);
}

/* The upsample's tiles (docs/DESIGN.md 13.5) against the bilateral
   upsample on every pixel (desc.crease_mask off), on the contact scene (a
   sphere and a box on a floor: silhouettes, a contact, creases, the
   floor's open far edge). On a tile the classify calls one surface, the
   samples lie on one plane with the pixel to within a few
   CAO_UPSAMPLE_PLANAR_TOL of depth, so the bilateral weights are near the
   bilinear ones: measured 4e-5 (gtao), 2.3e-6 (hbao); a tile with a depth step
   or background read bilinearly differs by the AO across the step (0.29 with
   the tolerance at 1, which calls every tile with geometry one surface). Some
   pixels must differ at all, or no tile was bilinear. Without the z-buffer in
   the frame the bilinear tiles run the program that tests for background: the
   same AO on geometry, and 1 on background. */
#define TILED_UPSAMPLE_TOL 0.001

static void test_tiled_upsample_matches_bilateral(void **state)
{
    (void)state;
    scene s;
    th_scene(th_contact_scene_json(), &s);
    pipe_view v;
    float *depth = th_view_depth(&s, W, H, &v);
    static const char *const specs[] = {"gtao:scale=0.5", "hbao:scale=0.5"};
    for (size_t m = 0; m < sizeof specs / sizeof *specs; m++) {
        pipe_method pm;
        char err[256];
        assert_true(pipe_parse_method(specs[m], &pm, err, sizeof err));
        float *tiled = th_run_method(&pm, &s, &v, true);
        float *untested = th_run_method(&pm, &s, &v, false);
        pm.desc.crease_mask = CAO_OFF;
        float *bilateral = th_run_method(&pm, &s, &v, true);
        double worst = 0, worst_untested = 0, worst_background = 0;
        long differ = 0, geometry = 0;
        for (int i = 0; i < W * H; i++) {
            if (!(depth[i] > 0)) {
                worst_background =
                    fmax(worst_background, fabs(untested[i] - 1.0));
                continue;
            }
            geometry++;
            double e = fabs(tiled[i] - bilateral[i]);
            worst = fmax(worst, e);
            differ += e > 0;
            worst_untested = fmax(worst_untested, fabs(untested[i] - tiled[i]));
        }
        printf("%s: tiled against bilateral: %ld of %ld px differ, worst "
               "%.2g; without the z-buffer worst %.2g, background %.2g\n",
               specs[m], differ, geometry, worst, worst_untested,
               worst_background);
        assert_true(differ > 0);
        assert_true(worst <= TILED_UPSAMPLE_TOL);
        assert_true(worst_untested == 0.0);
        assert_true(worst_background == 0.0);
        free(tiled);
        free(untested);
        free(bilateral);
    }
    free(depth);
    pipe_view_destroy(&v);
    scene_free(&s);
}

static cao_context *create_at(const char *spec, float scale, int w, int h)
{
    pipe_method m;
    char err[256];
    assert_true(pipe_parse_method(spec, &m, err, sizeof err));
    m.desc.resolution_scale = scale;
    return th_create_parsed(&m, spec, w, h);
}

/* At scale 1: no downsample, no upsample, no half-size target; 0 is the
   method's default (CAO_DEFAULT_CURV_SCALE for curv, full size for the
   others). At 0.5: the downsample's two first (depth, then the normals
   where it found geometry), the method's passes, then the upsample's four
   (classify, runs, its bilinear and its bilateral tiles: five programs,
   the bilinear one also without its background test), and the half-size
   R32F depth, RGBA16F normals, R16F AO and 32-bit depth buffer, the
   upsample's tiles (two R8 classes and an R16F run each) and the blur's
   scratch targets at half size. */
static size_t tile_count(int px, int tile_px)
{
    return (size_t)((px + tile_px - 1) / tile_px);
}

static void test_resources_only_at_half(void **state)
{
    (void)state;
    const char *specs[] = {"curv", "gtao", "hbao"};
    const size_t half_px = (size_t)(W / 2) * (H / 2);
    for (size_t m = 0; m < 3; m++) {
        cao_resources full, by_default, half;
        cao_context *a = create_at(specs[m], 1.0f, W, H);
        cao_context *b = create_at(specs[m], 0.0f, W, H);
        cao_context *c = create_at(specs[m], 0.5f, W, H);
        cao_get_resources(a, &full);
        cao_get_resources(b, &by_default);
        assert_int_equal(cao_get_resources(c, &half), CAO_OK);
        printf("%s: passes %d / %d, programs %d / %d, bytes %zu / %zu\n",
               specs[m], full.passes, half.passes, full.programs, half.programs,
               full.texture_bytes, half.texture_bytes);
        const cao_resources *expected =
            strcmp(specs[m], "curv") == 0 && CAO_DEFAULT_CURV_SCALE < 1.0f
                ? &half
                : &full;
        assert_int_equal(by_default.passes, expected->passes);
        assert_int_equal(by_default.texture_bytes, expected->texture_bytes);
        assert_false(th_has_pass(&full, "downsample"));
        assert_false(th_has_pass(&full, "upsample"));
        assert_false(th_has_pass(&full, "upsample-classify"));
        assert_int_equal(half.passes, full.passes + 6);
        assert_int_equal(half.programs, full.programs + 7);
        assert_string_equal(half.pass_names[0], "downsample");
        assert_string_equal(half.pass_names[1], "downsample-normals");
        const char *const upsample[4] = {"upsample-classify", "upsample-runs",
                                         "upsample", "upsample-edges"};
        for (int i = 0; i < 4; i++)
            assert_string_equal(half.pass_names[half.passes - 4 + i],
                                upsample[i]);
        assert_int_equal(cao_pass_kind_of(c, 0), CAO_PASS_PREFILTER);
        assert_int_equal(cao_pass_kind_of(c, 1), CAO_PASS_PREFILTER);
        assert_int_equal(cao_pass_kind_of(c, half.passes - 1),
                         CAO_PASS_UPSAMPLE);
        /* the scratch targets (2 bytes a texel) shrink to half size */
        size_t blur = (size_t)full.blur_targets * 2;
        assert_int_equal(half.blur_targets, full.blur_targets);
        /* curv's crease tiles (RG16F classes + R8 mask + R16F runs, one
           texel per CAO_CREASE_TILE_PX square), and
           hbao's and gtao's depth MIP chain follow the working size too */
        size_t tiles = 0, chain_full = 0, chain_half = 0;
        /* two R8 classes and one R16F run per upsample tile */
        const size_t upsample_tiles = 4 * tile_count(W, CAO_UPSAMPLE_TILE_PX) *
                                      tile_count(H, CAO_UPSAMPLE_TILE_PX);
        if (strcmp(specs[m], "curv") == 0) {
            /* (its default horizon=slice makes no footprint normals) */
            tiles = 7 * (tile_count(W, CAO_CREASE_TILE_PX) *
                             tile_count(H, CAO_CREASE_TILE_PX) -
                         tile_count((W + 1) / 2, CAO_CREASE_TILE_PX) *
                             tile_count((H + 1) / 2, CAO_CREASE_TILE_PX));
        } else {
            chain_full = th_depth_mip_bytes(W, H);
            chain_half = th_depth_mip_bytes(W / 2, H / 2);
        }
        assert_int_equal(half.texture_bytes,
                         full.texture_bytes - blur * W * H + blur * half_px +
                             half_px * (4 + 8 + 2 + 4) + upsample_tiles -
                             tiles - chain_full + chain_half);
        cao_destroy(a);
        cao_destroy(b);
        cao_destroy(c);
    }
}

/* A resize re-makes the half-size targets at the new size (odd, so the
   rounding is exercised), and the AO of the open plane stays open. */
static void test_resize_at_half(void **state)
{
    (void)state;
    scene s;
    th_open_plane_scene(&s);
    pipe_view big, small;
    th_view(&s, W, H, &big);
    float *depth = th_view_depth(&s, 161, 97, &small);
    cao_context *ao = th_create("curv:scale=0.5", &s, &big);
    cao_frame f = pipe_frame(&big);
    assert_int_equal(cao_render(ao, &f), CAO_OK);
    assert_int_equal(cao_resize(ao, 161, 97), CAO_OK);
    cao_resources r;
    cao_get_resources(ao, &r);
    f = pipe_frame(&small);
    assert_int_equal(cao_render(ao, &f), CAO_OK);
    float *out = malloc(sizeof(float) * 161 * 97);
    assert_non_null(out);
    comp_read(cao_output_texture(ao), GL_RED, 161, 97, 1, out);
    double lo = 1;
    for (size_t i = 0; i < 161 * 97; i++)
        if (depth[i] > 0)
            lo = fmin(lo, out[i]);
    printf("resized to 161x97: min AO %.4f, %zu bytes\n", lo, r.texture_bytes);
    assert_true(lo >= 0.98);
    free(out);
    free(depth);
    cao_destroy(ao);
    pipe_view_destroy(&small);
    pipe_view_destroy(&big);
    scene_free(&s);
}

static void test_bad_scale_refused(void **state)
{
    (void)state;
    const float bad[] = {0.25f, 0.75f, 2.0f, -0.5f, -1.0f, NAN, INFINITY};
    for (size_t i = 0; i < sizeof bad / sizeof *bad; i++) {
        cao_desc d = {0};
        d.width = 64;
        d.height = 64;
        d.resolution_scale = bad[i];
        d.get_proc_address = ctx_loader(th_context());
        cao_context *ao = NULL;
        assert_int_equal(cao_create(&d, &ao), CAO_ERROR_INVALID_ARGUMENT);
        const char *msg = cao_last_error(ao);
        printf("resolution_scale %g: %s\n", (double)bad[i], msg);
        assert_non_null(strstr(msg, "desc.resolution_scale"));
        assert_non_null(strstr(msg, "expected 1 or 0.5"));
        cao_destroy(ao);
    }
    /* and through a method spec, before any context */
    pipe_method m;
    char err[256];
    assert_false(pipe_parse_method("gtao:scale=0.3", &m, err, sizeof err));
    printf("%s\n", err);
    assert_non_null(strstr(err, "scale"));
    assert_non_null(strstr(err, "1 or 0.5"));
    /* a resize keeps the scale (no new check fails on a good one) */
    cao_context *ao = create_at("curv", 0.5f, 64, 64);
    assert_int_equal(cao_resize(ao, 65, 33), CAO_OK);
    cao_destroy(ao);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_open_plane_stays_open),
        cmocka_unit_test(test_crease_reads_no_curvature_at_half),
        cmocka_unit_test(test_sphere_on_plane_matches_full_size),
        cmocka_unit_test(test_tiled_upsample_matches_bilateral),
        cmocka_unit_test(test_resources_only_at_half),
        cmocka_unit_test(test_resize_at_half),
        cmocka_unit_test(test_bad_scale_refused),
    };
    return cmocka_run_group_tests(tests, NULL, th_group_teardown);
}
