// crease_classify.frag - the tile mask of curv's crease and contact pass,
// first step (docs/DESIGN.md 10.1): one fragment per tile of
// CAO_CREASE_TILE_PX pixels. It says whether the G-buffer shows a jump in
// the tile - a crease (normals turning by more than the mask's angle between
// samples CAO_CREASE_MASK_STEP px apart) or another surface (a sample off
// its neighbour's tangent plane: a depth discontinuity) - and how far the
// crease taps of the tile's pixels reach (cao_crease_tap_distance).
// crease_dilate.frag then marks the tiles within that reach of a jump.
//
// Output (RG16F): r = 0 no geometry, 1 geometry without a jump, 2 a jump;
// g = the reach in pixels (the larger axis, the largest over the samples).
//
// Departure, labelled: the samples are a 5 x 5 grid that shares its last
// row and column with the next tile, so a jump between two tiles is seen; a
// feature that fits between samples (a wire under 4 px wide that no sample
// lands on) is not, and its pixels get no crease or contact term.

#include "common.glsl"
#include "crease.glsl"

#define CAO_MASK_N (CAO_CREASE_TILE_PX / CAO_CREASE_MASK_STEP + 1)

// A jump between two samples a and b (both on geometry) that can occlude:
// their normals turn by more than the mask's angle, or either lies off the
// other's tangent plane by more than the same angle seen from it (a depth
// jump to another surface; a smooth surface's neighbour lies on the plane
// to first order, at any scale and any grazing angle) - and one of them lies
// above the other's plane. A convex turn (each below the other's plane: a
// sphere's rim, a box's outer edge) gives no wedge and no contact
// (crease.glsl), so it needs no pass.
bool cao_mask_jump(vec3 pa, vec3 na, vec3 pb, vec3 nb)
{
    vec3 v = pb - pa;
    float l = length(v);
    float above = max(dot(na, v), -dot(nb, v));
    if (!(above > 0.5 * CAO_CREASE_MASK_SIN * l))
        return false;
    if (dot(na, nb) < CAO_CREASE_MASK_COS)
        return true;
    return max(abs(dot(na, v)), abs(dot(nb, v))) > CAO_CREASE_MASK_SIN * l;
}

// One sample of the grid: on geometry or not, its view position and normal.
struct cao_mask_sample {
    bool geom;
    vec3 pos, n;
};

// Samples past the image's last row or column are read at it: a jump
// between the tile's last sample inside and the border (a ceiling's crease
// in the top 3 px) is seen, where a sample outside the image was
// background and hid it from the pass's taps that reach it.
cao_mask_sample cao_mask_read(ivec2 q)
{
    q = min(q, u_size - 1);
    float d = cao_depth(q);
    bool geom = !cao_is_background(d);
    return cao_mask_sample(geom, geom ? cao_view_pos_at(q, d) : vec3(0.0),
                           geom ? cao_normal(q) : vec3(0.0, 0.0, 1.0));
}

bool cao_mask_pair_jumps(cao_mask_sample a, cao_mask_sample b)
{
    return a.geom && b.geom && cao_mask_jump(a.pos, a.n, b.pos, b.n);
}

// The grid is read row by row, each sample compared with its left and upper
// neighbours as it arrives; only the previous row is kept. The loops have
// constant bounds and no early exit, so the compiler unrolls them and the
// row lives in registers (llvmpipe keeps a dynamically indexed array in
// memory: the earlier form, all 25 samples in arrays, took 3.3 ms for the
// dragon at 960x540).
void main()
{
    ivec2 origin = ivec2(gl_FragCoord.xy) * CAO_CREASE_TILE_PX;
    const cao_mask_sample none = cao_mask_sample(false, vec3(0.0), vec3(0.0));
    cao_mask_sample up[CAO_MASK_N];
    for (int i = 0; i < CAO_MASK_N; ++i)
        up[i] = none;
    bool any = false, jump = false;
    float reach = 0.0;
    for (int j = 0; j < CAO_MASK_N; ++j) {
        cao_mask_sample left = none;
        for (int i = 0; i < CAO_MASK_N; ++i) {
            cao_mask_sample s =
                cao_mask_read(origin + ivec2(i, j) * CAO_CREASE_MASK_STEP);
            if (s.geom) {
                any = true;
                ivec2 r = cao_crease_tap_distance(
                    origin + ivec2(i, j) * CAO_CREASE_MASK_STEP, s.pos, s.n);
                reach = max(reach, float(max(r.x, r.y)));
            }
            if (i > 0)
                jump = jump || cao_mask_pair_jumps(left, s);
            if (j > 0)
                jump = jump || cao_mask_pair_jumps(up[i], s);
            up[i] = s;
            left = s;
        }
    }
    o_color = vec4(any ? (jump ? 2.0 : 1.0) : 0.0, reach, 0.0, 0.0);
}
