// view_diverge.frag - the viewer's false-colour displays (docs/DESIGN.md
// section 14): one channel of a value texture (kappa1 or kappa2 from
// curv_debug.frag, or the signed error AO - reference) through a diverging
// map, blue for -u_range, grey for 0, red for +u_range, clamped beyond.
// Implements no paper section or equation (a display, not AO); ui.cpp's
// legend and tests/test_viewer_display.c use the same three colours.
#include "common.glsl"

layout(binding = 4) uniform sampler2D u_value;
uniform int u_channel; // 0: .r, 1: .g
uniform float u_range; // the value at either end of the map, > 0

// Moreland's "cool to warm" end points and a light grey centre (sRGB, as
// written to PNG), chosen to stay readable for colour-blind viewers.
const vec3 DIVERGE_LOW = vec3(59.0, 76.0, 192.0) / 255.0;
const vec3 DIVERGE_MID = vec3(221.0, 221.0, 221.0) / 255.0;
const vec3 DIVERGE_HIGH = vec3(180.0, 4.0, 38.0) / 255.0;
// Background darker than shade.frag's grey so that the map's grey centre
// (zero) stands out from it.
const float DIVERGE_BACKGROUND = 0.08;

void main()
{
    ivec2 p = ivec2(gl_FragCoord.xy);
    if (cao_is_background(cao_depth(p))) {
        o_color = vec4(vec3(DIVERGE_BACKGROUND), 1.0);
        return;
    }
    vec2 v = texelFetch(u_value, p, 0).rg;
    float t = clamp((u_channel == 1 ? v.y : v.x) / u_range, -1.0, 1.0);
    vec3 c = t < 0.0 ? mix(DIVERGE_MID, DIVERGE_LOW, -t)
                     : mix(DIVERGE_MID, DIVERGE_HIGH, t);
    o_color = vec4(c, 1.0);
}
