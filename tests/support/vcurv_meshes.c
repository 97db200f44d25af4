/* vcurv_meshes.c - see vcurv_meshes.h. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <cmocka.h>

#include "vcurv_meshes.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#define PI 3.14159265358979323846

uint32_t th_mesh_vertex(th_mesh *t, double x, double y, double z, double nx,
                        double ny, double nz)
{
    if (t->vertex_count == t->vertex_cap) {
        t->vertex_cap = t->vertex_cap ? 2 * t->vertex_cap : 256;
        t->positions = realloc(t->positions, sizeof(float) * 3 * t->vertex_cap);
        t->normals = realloc(t->normals, sizeof(float) * 3 * t->vertex_cap);
        assert_non_null(t->positions);
        assert_non_null(t->normals);
    }
    float *p = t->positions + 3 * (size_t)t->vertex_count;
    float *n = t->normals + 3 * (size_t)t->vertex_count;
    p[0] = (float)x, p[1] = (float)y, p[2] = (float)z;
    n[0] = (float)nx, n[1] = (float)ny, n[2] = (float)nz;
    return t->vertex_count++;
}

void th_mesh_triangle(th_mesh *t, uint32_t a, uint32_t b, uint32_t c)
{
    if (t->index_count + 3 > t->index_cap) {
        t->index_cap = t->index_cap ? 2 * t->index_cap : 768;
        t->indices = realloc(t->indices, sizeof(uint32_t) * t->index_cap);
        assert_non_null(t->indices);
    }
    t->indices[t->index_count++] = a;
    t->indices[t->index_count++] = b;
    t->indices[t->index_count++] = c;
}

void th_mesh_free(th_mesh *t)
{
    free(t->positions);
    free(t->normals);
    free(t->indices);
    memset(t, 0, sizeof *t);
}

vcurv_mesh th_mesh_view(const th_mesh *t)
{
    vcurv_mesh m = {t->positions, t->normals, t->indices, t->vertex_count,
                    t->index_count};
    return m;
}

float *th_curvatures_weld(const th_mesh *t, float smooth_radius, int threads,
                          bool no_weld, vcurv_stats *st)
{
    vcurv_mesh m = th_mesh_view(t);
    vcurv_desc d = {
        .smooth_radius = smooth_radius, .threads = threads, .no_weld = no_weld};
    float *k = malloc(sizeof(float) * 2 * (t->vertex_count + 1u));
    assert_non_null(k);
    char err[256] = "";
    bool ok = vcurv_compute(&m, &d, k, st, err, sizeof err);
    if (!ok)
        print_error("vcurv_compute: %s\n", err);
    assert_true(ok);
    return k;
}

float *th_curvatures(const th_mesh *t, float smooth_radius, int threads,
                     vcurv_stats *st)
{
    return th_curvatures_weld(t, smooth_radius, threads, false, st);
}

void th_assert_finite_ordered(const float *k, uint32_t n)
{
    for (uint32_t i = 0; i < n; i++) {
        assert_true(isfinite(k[2 * i]) && isfinite(k[2 * i + 1]));
        assert_true(k[2 * i] >= k[2 * i + 1]);
    }
}

th_mesh th_torus_mesh(double major, double minor, uint32_t nu, uint32_t nv)
{
    th_mesh t = {0};
    for (uint32_t i = 0; i < nu; i++)
        for (uint32_t j = 0; j < nv; j++) {
            double u = 2 * PI * i / nu, v = 2 * PI * j / nv;
            double rr = major + minor * cos(v);
            th_mesh_vertex(&t, rr * cos(u), rr * sin(u), minor * sin(v),
                           cos(v) * cos(u), cos(v) * sin(u), sin(v));
        }
    for (uint32_t i = 0; i < nu; i++)
        for (uint32_t j = 0; j < nv; j++) {
            uint32_t a = i * nv + j, b = ((i + 1) % nu) * nv + j;
            uint32_t c = ((i + 1) % nu) * nv + (j + 1) % nv,
                     d = i * nv + (j + 1) % nv;
            th_mesh_triangle(&t, a, b, c);
            th_mesh_triangle(&t, a, c, d);
        }
    return t;
}

/* Minor angle v of a torus vertex (the generator's parameter). */
static double torus_v(const float *p, double major)
{
    double rr = sqrt((double)p[0] * p[0] + (double)p[1] * p[1]);
    return atan2((double)p[2], rr - major);
}

th_mesh th_sphere_mesh(double rho, uint32_t nu, uint32_t nv, double normal_sign,
                       bool flip_winding, bool hemisphere)
{
    th_mesh t = {0};
    uint32_t rings = hemisphere ? nv / 2 : nv - 1; /* rings between the poles */
    uint32_t north = th_mesh_vertex(&t, 0, 0, rho, 0, 0, normal_sign);
    for (uint32_t j = 1; j <= rings; j++) {
        double th = PI * j / nv;
        for (uint32_t i = 0; i < nu; i++) {
            double ph = 2 * PI * i / nu;
            double x = sin(th) * cos(ph), y = sin(th) * sin(ph), z = cos(th);
            th_mesh_vertex(&t, rho * x, rho * y, rho * z, normal_sign * x,
                           normal_sign * y, normal_sign * z);
        }
    }
    uint32_t south = hemisphere
                         ? UINT32_MAX
                         : th_mesh_vertex(&t, 0, 0, -rho, 0, 0, -normal_sign);
#define RING(j, i) (1u + ((j)-1u) * nu + ((i) % nu))
#define TRI(a, b, c)                                                           \
    (flip_winding ? th_mesh_triangle(&t, a, c, b)                              \
                  : th_mesh_triangle(&t, a, b, c))
    for (uint32_t i = 0; i < nu; i++)
        TRI(north, RING(1, i), RING(1, i + 1));
    for (uint32_t j = 1; j < rings; j++)
        for (uint32_t i = 0; i < nu; i++) {
            TRI(RING(j, i), RING(j + 1, i), RING(j + 1, i + 1));
            TRI(RING(j, i), RING(j + 1, i + 1), RING(j, i + 1));
        }
    if (!hemisphere)
        for (uint32_t i = 0; i < nu; i++)
            TRI(south, RING(rings, i + 1), RING(rings, i));
#undef TRI
#undef RING
    return t;
}

th_mesh th_plane_mesh(uint32_t n, double h)
{
    th_mesh t = {0};
    for (uint32_t j = 0; j < n; j++)
        for (uint32_t i = 0; i < n; i++)
            th_mesh_vertex(&t, h * i, h * j, 0, 0, 0, 1);
    for (uint32_t j = 0; j + 1 < n; j++)
        for (uint32_t i = 0; i + 1 < n; i++) {
            uint32_t a = j * n + i;
            th_mesh_triangle(&t, a, a + 1, a + n + 1);
            th_mesh_triangle(&t, a, a + n + 1, a + n);
        }
    return t;
}

double th_rms_relative(const float *k, uint32_t n, double expected)
{
    double e2 = 0;
    for (uint32_t i = 0; i < 2 * n; i++)
        e2 += (k[i] - expected) * (k[i] - expected);
    return sqrt(e2 / (2.0 * n)) / fabs(expected);
}

th_torus_errors th_torus_error(const th_mesh *t, const float *k, double major,
                               double minor)
{
    double eh = 0, ek = 0, sh = 0, sk = 0;
    for (uint32_t i = 0; i < t->vertex_count; i++) {
        double v = torus_v(t->positions + 3 * i, major);
        double k_minor = -1.0 / minor,
               k_par = -cos(v) / (major + minor * cos(v));
        double h_true = 0.5 * (k_minor + k_par), g_true = k_minor * k_par;
        double h_est = 0.5 * ((double)k[2 * i] + k[2 * i + 1]);
        double g_est = (double)k[2 * i] * k[2 * i + 1];
        eh += (h_est - h_true) * (h_est - h_true);
        ek += (g_est - g_true) * (g_est - g_true);
        sh += h_true * h_true;
        sk += g_true * g_true;
    }
    th_torus_errors e = {sqrt(eh / sh), sqrt(ek / sk)};
    return e;
}
