/* composite.h - the tools' output passes over a G-buffer: the shaded image
 * (Lambert, times AO when given), the per-pixel curvature image, and
 * read-back of any texture into a top-row-first float image. One-shot: each
 * call compiles its program, draws once, reads back and frees what it made.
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
/* Reads level 0 of tex (GL order) into out, flipped to top row first. */
void comp_read(GLuint tex, GLenum format, int width, int height, int channels,
               float *out);

#endif
