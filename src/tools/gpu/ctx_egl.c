/* ctx_egl.c - EGL backend: device platform first (a GPU where there is one),
 * Mesa's surfaceless platform otherwise. No window, no surface
 * (EGL_KHR_surfaceless_context); all rendering goes to framebuffer objects.
 */
#include "ctx.h"

#include <EGL/egl.h>
#include <EGL/eglext.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

typedef struct egl_handle {
    EGLDisplay display;
    EGLContext context;
} egl_handle;

static bool has_extension(const char *list, const char *name)
{
    size_t n = strlen(name);
    for (const char *p = list; p && (p = strstr(p, name)); p += n)
        if ((p == list || p[-1] == ' ') && (p[n] == ' ' || p[n] == '\0'))
            return true;
    return false;
}

/* A hardware device if any (one without EGL_MESA_device_software), else the
 * first device. */
static EGLDisplay open_device_display(void)
{
    PFNEGLQUERYDEVICESEXTPROC query_devices =
        (PFNEGLQUERYDEVICESEXTPROC)eglGetProcAddress("eglQueryDevicesEXT");
    PFNEGLQUERYDEVICESTRINGEXTPROC query_string =
        (PFNEGLQUERYDEVICESTRINGEXTPROC)eglGetProcAddress(
            "eglQueryDeviceStringEXT");
    PFNEGLGETPLATFORMDISPLAYEXTPROC get_display =
        (PFNEGLGETPLATFORMDISPLAYEXTPROC)eglGetProcAddress(
            "eglGetPlatformDisplayEXT");
    if (!query_devices || !query_string || !get_display)
        return EGL_NO_DISPLAY;
    EGLDeviceEXT devices[16];
    EGLint count = 0;
    if (!query_devices(16, devices, &count) || count <= 0)
        return EGL_NO_DISPLAY;
    for (EGLint i = 0; i < count; i++) {
        const char *ext = query_string(devices[i], EGL_EXTENSIONS);
        if (has_extension(ext, "EGL_MESA_device_software"))
            continue;
        EGLDisplay d = get_display(EGL_PLATFORM_DEVICE_EXT, devices[i], NULL);
        if (d != EGL_NO_DISPLAY && eglInitialize(d, NULL, NULL))
            return d;
    }
    return EGL_NO_DISPLAY;
}

static EGLDisplay open_surfaceless_display(void)
{
    PFNEGLGETPLATFORMDISPLAYEXTPROC get_display =
        (PFNEGLGETPLATFORMDISPLAYEXTPROC)eglGetProcAddress(
            "eglGetPlatformDisplayEXT");
    if (!get_display)
        return EGL_NO_DISPLAY;
    EGLDisplay d =
        get_display(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, NULL);
    if (d != EGL_NO_DISPLAY && eglInitialize(d, NULL, NULL))
        return d;
    return EGL_NO_DISPLAY;
}

static EGLContext create_core_context(EGLDisplay d)
{
    static const EGLint config_attribs[] = {EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT,
                                            EGL_NONE};
    EGLConfig config = NULL;
    EGLint n = 0;
    /* Surfaceless contexts may need no config (EGL_KHR_no_config_context);
       take one if offered, since some drivers insist. */
    eglChooseConfig(d, config_attribs, &config, 1, &n);
    if (!eglBindAPI(EGL_OPENGL_API))
        return EGL_NO_CONTEXT;
    static const EGLint attribs[] = {EGL_CONTEXT_MAJOR_VERSION,
                                     4,
                                     EGL_CONTEXT_MINOR_VERSION,
                                     5,
                                     EGL_CONTEXT_OPENGL_PROFILE_MASK,
                                     EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT,
                                     EGL_CONTEXT_OPENGL_DEBUG,
                                     EGL_TRUE,
                                     EGL_NONE};
    return eglCreateContext(d, n > 0 ? config : EGL_NO_CONFIG_KHR,
                            EGL_NO_CONTEXT, attribs);
}

void *ctx__egl_create(char *err, size_t errlen)
{
    EGLDisplay d = open_device_display();
    if (d == EGL_NO_DISPLAY)
        d = open_surfaceless_display();
    if (d == EGL_NO_DISPLAY) {
        snprintf(err, errlen,
                 "EGL: no device or surfaceless display (EGL error 0x%x); "
                 "try --backend osmesa",
                 (unsigned)eglGetError());
        return NULL;
    }
    EGLContext c = create_core_context(d);
    if (c == EGL_NO_CONTEXT ||
        !eglMakeCurrent(d, EGL_NO_SURFACE, EGL_NO_SURFACE, c)) {
        snprintf(err, errlen,
                 "EGL: cannot create an OpenGL 4.5 core context (EGL error "
                 "0x%x)",
                 (unsigned)eglGetError());
        eglTerminate(d);
        return NULL;
    }
    egl_handle *h = calloc(1, sizeof *h);
    if (!h) {
        snprintf(err, errlen, "EGL: out of memory");
        eglTerminate(d);
        return NULL;
    }
    h->display = d;
    h->context = c;
    return h;
}

void ctx__egl_destroy(void *handle)
{
    egl_handle *h = handle;
    if (!h)
        return;
    eglMakeCurrent(h->display, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
    eglDestroyContext(h->display, h->context);
    eglTerminate(h->display);
    free(h);
}

static void *egl_loader(const char *name)
{
    union {
        void (*fn)(void);
        void *obj;
    } u;
    u.fn = eglGetProcAddress(name);
    return u.obj;
}

ctx_proc_loader ctx__egl_loader(void)
{
    return egl_loader;
}
