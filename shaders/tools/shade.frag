// shade.frag - the tools' composite: Lambert diffuse under a fixed light
// (the paper's figures 6-7 left), times AO when an AO texture is bound
// (figures 6-7 right). Not part of any AO method.
#include "common.glsl"

layout(binding = 2) uniform sampler2D u_albedo;
#ifdef CAO_SHADE_AO
layout(binding = 3) uniform sampler2D u_ao;
#endif

// Light from the upper left, in front (view space), and a sky term so that
// AO shows in the shadowed parts too; background is a neutral grey.
const vec3 SHADE_LIGHT_DIR = vec3(-0.45, 0.7, 0.55);
const float SHADE_AMBIENT = 0.35;
const float SHADE_BACKGROUND = 0.25;

void main()
{
    ivec2 p = ivec2(gl_FragCoord.xy);
    float d = cao_depth(p);
    if (cao_is_background(d)) {
        o_color = vec4(vec3(SHADE_BACKGROUND), 1.0);
        return;
    }
    vec3 n = cao_normal(p);
    float lambert = max(dot(n, normalize(SHADE_LIGHT_DIR)), 0.0);
    float ao = 1.0;
#ifdef CAO_SHADE_AO
    ao = texelFetch(u_ao, p, 0).r;
#endif
    vec3 albedo = texelFetch(u_albedo, p, 0).rgb;
    o_color = vec4(
        albedo * (SHADE_AMBIENT + (1.0 - SHADE_AMBIENT) * lambert) * ao, 1.0);
}
