/* synth.c - see synth.h. */
#include "synth.h"

#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <cmocka.h>

#include <math.h>
#include <stdlib.h>
#include <string.h>

/* ---- closed forms ---------------------------------------------------- */

static double clamp01_d(double v)
{
    return v < 0.0 ? 0.0 : (v > 1.0 ? 1.0 : v);
}

double th_brute_slice_average(double k1, double k2, double s, int power)
{
    const int n = 100000;
    double sum = 0.0;
    for (int i = 0; i < n; ++i) {
        double phi = (i + 0.5) * 2.0 * TH_PI / n;
        double c = cos(phi), sn = sin(phi);
        double f = clamp01_d(s * (k1 * c * c + k2 * sn * sn));
        sum += power == 2 ? f * f : f;
    }
    return sum / n;
}

double th_paper_literal(double kappa, double t_h)
{
    double r = 1.0 / kappa, a = t_h;
    double theta = atan(r * sin(acos((r - a) / r)) / t_h);
    return kappa * (TH_PI - (theta + 0.5 * sin(2.0 * theta))) / 4.0;
}

/* ---- ray casts ------------------------------------------------------- */

typedef struct hit {
    double t, n[3], k1, k2; /* t = linear depth (dir.z = -1); k1 >= k2 */
    int id;
} hit;

static double dot3(const double *a, const double *b)
{
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}
void th_normalize3(double *a)
{
    double l = sqrt(dot3(a, a));
    a[0] /= l, a[1] /= l, a[2] /= l;
}

static int hit_sphere(const double *cen, double rho, const double *dir,
                      int inside, hit *h)
{
    /* |t dir - c|^2 = rho^2 */
    double a = dot3(dir, dir), b = -2.0 * dot3(dir, cen),
           c = dot3(cen, cen) - rho * rho;
    double disc = b * b - 4.0 * a * c;
    if (disc < 0.0)
        return 0;
    double t =
        inside ? (-b + sqrt(disc)) / (2.0 * a) : (-b - sqrt(disc)) / (2.0 * a);
    if (t <= 0.0)
        return 0;
    double sgn = inside ? -1.0 : 1.0;
    for (int i = 0; i < 3; ++i)
        h->n[i] = sgn * (t * dir[i] - cen[i]) / rho;
    h->t = t;
    h->k1 = h->k2 = inside ? 1.0 / rho : -1.0 / rho;
    return 1;
}

static int hit_plane(const double *p0, const double *n, const double *dir,
                     hit *h)
{
    double dn = dot3(dir, n);
    if (fabs(dn) < 1e-12)
        return 0;
    double t = dot3(p0, n) / dn;
    if (t <= 0.0)
        return 0;
    memcpy(h->n, n, sizeof h->n);
    h->t = t;
    h->k1 = h->k2 = 0.0;
    return 1;
}

static int hit_cylinder(const th_shape *s, const double *dir, hit *h)
{
    /* q(t) = t dir - c; radial part q - (q.u)u; |radial|^2 = r^2 */
    double dp = dot3(dir, s->u), cp = dot3(s->c, s->u);
    double dr[3], cr[3];
    for (int i = 0; i < 3; ++i) {
        dr[i] = dir[i] - dp * s->u[i];
        cr[i] = -s->c[i] + cp * s->u[i];
    }
    double a = dot3(dr, dr), b = 2.0 * dot3(dr, cr),
           c = dot3(cr, cr) - s->r * s->r;
    double disc = b * b - 4.0 * a * c;
    if (a < 1e-15 || disc < 0.0)
        return 0;
    double t = (-b - sqrt(disc)) / (2.0 * a);
    if (t <= 0.0)
        return 0;
    for (int i = 0; i < 3; ++i)
        h->n[i] = (t * dr[i] + cr[i]) / s->r;
    h->t = t;
    h->k1 = 0.0;
    h->k2 = -1.0 / s->r;
    return 1;
}

/* Torus in a local frame with the axis s->u: exact signed distance, sphere
   traced in double, then refined by bisection on the sign change. */
static double torus_sdf(const th_shape *s, const double *p, double *rho_axis,
                        double *height)
{
    double q[3] = {p[0] - s->c[0], p[1] - s->c[1], p[2] - s->c[2]};
    double y = dot3(q, s->u);
    double rx[3] = {q[0] - y * s->u[0], q[1] - y * s->u[1], q[2] - y * s->u[2]};
    double rho = sqrt(dot3(rx, rx));
    *rho_axis = rho;
    *height = y;
    return sqrt((rho - s->r_big) * (rho - s->r_big) + y * y) - s->r;
}

static int hit_torus(const th_shape *s, const double *dir_in, hit *h)
{
    double dir[3] = {dir_in[0], dir_in[1], dir_in[2]};
    double scale = sqrt(dot3(dir, dir));
    th_normalize3(dir);
    double t = 0.0, rho, y;
    int found = 0;
    for (int i = 0; i < 2000 && t < 1e3; ++i) {
        double p[3] = {t * dir[0], t * dir[1], t * dir[2]};
        double d = torus_sdf(s, p, &rho, &y);
        if (d < 1e-12) {
            found = 1;
            break;
        }
        t += d;
    }
    if (!found)
        return 0;
    double p[3] = {t * dir[0], t * dir[1], t * dir[2]};
    torus_sdf(s, p, &rho, &y);
    double q[3] = {p[0] - s->c[0], p[1] - s->c[1], p[2] - s->c[2]};
    double rx[3] = {q[0] - y * s->u[0], q[1] - y * s->u[1], q[2] - y * s->u[2]};
    double ring[3]; /* the nearest point of the core circle */
    for (int i = 0; i < 3; ++i)
        ring[i] = s->c[i] + rx[i] / rho * s->r_big;
    for (int i = 0; i < 3; ++i)
        h->n[i] = p[i] - ring[i];
    th_normalize3(h->n);
    double cos_v = (rho - s->r_big) / s->r;
    double k_tube = -1.0 / s->r, k_ring = -cos_v / (s->r_big + s->r * cos_v);
    h->k1 = fmax(k_tube, k_ring);
    h->k2 = fmin(k_tube, k_ring);
    h->t = t / scale; /* back to linear depth along the unnormalised dir */
    return 1;
}

static int cast(const th_shape *s, const double *dir, hit *h)
{
    h->id = 1;
    switch (s->kind) {
    case TH_SPHERE_OUT: return hit_sphere(s->c, s->r, dir, 0, h);
    case TH_SPHERE_IN: return hit_sphere(s->c, s->r, dir, 1, h);
    case TH_PLANE: return hit_plane(s->c, s->u, dir, h);
    case TH_CYLINDER: return hit_cylinder(s, dir, h);
    case TH_TORUS: return hit_torus(s, dir, h);
    case TH_SPHERE_ON_PLANE: {
        if (hit_sphere(s->c, s->r, dir, 0, h))
            return 1;
        double p0[3] = {0.0, 0.0, -s->plane_depth}, n[3] = {0.0, 0.0, 1.0};
        h->id = 2;
        return hit_plane(p0, n, dir, h);
    }
    }
    return 0;
}

th_gbuf th_gbuf_render(const th_shape *s, int w, int h, float shift_x,
                       float shift_y)
{
    th_gbuf g;
    memset(&g, 0, sizeof g);
    g.w = w;
    g.h = h;
    size_t n = (size_t)w * (size_t)h;
    g.depth = calloc(n, sizeof *g.depth);
    g.normal = calloc(3 * n, sizeof *g.normal);
    g.k1 = calloc(n, sizeof *g.k1);
    g.k2 = calloc(n, sizeof *g.k2);
    g.id = calloc(n, sizeof *g.id);
    assert_non_null(g.depth);
    assert_non_null(g.normal);
    assert_non_null(g.k1);
    assert_non_null(g.k2);
    assert_non_null(g.id);
    double p11 = 1.0 / tan(TH_PI / 6.0);
    g.proj[0] = (float)(p11 * h / w);
    g.proj[1] = (float)p11;
    g.proj[2] = shift_x;
    g.proj[3] = shift_y;
    for (int y = 0; y < h; ++y) {
        for (int x = 0; x < w; ++x) {
            /* the same pixel-centre convention as the oracle, in double */
            double nx = (x + 0.5) / w * 2.0 - 1.0,
                   ny = (y + 0.5) / h * 2.0 - 1.0;
            double dir[3] = {(nx + g.proj[2]) / g.proj[0],
                             (ny + g.proj[3]) / g.proj[1], -1.0};
            hit ht;
            size_t i = (size_t)y * (size_t)w + (size_t)x;
            if (!cast(s, dir, &ht))
                continue;
            g.depth[i] = (float)ht.t;
            for (int c = 0; c < 3; ++c)
                g.normal[3 * i + (size_t)c] = (float)ht.n[c];
            g.k1[i] = ht.k1;
            g.k2[i] = ht.k2;
            g.id[i] = ht.id;
        }
    }
    cao_gbuffer_view v = {.depth = g.depth,
                          .normal = g.normal,
                          .normal_stride = 3,
                          .width = w,
                          .height = h,
                          .proj = {g.proj[0], g.proj[1], g.proj[2], g.proj[3]}};
    g.view = v;
    return g;
}

void th_gbuf_free(th_gbuf *g)
{
    free(g->depth);
    free(g->normal);
    free(g->k1);
    free(g->k2);
    free(g->id);
}

double th_rng_uniform(uint64_t *state)
{
    *state ^= *state >> 12;
    *state ^= *state << 25;
    *state ^= *state >> 27;
    return (double)((*state * 2685821657736338717ull) >> 11) /
           9007199254740992.0;
}
