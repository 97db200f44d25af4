/* ref_fixtures.h - what the reference tracer's tests share
 * (test_reference_ao.c, test_reference_io.c, test_gbuffer.c): a quiet
 * render that fails the test on error, the camera ray from the camera's own
 * definition (never from the tracer), a floor-and-wall scene, and image
 * equality. Include after cmocka.h. */
#ifndef CURVAO_TEST_REF_FIXTURES_H
#define CURVAO_TEST_REF_FIXTURES_H

#include "reference.h"
#include "scene.h"

#include <math.h>
#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>

/* cmocka's assert_float_equal casts unparenthesised arguments to float. */
#define assert_near(a, b, tol)                                                 \
    assert_true(fabs((double)(a) - (double)(b)) <= (double)(tol))

/* ref_render of s at w x h, quiet, no cache; fails the test on error. */
ref_image th_ref_render(const scene *s, int w, int h, int spp, float target,
                        uint32_t seed, int threads, ref_stats *st_out);

/* The camera ray through pixel (x, y) from the camera's definition alone
 * (gluPerspective + lookAt), forward component 1. */
void th_camera_ray(const scene_camera *c, int x, int y, int w, int h,
                   double d[3]);

/* Loads a floor (y = 0) with a wall whose face is the plane z = 0, 3 high
 * and 6 wide (R = 1), seen from the front and above; lengths times scale. */
void th_wall_scene(double scale, scene *out);

/* The same size and bit for bit the same planes. */
bool th_ref_same_image(const ref_image *a, const ref_image *b);

#endif
