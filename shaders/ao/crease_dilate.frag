// crease_dilate.frag - the tile mask of curv's crease and contact pass,
// second step (docs/DESIGN.md 10.1): a tile with geometry runs the pass when
// a tile in its row or column, within the reach of its pixels' crease taps,
// shows a jump (crease_classify.frag). The taps lie on the pixel's screen
// axes, so the row and column bands are all they can reach.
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
