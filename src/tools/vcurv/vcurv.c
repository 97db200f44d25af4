/* vcurv.c - per-vertex principal curvatures (Rusinkiewicz 2004), threaded.
 *
 * WHAT IT DOES
 *   Four passes, the last three over all cores with pthreads; work is
 *   handed out in chunks from one atomic counter, and every pass writes only
 *   to its own elements, so no accumulation needs atomics or locks:
 *     1. vertex -> corner adjacency (CSR), built once, serially, while the
 *        indices are validated;
 *     2. per face (parallel): shape operator S in a frame of the face normal,
 *        least-squares fit of S e_i = -(n_j - n_k) over the three edges
 *        (Rusinkiewicz 2004, section 3; the minus sign gives docs/DESIGN.md's
 *        convention, concave > 0), and the Meyer et al. 2003 mixed area of
 *        each corner (Voronoi area, or A/2 and A/4 at an obtuse triangle);
 *     3. per vertex (parallel, a gather over the CSR): each incident face's
 *        S rotated into the vertex frame (rotate the face frame about
 *        n_f x n_v until the normals agree, then re-express; section 4.1)
 *        and averaged with the corner areas as weights; when smoothing,
 *        each vertex's distinct neighbours are kept for pass 4;
 *     4. per vertex (parallel): optional Gaussian smoothing over an
 *        approximate geodesic disc (a walk over edges that stays within the
 *        Euclidean ball of the radius; weight exp(-d^2 / (2 sigma^2)) with
 *        sigma = radius / 2, cut at the radius), each tensor rotated into
 *        the target frame; then
 *        the 2x2 eigenvalues, k1 >= k2.
 *   Departures, all for robustness on meshes the paper did not meet:
 *     - each face normal is flipped to agree with its vertex normals, so a
 *       mesh with inward normals and outward winding rotates tensors by small
 *       angles, not by nearly 180 degrees (the face frame is only a basis of
 *       the face plane; the sign of S comes from the given normals);
 *     - smoothing skips source vertices whose normal faces away from the
 *       target's (across such a fold the rotation between frames means
 *       nothing) and weights each source by its mixed area as well, so that
 *       dense regions do not dominate.
 *
 * WHAT IT DOES NOT
 *   No curvature derivatives or principal directions, no normal estimation
 *   (the given normals are used; zero or non-finite ones are replaced by the
 *   area-weighted face normal), no boundary correction.
 */
#define _POSIX_C_SOURCE 200809L

#include "vcurv.h"
#include "util.h"

#include <math.h>
#include <pthread.h>
#include <stdatomic.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>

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
#define VCURV_MAX_THREADS 256
/* A vertex's neighbour list is sorted by insertion up to this length,
 * by qsort above it. */
#define VCURV_INSERTION_SORT_MAX 48u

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
    void (*range_fn)(const struct job *, worker *, uint32_t, uint32_t);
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

static float dot3f(const float a[3], const float b[3])
{
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

static double dot3d(const double a[3], const double b[3])
{
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

static void cross3d(const double a[3], const double b[3], double out[3])
{
    out[0] = a[1] * b[2] - a[2] * b[1];
    out[1] = a[2] * b[0] - a[0] * b[2];
    out[2] = a[0] * b[1] - a[1] * b[0];
}

/* Orthonormal u, v with u x v = n, continuous except across n.z = 0's sign
 * change (Duff et al. 2017, "Building an Orthonormal Basis, Revisited"). */
static void tangent_frame(const float n[3], float u[3], float v[3])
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
static bool unit_normal(const float *src, float out[3])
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
static void rotate_frame(const float u[3], const float v[3], const float n[3],
                         const float target[3], float ru[3], float rv[3])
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
static void reexpress_tensor(const float from_n[3], const float fu[3],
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

/* ---- pass 1: adjacency ------------------------------------------------- */

/* CSR of corners (3 * face + corner) by vertex. Returns false on an index
 * out of range, reporting the first one. */
static bool build_corner_adjacency(const vcurv_mesh *m, uint32_t *offsets,
                                   uint32_t *corners, char *err, size_t errlen)
{
    memset(offsets, 0, sizeof(uint32_t) * ((size_t)m->vertex_count + 1));
    for (uint32_t i = 0; i < m->index_count; i++) {
        uint32_t v = m->indices[i];
        if (v >= m->vertex_count) {
            util_set_error(err, errlen,
                           "vcurv: index %u at position %u is out of range "
                           "(vertex_count %u)",
                           v, i, m->vertex_count);
            return false;
        }
        offsets[v + 1]++;
    }
    for (uint32_t v = 0; v < m->vertex_count; v++)
        offsets[v + 1] += offsets[v];
    /* offsets[v] serves as v's write cursor, ending at v + 1's start... */
    for (uint32_t i = 0; i < m->index_count; i++)
        corners[offsets[m->indices[i]]++] = i;
    /* ...so shifting by one restores the starts. */
    for (uint32_t v = m->vertex_count; v > 0; v--)
        offsets[v] = offsets[v - 1];
    offsets[0] = 0;
    return true;
}

/* ---- pass 2: per face -------------------------------------------------- */

/* Meyer et al. 2003, figure 4: Voronoi area of each corner of a
 * non-obtuse triangle, else A/2 at the obtuse corner and A/4 at the others.
 * e[i] is the edge opposite corner i, area the triangle's area. */
static void mixed_corner_areas(const double e[3][3], double area, float w[3])
{
    double l2[3] = {dot3d(e[0], e[0]), dot3d(e[1], e[1]), dot3d(e[2], e[2])};
    for (int i = 0; i < 3; i++) {
        int j = (i + 1) % 3, k = (i + 2) % 3;
        if (l2[i] > l2[j] + l2[k]) {
            w[i] = (float)(0.5 * area);
            w[j] = w[k] = (float)(0.25 * area);
            return;
        }
    }
    /* cot of the angle at corner i: the edges leaving it are -e[j], e[k]
     * (or e[j], -e[k]), so cot = -(e[j] . e[k]) / (2 A). */
    double cot[3];
    for (int i = 0; i < 3; i++)
        cot[i] = -dot3d(e[(i + 1) % 3], e[(i + 2) % 3]) / (2.0 * area);
    for (int i = 0; i < 3; i++) {
        int j = (i + 1) % 3, k = (i + 2) % 3;
        /* edge i-j is e[k], seen from corner k; edge i-k is e[j], from j */
        w[i] = (float)((l2[k] * cot[k] + l2[j] * cot[j]) / 8.0);
    }
}

/* Least squares of S (x_i, y_i) = (a_i, b_i) over the three edges for the
 * symmetric S = [[s0 s1][s1 s2]]: the 3x3 normal equations, by Cramer.
 * False when the system is singular (which a face that passed the height
 * test never is, but rounding is not proven away). */
static bool fit_shape_operator(const double x[3], const double y[3],
                               const double a[3], const double b[3], float s[3])
{
    double xx = 0, xy = 0, yy = 0, r0 = 0, r1 = 0, r2 = 0;
    for (int i = 0; i < 3; i++) {
        xx += x[i] * x[i];
        xy += x[i] * y[i];
        yy += y[i] * y[i];
        r0 += a[i] * x[i];
        r1 += a[i] * y[i] + b[i] * x[i];
        r2 += b[i] * y[i];
    }
    /* M = [[xx, xy, 0], [xy, xx + yy, xy], [0, xy, yy]] */
    double m11 = xx + yy;
    double det = xx * (m11 * yy - xy * xy) - xy * xy * yy;
    double scale = m11 * m11 * m11;
    if (!(det > 1e-12 * scale))
        return false;
    double s0 = (r0 * (m11 * yy - xy * xy) - xy * (r1 * yy - xy * r2)) / det;
    double s1 = (xx * (r1 * yy - xy * r2) - r0 * xy * yy) / det;
    double s2 = (xx * (m11 * r2 - xy * r1) - xy * xy * r2 + r0 * xy * xy) / det;
    s[0] = (float)s0;
    s[1] = (float)s1;
    s[2] = (float)s2;
    return isfinite(s[0]) && isfinite(s[1]) && isfinite(s[2]);
}

/* Fills one face record; false (record zeroed) for a face to skip. */
static bool process_face(const vcurv_mesh *m, uint32_t f, face_rec *out)
{
    memset(out, 0, sizeof *out);
    const uint32_t *idx = m->indices + 3 * (size_t)f;
    if (idx[0] == idx[1] || idx[1] == idx[2] || idx[2] == idx[0])
        return false;
    double p[3][3];
    for (int c = 0; c < 3; c++)
        for (int i = 0; i < 3; i++)
            p[c][i] = (double)m->positions[3 * (size_t)idx[c] + (size_t)i];
    double e[3][3]; /* e[c] is the edge opposite corner c */
    for (int i = 0; i < 3; i++) {
        e[0][i] = p[2][i] - p[1][i];
        e[1][i] = p[0][i] - p[2][i];
        e[2][i] = p[1][i] - p[0][i];
    }
    double cr[3];
    cross3d(e[1], e[2], cr); /* = (p1 - p0) x (p2 - p0) */
    double twice_area = sqrt(dot3d(cr, cr));
    double lmax2 =
        fmax(dot3d(e[0], e[0]), fmax(dot3d(e[1], e[1]), dot3d(e[2], e[2])));
    if (!isfinite(twice_area) || !isfinite(lmax2) ||
        !(twice_area > VCURV_MIN_RELATIVE_HEIGHT * lmax2))
        return false;

    float nf[3] = {(float)(cr[0] / twice_area), (float)(cr[1] / twice_area),
                   (float)(cr[2] / twice_area)};
    float nc[3][3]; /* corner normals; the face normal stands in for a missing
                       one */
    float nsum[3] = {0, 0, 0};
    for (int c = 0; c < 3; c++) {
        if (!unit_normal(m->normals + 3 * (size_t)idx[c], nc[c]))
            memcpy(nc[c], nf, sizeof nf);
        for (int i = 0; i < 3; i++)
            nsum[i] += nc[c][i];
    }
    if (dot3f(nf, nsum) < 0.0f)
        for (int i = 0; i < 3; i++)
            nf[i] = -nf[i];

    float uf[3], vf[3];
    tangent_frame(nf, uf, vf);
    double x[3], y[3], a[3], b[3];
    for (int c = 0; c < 3; c++) {
        int j = (c + 1) % 3, k = (c + 2) % 3; /* e[c] runs from corner j to k */
        double dn[3];
        for (int i = 0; i < 3; i++)
            dn[i] = (double)nc[k][i] - (double)nc[j][i];
        double ud[3] = {uf[0], uf[1], uf[2]}, vd[3] = {vf[0], vf[1], vf[2]};
        x[c] = dot3d(e[c], ud);
        y[c] = dot3d(e[c], vd);
        a[c] = -dot3d(dn, ud);
        b[c] = -dot3d(dn, vd);
    }
    float s[3];
    if (!fit_shape_operator(x, y, a, b, s))
        return false;
    memcpy(out->n, nf, sizeof nf);
    memcpy(out->s, s, sizeof s);
    mixed_corner_areas((const double(*)[3])e, 0.5 * twice_area, out->w);
    return true;
}

static bool face_is_valid(const face_rec *f)
{
    return f->w[0] + f->w[1] + f->w[2] > 0.0f;
}

static void face_range(const job *j, worker *w, uint32_t begin, uint32_t end)
{
    for (uint32_t f = begin; f < end; f++)
        if (!process_face(j->m, f, &j->faces[f]))
            w->degenerate_faces++;
}

/* ---- pass 3: per vertex gather ---------------------------------------- */

static bool reserve_scratch(worker *w, size_t n)
{
    if (n <= w->scratch_cap)
        return true;
    size_t cap = w->scratch_cap ? w->scratch_cap : 64;
    while (cap < n)
        cap *= 2;
    uint32_t *p = realloc(w->scratch, cap * sizeof *p);
    if (!p) {
        w->out_of_memory = true;
        return false;
    }
    w->scratch = p;
    w->scratch_cap = cap;
    return true;
}

static int compare_u32(const void *a, const void *b)
{
    uint32_t x = *(const uint32_t *)a, y = *(const uint32_t *)b;
    return (x > y) - (x < y);
}

static void sort_u32(uint32_t *v, size_t n)
{
    if (n > VCURV_INSERTION_SORT_MAX) {
        qsort(v, n, sizeof *v, compare_u32);
        return;
    }
    for (size_t i = 1; i < n; i++) {
        uint32_t x = v[i];
        size_t k = i;
        for (; k > 0 && v[k - 1] > x; k--)
            v[k] = v[k - 1];
        v[k] = x;
    }
}

/* A vertex is on the boundary when some edge to a neighbour belongs to
 * only one valid face: that neighbour then appears once in the list of
 * the other two corners of all its valid faces. */
static bool list_has_single(uint32_t *list, size_t n)
{
    sort_u32(list, n);
    for (size_t i = 0; i < n;) {
        size_t k = i + 1;
        while (k < n && list[k] == list[i])
            k++;
        if (k - i == 1)
            return true;
        i = k;
    }
    return false;
}

/* list is sorted (by list_has_single). */
static void store_distinct_neighbours(const job *j, uint32_t v,
                                      const uint32_t *list, size_t n)
{
    uint32_t *dst = j->neighbours + 2 * (size_t)j->corner_offsets[v];
    uint32_t count = 0;
    for (size_t i = 0; i < n; i++)
        if (i == 0 || list[i] != list[i - 1])
            dst[count++] = list[i];
    j->neighbour_counts[v] = count;
}

static void gather_vertex(const job *j, worker *w, uint32_t v)
{
    const vcurv_mesh *m = j->m;
    vert_rec *out = &j->verts[v];
    uint32_t begin = j->corner_offsets[v], end = j->corner_offsets[v + 1];

    float area = 0.0f, nsum[3] = {0, 0, 0};
    for (uint32_t c = begin; c < end; c++) {
        const face_rec *f = &j->faces[j->corners[c] / 3];
        float wc = f->w[j->corners[c] % 3];
        area += wc;
        for (int i = 0; i < 3; i++)
            nsum[i] += wc * f->n[i];
    }
    float n[3];
    if (!unit_normal(m->normals + 3 * (size_t)v, n) && !unit_normal(nsum, n)) {
        n[0] = n[1] = 0.0f;
        n[2] = 1.0f;
    }
    float tu[3], tv[3];
    tangent_frame(n, tu, tv);
    memcpy(out->n, n, sizeof n);
    memcpy(out->u, tu, sizeof tu);
    memcpy(out->v, tv, sizeof tv);
    memcpy(out->p, m->positions + 3 * (size_t)v, sizeof out->p);
    if (j->neighbour_counts)
        j->neighbour_counts[v] = 0;
    out->s[0] = out->s[1] = out->s[2] = 0.0f;
    out->area = 0.0f;
    if (!(area > 0.0f) || !isfinite(area)) {
        w->isolated_vertices++;
        return;
    }

    float acc[3] = {0, 0, 0};
    size_t nb = 0;
    bool listed = reserve_scratch(w, 2 * (size_t)(end - begin));
    for (uint32_t c = begin; c < end; c++) {
        uint32_t fi = j->corners[c] / 3, corner = j->corners[c] % 3;
        const face_rec *f = &j->faces[fi];
        if (!face_is_valid(f))
            continue;
        float s[3], fu[3], fv[3];
        tangent_frame(f->n, fu, fv);
        reexpress_tensor(f->n, fu, fv, f->s, n, tu, tv, s);
        float wc = f->w[corner];
        for (int i = 0; i < 3; i++)
            acc[i] += wc * s[i];
        if (listed) {
            w->scratch[nb++] = m->indices[3 * (size_t)fi + (corner + 1) % 3];
            w->scratch[nb++] = m->indices[3 * (size_t)fi + (corner + 2) % 3];
        }
    }
    if (listed && list_has_single(w->scratch, nb))
        w->boundary_vertices++;
    if (listed && j->neighbour_counts)
        store_distinct_neighbours(j, v, w->scratch, nb);
    for (int i = 0; i < 3; i++)
        out->s[i] = acc[i] / area;
    out->area = area;
}

static void gather_range(const job *j, worker *w, uint32_t begin, uint32_t end)
{
    for (uint32_t v = begin; v < end; v++)
        gather_vertex(j, w, v);
}

/* ---- pass 4: smoothing and eigenvalues --------------------------------- */

static void write_eigenvalues(const float s[3], float *k1k2)
{
    float mean = 0.5f * (s[0] + s[2]);
    float dev = hypotf(0.5f * (s[0] - s[2]), s[1]);
    float k1 = mean + dev, k2 = mean - dev;
    if (!isfinite(k1) || !isfinite(k2))
        k1 = k2 = 0.0f;
    k1k2[0] = k1;
    k1k2[1] = k2;
}

static void eigen_range(const job *j, worker *w, uint32_t begin, uint32_t end)
{
    (void)w;
    for (uint32_t v = begin; v < end; v++)
        write_eigenvalues(j->verts[v].s, j->k1k2 + 2 * (size_t)v);
}

static float dist2(const float a[3], const float b[3])
{
    float d[3] = {a[0] - b[0], a[1] - b[1], a[2] - b[2]};
    return dot3f(d, d);
}

/* Breadth-first walk from t over edges of valid faces, through vertices
 * within the radius of t; accumulates their rotated tensors. */
static void smooth_vertex(const job *j, worker *w, uint32_t t)
{
    const vert_rec *target = &j->verts[t];
    float *k = j->k1k2 + 2 * (size_t)t;
    if (!(target->area > 0.0f)) {
        k[0] = k[1] = 0.0f;
        return;
    }
    float r2 = j->smooth_radius * j->smooth_radius;
    float sigma = 0.5f * j->smooth_radius;
    float inv_two_sigma2 = 1.0f / (2.0f * sigma * sigma);
    uint32_t mark = t + 1;

    size_t head = 0, tail = 0;
    if (!reserve_scratch(w, 64)) {
        write_eigenvalues(target->s, k);
        return;
    }
    w->scratch[tail++] = t;
    w->stamp[t] = mark;
    float acc[3] = {0, 0, 0}, wsum = 0.0f;
    while (head < tail) {
        uint32_t s = w->scratch[head++];
        const vert_rec *src = &j->verts[s];
        if (dot3f(src->n, target->n) > 0.0f && src->area > 0.0f) {
            float ws =
                src->area * expf(-dist2(src->p, target->p) * inv_two_sigma2);
            float rs[3];
            reexpress_tensor(src->n, src->u, src->v, src->s, target->n,
                             target->u, target->v, rs);
            for (int i = 0; i < 3; i++)
                acc[i] += ws * rs[i];
            wsum += ws;
        }
        const uint32_t *nbrs = j->neighbours + 2 * (size_t)j->corner_offsets[s];
        uint32_t count = j->neighbour_counts[s];
        if (!reserve_scratch(w, tail + count)) {
            write_eigenvalues(target->s, k);
            return;
        }
        for (uint32_t i = 0; i < count; i++) {
            uint32_t nb = nbrs[i];
            if (w->stamp[nb] == mark)
                continue;
            w->stamp[nb] = mark;
            if (dist2(j->verts[nb].p, target->p) <= r2)
                w->scratch[tail++] = nb;
        }
    }
    float s[3] = {acc[0] / wsum, acc[1] / wsum, acc[2] / wsum};
    write_eigenvalues(s, k);
}

static void smooth_range(const job *j, worker *w, uint32_t begin, uint32_t end)
{
    for (uint32_t v = begin; v < end; v++)
        smooth_vertex(j, w, v);
}

/* ---- threads ----------------------------------------------------------- */

static void *worker_main(void *arg)
{
    worker *w = arg;
    job *j = w->j;
    for (;;) {
        uint32_t begin = atomic_fetch_add(&j->next_item, VCURV_CHUNK);
        if (begin >= j->item_count)
            break;
        uint32_t end = j->item_count - begin < VCURV_CHUNK
                           ? j->item_count
                           : begin + VCURV_CHUNK;
        j->range_fn(j, w, begin, end);
    }
    return NULL;
}

/* Runs range_fn over [0, count) on nthreads workers, the caller being one;
 * a thread that fails to start just leaves its share to the others. */
static void run_pass(job *j, worker *workers, int nthreads,
                     void (*range_fn)(const job *, worker *, uint32_t,
                                      uint32_t),
                     uint32_t count)
{
    j->range_fn = range_fn;
    j->item_count = count;
    atomic_store(&j->next_item, 0u);
    pthread_t tid[VCURV_MAX_THREADS];
    bool started[VCURV_MAX_THREADS] = {false};
    for (int t = 1; t < nthreads; t++)
        started[t] =
            pthread_create(&tid[t], NULL, worker_main, &workers[t]) == 0;
    worker_main(&workers[0]);
    for (int t = 1; t < nthreads; t++)
        if (started[t])
            pthread_join(tid[t], NULL);
}

static int choose_thread_count(const vcurv_desc *d, uint32_t face_count)
{
    long n = d && d->threads > 0 ? d->threads : sysconf(_SC_NPROCESSORS_ONLN);
    if (n < 1)
        n = 1;
    long useful = 1 + (long)(face_count / VCURV_MIN_FACES_PER_THREAD);
    if (n > useful)
        n = useful;
    if (n > VCURV_MAX_THREADS)
        n = VCURV_MAX_THREADS;
    return (int)n;
}

/* ---- entry point ------------------------------------------------------- */

static bool check_arguments(const vcurv_mesh *m, const vcurv_desc *d,
                            const float *k1k2_out, char *err, size_t errlen)
{
    if (!m || !k1k2_out) {
        util_set_error(err, errlen, "vcurv: mesh and output must not be NULL");
        return false;
    }
    if (m->vertex_count > 0 && (!m->positions || !m->normals)) {
        util_set_error(err, errlen,
                       "vcurv: positions and normals must not be NULL");
        return false;
    }
    if (m->index_count > 0 && !m->indices) {
        util_set_error(err, errlen, "vcurv: indices must not be NULL");
        return false;
    }
    if (m->index_count % 3 != 0) {
        util_set_error(err, errlen,
                       "vcurv: index_count %u is not a multiple of 3",
                       m->index_count);
        return false;
    }
    if (d && (!isfinite(d->smooth_radius) || d->smooth_radius < 0.0f)) {
        util_set_error(err, errlen,
                       "vcurv: smooth_radius must be finite and >= 0");
        return false;
    }
    return true;
}

bool vcurv_compute(const vcurv_mesh *m, const vcurv_desc *d, float *k1k2_out,
                   vcurv_stats *stats, char *err, size_t errlen)
{
    double t0 = util_now_s();
    if (!check_arguments(m, d, k1k2_out, err, errlen))
        return false;
    uint32_t face_count = m->index_count / 3;
    float radius = d ? d->smooth_radius : 0.0f;
    int nthreads = choose_thread_count(d, face_count);

    uint32_t *offsets = malloc(sizeof *offsets * ((size_t)m->vertex_count + 1));
    uint32_t *corners = malloc(sizeof *corners * ((size_t)m->index_count + 1));
    face_rec *faces = malloc(sizeof *faces * ((size_t)face_count + 1));
    vert_rec *verts = malloc(sizeof *verts * ((size_t)m->vertex_count + 1));
    worker *workers = calloc((size_t)nthreads, sizeof *workers);
    uint32_t *neighbours = NULL, *neighbour_counts = NULL;
    if (radius > 0.0f) {
        neighbours =
            malloc(sizeof *neighbours * (2 * (size_t)m->index_count + 1));
        neighbour_counts =
            malloc(sizeof *neighbour_counts * ((size_t)m->vertex_count + 1));
    }
    bool ok = offsets && corners && faces && verts && workers &&
              (radius == 0.0f || (neighbours && neighbour_counts));
    if (!ok)
        util_set_error(err, errlen, "vcurv: out of memory");
    else
        ok = build_corner_adjacency(m, offsets, corners, err, errlen);

    job j = {.m = m,
             .corner_offsets = offsets,
             .corners = corners,
             .faces = faces,
             .verts = verts,
             .neighbours = neighbours,
             .neighbour_counts = neighbour_counts,
             .k1k2 = k1k2_out,
             .smooth_radius = radius};
    for (int t = 0; ok && t < nthreads; t++) {
        workers[t].j = &j;
        if (radius > 0.0f) {
            workers[t].stamp =
                calloc((size_t)m->vertex_count + 1, sizeof(uint32_t));
            ok = workers[t].stamp != NULL;
        }
    }
    if (ok) {
        run_pass(&j, workers, nthreads, face_range, face_count);
        run_pass(&j, workers, nthreads, gather_range, m->vertex_count);
        run_pass(&j, workers, nthreads,
                 radius > 0.0f ? smooth_range : eigen_range, m->vertex_count);
        for (int t = 0; t < nthreads; t++)
            ok = ok && !workers[t].out_of_memory;
        if (!ok)
            util_set_error(err, errlen, "vcurv: out of memory");
    }
    vcurv_stats st = {0};
    for (int t = 0; workers && t < nthreads; t++) {
        st.degenerate_faces += workers[t].degenerate_faces;
        st.isolated_vertices += workers[t].isolated_vertices;
        st.boundary_vertices += workers[t].boundary_vertices;
        free(workers[t].scratch);
        free(workers[t].stamp);
    }
    free(workers);
    free(neighbour_counts);
    free(neighbours);
    free(verts);
    free(faces);
    free(corners);
    free(offsets);
    st.seconds = util_now_s() - t0;
    if (ok && stats)
        *stats = st;
    return ok;
}
