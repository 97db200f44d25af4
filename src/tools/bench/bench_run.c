/* bench_run.c - one scene x the methods: measuring a method on a view, the
 * rows it makes, and the main table of a scene (every preset with its error
 * against the reference, its images and the comparison sheet; its timing
 * in two halves, the methods in order and then in reverse). */
#include "bench_internal.h"
#include "composite.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

bool bench_parse(bench_env *e, const bench_scene *sd, const char *stage,
                 const char *spec, pipe_method *m)
{
    char err[512];
    if (pipe_parse_method(spec, m, err, sizeof err))
        return true;
    bench_fail(e, sd->name, stage, spec, "%s", err);
    return false;
}

void bench_fill_error(bench_row *r, const float *ao, const bench_scene *sd)
{
    size_t n = (size_t)sd->w * (size_t)sd->h;
    r->all = bench_error_of(ao, sd->ref.ao, sd->geometry, n);
    r->edge = bench_error_of(ao, sd->ref.ao, sd->edge, n);
    r->contact_capture =
        bench_contact_capture(ao, sd->ref.ao, sd->geometry, sd->edge, n);
    bench_count_bad(ao, n, &r->nan_count, &r->inf_count, &r->out_of_range);
    double se = 0;
    size_t count = 0;
    for (size_t i = 0; i < n; i++)
        if (sd->geometry[i]) {
            se += sd->ref.stderr_[i];
            count++;
        }
    r->ref_stderr_mean = count ? se / (double)count : 0;
}

void bench_init_row(bench_row *r, bench_kind kind, const bench_scene *sd,
                    const pipe_method *m, int w, int h)
{
    r->kind = kind;
    snprintf(r->scene, sizeof r->scene, "%s", sd->name);
    snprintf(r->setting, sizeof r->setting, "%s", m->spec);
    snprintf(r->method, sizeof r->method, "%s",
             cao_method_name(m->desc.method));
    /* The label is short by design: a long spec is cut, as before. */
    snprintf(r->label, sizeof r->label, "%.*s", (int)sizeof r->label - 1,
             m->spec);
    r->width = w;
    r->height = h;
}

void bench_fill_timing(bench_row *r, const bench_timing *t,
                       const bench_stat *floor)
{
    r->ao = t->ao;
    r->blur = t->blur;
    r->total = t->total;
    r->frame = t->frame;
    r->gbuffer = t->gbuffer;
    r->floor = *floor;
    r->ratio_to_floor = floor->median > 0 ? t->ao.median / floor->median : 0;
    r->fps_frame = t->frame.median > 0 ? 1e3 / t->frame.median : 0;
    r->gl_timer_ms = t->gl_timer_ms;
    r->tile_share = t->tile_share;
}

bench_row *bench_new_row(bench_env *e, const char *stage, const bench_scene *sd,
                         const pipe_method *m)
{
    bench_row *r = bench_add_row(&e->run);
    if (!r)
        bench_fail(e, sd->name, stage, m->spec, "out of memory for the row");
    return r;
}

/* Where the AO time goes: each pass's median, timed alone (glFinish on
   both sides, as the AO time is). */
static void print_pass_times(const cao_context *ao, const bench_timing *t)
{
    cao_resources r;
    if (cao_get_resources(ao, &r) != CAO_OK)
        return;
    printf("  pass ms (median):");
    for (int p = 0; p < t->passes && p < r.passes; p++)
        printf(" %s %.2f", r.pass_names[p], t->pass_ms[p]);
    printf("\n");
}

/* bench_measure, or with `half` one half of the measurement, appended
   to it (bench_time_half); resources are reported at the first. */
static bool measure(bench_env *e, const char *stage, const bench_scene *sd,
                    const pipe_view *v, const pipe_method *m,
                    float radius_scale, int slot, bench_samples *half,
                    bench_timing *t, float **ao_out)
{
    char err[512];
    scene s = sd->s; /* shallow: only the radius changes */
    s.ao_radius *= radius_scale;
    cao_context *ao = NULL;
    if (pipe_create_ao(m, &s, v, e->c, &ao) != CAO_OK) {
        bench_fail(e, sd->name, stage, m->spec, "%s", cao_last_error(ao));
        cao_destroy(ao);
        return false;
    }
    bool report = e->o->report_resources && (!half || half->n == 0);
    if (report)
        pipe_print_resources(m->spec, ao, v);
    *t = half ? bench_time_half(e, ao, m, v, e->targets[slot], half)
              : bench_time_method(e, ao, m, v, e->targets[slot]);
    if (report)
        print_pass_times(ao, t);
    if (ao_out) {
        *ao_out = bench_alloc_image(v->width, v->height, 1);
        /* Every timed frame renders the same image (and there are more
           than two), so either target holds it. */
        if (*ao_out)
            comp_read(e->targets[slot][0], GL_RED, v->width, v->height, 1,
                      *ao_out);
    }
    cao_destroy(ao);
    bool ok = ctx_check(m->spec, err, sizeof err);
    if (!ok)
        bench_fail(e, sd->name, stage, m->spec, "%s", err);
    else if (ao_out && !*ao_out)
        bench_fail(e, sd->name, stage, m->spec, "out of memory for its image");
    ok = ok && (!ao_out || *ao_out);
    if (!ok && ao_out) {
        free(*ao_out);
        *ao_out = NULL;
    }
    return ok;
}

bool bench_measure(bench_env *e, const char *stage, const bench_scene *sd,
                   const pipe_view *v, const pipe_method *m, float radius_scale,
                   int slot, bench_timing *t, float **ao_out)
{
    return measure(e, stage, sd, v, m, radius_scale, slot, NULL, t, ao_out);
}

/* A main row's timing, taken in two halves: the scene's methods in
 * order, then again in reverse (the floor first and last), so that a
 * drift of the shared machine's speed over the minute a scene takes falls
 * on every row alike, and the medians are of both halves pooled
 * (docs/DESIGN.md 5). */
typedef struct main_timing {
    bench_samples s;
    long row;                       /* index into e->run.rows; -1: no row */
    double gl_timer_ms, tile_share; /* read with the first half */
} main_timing;

/* The view method m is measured on: the scene's, or the per-vertex one
   of its smoothing (made anew where another method's replaced it); NULL
   after recording why. */
static const pipe_view *main_view(bench_env *e, bench_scene *sd,
                                  const pipe_method *m)
{
    char err[1024];
    if (!m->mesh_source)
        return &sd->view;
    if (bench_scene_mesh_view(sd, m->smooth, err, sizeof err))
        return &sd->mesh_view;
    bench_fail(e, sd->name, "main", m->spec, "%s", err);
    return NULL;
}

/* A main row for m with the first half of its timing t, remembered in mt;
   NULL after recording the failure (out of memory). */
static bench_row *add_main_row(bench_env *e, const bench_scene *sd,
                               const pipe_method *m, const bench_timing *t,
                               main_timing *mt)
{
    bench_row *r = bench_new_row(e, "main", sd, m);
    if (!r)
        return NULL;
    mt->row = (long)(r - e->run.rows);
    mt->gl_timer_ms = t->gl_timer_ms;
    mt->tile_share = t->tile_share;
    bench_init_row(r, BENCH_KIND_MAIN, sd, m, sd->w, sd->h);
    r->radius_world = sd->s.ao_radius;
    r->radius_px = sd->radius_px;
    bench_fill_timing(r, t, &sd->floor);
    return r;
}

/* One main row: the method on the scene's view (or its per-vertex one),
 * with error and images and the first half of its timing; the AO image
 * goes to the sheet if it fills a panel there. A failure is recorded
 * (bench_fail) and leaves no row. */
static void run_method(bench_env *e, bench_scene *sd, const pipe_method *m,
                       bench_sheet_set *si, main_timing *mt)
{
    bench_timing t;
    const pipe_view *v = main_view(e, sd, m);
    float *ao = NULL;
    if (!v || !measure(e, "main", sd, v, m, 1, 0, &mt->s, &t, &ao))
        return;
    bench_row *r = add_main_row(e, sd, m, &t, mt);
    if (!r) {
        free(ao);
        return;
    }
    bench_fill_error(r, ao, sd);
    if (m->mesh_source)
        r->precompute_ms = 1e3 * sd->mesh_view.vcurv_s;
    char share[48] = "";
    if (r->tile_share >= 0)
        snprintf(share, sizeof share, "  tiles run %.2f", r->tile_share);
    bench_log("bench: %-10s %-28s %8.2f ms (first half, x%.1f floor)  RMSE "
              "%.4f  edge RMSE %.4f%s",
              sd->name, m->spec, r->total.median, r->ratio_to_floor,
              r->all.rmse, r->edge.rmse, share);
    bench_write_method_images(e, sd, m->spec, ao);
    int k = bench_sheet_panel(m);
    if (k >= 0 && !si->ao[k]) {
        si->ao[k] = ao;
        si->spec[k] = m->spec;
    } else {
        free(ao);
    }
}

/* The second half of a row's timing; a failure here is recorded and the
   row keeps its first half. */
static void retime_method(bench_env *e, bench_scene *sd, const pipe_method *m,
                          main_timing *mt)
{
    bench_timing t;
    if (mt->row < 0)
        return;
    const pipe_view *v = main_view(e, sd, m);
    if (v)
        (void)measure(e, "main", sd, v, m, 1, 0, &mt->s, &t, NULL);
}

/* Both halves pooled, with what the first half read. */
static bench_timing pooled_timing(const main_timing *mt)
{
    bench_timing t = bench_timing_of(&mt->s);
    t.gl_timer_ms = mt->gl_timer_ms;
    t.tile_share = mt->tile_share;
    return t;
}

void bench_run_scene(bench_env *e, bench_scene *sd)
{
    const bench_opts *o = e->o;
    pipe_method floor;
    bench_timing t;
    bench_make_targets(e, 0, sd->w, sd->h, GL_R16F);
    /* [0] the floor, [1 + i] method i; parsed methods outlive the loops:
       the sheet's titles are theirs. */
    int rows = o->method_count + 1;
    main_timing *mt = calloc((size_t)rows, sizeof *mt);
    pipe_method *methods = calloc((size_t)o->method_count, sizeof *methods);
    if (!mt || !methods) {
        bench_fail(e, sd->name, "main", "", "out of memory for the methods");
        free(mt);
        free(methods);
        return;
    }
    for (int i = 0; i < rows; i++)
        mt[i].row = -1;
    if (!bench_parse(e, sd, "main", "floor", &floor) ||
        !measure(e, "main", sd, &sd->view, &floor, 1, 0, &mt[0].s, &t, NULL))
        goto done;
    sd->floor = t.ao; /* the first half's until both halves are in */
    if (!add_main_row(e, sd, &floor, &t, &mt[0]))
        goto done;
    bench_sheet_set si = {0};
    si.lambert = bench_lambert_image(sd);
    for (int i = 0; i < o->method_count; i++)
        if (bench_parse(e, sd, "main", o->methods[i], &methods[i]))
            run_method(e, sd, &methods[i], &si, &mt[1 + i]);
    bench_write_scene_inputs(e, sd);
    bench_write_scene_sheet(e, sd, &si);
    free(si.lambert);
    for (int k = 0; k < BENCH_SHEET_PANELS; k++)
        free(si.ao[k]);
    for (int i = o->method_count - 1; i >= 0; i--)
        retime_method(e, sd, &methods[i], &mt[1 + i]);
    retime_method(e, sd, &floor, &mt[0]);
    /* the floor first: every row's ratio is to its pooled median */
    for (int i = 0; i < rows; i++) {
        if (mt[i].row < 0)
            continue;
        t = pooled_timing(&mt[i]);
        if (i == 0)
            sd->floor = t.ao;
        bench_fill_timing(&e->run.rows[mt[i].row], &t, &sd->floor);
    }
    bench_log("bench: %-10s timed in two halves, the methods in order and "
              "then in reverse: floor %.2f ms",
              sd->name, sd->floor.median);
done:
    free(mt);
    free(methods);
}
