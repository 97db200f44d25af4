/* bench_report.c - the benchmark's tables: results.csv (one line per row,
 * run metadata and resolution repeated on every line, units in the column
 * names), results.json (the same fields, rows nested under the run's
 * metadata) and a Markdown summary (bench_report_md.c). Files are written
 * beside their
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

/* Writes through path.tmp.<pid> and renames it onto path. */
static bool write_atomically(const char *path, const bench_run *run,
                             bool (*body)(const bench_run *, FILE *), char *err,
                             size_t errlen)
{
    char tmp[4096];
    int len = snprintf(tmp, sizeof tmp, "%s.tmp.%ld", path, (long)getpid());
    if (len < 0 || (size_t)len >= sizeof tmp) {
        util_set_error(err, errlen, "%s: path too long", path);
        return false;
    }
    /* The messages name path: the temporary is gone once they are read. */
    FILE *f = fopen(tmp, "w");
    if (!f) {
        util_set_error(err, errlen, "%s: cannot create: %s", path,
                       strerror(errno));
        return false;
    }
    bool ok = body(run, f);
    ok = !ferror(f) && ok;
    if (fclose(f) != 0)
        ok = false;
    if (!ok) {
        util_set_error(err, errlen, "%s: write failed: %s", path,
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

/* --- Markdown (the tables: bench_report_md.c) ---------------------------- */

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
