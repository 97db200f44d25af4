/* test_api_render.c - the library's contract (curvao.h) as an application
 * sees it, rendering: resize gives what a fresh context of that size
 * gives, the caller's GL state is restored and neither its sampler objects
 * nor the raster state it left set apply to the library's passes, bad frames
 * are refused and leave the context usable, the frame's textures are checked
 * (target, format, sample count, aliasing) with the field and what was
 * expected, and each pass has its kind. Creation, the desc and NULL arguments:
 * test_api.c.
 *
 * Like src/sample, it sees the public header and nothing else of the
 * project (the fixture in tests/support/api: its own EGL context and a
 * G-buffer ray-cast on the CPU). */
#include <curvao.h>

#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stdbool.h>
#include <stddef.h>
#include <cmocka.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "api_fixture.h"

static float *render_at(const char *spec, int w, int h, bool via_resize)
{
    ta_gbuffer g = ta_gbuffer_make(w, h);
    int cw = via_resize ? w / 2 + 3 : w, ch = via_resize ? h / 3 + 1 : h;
    cao_context *ao = ta_create_ao(spec, cw, ch);
    if (via_resize)
        assert_int_equal(cao_resize(ao, w, h), CAO_OK);
    cao_frame f = ta_frame_of(&g);
    assert_int_equal(cao_render(ao, &f), CAO_OK);
    float *out = calloc((size_t)w * h, sizeof *out);
    assert_non_null(out);
    glGetTextureImage(cao_output_texture(ao), 0, GL_RED, GL_FLOAT,
                      (GLsizei)((size_t)w * h * sizeof *out), out);
    char err[1024];
    if (!ta_gl_check(spec, err, sizeof err))
        fail_msg("%s", err);
    cao_destroy(ao);
    ta_gbuffer_free(&g);
    return out;
}

static void test_resize_equals_fresh_context(void **state)
{
    (void)state;
    const char *specs[] = {"curv-ball", "hbao:dirs=4,steps=3", "gtao"};
    for (size_t i = 0; i < sizeof specs / sizeof *specs; i++) {
        float *fresh = render_at(specs[i], 160, 96, false);
        float *resized = render_at(specs[i], 160, 96, true);
        double worst = 0, lo = 1;
        for (int p = 0; p < 160 * 96; p++) {
            worst = fmax(worst, fabs(fresh[p] - resized[p]));
            lo = fmin(lo, fresh[p]);
        }
        printf("%s: resized vs fresh, worst difference %g (darkest %g)\n",
               specs[i], worst, lo);
        assert_true(worst == 0);
        assert_true(lo < 0.95); /* the sphere on the floor occludes */
        free(fresh);
        free(resized);
    }
}

static GLuint trivial_program(void)
{
    static const char *vs = "#version 450 core\n"
                            "void main() { gl_Position = vec4(0, 0, 0, 1); }\n";
    static const char *fs = "#version 450 core\n"
                            "layout(location = 0) out vec4 c;\n"
                            "void main() { c = vec4(1); }\n";
    GLuint p = glCreateProgram(), s[2] = {glCreateShader(GL_VERTEX_SHADER),
                                          glCreateShader(GL_FRAGMENT_SHADER)};
    glShaderSource(s[0], 1, &vs, NULL);
    glShaderSource(s[1], 1, &fs, NULL);
    for (int i = 0; i < 2; i++) {
        glCompileShader(s[i]);
        glAttachShader(p, s[i]);
    }
    glLinkProgram(p);
    for (int i = 0; i < 2; i++)
        glDeleteShader(s[i]);
    GLint ok = 0;
    glGetProgramiv(p, GL_LINK_STATUS, &ok);
    assert_true(ok);
    return p;
}

static void test_gl_state_is_restored(void **state)
{
    (void)state;
    ta_gbuffer g = ta_gbuffer_make(96, 64);
    char err[1024];
    cao_context *ao = ta_create_ao("hbao", 96, 64);
    GLuint prog = trivial_program();
    GLuint tex = ta_texture(GL_RGBA8, 8, 8);
    GLuint fbo = 0, vao = 0;
    glCreateFramebuffers(1, &fbo);
    glNamedFramebufferTexture(fbo, GL_COLOR_ATTACHMENT0, tex, 0);
    assert_int_equal(glCheckNamedFramebufferStatus(fbo, GL_DRAW_FRAMEBUFFER),
                     GL_FRAMEBUFFER_COMPLETE);
    glCreateVertexArrays(1, &vao);
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, fbo);
    glViewport(1, 2, 3, 4);
    glUseProgram(prog);
    glBindVertexArray(vao);
    glActiveTexture(GL_TEXTURE5);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LEQUAL);
    glDepthMask(GL_FALSE);
    cao_frame f = ta_frame_of(&g);
    assert_int_equal(cao_render(ao, &f), CAO_OK);
    GLint got, vp[4];
    glGetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &got);
    assert_int_equal(got, (GLint)fbo);
    glGetIntegerv(GL_VIEWPORT, vp);
    assert_true(vp[0] == 1 && vp[1] == 2 && vp[2] == 3 && vp[3] == 4);
    glGetIntegerv(GL_CURRENT_PROGRAM, &got);
    assert_int_equal(got, (GLint)prog);
    glGetIntegerv(GL_VERTEX_ARRAY_BINDING, &got);
    assert_int_equal(got, (GLint)vao);
    glGetIntegerv(GL_ACTIVE_TEXTURE, &got);
    assert_int_equal(got, GL_TEXTURE5);
    assert_true(glIsEnabled(GL_DEPTH_TEST));
    glGetIntegerv(GL_DEPTH_FUNC, &got);
    assert_int_equal(got, GL_LEQUAL);
    glGetIntegerv(GL_DEPTH_WRITEMASK, &got);
    assert_int_equal(got, GL_FALSE);
    /* Restore the defaults the rest of the suite expects. */
    glDisable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    glDepthMask(GL_TRUE);
    glActiveTexture(GL_TEXTURE0);
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    glUseProgram(0);
    glBindVertexArray(0);
    glDeleteProgram(prog);
    glDeleteFramebuffers(1, &fbo);
    glDeleteTextures(1, &tex);
    glDeleteVertexArrays(1, &vao);
    assert_true(ta_gl_check("state test", err, sizeof err));
    cao_destroy(ao);
    ta_gbuffer_free(&g);
}

/* The AO rendered with some caller state set (what) is the clean AO, to the
   bit. */
static void assert_same_ao(const char *spec, const char *what,
                           const float *clean, const float *other, int n)
{
    long differ = 0;
    for (int p = 0; p < n; p++)
        differ += clean[p] != other[p];
    printf("%s with %s: %ld of %d px differ\n", spec, what, differ, n);
    assert_int_equal(differ, 0);
}

/* A sampler object the caller left bound overrides its unit's texture
   parameters: nearest filtering would read the footprint normals of
   curv's wedge reading (horizon=wedge,filter=on: half size, read between
   texels) in steps (424 px differed before cao_render unbound them),
   repeating wrap would have gathers past the image read its far side.
   cao_render applies none of the caller's to its units and leaves sampler 0 on
   units 0-5 (curvao.h, GL STATE). */
static void test_callers_samplers_do_not_apply(void **state)
{
    (void)state;
    enum { W = 160, H = 96 };
    const char *specs[] = {"curv", "curv:horizon=wedge,filter=on", "gtao"};
    for (size_t i = 0; i < sizeof specs / sizeof *specs; i++) {
        float *clean = render_at(specs[i], W, H, false);
        GLuint samplers[6];
        glCreateSamplers(6, samplers);
        for (GLuint unit = 0; unit < 6; unit++) {
            GLuint sm = samplers[unit];
            glSamplerParameteri(sm, GL_TEXTURE_WRAP_S, GL_REPEAT);
            glSamplerParameteri(sm, GL_TEXTURE_WRAP_T, GL_MIRRORED_REPEAT);
            glSamplerParameteri(sm, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
            glSamplerParameteri(sm, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
            glBindSampler(unit, sm);
        }
        float *bound = render_at(specs[i], W, H, false);
        assert_same_ao(specs[i], "the caller's samplers bound", clean, bound,
                       W * H);
        for (GLuint unit = 0; unit < 6; unit++) {
            GLint got = -1;
            glActiveTexture(GL_TEXTURE0 + unit);
            glGetIntegerv(GL_SAMPLER_BINDING, &got);
            assert_int_equal(got, 0);
        }
        glActiveTexture(GL_TEXTURE0);
        glDeleteSamplers(6, samplers);
        free(clean);
        free(bound);
    }
}

/* Raster state a renderer may leave set when it calls cao_render: each
   would have the passes write nothing (colour mask, rasterizer discard, a
   stencil test that always fails), write something else (a logic op on the
   tile masks' R8 targets, lines, a polygon offset on the depth-tested
   quads, a clip distance the library's shaders do not write) or put the
   tiled passes' quads on mirrored tiles (an upper-left clip origin).
   cao_render gives the same AO as without them and puts them back
   (curvao.h, GL STATE). */
static void set_hostile_raster_state(void)
{
    glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
    glEnable(GL_RASTERIZER_DISCARD);
    glEnable(GL_STENCIL_TEST);
    glStencilFunc(GL_NEVER, 0, 0xff);
    glEnable(GL_COLOR_LOGIC_OP);
    glLogicOp(GL_XOR);
    glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
    glEnable(GL_POLYGON_OFFSET_FILL);
    glPolygonOffset(0.0f, -1000.0f);
    glEnable(GL_CLIP_DISTANCE0);
    glClipControl(GL_UPPER_LEFT, GL_ZERO_TO_ONE);
}

static void check_and_reset_hostile_raster_state(void)
{
    GLboolean mask[4] = {GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE};
    glGetBooleanv(GL_COLOR_WRITEMASK, mask);
    assert_true(!mask[0] && !mask[1] && !mask[2] && !mask[3]);
    assert_true(glIsEnabled(GL_RASTERIZER_DISCARD));
    assert_true(glIsEnabled(GL_STENCIL_TEST));
    assert_true(glIsEnabled(GL_COLOR_LOGIC_OP));
    assert_true(glIsEnabled(GL_POLYGON_OFFSET_FILL));
    assert_true(glIsEnabled(GL_CLIP_DISTANCE0));
    GLint got[2] = {0, 0};
    glGetIntegerv(GL_POLYGON_MODE, got);
    assert_int_equal(got[0], GL_LINE);
    glGetIntegerv(GL_CLIP_ORIGIN, got);
    assert_int_equal(got[0], GL_UPPER_LEFT);
    glGetIntegerv(GL_CLIP_DEPTH_MODE, got);
    assert_int_equal(got[0], GL_ZERO_TO_ONE);
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    glDisable(GL_RASTERIZER_DISCARD);
    glDisable(GL_STENCIL_TEST);
    glStencilFunc(GL_ALWAYS, 0, 0xff);
    glDisable(GL_COLOR_LOGIC_OP);
    glLogicOp(GL_COPY);
    glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
    glDisable(GL_POLYGON_OFFSET_FILL);
    glPolygonOffset(0.0f, 0.0f);
    glDisable(GL_CLIP_DISTANCE0);
    glClipControl(GL_LOWER_LEFT, GL_NEGATIVE_ONE_TO_ONE);
}

static void test_callers_raster_state_does_not_apply(void **state)
{
    (void)state;
    enum { W = 160, H = 96 };
    /* curv: tiled passes, R8 masks, half size; hbao: its blur */
    const char *specs[] = {"curv", "gtao", "hbao:dirs=4,steps=3"};
    for (size_t i = 0; i < sizeof specs / sizeof *specs; i++) {
        float *clean = render_at(specs[i], W, H, false);
        set_hostile_raster_state();
        float *hostile = render_at(specs[i], W, H, false);
        check_and_reset_hostile_raster_state();
        assert_same_ao(specs[i], "the caller's raster state left set", clean,
                       hostile, W * H);
        free(clean);
        free(hostile);
    }
}

/* cao_tile_share reads the tile mask back into client memory: a pixel-pack
   buffer or row length the caller left set would send the texels elsewhere
   (and leave the share computed from unwritten memory). */
static void test_tile_share_ignores_pack_state(void **state)
{
    (void)state;
    ta_gbuffer g = ta_gbuffer_make(160, 96);
    cao_context *ao = ta_create_ao("curv", 160, 96);
    cao_frame f = ta_frame_of(&g);
    assert_int_equal(cao_render(ao, &f), CAO_OK);
    double clean = -1, packed = -1;
    assert_int_equal(cao_tile_share(ao, &clean), CAO_OK);
    GLuint pbo = 0;
    glCreateBuffers(1, &pbo);
    glNamedBufferData(pbo, 1 << 20, NULL, GL_STREAM_READ);
    glBindBuffer(GL_PIXEL_PACK_BUFFER, pbo);
    glPixelStorei(GL_PACK_ROW_LENGTH, 7);
    glPixelStorei(GL_PACK_SKIP_ROWS, 2);
    assert_int_equal(cao_tile_share(ao, &packed), CAO_OK);
    printf("tile share %g, with a pack buffer and row length set %g\n", clean,
           packed);
    assert_true(clean > 0 && clean < 1);
    assert_true(packed == clean);
    GLint got = 0;
    glGetIntegerv(GL_PIXEL_PACK_BUFFER_BINDING, &got);
    assert_int_equal(got, (GLint)pbo);
    glGetIntegerv(GL_PACK_ROW_LENGTH, &got);
    assert_int_equal(got, 7);
    glGetIntegerv(GL_PACK_SKIP_ROWS, &got);
    assert_int_equal(got, 2);
    glPixelStorei(GL_PACK_ROW_LENGTH, 0);
    glPixelStorei(GL_PACK_SKIP_ROWS, 0);
    glBindBuffer(GL_PIXEL_PACK_BUFFER, 0);
    glDeleteBuffers(1, &pbo);
    char err[1024];
    if (!ta_gl_check("tile share", err, sizeof err))
        fail_msg("%s", err);
    cao_destroy(ao);
    ta_gbuffer_free(&g);
}

static void test_bad_frames_are_refused(void **state)
{
    (void)state;
    ta_gbuffer g = ta_gbuffer_make(64, 64);
    char err[1024];
    cao_context *ao = ta_create_ao("curv-ball:source=texture", 64, 64);
    cao_frame f = ta_frame_of(&g); /* no curvature texture */
    assert_int_equal(cao_render(ao, &f), CAO_ERROR_INVALID_ARGUMENT);
    f.curvature_texture = g.depth;
    f.depth_texture = 0;
    assert_int_equal(cao_render(ao, &f), CAO_ERROR_INVALID_ARGUMENT);
    assert_int_equal(cao_render(ao, NULL), CAO_ERROR_INVALID_ARGUMENT);
    assert_int_equal(cao_render_passes(ao, &f, 0, 5),
                     CAO_ERROR_INVALID_ARGUMENT);
    cao_destroy(ao);

    /* Refused calls explain themselves and leave the context usable. */
    ao = ta_create_ao("curv-ball", 64, 64);
    f = ta_frame_of(&g);
    GLuint small = ta_texture(GL_R16F, 32, 32);
    f.output_texture = small;
    assert_int_equal(cao_render(ao, &f), CAO_ERROR_INVALID_ARGUMENT);
    printf("wrong size: %s\n", cao_last_error(ao));
    assert_non_null(strstr(cao_last_error(ao), "output_texture is 32x32"));
    f.output_texture = 0;
    f.normal_texture = 987654;
    assert_int_equal(cao_render(ao, &f), CAO_ERROR_INVALID_ARGUMENT);
    assert_non_null(strstr(cao_last_error(ao), "not a texture"));
    assert_int_equal(cao_resize(ao, 0, 10), CAO_ERROR_INVALID_ARGUMENT);
    assert_non_null(strstr(cao_last_error(ao), "cao_resize"));
    f = ta_frame_of(&g);
    assert_int_equal(cao_render(ao, &f), CAO_OK);
    assert_true(
        ta_gl_check("refused calls", err, sizeof err)); /* no GL error */
    glDeleteTextures(1, &small);
    cao_destroy(ao);
    ta_gbuffer_free(&g);
}

/* The kind of each pass: hbao is the depth MIP chain's pass, its AO pass
 * and two blur passes; without the blur, and gtao, the chain and one AO
 * pass; the curvature methods one AO pass. The chain's kind is a value of
 * its own. */
static void test_pass_kinds(void **state)
{
    (void)state;
    ta_context();
    assert_true(CAO_PASS_DEPTH_MIP != CAO_PASS_AO &&
                CAO_PASS_DEPTH_MIP != CAO_PASS_BLUR &&
                CAO_PASS_DEPTH_MIP != CAO_PASS_PREFILTER &&
                CAO_PASS_DEPTH_MIP != CAO_PASS_UPSAMPLE);
    cao_context *ao = ta_create_ao("hbao", 32, 32);
    assert_int_equal(cao_pass_count(ao), 4);
    assert_int_equal(cao_pass_kind_of(ao, 0), CAO_PASS_DEPTH_MIP);
    assert_int_equal(cao_pass_kind_of(ao, 1), CAO_PASS_AO);
    assert_int_equal(cao_pass_kind_of(ao, 2), CAO_PASS_BLUR);
    assert_int_equal(cao_pass_kind_of(ao, 3), CAO_PASS_BLUR);
    assert_int_equal(cao_pass_kind_of(ao, 4), 0);
    assert_int_equal(cao_pass_kind_of(ao, -1), 0);
    assert_int_equal(cao_pass_kind_of(NULL, 0), 0);
    cao_destroy(ao);
    const char *chained[] = {"hbao:blur=0", "gtao"};
    for (size_t i = 0; i < sizeof chained / sizeof *chained; i++) {
        ao = ta_create_ao(chained[i], 32, 32);
        assert_int_equal(cao_pass_count(ao), 2);
        assert_int_equal(cao_pass_kind_of(ao, 0), CAO_PASS_DEPTH_MIP);
        assert_int_equal(cao_pass_kind_of(ao, 1), CAO_PASS_AO);
        cao_destroy(ao);
    }
    ao = ta_create_ao("curv-ball", 32, 32);
    assert_int_equal(cao_pass_count(ao), 1);
    assert_int_equal(cao_pass_kind_of(ao, 0), CAO_PASS_AO);
    cao_destroy(ao);
}

/* A caller texture made with a target other than GL_TEXTURE_2D. */
static GLuint texture_of_target(GLenum target, GLenum format, int w, int h)
{
    GLuint t = 0;
    glCreateTextures(target, 1, &t);
    if (target == GL_TEXTURE_2D_ARRAY)
        glTextureStorage3D(t, 1, format, w, h, 1);
    else if (target == GL_TEXTURE_2D_MULTISAMPLE)
        glTextureStorage2DMultisample(t, 4, format, w, h, GL_TRUE);
    return t;
}

/* cao_render with f, expecting a refusal whose message has each of want. */
static void expect_refused(cao_context *ao, const cao_frame *f,
                           const char *what, const char *want1,
                           const char *want2)
{
    cao_result r = cao_render(ao, f);
    printf("%s: %s\n", what, cao_last_error(ao));
    if (r != CAO_ERROR_INVALID_ARGUMENT)
        fail_msg("%s: accepted (%d)", what, r);
    if (!strstr(cao_last_error(ao), want1) ||
        (want2 && !strstr(cao_last_error(ao), want2)))
        fail_msg("%s: message \"%s\" lacks \"%s\" / \"%s\"", what,
                 cao_last_error(ao), want1, want2 ? want2 : "");
}

/* Input and output textures: target, internal format, sample count and
 * aliasing, each refused with the field and what was expected. */
static void test_frame_textures_are_checked(void **state)
{
    (void)state;
    enum { W = 48, H = 40 };
    ta_gbuffer g = ta_gbuffer_make(W, H);
    char err[1024];
    cao_context *ao = ta_create_ao("curv-ball", W, H);
    const cao_frame good = ta_frame_of(&g);
    cao_frame f = good;

    GLuint rgba8 = ta_texture(GL_RGBA8, W, H),
           r32ui = ta_texture(GL_R32UI, W, H), r8 = ta_texture(GL_R8, W, H),
           rg16f = ta_texture(GL_RG16F, W, H),
           zbuf = ta_texture(GL_DEPTH_COMPONENT32F, W, H),
           r32f = ta_texture(GL_R32F, W, H), r16f = ta_texture(GL_R16F, W, H),
           rgba32f = ta_texture(GL_RGBA32F, W, H);
    GLuint array = texture_of_target(GL_TEXTURE_2D_ARRAY, GL_R32F, W, H);
    GLuint msaa = texture_of_target(GL_TEXTURE_2D_MULTISAMPLE, GL_R32F, W, H);
    assert_true(ta_gl_check("making textures", err, sizeof err));

    f.depth_texture = rgba8;
    expect_refused(ao, &f, "depth RGBA8", "frame.depth_texture", "GL_R32F");
    f.depth_texture = r32ui;
    expect_refused(ao, &f, "depth R32UI", "frame.depth_texture", "GL_R32F");
    f.depth_texture = zbuf;
    expect_refused(ao, &f, "depth as a depth texture", "frame.depth_texture",
                   "GL_DEPTH_COMPONENT32F");
    f.depth_texture = array;
    expect_refused(ao, &f, "depth array", "frame.depth_texture",
                   "GL_TEXTURE_2D_ARRAY");
    f.depth_texture = msaa;
    expect_refused(ao, &f, "depth multisample", "frame.depth_texture",
                   "GL_TEXTURE_2D_MULTISAMPLE");
    f = good;
    f.normal_texture = r8;
    expect_refused(ao, &f, "normals R8", "frame.normal_texture", "GL_RGB16F");
    f.normal_texture = rg16f;
    expect_refused(ao, &f, "normals RG16F", "frame.normal_texture", "GL_R");
    f = good;
    f.output_texture = r32ui;
    expect_refused(ao, &f, "output R32UI", "frame.output_texture", "GL_R16F");
    f.output_texture = rgba8;
    expect_refused(ao, &f, "output RGBA8", "frame.output_texture", "GL_R16F");
    f = good;
    f.zbuffer_texture = r32f;
    expect_refused(ao, &f, "zbuffer R32F", "frame.zbuffer_texture",
                   "GL_DEPTH_COMPONENT");
    /* Feedback loops: an input that is also the output (R32F depth is a
       valid output format, the library's R16F output a valid depth). */
    f = good;
    f.output_texture = g.depth;
    expect_refused(ao, &f, "output = depth", "frame.depth_texture", "feedback");
    f.output_texture = g.normal;
    expect_refused(ao, &f, "output = normals", "frame.normal_texture",
                   "feedback");
    f = good;
    f.depth_texture = cao_output_texture(ao);
    expect_refused(ao, &f, "depth = the library's output",
                   "frame.depth_texture", "feedback");
    assert_true(ta_gl_check("refused textures", err, sizeof err));

    /* What is accepted: every documented format, and the same textures
       frame after frame (checked once, remembered). */
    f = good;
    assert_int_equal(cao_render(ao, &f), CAO_OK);
    f.depth_texture = r16f;
    f.normal_texture = rgba32f;
    f.zbuffer_texture = zbuf;
    f.output_texture = r32f;
    for (int i = 0; i < 3; i++)
        assert_int_equal(cao_render(ao, &f), CAO_OK);
    f.output_texture = cao_output_texture(ao); /* its own output, named */
    assert_int_equal(cao_render(ao, &f), CAO_OK);
    /* After a resize the remembered textures are checked again. */
    assert_int_equal(cao_resize(ao, W / 2, H / 2), CAO_OK);
    f = good;
    expect_refused(ao, &f, "after resize", "frame.depth_texture is 48x40",
                   NULL);
    assert_int_equal(cao_resize(ao, W, H), CAO_OK);
    assert_int_equal(cao_render(ao, &f), CAO_OK);
    assert_true(ta_gl_check("accepted textures", err, sizeof err));
    cao_destroy(ao);

    /* The curvature texture of source=texture. */
    ao = ta_create_ao("curv-ball:source=texture", W, H);
    f = good;
    f.curvature_texture = rgba8;
    expect_refused(ao, &f, "curvature RGBA8", "frame.curvature_texture",
                   "GL_RG32F");
    GLuint rg32f = ta_texture(GL_RG32F, W, H);
    f.curvature_texture = rg32f;
    assert_int_equal(cao_render(ao, &f), CAO_OK);
    assert_true(ta_gl_check("curvature texture", err, sizeof err));
    cao_destroy(ao);

    GLuint all[] = {rgba8, r32ui,   r8,    rg16f, zbuf, r32f,
                    r16f,  rgba32f, array, msaa,  rg32f};
    glDeleteTextures((GLsizei)(sizeof all / sizeof *all), all);
    ta_gbuffer_free(&g);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_resize_equals_fresh_context),
        cmocka_unit_test(test_gl_state_is_restored),
        cmocka_unit_test(test_callers_samplers_do_not_apply),
        cmocka_unit_test(test_callers_raster_state_does_not_apply),
        cmocka_unit_test(test_tile_share_ignores_pack_state),
        cmocka_unit_test(test_bad_frames_are_refused),
        cmocka_unit_test(test_pass_kinds),
        cmocka_unit_test(test_frame_textures_are_checked),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
