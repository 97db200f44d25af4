/* scene_camera.h - the "camera" object of a scene file (scene_camera.c).
 * Internal to the scene component; scene_view_matrix and scene_proj_matrix
 * are declared in scene.h. */
#ifndef CURVAO_SCENE_CAMERA_H
#define CURVAO_SCENE_CAMERA_H

#include "scene_json.h"

/* root's required "camera": eye, target, up (default 0 1 0), fov_y_deg in
 * (0, 180), near < far, a finite, non-degenerate basis. */
bool scene_parse_camera(const sj_ctx *c, const cJSON *root, scene_camera *cam);
/* NULL when cam's basis (target - eye, its cross with up, the view matrix)
 * is finite and non-degenerate on the floats used; else what was expected.
 * The still camera and every key of a camera path are held to it. */
const char *scene_camera_basis_problem(const scene_camera *cam);

#endif
