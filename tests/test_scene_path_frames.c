/* test_scene_path_frames.c - the camera paths of the shipped scenes
 * (bench/scenes/, bench/scenes/real/) are paths a user would fly: about 4 s,
 * at the still camera's distance, never inside geometry, and every frame
 * along them shows the model about as the still camera does and has AO to
 * measure. Rendered on the G-buffer (Mesa where there is no GPU) at a small
 * size; the thresholds are stated with each check. */
#include "harness.h"

#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <cmocka.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define W 160
#define H 90
#define FRAMES 5 /* t = 0, d/4, d/2, 3d/4, d */

typedef struct shipped {
    const char *file;                /* under the source tree */
    uint32_t subject_lo, subject_hi; /* the objects the view is about */
} shipped;

static const shipped k_scenes[] = {
    {"bench/scenes/spheres.json", 3, 7},
    {"bench/scenes/room.json", 1, 5},
    {"bench/scenes/suzanne.json", 0, 0},
    {"bench/scenes/dragon.json", 0, 0},
    {"bench/scenes/dragon_full.json", 0, 0},
    {"bench/scenes/real/duck.json", 0, 0},
    {"bench/scenes/real/engine.json", 0, 0},
    {"bench/scenes/real/objects.json", 0, 2},
    {"bench/scenes/real/truck.json", 0, 0},
    {"bench/scenes/real/wuson.json", 0, 0},
    {"bench/scenes/real/rock.json", 0, 0},
};

typedef struct box {
    float lo[3], hi[3];
} box;

static box object_box(const scene *s, uint32_t i)
{
    box b = {{INFINITY, INFINITY, INFINITY}, {-INFINITY, -INFINITY, -INFINITY}};
    const scene_object *o = &s->objects[i];
    for (uint32_t k = 0; k < o->index_count; k++) {
        const float *p =
            s->mesh.positions + 3 * (size_t)s->mesh.indices[o->first_index + k];
        for (int j = 0; j < 3; j++) {
            b.lo[j] = fminf(b.lo[j], p[j]);
            b.hi[j] = fmaxf(b.hi[j], p[j]);
        }
    }
    return b;
}

/* Signed distance-like margin: > 0 inside the box by that much on every
 * axis, < 0 outside by at least -that on some axis. */
static float inside_margin(const box *b, const float p[3])
{
    float m = INFINITY;
    for (int j = 0; j < 3; j++)
        m = fminf(m, fminf(p[j] - b->lo[j], b->hi[j] - p[j]));
    return m;
}

static double coverage(const float *depth)
{
    size_t n = 0;
    for (size_t i = 0; i < (size_t)W * H; i++)
        n += depth[i] > 0;
    return (double)n / ((double)W * H);
}

static double frame_coverage(const scene *s, const scene_camera *cam,
                             uint32_t lo, uint32_t hi)
{
    /* the same triangles, drawn for the objects [lo, hi] only */
    scene part = *s;
    part.camera = *cam;
    part.objects = s->objects + lo;
    part.object_count = hi - lo + 1;
    pipe_view v;
    th_view(&part, W, H, &v);
    float *d = th_read_depth(&v);
    double c = coverage(d);
    free(d);
    pipe_view_destroy(&v);
    return c;
}

static double view_distance(const scene_camera *c)
{
    double d = 0;
    for (int j = 0; j < 3; j++)
        d += ((double)c->target[j] - c->eye[j]) *
             ((double)c->target[j] - c->eye[j]);
    return sqrt(d);
}

/* Geometry over 20 % of the frame; curv's AO finite in [0, 1] with
 * occlusion (below 0.9) on at least 0.2 % of the geometry pixels (the real
 * models, R = 4 % of the model, have the least: the rock and Wuson 0.2-0.8 %
 * at this size). curv, not the curvature alone: the rock's AO is its
 * contact band, which curv-ball:step=auto read as none. */
static void check_ao(const scene *s, const scene_camera *cam, const char *tag)
{
    scene f = *s;
    f.camera = *cam;
    pipe_view v;
    th_view(&f, W, H, &v);
    float *d = th_read_depth(&v);
    float *ao = th_run(&f, &v, "curv");
    size_t geo = 0, dark = 0;
    for (size_t i = 0; i < (size_t)W * H; i++) {
        if (!(ao[i] >= 0 && ao[i] <= 1))
            fail_msg("%s: AO %g at pixel %zu", tag, (double)ao[i], i);
        geo += d[i] > 0;
        dark += d[i] > 0 && ao[i] < 0.9f;
    }
    printf("  %s: geometry %.2f, occluded %.3f of it\n", tag,
           (double)geo / (W * H), geo ? (double)dark / (double)geo : 0.0);
    bool enough_geometry = (double)geo > 0.2 * W * H;
    bool enough_occlusion = (double)dark >= 0.002 * (double)geo;
    assert_true(enough_geometry);
    assert_true(enough_occlusion);
    free(d);
    free(ao);
    pipe_view_destroy(&v);
}

static void check_scene(const shipped *sh)
{
    char path[1024];
    snprintf(path, sizeof path, "%s/%s", CURVAO_SOURCE_DIR, sh->file);
    scene s;
    scene_error e;
    if (!scene_load(path, &s, &e))
        fail_msg("%s", e.msg);
    printf("%s\n", sh->file);
    assert_true(scene_has_path(&s));
    double dur = scene_path_duration(&s);
    assert_true(dur >= 3 && dur <= 5); /* "about 4 s" */
    double still_cov =
        frame_coverage(&s, &s.camera, sh->subject_lo, sh->subject_hi);
    double still_dist = view_distance(&s.camera);
    for (int j = 0; j < FRAMES; j++) {
        double t = dur * j / (FRAMES - 1);
        scene_camera cam;
        scene_camera_at(&s, t, &cam);
        char tag[64];
        snprintf(tag, sizeof tag, "t = %.2f", t);
        /* the still camera's distance scale */
        double ratio = view_distance(&cam) / still_dist;
        assert_true(ratio > 0.6 && ratio < 1.6);
        /* on the still eye's side of every object's box (inside the room,
           outside the rest, above the floor), by more than near */
        for (uint32_t i = 0; i < s.object_count; i++) {
            box b = object_box(&s, i);
            float m_still = inside_margin(&b, s.camera.eye);
            float m = inside_margin(&b, cam.eye);
            if (m_still > 0)
                assert_true(m > cam.near_z);
            else
                assert_true(m < -cam.near_z);
        }
        /* the model framed about as the still camera frames it */
        double cov = frame_coverage(&s, &cam, sh->subject_lo, sh->subject_hi);
        printf("  %s: subject %.3f of the frame (still camera %.3f), "
               "distance x%.2f\n",
               tag, cov, still_cov, ratio);
        assert_true(cov > 0.5 * still_cov && cov < 0.95);
        check_ao(&s, &cam, tag);
    }
    scene_free(&s);
}

static void test_shipped_paths_frame_the_model(void **state)
{
    (void)state;
    for (size_t i = 0; i < sizeof k_scenes / sizeof k_scenes[0]; i++)
        check_scene(&k_scenes[i]);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_shipped_paths_frame_the_model),
    };
    return cmocka_run_group_tests(tests, NULL, th_group_teardown);
}
