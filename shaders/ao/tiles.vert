// tiles.vert - quads over runs of tiles along each row, for a pass that runs
// only on some tiles of a mask (docs/DESIGN.md 10.1: curv's curvature term
// alone on the tiles the crease mask leaves unmarked, with its crease and
// contact term on the marked ones; 13.5: the upsample's bilinear tiles and
// its bilateral ones). One draw of 6 vertices per tile, not instanced:
// llvmpipe runs every instance as a draw of its own on the calling thread.
// A tile that starts no run the pass wants collapses to a point, and the
// rasteriser shades none of its pixels: the one way to skip the work on
// llvmpipe, which evaluates both sides of a branch and so gains nothing
// from a per-pixel early return.
//
// Like fullscreen.vert the quads lie on the far plane (window depth 1), so
// the depth test against the G-buffer's depth buffer still leaves out the
// background.

// R16F, the mask as runs along each row (crease_runs.frag): the run's
// length in tiles at its first tile, positive marked, negative unmarked, 0
// elsewhere. On its own unit (CAO__TILE_MASK_UNIT), so that the fragment
// shader keeps units 2 and 3.
layout(binding = 4) uniform sampler2D u_runs;
uniform ivec2 u_size;       // the size of the image the pass writes, pixels
uniform int u_tiles_wanted; // 1: draw the marked tiles, 0: the others
uniform int u_tile_px;      // the tile's side in pixels of that image

void main()
{
    ivec2 n = textureSize(u_runs, 0);
    int id = gl_VertexID / 6;
    ivec2 tile = ivec2(id % n.x, id / n.x);
    float run = texelFetch(u_runs, tile, 0).r;
    float len = u_tiles_wanted == 1 ? run : -run;
    if (!(len >= 1.0)) {
        gl_Position = vec4(2.0, 2.0, 2.0, 1.0); // outside the clip volume
        return;
    }
    // Two triangles, corners (0,0) (1,0) (0,1) and (1,0) (1,1) (0,1); the
    // quad spans the run's len tiles.
    int v = gl_VertexID % 6;
    ivec2 corner = ivec2(v == 1 || v == 3 || v == 4 ? int(len + 0.5) : 0,
                         v == 2 || v == 4 || v == 5 ? 1 : 0);
    vec2 px = vec2(min((tile + corner) * u_tile_px, u_size));
    gl_Position = vec4(px / vec2(u_size) * 2.0 - 1.0, 1.0, 1.0);
}
