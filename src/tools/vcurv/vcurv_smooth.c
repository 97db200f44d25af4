/* vcurv_smooth.c - pass 4 of vcurv.c with smoothing: each vertex's
 * tensor replaced by a Gaussian-weighted mean over an approximate geodesic
 * disc, then its eigenvalues; and the estimate of that pass's work from a
 * sample of its walks, which vcurv.c checks against the bound before the
 * pass runs (vcurv.h, VCURV_MAX_SMOOTH_VISITS). */
#include "vcurv_internal.h"

#include <math.h>
#include <stdint.h>
#include <string.h>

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
    if (!vcurv_reserve_scratch(w, 64)) {
        vcurv_write_eigenvalues(target->s, k);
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
        if (!vcurv_reserve_scratch(w, tail + count)) {
            vcurv_write_eigenvalues(target->s, k);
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
    vcurv_write_eigenvalues(s, k);
}

void vcurv_smooth_range(const job *j, worker *w, uint32_t begin, uint32_t end)
{
    for (uint32_t v = begin; v < end; v++)
        smooth_vertex(j, w, v);
}

/* The vertices smooth_vertex's walk from t takes off its queue (the work of
 * one target: a tensor re-expressed and a neighbour list scanned each), the
 * same walk without the arithmetic; marks with mark, which must differ
 * from every mark w->stamp holds. SIZE_MAX when out of memory. */
static size_t walk_size(const job *j, worker *w, uint32_t t, uint32_t mark)
{
    if (!(j->verts[t].area > 0.0f))
        return 0; /* smooth_vertex returns at once */
    const float *p = j->verts[t].p;
    float r2 = j->smooth_radius * j->smooth_radius;
    size_t head = 0, tail = 0;
    if (!vcurv_reserve_scratch(w, 64))
        return SIZE_MAX;
    w->scratch[tail++] = t;
    w->stamp[t] = mark;
    while (head < tail) {
        uint32_t s = w->scratch[head++];
        const uint32_t *nbrs = j->neighbours + 2 * (size_t)j->corner_offsets[s];
        uint32_t count = j->neighbour_counts[s];
        if (!vcurv_reserve_scratch(w, tail + count))
            return SIZE_MAX;
        for (uint32_t i = 0; i < count; i++) {
            uint32_t nb = nbrs[i];
            if (w->stamp[nb] == mark)
                continue;
            w->stamp[nb] = mark;
            if (dist2(j->verts[nb].p, p) <= r2)
                w->scratch[tail++] = nb;
        }
    }
    return tail;
}

double vcurv_estimate_smooth_visits(const job *j, worker *w, double bound)
{
    uint32_t n = j->m->vertex_count;
    uint32_t samples =
        n < VCURV_SMOOTH_SAMPLES ? n : (uint32_t)VCURV_SMOOTH_SAMPLES;
    if (samples == 0)
        return 0.0;
    /* Once the samples' sum says "over the bound", the rest cannot
       change the answer: this bounds the estimate's own work to about
       bound * samples / n visits. */
    double stop = bound * (double)samples / (double)n;
    double sum = 0.0;
    uint32_t taken = 0;
    for (; taken < samples && sum <= stop; taken++) {
        /* Targets spread evenly over the vertex order, each in the middle
           of its share. */
        uint64_t t = ((2 * (uint64_t)taken + 1) * n) / (2 * (uint64_t)samples);
        size_t k = walk_size(j, w, (uint32_t)t, (uint32_t)t + 1);
        if (k == SIZE_MAX)
            return -1.0;
        sum += (double)k;
    }
    /* smooth_vertex marks with t + 1 too: it must not find these marks. */
    memset(w->stamp, 0, sizeof(uint32_t) * ((size_t)n + 1));
    return sum * (double)n / (double)taken;
}
