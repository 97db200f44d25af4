/* vcurv_face.c - pass 2 of vcurv.c: per face, the shape operator fitted
 * to the normal differences along the edges and the mixed corner areas. */
#include "vcurv_internal.h"

#include <math.h>
#include <string.h>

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

void vcurv_face_range(const job *j, worker *w, uint32_t begin, uint32_t end)
{
    for (uint32_t f = begin; f < end; f++)
        if (!process_face(j->m, f, &j->faces[f]))
            w->degenerate_faces++;
}
