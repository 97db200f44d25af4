/* test_depth_only.c - frames without normals (cao_frame.normal_texture = 0,
 * docs/DESIGN.md 13.1): the normals the library reconstructs from depth
 * against the analytic normals of a sphere and a plane, the pass, program
 * and target existing only after such a frame, and AO of an open plane from
 * depth alone. */
#include "harness.h"

#include "composite.h"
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

/* The reconstructed normals of v's depth (3 floats per pixel, top row
   first) by a context of spec; malloc'd. */
static float *reconstructed_normals(const scene *s, const pipe_view *v,
                                    const char *spec)
{
    cao_context *ao = th_create(spec, s, v);
    cao_frame f = pipe_frame(v);
    f.normal_texture = 0;
    assert_int_equal(cao_render(ao, &f), CAO_OK);
    GLuint tex = cao_reconstructed_normals(ao);
    assert_true(tex != 0);
    float *n = malloc(sizeof(float) * 3 * (size_t)W * H);
    assert_non_null(n);
    comp_read(tex, GL_RGB, W, H, 3, n);
    cao_destroy(ao);
    return n;
}

/* A world-space direction in view space (the view matrix is a rigid
   motion: its upper 3x3 rotates directions). */
static void world_to_view_dir(const pipe_view *v, const double w[3],
                              double out[3])
{
    for (int r = 0; r < 3; r++)
        out[r] =
            v->view[r] * w[0] + v->view[4 + r] * w[1] + v->view[8 + r] * w[2];
}

static double angle_deg(const double a[3], const float b[3])
{
    double la = sqrt(a[0] * a[0] + a[1] * a[1] + a[2] * a[2]);
    double lb =
        sqrt((double)b[0] * b[0] + (double)b[1] * b[1] + (double)b[2] * b[2]);
    double c = (a[0] * b[0] + a[1] * b[1] + a[2] * b[2]) / (la * lb);
    return acos(fmin(1.0, fmax(-1.0, c))) * 180.0 / M_PI;
}

/* A unit sphere at the origin, filling about half the image height; fine
   tessellation so that the rasterised facets turn the surface by less than
   0.2 degrees (the G-buffer's depth is of the facets, not of the sphere). */
static void sphere_scene(scene *s)
{
    th_scene("{\"camera\": {\"eye\": [0, 0.4, 4], \"target\": [0, 0, 0],"
             " \"fov_y_deg\": 40, \"near\": 0.1, \"far\": 50},"
             " \"ao\": {\"radius\": 0.5}, \"objects\": [{\"type\": \"sphere\","
             " \"radius\": 1, \"segments\": 768}]}",
             s);
}

static void test_sphere_normals_within_a_degree(void **state)
{
    (void)state;
    scene s;
    sphere_scene(&s);
    pipe_view v;
    float *depth = th_view_depth(&s, W, H, &v);
    float *n = reconstructed_normals(&s, &v, "curv");
    unsigned char *inside = th_interior_mask(depth, W, H, 2);
    th_stats st = {0};
    for (int y = 0; y < H; y++)
        for (int x = 0; x < W; x++) {
            size_t i = (size_t)y * W + x;
            if (!inside[i])
                continue;
            double ray[3], p[3], vn[3];
            th_pixel_ray_world(&v, x, y, ray);
            for (int k = 0; k < 3; k++) /* centre at the origin */
                p[k] = s.camera.eye[k] + depth[i] * ray[k];
            world_to_view_dir(&v, p, vn);
            th_stats_add(&st, angle_deg(vn, &n[3 * i]));
        }
    printf("sphere, >= 2 px inside the silhouette: %ld px, worst %.3f deg, "
           "RMS %.3f deg\n",
           st.n, st.worst, th_stats_rms(&st));
    assert_true(st.n > W * H / 8);
    assert_true(st.worst <= 1.0);
    free(inside);
    free(n);
    free(depth);
    pipe_view_destroy(&v);
    scene_free(&s);
}

/* Every plane pixel, the image border and the far edge included: one-sided
   and central differences of a plane are both exact, so only the RGBA16F
   storage (2^-11 per component) and float rounding remain. */
static void test_plane_normal_exact(void **state)
{
    (void)state;
    scene s;
    th_open_plane_scene(&s);
    pipe_view v;
    float *depth = th_view_depth(&s, W, H, &v);
    float *n = reconstructed_normals(&s, &v, "gtao");
    const double up[3] = {0, 1, 0};
    double vn[3];
    world_to_view_dir(&v, up, vn);
    double worst = 0;
    long hits = 0;
    for (size_t i = 0; i < (size_t)W * H; i++) {
        if (!(depth[i] > 0))
            continue;
        hits++;
        for (int k = 0; k < 3; k++)
            worst = fmax(worst, fabs(n[3 * i + k] - vn[k]));
    }
    printf("plane: %ld px, worst component error %.2e\n", hits, worst);
    assert_true(hits > W * H / 4);
    assert_true(worst <= 1e-3);
    free(n);
    free(depth);
    pipe_view_destroy(&v);
    scene_free(&s);
}

/* The pass, its program and its RGBA16F target appear with the first frame
   that gives no normals, never before, and a frame that gives normals
   again skips the pass (its AO is that of a context that never had it). */
static void test_normals_pass_only_when_asked(void **state)
{
    (void)state;
    const char *specs[] = {"curv", "gtao", "hbao"};
    scene s;
    th_open_plane_scene(&s);
    pipe_view v;
    th_view(&s, W, H, &v);
    for (size_t m = 0; m < sizeof specs / sizeof *specs; m++) {
        cao_context *ao = th_create(specs[m], &s, &v);
        cao_resources before, after;
        cao_frame f = pipe_frame(&v);
        assert_int_equal(cao_render(ao, &f), CAO_OK);
        cao_get_resources(ao, &before);
        assert_false(th_has_program(&before, "normals_from_depth.frag"));
        assert_int_equal(cao_reconstructed_normals(ao), 0);
        f.normal_texture = 0;
        assert_int_equal(cao_render(ao, &f), CAO_OK);
        cao_get_resources(ao, &after);
        printf("%s: passes %d -> %d, programs %d -> %d, bytes %zu -> %zu\n",
               specs[m], before.passes, after.passes, before.programs,
               after.programs, before.texture_bytes, after.texture_bytes);
        assert_int_equal(after.passes, before.passes + 1);
        assert_string_equal(after.pass_names[0], "normals");
        assert_int_equal(cao_pass_kind_of(ao, 0), CAO_PASS_PREFILTER);
        assert_int_equal(after.programs, before.programs + 1);
        assert_true(th_has_program(&after, "normals_from_depth.frag"));
        assert_int_equal(after.texture_bytes,
                         before.texture_bytes + (size_t)W * H * 8);
        cao_destroy(ao);
    }
    pipe_view_destroy(&v);
    scene_free(&s);
}

static void test_frame_with_normals_skips_the_pass(void **state)
{
    (void)state;
    scene s;
    th_open_plane_scene(&s);
    pipe_view v;
    th_view(&s, W, H, &v);
    float *plain = th_run(&s, &v, "curv");
    cao_context *ao = th_create("curv", &s, &v);
    GLuint out = glh_texture(GL_R32F, W, H);
    cao_frame f = pipe_frame(&v);
    f.output_texture = out;
    f.normal_texture = 0;
    assert_int_equal(cao_render(ao, &f), CAO_OK);
    /* Scribble on the reconstructed normals: a frame with normals must not
       rewrite or read them. */
    float *down = calloc((size_t)W * H * 4, sizeof(float));
    assert_non_null(down);
    for (size_t i = 0; i < (size_t)W * H; i++)
        down[4 * i + 1] = -1;
    glTextureSubImage2D(cao_reconstructed_normals(ao), 0, 0, 0, W, H, GL_RGBA,
                        GL_FLOAT, down);
    free(down);
    f.normal_texture = v.gbuffer.normal_tex;
    assert_int_equal(cao_render(ao, &f), CAO_OK);
    float *again = malloc(sizeof(float) * (size_t)W * H);
    assert_non_null(again);
    comp_read(out, GL_RED, W, H, 1, again);
    float reread[4];
    glGetTextureSubImage(cao_reconstructed_normals(ao), 0, W / 2, H / 2, 0, 1,
                         1, 1, GL_RGBA, GL_FLOAT, sizeof reread, reread);
    assert_true(reread[1] == -1.0f);
    long differ = 0;
    for (size_t i = 0; i < (size_t)W * H; i++)
        differ += plain[i] != again[i];
    assert_int_equal(differ, 0);
    glDeleteTextures(1, &out);
    free(again);
    free(plain);
    cao_destroy(ao);
    pipe_view_destroy(&v);
    scene_free(&s);
}

/* An open plane occludes nothing: AO 1 (>= 0.98) from depth alone, for
   the methods that leave it open with the G-buffer's normals (gtao does
   not: 0.961 where the plane recedes to grazing, either way), with
   background left at 1. */
static void test_open_plane_from_depth_alone(void **state)
{
    (void)state;
    const char *specs[] = {"curv:normals=depth", "curv-ball:normals=depth",
                           "hbao:normals=depth"};
    scene s;
    th_open_plane_scene(&s);
    pipe_view v;
    float *depth = th_view_depth(&s, W, H, &v);
    for (size_t m = 0; m < sizeof specs / sizeof *specs; m++) {
        float *ao = th_run(&s, &v, specs[m]);
        double lo = 1;
        long background_dark = 0;
        for (size_t i = 0; i < (size_t)W * H; i++) {
            if (depth[i] > 0)
                lo = fmin(lo, ao[i]);
            else
                background_dark += ao[i] != 1.0f;
        }
        printf("open plane %-24s min AO %.4f\n", specs[m], lo);
        assert_true(lo >= 0.98);
        assert_int_equal(background_dark, 0);
        free(ao);
    }
    free(depth);
    pipe_view_destroy(&v);
    scene_free(&s);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_sphere_normals_within_a_degree),
        cmocka_unit_test(test_plane_normal_exact),
        cmocka_unit_test(test_normals_pass_only_when_asked),
        cmocka_unit_test(test_frame_with_normals_skips_the_pass),
        cmocka_unit_test(test_open_plane_from_depth_alone),
    };
    return cmocka_run_group_tests(tests, NULL, th_group_teardown);
}
