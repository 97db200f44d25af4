/* bench_path.c - the path suite (`curvao bench --path`; README "Camera
 * paths and temporal stability"): for every scene with a camera_path and
 * every path preset, the frame time along the path with the G-buffer
 * redrawn every frame (what a user's fly-through measures), then the
 * motion and still-camera captures of bench_motion.c. One BENCH_KIND_PATH
 * row per scene x method, one per scene for the reference, and the
 * frame-time trace of each run for the plots (bench_path_plot.c).
 *
 * Frame i of n is the camera at t = i * duration / (n - 1), so every scene's
 * path is flown end to end whatever its length; frame_index i drives the
 * SSAO methods' per-frame noise. A frame is G-buffer + AO (every pass the
 * method runs, blur or denoiser included) + composite (Lambert x AO), each
 * between glFinish calls as the still-frame timing does (bench_timing.c). */
#include "bench_motion.h"

#include "composite.h"
#include "util.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

/* Frames drawn before timing starts: shader compilation and first-use
 * allocation are not part of a fly-through. */
#define PATH_WARMUP_FRAMES 3

/* The slowest 1 % of frames (at least one): "1 % low" fps is 1000 over
 * their mean frame time (README). */
static double low_1pct_fps(const double *sorted_ms, int n)
{
    int k = n / 100 > 0 ? n / 100 : 1;
    double sum = 0;
    for (int i = n - k; i < n; i++)
        sum += sorted_ms[i];
    return sum > 0 ? 1e3 * (double)k / sum : 0;
}

static void fill_path_stats(bench_row *r, double *frame_ms, double *ao_ms,
                            double *gbuf_ms, int n)
{
    double *tmp = malloc((size_t)n * sizeof *tmp);
    if (!tmp)
        return;
    memcpy(tmp, frame_ms, (size_t)n * sizeof *tmp);
    r->frame = bench_stat_of(tmp, n);
    r->frame_p95 = bench_quantile(tmp, (size_t)n, 0.95);
    r->frame_p99 = bench_quantile(tmp, (size_t)n, 0.99);
    r->fps_low1 = low_1pct_fps(tmp, n);
    r->fps_frame = r->frame.median > 0 ? 1e3 / r->frame.median : 0;
    memcpy(tmp, ao_ms, (size_t)n * sizeof *tmp);
    r->ao = bench_stat_of(tmp, n);
    r->total = r->ao;
    r->ao_p99 = bench_quantile(tmp, (size_t)n, 0.99);
    memcpy(tmp, gbuf_ms, (size_t)n * sizeof *tmp);
    r->gbuffer = bench_stat_of(tmp, n);
    r->path_frames = n;
    free(tmp);
}

/* The camera of path frame i of n at the view's size, into v. */
static void path_camera(const scene *s, int i, int n, pipe_view *v)
{
    double t =
        n > 1 ? scene_path_duration(s) * (double)i / (double)(n - 1) : 0.0;
    scene_camera cam;
    scene_camera_at(s, t, &cam);
    scene_view_matrix(&cam, v->view);
    scene_proj_matrix(&cam, v->width, v->height, v->proj);
}

/* One frame: G-buffer, AO, composite; times in ms. */
static void draw_frame(cao_context *ao, const pipe_view *v,
                       const comp_shader *cs, uint32_t frame_index,
                       double ms[3])
{
    cao_frame f = pipe_frame(v);
    f.frame_index = frame_index;
    glFinish();
    double t0 = util_now_s();
    gbuf_draw(&v->gbuffer, v->view, v->proj);
    glFinish();
    double t1 = util_now_s();
    cao_render(ao, &f);
    glFinish();
    double t2 = util_now_s();
    comp_shader_draw(cs, &v->gbuffer, cao_output_texture(ao));
    float px[4]; /* one texel read: llvmpipe must really draw the frame */
    glGetTextureSubImage(cs->tex, 0, v->width / 2, v->height / 2, 0, 1, 1, 1,
                         GL_RGBA, GL_FLOAT, sizeof px, px);
    glFinish();
    double t3 = util_now_s();
    ms[0] = 1e3 * (t3 - t0);
    ms[1] = 1e3 * (t2 - t1);
    ms[2] = 1e3 * (t1 - t0);
}

/* Flies the path with the method; the times go into r and a new trace. */
static bool time_path(bench_env *e, const scene *s, pipe_view *v,
                      const pipe_method *m, bench_row *r)
{
    int n = e->o->path_frames;
    cao_context *ao = NULL;
    char err[512];
    comp_shader cs;
    if (pipe_create_ao(m, s, v, e->c, &ao) != CAO_OK) {
        bench_log("bench: path %s: %s", m->spec, cao_last_error(ao));
        cao_destroy(ao);
        return false;
    }
    if (!comp_shader_create(v->width, v->height, &cs, err, sizeof err)) {
        bench_log("bench: path composite: %s", err);
        cao_destroy(ao);
        return false;
    }
    bench_path_trace *tr = bench_add_trace(&e->run, n);
    double *gbuf_ms = malloc((size_t)n * sizeof *gbuf_ms);
    bool ok = tr && gbuf_ms;
    for (int i = -PATH_WARMUP_FRAMES; ok && i < n; i++) {
        double ms[3];
        path_camera(s, i < 0 ? 0 : i, n, v);
        draw_frame(ao, v, &cs, (uint32_t)(i < 0 ? 0 : i), ms);
        if (i < 0)
            continue;
        tr->t_s[i] = n > 1 ? scene_path_duration(s) * i / (n - 1) : 0;
        tr->frame_ms[i] = ms[0];
        tr->ao_ms[i] = ms[1];
        gbuf_ms[i] = ms[2];
    }
    if (ok) {
        snprintf(tr->scene, sizeof tr->scene, "%s", r->scene);
        snprintf(tr->setting, sizeof tr->setting, "%s", m->spec);
        snprintf(tr->label, sizeof tr->label, "%s", r->label);
        fill_path_stats(r, tr->frame_ms, tr->ao_ms, gbuf_ms, n);
    }
    free(gbuf_ms);
    comp_shader_destroy(&cs);
    cao_destroy(ao);
    ok = ok && ctx_check(m->spec, err, sizeof err);
    if (!ok)
        bench_log("bench: path %s: %s", m->spec,
                  err[0] ? err : "out of memory");
    return ok;
}

/* The path views of one scene: plain, and with per-vertex curvature made
 * on first use (its smoothing must match the preset's). */
typedef struct path_views {
    pipe_view plain, mesh;
    bool has_plain, has_mesh;
    float mesh_smooth;
} path_views;

static pipe_view *view_for(const scene *s, int w, int h, bool albedo,
                           const pipe_method *m, path_views *pv)
{
    char err[512];
    if (m->mesh_source) {
        if (pv->has_mesh && pv->mesh_smooth != m->smooth) {
            pipe_view_destroy(&pv->mesh);
            pv->has_mesh = false;
        }
        if (!pv->has_mesh) {
            if (!pipe_view_create(s, w, h, albedo, m->smooth, &pv->mesh, err,
                                  sizeof err)) {
                bench_log("bench: path %s: %s", m->spec, err);
                return NULL;
            }
            pv->has_mesh = true;
            pv->mesh_smooth = m->smooth;
        }
        return &pv->mesh;
    }
    if (!pv->has_plain) {
        if (!pipe_view_create(s, w, h, albedo, -1.0f, &pv->plain, err,
                              sizeof err)) {
            bench_log("bench: path: %s", err);
            return NULL;
        }
        pv->has_plain = true;
    }
    return &pv->plain;
}

static void free_views(path_views *pv)
{
    if (pv->has_plain)
        pipe_view_destroy(&pv->plain);
    if (pv->has_mesh)
        pipe_view_destroy(&pv->mesh);
    memset(pv, 0, sizeof *pv);
}

static void init_path_row(bench_row *r, const char *scene_name,
                          const pipe_method *m, const scene *s, int w, int h)
{
    r->kind = BENCH_KIND_PATH;
    snprintf(r->scene, sizeof r->scene, "%s", scene_name);
    snprintf(r->setting, sizeof r->setting, "%s", m->spec);
    snprintf(r->method, sizeof r->method, "%s",
             m->kind == PIPE_KIND_RAYTRACE ? "raytrace"
                                           : cao_method_name(m->desc.method));
    snprintf(r->label, sizeof r->label, "%.*s", (int)sizeof r->label - 1,
             m->spec);
    r->width = w;
    r->height = h;
    r->radius_world = s->ao_radius;
}

/* Every path preset on one scene: timing, then motion and still noise. */
static bool run_scene_paths(bench_env *e, const char *path)
{
    const bench_opts *o = e->o;
    scene s;
    scene_error se;
    if (!scene_load(path, &s, &se)) {
        bench_log("bench: %s", se.msg);
        return false;
    }
    char name[64];
    bench_scene_stem(path, name, sizeof name);
    if (!scene_has_path(&s)) {
        bench_log("bench: path: %s has no camera_path, skipped", name);
        scene_free(&s);
        return true;
    }
    bench_log("bench: path: %s, %.1f s, %d frames at %dx%d", name,
              scene_path_duration(&s), o->path_frames, o->path_width,
              o->path_height);
    bench_motion mo;
    bool ok = bench_motion_begin(e, &s, name, &mo);
    path_views timing = {0}, motion = {0};
    for (int i = 0; ok && i < o->path_method_count; i++) {
        pipe_method m;
        char err[512];
        if (!pipe_parse_method(o->path_methods[i], &m, err, sizeof err) ||
            m.kind != PIPE_KIND_AO) {
            bench_log("bench: path %s: %s", o->path_methods[i],
                      m.kind != PIPE_KIND_AO ? "not an AO method" : err);
            ok = false;
            break;
        }
        pipe_view *tv =
            view_for(&s, o->path_width, o->path_height, true, &m, &timing);
        pipe_view *mv = view_for(&s, mo.width, mo.height, false, &m, &motion);
        bench_row *r = bench_add_row(&e->run);
        if (!tv || !mv || !r) {
            ok = false;
            break;
        }
        init_path_row(r, name, &m, &s, o->path_width, o->path_height);
        if (!time_path(e, &s, tv, &m, r) ||
            !bench_motion_measure(e, &mo, &s, mv, &m, r)) {
            e->run.count--; /* no half-measured row */
            ok = false;
        }
    }
    free_views(&timing);
    free_views(&motion);
    if (ok) {
        bench_row *r = bench_add_row(&e->run);
        pipe_method ref = {.kind = PIPE_KIND_RAYTRACE};
        snprintf(ref.spec, sizeof ref.spec, "raytrace:spp=%d", mo.ref_spp);
        if (r) {
            init_path_row(r, name, &ref, &s, mo.width, mo.height);
            bench_motion_reference_row(&mo, r);
        }
        ok = bench_motion_finish(e, &mo);
    }
    bench_motion_free(&mo);
    scene_free(&s);
    return ok;
}

void bench_run_paths(bench_env *e)
{
    for (int i = 0; i < e->o->scene_count; i++)
        if (!run_scene_paths(e, e->o->scenes[i]))
            bench_fail(e, e->o->scenes[i], "path", "",
                       "the path suite failed (the lines above say why)");
}
