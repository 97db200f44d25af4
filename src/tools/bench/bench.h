/* bench.h - the benchmark's results and its outputs (tables, plots, comparison
 * sheets). Running it is bench_exec.h (options, presets, one call);
 * metrics in bench_metrics.c; CSV/JSON/Markdown in bench_report.c; gnuplot
 * plots in bench_plot.c; comparison sheets in bench_sheet.c. Prefix
 * `bench_`. */
#ifndef CURVAO_BENCH_H
#define CURVAO_BENCH_H

#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>

/* What a row measures. */
typedef enum bench_kind {
    BENCH_KIND_MAIN =
        0, /* every method x preset at the main resolution, with error */
    BENCH_KIND_RESOLUTION, /* time of a method at another resolution */
    BENCH_KIND_RADIUS,     /* time and error of a method at another AO radius
                              (its own size and reference) */
    BENCH_KIND_STIFF,      /* stability on a stiff/extreme scene */
    BENCH_KIND_PATH,       /* a method flown along the scene's camera_path:
                              frame-time distribution and temporal stability */
} bench_kind;

typedef struct bench_stat {
    double median, q1, q3; /* milliseconds */
    int samples;
} bench_stat;

/* Error of an AO image against the reference over a pixel set. */
typedef struct bench_error {
    double mae, rmse, bias, p95, max; /* bias = mean(method - reference);
                                         p95 and max of |error| */
    size_t pixels;
} bench_error;

typedef struct bench_row {
    bench_kind kind;
    char scene[64];    /* scene name (file stem) */
    char method[32];   /* cao method name, "raytrace" or "lambert" */
    char setting[160]; /* the full spec, e.g. "hbao:dirs=8,steps=6" */
    char label[48];    /* short label for plots: "hbao 8x6" */
    int width, height;
    double radius_world,
        radius_px; /* R and its projection at the median depth */
    bench_stat ao, blur, frame, gbuffer, floor; /* ms; blur.samples 0 if none */
    bench_stat total; /* ms: AO pass + blur, per frame: the method's cost */
    double ratio_to_floor;  /* ao.median / floor.median: the AO pass alone */
    double fps_frame;       /* 1000 / frame.median */
    double gl_timer_ms;     /* GL_TIME_ELAPSED median, < 0 when not trusted */
    bench_error all, edge;  /* geometry pixels; edge band (3 px) */
    double contact_capture; /* share of the reference's contact occlusion
                               reproduced; < 0 when the scene has none */
    double tile_share;      /* share of geometry tiles that ran the method's
                               per-tile pass (curv's creases and contacts,
                               cao_tile_share); < 0 when it has none */
    size_t nan_count, inf_count, out_of_range; /* over all pixels */
    double scale_change; /* stiff: max |AO(scaled) - AO(unscaled)| over pixels
                            with geometry in both; < 0 n/a */
    double scale_change_mean; /* the mean of the same; < 0 n/a */
    double precompute_ms;     /* per-vertex curvature; < 0 when not used */
    double ref_stderr_mean;
    /* PATH rows (< 0 n/a elsewhere; README "Camera paths and temporal
       stability" defines them): frame time (G-buffer + AO + composite)
       tails along the path, "1 % low" fps (1000 over the mean of the
       slowest 1 % of frames), the AO pass's p99; flicker = RMS change
       against the previous frame reprojected, flicker_ref = the
       reference's less its own noise, excess = flicker - flicker_ref;
       still-camera noise over 16 frames, mean and p95. */
    double frame_p95, frame_p99, fps_low1, ao_p99;
    double flicker, flicker_ref, flicker_excess, ref_noise_rms;
    double still_noise_mean, still_noise_p95;
    int path_frames;
} bench_row;

/* One run's frame times along a path (the frame-time plot, path_frames.csv). */
typedef struct bench_path_trace {
    char scene[64], setting[160], label[48];
    int frames;
    double *t_s, *frame_ms, *ao_ms;
} bench_path_trace;

/* Per-vertex curvature precompute of one scene's mesh (the paper's own
 * path: 2.3 s for its Monkey on a Core2 Duo). */
typedef struct bench_precompute {
    char scene[64];
    uint32_t triangles, vertices;
    double load_s;         /* assimp import, scene_load's mesh_load_s */
    double vcurv_s;        /* curvature, no smoothing */
    double vcurv_smooth_s; /* with the default smoothing radius */
    double smooth_radius;  /* world units */
    int threads;
} bench_precompute;

/* A run that failed inside the session (a scene that did not load or
 * trace, a method whose per-vertex curvature, context, passes or images
 * failed, a precompute): listed by the reports beside the rows, and it makes
 * the session's status BENCH_STATUS_RUN_FAILED (bench_exec.h). */
typedef struct bench_failure {
    char scene[64];    /* scene name (file stem) */
    char stage[32];    /* "main", "resolution 640x360", "radius 50 px", ... */
    char setting[160]; /* the method spec; empty when the scene failed */
    char error[512];   /* the one-line message that was logged */
} bench_failure;

typedef struct bench_run {
    char id[64];   /* e.g. 20261212-2315 */
    char dir[512]; /* bench/results/<id> */
    char machine[256], renderer[256], backend[16];
    bench_row *rows;
    size_t count, cap;
    bench_precompute precompute[16];
    size_t precompute_count;
    bench_path_trace *traces;
    size_t trace_count, trace_cap;
    bench_failure *failures;
    size_t failure_count, failure_cap;
} bench_run;

bench_row *bench_add_row(bench_run *run);
/* A row as bench_add_row makes it: zeroed, the n/a fields at -1 (NaN for
 * flicker_excess). */
void bench_row_init(bench_row *r);
/* A trace with room for `frames` frames (zeroed); NULL when memory runs
 * out. bench_run_free frees them. */
bench_path_trace *bench_add_trace(bench_run *run, int frames);
/* Appends a failure (strings cut to their fields); false when out of
 * memory. bench_failures.c. */
bool bench_add_failure(bench_run *run, const char *scene, const char *stage,
                       const char *setting, const char *error);
void bench_run_free(bench_run *run);

/* Metrics. All images top row first, same size. mask: 1 = counted. */
bench_stat bench_stat_of(double *ms, int n); /* sorts ms in place */
/* The type-7 quantile p in [0,1] of v (sorted in place); NaN when n = 0. */
double bench_quantile(double *v, size_t n, double p);
bench_error bench_error_of(const float *ao, const float *ref,
                           const unsigned char *mask, size_t n);
/* Pixels holding geometry in both the raster (depth > 0) and the reference. */
unsigned char *bench_geometry_mask(const float *raster_depth,
                                   const float *ref_depth, size_t n);
/* Pixels within band_px of a depth discontinuity (a relative jump over 5 %
 * between 4-neighbours, or geometry next to background), and geometry. */
unsigned char *bench_edge_band(const float *depth, int width, int height,
                               int band_px);
void bench_count_bad(const float *ao, size_t n, size_t *nan, size_t *inf,
                     size_t *out_of_range);
/* Share of the reference's occlusion reproduced where the reference is dark
 * (AO < 0.8) away from the edge band; < 0 if no such pixels. */
double bench_contact_capture(const float *ao, const float *ref,
                             const unsigned char *geometry,
                             const unsigned char *edge, size_t n);

/* Reports (bench_report.c): results.csv, results.json (atomic writes), and
 * a Markdown table on stdout. */
bool bench_write_csv(const bench_run *run, const char *path, char *err,
                     size_t errlen);
bool bench_write_json(const bench_run *run, const char *path, char *err,
                      size_t errlen);
void bench_print_markdown(const bench_run *run, FILE *f);
/* Its path-suite section (bench_path_report.c); nothing without PATH rows. */
void bench_print_path_markdown(const bench_run *run, FILE *f);
bool bench_write_markdown(const bench_run *run, const char *path, char *err,
                          size_t errlen);
/* README's summary table (bench_summary.c): per scene, RMSE and AO time as
 * a multiple of the floor for a few settings. */
void bench_print_summary(const bench_run *run, FILE *f);
bool bench_write_summary(const bench_run *run, const char *path, char *err,
                         size_t errlen);

/* --- Added for the outputs (bench_metrics.c, bench_report.c) --------------
 * bench_add_row zeroes the new row and sets the "< 0 n/a" fields
 * (gl_timer_ms, contact_capture, scale_change, precompute_ms,
 * ref_stderr_mean) to -1; it returns NULL when memory runs out.
 * NULL mask/geometry/edge arguments count every pixel. */
/* Width of the edge band (bench_edge_band's band_px) the reports quote. */
#define BENCH_EDGE_BAND_PX 3
/* --- end of the outputs block ----------------------------------------------
 */

#endif
