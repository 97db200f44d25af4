/* test_reference_ao.c - the ray-traced reference's AO against closed forms.
 *
 * What it checks (docs/DESIGN.md section 2 gives the closed forms): the inside
 * of a sphere (AO = 1 - (R/2rho)^2, and 0 for R >= 2 rho), the bottom of a bowl
 * (1 - d/(2 rho) for rays longer than the bowl), a plane alone (exactly 1), a
 * floor in front of a wall ((arccos c - c sqrt(1-c^2))/pi), the same answers
 * at scales 1e-4 and 1e4, error shrinking at least like 1/sqrt(spp), and
 * adaptive sampling. Expected values never come from the code under test.
 *
 * What it does not: determinism, depth and normals, arguments and the cache
 * (test_reference_io.c); timing (see the dragon driver in the report).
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

#include "curvao_math.h"
#include "harness.h"
#include "ref_fixtures.h"

#define PI 3.14159265358979323846

/* Allowance for the tessellated sphere and bowl (256 segments) and the ray
 * offset, on top of the sampling error: the sagitta of a 256-gon is 7.5e-5
 * of the radius, which moves AO by far less than this. */
#define TESSELLATION_TOL 0.002
/* The bar for every closed form: mean error within 0.005. */
#define MEAN_TOL 0.005

/* ------------------------------------------------------------------ */
/* helpers                                                              */

/* Error statistics of a set of pixels against their closed-form AO. */
typedef struct err_acc {
    int n, outliers;
    double sum, sum_sq, var_sum, worst_z;
} err_acc;

static void acc_add(err_acc *a, float ao, float se, double truth)
{
    double e = (double)ao - truth;
    a->n++;
    a->sum += e;
    a->sum_sq += e * e;
    a->var_sum += (double)se * (double)se;
    double z = fabs(e) / ((double)se + 1e-12);
    if (z > a->worst_z)
        a->worst_z = z;
    if (fabs(e) > 3.0 * (double)se + TESSELLATION_TOL)
        a->outliers++;
}

/* Mean error within 0.005 and within 3 standard errors of the mean (plus the
 * tessellation allowance); no pixel beyond 3 of its standard errors. */
static void acc_check(const err_acc *a, const char *what, int min_pixels)
{
    assert_true(a->n >= min_pixels);
    double mean = a->sum / a->n, se_mean = sqrt(a->var_sum) / a->n;
    print_message(
        "%s: %d px, mean err %+.5f (3 se %.5f), rms %.5f, worst |e|/se %.2f\n",
        what, a->n, mean, 3.0 * se_mean, sqrt(a->sum_sq / a->n), a->worst_z);
    assert_true(fabs(mean) < MEAN_TOL);
    assert_true(fabs(mean) <= 3.0 * se_mean + TESSELLATION_TOL);
    assert_int_equal(a->outliers, 0);
}

static void check_uniform(const ref_image *img, double truth, const char *what)
{
    err_acc a = {0};
    for (int i = 0; i < img->width * img->height; i++) {
        assert_true(img->depth[i] > 0.0f); /* every pixel sees the surface */
        acc_add(&a, img->ao[i], img->stderr_[i], truth);
    }
    acc_check(&a, what, img->width * img->height);
}

static const char *sphere_json(char *buf, size_t n, double scale, double radius)
{
    snprintf(buf, n,
             "{\"camera\": {\"eye\": [0,0,0], \"target\": [%g,%g,%g], "
             "\"fov_y_deg\": 70,"
             " \"near\": %g, \"far\": %g}, \"ao\": {\"radius\": %g},"
             " \"objects\": [{\"type\": \"sphere\", \"radius\": %g, "
             "\"segments\": 256,"
             " \"inside\": true}]}",
             1.0 * scale, 0.3 * scale, 0.2 * scale, 0.01 * scale, 10.0 * scale,
             radius * scale, 1.0 * scale);
    return buf;
}

static void sphere_scene(double scale, double radius, scene *out)
{
    char json[1024];
    th_scene(sphere_json(json, sizeof json, scale, radius), out);
}

static double wall_occlusion(double s, double R)
{
    double c = fmin(1.0, s / R);
    return (acos(c) - c * sqrt(1.0 - c * c)) / PI;
}

/* Every floor pixel in front of the wall, at least R from its side edges,
 * against the closed form; returns the range of distances covered. */
static void check_wall(const scene *s, const ref_image *img, double scale,
                       const char *what)
{
    err_acc a = {0};
    double R = 1.0 * scale, s_min = 1e30, s_max = 0.0;
    for (int y = 0; y < img->height; y++)
        for (int x = 0; x < img->width; x++) {
            double d[3];
            th_camera_ray(&s->camera, x, y, img->width, img->height, d);
            if (d[1] >= 0.0)
                continue;
            double t = -(double)s->camera.eye[1] / d[1];
            double px = (double)s->camera.eye[0] + t * d[0];
            double pz = (double)s->camera.eye[2] + t * d[2];
            size_t i = (size_t)y * (size_t)img->width + (size_t)x;
            /* the pixel sees the floor, not the wall in front of it */
            if (pz <= 0.0 || fabs(px) > 3.0 * scale - R ||
                fabs((double)img->depth[i] - t) > 1e-4 * t)
                continue;
            s_min = fmin(s_min, pz);
            s_max = fmax(s_max, pz);
            acc_add(&a, img->ao[i], img->stderr_[i],
                    1.0 - wall_occlusion(pz, R));
        }
    acc_check(&a, what, img->width * img->height / 4);
    /* the foot, the slope and the open floor all took part */
    assert_true(s_min < 0.1 * R);
    assert_true(s_max > 1.2 * R);
}

/* ------------------------------------------------------------------ */
/* closed forms                                                         */

static void test_sphere_interior(void **state)
{
    (void)state;
    scene s;
    sphere_scene(1.0, 0.8, &s);
    ref_image img = th_ref_render(&s, 48, 48, 512, 0.0f, 1, 0, NULL);
    check_uniform(&img, 1.0 - 0.16, "sphere interior R=0.8");
    ref_image_free(&img);
    scene_free(&s);
}

/* The mesh's normals point away from the camera: the hemisphere and the
 * offset must still face the camera, and the answer must not change. */
static void test_sphere_interior_outward_normals(void **state)
{
    (void)state;
    scene s;
    th_scene(
        "{\"camera\": {\"eye\": [0,0,0], \"target\": [1,0.3,0.2], "
        "\"fov_y_deg\": 70,"
        " \"near\": 0.01, \"far\": 10}, \"ao\": {\"radius\": 0.8},"
        " \"objects\": [{\"type\": \"sphere\", \"radius\": 1, \"segments\": "
        "256}]}",
        &s);
    ref_image img = th_ref_render(&s, 32, 32, 256, 0.0f, 1, 0, NULL);
    check_uniform(&img, 1.0 - 0.16, "sphere interior, outward normals");
    for (int i = 0; i < 32 * 32; i++)
        assert_true(img.normal[3 * i + 2] >
                    0.6f); /* faces the camera (corners: 0.71) */
    ref_image_free(&img);
    scene_free(&s);
}

/* Far from the origin a float ulp (5e-4 at 5000) exceeds the scale-relative
 * offset (1e-4 here): the offset must grow with the coordinates. */
static void test_sphere_far_from_origin(void **state)
{
    (void)state;
    scene s;
    th_scene(
        "{\"camera\": {\"eye\": [5000,0,0], \"target\": [5001,0.3,0.2], "
        "\"fov_y_deg\": 70,"
        " \"near\": 0.01, \"far\": 10}, \"ao\": {\"radius\": 0.8},"
        " \"objects\": [{\"type\": \"sphere\", \"radius\": 1, \"segments\": "
        "256,"
        " \"inside\": true, \"transform\": {\"translate\": [5000,0,0]}}]}",
        &s);
    ref_image img = th_ref_render(&s, 32, 32, 256, 0.0f, 1, 0, NULL);
    check_uniform(&img, 1.0 - 0.16, "sphere interior at x = 5000");
    ref_image_free(&img);
    scene_free(&s);

    /* grazing rays off a plane there must not hit the plane they leave */
    th_scene("{\"camera\": {\"eye\": [5000,5001,5003], \"target\": "
             "[5000,5000,5000]},"
             " \"ao\": {\"radius\": 0.5}, \"objects\": [{\"type\": \"plane\", "
             "\"size\": [40,40],"
             " \"transform\": {\"translate\": [5000,5000,5000]}}]}",
             &s);
    img = th_ref_render(&s, 32, 32, 1024, 0.0f, 1, 0, NULL);
    int hits = 0;
    for (int i = 0; i < 32 * 32; i++) {
        hits += img.depth[i] > 0.0f;
        assert_near(img.ao[i], 1.0f, 0.0f);
    }
    assert_true(hits > 32 * 32 / 2);
    ref_image_free(&img);
    scene_free(&s);
}

static void test_sphere_interior_fully_occluded(void **state)
{
    (void)state;
    scene s;
    sphere_scene(1.0, 2.5, &s);
    ref_image img = th_ref_render(&s, 32, 32, 64, 0.0f, 1, 0, NULL);
    for (int i = 0; i < 32 * 32; i++)
        assert_near(img.ao[i], 0.0f, 0.0f); /* every chord is shorter than R */
    ref_image_free(&img);
    scene_free(&s);
}

static void test_bowl_bottom(void **state)
{
    (void)state;
    /* rho = 1, depth 0.5, rays (R = 10) longer than the bowl: 1 - d/(2 rho).
     * A 1 degree view covers 0.03 around the bottom, where AO changes by
     * O(r^2) ~ 1e-3 at most. */
    scene s;
    th_scene(
        "{\"camera\": {\"eye\": [0,3,0], \"target\": [0,0,0], \"up\": [0,0,-1],"
        " \"fov_y_deg\": 1, \"near\": 0.1, \"far\": 10}, \"ao\": {\"radius\": "
        "10},"
        " \"objects\": [{\"type\": \"bowl\", \"radius\": 1, \"depth\": 0.5,"
        " \"segments\": 256}]}",
        &s);
    ref_image img = th_ref_render(&s, 16, 16, 4096, 0.0f, 3, 0, NULL);
    check_uniform(&img, 1.0 - 0.5 / 2.0, "bowl bottom");
    ref_image_free(&img);
    scene_free(&s);
}

static void test_plane_alone_is_open(void **state)
{
    (void)state;
    scene s;
    th_open_plane_scene(&s);
    ref_image img = th_ref_render(&s, 64, 64, 64, 0.0f, 1, 0, NULL);
    int hits = 0, background = 0;
    for (int i = 0; i < 64 * 64; i++) {
        assert_near(img.ao[i], 1.0f, 0.0f); /* nothing to block any ray */
        if (img.depth[i] > 0.0f)
            hits++;
        else
            background++;
    }
    assert_true(hits > 500 && background > 500); /* both kinds were exercised */
    ref_image_free(&img);
    scene_free(&s);
}

static void test_wall(void **state)
{
    (void)state;
    scene s;
    th_wall_scene(1.0, &s);
    ref_image img = th_ref_render(&s, 64, 64, 1024, 0.0f, 5, 0, NULL);
    check_wall(&s, &img, 1.0, "wall");
    ref_image_free(&img);
    scene_free(&s);
}

/* ------------------------------------------------------------------ */
/* scale, convergence, adaptivity, determinism                          */

static void test_scale_invariance(void **state)
{
    (void)state;
    const double scales[2] = {1e-4, 1e4};
    scene s1;
    sphere_scene(1.0, 0.8, &s1);
    ref_image base = th_ref_render(&s1, 32, 32, 256, 0.0f, 9, 0, NULL);
    for (int k = 0; k < 2; k++) {
        scene s;
        sphere_scene(scales[k], 0.8, &s);
        ref_image img = th_ref_render(&s, 32, 32, 256, 0.0f, 9, 0, NULL);
        check_uniform(&img, 0.84,
                      scales[k] < 1.0 ? "sphere at 1e-4" : "sphere at 1e4");
        double diff = 0.0;
        for (int i = 0; i < 32 * 32; i++) {
            diff += fabs((double)img.ao[i] - (double)base.ao[i]);
            assert_near(img.depth[i] / (float)scales[k], base.depth[i],
                        1e-4f * base.depth[i]);
        }
        /* same rays up to float rounding: at most a stray ray per pixel */
        assert_true(diff / (32 * 32) < 1.0 / 256);
        ref_image_free(&img);
        scene_free(&s);

        th_wall_scene(scales[k], &s);
        img = th_ref_render(&s, 48, 48, 512, 0.0f, 5, 0, NULL);
        check_wall(&s, &img, scales[k],
                   scales[k] < 1.0 ? "wall at 1e-4" : "wall at 1e4");
        ref_image_free(&img);
        scene_free(&s);
    }
    ref_image_free(&base);
    scene_free(&s1);
}

static double rms_error(const ref_image *img, double truth)
{
    double sum = 0.0;
    for (int i = 0; i < img->width * img->height; i++)
        sum += ((double)img->ao[i] - truth) * ((double)img->ao[i] - truth);
    return sqrt(sum / (img->width * img->height));
}

static void test_error_falls_with_spp(void **state)
{
    (void)state;
    scene s;
    sphere_scene(1.0, 0.8, &s);
    ref_image lo = th_ref_render(&s, 64, 64, 16, 0.0f, 2, 0, NULL);
    ref_image hi = th_ref_render(&s, 64, 64, 256, 0.0f, 2, 0, NULL);
    double e16 = rms_error(&lo, 0.84), e256 = rms_error(&hi, 0.84);
    print_message(
        "sphere RMS error: 16 spp %.5f, 256 spp %.5f, ratio %.1f (1/sqrt: 4)\n",
        e16, e256, e16 / e256);
    assert_true(e16 / e256 >= 4.0);
    ref_image_free(&lo);
    ref_image_free(&hi);
    scene_free(&s);
}

static void test_adaptive(void **state)
{
    (void)state;
    scene s;
    th_wall_scene(1.0, &s);
    const int spp = 2048;
    const float target = 0.02f;
    ref_stats st;
    ref_image img = th_ref_render(&s, 48, 48, spp, target, 5, 0, &st);
    int hit = 0;
    for (int i = 0; i < 48 * 48; i++) {
        /* reachable everywhere: at p = 1/2 the bound needs 625 rays */
        assert_true(img.stderr_[i] < target);
        hit += img.depth[i] > 0.0f;
    }
    print_message(
        "adaptive: %llu AO rays for %d pixels (%.0f per pixel, max %d)\n",
        (unsigned long long)st.ao_rays, hit, (double)st.ao_rays / hit, spp);
    assert_true(st.ao_rays <
                (uint64_t)hit * (uint64_t)spp / 2); /* it stopped early */
    assert_true(st.ao_rays >= (uint64_t)hit * REF_ADAPTIVE_MIN_SPP);
    check_wall(&s, &img, 1.0, "wall adaptive");
    ref_image_free(&img);
    scene_free(&s);
}

/* The wedge scenes: floor-face pixels (y = 0, x < 0; the edge is the z
 * axis) at distance s = -x from the edge, from the pixel's world position
 * (G-buffer depth along the camera ray), against 1 - wedge(s/R, beta).
 * Pixels closer to the edge than WEDGE_MIN_C * R are left out: there the
 * reference's ray offset (1e-4 of the camera distance, reference.c) is no
 * longer small against s (it even crosses an overhanging face). */
#define WEDGE_MIN_C 0.02

static void test_wedge_scenes(void **state)
{
    (void)state;
    static const int angles[4] = {45, 90, 120, 150};
    const int w = 160, h = 90, border = 2;
    for (int a = 0; a < 4; a++) {
        char path[1024], what[64];
        snprintf(path, sizeof path, "%s/bench/scenes/wedge_%d.json",
                 CURVAO_SOURCE_DIR, angles[a]);
        scene s;
        scene_error e;
        if (!scene_load(path, &s, &e))
            fail_msg("scene: %s", e.msg);
        ref_image img = th_ref_render(&s, w, h, 1024, 0.0f, 17, 0, NULL);
        const double R = (double)s.ao_radius, beta = angles[a] * PI / 180.0;
        const double length = 12.0, extent = 6.0; /* the files' "size" */
        err_acc acc = {0};
        double sum_abs = 0.0, max_abs = 0.0, s_min = 1e30, s_max = 0.0,
               max_at = 0.0;
        int floor_px = 0;
        for (int y = border; y < h - border; y++)
            for (int x = border; x < w - border; x++) {
                size_t i = (size_t)y * (size_t)w + (size_t)x;
                double t = (double)img.depth[i];
                if (!(t > 0.0))
                    continue;
                double d[3], p[3];
                th_camera_ray(&s.camera, x, y, w, h, d);
                for (int k = 0; k < 3; k++)
                    p[k] = (double)s.camera.eye[k] + t * d[k];
                /* the floor face, not the other face, away from its rims */
                if (fabs(p[1]) > 1e-4 * t || p[0] >= 0.0 ||
                    p[0] < -extent + R || fabs(p[2]) > length / 2 - R)
                    continue;
                double dist = -p[0];
                if (dist < WEDGE_MIN_C * R)
                    continue;
                double truth = 1.0 - (double)cao_occlusion_wedge(
                                         (float)(dist / R), (float)beta);
                double err = (double)img.ao[i] - truth;
                acc_add(&acc, img.ao[i], img.stderr_[i], truth);
                sum_abs += fabs(err);
                if (fabs(err) > max_abs) {
                    max_abs = fabs(err);
                    max_at = dist / R;
                }
                s_min = fmin(s_min, dist);
                s_max = fmax(s_max, dist);
                floor_px++;
            }
        snprintf(what, sizeof what, "wedge %d deg", angles[a]);
        print_message("%s: %d floor px, s/R %.3f..%.2f, mean |e| %.5f, max "
                      "|e| %.4f at s/R %.3f\n",
                      what, floor_px, s_min / R, s_max / R, sum_abs / floor_px,
                      max_abs, max_at);
        /* the floor covers most of the image, from the edge out past R */
        assert_true(floor_px > w * h / 2);
        assert_true(s_min < 0.05 * R);
        assert_true(s_max > 2.0 * R);
        assert_true(sum_abs / floor_px <= 0.02);
        assert_true(max_abs <= 0.05);
        acc_check(&acc, what, w * h / 2);
        ref_image_free(&img);
        scene_free(&s);
    }
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_sphere_interior),
        cmocka_unit_test(test_sphere_interior_outward_normals),
        cmocka_unit_test(test_sphere_far_from_origin),
        cmocka_unit_test(test_sphere_interior_fully_occluded),
        cmocka_unit_test(test_bowl_bottom),
        cmocka_unit_test(test_plane_alone_is_open),
        cmocka_unit_test(test_wall),
        cmocka_unit_test(test_wedge_scenes),
        cmocka_unit_test(test_scale_invariance),
        cmocka_unit_test(test_error_falls_with_spp),
        cmocka_unit_test(test_adaptive),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
