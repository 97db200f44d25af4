// downsample_depth.frag - the half-size depth of resolution_scale 0.5
// (docs/DESIGN.md 13.2, 13.6): one sample of each 2x2 block, chosen by
// depth. Its normal is downsample_normal.frag's, a second pass that the
// depth test keeps off background.
//
// Implements the nearest-depth (min) downsample of half-resolution SSAO: of
// the four full-size samples the nearest, so that near objects keep their
// silhouettes and the surface behind them is what the upsample falls back
// from. Measured against the checkerboard min/max variant (AMD CACAO's) on
// spheres at 640x360: about the same RMSE (curv 0.1121 against 0.1116,
// gtao 0.0748 against 0.0761), but the alternation of two surfaces where
// they meet at a crease or a contact turns into dotted AO for curvature
// methods, which difference neighbouring normals; min keeps neighbours on
// one surface.
// Departures, labelled: the chosen sample sits half a full-size pixel off
// the half-size pixel centre that the method reconstructs it at, and it is
// left there, at its own depth. On a plane the nearest sample is the same
// corner of every block, so the half-size surface is the same plane
// shifted by that half pixel, still a plane to the methods' horizons. A
// first version moved the depth along the sample's tangent plane to the
// centre's ray. That amplified the shading normal's error where the view
// grazes the surface, and under motion those pixels flickered: Suzanne's
// ears, 0.0126 of curv's flicker excess against 0.0043 unmoved
// (docs/DESIGN.md 13.2).
// Writes: location 0 R32F depth (0 = background), and the half-size depth
// buffer: 0 on geometry, 1 on background, which the normals' pass and the
// method's passes test against to skip background (fullscreen.vert).
#include "common.glsl"
#include "downsample.glsl"

void main()
{
    float best = cao_nearest_of_block(2 * ivec2(gl_FragCoord.xy));
    o_color = vec4(best);
    gl_FragDepth = best == 0.0 ? 1.0 : 0.0;
}
