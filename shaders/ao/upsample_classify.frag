// upsample_classify.frag - the upsample's tiles (docs/DESIGN.md 13.5): two
// fragments per tile of CAO_UPSAMPLE_TILE_PX full-size pixels (x = 2 tile
// + part, part 0 the upper half of its sample rows, part 1 the lower, with
// the two rows between them read by both, so that every column's second
// differences are taken) say whether the half-size depth its pixels read
// is one smooth surface, where the
// joint bilateral upsample (upsample_ao.frag) equals the bilinear one, so
// that only the other tiles pay for the pixel's normal and the samples'
// plane distances.
//
// Reads the half-size depth (units 0 and u_size at the half size). A tile's
// pixels read the half-size samples CAO_UP_H * tile - 1 .. CAO_UP_H * (tile
// + 1) along each axis; one sample more on each side gives every adjacent
// pair of them two second differences. One surface: no background among
// those samples, and every second difference along a row or a column of
// 1/w (w the clip w; z where w does not vary, an orthographic projection:
// either is affine in screen position along any plane, so a plane however
// slanted passes) within CAO_UPSAMPLE_PLANAR_TOL of the middle sample's
// value. A depth step, a crease or a surface curving fast against that
// scale fails it. Past the image the gather reads the border's texels, as
// the upsample does; where that reads as a bend the tile runs bilaterally,
// which is right anywhere.
//
// Output (R8, two texels per tile, the grid's classes and its mask,
// crease_runs.frag with CAO_RUNS_HALVES): per part, 0 no geometry in its
// rows, 0.5 one surface, 1 otherwise.

#include "common.glsl"

#define CAO_UP_H (CAO_UPSAMPLE_TILE_PX / 2) // half-size pixels per tile side
#define CAO_UP_N (CAO_UP_H + 4)             // samples read per axis
#define CAO_UP_ROWS (CAO_UP_N / 2 + 2)      // rows read by each part

// A sample: its screen-affine depth quantity (1/w, or z where w does
// not vary: an orthographic projection), and whether it is geometry.
vec2 cao_up_sample(float z)
{
    bool geom = !cao_is_background(z);
    float affine = u_proj2.z != 0.0 ? 1.0 / cao_clip_w(z) : z;
    return vec2(geom ? affine : 0.0, geom ? 1.0 : 0.0);
}

// Three consecutive samples on geometry whose second difference leaves the
// tolerance.
bool cao_up_bends(vec2 a, vec2 b, vec2 c)
{
    return a.y * b.y * c.y > 0.5 &&
           abs(a.x - 2.0 * b.x + c.x) > CAO_UPSAMPLE_PLANAR_TOL * abs(b.x);
}

// The samples are read two rows at a time from one textureGather per 2x2
// block; rows are compared along themselves as they arrive and with the two
// rows before along the columns. Constant loop bounds, so the rows stay in
// registers (crease_classify.frag says why).
void main()
{
    ivec2 f = ivec2(gl_FragCoord.xy);
    int part = f.x & 1;
    ivec2 origin = ivec2(f.x >> 1, f.y) * CAO_UP_H - 2 +
                   ivec2(0, part * (CAO_UP_N - CAO_UP_ROWS));
    vec2 up2[CAO_UP_N], up1[CAO_UP_N];
    for (int i = 0; i < CAO_UP_N; ++i)
        up2[i] = up1[i] = vec2(0.0);
    bool bends = false;
    float geometry = 0.0; // samples on geometry, of CAO_UP_N CAO_UP_ROWS
    for (int j = 0; j < CAO_UP_ROWS; j += 2) {
        vec2 a[CAO_UP_N], b[CAO_UP_N];
        for (int i = 0; i < CAO_UP_N; i += 2) {
            vec4 z = cao_depth_block(origin + ivec2(i, j));
            a[i] = cao_up_sample(z.x);
            a[i + 1] = cao_up_sample(z.y);
            b[i] = cao_up_sample(z.z);
            b[i + 1] = cao_up_sample(z.w);
        }
        for (int i = 0; i < CAO_UP_N; ++i) {
            geometry += a[i].y + b[i].y;
            if (i > 0 && i < CAO_UP_N - 1)
                bends = bends || cao_up_bends(a[i - 1], a[i], a[i + 1]) ||
                        cao_up_bends(b[i - 1], b[i], b[i + 1]);
            if (j > 0)
                bends = bends || cao_up_bends(up2[i], up1[i], a[i]) ||
                        cao_up_bends(up1[i], a[i], b[i]);
            up2[i] = a[i];
            up1[i] = b[i];
        }
    }
    bool open = geometry < float(CAO_UP_N * CAO_UP_ROWS) - 0.5;
    o_color = vec4(geometry > 0.5 ? (bends || open ? 1.0 : 0.5) : 0.0);
}
