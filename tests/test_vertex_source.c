/* test_vertex_source.c - the per-vertex curvature source wired into the
 * G-buffer (curv-*:source=mesh): src/vcurv.c's per-vertex principal
 * curvatures rasterised into gbuffer.curvature_tex, and the AO passes that
 * read them.
 *   - on a torus and on spheres seen from outside and from inside (with
 *     inward and with outward normals: the G-buffer flips normals and
 *     curvature signs of back faces), the rasterised curvature against the
 *     closed forms and against the screen-space estimate of the same view;
 *   - curv-ball/cap/paper:source=mesh on the inside of a sphere against
 *     docs/DESIGN.md section 2's closed forms, and no occlusion outside one;
 *   - a mesh with degenerate and sliver triangles and zero normals, loaded
 *     from an .obj: finite curvature and AO in [0,1].
 * Ground truth: closed forms at the surface point each pixel sees (from its
 * linear depth), never the code under test.
 */
#include "harness.h"

#include "composite.h"
#include "vcurv.h"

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

enum { W = 160, H = 128 };
/* Interior pixels: the 5x5 neighbourhood holds geometry within this share
   of the pixel's depth (the estimator's own edge rule is 5 %). */
#define SILHOUETTE_PX 2
/* Issue "Per-vertex curvature", item 4: mesh vs screen within 3 %. */
#define MESH_VS_SCREEN_TOLERANCE 0.03
/* Rusinkiewicz's estimator on a 256-segment tessellation is within 0.2 %
   (docs/DESIGN.md section 3); bilinear interpolation across triangles adds
   O(edge^2 * k''), far less. 1 % leaves room for both. */
#define MESH_VS_TRUTH_TOLERANCE 0.01
/* The screen estimate reads fp16 normals: two taps must turn the normal by
   this much for the rounding (<= 5e-4 per difference) to stay near 1 % (see
   test_curvature_gpu_shapes.c); a larger tap step gets there on gentle
   curvature. */
#define TAP_TURN_MIN 0.05
#define FOV_Y_DEG 45.0

/* ---- scenes and read-back -------------------------------------------- */

static void load_scene(const char *object, const double eye[3],
                       const double target[3], float radius, scene *out)
{
    char json[1024];
    snprintf(json, sizeof json,
             "{\"camera\": {\"eye\": [%g, %g, %g], \"target\": [%g, %g, %g], "
             "\"fov_y_deg\": %g,"
             " \"near\": 0.05, \"far\": 100}, \"ao\": {\"radius\": %.9g}, "
             "\"objects\": [%s]}",
             eye[0], eye[1], eye[2], target[0], target[1], target[2], FOV_Y_DEG,
             (double)radius, object);
    th_scene(json, out);
}

/* G-buffer with per-vertex curvature smoothed over smooth * R (cli's
   convention; 0 = unsmoothed). */
static void mesh_view(const scene *s, float smooth, pipe_view *v)
{
    char err[1024];
    th_context();
    if (!pipe_view_create(s, W, H, false, smooth, v, err, sizeof err))
        fail_msg("G-buffer with per-vertex curvature: %s", err);
    assert_non_null(v->vertex_curvature);
    assert_true(v->gbuffer.curvature_tex != 0);
}

static float *read_mesh_curvature(const pipe_view *v)
{
    float *k = calloc(2 * (size_t)W * H, sizeof(float));
    assert_non_null(k);
    comp_read(v->gbuffer.curvature_tex, GL_RG, W, H, 2, k);
    return k;
}

/* World-space point that pixel (x, y) (top row first) sees at linear depth d.
 */
static void pixel_world_point(const pipe_view *v, int x, int y, float d,
                              double out[3])
{
    float ndc_x = (2.0f * (float)x + 1.0f) / W - 1.0f;
    float ndc_y = 1.0f - (2.0f * (float)y + 1.0f) / H;
    float pv[4] = {(ndc_x + v->proj[8]) * d / v->proj[0],
                   (ndc_y + v->proj[9]) * d / v->proj[5], -d, 1};
    float pw[4];
    th_view_to_world(v, pv, pw);
    for (int k = 0; k < 3; k++)
        out[k] = pw[k];
}

/* Smallest tap step turning the normal by TAP_TURN_MIN over two steps at
   curvature k, for the footprint at the median interior depth. */
static int quantisation_safe_step(const float *depth, const unsigned char *mask,
                                  double k)
{
    return th_quantisation_safe_step(depth, mask, W, H, k, FOV_Y_DEG,
                                     TAP_TURN_MIN);
}

/* ---- rasterised per-vertex curvature ---------------------------------- */

typedef void (*truth_fn)(const double p[3], const double eye[3], double *k1,
                         double *k2);

typedef struct vs_case {
    const char *name;
    const char *object; /* JSON */
    double eye[3], target[3];
    double k_scale; /* errors are relative to this curvature */
    truth_fn truth;
} vs_case;

static double g_sphere_rho = 1; /* the sphere cases' radius, centred at 0 */

/* Sphere about the origin: +-1/rho, concave (> 0) when the eye is inside. */
static void sphere_truth(const double p[3], const double eye[3], double *k1,
                         double *k2)
{
    (void)p;
    double e2 = eye[0] * eye[0] + eye[1] * eye[1] + eye[2] * eye[2];
    *k1 = *k2 = (e2 < g_sphere_rho * g_sphere_rho ? 1 : -1) / g_sphere_rho;
}

/* Torus R = 3, r = 1 about the y axis, seen from outside (outward normal):
   across the tube -1/r, along the ring -cos v/(R + r cos v). */
static void torus_truth(const double p[3], const double eye[3], double *k1,
                        double *k2)
{
    (void)eye;
    const double R = 3, r = 1;
    double cos_v =
        fmax(-1.0, fmin(1.0, (sqrt(p[0] * p[0] + p[2] * p[2]) - R) / r));
    double ka = -1 / r, kb = -cos_v / (R + r * cos_v);
    *k1 = fmax(ka, kb);
    *k2 = fmin(ka, kb);
}

static const vs_case k_cases[] = {
    {"torus R=3 r=1",
     "{\"type\": \"torus\", \"major\": 3, \"minor\": 1, \"segments\": 256}",
     {0, 6, 8},
     {0, 0, 0},
     1,
     torus_truth},
    {"sphere outside",
     "{\"type\": \"sphere\", \"radius\": 2, \"segments\": 256}",
     {0.6, 0.8, 6},
     {0, 0, 0},
     0.5,
     sphere_truth},
    {"sphere inside, inward normals",
     "{\"type\": \"sphere\", \"radius\": 2, \"segments\": 256, \"inside\": "
     "true}",
     {0.8, 0.3, 0},
     {-1, 0.2, 0.5},
     0.5,
     sphere_truth},
    {"sphere inside, outward normals",
     "{\"type\": \"sphere\", \"radius\": 2, \"segments\": 256}",
     {0.8, 0.3, 0},
     {-1, 0.2, 0.5},
     0.5,
     sphere_truth},
};

static double pair_error(const float *a, double b1, double b2, double scale)
{
    return fmax(fabs(a[0] - b1), fabs(a[1] - b2)) / scale;
}

static void test_mesh_curvature_matches_truth_and_screen(void **state)
{
    (void)state;
    g_sphere_rho = 2;
    for (size_t ci = 0; ci < sizeof k_cases / sizeof k_cases[0]; ci++) {
        const vs_case *c = &k_cases[ci];
        scene s;
        load_scene(c->object, c->eye, c->target, 0.5f, &s);
        pipe_view v;
        mesh_view(&s, 0.0f, &v);
        float *depth = th_read_depth(&v);
        unsigned char *mask = th_interior_mask(depth, W, H, SILHOUETTE_PX);
        int step = quantisation_safe_step(depth, mask, c->k_scale);
        unsigned char *mask_screen = th_interior_mask(
            depth, W, H, step > SILHOUETTE_PX ? step : SILHOUETTE_PX);
        float *km = read_mesh_curvature(&v);
        float *ks = th_curvature(&v, CAO_ESTIMATOR_FIT, step);
        th_stats vs_truth = {0}, vs_screen = {0};
        double mean_k1 = 0;
        for (int y = 0; y < H; y++)
            for (int x = 0; x < W; x++) {
                int i = y * W + x;
                if (!mask[i])
                    continue;
                double p[3], k1, k2;
                pixel_world_point(&v, x, y, depth[i], p);
                c->truth(p, c->eye, &k1, &k2);
                th_stats_add(&vs_truth,
                             pair_error(&km[2 * i], k1, k2, c->k_scale));
                mean_k1 += km[2 * i];
                if (mask_screen[i])
                    th_stats_add(&vs_screen,
                                 pair_error(&km[2 * i], ks[2 * i],
                                            ks[2 * i + 1], c->k_scale));
            }
        mean_k1 /= (double)vs_truth.n;
        printf("%-31s %5ld px: mesh vs truth worst %.4f rms %.4f | mesh vs "
               "screen (step %d)"
               " worst %.4f rms %.4f | mean mesh k1 %+.4f\n",
               c->name, vs_truth.n, vs_truth.worst, th_stats_rms(&vs_truth),
               step, vs_screen.worst, th_stats_rms(&vs_screen), mean_k1);
        assert_true(vs_truth.n > W * H / 20);
        assert_true(vs_screen.n > W * H / 20);
        assert_true(vs_truth.worst < MESH_VS_TRUTH_TOLERANCE);
        assert_true(vs_screen.worst < MESH_VS_SCREEN_TOLERANCE);
        free(ks);
        free(km);
        free(mask_screen);
        free(mask);
        free(depth);
        pipe_view_destroy(&v);
        scene_free(&s);
    }
}

/* ---- AO from the per-vertex source ----------------------------------- */

/* docs/DESIGN.md section 2, eq. (2)+(5) with a = T_h. */
static double paper_occlusion(double kappa, double t_h)
{
    double x = fmin(kappa * t_h, 2.0), theta = acos(sqrt(0.5 * x));
    return fmin(kappa * (PI_D - theta - 0.5 * sin(2 * theta)) / 4, 1.0);
}

/* Runs spec on s with the per-vertex smoothing the spec asks for (as the
   render tool does); AO top row first. */
static float *run_mesh_source(const scene *s, const char *spec, pipe_view *v)
{
    pipe_method m;
    char err[512];
    if (!pipe_parse_method(spec, &m, err, sizeof err))
        fail_msg("%s", err);
    assert_true(m.mesh_source);
    mesh_view(s, m.smooth, v);
    return th_run(s, v, spec);
}

static void check_uniform(const char *label, const float *ao,
                          const float *depth, double expect, double tol)
{
    double worst = 0, sum = 0;
    long n = 0;
    for (int i = 0; i < W * H; i++) {
        if (!(depth[i] > 0))
            continue;
        worst = fmax(worst, fabs(ao[i] - expect));
        sum += ao[i];
        n++;
    }
    printf("%-44s %5ld px: expected %.4f mean %.4f worst |error| %.4f\n", label,
           n, expect, sum / (double)n, worst);
    assert_true(n > W * H / 4);
    assert_true(worst <= tol);
}

static void test_mesh_source_ao_inside_sphere(void **state)
{
    (void)state;
    const double rho = 2.0, radius = 0.8 * rho, x = radius / (2 * rho);
    static const char *const objects[2] = {
        "{\"type\": \"sphere\", \"radius\": 2, \"segments\": 256, \"inside\": "
        "true}",
        "{\"type\": \"sphere\", \"radius\": 2, \"segments\": 256}"};
    static const char *const specs[] = {
        "curv-ball:source=mesh", "curv-cap:source=mesh",
        "curv-paper:source=mesh", "curv-ball:source=mesh,smooth=0"};
    const double expect[] = {1 - x * x, 1 - x,
                             1 - paper_occlusion(1 / rho, radius), 1 - x * x};
    const double eye[3] = {0.8, 0.3, 0}, target[3] = {-1, 0.2, 0.5};
    for (int oi = 0; oi < 2; oi++)
        for (size_t si = 0; si < sizeof specs / sizeof specs[0]; si++) {
            scene s;
            load_scene(objects[oi], eye, target, (float)radius, &s);
            pipe_view v;
            float *ao = run_mesh_source(&s, specs[si], &v);
            float *depth = th_read_depth(&v);
            char label[128];
            snprintf(label, sizeof label, "%s, %s normals", specs[si],
                     oi == 0 ? "inward" : "outward");
            check_uniform(label, ao, depth, expect[si], 0.01);
            free(depth);
            free(ao);
            pipe_view_destroy(&v);
            scene_free(&s);
        }
}

/* Convex everywhere: the ball and cap models see no occlusion. */
static void test_mesh_source_ao_outside_sphere_is_open(void **state)
{
    (void)state;
    const double eye[3] = {0.6, 0.8, 6}, target[3] = {0, 0, 0};
    static const char *const specs[] = {"curv-ball:source=mesh",
                                        "curv-cap:source=mesh",
                                        "curv-paper:source=mesh"};
    for (size_t si = 0; si < sizeof specs / sizeof specs[0]; si++) {
        scene s;
        load_scene("{\"type\": \"sphere\", \"radius\": 2, \"segments\": 256}",
                   eye, target, 1.6f, &s);
        pipe_view v;
        float *ao = run_mesh_source(&s, specs[si], &v);
        float *depth = th_read_depth(&v);
        char label[128];
        snprintf(label, sizeof label, "%s, outside", specs[si]);
        check_uniform(label, ao, depth, 1.0, 1e-3);
        free(depth);
        free(ao);
        pipe_view_destroy(&v);
        scene_free(&s);
    }
}

/* ---- degenerate meshes ------------------------------------------------ */

static const char *k_obj_path = "/tmp/curvao_test_vertex_source_degenerate.obj";

/* A Gaussian bump on a 24 x 24 grid with analytic normals, plus faces that
   break per-face fits: a repeated index, coincident vertices, three
   collinear vertices, a sliver of area ~1e-6, a triangle with a 1e-7 edge,
   zero and non-unit normals, and a fold (two coincident triangles facing
   opposite ways). */
static void write_degenerate_obj(void)
{
    FILE *f = fopen(k_obj_path, "w");
    if (!f)
        fail_msg("cannot write %s", k_obj_path);
    enum { N = 24 };
    int vcount = 0;
    for (int j = 0; j <= N; j++)
        for (int i = 0; i <= N; i++) {
            double x = -1.5 + 3.0 * i / N, z = -1.5 + 3.0 * j / N;
            double h = 0.6 * exp(-2 * (x * x + z * z));
            double dhx = -4 * x * h, dhz = -4 * z * h,
                   l = sqrt(dhx * dhx + 1 + dhz * dhz);
            fprintf(f, "v %.9g %.9g %.9g\nvn %.9g %.9g %.9g\n", x, h, z,
                    -dhx / l, 1 / l, -dhz / l);
            vcount++;
        }
    for (int j = 0; j < N; j++)
        for (int i = 0; i < N; i++) {
            int a = j * (N + 1) + i + 1, b = a + 1, c = a + N + 1, d = c + 1;
            fprintf(f, "f %d//%d %d//%d %d//%d\nf %d//%d %d//%d %d//%d\n", a, a,
                    c, c, b, b, b, b, c, c, d, d);
        }
    /* Extra vertices (index: vcount + k) with their own normals. */
    static const double extra[][6] = {
        {0.2, 1.0, 0.2, 0, 0, 0},        /* 1: zero normal */
        {0.2, 1.0, 0.2, 0, 1, 0},        /* 2: coincident with 1 */
        {0.5, 1.0, 0.2, 0, 3, 0},        /* 3: non-unit normal */
        {0.8, 1.0, 0.2, 0, 1, 0},        /* 4: collinear with 1 and 3 */
        {0.2, 1.0, 0.5, 1, 1, 0},        /* 5 */
        {0.2 + 1e-7, 1.0, 0.5, 0, 1, 1}, /* 6: 1e-7 from 5 */
        {0.9, 1.0, 0.9, 0, 1, 0},        /* 7 */
        {-0.9, 1.0, 0.9, 0, -1, 0},      /* 8 */
        {0.0, 1.0, 0.9 + 1e-6, 0, 1, 0}, /* 9: sliver 7-8-9 */
        {-0.5, 0.9, -0.5, 0, 1, 0},      /* 10 */
        {-0.2, 0.9, -0.5, 0, 1, 0},      /* 11 */
        {-0.5, 0.9, -0.2, 0, 1, 0},      /* 12 */
    };
    const int ne = (int)(sizeof extra / sizeof extra[0]);
    for (int k = 0; k < ne; k++)
        fprintf(f, "v %.9g %.9g %.9g\nvn %.9g %.9g %.9g\n", extra[k][0],
                extra[k][1], extra[k][2], extra[k][3], extra[k][4],
                extra[k][5]);
    static const int faces[][3] = {
        {1, 1, 3},    /* repeated index */
        {1, 2, 3},    /* coincident vertices */
        {1, 3, 4},    /* collinear: zero area */
        {5, 6, 3},    /* 1e-7 edge */
        {7, 8, 9},    /* sliver */
        {10, 11, 12}, /* a fold: the same triangle twice, opposite windings */
        {10, 12, 11}, {5, 3, 7}, /* an ordinary face joining the pieces */
    };
    for (size_t k = 0; k < sizeof faces / sizeof faces[0]; k++) {
        int a = vcount + faces[k][0], b = vcount + faces[k][1],
            c = vcount + faces[k][2];
        fprintf(f, "f %d//%d %d//%d %d//%d\n", a, a, b, b, c, c);
    }
    fclose(f);
}

static void test_degenerate_mesh_gives_finite_ao(void **state)
{
    (void)state;
    write_degenerate_obj();
    char object[256];
    snprintf(object, sizeof object, "{\"type\": \"mesh\", \"path\": \"%s\"}",
             k_obj_path);
    const double eye[3] = {0.4, 2.2, 2.6}, target[3] = {0, 0.4, 0};
    static const char *const specs[] = {
        "curv-ball:source=mesh", "curv-cap:source=mesh",
        "curv-paper:source=mesh", "curv-ball:source=mesh,smooth=0"};
    for (size_t si = 0; si < sizeof specs / sizeof specs[0]; si++) {
        scene s;
        load_scene(object, eye, target, 0.5f, &s);
        if (si == 0) {
            vcurv_mesh vm = {s.mesh.positions, s.mesh.normals, s.mesh.indices,
                             s.mesh.vertex_count, s.mesh.index_count};
            float *k = malloc(2 * sizeof(float) * s.mesh.vertex_count);
            assert_non_null(k);
            vcurv_stats st;
            char err[256];
            assert_true(vcurv_compute(&vm, NULL, k, &st, err, sizeof err));
            printf("degenerate mesh: %u vertices, %u triangles reach vcurv, %u "
                   "degenerate,"
                   " %u isolated vertices\n",
                   s.mesh.vertex_count, s.mesh.index_count / 3,
                   st.degenerate_faces, st.isolated_vertices);
            free(k);
        }
        pipe_view v;
        float *ao = run_mesh_source(&s, specs[si], &v);
        float *depth = th_read_depth(&v);
        for (uint32_t i = 0; i < 2 * s.mesh.vertex_count; i++)
            if (!isfinite(v.vertex_curvature[i]))
                fail_msg("vertex %u: curvature %g", i / 2,
                         (double)v.vertex_curvature[i]);
        float *km = read_mesh_curvature(&v);
        long covered = 0, bad = 0, occluded = 0;
        for (int i = 0; i < W * H; i++) {
            bool geometry = depth[i] > 0;
            covered += geometry;
            if (!(ao[i] >= 0.0f && ao[i] <= 1.0f) ||
                (!geometry && ao[i] != 1.0f) || !isfinite(km[2 * i]) ||
                !isfinite(km[2 * i + 1]))
                bad++;
            occluded += geometry && ao[i] < 0.999f;
        }
        printf("degenerate mesh %-32s %5ld px covered, %ld occluded, %ld bad\n",
               specs[si], covered, occluded, bad);
        assert_true(covered > W * H / 10);
        assert_int_equal(bad, 0);
        free(km);
        free(depth);
        free(ao);
        pipe_view_destroy(&v);
        scene_free(&s);
    }
    remove(k_obj_path);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_mesh_curvature_matches_truth_and_screen),
        cmocka_unit_test(test_mesh_source_ao_inside_sphere),
        cmocka_unit_test(test_mesh_source_ao_outside_sphere_is_open),
        cmocka_unit_test(test_degenerate_mesh_gives_finite_ao),
    };
    return cmocka_run_group_tests(tests, NULL, th_group_teardown);
}
