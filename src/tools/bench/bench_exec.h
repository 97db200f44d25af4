/* bench_exec.h - running the benchmark: its options with their defaults and
 * presets, and one call that runs everything they ask for and writes the
 * reports (what `curvao bench` parses its command line into). The pieces:
 * bench_presets.c (defaults, method lists), bench_timing.c (timing),
 * bench_scene.c (a scene, its reference and masks), bench_run.c (one scene x
 * the methods), bench_images.c (per-method images, sheets), bench_sweep.c
 * (resolution and radius), bench_suite.c (stiff scenes, per-vertex
 * precompute), bench_exec.c (the session and its reports). */
#ifndef CURVAO_BENCH_EXEC_H
#define CURVAO_BENCH_EXEC_H

#include "ctx.h"
#include "pipeline.h"

#include <stdbool.h>
#include <stddef.h>

/* Timed frames per measurement can be at most this (the timing buffers). */
#define BENCH_MAX_FRAMES 64
#define BENCH_MAX_SCENES 64
#define BENCH_MAX_METHODS 64
#define BENCH_MAX_SIZES 8
/* Bounds of the path suite's options (the work they scale). */
#define BENCH_MAX_PATH_FRAMES 10000
#define BENCH_MAX_MOTION_FRAMES 64 /* bench_motion.h's arrays */
#define BENCH_MAX_MOTION_SPP 4096

typedef struct bench_opts {
    const char *scenes[BENCH_MAX_SCENES];
    int scene_count;
    const char *methods[BENCH_MAX_METHODS]; /* specs that pipe_parse_method
                                               accepts, of kind AO */
    int method_count;
    const char *stiff_dir;            /* NULL: no stability table */
    const char *out_dir, *images_dir; /* NULL: bench/results/<id>, OUT/images */
    const char *run_id;               /* NULL: the start time */
    int width, height;                /* the main resolution */
    int sizes[BENCH_MAX_SIZES][2];
    int size_count;
    /* The radius sweep's size (time and error against a reference traced
       at each radius: bench_sweep.c); 0: the default (full or quick). */
    int radius_width, radius_height;
    bool quick, report_resources, sweeps, precompute;
    int frames;
    double seconds; /* per measurement */
    float target_stderr;
    int max_spp;
    ctx_backend backend;
    /* The path suite (bench_path.c; README "Camera paths and temporal
       stability"): on with --path; still = false (--path-only) skips the
       still-frame tables. 0 / empty: the defaults (full or quick). */
    bool paths, still;
    const char *path_methods[BENCH_MAX_METHODS];
    int path_method_count;
    int path_frames, path_width, path_height;
    int motion_frames, motion_width, motion_height, motion_ref_spp;
    pipe_depth depth; /* what the library is given as depth (--depth) */
} bench_opts;

/* Zeroes o, then: the stiff set on (its default directory), sweeps,
 * precompute and the still-frame tables on, the path suite off. */
void bench_opts_init(bench_opts *o);
/* Fills what is still 0 or empty with the defaults, quick or full (the
 * scenes, the method presets, sizes, frames, seconds, accuracy). The
 * default scenes and stiff directory are found in the source tree the build
 * came from, else beside the executable (bench_resolve_default), never
 * relative to the working directory alone. */
void bench_opts_defaults(bench_opts *o);
/* The path suite's default presets (the --quick ones with quick), as
   bench_opts_defaults fills them in; *count their number. */
const char *const *bench_default_path_methods(bool quick, int *count);
/* "WxH,WxH,...": at most BENCH_MAX_SIZES sizes into o->sizes; false (and
 * o->size_count 0 or partial) on a bad list. */
bool bench_parse_sizes(const char *list, bench_opts *o);
/* rel (e.g. "bench/scenes/stiff") under the build's CURVAO_SOURCE_DIR if it
 * exists there, else under the executable's folder or one of its four
 * parents, else rel itself. */
void bench_resolve_default(const char *rel, char *out, size_t n);
/* Parses every method spec and loads every scene and stiff scene o names
 * (bench_execute does so before any work): false with the first bad one's
 * one-line message ("FILE: JSON.PATH: expected ...", "--method SPEC: ..."). */
bool bench_validate(const bench_opts *o, char *err, size_t errlen);

typedef enum bench_status {
    BENCH_STATUS_OK = 0,
    BENCH_STATUS_SETUP_FAILED,  /* nothing run: err says why */
    BENCH_STATUS_REPORT_FAILED, /* ran, but the plots could not be made
                                   (no gnuplot; logged): the rest is
                                   published */
    BENCH_STATUS_BAD_INPUT,     /* a bad scene or output directory: nothing
                                   run or written, err says which */
    BENCH_STATUS_RUN_FAILED,    /* ran, but a scene or a method run failed
                                   (logged, and listed in the reports) */
    BENCH_STATUS_WRITE_FAILED,  /* ran, but an output (a report, plot, image
                                   or EXR) could not be written: nothing
                                   published, the directories at --out and
                                   --images left as they were; err names
                                   the first file that failed */
} bench_status;

/* Validates o (bench_validate), then runs every scene x method, the
 * sweeps, the stiff set and the precompute timings that o asks for, logging
 * progress on stderr; writes the reports into a temporary sibling of the run
 * directory (and of the images directory when it is not inside it) and
 * renames it into place at the end (outdir.h), so a killed run leaves no
 * partial results (the next run removes its temporary). A scene or a method
 * run that fails is logged, skipped and listed in results.json ("failures")
 * and results.md ("Failed runs"); the other rows are still measured and
 * written, and the status is BENCH_STATUS_RUN_FAILED. An output that cannot
 * be written (a full disk) is another matter: every one is logged, nothing
 * is renamed into place, and the status is BENCH_STATUS_WRITE_FAILED. */
bench_status bench_execute(const bench_opts *o, char *err, size_t errlen);

#endif
