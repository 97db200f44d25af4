/* test_curvature_gpu_shapes.c - the curvature AO shaders on the GPU (or
 * llvmpipe) against closed forms on analytic shapes:
 *   - principal curvatures of rasterised analytic shapes (spheres inside and
 *     out, a plane, cylinders inside and out, a torus) from the curv_debug
 *     pass against the closed forms at the analytic hit point of each pixel
 *     ray, at two camera distances and two resolutions: within 2 % at the
 *     default 1-px tap and again at the smallest tap step that lifts the
 *     normal turn between taps above fp16 rounding (TAP_TURN_MIN);
 *   - curv-ball / curv-cap / curv-paper AO on the inside of a sphere against
 *     docs/DESIGN.md section 2's closed forms, at step 1 and at that step.
 * Ground truth comes from ray casts in double here and from closed forms,
 * never from the shaders. Not tested here: the passes against the C oracle
 * and on corrupted G-buffers (test_curvature_gpu_oracle.c), per-vertex
 * curvature (test_vertex_source.c), the SSAO baselines.
 */
#include "harness.h"

#include <cglm/cglm.h>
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
    double dw[3];
    th_pixel_ray_world(v, x, y, dw);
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

/* Smallest tap step whose baseline (2 steps, central differences) turns
   the normal by TAP_TURN_MIN at curvature k_scale, for the pixel footprint
   at the median depth of the masked pixels. */
static int quantisation_safe_step(const float *depth, const unsigned char *mask,
                                  int w, int h, double k_scale)
{
    return th_quantisation_safe_step(depth, mask, w, h, k_scale, FOV_Y_DEG,
                                     TAP_TURN_MIN);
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
                th_check_uniform_ao("inside sphere", &s, &v, spec, expect[mi],
                                    0.01, 0.002);
                snprintf(spec, sizeof spec, "%s:est=%s", models[mi], est);
                th_check_uniform_ao("inside sphere", &s, &v, spec, expect[mi],
                                    0.01, 0.002);
            }
        free(all);
        free(depth);
        pipe_view_destroy(&v);
        scene_free(&s);
    }
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_curvature_of_analytic_shapes),
        cmocka_unit_test(test_ao_inside_sphere),
    };
    return cmocka_run_group_tests(tests, NULL, th_group_teardown);
}
