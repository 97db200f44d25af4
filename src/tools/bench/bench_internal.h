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

/* One session: its options, GL context, the rows so far and the output
 * targets the timed frames alternate between. */
typedef struct bench_env {
    const bench_opts *o;
    ctx *c;
    bench_run run;
    char images_dir[1024]; /* o->images_dir, or OUT/images: while running,
                              the temporary one (outdir.h) */
    char final_dir[512], final_images[1024]; /* where they end up */
    int failures;         /* scenes that failed to load or render */
    GLuint targets[2][2]; /* [size slot][alternate] */
} bench_env;

void bench_log(const char *fmt, ...) __attribute__((format(printf, 1, 2)));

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
/* AO radius factors of the radius sweep. */
extern const double bench_radius_factors[];
extern const int bench_radius_factor_count;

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
} bench_timing;

/* (Re)creates the two output targets of a slot (0: the main size, 1: the
 * resolution sweep's). */
void bench_make_targets(bench_env *e, int slot, int w, int h, GLenum format);
/* Times the AO context's passes on the view, alternating targets. */
bench_timing bench_time_method(const bench_env *e, cao_context *ao,
                               const pipe_method *m, const pipe_view *v,
                               const GLuint targets[2]);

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
    ref_image ref;
    ref_stats ref_stats;
    float *depth; /* raster depth, top row first */
    unsigned char *geometry, *edge;
    double radius_px;
    bench_stat floor;
} bench_scene;

/* Loads the scene, its reference (traced or cached), its G-buffer and
 * masks; false after logging why. Free with bench_scene_free either way. */
bool bench_scene_load(const bench_env *e, const char *path, int w, int h,
                      float target_stderr, bench_scene *sd);
/* The view with per-vertex curvature, made on first use. */
bool bench_scene_mesh_view(bench_scene *sd, float smooth);
void bench_scene_free(bench_scene *sd);
/* "bench/scenes/room.json" -> "room". */
void bench_scene_stem(const char *path, char *out, size_t n);
float *bench_alloc_image(int w, int h, int channels); /* zeroed */

/* --- bench_run.c -------------------------------------------------------- */

/* Parses spec, logging a failure. */
bool bench_parse(const char *spec, pipe_method *m);
/* Creates the method on a view with the scene's radius times radius_scale,
 * times it on the slot's targets, and (if ao_out) reads the AO of the last
 * frame, top row first. False after logging why. */
bool bench_measure(bench_env *e, const bench_scene *sd, const pipe_view *v,
                   const pipe_method *m, float radius_scale, int slot,
                   bench_timing *t, float **ao_out);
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
void bench_write_method_images(const bench_env *e, const bench_scene *sd,
                               const char *spec, const float *ao);
/* OUT/<scene>/reference/: the reference's images and the raster depth. */
void bench_write_scene_inputs(const bench_env *e, const bench_scene *sd);
/* The Lambert panel, from a G-buffer with albedo made for it alone. */
float *bench_lambert_image(const bench_scene *sd);
/* IMAGES/sheet_<scene>.png. */
void bench_write_scene_sheet(const bench_env *e, const bench_scene *sd,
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
/* OUT/path_frames.csv and, in the images directory, frametime_<scene>.png
 * and flicker_vs_time_<scene>.png; false with a message. */
bool bench_write_path_outputs(const bench_env *e, char *err, size_t errlen);

#endif
