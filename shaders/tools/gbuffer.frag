// gbuffer.frag - writes the G-buffer: view-space unit normal facing the
// camera (RGBA32F: docs/DESIGN.md section 3 measured 8-bit normals at 12-29 %
// curvature error, and fp16 costs up to ~8 % with 1-px taps on gentle
// curvature), linear view depth (R32F), and only if the run needs them
// albedo and per-vertex curvature.
in vec3 v_view_pos;
in vec3 v_view_normal;
#ifdef CAO_GBUF_CURVATURE
in vec2 v_curvature;
#endif
uniform vec3 u_albedo;
uniform mat4 u_proj; // as in gbuffer.vert: P[2][3] = 0 means orthographic

layout(location = 0) out vec4 o_normal;
layout(location = 1) out float o_depth;
#ifdef CAO_GBUF_ALBEDO
layout(location = CAO_GBUF_ALBEDO) out vec4 o_albedo;
#endif
#ifdef CAO_GBUF_CURVATURE
layout(location = CAO_GBUF_CURVATURE) out vec2 o_curvature;
#endif

void main()
{
    vec3 n = normalize(v_view_normal);
    // Seen from behind, the surface faces the other way: flip the normal so
    // it faces the camera (docs/DESIGN.md section 1). The side is the
    // triangle's: its plane's normal (from the position's screen
    // derivatives) turned toward the camera, and the shading normal flipped
    // when it lies on the other side of that plane. Departure from the first
    // version, which flipped the shading normal whenever it faced away from
    // the eye: at a silhouette the interpolated normal of a triangle that
    // faces the camera can face slightly away, and negating it made a normal
    // that points into the surface (Suzanne's top row; docs/DESIGN.md 10.5).
    // The camera is along -v_view_pos, or along +Z for parallel
    // (orthographic) rays.
    vec3 to_eye = u_proj[2][3] == 0.0 ? vec3(0.0, 0.0, 1.0) : -v_view_pos;
    vec3 ng = cross(dFdx(v_view_pos), dFdy(v_view_pos));
    // A triangle seen exactly edge-on has no plane to go by: the eye decides.
    vec3 side = dot(ng, ng) > 0.0 ? ng * sign(dot(ng, to_eye)) : to_eye;
    bool flipped = dot(n, side) < 0.0;
    if (flipped)
        n = -n;
    o_normal = vec4(n, 1.0);
    o_depth = -v_view_pos.z;
#ifdef CAO_GBUF_ALBEDO
    o_albedo = vec4(u_albedo, 1.0);
#endif
#ifdef CAO_GBUF_CURVATURE
    // Concave along n is convex along -n: a flip negates and swaps kappas.
    o_curvature = flipped ? -v_curvature.yx : v_curvature;
#endif
}
