/* vcurv_meshes.h - what the per-vertex curvature tests (test_vcurv.c,
 * test_vcurv_smooth.c, test_vcurv_weld.c) share: meshes grown in place, the
 * closed-form shapes they are checked on (a torus, UV spheres, a flat grid)
 * with exact normals, vcurv_compute run so that an error fails the test,
 * and the error measures against the closed forms (docs/DESIGN.md sections
 * 1 and 3). Allocation failures fail the test. */
#ifndef CURVAO_TEST_VCURV_MESHES_H
#define CURVAO_TEST_VCURV_MESHES_H

#include "vcurv.h"

#include <stdbool.h>
#include <stdint.h>

typedef struct th_mesh {
    float *positions;
    float *normals;
    uint32_t *indices;
    uint32_t vertex_count, index_count;
    uint32_t vertex_cap, index_cap;
} th_mesh;

/* Appends a vertex (position, normal) and returns its index. */
uint32_t th_mesh_vertex(th_mesh *t, double x, double y, double z, double nx,
                        double ny, double nz);
void th_mesh_triangle(th_mesh *t, uint32_t a, uint32_t b, uint32_t c);
/* Frees the arrays and zeroes t. */
void th_mesh_free(th_mesh *t);
/* The vcurv view of t (no copy). */
vcurv_mesh th_mesh_view(const th_mesh *t);

/* Runs vcurv_compute, asserting success; returns a malloc'ed k1k2 array.
 * no_weld false = the default (welded). */
float *th_curvatures_weld(const th_mesh *t, float smooth_radius, int threads,
                          bool no_weld, vcurv_stats *st);
/* The same, welded. */
float *th_curvatures(const th_mesh *t, float smooth_radius, int threads,
                     vcurv_stats *st);
/* Every k1, k2 finite and k1 >= k2. */
void th_assert_finite_ordered(const float *k, uint32_t n);

/* Torus about z, (u, v) grid, exact outward normals, outward winding. */
th_mesh th_torus_mesh(double major, double minor, uint32_t nu, uint32_t nv);
/* UV sphere of radius rho, centred at the origin, shared seam, one vertex
 * per pole; normals p / rho times normal_sign; outward winding unless
 * flip_winding. When hemisphere, only z >= 0 (open rim at z = 0). */
th_mesh th_sphere_mesh(double rho, uint32_t nu, uint32_t nv, double normal_sign,
                       bool flip_winding, bool hemisphere);
/* Flat n x n grid patch in z = 0, spacing h, normals +z. */
th_mesh th_plane_mesh(uint32_t n, double h);

/* RMS over vertices of (k - expected) for both curvatures, over |expected|. */
double th_rms_relative(const float *k, uint32_t n, double expected);

typedef struct th_torus_errors {
    double h, k; /* RMS error / RMS analytic, mean and Gaussian curvature */
} th_torus_errors;

/* k of a th_torus_mesh(major, minor, ...) against k_minor = -1/minor,
 * k_parallel = -cos v / (major + minor cos v). */
th_torus_errors th_torus_error(const th_mesh *t, const float *k, double major,
                               double minor);

#endif
