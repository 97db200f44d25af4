/* test_api.c - the library's contract (curvao.h) as an application sees it:
 * zero means the documented default, the method table answers what each
 * method and knob is, a failed create returns a context that is safe to use
 * and carries a message, resize gives what a fresh context of that size
 * gives, the caller's GL state is restored, and bad frames are refused.
 *
 * Like src/sample, it sees the public header and nothing else of the
 * project: it makes its own surfaceless EGL context (GL 4.5 core, debug
 * output on) and its own G-buffer textures, ray-cast on the CPU from an
 * analytic scene (a sphere resting on a floor). */
#define GL_GLEXT_PROTOTYPES
#include <EGL/egl.h>
#include <EGL/eglext.h>
#include <GL/glcorearb.h>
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

/* ---- The context --------------------------------------------------------
 * One per process. GL errors reach the test through KHR_debug: the callback
 * records the first one and gl_check() reports it once. */
static char g_gl_error[256];
static bool g_gl_error_seen;

static void APIENTRY on_gl_message(GLenum source, GLenum type, GLuint id,
                                   GLenum severity, GLsizei length,
                                   const GLchar *message, const void *user)
{
    (void)source;
    (void)id;
    (void)length;
    (void)user;
    if (type != GL_DEBUG_TYPE_ERROR && severity != GL_DEBUG_SEVERITY_HIGH)
        return;
    fprintf(stderr, "test_api: GL error: %s\n", message);
    if (!g_gl_error_seen) {
        snprintf(g_gl_error, sizeof g_gl_error, "%s", message);
        g_gl_error_seen = true;
    }
}

/* False (and "where: GL error: ..." in err) if a GL error was reported
 * since the last call. */
static bool gl_check(const char *where, char *err, size_t errlen)
{
    glFinish();
    if (!g_gl_error_seen)
        return true;
    snprintf(err, errlen, "%s: GL error: %s", where, g_gl_error);
    g_gl_error_seen = false;
    return false;
}

static EGLDisplay surfaceless_display(void)
{
    PFNEGLGETPLATFORMDISPLAYEXTPROC get_ext =
        (PFNEGLGETPLATFORMDISPLAYEXTPROC)eglGetProcAddress(
            "eglGetPlatformDisplayEXT");
    if (get_ext)
        return get_ext(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY,
                       NULL);
    return eglGetPlatformDisplay(EGL_PLATFORM_SURFACELESS_MESA,
                                 EGL_DEFAULT_DISPLAY, NULL);
}

static EGLDisplay g_display = EGL_NO_DISPLAY;
static EGLContext g_context = EGL_NO_CONTEXT;

static void context(void)
{
    static bool made;
    if (made)
        return;
    EGLDisplay d = surfaceless_display();
    if (d == EGL_NO_DISPLAY || !eglInitialize(d, NULL, NULL))
        fail_msg("EGL: no surfaceless display (0x%x)", eglGetError());
    if (!eglBindAPI(EGL_OPENGL_API))
        fail_msg("EGL: no desktop OpenGL (0x%x)", eglGetError());
    static const EGLint attr[] = {EGL_CONTEXT_MAJOR_VERSION,
                                  4,
                                  EGL_CONTEXT_MINOR_VERSION,
                                  5,
                                  EGL_CONTEXT_OPENGL_PROFILE_MASK,
                                  EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT,
                                  EGL_CONTEXT_OPENGL_DEBUG,
                                  EGL_TRUE,
                                  EGL_NONE};
    EGLContext c = eglCreateContext(d, EGL_NO_CONFIG_KHR, EGL_NO_CONTEXT, attr);
    if (c == EGL_NO_CONTEXT ||
        !eglMakeCurrent(d, EGL_NO_SURFACE, EGL_NO_SURFACE, c))
        fail_msg("EGL: no GL 4.5 core context (0x%x)", eglGetError());
    g_display = d;
    g_context = c;
    glEnable(GL_DEBUG_OUTPUT);
    glEnable(GL_DEBUG_OUTPUT_SYNCHRONOUS);
    glDebugMessageCallback(on_gl_message, NULL);
    glDebugMessageControl(GL_DONT_CARE, GL_DONT_CARE, GL_DONT_CARE, 0, NULL,
                          GL_TRUE);
    printf("GL: %s\n", (const char *)glGetString(GL_RENDERER));
    g_gl_error_seen = false;
    made = true;
}

/* The application's loader, handed to cao_desc.get_proc_address. */
static void *loader(const char *name)
{
    return (void *)eglGetProcAddress(name);
}

static GLuint texture(GLenum format, int w, int h)
{
    GLuint t = 0;
    glCreateTextures(GL_TEXTURE_2D, 1, &t);
    glTextureStorage2D(t, 1, format, w, h);
    glTextureParameteri(t, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTextureParameteri(t, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glTextureParameteri(t, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    glTextureParameteri(t, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    return t;
}

/* ---- The G-buffer -------------------------------------------------------
 * A 6x6 floor at y = 0 with a sphere of radius 0.35 standing on it, seen
 * from (0.5, 1.4, 3) towards (0, 0.3, 0) with a 50-degree perspective;
 * each pixel's ray is intersected on the CPU. Linear view depth in an R32F
 * texture (0 = background), view-space unit normals in an RGBA16F one, the
 * rows in GL order (row 0 at the bottom). */
typedef struct gbuffer {
    int w, h;
    GLuint depth, normal;
    float proj[16];
} gbuffer;

static double dot3(const double a[3], const double b[3])
{
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

static void normalize3(double v[3])
{
    double l = sqrt(dot3(v, v));
    for (int k = 0; k < 3; k++)
        v[k] /= l;
}

/* Nearest hit t > 0 of eye + t dir, with its world normal; false if none. */
static bool cast(const double eye[3], const double dir[3], double *t_out,
                 double n_out[3])
{
    static const double centre[3] = {0, 0.35, 0}, r = 0.35;
    double best = INFINITY;
    if (dir[1] < 0) { /* the floor */
        double t = -eye[1] / dir[1];
        double x = eye[0] + t * dir[0], z = eye[2] + t * dir[2];
        if (fabs(x) <= 3 && fabs(z) <= 3) {
            best = t;
            n_out[0] = 0;
            n_out[1] = 1;
            n_out[2] = 0;
        }
    }
    double oc[3] = {eye[0] - centre[0], eye[1] - centre[1], eye[2] - centre[2]};
    double a = dot3(dir, dir), b = dot3(oc, dir), c = dot3(oc, oc) - r * r;
    double disc = b * b - a * c;
    if (disc >= 0) {
        double t = (-b - sqrt(disc)) / a;
        if (t > 0 && t < best) {
            best = t;
            for (int k = 0; k < 3; k++)
                n_out[k] = (eye[k] + t * dir[k] - centre[k]) / r;
        }
    }
    *t_out = best;
    return isfinite(best);
}

static gbuffer gbuffer_make(int w, int h)
{
    context();
    gbuffer g = {.w = w, .h = h};
    const double eye[3] = {0.5, 1.4, 3}, at[3] = {0, 0.3, 0};
    double f[3], s[3], u[3];
    for (int k = 0; k < 3; k++)
        f[k] = at[k] - eye[k];
    normalize3(f);
    s[0] = -f[2]; /* f x (0, 1, 0) */
    s[1] = 0;
    s[2] = f[0];
    normalize3(s);
    u[0] = s[1] * f[2] - s[2] * f[1];
    u[1] = s[2] * f[0] - s[0] * f[2];
    u[2] = s[0] * f[1] - s[1] * f[0];
    const double t = 1 / tan(0.5 * 50 * 3.14159265358979 / 180), zn = 0.05,
                 zf = 50;
    const double aspect = (double)w / h;
    g.proj[0] = (float)(t / aspect);
    g.proj[5] = (float)t;
    g.proj[10] = (float)((zf + zn) / (zn - zf));
    g.proj[11] = -1;
    g.proj[14] = (float)(2 * zf * zn / (zn - zf));

    float *depth = calloc((size_t)w * h, sizeof *depth);
    float *normal = calloc((size_t)w * h * 4, sizeof *normal);
    assert_non_null(depth);
    assert_non_null(normal);
    for (int y = 0; y < h; y++)
        for (int x = 0; x < w; x++) {
            /* The view-space ray through the pixel centre, z = -1: its t
               is the linear depth. */
            double vx = ((x + 0.5) / w * 2 - 1) / g.proj[0];
            double vy = ((y + 0.5) / h * 2 - 1) / g.proj[5];
            double dir[3], hit, n[3];
            for (int k = 0; k < 3; k++)
                dir[k] = vx * s[k] + vy * u[k] + f[k];
            if (!cast(eye, dir, &hit, n))
                continue;
            size_t i = (size_t)y * w + x;
            depth[i] = (float)hit;
            normal[4 * i] = (float)dot3(n, s);
            normal[4 * i + 1] = (float)dot3(n, u);
            normal[4 * i + 2] = (float)-dot3(n, f);
            normal[4 * i + 3] = 1;
        }
    g.depth = texture(GL_R32F, w, h);
    g.normal = texture(GL_RGBA16F, w, h);
    glTextureSubImage2D(g.depth, 0, 0, 0, w, h, GL_RED, GL_FLOAT, depth);
    glTextureSubImage2D(g.normal, 0, 0, 0, w, h, GL_RGBA, GL_FLOAT, normal);
    free(depth);
    free(normal);
    return g;
}

static void gbuffer_free(gbuffer *g)
{
    glDeleteTextures(1, &g->depth);
    glDeleteTextures(1, &g->normal);
}

static cao_frame frame_of(const gbuffer *g)
{
    cao_frame f = {0};
    f.depth_texture = g->depth;
    f.normal_texture = g->normal;
    memcpy(f.proj, g->proj, sizeof f.proj);
    return f;
}

/* A context for a method spec ("hbao:dirs=4,steps=3"), set through the
 * method table as a tool would, at w x h with R = 0.5. */
static cao_context *create_ao(const char *spec, int w, int h)
{
    char buf[160], why[160];
    snprintf(buf, sizeof buf, "%s", spec);
    char *knobs = strchr(buf, ':');
    if (knobs)
        *knobs++ = '\0';
    cao_desc d = {0};
    d.method = cao_method_from_name(buf);
    if (d.method == CAO_METHOD_DEFAULT)
        fail_msg("%s: unknown method", spec);
    for (char *kv = knobs ? strtok(knobs, ",") : NULL; kv;
         kv = strtok(NULL, ",")) {
        char *value = strchr(kv, '=');
        if (!value)
            fail_msg("%s: %s has no value", spec, kv);
        *value++ = '\0';
        cao_knob k = cao_knob_from_key(d.method, kv);
        if (k == CAO_KNOB_COUNT_)
            fail_msg("%s: %s reads no knob %s", spec, buf, kv);
        if (cao_knob_set(&d, k, value, why, sizeof why) != CAO_OK)
            fail_msg("%s: %s: %s", spec, kv, why);
    }
    d.radius = 0.5f;
    d.width = w;
    d.height = h;
    d.get_proc_address = loader;
    cao_context *ao = NULL;
    if (cao_create(&d, &ao) != CAO_OK)
        fail_msg("%s: cao_create: %s", spec, cao_last_error(ao));
    return ao;
}

/* ---- Tests --------------------------------------------------------------
 */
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
    assert_int_equal(d.steps, 8);
    assert_true(d.bias_deg == 30.0f);
    assert_int_equal(d.samples, 16);
    assert_int_equal(d.slices, 2);
    cao_desc g = {.method = CAO_METHOD_GTAO};
    assert_int_equal(cao_desc_defaults(&g).steps, 3);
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
    context();
    cao_desc bad = {0}; /* no size */
    bad.get_proc_address = loader;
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
    neg.get_proc_address = loader;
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
    gbuffer g = gbuffer_make(w, h);
    int cw = via_resize ? w / 2 + 3 : w, ch = via_resize ? h / 3 + 1 : h;
    cao_context *ao = create_ao(spec, cw, ch);
    if (via_resize)
        assert_int_equal(cao_resize(ao, w, h), CAO_OK);
    cao_frame f = frame_of(&g);
    assert_int_equal(cao_render(ao, &f), CAO_OK);
    float *out = calloc((size_t)w * h, sizeof *out);
    assert_non_null(out);
    glGetTextureImage(cao_output_texture(ao), 0, GL_RED, GL_FLOAT,
                      (GLsizei)((size_t)w * h * sizeof *out), out);
    char err[1024];
    if (!gl_check(spec, err, sizeof err))
        fail_msg("%s", err);
    cao_destroy(ao);
    gbuffer_free(&g);
    return out;
}

static void test_resize_equals_fresh_context(void **state)
{
    (void)state;
    const char *specs[] = {"curv-ball", "hbao:dirs=4,steps=3", "gtao"};
    for (size_t i = 0; i < sizeof specs / sizeof *specs; i++) {
        float *fresh = render_at(specs[i], 160, 96, false);
        float *resized = render_at(specs[i], 160, 96, true);
        double worst = 0, lo = 1;
        for (int p = 0; p < 160 * 96; p++) {
            worst = fmax(worst, fabs(fresh[p] - resized[p]));
            lo = fmin(lo, fresh[p]);
        }
        printf("%s: resized vs fresh, worst difference %g (darkest %g)\n",
               specs[i], worst, lo);
        assert_true(worst == 0);
        assert_true(lo < 0.95); /* the sphere on the floor occludes */
        free(fresh);
        free(resized);
    }
}

static GLuint trivial_program(void)
{
    static const char *vs = "#version 450 core\n"
                            "void main() { gl_Position = vec4(0, 0, 0, 1); }\n";
    static const char *fs = "#version 450 core\n"
                            "layout(location = 0) out vec4 c;\n"
                            "void main() { c = vec4(1); }\n";
    GLuint p = glCreateProgram(), s[2] = {glCreateShader(GL_VERTEX_SHADER),
                                          glCreateShader(GL_FRAGMENT_SHADER)};
    glShaderSource(s[0], 1, &vs, NULL);
    glShaderSource(s[1], 1, &fs, NULL);
    for (int i = 0; i < 2; i++) {
        glCompileShader(s[i]);
        glAttachShader(p, s[i]);
    }
    glLinkProgram(p);
    for (int i = 0; i < 2; i++)
        glDeleteShader(s[i]);
    GLint ok = 0;
    glGetProgramiv(p, GL_LINK_STATUS, &ok);
    assert_true(ok);
    return p;
}

static void test_gl_state_is_restored(void **state)
{
    (void)state;
    gbuffer g = gbuffer_make(96, 64);
    char err[1024];
    cao_context *ao = create_ao("hbao", 96, 64);
    GLuint prog = trivial_program();
    GLuint tex = texture(GL_RGBA8, 8, 8);
    GLuint fbo = 0, vao = 0;
    glCreateFramebuffers(1, &fbo);
    glNamedFramebufferTexture(fbo, GL_COLOR_ATTACHMENT0, tex, 0);
    assert_int_equal(glCheckNamedFramebufferStatus(fbo, GL_DRAW_FRAMEBUFFER),
                     GL_FRAMEBUFFER_COMPLETE);
    glCreateVertexArrays(1, &vao);
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, fbo);
    glViewport(1, 2, 3, 4);
    glUseProgram(prog);
    glBindVertexArray(vao);
    glActiveTexture(GL_TEXTURE5);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LEQUAL);
    glDepthMask(GL_FALSE);
    cao_frame f = frame_of(&g);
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
    assert_true(gl_check("state test", err, sizeof err));
    cao_destroy(ao);
    gbuffer_free(&g);
}

static void test_bad_frames_are_refused(void **state)
{
    (void)state;
    gbuffer g = gbuffer_make(64, 64);
    char err[1024];
    cao_context *ao = create_ao("curv-ball:source=texture", 64, 64);
    cao_frame f = frame_of(&g); /* no curvature texture */
    assert_int_equal(cao_render(ao, &f), CAO_ERROR_INVALID_ARGUMENT);
    f.curvature_texture = g.depth;
    f.depth_texture = 0;
    assert_int_equal(cao_render(ao, &f), CAO_ERROR_INVALID_ARGUMENT);
    assert_int_equal(cao_render(ao, NULL), CAO_ERROR_INVALID_ARGUMENT);
    assert_int_equal(cao_render_passes(ao, &f, 0, 5),
                     CAO_ERROR_INVALID_ARGUMENT);
    cao_destroy(ao);

    /* Refused calls explain themselves and leave the context usable. */
    ao = create_ao("curv-ball", 64, 64);
    f = frame_of(&g);
    GLuint small = texture(GL_R16F, 32, 32);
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
    f = frame_of(&g);
    assert_int_equal(cao_render(ao, &f), CAO_OK);
    assert_true(gl_check("refused calls", err, sizeof err)); /* no GL error */
    glDeleteTextures(1, &small);
    cao_destroy(ao);
    gbuffer_free(&g);
}

/* The kind of each pass: hbao is the depth MIP chain's pass, its AO pass
 * and two blur passes; without the blur, and gtao, the chain and one AO
 * pass; the curvature methods one AO pass. The chain's kind is a value of
 * its own. */
static void test_pass_kinds(void **state)
{
    (void)state;
    context();
    assert_true(CAO_PASS_DEPTH_MIP != CAO_PASS_AO &&
                CAO_PASS_DEPTH_MIP != CAO_PASS_BLUR &&
                CAO_PASS_DEPTH_MIP != CAO_PASS_PREFILTER &&
                CAO_PASS_DEPTH_MIP != CAO_PASS_UPSAMPLE);
    cao_context *ao = create_ao("hbao", 32, 32);
    assert_int_equal(cao_pass_count(ao), 4);
    assert_int_equal(cao_pass_kind_of(ao, 0), CAO_PASS_DEPTH_MIP);
    assert_int_equal(cao_pass_kind_of(ao, 1), CAO_PASS_AO);
    assert_int_equal(cao_pass_kind_of(ao, 2), CAO_PASS_BLUR);
    assert_int_equal(cao_pass_kind_of(ao, 3), CAO_PASS_BLUR);
    assert_int_equal(cao_pass_kind_of(ao, 4), 0);
    assert_int_equal(cao_pass_kind_of(ao, -1), 0);
    assert_int_equal(cao_pass_kind_of(NULL, 0), 0);
    cao_destroy(ao);
    const char *chained[] = {"hbao:blur=0", "gtao"};
    for (size_t i = 0; i < sizeof chained / sizeof *chained; i++) {
        ao = create_ao(chained[i], 32, 32);
        assert_int_equal(cao_pass_count(ao), 2);
        assert_int_equal(cao_pass_kind_of(ao, 0), CAO_PASS_DEPTH_MIP);
        assert_int_equal(cao_pass_kind_of(ao, 1), CAO_PASS_AO);
        cao_destroy(ao);
    }
    ao = create_ao("curv-ball", 32, 32);
    assert_int_equal(cao_pass_count(ao), 1);
    assert_int_equal(cao_pass_kind_of(ao, 0), CAO_PASS_AO);
    cao_destroy(ao);
}

/* A GL error reaches the test through the debug callback as a failure with
 * the driver's message, once. */
static void test_gl_errors_become_failures(void **state)
{
    (void)state;
    context();
    char err[1024];
    assert_true(gl_check("before", err, sizeof err));
    glBindTextureUnit(0, 424242); /* not a texture name: GL_INVALID_OPERATION */
    assert_false(gl_check("bad bind", err, sizeof err));
    printf("%s\n", err);
    assert_non_null(strstr(err, "bad bind: GL error"));
    assert_true(gl_check("after", err, sizeof err)); /* reported once */
}

/* Every function takes NULL (and out-of-range counts) without crashing, as
 * curvao.h's NULL AND BAD ARGUMENTS lists. */
static void test_null_arguments(void **state)
{
    (void)state;
    gbuffer g = gbuffer_make(32, 32);
    cao_desc d = {.width = 32, .height = 32, .get_proc_address = loader};
    assert_int_equal(cao_create(&d, NULL), CAO_ERROR_INVALID_ARGUMENT);
    cao_context *ao = create_ao("hbao", 32, 32);
    cao_resources res;
    memset(&res, 0xff, sizeof res);
    assert_int_equal(cao_get_resources(NULL, &res), CAO_ERROR_INVALID_ARGUMENT);
    assert_int_equal(res.programs, 0);
    assert_int_equal(cao_get_resources(ao, NULL), CAO_ERROR_INVALID_ARGUMENT);
    assert_int_equal(cao_get_resources(ao, &res), CAO_OK);
    assert_int_equal(cao_resize(NULL, 16, 16), CAO_ERROR_INVALID_ARGUMENT);
    cao_frame f = frame_of(&g);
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
    assert_true(gl_check("NULL arguments", err, sizeof err));
    cao_destroy(ao);
    gbuffer_free(&g);
}

/* With no context current, cao_create says so (not a shader error with an
 * empty log), and the failed context is safe to destroy. */
static void test_no_context_current(void **state)
{
    (void)state;
    context();
    assert_true(eglMakeCurrent(g_display, EGL_NO_SURFACE, EGL_NO_SURFACE,
                               EGL_NO_CONTEXT));
    cao_desc d = {.width = 16, .height = 16, .get_proc_address = loader};
    cao_context *ao = NULL;
    cao_result r = cao_create(&d, &ao);
    char msg[1024];
    snprintf(msg, sizeof msg, "%s", cao_last_error(ao));
    cao_destroy(ao);
    /* the default loader (eglGetProcAddress through dlsym) too */
    d.get_proc_address = NULL;
    cao_result r2 = cao_create(&d, &ao);
    cao_destroy(ao);
    assert_true(
        eglMakeCurrent(g_display, EGL_NO_SURFACE, EGL_NO_SURFACE, g_context));
    printf("no context: %d %s\n", r, msg);
    assert_int_equal(r, CAO_ERROR_NO_CONTEXT);
    assert_int_equal(r2, CAO_ERROR_NO_CONTEXT);
    assert_non_null(strstr(msg, "no OpenGL context is current"));
    /* and with the context back, creation works */
    ao = create_ao("curv", 16, 16);
    cao_destroy(ao);
    char err[1024];
    assert_true(gl_check("no context", err, sizeof err));
}

/* A caller texture made with a target other than GL_TEXTURE_2D. */
static GLuint texture_of_target(GLenum target, GLenum format, int w, int h)
{
    GLuint t = 0;
    glCreateTextures(target, 1, &t);
    if (target == GL_TEXTURE_2D_ARRAY)
        glTextureStorage3D(t, 1, format, w, h, 1);
    else if (target == GL_TEXTURE_2D_MULTISAMPLE)
        glTextureStorage2DMultisample(t, 4, format, w, h, GL_TRUE);
    return t;
}

/* cao_render with f, expecting a refusal whose message has each of want. */
static void expect_refused(cao_context *ao, const cao_frame *f,
                           const char *what, const char *want1,
                           const char *want2)
{
    cao_result r = cao_render(ao, f);
    printf("%s: %s\n", what, cao_last_error(ao));
    if (r != CAO_ERROR_INVALID_ARGUMENT)
        fail_msg("%s: accepted (%d)", what, r);
    if (!strstr(cao_last_error(ao), want1) ||
        (want2 && !strstr(cao_last_error(ao), want2)))
        fail_msg("%s: message \"%s\" lacks \"%s\" / \"%s\"", what,
                 cao_last_error(ao), want1, want2 ? want2 : "");
}

/* Input and output textures: target, internal format, sample count and
 * aliasing, each refused with the field and what was expected. */
static void test_frame_textures_are_checked(void **state)
{
    (void)state;
    enum { W = 48, H = 40 };
    gbuffer g = gbuffer_make(W, H);
    char err[1024];
    cao_context *ao = create_ao("curv-ball", W, H);
    const cao_frame good = frame_of(&g);
    cao_frame f = good;

    GLuint rgba8 = texture(GL_RGBA8, W, H), r32ui = texture(GL_R32UI, W, H),
           r8 = texture(GL_R8, W, H), rg16f = texture(GL_RG16F, W, H),
           zbuf = texture(GL_DEPTH_COMPONENT32F, W, H),
           r32f = texture(GL_R32F, W, H), r16f = texture(GL_R16F, W, H),
           rgba32f = texture(GL_RGBA32F, W, H);
    GLuint array = texture_of_target(GL_TEXTURE_2D_ARRAY, GL_R32F, W, H);
    GLuint msaa = texture_of_target(GL_TEXTURE_2D_MULTISAMPLE, GL_R32F, W, H);
    assert_true(gl_check("making textures", err, sizeof err));

    f.depth_texture = rgba8;
    expect_refused(ao, &f, "depth RGBA8", "frame.depth_texture", "GL_R32F");
    f.depth_texture = r32ui;
    expect_refused(ao, &f, "depth R32UI", "frame.depth_texture", "GL_R32F");
    f.depth_texture = zbuf;
    expect_refused(ao, &f, "depth as a depth texture", "frame.depth_texture",
                   "GL_DEPTH_COMPONENT32F");
    f.depth_texture = array;
    expect_refused(ao, &f, "depth array", "frame.depth_texture",
                   "GL_TEXTURE_2D_ARRAY");
    f.depth_texture = msaa;
    expect_refused(ao, &f, "depth multisample", "frame.depth_texture",
                   "GL_TEXTURE_2D_MULTISAMPLE");
    f = good;
    f.normal_texture = r8;
    expect_refused(ao, &f, "normals R8", "frame.normal_texture", "GL_RGB16F");
    f.normal_texture = rg16f;
    expect_refused(ao, &f, "normals RG16F", "frame.normal_texture", "GL_R");
    f = good;
    f.output_texture = r32ui;
    expect_refused(ao, &f, "output R32UI", "frame.output_texture", "GL_R16F");
    f.output_texture = rgba8;
    expect_refused(ao, &f, "output RGBA8", "frame.output_texture", "GL_R16F");
    f = good;
    f.zbuffer_texture = r32f;
    expect_refused(ao, &f, "zbuffer R32F", "frame.zbuffer_texture",
                   "GL_DEPTH_COMPONENT");
    /* Feedback loops: an input that is also the output (R32F depth is a
       valid output format, the library's R16F output a valid depth). */
    f = good;
    f.output_texture = g.depth;
    expect_refused(ao, &f, "output = depth", "frame.depth_texture", "feedback");
    f.output_texture = g.normal;
    expect_refused(ao, &f, "output = normals", "frame.normal_texture",
                   "feedback");
    f = good;
    f.depth_texture = cao_output_texture(ao);
    expect_refused(ao, &f, "depth = the library's output",
                   "frame.depth_texture", "feedback");
    assert_true(gl_check("refused textures", err, sizeof err));

    /* What is accepted: every documented format, and the same textures
       frame after frame (checked once, remembered). */
    f = good;
    assert_int_equal(cao_render(ao, &f), CAO_OK);
    f.depth_texture = r16f;
    f.normal_texture = rgba32f;
    f.zbuffer_texture = zbuf;
    f.output_texture = r32f;
    for (int i = 0; i < 3; i++)
        assert_int_equal(cao_render(ao, &f), CAO_OK);
    f.output_texture = cao_output_texture(ao); /* its own output, named */
    assert_int_equal(cao_render(ao, &f), CAO_OK);
    /* After a resize the remembered textures are checked again. */
    assert_int_equal(cao_resize(ao, W / 2, H / 2), CAO_OK);
    f = good;
    expect_refused(ao, &f, "after resize", "frame.depth_texture is 48x40",
                   NULL);
    assert_int_equal(cao_resize(ao, W, H), CAO_OK);
    assert_int_equal(cao_render(ao, &f), CAO_OK);
    assert_true(gl_check("accepted textures", err, sizeof err));
    cao_destroy(ao);

    /* The curvature texture of source=texture. */
    ao = create_ao("curv-ball:source=texture", W, H);
    f = good;
    f.curvature_texture = rgba8;
    expect_refused(ao, &f, "curvature RGBA8", "frame.curvature_texture",
                   "GL_RG32F");
    GLuint rg32f = texture(GL_RG32F, W, H);
    f.curvature_texture = rg32f;
    assert_int_equal(cao_render(ao, &f), CAO_OK);
    assert_true(gl_check("curvature texture", err, sizeof err));
    cao_destroy(ao);

    GLuint all[] = {rgba8, r32ui,   r8,    rg16f, zbuf, r32f,
                    r16f,  rgba32f, array, msaa,  rg32f};
    glDeleteTextures((GLsizei)(sizeof all / sizeof *all), all);
    gbuffer_free(&g);
}

/* cao_create with d, expecting a refusal naming field. */
static void expect_desc_refused(cao_desc d, const char *what, const char *field)
{
    d.get_proc_address = loader;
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
    context();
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
                   .get_proc_address = loader};
    cao_context *ao = NULL;
    assert_int_equal(cao_create(&ok, &ao), CAO_OK);
    /* cao_resize checks the same desc */
    assert_int_equal(cao_resize(ao, 16, CAO_MAX_SIZE + 1),
                     CAO_ERROR_INVALID_ARGUMENT);
    assert_non_null(strstr(cao_last_error(ao), "desc.width/height"));
    cao_destroy(ao);
    char err[1024];
    assert_true(gl_check("desc checks", err, sizeof err));
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_zero_desc_means_documented_defaults),
        cmocka_unit_test(test_method_table),
        cmocka_unit_test(test_knob_set_checks_values),
        cmocka_unit_test(test_failed_create_is_safe),
        cmocka_unit_test(test_resize_equals_fresh_context),
        cmocka_unit_test(test_gl_state_is_restored),
        cmocka_unit_test(test_bad_frames_are_refused),
        cmocka_unit_test(test_pass_kinds),
        cmocka_unit_test(test_gl_errors_become_failures),
        cmocka_unit_test(test_null_arguments),
        cmocka_unit_test(test_no_context_current),
        cmocka_unit_test(test_frame_textures_are_checked),
        cmocka_unit_test(test_every_desc_field_is_checked),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
