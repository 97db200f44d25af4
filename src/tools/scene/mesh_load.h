/* mesh_load.h - triangle meshes from files through assimp's C API (any
 * format assimp reads; .gz files are inflated in memory first, with the
 * inner extension as the format hint). Internal to the scene component. */
#ifndef CURVAO_MESH_LOAD_H
#define CURVAO_MESH_LOAD_H

#include "shapes.h"

/* Appends the mesh to b, centred on its bounding-box centre and scaled so
 * the box diagonal is `fit` (0: unscaled). On failure returns false with a
 * reason in why. */
bool mesh_load(shape_builder *b, const char *path, float fit, char *why,
               size_t whylen);

#endif
