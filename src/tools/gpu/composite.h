/* composite.h - the tools' output passes over a G-buffer: the shaded image
 * (Lambert, times AO when given), the per-pixel curvature image, and
 * read-back of any texture into a top-row-first float image. One-shot: each
 * call compiles its program, draws once, reads back and frees what it made;
 * comp_shader alone is kept across frames.
 * Not part of the library. */
#ifndef CURVAO_COMPOSITE_H
#define CURVAO_COMPOSITE_H

#include "gbuffer.h"

/* rgb: 3 floats per pixel, top row first. ao_tex 0: Lambert only. */
bool comp_shade(const gbuf *g, GLuint ao_tex, float *rgb, char *err,
                size_t errlen);
/* k: 2 floats per pixel (kappa1 >= kappa2, world units^-1), top row first;
 * estimator and tap step as in cao_desc (radius: for CAO_TAP_STEP_AUTO). */
bool comp_curvature(const gbuf *g, const float proj[16], int estimator,
                    int tap_step, float radius, float *k, char *err,
                    size_t errlen);
/* The shaded image kept on the GPU across frames (the path suite's
 * composite, what an application draws after its AO): Lambert times AO
 * into an RGBA8 target, no read-back. Needs a G-buffer with albedo. */
typedef struct comp_shader {
    GLuint program, tex, fbo, vao;
    int width, height;
} comp_shader;
bool comp_shader_create(int width, int height, comp_shader *out, char *err,
                        size_t errlen);
void comp_shader_draw(const comp_shader *c, const gbuf *g, GLuint ao_tex);
void comp_shader_destroy(comp_shader *c); /* zeroed or created */
/* The uniforms of curv_debug.frag (comp_curvature's, and the viewer's kept
 * pass): the projection as common.glsl reads it, tap step and R. */
void comp_curvature_uniforms(GLuint program, const float proj[16], int tap_step,
                             float radius);
/* Reads level 0 of tex (GL order) into out, flipped to top row first. */
void comp_read(GLuint tex, GLenum format, int width, int height, int channels,
               float *out);

#endif
