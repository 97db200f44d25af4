/* ctx.c - backend selection, GL loading and the debug-output callback. */
#include "ctx.h"

#include "cao_gl.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

struct ctx {
    ctx_backend backend;
    void *handle;
    ctx_proc_loader loader;
    char renderer[256];
    bool software;
};

/* The first error since the last ctx_check(); the callback may run on any
 * GL call, so it only records. */
static char g_first_error[512];
static bool g_error_seen;

static void APIENTRY on_debug_message(GLenum source, GLenum type, GLuint id,
                                      GLenum severity, GLsizei length,
                                      const GLchar *message, const void *user)
{
    (void)source;
    (void)id;
    (void)length;
    (void)user;
    if (type != GL_DEBUG_TYPE_ERROR && severity != GL_DEBUG_SEVERITY_HIGH)
        return;
    fprintf(stderr, "curvao: GL error: %s\n", message);
    if (!g_error_seen) {
        snprintf(g_first_error, sizeof g_first_error, "%s", message);
        g_error_seen = true;
    }
}

const char *ctx_backend_name(ctx_backend b)
{
    return b == CTX_BACKEND_OSMESA ? "osmesa" : "egl";
}

bool ctx_backend_from_name(const char *name, ctx_backend *out)
{
    if (strcmp(name, "egl") == 0)
        *out = CTX_BACKEND_EGL;
    else if (strcmp(name, "osmesa") == 0)
        *out = CTX_BACKEND_OSMESA;
    else
        return false;
    return true;
}

static void describe_renderer(ctx *c)
{
    const char *r = (const char *)glGetString(GL_RENDERER);
    const char *v = (const char *)glGetString(GL_VERSION);
    snprintf(c->renderer, sizeof c->renderer, "%s (%s)", r ? r : "?",
             v ? v : "?");
    c->software = r && (strstr(r, "llvmpipe") || strstr(r, "softpipe") ||
                        strstr(r, "Software"));
}

static void enable_debug_output(void)
{
    glEnable(GL_DEBUG_OUTPUT);
    glEnable(GL_DEBUG_OUTPUT_SYNCHRONOUS);
    glDebugMessageCallback(on_debug_message, NULL);
    glDebugMessageControl(GL_DONT_CARE, GL_DONT_CARE, GL_DONT_CARE, 0, NULL,
                          GL_TRUE);
}

bool ctx_create(ctx_backend backend, ctx **out, char *err, size_t errlen)
{
    *out = NULL;
    ctx *c = calloc(1, sizeof *c);
    if (!c) {
        snprintf(err, errlen, "out of memory");
        return false;
    }
    c->backend = backend;
    if (backend == CTX_BACKEND_OSMESA) {
        c->handle = ctx__osmesa_create(err, errlen);
        c->loader = ctx__osmesa_loader();
    } else {
        c->handle = ctx__egl_create(err, errlen);
        c->loader = ctx__egl_loader();
    }
    if (!c->handle) {
        free(c);
        return false;
    }
    const char *missing = NULL;
    if (!cao__gl_load(c->loader, &missing)) {
        snprintf(err, errlen, "%s: OpenGL function %s is missing",
                 ctx_backend_name(backend), missing);
        ctx_destroy(c);
        return false;
    }
    enable_debug_output();
    describe_renderer(c);
    g_error_seen = false;
    *out = c;
    return true;
}

void ctx_destroy(ctx *c)
{
    if (!c)
        return;
    if (c->backend == CTX_BACKEND_OSMESA)
        ctx__osmesa_destroy(c->handle);
    else
        ctx__egl_destroy(c->handle);
    free(c);
}

ctx_proc_loader ctx_loader(const ctx *c)
{
    return c->loader;
}
ctx_backend ctx_get_backend(const ctx *c)
{
    return c->backend;
}
const char *ctx_renderer(const ctx *c)
{
    return c->renderer;
}
bool ctx_is_software(const ctx *c)
{
    return c->software;
}

bool ctx_check(const char *where, char *err, size_t errlen)
{
    if (!g_error_seen)
        return true;
    snprintf(err, errlen, "%s: GL error: %s", where, g_first_error);
    g_error_seen = false;
    return false;
}
