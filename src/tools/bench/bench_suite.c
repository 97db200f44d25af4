/* bench_suite.c - the runs beside the main table: the stiff scenes'
 * stability table (extreme scales, grazing planes, thin and degenerate
 * geometry) and the per-vertex curvature precompute timings. */
#include "bench_internal.h"
#include "vcurv.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

/* |a - b| over pixels with geometry in both images (a silhouette pixel
 * that rounds to background in one of them is no change of AO). */
static void abs_change(const float *a, const float *b,
                       const unsigned char *mask_a, const unsigned char *mask_b,
                       size_t n, double *max, double *mean)
{
    double worst = 0, sum = 0;
    size_t count = 0;
    for (size_t i = 0; i < n; i++)
        if (mask_a[i] && mask_b[i]) {
            double d = fabs((double)a[i] - (double)b[i]);
            worst = d > worst || d != d ? d : worst;
            sum += d;
            count++;
        }
    *max = worst;
    *mean = count ? sum / (double)count : 0;
}

void bench_run_stiff(bench_env *e)
{
    enum { M = BENCH_SHEET_PANELS };
    int w = e->o->quick ? 240 : 640, h = e->o->quick ? 135 : 360;
    float *base[M] = {0};
    unsigned char *base_mask = NULL;
    bench_make_targets(e, 0, w, h, GL_R32F);
    for (int s = 0; s < bench_stiff_scene_count; s++) {
        const bench_stiff_scene *ss = &bench_stiff_scenes[s];
        char path[1024];
        snprintf(path, sizeof path, "%s/%s.json", e->o->stiff_dir, ss->name);
        bench_scene sd;
        char err[1024];
        if (!bench_scene_load(e, path, w, h, 0.02f, &sd, err, sizeof err)) {
            bench_fail(e, sd.name, "stiff", "", "%s", err);
            bench_scene_free(&sd);
            continue;
        }
        size_t n = (size_t)w * (size_t)h;
        for (int i = 0; i < M; i++) {
            bench_timing t;
            pipe_method m;
            float *ao = NULL;
            if (!bench_parse(e, &sd, "stiff", bench_sheet_methods.items[i],
                             &m) ||
                !bench_measure(e, "stiff", &sd, &sd.view, &m, 1, 0, &t, &ao))
                continue;
            bench_row *r = bench_new_row(e, "stiff", &sd, &m);
            if (!r) {
                free(ao);
                continue;
            }
            bench_init_row(r, BENCH_KIND_STIFF, &sd, &m, w, h);
            r->radius_world = sd.s.ao_radius;
            r->radius_px = sd.radius_px;
            bench_fill_timing(r, &t, &t.ao);
            bench_fill_error(r, ao, &sd);
            if (ss->role == BENCH_STIFF_SCALED && base[i] && base_mask)
                abs_change(ao, base[i], sd.geometry, base_mask, n,
                           &r->scale_change, &r->scale_change_mean);
            if (ss->role == BENCH_STIFF_BASE) {
                base[i] = ao;
                if (!base_mask) {
                    base_mask = malloc(n);
                    if (base_mask)
                        memcpy(base_mask, sd.geometry, n);
                }
            } else {
                free(ao);
            }
        }
        bench_scene_free(&sd);
    }
    for (int i = 0; i < M; i++)
        free(base[i]);
    free(base_mask);
}

/* The full Stanford dragon (871k triangles) is timed for the precompute
 * alone: rendering it in every timing loop would only slow the run. */
#define BENCH_FULL_DRAGON_SCENE                                                \
    "bench/scenes/dragon_full.json" /* source tree */

/* Seconds, or -1 after recording the failure. */
static double time_vcurv(bench_env *e, const char *name, const scene *s,
                         float smooth, float *k)
{
    const scene_mesh *m = &s->mesh;
    vcurv_mesh vm = {m->positions, m->normals, m->indices, m->vertex_count,
                     m->index_count};
    vcurv_desc d = {.smooth_radius = smooth};
    vcurv_stats st;
    char err[512];
    if (!vcurv_compute(&vm, &d, k, &st, err, sizeof err)) {
        bench_fail(e, name, "precompute", "", "per-vertex curvature: %s", err);
        return -1;
    }
    return st.seconds;
}

static void run_precompute(bench_env *e, const char *path)
{
    if (e->run.precompute_count ==
        sizeof e->run.precompute / sizeof *e->run.precompute)
        return;
    scene s;
    scene_error se;
    char name[64];
    bench_scene_stem(path, name, sizeof name);
    if (!pipe_load_scene(path, &s, &se)) {
        bench_fail(e, name, "precompute", "", "%s", se.msg);
        return;
    }
    float *k = malloc(2 * sizeof(float) * s.mesh.vertex_count);
    bench_precompute *p = &e->run.precompute[e->run.precompute_count];
    memset(p, 0, sizeof *p);
    snprintf(p->scene, sizeof p->scene, "%s", name);
    p->triangles = s.mesh.index_count / 3;
    p->vertices = s.mesh.vertex_count;
    p->load_s = s.mesh_load_s;
    p->smooth_radius = 0.25 * s.ao_radius; /* the CLI's default smoothing */
    p->threads = (int)sysconf(_SC_NPROCESSORS_ONLN);
    if (!k)
        bench_fail(e, name, "precompute", "", "out of memory");
    if (k) {
        p->vcurv_s = time_vcurv(e, name, &s, 0, k);
        p->vcurv_smooth_s = time_vcurv(e, name, &s, (float)p->smooth_radius, k);
        e->run.precompute_count++;
        bench_log("bench: %s: %u triangles, mesh load %.3f s, per-vertex "
                  "curvature %.3f s (smoothed %.3f s)",
                  p->scene, p->triangles, p->load_s, p->vcurv_s,
                  p->vcurv_smooth_s);
    }
    free(k);
    scene_free(&s);
}

void bench_run_precompute_all(bench_env *e)
{
    for (int i = 0; i < e->o->scene_count; i++)
        run_precompute(e, e->o->scenes[i]);
    char full[4096];
    bench_resolve_default(BENCH_FULL_DRAGON_SCENE, full, sizeof full);
    if (!e->o->quick && access(full, R_OK) == 0)
        run_precompute(e, full);
}
