/* vcurv.h - per-vertex principal curvatures of an indexed triangle mesh.
 *
 * WHAT IT DOES
 *   The paper's own precomputed path (docs/DESIGN.md section 3, "per vertex"):
 *   Rusinkiewicz 2004, "Estimating Curvatures and Their Derivatives on
 *   Triangle Meshes". Per face, the shape operator is fitted by least
 *   squares to the three edges' differences of the given vertex normals;
 *   each face's tensor is rotated into every corner's vertex frame and
 *   accumulated with Meyer et al. 2003 mixed (Voronoi / obtuse) areas; the
 *   per-vertex tensor is eigen-decomposed into k1 >= k2. Optionally the
 *   tensors are smoothed over a radius first (see vcurv_desc).
 *   By default the estimate runs on the mesh welded by position (vertices
 *   within 1e-5 of the bounding-box diagonal become one), so that a
 *   flat-shaded mesh, whose faces share no vertex, shows its creases as
 *   curvature; every split copy gets its welded vertex's curvature.
 *   Sign per docs/DESIGN.md section 1: concave as seen along the vertex normal
 *   > 0, convex < 0 (outside of a sphere with outward normals: -1/rho).
 *   Units: 1 / (units of the positions).
 *
 * WHAT IT DOES NOT
 *   It does not compute normals (it uses the per-vertex normals given; only
 *   a zero or non-finite normal is replaced by the area-weighted face
 *   normal), principal directions, or curvature derivatives, and it does no
 *   special boundary treatment (a boundary vertex is estimated from the
 *   faces it has). It never returns NaN or Inf: degenerate faces are
 *   skipped, vertices that no valid face references get (0, 0).
 *
 * COST
 *   Memory: about 40 bytes per face + 64 per vertex while it runs; with
 *   smoothing another 8 per corner and 4 per vertex per thread; welding
 *   (serial, a hash grid) another ~60 bytes per vertex and a copy of the
 *   indices when something merges, and ~0.3 us per vertex. Time on the
 *   full Stanford dragon (871k triangles), 2 cores: ~0.11 s unsmoothed.
 *   Smoothing costs one walk per vertex over the vertices of its disc, so
 *   its work grows with the square of the radius in mesh edges (every
 *   vertex times every other once the disc covers the mesh): before the
 *   pass runs, the walks of 256 targets estimate the total, and a radius
 *   whose estimate exceeds VCURV_MAX_SMOOTH_VISITS is refused with the
 *   estimate in the message (vcurv_smooth_work gives the estimate alone).
 *   Deterministic: the result does not depend on the thread count.
 *
 * HOW TO USE
 *     vcurv_mesh m = {positions, normals, indices, vertex_count, index_count};
 *     vcurv_desc d = {0};            // no smoothing, all cores, welded
 *     float *k = malloc(2 * sizeof(float) * vertex_count);
 *     char err[256];
 *     if (!vcurv_compute(&m, &d, k, NULL, err, sizeof err)) puts(err);
 *     // k[2*i] = k1 (larger), k[2*i+1] = k2 of vertex i
 *     d = (vcurv_desc){.no_weld = true};  // curvature on the split vertices
 *     vcurv_compute(&m, &d, k, NULL, err, sizeof err);
 */
#ifndef VCURV_H
#define VCURV_H

#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

typedef struct vcurv_mesh {
    const float *positions; /* 3 floats per vertex */
    const float *normals; /* 3 floats per vertex, unit (renormalised anyway) */
    const uint32_t *indices; /* 3 per triangle, each < vertex_count */
    uint32_t vertex_count;
    uint32_t index_count; /* multiple of 3 */
} vcurv_mesh;

/* The most vertex visits the smoothing pass may take (a visit: one source
 * tensor rotated into a target's frame, weighted and added, its neighbours
 * scanned; ~5e7 per second on 2 cores, measured on the dragons: the full
 * one smoothed over R / 4 makes ~3.3e8 in 6.3 s, docs/DESIGN.md section 3).
 * So about 20 s: 3x what the largest default smoothing the bench runs needs
 * (that full dragon), 50x the 203k-triangle dragon's (~2e7), and far below
 * the 4.7e9 visits (15 min on a busy machine) of smooth=4 on that dragon or
 * the hours of a radius that covers a large mesh. */
#define VCURV_MAX_SMOOTH_VISITS 1e9

/* All zero (or desc NULL) = the defaults: no smoothing, all cores, welded
 * with the default tolerance. Initialise it with designated initialisers
 * ({.smooth_radius = r}); fields may be added. */
typedef struct vcurv_desc {
    /* 0 = no smoothing. Otherwise each vertex's tensor is replaced by the
     * Gaussian-weighted (sigma = smooth_radius / 2) and area-weighted mean
     * of the tensors of the vertices within Euclidean distance
     * smooth_radius that a walk over edges reaches without leaving that
     * ball (an approximate geodesic disc), each rotated into the target
     * vertex's frame first. World units. */
    float smooth_radius;
    int threads; /* 0 = all online cores */
    /* false (the default): estimate on the mesh welded by position; a
     * welded vertex's normal is the mean of its copies' normals where they
     * agree (a texture seam), else the area-weighted mean of its faces'
     * normals (a crease). true: on the vertices as given, where a vertex
     * split per face sees only its own face and gets (0, 0). */
    bool no_weld;
    /* Weld distance in world units; 0 = 1e-5 of the bounding-box diagonal
     * of the referenced vertices. Ignored when no_weld. */
    float weld_tolerance;
    /* The smoothing pass's bound in vertex visits; 0 =
     * VCURV_MAX_SMOOTH_VISITS. A larger estimate is refused. */
    double max_smooth_visits;
} vcurv_desc;

typedef struct vcurv_stats {
    double seconds; /* wall time of vcurv_compute */
    uint32_t
        degenerate_faces; /* repeated index, zero area, non-finite: skipped */
    uint32_t isolated_vertices; /* no valid face: output (0, 0) */
    uint32_t boundary_vertices; /* on an edge that only one valid face uses
                                   (counted on the welded mesh) */
    uint32_t welded_vertices;   /* merged into another vertex (0: none) */
    /* Smoothing: the pass's vertex visits as estimated before it ran (0
     * without smoothing); over the bound, a lower bound above it. */
    double smooth_visits;
    double smooth_visits_bound;  /* the bound it was checked against */
    uint32_t estimated_vertices; /* the vertices it ran on (welded) */
    bool over_bound;             /* refused: the estimate exceeded the bound */
} vcurv_stats;

/* Writes 2 floats per vertex (k1 >= k2) to k1k2_out. desc and stats may be
 * NULL. Returns false (and a message in err, if err is not NULL) on invalid
 * arguments (NULL arrays, index_count not a multiple of 3, an index out of
 * range, negative or non-finite smooth_radius, weld_tolerance or
 * max_smooth_visits), with k1k2_out untouched; when the smoothing's
 * estimated work exceeds its bound, with k1k2_out untouched and
 * stats->over_bound set (stats is written then too); or when out of memory,
 * with k1k2_out possibly partly written. */
bool vcurv_compute(const vcurv_mesh *m, const vcurv_desc *d, float *k1k2_out,
                   vcurv_stats *stats, char *err, size_t errlen);

/* The smoothing pass's work alone, as vcurv_compute would estimate it with
 * the same mesh and desc (weld, adjacency, the sampled walks; a small part
 * of the unsmoothed cost): stats->smooth_visits, smooth_visits_bound,
 * estimated_vertices and over_bound. It fails only where vcurv_compute would
 * for bad arguments or memory. */
bool vcurv_smooth_work(const vcurv_mesh *m, const vcurv_desc *d,
                       vcurv_stats *stats, char *err, size_t errlen);

#ifdef __cplusplus
}
#endif

#endif
