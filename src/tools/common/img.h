/* img.h - image files through OpenImageIO (C interface to a C++ shim).
 *
 * Float pixels, interleaved, top row first. Writers go through a temporary
 * file in the same directory and rename it into place, so a failed run never
 * leaves a half-written image. PNG output is 8-bit, values clamped to [0,1],
 * no transfer curve (AO and normals are data); EXR output is 32-bit float.
 */
#ifndef CURVAO_IMG_H
#define CURVAO_IMG_H

#include <stdbool.h>
#include <stddef.h>

#ifdef __cplusplus
extern "C" {
#endif

/* Format from the extension (.exr, .png, ...). Returns false with a message. */
bool img_write(const char *path, int width, int height, int channels,
               const float *pixels, char *err, size_t errlen);
/* img_write of dir/name. */
bool img_write_in(const char *dir, const char *name, int width, int height,
                  int channels, const float *pixels, char *err, size_t errlen);
/* An animation (GIF: the format from the extension) of count frames of the
 * same size, 8-bit, values clamped to [0,1], played at fps, looping. */
bool img_write_animation(const char *path, int width, int height, int channels,
                         const float *const *frames, int count, int fps,
                         char *err, size_t errlen);
/* Reads any format OIIO reads as float; *pixels is malloc'd, caller frees. */
bool img_read(const char *path, int *width, int *height, int *channels,
              float **pixels, char *err, size_t errlen);

#ifdef __cplusplus
}
#endif
#endif
