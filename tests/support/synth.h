/* synth.h - what the oracle's tests (test_math_models.c,
 * test_math_estimator.c) share: closed forms of the occlusion models, and
 * G-buffers of analytic shapes ray-cast in double (no GL) with their exact
 * principal curvatures. Ground truth that never comes from the code under
 * test. Allocation failures fail the test. */
#ifndef CURVAO_TEST_SYNTH_H
#define CURVAO_TEST_SYNTH_H

#include "curvao_math.h"

#include <stdint.h>

#define TH_PI 3.14159265358979323846

/* ---- closed forms ---------------------------------------------------- */

/* (1/2pi) int f(s * kappa(phi)) dphi, Euler kappa(phi) = k1 cos^2 + k2 sin^2,
   by the midpoint rule in double. power 1: cap, 2: ball. */
double th_brute_slice_average(double k1, double k2, double s, int power);
/* The paper's eq. (2) and (5) evaluated literally in double, r = 1/kappa,
   a = T_h, inside eq. (2)'s domain (0 < kappa T_h <= 2), before any clamp. */
double th_paper_literal(double kappa, double t_h);

/* ---- synthetic G-buffers --------------------------------------------- */

typedef enum th_shape_kind {
    TH_SPHERE_OUT,
    TH_SPHERE_IN,
    TH_PLANE,
    TH_CYLINDER,
    TH_TORUS,
    TH_SPHERE_ON_PLANE
} th_shape_kind;

typedef struct th_shape {
    th_shape_kind kind;
    double c[3];        /* centre / point on the plane or axis */
    double u[3];        /* plane normal / cylinder or torus axis (unit) */
    double r_big, r;    /* torus major; sphere/cylinder/torus minor radius */
    double plane_depth; /* TH_SPHERE_ON_PLANE: far plane at z = -depth */
} th_shape;

/* A view-space G-buffer of one shape, top row first as the oracle reads
 * it, with the analytic curvatures and object ids per pixel; view points
 * into the arrays. */
typedef struct th_gbuf {
    int w, h;
    float *depth, *normal; /* normal: 3 floats per pixel */
    double *k1, *k2;       /* analytic */
    int *id;               /* 0 background */
    float proj[4];
    cao_gbuffer_view view;
} th_gbuf;

/* Perspective, vertical field of view 60 degrees, optional off-centre shift. */
th_gbuf th_gbuf_render(const th_shape *s, int w, int h, float shift_x,
                       float shift_y);
void th_gbuf_free(th_gbuf *g);
/* Scales a double 3-vector to unit length. */
void th_normalize3(double *a);

/* Deterministic uniform [0,1) (xorshift64*) advancing *state, so failures
 * reproduce. */
double th_rng_uniform(uint64_t *state);

#endif
