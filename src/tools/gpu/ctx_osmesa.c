/* ctx_osmesa.c - OSMesa backend (Mesa's software rasteriser, llvmpipe).
 * Kept in its own translation unit: osmesa.h includes GL/gl.h, which clashes
 * with the glcorearb.h that the rest of the code uses. The 4.5 DSA entry
 * points are not exported by libOSMesa, so everything is loaded through
 * OSMesaGetProcAddress. Rendering goes to framebuffer objects; the context's
 * own colour buffer is a single pixel that nobody reads.
 */
#include "ctx.h"

#include <GL/osmesa.h>
#include <stdio.h>
#include <stdlib.h>

typedef struct osmesa_handle {
    OSMesaContext context;
    unsigned char pixel[4];
} osmesa_handle;

void *ctx__osmesa_create(char *err, size_t errlen)
{
    static const int attribs[] = {OSMESA_FORMAT,
                                  OSMESA_RGBA,
                                  OSMESA_DEPTH_BITS,
                                  0,
                                  OSMESA_PROFILE,
                                  OSMESA_CORE_PROFILE,
                                  OSMESA_CONTEXT_MAJOR_VERSION,
                                  4,
                                  OSMESA_CONTEXT_MINOR_VERSION,
                                  5,
                                  0};
    osmesa_handle *h = calloc(1, sizeof *h);
    if (!h) {
        snprintf(err, errlen, "OSMesa: out of memory");
        return NULL;
    }
    h->context = OSMesaCreateContextAttribs(attribs, NULL);
    if (!h->context) {
        snprintf(err, errlen,
                 "OSMesa: cannot create an OpenGL 4.5 core context");
        free(h);
        return NULL;
    }
    if (!OSMesaMakeCurrent(h->context, h->pixel, GL_UNSIGNED_BYTE, 1, 1)) {
        snprintf(err, errlen, "OSMesa: cannot make the context current");
        OSMesaDestroyContext(h->context);
        free(h);
        return NULL;
    }
    return h;
}

void ctx__osmesa_destroy(void *handle)
{
    osmesa_handle *h = handle;
    if (!h)
        return;
    OSMesaDestroyContext(h->context);
    free(h);
}

static void *osmesa_loader(const char *name)
{
    union {
        OSMESAproc fn;
        void *obj;
    } u;
    u.fn = OSMesaGetProcAddress(name);
    return u.obj;
}

ctx_proc_loader ctx__osmesa_loader(void)
{
    return osmesa_loader;
}
