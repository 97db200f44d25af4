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

void main()
{
    ivec2 origin = ivec2(gl_FragCoord.xy) * CAO_CREASE_TILE_PX;
    bool geom[CAO_MASK_N * CAO_MASK_N];
    vec3 pos[CAO_MASK_N * CAO_MASK_N], nrm[CAO_MASK_N * CAO_MASK_N];
    bool any = false;
    float reach = 0.0;
    for (int j = 0; j < CAO_MASK_N; ++j) {
        for (int i = 0; i < CAO_MASK_N; ++i) {
            int k = j * CAO_MASK_N + i;
            ivec2 q = origin + ivec2(i, j) * CAO_CREASE_MASK_STEP;
            float d = cao_depth(q);
            geom[k] = !cao_is_background(d);
            pos[k] = vec3(0.0);
            nrm[k] = vec3(0.0, 0.0, 1.0);
            if (!geom[k])
                continue;
            any = true;
            pos[k] = cao_view_pos_at(q, d);
            nrm[k] = cao_normal(q);
            ivec2 r = cao_crease_tap_distance(q, pos[k], nrm[k]);
            reach = max(reach, float(max(r.x, r.y)));
        }
    }
    bool jump = false;
    for (int j = 0; j < CAO_MASK_N; ++j) {
        for (int i = 0; i < CAO_MASK_N; ++i) {
            int k = j * CAO_MASK_N + i;
            if (i + 1 < CAO_MASK_N && geom[k] && geom[k + 1])
                jump = jump ||
                       cao_mask_jump(pos[k], nrm[k], pos[k + 1], nrm[k + 1]);
            int u = k + CAO_MASK_N;
            if (j + 1 < CAO_MASK_N && geom[k] && geom[u])
                jump = jump || cao_mask_jump(pos[k], nrm[k], pos[u], nrm[u]);
        }
    }
    o_color = vec4(any ? (jump ? 2.0 : 1.0) : 0.0, reach, 0.0, 0.0);
}
