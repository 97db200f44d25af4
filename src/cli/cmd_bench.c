/* cmd_bench.c - `curvao bench`: every method and preset on every scene,
 * timed honestly and measured against the ray-traced reference; resolution
 * and radius sweeps; the stiff-case stability table; CSV/JSON/Markdown,
 * plots and comparison sheets.
 *
 * Timing (docs/DESIGN.md sections 5 and 8): llvmpipe's GL timer queries lie and
 * it drops full-screen draws that a later draw overwrites, so every pass is
 * timed with glFinish on both sides and CLOCK_MONOTONIC, frames alternate
 * between two output textures, and one texel of each frame is read back.
 * GL_TIME_ELAPSED is recorded only where it agrees with wall time on a
 * hardware renderer.
 */
#include "bench.h"
#include "bench_plot.h"
#include "bench_sheet.h"
#include "cli_cmds.h"
#include "pipeline.h"
#include "composite.h"
#include "glh.h"
#include "reference.h"
#include "util.h"
#include "img.h"
#include "vcurv.h"

#include <getopt.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/utsname.h>
#include <time.h>
#include <unistd.h>

/* Frames: a few to warm caches and compile lazily, then up to the count or
 * the time budget per measurement, whichever ends first, but never fewer
 * than BENCH_MIN_FRAMES. */
#define BENCH_WARMUP_FRAMES 3
#define BENCH_MIN_FRAMES 5
#define BENCH_MAX_FRAMES 64
/* Two clocks agree when within this share of each other. */
#define BENCH_TIMER_AGREEMENT 0.25

static const char *const k_default_scenes[] = {
    "bench/scenes/spheres.json", "bench/scenes/room.json",
    "bench/scenes/suzanne.json", "bench/scenes/dragon.json"};

/* Presets: the first of each method is its default, shown in the sheets. */
static const char *const k_full_methods[] = {"curv-ball",
                                             "curv-ball:est=div",
                                             "curv-ball:step=4",
                                             "curv-ball:step=auto",
                                             "curv-ball:source=mesh",
                                             "curv-cap",
                                             "curv-cap:step=auto",
                                             "curv-paper",
                                             "hbao",
                                             "hbao:dirs=8,steps=6",
                                             "hbao:dirs=4,steps=4,blur=2",
                                             "crytek",
                                             "crytek:samples=8",
                                             "gtao",
                                             "gtao:slices=4,steps=6",
                                             "gtao:slices=1,steps=2"};
static const char *const k_quick_methods[] = {"curv-ball",
                                              "curv-ball:est=div",
                                              "curv-ball:step=auto",
                                              "curv-ball:source=mesh",
                                              "curv-cap",
                                              "curv-paper",
                                              "hbao:dirs=8,steps=4",
                                              "crytek:samples=8",
                                              "gtao"};
/* The sweeps use one preset per family. */
static const char *const k_sweep_methods[] = {"floor",
                                              "curv-ball",
                                              "curv-ball:step=auto",
                                              "hbao:dirs=8,steps=6",
                                              "crytek:samples=8",
                                              "gtao"};
/* The sheets' panels (and the stiff set): each family's default, and the
 * curvature model with its taps at the scale of R. */
static const char *const k_sheet_methods[] = {
    "curv-ball", "curv-ball:step=auto",
    "curv-cap",  "curv-paper",
    "hbao",      "crytek",
    "gtao"};
static const double k_radius_factors[] = {0.25, 0.5, 1.0, 2.0, 4.0};

typedef struct bench_opts {
    const char *scenes[64];
    int scene_count;
    const char *methods[64];
    int method_count;
    const char *stiff_dir; /* NULL: no stability table */
    const char *out_dir, *images_dir;
    const char *run_id; /* NULL: the start time */
    int width, height;  /* the main resolution */
    int sizes[8][2];
    int size_count;
    bool quick, report_resources, sweeps, precompute;
    int frames;
    double seconds; /* per measurement */
    float target_stderr;
    int max_spp;
    ctx_backend backend;
} bench_opts;

typedef struct bench_env {
    const bench_opts *o;
    ctx *c;
    bench_run run;
    GLuint targets[2][2]; /* [size slot][alternate] */
} bench_env;

static void log_line(const char *fmt, ...)
    __attribute__((format(printf, 1, 2)));
static void log_line(const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    vfprintf(stderr, fmt, ap);
    va_end(ap);
    fputc('\n', stderr);
}

/* --- options ------------------------------------------------------------- */

static const char k_usage[] =
    "usage: curvao bench [options]\n"
    "\n"
    "Times every method and preset on every scene and measures its error\n"
    "against the ray-traced reference (cached); sweeps resolution and AO\n"
    "radius; runs the stiff scenes for the stability table. Writes\n"
    "OUT/results.csv, results.json, results.md and per-scene EXRs; plots and\n"
    "comparison sheets go to IMAGES.\n"
    "\n"
    "  --scene FILE        a scene (repeatable; default: the built-in four)\n"
    "  --method SPEC       a method preset (repeatable; default: all presets)\n"
    "  --size WxH          main resolution (default 1280x720; quick 480x270)\n"
    "  --sizes LIST        resolution sweep, e.g. 640x360,1920x1080\n"
    "  --no-sweeps         skip the resolution and radius sweeps\n"
    "  --no-precompute     skip timing the per-vertex curvature precompute\n"
    "                      (each scene, and the full dragon unless --quick)\n"
    "  --stiff DIR         stiff scenes (default bench/scenes/stiff)\n"
    "  --no-stiff          skip the stability table\n"
    "  --id ID             run id in every row (default: the start time,\n"
    "                      YYYYmmdd-HHMMSS)\n"
    "  --out DIR           results (default bench/results/<run id>)\n"
    "  --images DIR        plots and sheets (default OUT/images)\n"
    "  --frames N          timed frames per measurement (default 30)\n"
    "  --seconds S         time budget per measurement (default 1.5)\n"
    "  --target-stderr E   reference accuracy (default 0.01; quick 0.02)\n"
    "  --backend NAME      egl (default) or osmesa\n"
    "  --quick             small sizes, fewer presets and frames (CI)\n"
    "  --report-resources  print passes, programs and bytes per method\n"
    "  --help              this text\n";

static bool parse_sizes(const char *list, bench_opts *o)
{
    char buf[256];
    snprintf(buf, sizeof buf, "%s", list);
    o->size_count = 0;
    for (char *s = strtok(buf, ","); s; s = strtok(NULL, ",")) {
        if (o->size_count == 8 ||
            !util_parse_size(s, &o->sizes[o->size_count][0],
                            &o->sizes[o->size_count][1]))
            return false;
        o->size_count++;
    }
    return o->size_count > 0;
}

static void set_defaults(bench_opts *o)
{
    if (o->scene_count == 0)
        for (size_t i = 0;
             i < sizeof k_default_scenes / sizeof *k_default_scenes; i++)
            o->scenes[o->scene_count++] = k_default_scenes[i];
    if (o->method_count == 0) {
        const char *const *m = o->quick ? k_quick_methods : k_full_methods;
        size_t n = o->quick ? sizeof k_quick_methods / sizeof *m
                            : sizeof k_full_methods / sizeof *m;
        for (size_t i = 0; i < n; i++)
            o->methods[o->method_count++] = m[i];
    }
    if (o->width == 0) {
        o->width = o->quick ? 480 : 1280;
        o->height = o->quick ? 270 : 720;
    }
    if (o->size_count == 0)
        parse_sizes(o->quick ? "240x135,480x270,960x540"
                             : "640x360,1280x720,1920x1080,3840x2160",
                    o);
    if (o->frames == 0)
        o->frames = o->quick ? 8 : 30;
    if (o->seconds == 0)
        o->seconds = o->quick ? 0.5 : 1.5;
    if (o->target_stderr == 0)
        o->target_stderr = o->quick ? 0.02f : 0.01f;
    o->max_spp = o->quick ? 256 : 1024;
}

static int parse_args(int argc, char **argv, bench_opts *o)
{
    static const struct option longs[] = {
        {"scene", required_argument, NULL, 's'},
        {"method", required_argument, NULL, 'm'},
        {"size", required_argument, NULL, 'z'},
        {"sizes", required_argument, NULL, 'Z'},
        {"no-sweeps", no_argument, NULL, 'W'},
        {"no-precompute", no_argument, NULL, 'P'},
        {"stiff", required_argument, NULL, 'S'},
        {"no-stiff", no_argument, NULL, 'N'},
        {"out", required_argument, NULL, 'o'},
        {"id", required_argument, NULL, 'I'},
        {"images", required_argument, NULL, 'i'},
        {"frames", required_argument, NULL, 'f'},
        {"seconds", required_argument, NULL, 't'},
        {"target-stderr", required_argument, NULL, 'e'},
        {"backend", required_argument, NULL, 'b'},
        {"quick", no_argument, NULL, 'q'},
        {"report-resources", no_argument, NULL, 'r'},
        {"help", no_argument, NULL, 'h'},
        {NULL, 0, NULL, 0}};
    memset(o, 0, sizeof *o);
    o->stiff_dir = "bench/scenes/stiff";
    o->sweeps = true;
    o->precompute = true;
    char err[512], *end;
    int c;
    optind = 1;
    int idx = 0;
    while ((c = getopt_long(argc, argv, "", longs, &idx)) != -1) {
        bool bad = false;
        pipe_method m;
        switch (c) {
        case 's':
            bad = o->scene_count == 64;
            if (!bad)
                o->scenes[o->scene_count++] = optarg;
            break;
        case 'm':
            if (!pipe_parse_method(optarg, &m, err, sizeof err) ||
                m.kind != PIPE_KIND_AO) {
                fprintf(stderr, "curvao bench: %s\n",
                        m.kind != PIPE_KIND_AO
                            ? "--method: raytrace is the reference, not a row"
                            : err);
                return CLI_USAGE;
            }
            bad = o->method_count == 64;
            if (!bad)
                o->methods[o->method_count++] = optarg;
            break;
        case 'z': bad = !util_parse_size(optarg, &o->width, &o->height); break;
        case 'Z': bad = !parse_sizes(optarg, o); break;
        case 'W': o->sweeps = false; break;
        case 'P': o->precompute = false; break;
        case 'S': o->stiff_dir = optarg; break;
        case 'N': o->stiff_dir = NULL; break;
        case 'o': o->out_dir = optarg; break;
        case 'I':
            o->run_id = optarg;
            bad = !*optarg || strlen(optarg) >= sizeof(((bench_run *)0)->id);
            break;
        case 'i': o->images_dir = optarg; break;
        case 'f':
            o->frames = (int)strtol(optarg, &end, 10);
            bad = *end || o->frames < 1 || o->frames > BENCH_MAX_FRAMES;
            break;
        case 't':
            o->seconds = strtod(optarg, &end);
            bad = *end || !(o->seconds > 0);
            break;
        case 'e':
            o->target_stderr = strtof(optarg, &end);
            bad = *end || !(o->target_stderr > 0);
            break;
        case 'b': bad = !ctx_backend_from_name(optarg, &o->backend); break;
        case 'q': o->quick = true; break;
        case 'r': o->report_resources = true; break;
        case 'h': fputs(k_usage, stdout); return -1;
        default: fputs(k_usage, stderr); return CLI_USAGE;
        }
        if (bad) {
            fprintf(stderr, "curvao bench: --%s: bad value \"%s\"\n%s",
                    longs[idx].name, optarg, k_usage);
            return CLI_USAGE;
        }
    }
    if (optind < argc) {
        fprintf(stderr, "curvao bench: unexpected argument \"%s\"\n",
                argv[optind]);
        return CLI_USAGE;
    }
    set_defaults(o);
    return CLI_OK;
}

/* --- helpers ---------------------------------------------------------------
 */

static void scene_stem(const char *path, char *out, size_t n)
{
    const char *base = strrchr(path, '/');
    base = base ? base + 1 : path;
    snprintf(out, n, "%s", base);
    char *dot = strrchr(out, '.');
    if (dot)
        *dot = '\0';
}

/* A file-name-safe version of a method spec. */
static void safe_name(const char *spec, char *out, size_t n)
{
    snprintf(out, n, "%s", spec);
    for (char *p = out; *p; p++)
        if (*p == ':' || *p == ',' || *p == '=' || *p == '/')
            *p = *p == ':' ? '_' : (*p == '=' ? '-' : '_');
}

static float *alloc_image(int w, int h, int c)
{
    return calloc((size_t)w * (size_t)h * (size_t)c, sizeof(float));
}

/* Median depth of the geometry pixels, for the radius in pixels. */
static double median_depth(const float *depth, size_t n)
{
    double *d = malloc(n * sizeof *d);
    int count = 0;
    for (size_t i = 0; d && i < n; i++)
        if (depth[i] > 0)
            d[count++] = depth[i];
    bench_stat s = count ? bench_stat_of(d, count) : (bench_stat){1, 1, 1, 0};
    free(d);
    return s.median;
}

/* --- timing ----------------------------------------------------------------
 */

typedef struct timing {
    bench_stat ao, blur, total, frame, gbuffer;
    double gl_timer_ms;
} timing;

/* A 1-texel read of the frame's output: the frame must really have been
 * drawn (llvmpipe skips overwritten work). */
static float consume(GLuint tex, int w, int h)
{
    float px = 0;
    glGetTextureSubImage(tex, 0, w / 2, h / 2, 0, 1, 1, 1, GL_RED, GL_FLOAT,
                         sizeof px, &px);
    return px;
}

static double gl_timer_median(cao_context *ao, cao_frame *f, double wall_ms,
                              const ctx *c)
{
    if (ctx_is_software(c))
        return -1; /* GL_TIME_ELAPSED is not wall time on llvmpipe */
    double ms[8];
    GLuint q;
    glCreateQueries(GL_TIME_ELAPSED, 1, &q);
    for (int i = 0; i < 8; i++) {
        glBeginQuery(GL_TIME_ELAPSED, q);
        cao_render(ao, f);
        glEndQuery(GL_TIME_ELAPSED);
        GLuint64 ns = 0;
        glGetQueryObjectui64v(q, GL_QUERY_RESULT, &ns);
        ms[i] = (double)ns * 1e-6;
    }
    glDeleteQueries(1, &q);
    bench_stat s = bench_stat_of(ms, 8);
    return fabs(s.median - wall_ms) <= BENCH_TIMER_AGREEMENT * wall_ms
               ? s.median
               : -1;
}

static timing time_method(bench_env *e, cao_context *ao, const pipe_view *v,
                          const GLuint targets[2])
{
    const bench_opts *o = e->o;
    double ao_ms[BENCH_MAX_FRAMES], blur_ms[BENCH_MAX_FRAMES];
    double frame_ms[BENCH_MAX_FRAMES], gbuf_ms[BENCH_MAX_FRAMES];
    double total_ms[BENCH_MAX_FRAMES];
    int n = 0, passes = cao_pass_count(ao);
    bool has_blur = false;
    cao_frame f = pipe_frame(v);
    volatile float sink = 0;
    double start = 0;
    for (int i = 0; n < o->frames; i++) {
        if (i == BENCH_WARMUP_FRAMES)
            start = util_now_s();
        f.output_texture = targets[i & 1];
        glFinish();
        double t0 = util_now_s();
        gbuf_draw(&v->gbuffer, v->view, v->proj);
        glFinish();
        double t1 = util_now_s(), a = 0, b = 0;
        for (int p = 0; p < passes; p++) {
            double tp = util_now_s();
            cao_render_passes(ao, &f, p, 1);
            glFinish();
            double dt = util_now_s() - tp;
            if (cao_pass_kind_of(ao, p) == CAO_PASS_BLUR) {
                b += dt;
                has_blur = true;
            } else {
                a += dt;
            }
        }
        sink += consume(targets[i & 1], v->width, v->height);
        if (i < BENCH_WARMUP_FRAMES)
            continue;
        gbuf_ms[n] = 1e3 * (t1 - t0);
        ao_ms[n] = 1e3 * a;
        blur_ms[n] = 1e3 * b;
        total_ms[n] = 1e3 * (a + b);
        frame_ms[n] = 1e3 * (t1 - t0 + a + b);
        n++;
        if (n >= BENCH_MIN_FRAMES && util_now_s() - start > o->seconds)
            break;
    }
    (void)sink;
    timing t;
    t.ao = bench_stat_of(ao_ms, n);
    t.blur = has_blur ? bench_stat_of(blur_ms, n) : (bench_stat){0, 0, 0, 0};
    t.total = bench_stat_of(total_ms, n);
    t.frame = bench_stat_of(frame_ms, n);
    t.gbuffer = bench_stat_of(gbuf_ms, n);
    f.output_texture = targets[0];
    t.gl_timer_ms = gl_timer_median(ao, &f, t.total.median, e->c);
    return t;
}

/* --- one measured method ---------------------------------------------------
 */

typedef struct scene_data {
    const char *path;
    char name[64];
    scene s;
    int w, h;
    pipe_view view; /* plain G-buffer (with albedo, for the Lambert panel) */
    pipe_view
        mesh_view; /* with per-vertex curvature; only if a preset needs it */
    bool has_mesh_view;
    ref_image ref;
    ref_stats ref_stats;
    float *depth; /* raster depth, top row first */
    unsigned char *geometry, *edge;
    double radius_px;
    bench_stat floor;
} scene_data;

static void fill_error(bench_row *r, const float *ao, const scene_data *sd)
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

/* r comes from bench_add_row: zeroed, with the n/a fields at -1. */
static void init_row(bench_row *r, bench_kind kind, const scene_data *sd,
                     const char *spec, int w, int h)
{
    r->kind = kind;
    snprintf(r->scene, sizeof r->scene, "%s", sd->name);
    snprintf(r->setting, sizeof r->setting, "%s", spec);
    snprintf(r->method, sizeof r->method, "%.*s", (int)strcspn(spec, ":"),
             spec);
    snprintf(r->label, sizeof r->label, "%s", spec);
    r->width = w;
    r->height = h;
}

static void fill_timing(bench_row *r, const timing *t, const bench_stat *floor)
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
}

/* Creates the method on a view, times it, and (if ao_out) reads the AO of
 * the last frame, top row first. */
static bool measure(bench_env *e, const scene_data *sd, const pipe_view *v,
                    const char *spec, float radius_scale, int slot, timing *t,
                    float **ao_out)
{
    pipe_method m;
    char err[512];
    if (!pipe_parse_method(spec, &m, err, sizeof err)) {
        log_line("bench: %s", err);
        return false;
    }
    scene s = sd->s; /* shallow: only the radius changes */
    s.ao_radius *= radius_scale;
    cao_context *ao = NULL;
    if (pipe_create_ao(&m, &s, v, e->c, &ao) != CAO_OK) {
        log_line("bench: %s: %s", spec, cao_last_error(ao));
        cao_destroy(ao);
        return false;
    }
    if (e->o->report_resources)
        pipe_print_resources(spec, ao, v);
    *t = time_method(e, ao, v, e->targets[slot]);
    if (ao_out) {
        *ao_out = alloc_image(v->width, v->height, 1);
        /* Every timed frame renders the same image (and there are more
           than two), so either target holds it. */
        if (*ao_out)
            comp_read(e->targets[slot][0], GL_RED, v->width, v->height, 1,
                      *ao_out);
    }
    cao_destroy(ao);
    if (ctx_check(spec, err, sizeof err))
        return true;
    log_line("bench: %s", err);
    return false;
}

/* --- scenes ----------------------------------------------------------------
 */

/* Output targets: R16F (the library's own format) for timing; the stiff
 * runs use R32F so the table shows the passes' arithmetic, not R16F steps. */
static void make_targets(bench_env *e, int slot, int w, int h, GLenum format)
{
    for (int i = 0; i < 2; i++) {
        if (e->targets[slot][i])
            glDeleteTextures(1, &e->targets[slot][i]);
        e->targets[slot][i] = glh_texture(format, w, h);
    }
}

static bool load_scene(bench_env *e, const char *path, int w, int h,
                       float target_stderr, scene_data *sd)
{
    char err[1024];
    scene_error se;
    memset(sd, 0, sizeof *sd);
    sd->path = path;
    sd->w = w;
    sd->h = h;
    scene_stem(path, sd->name, sizeof sd->name);
    if (!scene_load(path, &sd->s, &se)) {
        log_line("bench: %s", se.msg);
        return false;
    }
    log_line("bench: %s: %u triangles (mesh load %.2f s)", sd->name,
             sd->s.mesh.index_count / 3, sd->s.mesh_load_s);
    ref_desc rd = {0};
    rd.width = w;
    rd.height = h;
    rd.spp = e->o->max_spp;
    rd.target_stderr = target_stderr;
    rd.cache_dir = ref_cache_dir();
    if (!ref_render(&sd->s, &rd, &sd->ref, &sd->ref_stats, err, sizeof err)) {
        log_line("bench: %s: reference: %s", sd->name, err);
        return false;
    }
    log_line("bench: %s: reference %s (key %s, %.2f Mrays/s)", sd->name,
             sd->ref_stats.from_cache ? "from cache" : "traced",
             sd->ref_stats.cache_key, sd->ref_stats.mrays_per_s);
    /* No albedo: the timed frames carry only what AO needs. */
    if (!pipe_view_create(&sd->s, w, h, false, -1, &sd->view, err, sizeof err)) {
        log_line("bench: %s: %s", sd->name, err);
        return false;
    }
    size_t n = (size_t)w * (size_t)h;
    sd->depth = alloc_image(w, h, 1);
    comp_read(sd->view.gbuffer.depth_tex, GL_RED, w, h, 1, sd->depth);
    sd->geometry = bench_geometry_mask(sd->depth, sd->ref.depth, n);
    sd->edge = bench_edge_band(sd->depth, w, h, BENCH_EDGE_BAND_PX);
    sd->radius_px = sd->s.ao_radius * 0.5 * h * sd->view.proj[5] /
                    median_depth(sd->depth, n);
    return true;
}

static bool ensure_mesh_view(scene_data *sd, float smooth)
{
    if (sd->has_mesh_view)
        return true;
    char err[1024];
    if (!pipe_view_create(&sd->s, sd->w, sd->h, false, smooth, &sd->mesh_view,
                         err, sizeof err)) {
        log_line("bench: %s: %s", sd->name, err);
        return false;
    }
    sd->has_mesh_view = true;
    log_line("bench: %s: per-vertex curvature %.3f s for %u vertices", sd->name,
             sd->mesh_view.vcurv_s, sd->s.mesh.vertex_count);
    return true;
}

static void free_scene(scene_data *sd)
{
    pipe_view_destroy(&sd->view);
    if (sd->has_mesh_view)
        pipe_view_destroy(&sd->mesh_view);
    ref_image_free(&sd->ref);
    free(sd->depth);
    free(sd->geometry);
    free(sd->edge);
    scene_free(&sd->s);
}

static void write_single_images(const bench_env *e, const scene_data *sd,
                                const char *spec, const float *ao)
{
    char dir[1024], name[192], err[512];
    safe_name(spec, name, sizeof name);
    snprintf(dir, sizeof dir, "%s/%s/%s", e->run.dir, sd->name, name);
    size_t n = (size_t)sd->w * (size_t)sd->h;
    float *diff = alloc_image(sd->w, sd->h, 1);
    if (!diff)
        return;
    for (size_t i = 0; i < n; i++)
        diff[i] = sd->geometry[i] ? ao[i] - sd->ref.ao[i] : NAN;
    char path[1280];
    snprintf(path, sizeof path, "%s/error.png", dir);
    if (!util_make_dirs(dir, err, sizeof err) ||
        !img_write_in(dir, "ao.exr", sd->w, sd->h, 1, ao, err, sizeof err) ||
        !img_write_in(dir, "ao.png", sd->w, sd->h, 1, ao, err, sizeof err) ||
        !bench_write_error_png(path, diff, sd->edge, sd->w, sd->h, err,
                               sizeof err))
        log_line("bench: %s", err);
    free(diff);
}

static void write_scene_inputs(const bench_env *e, const scene_data *sd)
{
    char dir[1024], err[512];
    snprintf(dir, sizeof dir, "%s/%s/reference", e->run.dir, sd->name);
    if (!util_make_dirs(dir, err, sizeof err) ||
        !ref_write_dir(&sd->ref, dir, err, sizeof err) ||
        !img_write_in(dir, "raster_depth.exr", sd->w, sd->h, 1, sd->depth,
                         err, sizeof err))
        log_line("bench: %s", err);
}

typedef struct sheet_images {
    float *lambert;
    float *ao[sizeof k_sheet_methods / sizeof *k_sheet_methods];
    const char *spec[sizeof k_sheet_methods / sizeof *k_sheet_methods];
} sheet_images;

/* The sheet panel a preset fills: its exact entry in k_sheet_methods, or
 * else (quick runs measure other presets) the first preset of a family
 * whose bare name is listed. */
static int sheet_index(const char *spec)
{
    enum { N = sizeof k_sheet_methods / sizeof *k_sheet_methods };
    for (int i = 0; i < N; i++)
        if (strcmp(spec, k_sheet_methods[i]) == 0)
            return i;
    if (strstr(spec, "source=mesh") || strstr(spec, "step=auto"))
        return -1;
    size_t n = strcspn(spec, ":");
    for (int i = 0; i < N; i++)
        if (strlen(k_sheet_methods[i]) == n &&
            strncmp(spec, k_sheet_methods[i], n) == 0)
            return i;
    return -1;
}

static void write_sheet(const bench_env *e, const scene_data *sd,
                        sheet_images *si)
{
    enum { N = sizeof k_sheet_methods / sizeof *k_sheet_methods };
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
        errors[i] = alloc_image(sd->w, sd->h, 1);
        for (size_t p = 0; errors[i] && p < n; p++)
            errors[i][p] = sd->geometry[p] ? si->ao[i][p] - sd->ref.ao[p] : NAN;
        panels[count++] =
            (bench_panel){si->spec[i], si->ao[i], NULL, errors[i]};
    }
    char path[1024], work[1024], err[512];
    snprintf(path, sizeof path, "%s/sheet_%s.png", e->o->images_dir, sd->name);
    snprintf(work, sizeof work, "%s/%s/sheet", e->run.dir, sd->name);
    if (!util_make_dirs(work, err, sizeof err) ||
        !bench_write_sheet(path, sd->name, sd->w, sd->h, panels, count,
                           sd->edge, work, err, sizeof err))
        log_line("bench: sheet %s: %s", sd->name, err);
    else
        log_line("bench: wrote %s", path);
    for (int i = 0; i < N; i++)
        free(errors[i]);
}

/* The sheet's Lambert panel, from a G-buffer with albedo made for it alone
 * (the timed G-buffer has none). */
static float *lambert_image(const scene_data *sd)
{
    char err[1024];
    pipe_view v;
    float *rgb = alloc_image(sd->w, sd->h, 3);
    if (!rgb ||
        !pipe_view_create(&sd->s, sd->w, sd->h, true, -1, &v, err, sizeof err)) {
        free(rgb);
        return NULL;
    }
    if (!comp_shade(&v.gbuffer, 0, rgb, err, sizeof err)) {
        log_line("bench: %s", err);
        free(rgb);
        rgb = NULL;
    }
    pipe_view_destroy(&v);
    return rgb;
}

static void run_main_rows(bench_env *e, scene_data *sd)
{
    const bench_opts *o = e->o;
    timing t;
    make_targets(e, 0, sd->w, sd->h, GL_R16F);
    if (!measure(e, sd, &sd->view, "floor", 1, 0, &t, NULL))
        return;
    sd->floor = t.ao;
    bench_row *r = bench_add_row(&e->run);
    init_row(r, BENCH_KIND_MAIN, sd, "floor", sd->w, sd->h);
    r->radius_world = sd->s.ao_radius;
    r->radius_px = sd->radius_px;
    fill_timing(r, &t, &sd->floor);
    sheet_images si = {0};
    si.lambert = lambert_image(sd);
    char err[512];
    for (int i = 0; i < o->method_count; i++) {
        const char *spec = o->methods[i];
        bool mesh = strstr(spec, "source=mesh") != NULL;
        pipe_method m;
        pipe_parse_method(spec, &m, err, sizeof err);
        if (mesh && !ensure_mesh_view(sd, m.smooth))
            continue;
        float *ao = NULL;
        if (!measure(e, sd, mesh ? &sd->mesh_view : &sd->view, spec, 1, 0, &t,
                     &ao))
            continue;
        r = bench_add_row(&e->run);
        init_row(r, BENCH_KIND_MAIN, sd, spec, sd->w, sd->h);
        r->radius_world = sd->s.ao_radius;
        r->radius_px = sd->radius_px;
        fill_timing(r, &t, &sd->floor);
        fill_error(r, ao, sd);
        if (mesh)
            r->precompute_ms = 1e3 * sd->mesh_view.vcurv_s;
        log_line("bench: %-10s %-28s %8.2f ms (x%.1f floor)  RMSE %.4f  edge "
                 "RMSE %.4f",
                 sd->name, spec, r->total.median, r->ratio_to_floor,
                 r->all.rmse, r->edge.rmse);
        write_single_images(e, sd, spec, ao);
        int k = sheet_index(spec);
        if (k >= 0 && !si.ao[k]) {
            si.ao[k] = ao;
            si.spec[k] = spec;
        } else
            free(ao);
    }
    write_scene_inputs(e, sd);
    write_sheet(e, sd, &si);
    free(si.lambert);
    for (size_t k = 0; k < sizeof si.ao / sizeof *si.ao; k++)
        free(si.ao[k]);
}

/* Time of each sweep method at other resolutions (no error: the reference
 * is at the main resolution). */
static void run_resolution_sweep(bench_env *e, scene_data *sd)
{
    for (int s = 0; s < e->o->size_count; s++) {
        int w = e->o->sizes[s][0], h = e->o->sizes[s][1];
        pipe_view v;
        char err[1024];
        if (!pipe_view_create(&sd->s, w, h, false, -1, &v, err, sizeof err)) {
            log_line("bench: %s", err);
            continue;
        }
        make_targets(e, 1, w, h, GL_R16F);
        bench_stat floor = {0, 0, 0, 0};
        for (size_t i = 0; i < sizeof k_sweep_methods / sizeof *k_sweep_methods;
             i++) {
            timing t;
            if (!measure(e, sd, &v, k_sweep_methods[i], 1, 1, &t, NULL))
                continue;
            if (i == 0)
                floor = t.ao;
            bench_row *r = bench_add_row(&e->run);
            init_row(r, BENCH_KIND_RESOLUTION, sd, k_sweep_methods[i], w, h);
            r->radius_world = sd->s.ao_radius;
            r->radius_px = sd->radius_px * h / sd->h;
            fill_timing(r, &t, &floor);
            log_line("bench: %dx%d %-22s %8.2f ms", w, h, k_sweep_methods[i],
                     r->total.median);
        }
        pipe_view_destroy(&v);
    }
}

/* Time against the AO radius in pixels at the main resolution. */
static void run_radius_sweep(bench_env *e, scene_data *sd)
{
    for (size_t f = 0; f < sizeof k_radius_factors / sizeof *k_radius_factors;
         f++) {
        for (size_t i = 1; i < sizeof k_sweep_methods / sizeof *k_sweep_methods;
             i++) {
            timing t;
            float scale = (float)k_radius_factors[f];
            if (!measure(e, sd, &sd->view, k_sweep_methods[i], scale, 0, &t,
                         NULL))
                continue;
            bench_row *r = bench_add_row(&e->run);
            init_row(r, BENCH_KIND_RADIUS, sd, k_sweep_methods[i], sd->w,
                     sd->h);
            r->radius_world = sd->s.ao_radius * scale;
            r->radius_px = sd->radius_px * scale;
            fill_timing(r, &t, &sd->floor);
            log_line("bench: R x%.2f (%.0f px) %-22s %8.2f ms", scale,
                     r->radius_px, k_sweep_methods[i], r->total.median);
        }
    }
}

/* --- stiff cases ------------------------------------------------------------
 */

/* The stiff set: scale_1 is the base that the scaled copies must match. */
static const char *const k_stiff_scenes[] = {
    "scale_1",  "scale_1e-4", "scale_1e4", "near_far",   "plane_80",
    "plane_89", "plane_89_9", "thin",      "coincident", "degenerate"};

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

static void run_stiff(bench_env *e)
{
    enum { M = sizeof k_sheet_methods / sizeof *k_sheet_methods };
    int w = e->o->quick ? 240 : 640, h = e->o->quick ? 135 : 360;
    float *base[M] = {0};
    unsigned char *base_mask = NULL;
    make_targets(e, 0, w, h, GL_R32F);
    for (size_t s = 0; s < sizeof k_stiff_scenes / sizeof *k_stiff_scenes;
         s++) {
        char path[1024];
        snprintf(path, sizeof path, "%s/%s.json", e->o->stiff_dir,
                 k_stiff_scenes[s]);
        scene_data sd;
        if (!load_scene(e, path, w, h, 0.02f, &sd)) {
            free_scene(&sd);
            continue;
        }
        bool scaled = strncmp(sd.name, "scale_1e", 8) == 0;
        size_t n = (size_t)w * (size_t)h;
        for (int i = 0; i < M; i++) {
            timing t;
            float *ao = NULL;
            if (!measure(e, &sd, &sd.view, k_sheet_methods[i], 1, 0, &t, &ao))
                continue;
            bench_row *r = bench_add_row(&e->run);
            init_row(r, BENCH_KIND_STIFF, &sd, k_sheet_methods[i], w, h);
            r->radius_world = sd.s.ao_radius;
            r->radius_px = sd.radius_px;
            fill_timing(r, &t, &t.ao);
            fill_error(r, ao, &sd);
            if (scaled && base[i] && base_mask)
                abs_change(ao, base[i], sd.geometry, base_mask, n,
                           &r->scale_change, &r->scale_change_mean);
            if (strcmp(sd.name, "scale_1") == 0) {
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
        free_scene(&sd);
    }
    for (int i = 0; i < M; i++)
        free(base[i]);
    free(base_mask);
}

/* --- per-vertex precompute ------------------------------------------------ */

/* The full Stanford dragon (871k triangles) is timed for the precompute
 * alone: rendering it in every timing loop would only slow the run. */
#define BENCH_FULL_DRAGON_SCENE "bench/scenes/dragon_full.json"

static double time_vcurv(const scene *s, float smooth, float *k)
{
    const scene_mesh *m = &s->mesh;
    vcurv_mesh vm = {m->positions, m->normals, m->indices, m->vertex_count,
                     m->index_count};
    vcurv_desc d = {smooth, 0};
    vcurv_stats st;
    char err[256];
    if (!vcurv_compute(&vm, &d, k, &st, err, sizeof err)) {
        log_line("bench: per-vertex curvature: %s", err);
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
    if (!scene_load(path, &s, &se)) {
        log_line("bench: precompute: %s", se.msg);
        return;
    }
    float *k = malloc(2 * sizeof(float) * s.mesh.vertex_count);
    bench_precompute *p = &e->run.precompute[e->run.precompute_count];
    memset(p, 0, sizeof *p);
    scene_stem(path, p->scene, sizeof p->scene);
    p->triangles = s.mesh.index_count / 3;
    p->vertices = s.mesh.vertex_count;
    p->load_s = s.mesh_load_s;
    p->smooth_radius = 0.25 * s.ao_radius; /* the CLI's default smoothing */
    p->threads = (int)sysconf(_SC_NPROCESSORS_ONLN);
    if (k) {
        p->vcurv_s = time_vcurv(&s, 0, k);
        p->vcurv_smooth_s = time_vcurv(&s, (float)p->smooth_radius, k);
        e->run.precompute_count++;
        log_line("bench: %s: %u triangles, mesh load %.3f s, per-vertex "
                 "curvature %.3f s (smoothed %.3f s)",
                 p->scene, p->triangles, p->load_s, p->vcurv_s,
                 p->vcurv_smooth_s);
    }
    free(k);
    scene_free(&s);
}

/* --- run -------------------------------------------------------------------
 */

static void describe_machine(bench_run *run, const ctx *c, ctx_backend b)
{
    struct utsname u;
    char model[128] = "";
    FILE *f = fopen("/proc/cpuinfo", "r");
    char line[256];
    while (f && fgets(line, sizeof line, f))
        if (strncmp(line, "model name", 10) == 0) {
            char *colon = strchr(line, ':');
            snprintf(model, sizeof model, "%.127s", colon ? colon + 2 : line);
            model[strcspn(model, "\n")] = '\0';
            break;
        }
    if (f)
        fclose(f);
    uname(&u);
    snprintf(run->machine, sizeof run->machine, "%s, %ld cores, %s", model,
             sysconf(_SC_NPROCESSORS_ONLN), u.machine);
    snprintf(run->renderer, sizeof run->renderer, "%s", ctx_renderer(c));
    snprintf(run->backend, sizeof run->backend, "%s", ctx_backend_name(b));
}

typedef bool (*report_writer)(const bench_run *run, const char *path, char *err,
                              size_t errlen);

/* Writes run->dir/name with the writer; a failure is logged, not fatal for
 * the other reports. */
static bool write_report(const bench_run *run, const char *name,
                         report_writer write)
{
    char path[1024], err[512];
    snprintf(path, sizeof path, "%s/%s", run->dir, name);
    if (write(run, path, err, sizeof err))
        return true;
    log_line("bench: %s", err);
    return false;
}

static bool write_reports(bench_env *e)
{
    bool ok = write_report(&e->run, "results.csv", bench_write_csv);
    ok = write_report(&e->run, "results.json", bench_write_json) && ok;
    ok = write_report(&e->run, "results.md", bench_write_markdown) && ok;
    char err[512];
    if (!bench_plot_all(&e->run, e->o->images_dir, err, sizeof err)) {
        log_line("bench: plots: %s", err);
        ok = false;
    }
    bench_print_markdown(&e->run, stdout);
    log_line("bench: results in %s, plots and sheets in %s", e->run.dir,
             e->o->images_dir);
    return ok;
}

static int run_bench(bench_opts *o)
{
    bench_env e;
    memset(&e, 0, sizeof e);
    e.o = o;
    char err[1024];
    time_t now = time(NULL);
    if (o->run_id)
        snprintf(e.run.id, sizeof e.run.id, "%s", o->run_id);
    else
        strftime(e.run.id, sizeof e.run.id, "%Y%m%d-%H%M%S", localtime(&now));
    if (o->out_dir)
        snprintf(e.run.dir, sizeof e.run.dir, "%s", o->out_dir);
    else
        snprintf(e.run.dir, sizeof e.run.dir, "bench/results/%s", e.run.id);
    static char images[1024];
    if (!o->images_dir) {
        snprintf(images, sizeof images, "%s/images", e.run.dir);
        o->images_dir = images;
    }
    if (!util_make_dirs(e.run.dir, err, sizeof err) ||
        !util_make_dirs(o->images_dir, err, sizeof err) ||
        !ctx_create(o->backend, &e.c, err, sizeof err)) {
        log_line("curvao bench: %s", err);
        return CLI_FAILED;
    }
    describe_machine(&e.run, e.c, o->backend);
    log_line("bench: %s on %s (%s backend)", e.run.machine, e.run.renderer,
             e.run.backend);
    double t0 = util_now_s();
    for (int i = 0; i < o->scene_count; i++) {
        scene_data sd;
        if (load_scene(&e, o->scenes[i], o->width, o->height, o->target_stderr,
                       &sd)) {
            run_main_rows(&e, &sd);
            if (i == 0 && o->sweeps) {
                run_resolution_sweep(&e, &sd);
                run_radius_sweep(&e, &sd);
            }
        }
        free_scene(&sd);
    }
    if (o->stiff_dir)
        run_stiff(&e);
    if (o->precompute) {
        for (int i = 0; i < o->scene_count; i++)
            run_precompute(&e, o->scenes[i]);
        if (!o->quick && access(BENCH_FULL_DRAGON_SCENE, R_OK) == 0)
            run_precompute(&e, BENCH_FULL_DRAGON_SCENE);
    }
    bool ok = write_reports(&e);
    log_line("bench: %zu rows in %.0f s", e.run.count, util_now_s() - t0);
    for (int s = 0; s < 2; s++)
        glDeleteTextures(2, e.targets[s]);
    bench_run_free(&e.run);
    ctx_destroy(e.c);
    return ok ? CLI_OK : CLI_FAILED;
}

int cli_cmd_bench(int argc, char **argv)
{
    bench_opts o;
    int rc = parse_args(argc, argv, &o);
    if (rc != CLI_OK)
        return rc < 0 ? CLI_OK : rc;
    return run_bench(&o);
}
