/* test_ortho.c - orthographic cameras ("projection": "orthographic" in a
 * scene file; docs/DESIGN.md 11) against closed forms:
 *   - the G-buffer of a plane and a sphere holds their analytic depth and
 *     normals, for parallel rays;
 *   - the curvature methods' AO inside a sphere equals the oracle's
 *     (curvao_math.h) for the sphere's curvature, as test_curvature_gpu_
 *     shapes.c checks for a perspective view;
 *   - the Embree reference traces parallel primary rays (analytic depth
 *     inside a sphere) and its AO matches the closed forms there and on an
 *     open plane;
 *   - the scene file's projection keys are checked.
 * Ground truth is computed from the camera's own definition (eye, target,
 * up, height), never from the code under test. */
#include "harness.h"

#include "curvao_math.h"
#include "ref_fixtures.h"

#include <cglm/cglm.h>
#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <cmocka.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

enum { W = 160, H = 120 };

/* A 40 x 40 floor seen from (0, 1.5, 3), a view volume 3 high. */
static const char *k_plane =
    "{\"camera\": {\"eye\": [0, 1.5, 3], \"target\": [0, 0, 0], "
    "\"projection\": \"orthographic\", \"height\": 3, \"near\": 0.05, "
    "\"far\": 100}, \"ao\": {\"radius\": 0.5},"
    " \"objects\": [{\"type\": \"plane\", \"size\": [40, 40]}]}";

/* A unit sphere 3 in front of the camera, a view volume 3 high. */
static const char *k_sphere =
    "{\"camera\": {\"eye\": [0, 0, 3], \"target\": [0, 0, 0], "
    "\"projection\": \"orthographic\", \"height\": 3},"
    " \"ao\": {\"radius\": 0.5},"
    " \"objects\": [{\"type\": \"sphere\", \"radius\": 1, \"segments\": 256}]}";

/* View-space offset (u, v) of the parallel ray through pixel (x, y), top
   row first, for a view volume height high at width w, height h: the
   camera's definition (glOrtho, symmetric). */
static void ortho_offset(double height, int w, int h, int x, int y, double *u,
                         double *v)
{
    double half_h = 0.5 * height, half_w = half_h * (double)w / (double)h;
    *u = ((2.0 * x + 1.0) / w - 1.0) * half_w;
    *v = (1.0 - (2.0 * y + 1.0) / h) * half_h;
}

static void test_plane_depth_is_analytic(void **state)
{
    (void)state;
    scene s;
    th_scene(k_plane, &s);
    assert_int_equal(s.camera.projection, SCENE_ORTHOGRAPHIC);
    pipe_view v;
    float *depth = th_view_depth(&s, W, H, &v);
    float *n = th_read_normals(&v);
    /* The floor y = 0 in view space: n_v . p = c, with p = (u, v, -t). */
    mat4 view;
    memcpy(view, v.view, sizeof view);
    vec4 n_world = {0, 1, 0, 0}, n_view, o_view, origin = {0, 0, 0, 1};
    glm_mat4_mulv(view, n_world, n_view);
    glm_mat4_mulv(view, origin, o_view);
    double c = glm_vec3_dot(n_view, o_view), worst = 0, worst_n = 0;
    int checked = 0;
    for (int y = 0; y < H; y++)
        for (int x = 0; x < W; x++) {
            double u, w;
            ortho_offset(3.0, W, H, x, y, &u, &w);
            double t = (n_view[0] * u + n_view[1] * w - c) / n_view[2];
            if (!(t > 0.05))
                continue;
            size_t i = (size_t)y * W + (size_t)x;
            worst = fmax(worst, fabs(depth[i] - t) / t);
            for (int k = 0; k < 3; k++)
                worst_n = fmax(worst_n, fabs(n[3 * i + (size_t)k] - n_view[k]));
            checked++;
        }
    printf("ortho plane: %d pixels, worst relative depth error %.3g, normal "
           "%.3g\n",
           checked, worst, worst_n);
    assert_int_equal(checked, W * H); /* every parallel ray meets the floor */
    assert_true(worst < 1e-4);
    assert_true(worst_n < 1e-5);
    free(n);
    free(depth);
    pipe_view_destroy(&v);
    scene_free(&s);
}

static void test_sphere_depth_and_normals_are_analytic(void **state)
{
    (void)state;
    scene s;
    th_scene(k_sphere, &s);
    pipe_view v;
    float *depth = th_view_depth(&s, W, H, &v);
    float *n = th_read_normals(&v);
    double worst_d = 0, worst_n = 0;
    int checked = 0, background = 0;
    for (int y = 0; y < H; y++)
        for (int x = 0; x < W; x++) {
            double u, w;
            ortho_offset(3.0, W, H, x, y, &u, &w);
            size_t i = (size_t)y * W + (size_t)x;
            double r2 = u * u + w * w;
            if (r2 > 1.0) { /* the ray misses the sphere */
                background += depth[i] == 0.0f;
                continue;
            }
            if (r2 > 0.9 * 0.9) /* near the silhouette: grazing facets */
                continue;
            double h = sqrt(1.0 - r2), t = 3.0 - h;
            const double nv[3] = {u, w, h};
            worst_d = fmax(worst_d, fabs(depth[i] - t));
            for (int k = 0; k < 3; k++)
                worst_n = fmax(worst_n, fabs(n[3 * i + (size_t)k] - nv[k]));
            checked++;
        }
    printf("ortho sphere: %d pixels, worst depth error %.3g, normal "
           "component %.3g, %d background\n",
           checked, worst_d, worst_n, background);
    assert_true(checked > 3000);
    /* the parallel rays' silhouette: every pixel outside the disc is
       background (a perspective camera would see a larger disc) */
    int outside = 0;
    for (int y = 0; y < H; y++)
        for (int x = 0; x < W; x++) {
            double u, w;
            ortho_offset(3.0, W, H, x, y, &u, &w);
            outside += u * u + w * w > 1.0;
        }
    assert_int_equal(background, outside);
    assert_true(worst_d < 1e-3); /* sagitta of a 256-gon: 7.5e-5 */
    assert_true(worst_n < 1e-3);
    free(n);
    free(depth);
    pipe_view_destroy(&v);
    scene_free(&s);
}

/* Inside a sphere of radius rho from its centre, looking along +x: parallel
   rays from a view volume `height` high all meet the wall. */
static void inside_sphere_scene(double rho, double radius, double height,
                                scene *out)
{
    char json[1024];
    snprintf(json, sizeof json,
             "{\"camera\": {\"eye\": [0, 0, 0], \"target\": [1, 0.3, 0.2], "
             "\"projection\": \"orthographic\", \"height\": %g, \"near\": "
             "0.01, \"far\": 10}, \"ao\": {\"radius\": %g}, \"objects\": "
             "[{\"type\": \"sphere\", \"radius\": %g, \"segments\": 256, "
             "\"inside\": true}]}",
             height, radius, rho);
    th_scene(json, out);
}

static void test_curvature_ao_inside_sphere(void **state)
{
    (void)state;
    const double rho = 2.0, radius = 0.8 * rho;
    const float k = (float)(1.0 / rho), R = (float)radius;
    scene s;
    inside_sphere_scene(rho, radius, 2.0, &s);
    pipe_view v;
    float *depth = th_view_depth(&s, W, H, &v);
    for (size_t i = 0; i < (size_t)W * H; i++)
        assert_true(depth[i] > 0.0f);
    static const char *const models[3] = {"curv-ball", "curv-cap",
                                          "curv-paper"};
    const double expect[3] = {1.0 - cao_occlusion_ball(k, k, R),
                              1.0 - cao_occlusion_cap(k, k, R),
                              1.0 - cao_occlusion_paper(k, k, R)};
    /* the oracle is the closed form: ball (kR/2)^2, cap kR/2 */
    assert_near(expect[0], 1.0 - 0.16, 1e-6);
    assert_near(expect[1], 1.0 - 0.4, 1e-6);
    for (int m = 0; m < 3; m++)
        for (int e = 0; e < 2; e++) {
            char spec[64];
            snprintf(spec, sizeof spec, "%s:est=%s", models[m],
                     e ? "div" : "fit");
            /* the perspective test's bars (test_curvature_gpu_shapes.c) */
            th_check_uniform_ao("ortho inside sphere", &s, &v, spec, expect[m],
                                0.01, 0.002);
        }
    free(depth);
    pipe_view_destroy(&v);
    scene_free(&s);
}

/* An open floor seen with parallel rays: nothing occludes, so every
   method's AO stays open away from the image border - a wrong view ray
   (rays from an eye) would tilt the reconstructed floor and darken it. */
static void test_open_plane_stays_open(void **state)
{
    (void)state;
    scene s;
    th_scene(k_plane, &s);
    pipe_view v;
    th_view(&s, W, H, &v);
    for (int m = 1; m < CAO_METHOD_COUNT_; m++) {
        const cao_method_info *info = cao_method_info_of((cao_method)m);
        if (!info)
            continue;
        float *ao = th_run(&s, &v, info->name);
        double worst = 1, sum = 0;
        int n = 0;
        for (int y = 16; y < H - 16; y++)
            for (int x = 16; x < W - 16; x++, n++) {
                worst = fmin(worst, ao[y * W + x]);
                sum += ao[y * W + x];
            }
        printf("ortho open plane %-11s mean %.4f min %.4f\n", info->name,
               sum / n, worst);
        /* test_ssao.c's bar; crytek reads ~0.5-0.7 on any open plane by
           design (it samples the whole sphere), so it is printed only */
        if (strcmp(info->name, "crytek") != 0)
            assert_true(sum / n >= 0.98);
        free(ao);
    }
    pipe_view_destroy(&v);
    scene_free(&s);
}

/* ---- the reference ---------------------------------------------------- */

static void test_reference_parallel_rays_inside_sphere(void **state)
{
    (void)state;
    enum { RW = 48, RH = 48 };
    const double rho = 1.0, radius = 0.8, height = 0.8;
    scene s;
    inside_sphere_scene(rho, radius, height, &s);
    ref_image img = th_ref_render(&s, RW, RH, 512, 0.0f, 1, 0, NULL);
    /* Depth: the wall along the view direction from an offset (u, v) of
       the centre is sqrt(rho^2 - u^2 - v^2) away (a ray from the eye would
       see rho everywhere). AO: 1 - (R / (2 rho))^2 (docs/DESIGN.md 2). */
    double worst_depth = 0, sum = 0, sum_se2 = 0;
    int outliers = 0;
    for (int y = 0; y < RH; y++)
        for (int x = 0; x < RW; x++) {
            double u, w;
            ortho_offset(height, RW, RH, x, y, &u, &w);
            size_t i = (size_t)y * RW + (size_t)x;
            double t = sqrt(rho * rho - u * u - w * w);
            worst_depth = fmax(worst_depth, fabs(img.depth[i] - t));
            double e = img.ao[i] - (1.0 - 0.16);
            sum += e;
            sum_se2 += (double)img.stderr_[i] * img.stderr_[i];
            outliers += fabs(e) > 3.0 * img.stderr_[i] + 0.002;
        }
    double mean = sum / (RW * RH), se_mean = sqrt(sum_se2) / (RW * RH);
    printf("ortho reference inside sphere: worst depth error %.3g, mean AO "
           "error %+.5f (3 se %.5f), %d outliers\n",
           worst_depth, mean, 3 * se_mean, outliers);
    assert_true(worst_depth < 2e-4); /* a 256-gon's sagitta: 7.5e-5 */
    assert_true(fabs(mean) < 0.005);
    assert_true(fabs(mean) <= 3.0 * se_mean + 0.002);
    assert_int_equal(outliers, 0);
    ref_image_free(&img);
    scene_free(&s);
}

static void test_reference_open_plane(void **state)
{
    (void)state;
    scene s;
    th_scene(k_plane, &s);
    enum { RW = 40, RH = 30 };
    ref_image img = th_ref_render(&s, RW, RH, 64, 0.0f, 1, 0, NULL);
    mat4 view;
    float vm[16];
    scene_view_matrix(&s.camera, vm);
    memcpy(view, vm, sizeof view);
    vec4 n_world = {0, 1, 0, 0}, n_view, o_view, origin = {0, 0, 0, 1};
    glm_mat4_mulv(view, n_world, n_view);
    glm_mat4_mulv(view, origin, o_view);
    double c = glm_vec3_dot(n_view, o_view), worst = 0;
    for (int y = 0; y < RH; y++)
        for (int x = 0; x < RW; x++) {
            double u, w;
            ortho_offset(3.0, RW, RH, x, y, &u, &w);
            double t = (n_view[0] * u + n_view[1] * w - c) / n_view[2];
            size_t i = (size_t)y * RW + (size_t)x;
            worst = fmax(worst, fabs(img.depth[i] - t) / t);
            assert_near(img.ao[i], 1.0f, 0.0f); /* nothing above the floor */
        }
    printf("ortho reference plane: worst relative depth error %.3g\n", worst);
    assert_true(worst < 1e-5);
    ref_image_free(&img);
    scene_free(&s);
}

/* ---- the scene file's keys ------------------------------------------- */

static void expect_scene_error(const char *camera, const char *want)
{
    char json[512];
    snprintf(json, sizeof json,
             "{\"camera\": {\"eye\": [0, 0, 3], \"target\": [0, 0, 0]%s}, "
             "\"ao\": {\"radius\": 0.5}, \"objects\": [{\"type\": \"plane\", "
             "\"size\": [1, 1]}]}",
             camera);
    scene s;
    scene_error e;
    assert_false(scene_load_string("t.json", json, &s, &e));
    printf("%s\n", e.msg);
    assert_non_null(strstr(e.msg, want));
}

static void test_scene_projection_keys(void **state)
{
    (void)state;
    expect_scene_error(", \"projection\": \"fisheye\"", "camera.projection");
    expect_scene_error(", \"projection\": \"orthographic\"", "camera.height");
    expect_scene_error(", \"projection\": \"orthographic\", \"height\": -1",
                       "camera.height");
    expect_scene_error(
        ", \"projection\": \"orthographic\", \"height\": 2, \"fov_y_deg\": 40",
        "camera.fov_y_deg");
    expect_scene_error(", \"height\": 2", "camera.height");
    /* a perspective scene keeps its content hash (and cached references):
       the projection fields are hashed only when orthographic */
    scene a, b;
    th_scene("{\"camera\": {\"eye\": [0, 0, 3], \"target\": [0, 0, 0]}, "
             "\"ao\": {\"radius\": 0.5}, \"objects\": [{\"type\": \"plane\", "
             "\"size\": [1, 1]}]}",
             &a);
    th_scene("{\"camera\": {\"eye\": [0, 0, 3], \"target\": [0, 0, 0], "
             "\"projection\": \"orthographic\", \"height\": 2}, "
             "\"ao\": {\"radius\": 0.5}, \"objects\": [{\"type\": \"plane\", "
             "\"size\": [1, 1]}]}",
             &b);
    assert_int_equal(a.camera.projection, SCENE_PERSPECTIVE);
    assert_true(a.content_hash != b.content_hash);
    scene_free(&a);
    scene_free(&b);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_plane_depth_is_analytic),
        cmocka_unit_test(test_sphere_depth_and_normals_are_analytic),
        cmocka_unit_test(test_curvature_ao_inside_sphere),
        cmocka_unit_test(test_open_plane_stays_open),
        cmocka_unit_test(test_reference_parallel_rays_inside_sphere),
        cmocka_unit_test(test_reference_open_plane),
        cmocka_unit_test(test_scene_projection_keys),
    };
    return cmocka_run_group_tests(tests, NULL, th_group_teardown);
}
