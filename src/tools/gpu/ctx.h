/* ctx.h - a headless OpenGL 4.5 core context for the curvao tools.
 *
 * Two backends behind one interface: EGL (default: the device platform,
 * preferring a hardware device; else Mesa's surfaceless platform) and OSMesa
 * (Mesa's software rasteriser). Nothing else in the tools knows which one
 * runs. The library (curvao.h) never creates a context; only the tools and
 * tests do, through this file.
 *
 * With debug on, GL errors reported through KHR_debug are printed and make
 * ctx_check() fail, so a bad GL call becomes a failure with a message.
 */
#ifndef CURVAO_CTX_H
#define CURVAO_CTX_H

#include <stdbool.h>
#include <stddef.h>

typedef enum ctx_backend {
    CTX_BACKEND_EGL = 0,
    CTX_BACKEND_OSMESA,
} ctx_backend;

typedef struct ctx ctx;
typedef void *(*ctx_proc_loader)(const char *name);

/* Creates a context, makes it current and loads the GL function table. */
bool ctx_create(ctx_backend backend, ctx **out, char *err, size_t errlen);
void ctx_destroy(ctx *c);

ctx_proc_loader ctx_loader(const ctx *c);
ctx_backend ctx_get_backend(const ctx *c);
const char *ctx_backend_name(ctx_backend b);
bool ctx_backend_from_name(const char *name, ctx_backend *out);
/* "renderer (vendor, version)", filled once the context is current. */
const char *ctx_renderer(const ctx *c);
/* True when the renderer is a CPU rasteriser (llvmpipe, softpipe). */
bool ctx_is_software(const ctx *c);

/* False (and the first GL error's message in err) if the debug callback has
 * seen an error since the last call; `where` prefixes the message. */
bool ctx_check(const char *where, char *err, size_t errlen);

/* Backend entry points, each in its own translation unit (osmesa.h pulls in
 * GL/gl.h, which clashes with glcorearb.h). */
void *ctx__egl_create(char *err, size_t errlen);
void ctx__egl_destroy(void *handle);
ctx_proc_loader ctx__egl_loader(void);
void *ctx__osmesa_create(char *err, size_t errlen);
void ctx__osmesa_destroy(void *handle);
ctx_proc_loader ctx__osmesa_loader(void);

#endif
