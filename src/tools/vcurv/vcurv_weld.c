/* vcurv_weld.c - the mesh welded by position, for vcurv_compute.
 *
 * WHAT IT DOES
 *   A flat-shaded mesh stores each face with its own copies of its corners
 *   (same position, the face's normal): no face shares a vertex with its
 *   neighbour, every normal difference along an edge is zero, and the
 *   per-vertex estimate sees a plane everywhere. Welding gives those copies
 *   one vertex, so the creases between faces become normal differences
 *   along edges, i.e. curvature, and the welded mesh is connected for the
 *   smoothing walk as well.
 *     - Serial, in vertex order, so deterministic: a referenced vertex with
 *       a finite position joins the first kept ("representative") vertex
 *       within the tolerance found in the 8 cells of a hash grid (cell size
 *       twice the tolerance) that a ball of the tolerance around it touches, or
 * becomes a representative itself. Unreferenced vertices and non-finite
 * positions stay on their own.
 *     - Normal of a welded vertex: when all its copies' unit normals agree
 *       (VCURV_WELD_SAME_NORMAL_COS; a texture seam of a smooth mesh), their
 *       mean, so a smooth mesh keeps its given normals; otherwise (a crease)
 *       the area-weighted mean of the incident faces' normals, each face
 *       normal oriented to agree with the face's given corner normals.
 *
 * WHAT IT DOES NOT
 *   It does not change the caller's mesh (the shading normals stay as they
 *   are; only the curvature is estimated on the welded copy), and the
 *   grouping is not transitive: a chain of vertices each within the
 *   tolerance of the next may end up in more than one group.
 */
#include "vcurv_internal.h"

#include <float.h>
#include <stdlib.h>
#include <string.h>

#define NONE UINT32_MAX

static uint32_t cell_hash(int64_t x, int64_t y, int64_t z, uint32_t mask)
{
    uint64_t h = (uint64_t)x * 0x9E3779B97F4A7C15ull ^
                 (uint64_t)y * 0xC2B2AE3D27D4EB4Full ^
                 (uint64_t)z * 0x165667B19E3779F9ull;
    h ^= h >> 29;
    return (uint32_t)h & mask;
}

static bool finite3(const float p[3])
{
    return isfinite(p[0]) && isfinite(p[1]) && isfinite(p[2]);
}

/* rep[v]: the representative of v (v itself when kept); referenced vertices
 * are those with rep[v] != NONE on entry. False when out of memory. */
static bool group_vertices(const vcurv_mesh *m, float tolerance, uint32_t *rep)
{
    float lo[3] = {FLT_MAX, FLT_MAX, FLT_MAX};
    float hi[3] = {-FLT_MAX, -FLT_MAX, -FLT_MAX};
    uint32_t n = 0;
    for (uint32_t v = 0; v < m->vertex_count; v++) {
        const float *p = m->positions + 3 * (size_t)v;
        if (rep[v] == NONE || !finite3(p))
            continue;
        n++;
        for (int i = 0; i < 3; i++) {
            lo[i] = fminf(lo[i], p[i]);
            hi[i] = fmaxf(hi[i], p[i]);
        }
    }
    double diag = n ? sqrt((double)dist2(lo, hi)) : 0.0;
    double tol = tolerance > 0.0f ? tolerance : VCURV_WELD_RELATIVE * diag;
    /* Cells of twice the tolerance, so a ball of the tolerance touches at
     * most 2 cells per axis (8 in all); no finer than 1e-7 of the extent,
     * so coordinates stay small; with a zero extent, one cell. */
    double cell = fmax(2.0 * tol, 1e-7 * diag);
    if (!(cell > 0.0) || !isfinite(cell))
        cell = 1.0;
    float tol2 = (float)(tol * tol);

    uint32_t size = 16;
    while (size < 2 * n && size < (1u << 31))
        size *= 2;
    uint32_t *head = malloc(sizeof *head * size);
    uint32_t *next = malloc(sizeof *next * ((size_t)m->vertex_count + 1));
    if (!head || !next) {
        free(head);
        free(next);
        return false;
    }
    memset(head, 0xff, sizeof *head * size);
    for (uint32_t v = 0; v < m->vertex_count; v++) {
        const float *p = m->positions + 3 * (size_t)v;
        if (rep[v] == NONE)
            continue;
        rep[v] = v;
        if (!finite3(p))
            continue;
        int64_t c[3], side[3]; /* the cell, and the nearer neighbour */
        for (int i = 0; i < 3; i++) {
            double x = ((double)p[i] - lo[i]) / cell;
            c[i] = (int64_t)floor(x);
            side[i] = x - (double)c[i] < 0.5 ? -1 : 1;
        }
        for (int d = 0; d < 8 && rep[v] == v; d++) {
            uint32_t b = cell_hash(c[0] + (d & 1 ? side[0] : 0),
                                   c[1] + (d & 2 ? side[1] : 0),
                                   c[2] + (d & 4 ? side[2] : 0), size - 1);
            for (uint32_t r = head[b]; r != NONE; r = next[r])
                if (dist2(p, m->positions + 3 * (size_t)r) <= tol2) {
                    rep[v] = r;
                    break;
                }
        }
        if (rep[v] == v) {
            uint32_t b = cell_hash(c[0], c[1], c[2], size - 1);
            next[v] = head[b];
            head[b] = v;
        }
    }
    free(head);
    free(next);
    return true;
}

/* Normals of the welded vertices (see the top of the file). */
static bool welded_normals(const vcurv_mesh *m, vcurv_welded *w)
{
    uint32_t nw = w->vertex_count;
    double *given = calloc(3 * (size_t)nw + 1, sizeof *given);
    double *faces = calloc(3 * (size_t)nw + 1, sizeof *faces);
    float *first = calloc(3 * (size_t)nw + 1, sizeof *first);
    uint8_t *state = calloc((size_t)nw + 1, 1); /* 1 = seen, 2 = differ */
    bool ok = given && faces && first && state;
    for (uint32_t v = 0; ok && v < m->vertex_count; v++) {
        float n[3];
        uint32_t t = w->map[v];
        if (!unit_normal(m->normals + 3 * (size_t)v, n))
            continue;
        if (!state[t]) {
            memcpy(first + 3 * (size_t)t, n, sizeof n);
            state[t] = 1;
        } else if (dot3f(first + 3 * (size_t)t, n) <
                   VCURV_WELD_SAME_NORMAL_COS) {
            state[t] = 2;
        }
        for (int i = 0; i < 3; i++)
            given[3 * (size_t)t + (size_t)i] += n[i];
    }
    for (uint32_t f = 0; ok && f + 2 < m->index_count; f += 3) {
        const uint32_t *idx = w->indices + f;
        double e1[3], e2[3], cr[3], nsum[3] = {0, 0, 0};
        const float *p0 = w->positions + 3 * (size_t)idx[0];
        const float *p1 = w->positions + 3 * (size_t)idx[1];
        const float *p2 = w->positions + 3 * (size_t)idx[2];
        for (int i = 0; i < 3; i++) {
            e1[i] = (double)p1[i] - p0[i];
            e2[i] = (double)p2[i] - p0[i];
        }
        cross3d(e1, e2, cr); /* length = twice the area */
        for (int c = 0; c < 3; c++) {
            float n[3];
            if (unit_normal(m->normals + 3 * (size_t)m->indices[f + c], n))
                for (int i = 0; i < 3; i++)
                    nsum[i] += n[i];
        }
        double sign = dot3d(cr, nsum) < 0.0 ? -1.0 : 1.0;
        if (!isfinite(dot3d(cr, cr)))
            continue;
        for (int c = 0; c < 3; c++)
            for (int i = 0; i < 3; i++)
                faces[3 * (size_t)idx[c] + (size_t)i] += sign * cr[i];
    }
    for (uint32_t t = 0; ok && t < nw; t++) {
        const double *src =
            state[t] == 1 ? given + 3 * (size_t)t : faces + 3 * (size_t)t;
        double len = sqrt(dot3d(src, src));
        if (!(len > 0.0) || !isfinite(len)) {
            src = given + 3 * (size_t)t; /* degenerate faces only */
            len = sqrt(dot3d(src, src));
        }
        for (int i = 0; i < 3; i++)
            w->normals[3 * (size_t)t + (size_t)i] =
                len > 0.0 && isfinite(len) ? (float)(src[i] / len) : 0.0f;
    }
    free(given);
    free(faces);
    free(first);
    free(state);
    return ok;
}

bool vcurv_weld(const vcurv_mesh *m, float tolerance, vcurv_welded *out)
{
    memset(out, 0, sizeof *out);
    uint32_t *rep = malloc(sizeof *rep * ((size_t)m->vertex_count + 1));
    if (!rep)
        return false;
    memset(rep, 0xff, sizeof *rep * ((size_t)m->vertex_count + 1));
    for (uint32_t i = 0; i < m->index_count; i++)
        rep[m->indices[i]] = 0; /* referenced */
    if (!group_vertices(m, tolerance, rep)) {
        free(rep);
        return false;
    }
    /* Unreferenced vertices keep an id of their own: they stay isolated. */
    uint32_t count = 0;
    for (uint32_t v = 0; v < m->vertex_count; v++)
        if (rep[v] == NONE || rep[v] == v)
            count++;
    if (count == m->vertex_count) {
        free(rep);
        out->vertex_count = m->vertex_count;
        return true;
    }
    out->vertex_count = count;
    out->map = rep; /* rewritten in place: rep[v] <= v */
    out->positions = malloc(sizeof(float) * 3 * ((size_t)count + 1));
    out->normals = malloc(sizeof(float) * 3 * ((size_t)count + 1));
    out->indices = malloc(sizeof(uint32_t) * ((size_t)m->index_count + 1));
    if (!out->positions || !out->normals || !out->indices) {
        vcurv_welded_free(out);
        return false;
    }
    uint32_t next_id = 0;
    for (uint32_t v = 0; v < m->vertex_count; v++) {
        if (rep[v] == NONE || rep[v] == v) {
            memcpy(out->positions + 3 * (size_t)next_id,
                   m->positions + 3 * (size_t)v, 3 * sizeof(float));
            rep[v] = next_id++;
        } else {
            rep[v] = rep[rep[v]]; /* the representative's id, already set */
        }
    }
    for (uint32_t i = 0; i < m->index_count; i++)
        out->indices[i] = out->map[m->indices[i]];
    if (!welded_normals(m, out)) {
        vcurv_welded_free(out);
        return false;
    }
    return true;
}

void vcurv_welded_free(vcurv_welded *w)
{
    free(w->positions);
    free(w->normals);
    free(w->indices);
    free(w->map);
    memset(w, 0, sizeof *w);
}
