// linearize.frag - hardware depth to linear view depth: the prefilter pass
// that runs only for frames with CAO_DEPTH_HARDWARE (docs/DESIGN.md 11).
// Not from the paper, which takes linear depth: the inverse of the
// projection's z and w rows, one formula for standard and reverse-Z, finite
// and infinite far, perspective and orthographic projections. With view
// z = -d, z_clip = P[2][2] z + P[3][2] and w_clip = P[2][3] z + P[3][3], so
//   z_ndc = zero_to_one ? z_window : 2 z_window - 1
//   d = (z_ndc P[3][3] - P[3][2]) / (z_ndc P[2][3] - P[2][2]).
// Background (0 out): the window depth the buffer was cleared to at the far
// end (u_far_window: 1, or 0 where proj maps far to 0, as reverse-Z does),
// and any d that is not a positive finite number (beyond an infinite far).
// Self-contained: it reads the caller's depth buffer on unit 0, not the
// linear depth common.glsl describes.
layout(binding = 0) uniform sampler2D u_hw_depth; // window depth in .r
uniform vec4 u_depth_rows;   // (P[2][2], P[3][2], P[2][3], P[3][3])
uniform float u_zero_to_one; // nonzero: glClipControl(..., GL_ZERO_TO_ONE)
uniform float u_far_window;  // window depth of the far plane, 0 or 1

layout(location = 0) out vec4 o_color;

void main()
{
    float zw = texelFetch(u_hw_depth, ivec2(gl_FragCoord.xy), 0).r;
    float zn = u_zero_to_one != 0.0 ? zw : 2.0 * zw - 1.0;
    float d = (zn * u_depth_rows.w - u_depth_rows.y) /
              (zn * u_depth_rows.z - u_depth_rows.x);
    bool background = zw == u_far_window || !(d > 0.0) || isinf(d);
    o_color = vec4(background ? 0.0 : d);
}
