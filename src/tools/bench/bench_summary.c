/* bench_summary.c - the one table README leads with: for each scene, the
 * RMSE against the reference and the AO pass as a multiple of the floor
 * pass, for a few settings a newcomer compares (bench_summary_methods). The
 * full tables are results.md, results.csv and results.json. */
#include "bench_internal.h"

#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <string.h>

static const bench_row *find_row(const bench_run *run, bench_kind kind,
                                 const char *scene, const char *setting)
{
    for (size_t i = 0; i < run->count; i++) {
        const bench_row *r = &run->rows[i];
        if (r->kind == kind && strcmp(r->scene, scene) == 0 &&
            strcmp(r->setting, setting) == 0)
            return r;
    }
    return NULL;
}

static void summary_cell(FILE *f, const bench_row *r)
{
    if (!r || !r->all.pixels || !isfinite(r->all.rmse)) {
        fputs(" – |", f);
        return;
    }
    fprintf(f, " %.3f · ×%.1f |", r->all.rmse, r->ratio_to_floor);
}

static void motion_cell(FILE *f, const bench_row *r)
{
    if (!r || !isfinite(r->flicker_excess)) {
        fputs(" – |", f);
        return;
    }
    fprintf(f, " %+.4f · %.1f |", r->flicker_excess, r->fps_low1);
}

/* The path suite's counterpart: flicker excess over the reference and the
 * 1 % low fps along the path, when the run has PATH rows. */
static void print_motion_summary(const bench_run *run, FILE *f)
{
    const bench_list *m = &bench_summary_path_methods;
    bool header = false;
    for (size_t i = 0; i < run->count; i++) {
        const bench_row *r = &run->rows[i];
        if (r->kind != BENCH_KIND_PATH ||
            bench_scene_seen_before(run, i, BENCH_KIND_PATH))
            continue;
        if (!header) {
            fprintf(f,
                    "\nUnder motion (each scene's camera_path; frames timed "
                    "at %dx%d, flicker at the traced motion frames' size): "
                    "flicker excess over the reference's · 1 %% low fps "
                    "(G-buffer + AO + composite).\n\n| scene |",
                    r->width, r->height);
            for (int k = 0; k < m->count; k++)
                fprintf(f, " `%s` |", m->items[k]);
            fputs("\n|---|", f);
            for (int k = 0; k < m->count; k++)
                fputs("---:|", f);
            fputc('\n', f);
            header = true;
        }
        fprintf(f, "| %s |", r->scene);
        for (int k = 0; k < m->count; k++)
            motion_cell(f,
                        find_row(run, BENCH_KIND_PATH, r->scene, m->items[k]));
        fputc('\n', f);
    }
}

void bench_print_summary(const bench_run *run, FILE *f)
{
    const bench_list *m = &bench_summary_methods;
    fprintf(f,
            "Run %s: RMSE against the ray-traced reference · AO pass time "
            "as a multiple of the floor pass (same run).\n\n| scene |",
            run->id);
    for (int k = 0; k < m->count; k++)
        fprintf(f, " `%s` |", m->items[k]);
    fputs("\n|---|", f);
    for (int k = 0; k < m->count; k++)
        fputs("---:|", f);
    fputc('\n', f);
    for (size_t i = 0; i < run->count; i++) {
        const bench_row *r = &run->rows[i];
        if (r->kind != BENCH_KIND_MAIN ||
            bench_scene_seen_before(run, i, BENCH_KIND_MAIN))
            continue;
        fprintf(f, "| %s |", r->scene);
        for (int k = 0; k < m->count; k++)
            summary_cell(f,
                         find_row(run, BENCH_KIND_MAIN, r->scene, m->items[k]));
        fputc('\n', f);
    }
    print_motion_summary(run, f);
}

bool bench_write_summary(const bench_run *run, const char *path, char *err,
                         size_t errlen)
{
    /* The run's directory is committed whole (outdir.h): a plain write. */
    FILE *f = fopen(path, "w");
    if (!f) {
        snprintf(err, errlen, "%s: cannot create: %s", path, strerror(errno));
        return false;
    }
    bench_print_summary(run, f);
    bool ok = !ferror(f);
    ok = fclose(f) == 0 && ok;
    if (!ok)
        snprintf(err, errlen, "%s: write failed: %s", path, strerror(errno));
    return ok;
}
