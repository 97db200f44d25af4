/* harness.h - shared set-up for the GL tests: one headless context per test
 * process, scenes from JSON strings, G-buffers, a cao method run, and
 * read-back as top-row-first float images. Every failure is a test failure
 * with the reason printed. */
#ifndef CURVAO_TEST_HARNESS_H
#define CURVAO_TEST_HARNESS_H

#include "pipeline.h"
#include "ctx.h"
#include "curvao.h"
#include "scene.h"

#include <stdbool.h>

/* The process's context (created on first use; EGL unless
 * CURVAO_TEST_BACKEND=osmesa). */
ctx *th_context(void);
/* A second context of another backend replaces the current one. */
ctx *th_context_backend(ctx_backend b);
void th_context_release(void);
/* A cmocka group teardown that releases the context:
 * cmocka_run_group_tests(tests, NULL, th_group_teardown). */
int th_group_teardown(void **state);
/* Where CURVAO_TEST_ONLY=pattern is set, only the matching tests run
 * (cmocka_set_test_filter); call before cmocka_run_group_tests. */
void th_test_filter_from_env(void);

/* Loads a scene from JSON, failing the test on error. */
void th_scene(const char *json, scene *out);

/* G-buffer of s at w x h (albedo off, no per-vertex curvature). */
void th_view(const scene *s, int w, int h, pipe_view *out);
/* Reads back the view's linear depth (1 ch) / normals (3 ch), top row first;
 * malloc'd. */
float *th_read_depth(const pipe_view *v);
float *th_read_normals(const pipe_view *v);
/* The same in GL order (row 0 at the bottom), as the library's own
 * textures are read back; malloc'd. */
float *th_read_depth_gl(const pipe_view *v);
float *th_read_normals_gl(const pipe_view *v);

/* Runs a method spec ("curv-ball", "hbao:dirs=8") on the view into an R32F
 * output and returns AO, top row first, malloc'd. Fails the test if creation or
 * rendering fails. */
float *th_run(const scene *s, const pipe_view *v, const char *spec);
/* The same, and the share of geometry tiles the method's per-tile pass ran
 * on (cao_tile_share; -1 without one). */
float *th_run_share(const scene *s, const pipe_view *v, const char *spec,
                    double *tile_share);

/* th_run for a parsed method whose desc the test may have changed, with or
 * without the view's z-buffer in the frame. */
float *th_run_method(const pipe_method *m, const scene *s, const pipe_view *v,
                     bool zbuffer);

/* Runs a method on synthetic G-buffer arrays (GL order: row 0 = bottom;
 * normals 4 floats per pixel) with projection proj and radius R; returns AO
 * in GL order, malloc'd. */
float *th_run_arrays(const float *depth, const float *normal_rgba, int w, int h,
                     const float proj[16], float radius, const char *spec);

/* th_run_arrays with a perspective projection of vertical field of view
 * fov_y_deg, the aspect of w x h, near 0.05 and far 100. */
float *th_run_arrays_fov(const float *depth, const float *normal_rgba, int w,
                         int h, float fov_y_deg, float radius,
                         const char *spec);

/* Texture bytes of the depth MIP chain hbao and gtao make at a working
 * size of w x h (src/lib/cao_depth_mip.c: CAO_DEPTH_MIP_LEVELS R32F levels
 * halving a level 0 of ceil(n / 2^L) 2^(L-1) per axis). */
size_t th_depth_mip_bytes(int w, int h);
/* Texture bytes of curv's footprint normals at a working size of w x h
 * (src/lib/cao_footprint.c: RGBA16F, max(1, n / 2) texels per axis). */
size_t th_footprint_bytes(int w, int h);

/* A method spec created on a view (its size, the scene's R); fails the
 * test if the spec or the creation fails. */
cao_context *th_create(const char *spec, const scene *s, const pipe_view *v);

/* kappa1, kappa2 (2 floats per pixel, top row first) of the view by the
 * curv_debug pass; malloc'd. */
float *th_curvature(const pipe_view *v, int estimator, int tap_step);

/* 1 where the pixel and every pixel within r px hold geometry on the same
 * surface (no background, no relative depth jump over
 * TH_SILHOUETTE_REL_DEPTH); the image border counts as a silhouette. Depth
 * top row first; malloc'd. */
#define TH_SILHOUETTE_REL_DEPTH 0.05
unsigned char *th_interior_mask(const float *depth, int w, int h, int r);

/* Worst and RMS of a stream of errors. */
typedef struct th_stats {
    double worst, sum_sq;
    long n;
} th_stats;
void th_stats_add(th_stats *s, double err);
double th_stats_rms(const th_stats *s);

/* A sweep of a parameter: its first and latest value and the largest
 * change between consecutive values, at the later one's parameter. Zero
 * initialise, then th_sweep_add in order. */
typedef struct th_sweep {
    long n;
    double first, last, worst, worst_at;
} th_sweep;
void th_sweep_add(th_sweep *s, double param, double value);

/* The file's first size - 1 bytes into text, NUL-terminated; fails the
 * test when it cannot be opened. Returns the bytes read. */
size_t th_read_text(const char *path, char *text, size_t size);

/* Whether cao_get_resources' report lists a pass or a program of that
 * name. */
bool th_has_pass(const cao_resources *r, const char *name);
bool th_has_program(const cao_resources *r, const char *name);

/* Runs spec and asserts every pixel within tol of expect and their mean
 * within mean_tol (a view filled by one surface of known AO); prints the
 * figures under label. */
void th_check_uniform_ao(const char *label, const scene *s, const pipe_view *v,
                         const char *spec, double expect, double tol,
                         double mean_tol);

/* Mean of img over pixels where mask (same size) is true. */
double th_mean(const float *img, const unsigned char *mask, size_t n);

/* The open-plane scene: a 4 x 4 plane seen from (0, 1, 3), R = 0.5. */
void th_open_plane_scene(scene *out);

/* The mixed scene (planes, spheres, a torus, a box and their contacts):
 * segments for the large sphere and the torus, half that for the small
 * sphere; extra_objects ("" or ", {...}, ...") is appended to the object
 * list. Returns JSON in a static buffer (valid until the next call). */
const char *th_mixed_scene_json(int segments, const char *extra_objects);

/* A sphere resting on a floor beside a box, seen from above at an angle
 * (R = 0.3): contacts, a crease (box on floor), and in the top third of a
 * 16:9 image open floor behind them, far from both. */
const char *th_contact_scene_json(void);

/* th_view of s, then th_read_depth of it. */
float *th_view_depth(const scene *s, int w, int h, pipe_view *out);

/* World-space ray through the centre of pixel (x, y), top row first, with
   forward component 1: eye + depth * ray is the pixel's world position. */
void th_pixel_ray_world(const pipe_view *v, int x, int y, double out[3]);
/* The view's inverse view matrix applied to in (view space); out in world
 * space. */
void th_view_to_world(const pipe_view *v, const float in[4], float out[4]);

/* Creates a parsed method m at w x h, radius 0.5, on the process's
 * context; fails the test (naming spec) if creation fails. */
cao_context *th_create_parsed(pipe_method *m, const char *spec, int w, int h);
/* The same at AO radius R. */
cao_context *th_create_at(pipe_method *m, const char *spec, int w, int h,
                          float radius);

/* Smallest tap step (1 to 8) turning the normal by turn_min over two steps at
 * curvature k, for the pixel footprint (vertical field of view fov_y_deg,
 * h rows) at the median depth of the masked pixels. */
int th_quantisation_safe_step(const float *depth, const unsigned char *mask,
                              int w, int h, double k, double fov_y_deg,
                              double turn_min);

#endif
