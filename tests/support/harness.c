/* harness.c - see harness.h. */
#include "harness.h"

#include "cao_constants.h"
#include "composite.h"
#include "glh.h"

#include <cglm/cglm.h>
#include <setjmp.h>
#include <math.h>
#include <stdarg.h>
#include <stddef.h>
#include <cmocka.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static ctx *g_ctx;

ctx *th_context_backend(ctx_backend b)
{
    if (g_ctx && ctx_get_backend(g_ctx) == b)
        return g_ctx;
    th_context_release();
    char err[512];
    if (!ctx_create(b, &g_ctx, err, sizeof err))
        fail_msg("GL context (%s): %s", ctx_backend_name(b), err);
    return g_ctx;
}

ctx *th_context(void)
{
    if (g_ctx)
        return g_ctx;
    const char *env = getenv("CURVAO_TEST_BACKEND");
    ctx_backend b = CTX_BACKEND_EGL;
    if (env && !ctx_backend_from_name(env, &b))
        fail_msg("CURVAO_TEST_BACKEND: expected egl or osmesa");
    return th_context_backend(b);
}

void th_context_release(void)
{
    ctx_destroy(g_ctx);
    g_ctx = NULL;
}

int th_group_teardown(void **state)
{
    (void)state;
    th_context_release();
    return 0;
}

void th_test_filter_from_env(void)
{
    const char *only = getenv("CURVAO_TEST_ONLY");
    if (only)
        cmocka_set_test_filter(only);
}

void th_scene(const char *json, scene *out)
{
    scene_error e;
    if (!scene_load_string("test-scene.json", json, out, &e))
        fail_msg("scene: %s", e.msg);
}

void th_view(const scene *s, int w, int h, pipe_view *out)
{
    char err[1024];
    th_context();
    if (!pipe_view_create(s, w, h, false, -1, out, err, sizeof err))
        fail_msg("G-buffer: %s", err);
}

static float *alloc_img(int w, int h, int c)
{
    float *p = calloc((size_t)w * (size_t)h * (size_t)c, sizeof(float));
    assert_non_null(p);
    return p;
}

/* A G-buffer texture of v with c channels, top row first or in GL order. */
static float *read_gbuffer(const pipe_view *v, GLuint tex, GLenum format, int c,
                           bool top_first)
{
    float *img = alloc_img(v->width, v->height, c);
    if (top_first)
        comp_read(tex, format, v->width, v->height, c, img);
    else
        glh_read_texture(tex, format, v->width, v->height, c, img);
    return img;
}

float *th_read_depth(const pipe_view *v)
{
    return read_gbuffer(v, v->gbuffer.depth_tex, GL_RED, 1, true);
}

float *th_read_normals(const pipe_view *v)
{
    return read_gbuffer(v, v->gbuffer.normal_tex, GL_RGB, 3, true);
}

float *th_read_depth_gl(const pipe_view *v)
{
    return read_gbuffer(v, v->gbuffer.depth_tex, GL_RED, 1, false);
}

float *th_read_normals_gl(const pipe_view *v)
{
    return read_gbuffer(v, v->gbuffer.normal_tex, GL_RGB, 3, false);
}

static float *run_desc(const cao_desc *d0, const cao_frame *f, int w, int h,
                       const char *spec, bool flip, double *tile_share)
{
    cao_desc d = *d0;
    d.get_proc_address = ctx_loader(th_context());
    cao_context *ao = NULL;
    if (cao_create(&d, &ao) != CAO_OK)
        fail_msg("%s: cao_create: %s", spec, cao_last_error(ao));
    /* An R32F output, so tests see the passes' arithmetic rather than the
       R16F rounding of the library's own output. */
    cao_frame frame = *f;
    GLuint tex = glh_texture(GL_R32F, w, h);
    frame.output_texture = tex;
    if (cao_render(ao, &frame) != CAO_OK)
        fail_msg("%s: cao_render: %s", spec, cao_last_error(ao));
    char err[512];
    if (!ctx_check(spec, err, sizeof err))
        fail_msg("%s", err);
    float *out = alloc_img(w, h, 1);
    if (flip)
        comp_read(tex, GL_RED, w, h, 1, out);
    else
        glh_read_texture(tex, GL_RED, w, h, 1, out);
    glDeleteTextures(1, &tex);
    if (tile_share && cao_tile_share(ao, tile_share) != CAO_OK)
        fail_msg("%s: cao_tile_share: %s", spec, cao_last_error(ao));
    cao_destroy(ao);
    return out;
}

static pipe_method parse(const char *spec)
{
    pipe_method m;
    char err[512];
    if (!pipe_parse_method(spec, &m, err, sizeof err))
        fail_msg("%s", err);
    return m;
}

float *th_run(const scene *s, const pipe_view *v, const char *spec)
{
    return th_run_share(s, v, spec, NULL);
}

/* A parsed method on the view at the scene's R, with or without the
   view's z-buffer in the frame. */
static float *run_on_view(const pipe_method *m, const scene *s,
                          const pipe_view *v, bool zbuffer, double *tile_share)
{
    cao_desc d = m->desc;
    d.width = v->width;
    d.height = v->height;
    d.radius = s->ao_radius;
    cao_frame f = pipe_frame_for(m, v);
    if (!zbuffer)
        f.zbuffer_texture = 0;
    return run_desc(&d, &f, v->width, v->height, m->spec, true, tile_share);
}

float *th_run_share(const scene *s, const pipe_view *v, const char *spec,
                    double *tile_share)
{
    pipe_method m = parse(spec);
    return run_on_view(&m, s, v, true, tile_share);
}

float *th_run_method(const pipe_method *m, const scene *s, const pipe_view *v,
                     bool zbuffer)
{
    return run_on_view(m, s, v, zbuffer, NULL);
}

float *th_run_arrays(const float *depth, const float *normal_rgba, int w, int h,
                     const float proj[16], float radius, const char *spec)
{
    th_context();
    pipe_method m = parse(spec);
    m.desc.width = w;
    m.desc.height = h;
    m.desc.radius = radius;
    GLuint dt = glh_texture(GL_R32F, w, h), nt = glh_texture(GL_RGBA16F, w, h);
    glTextureSubImage2D(dt, 0, 0, 0, w, h, GL_RED, GL_FLOAT, depth);
    glTextureSubImage2D(nt, 0, 0, 0, w, h, GL_RGBA, GL_FLOAT, normal_rgba);
    cao_frame f = {0};
    f.depth_texture = dt;
    f.normal_texture = nt;
    memcpy(f.proj, proj, sizeof f.proj);
    float *out = run_desc(&m.desc, &f, w, h, spec, false, NULL);
    glDeleteTextures(1, &dt);
    glDeleteTextures(1, &nt);
    return out;
}

float *th_run_arrays_fov(const float *depth, const float *normal_rgba, int w,
                         int h, float fov_y_deg, float radius, const char *spec)
{
    mat4 proj;
    glm_perspective(glm_rad(fov_y_deg), (float)w / (float)h, 0.05f, 100.0f,
                    proj);
    return th_run_arrays(depth, normal_rgba, w, h, (float *)proj, radius, spec);
}

void th_sweep_add(th_sweep *s, double param, double value)
{
    if (s->n++ == 0)
        s->first = value;
    else if (fabs(value - s->last) > s->worst) {
        s->worst = fabs(value - s->last);
        s->worst_at = param;
    }
    s->last = value;
}

size_t th_read_text(const char *path, char *text, size_t size)
{
    FILE *f = fopen(path, "r");
    if (!f)
        fail_msg("cannot open %s", path);
    size_t n = fread(text, 1, size - 1, f);
    text[n] = '\0';
    fclose(f);
    return n;
}

bool th_has_pass(const cao_resources *r, const char *name)
{
    for (int i = 0; i < r->passes; i++)
        if (strcmp(r->pass_names[i], name) == 0)
            return true;
    return false;
}

bool th_has_program(const cao_resources *r, const char *name)
{
    for (int i = 0; i < r->programs; i++)
        if (strcmp(r->program_names[i], name) == 0)
            return true;
    return false;
}

void th_check_uniform_ao(const char *label, const scene *s, const pipe_view *v,
                         const char *spec, double expect, double tol,
                         double mean_tol)
{
    float *ao = th_run(s, v, spec);
    double worst = 0, sum = 0;
    size_t n = (size_t)v->width * (size_t)v->height;
    for (size_t i = 0; i < n; i++) {
        worst = fmax(worst, fabs(ao[i] - expect));
        sum += ao[i];
    }
    printf("%s %-22s expected %.4f mean %.4f worst |error| %.4f\n", label, spec,
           expect, sum / (double)n, worst);
    assert_true(worst <= tol);
    assert_true(fabs(sum / (double)n - expect) <= mean_tol);
    free(ao);
}

double th_mean(const float *img, const unsigned char *mask, size_t n)
{
    double sum = 0;
    size_t count = 0;
    for (size_t i = 0; i < n; i++)
        if (!mask || mask[i]) {
            sum += img[i];
            count++;
        }
    return count ? sum / (double)count : 0.0;
}

size_t th_footprint_bytes(int w, int h)
{
    size_t bw = w / 2 > 0 ? (size_t)(w / 2) : 1,
           bh = h / 2 > 0 ? (size_t)(h / 2) : 1;
    return 8u * bw * bh;
}

size_t th_depth_mip_bytes(int w, int h)
{
    int levels = CAO_DEPTH_MIP_LEVELS;
    int bw = ((w + (1 << levels) - 1) >> levels) << (levels - 1);
    int bh = ((h + (1 << levels) - 1) >> levels) << (levels - 1);
    size_t bytes = 0;
    for (int j = 0; j < levels; j++)
        bytes += 4u * (size_t)(bw >> j) * (size_t)(bh >> j);
    return bytes;
}

cao_context *th_create(const char *spec, const scene *s, const pipe_view *v)
{
    pipe_method m = parse(spec);
    cao_context *ao = NULL;
    if (pipe_create_ao(&m, s, v, th_context(), &ao) != CAO_OK)
        fail_msg("%s: cao_create: %s", spec, cao_last_error(ao));
    return ao;
}

float *th_curvature(const pipe_view *v, int estimator, int tap_step)
{
    float *k = alloc_img(v->width, v->height, 2);
    char err[512];
    if (!comp_curvature(&v->gbuffer, v->proj, estimator, tap_step, 1.0f, k, err,
                        sizeof err))
        fail_msg("comp_curvature: %s", err);
    return k;
}

unsigned char *th_interior_mask(const float *depth, int w, int h, int r)
{
    unsigned char *m = calloc((size_t)w * (size_t)h, 1);
    assert_non_null(m);
    for (int y = r; y < h - r; y++)
        for (int x = r; x < w - r; x++) {
            double dc = depth[y * w + x];
            bool ok = dc > 0;
            for (int dy = -r; ok && dy <= r; dy++)
                for (int dx = -r; ok && dx <= r; dx++) {
                    double dq = depth[(y + dy) * w + x + dx];
                    ok =
                        dq > 0 && fabs(dq - dc) <= TH_SILHOUETTE_REL_DEPTH * dc;
                }
            m[y * w + x] = ok;
        }
    return m;
}

void th_stats_add(th_stats *s, double err)
{
    s->worst = fmax(s->worst, err);
    s->sum_sq += err * err;
    s->n++;
}

double th_stats_rms(const th_stats *s)
{
    return s->n ? sqrt(s->sum_sq / (double)s->n) : 0;
}

void th_open_plane_scene(scene *out)
{
    th_scene("{\"camera\": {\"eye\": [0,1,3], \"target\": [0,0,0]}, \"ao\": "
             "{\"radius\": 0.5},"
             " \"objects\": [{\"type\": \"plane\", \"size\": [4,4]}]}",
             out);
}

const char *th_contact_scene_json(void)
{
    return "{\"camera\": {\"eye\": [0, 3.5, 6], \"target\": [0, 0, 0],"
           " \"fov_y_deg\": 45, \"near\": 0.05, \"far\": 100},"
           " \"ao\": {\"radius\": 0.3},"
           " \"objects\": ["
           "  {\"type\": \"plane\", \"size\": [14, 14]},"
           "  {\"type\": \"sphere\", \"radius\": 0.6, \"segments\": 96,"
           "   \"transform\": {\"translate\": [-0.8, 0.6, 0]}},"
           "  {\"type\": \"box\", \"size\": [0.8, 0.8, 0.8],"
           "   \"transform\": {\"translate\": [1.0, 0.4, 0.2]}}]}";
}

const char *th_mixed_scene_json(int segments, const char *extra_objects)
{
    static char buf[2048];
    int n = snprintf(
        buf, sizeof buf,
        "{\"camera\": {\"eye\": [0.3, 2.6, 5.2], \"target\": [0, 0.4, 0], "
        "\"fov_y_deg\": 50,"
        " \"near\": 0.05, \"far\": 100}, \"ao\": {\"radius\": 0.6},"
        " \"objects\": ["
        "  {\"type\": \"plane\", \"size\": [12, 12]},"
        "  {\"type\": \"sphere\", \"radius\": 1, \"segments\": %d,"
        "   \"transform\": {\"translate\": [-1.6, 1, 0]}},"
        "  {\"type\": \"sphere\", \"radius\": 0.35, \"segments\": %d,"
        "   \"transform\": {\"translate\": [-0.3, 0.35, 1.2]}},"
        "  {\"type\": \"torus\", \"major\": 0.8, \"minor\": 0.3, \"segments\": "
        "%d,"
        "   \"transform\": {\"translate\": [1.5, 0.7, 0.2], \"rotate_deg\": "
        "[60, "
        "20, 0]}},"
        "  {\"type\": \"box\", \"size\": [1, 1.2, 0.8],"
        "   \"transform\": {\"translate\": [0.2, 0.6, -1.4], \"rotate_deg\": "
        "[0, "
        "35, 0]}}%s]}",
        segments, segments / 2, segments, extra_objects);
    if (n < 0 || (size_t)n >= sizeof buf)
        fail_msg("th_mixed_scene_json: %d bytes do not fit", n);
    return buf;
}

float *th_view_depth(const scene *s, int w, int h, pipe_view *out)
{
    th_view(s, w, h, out);
    return th_read_depth(out);
}

void th_view_to_world(const pipe_view *v, const float in[4], float out[4])
{
    vec4 a = {in[0], in[1], in[2], in[3]}, b;
    mat4 view, inv;
    memcpy(view, v->view, sizeof view);
    glm_mat4_inv(view, inv);
    glm_mat4_mulv(inv, a, b);
    for (int k = 0; k < 4; k++)
        out[k] = b[k];
}

void th_pixel_ray_world(const pipe_view *v, int x, int y, double out[3])
{
    float ndc_x = (2.0f * (float)x + 1.0f) / (float)v->width - 1.0f;
    float ndc_y = 1.0f - (2.0f * (float)y + 1.0f) / (float)v->height;
    float dv[4] = {(ndc_x + v->proj[8]) / v->proj[0],
                   (ndc_y + v->proj[9]) / v->proj[5], -1, 0},
          dw[4];
    th_view_to_world(v, dv, dw);
    for (int k = 0; k < 3; k++)
        out[k] = dw[k];
}

cao_context *th_create_parsed(pipe_method *m, const char *spec, int w, int h)
{
    return th_create_at(m, spec, w, h, 0.5f);
}

cao_context *th_create_at(pipe_method *m, const char *spec, int w, int h,
                          float radius)
{
    m->desc.width = w;
    m->desc.height = h;
    m->desc.radius = radius;
    m->desc.get_proc_address = ctx_loader(th_context());
    cao_context *ao = NULL;
    if (cao_create(&m->desc, &ao) != CAO_OK)
        fail_msg("%s: %s", spec, cao_last_error(ao));
    return ao;
}

static int cmp_float(const void *a, const void *b)
{
    float x = *(const float *)a, y = *(const float *)b;
    return (x > y) - (x < y);
}

int th_quantisation_safe_step(const float *depth, const unsigned char *mask,
                              int w, int h, double k, double fov_y_deg,
                              double turn_min)
{
    size_t n = 0, total = (size_t)w * (size_t)h;
    float *d = malloc(total * sizeof(float));
    assert_non_null(d);
    for (size_t i = 0; i < total; i++)
        if (mask[i])
            d[n++] = depth[i];
    assert_true(n > 0);
    qsort(d, n, sizeof(float), cmp_float);
    double footprint = 2.0 * d[n / 2] *
                       tan(0.5 * fov_y_deg * 3.14159265358979323846 / 180.0) /
                       h;
    free(d);
    double step = ceil(turn_min / (2.0 * k * footprint));
    return (int)fmin(fmax(step, 1.0), 8.0);
}
