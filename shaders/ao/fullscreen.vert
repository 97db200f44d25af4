// fullscreen.vert - one triangle covering the viewport, from gl_VertexID
// (no vertex buffer). Every full-screen pass uses it.
//
// It lies on the far plane (window depth 1): with the G-buffer's depth
// buffer attached and GL_GREATER, only pixels that hold geometry (depth < 1)
// reach the fragment shader, so background costs no shading at all - also on
// llvmpipe, which evaluates both sides of a branch and so gains nothing from
// an early return.
void main()
{
    vec2 p = vec2(float((gl_VertexID << 1) & 2), float(gl_VertexID & 2));
    gl_Position = vec4(p * 2.0 - 1.0, 1.0, 1.0);
}
