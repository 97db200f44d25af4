/* test_depth_kinds.c - hardware depth input (cao_frame.depth_kind,
 * docs/DESIGN.md 11): the same scene handed to the library as R32F linear
 * depth, as the standard depth buffer and as a reverse-Z, infinite-far,
 * ZERO_TO_ONE depth buffer gives the same AO for every method of the
 * method table, also with no normal texture (normals from depth) at full
 * and half resolution; the prefilter's pass, program and target exist
 * only for hardware depth; bad depth kinds, formats and projections are
 * refused with a message naming the field. */
#include "harness.h"

#include "glh.h"

#include <float.h>
#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <cmocka.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

enum { W = 192, H = 108 };

/* The bar: the linearised depth differs from the G-buffer's linear depth
   only by float rounding (measured: up to ~5e-6 relative for the standard
   buffer at near/far 0.05/100, where a float window depth near 1 is coarse;
   far less for reverse-Z), which moves smooth AO by far less than 1e-3.
   Where a method takes a per-pixel yes/no decision on depth (crytek's
   sample-behind-depth test, curv's crease and contact taps), rounding can
   flip it, by any amount (one tap or sample changes sides): such pixels
   may differ by more, but at most CONVENTION_FLIP_SHARE of the image, and
   the mean difference stays below CONVENTION_MEAN_TOL. Measured
   (192x108, this scene): crytek 58 px up to 1.8e-3 with the standard
   buffer, curv 1 px 4.0e-3 with either; every other method and pixel is
   within 7.5e-4; means at most 7.6e-6. */
#define CONVENTION_TOL 1e-3
#define CONVENTION_FLIP_SHARE 0.005
#define CONVENTION_MEAN_TOL 1e-4

static const pipe_depth k_depths[3] = {PIPE_DEPTH_LINEAR, PIPE_DEPTH_HW,
                                       PIPE_DEPTH_HW_REVERSE};

/* The mixed scene (sphere on a plane, torus, box, contacts) and a crease: a
   90-degree wedge just above the floor (no coplanar faces to z-fight). */
static void mixed_scene(scene *s)
{
    th_scene(th_mixed_scene_json(
                 96, ", {\"type\": \"wedge\", \"size\": [2, 1], "
                     "\"angle_deg\": 90, \"transform\": {\"translate\": [1.7, "
                     "0.02, 2.1], \"rotate_deg\": [0, -30, 0]}}"),
             s);
}

static void view_with(const scene *s, pipe_depth depth, pipe_view *v)
{
    char err[1024];
    th_context();
    if (!pipe_view_create_depth(s, W, H, false, -1, depth, v, err, sizeof err))
        fail_msg("G-buffer (%s): %s", pipe_depth_name(depth), err);
}

/* An orthographic view of a sphere on a floor and a crease (its reverse-Z
   buffer has a finite far plane: parallel rays have no infinite one). */
static const char *k_ortho_scene =
    "{\"camera\": {\"eye\": [0.3, 3, 5], \"target\": [0, 0.4, 0], "
    "\"projection\": \"orthographic\", \"height\": 4, \"near\": 0.5, "
    "\"far\": 30}, \"ao\": {\"radius\": 0.6}, \"objects\": ["
    "{\"type\": \"plane\", \"size\": [12, 12]},"
    "{\"type\": \"sphere\", \"radius\": 1, \"segments\": 96,"
    " \"transform\": {\"translate\": [-1, 1, 0]}},"
    "{\"type\": \"wedge\", \"size\": [2, 1], \"angle_deg\": 90,"
    " \"transform\": {\"translate\": [1.5, 0.02, 0.5], \"rotate_deg\": "
    "[0, -30, 0]}}]}";

/* name, or name:options when options is not empty. */
static void spec_of(const char *name, const char *options, char *out, size_t n)
{
    snprintf(out, n, "%s%s%s", name, *options ? ":" : "", options);
}

/* Which hardware conventions are held to the bar: both, or only reverse-Z
   (the other is printed); HOLD_REVERSE_ROUNDING raises the bar's mean and
   pixel count to what rounding alone does to the linear-depth AO
   (rounding_floor), where that is more. */
typedef enum held {
    HOLD_BOTH = 1,
    HOLD_REVERSE = 2,
    HOLD_REVERSE_ROUNDING = 3,
} held;

/* What one float rounding of the input does to spec's AO on the linear
   view v: its R32F depth perturbed by a relative FLT_EPSILON times a
   fixed pseudo-random number in [-1, 1] per pixel (the size of the
   rounding that separates any two ways of computing a depth), the AO's
   mean and largest |change| and the pixels changed by more than
   CONVENTION_TOL. The depth is put back. */
static void rounding_floor(const scene *s, const pipe_view *v, const char *spec,
                           double *mean, double *worst, long *beyond)
{
    size_t n = (size_t)W * H;
    float *d = malloc(n * sizeof *d), *e = malloc(n * sizeof *e);
    assert_true(d && e);
    glh_read_texture(v->gbuffer.depth_tex, GL_RED, W, H, 1, d);
    uint32_t seed = 12345;
    for (size_t i = 0; i < n; i++) {
        seed = seed * 1103515245u + 12345u; /* an LCG: fixed, portable */
        double r = (double)((seed >> 8) & 0xffff) / 32767.5 - 1.0;
        e[i] = d[i] > 0 ? (float)(d[i] * (1.0 + FLT_EPSILON * r)) : 0.0f;
    }
    float *base = th_run(s, v, spec);
    glTextureSubImage2D(v->gbuffer.depth_tex, 0, 0, 0, W, H, GL_RED, GL_FLOAT,
                        e);
    float *moved = th_run(s, v, spec);
    glTextureSubImage2D(v->gbuffer.depth_tex, 0, 0, 0, W, H, GL_RED, GL_FLOAT,
                        d);
    double sum = 0;
    *beyond = 0;
    *worst = 0;
    for (size_t i = 0; i < n; i++) {
        double x = fabs((double)moved[i] - base[i]);
        sum += x;
        *worst = fmax(*worst, x);
        *beyond += x > CONVENTION_TOL;
    }
    *mean = sum / (double)n;
    free(base);
    free(moved);
    free(d);
    free(e);
}

/* Every method of the table on the three depth conventions of s, each with
   the spec options given ("" for none). */
static void compare_conventions(const scene *sc, const char *label,
                                const char *options, held hold)
{
    const scene s = *sc;
    printf("%s%s%s\n", label, *options ? " options " : "", options);
    pipe_view v[3];
    for (int k = 0; k < 3; k++)
        view_with(&s, k_depths[k], &v[k]);
    int methods = 0, over = 0; /* every method is printed before failing */
    long most_occluded = 0;
    double worst_all = 0;
    for (int m = 1; m < CAO_METHOD_COUNT_; m++) {
        const cao_method_info *info = cao_method_info_of((cao_method)m);
        if (!info)
            continue;
        methods++;
        char spec[128];
        spec_of(info->name, options, spec, sizeof spec);
        float *ao[3];
        for (int k = 0; k < 3; k++)
            ao[k] = th_run(&s, &v[k], spec);
        double worst[2] = {0, 0}, sum[2] = {0, 0};
        long geometry = 0, beyond[2] = {0, 0};
        for (size_t i = 0; i < (size_t)W * H; i++) {
            for (int k = 1; k < 3; k++) {
                double e = fabs((double)ao[k][i] - ao[0][i]);
                worst[k - 1] = fmax(worst[k - 1], e);
                sum[k - 1] += e;
                beyond[k - 1] += e > CONVENTION_TOL;
            }
            geometry += ao[0][i] < 1.0f;
        }
        printf("%-11s |AO - AO_linear|: hw max %.2e mean %.1e (%ld px > %g), "
               "hw-reverse max %.2e mean %.1e (%ld px); %ld occluded px\n",
               info->name, worst[0], sum[0] / (W * H), beyond[0],
               CONVENTION_TOL, worst[1], sum[1] / (W * H), beyond[1], geometry);
        double mean_tol = CONVENTION_MEAN_TOL;
        double count_tol = CONVENTION_FLIP_SHARE * W * H;
        if (hold == HOLD_REVERSE_ROUNDING) {
            double floor_mean, floor_worst;
            long floor_beyond;
            rounding_floor(&s, &v[0], spec, &floor_mean, &floor_worst,
                           &floor_beyond);
            printf("%-11s rounding alone: max %.2e mean %.1e (%ld px > %g)\n",
                   "", floor_worst, floor_mean, floor_beyond, CONVENTION_TOL);
            mean_tol = fmax(mean_tol, floor_mean);
            count_tol = fmax(count_tol, (double)floor_beyond);
        }
        for (int k = hold == HOLD_BOTH ? 0 : 1; k < 2; k++) {
            over +=
                sum[k] / (W * H) > mean_tol || (double)beyond[k] > count_tol;
            worst_all = fmax(worst_all, worst[k]);
        }
        if (info->family != CAO_FAMILY_FLOOR)
            assert_true(geometry > 0); /* the AO was not all open */
        most_occluded = geometry > most_occluded ? geometry : most_occluded;
        for (int k = 0; k < 3; k++)
            free(ao[k]);
    }
    printf("%d methods, worst held %.2e (%s)\n", methods, worst_all,
           hold == HOLD_BOTH ? "hw and hw-reverse" : "hw-reverse");
    assert_true(methods >= 8);
    assert_int_equal(over, 0);
    assert_true(most_occluded > W * H / 10); /* the scene has contacts */
    for (int k = 0; k < 3; k++)
        pipe_view_destroy(&v[k]);
}

static void test_conventions_give_the_same_ao(void **state)
{
    (void)state;
    scene s;
    mixed_scene(&s);
    compare_conventions(&s, "perspective, mixed scene and a wedge:", "",
                        HOLD_BOTH);
    scene_free(&s);
}

/* A renderer with only a depth buffer (the depth-only sample): no normal
   texture, so the library reconstructs normals from the depth it
   linearised (docs/DESIGN.md 13.1), also at half resolution (13.2).
   Reverse-Z must give the AO linear depth gives under the same options:
   at full size to the bar above; at half size to that bar or to what one
   float rounding of the linear depth itself does, whichever is more.
   There a few pixels are ill-conditioned (measured, 192x108: along the
   2 cm step of the wedge's lower face above the floor, and one spot
   farther back): choices that turn on near-equal depths (the normals'
   one-sided or central difference, the downsample's nearest depth) flip,
   and a half-size pixel spreads each flip over several full-size ones.
   Rounding alone moves 62-516 px beyond CONVENTION_TOL there (the
   curvature methods 229-267, by up to 0.70 for curv-paper), mean up to
   1.1e-3. The standard buffer is printed, not held: its coarser rounding
   near window depth 1 (docs/DESIGN.md 11, precision) reaches the normals
   through the depth differences (curv-paper 1327 px beyond the bar at
   full size): a renderer without normals should write reverse-Z. */
static void test_depth_only_conventions_give_the_same_ao(void **state)
{
    (void)state;
    scene s;
    mixed_scene(&s);
    compare_conventions(&s, "perspective, mixed scene and a wedge:",
                        "normals=depth", HOLD_REVERSE);
    compare_conventions(&s, "perspective, mixed scene and a wedge:",
                        "normals=depth,scale=0.5", HOLD_REVERSE_ROUNDING);
    scene_free(&s);
}

static void test_orthographic_conventions_give_the_same_ao(void **state)
{
    (void)state;
    scene s;
    th_scene(k_ortho_scene, &s);
    compare_conventions(&s, "orthographic, sphere on a floor and a wedge:", "",
                        HOLD_BOTH);
    scene_free(&s);
}

static bool has_name(const char *const *names, int n, const char *name)
{
    for (int i = 0; i < n; i++)
        if (names[i] && strcmp(names[i], name) == 0)
            return true;
    return false;
}

static void render_ok(cao_context *ao, const cao_frame *f)
{
    if (cao_render(ao, f) != CAO_OK)
        fail_msg("cao_render: %s", cao_last_error(ao));
}

/* Only a hardware-depth frame makes the prefilter: its program, its pass
   (before the method's) and its R32F target. */
static void test_prefilter_only_for_hardware_depth(void **state)
{
    (void)state;
    scene s;
    mixed_scene(&s);
    pipe_view lin, hw;
    view_with(&s, PIPE_DEPTH_LINEAR, &lin);
    view_with(&s, PIPE_DEPTH_HW_REVERSE, &hw);
    cao_context *ao = th_create("gtao", &s, &lin);
    cao_resources before, after_linear, after_hw;
    assert_int_equal(cao_get_resources(ao, &before), CAO_OK);
    cao_frame f = pipe_frame(&lin);
    render_ok(ao, &f);
    assert_int_equal(cao_get_resources(ao, &after_linear), CAO_OK);
    assert_int_equal(after_linear.programs, before.programs);
    assert_int_equal(after_linear.passes, before.passes);
    assert_true(after_linear.texture_bytes == before.texture_bytes);
    assert_false(has_name(after_linear.program_names, after_linear.programs,
                          "linearize.frag"));
    assert_false(
        has_name(after_linear.pass_names, after_linear.passes, "linearize"));

    cao_frame fh = pipe_frame(&hw);
    assert_int_equal(fh.depth_kind, CAO_DEPTH_HARDWARE);
    render_ok(ao, &fh);
    render_ok(ao, &fh); /* a second frame makes nothing more */
    assert_int_equal(cao_get_resources(ao, &after_hw), CAO_OK);
    assert_int_equal(after_hw.programs, before.programs + 1);
    assert_true(
        has_name(after_hw.program_names, after_hw.programs, "linearize.frag"));
    assert_int_equal(after_hw.passes, before.passes + 1);
    assert_string_equal(after_hw.pass_names[0], "linearize");
    assert_true(after_hw.texture_bytes ==
                before.texture_bytes + (size_t)W * H * sizeof(float));
    /* cao_resize keeps it, at the new size */
    assert_int_equal(cao_resize(ao, W / 2, H / 2), CAO_OK);
    cao_resources resized;
    assert_int_equal(cao_get_resources(ao, &resized), CAO_OK);
    assert_true(has_name(resized.pass_names, resized.passes, "linearize"));
    cao_destroy(ao);
    pipe_view_destroy(&hw);
    pipe_view_destroy(&lin);
    scene_free(&s);
}

/* Window depth of linear depth d under proj, in double (the inverse of
   docs/DESIGN.md 11's formula): standard -1..1 NDC. */
static double window_depth(const float *P, double d)
{
    double z = -d, zc = P[10] * z + P[14], wc = P[11] * z + P[15];
    return 0.5 * (zc / wc) + 0.5;
}

/* The other depth-buffer formats: the G-buffer's linear depth turned into
   window depth in double and uploaded as GL_DEPTH24_STENCIL8 (24-bit fixed
   point) and GL_DEPTH_COMPONENT16; AO from them against AO from the linear
   depth. The library must read each format's depth (normalised), whatever
   its storage. Measured: 24-bit mean 1.6e-6, one pixel 1.0e-2 (a horizon
   sample crossing R); 16 bits are coarse at near 0.05 (a step is ~1e-2
   relative at d = 5): mean 4.0e-4, 1240 px beyond 1e-3, up to 0.66, so it
   is held to its mean only. Also: the GL state the
   library promises to restore includes the depth range it changes. */
static void test_depth24_and_16_buffers(void **state)
{
    (void)state;
    scene s;
    mixed_scene(&s);
    pipe_view v;
    view_with(&s, PIPE_DEPTH_LINEAR, &v);
    size_t n = (size_t)W * H;
    float *lin = malloc(n * sizeof *lin);
    uint32_t *d24 = malloc(n * sizeof *d24);
    uint16_t *d16 = malloc(n * sizeof *d16);
    assert_true(lin && d24 && d16);
    glh_read_texture(v.gbuffer.depth_tex, GL_RED, W, H, 1, lin);
    for (size_t i = 0; i < n; i++) {
        double zw = lin[i] > 0 ? window_depth(v.proj, lin[i]) : 1.0;
        d24[i] = (uint32_t)lround(zw * 16777215.0) << 8; /* stencil 0 */
        d16[i] = (uint16_t)lround(zw * 65535.0);
    }
    GLuint t24 = glh_texture(GL_DEPTH24_STENCIL8, W, H);
    GLuint t16 = glh_texture(GL_DEPTH_COMPONENT16, W, H);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glTextureSubImage2D(t24, 0, 0, 0, W, H, GL_DEPTH_STENCIL,
                        GL_UNSIGNED_INT_24_8, d24);
    glTextureSubImage2D(t16, 0, 0, 0, W, H, GL_DEPTH_COMPONENT,
                        GL_UNSIGNED_SHORT, d16);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
    const char *spec = "gtao";
    float *ref = th_run(&s, &v, spec);
    const GLuint tex[2] = {t24, t16};
    for (int k = 0; k < 2; k++) {
        cao_frame f = pipe_frame(&v);
        f.depth_kind = CAO_DEPTH_HARDWARE;
        f.depth_texture = tex[k];
        f.zbuffer_texture = 0;
        glDepthRangef(0.25f, 0.75f);
        pipe_method m;
        char err[256];
        assert_true(pipe_parse_method(spec, &m, err, sizeof err));
        m.desc.width = W;
        m.desc.height = H;
        m.desc.radius = s.ao_radius;
        m.desc.get_proc_address = ctx_loader(th_context());
        cao_context *ao = NULL;
        assert_int_equal(cao_create(&m.desc, &ao), CAO_OK);
        GLuint out = glh_texture(GL_R32F, W, H);
        f.output_texture = out;
        render_ok(ao, &f);
        float range[2];
        glGetFloatv(GL_DEPTH_RANGE, range);
        assert_true(range[0] == 0.25f && range[1] == 0.75f);
        glDepthRangef(0.0f, 1.0f);
        float *got = malloc(n * sizeof *got);
        assert_non_null(got);
        glh_read_texture(out, GL_RED, W, H, 1, got);
        /* th_run reads top row first; flip to GL order */
        double worst = 0, sum = 0;
        long beyond = 0;
        for (int y = 0; y < H; y++)
            for (int x = 0; x < W; x++) {
                double e =
                    fabs((double)got[y * W + x] - ref[(H - 1 - y) * W + x]);
                worst = fmax(worst, e);
                sum += e;
                beyond += e > CONVENTION_TOL;
            }
        printf("%s: %s max |AO - AO_linear| %.2e, mean %.2e, %ld px > %g\n",
               k ? "GL_DEPTH_COMPONENT16" : "GL_DEPTH24_STENCIL8", spec, worst,
               sum / (double)n, beyond, CONVENTION_TOL);
        if (k == 0) { /* the smooth bar, decision pixels as above */
            assert_true(sum / (double)n <= CONVENTION_MEAN_TOL);
            assert_true((double)beyond <= CONVENTION_FLIP_SHARE * W * H);
        } else { /* 16 bits: only on average (a misread format is ~0.1) */
            assert_true(sum / (double)n <= 1e-3);
        }
        free(got);
        glDeleteTextures(1, &out);
        cao_destroy(ao);
    }
    glDeleteTextures(1, &t24);
    glDeleteTextures(1, &t16);
    free(ref);
    free(lin);
    free(d24);
    free(d16);
    pipe_view_destroy(&v);
    scene_free(&s);
}

/* A refused frame: INVALID_ARGUMENT, a message holding each of want, and
   the context still renders a good frame. */
static void expect_refused(cao_context *ao, const cao_frame *bad,
                           const cao_frame *good, const char *want1,
                           const char *want2)
{
    assert_int_equal(cao_render(ao, bad), CAO_ERROR_INVALID_ARGUMENT);
    const char *msg = cao_last_error(ao);
    printf("refused: %s\n", msg);
    assert_non_null(strstr(msg, want1));
    if (want2)
        assert_non_null(strstr(msg, want2));
    render_ok(ao, good);
}

static void test_bad_depth_inputs_are_refused(void **state)
{
    (void)state;
    scene s;
    mixed_scene(&s);
    pipe_view lin, hw;
    view_with(&s, PIPE_DEPTH_LINEAR, &lin);
    view_with(&s, PIPE_DEPTH_HW, &hw);
    cao_context *ao = th_create("curv-ball", &s, &lin);
    const cao_frame good = pipe_frame(&lin), good_hw = pipe_frame(&hw);

    cao_frame f = good; /* hardware kind, R32F linear depth */
    f.depth_kind = CAO_DEPTH_HARDWARE;
    expect_refused(ao, &f, &good, "frame.depth_texture", "GL_R32F");
    f = good_hw; /* linear kind, a depth buffer */
    f.depth_kind = CAO_DEPTH_LINEAR;
    expect_refused(ao, &f, &good, "frame.depth_texture",
                   "GL_DEPTH_COMPONENT32F");
    f = good;
    f.depth_kind = 7;
    expect_refused(ao, &f, &good, "frame.depth_kind", "got 7");
    for (int k = 0; k < 2; k++) {
        const cao_frame *base = k ? &good_hw : &good;
        f = *base; /* singular: the x column repeats the y column */
        f.proj[0] = 0.5f;
        f.proj[4] = 0.5f;
        f.proj[1] = f.proj[5];
        expect_refused(ao, &f, base, "frame.proj", "invertible");
        f = *base;
        memset(f.proj, 0, sizeof f.proj);
        expect_refused(ao, &f, base, "frame.proj", NULL);
        f = *base;
        f.proj[14] = NAN;
        expect_refused(ao, &f, base, "frame.proj[14]", "finite");
        f = *base;
        f.proj[10] = INFINITY;
        expect_refused(ao, &f, base, "frame.proj[10]", "finite");
    }
    /* z and w rows that cannot be solved for depth (w proportional to z):
       refused for hardware depth only */
    f = good_hw;
    f.proj[10] = -1.0f; /* P[2][2] = P[2][3] */
    f.proj[14] = 0.0f;  /* P[3][2] = P[3][3] = 0 */
    expect_refused(ao, &f, &good_hw, "frame.proj", NULL);
    cao_destroy(ao);
    pipe_view_destroy(&hw);
    pipe_view_destroy(&lin);
    scene_free(&s);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_conventions_give_the_same_ao),
        cmocka_unit_test(test_orthographic_conventions_give_the_same_ao),
        cmocka_unit_test(test_depth_only_conventions_give_the_same_ao),
        cmocka_unit_test(test_prefilter_only_for_hardware_depth),
        cmocka_unit_test(test_depth24_and_16_buffers),
        cmocka_unit_test(test_bad_depth_inputs_are_refused),
    };
    return cmocka_run_group_tests(tests, NULL, th_group_teardown);
}
