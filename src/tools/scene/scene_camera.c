/* scene_camera.c - the scene file's "camera" object: its keys, ranges and
 * the checks on the derived camera basis; the view and projection matrices.
 * Internal to the scene component (scene_camera.h). */
#include "scene_camera.h"

#include <cglm/cglm.h>
#include <math.h>
#include <string.h>

/* "projection": "perspective" (default) or "orthographic" with "height",
 * the world-space height of the view volume. An orthographic camera has no
 * field of view: "fov_y_deg" with it is an error (it would be silently
 * ignored otherwise), as is "height" with a perspective one. */
static bool scene_parse_projection(const sj_ctx *c, const cJSON *o,
                                   scene_camera *cam)
{
    const char *name = NULL;
    if (!sj_string(c, o, "projection", "camera", false, &name))
        return false;
    bool has_fov = cJSON_GetObjectItemCaseSensitive(o, "fov_y_deg") != NULL;
    bool has_height = cJSON_GetObjectItemCaseSensitive(o, "height") != NULL;
    if (!name || strcmp(name, "perspective") == 0) {
        cam->projection = SCENE_PERSPECTIVE;
        if (has_height)
            return sj_fail(c, "camera.height",
                           "only for \"projection\": \"orthographic\" "
                           "(a perspective camera has fov_y_deg)");
        return true;
    }
    if (strcmp(name, "orthographic") != 0)
        return sj_fail(c, "camera.projection",
                       "expected \"perspective\" or \"orthographic\", got "
                       "\"%s\"",
                       name);
    cam->projection = SCENE_ORTHOGRAPHIC;
    if (has_fov)
        return sj_fail(c, "camera.fov_y_deg",
                       "not used by an orthographic camera: remove it (the "
                       "view's size is \"height\")");
    cam->fov_y_deg = 45; /* unused; keeps the perspective range check */
    return sj_number(c, o, "height", "camera", true, 0, 0, SCENE_MAX_COORD,
                     true, &cam->ortho_height);
}

bool scene_parse_camera(const sj_ctx *c, const cJSON *root, scene_camera *cam)
{
    static const char *const keys[] = {"eye",        "target", "up",
                                       "fov_y_deg",  "near",   "far",
                                       "projection", "height", NULL};
    static const float up[3] = {0, 1, 0};
    const cJSON *o;
    if (!sj_object(c, root, "camera", "", true, &o) ||
        !sj_only_keys(c, o, "camera", keys) ||
        !sj_vec(c, o, "eye", "camera", true, 3, NULL, -SCENE_MAX_COORD,
                SCENE_MAX_COORD, cam->eye) ||
        !sj_vec(c, o, "target", "camera", true, 3, NULL, -SCENE_MAX_COORD,
                SCENE_MAX_COORD, cam->target) ||
        !sj_vec(c, o, "up", "camera", false, 3, up, -SCENE_MAX_COORD,
                SCENE_MAX_COORD, cam->up) ||
        /* its open interval (0, 180) is checked below; the lower bound here
           only makes a subnormal's message say what it is */
        !sj_number(c, o, "fov_y_deg", "camera", false, 45, 0, 1e30, false,
                   &cam->fov_y_deg) ||
        !sj_number(c, o, "near", "camera", false, 0.05, 0, SCENE_MAX_COORD,
                   true, &cam->near_z) ||
        !sj_number(c, o, "far", "camera", false, 100, 0, SCENE_MAX_COORD, true,
                   &cam->far_z))
        return false;
    if (!scene_parse_projection(c, o, cam))
        return false;
    if (!(cam->fov_y_deg > 0 && cam->fov_y_deg < 180))
        return sj_fail(c, "camera.fov_y_deg",
                       "expected a number in (0, 180), got %g",
                       (double)cam->fov_y_deg);
    if (cam->near_z >= cam->far_z)
        return sj_fail(c, "camera.near",
                       "expected near < far, got near %g >= far %g",
                       (double)cam->near_z, (double)cam->far_z);
    const char *why = scene_camera_basis_problem(cam);
    return why ? sj_fail(c, "camera", "%s", why) : true;
}

const char *scene_camera_basis_problem(const scene_camera *cam)
{
    /* Derived quantities, on the floats used: the view direction and the
       camera basis must be finite and non-degenerate. */
    vec3 fwd, side;
    glm_vec3_sub((float *)cam->target, (float *)cam->eye, fwd);
    glm_vec3_cross(fwd, (float *)cam->up, side);
    float nf = glm_vec3_norm(fwd), ns = glm_vec3_norm(side);
    if (!isfinite(nf) || !isfinite(ns) || !(nf > 0) || !(ns > 0))
        return "expected eye != target (target - eye finite and non-zero) "
               "and up not parallel to the view direction";
    float view[16];
    scene_view_matrix(cam, view);
    for (int k = 0; k < 16; k++)
        if (!isfinite(view[k]))
            return "expected a finite camera basis from eye, target and up";
    return NULL;
}

void scene_view_matrix(const scene_camera *cam, float out[16])
{
    vec3 eye, target, up;
    glm_vec3_copy((float *)cam->eye, eye);
    glm_vec3_copy((float *)cam->target, target);
    glm_vec3_copy((float *)cam->up, up);
    mat4 m; /* cglm wants 16-byte alignment; out need not have it */
    glm_lookat(eye, target, up, m);
    memcpy(out, m, sizeof m);
}

void scene_proj_matrix(const scene_camera *cam, int width, int height,
                       float out[16])
{
    mat4 m;
    float aspect = (float)width / (float)height;
    if (cam->projection == SCENE_ORTHOGRAPHIC) {
        float hh = 0.5f * cam->ortho_height, hw = hh * aspect;
        glm_ortho(-hw, hw, -hh, hh, cam->near_z, cam->far_z, m);
    } else {
        glm_perspective(glm_rad(cam->fov_y_deg), aspect, cam->near_z,
                        cam->far_z, m);
    }
    memcpy(out, m, sizeof m);
}
