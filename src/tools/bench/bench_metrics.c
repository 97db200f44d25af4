/* bench_metrics.c - the benchmark's numbers from images and timings: the
 * row array, median/quartiles of timings, error statistics against the
 * reference, the geometry mask, the edge band around depth discontinuities,
 * counts of non-finite and out-of-range AO, and the contact-occlusion
 * capture. It does not measure (src/cli/cmd_bench.c) nor write anything
 * (bench_report.c, bench_plot.c, bench_sheet.c).
 *
 * Quantiles (quartiles, p95) interpolate linearly between order statistics
 * at rank p * (n - 1) (Hyndman-Fan type 7, the default of R and NumPy).
 * The edge band dilates with a square (Chebyshev distance): a pixel is in
 * the band when some discontinuity pixel lies within band_px along both
 * axes. The square is separable, so dilation costs O(pixels) for any band. */
#include "bench.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

/* A depth step larger than this share of the nearer depth is a
 * discontinuity (docs/DESIGN.md section 5: where screen-space halos live).
 * Smooth surfaces at grazing angles change depth per pixel by less than this at
 * bench resolutions. */
#define BENCH_EDGE_REL_JUMP 0.05
/* The reference is "dark" (it has contact occlusion to reproduce) below this.
 */
#define BENCH_CONTACT_DARK 0.8f
/* AO computed in fp32 as 1 - x can leave [0,1] by rounding; only larger
 * excursions are counted as out of range. */
#define BENCH_RANGE_TOL 1e-4f

bench_row *bench_add_row(bench_run *run)
{
    if (run->count == run->cap) {
        size_t cap = run->cap ? run->cap * 2 : 16;
        bench_row *rows = realloc(run->rows, cap * sizeof *rows);
        if (!rows)
            return NULL;
        run->rows = rows;
        run->cap = cap;
    }
    bench_row *r = &run->rows[run->count++];
    bench_row_init(r);
    return r;
}

void bench_row_init(bench_row *r)
{
    memset(r, 0, sizeof *r);
    /* "Not measured" is < 0 for these; 0 would read as a real value. */
    r->gl_timer_ms = -1.0;
    r->contact_capture = -1.0;
    r->tile_share = -1.0;
    r->scale_change = -1.0;
    r->scale_change_mean = -1.0;
    r->precompute_ms = -1.0;
    r->ref_stderr_mean = -1.0;
    r->frame_p95 = r->frame_p99 = r->fps_low1 = r->ao_p99 = -1.0;
    r->flicker = r->flicker_ref = -1.0;
    r->flicker_excess = NAN; /* may be negative: NaN is n/a */
    r->ref_noise_rms = r->still_noise_mean = r->still_noise_p95 = -1.0;
}

bench_path_trace *bench_add_trace(bench_run *run, int frames)
{
    if (frames <= 0)
        return NULL;
    if (run->trace_count == run->trace_cap) {
        size_t cap = run->trace_cap ? run->trace_cap * 2 : 16;
        bench_path_trace *t = realloc(run->traces, cap * sizeof *t);
        if (!t)
            return NULL;
        run->traces = t;
        run->trace_cap = cap;
    }
    bench_path_trace *t = &run->traces[run->trace_count];
    memset(t, 0, sizeof *t);
    size_t n = (size_t)frames;
    t->t_s = calloc(n, sizeof *t->t_s);
    t->frame_ms = calloc(n, sizeof *t->frame_ms);
    t->ao_ms = calloc(n, sizeof *t->ao_ms);
    if (!t->t_s || !t->frame_ms || !t->ao_ms) {
        free(t->t_s);
        free(t->frame_ms);
        free(t->ao_ms);
        return NULL;
    }
    t->frames = frames;
    run->trace_count++;
    return t;
}

void bench_run_free(bench_run *run)
{
    free(run->rows);
    run->rows = NULL;
    run->count = run->cap = 0;
    for (size_t i = 0; i < run->trace_count; i++) {
        free(run->traces[i].t_s);
        free(run->traces[i].frame_ms);
        free(run->traces[i].ao_ms);
    }
    free(run->traces);
    run->traces = NULL;
    run->trace_count = run->trace_cap = 0;
    free(run->failures);
    run->failures = NULL;
    run->failure_count = run->failure_cap = 0;
}

/* Total order with NaN after everything, so qsort stays well defined on
 * broken images. */
static int compare_doubles(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    if (isnan(x) || isnan(y))
        return isnan(x) - isnan(y);
    return (x > y) - (x < y);
}

/* Type-7 quantile of sorted v[0..n-1], n > 0. */
static double quantile_sorted(const double *v, size_t n, double p)
{
    double h = p * (double)(n - 1);
    size_t lo = (size_t)floor(h);
    if (lo + 1 >= n)
        return v[n - 1];
    double t = h - (double)lo;
    return v[lo] + t * (v[lo + 1] - v[lo]);
}

double bench_quantile(double *v, size_t n, double p)
{
    if (n == 0)
        return NAN;
    qsort(v, n, sizeof *v, compare_doubles);
    return quantile_sorted(v, n, p);
}

bench_stat bench_stat_of(double *ms, int n)
{
    bench_stat s = {NAN, NAN, NAN, n > 0 ? n : 0};
    if (n <= 0)
        return s;
    qsort(ms, (size_t)n, sizeof *ms, compare_doubles);
    s.median = quantile_sorted(ms, (size_t)n, 0.5);
    s.q1 = quantile_sorted(ms, (size_t)n, 0.25);
    s.q3 = quantile_sorted(ms, (size_t)n, 0.75);
    return s;
}

bench_error bench_error_of(const float *ao, const float *ref,
                           const unsigned char *mask, size_t n)
{
    bench_error e = {NAN, NAN, NAN, NAN, NAN, 0};
    double *abs_err = malloc((n ? n : 1) * sizeof *abs_err);
    if (!abs_err)
        return e;
    double sum_abs = 0.0, sum_sq = 0.0, sum = 0.0;
    size_t m = 0;
    for (size_t i = 0; i < n; i++) {
        if (mask && !mask[i])
            continue;
        double d = (double)ao[i] - (double)ref[i];
        sum += d;
        sum_abs += fabs(d);
        sum_sq += d * d;
        abs_err[m++] = fabs(d);
    }
    if (m > 0) {
        e.mae = sum_abs / (double)m;
        e.rmse = sqrt(sum_sq / (double)m);
        e.bias = sum / (double)m;
        qsort(abs_err, m, sizeof *abs_err, compare_doubles);
        e.p95 = quantile_sorted(abs_err, m, 0.95);
        e.max = abs_err[m - 1];
    }
    e.pixels = m;
    free(abs_err);
    return e;
}

static bool is_geometry(float depth)
{
    return depth > 0.0f && isfinite(depth);
}

unsigned char *bench_geometry_mask(const float *raster_depth,
                                   const float *ref_depth, size_t n)
{
    unsigned char *mask = malloc(n ? n : 1);
    if (!mask)
        return NULL;
    for (size_t i = 0; i < n; i++)
        mask[i] = (unsigned char)(is_geometry(raster_depth[i]) &&
                                  (!ref_depth || is_geometry(ref_depth[i])));
    return mask;
}

/* Depth a and b (both geometry) differ by more than the relative jump. */
static bool depth_jump(float a, float b)
{
    double lo = a < b ? a : b;
    return fabs((double)a - (double)b) > BENCH_EDGE_REL_JUMP * lo;
}

static bool neighbour_breaks(const float *depth, float here, int x, int y,
                             int width, int height)
{
    if (x < 0 || y < 0 || x >= width || y >= height)
        return false; /* the image border is not an edge of the scene */
    float there = depth[(size_t)y * (size_t)width + (size_t)x];
    return !is_geometry(there) || depth_jump(here, there);
}

/* Geometry pixels with a 4-neighbour across a discontinuity: both sides of
 * a depth step, the geometry side of a silhouette against background. */
static void mark_discontinuities(const float *depth, int width, int height,
                                 unsigned char *seed)
{
    for (int y = 0; y < height; y++)
        for (int x = 0; x < width; x++) {
            size_t i = (size_t)y * (size_t)width + (size_t)x;
            float d = depth[i];
            seed[i] = (unsigned char)(is_geometry(d) &&
                                      (neighbour_breaks(depth, d, x - 1, y,
                                                        width, height) ||
                                       neighbour_breaks(depth, d, x + 1, y,
                                                        width, height) ||
                                       neighbour_breaks(depth, d, x, y - 1,
                                                        width, height) ||
                                       neighbour_breaks(depth, d, x, y + 1,
                                                        width, height)));
        }
}

/* 1-D dilation of count samples at stride: out = 1 where a set input lies
 * within radius. Two scans track the distance to the nearest set sample on
 * each side. */
static void dilate_line(const unsigned char *in, unsigned char *out,
                        size_t count, size_t stride, int radius)
{
    long last = -1 - (long)radius;
    for (size_t k = 0; k < count; k++) {
        if (in[k * stride])
            last = (long)k;
        out[k * stride] = (unsigned char)((long)k - last <= radius);
    }
    long next = (long)count + radius + 1;
    for (size_t k = count; k-- > 0;) {
        if (in[k * stride])
            next = (long)k;
        if (next - (long)k <= radius)
            out[k * stride] = 1;
    }
}

unsigned char *bench_edge_band(const float *depth, int width, int height,
                               int band_px)
{
    if (width <= 0 || height <= 0)
        return NULL;
    size_t n = (size_t)width * (size_t)height;
    unsigned char *band = malloc(n), *tmp = malloc(n);
    if (!band || !tmp) {
        free(band);
        free(tmp);
        return NULL;
    }
    int r = band_px > 0 ? band_px : 0;
    mark_discontinuities(depth, width, height, band);
    for (int y = 0; y < height; y++) {
        size_t row = (size_t)y * (size_t)width;
        dilate_line(band + row, tmp + row, (size_t)width, 1, r);
    }
    for (int x = 0; x < width; x++)
        dilate_line(tmp + x, band + x, (size_t)height, (size_t)width, r);
    for (size_t i = 0; i < n; i++)
        band[i] = (unsigned char)(band[i] && is_geometry(depth[i]));
    free(tmp);
    return band;
}

void bench_count_bad(const float *ao, size_t n, size_t *nan, size_t *inf,
                     size_t *out_of_range)
{
    size_t c_nan = 0, c_inf = 0, c_out = 0;
    for (size_t i = 0; i < n; i++) {
        float v = ao[i];
        if (isnan(v))
            c_nan++;
        else if (isinf(v))
            c_inf++;
        else if (v < -BENCH_RANGE_TOL || v > 1.0f + BENCH_RANGE_TOL)
            c_out++;
    }
    if (nan)
        *nan = c_nan;
    if (inf)
        *inf = c_inf;
    if (out_of_range)
        *out_of_range = c_out;
}

double bench_contact_capture(const float *ao, const float *ref,
                             const unsigned char *geometry,
                             const unsigned char *edge, size_t n)
{
    double got = 0.0, wanted = 0.0;
    size_t pixels = 0;
    for (size_t i = 0; i < n; i++) {
        if ((geometry && !geometry[i]) || (edge && edge[i]) ||
            !(ref[i] < BENCH_CONTACT_DARK))
            continue;
        got += 1.0 - (double)ao[i];
        wanted += 1.0 - (double)ref[i];
        pixels++;
    }
    if (pixels == 0)
        return -1.0;
    return got / wanted;
}
