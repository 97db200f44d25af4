/* test_api.c - the library's contract (src/curvao.h): zero means the
 * documented default, a failed create returns a context that is safe to use
 * and carries a message, resize gives what a fresh context of that size
 * gives, the caller's GL state is restored, and bad frames are refused. */
#include "harness.h"

#include "glh.h"
#include "gpu_shaders.h"

#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <cmocka.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static const char *k_scene =
    "{\"camera\": {\"eye\": [0.5, 1.4, 3], \"target\": [0, 0.3, 0]},"
    " \"ao\": {\"radius\": 0.5},"
    " \"objects\": [{\"type\": \"plane\", \"size\": [6, 6]},"
    "  {\"type\": \"torus\", \"major\": 0.5, \"minor\": 0.2,"
    "   \"transform\": {\"translate\": [0, 0.2, 0]}}]}";

static void test_zero_desc_means_documented_defaults(void **state)
{
    (void)state;
    cao_desc zero = {0};
    cao_desc d = cao_desc_defaults(&zero);
    assert_int_equal(d.method, CAO_METHOD_CURV_BALL);
    assert_true(d.radius == 1.0f && d.t_h == d.radius);
    assert_int_equal(d.estimator, CAO_ESTIMATOR_FIT);
    assert_int_equal(d.source, CAO_SOURCE_SCREEN);
    assert_int_equal(d.tap_step, 1);
    assert_int_equal(d.directions, 16); /* NVIDIA SDK 10 HBAO */
    assert_int_equal(d.steps, 8);
    assert_true(d.bias_deg == 30.0f);
    assert_int_equal(d.samples, 16);
    assert_int_equal(d.slices, 2);
    cao_desc g = {.method = CAO_METHOD_GTAO};
    assert_int_equal(cao_desc_defaults(&g).steps, 3);
    cao_desc r = {.radius = 0.25f};
    assert_true(cao_desc_defaults(&r).t_h == 0.25f); /* T_h follows R */
}

static void test_failed_create_is_safe(void **state)
{
    (void)state;
    th_context();
    cao_desc bad = {0}; /* no size */
    bad.get_proc_address = ctx_loader(th_context());
    cao_context *ao = NULL;
    assert_int_equal(cao_create(&bad, &ao), CAO_ERROR_INVALID_ARGUMENT);
    assert_non_null(ao);
    printf("message: %s\n", cao_last_error(ao));
    assert_non_null(strstr(cao_last_error(ao), "width"));
    cao_frame f = {0};
    f.depth_texture = f.normal_texture = 1;
    assert_int_equal(cao_render(ao, &f), CAO_ERROR_INVALID_ARGUMENT);
    assert_int_equal(cao_resize(ao, 64, 64), CAO_ERROR_INVALID_ARGUMENT);
    assert_int_equal(cao_output_texture(ao), 0);
    cao_resources res;
    assert_int_equal(cao_get_resources(ao, &res), CAO_ERROR_INVALID_ARGUMENT);
    cao_destroy(ao);

    cao_desc neg = {.width = 8, .height = 8, .radius = -1};
    neg.get_proc_address = ctx_loader(th_context());
    assert_int_equal(cao_create(&neg, &ao), CAO_ERROR_INVALID_ARGUMENT);
    assert_non_null(strstr(cao_last_error(ao), "radius"));
    cao_destroy(ao);
    assert_int_equal(cao_create(NULL, &ao), CAO_ERROR_INVALID_ARGUMENT);
    cao_destroy(ao);
    cao_destroy(NULL); /* a no-op */
    assert_string_equal(cao_method_name(CAO_METHOD_HBAO), "hbao");
    assert_int_equal(cao_method_from_name("gtao"), CAO_METHOD_GTAO);
    assert_int_equal(cao_method_from_name("nope"), CAO_METHOD_DEFAULT);
}

static float *render_at(const char *spec, int w, int h, bool via_resize)
{
    scene s;
    th_scene(k_scene, &s);
    pipe_view v;
    th_view(&s, w, h, &v);
    pipe_view small = v;
    small.width = via_resize ? w / 2 + 3 : w;
    small.height = via_resize ? h / 3 + 1 : h;
    cao_context *ao = th_create(spec, &s, &small);
    if (via_resize)
        assert_int_equal(cao_resize(ao, w, h), CAO_OK);
    cao_frame f = pipe_frame(&v);
    assert_int_equal(cao_render(ao, &f), CAO_OK);
    float *out = calloc((size_t)w * h, sizeof *out);
    assert_non_null(out);
    glh_read_texture(cao_output_texture(ao), GL_RED, w, h, 1, out);
    cao_destroy(ao);
    pipe_view_destroy(&v);
    scene_free(&s);
    return out;
}

static void test_resize_equals_fresh_context(void **state)
{
    (void)state;
    const char *specs[] = {"curv-ball", "hbao:dirs=4,steps=3", "gtao"};
    for (size_t i = 0; i < sizeof specs / sizeof *specs; i++) {
        float *fresh = render_at(specs[i], 160, 96, false);
        float *resized = render_at(specs[i], 160, 96, true);
        double worst = 0;
        for (int p = 0; p < 160 * 96; p++)
            worst = fmax(worst, fabs(fresh[p] - resized[p]));
        printf("%s: resized vs fresh, worst difference %g\n", specs[i], worst);
        assert_true(worst == 0);
        free(fresh);
        free(resized);
    }
}

static void test_gl_state_is_restored(void **state)
{
    (void)state;
    scene s;
    th_scene(k_scene, &s);
    pipe_view v;
    th_view(&s, 96, 64, &v);
    char err[256];
    cao_context *ao = th_create("hbao", &s, &v);
    GLuint prog =
        glh_program(gpu_shader_find, "fullscreen.vert", "shade.frag", NULL, err, sizeof err);
    GLuint tex = glh_texture(GL_RGBA8, 8, 8);
    GLuint fbo = glh_framebuffer(&tex, 1, 0, err, sizeof err);
    GLuint vao = glh_empty_vao();
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, fbo);
    glViewport(1, 2, 3, 4);
    glUseProgram(prog);
    glBindVertexArray(vao);
    glActiveTexture(GL_TEXTURE5);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LEQUAL);
    glDepthMask(GL_FALSE);
    cao_frame f = pipe_frame(&v);
    assert_int_equal(cao_render(ao, &f), CAO_OK);
    GLint got, vp[4];
    glGetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &got);
    assert_int_equal(got, (GLint)fbo);
    glGetIntegerv(GL_VIEWPORT, vp);
    assert_true(vp[0] == 1 && vp[1] == 2 && vp[2] == 3 && vp[3] == 4);
    glGetIntegerv(GL_CURRENT_PROGRAM, &got);
    assert_int_equal(got, (GLint)prog);
    glGetIntegerv(GL_VERTEX_ARRAY_BINDING, &got);
    assert_int_equal(got, (GLint)vao);
    glGetIntegerv(GL_ACTIVE_TEXTURE, &got);
    assert_int_equal(got, GL_TEXTURE5);
    assert_true(glIsEnabled(GL_DEPTH_TEST));
    glGetIntegerv(GL_DEPTH_FUNC, &got);
    assert_int_equal(got, GL_LEQUAL);
    glGetIntegerv(GL_DEPTH_WRITEMASK, &got);
    assert_int_equal(got, GL_FALSE);
    /* Restore the defaults the rest of the suite expects. */
    glDisable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    glDepthMask(GL_TRUE);
    glActiveTexture(GL_TEXTURE0);
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    glUseProgram(0);
    glBindVertexArray(0);
    glDeleteProgram(prog);
    glDeleteFramebuffers(1, &fbo);
    glDeleteTextures(1, &tex);
    glDeleteVertexArrays(1, &vao);
    assert_true(ctx_check("state test", err, sizeof err));
    cao_destroy(ao);
    pipe_view_destroy(&v);
    scene_free(&s);
}

static void test_bad_frames_are_refused(void **state)
{
    (void)state;
    scene s;
    th_scene(k_scene, &s);
    pipe_view v;
    th_view(&s, 64, 64, &v);
    char err[256];
    cao_context *ao = th_create("curv-ball:source=mesh", &s, &v);
    cao_frame f = pipe_frame(&v); /* this view has no curvature attachment */
    assert_int_equal(cao_render(ao, &f), CAO_ERROR_INVALID_ARGUMENT);
    f.curvature_texture = v.gbuffer.depth_tex;
    f.depth_texture = 0;
    assert_int_equal(cao_render(ao, &f), CAO_ERROR_INVALID_ARGUMENT);
    assert_int_equal(cao_render(ao, NULL), CAO_ERROR_INVALID_ARGUMENT);
    assert_int_equal(cao_render_passes(ao, &f, 0, 5),
                     CAO_ERROR_INVALID_ARGUMENT);
    cao_destroy(ao);

    /* Refused calls explain themselves and leave the context usable. */
    ao = th_create("curv-ball", &s, &v);
    f = pipe_frame(&v);
    GLuint small = glh_texture(GL_R16F, 32, 32);
    f.output_texture = small;
    assert_int_equal(cao_render(ao, &f), CAO_ERROR_INVALID_ARGUMENT);
    printf("wrong size: %s\n", cao_last_error(ao));
    assert_non_null(strstr(cao_last_error(ao), "output_texture is 32x32"));
    f.output_texture = 0;
    f.normal_texture = 987654;
    assert_int_equal(cao_render(ao, &f), CAO_ERROR_INVALID_ARGUMENT);
    assert_non_null(strstr(cao_last_error(ao), "not a texture"));
    assert_int_equal(cao_resize(ao, 0, 10), CAO_ERROR_INVALID_ARGUMENT);
    assert_non_null(strstr(cao_last_error(ao), "cao_resize"));
    f = pipe_frame(&v);
    assert_int_equal(cao_render(ao, &f), CAO_OK);
    assert_true(ctx_check("refused calls", err, sizeof err)); /* no GL error */
    glDeleteTextures(1, &small);
    cao_destroy(ao);
    pipe_view_destroy(&v);
    scene_free(&s);
}

/* The tools' debug callback turns a GL error into a failure with the
 * driver's message. */
static void test_gl_errors_become_failures(void **state)
{
    (void)state;
    th_context();
    char err[512];
    assert_true(ctx_check("before", err, sizeof err));
    glBindTextureUnit(0, 424242); /* not a texture name: GL_INVALID_OPERATION */
    assert_false(ctx_check("bad bind", err, sizeof err));
    printf("%s\n", err);
    assert_non_null(strstr(err, "bad bind: GL error"));
    assert_true(ctx_check("after", err, sizeof err)); /* reported once */
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_zero_desc_means_documented_defaults),
        cmocka_unit_test(test_failed_create_is_safe),
        cmocka_unit_test(test_resize_equals_fresh_context),
        cmocka_unit_test(test_gl_state_is_restored),
        cmocka_unit_test(test_bad_frames_are_refused),
        cmocka_unit_test(test_gl_errors_become_failures),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
