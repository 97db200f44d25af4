// gbuffer.vert - deferred G-buffer: view-space position and normal per
// vertex (and, in runs that rasterise per-vertex curvature, kappa1/kappa2).
layout(location = 0) in vec3 a_position; // world space
layout(location = 1) in vec3 a_normal;   // world space, unit
#ifdef CAO_GBUF_CURVATURE
layout(location = 2) in vec2 a_curvature; // kappa1 >= kappa2, world units^-1
out vec2 v_curvature;
#endif
uniform mat4 u_view;
uniform mat4 u_proj;
out vec3 v_view_pos;
out vec3 v_view_normal;

void main()
{
    vec4 p = u_view * vec4(a_position, 1.0);
    v_view_pos = p.xyz;
    // The view matrix is rigid (lookAt), so it rotates normals as well.
    v_view_normal = mat3(u_view) * a_normal;
#ifdef CAO_GBUF_CURVATURE
    v_curvature = a_curvature;
#endif
    gl_Position = u_proj * p;
}
