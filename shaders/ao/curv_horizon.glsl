// curv_horizon.glsl - curv's slice horizon (horizon=slice, the default):
// on the tiles where the G-buffer shows another surface within reach
// (docs/DESIGN.md 10.1), the occlusion of everything the depth buffer holds
// within R - a crease's other face, a contact, another object and the
// surface's own shape - from the highest of four taps on each side of two
// fixed slices, the screen axes, through GTAO's slice integral (Jimenez et
// al. 2016, section 4, eq. (10); horizon.glsl). docs/DESIGN.md 10.6.
// Included after crease.glsl (cao_point_at, cao_falloff).
//
// Departures from GTAO (gtao.frag), labelled:
//   - no noise: the slices are the screen axes and the taps sit at fixed
//     fractions of the projected radius (CAO_CONTACT_CLOSE_FAR,
//     CAO_HORIZON_NEAR_FAR, CAO_CONTACT_MID_FAR, 1), so two frames of a
//     still camera are bit-identical; fixed slices are a biased quadrature
//     of the azimuth integral, which the division by the open hemisphere
//     through the same slices keeps exact on planes (horizon.glsl);
//   - falloff: a tap's horizon counts fully within R and falls linearly to
//     the open horizon at CAO_HORIZON_FALLOFF_R x R (as XeGTAO's falloff;
//     gtao.frag cuts at R), which measured lower RMSE on eight of nine
//     scenes than the cut (cao_constants.h);
//   - the curvature term is not multiplied in where this runs: the horizon
//     already reads the surface's own concavity, and counting both darkened
//     every concave tile (docs/DESIGN.md 10.6).

// The cosine from V of the horizon one tap stands for, or open_cos (the
// hemisphere's boundary) when it is background or beyond the falloff.
float cao_slice_tap_cos(ivec2 q, vec3 pc, vec3 V, float open_cos)
{
    vec3 pq;
    if (!cao_point_at(q, pq))
        return open_cos;
    vec3 D = pq - pc;
    float dist = length(D);
    if (!(dist > 0.0))
        return open_cos;
    return mix(open_cos, dot(D, V) / dist,
               cao_falloff(dist, CAO_HORIZON_FALLOFF_R));
}

int cao_slice_tap_px(float radius_px, float share)
{
    return max(int(radius_px * share + 0.5), 1);
}

// The highest horizon along dir: the largest cosine of the four taps.
float cao_slice_side(ivec2 p, ivec2 dir, vec3 pc, vec3 V, float radius_px,
                     float open_cos)
{
    float best = open_cos;
    best = max(best,
               cao_slice_tap_cos(
                   p + dir * cao_slice_tap_px(radius_px, CAO_CONTACT_CLOSE_FAR),
                   pc, V, open_cos));
    best = max(best,
               cao_slice_tap_cos(
                   p + dir * cao_slice_tap_px(radius_px, CAO_HORIZON_NEAR_FAR),
                   pc, V, open_cos));
    best = max(best,
               cao_slice_tap_cos(
                   p + dir * cao_slice_tap_px(radius_px, CAO_CONTACT_MID_FAR),
                   pc, V, open_cos));
    return max(best,
               cao_slice_tap_cos(p + dir * cao_slice_tap_px(radius_px, 1.0), pc,
                                 V, open_cos));
}

// (|n_p| a, |n_p| a_open) of the slice along screen axis dir.
vec2 cao_axis_slice(ivec2 p, ivec2 dir, vec3 pc, vec3 n, vec3 V,
                    float radius_px)
{
    cao_slice s;
    if (!cao_slice_setup(n, V, vec2(dir), s))
        return vec2(0.0);
    float c_minus =
        cao_slice_side(p, -dir, pc, V, radius_px, cao_slice_open_cos(s, -1.0));
    float c_plus =
        cao_slice_side(p, dir, pc, V, radius_px, cao_slice_open_cos(s, 1.0));
    return cao_slice_arc(s, c_minus, c_plus);
}

// Occlusion at pixel p (linear depth d, view position pc, normal n).
float cao_slice_horizon_occlusion(ivec2 p, float d, vec3 pc, vec3 n)
{
    vec3 V = cao_to_eye_at(p);
    // gtao.frag's search radius, bounded like the crease taps
    float radius_px = min(cao_horizon_radius_px(d), float(CAO_CREASE_MAX_PX));
    vec2 vis = cao_axis_slice(p, ivec2(1, 0), pc, n, V, radius_px) +
               cao_axis_slice(p, ivec2(0, 1), pc, n, V, radius_px);
    return vis.y > 1e-6 ? clamp(1.0 - vis.x / vis.y, 0.0, 1.0) : 0.0;
}
