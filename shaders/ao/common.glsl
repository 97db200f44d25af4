// common.glsl - G-buffer access shared by every AO pass.
//
// Prepended (after "#version 450 core" and the pass's #defines) to every
// full-screen fragment shader by the library; the build validates each pass
// with exactly that concatenation. Conventions: docs/DESIGN.md section 1 - view
// space right-handed, camera looking down -Z, linear depth = distance along
// -Z (> 0), 0 = background. Normals unit, view space, facing the camera.

#include "cao_constants.h"

// Texture units: 0 depth, 1 normals, 2 and 3 per pass (curvature, noise,
// the AO being blurred). Fixed bindings keep the C side free of lookups.
layout(binding = 0) uniform sampler2D u_depth;  // R32F linear view depth
layout(binding = 1) uniform sampler2D u_normal; // RGBA16F normal in .xyz
uniform vec4 u_proj;    // projection (P[0][0], P[1][1], P[2][0], P[2][1])
uniform vec4 u_proj2;   // projection (P[3][0], P[3][1], P[2][3], P[3][3])
uniform ivec2 u_size;   // G-buffer size in pixels
uniform float u_radius; // AO radius R, world units

layout(location = 0) out vec4 o_color;

// The largest finite float: x <= it is false for +Inf and NaN.
#define CAO_FLOAT_MAX 3.4028235e38

bool cao_is_background(float d)
{
    // NaN and Inf depths are treated as background, never propagated: both
    // comparisons are false for NaN, and +Inf exceeds the largest float.
    return !(d > 0.0 && d <= CAO_FLOAT_MAX);
}

bool cao_in_image(ivec2 p)
{
    return all(greaterThanEqual(p, ivec2(0))) && all(lessThan(p, u_size));
}

// Linear depth at a pixel; 0 outside the image.
float cao_depth(ivec2 p)
{
    return cao_in_image(p) ? texelFetch(u_depth, p, 0).r : 0.0;
}

// The linear depths of the 2x2 block whose lowest texel is q, from one
// textureGather (four texel fetches cost four times as much on llvmpipe),
// in block order: index x + 2 y of the texel's offset from q, where the
// gather's own order is (0,1), (1,1), (1,0), (0,0). Not checked against
// the image: a texel outside it reads as the texture's wrap mode gives it,
// so a caller that can reach one tests cao_in_image as cao_depth does.
vec4 cao_depth_block(ivec2 q)
{
    return textureGather(u_depth, vec2(q + 1) / vec2(u_size), 0).wzxy;
}

// n scaled to unit length; a zero-length, infinite or NaN n becomes +Z
// (facing the camera) so that no pass divides by its length.
vec3 cao_unit_or_z(vec3 n)
{
    float l2 = dot(n, n);
    if (!(l2 > 1e-12 && l2 <= CAO_FLOAT_MAX)) // NaN and Inf too
        return vec3(0.0, 0.0, 1.0);
    return n * inversesqrt(l2);
}

// Unit view-space normal of a pixel (cao_unit_or_z of the G-buffer's).
vec3 cao_normal(ivec2 p)
{
    return cao_unit_or_z(texelFetch(u_normal, p, 0).xyz);
}

// Clip w of a view-space point at linear depth d: P[2][3] z + P[3][3] with
// z = -d; d for a perspective projection, 1 for an orthographic one
// (docs/DESIGN.md 11).
float cao_clip_w(float d)
{
    return u_proj2.w - u_proj2.z * d;
}

// View-space position of a pixel centre at linear depth d, for perspective
// and orthographic projections alike (docs/DESIGN.md 11):
// x_view = (ndc_x w + P[2][0] d - P[3][0]) / P[0][0], likewise y; z = -d.
// Perspective (w = d, P[3][0] = 0): (ndc_x + P[2][0]) d / P[0][0].
vec3 cao_view_pos(vec2 pixel_centre, float d)
{
    vec2 ndc = pixel_centre / vec2(u_size) * 2.0 - 1.0;
    return vec3((ndc * cao_clip_w(d) + u_proj.zw * d - u_proj2.xy) / u_proj.xy,
                -d);
}

// The view ray of a pixel centre: cao_view_pos is affine in d, so the
// point at depth d is origin + d * direction. Perspective: origin 0 (the
// eye), direction the point at depth 1; orthographic: origin on the near
// side at depth 0, direction (0, 0, -1). The direction's z is -1.
vec3 cao_view_ray_origin(vec2 pixel_centre)
{
    return cao_view_pos(pixel_centre, 0.0);
}

vec3 cao_view_ray_dir(vec2 pixel_centre)
{
    return cao_view_pos(pixel_centre, 1.0) - cao_view_pos(pixel_centre, 0.0);
}

// Unit vector from a view-space point toward the camera: -P/|P| for a
// perspective projection, +Z for an orthographic one.
vec3 cao_to_eye_at(ivec2 p)
{
    return -normalize(cao_view_ray_dir(vec2(p) + 0.5));
}

vec3 cao_view_pos_at(ivec2 p, float d)
{
    return cao_view_pos(vec2(p) + 0.5, d);
}

// Projected length in pixels of a world-space length at depth d (vertical);
// independent of d for an orthographic projection (clip w = 1).
float cao_pixels_per_unit(float d)
{
    return 0.5 * float(u_size.y) * u_proj.y / cao_clip_w(d);
}

// Pixels along each screen axis from pixel p to where its tangent plane
// (view position pc, normal nc) is dist away, in [1, max_px]: the view ray
// through the neighbouring pixel centre meets the plane at L per pixel
// (foreshortening: a floor seen at a grazing angle covers far more than
// dist per pixel vertically, and a screen-space step would overshoot it).
ivec2 cao_plane_pixels(ivec2 p, vec3 pc, vec3 nc, float dist, int max_px)
{
    ivec2 px;
    for (int a = 0; a < 2; ++a) {
        // The view ray (origin o, direction ray) of the neighbour: from the
        // eye, or parallel when orthographic.
        vec2 q = vec2(p) + 0.5 + (a == 0 ? vec2(1.0, 0.0) : vec2(0.0, 1.0));
        vec3 o = cao_view_ray_origin(q), ray = cao_view_ray_dir(q);
        float t = dot(nc, pc - o) /
                  dot(nc, ray); // the plane through pc along that ray
        float len = t > 0.0 ? length(o + ray * t - pc) : 0.0;
        float n = len > 0.0 ? dist / len : float(max_px);
        px[a] = int(clamp(n, 1.0, float(max_px)) + 0.5);
    }
    return px;
}

// Whether v, from a pixel, rises off the pixel's tangent plane (unit normal
// n) by more than the crease angle as seen from the pixel (CAO_CREASE_SIN):
// the test curv's fit uses (on either side) to tell another surface from a
// curved one, and its crease term (above) to tell a raised face from the
// pixel's own plane. No division: v may be zero.
bool cao_rises_off_plane(vec3 n, vec3 v)
{
    return dot(n, v) > CAO_CREASE_SIN * length(v);
}

// One tap of a curvature pass: its depth, view position and normal, read
// once and shared by the terms that use it (curv.frag, crease.glsl).
struct cao_tap {
    bool valid;  // geometry, inside the image
    float depth; // linear depth
    vec3 pos;    // view position
    vec3 n;      // unit normal
    bool mixed;  // half-size normals: the mean of a crease's two faces
                 // (downsample_normal.frag's .w; curv.frag reads it)
};

cao_tap cao_read_tap(ivec2 q)
{
    float dq = cao_depth(q); // 0 outside the image
    if (cao_is_background(dq))
        return cao_tap(false, 0.0, vec3(0.0), vec3(0.0, 0.0, 1.0), false);
    vec4 n = texelFetch(u_normal, q, 0);
    return cao_tap(true, dq, cao_view_pos_at(q, dq), cao_unit_or_z(n.xyz),
                   n.w > 0.5);
}

// The four taps step pixels from p along the screen axes: +x, -x, +y, -y
// (the curvature fit's, which the crease pass reads again as its near taps).
void cao_read_cross(ivec2 p, int step, out cao_tap near[4])
{
    near[0] = cao_read_tap(p + ivec2(step, 0));
    near[1] = cao_read_tap(p - ivec2(step, 0));
    near[2] = cao_read_tap(p + ivec2(0, step));
    near[3] = cao_read_tap(p - ivec2(0, step));
}

void cao_write_ao(float ao)
{
    // Finite and in [0,1] whatever happened upstream.
    o_color = vec4(isnan(ao) ? 1.0 : clamp(ao, 0.0, 1.0));
}
