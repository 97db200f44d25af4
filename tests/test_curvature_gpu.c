/* test_curvature_gpu.c - the curvature AO shaders on the GPU (or llvmpipe):
 *   - principal curvatures of rasterised analytic shapes (spheres inside and
 *     out, a plane, cylinders inside and out, a torus) from the curv_debug
 *     pass against the closed forms at the analytic hit point of each pixel
 *     ray, at two camera distances and two resolutions: within 2 % at the
 *     default 1-px tap and again at the smallest tap step that lifts the
 *     normal turn between taps above fp16 rounding (TAP_TURN_MIN);
 *   - curv-ball / curv-cap / curv-paper AO on the inside of a sphere against
 *     docs/DESIGN.md section 2's closed forms, at step 1 and at that step;
 *   - every curvature pass against the C oracle (src/curvao_math.c) on the
 *     same rasterised G-buffer;
 *   - finite output in [0,1] and untouched background on corrupted
 *     synthetic G-buffers (NaN/zero/back-facing normals, extreme depths).
 * Ground truth comes from ray casts in double here and from closed forms,
 * never from the shaders. Not tested here: per-vertex curvature (see
 * test_vertex_source.c), the SSAO baselines.
 */
#include "harness.h"

#include "composite.h"
#include "curvao_math.h"

#include <cglm/cglm.h>
#include <float.h>
#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <cmocka.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define PI_D 3.14159265358979323846

/* Tessellation: 256 segments put the sagitta of a unit sphere at 7.5e-5
   and the per-triangle normal turn at 1.4 degrees, far below the 2 %
   tolerance; what remains is the estimator and fp16 normal storage. */
enum { SEGMENTS = 256 };
/* A pixel counts as interior when its 5x5 neighbourhood holds geometry
   whose depth is within this share of its own (the estimator's own edge
   rule is 5 %: docs/DESIGN.md section 3). */
#define SILHOUETTE_PX 2
/* Relative curvature tolerance on interior pixels (issue item 7). */
#define CURV_TOLERANCE 0.02
/* Oracle agreement of the AO passes; the R16F output alone rounds by up to
   2.4e-4 near 1. */
#define ORACLE_AO_TOLERANCE 1e-3

/* ---- images and masks ------------------------------------------------ */

/* Top-row-first image of w x h with c channels to GL order (row 0 bottom). */
static float *flip_rows(const float *img, int w, int h, int c, int c_out)
{
    float *out = calloc((size_t)w * (size_t)h * (size_t)c_out, sizeof(float));
    assert_non_null(out);
    for (int y = 0; y < h; y++)
        for (int x = 0; x < w; x++)
            for (int k = 0; k < c_out; k++) {
                size_t src =
                    ((size_t)(h - 1 - y) * (size_t)w + (size_t)x) * (size_t)c;
                out[((size_t)y * (size_t)w + (size_t)x) * (size_t)c_out +
                    (size_t)k] = k < c ? img[src + (size_t)k] : 1.0f;
            }
    return out;
}

/* ---- analytic shapes ------------------------------------------------- */

typedef enum shape_kind {
    SHAPE_SPHERE,
    SHAPE_CYLINDER,
    SHAPE_PLANE,
    SHAPE_TORUS
} shape_kind;

typedef struct shape {
    shape_kind kind;
    double a, b; /* sphere/cylinder radius and (cylinder) height, torus major
                    and minor radius, plane half size */
    bool inside; /* tessellated with inward normals */
} shape;

typedef struct vec3d {
    double x, y, z;
} vec3d;

static vec3d v3d(double x, double y, double z)
{
    vec3d v = {x, y, z};
    return v;
}
static vec3d v3d_add_scaled(vec3d a, vec3d b, double t)
{
    return v3d(a.x + t * b.x, a.y + t * b.y, a.z + t * b.z);
}
static double v3d_dot(vec3d a, vec3d b)
{
    return a.x * b.x + a.y * b.y + a.z * b.z;
}

/* Smallest root > eps of a t^2 + 2 b t + c = 0 that accept() keeps, or -1. */
static double first_root(double a, double b, double c, vec3d o, vec3d d,
                         const shape *s,
                         bool (*accept)(const shape *s, vec3d p))
{
    double disc = b * b - a * c;
    if (disc < 0 || a == 0)
        return -1;
    double q = sqrt(disc), roots[2] = {(-b - q) / a, (-b + q) / a};
    for (int i = 0; i < 2; i++)
        if (roots[i] > 1e-9 && accept(s, v3d_add_scaled(o, d, roots[i])))
            return roots[i];
    return -1;
}

static bool accept_any(const shape *s, vec3d p)
{
    (void)s;
    (void)p;
    return true;
}

static bool accept_cylinder(const shape *s, vec3d p)
{
    return fabs(p.y) <= 0.5 * s->b;
}

/* Signed distance to the torus about the y axis (exact). */
static double torus_sdf(const shape *s, vec3d p)
{
    double q = sqrt(p.x * p.x + p.z * p.z) - s->a;
    return sqrt(q * q + p.y * p.y) - s->b;
}

/* Sphere tracing: exact distance bounds, so the first hit is never
   stepped over; converges to 1e-10. */
static double torus_hit(const shape *s, vec3d o, vec3d d)
{
    double len = sqrt(v3d_dot(d, d)), t = 0;
    for (int i = 0; i < 4000 && t * len < 100; i++) {
        double f = torus_sdf(s, v3d_add_scaled(o, d, t));
        if (f < 1e-10)
            return t;
        t += f / len;
    }
    return -1;
}

/* Ray o + t d against the shape: t of the first hit, or -1. */
static double shape_hit(const shape *s, vec3d o, vec3d d)
{
    switch (s->kind) {
    case SHAPE_SPHERE:
        return first_root(v3d_dot(d, d), v3d_dot(o, d),
                          v3d_dot(o, o) - s->a * s->a, o, d, s, accept_any);
    case SHAPE_CYLINDER:
        return first_root(d.x * d.x + d.z * d.z, o.x * d.x + o.z * d.z,
                          o.x * o.x + o.z * o.z - s->a * s->a, o, d, s,
                          accept_cylinder);
    case SHAPE_PLANE: {
        if (d.y == 0)
            return -1;
        double t = -o.y / d.y;
        vec3d p = v3d_add_scaled(o, d, t);
        return t > 0 && fabs(p.x) <= s->a && fabs(p.z) <= s->a ? t : -1;
    }
    case SHAPE_TORUS: return torus_hit(s, o, d);
    }
    return -1;
}

/* Principal curvatures at p on the shape, for the normal that faces the
   eye, ordered k1 >= k2; convex < 0 (docs/DESIGN.md section 1). */
static void shape_curvature(const shape *s, vec3d p, vec3d eye, double *k1,
                            double *k2)
{
    vec3d n;       /* outward normal */
    double ka, kb; /* principal curvatures for the outward normal */
    switch (s->kind) {
    case SHAPE_SPHERE:
        n = p;
        ka = kb = -1 / s->a;
        break;
    case SHAPE_CYLINDER:
        n = v3d(p.x, 0, p.z);
        ka = 0;
        kb = -1 / s->a;
        break;
    case SHAPE_PLANE:
        n = v3d(0, 1, 0);
        ka = kb = 0;
        break;
    default: { /* torus: across the tube -1/r, along the ring -cos v/(R + r cos
                  v) */
        double rho = sqrt(p.x * p.x + p.z * p.z), cos_v = (rho - s->a) / s->b;
        n = v3d(p.x / rho * (rho - s->a), p.y, p.z / rho * (rho - s->a));
        ka = -1 / s->b;
        kb = -cos_v / (s->a + s->b * cos_v);
        break;
    }
    }
    vec3d to_eye = v3d(eye.x - p.x, eye.y - p.y, eye.z - p.z);
    if (v3d_dot(n, to_eye) < 0) { /* seen from the other side */
        ka = -ka;
        kb = -kb;
    }
    *k1 = fmax(ka, kb);
    *k2 = fmin(ka, kb);
}

/* World-space ray through pixel (x, y), top row first. */
static vec3d pixel_ray_world(const pipe_view *v, int x, int y)
{
    float ndc_x = (2.0f * (float)x + 1.0f) / (float)v->width - 1.0f;
    float ndc_y = 1.0f - (2.0f * (float)y + 1.0f) / (float)v->height;
    vec4 dv = {(ndc_x + v->proj[8]) / v->proj[0],
               (ndc_y + v->proj[9]) / v->proj[5], -1, 0},
         dw;
    mat4 view, inv;
    memcpy(view, v->view, sizeof view);
    glm_mat4_inv(view, inv);
    glm_mat4_mulv(inv, dv, dw);
    return v3d(dw[0], dw[1], dw[2]);
}

static int shape_json(const shape *s, char *buf, size_t n)
{
    switch (s->kind) {
    case SHAPE_SPHERE:
        return snprintf(buf, n,
                        "{\"type\": \"sphere\", \"radius\": %g, \"segments\": "
                        "%d, \"inside\": %s}",
                        s->a, SEGMENTS, s->inside ? "true" : "false");
    case SHAPE_CYLINDER:
        return snprintf(buf, n,
                        "{\"type\": \"cylinder\", \"radius\": %g, \"height\": "
                        "%g, \"segments\": %d,"
                        " \"inside\": %s}",
                        s->a, s->b, SEGMENTS, s->inside ? "true" : "false");
    case SHAPE_PLANE:
        return snprintf(buf, n, "{\"type\": \"plane\", \"size\": [%g, %g]}",
                        2 * s->a, 2 * s->a);
    case SHAPE_TORUS:
        return snprintf(buf, n,
                        "{\"type\": \"torus\", \"major\": %g, \"minor\": %g, "
                        "\"segments\": %d}",
                        s->a, s->b, SEGMENTS);
    }
    return 0;
}

static void load_shape_scene(const shape *s, vec3d eye, vec3d target,
                             float radius, scene *out)
{
    char obj[256], json[1024];
    shape_json(s, obj, sizeof obj);
    snprintf(json, sizeof json,
             "{\"camera\": {\"eye\": [%.9g, %.9g, %.9g], \"target\": [%.9g, "
             "%.9g, %.9g],"
             " \"fov_y_deg\": 45, \"near\": 0.05, \"far\": 100}, \"ao\": "
             "{\"radius\": %.9g},"
             " \"objects\": [%s]}",
             eye.x, eye.y, eye.z, target.x, target.y, target.z, (double)radius,
             obj);
    th_scene(json, out);
}

/* ---- curvature on analytic scenes ------------------------------------ */

/* fp16 normals round each component by up to 2.4e-4, so two taps differ by
   up to ~5e-4 more or less than they should: 1 % of a 0.05 rad turn. With
   1-px taps on gentle curvature the turn between taps is smaller still
   (0.013 rad inside a sphere of radius 2 at 128 px: 4 % per pixel). The
   tools' G-buffer therefore stores fp32 normals, and the 2 % check holds at
   the default 1-px tap; it is repeated at the smallest tap step whose
   baseline turns the normal by at least this much, which a renderer with
   fp16 normals would use. */
#define TAP_TURN_MIN 0.05
#define FOV_Y_DEG 45.0

typedef struct curv_case {
    const char *name;
    shape shape;
    vec3d eye[2], target[2]; /* two camera distances */
    double k_scale;          /* curvature the errors are relative to */
} curv_case;

static int cmp_float(const void *a, const void *b)
{
    float x = *(const float *)a, y = *(const float *)b;
    return (x > y) - (x < y);
}

/* Smallest tap step whose baseline (2 steps, central differences) turns
   the normal by TAP_TURN_MIN at curvature k_scale, for the pixel footprint
   at the median depth of the masked pixels. */
static int quantisation_safe_step(const float *depth, const unsigned char *mask,
                                  int w, int h, double k_scale)
{
    size_t n = 0, total = (size_t)w * (size_t)h;
    float *d = malloc(total * sizeof(float));
    assert_non_null(d);
    for (size_t i = 0; i < total; i++)
        if (mask[i])
            d[n++] = depth[i];
    assert_true(n > 0);
    qsort(d, n, sizeof(float), cmp_float);
    double footprint = 2.0 * d[n / 2] * tan(0.5 * FOV_Y_DEG * PI_D / 180.0) / h;
    free(d);
    double step = ceil(TAP_TURN_MIN / (2.0 * k_scale * footprint));
    return (int)fmin(fmax(step, 1.0), 8.0);
}

typedef struct case_result {
    int safe_step;
    th_stats fit[2], div_h[2]; /* [0]: step 1, [1]: safe step */
} case_result;

/* Renders the case once; fit (k1, k2) and div (H) errors relative to
   k_scale at step 1 and at the quantisation-safe step. */
static case_result measure_case(const curv_case *c, int cam, int w, int h)
{
    case_result r;
    memset(&r, 0, sizeof r);
    scene s;
    load_shape_scene(&c->shape, c->eye[cam], c->target[cam], 0.5f, &s);
    pipe_view v;
    th_view(&s, w, h, &v);
    float *depth = th_read_depth(&v);
    unsigned char *mask = th_interior_mask(depth, w, h, SILHOUETTE_PX);
    r.safe_step = quantisation_safe_step(depth, mask, w, h, c->k_scale);
    /* A step-s stencil reaches s px: keep it as far from silhouettes. */
    unsigned char *mask_safe = th_interior_mask(
        depth, w, h, r.safe_step > SILHOUETTE_PX ? r.safe_step : SILHOUETTE_PX);
    double *truth = malloc(2 * (size_t)w * (size_t)h * sizeof(double));
    assert_non_null(truth);
    vec3d eye = c->eye[cam];
    for (int y = 0; y < h; y++)
        for (int x = 0; x < w; x++) {
            int i = y * w + x;
            if (!mask[i])
                continue;
            vec3d d = pixel_ray_world(&v, x, y);
            double t = shape_hit(&c->shape, eye, d);
            if (t < 0)
                fail_msg("%s: pixel (%d, %d) holds geometry but its ray misses",
                         c->name, x, y);
            shape_curvature(&c->shape, v3d_add_scaled(eye, d, t), eye,
                            &truth[2 * i], &truth[2 * i + 1]);
        }
    for (int si = 0; si < 2; si++) {
        int step = si == 0 ? 1 : r.safe_step;
        float *kf = th_curvature(&v, CAO_ESTIMATOR_FIT, step);
        float *kd = th_curvature(&v, CAO_ESTIMATOR_DIV, step);
        for (int i = 0; i < w * h; i++) {
            if (!(si == 0 ? mask : mask_safe)[i])
                continue;
            double k1 = truth[2 * i], k2 = truth[2 * i + 1];
            th_stats_add(&r.fit[si],
                         fmax(fabs(kf[2 * i] - k1), fabs(kf[2 * i + 1] - k2)) /
                             c->k_scale);
            th_stats_add(&r.div_h[si],
                         fabs(kd[2 * i] - 0.5 * (k1 + k2)) / c->k_scale);
        }
        free(kd);
        free(kf);
    }
    free(truth);
    free(mask_safe);
    free(mask);
    free(depth);
    pipe_view_destroy(&v);
    scene_free(&s);
    return r;
}

static const curv_case k_curv_cases[] = {
    {"sphere outside",
     {SHAPE_SPHERE, 1, 0, false},
     {{0.3, 0.4, 3}, {0.6, 0.8, 6}},
     {{0, 0, 0}, {0, 0, 0}},
     1},
    {"sphere inside",
     {SHAPE_SPHERE, 2, 0, true},
     {{0, 0, 0}, {1.0, 0.4, 0}},
     {{1, 0, 0}, {-1, 0, 0.6}},
     0.5},
    {"sphere inside, outward normals",
     {SHAPE_SPHERE, 2, 0, false},
     {{0, 0, 0}, {1.0, 0.4, 0}},
     {{1, 0, 0}, {-1, 0, 0.6}},
     0.5},
    {"plane",
     {SHAPE_PLANE, 20, 0, false},
     {{0, 1.5, 3}, {0, 3, 6}},
     {{0, 0, 0}, {0, 0, 0}},
     1.0 / 3.0},
    {"cylinder outside",
     {SHAPE_CYLINDER, 1, 8, false},
     {{0, 0.3, 3}, {0, 0.6, 6}},
     {{0, 0, 0}, {0, 0, 0}},
     1},
    {"cylinder inside",
     {SHAPE_CYLINDER, 1, 8, true},
     {{0, 0, 0}, {0.4, 0.3, 0.2}},
     {{1, 0, 0}, {-1, 0.1, 0.3}},
     1},
    {"torus R=3 r=1",
     {SHAPE_TORUS, 3, 1, false},
     {{0, 6, 8}, {0, 9, 12}},
     {{0, 0, 0}, {0, 0, 0}},
     1},
};

static void test_curvature_of_analytic_shapes(void **state)
{
    (void)state;
    static const int sizes[2][2] = {{128, 128}, {256, 192}};
    double worst_safe = 0, worst_step1 = 0;
    for (size_t ci = 0; ci < sizeof k_curv_cases / sizeof k_curv_cases[0];
         ci++) {
        const curv_case *c = &k_curv_cases[ci];
        for (int cam = 0; cam < 2; cam++)
            for (int si = 0; si < 2; si++) {
                int w = sizes[si][0], h = sizes[si][1];
                case_result r = measure_case(c, cam, w, h);
                printf("%-30s cam %d %3dx%3d %6ld px | step 1: fit worst %.4f "
                       "rms %.4f"
                       " (div H %.4f/%.4f) | step %d: fit worst %.4f rms %.4f "
                       "(div H %.4f/%.4f)\n",
                       c->name, cam, w, h, r.fit[0].n, r.fit[0].worst,
                       th_stats_rms(&r.fit[0]), r.div_h[0].worst,
                       th_stats_rms(&r.div_h[0]), r.safe_step, r.fit[1].worst,
                       th_stats_rms(&r.fit[1]), r.div_h[1].worst,
                       th_stats_rms(&r.div_h[1]));
                assert_true(r.fit[0].n > (long)w * h / 20);
                assert_true(r.fit[0].worst < CURV_TOLERANCE);
                assert_true(r.fit[1].worst < CURV_TOLERANCE);
                worst_safe = fmax(worst_safe, r.fit[1].worst);
                worst_step1 = fmax(worst_step1, r.fit[0].worst);
            }
    }
    printf("analytic curvature (fit): worst relative error %.4f at the safe "
           "step, %.4f at step 1\n",
           worst_safe, worst_step1);
}

/* ---- AO on the inside of a sphere ------------------------------------ */

/* docs/DESIGN.md section 2, eq. (2)+(5) with a = T_h: x = kappa T_h,
   theta = arccos(sqrt(x/2)), L = kappa (pi - theta - sin(2 theta)/2) / 4. */
static double paper_occlusion(double kappa, double t_h)
{
    double x = fmin(kappa * t_h, 2.0), theta = acos(sqrt(0.5 * x));
    return fmin(kappa * (PI_D - theta - 0.5 * sin(2 * theta)) / 4, 1.0);
}

/* AO of spec on every pixel against expect: worst |error| <= tol and the
   mean within mean_tol. */
static void check_uniform_ao(const char *spec, const scene *s,
                             const pipe_view *v, double expect, double tol,
                             double mean_tol)
{
    float *ao = th_run(s, v, spec);
    double worst = 0, sum = 0;
    size_t n = (size_t)v->width * (size_t)v->height;
    for (size_t i = 0; i < n; i++) {
        worst = fmax(worst, fabs(ao[i] - expect));
        sum += ao[i];
    }
    printf("inside sphere %-22s expected %.4f mean %.4f worst |error| %.4f\n",
           spec, expect, sum / (double)n, worst);
    assert_true(worst <= tol);
    assert_true(fabs(sum / (double)n - expect) <= mean_tol);
    free(ao);
}

static void test_ao_inside_sphere(void **state)
{
    (void)state;
    enum { AW = 160, AH = 128 };
    const double rho = 2.0, radius = 0.8 * rho, x = radius / (2 * rho);
    const shape sph = {SHAPE_SPHERE, rho, 0, true};
    const vec3d eyes[2] = {{0, 0, 0}, {0.8, 0.3, 0}},
                targets[2] = {{1, 0, 0}, {-1, 0.2, 0.5}};
    static const char *const models[3] = {"curv-ball", "curv-cap",
                                          "curv-paper"};
    const double expect[3] = {1 - x * x, 1 - x,
                              1 - paper_occlusion(1 / rho, radius)};
    for (int cam = 0; cam < 2; cam++) {
        scene s;
        load_shape_scene(&sph, eyes[cam], targets[cam], (float)radius, &s);
        pipe_view v;
        th_view(&s, AW, AH, &v);
        float *depth = th_read_depth(&v);
        unsigned char *all = malloc((size_t)AW * AH);
        assert_non_null(all);
        memset(all, 1, (size_t)AW * AH);
        int step = quantisation_safe_step(depth, all, AW, AH, 1 / rho);
        for (int mi = 0; mi < 3; mi++)
            for (int ei = 0; ei < 2; ei++) {
                const char *est = ei == 0 ? "fit" : "div";
                char spec[96];
                snprintf(spec, sizeof spec, "%s:est=%s,step=%d", models[mi],
                         est, step);
                check_uniform_ao(spec, &s, &v, expect[mi], 0.01, 0.002);
                snprintf(spec, sizeof spec, "%s:est=%s", models[mi], est);
                check_uniform_ao(spec, &s, &v, expect[mi], 0.01, 0.002);
            }
        free(all);
        free(depth);
        pipe_view_destroy(&v);
        scene_free(&s);
    }
}

/* ---- GPU against the C oracle ---------------------------------------- */

static const char *k_mixed_scene =
    "{\"camera\": {\"eye\": [0.3, 2.6, 5.2], \"target\": [0, 0.4, 0], "
    "\"fov_y_deg\": 50,"
    " \"near\": 0.05, \"far\": 100}, \"ao\": {\"radius\": 0.6},"
    " \"objects\": ["
    "  {\"type\": \"plane\", \"size\": [12, 12]},"
    "  {\"type\": \"sphere\", \"radius\": 1, \"segments\": 128,"
    "   \"transform\": {\"translate\": [-1.6, 1, 0]}},"
    "  {\"type\": \"sphere\", \"radius\": 0.35, \"segments\": 64,"
    "   \"transform\": {\"translate\": [-0.3, 0.35, 1.2]}},"
    "  {\"type\": \"torus\", \"major\": 0.8, \"minor\": 0.3, \"segments\": 128,"
    "   \"transform\": {\"translate\": [1.5, 0.7, 0.2], \"rotate_deg\": [60, "
    "20, 0]}},"
    "  {\"type\": \"box\", \"size\": [1, 1.2, 0.8],"
    "   \"transform\": {\"translate\": [0.2, 0.6, -1.4], \"rotate_deg\": [0, "
    "35, 0]}},"
    "  {\"type\": \"bowl\", \"radius\": 1.2, \"depth\": 0.9, \"segments\": 128,"
    "   \"transform\": {\"translate\": [2.4, 0, -2.2]}},"
    "  {\"type\": \"cylinder\", \"radius\": 0.9, \"height\": 1.2, "
    "\"segments\": 128,"
    "   \"inside\": true, \"transform\": {\"translate\": [-2.2, 0.6, -2.4]}}]}";

static void test_gpu_matches_oracle(void **state)
{
    (void)state;
    enum { OW = 192, OH = 144 };
    scene s;
    th_scene(k_mixed_scene, &s);
    pipe_view v;
    th_view(&s, OW, OH, &v);
    float *depth_top = th_read_depth(&v), *normal_top = th_read_normals(&v);
    float *depth = flip_rows(depth_top, OW, OH, 1, 1);
    float *normal = flip_rows(normal_top, OW, OH, 3, 4);
    cao_gbuffer_view g = {
        depth, normal, 4, OW, OH, {v.proj[0], v.proj[5], v.proj[8], v.proj[9]},
        NULL};
    size_t n = (size_t)OW * OH, covered = 0;
    for (size_t i = 0; i < n; i++)
        covered += depth[i] > 0;
    assert_true(covered > n / 2);

    static const struct {
        const char *name;
        cao_method method;
    } models[] = {
        {"curv-ball", CAO_METHOD_CURV_BALL},
        {"curv-cap", CAO_METHOD_CURV_CAP},
        {"curv-paper", CAO_METHOD_CURV_PAPER},
    };
    static const struct {
        const char *name;
        cao_estimator est;
    } ests[] = {{"fit", CAO_ESTIMATOR_FIT}, {"div", CAO_ESTIMATOR_DIV}};
    float *oracle = malloc(n * sizeof(float));
    assert_non_null(oracle);
    for (size_t mi = 0; mi < 3; mi++)
        for (size_t ei = 0; ei < 2; ei++)
            for (int step = CAO_TAP_STEP_AUTO; step <= 2; step++) {
                if (step == 0)
                    continue;
                char spec[96];
                if (step == CAO_TAP_STEP_AUTO)
                    snprintf(spec, sizeof spec, "%s:est=%s,step=auto",
                             models[mi].name, ests[ei].name);
                else
                    snprintf(spec, sizeof spec, "%s:est=%s,step=%d",
                             models[mi].name, ests[ei].name, step);
                float *gpu_top = th_run(&s, &v, spec);
                float *gpu = flip_rows(gpu_top, OW, OH, 1, 1);
                assert_int_equal(
                    cao_oracle_ao(&g, (int)models[mi].method, (int)ests[ei].est,
                                  step, s.ao_radius, s.ao_radius, oracle),
                    0);
                double worst = 0, occluded = 0;
                size_t at = 0;
                for (size_t i = 0; i < n; i++) {
                    double d = fabs((double)gpu[i] - oracle[i]);
                    if (d > worst) {
                        worst = d;
                        at = i;
                    }
                    occluded += 1.0 - oracle[i];
                }
                printf("%-28s max |gpu - oracle| %.2e (at %zu, %zu)  mean "
                       "occlusion %.4f\n",
                       spec, worst, at % OW, at / OW,
                       occluded / (double)covered);
                assert_true(worst <= ORACLE_AO_TOLERANCE);
                /* Something to agree on: the scene occludes somewhere. */
                assert_true(occluded / (double)covered > 1e-3);
                free(gpu);
                free(gpu_top);
            }

    /* The curvature pass itself, relative to the curvature's size. */
    for (size_t ei = 0; ei < 2; ei++)
        for (int step = 1; step <= 2; step++) {
            float *k_top = th_curvature(&v, (int)ests[ei].est, step);
            float *k = flip_rows(k_top, OW, OH, 2, 2);
            double worst = 0;
            for (int y = 0; y < OH; y++)
                for (int x = 0; x < OW; x++) {
                    cao_curv c =
                        cao_curvature_at(&g, x, y, (int)ests[ei].est, step);
                    const float *kg = k + 2 * ((size_t)y * OW + (size_t)x);
                    double scale = 1.0 + fmax(fabs(c.k1), fabs(c.k2));
                    worst = fmax(worst,
                                 fmax(fabs(kg[0] - c.k1), fabs(kg[1] - c.k2)) /
                                     scale);
                }
            printf("curvature est=%s step=%d: max |gpu - oracle| / (1 + |k|) "
                   "%.2e\n",
                   ests[ei].name, step, worst);
            assert_true(worst <= 1e-3);
            free(k);
            free(k_top);
        }
    free(oracle);
    free(normal);
    free(depth);
    free(normal_top);
    free(depth_top);
    pipe_view_destroy(&v);
    scene_free(&s);
}

/* ---- numerical stability on corrupted G-buffers ---------------------- */

static uint64_t g_rng = 0x2545f4914f6cdd1dull;
static uint32_t rng_next(void)
{
    g_rng ^= g_rng >> 12;
    g_rng ^= g_rng << 25;
    g_rng ^= g_rng >> 27;
    return (uint32_t)((g_rng * 2685821657736338717ull) >> 32);
}

static bool depth_is_background(float d)
{
    return !(d > 0.0f) || isinf(d);
}

enum { SW = 64, SH = 64 };

/* A camera-facing sphere of radius 1 at depth 3 (analytic depth and
   normals), then corrupted: the left half pixel by pixel at random, the
   right half in blocks of one pathology each, and a checkerboard of depth
   jumps of 1e6. */
static void corrupted_gbuffer(const float proj[16], float *depth, float *normal)
{
    static const float bad_depth[] = {
        0.05f,    100.0f,    1e6f, 3e6f,  1e-6f, 1e-40f, FLT_MAX,
        INFINITY, -INFINITY, NAN,  -1.0f, 0.0f,  -0.0f};
    static const float bad_normal[][3] = {
        {NAN, 0, 1}, {NAN, NAN, NAN},  {0, 0, 0},        {1e-30f, 0, 0},
        {0, 0, -1},  {0.6f, 0, -0.8f}, {INFINITY, 0, 0}, {1e30f, 1e30f, 1e30f},
        {0, 1, 0},   {-INFINITY, 1, 1}};
    const int nd = (int)(sizeof bad_depth / sizeof bad_depth[0]);
    const int nn = (int)(sizeof bad_normal / sizeof bad_normal[0]);
    for (int y = 0; y < SH; y++)
        for (int x = 0; x < SW; x++) {
            size_t i = (size_t)y * SW + (size_t)x;
            double ndc_x = (x + 0.5) / SW * 2 - 1,
                   ndc_y = (y + 0.5) / SH * 2 - 1;
            vec3d dir = v3d(ndc_x / proj[0], ndc_y / proj[5], -1),
                  c = v3d(0, 0, -3);
            double a = v3d_dot(dir, dir), b = v3d_dot(dir, c),
                   disc = b * b - a * (v3d_dot(c, c) - 1);
            float d = 0, n[3] = {0, 0, 1};
            if (disc > 0) {
                double t = (b - sqrt(disc)) / a;
                d = (float)t;
                n[0] = (float)(t * dir.x - c.x);
                n[1] = (float)(t * dir.y - c.y);
                n[2] = (float)(t * dir.z - c.z);
            } else {
                d = (x + y) % 3 == 0 ? 2.0f
                                     : 0.0f; /* some flat geometry around */
            }
            if (x < SW / 2) {
                uint32_t r = rng_next();
                if (r % 3 == 0)
                    d = bad_depth[(r >> 8) % (uint32_t)nd];
                if ((r >> 4) % 3 == 0)
                    memcpy(n, bad_normal[(r >> 16) % (uint32_t)nn], sizeof n);
            } else if (y < SH / 2) {
                int block = (y / 4) * 8 + (x - SW / 2) / 4;
                if (block % 2 == 0)
                    d = bad_depth[(block / 2) % nd];
                else
                    memcpy(n, bad_normal[(block / 2) % nn], sizeof n);
            } else {
                d = ((x + y) % 2 == 0) ? 1.0f : 1e6f;
                if (x % 5 == 0)
                    n[2] = -n[2];
            }
            depth[i] = d;
            normal[4 * i + 0] = n[0];
            normal[4 * i + 1] = n[1];
            normal[4 * i + 2] = n[2];
            normal[4 * i + 3] = 1.0f;
        }
}

static void test_corrupted_gbuffer_is_finite(void **state)
{
    (void)state;
    mat4 pm;
    glm_perspective(glm_rad(45.0f), 1.0f, 0.05f, 100.0f, pm);
    float proj[16];
    memcpy(proj, pm, sizeof proj);
    float *depth = malloc(SW * SH * sizeof(float)),
          *normal = malloc(4 * SW * SH * sizeof(float));
    assert_non_null(depth);
    assert_non_null(normal);
    corrupted_gbuffer(proj, depth, normal);
    size_t background = 0;
    for (size_t i = 0; i < SW * SH; i++)
        background += depth_is_background(depth[i]);
    assert_true(background > 100 && background < SW * SH / 2);

    static const char *const models[] = {"curv-ball", "curv-cap", "curv-paper"};
    static const char *const ests[] = {"fit", "div"};
    static const float radii[] = {0.5f, 1e6f};
    for (int mi = 0; mi < 3; mi++)
        for (int ei = 0; ei < 2; ei++)
            for (int ri = 0; ri < 2; ri++)
                for (int step = 1; step <= 3; step += 2) {
                    char spec[96];
                    snprintf(spec, sizeof spec, "%s:est=%s,step=%d", models[mi],
                             ests[ei], step);
                    float *ao = th_run_arrays(depth, normal, SW, SH, proj,
                                              radii[ri], spec);
                    size_t bad = 0, bad_background = 0;
                    double lo = 1;
                    for (size_t i = 0; i < SW * SH; i++) {
                        if (!(ao[i] >= 0.0f && ao[i] <= 1.0f))
                            bad++;
                        if (depth_is_background(depth[i]) && ao[i] != 1.0f)
                            bad_background++;
                        if (ao[i] == ao[i])
                            lo = fmin(lo, ao[i]);
                    }
                    if (bad || bad_background || ri == 0)
                        printf("%-26s R=%g: %zu non-finite or outside [0,1], "
                               "%zu background != 1,"
                               " min AO %.3f\n",
                               spec, (double)radii[ri], bad, bad_background,
                               lo);
                    assert_int_equal(bad, 0);
                    assert_int_equal(bad_background, 0);
                    free(ao);
                }
    free(normal);
    free(depth);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_curvature_of_analytic_shapes),
        cmocka_unit_test(test_ao_inside_sphere),
        cmocka_unit_test(test_gpu_matches_oracle),
        cmocka_unit_test(test_corrupted_gbuffer_is_finite),
    };
    int rc = cmocka_run_group_tests(tests, NULL, NULL);
    th_context_release();
    return rc;
}
