/* vcurv_gather.c - pass 3 of vcurv.c: per vertex, the incident faces'
 * tensors rotated into the vertex frame and averaged; boundary detection,
 * neighbour lists for smoothing; the eigenvalues when not smoothing. */
#include "vcurv_internal.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

/* ---- pass 3: per vertex gather ---------------------------------------- */

bool vcurv_reserve_scratch(worker *w, size_t n)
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
    bool listed = vcurv_reserve_scratch(w, 2 * (size_t)(end - begin));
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

void vcurv_gather_range(const job *j, worker *w, uint32_t begin, uint32_t end)
{
    for (uint32_t v = begin; v < end; v++)
        gather_vertex(j, w, v);
}

/* ---- pass 4: smoothing and eigenvalues --------------------------------- */

void vcurv_write_eigenvalues(const float s[3], float *k1k2)
{
    float mean = 0.5f * (s[0] + s[2]);
    float dev = hypotf(0.5f * (s[0] - s[2]), s[1]);
    float k1 = mean + dev, k2 = mean - dev;
    if (!isfinite(k1) || !isfinite(k2))
        k1 = k2 = 0.0f;
    k1k2[0] = k1;
    k1k2[1] = k2;
}

void vcurv_eigen_range(const job *j, worker *w, uint32_t begin, uint32_t end)
{
    (void)w;
    for (uint32_t v = begin; v < end; v++)
        vcurv_write_eigenvalues(j->verts[v].s, j->k1k2 + 2 * (size_t)v);
}
