/* bench_report.c - the benchmark's tables: results.csv (one line per row,
 * run metadata and resolution repeated on every line, units in the column
 * names), results.json (the same fields, rows nested under the run's
 * metadata) and a Markdown summary (per scene a table of the MAIN rows, then
 * resolution, radius and stability tables, and the runs that failed,
 * bench_failures.c). Files are written beside their
 * final name and renamed into place, so a failed run leaves the previous
 * results whole. It computes nothing (bench_metrics.c) and draws nothing
 * (bench_plot.c, bench_sheet.c).
 *
 * Not-measured values are empty in the CSV and null in the JSON: NaN
 * anywhere, a negative value in the fields bench.h marks "< 0 n/a", the
 * blur columns of rows without a blur pass, and error statistics over an
 * empty pixel set. */
#include "bench_internal.h"
#include "util.h"

#include <cjson/cJSON.h>
#include <errno.h>
#include <math.h>
#include <string.h>
#include <unistd.h>

typedef enum col_type {
    COL_RUN_STR, /* char array in bench_run */
    COL_STR,     /* char array in bench_row */
    COL_KIND,
    COL_INT,
    COL_SIZE,
    COL_PIXELS, /* width * height */
    COL_DOUBLE,
    COL_DOUBLE_NA_NEG, /* < 0 means not measured */
    COL_BLUR,     /* a blur stat field; n/a when the row has no blur pass */
    COL_ERR_ALL,  /* a field of row.all; n/a when it counted no pixel */
    COL_ERR_EDGE, /* likewise of row.edge */
} col_type;

typedef struct column {
    const char *name;
    col_type type;
    size_t offset;
} column;

#define RUN_COL(name, field)                                                   \
    {                                                                          \
        name, COL_RUN_STR, offsetof(bench_run, field)                          \
    }
#define ROW_COL(name, type, field)                                             \
    {                                                                          \
        name, type, offsetof(bench_row, field)                                 \
    }

static const column COLUMNS[] = {
    RUN_COL("run_id", id),
    RUN_COL("machine", machine),
    RUN_COL("gl_renderer", renderer),
    RUN_COL("backend", backend),
    ROW_COL("scene", COL_STR, scene),
    ROW_COL("method", COL_STR, method),
    ROW_COL("setting", COL_STR, setting),
    ROW_COL("label", COL_STR, label),
    ROW_COL("kind", COL_KIND, kind),
    ROW_COL("width_px", COL_INT, width),
    ROW_COL("height_px", COL_INT, height),
    {"pixels", COL_PIXELS, 0},
    ROW_COL("radius_world", COL_DOUBLE, radius_world),
    ROW_COL("radius_px", COL_DOUBLE, radius_px),
    ROW_COL("ao_ms_median", COL_DOUBLE, ao.median),
    ROW_COL("ao_ms_q1", COL_DOUBLE, ao.q1),
    ROW_COL("ao_ms_q3", COL_DOUBLE, ao.q3),
    ROW_COL("total_ms_median", COL_DOUBLE, total.median),
    ROW_COL("total_ms_q1", COL_DOUBLE, total.q1),
    ROW_COL("total_ms_q3", COL_DOUBLE, total.q3),
    ROW_COL("ao_samples", COL_INT, ao.samples),
    ROW_COL("blur_ms_median", COL_BLUR, blur.median),
    ROW_COL("blur_ms_q1", COL_BLUR, blur.q1),
    ROW_COL("blur_ms_q3", COL_BLUR, blur.q3),
    ROW_COL("frame_ms_median", COL_DOUBLE, frame.median),
    ROW_COL("frame_ms_q1", COL_DOUBLE, frame.q1),
    ROW_COL("frame_ms_q3", COL_DOUBLE, frame.q3),
    ROW_COL("gbuffer_ms_median", COL_DOUBLE, gbuffer.median),
    ROW_COL("gbuffer_ms_q1", COL_DOUBLE, gbuffer.q1),
    ROW_COL("gbuffer_ms_q3", COL_DOUBLE, gbuffer.q3),
    ROW_COL("floor_ms_median", COL_DOUBLE, floor.median),
    ROW_COL("floor_ms_q1", COL_DOUBLE, floor.q1),
    ROW_COL("floor_ms_q3", COL_DOUBLE, floor.q3),
    ROW_COL("ratio_to_floor", COL_DOUBLE, ratio_to_floor),
    ROW_COL("fps_frame", COL_DOUBLE, fps_frame),
    ROW_COL("gl_timer_ms", COL_DOUBLE_NA_NEG, gl_timer_ms),
    ROW_COL("mae", COL_ERR_ALL, all.mae),
    ROW_COL("rmse", COL_ERR_ALL, all.rmse),
    ROW_COL("bias", COL_ERR_ALL, all.bias),
    ROW_COL("p95_abs", COL_ERR_ALL, all.p95),
    ROW_COL("max_abs", COL_ERR_ALL, all.max),
    ROW_COL("error_pixels", COL_SIZE, all.pixels),
    ROW_COL("edge_mae", COL_ERR_EDGE, edge.mae),
    ROW_COL("edge_rmse", COL_ERR_EDGE, edge.rmse),
    ROW_COL("edge_bias", COL_ERR_EDGE, edge.bias),
    ROW_COL("edge_p95_abs", COL_ERR_EDGE, edge.p95),
    ROW_COL("edge_pixels", COL_SIZE, edge.pixels),
    ROW_COL("contact_capture", COL_DOUBLE_NA_NEG, contact_capture),
    ROW_COL("tile_share", COL_DOUBLE_NA_NEG, tile_share),
    ROW_COL("nan_count", COL_SIZE, nan_count),
    ROW_COL("inf_count", COL_SIZE, inf_count),
    ROW_COL("out_of_range_count", COL_SIZE, out_of_range),
    ROW_COL("scale_change_max", COL_DOUBLE_NA_NEG, scale_change),
    ROW_COL("scale_change_mean", COL_DOUBLE_NA_NEG, scale_change_mean),
    ROW_COL("precompute_ms", COL_DOUBLE_NA_NEG, precompute_ms),
    ROW_COL("ref_stderr_mean", COL_DOUBLE_NA_NEG, ref_stderr_mean),
    ROW_COL("path_frames", COL_INT, path_frames),
    ROW_COL("frame_ms_p95", COL_DOUBLE_NA_NEG, frame_p95),
    ROW_COL("frame_ms_p99", COL_DOUBLE_NA_NEG, frame_p99),
    ROW_COL("fps_1pct_low", COL_DOUBLE_NA_NEG, fps_low1),
    ROW_COL("ao_ms_p99", COL_DOUBLE_NA_NEG, ao_p99),
    ROW_COL("flicker_rms", COL_DOUBLE_NA_NEG, flicker),
    ROW_COL("flicker_ref_rms", COL_DOUBLE_NA_NEG, flicker_ref),
    ROW_COL("flicker_excess", COL_DOUBLE, flicker_excess),
    ROW_COL("ref_noise_rms", COL_DOUBLE_NA_NEG, ref_noise_rms),
    ROW_COL("still_noise_mean", COL_DOUBLE_NA_NEG, still_noise_mean),
    ROW_COL("still_noise_p95", COL_DOUBLE_NA_NEG, still_noise_p95),
};
#define COLUMN_COUNT (sizeof COLUMNS / sizeof COLUMNS[0])

static const char *kind_name(bench_kind k)
{
    switch (k) {
    case BENCH_KIND_MAIN: return "main";
    case BENCH_KIND_RESOLUTION: return "resolution";
    case BENCH_KIND_RADIUS: return "radius";
    case BENCH_KIND_STIFF: return "stiff";
    case BENCH_KIND_PATH: return "path";
    }
    return "unknown";
}

/* --- cell values ------------------------------------------------------ */

typedef struct cell {
    enum { CELL_NULL, CELL_STR, CELL_NUM, CELL_COUNT } type;
    const char *str;
    double num;
    unsigned long long count;
} cell;

static cell column_value(const column *c, const bench_run *run,
                         const bench_row *r)
{
    cell v = {CELL_NULL, NULL, 0.0, 0};
    const char *base =
        c->type == COL_RUN_STR ? (const char *)run : (const char *)r;
    const void *p = base + c->offset;
    switch (c->type) {
    case COL_RUN_STR:
    case COL_STR:
        v.type = CELL_STR;
        v.str = (const char *)p;
        break;
    case COL_KIND:
        v.type = CELL_STR;
        v.str = kind_name(r->kind);
        break;
    case COL_INT:
        v.type = CELL_COUNT;
        v.count = (unsigned long long)*(const int *)p;
        break;
    case COL_SIZE:
        v.type = CELL_COUNT;
        v.count = (unsigned long long)*(const size_t *)p;
        break;
    case COL_PIXELS:
        v.type = CELL_COUNT;
        v.count = (unsigned long long)r->width * (unsigned long long)r->height;
        break;
    case COL_DOUBLE:
    case COL_DOUBLE_NA_NEG:
    case COL_BLUR:
    case COL_ERR_ALL:
    case COL_ERR_EDGE: {
        double d = *(const double *)p;
        bool na = !isfinite(d) || (c->type == COL_DOUBLE_NA_NEG && d < 0.0) ||
                  (c->type == COL_BLUR && r->blur.samples == 0) ||
                  (c->type == COL_ERR_ALL && r->all.pixels == 0) ||
                  (c->type == COL_ERR_EDGE && r->edge.pixels == 0);
        if (!na) {
            v.type = CELL_NUM;
            v.num = d;
        }
        break;
    }
    }
    return v;
}

/* --- atomic files ------------------------------------------------------ */

typedef bool (*write_fn)(const bench_run *run, FILE *f);

/* Writes through path.tmp.<pid> and renames it onto path. */
static bool write_atomically(const char *path, const bench_run *run,
                             write_fn body, char *err, size_t errlen)
{
    char tmp[4096];
    int len = snprintf(tmp, sizeof tmp, "%s.tmp.%ld", path, (long)getpid());
    if (len < 0 || (size_t)len >= sizeof tmp) {
        util_set_error(err, errlen, "%s: path too long", path);
        return false;
    }
    FILE *f = fopen(tmp, "w");
    if (!f) {
        util_set_error(err, errlen, "%s: cannot create: %s", tmp,
                       strerror(errno));
        return false;
    }
    bool ok = body(run, f);
    ok = !ferror(f) && ok;
    if (fclose(f) != 0)
        ok = false;
    if (!ok) {
        util_set_error(err, errlen, "%s: write failed: %s", tmp,
                       strerror(errno));
        remove(tmp);
        return false;
    }
    if (rename(tmp, path) != 0) {
        util_set_error(err, errlen, "%s: cannot rename into place: %s", path,
                       strerror(errno));
        remove(tmp);
        return false;
    }
    return true;
}

/* --- CSV ----------------------------------------------------------------- */

/* RFC 4180: quote fields holding separators, quotes or line breaks. */
static void csv_string(FILE *f, const char *s)
{
    if (!strpbrk(s, ",\"\r\n")) {
        fputs(s, f);
        return;
    }
    fputc('"', f);
    for (; *s; s++) {
        if (*s == '"')
            fputc('"', f);
        fputc(*s, f);
    }
    fputc('"', f);
}

static void csv_cell(FILE *f, cell v)
{
    switch (v.type) {
    case CELL_NULL: break;
    case CELL_STR: csv_string(f, v.str); break;
    case CELL_NUM: fprintf(f, "%.9g", v.num); break;
    case CELL_COUNT: fprintf(f, "%llu", v.count); break;
    }
}

static bool csv_body(const bench_run *run, FILE *f)
{
    for (size_t c = 0; c < COLUMN_COUNT; c++)
        fprintf(f, "%s%s", c ? "," : "", COLUMNS[c].name);
    fputc('\n', f);
    for (size_t i = 0; i < run->count; i++) {
        for (size_t c = 0; c < COLUMN_COUNT; c++) {
            if (c)
                fputc(',', f);
            csv_cell(f, column_value(&COLUMNS[c], run, &run->rows[i]));
        }
        fputc('\n', f);
    }
    return true;
}

bool bench_write_csv(const bench_run *run, const char *path, char *err,
                     size_t errlen)
{
    return write_atomically(path, run, csv_body, err, errlen);
}

/* --- JSON ---------------------------------------------------------------- */

static bool json_add_cell(cJSON *obj, const char *name, cell v)
{
    cJSON *item = NULL;
    switch (v.type) {
    case CELL_NULL: item = cJSON_CreateNull(); break;
    case CELL_STR: item = cJSON_CreateString(v.str); break;
    case CELL_NUM: item = cJSON_CreateNumber(v.num); break;
    case CELL_COUNT: item = cJSON_CreateNumber((double)v.count); break;
    }
    if (item && cJSON_AddItemToObject(obj, name, item))
        return true;
    cJSON_Delete(item);
    return false;
}

static cJSON *json_of_run(const bench_run *run)
{
    cJSON *root = cJSON_CreateObject();
    if (!root)
        return NULL;
    bool ok = true;
    for (size_t c = 0; ok && c < COLUMN_COUNT; c++)
        if (COLUMNS[c].type == COL_RUN_STR)
            ok = json_add_cell(root, COLUMNS[c].name,
                               column_value(&COLUMNS[c], run, NULL));
    ok = ok && cJSON_AddStringToObject(root, "dir", run->dir) != NULL;
    cJSON *rows = ok ? cJSON_AddArrayToObject(root, "rows") : NULL;
    ok = rows != NULL;
    for (size_t i = 0; ok && i < run->count; i++) {
        cJSON *row = cJSON_CreateObject();
        ok = row && cJSON_AddItemToArray(rows, row);
        if (!ok)
            cJSON_Delete(row);
        for (size_t c = 0; ok && c < COLUMN_COUNT; c++)
            if (COLUMNS[c].type != COL_RUN_STR)
                ok = json_add_cell(
                    row, COLUMNS[c].name,
                    column_value(&COLUMNS[c], run, &run->rows[i]));
    }
    cJSON *pre = ok ? cJSON_AddArrayToObject(root, "precompute") : NULL;
    ok = ok && pre;
    for (size_t i = 0; ok && i < run->precompute_count; i++) {
        const bench_precompute *p = &run->precompute[i];
        cJSON *o = cJSON_CreateObject();
        ok = o && cJSON_AddItemToArray(pre, o);
        ok = ok && cJSON_AddStringToObject(o, "scene", p->scene) &&
             cJSON_AddNumberToObject(o, "triangles", p->triangles) &&
             cJSON_AddNumberToObject(o, "vertices", p->vertices) &&
             cJSON_AddNumberToObject(o, "mesh_load_s", p->load_s) &&
             cJSON_AddNumberToObject(o, "vcurv_s", p->vcurv_s) &&
             cJSON_AddNumberToObject(o, "vcurv_smooth_s", p->vcurv_smooth_s) &&
             cJSON_AddNumberToObject(o, "smooth_radius_world",
                                     p->smooth_radius) &&
             cJSON_AddNumberToObject(o, "threads", p->threads);
    }
    ok = ok && bench_json_add_failures(run, root);
    if (ok)
        return root;
    cJSON_Delete(root);
    return NULL;
}

static bool json_body(const bench_run *run, FILE *f)
{
    cJSON *root = json_of_run(run);
    char *text = root ? cJSON_Print(root) : NULL;
    cJSON_Delete(root);
    if (!text)
        return false;
    bool ok = fputs(text, f) >= 0 && fputc('\n', f) != EOF;
    cJSON_free(text);
    return ok;
}

bool bench_write_json(const bench_run *run, const char *path, char *err,
                      size_t errlen)
{
    return write_atomically(path, run, json_body, err, errlen);
}

/* --- Markdown ------------------------------------------------------------ */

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
}

static bool markdown_body(const bench_run *run, FILE *f)
{
    bench_print_markdown(run, f);
    return true;
}

bool bench_write_markdown(const bench_run *run, const char *path, char *err,
                          size_t errlen)
{
    return write_atomically(path, run, markdown_body, err, errlen);
}
