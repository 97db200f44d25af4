/* bench_internal.h - what the files of the benchmark's run share (see
 * bench_exec.h for which does what); not for the command line. */
#ifndef CURVAO_BENCH_INTERNAL_H
#define CURVAO_BENCH_INTERNAL_H

#include "bench.h"
#include "bench_exec.h"
#include "glh.h"
#include "pipeline.h"
#include "reference.h"

#include <stdbool.h>
#include <stddef.h>

/* Where the path suite's time goes (logged per scene and for the suite:
 * bench_path.c). Exclusive: EXR writes are their own stage, not part of the
 * stage that writes them. */
typedef enum bench_path_stage {
    BENCH_STAGE_SETUP,     /* G-buffers, per-vertex curvature, AO contexts */
    BENCH_STAGE_PATH,      /* the timed frames along the path, warm-up too */
    BENCH_STAGE_REFERENCE, /* the motion reference: traced or cached */
    BENCH_STAGE_MOTION,    /* the methods' motion frames and flicker */
    BENCH_STAGE_STILL,     /* the still-camera frames and their noise */
    BENCH_STAGE_EXR,       /* every EXR the path suite writes */
    BENCH_STAGE_GIF,       /* the side-by-side animation */
    BENCH_STAGE_COUNT
} bench_path_stage;

/* One session: its options, GL context, the rows so far and the output
 * targets the timed frames alternate between. */
typedef struct bench_env {
    const bench_opts *o;
    ctx *c;
    bench_run run;
    char images_dir[1024]; /* o->images_dir, or OUT/images: while running,
                              the temporary one (outdir.h) */
    char final_dir[512], final_images[1024]; /* where they end up */
    int failures;         /* runs that failed (bench_fail), even where recording
                             one in run.failures ran out of memory */
    GLuint targets[2][2]; /* [size slot][alternate] */
    double path_stage_s[BENCH_STAGE_COUNT]; /* seconds so far, all scenes */
    /* Outputs that could not be written (bench_write_failed): any one keeps
       the whole output unpublished, and the first says which. */
    int write_failures;
    char write_failure[1024];
} bench_env;

void bench_log(const char *fmt, ...) __attribute__((format(printf, 1, 2)));
/* Logs "bench: message" and records a failed write of one of the run's
 * outputs (a report, plot, image, EXR, or a folder for them): bench_execute
 * then publishes nothing (outdir_abort) and exits 1. Not for a method run
 * that failed (bench_fail). The temporaries' paths in the message are named
 * by their final paths (bench_final_path). */
void bench_write_failed(bench_env *e, const char *fmt, ...)
    __attribute__((format(printf, 2, 3)));
/* text with every temporary directory of the run (e->run.dir and
 * e->images_dir while running) named by its final path, the one the user
 * gave: for the log, where a temporary is gone once the run ends. */
void bench_final_path(const bench_env *e, const char *text, char *out,
                      size_t n);
/* Logs "bench: SCENE: [SETTING: ]message" and records the failure for the
 * reports (bench_failures.c); scene and setting may be empty. */
void bench_fail(bench_env *e, const char *scene, const char *stage,
                const char *setting, const char *fmt, ...)
    __attribute__((format(printf, 5, 6)));

/* --- bench_failures.c: the failures in the reports ---------------------- */

/* results.json's "failures" array ([] when none). */
struct cJSON;
bool bench_json_add_failures(const bench_run *run, struct cJSON *root);
/* The Markdown report's "Failed runs" table (nothing when none). */
void bench_print_failures(const bench_run *run, FILE *f);

/* --- bench_presets.c ---------------------------------------------------- */

typedef struct bench_list {
    const char *const *items;
    int count;
} bench_list;

/* The sweeps' methods, one preset per family; the first is the floor. */
extern const bench_list bench_sweep_methods;
/* The sheets' panels and the stiff set: each family's default, and the
 * curvature model with its taps at the scale of R. */
#define BENCH_SHEET_PANELS 7
extern const bench_list bench_sheet_methods;
/* Row i's scene already had a row of this kind before it (the reports list
   each scene once; bench_report.c). */
bool bench_scene_seen_before(const bench_run *run, size_t i, bench_kind kind);
/* The settings of README's summary table (bench_summary.c). */
extern const bench_list bench_summary_methods;
/* Its motion table's settings (path rows). */
extern const bench_list bench_summary_path_methods;
/* The radius sweep's radii, in pixels at the median depth of its size. */
extern const double bench_radius_px[];
extern const int bench_radius_px_count;

/* What a stiff scene is to the scale comparison. */
typedef enum bench_stiff_role {
    BENCH_STIFF_OTHER = 0,
    BENCH_STIFF_BASE,   /* the unscaled scene the scaled copies must match */
    BENCH_STIFF_SCALED, /* compared with the base */
} bench_stiff_role;
typedef struct bench_stiff_scene {
    const char *name; /* file stem under the stiff directory */
    bench_stiff_role role;
} bench_stiff_scene;
extern const bench_stiff_scene bench_stiff_scenes[];
extern const int bench_stiff_scene_count;

/* The sheet panel (index into bench_sheet_methods) a measured method
 * fills, or -1. */
int bench_sheet_panel(const pipe_method *m);

/* --- bench_timing.c ----------------------------------------------------- */

typedef struct bench_timing {
    bench_stat ao, blur, total, frame, gbuffer;
    double gl_timer_ms;
    double tile_share; /* cao_tile_share after the timed frames */
    int passes;        /* median ms of each pass, for --report-resources */
    double pass_ms[CAO_MAX_PASSES];
} bench_timing;

/* A measurement's timed frames as taken, so that two halves of it can
 * be pooled (bench_time_half). */
typedef struct bench_samples {
    int n, passes;
    bool has_blur;
    double ao_ms[BENCH_MAX_FRAMES], blur_ms[BENCH_MAX_FRAMES];
    double total_ms[BENCH_MAX_FRAMES], frame_ms[BENCH_MAX_FRAMES];
    double gbuffer_ms[BENCH_MAX_FRAMES];
    double pass_ms[CAO_MAX_PASSES][BENCH_MAX_FRAMES];
} bench_samples;

/* (Re)creates the two output targets of a slot (0: the main size, 1: the
 * resolution sweep's). */
void bench_make_targets(bench_env *e, int slot, int w, int h, GLenum format);
/* Times the AO context's passes on the view, alternating targets. */
bench_timing bench_time_method(const bench_env *e, cao_context *ao,
                               const pipe_method *m, const pipe_view *v,
                               const GLuint targets[2]);
/* Half of such a measurement (half the frames and the time budget),
 * appended to s; the timing of all of s so far. The first half (s empty)
 * also reads the GL timer and the tile share. */
bench_timing bench_time_half(const bench_env *e, cao_context *ao,
                             const pipe_method *m, const pipe_view *v,
                             const GLuint targets[2], bench_samples *s);
/* The statistics of the samples (GL timer and tile share: -1). */
bench_timing bench_timing_of(const bench_samples *s);

/* --- bench_scene.c ------------------------------------------------------ */

/* A scene at one size with what every row of it is measured against. */
typedef struct bench_scene {
    const char *path;
    char name[64];
    scene s;
    int w, h;
    pipe_view view;      /* plain G-buffer, no albedo: what AO needs */
    pipe_view mesh_view; /* with per-vertex curvature; only if a preset
                            needs it */
    bool has_mesh_view;
    float mesh_smooth; /* the smoothing (fraction of R) mesh_view has */
    ref_image ref;
    ref_stats ref_stats;
    float *depth; /* raster depth, top row first */
    unsigned char *geometry, *edge;
    double radius_px;
    bench_stat floor;
    bool borrowed; /* s shares another bench_scene's mesh (bench_scene_at) */
} bench_scene;

/* Loads the scene, its reference (traced or cached), its G-buffer and
 * masks; false with why in err (the caller records it, bench_fail). Free
 * with bench_scene_free either way. */
bool bench_scene_load(const bench_env *e, const char *path, int w, int h,
                      float target_stderr, bench_scene *sd, char *err,
                      size_t errlen);
/* base's scene at w x h with AO radius R (sharing its mesh: free the copy
 * before base), its own reference (traced at R, or cached under the key R
 * gives: scene_with_radius), G-buffer and masks; false with why in err.
 * Free with bench_scene_free either way. */
bool bench_scene_at(const bench_env *e, const bench_scene *base, int w, int h,
                    float radius, bench_scene *sd, char *err, size_t errlen);
/* Pixels per world unit at the median depth of sd's G-buffer. */
double bench_pixels_per_unit(const bench_scene *sd);
/* The view with per-vertex curvature smoothed by smooth (a fraction of R),
 * made on first use and again when a method asks for another smoothing;
 * false with why in err. */
bool bench_scene_mesh_view(bench_scene *sd, float smooth, char *err,
                           size_t errlen);
void bench_scene_free(bench_scene *sd);
/* "bench/scenes/room.json" -> "room". */
void bench_scene_stem(const char *path, char *out, size_t n);
float *bench_alloc_image(int w, int h, int channels); /* zeroed */

/* --- bench_run.c -------------------------------------------------------- */

/* Parses spec; false after recording the failure (bench_validate has
 * parsed every spec of the options already, so only presets can fail). */
bool bench_parse(bench_env *e, const bench_scene *sd, const char *stage,
                 const char *spec, pipe_method *m);
/* Creates the method on a view with the scene's radius times radius_scale,
 * times it on the slot's targets, and (if ao_out) reads the AO of the last
 * frame, top row first. False after recording why as a failure of the
 * stage ("main", "radius 50 px", ...; bench_fail). */
bool bench_measure(bench_env *e, const char *stage, const bench_scene *sd,
                   const pipe_view *v, const pipe_method *m, float radius_scale,
                   int slot, bench_timing *t, float **ao_out);
/* A new row, or NULL after recording the failure (out of memory). */
bench_row *bench_new_row(bench_env *e, const char *stage, const bench_scene *sd,
                         const pipe_method *m);
/* r comes from bench_add_row: zeroed, with the n/a fields at -1. */
void bench_init_row(bench_row *r, bench_kind kind, const bench_scene *sd,
                    const pipe_method *m, int w, int h);
void bench_fill_timing(bench_row *r, const bench_timing *t,
                       const bench_stat *floor);
void bench_fill_error(bench_row *r, const float *ao, const bench_scene *sd);
/* The main rows of one scene: the floor, then every method with its error,
 * images and the comparison sheet. */
void bench_run_scene(bench_env *e, bench_scene *sd);

/* --- bench_images.c ----------------------------------------------------- */

/* The measured AO images that fill the sheet's panels. */
typedef struct bench_sheet_set {
    float *lambert;
    float *ao[BENCH_SHEET_PANELS];
    const char *spec[BENCH_SHEET_PANELS];
} bench_sheet_set;

/* OUT/<scene>/<method>/ao.exr, ao.png, error.png. */
void bench_write_method_images(bench_env *e, const bench_scene *sd,
                               const char *spec, const float *ao);
/* OUT/<scene>/reference/: the reference's images and the raster depth. */
void bench_write_scene_inputs(bench_env *e, const bench_scene *sd);
/* The Lambert panel, from a G-buffer with albedo made for it alone. */
float *bench_lambert_image(const bench_scene *sd);
/* IMAGES/sheet_<scene>.png. */
void bench_write_scene_sheet(bench_env *e, const bench_scene *sd,
                             const bench_sheet_set *si);

/* --- bench_sweep.c, bench_suite.c --------------------------------------- */

void bench_run_resolution_sweep(bench_env *e, bench_scene *sd);
void bench_run_radius_sweep(bench_env *e, bench_scene *sd);
/* The stability table over the stiff scenes in o->stiff_dir. */
void bench_run_stiff(bench_env *e);
/* Per-vertex curvature precompute of every scene (and the full dragon
 * unless quick). */
void bench_run_precompute_all(bench_env *e);

/* --- bench_path.c, bench_path_report.c ---------------------------------------
 */

/* The path suite over every scene with a camera_path. */
void bench_run_paths(bench_env *e);
/* A stage's clock: started now, stopped into e->path_stage_s[stage], less
 * the EXR writes made meanwhile (they count as BENCH_STAGE_EXR). */
typedef struct bench_stage_clock {
    double t0, exr0;
} bench_stage_clock;
bench_stage_clock bench_stage_start(const bench_env *e);
void bench_stage_stop(bench_env *e, bench_path_stage stage,
                      bench_stage_clock c);
/* OUT/path_frames.csv and, with_plots (gnuplot is there), in the images
 * directory frametime_<scene>.png and flicker_vs_time_<scene>.png; false
 * with a message (a failed write). */
bool bench_write_path_outputs(const bench_env *e, bool with_plots, char *err,
                              size_t errlen);

#endif
