/* bench_motion.h - the path suite's temporal captures (bench_path.c runs
 * them): a short run of consecutive path frames at 30 fps of scene time,
 * for every method and for the ray-traced reference, with the flicker
 * between consecutive frames (bench_temporal.h); 16 frames of the still
 * camera for the still-camera noise; every frame's AO, depth and camera
 * written so that the figures can be recomputed from the files alone
 * (OUT/path/<scene>/, README "Camera paths and temporal stability"); and
 * the side-by-side animation IMAGES/motion_<scene>.gif. */
#ifndef CURVAO_BENCH_MOTION_H
#define CURVAO_BENCH_MOTION_H

#include "bench_internal.h"
#include "bench_temporal.h"

/* Scene time between motion frames: 30 fps, what a fly-through shows. */
#define BENCH_MOTION_FPS 30
/* Frames of the still camera, with per-frame noise, for the noise figure
 * (issue: 16). */
#define BENCH_STILL_FRAMES 16
/* At most this many motion frames (the arrays below). */
#define BENCH_MOTION_MAX_FRAMES 64
/* Animation panels: the library's default curvature method, GTAO, the
 * reference; played slowed down so that flicker can be seen. */
#define BENCH_MOTION_PANELS 3
#define BENCH_MOTION_GIF_FPS 8

typedef struct bench_motion {
    char scene[64];
    char dir[1024]; /* OUT/path/<scene> */
    int width, height, frames, ref_spp;
    double t0; /* scene time of motion frame 0 */
    bench_cam cams[BENCH_MOTION_MAX_FRAMES];
    scene_camera scams[BENCH_MOTION_MAX_FRAMES];
    ref_image ref[BENCH_MOTION_MAX_FRAMES];
    float *ref_var[BENCH_MOTION_MAX_FRAMES]; /* stderr^2 */
    double ref_flicker_raw, ref_flicker;     /* raw, noise-corrected */
    double ref_noise_rms;                    /* sqrt of the subtracted term */
    bool depth_written, still_depth_written;
    float *panels[BENCH_MOTION_PANELS][BENCH_MOTION_MAX_FRAMES];
} bench_motion;

/* One path preset of the scene being measured. Its row and its frames'
 * times stay here until the whole scene has been measured (bench_path.c
 * then adds them to the run: no half-measured rows). */
typedef struct bench_path_preset {
    pipe_method m;
    bench_row row;
    /* The timed path frames, ms (and scene time, s), frame i of n. */
    double *t_s, *frame_ms, *ao_ms, *gbuf_ms;
    /* Its context could not be made: recorded (bench_fail), no rows; the
       scene's other presets are still measured. */
    bool failed;
} bench_path_preset;

/* The motion cameras, the reference's frames (traced with progress, or
 * from the cache) and its flicker; writes the reference frames and
 * cameras.json. False after logging why. Free with bench_motion_free. */
bool bench_motion_begin(bench_env *e, const scene *s, const char *name,
                        bench_motion *mo);
/* The motion frames of the presets that share the view v (the motion size;
 * one G-buffer per frame for all of them): each one's flicker, excess over
 * the reference's and still-camera noise, into its row; writes their
 * frames. False after logging why. */
bool bench_motion_measure(bench_env *e, bench_motion *mo, const scene *s,
                          pipe_view *v, bench_path_preset *const *ps,
                          int count);
/* The reference's own row: its raw and noise-corrected flicker. */
void bench_motion_reference_row(const bench_motion *mo, bench_row *r);
/* The animation; false after logging why. */
bool bench_motion_finish(bench_env *e, bench_motion *mo);
void bench_motion_free(bench_motion *mo);

#endif
