/* vcurv_internal.h - what the files of vcurv share (see vcurv.c for the
 * passes): tuning constants, the per-face and per-vertex records, the job
 * and its workers, the frame and tensor helpers (inline: they sit in the
 * inner loops of three files), and each pass's range function. */
#ifndef VCURV_INTERNAL_H
#define VCURV_INTERNAL_H

#include "vcurv.h"

#include <math.h>
#include <stdatomic.h>
#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>

/* A face whose height is below this fraction of its longest edge is
 * skipped: float positions carry ~1e-7 relative rounding, so the normal
 * differences across a thinner sliver say nothing about its shape. */
#define VCURV_MIN_RELATIVE_HEIGHT 1e-5
/* Normals shorter than this (squared) are treated as missing. */
#define VCURV_MIN_NORMAL_LEN2 1e-12f
/* Below this cosine between the two normals, "rotate one frame onto the
 * other" is replaced by the reflection u, v -> -u, -v: the rotation axis is
 * undefined and 1 / (1 + cos) would amplify rounding beyond use. */
#define VCURV_ANTIPARALLEL_COS -0.9999f
/* Work items handed to a thread at a time: large enough that the atomic
 * counter is touched rarely, small enough to balance uneven vertices. */
#define VCURV_CHUNK 4096u
/* Below this many faces per extra thread, starting it costs more than it
 * saves. */
#define VCURV_MIN_FACES_PER_THREAD 20000u
/* Targets whose smoothing walks are sampled to estimate the pass's work:
 * a relative standard error of a few percent on scanned meshes, for a cost
 * of at most this many walks (a few ms on the dragon at smooth=4). */
#define VCURV_SMOOTH_SAMPLES 256u
/* A cap on desc.threads: more would only cost memory (a worker record each). */
#define VCURV_MAX_THREADS 256
/* A vertex's neighbour list is sorted by insertion up to this length,
 * by qsort above it. */
#define VCURV_INSERTION_SORT_MAX 48u
/* Default weld tolerance, relative to the bounding-box diagonal: far above
 * float rounding of positions (~1e-7), far below any modelled feature. */
#define VCURV_WELD_RELATIVE 1e-5
/* Split copies of a vertex whose unit normals all lie within this cosine
 * of the first copy's (a texture seam, not a crease) keep their given
 * normals' mean; otherwise the welded normal is the faces'. */
#define VCURV_WELD_SAME_NORMAL_COS 0.9999f

/* Per face: normal (oriented like its vertex normals; all zero when the
 * face is skipped), S = [[s0 s1][s1 s2]] in tangent_frame(n), mixed area per
 * corner. The frame is recomputed from n when needed: cheaper than the memory.
 */
typedef struct face_rec {
    float n[3];
    float s[3];
    float w[3];
} face_rec;

/* Per vertex: the normal n and frame (u, v) = tangent_frame(n) that s is
 * expressed in, its total mixed area (0 = isolated), and a copy of its
 * position, so that the smoothing walk finds all it reads about a vertex
 * in one 64-byte record. */
typedef struct vert_rec {
    float n[3];
    float u[3];
    float v[3];
    float s[3];
    float area;
    float p[3];
} vert_rec;

typedef struct worker worker;

typedef struct job {
    const vcurv_mesh *m;
    const uint32_t *corner_offsets; /* vertex_count + 1 */
    const uint32_t *corners;        /* 3 * face + corner, grouped by vertex */
    face_rec *faces;
    vert_rec *verts;
    /* Smoothing only: the distinct neighbours of v over valid faces, at
     * neighbours[2 * corner_offsets[v]] (room for two per corner), their
     * number in neighbour_counts[v]. */
    uint32_t *neighbours;
    uint32_t *neighbour_counts;
    float *k1k2;
    float smooth_radius;
    void (*range_fn)(const struct job *, struct worker *, uint32_t, uint32_t);
    uint32_t item_count;
    atomic_uint next_item;
} job;

struct worker {
    job *j;
    uint32_t degenerate_faces;
    uint32_t isolated_vertices;
    uint32_t boundary_vertices;
    uint32_t *scratch; /* neighbour lists (pass 3), BFS queue (pass 4) */
    size_t scratch_cap;
    uint32_t *stamp; /* pass 4: last target that visited each vertex, + 1 */
    bool out_of_memory;
};

static inline float dot3f(const float a[3], const float b[3])
{
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

static inline double dot3d(const double a[3], const double b[3])
{
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

static inline void cross3d(const double a[3], const double b[3], double out[3])
{
    out[0] = a[1] * b[2] - a[2] * b[1];
    out[1] = a[2] * b[0] - a[0] * b[2];
    out[2] = a[0] * b[1] - a[1] * b[0];
}

/* Orthonormal u, v with u x v = n, continuous except across n.z = 0's sign
 * change (Duff et al. 2017, "Building an Orthonormal Basis, Revisited"). */
static inline void tangent_frame(const float n[3], float u[3], float v[3])
{
    float sign = copysignf(1.0f, n[2]);
    float a = -1.0f / (sign + n[2]);
    float b = n[0] * n[1] * a;
    u[0] = 1.0f + sign * n[0] * n[0] * a;
    u[1] = sign * b;
    u[2] = -sign * n[0];
    v[0] = b;
    v[1] = sign + n[1] * n[1] * a;
    v[2] = -n[1];
}

/* Unit copy of the normal, or false when it is missing or not finite. */
static inline bool unit_normal(const float *src, float out[3])
{
    float len2 = src[0] * src[0] + src[1] * src[1] + src[2] * src[2];
    if (!(len2 >= VCURV_MIN_NORMAL_LEN2) || !isfinite(len2))
        return false;
    float inv = 1.0f / sqrtf(len2);
    out[0] = src[0] * inv;
    out[1] = src[1] * inv;
    out[2] = src[2] * inv;
    return true;
}

/* Rusinkiewicz's rotate_coord_sys: the frame (u, v) of normal n rotated
 * about n x target until its normal is target. */
static inline void rotate_frame(const float u[3], const float v[3],
                                const float n[3], const float target[3],
                                float ru[3], float rv[3])
{
    float c = dot3f(n, target);
    if (c <= VCURV_ANTIPARALLEL_COS) {
        for (int i = 0; i < 3; i++) {
            ru[i] = -u[i];
            rv[i] = -v[i];
        }
        return;
    }
    float perp[3], dperp[3];
    float inv = 1.0f / (1.0f + c);
    for (int i = 0; i < 3; i++) {
        perp[i] = target[i] - c * n[i];
        dperp[i] = (n[i] + target[i]) * inv;
    }
    float du = dot3f(u, perp), dv = dot3f(v, perp);
    for (int i = 0; i < 3; i++) {
        ru[i] = u[i] - dperp[i] * du;
        rv[i] = v[i] - dperp[i] * dv;
    }
}

/* Tensor s given in the frame (fu, fv) of normal from_n re-expressed in
 * the frame (tu, tv) of normal to_n (Rusinkiewicz's proj_curv): the target
 * frame is rotated into the source plane and s is evaluated on its axes. */
static inline void reexpress_tensor(const float from_n[3], const float fu[3],
                                    const float fv[3], const float s[3],
                                    const float to_n[3], const float tu[3],
                                    const float tv[3], float out[3])
{
    float ru[3], rv[3];
    rotate_frame(tu, tv, to_n, from_n, ru, rv);
    float u1 = dot3f(ru, fu), v1 = dot3f(ru, fv);
    float u2 = dot3f(rv, fu), v2 = dot3f(rv, fv);
    out[0] = s[0] * u1 * u1 + s[1] * 2.0f * u1 * v1 + s[2] * v1 * v1;
    out[1] = s[0] * u1 * u2 + s[1] * (u1 * v2 + u2 * v1) + s[2] * v1 * v2;
    out[2] = s[0] * u2 * u2 + s[1] * 2.0f * u2 * v2 + s[2] * v2 * v2;
}

static inline float dist2(const float a[3], const float b[3])
{
    float d[3] = {a[0] - b[0], a[1] - b[1], a[2] - b[2]};
    return dot3f(d, d);
}

static inline bool face_is_valid(const face_rec *f)
{
    return f->w[0] + f->w[1] + f->w[2] > 0.0f;
}

typedef void (*vcurv_range_fn)(const job *, worker *, uint32_t, uint32_t);

/* vcurv_face.c, pass 2: one face record per face. */
void vcurv_face_range(const job *j, worker *w, uint32_t begin, uint32_t end);
/* vcurv_gather.c, pass 3: vertex tensors; without smoothing, pass 4 is
 * vcurv_eigen_range. */
void vcurv_gather_range(const job *j, worker *w, uint32_t begin, uint32_t end);
void vcurv_eigen_range(const job *j, worker *w, uint32_t begin, uint32_t end);
void vcurv_write_eigenvalues(const float s[3], float *k1k2);
/* Grows w->scratch to n entries; false (and w->out_of_memory) on failure. */
bool vcurv_reserve_scratch(worker *w, size_t n);
/* vcurv_smooth.c, pass 4 with smoothing. */
void vcurv_smooth_range(const job *j, worker *w, uint32_t begin, uint32_t end);
/* The vertices pass 4's walks take off their queues in all, estimated from
 * the walks of VCURV_SMOOTH_SAMPLES targets spread over the vertices (all of
 * them on a smaller mesh: then it is exact), after pass 3 on one worker
 * (its stamps are left zero). Stops sampling once the estimate is sure to
 * exceed bound (then it is a lower bound above it). -1 when out of memory. */
double vcurv_estimate_smooth_visits(const job *j, worker *w, double bound);
/* vcurv_weld.c: the mesh welded by position (see vcurv_weld). */
typedef struct vcurv_welded {
    float *positions;  /* 3 per welded vertex: the representative's */
    float *normals;    /* 3 per welded vertex (see vcurv_weld) */
    uint32_t *indices; /* the mesh's index_count, remapped */
    uint32_t *map;     /* the mesh's vertex_count: vertex -> welded vertex */
    uint32_t vertex_count;
} vcurv_welded;

/* Merges referenced vertices with finite positions that lie within
 * tolerance of an earlier kept vertex (0: VCURV_WELD_RELATIVE of the
 * referenced vertices' bounding-box diagonal). When none merge, *out is all
 * zero but vertex_count = m->vertex_count: use the mesh as it is. Indices
 * must be in range. False when out of memory. */
bool vcurv_weld(const vcurv_mesh *m, float tolerance, vcurv_welded *out);
void vcurv_welded_free(vcurv_welded *w);

#endif
