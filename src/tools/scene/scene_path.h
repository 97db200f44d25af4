/* scene_path.h - the scene file's optional "camera_path" (scene_path.c).
 * Internal to the scene component; scene_has_path, scene_path_duration and
 * scene_camera_at are declared in scene.h. */
#ifndef CURVAO_SCENE_PATH_H
#define CURVAO_SCENE_PATH_H

#include "scene_json.h"

/* root's optional "camera_path": exactly one of "keyframes" (2 to
 * SCENE_PATH_MAX_KEYS keys {t, eye, target}, t strictly increasing) or
 * "orbit" {center, radius, height, seconds, start_deg, turns}. Every camera
 * on the path is still's with eye and target replaced and must pass the
 * still camera's basis checks. Keys are allocated into out->keys (freed by
 * scene_path_free, also on failure). Absent: out->kind = SCENE_PATH_NONE. */
bool scene_parse_path(const sj_ctx *c, const cJSON *root,
                      const scene_camera *still, scene_path *out);
void scene_path_free(scene_path *p);

#endif
