// upsample_ao.frag - full-size AO from the half-size AO of resolution_scale
// 0.5 (docs/DESIGN.md 11.2), guided by the full-size depth and normals.
//
// Implements joint bilateral upsampling (Kopf, Cohen, Lischinski,
// Uyttendaele, SIGGRAPH 2007), in the depth-and-normal-aware form SSAO
// implementations use: the four nearest half-size samples with their
// bilinear weights, times a range weight that falls off with the distance
// between the two tangent planes (a sample on another surface gets none) and
// with the angle between the normals (a sample on the other face of a
// crease gets little).
// Departures, labelled: the geometric distance is the larger of the two
// point-to-tangent-plane distances, relative to depth (unit-free, and zero
// along any plane however slanted, where a depth difference is not); where
// every weight vanishes (a full-size pixel on a surface no half-size sample
// kept) the sample nearest in that distance gives the AO alone.
// Background: AO = 1.
#include "common.glsl"

// A relative plane distance of 1 % halves the weight, 3 % leaves 2^-9: a
// smooth surface's neighbours half a pixel apart stay far below it, depth
// steps at silhouettes are above 5 % (docs/DESIGN.md 3).
#define CAO_UPSAMPLE_DEPTH_TOLERANCE 0.01
// cos^8: 25 degrees between normals halves a weight, a 90-degree crease
// removes it.
#define CAO_UPSAMPLE_NORMAL_POWER 8.0

layout(binding = 2) uniform sampler2D u_half_ao;
layout(binding = 3) uniform sampler2D u_half_geometry; // normal .xyz, depth .w

void main()
{
    ivec2 p = ivec2(gl_FragCoord.xy);
    float d = cao_depth(p);
    if (cao_is_background(d)) {
        cao_write_ao(1.0);
        return;
    }
    vec3 n = cao_normal(p);
    vec3 c = cao_view_pos_at(p, d);
    ivec2 hs = textureSize(u_half_ao, 0);
    vec2 hpos = (vec2(p) + 0.5) * vec2(hs) / vec2(u_size) - 0.5;
    ivec2 h0 = ivec2(floor(hpos));
    vec2 f = hpos - vec2(h0);
    float sum = 0.0, wsum = 0.0, nearest = 1e30, nearest_ao = 1.0;
    for (int i = 0; i < 4; i++) {
        ivec2 o = ivec2(i & 1, i >> 1);
        ivec2 q = clamp(h0 + o, ivec2(0), hs - 1);
        vec4 g = texelFetch(u_half_geometry, q, 0);
        if (cao_is_background(g.w))
            continue;
        vec2 ndc = (vec2(q) + 0.5) / vec2(hs) * 2.0 - 1.0;
        vec3 s = vec3((ndc + u_proj.zw) * g.w / u_proj.xy, -g.w);
        float dist = max(abs(dot(n, s - c)), abs(dot(g.xyz, c - s))) / d;
        float ao = texelFetch(u_half_ao, q, 0).r;
        if (dist < nearest) {
            nearest = dist;
            nearest_ao = ao;
        }
        vec2 b = mix(1.0 - f, f, vec2(o));
        float r = dist / CAO_UPSAMPLE_DEPTH_TOLERANCE;
        float w = b.x * b.y * exp2(-r * r) *
                  pow(max(dot(n, g.xyz), 0.0), CAO_UPSAMPLE_NORMAL_POWER);
        sum += w * ao;
        wsum += w;
    }
    cao_write_ao(wsum > 1e-4 ? sum / wsum : nearest_ao);
}
