/* shapes.h - analytic shapes tessellated into indexed triangles with exact
 * analytic normals per vertex, in local coordinates (centred on the origin,
 * y up; see README's scene schema). Also the growable mesh the scene
 * assembles. Internal to the scene component. */
#ifndef CURVAO_SHAPES_H
#define CURVAO_SHAPES_H

#include "scene.h"

typedef struct shape_builder {
    scene_mesh mesh;
    uint32_t vertex_cap, index_cap;
    bool failed; /* out of memory or over 2^32 indices */
} shape_builder;

uint32_t shape_vertex(shape_builder *b, const float p[3], const float n[3]);
void shape_triangle(shape_builder *b, uint32_t i0, uint32_t i1, uint32_t i2);

void shape_plane(shape_builder *b, float width, float depth);
void shape_box(shape_builder *b, const float size[3]);
void shape_sphere(shape_builder *b, float radius, int segments, bool inside);
/* The cylinder's rows along its height for `segments` around it (square
 * cells), computed in double: >= 1, +inf where it is not a number. */
double shape_cylinder_rows(float radius, float height, int segments);
/* Sets b->failed (and draws nothing) when the count would exceed
 * SCENE_MAX_SHAPE_TRIANGLES. */
void shape_cylinder(shape_builder *b, float radius, float height, int segments,
                    bool inside);
void shape_torus(shape_builder *b, float major, float minor, int segments);
/* The part of a sphere of `radius` below a cut `depth` above its lowest
 * point, which sits at the origin; normals point into the sphere (up). */
void shape_bowl(shape_builder *b, float radius, float depth, int segments);
/* A crease: two flat rectangular faces `length` long along the edge (the z
 * axis, centred on the origin) and `extent` wide. The first lies on y = 0,
 * x in [-extent, 0], normal +y; the second rises from the edge toward
 * (-cos a, sin a, 0) at the interior opening angle a (radians, (0, pi]),
 * normal (-sin a, -cos a, 0), into the wedge. Flat normals, no vertex shared
 * between the faces (the edge vertices coincide exactly). */
void shape_wedge(shape_builder *b, float length, float extent, float angle);

#endif
