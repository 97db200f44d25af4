/* api_fixture.c - see api_fixture.h. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <cmocka.h>

#include "api_fixture.h"
#include <EGL/eglext.h>

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* ---- The context --------------------------------------------------------
 * One per process. GL errors reach the test through KHR_debug: the callback
 * records the first one and ta_gl_check() reports it once. */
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
    fprintf(stderr, "api_fixture: GL error: %s\n", message);
    if (!g_gl_error_seen) {
        snprintf(g_gl_error, sizeof g_gl_error, "%s", message);
        g_gl_error_seen = true;
    }
}

/* False (and "where: GL error: ..." in err) if a GL error was reported
 * since the last call. */
bool ta_gl_check(const char *where, char *err, size_t errlen)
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

void ta_context(void)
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

EGLDisplay ta_display(void)
{
    return g_display;
}

EGLContext ta_egl_context(void)
{
    return g_context;
}

/* The application's loader, handed to cao_desc.get_proc_address. */
void *ta_loader(const char *name)
{
    return (void *)eglGetProcAddress(name);
}

GLuint ta_texture(GLenum format, int w, int h)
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

/* ---- The G-buffer (api_fixture.h says what it shows) ----------------- */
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

ta_gbuffer ta_gbuffer_make(int w, int h)
{
    ta_context();
    ta_gbuffer g = {.w = w, .h = h};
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
    g.depth = ta_texture(GL_R32F, w, h);
    g.normal = ta_texture(GL_RGBA16F, w, h);
    glTextureSubImage2D(g.depth, 0, 0, 0, w, h, GL_RED, GL_FLOAT, depth);
    glTextureSubImage2D(g.normal, 0, 0, 0, w, h, GL_RGBA, GL_FLOAT, normal);
    free(depth);
    free(normal);
    return g;
}

void ta_gbuffer_free(ta_gbuffer *g)
{
    glDeleteTextures(1, &g->depth);
    glDeleteTextures(1, &g->normal);
}

cao_frame ta_frame_of(const ta_gbuffer *g)
{
    cao_frame f = {0};
    f.depth_texture = g->depth;
    f.normal_texture = g->normal;
    memcpy(f.proj, g->proj, sizeof f.proj);
    return f;
}

/* A context for a method spec ("hbao:dirs=4,steps=3"), set through the
 * method table as a tool would, at w x h with R = 0.5. */
cao_context *ta_create_ao(const char *spec, int w, int h)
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
    d.get_proc_address = ta_loader;
    cao_context *ao = NULL;
    if (cao_create(&d, &ao) != CAO_OK)
        fail_msg("%s: cao_create: %s", spec, cao_last_error(ao));
    return ao;
}
