/* vcurv.c - per-vertex principal curvatures (Rusinkiewicz 2004), threaded:
 * the entry point, argument checks, the adjacency and the order of passes.
 *
 * WHAT IT DOES
 *   Unless desc.no_weld, the mesh is first welded by position
 *   (vcurv_weld.c): split copies of a vertex (flat shading, texture seams,
 *   hard edges) become one, the estimate below runs on the welded copy and
 *   every original vertex gets its welded vertex's result. A mesh with
 *   nothing to merge goes through unchanged, so the result is the same.
 *   Then four passes, the last three over all cores with the tools' thread
 *   pool (pool.h); work is handed out in chunks from one atomic counter,
 *   and every pass writes only to its own elements, so no accumulation
 *   needs atomics or locks:
 *     1. vertex -> corner adjacency (CSR), built once, serially, after the
 *        indices are validated;
 *     2. (vcurv_face.c) per face (parallel): shape operator S in a frame of the
 * face normal, least-squares fit of S e_i = -(n_j - n_k) over the three edges
 *        (Rusinkiewicz 2004, section 3; the minus sign gives docs/DESIGN.md's
 *        convention, concave > 0), and the Meyer et al. 2003 mixed area of
 *        each corner (Voronoi area, or A/2 and A/4 at an obtuse triangle);
 *     3. (vcurv_gather.c) per vertex (parallel, a gather over the CSR): each
 * incident face's S rotated into the vertex frame (rotate the face frame about
 *        n_f x n_v until the normals agree, then re-express; section 4.1)
 *        and averaged with the corner areas as weights; when smoothing,
 *        each vertex's distinct neighbours are kept for pass 4;
 *     4. (vcurv_smooth.c) per vertex (parallel): optional Gaussian smoothing
 * over an approximate geodesic disc (a walk over edges that stays within the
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

#include "vcurv_internal.h"
#include "pool.h"
#include "util.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

/* ---- threads ----------------------------------------------------------- */

/* A pool worker: takes chunks of the current pass from the job's counter. */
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
                     vcurv_range_fn range_fn, uint32_t count)
{
    j->range_fn = range_fn;
    j->item_count = count;
    atomic_store(&j->next_item, 0u);
    pool_run(nthreads, worker_main, workers, sizeof *workers);
}

static int thread_count(const vcurv_desc *d, uint32_t face_count)
{
    long n = d && d->threads > 0 ? d->threads : pool_default_workers();
    long useful = 1 + (long)(face_count / VCURV_MIN_FACES_PER_THREAD);
    if (n > useful)
        n = useful;
    if (n > VCURV_MAX_THREADS)
        n = VCURV_MAX_THREADS;
    return (int)n;
}

/* ---- pass 1: adjacency ------------------------------------------------- */

/* CSR of corners (3 * face + corner) by vertex; indices are in range. */
static void build_corner_adjacency(const vcurv_mesh *m, uint32_t *offsets,
                                   uint32_t *corners)
{
    memset(offsets, 0, sizeof(uint32_t) * ((size_t)m->vertex_count + 1));
    for (uint32_t i = 0; i < m->index_count; i++)
        offsets[m->indices[i] + 1]++;
    for (uint32_t v = 0; v < m->vertex_count; v++)
        offsets[v + 1] += offsets[v];
    /* offsets[v] serves as v's write cursor, ending at v + 1's start... */
    for (uint32_t i = 0; i < m->index_count; i++)
        corners[offsets[m->indices[i]]++] = i;
    /* ...so shifting by one restores the starts. */
    for (uint32_t v = m->vertex_count; v > 0; v--)
        offsets[v] = offsets[v - 1];
    offsets[0] = 0;
}

/* ---- passes 2-4 on one mesh -------------------------------------------- */

typedef enum est_status {
    EST_OK = 0,
    EST_OUT_OF_MEMORY,
    EST_OVER_BOUND, /* the smoothing's estimated work (st->over_bound) */
} est_status;

/* Before pass 4 with smoothing: its work, estimated from sampled walks, into
 * *st and checked against the bound. */
static est_status check_smooth_work(const job *j, worker *w,
                                    const vcurv_desc *d, vcurv_stats *st)
{
    double bound = d->max_smooth_visits > 0 ? d->max_smooth_visits
                                            : VCURV_MAX_SMOOTH_VISITS;
    double visits = vcurv_estimate_smooth_visits(j, w, bound);
    st->smooth_visits = visits;
    st->smooth_visits_bound = bound;
    st->estimated_vertices = j->m->vertex_count;
    st->over_bound = visits > bound;
    return visits < 0       ? EST_OUT_OF_MEMORY
           : st->over_bound ? EST_OVER_BOUND
                            : EST_OK;
}

/* The estimate on m as given. isolated_out (may be NULL): 1 per vertex that
 * no valid face references. Counts go to *st. work_only: stop after the
 * smoothing's work is estimated (k1k2_out is not written, may be NULL). */
static est_status estimate(const vcurv_mesh *m, const vcurv_desc *d,
                           float *k1k2_out, uint8_t *isolated_out,
                           vcurv_stats *st, bool work_only)
{
    uint32_t face_count = m->index_count / 3;
    float radius = d ? d->smooth_radius : 0.0f;
    int nthreads = thread_count(d, face_count);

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
    if (ok)
        build_corner_adjacency(m, offsets, corners);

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
    est_status status = ok ? EST_OK : EST_OUT_OF_MEMORY;
    if (ok) {
        run_pass(&j, workers, nthreads, vcurv_face_range, face_count);
        run_pass(&j, workers, nthreads, vcurv_gather_range, m->vertex_count);
        for (int t = 0; t < nthreads; t++)
            ok = ok && !workers[t].out_of_memory;
        if (ok && radius > 0.0f)
            status = check_smooth_work(&j, &workers[0], d, st);
        if (ok && status == EST_OK && !work_only)
            run_pass(&j, workers, nthreads,
                     radius > 0.0f ? vcurv_smooth_range : vcurv_eigen_range,
                     m->vertex_count);
        for (int t = 0; t < nthreads; t++)
            ok = ok && !workers[t].out_of_memory;
        if (!ok)
            status = EST_OUT_OF_MEMORY;
    }
    ok = status == EST_OK;
    for (uint32_t v = 0; ok && isolated_out && v < m->vertex_count; v++)
        isolated_out[v] = !(verts[v].area > 0.0f);
    for (int t = 0; workers && t < nthreads; t++) {
        st->degenerate_faces += workers[t].degenerate_faces;
        st->isolated_vertices += workers[t].isolated_vertices;
        st->boundary_vertices += workers[t].boundary_vertices;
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
    return status;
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
    if (d && (!isfinite(d->weld_tolerance) || d->weld_tolerance < 0.0f)) {
        util_set_error(err, errlen,
                       "vcurv: weld_tolerance must be finite and >= 0");
        return false;
    }
    if (d && !(d->max_smooth_visits >= 0.0 && isfinite(d->max_smooth_visits))) {
        util_set_error(err, errlen,
                       "vcurv: max_smooth_visits must be finite and >= 0");
        return false;
    }
    for (uint32_t i = 0; i < m->index_count; i++)
        if (m->indices[i] >= m->vertex_count) {
            util_set_error(err, errlen,
                           "vcurv: index %u at position %u is out of range "
                           "(vertex_count %u)",
                           m->indices[i], i, m->vertex_count);
            return false;
        }
    return true;
}

/* The estimate on the welded mesh, scattered back to every vertex. */
static est_status estimate_welded(const vcurv_mesh *m, const vcurv_desc *d,
                                  float *k1k2_out, vcurv_stats *st,
                                  bool work_only)
{
    vcurv_welded w;
    if (!vcurv_weld(m, d->weld_tolerance, &w))
        return EST_OUT_OF_MEMORY;
    if (!w.map) /* nothing to merge */
        return estimate(m, d, k1k2_out, NULL, st, work_only);
    vcurv_mesh wm = {w.positions, w.normals, w.indices, w.vertex_count,
                     m->index_count};
    float *k = malloc(sizeof(float) * 2 * ((size_t)w.vertex_count + 1));
    uint8_t *isolated = malloc((size_t)w.vertex_count + 1);
    est_status status = k && isolated
                            ? estimate(&wm, d, k, isolated, st, work_only)
                            : EST_OUT_OF_MEMORY;
    if (status == EST_OK && !work_only) {
        st->welded_vertices = m->vertex_count - w.vertex_count;
        st->isolated_vertices = 0; /* counted over the caller's vertices */
        for (uint32_t v = 0; v < m->vertex_count; v++) {
            uint32_t t = w.map[v];
            k1k2_out[2 * (size_t)v] = k[2 * (size_t)t];
            k1k2_out[2 * (size_t)v + 1] = k[2 * (size_t)t + 1];
            st->isolated_vertices += isolated[t];
        }
    }
    free(isolated);
    free(k);
    vcurv_welded_free(&w);
    return status;
}

/* vcurv_compute, or with work_only the smoothing's work alone. */
static bool run(const vcurv_mesh *m, const vcurv_desc *desc, float *k1k2_out,
                vcurv_stats *stats, bool work_only, char *err, size_t errlen)
{
    double t0 = util_now_s();
    static const float dummy_out[2];
    if (!check_arguments(m, desc, work_only ? dummy_out : k1k2_out, err,
                         errlen))
        return false;
    vcurv_desc d = desc ? *desc : (vcurv_desc){0};
    vcurv_stats st = {0};
    est_status status = d.no_weld
                            ? estimate(m, &d, k1k2_out, NULL, &st, work_only)
                            : estimate_welded(m, &d, k1k2_out, &st, work_only);
    st.seconds = util_now_s() - t0;
    if (stats && status != EST_OUT_OF_MEMORY)
        *stats = st;
    if (status == EST_OUT_OF_MEMORY) {
        util_set_error(err, errlen, "vcurv: out of memory");
        return false;
    }
    if (status == EST_OVER_BOUND && !work_only) {
        /* Why: the pass would run for minutes to hours (vcurv.h, COST). */
        util_set_error(err, errlen,
                       "vcurv: smooth_radius %g: the smoothing would visit "
                       "about %.3g vertices (%.0f per vertex of %u), over its "
                       "bound of %.3g",
                       (double)d.smooth_radius, st.smooth_visits,
                       st.smooth_visits / (double)st.estimated_vertices,
                       st.estimated_vertices, st.smooth_visits_bound);
        return false;
    }
    return true;
}

bool vcurv_compute(const vcurv_mesh *m, const vcurv_desc *d, float *k1k2_out,
                   vcurv_stats *stats, char *err, size_t errlen)
{
    return run(m, d, k1k2_out, stats, false, err, errlen);
}

bool vcurv_smooth_work(const vcurv_mesh *m, const vcurv_desc *d,
                       vcurv_stats *stats, char *err, size_t errlen)
{
    return run(m, d, NULL, stats, true, err, errlen);
}
