// crease_runs.frag - the tile mask of curv's crease and contact term, third
// step (docs/DESIGN.md 10.1), and of the upsample's tiles (13.5, with
// CAO_RUNS_HALVES: upsample_classify's two classes per tile are the mask):
// the mask as runs along each tile row, so that
// the tiled passes draw one quad per run and not one per tile: fewer
// triangles for llvmpipe to set up, which it does on the calling thread
// (measured together with drawing the tiles as one non-instanced draw: one
// instanced quad per 16 px tile had cost about as much as the mask saved,
// dragon 960x540).
//
// A tile that starts a run (its left neighbour is in another state) gets
// the run's length in tiles, positive for a run of marked tiles (curv.frag
// with the crease term), negative for one of unmarked tiles (the curvature
// term alone); every other tile gets 0 and is not drawn (tiles.vert). A
// tile whose samples saw no geometry is left out only where the curvature
// passes are depth-tested (u_skip_empty, set per frame): their clear has
// written 1 there, and a wire thinner than the sample spacing keeps it.
// Without a depth buffer nothing else writes those pixels, so such a tile
// is an unmarked tile like any other.
//
// Output (R16F, exact for runs up to 2048 tiles): the signed run length.

#include "common.glsl"

layout(binding = 2) uniform sampler2D u_classes; // crease_classify.frag
layout(binding = 3) uniform sampler2D u_mask;    // crease_dilate.frag
uniform int u_skip_empty; // 1: leave out the tiles with no geometry

// 0: left out (no geometry, u_skip_empty), 1: unmarked, 2: marked.
#ifdef CAO_RUNS_HALVES
// The upsample's classes, two per tile (one per half of its rows): 0 no
// geometry, 0.5 one surface, 1 not. Marked where either half is not one
// surface or only one half has geometry (the other is background).
int cao_tile_state(ivec2 t)
{
    float a = texelFetch(u_classes, ivec2(2 * t.x, t.y), 0).r;
    float b = texelFetch(u_classes, ivec2(2 * t.x + 1, t.y), 0).r;
    bool empty_a = a < 0.25, empty_b = b < 0.25;
    if (empty_a && empty_b)
        return u_skip_empty == 1 ? 0 : 1;
    return max(a, b) > 0.75 || empty_a != empty_b ? 2 : 1;
}
#else
int cao_tile_state(ivec2 t)
{
    if (u_skip_empty == 1 && texelFetch(u_classes, t, 0).r < 0.5)
        return 0;
    return texelFetch(u_mask, t, 0).r >= 0.5 ? 2 : 1;
}
#endif

void main()
{
    ivec2 t = ivec2(gl_FragCoord.xy);
#ifdef CAO_RUNS_HALVES
    int n = textureSize(u_classes, 0).x / 2;
#else
    int n = textureSize(u_mask, 0).x;
#endif
    int state = cao_tile_state(t);
    bool starts = t.x == 0 || cao_tile_state(t - ivec2(1, 0)) != state;
    int len = 1;
    for (int x = t.x + 1; x < n && starts && state != 0; ++x) {
        if (cao_tile_state(ivec2(x, t.y)) != state)
            break;
        ++len;
    }
    float run = starts ? float(len) : 0.0;
    o_color = vec4(state == 2 ? run : (state == 1 ? -run : 0.0));
}
