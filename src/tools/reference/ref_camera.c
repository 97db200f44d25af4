/* ref_camera.c - the reference's primary rays (ref_internal.h): the
 * camera from the rasteriser's own matrices, and the ray through a pixel
 * centre, perspective or orthographic. */
#include "ref_internal.h"

/* From the same matrices the rasteriser uses, so both see the same rays. */
void ref_camera_from_scene(const scene_camera *c, int w, int h, ref_camera *out)
{
    float v[16], p[16];
    scene_view_matrix(c, v);
    scene_proj_matrix(c, w, h, p);
    for (int i = 0; i < 3; i++) {
        out->eye[i] = c->eye[i];
        out->right[i] = v[i * 4 + 0];
        out->up[i] = v[i * 4 + 1];
        out->fwd[i] = -(double)v[i * 4 + 2];
    }
    out->sx = 1.0 / (double)p[0];
    out->sy = 1.0 / (double)p[5];
    out->ox = (double)p[8];
    out->oy = (double)p[9];
    out->ortho = c->projection == SCENE_ORTHOGRAPHIC;
    out->tx = (double)p[12];
    out->ty = (double)p[13];
    out->near_z = c->near_z;
    out->far_z = c->far_z;
}

/* World-space origin and direction of the primary ray through pixel (x, y),
 * the direction's forward component exactly 1 (so t is linear depth): from
 * the eye for a perspective camera; parallel rays from the camera's plane
 * for an orthographic one (view x = (ndc_x - P[3][0]) / P[0][0]), as the
 * rasteriser's matrix maps them. */
void ref_camera_ray(const ref_camera *c, int x, int y, int w, int h,
                    double org[3], double d[3])
{
    double ndc_x = (2.0 * x + 1.0) / (double)w - 1.0;
    double ndc_y = 1.0 - (2.0 * y + 1.0) / (double)h;
    double vx = (ndc_x + c->ox) * c->sx, vy = (ndc_y + c->oy) * c->sy;
    double px = 0, py = 0;
    if (c->ortho) {
        px = (ndc_x - c->tx) * c->sx;
        py = (ndc_y - c->ty) * c->sy;
        vx = c->ox * c->sx;
        vy = c->oy * c->sy;
    }
    for (int i = 0; i < 3; i++) {
        org[i] = (double)c->eye[i] + px * c->right[i] + py * c->up[i];
        d[i] = c->fwd[i] + vx * c->right[i] + vy * c->up[i];
    }
}
