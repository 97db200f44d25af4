// depth_mip.frag - one level of the depth MIP chain that hbao.frag and
// gtao.frag read their far samples from (src/lib/cao_depth_mip.c,
// docs/DESIGN.md 15).
//
// Implements the depth pyramid of McGuire, Mara, Luebke, "Scalable Ambient
// Obscurance", HPG 2012, section 3 ("the camera-space z MIP chain"), one
// full-screen pass per level; the samplers read a coarser level the farther
// the sample (ssao_common.glsl, cao_far_sample). SAO keeps one texel of
// each 2x2 of the level below, on a rotated grid. Departure, labelled: the
// texel of level k at c keeps the depth of the one working-size pixel
// nearest the centre of the 2^k x 2^k block it covers,
//   s = c 2^k + 2^(k-1)   (per axis; the last row or column of the image
//                          where the block runs past it),
// read from the working depth itself (unit 0), so that the sampler knows
// which pixel that is and reconstructs the sample there: the chain holds
// real surface points at their real positions, with no bias on any surface
// and the full-size depth's own precision, and a far sample is what the
// full-size depth holds at a point moved by less than a texel. Not kept
// (docs/DESIGN.md 15 has the measurements): the nearest (min) depth of the
// block, which keeps every thin occluder but puts each sample up to a
// texel's depth step in front of the surface on a slope; XeGTAO's
// depth-weighted average, which puts a surface where there is none between
// a silhouette and the background behind it.
// Background (depth 0, NaN or Inf) stays background (0); a texel of the
// padding past the image is 0.
#include "common.glsl"

uniform int u_level; // k >= 1: the depth level this pass writes

void main()
{
    ivec2 c = ivec2(gl_FragCoord.xy);
    ivec2 size = textureSize(u_depth, 0); // the working size
    ivec2 lo = c << u_level;
    if (any(greaterThanEqual(lo, size))) {
        o_color = vec4(0.0);
        return;
    }
    ivec2 s = min(lo + (1 << (u_level - 1)), size - 1);
    float d = texelFetch(u_depth, s, 0).r;
    o_color = vec4(cao_is_background(d) ? 0.0 : d);
}
