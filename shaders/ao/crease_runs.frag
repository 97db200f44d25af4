// crease_runs.frag - the tile mask of curv's crease and contact term, third
// step (docs/DESIGN.md 10.1): the mask as runs along each tile row, so that
// the tiled passes draw one quad per run and not one per tile: fewer
// triangles for llvmpipe to set up, which it does on the calling thread
// (measured together with drawing the tiles as one non-instanced draw: one
// instanced quad per 16 px tile had cost about as much as the mask saved,
// dragon 960x540).
//
// A tile that starts a run (its left neighbour is in the other state) gets
// the run's length in tiles, positive for a run of marked tiles (curv.frag
// with the crease term), negative for one of unmarked tiles (the curvature
// term alone); every other tile gets 0 and is not drawn (tiles.vert). Tiles
// whose samples saw no geometry are unmarked tiles like any other: a wire
// thinner than the sample spacing may still cross them, and without the
// caller's depth buffer nothing else would write their pixels.
//
// Output (R16F, exact for runs up to 2048 tiles): the signed run length.

#include "common.glsl"

layout(binding = 2) uniform sampler2D u_mask; // crease_dilate.frag

bool cao_tile_marked(ivec2 t)
{
    return texelFetch(u_mask, t, 0).r >= 0.5;
}

void main()
{
    ivec2 t = ivec2(gl_FragCoord.xy);
    int n = textureSize(u_mask, 0).x;
    bool marked = cao_tile_marked(t);
    bool starts = t.x == 0 || cao_tile_marked(t - ivec2(1, 0)) != marked;
    int len = 1;
    for (int x = t.x + 1; x < n && starts; ++x) {
        if (cao_tile_marked(ivec2(x, t.y)) != marked)
            break;
        ++len;
    }
    float run = starts ? float(len) : 0.0;
    o_color = vec4(marked ? run : -run);
}
