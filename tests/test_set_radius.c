/* test_set_radius.c - cao_set_radius moves R on a live context (a dragged
 * slider in the viewer) without rebuilding it. Checked: after the call the
 * context gives the AO a fresh context made with that R gives, to the bit,
 * for curv (whose crease tiles depend on R), a curvature model whose T_h
 * follows R (curv-cap) and gtao; a radius cao_create would refuse (0, -1,
 * NaN, Inf) is refused with a message naming desc.radius, and the context
 * keeps drawing what it drew. */
#include "harness.h"

#include "composite.h"
#include "glh.h"
#include "pipeline.h"

#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <cmocka.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

enum { W = 256, H = 144 };

static const char k_scene[] =
    "{\"camera\": {\"eye\": [0, 2.5, 5], \"target\": [0, 0.3, 0],"
    " \"fov_y_deg\": 45, \"near\": 0.05, \"far\": 100},"
    " \"ao\": {\"radius\": 0.3},"
    " \"objects\": ["
    "  {\"type\": \"plane\", \"size\": [10, 10]},"
    "  {\"type\": \"sphere\", \"radius\": 0.6, \"segments\": 64,"
    "   \"transform\": {\"translate\": [-0.7, 0.6, 0]}},"
    "  {\"type\": \"box\", \"size\": [0.8, 0.8, 0.8],"
    "   \"transform\": {\"translate\": [0.9, 0.4, 0.2]}}]}";

static float *render_with(cao_context *ao, const pipe_method *m,
                          const pipe_view *v)
{
    cao_frame f = pipe_frame_for(m, v);
    GLuint tex = glh_texture(GL_R32F, W, H);
    f.output_texture = tex;
    if (cao_render(ao, &f) != CAO_OK)
        fail_msg("cao_render: %s", cao_last_error(ao));
    float *out = malloc(sizeof *out * W * H);
    assert_non_null(out);
    comp_read(tex, GL_RED, W, H, 1, out);
    glDeleteTextures(1, &tex);
    return out;
}

static cao_context *make(const char *spec, float radius, pipe_method *m)
{
    char err[256];
    if (!pipe_parse_method(spec, m, err, sizeof err))
        fail_msg("%s: %s", spec, err);
    return th_create_at(m, spec, W, H, radius);
}

static long differing(const float *a, const float *b)
{
    long n = 0;
    for (int i = 0; i < W * H; i++)
        n += memcmp(&a[i], &b[i], sizeof *a) != 0;
    return n;
}

static void test_moved_radius_equals_fresh_context(void **state)
{
    (void)state;
    scene s;
    th_scene(k_scene, &s);
    pipe_view v;
    th_view(&s, W, H, &v);
    static const char *const specs[] = {"curv", "curv-cap", "gtao",
                                        "curv:scale=0.5"};
    for (size_t i = 0; i < sizeof specs / sizeof *specs; i++) {
        pipe_method m1, m2;
        cao_context *moved = make(specs[i], 0.3f, &m1);
        float *before = render_with(moved, &m1, &v);
        assert_int_equal(cao_set_radius(moved, 0.6f), CAO_OK);
        float *after = render_with(moved, &m1, &v);
        cao_context *fresh = make(specs[i], 0.6f, &m2);
        float *want = render_with(fresh, &m2, &v);
        long changed = differing(before, after), wrong = differing(after, want);
        printf("%-16s R 0.3 -> 0.6: %ld px changed, %ld differ from a fresh "
               "context at 0.6\n",
               specs[i], changed, wrong);
        assert_true(changed > 500); /* the contacts and creases widen */
        assert_int_equal(wrong, 0);
        free(before);
        free(after);
        free(want);
        cao_destroy(moved);
        cao_destroy(fresh);
    }
    pipe_view_destroy(&v);
    scene_free(&s);
}

static void test_bad_radius_refused(void **state)
{
    (void)state;
    scene s;
    th_scene(k_scene, &s);
    pipe_view v;
    th_view(&s, W, H, &v);
    pipe_method m;
    cao_context *ao = make("curv", 0.3f, &m);
    float *before = render_with(ao, &m, &v);
    const float bad[] = {0.0f, -1.0f, NAN, INFINITY};
    for (size_t i = 0; i < sizeof bad / sizeof *bad; i++) {
        assert_int_equal(cao_set_radius(ao, bad[i]),
                         CAO_ERROR_INVALID_ARGUMENT);
        printf("R = %g: %s\n", (double)bad[i], cao_last_error(ao));
        assert_non_null(strstr(cao_last_error(ao), "desc.radius"));
    }
    float *after = render_with(ao, &m, &v);
    assert_int_equal(differing(before, after), 0);
    assert_int_equal(cao_set_radius(NULL, 1.0f), CAO_ERROR_INVALID_ARGUMENT);
    free(before);
    free(after);
    cao_destroy(ao);
    pipe_view_destroy(&v);
    scene_free(&s);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_moved_radius_equals_fresh_context),
        cmocka_unit_test(test_bad_radius_refused),
    };
    int rc = cmocka_run_group_tests(tests, NULL, NULL);
    th_context_release();
    return rc;
}
