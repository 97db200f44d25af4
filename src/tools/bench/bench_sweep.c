/* bench_sweep.c - cost against resolution and against the AO radius, for
 * one preset per family (bench_sweep_methods). Time only: the reference
 * exists at the main resolution and radius alone. */
#include "bench_internal.h"

#include <stdio.h>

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

/* At the main resolution; the floor (item 0) does not depend on R. */
void bench_run_radius_sweep(bench_env *e, bench_scene *sd)
{
    for (int f = 0; f < bench_radius_factor_count; f++) {
        for (int i = 1; i < bench_sweep_methods.count; i++) {
            bench_timing t;
            pipe_method m;
            float scale = (float)bench_radius_factors[f];
            char stage[32];
            snprintf(stage, sizeof stage, "radius x%g", (double)scale);
            if (!bench_parse(e, sd, stage, bench_sweep_methods.items[i], &m) ||
                !bench_measure(e, stage, sd, &sd->view, &m, scale, 0, &t, NULL))
                continue;
            bench_row *r = bench_new_row(e, stage, sd, &m);
            if (!r)
                continue;
            bench_init_row(r, BENCH_KIND_RADIUS, sd, &m, sd->w, sd->h);
            r->radius_world = sd->s.ao_radius * scale;
            r->radius_px = sd->radius_px * scale;
            bench_fill_timing(r, &t, &sd->floor);
            bench_log("bench: R x%.2f (%.0f px) %-22s %8.2f ms", scale,
                      r->radius_px, m.spec, r->total.median);
        }
    }
}
