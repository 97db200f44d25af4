/* bench_sweep.c - cost against resolution (time only: the reference exists
 * at the main resolution alone), and cost and error against the AO radius
 * from about 10 to 500 px (a reference traced at each radius), for one
 * preset per family (bench_sweep_methods). */
#include "bench_internal.h"

#include <stdio.h>
#include <stdlib.h>

void bench_run_resolution_sweep(bench_env *e, bench_scene *sd)
{
    for (int s = 0; s < e->o->size_count; s++) {
        int w = e->o->sizes[s][0], h = e->o->sizes[s][1];
        pipe_view v;
        char err[1024], stage[32];
        snprintf(stage, sizeof stage, "resolution %dx%d", w, h);
        if (!pipe_view_create(&sd->s, w, h, false, -1, &v, err, sizeof err)) {
            bench_fail(e, sd->name, stage, "", "%s", err);
            continue;
        }
        bench_make_targets(e, 1, w, h, GL_R16F);
        bench_stat floor = {0, 0, 0, 0};
        for (int i = 0; i < bench_sweep_methods.count; i++) {
            bench_timing t;
            pipe_method m;
            if (!bench_parse(e, sd, stage, bench_sweep_methods.items[i], &m) ||
                !bench_measure(e, stage, sd, &v, &m, 1, 1, &t, NULL))
                continue;
            if (i == 0)
                floor = t.ao;
            bench_row *r = bench_new_row(e, stage, sd, &m);
            if (!r)
                continue;
            bench_init_row(r, BENCH_KIND_RESOLUTION, sd, &m, w, h);
            r->radius_world = sd->s.ao_radius;
            r->radius_px = sd->radius_px * h / sd->h;
            bench_fill_timing(r, &t, &floor);
            bench_log("bench: %dx%d %-22s %8.2f ms", w, h, m.spec,
                      r->total.median);
        }
        pipe_view_destroy(&v);
    }
}

/* One radius of the sweep: the scene at the sweep's size with R, its own
   reference, and every sweep method's time and error against it. */
static void radius_step(bench_env *e, const bench_scene *sd, float R,
                        const bench_stat *floor)
{
    const int w = e->o->radius_width, h = e->o->radius_height;
    char stage[32], err[1024];
    bench_scene rs;
    snprintf(stage, sizeof stage, "radius %.0f px",
             R * sd->radius_px / sd->s.ao_radius * h / sd->h);
    if (!bench_scene_at(e, sd, w, h, R, &rs, err, sizeof err)) {
        bench_fail(e, sd->name, stage, "", "%s", err);
        bench_scene_free(&rs);
        return;
    }
    rs.floor = *floor;
    for (int i = 1; i < bench_sweep_methods.count; i++) {
        bench_timing t;
        pipe_method m;
        float *ao = NULL;
        if (!bench_parse(e, &rs, stage, bench_sweep_methods.items[i], &m) ||
            !bench_measure(e, stage, &rs, &rs.view, &m, 1, 1, &t, &ao))
            continue;
        bench_row *r = bench_new_row(e, stage, &rs, &m);
        if (!r) {
            free(ao);
            continue;
        }
        bench_init_row(r, BENCH_KIND_RADIUS, &rs, &m, w, h);
        r->radius_world = R;
        r->radius_px = rs.radius_px;
        bench_fill_timing(r, &t, floor);
        bench_fill_error(r, ao, &rs);
        free(ao);
        bench_log("bench: R %.3g (%.0f px at %dx%d) %-22s %8.2f ms  RMSE "
                  "%.4f",
                  (double)R, r->radius_px, w, h, m.spec, r->total.median,
                  r->all.rmse);
    }
    bench_scene_free(&rs);
}

/* At the sweep's own modest size (o->radius_width x height), each radius
   with its own reference (traced once, then cached under the key R gives),
   so that every method's error is measured against R as well as its time;
   the floor (item 0) does not depend on R and is timed once. */
void bench_run_radius_sweep(bench_env *e, bench_scene *sd)
{
    const int w = e->o->radius_width, h = e->o->radius_height;
    /* Pixels per world unit at this size: the main size's, scaled. */
    const double ppu = sd->radius_px / sd->s.ao_radius * h / sd->h;
    bench_make_targets(e, 1, w, h, GL_R16F);
    bench_stat floor = {0, 0, 0, 0};
    {
        pipe_view v;
        pipe_method m;
        bench_timing t;
        char err[1024];
        if (!pipe_view_create_depth(&sd->s, w, h, false, -1, e->o->depth, &v,
                                    err, sizeof err)) {
            bench_fail(e, sd->name, "radius sweep", "", "%s", err);
            return;
        }
        bool ok = bench_parse(e, sd, "radius sweep", "floor", &m) &&
                  bench_measure(e, "radius sweep", sd, &v, &m, 1, 1, &t, NULL);
        pipe_view_destroy(&v);
        if (!ok)
            return;
        floor = t.ao;
    }
    for (int k = 0; k < bench_radius_px_count; k++)
        radius_step(e, sd, (float)(bench_radius_px[k] / ppu), &floor);
}
