/* bench_images.c - the images a run leaves beside its tables: each method's
 * AO and signed error, each scene's reference inputs, and the comparison
 * sheet of the panels' methods with the Lambert image and the reference. */
#include "bench_internal.h"
#include "bench_plot.h"
#include "bench_sheet.h"
#include "composite.h"
#include "img.h"
#include "util.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>

/* A file-name-safe version of a method spec. */
static void safe_name(const char *spec, char *out, size_t n)
{
    snprintf(out, n, "%s", spec);
    for (char *p = out; *p; p++)
        if (*p == ':' || *p == ',' || *p == '=' || *p == '/')
            *p = *p == ':' ? '_' : (*p == '=' ? '-' : '_');
}

void bench_write_method_images(bench_env *e, const bench_scene *sd,
                               const char *spec, const float *ao)
{
    char dir[1024], name[192], err[1024];
    safe_name(spec, name, sizeof name);
    snprintf(dir, sizeof dir, "%s/%s/%s", e->run.dir, sd->name, name);
    size_t n = (size_t)sd->w * (size_t)sd->h;
    char path[1280];
    snprintf(path, sizeof path, "%s/error.png", dir);
    float *diff = bench_alloc_image(sd->w, sd->h, 1);
    if (!diff) {
        bench_write_failed(e, "%s: out of memory", path);
        return;
    }
    for (size_t i = 0; i < n; i++)
        diff[i] = sd->geometry[i] ? ao[i] - sd->ref.ao[i] : NAN;
    if (!util_make_dirs(dir, err, sizeof err) ||
        !img_write_in(dir, "ao.exr", sd->w, sd->h, 1, ao, err, sizeof err) ||
        !img_write_in(dir, "ao.png", sd->w, sd->h, 1, ao, err, sizeof err) ||
        !bench_write_error_png(path, diff, sd->edge, sd->w, sd->h, err,
                               sizeof err))
        bench_write_failed(e, "%s", err);
    free(diff);
}

void bench_write_scene_inputs(bench_env *e, const bench_scene *sd)
{
    char dir[1024], err[1024];
    snprintf(dir, sizeof dir, "%s/%s/reference", e->run.dir, sd->name);
    if (!util_make_dirs(dir, err, sizeof err) ||
        !ref_write_dir(&sd->ref, dir, err, sizeof err) ||
        !img_write_in(dir, "raster_depth.exr", sd->w, sd->h, 1, sd->depth, err,
                      sizeof err))
        bench_write_failed(e, "%s", err);
}

/* The timed G-buffer has no albedo, hence a view of its own. */
float *bench_lambert_image(const bench_scene *sd)
{
    char err[1024];
    pipe_view v;
    float *rgb = bench_alloc_image(sd->w, sd->h, 3);
    if (!rgb || !pipe_view_create(&sd->s, sd->w, sd->h, true, -1, &v, err,
                                  sizeof err)) {
        free(rgb);
        return NULL;
    }
    if (!comp_shade(&v.gbuffer, 0, rgb, err, sizeof err)) {
        bench_log("bench: %s", err);
        free(rgb);
        rgb = NULL;
    }
    pipe_view_destroy(&v);
    return rgb;
}

void bench_write_scene_sheet(bench_env *e, const bench_scene *sd,
                             const bench_sheet_set *si)
{
    char path[1280], work[1024], err[1024];
    /* No gnuplot is a missing tool, not a failed write: logged (as the
       plots are), and the rest published without the sheet. */
    if (!bench_gnuplot_available(err, sizeof err)) {
        bench_log("bench: sheet %s: %s", sd->name, err);
        return;
    }
    enum { N = BENCH_SHEET_PANELS };
    bench_panel panels[N + 2];
    float *errors[N] = {0};
    size_t n = (size_t)sd->w * (size_t)sd->h;
    int count = 0;
    if (si->lambert)
        panels[count++] =
            (bench_panel){"Lambert only", NULL, si->lambert, NULL};
    panels[count++] =
        (bench_panel){"reference (Embree)", sd->ref.ao, NULL, NULL};
    for (int i = 0; i < N; i++) {
        if (!si->ao[i])
            continue;
        errors[i] = bench_alloc_image(sd->w, sd->h, 1);
        for (size_t p = 0; errors[i] && p < n; p++)
            errors[i][p] = sd->geometry[p] ? si->ao[i][p] - sd->ref.ao[p] : NAN;
        panels[count++] =
            (bench_panel){si->spec[i], si->ao[i], NULL, errors[i]};
    }
    snprintf(path, sizeof path, "%s/sheet_%s.png", e->images_dir, sd->name);
    snprintf(work, sizeof work, "%s/%s/sheet", e->run.dir, sd->name);
    if (!util_make_dirs(work, err, sizeof err) ||
        !bench_write_sheet(path, sd->name, sd->w, sd->h, panels, count,
                           sd->edge, work, err, sizeof err)) {
        bench_write_failed(e, "sheet %s: %s", sd->name, err);
    } else {
        /* where it will be once the run is renamed into place */
        char shown[1280];
        bench_final_path(e, path, shown, sizeof shown);
        bench_log("bench: wrote %s", shown);
    }
    for (int i = 0; i < N; i++)
        free(errors[i]);
}
