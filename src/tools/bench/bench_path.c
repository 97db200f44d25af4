/* bench_path.c - the path suite (`curvao bench --path`; README "Camera
 * paths and temporal stability"): for every scene with a camera_path and
 * every path preset, the frame time along the path with the G-buffer
 * redrawn every frame (what a user's fly-through measures), then the
 * motion and still-camera captures of bench_motion.c. One BENCH_KIND_PATH
 * row per scene x method, one per scene for the reference, and the
 * frame-time trace of each run for the plots (bench_path_report.c).
 *
 * Frame i of n is the camera at t = i * duration / (n - 1), so every scene's
 * path is flown end to end whatever its length; frame_index i drives the
 * SSAO methods' per-frame noise. A frame is G-buffer + AO (every pass the
 * method runs, blur or denoiser included) + composite (Lambert x AO), each
 * between glFinish calls as the still-frame timing does (bench_timing.c).
 *
 * Presets that draw the same G-buffer (all but per-vertex curvature, which
 * adds an attribute; one group per smoothing of it) share it: each path
 * frame's G-buffer is drawn and timed once, then every preset of the group
 * runs its AO and composite on it, starting with a different preset each
 * frame so that none is always first after the G-buffer; a preset's frame
 * time is that G-buffer time plus its own AO and composite. The G-buffer
 * is the same whoever draws it; drawing it once per preset was a quarter
 * of the suite's time (docs/DESIGN.md 12). */
#include "bench_motion.h"

#include "composite.h"
#include "util.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

/* Frames drawn before timing starts: shader compilation and first-use
 * allocation are not part of a fly-through. */
#define PATH_WARMUP_FRAMES 3

bench_stage_clock bench_stage_start(const bench_env *e)
{
    return (bench_stage_clock){util_now_s(), e->path_stage_s[BENCH_STAGE_EXR]};
}

void bench_stage_stop(bench_env *e, bench_path_stage stage, bench_stage_clock c)
{
    double exr = e->path_stage_s[BENCH_STAGE_EXR] - c.exr0;
    e->path_stage_s[stage] += util_now_s() - c.t0 - exr;
}

static const char *const k_stage_names[BENCH_STAGE_COUNT] = {
    "setup", "path frames", "reference", "motion", "still", "EXR", "GIF"};

/* "X took T s (setup 1.2, path frames 30.1, ...)": the stage seconds since
 * before[]. */
static void log_stages(const char *what, const double *before,
                       const double *now)
{
    char line[512];
    size_t len = 0;
    double total = 0;
    for (int i = 0; i < BENCH_STAGE_COUNT; i++) {
        double d = now[i] - before[i];
        total += d;
        if (len < sizeof line)
            len += (size_t)snprintf(line + len, sizeof line - len, "%s%s %.1f",
                                    i ? ", " : "", k_stage_names[i], d);
    }
    bench_log("bench: path: %s took %.1f s (%s)", what, total, line);
}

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

static bool fill_path_stats(bench_path_preset *p, int n)
{
    bench_row *r = &p->row;
    double *tmp = malloc((size_t)n * sizeof *tmp);
    if (!tmp)
        return false;
    memcpy(tmp, p->frame_ms, (size_t)n * sizeof *tmp);
    r->frame = bench_stat_of(tmp, n);
    r->frame_p95 = bench_quantile(tmp, (size_t)n, 0.95);
    r->frame_p99 = bench_quantile(tmp, (size_t)n, 0.99);
    r->fps_low1 = low_1pct_fps(tmp, n);
    r->fps_frame = r->frame.median > 0 ? 1e3 / r->frame.median : 0;
    memcpy(tmp, p->ao_ms, (size_t)n * sizeof *tmp);
    r->ao = bench_stat_of(tmp, n);
    r->total = r->ao;
    r->ao_p99 = bench_quantile(tmp, (size_t)n, 0.99);
    memcpy(tmp, p->gbuf_ms, (size_t)n * sizeof *tmp);
    r->gbuffer = bench_stat_of(tmp, n);
    r->path_frames = n;
    free(tmp);
    return true;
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

/* One preset's AO and composite on the frame's G-buffer, ms of each. */
static void draw_preset(cao_context *ao, const pipe_method *m,
                        const pipe_view *v, const comp_shader *cs,
                        uint32_t frame_index, double *ao_ms, double *comp_ms)
{
    cao_frame f = pipe_frame_for(m, v);
    f.frame_index = frame_index;
    double t0 = util_now_s();
    cao_render(ao, &f);
    glFinish();
    double t1 = util_now_s();
    comp_shader_draw(cs, &v->gbuffer, cao_output_texture(ao));
    float px[4]; /* one texel read: llvmpipe must really draw the frame */
    glGetTextureSubImage(cs->tex, 0, v->width / 2, v->height / 2, 0, 1, 1, 1,
                         GL_RGBA, GL_FLOAT, sizeof px, px);
    glFinish();
    double t2 = util_now_s();
    *ao_ms = 1e3 * (t1 - t0);
    *comp_ms = 1e3 * (t2 - t1);
}

/* Path frame i (< 0: warm-up) of every preset of the group. */
static void draw_path_frame(const scene *s, pipe_view *v, const comp_shader *cs,
                            cao_context *const *ao,
                            bench_path_preset *const *ps, int count, int i,
                            int n)
{
    int k = i < 0 ? 0 : i;
    path_camera(s, k, n, v);
    glFinish();
    double t0 = util_now_s();
    gbuf_draw(&v->gbuffer, v->view, v->proj);
    glFinish();
    double gbuf_ms = 1e3 * (util_now_s() - t0);
    for (int jj = 0; jj < count; jj++) {
        int j = (jj + k) % count; /* the first after the G-buffer rotates */
        if (ps[j]->failed)
            continue;
        double ao_ms, comp_ms;
        draw_preset(ao[j], &ps[j]->m, v, cs, (uint32_t)k, &ao_ms, &comp_ms);
        if (i < 0)
            continue;
        ps[j]->t_s[i] = n > 1 ? scene_path_duration(s) * i / (n - 1) : 0;
        ps[j]->frame_ms[i] = gbuf_ms + ao_ms + comp_ms;
        ps[j]->ao_ms[i] = ao_ms;
        ps[j]->gbuf_ms[i] = gbuf_ms;
    }
}

/* Flies the path once for the presets that share view v (the path size):
 * their frame times, into each one's arrays and row. */
static bool time_path(bench_env *e, const scene *s, pipe_view *v,
                      bench_path_preset *const *ps, int count)
{
    int n = e->o->path_frames;
    cao_context *ao[BENCH_MAX_METHODS] = {0};
    char err[512] = "";
    comp_shader cs = {0};
    bench_stage_clock clk = bench_stage_start(e);
    bool ok = comp_shader_create(v->width, v->height, &cs, err, sizeof err);
    if (!ok)
        bench_log("bench: path composite: %s", err);
    /* A preset whose context cannot be made is recorded and left out;
       the others fly the path. */
    for (int j = 0; ok && j < count; j++)
        if (pipe_create_ao(&ps[j]->m, s, v, e->c, &ao[j]) != CAO_OK) {
            bench_fail(e, ps[j]->row.scene, "path", ps[j]->m.spec, "%s",
                       cao_last_error(ao[j]));
            cao_destroy(ao[j]);
            ao[j] = NULL;
            ps[j]->failed = true;
        }
    bench_stage_stop(e, BENCH_STAGE_SETUP, clk);
    clk = bench_stage_start(e);
    for (int i = -PATH_WARMUP_FRAMES; ok && i < n; i++)
        draw_path_frame(s, v, &cs, ao, ps, count, i, n);
    for (int j = 0; ok && j < count; j++)
        if (!ps[j]->failed && !(ok = fill_path_stats(ps[j], n)))
            bench_log("bench: path: out of memory for the statistics");
    bench_stage_stop(e, BENCH_STAGE_PATH, clk);
    for (int j = 0; j < count; j++)
        cao_destroy(ao[j]);
    comp_shader_destroy(&cs);
    if (!ctx_check("path frames", err, sizeof err)) {
        bench_log("bench: path: %s", err);
        ok = false;
    }
    return ok;
}

/* The presets of one G-buffer: plain, or with per-vertex curvature at one
 * smoothing; their views at the path's and the motion's size. */
typedef struct path_group {
    bool mesh;
    float smooth;
    bench_path_preset *members[BENCH_MAX_METHODS];
    int count;
} path_group;

static bool same_gbuffer(const path_group *g, const pipe_method *m)
{
    return g->mesh == m->mesh_source && (!g->mesh || g->smooth == m->smooth);
}

/* Times, then captures, one group's presets; its views made here (the
 * per-vertex curvature once, shared by both sizes). */
static bool run_group(bench_env *e, const scene *s, bench_motion *mo,
                      path_group *g)
{
    const bench_opts *o = e->o;
    char err[512];
    pipe_view tv, mv;
    bench_stage_clock clk = bench_stage_start(e);
    if (!pipe_view_create(s, o->path_width, o->path_height, true,
                          g->mesh ? g->smooth : -1.0f, &tv, err, sizeof err)) {
        bench_log("bench: path %s: %s", g->members[0]->m.spec, err);
        return false;
    }
    if (!pipe_view_create_like(s, &tv, mo->width, mo->height, false, &mv, err,
                               sizeof err)) {
        bench_log("bench: path %s: %s", g->members[0]->m.spec, err);
        pipe_view_destroy(&tv);
        return false;
    }
    bench_stage_stop(e, BENCH_STAGE_SETUP, clk);
    bool ok = time_path(e, s, &tv, g->members, g->count);
    bench_path_preset *alive[BENCH_MAX_METHODS];
    int n = 0;
    for (int j = 0; j < g->count; j++)
        if (!g->members[j]->failed)
            alive[n++] = g->members[j];
    ok = ok && (n == 0 || bench_motion_measure(e, mo, s, &mv, alive, n));
    pipe_view_destroy(&tv);
    pipe_view_destroy(&mv);
    return ok;
}

static void init_path_row(bench_row *r, const char *scene_name,
                          const pipe_method *m, const scene *s, int w, int h)
{
    bench_row_init(r);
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

/* The scene's presets, parsed and grouped by G-buffer; false after
 * logging why. */
static bool make_presets(const bench_env *e, const scene *s, const char *name,
                         bench_path_preset *ps, path_group *groups,
                         int *group_count)
{
    const bench_opts *o = e->o;
    size_t n = (size_t)o->path_frames;
    *group_count = 0;
    for (int i = 0; i < o->path_method_count; i++) {
        bench_path_preset *p = &ps[i];
        char err[512];
        if (!pipe_parse_method(o->path_methods[i], &p->m, err, sizeof err) ||
            p->m.kind != PIPE_KIND_AO) {
            bench_log("bench: path %s: %s", o->path_methods[i],
                      p->m.kind != PIPE_KIND_AO ? "not an AO method" : err);
            return false;
        }
        init_path_row(&p->row, name, &p->m, s, o->path_width, o->path_height);
        p->t_s = malloc(n * sizeof(double));
        p->frame_ms = malloc(n * sizeof(double));
        p->ao_ms = malloc(n * sizeof(double));
        p->gbuf_ms = malloc(n * sizeof(double));
        if (!p->t_s || !p->frame_ms || !p->ao_ms || !p->gbuf_ms) {
            bench_log("bench: path: out of memory");
            return false;
        }
        int g = 0;
        while (g < *group_count && !same_gbuffer(&groups[g], &p->m))
            g++;
        if (g == *group_count) {
            groups[g] =
                (path_group){.mesh = p->m.mesh_source, .smooth = p->m.smooth};
            (*group_count)++;
        }
        groups[g].members[groups[g].count++] = p;
    }
    return true;
}

/* The scene's rows and traces, in the presets' order, then the
 * reference's row. */
static bool add_rows(bench_env *e, const bench_motion *mo, const scene *s,
                     const char *name, const bench_path_preset *ps, int count)
{
    for (int i = 0; i < count; i++) {
        const bench_path_preset *p = &ps[i];
        if (p->failed)
            continue;
        int n = e->o->path_frames;
        bench_row *r = bench_add_row(&e->run);
        bench_path_trace *tr = r ? bench_add_trace(&e->run, n) : NULL;
        if (!tr) {
            if (r)
                e->run.count--;
            bench_log("bench: path: out of memory for the rows");
            return false;
        }
        *r = p->row;
        snprintf(tr->scene, sizeof tr->scene, "%s", r->scene);
        snprintf(tr->setting, sizeof tr->setting, "%s", p->m.spec);
        snprintf(tr->label, sizeof tr->label, "%s", r->label);
        memcpy(tr->t_s, p->t_s, (size_t)n * sizeof *tr->t_s);
        memcpy(tr->frame_ms, p->frame_ms, (size_t)n * sizeof *tr->frame_ms);
        memcpy(tr->ao_ms, p->ao_ms, (size_t)n * sizeof *tr->ao_ms);
    }
    bench_row *r = bench_add_row(&e->run);
    if (!r) {
        bench_log("bench: path: out of memory for the rows");
        return false;
    }
    pipe_method ref = {.kind = PIPE_KIND_RAYTRACE};
    snprintf(ref.spec, sizeof ref.spec, "raytrace:spp=%d", mo->ref_spp);
    init_path_row(r, name, &ref, s, mo->width, mo->height);
    bench_motion_reference_row(mo, r);
    return true;
}

static void free_presets(bench_path_preset *ps, int count)
{
    for (int i = 0; ps && i < count; i++) {
        free(ps[i].t_s);
        free(ps[i].frame_ms);
        free(ps[i].ao_ms);
        free(ps[i].gbuf_ms);
    }
    free(ps);
}

/* Every path preset on one scene: the reference, then group by group the
 * timing, motion and still frames, then the animation. */
static bool run_scene_paths(bench_env *e, const char *path)
{
    const bench_opts *o = e->o;
    scene s;
    scene_error se;
    if (!pipe_load_scene(path, &s, &se)) {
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
    double t0[BENCH_STAGE_COUNT];
    memcpy(t0, e->path_stage_s, sizeof t0);
    int count = o->path_method_count, group_count = 0;
    bench_path_preset *ps = calloc((size_t)(count > 0 ? count : 1), sizeof *ps);
    path_group *groups =
        calloc((size_t)(count > 0 ? count : 1), sizeof *groups);
    bench_motion mo;
    memset(&mo, 0, sizeof mo);
    bool ok = ps && groups && bench_motion_begin(e, &s, name, &mo) &&
              make_presets(e, &s, name, ps, groups, &group_count);
    for (int g = 0; ok && g < group_count; g++)
        ok = run_group(e, &s, &mo, &groups[g]);
    ok = ok && add_rows(e, &mo, &s, name, ps, count) &&
         bench_motion_finish(e, &mo);
    bench_motion_free(&mo);
    free_presets(ps, count);
    free(groups);
    scene_free(&s);
    log_stages(name, t0, e->path_stage_s);
    return ok;
}

void bench_run_paths(bench_env *e)
{
    const double zero[BENCH_STAGE_COUNT] = {0};
    for (int i = 0; i < e->o->scene_count; i++)
        if (!run_scene_paths(e, e->o->scenes[i]))
            bench_fail(e, e->o->scenes[i], "path", "",
                       "the path suite failed (the lines above say why)");
    log_stages("the suite", zero, e->path_stage_s);
}
