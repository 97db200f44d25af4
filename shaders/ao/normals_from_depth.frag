// normals_from_depth.frag - view-space normals from linear depth alone, for
// frames that give no normal texture (cao_frame.normal_texture = 0;
// docs/DESIGN.md 13.1).
//
// Implements the usual screen-space reconstruction (as in XeGTAO's and
// Wronski's write-ups): per pixel its view position P from depth, per axis
// the tangent to the neighbour whose depth differs least from the pixel's
// (the smaller slope), n = normalize(t_x x t_y) turned to face the camera.
// Choosing the side per axis keeps a silhouette or a crease from bending the
// normal: the far side of a depth step, or the other face of a crease, is
// the side with the larger step. Exact on planes.
// Departures, labelled: where the two steps of an axis agree
// (CAO_NORMALS_SAME_SURFACE) the tangent is the central difference of both
// neighbours - second-order accurate on curved surfaces, where a one-sided
// difference is off by half the angle a pixel subtends at the centre of
// curvature (over 1 degree on a sphere 2 px from its silhouette); a
// neighbour that is background or outside the image is never used; a pixel
// with no usable neighbour on an axis (a 1-px wire) gets the normal facing
// the camera, -P / |P|.
// Writes RGBA16F: normal .xyz, 0 in .w; background pixels (0, 0, 1, 0).
#include "common.glsl"

// The two depth steps of an axis belong to one smooth surface when they
// differ by at most half the larger: a sphere's steps differ by a quarter
// 2 px inside its silhouette and by a half 1 px inside, while a crease or a
// silhouette changes the step by its whole size or more.
#define CAO_NORMALS_SAME_SURFACE 0.5

// The tangent along axis: central where both steps agree, else from the
// neighbour with the smaller depth step; zero when both are background.
vec3 cao_tangent(ivec2 p, vec3 centre, float d, ivec2 axis)
{
    float dm = cao_depth(p - axis); // 0 outside the image
    float dp = cao_depth(p + axis);
    bool use_m = !cao_is_background(dm);
    bool use_p = !cao_is_background(dp);
    if (use_m && use_p) {
        float a = d - dm, b = dp - d;
        if (abs(b - a) <= CAO_NORMALS_SAME_SURFACE * max(abs(a), abs(b)))
            return 0.5 * (cao_view_pos_at(p + axis, dp) -
                          cao_view_pos_at(p - axis, dm));
        use_p = abs(b) < abs(a);
        use_m = !use_p;
    }
    if (use_p)
        return cao_view_pos_at(p + axis, dp) - centre;
    if (use_m)
        return centre - cao_view_pos_at(p - axis, dm);
    return vec3(0.0);
}

void main()
{
    ivec2 p = ivec2(gl_FragCoord.xy);
    float d = cao_depth(p);
    if (cao_is_background(d)) {
        o_color = vec4(0.0, 0.0, 1.0, 0.0);
        return;
    }
    vec3 c = cao_view_pos_at(p, d);
    vec3 n = cross(cao_tangent(p, c, d, ivec2(1, 0)),
                   cao_tangent(p, c, d, ivec2(0, 1)));
    float l2 = dot(n, n);
    // 1e-30 of |P|^4: a cross product of two tangents that vanish or are
    // parallel (a grazing wire) carries no direction.
    if (!(l2 > 1e-30 * dot(c, c) * dot(c, c)) || isinf(l2))
        n = -c;
    n = normalize(n);
    if (dot(n, c) > 0.0)
        n = -n; // facing the camera (docs/DESIGN.md 1)
    o_color = vec4(n, 0.0);
}
