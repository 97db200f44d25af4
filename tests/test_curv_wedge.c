/* test_curv_wedge.c - the combined method `curv` across a crease, on the GPU
 * (or llvmpipe): floor-face AO across the wedge scenes
 * (bench/scenes/wedge_*.json) against the wedge closed form 1 -
 * cao_occlusion_wedge(s/R, beta) of docs/DESIGN.md section 2.4, for the
 * default (four slices), the two axes alone and the wedge reading:
 *   - 90, 120 and 150 degrees within 0.02 mean |e| where the taps can see
 *     the edge (s < CAO_CREASE_FAR x R), for every reading; farther out,
 *     and within 2 px of the wall, reported only;
 *   - the 45-degree overhang asserted for the default, reported for the
 *     other two;
 *   - the flat wedge (150 degrees) far from its edge reads 1.
 * Ground truth comes from the scene's own geometry (the pixel's world
 * position from its linear depth along the camera ray) and the closed form,
 * never from the shaders. test_curv.c has the rest of curv's checks.
 */
#include "harness.h"

#include "cao_constants.h"
#include "curvao_math.h"
#include "glh.h"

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

/* ---- geometry of a view ---------------------------------------------- */

/* Camera position in world space (the view matrix's inverse translation). */
static void eye_world(const pipe_view *v, double out[3])
{
    mat4 view, inv;
    memcpy(view, v->view, sizeof view);
    glm_mat4_inv(view, inv);
    for (int k = 0; k < 3; k++)
        out[k] = inv[3][k];
}

/* Window position (top row first, pixel units, centres at +0.5) of world
   point p; false if it is behind the camera. */
static bool project(const pipe_view *v, const double p[3], double *px,
                    double *py)
{
    mat4 view, proj, vp;
    memcpy(view, v->view, sizeof view);
    memcpy(proj, v->proj, sizeof proj);
    glm_mat4_mul(proj, view, vp);
    vec4 pw = {(float)p[0], (float)p[1], (float)p[2], 1}, c;
    glm_mat4_mulv(vp, pw, c);
    if (!(c[3] > 0))
        return false;
    *px = (c[0] / c[3] + 1.0) * 0.5 * v->width;
    *py = (1.0 - c[1] / c[3]) * 0.5 * v->height;
    return true;
}

/* The floor point p (plane y = 0) is "away from the image border" when the
   whole circle of radius r about it on the floor projects at least margin
   px inside the image: the crease taps (at most CAO_CREASE_FAR x R along
   the pixel's plane, cao_crease_tap_distance) then land in the image. */
static bool floor_circle_inside(const pipe_view *v, const double p[3], double r,
                                double margin)
{
    for (int k = 0; k < 16; k++) {
        double a = 2.0 * PI_D * k / 16.0,
               q[3] = {p[0] + r * cos(a), p[1], p[2] + r * sin(a)};
        double x, y;
        if (!project(v, q, &x, &y) || x < margin || y < margin ||
            x > v->width - margin || y > v->height - margin)
            return false;
    }
    return true;
}

static void load_bench_scene(const char *name, scene *s)
{
    char path[1024];
    scene_error e;
    snprintf(path, sizeof path, "%s/bench/scenes/%s.json", CURVAO_SOURCE_DIR,
             name);
    if (!scene_load(path, s, &e))
        fail_msg("%s", e.msg);
}

/* ---- across a wedge: GPU against the closed form --------------------- */

enum { WW = 320, WH = 180 };
/* The wedge files' "size": [length along the edge (z), extent of each face]. */
#define WEDGE_LENGTH 12.0
#define WEDGE_EXTENT 6.0
/* The asserted band of c = s/R: inside CAO_CREASE_FAR (0.7), where a tap on
   the far face exists; above 0.05 R, where the tap's quantised position and
   normal (CAO_CREASE_SLACK_R) still resolve the edge's distance. */
#define WEDGE_C_LO 0.05
#define WEDGE_C_HI 0.45
/* The reported band: creases beyond the tap are missed by design. */
#define WEDGE_C_FAR 1.0
#define WEDGE_MEAN_TOL 0.02
/* Image-border margin beyond the tap circle, px. */
#define WEDGE_BORDER_PX 2.0

typedef struct band {
    long n;
    double sum_abs, sum, max_abs, max_at;
} band;

static void band_add(band *b, double err, double c)
{
    b->n++;
    b->sum += err;
    b->sum_abs += fabs(err);
    if (fabs(err) > b->max_abs) {
        b->max_abs = fabs(err);
        b->max_at = c;
    }
}

static double band_mean_abs(const band *b)
{
    return b->n ? b->sum_abs / (double)b->n : 0.0;
}

typedef struct wedge_result {
    band near_, far_, flat; /* c in (LO, HI), (HI, FAR), > 1.5 */
    /* c in (LO, HI) but within WEDGE_FOOTPRINT_PX of the other face */
    band footprint;
    double min_flat_ao;
} wedge_result;

/* The crease term reads the pixel's normal over its 3 px footprint
   (filter=on, docs/DESIGN.md 10.2); a floor pixel that near the edge blends
   the wall's normal into its own plane. Those are reported apart, not
   asserted. */
#define WEDGE_FOOTPRINT_PX 2

/* Whether a pixel within WEDGE_FOOTPRINT_PX of (x, y) holds geometry off the
   floor face (normal . nf below 0.9999). */
static bool near_other_face(const float *depth, const float *normal, int x,
                            int y, const double nf[3])
{
    for (int dy = -WEDGE_FOOTPRINT_PX; dy <= WEDGE_FOOTPRINT_PX; dy++)
        for (int dx = -WEDGE_FOOTPRINT_PX; dx <= WEDGE_FOOTPRINT_PX; dx++) {
            int qx = x + dx, qy = y + dy;
            if (qx < 0 || qy < 0 || qx >= WW || qy >= WH)
                continue;
            size_t q = (size_t)qy * WW + (size_t)qx;
            const float *n = normal + 3 * q;
            if (depth[q] > 0 &&
                n[0] * nf[0] + n[1] * nf[1] + n[2] * nf[2] < 0.9999)
                return true;
        }
    return false;
}

/* Floor-face pixels of wedge_<angle> (y = 0, x < 0; the edge is the z axis)
 * at distance s = -x from the edge, against 1 - wedge(s/R, beta); pixels
 * within R of the floor's outer rims, or whose tap circle leaves the image,
 * are left out. */
static wedge_result measure_wedge(int angle, const char *spec)
{
    char name[32];
    snprintf(name, sizeof name, "wedge_%d", angle);
    scene s;
    load_bench_scene(name, &s);
    pipe_view v;
    th_view(&s, WW, WH, &v);
    float *depth = th_read_depth(&v), *normal = th_read_normals(&v);
    float *ao = th_run(&s, &v, spec);
    const double R = (double)s.ao_radius, beta = angle * PI_D / 180.0;
    /* the floor's normal (0, 1, 0) in view space: the view's column 1 */
    const double nf[3] = {v.view[4], v.view[5], v.view[6]};
    double eye[3];
    eye_world(&v, eye);
    wedge_result r;
    memset(&r, 0, sizeof r);
    r.min_flat_ao = 1.0;
    for (int y = 0; y < WH; y++)
        for (int x = 0; x < WW; x++) {
            size_t i = (size_t)y * WW + (size_t)x;
            double t = (double)depth[i];
            if (!(t > 0.0))
                continue;
            const float *n = normal + 3 * i;
            if (n[0] * nf[0] + n[1] * nf[1] + n[2] * nf[2] < 0.9999)
                continue; /* not the floor face */
            double d[3], p[3];
            th_pixel_ray_world(&v, x, y, d);
            for (int k = 0; k < 3; k++)
                p[k] = eye[k] + t * d[k];
            if (fabs(p[1]) > 1e-3 * t || p[0] >= 0.0 ||
                p[0] < -WEDGE_EXTENT + R || fabs(p[2]) > WEDGE_LENGTH / 2 - R)
                continue;
            if (!floor_circle_inside(&v, p, CAO_CREASE_FAR * R,
                                     WEDGE_BORDER_PX))
                continue;
            double c = -p[0] / R;
            double truth =
                1.0 - (double)cao_occlusion_wedge((float)c, (float)beta);
            double err = (double)ao[i] - truth;
            if (c > WEDGE_C_LO && c < WEDGE_C_HI)
                band_add(near_other_face(depth, normal, x, y, nf) ? &r.footprint
                                                                  : &r.near_,
                         err, c);
            else if (c >= WEDGE_C_HI && c < WEDGE_C_FAR)
                band_add(&r.far_, err, c);
            else if (c > 1.5) {
                band_add(&r.flat, err, c);
                r.min_flat_ao = fmin(r.min_flat_ao, (double)ao[i]);
            }
        }
    free(ao);
    free(normal);
    free(depth);
    pipe_view_destroy(&v);
    scene_free(&s);
    return r;
}

static void print_band(const char *spec, int angle, const band *b, double lo,
                       double hi, const char *note)
{
    printf("%s wedge %3d deg: s/R in (%.2f, %.2f): %ld px, mean |e| %.4f "
           "(signed %+.4f), max |e| %.4f at s/R %.3f%s\n",
           spec, angle, lo, hi, b->n, band_mean_abs(b),
           b->n ? b->sum / (double)b->n : 0.0, b->max_abs, b->max_at, note);
}

static void test_wedge_against_closed_form(void **state)
{
    (void)state;
    static const int angles[] = {90, 120, 150};
    /* both readings of the crease tiles: the slices (the default four, the
       two axes alone, six and eight taps a side) and the wedge closed
       form */
    static const char *const specs[] = {"curv", "curv:slices=2", "curv:steps=6",
                                        "curv:steps=8", "curv:horizon=wedge"};
    for (size_t m = 0; m < sizeof specs / sizeof *specs; m++)
        for (size_t a = 0; a < sizeof angles / sizeof *angles; a++) {
            const char *sp = specs[m];
            wedge_result r = measure_wedge(angles[a], sp);
            print_band(sp, angles[a], &r.near_, WEDGE_C_LO, WEDGE_C_HI, "");
            print_band(sp, angles[a], &r.footprint, WEDGE_C_LO, WEDGE_C_HI,
                       " [within 2 px of the wall: reported only]");
            print_band(sp, angles[a], &r.far_, WEDGE_C_HI, WEDGE_C_FAR,
                       " [reported only]");
            /* the band is populated: the check is not vacuous */
            assert_true(r.near_.n >= 200);
            assert_true(band_mean_abs(&r.near_) <= WEDGE_MEAN_TOL);
        }
}

/* The overhang (45 degrees): the default's four slices read it within the
 * bar (mean |e| 0.015 in the band, asserted); the two axes alone read it
 * too light (0.10) and the wedge misses it (0.49: cao_wedge_from_tap takes
 * a face as a crease only when its edge lies between the pixel and the
 * tap, beta >= 90 degrees) - those two reported, not asserted. */
static void test_wedge_45(void **state)
{
    (void)state;
    static const char *const specs[] = {"curv", "curv:slices=2",
                                        "curv:horizon=wedge"};
    for (size_t m = 0; m < sizeof specs / sizeof *specs; m++) {
        wedge_result r = measure_wedge(45, specs[m]);
        bool within = band_mean_abs(&r.near_) <= WEDGE_MEAN_TOL;
        print_band(specs[m], 45, &r.near_, WEDGE_C_LO, WEDGE_C_HI,
                   m == 0   ? ""
                   : within ? " [reported only: within the bar]"
                            : " [reported only: FAILS the bar]");
        print_band(specs[m], 45, &r.far_, WEDGE_C_HI, WEDGE_C_FAR,
                   " [reported only]");
        assert_true(r.near_.n >= 200);
        if (m == 0)
            assert_true(within);
    }
}

static void test_flat_wedge_far_from_edge(void **state)
{
    (void)state;
    wedge_result r = measure_wedge(150, "curv");
    printf("curv wedge 150 deg, s/R > 1.5: %ld px, min AO %.5f, mean |e| "
           "%.5f\n",
           r.flat.n, r.min_flat_ao, band_mean_abs(&r.flat));
    assert_true(r.flat.n >= 200);
    assert_true(r.min_flat_ao > 0.995);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_wedge_against_closed_form),
        cmocka_unit_test(test_wedge_45),
        cmocka_unit_test(test_flat_wedge_far_from_edge),
    };
    int rc = cmocka_run_group_tests(tests, NULL, NULL);
    th_context_release();
    return rc;
}
