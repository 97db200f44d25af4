/* test_depth_mip_radius.c - any AO radius (docs/DESIGN.md 15), as the
 * chain's readers see it: hbao and gtao have no screen-radius cap and read
 * far samples from the depth MIP chain (the chain itself:
 * tests/test_depth_mip.c).
 *
 *   - inside a sphere of radius 2 with R = 1.6 seen at 320x240, where
 *     gtao's search radius is about 176 px: gtao 4 slices x 8 steps within
 *     0.03 of the ball closed form 1 - (R / 2 rho)^2 = 0.84 on the pixels
 *     whose disc of R lies in the image;
 *   - the cap is gone: floor pixels whose wall lies more than 110 px away
 *     on screen (but within R) are occluded as the wall closed form says
 *     (with a 100 px cap they read open, 1).
 * CURVAO_TEST_ONLY=pattern runs the matching tests only.
 */
#include "harness.h"

#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <cmocka.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* --- Geometry helpers -------------------------------------------------- */

enum { W = 320, H = 240 };

/* World position of pixel (x, y) (top row first) at its depth. */
static void world_at(const pipe_view *v, const float *depth, int x, int y,
                     double out[3])
{
    double ray[3];
    th_pixel_ray_world(v, x, y, ray);
    float o[4] = {0, 0, 0, 1}, eye[4];
    th_view_to_world(v, o, eye);
    double d = depth[(size_t)y * v->width + x];
    for (int k = 0; k < 3; k++)
        out[k] = eye[k] + d * ray[k];
}

/* Pixel coordinates (x right, y down from the top, continuous) of world
   point p; false behind the camera. */
static bool project(const pipe_view *v, const double p[3], double *px,
                    double *py)
{
    const float *V = v->view, *P = v->proj;
    double e[4], c[4];
    for (int r = 0; r < 4; r++)
        e[r] = V[r] * p[0] + V[4 + r] * p[1] + V[8 + r] * p[2] + V[12 + r];
    for (int r = 0; r < 4; r++)
        c[r] =
            P[r] * e[0] + P[4 + r] * e[1] + P[8 + r] * e[2] + P[12 + r] * e[3];
    if (!(c[3] > 0))
        return false;
    *px = (c[0] / c[3] * 0.5 + 0.5) * v->width;
    *py = (0.5 - c[1] / c[3] * 0.5) * v->height;
    return true;
}

static bool in_image(const pipe_view *v, double px, double py)
{
    return px >= 0 && py >= 0 && px < v->width && py < v->height;
}

/* --- Inside a sphere at R = 176 px -------------------------------------- */

/* rho = 2, R = 1.6 = 0.8 rho, the camera near the wall looking across the
   centre: at the far side (depth 3.95) R projects to 104 px, and gtao
   searches out to R projected at the nearest depth a point within R can
   have (gtao.frag: depth 2.35), 176 px; before the cap was removed it
   stopped at 100. Measured on the 620 px whose disc of R lies in the
   image: 4 x 8 +0.025, 8 x 16 +0.014 (with the cap put back +0.046 and
   +0.040), the same as at 28 px (tests/test_ssao.c): the far samples from
   the chain cost nothing in accuracy. */
static const char *k_inside =
    "{\"camera\": {\"eye\": [0, 0, 1.95], \"target\": [0, 0, -2], "
    "\"fov_y_deg\": 50, \"near\": 0.05, \"far\": 100},"
    " \"ao\": {\"radius\": 1.6},"
    " \"objects\": [{\"type\": \"sphere\", \"radius\": 2, \"inside\": true,"
    " \"segments\": 512}]}";

/* 1 where every point of the sphere within R of the pixel's point projects
   into the image (a screen-space method can see all its occluders): the
   rim of that cap, |X - P| = R, sampled at 64 points. */
static unsigned char *cap_in_image_mask(const pipe_view *v, const float *depth,
                                        double rho, double R, int *count)
{
    unsigned char *mask = calloc((size_t)W * H, 1);
    assert_non_null(mask);
    *count = 0;
    for (int y = 0; y < H; y++)
        for (int x = 0; x < W; x++) {
            if (!(depth[(size_t)y * W + x] > 0))
                continue;
            double p[3];
            world_at(v, depth, x, y, p);
            double len = sqrt(p[0] * p[0] + p[1] * p[1] + p[2] * p[2]);
            double u[3] = {p[0] / len, p[1] / len, p[2] / len};
            /* the rim: centre u (rho - R^2 / 2 rho), radius R sqrt(1 -
               (R / 2 rho)^2), in the plane normal to u */
            double cd = rho - R * R / (2 * rho);
            double rr = R * sqrt(1 - (R / (2 * rho)) * (R / (2 * rho)));
            double a[3] = {fabs(u[0]) < 0.9 ? 1 : 0, fabs(u[0]) < 0.9 ? 0 : 1,
                           0};
            double e1[3] = {u[1] * a[2] - u[2] * a[1],
                            u[2] * a[0] - u[0] * a[2],
                            u[0] * a[1] - u[1] * a[0]};
            double l1 = sqrt(e1[0] * e1[0] + e1[1] * e1[1] + e1[2] * e1[2]);
            for (int k = 0; k < 3; k++)
                e1[k] /= l1;
            double e2[3] = {u[1] * e1[2] - u[2] * e1[1],
                            u[2] * e1[0] - u[0] * e1[2],
                            u[0] * e1[1] - u[1] * e1[0]};
            bool inside = true;
            for (int k = 0; inside && k < 64; k++) {
                double t = 2 * M_PI * k / 64, q[3], qx, qy;
                for (int i = 0; i < 3; i++)
                    q[i] = u[i] * cd + rr * (cos(t) * e1[i] + sin(t) * e2[i]);
                inside = project(v, q, &qx, &qy) && in_image(v, qx, qy);
            }
            mask[(size_t)y * W + x] = inside;
            *count += inside;
        }
    return mask;
}

static void test_inside_sphere_large_radius(void **state)
{
    (void)state;
    scene s;
    th_scene(k_inside, &s);
    pipe_view v;
    float *depth = th_view_depth(&s, W, H, &v);
    const double rho = 2.0, R = s.ao_radius;
    const double truth = 1.0 - (R / (2 * rho)) * (R / (2 * rho));
    /* R at the image centre's depth, and gtao's search radius there */
    double d0 = depth[(size_t)(H / 2) * W + W / 2];
    double ppu = 0.5 * H * v.proj[5];
    printf("inside a sphere at %dx%d: R = %.0f px at the centre's depth "
           "%.2f, gtao's search radius %.0f px; truth AO %.4f\n",
           W, H, ppu * R / d0, d0, ppu * R / fmax(d0 - R, 0.5 * d0), truth);
    assert_true(ppu * R / fmax(d0 - R, 0.5 * d0) > 170);
    int n = 0;
    unsigned char *mask = cap_in_image_mask(&v, depth, rho, R, &n);
    printf("  %d px whose disc of R lies in the image\n", n);
    assert_true(n > 400);
    const char *specs[] = {"gtao:slices=4,steps=8", "gtao:slices=8,steps=16",
                           "gtao", "hbao"};
    double mean[4];
    for (int k = 0; k < 4; k++) {
        float *ao = th_run(&s, &v, specs[k]);
        mean[k] = th_mean(ao, mask, (size_t)W * H);
        printf("  %-24s mean AO %.4f (error %+.4f)\n", specs[k], mean[k],
               mean[k] - truth);
        free(ao);
    }
    assert_true(fabs(mean[0] - truth) < 0.03);
    assert_true(fabs(mean[1] - truth) < 0.03);
    free(mask);
    free(depth);
    pipe_view_destroy(&v);
    scene_free(&s);
}

/* --- The cap is gone ---------------------------------------------------- */

/* A floor and a wall 20 wide and 4 high (front face z = 0), R = 2.5, the
   camera high above the floor in front of the wall and looking down at it:
   the wall's foot lies 110 px or more above the floor pixels in the lower
   part of the image, which are within R of the wall. The same camera over
   the floor alone sees an open plane. */
#define WALL_CAMERA                                                            \
    "{\"camera\": {\"eye\": [0, 2.25, 1], \"target\": [0, 1.323, 0.625], "     \
    "\"fov_y_deg\": 60, \"near\": 0.05, \"far\": 100},"                        \
    " \"ao\": {\"radius\": 2.5},"                                              \
    " \"objects\": [{\"type\": \"plane\", \"size\": [40, 40]}"
static const char *k_wall =
    WALL_CAMERA ", {\"type\": \"box\", \"size\": [20, 4, 0.4], \"transform\": "
                "{\"translate\": [0, 2, -0.2]}}]}";
static const char *k_floor_only = WALL_CAMERA "]}";

static double wall_occlusion(double s, double R)
{
    double c = fmin(1.0, s / R);
    return (acos(c) - c * sqrt(1.0 - c * c)) / M_PI;
}

/* With the 100 px cap no sample of these pixels reached the wall, so they
   read what the floor alone gives (about 1); now the wall darkens them. It
   cannot darken them more than the wall closed form (docs/DESIGN.md 2.4)
   says: the image shows the wall only up to 0.6 R above its foot, less
   than the 0.87 R within reach at s = R / 2, so the screen-space answer
   lies between the open floor and the truth. Measured: gtao 4x8 0.911,
   gtao 0.933, hbao 0.980, hbao 8x6 0.981, the floor alone 1.000, the
   truth 0.803; with the cap put back, gtao 4x8 read 0.9996, the floor
   alone's value. */
static void test_radius_cap_is_gone(void **state)
{
    (void)state;
    scene s, open;
    th_scene(k_wall, &s);
    th_scene(k_floor_only, &open);
    pipe_view v, vo;
    float *depth = th_view_depth(&s, W, H, &v);
    th_view(&open, W, H, &vo);
    const double R = s.ao_radius;
    unsigned char *far = calloc((size_t)W * H, 1);
    assert_non_null(far);
    int n = 0;
    double min_px = INFINITY, sum_truth = 0;
    for (int y = 0; y < H; y++)
        for (int x = 0; x < W; x++) {
            size_t i = (size_t)y * W + x;
            if (!(depth[i] > 0))
                continue;
            double p[3];
            world_at(&v, depth, x, y, p);
            double sz = p[2];
            if (fabs(p[1]) > 1e-3 || sz < 0.2 * R || sz > 0.7 * R)
                continue; /* not floor within reach of the wall */
            /* screen distance to the wall's foot: the line through the
               projections of two foot points beside the pixel's */
            double a[3] = {p[0] - 0.5, 0, 0}, b[3] = {p[0] + 0.5, 0, 0};
            double ax, ay, bx, by;
            if (!project(&v, a, &ax, &ay) || !project(&v, b, &bx, &by))
                continue;
            double px = x + 0.5, py = y + 0.5;
            double dist = fabs((bx - ax) * (ay - py) - (ax - px) * (by - ay)) /
                          hypot(bx - ax, by - ay);
            if (dist < 110)
                continue;
            far[i] = 1;
            sum_truth += 1.0 - wall_occlusion(sz, R);
            min_px = fmin(min_px, dist);
            n++;
        }
    double truth = n ? sum_truth / n : 0.0;
    printf("floor with its wall 110+ px away on screen (nearest %.0f px): "
           "%d px; truth mean AO %.4f\n",
           min_px, n, truth);
    assert_true(n > 1000);
    const char *specs[] = {"gtao:slices=4,steps=8", "gtao", "hbao",
                           "hbao:dirs=8,steps=6"};
    for (int k = 0; k < 4; k++) {
        float *ao = th_run(&s, &v, specs[k]),
              *ao_open = th_run(&open, &vo, specs[k]);
        double mean = th_mean(ao, far, (size_t)W * H);
        double mean_open = th_mean(ao_open, far, (size_t)W * H);
        printf("  %-24s mean AO %.4f, floor alone %.4f\n", specs[k], mean,
               mean_open);
        assert_true(mean_open > 0.97);
        /* hbao weighs a sample at r by 1 - r^2/R^2 and starts its horizon
           30 degrees above the tangent: far walls count little, but with
           the cap they counted nothing (the same samples as the floor
           alone, to the bit). */
        bool gtao = strncmp(specs[k], "gtao", 4) == 0;
        assert_true(mean_open - mean > (gtao ? 0.05 : 0.01));
        if (gtao)
            assert_true(mean > truth - 0.02);
        free(ao);
        free(ao_open);
    }
    free(far);
    free(depth);
    pipe_view_destroy(&v);
    pipe_view_destroy(&vo);
    scene_free(&s);
    scene_free(&open);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_inside_sphere_large_radius),
        cmocka_unit_test(test_radius_cap_is_gone),
    };
    th_test_filter_from_env();
    return cmocka_run_group_tests(tests, NULL, th_group_teardown);
}
