/* test_curv.c - the combined method `curv` (CAO_METHOD_CURV: curvature plus
 * the crease/contact term, docs/DESIGN.md section 10) on the GPU (or
 * llvmpipe):
 *   - deterministic and noise-free: two renders of one context, and two
 *     contexts from one desc, are bit-identical;
 *   - closed-form sanity: inside a sphere (ball model, 1 - (R/2rho)^2), an
 *     open plane (1);
 *   - resources: what each setting makes (passes, programs, textures), no
 *     noise, no blur, and for shape=quadric exactly the 256x256 R16F table
 *     on top.
 * Across a crease against the wedge closed form: test_curv_wedge.c. The
 * stiff set and scale invariance of curv are in test_stiff.c.
 */
#include "harness.h"

#include "cao_constants.h"
#include "glh.h"

#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <cmocka.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* ---- 1. deterministic, noise-free ------------------------------------ */

enum { DW = 192, DH = 144 };

static float *render_into(cao_context *ao, const pipe_view *v, GLuint tex)
{
    cao_frame f = pipe_frame(v);
    f.output_texture = tex;
    if (cao_render(ao, &f) != CAO_OK)
        fail_msg("cao_render: %s", cao_last_error(ao));
    char err[512];
    if (!ctx_check("curv render", err, sizeof err))
        fail_msg("%s", err);
    float *out = malloc((size_t)v->width * (size_t)v->height * sizeof(float));
    assert_non_null(out);
    glh_read_texture(tex, GL_RED, v->width, v->height, 1, out);
    return out;
}

static size_t count_different(const float *a, const float *b, size_t n)
{
    size_t k = 0;
    for (size_t i = 0; i < n; i++)
        k += memcmp(&a[i], &b[i], sizeof(float)) != 0;
    return k;
}

static void test_deterministic(void **state)
{
    (void)state;
    static const char *const specs[] = {"curv", "curv:contact=off",
                                        "curv:horizon=wedge"};
    scene s; /* planes, spheres, a box (creases), a torus, contacts */
    th_scene(th_mixed_scene_json(64, ""), &s);
    pipe_view v;
    th_view(&s, DW, DH, &v);
    const size_t n = (size_t)DW * DH;
    float *first[3];
    for (size_t m = 0; m < 3; m++) {
        cao_context *a = th_create(specs[m], &s, &v);
        GLuint t0 = glh_texture(GL_R32F, DW, DH),
               t1 = glh_texture(GL_R32F, DW, DH);
        float *f0 = render_into(a, &v, t0);
        float *f1 = render_into(a, &v, t1); /* another output */
        float *f2 = render_into(a, &v, t0); /* the same output again */
        cao_context *b = th_create(specs[m], &s, &v);
        float *g0 = render_into(b, &v, t1);
        size_t d01 = count_different(f0, f1, n),
               d02 = count_different(f0, f2, n),
               dab = count_different(f0, g0, n);
        double occluded = 0, lo = 1;
        for (size_t i = 0; i < n; i++) {
            occluded += 1.0 - f0[i];
            lo = fmin(lo, f0[i]);
        }
        printf("%-20s differing px: frame 2 %zu, frame 3 %zu, second context "
               "%zu; mean occlusion %.4f, min AO %.3f\n",
               specs[m], d01, d02, dab, occluded / (double)n, lo);
        assert_int_equal(d01, 0);
        assert_int_equal(d02, 0);
        assert_int_equal(dab, 0);
        assert_true(occluded / (double)n > 1e-3); /* something to compare */
        first[m] = f0;
        free(f1);
        free(f2);
        free(g0);
        glDeleteTextures(1, &t0);
        glDeleteTextures(1, &t1);
        cao_destroy(b);
        cao_destroy(a);
    }
    /* the horizon does something on this scene (creases, contacts) */
    size_t crease_px = count_different(first[0], first[1], n);
    printf("curv vs curv:contact=off: %zu px differ\n", crease_px);
    assert_true(crease_px > n / 100);
    for (size_t m = 0; m < 3; m++)
        free(first[m]);
    pipe_view_destroy(&v);
    scene_free(&s);
}

/* ---- 2. sanity against closed forms ---------------------------------- */

/* The inside of a sphere of radius rho, R = 0.8 rho: the ball model's
   1 - (R/(2 rho))^2 = 0.84 (docs/DESIGN.md 2.3; test_curvature_gpu.c's
   scene). A smooth sphere has no crease, so curv should stay near it. */
#define SPHERE_TOL 0.03
/* Pixels this share of the image size from each border are left out: the
   taps of those near it leave the image (background: nothing found). */
#define SPHERE_BORDER_SHARE 0.125

static void test_inside_sphere(void **state)
{
    (void)state;
    enum { SW = 160, SH = 128 };
    const double rho = 2.0, radius = 0.8 * rho, x = radius / (2 * rho),
                 expect = 1 - x * x;
    static const char *const eyes[2] = {"[0, 0, 0]", "[0.8, 0.3, 0]"};
    static const char *const targets[2] = {"[1, 0, 0]", "[-1, 0.2, 0.5]"};
    static const char *const specs[] = {"curv", "curv:shape=quadric",
                                        "curv:crease=off"};
    for (int cam = 0; cam < 2; cam++) {
        char json[1024];
        snprintf(json, sizeof json,
                 "{\"camera\": {\"eye\": %s, \"target\": %s,"
                 " \"fov_y_deg\": 45, \"near\": 0.05, \"far\": 100},"
                 " \"ao\": {\"radius\": %.9g},"
                 " \"objects\": [{\"type\": \"sphere\", \"radius\": %g,"
                 " \"segments\": 256, \"inside\": true}]}",
                 eyes[cam], targets[cam], radius, rho);
        scene s;
        th_scene(json, &s);
        pipe_view v;
        th_view(&s, SW, SH, &v);
        const int bx = (int)(SW * SPHERE_BORDER_SHARE),
                  by = (int)(SH * SPHERE_BORDER_SHARE);
        for (size_t m = 0; m < sizeof specs / sizeof *specs; m++) {
            float *ao = th_run(&s, &v, specs[m]);
            double sum = 0, worst = 0, all_sum = 0;
            long n = 0;
            for (int y = 0; y < SH; y++)
                for (int xx = 0; xx < SW; xx++) {
                    double a = ao[y * SW + xx];
                    all_sum += a;
                    if (y < by || y >= SH - by || xx < bx || xx >= SW - bx)
                        continue;
                    sum += a;
                    worst = fmax(worst, fabs(a - expect));
                    n++;
                }
            double mean = sum / (double)n;
            printf("inside sphere cam %d %-20s expected %.4f: interior mean "
                   "%.4f (|e| %.4f), worst |e| %.4f; whole image mean %.4f\n",
                   cam, specs[m], expect, mean, fabs(mean - expect), worst,
                   all_sum / (SW * SH));
            if (strcmp(specs[m], "curv") == 0)
                assert_true(fabs(mean - expect) <= SPHERE_TOL);
            free(ao);
        }
        pipe_view_destroy(&v);
        scene_free(&s);
    }
}

static void test_open_plane(void **state)
{
    (void)state;
    enum { PW = 192, PH = 144 };
    scene s;
    th_open_plane_scene(&s);
    pipe_view v;
    float *depth = th_view_depth(&s, PW, PH, &v);
    static const char *const specs[] = {"curv", "curv:shape=quadric"};
    for (size_t m = 0; m < 2; m++) {
        float *ao = th_run(&s, &v, specs[m]);
        double lo = 1;
        long hits = 0, background_dark = 0;
        for (int i = 0; i < PW * PH; i++) {
            if (depth[i] > 0) {
                hits++;
                lo = fmin(lo, ao[i]);
            } else {
                background_dark += ao[i] != 1.0f;
            }
        }
        printf("open plane %-20s %ld px, min AO %.5f\n", specs[m], hits, lo);
        assert_true(hits > PW * PH / 4);
        assert_true(lo >= 0.99);
        assert_int_equal(background_dark, 0);
        free(ao);
    }
    free(depth);
    pipe_view_destroy(&v);
    scene_free(&s);
}

/* A plane that fills the picture to its left and right edges and recedes
   across them (the camera rolled, so that depth changes along a row):
   the slice horizon's taps past the edge must read background, as
   cao_depth does. The pass reads its depth through a sampler with a
   border of 0 for that (cao_curv.c); read clamped to the edge instead,
   past the edge the last column's depth stands nearer than the plane's
   continuation there, a false occluder (min AO 0.880 at half size when
   the pass was run without the sampler). mask=off runs the horizon on
   every tile (a lone plane has no crease tile), at both sizes. */
static void test_plane_across_the_image_edge(void **state)
{
    (void)state;
    enum { PW = 192, PH = 144 };
    scene s;
    th_scene("{\"camera\": {\"eye\": [2.5, 1, 3], \"target\": [-1, 0, 0],"
             " \"up\": [0.6, 1, 0]},"
             " \"ao\": {\"radius\": 0.3},"
             " \"objects\": [{\"type\": \"plane\", \"size\": [60, 60]}]}",
             &s);
    pipe_view v;
    float *depth = th_view_depth(&s, PW, PH, &v);
    long edge_hits = 0;
    for (int y = 0; y < PH; y++)
        edge_hits += (depth[y * PW] > 0) + (depth[y * PW + PW - 1] > 0);
    assert_true(edge_hits > PH); /* the plane crosses both side edges */
    static const char *const specs[] = {"curv:mask=off",
                                        "curv:mask=off,scale=1"};
    for (size_t m = 0; m < 2; m++) {
        float *ao = th_run(&s, &v, specs[m]);
        double lo = 1;
        for (int i = 0; i < PW * PH; i++)
            if (depth[i] > 0)
                lo = fmin(lo, ao[i]);
        printf("plane across the image edge %-22s min AO %.5f\n", specs[m], lo);
        assert_true(lo >= 0.99);
        free(ao);
    }
    free(depth);
    pipe_view_destroy(&v);
    scene_free(&s);
}

/* The flat-ish wedge (150 degrees) far from its edge (s/R > 1.5): no tap
   reaches the other face, the floor is a plane, AO is 1 up to rounding. */
/* ---- 3. resources ---------------------------------------------------- */

enum { RW = 384, RH = 256 };

static cao_resources resources_of(const char *spec)
{
    pipe_method m;
    char err[256];
    if (!pipe_parse_method(spec, &m, err, sizeof err))
        fail_msg("%s: %s", spec, err);
    cao_context *ao = th_create_parsed(&m, spec, RW, RH);
    cao_resources r;
    assert_int_equal(cao_get_resources(ao, &r), CAO_OK);
    printf("%-20s %d program(s), %d pass(es), %zu texture bytes, %d noise, "
           "%d blur\n",
           spec, r.programs, r.passes, r.texture_bytes, r.noise_textures,
           r.blur_targets);
    cao_destroy(ao);
    return r;
}

/* Make only what is used: curv's crease and contact pass and its tile mask
   exist only while either term is on, the mask only with mask=on, the
   footprint normals only for the crease half with filter=on (the contact
   half reads the point normal), the quadric table only with
   shape=quadric. */
static void test_resources(void **state)
{
    (void)state;
    /* At full size (test_halfres.c has the two passes and the half-size
       targets that half size, the default, adds). The first six read the
       crease tiles as wedges, which has the footprint normals. */
    static const char *const specs[] = {
        "curv:scale=1,horizon=wedge",
        "curv:scale=1,horizon=wedge,crease=off",
        "curv:scale=1,horizon=wedge,shape=quadric",
        "curv:scale=1,crease=off,contact=off",
        "curv:scale=1,horizon=wedge,mask=off",
        "curv:scale=1,horizon=wedge,filter=off",
        "curv:scale=1",
        "curv:scale=1,contact=off",
        "curv:scale=1,mask=off"};
    enum { N = sizeof specs / sizeof *specs };
    cao_resources r[N];
    for (int i = 0; i < N; i++) {
        r[i] = resources_of(specs[i]);
        assert_int_equal(r[i].noise_textures, 0);
        assert_int_equal(r[i].blur_targets, 0);
    }
    const size_t output = (size_t)RW * RH * 2; /* R16F */
    const size_t tiles = /* RG16F classes + R8 mask + R16F runs */
        7 * (size_t)((RW + CAO_CREASE_TILE_PX - 1) / CAO_CREASE_TILE_PX) *
        (size_t)((RH + CAO_CREASE_TILE_PX - 1) / CAO_CREASE_TILE_PX);
    /* the footprint normals: RGBA16F, one texel per 2 x 2 block */
    const size_t footprint = th_footprint_bytes(RW, RH);
    /* the default: the footprint normals, classify, dilate, runs, then the
       curvature term alone on the unmarked tiles and with the crease term
       on the marked ones */
    for (int i = 0; i < 3; i += 2) {
        assert_int_equal(r[i].programs, 6);
        assert_int_equal(r[i].passes, 6);
        assert_string_equal(r[i].pass_names[0], "footprint");
        assert_string_equal(r[i].pass_names[1], "crease-classify");
        assert_string_equal(r[i].pass_names[2], "crease-dilate");
        assert_string_equal(r[i].pass_names[3], "crease-runs");
        assert_string_equal(r[i].pass_names[4], "curv");
        assert_string_equal(r[i].pass_names[5], "crease");
    }
    assert_int_equal(r[0].texture_bytes, output + tiles + footprint);
    /* crease=off: the contacts alone, on the marked tiles, no footprint */
    assert_int_equal(r[1].programs, 5);
    assert_int_equal(r[1].passes, 5);
    assert_false(th_has_pass(&r[1], "footprint"));
    assert_int_equal(r[1].texture_bytes, output + tiles);
    /* the quadric table: one CAO_QUADRIC_TABLE_N^2 R16F texture on top */
    assert_int_equal(r[2].texture_bytes - r[0].texture_bytes,
                     (size_t)CAO_QUADRIC_TABLE_N * CAO_QUADRIC_TABLE_N * 2);
    assert_int_equal(CAO_QUADRIC_TABLE_N, 256);
    /* both terms off: the curvature pass alone, nothing else */
    assert_int_equal(r[3].programs, 1);
    assert_int_equal(r[3].passes, 1);
    assert_int_equal(r[3].texture_bytes, output);
    /* mask=off: the footprint normals, then the curvature and crease terms
       in one pass everywhere, no tiles */
    assert_int_equal(r[4].programs, 2);
    assert_int_equal(r[4].passes, 2);
    assert_string_equal(r[4].pass_names[0], "footprint");
    assert_true(th_has_pass(&r[4], "crease"));
    assert_false(th_has_pass(&r[4], "crease-classify"));
    assert_int_equal(r[4].texture_bytes, output + footprint);
    /* filter=off: no footprint normals, the point sample */
    assert_int_equal(r[5].passes, 5);
    assert_false(th_has_pass(&r[5], "footprint"));
    assert_int_equal(r[5].texture_bytes, output + tiles);
    /* horizon=slice (the default): the tiles and both passes, no
       footprint normals (its horizon reads the point normal) */
    assert_int_equal(r[6].programs, 5);
    assert_int_equal(r[6].passes, 5);
    assert_false(th_has_pass(&r[6], "footprint"));
    assert_string_equal(r[6].pass_names[0], "crease-classify");
    assert_string_equal(r[6].pass_names[4], "crease");
    assert_int_equal(r[6].texture_bytes, output + tiles);
    /* its horizon off: the curvature pass alone */
    assert_int_equal(r[7].passes, 1);
    assert_int_equal(r[7].texture_bytes, output);
    /* without the mask: the horizon everywhere, in one pass */
    assert_int_equal(r[8].passes, 1);
    assert_string_equal(r[8].pass_names[0], "crease");
    assert_int_equal(r[8].texture_bytes, output);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_deterministic),
        cmocka_unit_test(test_inside_sphere),
        cmocka_unit_test(test_open_plane),
        cmocka_unit_test(test_plane_across_the_image_edge),
        cmocka_unit_test(test_resources),
    };
    int rc = cmocka_run_group_tests(tests, NULL, NULL);
    th_context_release();
    return rc;
}
