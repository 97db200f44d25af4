/* test_reference_io.c - the ray-traced reference beyond its AO values:
 * determinism across seeds and thread counts, linear depth and view normals
 * of a plane against the camera's own geometry, background pixels, invalid
 * arguments, and the on-disk cache (its key follows R: scene_with_radius).
 * Expected values never come from the code under test.
 *
 * What it does not: AO against closed forms (test_reference_ao.c); timing.
 */
#define _POSIX_C_SOURCE 200809L

/* cmocka needs these first, in this order */
// clang-format off
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <setjmp.h>
#include <cmocka.h>
// clang-format on

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "harness.h"
#include "ref_fixtures.h"

/* ------------------------------------------------------------------ */
/* determinism                                                          */

static void test_deterministic(void **state)
{
    (void)state;
    scene s;
    th_wall_scene(1.0, &s);
    ref_image a = th_ref_render(&s, 40, 24, 64, 0.0f, 11, 1, NULL);
    ref_image b = th_ref_render(&s, 40, 24, 64, 0.0f, 11, 2, NULL);
    ref_image c = th_ref_render(&s, 40, 24, 64, 0.0f, 11, 2, NULL);
    ref_image other = th_ref_render(&s, 40, 24, 64, 0.0f, 12, 2, NULL);
    assert_true(th_ref_same_image(&a, &b));
    assert_true(th_ref_same_image(&b, &c));
    assert_false(
        th_ref_same_image(&a, &other)); /* the seed does choose the samples */
    ref_image_free(&a);
    ref_image_free(&b);
    ref_image_free(&c);
    ref_image_free(&other);
    scene_free(&s);
}

/* ------------------------------------------------------------------ */
/* depth, normals, background                                           */

static void test_plane_depth_and_normal(void **state)
{
    (void)state;
    scene s;
    /* oblique, non-square, off-axis: depth and normal per pixel from the
     * camera's own geometry and the plane y = 0 */
    th_scene("{\"camera\": {\"eye\": [0.3,2,0.7], \"target\": [1,0,-1], "
             "\"fov_y_deg\": 60},"
             " \"ao\": {\"radius\": 0.5}, \"objects\": [{\"type\": \"plane\", "
             "\"size\": [40,40]}]}",
             &s);
    const int w = 48, h = 32;
    ref_image img = th_ref_render(&s, w, h, 16, 0.0f, 1, 0, NULL);
    double f[3], r[3], u[3];
    {
        /* the view basis, to express the plane normal (0,1,0) in view space */
        double d0[3];
        th_camera_ray(&s.camera, 0, 0, 1, 1,
                      d0); /* w = h = 1: the centre, = forward */
        memcpy(f, d0, sizeof f);
        r[0] = -f[2];
        r[1] = 0.0;
        r[2] = f[0]; /* f x (0,1,0) */
        double len = sqrt(r[0] * r[0] + r[2] * r[2]);
        r[0] /= len;
        r[2] /= len;
        u[0] = r[1] * f[2] - r[2] * f[1];
        u[1] = r[2] * f[0] - r[0] * f[2];
        u[2] = r[0] * f[1] - r[1] * f[0];
    }
    int floor_px = 0;
    for (int y = 0; y < h; y++)
        for (int x = 0; x < w; x++) {
            double d[3];
            th_camera_ray(&s.camera, x, y, w, h, d);
            size_t i = (size_t)y * (size_t)w + (size_t)x;
            double t = d[1] < 0.0 ? -2.0 / d[1] : -1.0;
            double px = 0.3 + t * d[0], pz = 0.7 + t * d[2];
            if (t < 0.0 || t > 100.0 || fabs(px) > 19.9 || fabs(pz) > 19.9) {
                if (t < 0.0) /* looking up: nothing there */
                    assert_near(img.depth[i], 0.0f, 0.0f);
                continue;
            }
            floor_px++;
            assert_near(img.depth[i], t, 1e-4 * t);
            assert_near(img.normal[3 * i + 0], r[1], 1e-5);
            assert_near(img.normal[3 * i + 1], u[1], 1e-5);
            assert_near(img.normal[3 * i + 2], -f[1], 1e-5);
        }
    assert_true(floor_px > w * h / 3);
    ref_image_free(&img);
    scene_free(&s);
}

static void test_plane_depth_straight_down(void **state)
{
    (void)state;
    scene s;
    th_scene("{\"camera\": {\"eye\": [0,2.5,0], \"target\": [0,0,0], \"up\": "
             "[0,0,-1]},"
             " \"ao\": {\"radius\": 0.5}, \"objects\": [{\"type\": \"plane\", "
             "\"size\": [40,40]}]}",
             &s);
    ref_image img = th_ref_render(&s, 32, 32, 16, 0.0f, 1, 0, NULL);
    for (int i = 0; i < 32 * 32; i++) {
        assert_near(img.depth[i], 2.5f, 2.5e-4f);
        assert_near(img.normal[3 * i + 2], 1.0f, 1e-6f); /* facing the camera */
    }
    ref_image_free(&img);
    scene_free(&s);
}

static void test_background(void **state)
{
    (void)state;
    scene s;
    th_scene("{\"camera\": {\"eye\": [0,1,0], \"target\": [0,2,1]}, \"ao\": "
             "{\"radius\": 0.5},"
             " \"objects\": [{\"type\": \"plane\", \"size\": [4,4]}]}",
             &s);
    ref_stats st;
    ref_image img = th_ref_render(&s, 32, 16, 64, 0.0f, 1, 0, &st);
    for (int i = 0; i < 32 * 16; i++) {
        assert_near(img.ao[i], 1.0f, 0.0f);
        assert_near(img.stderr_[i], 0.0f, 0.0f);
        assert_near(img.depth[i], 0.0f, 0.0f);
        for (int k = 0; k < 3; k++)
            assert_near(img.normal[3 * i + k], 0.0f, 0.0f);
    }
    assert_int_equal(st.ao_rays, 0); /* no work on background */
    assert_int_equal(st.rays, 32 * 16);
    ref_image_free(&img);
    scene_free(&s);
}

static void test_invalid_arguments(void **state)
{
    (void)state;
    scene s;
    th_open_plane_scene(&s);
    ref_desc d;
    memset(&d, 0, sizeof d);
    ref_image img;
    char err[256] = "";
    assert_false(ref_render(&s, &d, &img, NULL, err, sizeof err)); /* no size */
    assert_non_null(strstr(err, "size"));
    assert_null(img.ao);
    d.width = d.height = 8;
    d.spp = -1;
    assert_false(ref_render(&s, &d, &img, NULL, err, sizeof err));
    scene_free(&s);
}

/* ------------------------------------------------------------------ */
/* cache                                                                */

static void test_cache(void **state)
{
    (void)state;
    char dir[] = "/tmp/test_reference_cache.XXXXXX", sub[600];
    assert_non_null(mkdtemp(dir));
    scene s;
    th_wall_scene(1.0, &s);
    ref_desc d;
    memset(&d, 0, sizeof d);
    d.width = 24;
    d.height = 16;
    d.spp = 32;
    d.seed = 4;
    d.quiet = true;
    d.cache_dir = dir;
    char err[512], path[1024];

    /* An interrupted run left a half-written entry for this very key. */
    char key[17];
    ref_cache_key(&s, &d, key);
    assert_int_equal(strlen(key), 16);
    snprintf(path, sizeof path, "%s/%s.tmp.424242", dir, key);
    assert_int_equal(mkdir(path, 0777), 0);
    snprintf(path, sizeof path, "%s/%s.tmp.424242/ao.exr", dir, key);
    FILE *junk = fopen(path, "wb");
    assert_non_null(junk);
    fputs("not an image", junk);
    fclose(junk);

    ref_image first, second;
    ref_stats st1, st2;
    assert_true(ref_render(&s, &d, &first, &st1, err, sizeof err));
    assert_false(st1.from_cache);
    assert_string_equal(st1.cache_key, key);
    assert_true(st1.ao_rays > 0);
    snprintf(path, sizeof path, "%s/%s.tmp.%ld", dir, key, (long)getpid());
    struct stat sb;
    assert_int_not_equal(stat(path, &sb), 0); /* our temporary is gone */
    snprintf(path, sizeof path, "%s/%s/normal.exr", dir, key);
    assert_int_equal(stat(path, &sb), 0); /* the entry is complete */

    assert_true(ref_render(&s, &d, &second, &st2, err, sizeof err));
    assert_true(st2.from_cache);
    assert_int_equal(st2.rays, 0);
    assert_true(th_ref_same_image(&first, &second));

    /* another key, in a cache directory whose parents do not exist yet */
    d.seed = 5;
    snprintf(sub, sizeof sub, "%s/new/cache", dir);
    d.cache_dir = sub;
    ref_image third;
    ref_stats st3;
    assert_true(ref_render(&s, &d, &third, &st3, err, sizeof err));
    assert_false(st3.from_cache);
    assert_string_not_equal(st3.cache_key, key);
    snprintf(path, sizeof path, "%s/%s/ao.exr", sub, st3.cache_key);
    assert_int_equal(stat(path, &sb), 0);

    ref_image_free(&first);
    ref_image_free(&second);
    ref_image_free(&third);
    scene_free(&s);
    char cmd[600];
    snprintf(cmd, sizeof cmd, "rm -rf '%s'", dir);
    assert_int_equal(system(cmd), 0);
}

/* The radius sweep's references (bench_sweep.c): scene_with_radius gives
   another key for another R, the same one back for the same R, and a trace
   at a larger R next to the wall is darker (not the cached smaller-R
   image). */
static void test_cache_key_follows_radius(void **state)
{
    (void)state;
    char dir[] = "/tmp/test_reference_radius.XXXXXX";
    assert_non_null(mkdtemp(dir));
    scene s, wide, back;
    th_wall_scene(1.0, &s);
    scene_with_radius(&s, 2.0f * s.ao_radius, &wide);
    scene_with_radius(&wide, s.ao_radius, &back);
    ref_desc d;
    memset(&d, 0, sizeof d);
    d.width = 24;
    d.height = 16;
    d.spp = 32;
    d.quiet = true;
    d.cache_dir = dir;
    char k1[17], k2[17], k3[17], err[512];
    ref_cache_key(&s, &d, k1);
    ref_cache_key(&wide, &d, k2);
    ref_cache_key(&back, &d, k3);
    assert_string_not_equal(k1, k2);
    assert_string_equal(k1, k3);
    ref_image a, b;
    ref_stats sa, sb;
    assert_true(ref_render(&s, &d, &a, &sa, err, sizeof err));
    assert_true(ref_render(&wide, &d, &b, &sb, err, sizeof err));
    assert_false(sb.from_cache);
    double ma = 0, mb = 0;
    for (int i = 0; i < d.width * d.height; i++) {
        ma += a.ao[i];
        mb += b.ao[i];
    }
    printf("wall scene: mean AO %.4f at R, %.4f at 2R\n",
           ma / (d.width * d.height), mb / (d.width * d.height));
    assert_true(mb < ma);
    ref_image_free(&a);
    ref_image_free(&b);
    scene_free(&s);
    char cmd[600];
    snprintf(cmd, sizeof cmd, "rm -rf '%s'", dir);
    assert_int_equal(system(cmd), 0);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_deterministic),
        cmocka_unit_test(test_plane_depth_and_normal),
        cmocka_unit_test(test_plane_depth_straight_down),
        cmocka_unit_test(test_background),
        cmocka_unit_test(test_invalid_arguments),
        cmocka_unit_test(test_cache),
        cmocka_unit_test(test_cache_key_follows_radius),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
