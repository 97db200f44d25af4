/* test_api.c - the library's contract (curvao.h) as an application sees
 * it, creation and its errors: zero means the documented default, the
 * method table answers what each method and knob is, knob values are
 * checked, a failed create returns a context that is safe to use and
 * carries a message, every desc field is range-checked, every function
 * takes NULL, creation with no context current says so, and GL errors
 * become test failures. Rendering, passes and GL state:
 * test_api_render.c.
 *
 * Like src/sample, it sees the public header and nothing else of the
 * project: its fixture (tests/support/api) makes its own surfaceless EGL
 * context (GL 4.5 core, debug output on) and its own G-buffer textures,
 * ray-cast on the CPU from an analytic scene (a sphere resting on a
 * floor). */
#include <curvao.h>

#include <limits.h>
#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stdbool.h>
#include <stddef.h>
#include <cmocka.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "api_fixture.h"

static void test_zero_desc_means_documented_defaults(void **state)
{
    (void)state;
    cao_desc zero = {0};
    cao_desc d = cao_desc_defaults(&zero);
    assert_int_equal(d.method, CAO_METHOD_CURV);
    assert_true(d.radius == 1.0f && d.t_h == d.radius);
    assert_int_equal(d.estimator, CAO_ESTIMATOR_FIT);
    assert_int_equal(d.source, CAO_SOURCE_SCREEN);
    /* curv measures curvature at the scale of R; the other curvature
       methods keep 1-px taps by default */
    assert_int_equal(d.tap_step, CAO_TAP_STEP_AUTO);
    assert_int_equal(d.crease, CAO_ON);
    assert_int_equal(d.shape, CAO_SHAPE_BALL);
    cao_desc b = {.method = CAO_METHOD_CURV_BALL};
    assert_int_equal(cao_desc_defaults(&b).tap_step, 1);
    assert_int_equal(d.directions, 16); /* NVIDIA SDK 10 HBAO */
    cao_desc h = {.method = CAO_METHOD_HBAO};
    assert_int_equal(cao_desc_defaults(&h).steps, 8);
    /* curv: four horizon taps a slice side */
    assert_int_equal(d.steps, CAO_DEFAULT_CURV_STEPS);
    assert_int_equal(d.steps, 4);
    assert_true(d.bias_deg == 30.0f);
    assert_int_equal(d.samples, 16);
    /* curv: the screen axes and diagonals; gtao: two slices */
    assert_int_equal(d.slices, CAO_DEFAULT_CURV_SLICES);
    assert_int_equal(d.slices, 4);
    cao_desc g = {.method = CAO_METHOD_GTAO};
    assert_int_equal(cao_desc_defaults(&g).steps, 3);
    assert_int_equal(cao_desc_defaults(&g).slices, 2);
    cao_desc r = {.radius = 0.25f};
    assert_true(cao_desc_defaults(&r).t_h == 0.25f); /* T_h follows R */

    /* NULL is the zero desc. */
    cao_desc n = cao_desc_defaults(NULL);
    assert_int_equal(n.method, d.method);
    assert_true(n.radius == d.radius && n.t_h == d.t_h);
    assert_int_equal(n.estimator, d.estimator);
    assert_int_equal(n.source, d.source);
    assert_int_equal(n.tap_step, d.tap_step);
    assert_int_equal(n.directions, d.directions);
    assert_int_equal(n.steps, d.steps);
    assert_true(n.bias_deg == d.bias_deg);
    assert_int_equal(n.samples, d.samples);
    assert_int_equal(n.slices, d.slices);
    assert_int_equal(n.blur_radius, CAO_DEFAULT_BLUR_RADIUS);
    assert_int_equal(n.blur_radius, d.blur_radius);
    assert_int_equal(n.seed, CAO_DEFAULT_SEED);
    assert_int_equal(n.seed, d.seed);
}

static void test_method_table(void **state)
{
    (void)state;
    assert_null(cao_method_info_of(CAO_METHOD_DEFAULT));
    assert_null(cao_method_info_of(CAO_METHOD_COUNT_));
    assert_null(cao_method_info_of((cao_method)-1));
    for (int m = 1; m < CAO_METHOD_COUNT_; m++) {
        const cao_method_info *mi = cao_method_info_of((cao_method)m);
        assert_non_null(mi);
        assert_int_equal(mi->method, m);
        assert_non_null(mi->name);
        assert_non_null(mi->summary);
        assert_string_equal(mi->name, cao_method_name((cao_method)m));
        assert_int_equal(cao_method_from_name(mi->name), m);
    }
    const cao_method_info *hbao = cao_method_info_of(CAO_METHOD_HBAO);
    assert_string_equal(hbao->name, "hbao");
    assert_int_equal(hbao->family, CAO_FAMILY_SSAO);
    assert_true(hbao->knobs & (1u << CAO_KNOB_DIRECTIONS));
    assert_false(hbao->knobs & (1u << CAO_KNOB_TAP_STEP));
    const cao_method_info *ball = cao_method_info_of(CAO_METHOD_CURV_BALL);
    assert_int_equal(ball->family, CAO_FAMILY_CURVATURE);
    assert_true(ball->knobs & (1u << CAO_KNOB_TAP_STEP));
    assert_false(ball->knobs & (1u << CAO_KNOB_DIRECTIONS));
    const cao_method_info *floor_ = cao_method_info_of(CAO_METHOD_FLOOR);
    assert_int_equal(floor_->family, CAO_FAMILY_FLOOR);
    assert_int_equal(floor_->knobs, 0);

    assert_null(cao_knob_info_of(CAO_KNOB_COUNT_));
    assert_null(cao_knob_info_of((cao_knob)-1));
    for (int k = 0; k < CAO_KNOB_COUNT_; k++) {
        const cao_knob_info *ki = cao_knob_info_of((cao_knob)k);
        assert_non_null(ki);
        assert_non_null(ki->key);
        assert_non_null(ki->expected);
        assert_true(ki->min <= ki->max);
    }
    const cao_knob_info *dirs = cao_knob_info_of(CAO_KNOB_DIRECTIONS);
    assert_string_equal(dirs->key, "dirs");
    assert_true(dirs->min == 1 && dirs->max == CAO_MAX_DIRECTIONS);
    assert_true(dirs->is_integer);
    assert_null(dirs->names);
    const cao_knob_info *est = cao_knob_info_of(CAO_KNOB_ESTIMATOR);
    assert_non_null(est->names);
    assert_string_equal(est->names[CAO_ESTIMATOR_FIT - 1], "fit");
    assert_string_equal(est->names[CAO_ESTIMATOR_DIV - 1], "div");
    assert_null(est->names[2]);
    const cao_knob_info *step = cao_knob_info_of(CAO_KNOB_TAP_STEP);
    assert_string_equal(step->special_word, "auto");
    assert_true(step->special_value == CAO_TAP_STEP_AUTO);
    /* what a method accepts: curv narrows slices and steps to a few values,
       which help and messages say; other methods take the knob's range */
    assert_non_null(strstr(
        cao_knob_expected_for(CAO_METHOD_CURV, CAO_KNOB_STEPS), "4, 6 or 8"));
    assert_non_null(strstr(
        cao_knob_expected_for(CAO_METHOD_CURV, CAO_KNOB_SLICES), "2 or 4"));
    assert_string_equal(cao_knob_expected_for(CAO_METHOD_GTAO, CAO_KNOB_STEPS),
                        cao_knob_info_of(CAO_KNOB_STEPS)->expected);
    assert_null(cao_knob_expected_for(CAO_METHOD_COUNT_, CAO_KNOB_STEPS));
    assert_null(cao_knob_expected_for(CAO_METHOD_CURV, CAO_KNOB_COUNT_));
    /* and as values, for a UI's choice list */
    double values[3] = {0, 0, 0};
    assert_int_equal(
        cao_knob_values_for(CAO_METHOD_CURV, CAO_KNOB_STEPS, values, 3), 3);
    assert_true(values[0] == 4 && values[1] == 6 && values[2] == 8);
    /* room for fewer than it accepts: those, and the whole count */
    values[1] = 0;
    assert_int_equal(
        cao_knob_values_for(CAO_METHOD_CURV, CAO_KNOB_STEPS, values, 1), 3);
    assert_true(values[0] == 4 && values[1] == 0);
    assert_int_equal(
        cao_knob_values_for(CAO_METHOD_CURV, CAO_KNOB_SLICES, values, 2), 2);
    assert_true(values[0] == 2 && values[1] == 4);
    /* the count without room for the values; a range is no choice list */
    assert_int_equal(
        cao_knob_values_for(CAO_METHOD_CURV, CAO_KNOB_STEPS, NULL, 0), 3);
    assert_int_equal(
        cao_knob_values_for(CAO_METHOD_GTAO, CAO_KNOB_STEPS, values, 2), 0);
    assert_int_equal(
        cao_knob_values_for(CAO_METHOD_COUNT_, CAO_KNOB_STEPS, values, 2), 0);

    assert_int_equal(cao_knob_from_key(CAO_METHOD_HBAO, "dirs"),
                     CAO_KNOB_DIRECTIONS);
    assert_int_equal(cao_knob_from_key(CAO_METHOD_GTAO, "steps"),
                     CAO_KNOB_STEPS);
    assert_int_equal(cao_knob_from_key(CAO_METHOD_CURV_BALL, "step"),
                     CAO_KNOB_TAP_STEP);
    /* A knob the method does not read, an unknown key, no method. */
    assert_int_equal(cao_knob_from_key(CAO_METHOD_CURV_BALL, "dirs"),
                     CAO_KNOB_COUNT_);
    assert_int_equal(cao_knob_from_key(CAO_METHOD_HBAO, "nope"),
                     CAO_KNOB_COUNT_);
    assert_int_equal(cao_knob_from_key(CAO_METHOD_HBAO, NULL), CAO_KNOB_COUNT_);
    assert_int_equal(cao_knob_from_key(CAO_METHOD_DEFAULT, "dirs"),
                     CAO_KNOB_COUNT_);
}

static void test_knob_set_checks_values(void **state)
{
    (void)state;
    char why[160];
    cao_desc d = {.method = CAO_METHOD_HBAO};
    assert_int_equal(
        cao_knob_set(&d, CAO_KNOB_DIRECTIONS, "8", why, sizeof why), CAO_OK);
    assert_int_equal(d.directions, 8);
    assert_true(cao_knob_get(&d, CAO_KNOB_DIRECTIONS) == 8);
    /* Refused values explain themselves and change nothing. */
    why[0] = '\0';
    assert_int_equal(
        cao_knob_set(&d, CAO_KNOB_DIRECTIONS, "65", why, sizeof why),
        CAO_ERROR_INVALID_ARGUMENT);
    printf("dirs=65: %s\n", why);
    assert_non_null(strstr(why, "expected"));
    assert_int_equal(d.directions, 8);
    const char *bad[] = {"0", "4.5", "", "eight", "8x", "-1"};
    for (size_t i = 0; i < sizeof bad / sizeof *bad; i++) {
        why[0] = '\0';
        assert_int_equal(
            cao_knob_set(&d, CAO_KNOB_DIRECTIONS, bad[i], why, sizeof why),
            CAO_ERROR_INVALID_ARGUMENT);
        assert_non_null(strstr(why, "expected"));
        assert_int_equal(d.directions, 8);
    }
    assert_int_equal(cao_knob_set(&d, CAO_KNOB_COUNT_, "1", why, sizeof why),
                     CAO_ERROR_INVALID_ARGUMENT);
    assert_int_equal(cao_knob_set(&d, CAO_KNOB_SEED, NULL, why, sizeof why),
                     CAO_ERROR_INVALID_ARGUMENT);
    assert_int_equal(cao_knob_set(NULL, CAO_KNOB_SEED, "1", why, sizeof why),
                     CAO_ERROR_INVALID_ARGUMENT);
    /* A value in the knob's range that the desc's method narrows away:
       curv takes 4, 6 or 8 taps a side, GTAO any count. */
    cao_desc cv = {.method = CAO_METHOD_CURV};
    assert_int_equal(cao_knob_set(&cv, CAO_KNOB_STEPS, "6", why, sizeof why),
                     CAO_OK);
    assert_int_equal(cv.steps, 6);
    why[0] = '\0';
    assert_int_equal(cao_knob_set(&cv, CAO_KNOB_STEPS, "5", why, sizeof why),
                     CAO_ERROR_INVALID_ARGUMENT);
    printf("curv steps=5: %s\n", why);
    assert_non_null(strstr(why, "expected 4, 6 or 8"));
    assert_int_equal(cv.steps, 6);
    cao_desc gt = {.method = CAO_METHOD_GTAO};
    assert_int_equal(cao_knob_set(&gt, CAO_KNOB_STEPS, "5", why, sizeof why),
                     CAO_OK);

    /* Special words, and a 0 that is a real setting. */
    cao_desc c = {.method = CAO_METHOD_CURV_BALL};
    assert_int_equal(
        cao_knob_set(&c, CAO_KNOB_TAP_STEP, "auto", why, sizeof why), CAO_OK);
    assert_int_equal(c.tap_step, CAO_TAP_STEP_AUTO);
    assert_int_equal(cao_knob_set(&c, CAO_KNOB_TAP_STEP, "3", why, sizeof why),
                     CAO_OK);
    assert_int_equal(c.tap_step, 3);
    assert_int_equal(cao_knob_set(&c, CAO_KNOB_TAP_STEP, "65", why, sizeof why),
                     CAO_ERROR_INVALID_ARGUMENT);
    assert_int_equal(
        cao_knob_set(&c, CAO_KNOB_ESTIMATOR, "div", why, sizeof why), CAO_OK);
    assert_int_equal(c.estimator, CAO_ESTIMATOR_DIV);
    assert_int_equal(cao_knob_set(&c, CAO_KNOB_ESTIMATOR, "2", why, sizeof why),
                     CAO_ERROR_INVALID_ARGUMENT);
    assert_non_null(strstr(why, "expected"));
    assert_int_equal(c.estimator, CAO_ESTIMATOR_DIV);
    assert_int_equal(
        cao_knob_set(&c, CAO_KNOB_SOURCE, "texture", why, sizeof why), CAO_OK);
    assert_int_equal(c.source, CAO_SOURCE_TEXTURE);
    assert_int_equal(cao_knob_set(&c, CAO_KNOB_T_H, "0.25", why, sizeof why),
                     CAO_OK);
    assert_true(c.t_h == 0.25f);
    assert_int_equal(cao_knob_set(&c, CAO_KNOB_T_H, "0", why, sizeof why),
                     CAO_ERROR_INVALID_ARGUMENT);
    assert_true(c.t_h == 0.25f);

    assert_int_equal(cao_knob_set(&d, CAO_KNOB_BIAS_DEG, "0", why, sizeof why),
                     CAO_OK);
    assert_true(d.bias_deg == -1); /* 0 = none, stored < 0 */
    assert_true(cao_desc_defaults(&d).bias_deg == -1);
    assert_int_equal(
        cao_knob_set(&d, CAO_KNOB_BIAS_DEG, "12.5", why, sizeof why), CAO_OK);
    assert_true(d.bias_deg == 12.5f);
    assert_int_equal(cao_knob_set(&d, CAO_KNOB_BIAS_DEG, "90", why, sizeof why),
                     CAO_ERROR_INVALID_ARGUMENT);
    assert_int_equal(
        cao_knob_set(&d, CAO_KNOB_BLUR_RADIUS, "0", why, sizeof why), CAO_OK);
    assert_true(d.blur_radius < 0); /* 0 = off */
    assert_int_equal(
        cao_knob_set(&d, CAO_KNOB_BLUR_RADIUS, "33", why, sizeof why),
        CAO_ERROR_INVALID_ARGUMENT);
}

static void test_failed_create_is_safe(void **state)
{
    (void)state;
    ta_context();
    cao_desc bad = {0}; /* no size */
    bad.get_proc_address = ta_loader;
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
    neg.get_proc_address = ta_loader;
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

/* A GL error reaches the test through the debug callback as a failure with
 * the driver's message, once. */
static void test_gl_errors_become_failures(void **state)
{
    (void)state;
    ta_context();
    char err[1024];
    assert_true(ta_gl_check("before", err, sizeof err));
    glBindTextureUnit(0, 424242); /* not a texture name: GL_INVALID_OPERATION */
    assert_false(ta_gl_check("bad bind", err, sizeof err));
    printf("%s\n", err);
    assert_non_null(strstr(err, "bad bind: GL error"));
    assert_true(ta_gl_check("after", err, sizeof err)); /* reported once */
}

/* Every function takes NULL (and out-of-range counts) without crashing, as
 * curvao.h's NULL AND BAD ARGUMENTS lists. */
static void test_null_arguments(void **state)
{
    (void)state;
    ta_gbuffer g = ta_gbuffer_make(32, 32);
    cao_desc d = {.width = 32, .height = 32, .get_proc_address = ta_loader};
    assert_int_equal(cao_create(&d, NULL), CAO_ERROR_INVALID_ARGUMENT);
    cao_context *ao = ta_create_ao("hbao", 32, 32);
    cao_resources res;
    memset(&res, 0xff, sizeof res);
    assert_int_equal(cao_get_resources(NULL, &res), CAO_ERROR_INVALID_ARGUMENT);
    assert_int_equal(res.programs, 0);
    assert_int_equal(cao_get_resources(ao, NULL), CAO_ERROR_INVALID_ARGUMENT);
    assert_int_equal(cao_get_resources(ao, &res), CAO_OK);
    assert_int_equal(cao_resize(NULL, 16, 16), CAO_ERROR_INVALID_ARGUMENT);
    cao_frame f = ta_frame_of(&g);
    assert_int_equal(cao_render(NULL, &f), CAO_ERROR_INVALID_ARGUMENT);
    assert_int_equal(cao_render_passes(NULL, &f, 0, 1),
                     CAO_ERROR_INVALID_ARGUMENT);
    assert_int_equal(cao_render(ao, NULL), CAO_ERROR_INVALID_ARGUMENT);
    assert_non_null(strstr(cao_last_error(ao), "frame is NULL"));
    /* first + count overflows int: refused, not run as an empty range */
    const int ranges[][2] = {{INT_MAX, 1}, {1, INT_MAX}, {INT_MAX, INT_MAX},
                             {4, 0},       {5, 0},       {INT_MIN, 1},
                             {0, -1},      {3, 2}};
    for (size_t i = 0; i < sizeof ranges / sizeof *ranges; i++) {
        cao_result r = cao_render_passes(ao, &f, ranges[i][0], ranges[i][1]);
        printf("passes (%d, %d): %d %s\n", ranges[i][0], ranges[i][1], r,
               cao_last_error(ao));
        /* hbao has 4 passes (the depth MIP chain's first): (4, 0) is the
           empty range at the end */
        if (ranges[i][0] == 4 && ranges[i][1] == 0)
            assert_int_equal(r, CAO_OK);
        else
            assert_int_equal(r, CAO_ERROR_INVALID_ARGUMENT);
    }
    assert_int_equal(cao_render_passes(ao, &f, 1, 3), CAO_OK);
    assert_int_equal(cao_render(ao, &f), CAO_OK);
    assert_string_equal(cao_last_error(NULL), "no context");
    assert_int_equal(cao_output_texture(NULL), 0);
    assert_int_equal(cao_pass_count(NULL), 0);
    assert_string_equal(cao_pass_name(NULL, 0), "");
    assert_string_equal(cao_pass_name(ao, INT_MAX), "");
    assert_string_equal(cao_pass_name(ao, -1), "");
    assert_int_equal(cao_pass_kind_of(NULL, 0), 0);
    assert_int_equal(cao_method_from_name(NULL), CAO_METHOD_DEFAULT);
    assert_string_equal(cao_method_name((cao_method)99), "unknown");
    assert_true(cao_knob_get(NULL, CAO_KNOB_SEED) == 0);
    assert_int_equal(cao_knob_set(&d, CAO_KNOB_DIRECTIONS, "99", NULL, 0),
                     CAO_ERROR_INVALID_ARGUMENT);
    cao_desc n = cao_desc_defaults(NULL);
    assert_int_equal(n.method, CAO_METHOD_CURV);
    char err[1024];
    assert_true(ta_gl_check("NULL arguments", err, sizeof err));
    cao_destroy(ao);
    ta_gbuffer_free(&g);
}

/* With no context current, cao_create says so (not a shader error with an
 * empty log), and the failed context is safe to destroy. */
static void test_no_context_current(void **state)
{
    (void)state;
    ta_context();
    assert_true(eglMakeCurrent(ta_display(), EGL_NO_SURFACE, EGL_NO_SURFACE,
                               EGL_NO_CONTEXT));
    cao_desc d = {.width = 16, .height = 16, .get_proc_address = ta_loader};
    cao_context *ao = NULL;
    cao_result r = cao_create(&d, &ao);
    char msg[1024];
    snprintf(msg, sizeof msg, "%s", cao_last_error(ao));
    cao_destroy(ao);
    /* the default loader (eglGetProcAddress through dlsym) too */
    d.get_proc_address = NULL;
    cao_result r2 = cao_create(&d, &ao);
    cao_destroy(ao);
    assert_true(eglMakeCurrent(ta_display(), EGL_NO_SURFACE, EGL_NO_SURFACE,
                               ta_egl_context()));
    printf("no context: %d %s\n", r, msg);
    assert_int_equal(r, CAO_ERROR_NO_CONTEXT);
    assert_int_equal(r2, CAO_ERROR_NO_CONTEXT);
    assert_non_null(strstr(msg, "no OpenGL context is current"));
    /* and with the context back, creation works */
    ao = ta_create_ao("curv", 16, 16);
    cao_destroy(ao);
    char err[1024];
    assert_true(ta_gl_check("no context", err, sizeof err));
}

/* cao_create with d, expecting a refusal naming field. */
static void expect_desc_refused(cao_desc d, const char *what, const char *field)
{
    d.get_proc_address = ta_loader;
    if (!d.width)
        d.width = d.height = 16;
    cao_context *ao = NULL;
    cao_result r = cao_create(&d, &ao);
    printf("%s: %s\n", what, cao_last_error(ao));
    if (r != CAO_ERROR_INVALID_ARGUMENT || !strstr(cao_last_error(ao), field))
        fail_msg("%s: %d \"%s\", expected a refusal naming %s", what, r,
                 cao_last_error(ao), field);
    cao_destroy(ao);
}

/* Every desc field is range-checked, for every method: knobs a method does
 * not read are ignored when in range, refused when not. */
static void test_every_desc_field_is_checked(void **state)
{
    (void)state;
    ta_context();
    expect_desc_refused((cao_desc){.estimator = (cao_estimator)99},
                        "estimator=99", "desc.estimator");
    expect_desc_refused((cao_desc){.source = (cao_curvature_source)99},
                        "source=99", "desc.source");
    expect_desc_refused((cao_desc){.tap_step = -5}, "tap_step=-5",
                        "desc.tap_step");
    expect_desc_refused(
        (cao_desc){.method = CAO_METHOD_CURV_BALL, .tap_step = -5},
        "curv-ball tap_step=-5", "desc.tap_step");
    expect_desc_refused((cao_desc){.method = CAO_METHOD_HBAO, .tap_step = -5},
                        "hbao tap_step=-5", "desc.tap_step");
    expect_desc_refused((cao_desc){.radius = INFINITY}, "radius=inf",
                        "desc.radius");
    expect_desc_refused((cao_desc){.radius = NAN}, "radius=nan", "desc.radius");
    expect_desc_refused((cao_desc){.radius = 1e-40f}, "radius=1e-40",
                        "desc.radius");
    expect_desc_refused((cao_desc){.t_h = INFINITY}, "t_h=inf", "desc.t_h");
    expect_desc_refused((cao_desc){.t_h = NAN}, "t_h=nan", "desc.t_h");
    expect_desc_refused((cao_desc){.method = CAO_METHOD_CURV_CAP, .t_h = NAN},
                        "curv-cap t_h=nan", "desc.t_h");
    expect_desc_refused((cao_desc){.t_h = -1}, "t_h=-1", "desc.t_h");
    expect_desc_refused((cao_desc){.crease = (cao_switch)7}, "crease=7",
                        "desc.crease");
    expect_desc_refused((cao_desc){.shape = (cao_shape_model)-3}, "shape=-3",
                        "desc.shape");
    expect_desc_refused(
        (cao_desc){.method = CAO_METHOD_HBAO, .estimator = (cao_estimator)99},
        "hbao estimator=99", "desc.estimator");
    expect_desc_refused(
        (cao_desc){.method = CAO_METHOD_CURV, .directions = 1000},
        "curv directions=1000", "desc.directions");
    /* in the knob's range, but curv reads 4, 6 or 8 taps a side */
    expect_desc_refused((cao_desc){.method = CAO_METHOD_CURV, .steps = 5},
                        "curv steps=5", "desc.steps (curv)");
    expect_desc_refused((cao_desc){.method = CAO_METHOD_CURV, .slices = 3},
                        "curv slices=3", "desc.slices (curv): expected 2 or 4");
    expect_desc_refused((cao_desc){.method = CAO_METHOD_FLOOR, .samples = -2},
                        "floor samples=-2", "desc.samples");
    expect_desc_refused((cao_desc){.method = (cao_method)99}, "method=99",
                        "desc.method");

    /* In range but not read by the method: ignored. */
    cao_desc ok = {.method = CAO_METHOD_HBAO,
                   .width = 16,
                   .height = 16,
                   .estimator = CAO_ESTIMATOR_DIV,
                   .tap_step = 3,
                   .t_h = 0.5f,
                   .shape = CAO_SHAPE_QUADRIC,
                   .get_proc_address = ta_loader};
    cao_context *ao = NULL;
    assert_int_equal(cao_create(&ok, &ao), CAO_OK);
    /* cao_resize checks the same desc */
    assert_int_equal(cao_resize(ao, 16, CAO_MAX_SIZE + 1),
                     CAO_ERROR_INVALID_ARGUMENT);
    assert_non_null(strstr(cao_last_error(ao), "desc.width/height"));
    cao_destroy(ao);
    char err[1024];
    assert_true(ta_gl_check("desc checks", err, sizeof err));
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_zero_desc_means_documented_defaults),
        cmocka_unit_test(test_method_table),
        cmocka_unit_test(test_knob_set_checks_values),
        cmocka_unit_test(test_failed_create_is_safe),
        cmocka_unit_test(test_gl_errors_become_failures),
        cmocka_unit_test(test_null_arguments),
        cmocka_unit_test(test_no_context_current),
        cmocka_unit_test(test_every_desc_field_is_checked),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
