/* bench_temporal.h - temporal stability metrics from images (README "How
 * things are measured", docs/DESIGN.md section 12): reprojecting one
 * frame's AO into the next with depth and the two cameras, the frame-to-
 * frame flicker over the pixels that survive the disocclusion test, and the
 * per-pixel noise of a still camera. CPU only, no GL; the path suite
 * (bench_path.c) feeds it, tests/test_bench_temporal.c checks it against
 * analytic motion.
 *
 * Images are top row first, one float per pixel; depth is linear view depth
 * (> 0, 0 = background), as the G-buffer and the reference write it. */
#ifndef CURVAO_BENCH_TEMPORAL_H
#define CURVAO_BENCH_TEMPORAL_H

#include <stdbool.h>
#include <stddef.h>

/* A frame's camera: column-major view and projection (scene_view_matrix,
 * scene_proj_matrix), any projection with the OpenGL clip conventions. */
typedef struct bench_cam {
    float view[16], proj[16];
} bench_cam;

/* A previous-frame sample is kept when every bilinear tap's depth is within
 * this share of the depth the current point has in the previous camera:
 * a larger step is another surface (disocclusion). The same threshold as
 * the edge band's depth discontinuity (bench_metrics.c). */
#define BENCH_REPROJ_DEPTH_TOL 0.05

/* For every current pixel with geometry, finds its surface point (from
 * cur_depth and cur), projects it into prev, and samples prev_val there
 * bilinearly. valid[i] = 1 where all four taps lie inside the image, hold
 * geometry and pass the depth test; out[i] is then the sample, and (when
 * prev_var and out_var are given) out_var[i] = sum of w^2 * prev_var, the
 * variance of that sample when the taps' noise is independent. Returns the
 * number of valid pixels. */
size_t bench_reproject(const float *prev_val, const float *prev_var,
                       const float *prev_depth, const bench_cam *prev,
                       const float *cur_depth, const bench_cam *cur, int w,
                       int h, float *out, float *out_var, unsigned char *valid);

/* Sums over one pair of frames, to pool over a path. */
typedef struct bench_flicker_acc {
    double sq;    /* sum of (cur - reprojected prev)^2 */
    double noise; /* sum of the pair's noise variance (reference only) */
    size_t pixels;
} bench_flicker_acc;

/* Adds one pair: cur against prev reprojected into it. cur_var/prev_var
 * (per-pixel variance of a noisy estimate, e.g. the reference's stderr^2)
 * may be NULL. False when memory runs out. */
bool bench_flicker_add(bench_flicker_acc *acc, const float *prev_val,
                       const float *prev_var, const float *prev_depth,
                       const bench_cam *prev, const float *cur_val,
                       const float *cur_var, const float *cur_depth,
                       const bench_cam *cur, int w, int h);
/* RMS of the frame-to-frame change; with noise_corrected, the expected
 * noise variance is subtracted first (clamped at 0). < 0 without pixels. */
double bench_flicker_rms(const bench_flicker_acc *acc, bool noise_corrected);

/* Still-camera noise: the per-pixel standard deviation (population, over
 * the frames) of `count` frames of n pixels; the mean and p95 over mask
 * (NULL: every pixel). False when memory runs out or count < 2. */
bool bench_still_noise(const float *const *frames, int count, size_t n,
                       const unsigned char *mask, double *mean, double *p95);

#endif
