/* test_footprint.c - curv's footprint normal (docs/DESIGN.md 10.2;
 * src/lib/cao_footprint.c, shaders/ao/footprint.frag and footprint.glsl).
 * Checked:
 *   - the block means are what they say: texel (x, y) the coverage-weighted
 *     box mean (sum of unit normals, count) / 4 of the 2 x 2 block at
 *     (2x, 2y), against the CPU's mean of the G-buffer, at an odd size;
 *   - they exist only where they are read: curv:horizon=wedge with its
 *     crease term and filter=on, also at half size and without the mask;
 *     not with filter=off, without the crease term, with horizon=slice
 *     (the default: its horizon reads the point normal), for other
 *     methods, for a NULL context;
 *   - what they are for: with the normals perturbed per pixel (independent
 *     draws, as sub-pixel detail that a camera move samples afresh), the
 *     AO of two draws differs less with filter=on than with filter=off;
 *   - what they cost near a silhouette: the open floor behind a sphere and a
 *     box stays open, within 0.01 at half size (the contact term keeps the
 *     point normal: a footprint across the silhouette tilts the floor's
 *     plane toward the object).
 * CURVAO_TEST_ONLY=pattern runs the matching tests only.
 */
#include "harness.h"

#include "cao_constants.h"
#include "glh.h"

#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <cmocka.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* --- The block means against the CPU's ----------------------------- */

enum { CW = 131, CH = 97 }; /* odd: the last column and row are left out */

/* The mixed scene's G-buffer at w x h, in GL order. */
static void mixed_gbuffer(int w, int h, scene *s, pipe_view *v, float **depth,
                          float **normal)
{
    th_scene(th_mixed_scene_json(96, ""), s);
    th_view(s, w, h, v);
    *depth = th_read_depth_gl(v);
    *normal = th_read_normals_gl(v);
}

/* The CPU's texel: (sum of unit normals, count) / 4 over the geometry
   pixels of the 2 x 2 block at (2 cx, 2 cy). */
static void cpu_block(const float *depth, const float *normal, int w, int cx,
                      int cy, double out[4])
{
    memset(out, 0, 4 * sizeof *out);
    for (int y = 2 * cy; y < 2 * cy + 2; y++)
        for (int x = 2 * cx; x < 2 * cx + 2; x++) {
            size_t i = (size_t)y * w + x;
            if (!(depth[i] > 0) || !isfinite(depth[i]))
                continue;
            const float *n = normal + 3 * i;
            double l = sqrt((double)n[0] * n[0] + (double)n[1] * n[1] +
                            (double)n[2] * n[2]);
            double u[3] = {0, 0, 1};
            if (l > 1e-6)
                for (int k = 0; k < 3; k++)
                    u[k] = n[k] / l;
            for (int k = 0; k < 3; k++)
                out[k] += u[k];
            out[3] += 1;
        }
    for (int k = 0; k < 4; k++)
        out[k] /= 4.0;
}

static void test_block_means(void **state)
{
    (void)state;
    scene s;
    pipe_view v;
    float *depth, *normal;
    mixed_gbuffer(CW, CH, &s, &v, &depth, &normal);
    /* at full size, where the blocks are the G-buffer's own */
    cao_context *ao = th_create("curv:scale=1,horizon=wedge", &s, &v);
    pipe_method m;
    char err[256];
    assert_true(
        pipe_parse_method("curv:scale=1,horizon=wedge", &m, err, sizeof err));
    cao_frame f = pipe_frame_for(&m, &v);
    assert_int_equal(cao_render(ao, &f), CAO_OK);
    GLuint tex = cao_footprint_normals(ao);
    assert_true(tex != 0);
    const int bw = CW / 2, bh = CH / 2;
    GLint gw = 0, gh = 0;
    glGetTextureLevelParameteriv(tex, 0, GL_TEXTURE_WIDTH, &gw);
    glGetTextureLevelParameteriv(tex, 0, GL_TEXTURE_HEIGHT, &gh);
    assert_int_equal(gw, bw);
    assert_int_equal(gh, bh);
    size_t n = (size_t)bw * bh * 4;
    float *got = malloc(n * sizeof *got);
    assert_non_null(got);
    glGetTextureImage(tex, 0, GL_RGBA, GL_FLOAT, (GLsizei)(n * sizeof *got),
                      got);
    double worst = 0;
    long mixed = 0, geometry = 0;
    for (int y = 0; y < bh; y++)
        for (int x = 0; x < bw; x++) {
            double want[4];
            cpu_block(depth, normal, CW, x, y, want);
            const float *g = got + 4 * ((size_t)y * bw + x);
            for (int k = 0; k < 4; k++)
                worst = fmax(worst, fabs((double)g[k] - want[k]));
            geometry += want[3] > 0;
            mixed += want[3] > 0 && want[3] < 1;
        }
    /* RGBA16F: one unit in the last place below 1 is 2^-11 */
    printf("footprint normals %dx%d: %ld blocks with geometry, %ld partly "
           "covered, worst |GPU - CPU| %.2e\n",
           bw, bh, geometry, mixed, worst);
    assert_true(geometry > (long)bw * bh / 4);
    assert_true(mixed > 0);
    assert_true(worst <= 1e-3);
    free(got);
    cao_destroy(ao);
    free(depth);
    free(normal);
    pipe_view_destroy(&v);
    scene_free(&s);
}

/* --- Made only where it is read ---------------------------------------- */

static void test_made_only_when_used(void **state)
{
    (void)state;
    enum { RW = 96, RH = 64 };
    static const struct {
        const char *spec;
        bool made;
    } cases[] = {{"curv:horizon=wedge", true},
                 {"curv:horizon=wedge,mask=off", true},
                 {"curv:horizon=wedge,scale=0.5", true},
                 {"curv", false},
                 {"curv:horizon=wedge,filter=off", false},
                 {"curv:horizon=wedge,crease=off", false},
                 {"curv:crease=off,contact=off", false},
                 {"curv-ball:step=auto", false},
                 {"gtao", false}};
    for (size_t c = 0; c < sizeof cases / sizeof *cases; c++) {
        pipe_method m;
        char err[256];
        assert_true(pipe_parse_method(cases[c].spec, &m, err, sizeof err));
        cao_context *ao = th_create_parsed(&m, cases[c].spec, RW, RH);
        uint32_t tex = cao_footprint_normals(ao);
        printf("%-28s footprint normals %s\n", cases[c].spec,
               tex ? "made" : "none");
        assert_int_equal(tex != 0, cases[c].made);
        cao_destroy(ao);
    }
    assert_int_equal(cao_footprint_normals(NULL), 0);
}

/* --- Steadier under sub-pixel detail ----------------------------------- */

enum { NW = 256, NH = 192 };
/* Per-pixel tilt of the perturbed normals: the sum of three uniform draws
   in [-0.5, 0.5] (standard deviation 0.5) times this, per axis (about 2.3
   degrees), renormalised - bumps below a pixel, which a camera move samples
   afresh every frame. Measured with 0.15 and 0.25 too: the AO changes
   0.83 and 0.87 times as much with filter=on (the curvature fit and the
   contact term read the point normals either way). */
#define NOISE_TILT 0.08

static uint32_t lcg(uint32_t *s)
{
    *s = *s * 1664525u + 1013904223u;
    return *s >> 8;
}

static float *perturbed(const float *normal, const float *depth, int seed)
{
    uint32_t st = (uint32_t)seed * 2654435761u + 12345u;
    float *out = malloc(sizeof(float) * 4 * NW * NH);
    assert_non_null(out);
    for (int i = 0; i < NW * NH; i++) {
        double n[3];
        for (int k = 0; k < 3; k++) {
            double r = 0;
            for (int d = 0; d < 3; d++)
                r += (double)(lcg(&st) & 0xffff) / 65535.0 - 0.5;
            n[k] = normal[3 * i + k] + NOISE_TILT * r;
        }
        double l = sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
        for (int k = 0; k < 3; k++)
            out[4 * i + k] = depth[i] > 0 ? (float)(n[k] / l) : 0.0f;
        out[4 * i + 3] = 0.0f;
    }
    return out;
}

static double rms_change(const float *a, const float *b, const float *depth)
{
    double sum = 0;
    long n = 0;
    for (int i = 0; i < NW * NH; i++)
        if (depth[i] > 0) {
            double d = (double)a[i] - (double)b[i];
            sum += d * d;
            n++;
        }
    return n ? sqrt(sum / (double)n) : 0.0;
}

static void test_steadier_under_subpixel_detail(void **state)
{
    (void)state;
    scene s;
    pipe_view v;
    float *depth, *normal;
    mixed_gbuffer(NW, NH, &s, &v, &depth, &normal);
    float *draw[2] = {perturbed(normal, depth, 1), perturbed(normal, depth, 2)};
    /* at full size: the footprint's own effect (at curv's default half
       size the downsample already keeps one sample of each 2 x 2 block, and
       the two read 0.0243 against 0.0279) */
    static const char *const specs[] = {
        "curv:scale=1,horizon=wedge", "curv:scale=1,horizon=wedge,filter=off"};
    double change[2];
    for (int m = 0; m < 2; m++) {
        float *a = th_run_arrays(depth, draw[0], NW, NH, v.proj, s.ao_radius,
                                 specs[m]);
        float *b = th_run_arrays(depth, draw[1], NW, NH, v.proj, s.ao_radius,
                                 specs[m]);
        change[m] = rms_change(a, b, depth);
        printf("%-16s two draws of the sub-pixel normals: RMS AO change "
               "%.4f\n",
               specs[m], change[m]);
        free(a);
        free(b);
    }
    /* measured: 0.0334 against 0.0437 */
    assert_true(change[1] > 0.01); /* the perturbation does move curv */
    assert_true(change[0] < 0.85 * change[1]);
    free(draw[0]);
    free(draw[1]);
    free(depth);
    free(normal);
    pipe_view_destroy(&v);
    scene_free(&s);
}

/* --- Near a silhouette at half size ------------------------------------ */

/* th_contact_scene_json(): a sphere and a box on a floor; the top third of the
   image is open floor behind them (the reference reads 1.0 there). With the
   footprint normal in the contact term too, the floor next to the objects'
   silhouettes read down to 0.976 at full size and 0.981 at half size. */

static void test_open_floor_behind_objects(void **state)
{
    (void)state;
    enum { W = 320, H = 180 };
    scene s;
    th_scene(th_contact_scene_json(), &s);
    pipe_view v;
    th_view(&s, W, H, &v);
    static const char *const specs[] = {
        "curv", "curv:scale=1,horizon=wedge", "curv:horizon=wedge,scale=0.5",
        "curv:scale=1,horizon=wedge,filter=off"};
    double lo[4];
    for (int m = 0; m < 4; m++) {
        float *ao = th_run(&s, &v, specs[m]);
        lo[m] = 1.0;
        for (int i = 0; i < W * (H / 3); i++) /* top row first */
            lo[m] = fmin(lo[m], (double)ao[i]);
        printf("%-26s open floor behind the objects: min AO %.4f\n", specs[m],
               lo[m]);
        free(ao);
    }
    /* measured (horizon=wedge; full size, half size, full size without
       the footprint): 0.9999, 0.9921, 0.9995. At half size two
       floor pixels by the box's silhouette read 0.992: the crease half
       still compares the footprint normal there, and a half-size
       footprint is 6 px of the image (reported; the bar is 0.99). */
    assert_true(lo[0] >= 0.995);
    assert_true(lo[1] >= 0.995);
    assert_true(lo[2] >= 0.99);
    assert_true(lo[3] >= 0.995);
    pipe_view_destroy(&v);
    scene_free(&s);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_block_means),
        cmocka_unit_test(test_made_only_when_used),
        cmocka_unit_test(test_steadier_under_subpixel_detail),
        cmocka_unit_test(test_open_floor_behind_objects),
    };
    th_test_filter_from_env();
    int rc = cmocka_run_group_tests(tests, NULL, NULL);
    th_context_release();
    return rc;
}
