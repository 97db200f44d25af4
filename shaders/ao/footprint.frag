// footprint.frag - the block means curv's crease term reads its pixel's
// normal from (docs/DESIGN.md 10.2; cao_footprint.c, footprint.glsl): per
// 2 x 2 block of the working size, the sum of the unit normals of its
// geometry pixels and how many there are, both divided by 4 - the
// coverage-weighted box average, so that normalize(xyz) of any bilinear
// blend of these texels is the mean normal of the geometry under it:
// background has no normal to mix in.

#include "common.glsl"

// One gather per channel (the 2 x 2 block's four texels), the same texel
// order in each; each normal made unit as cao_normal makes it. Measured: four
// depth and four normal texel fetches cost twice this on llvmpipe.
void main()
{
    vec2 corner = (2.0 * floor(gl_FragCoord.xy) + 1.0) / vec2(u_size);
    vec4 d = textureGather(u_depth, corner, 0);
    vec4 nx = textureGather(u_normal, corner, 0);
    vec4 ny = textureGather(u_normal, corner, 1);
    vec4 nz = textureGather(u_normal, corner, 2);
    vec4 sum = vec4(0.0);
    for (int i = 0; i < 4; ++i) {
        if (cao_is_background(d[i]))
            continue;
        sum += vec4(cao_unit_or_z(vec3(nx[i], ny[i], nz[i])), 1.0);
    }
    o_color = 0.25 * sum;
}
