/* bench_report_md.c - results.md, the benchmark's Markdown summary: per
 * scene a table of the MAIN rows, then the resolution, radius and stability
 * tables, the precompute table, the path suite's tables
 * (bench_path_report.c) and the runs that failed (bench_failures.c).
 * bench_report.c writes it atomically beside the CSV and JSON. */
#include "bench_internal.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

/* A number for a table cell; "–" when not measured. */
static const char *fmt_num(char *buf, size_t n, const char *fmt, double v)
{
    if (!isfinite(v))
        snprintf(buf, n, "–");
    else
        snprintf(buf, n, fmt, v);
    return buf;
}

static const char *fmt_na_neg(char *buf, size_t n, const char *fmt, double v)
{
    return fmt_num(buf, n, fmt, v < 0.0 ? NAN : v);
}

static const char *row_name(const bench_row *r)
{
    return r->setting[0] ? r->setting : r->method;
}

/* Markdown table cells must not hold a bare '|'. */
static void md_text(FILE *f, const char *s)
{
    for (; *s; s++) {
        if (*s == '|')
            fputc('\\', f);
        fputc(*s, f);
    }
}

bool bench_scene_seen_before(const bench_run *run, size_t i, bench_kind kind)
{
    for (size_t j = 0; j < i; j++)
        if (run->rows[j].kind == kind &&
            strcmp(run->rows[j].scene, run->rows[i].scene) == 0)
            return true;
    return false;
}

/* An error statistic, n/a when its pixel set was empty (e.g. the floor
 * pass, which has no error). */
static double err_or_na(const bench_error *e, double v)
{
    return e->pixels ? v : NAN;
}

static void md_main_row(FILE *f, const bench_row *r)
{
    char a[32], q1[32], q3[32], blur[32], ratio[32], fps[32], rmse[32], mae[32],
        bias[32], p95[32], ermse[32], contact[32], share[32];
    fputs("| `", f);
    md_text(f, row_name(r));
    fprintf(
        f,
        "` | %s [%s–%s] | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s |\n",
        fmt_num(a, sizeof a, "%.3g", r->total.median),
        fmt_num(q1, sizeof q1, "%.3g", r->total.q1),
        fmt_num(q3, sizeof q3, "%.3g", r->total.q3),
        r->blur.samples ? fmt_num(blur, sizeof blur, "%.3g", r->blur.median)
                        : "–",
        fmt_num(ratio, sizeof ratio, "%.2f", r->ratio_to_floor),
        fmt_num(fps, sizeof fps, "%.1f", r->fps_frame),
        fmt_num(rmse, sizeof rmse, "%.4f", err_or_na(&r->all, r->all.rmse)),
        fmt_num(mae, sizeof mae, "%.4f", err_or_na(&r->all, r->all.mae)),
        fmt_num(bias, sizeof bias, "%+.4f", err_or_na(&r->all, r->all.bias)),
        fmt_num(p95, sizeof p95, "%.4f", err_or_na(&r->all, r->all.p95)),
        fmt_num(ermse, sizeof ermse, "%.4f", err_or_na(&r->edge, r->edge.rmse)),
        fmt_na_neg(contact, sizeof contact, "%.2f", r->contact_capture),
        fmt_na_neg(share, sizeof share, "%.2f", r->tile_share));
}

static void md_main_tables(const bench_run *run, FILE *f)
{
    for (size_t i = 0; i < run->count; i++) {
        const bench_row *first = &run->rows[i];
        if (first->kind != BENCH_KIND_MAIN ||
            bench_scene_seen_before(run, i, BENCH_KIND_MAIN))
            continue;
        char floor_ms[32], rad[32];
        fprintf(f, "\n## %s (%d x %d, R = %g, %s px at the median depth)\n\n",
                first->scene, first->width, first->height, first->radius_world,
                fmt_num(rad, sizeof rad, "%.1f", first->radius_px));
        fprintf(f,
                "Floor pass (reads the G-buffer, writes one value): "
                "%s ms median. Error over geometry pixels against the "
                "ray-traced reference; edge = within %d px of a depth "
                "discontinuity.\n\n",
                fmt_num(floor_ms, sizeof floor_ms, "%.3g", first->floor.median),
                BENCH_EDGE_BAND_PX);
        fputs("| method / setting | AO ms median [IQR] | of it blur | pass x "
              "floor "
              "| frame fps | RMSE | MAE | bias | p95 abs | edge RMSE "
              "| contact capture | tiles run |\n"
              "|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n",
              f);
        for (size_t j = i; j < run->count; j++)
            if (run->rows[j].kind == BENCH_KIND_MAIN &&
                strcmp(run->rows[j].scene, first->scene) == 0)
                md_main_row(f, &run->rows[j]);
    }
}

static bool has_kind(const bench_run *run, bench_kind kind)
{
    for (size_t i = 0; i < run->count; i++)
        if (run->rows[i].kind == kind)
            return true;
    return false;
}

/* Rows of the sweeps: one line each; the radius sweep's with their error
   against the reference traced at each radius. */
static void md_timing_table(const bench_run *run, FILE *f, bench_kind kind,
                            const char *title)
{
    if (!has_kind(run, kind))
        return;
    bool errors = kind == BENCH_KIND_RADIUS;
    fprintf(f, "\n## %s\n\n", title);
    if (errors)
        fputs("Each radius at the sweep's size against a reference traced "
              "at that radius; error over geometry pixels, edge = within 3 px "
              "of a depth discontinuity.\n\n",
              f);
    fputs("| scene | method / setting | size | R px | AO ms median [IQR] "
          "| x floor | AO pass fps |",
          f);
    fputs(errors ? " RMSE | edge RMSE |\n"
                   "|---|---|---:|---:|---:|---:|---:|---:|---:|\n"
                 : "\n|---|---|---:|---:|---:|---:|---:|\n",
          f);
    for (size_t i = 0; i < run->count; i++) {
        const bench_row *r = &run->rows[i];
        if (r->kind != kind)
            continue;
        char rad[32], a[32], q1[32], q3[32], ratio[32], fps[32];
        fprintf(f, "| %s | `", r->scene);
        md_text(f, row_name(r));
        fprintf(
            f, "` | %dx%d | %s | %s [%s–%s] | %s | %s |", r->width, r->height,
            fmt_num(rad, sizeof rad, "%.1f", r->radius_px),
            fmt_num(a, sizeof a, "%.3g", r->total.median),
            fmt_num(q1, sizeof q1, "%.3g", r->total.q1),
            fmt_num(q3, sizeof q3, "%.3g", r->total.q3),
            fmt_num(ratio, sizeof ratio, "%.2f", r->ratio_to_floor),
            fmt_num(fps, sizeof fps, "%.1f",
                    r->total.median > 0.0 ? 1000.0 / r->total.median : NAN));
        if (errors) {
            char rmse[32], ermse[32];
            fprintf(f, " %s | %s |",
                    fmt_num(rmse, sizeof rmse, "%.4f",
                            err_or_na(&r->all, r->all.rmse)),
                    fmt_num(ermse, sizeof ermse, "%.4f",
                            err_or_na(&r->edge, r->edge.rmse)));
        }
        fputc('\n', f);
    }
}

static void md_stiff_table(const bench_run *run, FILE *f)
{
    if (!has_kind(run, BENCH_KIND_STIFF))
        return;
    fputs("\n## Stability on stiff scenes\n\n"
          "Counts over all pixels; errors over geometry pixels against the "
          "reference; change under scaling = |AO(scaled scene) - "
          "AO(scene)| over pixels with geometry in both (R32F output; the "
          "blurs of hbao and crytek go through R16F, one step near 1 being "
          "4.9e-4).\n\n"
          "| scene | method / setting | NaN / Inf | out of [0,1] "
          "| max abs error | mean abs error | bias | change under scaling: max "
          "| mean |\n"
          "|---|---|---:|---:|---:|---:|---:|---:|---:|\n",
          f);
    for (size_t i = 0; i < run->count; i++) {
        const bench_row *r = &run->rows[i];
        if (r->kind != BENCH_KIND_STIFF)
            continue;
        char p95[32], mae[32], bias[32], scale[32], scale_mean[32];
        fprintf(f, "| %s | `", r->scene);
        md_text(f, row_name(r));
        fprintf(
            f, "` | %zu / %zu | %zu | %s | %s | %s | %s | %s |\n", r->nan_count,
            r->inf_count, r->out_of_range,
            fmt_num(p95, sizeof p95, "%.4f", err_or_na(&r->all, r->all.max)),
            fmt_num(mae, sizeof mae, "%.4f", err_or_na(&r->all, r->all.mae)),
            fmt_num(bias, sizeof bias, "%+.4f",
                    err_or_na(&r->all, r->all.bias)),
            fmt_na_neg(scale, sizeof scale, "%.2e", r->scale_change),
            fmt_na_neg(scale_mean, sizeof scale_mean, "%.2e",
                       r->scale_change_mean));
    }
}

static void md_precompute_table(const bench_run *run, FILE *f)
{
    if (!run->precompute_count)
        return;
    fputs("\n## Per-vertex curvature precompute (the paper's path)\n\n"
          "Rusinkiewicz 2004 on the scene's whole triangle list; the paper "
          "quotes 2.3 s for its Monkey on a Core2 Duo 2.66 GHz.\n\n"
          "| scene | triangles | vertices | mesh load s | curvature s "
          "| smoothed s (radius) | threads |\n"
          "|---|---:|---:|---:|---:|---:|---:|\n",
          f);
    for (size_t i = 0; i < run->precompute_count; i++) {
        const bench_precompute *p = &run->precompute[i];
        fprintf(f, "| %s | %u | %u | %.3f | %.3f | %.3f (%.3g) | %d |\n",
                p->scene, p->triangles, p->vertices, p->load_s, p->vcurv_s,
                p->vcurv_smooth_s, p->smooth_radius, p->threads);
    }
}

/* One line naming the parts of a full run that this one left out (--no-sweeps,
   --no-stiff, --no-precompute, no --path), so that a missing table reads as
   not run rather than as lost. */
static void md_parts_not_run(const bench_run *run, FILE *f)
{
    const char *parts[5];
    int n = 0;
    if (!has_kind(run, BENCH_KIND_RESOLUTION))
        parts[n++] = "the resolution sweep";
    if (!has_kind(run, BENCH_KIND_RADIUS))
        parts[n++] = "the radius sweep";
    if (!has_kind(run, BENCH_KIND_STIFF))
        parts[n++] = "the stiff set";
    if (!run->precompute_count)
        parts[n++] = "the per-vertex precompute";
    if (!has_kind(run, BENCH_KIND_PATH))
        parts[n++] = "the path suite";
    if (n == 0)
        return;
    fputs("\nNot run in this run: ", f);
    for (int i = 0; i < n; i++)
        fprintf(f, "%s%s", parts[i],
                i + 1 == n ? ".\n" : (i + 2 == n ? " and " : ", "));
}

void bench_print_markdown(const bench_run *run, FILE *f)
{
    fprintf(f, "# curvao benchmark %s\n\n", run->id);
    fprintf(f, "Machine: %s. GL renderer: %s (%s).", run->machine,
            run->renderer, run->backend);
    if (strstr(run->renderer, "llvmpipe") || strstr(run->renderer, "softpipe"))
        fputs(" This is a CPU rasteriser: absolute milliseconds hold for this "
              "machine only; ratios within the run compare.",
              f);
    fputc('\n', f);
    md_main_tables(run, f);
    md_timing_table(run, f, BENCH_KIND_RESOLUTION, "Time against resolution");
    md_timing_table(run, f, BENCH_KIND_RADIUS,
                    "Time and error against AO radius");
    md_stiff_table(run, f);
    md_precompute_table(run, f);
    bench_print_path_markdown(run, f);
    bench_print_failures(run, f);
    md_parts_not_run(run, f);
}
