/* test_depth_mip.c - the depth MIP chain hbao and gtao read far samples
 * from (docs/DESIGN.md 15); what its readers get at large radii:
 * tests/test_depth_mip_radius.c.
 *
 *   - the chain's levels are the CPU's pick of the same depth (each texel
 *     the depth of the pixel nearest its block's centre), bit for bit, at
 *     an odd size; at resolution_scale 0.5 the chain has the half size's
 *     levels and holds the downsampled depth (each value within the depth
 *     range of its full-size 2x2 block); with a reverse-Z depth buffer it
 *     holds the linearised depth (the linear-depth chain to float
 *     rounding);
 *   - the chain, its program and its pass (kind CAO_PASS_DEPTH_MIP, no
 *     other kind's value) exist for hbao and gtao only.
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

/* --- Reading the chain ------------------------------------------------- */

typedef struct chain {
    int levels;
    int w[CAO_DEPTH_MIP_LEVELS], h[CAO_DEPTH_MIP_LEVELS];
    float *level[CAO_DEPTH_MIP_LEVELS]; /* GL order: row 0 at the bottom */
} chain;

static void chain_free(chain *c)
{
    for (int j = 0; j < CAO_DEPTH_MIP_LEVELS; j++)
        free(c->level[j]);
    memset(c, 0, sizeof *c);
}

/* Renders spec on v and reads the context's chain back. */
static void render_chain(const scene *s, const pipe_view *v, const char *spec,
                         chain *out)
{
    memset(out, 0, sizeof *out);
    pipe_method m;
    char err[512];
    if (!pipe_parse_method(spec, &m, err, sizeof err))
        fail_msg("%s: %s", spec, err);
    cao_context *ao = th_create(spec, s, v);
    cao_frame f = pipe_frame_for(&m, v);
    if (cao_render(ao, &f) != CAO_OK)
        fail_msg("%s: cao_render: %s", spec, cao_last_error(ao));
    GLuint tex = cao_depth_mip(ao, &out->levels);
    assert_true(tex != 0);
    assert_int_equal(out->levels, CAO_DEPTH_MIP_LEVELS);
    for (int j = 0; j < out->levels; j++) {
        GLint w = 0, h = 0;
        glGetTextureLevelParameteriv(tex, j, GL_TEXTURE_WIDTH, &w);
        glGetTextureLevelParameteriv(tex, j, GL_TEXTURE_HEIGHT, &h);
        out->w[j] = w;
        out->h[j] = h;
        size_t n = (size_t)w * (size_t)h;
        out->level[j] = malloc(n * sizeof(float));
        assert_non_null(out->level[j]);
        glGetTextureImage(tex, j, GL_RED, GL_FLOAT,
                          (GLsizei)(n * sizeof(float)), out->level[j]);
    }
    char why[256];
    if (!ctx_check(spec, why, sizeof why))
        fail_msg("%s", why);
    cao_destroy(ao);
}

/* Level 0's size for a working size n: ceil(n / 2^L) 2^(L-1), so that every
   level halves the one before exactly (cao_depth_mip.c). */
static int padded_base(int n)
{
    int top = (n + (1 << CAO_DEPTH_MIP_LEVELS) - 1) >> CAO_DEPTH_MIP_LEVELS;
    return top << (CAO_DEPTH_MIP_LEVELS - 1);
}

/* The CPU's chain texel: depth level k (>= 1) at c of a w x h depth, the
   depth of the pixel nearest the centre of the block, 0 past the image. */
static float cpu_pick(const float *depth, int w, int h, int k, int cx, int cy)
{
    int x = cx << k, y = cy << k;
    if (x >= w || y >= h)
        return 0.0f;
    x = x + (1 << (k - 1)) < w ? x + (1 << (k - 1)) : w - 1;
    y = y + (1 << (k - 1)) < h ? y + (1 << (k - 1)) : h - 1;
    float d = depth[(size_t)y * w + x];
    return d > 0 && isfinite(d) ? d : 0.0f;
}

enum { CW = 193, CH = 109 }; /* odd: the padding and the last rows count */

static void test_chain_matches_cpu(void **state)
{
    (void)state;
    scene s;
    th_scene(th_mixed_scene_json(96, ""), &s);
    pipe_view v;
    th_view(&s, CW, CH, &v);
    float *depth = th_read_depth_gl(&v);
    const char *specs[] = {"gtao", "hbao", "gtao:slices=4,steps=8,denoise=1"};
    for (size_t m = 0; m < sizeof specs / sizeof *specs; m++) {
        chain c;
        render_chain(&s, &v, specs[m], &c);
        long texels = 0, geometry = 0, wrong = 0;
        for (int j = 0; j < c.levels; j++) {
            assert_int_equal(c.w[j], padded_base(CW) >> j);
            assert_int_equal(c.h[j], padded_base(CH) >> j);
            for (int y = 0; y < c.h[j]; y++)
                for (int x = 0; x < c.w[j]; x++) {
                    float want = cpu_pick(depth, CW, CH, j + 1, x, y);
                    float got = c.level[j][(size_t)y * c.w[j] + x];
                    texels++;
                    geometry += want > 0;
                    wrong += memcmp(&want, &got, sizeof got) != 0;
                }
        }
        printf("%-32s chain %dx%d .. %dx%d: %ld texels (%ld geometry), %ld "
               "differ from the CPU's pick\n",
               specs[m], c.w[0], c.h[0], c.w[c.levels - 1], c.h[c.levels - 1],
               texels, geometry, wrong);
        assert_true(geometry > texels / 4);
        assert_int_equal(wrong, 0);
        chain_free(&c);
    }
    free(depth);
    pipe_view_destroy(&v);
    scene_free(&s);
}

/* At half resolution the chain is built from the downsampled depth: the
   half size's levels, and each texel's value the depth of a half-size
   pixel, which the downsample takes from its full-size 2x2 block as it is:
   the nearest one, or one within CAO_DOWNSAMPLE_TIE of it (docs/DESIGN.md
   13.2). A chain from the full-size depth would have the full size's
   levels. */
static void test_chain_at_half_resolution(void **state)
{
    (void)state;
    scene s;
    th_scene(th_mixed_scene_json(96, ""), &s);
    pipe_view v;
    th_view(&s, CW, CH, &v);
    float *depth = th_read_depth_gl(&v);
    const int hw = (CW + 1) / 2, hh = (CH + 1) / 2;
    chain c;
    render_chain(&s, &v, "gtao:scale=0.5", &c);
    long checked = 0, outside = 0, background_wrong = 0;
    for (int j = 0; j < c.levels; j++) {
        assert_int_equal(c.w[j], padded_base(hw) >> j);
        assert_int_equal(c.h[j], padded_base(hh) >> j);
        int k = j + 1;
        for (int y = 0; y < c.h[j]; y++)
            for (int x = 0; x < c.w[j]; x++) {
                float got = c.level[j][(size_t)y * c.w[j] + x];
                int sx = x << k, sy = y << k;
                if (sx >= hw || sy >= hh) {
                    background_wrong += got != 0.0f;
                    continue;
                }
                sx = sx + (1 << (k - 1)) < hw ? sx + (1 << (k - 1)) : hw - 1;
                sy = sy + (1 << (k - 1)) < hh ? sy + (1 << (k - 1)) : hh - 1;
                /* the full-size block of half-size pixel (sx, sy) */
                double lo = INFINITY;
                int n = 0;
                for (int dy = 0; dy < 2; dy++)
                    for (int dx = 0; dx < 2; dx++) {
                        int fx = 2 * sx + dx, fy = 2 * sy + dy;
                        if (fx >= CW || fy >= CH)
                            continue;
                        double d = depth[(size_t)fy * CW + fx];
                        if (d > 0) {
                            lo = fmin(lo, d);
                            n++;
                        }
                    }
                if (n == 0) {
                    background_wrong += got != 0.0f;
                    continue;
                }
                checked++;
                double hi = lo * (1 + CAO_DOWNSAMPLE_TIE);
                outside += !(got >= lo * (1 - 1e-6) && got <= hi * (1 + 1e-6));
            }
    }
    printf("gtao:scale=0.5 chain %dx%d (half size %dx%d): %ld texels on "
           "geometry, %ld not their block's nearest depth, %ld background "
           "texels not 0\n",
           c.w[0], c.h[0], hw, hh, checked, outside, background_wrong);
    assert_true(checked > 1000);
    assert_int_equal(outside, 0);
    assert_int_equal(background_wrong, 0);
    chain_free(&c);
    free(depth);
    pipe_view_destroy(&v);
    scene_free(&s);
}

/* With a reverse-Z depth buffer the chain holds the linearised depth: the
   linear-depth chain to float rounding (the linearisation's, docs/DESIGN.md
   11: ~1e-6 relative), background where it is background. */
static void test_chain_from_hardware_depth(void **state)
{
    (void)state;
    scene s;
    th_scene(th_mixed_scene_json(96, ""), &s);
    pipe_view lin, hw;
    char err[1024];
    th_context();
    if (!pipe_view_create_depth(&s, CW, CH, false, -1, PIPE_DEPTH_LINEAR, &lin,
                                err, sizeof err) ||
        !pipe_view_create_depth(&s, CW, CH, false, -1, PIPE_DEPTH_HW_REVERSE,
                                &hw, err, sizeof err))
        fail_msg("G-buffer: %s", err);
    const char *specs[] = {"gtao", "hbao:scale=0.5"};
    for (size_t m = 0; m < 2; m++) {
        chain a, b;
        render_chain(&s, &lin, specs[m], &a);
        render_chain(&s, &hw, specs[m], &b);
        double worst = 0;
        long mismatch = 0, geometry = 0;
        for (int j = 0; j < a.levels; j++) {
            assert_int_equal(a.w[j], b.w[j]);
            assert_int_equal(a.h[j], b.h[j]);
            for (size_t i = 0; i < (size_t)a.w[j] * a.h[j]; i++) {
                float x = a.level[j][i], y = b.level[j][i];
                if ((x > 0) != (y > 0)) {
                    mismatch++;
                    continue;
                }
                if (x > 0) {
                    geometry++;
                    worst = fmax(worst, fabs((double)y - x) / x);
                }
            }
        }
        printf("%-16s chain from hw-reverse depth against linear: %ld "
               "geometry texels, worst relative difference %.2e, %ld "
               "background mismatches\n",
               specs[m], geometry, worst, mismatch);
        assert_true(geometry > 1000);
        /* The downsample at half size chooses among near-equal depths, so a
           rounding can pick another pixel: allow a few texels there. */
        assert_true(mismatch <= (m == 0 ? 0 : 8));
        assert_true(worst < (m == 0 ? 1e-5 : 0.05));
        chain_free(&a);
        chain_free(&b);
    }
    pipe_view_destroy(&lin);
    pipe_view_destroy(&hw);
    scene_free(&s);
}

/* --- Made only where it is read ---------------------------------------- */

static bool has_name(const char *const *names, int n, const char *name)
{
    for (int i = 0; i < n; i++)
        if (strcmp(names[i], name) == 0)
            return true;
    return false;
}

static void test_only_hbao_and_gtao_have_it(void **state)
{
    (void)state;
    /* A kind of its own: no other pass kind has its value. */
    const cao_pass_kind others[] = {CAO_PASS_AO, CAO_PASS_BLUR,
                                    CAO_PASS_PREFILTER, CAO_PASS_UPSAMPLE};
    for (size_t k = 0; k < sizeof others / sizeof *others; k++)
        assert_int_not_equal(CAO_PASS_DEPTH_MIP, others[k]);
    scene s;
    th_scene(th_mixed_scene_json(32, ""), &s);
    pipe_view v;
    th_view(&s, 64, 48, &v);
    for (int m = 1; m < CAO_METHOD_COUNT_; m++) {
        const cao_method_info *info = cao_method_info_of((cao_method)m);
        if (!info)
            continue;
        bool reads = m == CAO_METHOD_HBAO || m == CAO_METHOD_GTAO;
        for (int half = 0; half < 2; half++) {
            char spec[64];
            snprintf(spec, sizeof spec, "%s%s", info->name,
                     half ? ":scale=0.5,normals=depth" : "");
            cao_context *ao = th_create(spec, &s, &v);
            pipe_method pm;
            char err[256];
            assert_true(pipe_parse_method(spec, &pm, err, sizeof err));
            cao_frame f = pipe_frame_for(&pm, &v);
            assert_int_equal(cao_render(ao, &f), CAO_OK);
            cao_resources r;
            assert_int_equal(cao_get_resources(ao, &r), CAO_OK);
            int levels = -1;
            bool tex = cao_depth_mip(ao, &levels) != 0;
            int mip_passes = 0, mip_at = -1, ao_at = -1;
            for (int p = 0; p < cao_pass_count(ao); p++) {
                if (cao_pass_kind_of(ao, p) == CAO_PASS_DEPTH_MIP) {
                    mip_passes++;
                    mip_at = p;
                    assert_string_equal(cao_pass_name(ao, p), "depth-mip");
                }
                if (cao_pass_kind_of(ao, p) == CAO_PASS_AO && ao_at < 0)
                    ao_at = p;
            }
            printf("%-32s depth-mip pass %s, program %s, chain %s (%d "
                   "levels)\n",
                   spec, mip_passes ? "yes" : "no",
                   has_name(r.program_names, r.programs, "depth_mip.frag")
                       ? "yes"
                       : "no",
                   tex ? "yes" : "no", levels);
            assert_int_equal(mip_passes, reads ? 1 : 0);
            assert_int_equal(tex, reads);
            assert_int_equal(levels, reads ? CAO_DEPTH_MIP_LEVELS : 0);
            assert_int_equal(
                has_name(r.program_names, r.programs, "depth_mip.frag"), reads);
            assert_int_equal(has_name(r.pass_names, r.passes, "depth-mip"),
                             reads);
            if (reads) /* built before the AO pass that reads it */
                assert_true(mip_at < ao_at);
            cao_destroy(ao);
        }
    }
    /* The chain follows a resize: the new size's levels. */
    cao_context *ao = th_create("gtao", &s, &v);
    assert_int_equal(cao_resize(ao, 101, 77), CAO_OK);
    GLuint tex = cao_depth_mip(ao, NULL);
    GLint w = 0, h = 0;
    glGetTextureLevelParameteriv(tex, 0, GL_TEXTURE_WIDTH, &w);
    glGetTextureLevelParameteriv(tex, 0, GL_TEXTURE_HEIGHT, &h);
    assert_int_equal(w, padded_base(101));
    assert_int_equal(h, padded_base(77));
    cao_destroy(ao);
    assert_int_equal(cao_depth_mip(NULL, NULL), 0);
    pipe_view_destroy(&v);
    scene_free(&s);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_chain_matches_cpu),
        cmocka_unit_test(test_chain_at_half_resolution),
        cmocka_unit_test(test_chain_from_hardware_depth),
        cmocka_unit_test(test_only_hbao_and_gtao_have_it),
    };
    th_test_filter_from_env();
    return cmocka_run_group_tests(tests, NULL, th_group_teardown);
}
