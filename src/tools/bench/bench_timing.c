/* bench_timing.c - timing a method honestly (docs/DESIGN.md sections 5
 * and 8).
 *
 * llvmpipe's GL timer queries lie and it drops full-screen draws that a
 * later draw overwrites, so every pass is timed with glFinish on both sides
 * and CLOCK_MONOTONIC, frames alternate between two output textures, and one
 * texel of each frame is read back. GL_TIME_ELAPSED is recorded only where
 * it agrees with wall time on a hardware renderer.
 */
#include "bench_internal.h"
#include "util.h"

#include <math.h>
#include <string.h>

/* Frames: a few to warm caches and compile lazily, then up to the count or
 * the time budget per measurement, whichever ends first, but never fewer
 * than BENCH_MIN_FRAMES. */
#define BENCH_WARMUP_FRAMES 3
#define BENCH_MIN_FRAMES 5
/* Two clocks agree when within this share of each other. */
#define BENCH_TIMER_AGREEMENT 0.25

/* Output targets: R16F (the library's own format) for timing; the stiff
 * runs use R32F so the table shows the passes' arithmetic, not R16F steps. */
void bench_make_targets(bench_env *e, int slot, int w, int h, GLenum format)
{
    for (int i = 0; i < 2; i++) {
        if (e->targets[slot][i])
            glDeleteTextures(1, &e->targets[slot][i]);
        e->targets[slot][i] = glh_texture(format, w, h);
    }
}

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

/* Appends to s up to `frames` timed frames after the warm-up, stopping
 * once `seconds` of them have passed and at least `min_frames` are in. */
static void time_frames(cao_context *ao, const pipe_method *m,
                        const pipe_view *v, const GLuint targets[2], int frames,
                        int min_frames, double seconds, bench_samples *s)
{
    cao_frame f = pipe_frame_for(m, v);
    /* One untimed frame first: a depth-only frame adds the library's
       normals pass, which the per-pass loop below must count. */
    f.output_texture = targets[1];
    cao_render(ao, &f);
    int passes = cao_pass_count(ao), n = 0;
    s->passes = passes < CAO_MAX_PASSES ? passes : CAO_MAX_PASSES;
    volatile float sink = 0;
    double start = 0;
    for (int i = 0; n < frames && s->n < BENCH_MAX_FRAMES; i++) {
        if (i == BENCH_WARMUP_FRAMES)
            start = util_now_s();
        f.output_texture = targets[i & 1];
        glFinish();
        double t0 = util_now_s();
        gbuf_draw(&v->gbuffer, v->view, v->proj);
        glFinish();
        double t1 = util_now_s(), a = 0, b = 0;
        bool timed = i >= BENCH_WARMUP_FRAMES;
        for (int p = 0; p < passes; p++) {
            double tp = util_now_s();
            cao_render_passes(ao, &f, p, 1);
            glFinish();
            double dt = util_now_s() - tp;
            if (timed && p < CAO_MAX_PASSES)
                s->pass_ms[p][s->n] = 1e3 * dt;
            if (cao_pass_kind_of(ao, p) == CAO_PASS_BLUR) {
                b += dt;
                s->has_blur = true;
            } else {
                a += dt;
            }
        }
        sink += consume(targets[i & 1], v->width, v->height);
        if (!timed)
            continue;
        s->gbuffer_ms[s->n] = 1e3 * (t1 - t0);
        s->ao_ms[s->n] = 1e3 * a;
        s->blur_ms[s->n] = 1e3 * b;
        s->total_ms[s->n] = 1e3 * (a + b);
        s->frame_ms[s->n] = 1e3 * (t1 - t0 + a + b);
        s->n++;
        n++;
        if (n >= min_frames && util_now_s() - start > seconds)
            break;
    }
    (void)sink;
}

/* bench_stat_of sorts what it is given: the samples stay as taken. */
static bench_stat stat_of_copy(const double *ms, int n)
{
    double tmp[BENCH_MAX_FRAMES];
    memcpy(tmp, ms, (size_t)n * sizeof *tmp);
    return bench_stat_of(tmp, n);
}

bench_timing bench_timing_of(const bench_samples *s)
{
    bench_timing t;
    memset(&t, 0, sizeof t);
    t.ao = stat_of_copy(s->ao_ms, s->n);
    t.blur =
        s->has_blur ? stat_of_copy(s->blur_ms, s->n) : (bench_stat){0, 0, 0, 0};
    t.total = stat_of_copy(s->total_ms, s->n);
    t.frame = stat_of_copy(s->frame_ms, s->n);
    t.gbuffer = stat_of_copy(s->gbuffer_ms, s->n);
    t.passes = s->passes;
    for (int p = 0; p < t.passes; p++)
        t.pass_ms[p] = stat_of_copy(s->pass_ms[p], s->n).median;
    t.gl_timer_ms = -1.0;
    t.tile_share = -1.0;
    return t;
}

/* What only a first measurement records: GL timer queries (hardware
   only) and the crease tiles' share, both after the timed frames, since
   their read-backs stall. */
static void add_first_readings(const bench_env *e, cao_context *ao,
                               const pipe_method *m, const pipe_view *v,
                               const GLuint targets[2], bench_timing *t)
{
    cao_frame f = pipe_frame_for(m, v);
    f.output_texture = targets[0];
    t->gl_timer_ms = gl_timer_median(ao, &f, t->total.median, e->c);
    if (cao_tile_share(ao, &t->tile_share) != CAO_OK)
        t->tile_share = -1.0;
}

/* Times up to `frames` frames into s and their statistics, with the
   first readings where s held none before. */
static bench_timing time_into(const bench_env *e, cao_context *ao,
                              const pipe_method *m, const pipe_view *v,
                              const GLuint targets[2], int frames,
                              int min_frames, double seconds, bench_samples *s)
{
    bool first = s->n == 0;
    time_frames(ao, m, v, targets, frames, min_frames, seconds, s);
    bench_timing t = bench_timing_of(s);
    if (first)
        add_first_readings(e, ao, m, v, targets, &t);
    return t;
}

bench_timing bench_time_method(const bench_env *e, cao_context *ao,
                               const pipe_method *m, const pipe_view *v,
                               const GLuint targets[2])
{
    static bench_samples s; /* 11 KB: off the stack */
    memset(&s, 0, sizeof s);
    return time_into(e, ao, m, v, targets, e->o->frames, BENCH_MIN_FRAMES,
                     e->o->seconds, &s);
}

bench_timing bench_time_half(const bench_env *e, cao_context *ao,
                             const pipe_method *m, const pipe_view *v,
                             const GLuint targets[2], bench_samples *s)
{
    return time_into(e, ao, m, v, targets, (e->o->frames + 1) / 2,
                     (BENCH_MIN_FRAMES + 1) / 2, 0.5 * e->o->seconds, s);
}
