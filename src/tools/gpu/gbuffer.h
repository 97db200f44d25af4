/* gbuffer.h - the deferred G-buffer pass of the tools: view-space normals
 * (RGBA32F), linear view depth (R32F), a 32-bit float depth buffer, and,
 * only when asked, albedo (RGBA8) and per-vertex curvature (RG32F, from a
 * vertex attribute that exists only then).
 *
 * It owns the scene's vertex buffers and the attachments; it does not know
 * about AO. Textures are in GL order (row 0 = bottom). */
#ifndef CURVAO_GBUFFER_H
#define CURVAO_GBUFFER_H

#include "cao_gl.h"
#include "scene.h"

/* How the depth buffer (zbuffer_tex) is written; the linear depth
 * attachment is written in every case (the tools' metrics read it). */
typedef enum gbuf_depth {
    GBUF_DEPTH_STANDARD = 0, /* -1..1 NDC, cleared to 1, GL_LESS */
    /* reverse-Z: glClipControl(GL_LOWER_LEFT, GL_ZERO_TO_ONE) during the
       draw, cleared to 0, GL_GREATER; pass a reverse-Z projection (near
       maps to 1, far or infinity to 0) */
    GBUF_DEPTH_REVERSE,
} gbuf_depth;

typedef struct gbuf_desc {
    int width, height;
    bool albedo; /* an albedo attachment (for shaded output) */
    const float *vertex_curvature; /* 2 floats per vertex, or NULL: then no
                                      curvature attribute or attachment */
    gbuf_depth depth;
} gbuf_desc;

typedef struct gbuf {
    int width, height;
    GLuint normal_tex, depth_tex, zbuffer_tex, albedo_tex, curvature_tex;
    GLuint fbo, program, vao, buffers[4];
    const scene *scene;
    size_t texture_bytes, buffer_bytes;
    int attachments;
    gbuf_depth depth;
} gbuf;

bool gbuf_create(const gbuf_desc *desc, const scene *s, gbuf *out, char *err,
                 size_t errlen);
/* Clears and draws the scene; view/proj column-major. */
void gbuf_draw(const gbuf *g, const float view[16], const float proj[16]);
void gbuf_destroy(gbuf *g);

#endif
