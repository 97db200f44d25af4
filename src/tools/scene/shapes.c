/* shapes.c - see shapes.h. Winding is counter-clockwise seen from the side
 * the normal points to; nothing culls, so it matters only for consistency. */
#include "shapes.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#define SHAPE_PI 3.14159265358979323846

static bool grow(void **p, uint32_t *cap, uint32_t need, size_t elem)
{
    if (need <= *cap)
        return true;
    uint32_t n = *cap ? *cap : 1024;
    while (n < need)
        n = n > UINT32_MAX / 2 ? UINT32_MAX : n * 2;
    void *q = realloc(*p, (size_t)n * elem);
    if (!q)
        return false;
    *p = q;
    *cap = n;
    return true;
}

uint32_t shape_vertex(shape_builder *b, const float p[3], const float n[3])
{
    scene_mesh *m = &b->mesh;
    uint32_t old_cap = b->vertex_cap;
    if (b->failed || m->vertex_count == UINT32_MAX ||
        !grow((void **)&m->positions, &b->vertex_cap, m->vertex_count + 1,
              3 * sizeof(float))) {
        b->failed = true;
        return 0;
    }
    /* positions and normals share vertex_cap: grow normals with it. */
    if (b->vertex_cap != old_cap) {
        float *nn =
            realloc(m->normals, (size_t)b->vertex_cap * 3 * sizeof(float));
        if (!nn) {
            b->failed = true;
            return 0;
        }
        m->normals = nn;
    }
    memcpy(m->positions + 3 * (size_t)m->vertex_count, p, 3 * sizeof(float));
    memcpy(m->normals + 3 * (size_t)m->vertex_count, n, 3 * sizeof(float));
    return m->vertex_count++;
}

void shape_triangle(shape_builder *b, uint32_t i0, uint32_t i1, uint32_t i2)
{
    scene_mesh *m = &b->mesh;
    if (b->failed || m->index_count > UINT32_MAX - 3 ||
        !grow((void **)&m->indices, &b->index_cap, m->index_count + 3,
              sizeof(uint32_t))) {
        b->failed = true;
        return;
    }
    m->indices[m->index_count++] = i0;
    m->indices[m->index_count++] = i1;
    m->indices[m->index_count++] = i2;
}

/* A (u, v) grid of (nu+1) x (nv+1) vertices from a parametric surface;
 * flip reverses the winding (and the caller the normals). */
typedef void (*surface_fn)(const void *params, double u, double v, float p[3],
                           float n[3]);

static void grid(shape_builder *b, surface_fn f, const void *params, int nu,
                 int nv, bool flip)
{
    uint32_t base = b->mesh.vertex_count;
    for (int j = 0; j <= nv; j++)
        for (int i = 0; i <= nu; i++) {
            float p[3], n[3];
            f(params, (double)i / nu, (double)j / nv, p, n);
            shape_vertex(b, p, n);
        }
    uint32_t row = (uint32_t)nu + 1;
    for (uint32_t j = 0; j < (uint32_t)nv; j++)
        for (uint32_t i = 0; i < (uint32_t)nu; i++) {
            uint32_t a = base + j * row + i, c = a + row;
            if (flip) {
                shape_triangle(b, a, a + 1, c + 1);
                shape_triangle(b, a, c + 1, c);
            } else {
                shape_triangle(b, a, c + 1, a + 1);
                shape_triangle(b, a, c, c + 1);
            }
        }
}

static void quad(shape_builder *b, const float o[3], const float du[3],
                 const float dv[3], const float n[3])
{
    float p[4][3];
    for (int k = 0; k < 3; k++) {
        p[0][k] = o[k];
        p[1][k] = o[k] + du[k];
        p[2][k] = o[k] + du[k] + dv[k];
        p[3][k] = o[k] + dv[k];
    }
    uint32_t i0 = shape_vertex(b, p[0], n), i1 = shape_vertex(b, p[1], n);
    uint32_t i2 = shape_vertex(b, p[2], n), i3 = shape_vertex(b, p[3], n);
    shape_triangle(b, i0, i1, i2);
    shape_triangle(b, i0, i2, i3);
}

void shape_plane(shape_builder *b, float width, float depth)
{
    /* du x dv = +y so the winding matches the normal. */
    const float o[3] = {-width / 2, 0, depth / 2}, du[3] = {width, 0, 0},
                dv[3] = {0, 0, -depth}, n[3] = {0, 1, 0};
    quad(b, o, du, dv, n);
}

void shape_box(shape_builder *b, const float s[3])
{
    const float hx = s[0] / 2, hy = s[1] / 2, hz = s[2] / 2;
    /* For each axis and sign: origin corner, two edges with du x dv along n. */
    const float faces[6][4][3] = {
        {{hx, -hy, hz}, {0, 0, -s[2]}, {0, s[1], 0}, {1, 0, 0}},
        {{-hx, -hy, -hz}, {0, 0, s[2]}, {0, s[1], 0}, {-1, 0, 0}},
        {{-hx, hy, hz}, {s[0], 0, 0}, {0, 0, -s[2]}, {0, 1, 0}},
        {{-hx, -hy, -hz}, {s[0], 0, 0}, {0, 0, s[2]}, {0, -1, 0}},
        {{-hx, -hy, hz}, {s[0], 0, 0}, {0, s[1], 0}, {0, 0, 1}},
        {{hx, -hy, -hz}, {-s[0], 0, 0}, {0, s[1], 0}, {0, 0, -1}},
    };
    for (int f = 0; f < 6; f++)
        quad(b, faces[f][0], faces[f][1], faces[f][2], faces[f][3]);
}

typedef struct sphere_params {
    double r;
    double sign;
    double theta_max;
} sphere_params;

/* u: azimuth, v: polar angle from the top (+y) down. */
static void sphere_point(const void *vp, double u, double v, float p[3],
                         float n[3])
{
    const sphere_params *s = vp;
    double phi = 2 * SHAPE_PI * u, th = SHAPE_PI * v;
    double d[3] = {sin(th) * cos(phi), cos(th), -sin(th) * sin(phi)};
    for (int k = 0; k < 3; k++) {
        p[k] = (float)(s->r * d[k]);
        n[k] = (float)(s->sign * d[k]);
    }
}

void shape_sphere(shape_builder *b, float radius, int segments, bool inside)
{
    sphere_params s = {radius, inside ? -1.0 : 1.0, 0};
    grid(b, sphere_point, &s, segments, segments / 2, inside);
}

typedef struct cylinder_params {
    double r, h, sign;
} cylinder_params;

static void cylinder_point(const void *vp, double u, double v, float p[3],
                           float n[3])
{
    const cylinder_params *c = vp;
    double phi = 2 * SHAPE_PI * u;
    double d[3] = {cos(phi), 0, -sin(phi)};
    p[0] = (float)(c->r * d[0]);
    p[1] = (float)(c->h * (0.5 - v));
    p[2] = (float)(c->r * d[2]);
    for (int k = 0; k < 3; k++)
        n[k] = (float)(c->sign * d[k]);
}

double shape_cylinder_rows(float radius, float height, int segments)
{
    double rows = ceil((double)segments * height / (2 * SHAPE_PI * radius));
    return rows >= 1 ? rows : isnan(rows) ? INFINITY : 1.0;
}

void shape_cylinder(shape_builder *b, float radius, float height, int segments,
                    bool inside)
{
    cylinder_params c = {radius, height, inside ? -1.0 : 1.0};
    /* bounded in double before the conversion (the scene refuses counts
       over SCENE_MAX_SHAPE_TRIANGLES first; this is the backstop) */
    double rows = shape_cylinder_rows(radius, height, segments);
    if (!(rows * segments * 2 <= SCENE_MAX_SHAPE_TRIANGLES)) {
        b->failed = true;
        return;
    }
    grid(b, cylinder_point, &c, segments, (int)rows, inside);
}

typedef struct torus_params {
    double major, minor;
} torus_params;

/* u: around the y axis, v: around the tube, starting at the outer equator. */
static void torus_point(const void *vp, double u, double v, float p[3],
                        float n[3])
{
    const torus_params *t = vp;
    double phi = 2 * SHAPE_PI * u, th = 2 * SHAPE_PI * v;
    double ring[3] = {cos(phi), 0, -sin(phi)};
    double d[3] = {cos(th) * ring[0], sin(th), cos(th) * ring[2]};
    for (int k = 0; k < 3; k++) {
        p[k] = (float)(t->major * ring[k] + t->minor * d[k]);
        n[k] = (float)d[k];
    }
}

void shape_torus(shape_builder *b, float major, float minor, int segments)
{
    torus_params t = {major, minor};
    int tube = segments / 2 > 8 ? segments / 2 : 8;
    grid(b, torus_point, &t, segments, tube, true);
}

/* v: polar angle from the lowest point up to the cut. */
static void bowl_point(const void *vp, double u, double v, float p[3],
                       float n[3])
{
    const sphere_params *s = vp;
    double phi = 2 * SHAPE_PI * u, th = s->theta_max * v;
    double d[3] = {sin(th) * cos(phi), -cos(th), -sin(th) * sin(phi)};
    for (int k = 0; k < 3; k++) {
        p[k] = (float)(s->r * d[k] + (k == 1 ? s->r : 0.0));
        n[k] = (float)-d[k];
    }
}

void shape_bowl(shape_builder *b, float radius, float depth, int segments)
{
    double c = 1.0 - (double)depth / radius;
    sphere_params s = {radius, -1.0, acos(c < -1 ? -1 : c)};
    grid(b, bowl_point, &s, segments, segments / 2, false);
}

/* An nu x nv grid of flat quads o + (i/nu) du + (j/nv) dv, du x dv along n. */
static void flat_grid(shape_builder *b, const float o[3], const float du[3],
                      const float dv[3], const float n[3], int nu, int nv)
{
    uint32_t base = b->mesh.vertex_count;
    for (int j = 0; j <= nv; j++)
        for (int i = 0; i <= nu; i++) {
            float p[3], fu = (float)i / (float)nu, fv = (float)j / (float)nv;
            for (int k = 0; k < 3; k++)
                p[k] = o[k] + fu * du[k] + fv * dv[k];
            shape_vertex(b, p, n);
        }
    uint32_t row = (uint32_t)nu + 1;
    for (uint32_t j = 0; j < (uint32_t)nv; j++)
        for (uint32_t i = 0; i < (uint32_t)nu; i++) {
            uint32_t a = base + j * row + i, c = a + row;
            shape_triangle(b, a, a + 1, c + 1);
            shape_triangle(b, a, c + 1, c);
        }
}

/* Cells per face side: vertices near the crease for per-vertex methods;
 * the faces are flat whatever the count. */
#define WEDGE_CELLS 8

void shape_wedge(shape_builder *b, float length, float extent, float angle)
{
    const float ca = (float)cos((double)angle), sa = (float)sin((double)angle);
    /* both faces reach the edge at u = 1 (floor) and u = 0 (second face)
     * with the same z expression, so the edge vertices coincide exactly */
    const float floor_o[3] = {-extent, 0, length / 2},
                floor_du[3] = {extent, 0, 0}, dv[3] = {0, 0, -length},
                floor_n[3] = {0, 1, 0};
    flat_grid(b, floor_o, floor_du, dv, floor_n, WEDGE_CELLS, WEDGE_CELLS);
    const float face_o[3] = {0, 0, length / 2},
                face_du[3] = {-ca * extent, sa * extent, 0},
                face_n[3] = {-sa, -ca, 0};
    flat_grid(b, face_o, face_du, dv, face_n, WEDGE_CELLS, WEDGE_CELLS);
}
