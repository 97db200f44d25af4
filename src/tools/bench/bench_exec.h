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

#include <stdbool.h>
#include <stddef.h>

/* Timed frames per measurement can be at most this (the timing buffers). */
#define BENCH_MAX_FRAMES 64
#define BENCH_MAX_SCENES 64
#define BENCH_MAX_METHODS 64
#define BENCH_MAX_SIZES 8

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
    bool quick, report_resources, sweeps, precompute;
    int frames;
    double seconds; /* per measurement */
    float target_stderr;
    int max_spp;
    ctx_backend backend;
} bench_opts;

/* Zeroes o, then: the stiff set on, sweeps and precompute on. */
void bench_opts_init(bench_opts *o);
/* Fills what is still 0 or empty with the defaults, quick or full (the
 * scenes, the method presets, sizes, frames, seconds, accuracy). */
void bench_opts_defaults(bench_opts *o);
/* "WxH,WxH,...": at most BENCH_MAX_SIZES sizes into o->sizes; false (and
 * o->size_count 0 or partial) on a bad list. */
bool bench_parse_sizes(const char *list, bench_opts *o);

typedef enum bench_status {
    BENCH_STATUS_OK = 0,
    BENCH_STATUS_SETUP_FAILED,  /* nothing run: err says why */
    BENCH_STATUS_REPORT_FAILED, /* ran, but a report or plot failed (logged) */
} bench_status;

/* Runs every scene x method, the sweeps, the stiff set and the precompute
 * timings that o asks for, logging progress on stderr; writes the reports
 * into the run directory and prints the Markdown table on stdout. A scene or
 * a method that fails is logged and skipped, not fatal. */
bench_status bench_execute(const bench_opts *o, char *err, size_t errlen);

#endif
