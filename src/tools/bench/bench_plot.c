/* bench_plot.c - the benchmark's plots: RMSE against AO pass time per scene
 * with its Pareto front (docs/DESIGN.md section 5: a headline output), AO pass
 * fps against pixel count, and AO pass time and RMSE against the projected
 * radius.
 * It writes the data as small .dat files and one gnuplot script into
 * <run dir>/plots/ (so a plot can be restyled by hand) and runs gnuplot
 * once (terminal pngcairo). It does not compute metrics (bench_metrics.c)
 * nor draw images (bench_sheet.c).
 *
 * Every title names the GL renderer and backend: on a CPU rasteriser
 * (llvmpipe) absolute milliseconds describe only that machine. */
#include "bench_plot.h"
#include "util.h"
#include "img.h"

#include "pipeline.h"

#include <errno.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

/* About the size of a report figure; text stays readable at this size. */
#define PLOT_TERMINAL                                                          \
    "set terminal pngcairo size 900,600 font 'DejaVu Sans,10' noenhanced\n"
#define PLOT_PATH_MAX 1400

/* --- row selection --------------------------------------------------- */

static bool same(const char *a, const char *b)
{
    return strcmp(a, b) == 0;
}

static bool timed(const bench_row *r)
{
    return isfinite(r->total.median) && r->total.median > 0.0;
}

/* A point type per method family, so families read apart in grey too; the
 * screen-space baselines, one family in the library's table, get one each. */
static int family_point_type(const char *method)
{
    cao_method m = cao_method_from_name(method);
    const cao_method_info *mi = cao_method_info_of(m);
    if (mi && mi->family == CAO_FAMILY_CURVATURE)
        return 7; /* filled circle */
    switch (m) {
    case CAO_METHOD_HBAO: return 5;   /* filled square */
    case CAO_METHOD_CRYTEK: return 9; /* filled triangle */
    case CAO_METHOD_GTAO: return 13;  /* filled diamond */
    default: return 11;
    }
}

/* What groups rows into one series. */
typedef const char *(*row_key)(const bench_row *r);
static const char *key_method(const bench_row *r)
{
    return r->method;
}
static const char *key_label(const bench_row *r)
{
    return r->label[0] ? r->label : r->setting;
}

/* Data-file strings are double-quoted; a double quote inside would end them. */
static void dat_string(FILE *f, const char *s)
{
    fputc('"', f);
    for (; *s; s++)
        fputc(*s == '"' ? '\'' : *s, f);
    fputc('"', f);
}

static void gp_title(FILE *f, const bench_run *run, const char *what)
{
    fputs("set title ", f);
    bench_gp_string(f, what);
    fputs(".\"\\n\".", f);
    char line[400];
    snprintf(line, sizeof line, "GL renderer: %s (%s)", run->renderer,
             run->backend);
    bench_gp_string(f, line);
    if (strstr(run->renderer, "llvmpipe") || strstr(run->renderer, "softpipe"))
        fputs(".\"\\n\".'CPU rasteriser: absolute ms hold for this machine "
              "only; compare ratios'",
              f);
    fputc('\n', f);
}

static bool path_in(char *out, size_t n, const char *dir, const char *name)
{
    int len = snprintf(out, n, "%s/%s", dir, name);
    return len > 0 && (size_t)len < n;
}

/* --- error against time ---------------------------------------------- */

static bool error_point(const bench_row *r, const char *scene)
{
    return r->kind == BENCH_KIND_MAIN && same(r->scene, scene) && timed(r) &&
           r->all.pixels > 0 && isfinite(r->all.rmse);
}

static int compare_by_time(const void *a, const void *b)
{
    const bench_row *x = *(const bench_row *const *)a;
    const bench_row *y = *(const bench_row *const *)b;
    return (x->total.median > y->total.median) -
           (x->total.median < y->total.median);
}

/* The least RMSE reachable within each time budget: a staircase through the
 * rows no faster row beats, carried on to the slowest row. */
static bool write_pareto(const bench_run *run, const char *scene,
                         const char *path)
{
    const bench_row **pts = malloc((run->count ? run->count : 1) * sizeof *pts);
    FILE *f = pts ? fopen(path, "w") : NULL;
    if (!f) {
        free(pts);
        return false;
    }
    size_t m = 0;
    for (size_t i = 0; i < run->count; i++)
        if (error_point(&run->rows[i], scene))
            pts[m++] = &run->rows[i];
    qsort(pts, m, sizeof *pts, compare_by_time);
    double best = INFINITY;
    for (size_t i = 0; i < m; i++)
        if (pts[i]->all.rmse < best) {
            best = pts[i]->all.rmse;
            fprintf(f, "%.9g %.9g\n", pts[i]->total.median, best);
        }
    if (m > 0)
        fprintf(f, "%.9g %.9g\n", pts[m - 1]->total.median, best);
    bool ok = !ferror(f);
    ok = fclose(f) == 0 && ok;
    free(pts);
    return ok;
}

/* No row before i that keep() selects has row i's key. */
static bool first_of_key(const bench_run *run, size_t i, row_key key,
                         bool (*keep)(const bench_row *, const char *),
                         const char *scene)
{
    for (size_t j = 0; j < i; j++)
        if (keep(&run->rows[j], scene) &&
            same(key(&run->rows[j]), key(&run->rows[i])))
            return false;
    return true;
}

/* Labels alternate above and below their points in order of RMSE, so that
 * settings of similar error (which crowd the same height) do not print over
 * each other: true when row r's label goes below. */
static bool label_below(const bench_run *run, const char *scene,
                        const bench_row *r)
{
    size_t rank = 0;
    for (size_t j = 0; j < run->count; j++) {
        const bench_row *o = &run->rows[j];
        if (error_point(o, scene) && (o->all.rmse < r->all.rmse ||
                                      (o->all.rmse == r->all.rmse && o < r)))
            rank++;
    }
    return rank % 2 == 1;
}

/* One plot element: the labels in column col of data block `block`, offset
 * vertically by dy characters, in the block's colour. */
static void gp_labels(FILE *gp, const char *path, int block, int col,
                      const char *dy)
{
    bench_gp_string(gp, path);
    fprintf(gp,
            " index %d using 1:2:%d with labels offset char 0.7,%s left "
            "font ',8' tc lt %d notitle, \\\n  ",
            block, col, dy, block + 1);
}

/* One data block per method: time, RMSE, label above, label below (one of
 * the two empty). */
static bool write_error_points(const bench_run *run, const char *scene,
                               const char *path, FILE *gp, const char *pareto)
{
    FILE *f = fopen(path, "w");
    if (!f)
        return false;
    int block = 0;
    fputs("plot ", gp);
    for (size_t i = 0; i < run->count; i++) {
        const bench_row *r = &run->rows[i];
        if (!error_point(r, scene) ||
            !first_of_key(run, i, key_method, error_point, scene))
            continue;
        fprintf(f, "# %s\n", r->method);
        for (size_t j = i; j < run->count; j++) {
            const bench_row *s = &run->rows[j];
            if (error_point(s, scene) && same(s->method, r->method)) {
                bool below = label_below(run, scene, s);
                fprintf(f, "%.9g %.9g ", s->total.median, s->all.rmse);
                dat_string(f, below ? "" : key_label(s));
                fputc(' ', f);
                dat_string(f, below ? key_label(s) : "");
                fputc('\n', f);
            }
        }
        fputs("\n\n", f);
        bench_gp_string(gp, path);
        fprintf(gp, " index %d using 1:2 with points pt %d ps 1.6 lc %d title ",
                block, family_point_type(r->method), block + 1);
        bench_gp_string(gp, r->method);
        fputs(", \\\n  ", gp);
        gp_labels(gp, path, block, 3, "0.5");  /* above */
        gp_labels(gp, path, block, 4, "-0.6"); /* below */
        block++;
    }
    bench_gp_string(gp, pareto);
    /* the front: the least RMSE reachable within each time */
    fputs(" using 1:2 with steps lw 1.5 dt 2 lc 'black' title 'Pareto front'\n",
          gp);
    bool ok = !ferror(f);
    ok = fclose(f) == 0 && ok;
    return ok;
}

static bool plot_error_vs_time(const bench_run *run, const char *scene,
                               const char *plots, const char *out_dir, FILE *gp)
{
    char stem[80], name[160], dat[PLOT_PATH_MAX], pareto[PLOT_PATH_MAX],
        png[PLOT_PATH_MAX];
    bench_file_stem(scene, stem, sizeof stem);
    snprintf(name, sizeof name, "error_vs_time_%s.dat", stem);
    bool ok = path_in(dat, sizeof dat, plots, name);
    snprintf(name, sizeof name, "error_vs_time_%s_pareto.dat", stem);
    ok = ok && path_in(pareto, sizeof pareto, plots, name);
    snprintf(name, sizeof name, "error_vs_time_%s.png", stem);
    ok = ok && path_in(png, sizeof png, out_dir, name);
    if (!ok || !write_pareto(run, scene, pareto))
        return false;
    char what[200];
    snprintf(what, sizeof what, "RMSE against AO time (passes + blur) - %s",
             scene);
    fputs("reset\nset output ", gp);
    bench_gp_string(gp, png);
    fputc('\n', gp);
    gp_title(gp, run, what);
    fputs(
        "set logscale x\nset grid\nset key outside right top box\n"
        "set xlabel 'AO time incl. blur, ms (median over frames, log scale)'\n"
        "set ylabel 'RMSE against the ray-traced reference (geometry pixels)'\n"
        "set yrange [0:*]\nset autoscale xfix\n"
        /* the range is tight, often less than a decade: 2s and 5s too */
        "set xtics add (0.2, 0.5, 2, 5, 20, 50, 200, 500, 2000, 5000)\n"
        "set offsets graph 0.05, graph 0.25, graph 0.05, 0\n",
        gp);
    return write_error_points(run, scene, dat, gp, pareto);
}

/* --- time-only series (resolution, radius) --------------------------- */

typedef struct series_spec {
    bench_kind kind; /* the rows that define the series */
    const char *scene;
    int width, height; /* MAIN rows join only at this size; 0 = any */
    double (*x)(const bench_row *r);
    double (*y)(const bench_row *r);
} series_spec;

static double x_pixels(const bench_row *r)
{
    return (double)r->width * (double)r->height;
}
static double x_radius(const bench_row *r)
{
    return r->radius_px;
}
static double y_fps(const bench_row *r)
{
    return 1000.0 / r->total.median;
}
static double y_ms(const bench_row *r)
{
    return r->total.median;
}
static double y_rmse(const bench_row *r)
{
    return r->all.pixels ? r->all.rmse : NAN; /* NaN: no error measured */
}

static const series_spec *g_spec; /* for the keep() callback of first_of_key */

static bool in_series(const bench_row *r, const char *scene)
{
    const series_spec *s = g_spec;
    if (!same(r->scene, scene) || !timed(r) || !isfinite(s->x(r)) ||
        !isfinite(s->y(r)))
        return false;
    if (r->kind == s->kind)
        return true;
    return r->kind == BENCH_KIND_MAIN &&
           (s->width == 0 || (r->width == s->width && r->height == s->height));
}

static bool defines_series(const bench_row *r, const char *scene)
{
    return r->kind == g_spec->kind && in_series(r, scene);
}

typedef struct xy {
    double x, y;
} xy;

static int compare_x(const void *a, const void *b)
{
    const xy *p = a, *q = b;
    return (p->x > q->x) - (p->x < q->x);
}

/* One block per label among the defining rows, sorted along x. */
static bool write_series(const bench_run *run, const series_spec *spec,
                         const char *path, FILE *gp)
{
    g_spec = spec;
    FILE *f = fopen(path, "w");
    xy *pts = malloc((run->count ? run->count : 1) * sizeof *pts);
    if (!f || !pts) {
        if (f)
            fclose(f);
        free(pts);
        return false;
    }
    int block = 0;
    fputs("plot ", gp);
    for (size_t i = 0; i < run->count; i++) {
        const bench_row *r = &run->rows[i];
        if (!defines_series(r, spec->scene) ||
            !first_of_key(run, i, key_label, defines_series, spec->scene))
            continue;
        size_t m = 0;
        for (size_t j = 0; j < run->count; j++) {
            const bench_row *s = &run->rows[j];
            if (in_series(s, spec->scene) && same(key_label(s), key_label(r)))
                pts[m++] = (xy){spec->x(s), spec->y(s)};
        }
        qsort(pts, m, sizeof *pts, compare_x);
        fprintf(f, "# %s\n", key_label(r));
        for (size_t k = 0; k < m; k++)
            fprintf(f, "%.9g %.9g\n", pts[k].x, pts[k].y);
        fputs("\n\n", f);
        fputs(block ? ", \\\n  " : "", gp);
        bench_gp_string(gp, path);
        fprintf(gp,
                " index %d using 1:2 with linespoints pt %d ps 1.3 lw 1.5 "
                "lc %d title ",
                block, family_point_type(r->method), block + 1);
        bench_gp_string(gp, key_label(r));
        block++;
    }
    fputc('\n', gp);
    free(pts);
    bool ok = !ferror(f);
    ok = fclose(f) == 0 && ok;
    return ok;
}

static const bench_row *first_of_kind(const bench_run *run, bench_kind kind)
{
    for (size_t i = 0; i < run->count; i++)
        if (run->rows[i].kind == kind && timed(&run->rows[i]))
            return &run->rows[i];
    return NULL;
}

static bool plot_fps_vs_pixels(const bench_run *run, const char *plots,
                               const char *out_dir, FILE *gp)
{
    const bench_row *first = first_of_kind(run, BENCH_KIND_RESOLUTION);
    if (!first)
        return true;
    char dat[PLOT_PATH_MAX], png[PLOT_PATH_MAX], what[200];
    if (!path_in(dat, sizeof dat, plots, "fps_vs_pixels.dat") ||
        !path_in(png, sizeof png, out_dir, "fps_vs_pixels.png"))
        return false;
    snprintf(what, sizeof what, "AO pass frame rate against pixel count - %s",
             first->scene);
    fputs("reset\nset output ", gp);
    bench_gp_string(gp, png);
    fputc('\n', gp);
    gp_title(gp, run, what);
    fputs("set logscale xy\nset grid\nset key outside right top\n"
          "set format x '%.0s%c'\n"
          "set xlabel 'pixels (width x height, log scale)'\n"
          "set ylabel 'AO fps = 1000 / AO ms incl. blur (log scale)'\n",
          gp);
    series_spec spec = {
        BENCH_KIND_RESOLUTION, first->scene, 0, 0, x_pixels, y_fps};
    return write_series(run, &spec, dat, gp);
}

/* The radius rows: AO time (time_vs_radius) or RMSE against the reference
   traced at each radius (error_vs_radius), over a log-scale radius (the
   sweep's radii are spread by factors, 10 to 500 px). */
typedef struct radius_plot {
    const char *stem, *what, *ylabel;
    double (*y)(const bench_row *r);
    bool log_x;
} radius_plot;

static const radius_plot k_time_vs_radius = {
    "time_vs_radius", "AO pass time against radius",
    "AO time incl. blur, ms (median over frames)", y_ms, true};
static const radius_plot k_error_vs_radius = {
    "error_vs_radius", "RMSE against radius",
    "RMSE against the reference traced at that radius", y_rmse, true};

static bool plot_radius(const bench_run *run, const radius_plot *rp,
                        const char *plots, const char *out_dir, FILE *gp)
{
    const bench_row *first = first_of_kind(run, BENCH_KIND_RADIUS);
    if (!first || !isfinite(rp->y(first)))
        return true;
    char dat[PLOT_PATH_MAX], png[PLOT_PATH_MAX], what[200], name[64];
    snprintf(name, sizeof name, "%s.dat", rp->stem);
    bool ok = path_in(dat, sizeof dat, plots, name);
    snprintf(name, sizeof name, "%s.png", rp->stem);
    if (!ok || !path_in(png, sizeof png, out_dir, name))
        return false;
    snprintf(what, sizeof what, "%s - %s (%d x %d)", rp->what, first->scene,
             first->width, first->height);
    fputs("reset\nset output ", gp);
    bench_gp_string(gp, png);
    fputc('\n', gp);
    gp_title(gp, run, what);
    /* The sweep's radii are 10 to 500 px: a margin on either side. */
    fputs("set grid\nset key outside right top\nset yrange [0:*]\n"
          "set xrange [6:800]\n",
          gp);
    fputs(rp->log_x ? "set logscale x\nset xtics add (10, 20, 50, 100, 200, "
                      "500)\nset xlabel 'AO radius projected at the median "
                      "depth, px (log scale)'\n"
                    : "set xlabel 'AO radius projected at the median depth, "
                      "px'\n",
          gp);
    fprintf(gp, "set ylabel '%s'\n", rp->ylabel);
    series_spec spec = {BENCH_KIND_RADIUS, first->scene, first->width,
                        first->height,     x_radius,     rp->y};
    return write_series(run, &spec, dat, gp);
}

/* --- entry point ------------------------------------------------------ */

static bool main_scene_seen_before(const bench_run *run, size_t i)
{
    for (size_t j = 0; j < i; j++)
        if (run->rows[j].kind == BENCH_KIND_MAIN &&
            same(run->rows[j].scene, run->rows[i].scene))
            return true;
    return false;
}

static bool has_error_points(const bench_run *run, const char *scene)
{
    for (size_t i = 0; i < run->count; i++)
        if (error_point(&run->rows[i], scene))
            return true;
    return false;
}

static bool write_script(const bench_run *run, const char *plots,
                         const char *out_dir, FILE *gp)
{
    fputs("# Written by curvao bench (bench_plot.c); run with gnuplot.\n", gp);
    fputs(PLOT_TERMINAL, gp);
    /* Dark2-like colours without its yellow, readable as text on white. */
    fputs("set linetype 1 lc rgb '#1b9e77'\nset linetype 2 lc rgb '#d95f02'\n"
          "set linetype 3 lc rgb '#7570b3'\nset linetype 4 lc rgb '#e7298a'\n"
          "set linetype 5 lc rgb '#66a61e'\nset linetype 6 lc rgb '#a6761d'\n"
          "set linetype 7 lc rgb '#1f78b4'\nset linetype 8 lc rgb '#555555'\n"
          "set linetype cycle 8\n",
          gp);
    bool ok = true;
    for (size_t i = 0; ok && i < run->count; i++) {
        const bench_row *r = &run->rows[i];
        if (r->kind == BENCH_KIND_MAIN && !main_scene_seen_before(run, i) &&
            has_error_points(run, r->scene))
            ok = plot_error_vs_time(run, r->scene, plots, out_dir, gp);
    }
    ok = ok && plot_fps_vs_pixels(run, plots, out_dir, gp);
    ok = ok && plot_radius(run, &k_time_vs_radius, plots, out_dir, gp);
    ok = ok && plot_radius(run, &k_error_vs_radius, plots, out_dir, gp);
    fputs("set output\n", gp);
    return ok && !ferror(gp);
}

bool bench_plot_all(const bench_run *run, const char *out_dir, char *err,
                    size_t n)
{
    if (!bench_gnuplot_available(err, n))
        return false;
    char plots[PLOT_PATH_MAX], script[PLOT_PATH_MAX], log[PLOT_PATH_MAX];
    if (!path_in(plots, sizeof plots, run->dir, "plots") ||
        !path_in(script, sizeof script, plots, "plots.gp") ||
        !path_in(log, sizeof log, plots, "gnuplot.log")) {
        util_set_error(err, n, "%s: path too long", run->dir);
        return false;
    }
    if (!util_make_dirs(plots, err, n) || !util_make_dirs(out_dir, err, n))
        return false;
    FILE *gp = fopen(script, "w");
    if (!gp) {
        util_set_error(err, n, "%s: cannot create", script);
        return false;
    }
    bool ok = write_script(run, plots, out_dir, gp);
    ok = fclose(gp) == 0 && ok;
    if (!ok) {
        util_set_error(err, n, "%s: cannot write the plot data: %s", plots,
                       strerror(errno));
        return false;
    }
    return bench_gnuplot_run(script, log, err, n);
}
