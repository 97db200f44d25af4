/* test_stiff.c - stiff and extreme scenes (bench/scenes/stiff): every method
 * writes finite AO in [0,1] with background at 1, and AO does not change
 * when the whole scene (camera, near/far and R with it) is scaled by 1e-4 or
 * 1e4. Scale invariance is asserted here; the benchmark reports it too. */
#include "harness.h"

#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <cmocka.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

enum { W = 640, H = 360 };

static const char *const k_methods[] = {"curv-ball",
                                        "curv-cap",
                                        "curv-paper",
                                        "curv-ball:est=div",
                                        "curv-ball:step=auto",
                                        "hbao",
                                        "crytek",
                                        "gtao",
                                        "curv",
                                        "curv:shape=quadric",
                                        "curv:overhang=on",
                                        "curv:steps=6",
                                        "curv:steps=8",
                                        "curv:normals=depth,scale=0.5",
                                        "gtao:normals=depth,scale=0.5"};

static void load(const char *name, scene *s)
{
    char path[1024];
    scene_error e;
    snprintf(path, sizeof path, "%s/bench/scenes/stiff/%s.json",
             CURVAO_SOURCE_DIR, name);
    if (!scene_load(path, s, &e))
        fail_msg("%s", e.msg);
}

static void test_all_finite_in_range_background_open(void **state)
{
    (void)state;
    static const char *const scenes[] = {
        "scale_1",  "scale_1e-4", "scale_1e4", "near_far",   "plane_80",
        "plane_89", "plane_89_9", "thin",      "coincident", "degenerate"};
    for (size_t s = 0; s < sizeof scenes / sizeof *scenes; s++) {
        scene sc;
        load(scenes[s], &sc);
        pipe_view v;
        th_view(&sc, W, H, &v);
        float *depth = th_read_depth(&v);
        for (size_t m = 0; m < sizeof k_methods / sizeof *k_methods; m++) {
            float *ao = th_run(&sc, &v, k_methods[m]);
            size_t bad = 0, background_dark = 0;
            for (int i = 0; i < W * H; i++) {
                bad += !(ao[i] >= 0 && ao[i] <= 1);
                background_dark += depth[i] <= 0 && ao[i] != 1.0f;
            }
            if (bad || background_dark)
                printf("%s / %s: %zu bad, %zu dark background\n", scenes[s],
                       k_methods[m], bad, background_dark);
            assert_int_equal(bad, 0);
            assert_int_equal(background_dark, 0);
            free(ao);
        }
        free(depth);
        pipe_view_destroy(&v);
        scene_free(&sc);
    }
}

/* The harness reads an R32F output, but hbao and crytek blur through R16F
 * scratch targets (one step near 1 is 4.9e-4): a pixel whose fp32
 * arithmetic rounds the other way may move by about one step. */
#define CHANGE_QUANTUM 1e-3

typedef struct change {
    double mean, max;
    long moved; /* pixels that changed by more than CHANGE_QUANTUM */
} change;

static change compare(const float *a, const float *b, const float *depth_a,
                      const float *depth_b)
{
    change c = {0, 0, 0};
    int n = 0;
    for (int i = 0; i < W * H; i++) {
        if (!(depth_a[i] > 0 && depth_b[i] > 0))
            continue;
        double d = fabs((double)a[i] - (double)b[i]);
        c.mean += d;
        c.moved += d > CHANGE_QUANTUM;
        c.max = fmax(c.max, d);
        n++;
    }
    c.mean /= n > 0 ? n : 1;
    return c;
}

static void test_scale_invariance(void **state)
{
    (void)state;
    scene base, small, large;
    load("scale_1", &base);
    load("scale_1e-4", &small);
    load("scale_1e4", &large);
    pipe_view vb, vs, vl;
    th_view(&base, W, H, &vb);
    th_view(&small, W, H, &vs);
    th_view(&large, W, H, &vl);
    float *db = th_read_depth(&vb), *ds = th_read_depth(&vs),
          *dl = th_read_depth(&vl);
    printf("%-20s %10s %10s %8s %10s %10s %8s\n", "method", "1e-4 mean",
           "1e-4 max", "moved", "1e4 mean", "1e4 max", "moved");
    for (size_t m = 0; m < sizeof k_methods / sizeof *k_methods; m++) {
        float *ab = th_run(&base, &vb, k_methods[m]);
        float *as = th_run(&small, &vs, k_methods[m]);
        float *al = th_run(&large, &vl, k_methods[m]);
        change cs = compare(ab, as, db, ds), cl = compare(ab, al, db, dl);
        printf("%-20s %10.2g %10.2g %8ld %10.2g %10.2g %8ld\n", k_methods[m],
               cs.mean, cs.max, cs.moved, cl.mean, cl.max, cl.moved);
        bool unit_dependent = strcmp(k_methods[m], "curv-paper") == 0;
        /* A pixel centre that falls exactly on a crease sees one face or the
           other depending on how the rasteriser rounds; its curvature, and
           so its AO, jumps. Such pixels are a handful (1 in 230k here);
           everything else must not move beyond one R16F step. */
        if (unit_dependent) {
            /* Eq. (5)'s leading kappa (world units^-1) is kept as printed:
               the paper's model changes with the unit of length. That is a
               finding the stability table reports, so here it must show. */
            assert_true(cs.mean > 1e-3 || cl.mean > 1e-3);
        } else {
            assert_true(cs.mean < 1e-4 && cl.mean < 1e-4);
            assert_true(cs.moved <= W * H / 10000 && cl.moved <= W * H / 10000);
        }
        free(ab);
        free(as);
        free(al);
    }
    free(db);
    free(ds);
    free(dl);
    pipe_view_destroy(&vb);
    pipe_view_destroy(&vs);
    pipe_view_destroy(&vl);
    scene_free(&base);
    scene_free(&small);
    scene_free(&large);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_all_finite_in_range_background_open),
        cmocka_unit_test(test_scale_invariance),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
