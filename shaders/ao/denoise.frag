// denoise.frag - one pass of GTAO's spatial denoiser (gtao:denoise=N).
//
// Implements the edge-aware spatial filter of XeGTAO (Strugar, McCalla,
// Intel 2021: XeGTAO_CalculateEdges and XeGTAO_Denoise in XeGTAO.hlsli),
// the practical form of the spatial half of Jimenez et al. 2016 section 4's
// denoiser; docs/DESIGN.md 4.2. Per pixel, a 3x3 neighbourhood:
//   - an edge weight towards each side (L, R, B, T) from depth: the step
//     from the centre depth d to the neighbour's, and the same step less the
//     slope the opposite neighbour implies; the smaller counts (on a plane
//     at any tilt it is ~0), e = clamp(1.25 - step / (0.011 d), 0, 1): 1 on
//     one surface, 0 across a silhouette;
//   - symmetry: the centre's weight towards a side is multiplied by that
//     neighbour's weight back towards the centre;
//   - leak: a pixel with more than 1.5 of its 4 edges gone (a thin or
//     isolated surface) lets some of its neighbours back in, up to 0.5;
//   - weights: the centre beta (CAO_DENOISE_BETA in the last pass, a fifth
//     of it in the passes before, which blur harder), each side its edge
//     weight, each diagonal CAO_DENOISE_DIAGONAL times the two paths to it
//     through the sides (e_C,L e_L,T + e_C,T e_T,L);
//   - AO = sum w AO / sum w.
// Departures, labelled:
//   - the edges are computed in each pass from the caller's depth at full
//     precision, not packed into 2 bits by the AO pass into a target of
//     their own: no extra target, and the AO pass stays as it is;
//   - the leak goes only to a side whose depth is within
//     CAO_EDGE_REL_DEPTH (5 %) of the centre's (XeGTAO leaks towards every
//     side): at a silhouette the near surface's last pixels often have 3
//     edges gone (grazing, curving away), and XeGTAO's leak then lets the
//     far surface's AO in - measured 7 % of the contrast across a sphere's
//     silhouette after one pass, 17 % after three (tests/test_noise.c);
//   - a neighbour outside the image or on background has weight 0 (XeGTAO
//     clamps to the border); background pixels get AO = 1 and no taps.
// Knobs: CAO_DENOISE_FINAL (#define: the last pass). Constants:
// CAO_DENOISE_* in cao_constants.h (XeGTAO's).
#include "common.glsl"

layout(binding = 2) uniform sampler2D u_ao; // the AO being filtered

#ifdef CAO_DENOISE_FINAL
#define CAO_DENOISE_CENTRE CAO_DENOISE_BETA
#else
#define CAO_DENOISE_CENTRE (CAO_DENOISE_BETA / 5.0)
#endif

// Edge weights of a pixel at depth d towards (L, R, B, T) = (-x, +x, -y,
// +y), whose neighbours there lie at depths z.
vec4 edges_from(float d, vec4 z)
{
    if (cao_is_background(d))
        return vec4(0.0);
    vec4 step = z - d;
    float slope_x = 0.5 * (step.y - step.x);
    float slope_y = 0.5 * (step.w - step.z);
    vec4 corrected = step + vec4(slope_x, -slope_x, slope_y, -slope_y);
    vec4 e = clamp(1.25 - min(abs(step), abs(corrected)) /
                              (CAO_DENOISE_EDGE_REL_DEPTH * d),
                   0.0, 1.0);
    // Background (and outside the image) is never the same surface; the
    // formula would say so too, but not for every depth.
    for (int i = 0; i < 4; i++)
        if (cao_is_background(z[i]))
            e[i] = 0.0;
    return e;
}

// 1 where a side at depth z may receive the leak: on the same surface by
// the curvature estimate's looser test (within CAO_EDGE_REL_DEPTH of the
// centre's depth d, docs/DESIGN.md 3), never across a silhouette.
vec4 leak_mask(float d, vec4 z)
{
    vec4 m;
    for (int i = 0; i < 4; i++)
        m[i] =
            !cao_is_background(z[i]) && abs(z[i] - d) <= CAO_EDGE_REL_DEPTH * d
                ? 1.0
                : 0.0;
    return m;
}

float ao_at(ivec2 p)
{
    return texelFetch(u_ao, p, 0).r;
}

float depth_at(ivec2 p, int dx, int dy)
{
    return cao_depth(p + ivec2(dx, dy));
}

void main()
{
    ivec2 p = ivec2(gl_FragCoord.xy);
    float d = cao_depth(p);
    if (cao_is_background(d)) {
        cao_write_ao(1.0);
        return;
    }
    // The 13 depths the five pixels' edges need (the centre, its sides and
    // theirs), each fetched once.
    vec4 zc = vec4(depth_at(p, -1, 0), depth_at(p, 1, 0), depth_at(p, 0, -1),
                   depth_at(p, 0, 1));
    float z_lb = depth_at(p, -1, -1), z_rb = depth_at(p, 1, -1);
    float z_lt = depth_at(p, -1, 1), z_rt = depth_at(p, 1, 1);
    vec4 l = edges_from(zc.x, vec4(depth_at(p, -2, 0), d, z_lb, z_lt));
    vec4 r = edges_from(zc.y, vec4(d, depth_at(p, 2, 0), z_rb, z_rt));
    vec4 b = edges_from(zc.z, vec4(z_lb, z_rb, depth_at(p, 0, -2), d));
    vec4 t = edges_from(zc.w, vec4(z_lt, z_rt, d, depth_at(p, 0, 2)));
    vec4 c = edges_from(d, zc);
    c *= vec4(l.y, r.x, b.w, t.z); // symmetric: both pixels must agree
    const float leak_span = 4.0 - CAO_DENOISE_LEAK_THRESHOLD;
    float edginess = clamp(leak_span - dot(c, vec4(1.0)), 0.0, 1.0) /
                     leak_span * CAO_DENOISE_LEAK_STRENGTH;
    c = clamp(c + edginess * leak_mask(d, zc), 0.0, 1.0);
    // Diagonals: the two paths through the sides that reach them.
    float w_lb = CAO_DENOISE_DIAGONAL * (c.x * l.z + c.z * b.x);
    float w_rb = CAO_DENOISE_DIAGONAL * (c.y * r.z + c.z * b.y);
    float w_lt = CAO_DENOISE_DIAGONAL * (c.x * l.w + c.w * t.x);
    float w_rt = CAO_DENOISE_DIAGONAL * (c.y * r.w + c.w * t.y);
    float wsum = CAO_DENOISE_CENTRE;
    float sum = wsum * ao_at(p);
    sum += c.x * ao_at(p + ivec2(-1, 0)) + c.y * ao_at(p + ivec2(1, 0)) +
           c.z * ao_at(p + ivec2(0, -1)) + c.w * ao_at(p + ivec2(0, 1));
    sum += w_lb * ao_at(p + ivec2(-1, -1)) + w_rb * ao_at(p + ivec2(1, -1)) +
           w_lt * ao_at(p + ivec2(-1, 1)) + w_rt * ao_at(p + ivec2(1, 1));
    wsum += dot(c, vec4(1.0)) + w_lb + w_rb + w_lt + w_rt;
    cao_write_ao(sum / wsum);
}
