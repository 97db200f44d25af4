// crease_dilate.frag - the tile mask of curv's crease and contact pass,
// second step (docs/DESIGN.md 10.1): a tile with geometry runs the pass when
// a tile in its row or column, within the reach of its pixels' crease taps,
// shows a jump (crease_classify.frag). The row and column bands are what
// the axis slices' taps reach.
// Departure, labelled: with four slices (the default) the diagonal taps
// reach the diagonal bands too, which this leaves out. Marking them as well
// (the tiles (k, k), (k, k - 1), (k - 1, k) in each diagonal direction)
// ran the term on 4-12 points more of the geometry tiles at 1280 x 720
// (spheres 80 -> 89 %, objects 43 -> 53 %) and changed the AO by at most
// 0.05 on 0.2 % of the pixels (the room), the RMSE on the nine scenes not
// in four digits: a jump that only a diagonal reaches is rare, since a
// crease or a silhouette is a line that crosses the row or the column
// band too (docs/DESIGN.md 10.1).
//
// Output (R8): 1 the pass runs on this tile, 0 it does not.

#include "common.glsl"

layout(binding = 2) uniform sampler2D u_classes; // crease_classify.frag

// A tile the pass must see: in the image and showing a jump.
bool cao_jump_at(ivec2 t, ivec2 n)
{
    return all(greaterThanEqual(t, ivec2(0))) && all(lessThan(t, n)) &&
           texelFetch(u_classes, t, 0).r > 1.5;
}

void main()
{
    ivec2 t = ivec2(gl_FragCoord.xy);
    ivec2 n = textureSize(u_classes, 0);
    vec2 c = texelFetch(u_classes, t, 0).rg;
    bool need = c.r > 1.5;
    // A jump k tiles away is at least (k - 1) tiles of pixels from any pixel
    // of this tile; the pixel's taps reach c.g pixels.
    int k_max = min(int(c.g) / CAO_CREASE_TILE_PX + 2, CAO_CREASE_MASK_TILES);
    for (int k = 1; k <= CAO_CREASE_MASK_TILES && c.r > 0.5; ++k) {
        if (k > k_max || need)
            break;
        need = cao_jump_at(t + ivec2(k, 0), n) ||
               cao_jump_at(t - ivec2(k, 0), n) ||
               cao_jump_at(t + ivec2(0, k), n) ||
               cao_jump_at(t - ivec2(0, k), n);
    }
    o_color = vec4(c.r > 0.5 && need ? 1.0 : 0.0);
}
