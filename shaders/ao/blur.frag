// blur.frag - one direction of the depth-aware separable cross-bilateral
// blur that follows hbao.frag and crytek.frag (not gtao.frag).
//
// Implements the blur of Bavoil, Sainz, Dimitrov, SIGGRAPH 2008 HBAO talk,
// as NVIDIA's HBAO samples do it: taps at 1..CAO_BLUR_RADIUS px on both
// sides along u_blur_dir, weight
//   w = exp2(-r^2 / (2 sigma^2) - (dz * CAO_BLUR_SHARPNESS)^2),
//   sigma = (CAO_BLUR_RADIUS + 1) / 2,
// the Gaussian spatial term in the sample's exp2 form, dz the tap's depth
// difference from the centre. Run twice: horizontal into a scratch target,
// then vertical into the output.
// Departure, labelled: dz is relative to the centre's depth, so the edge
// test does not depend on the scene's unit of length (the sample uses
// absolute view depth times a user sharpness).
// Background pixels: AO = 1, no taps; background taps carry no weight.
// Knobs: CAO_BLUR_RADIUS (#define, >= 1), u_blur_dir ((1,0) or (0,1)).
#include "common.glsl"

#ifndef CAO_BLUR_RADIUS
#define CAO_BLUR_RADIUS 4 // cao_desc default
#endif

// A 1/32 relative depth step halves a tap's weight, 1/8 removes it (2^-16):
// neighbours on one smooth surface differ by far less at our resolutions,
// while across a silhouette depth jumps by more (docs/DESIGN.md 3 rejects
// neighbours beyond ~5 %).
#define CAO_BLUR_SHARPNESS 32.0

layout(binding = 2) uniform sampler2D u_ao; // the AO being blurred
uniform vec2 u_blur_dir;

void main()
{
    ivec2 p = ivec2(gl_FragCoord.xy);
    float d = cao_depth(p);
    if (cao_is_background(d)) {
        cao_write_ao(1.0);
        return;
    }
    const float sigma = 0.5 * (float(CAO_BLUR_RADIUS) + 1.0);
    const float falloff = 1.0 / (2.0 * sigma * sigma);
    ivec2 step = ivec2(u_blur_dir);
    float sum = texelFetch(u_ao, p, 0).r;
    float wsum = 1.0;
    for (int r = 1; r <= CAO_BLUR_RADIUS; r++) {
        for (int side = -1; side <= 1; side += 2) {
            ivec2 q = p + side * r * step;
            float dq = cao_depth(q); // 0 (background) outside the image
            if (cao_is_background(dq))
                continue;
            float dz = (dq - d) / d * CAO_BLUR_SHARPNESS;
            float w = exp2(-float(r * r) * falloff - dz * dz);
            sum += w * texelFetch(u_ao, q, 0).r;
            wsum += w;
        }
    }
    cao_write_ao(sum / wsum);
}
