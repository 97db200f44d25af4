// tiles.vert - one quad per tile of CAO_CREASE_TILE_PX pixels, drawn
// instanced, for a pass that runs only where a tile mask says so
// (docs/DESIGN.md 10.1, the crease and contact pass of curv). A tile whose
// mask texel is 0 collapses to a point, and the rasteriser shades none of
// its pixels: the one way to skip the work on llvmpipe, which evaluates both
// sides of a branch and so gains nothing from a per-pixel early return.
//
// Like fullscreen.vert the quads lie on the far plane (window depth 1), so
// the depth test against the G-buffer's depth buffer still leaves out the
// background.

#include "cao_constants.h"

layout(binding = 2) uniform sampler2D u_tiles; // R8, 1: the pass runs here
uniform ivec2 u_size; // the size of the image the pass writes, pixels

void main()
{
    ivec2 n = textureSize(u_tiles, 0);
    ivec2 tile = ivec2(gl_InstanceID % n.x, gl_InstanceID / n.x);
    if (texelFetch(u_tiles, tile, 0).r < 0.5) {
        gl_Position = vec4(2.0, 2.0, 2.0, 1.0); // outside the clip volume
        return;
    }
    // Two triangles, corners (0,0) (1,0) (0,1) and (1,0) (1,1) (0,1).
    int v = gl_VertexID;
    ivec2 corner = ivec2(v == 1 || v == 3 || v == 4 ? 1 : 0,
                         v == 2 || v == 4 || v == 5 ? 1 : 0);
    vec2 px = vec2(min((tile + corner) * CAO_CREASE_TILE_PX, u_size));
    gl_Position = vec4(px / vec2(u_size) * 2.0 - 1.0, 1.0, 1.0);
}
