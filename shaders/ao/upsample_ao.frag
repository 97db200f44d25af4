// upsample_ao.frag - full-size AO from the half-size AO of resolution_scale
// 0.5 (docs/DESIGN.md 13.2), guided by the full-size depth and normals.
//
// Implements joint bilateral upsampling (Kopf, Cohen, Lischinski,
// Uyttendaele, SIGGRAPH 2007), in the depth-aware form SSAO implementations
// use: the four nearest half-size samples with their bilinear weights, times
// a range weight that falls off with the sample's distance from the
// full-size pixel's tangent plane (a sample on another surface gets none).
// Departures, labelled: the distance is to the tangent plane, relative to
// depth (unit-free, and zero along any plane however slanted, where a depth
// difference is not); where every weight vanishes (a full-size pixel on a
// surface no half-size sample kept) the sample nearest to that plane gives
// the AO alone. The four samples come from two textureGather calls, so the
// pass reads four texels per pixel (llvmpipe's cost is in the fetches).
// Background: AO = 1.
//
// With CAO_UPSAMPLE_BILINEAR: the bilinear interpolation alone, for the
// tiles whose half-size depth upsample_classify.frag found to be one smooth
// surface (docs/DESIGN.md 13.5). There the samples lie on one plane with
// the pixel to within a few CAO_UPSAMPLE_PLANAR_TOL of depth, where the
// range weights are near 1 (within 6 % for one such step); leaving them out
// saves the normal's fetch, the second gather and their arithmetic, half
// of the pass on llvmpipe.
// With CAO_UPSAMPLE_DEPTH_TESTED too (the program for frames with a
// z-buffer, whose depth test has left out the background): not even the
// depth is read.
#include "common.glsl"

// A relative plane distance of 1 % halves the weight, 3 % leaves 2^-9: a
// smooth surface's samples half a pixel away stay far below it, depth steps
// at silhouettes are above 5 % (docs/DESIGN.md 3).
#define CAO_UPSAMPLE_DEPTH_TOLERANCE 0.01

layout(binding = 2) uniform sampler2D u_half_ao;
layout(binding = 3) uniform sampler2D u_half_depth; // R32F, 0 = background

void main()
{
    ivec2 p = ivec2(gl_FragCoord.xy);
#if !defined(CAO_UPSAMPLE_BILINEAR) || !defined(CAO_UPSAMPLE_DEPTH_TESTED)
    float d = cao_depth(p);
    if (cao_is_background(d)) {
        cao_write_ao(1.0);
        return;
    }
#endif
    vec2 hs = vec2(textureSize(u_half_ao, 0));
    vec2 hpos = (vec2(p) + 0.5) * hs / vec2(u_size) - 0.5;
    vec2 h0 = floor(hpos);
    vec2 f = hpos - h0;
    // textureGather's order: (0,1), (1,1), (1,0), (0,0) from h0.
    vec2 uv = (h0 + 1.0) / hs;
    vec4 ao = textureGather(u_half_ao, uv, 0);
    const vec4 ox = vec4(0.0, 1.0, 1.0, 0.0), oy = vec4(1.0, 1.0, 0.0, 0.0);
    vec4 bilinear = mix(vec4(1.0 - f.x), vec4(f.x), ox) *
                    mix(vec4(1.0 - f.y), vec4(f.y), oy);
#ifdef CAO_UPSAMPLE_BILINEAR
    cao_write_ao(dot(bilinear, ao));
#else
    vec3 n = cao_normal(p);
    vec3 c = cao_view_pos_at(p, d);
    vec4 z = textureGather(u_half_depth, uv, 0);
    // The texels gathered at the border are clamped ones: their centres.
    vec4 qx = clamp(h0.x + ox, 0.0, hs.x - 1.0);
    vec4 qy = clamp(h0.y + oy, 0.0, hs.y - 1.0);
    // Each sample's view position, cao_view_pos for four samples at once
    // (perspective and orthographic: a first version took z times the
    // perspective ray, which put orthographic samples off the plane), and
    // its distance from the pixel's tangent plane |n . pos - n . c|.
    vec4 ndc_x = (qx + 0.5) * (2.0 / hs.x) - 1.0;
    vec4 ndc_y = (qy + 0.5) * (2.0 / hs.y) - 1.0;
    vec4 clip_w = u_proj2.w - u_proj2.z * z;
    vec4 px = (ndc_x * clip_w + u_proj.z * z - u_proj2.x) / u_proj.x;
    vec4 py = (ndc_y * clip_w + u_proj.w * z - u_proj2.y) / u_proj.y;
    vec4 dist = abs(n.x * px + n.y * py - n.z * z - dot(n, c)) / d;
    vec4 valid = vec4(greaterThan(z, vec4(0.0)));
    vec4 r = dist / CAO_UPSAMPLE_DEPTH_TOLERANCE;
    vec4 w = bilinear * exp2(-r * r) * valid;
    float wsum = dot(w, vec4(1.0));
    if (wsum > 1e-4) {
        cao_write_ao(dot(w, ao) / wsum);
        return;
    }
    vec4 dv = mix(vec4(1e30), dist, valid);
    float m = min(min(dv.x, dv.y), min(dv.z, dv.w));
    float nearest = dv.x == m   ? ao.x
                    : dv.y == m ? ao.y
                    : dv.z == m ? ao.z
                                : ao.w;
    cao_write_ao(m < 1e30 ? nearest : 1.0);
#endif
}
