/* test_gbuffer.c - the G-buffer against analytic values: linear depth of a
 * plane, normals of a sphere, and agreement of the EGL and OSMesa backends. */
#include "harness.h"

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

/* A 40 x 40 floor seen from (0, 1.5, 3) looking at the origin. */
static const char *k_plane =
    "{\"camera\": {\"eye\": [0, 1.5, 3], \"target\": [0, 0, 0], \"fov_y_deg\": "
    "50,"
    " \"near\": 0.05, \"far\": 100}, \"ao\": {\"radius\": 0.5},"
    " \"objects\": [{\"type\": \"plane\", \"size\": [40, 40]}]}";

static const char *k_sphere =
    "{\"camera\": {\"eye\": [0, 0, 3], \"target\": [0, 0, 0], \"fov_y_deg\": "
    "45},"
    " \"ao\": {\"radius\": 0.5},"
    " \"objects\": [{\"type\": \"sphere\", \"radius\": 1, \"segments\": 256}]}";

/* View-space direction through pixel (x, y), top row first, z = -1. */
static void pixel_ray(const float proj[16], int x, int y, float dir[3])
{
    float ndc_x = (2.0f * (float)x + 1.0f) / W - 1.0f;
    float ndc_y = 1.0f - (2.0f * (float)y + 1.0f) / H;
    dir[0] = ndc_x / proj[0];
    dir[1] = ndc_y / proj[5];
    dir[2] = -1.0f;
}

static void test_plane_depth_is_analytic(void **state)
{
    (void)state;
    scene s;
    th_scene(k_plane, &s);
    pipe_view v;
    th_view(&s, W, H, &v);
    float *depth = th_read_depth(&v);
    /* The plane y = 0 in view space: normal n_v, n_v . p = c. */
    mat4 view;
    memcpy(view, v.view, sizeof view);
    vec4 n_world = {0, 1, 0, 0}, n_view, o_view, origin = {0, 0, 0, 1};
    glm_mat4_mulv(view, n_world, n_view);
    glm_mat4_mulv(view, origin, o_view);
    mat4 inv;
    glm_mat4_inv(view, inv);
    double c = glm_vec3_dot(n_view, o_view), worst = 0;
    int checked = 0;
    for (int y = 0; y < H; y++)
        for (int x = 0; x < W; x++) {
            float dir[3];
            pixel_ray(v.proj, x, y, dir);
            double denom = glm_vec3_dot(n_view, dir);
            double t = c / denom; /* linear depth, since dir.z = -1 */
            vec4 p_view = {(float)t * dir[0], (float)t * dir[1], -(float)t, 1},
                 p;
            glm_mat4_mulv(inv, p_view, p);
            if (!(t > 0) || fabsf(p[0]) > 19.9f || fabsf(p[2]) > 19.9f)
                continue; /* above the horizon or past the plane's edge */
            double rel = fabs(depth[y * W + x] - t) / t;
            worst = fmax(worst, rel);
            checked++;
        }
    printf("plane: %d pixels, worst relative depth error %.3g\n", checked,
           worst);
    assert_true(checked > W * H / 3);
    assert_true(worst < 1e-4);
    free(depth);
    pipe_view_destroy(&v);
    scene_free(&s);
}

static void test_sphere_normals_are_analytic(void **state)
{
    (void)state;
    scene s;
    th_scene(k_sphere, &s);
    pipe_view v;
    th_view(&s, W, H, &v);
    float *n = th_read_normals(&v);
    float *depth = th_read_depth(&v);
    const float centre[3] = {0, 0, -3}; /* the origin in view space */
    double worst = 0;
    int checked = 0;
    for (int y = 2; y < H - 2; y++)
        for (int x = 2; x < W - 2; x++) {
            float dir[3];
            pixel_ray(v.proj, x, y, dir);
            /* Ray-sphere: |t dir - c|^2 = 1; skip rays within 2 px of the
               silhouette (they graze the tessellation). */
            double a = glm_vec3_dot(dir, dir),
                   b = glm_vec3_dot(dir, (float *)centre);
            double disc =
                b * b -
                a * (glm_vec3_dot((float *)centre, (float *)centre) - 1);
            bool inner = true;
            for (int dy = -2; dy <= 2; dy++)
                for (int dx = -2; dx <= 2; dx++)
                    inner = inner && depth[(y + dy) * W + x + dx] > 0;
            if (disc <= 0 || !inner)
                continue;
            double t = (b - sqrt(disc)) / a, err = 0;
            for (int k = 0; k < 3; k++)
                err = fmax(err, fabs(n[3 * (y * W + x) + k] -
                                     (t * dir[k] - centre[k])));
            worst = fmax(worst, err);
            checked++;
        }
    printf("sphere: %d pixels, worst normal component error %.3g\n", checked,
           worst);
    assert_true(checked > 1000);
    assert_true(worst < 1e-3);
    free(n);
    free(depth);
    pipe_view_destroy(&v);
    scene_free(&s);
}

static void render_with(ctx_backend b, const scene *s, float **depth,
                        float **normal)
{
    th_context_backend(b);
    pipe_view v;
    th_view(s, W, H, &v);
    *depth = th_read_depth(&v);
    *normal = th_read_normals(&v);
    pipe_view_destroy(&v);
}

static void test_backends_agree(void **state)
{
    (void)state;
    scene s;
    th_scene(k_sphere, &s);
    float *d[2], *n[2];
    render_with(CTX_BACKEND_EGL, &s, &d[0], &n[0]);
    render_with(CTX_BACKEND_OSMESA, &s, &d[1], &n[1]);
    double worst = 0;
    for (int i = 0; i < W * H; i++) {
        worst = fmax(worst, fabs(d[0][i] - d[1][i]));
        for (int k = 0; k < 3; k++)
            worst = fmax(worst, fabs(n[0][3 * i + k] - n[1][3 * i + k]));
    }
    printf("egl vs osmesa: worst difference %.3g\n", worst);
    assert_true(worst <= 1e-5);
    for (int i = 0; i < 2; i++) {
        free(d[i]);
        free(n[i]);
    }
    th_context_release();
    scene_free(&s);
}

/* A pixel is "on a silhouette" when a neighbour within 1 px is background
 * in the raster or its depth differs by over 5 %. */
static bool near_silhouette(const float *d, int x, int y)
{
    for (int dy = -1; dy <= 1; dy++)
        for (int dx = -1; dx <= 1; dx++) {
            int u = x + dx, v = y + dy;
            if (u < 0 || v < 0 || u >= W || v >= H)
                continue;
            float a = d[y * W + x], b = d[v * W + u];
            if ((a > 0) != (b > 0) || fabsf(a - b) > 0.05f * fmaxf(a, b))
                return true;
        }
    return false;
}

static void test_raster_and_ray_tracer_see_the_same_surface(void **state)
{
    (void)state;
    scene s;
    th_scene("{\"camera\": {\"eye\": [0.4, 1.2, 3], \"target\": [0, 0.3, 0],"
             " \"fov_y_deg\": 50}, \"ao\": {\"radius\": 0.4},"
             " \"objects\": [{\"type\": \"plane\", \"size\": [3, 3]},"
             "  {\"type\": \"sphere\", \"radius\": 0.5,"
             "   \"transform\": {\"translate\": [-0.4, 0.5, 0]}},"
             "  {\"type\": \"torus\", \"major\": 0.4, \"minor\": 0.15,"
             "   \"transform\": {\"translate\": [0.6, 0.15, 0.3], "
             "\"rotate_deg\": [20, 0, 0]}}]}",
             &s);
    pipe_view v;
    float *depth = th_view_depth(&s, W, H, &v);
    ref_image r = th_ref_render(&s, W, H, 16, 0.0f, 0, 0, NULL);
    int mismatched = 0, interior = 0, silhouette_mismatch = 0;
    double worst = 0;
    for (int y = 0; y < H; y++)
        for (int x = 0; x < W; x++) {
            int i = y * W + x;
            bool edge = near_silhouette(depth, x, y);
            if ((depth[i] > 0) != (r.depth[i] > 0)) {
                mismatched++;
                silhouette_mismatch += edge;
                continue;
            }
            if (depth[i] > 0 && !edge) {
                worst = fmax(worst, fabs(depth[i] - r.depth[i]) / r.depth[i]);
                interior++;
            }
        }
    printf("masks differ at %d px (%d of them on silhouettes); depth over %d "
           "interior px: worst relative difference %.3g\n",
           mismatched, silhouette_mismatch, interior, worst);
    assert_int_equal(mismatched, silhouette_mismatch);
    assert_true(interior > W * H / 3);
    assert_true(worst < 1e-4);
    ref_image_free(&r);
    free(depth);
    pipe_view_destroy(&v);
    scene_free(&s);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_plane_depth_is_analytic),
        cmocka_unit_test(test_sphere_normals_are_analytic),
        cmocka_unit_test(test_backends_agree),
        cmocka_unit_test(test_raster_and_ray_tracer_see_the_same_surface),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
