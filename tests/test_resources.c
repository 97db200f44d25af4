/* test_resources.c - "make only what is used": a curvature-only run compiles
 * no SSAO program and allocates no noise or blur target; a G-buffer-only run
 * makes no AO or curvature attachment; background pixels are skipped, so a
 * mostly-empty frame is measurably cheaper than a full one. */
#include "harness.h"

#include "glh.h"

#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <cmocka.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

enum { W = 384, H = 384 };

static cao_context *create(const char *spec)
{
    pipe_method m;
    char err[256];
    assert_true(pipe_parse_method(spec, &m, err, sizeof err));
    return th_create_parsed(&m, spec, W, H);
}

static bool any_program_contains(const cao_resources *r, const char *word)
{
    for (int i = 0; i < r->programs; i++)
        if (strstr(r->program_names[i], word))
            return true;
    return false;
}

static void test_curvature_run_makes_only_its_pass(void **state)
{
    (void)state;
    const char *specs[] = {"curv-ball", "curv-cap", "curv-paper",
                           "curv-ball:est=div"};
    for (size_t i = 0; i < sizeof specs / sizeof *specs; i++) {
        cao_context *ao = create(specs[i]);
        cao_resources r;
        assert_int_equal(cao_get_resources(ao, &r), CAO_OK);
        printf("%s: %d program(s), %d pass(es), %zu bytes\n", specs[i],
               r.programs, r.passes, r.texture_bytes);
        assert_int_equal(r.programs, 1);
        assert_int_equal(r.passes, 1);
        assert_int_equal(r.noise_textures, 0);
        assert_int_equal(r.blur_targets, 0);
        assert_false(any_program_contains(&r, "hbao"));
        assert_false(any_program_contains(&r, "crytek"));
        assert_false(any_program_contains(&r, "gtao"));
        assert_false(any_program_contains(&r, "blur"));
        /* Only the R16F output. */
        assert_int_equal(r.texture_bytes, (size_t)W * H * 2);
        cao_destroy(ao);
    }
}

static void test_ssao_runs_make_their_extras(void **state)
{
    (void)state;
    cao_context *ao = create("hbao");
    cao_resources r;
    assert_int_equal(cao_get_resources(ao, &r), CAO_OK);
    assert_true(any_program_contains(&r, "hbao"));
    assert_true(any_program_contains(&r, "blur"));
    assert_true(r.noise_textures == 1 && r.blur_targets >= 1);
    cao_destroy(ao);
    ao = create("hbao:blur=0");
    assert_int_equal(cao_get_resources(ao, &r), CAO_OK);
    assert_false(any_program_contains(&r, "blur"));
    assert_int_equal(r.blur_targets, 0);
    cao_destroy(ao);
}

static void test_gbuffer_only_run_has_no_extras(void **state)
{
    (void)state;
    scene s;
    th_scene("{\"camera\": {\"eye\": [0,1,3], \"target\": [0,0,0]},"
             " \"ao\": {\"radius\": 0.5},"
             " \"objects\": [{\"type\": \"sphere\", \"radius\": 1}]}",
             &s);
    pipe_view v;
    th_view(&s, 64, 64, &v);
    assert_int_equal(v.gbuffer.attachments, 2); /* normals + linear depth */
    assert_int_equal(v.gbuffer.albedo_tex, 0);
    assert_int_equal(v.gbuffer.curvature_tex, 0);
    assert_null(v.vertex_curvature);
    /* Only positions, normals, indices: no curvature attribute. */
    assert_int_equal(v.gbuffer.buffer_bytes,
                     2 * 3 * sizeof(float) * s.mesh.vertex_count +
                         sizeof(uint32_t) * s.mesh.index_count);
    pipe_view_destroy(&v);
    scene_free(&s);
}

static double now_ms(void)
{
    struct timespec t;
    clock_gettime(CLOCK_MONOTONIC, &t);
    return 1e3 * (double)t.tv_sec + 1e-6 * (double)t.tv_nsec;
}

static int cmp_double(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return (x > y) - (x < y);
}

/* Median ms of the method's passes over a view (glFinish on both sides,
 * alternating outputs as the benchmark does). */
static double median_ms(const char *spec, const scene *s, const pipe_view *v)
{
    cao_context *ao = th_create(spec, s, v);
    GLuint out[2] = {glh_texture(GL_R16F, W, H), glh_texture(GL_R16F, W, H)};
    cao_frame f = pipe_frame(v);
    double ms[15];
    for (int i = -2; i < 15; i++) {
        f.output_texture = out[i & 1];
        glFinish();
        double t0 = now_ms();
        cao_render(ao, &f);
        glFinish();
        if (i >= 0)
            ms[i] = now_ms() - t0;
    }
    qsort(ms, 15, sizeof *ms, cmp_double);
    glDeleteTextures(2, out);
    cao_destroy(ao);
    return ms[7];
}

/* The issue asks for this as a test: the margin is wide (the empty frame
 * has ~2 % geometry, so a skipping pass is ~10x cheaper; we ask for 2x). */
static void test_background_pixels_are_skipped(void **state)
{
    (void)state;
    scene full, empty;
    th_scene("{\"camera\": {\"eye\": [0,2,0.001], \"target\": [0,0,0]},"
             " \"ao\": {\"radius\": 0.5},"
             " \"objects\": [{\"type\": \"plane\", \"size\": [40, 40]}]}",
             &full);
    th_scene("{\"camera\": {\"eye\": [0,0,30], \"target\": [0,0,0]},"
             " \"ao\": {\"radius\": 0.5},"
             " \"objects\": [{\"type\": \"sphere\", \"radius\": 1}]}",
             &empty);
    pipe_view vf, ve;
    th_view(&full, W, H, &vf);
    th_view(&empty, W, H, &ve);
    const char *specs[] = {"curv-ball", "hbao:blur=0", "gtao", "crytek:blur=0"};
    for (size_t i = 0; i < sizeof specs / sizeof *specs; i++) {
        double tf = median_ms(specs[i], &full, &vf);
        double te = median_ms(specs[i], &empty, &ve);
        printf("%-14s full frame %.2f ms, mostly empty %.2f ms (x%.2f)\n",
               specs[i], tf, te, te / tf);
        assert_true(te < 0.5 * tf);
    }
    pipe_view_destroy(&vf);
    pipe_view_destroy(&ve);
    scene_free(&full);
    scene_free(&empty);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_curvature_run_makes_only_its_pass),
        cmocka_unit_test(test_ssao_runs_make_their_extras),
        cmocka_unit_test(test_gbuffer_only_run_has_no_extras),
        cmocka_unit_test(test_background_pixels_are_skipped),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
