// horizon.glsl - GTAO's slice integral (Jimenez, Wu, Pesce, Jarabo,
// "Practical Realtime Strategies for Accurate Indirect Occlusion",
// ATVI-TR-16-01, 2016, section 4, eq. (10)), shared by gtao.frag and the
// horizon half of curv's crease pass (crease.glsl). Included after
// common.glsl.
//
// A slice is the plane through the view vector V and a screen direction;
// its horizons are measured as angles from V, the normal enters as the
// angle n of its projection into the slice and that projection's length,
// which weights the slice. Departure from the paper's outer integral,
// labelled: callers divide the slices' weighted visible arcs by what the
// same slices give for an open hemisphere (cao_slice_arc's .y), so an open
// plane reads exactly 1 with any set of slices, not only on average over
// slice angles (docs/DESIGN.md 4).

#define CAO_HALF_PI 1.57079632679490

struct cao_slice {
    vec3 ortho;   // the slice's +dir direction, across V
    float n;      // angle of the projected normal from V, signed toward +dir
    float cos_n;  // cos(n) and sin(n), which eq. (10) and the open
    float sin_n;  // hemisphere read: computed once per slice
    float np_len; // length of the normal's projection into the slice
};

// The search radius in pixels of a pixel at linear depth d: R projected at
// the nearest depth a point within R can have, max(d - R, d / 2), not at d -
// a surface curving toward the camera (the inside of a sphere) has
// occluders within R that project further out than R at d (gtao.frag's
// departures).
float cao_horizon_radius_px(float d)
{
    return u_radius * cao_pixels_per_unit(max(d - u_radius, 0.5 * d));
}

// The slice through V along screen direction dir (view-space x, y); false
// when the slice is degenerate or the normal lies across it (no weight).
bool cao_slice_setup(vec3 N, vec3 V, vec2 dir, out cao_slice s)
{
    vec3 D = vec3(dir, 0.0);
    s.ortho = D - dot(D, V) * V;
    s.n = 0.0;
    s.cos_n = 1.0;
    s.sin_n = 0.0;
    s.np_len = 0.0;
    vec3 axis = cross(s.ortho, V);
    float axis_len2 = dot(axis, axis);
    if (!(axis_len2 > 1e-20))
        return false;
    axis *= inversesqrt(axis_len2);
    vec3 np = N - axis * dot(N, axis);
    s.np_len = length(np);
    if (!(s.np_len > 1e-6))
        return false;
    float sign_n = dot(np, s.ortho) < 0.0 ? -1.0 : 1.0;
    s.cos_n = clamp(dot(np, V) / s.np_len, -1.0, 1.0);
    s.sin_n = sign_n * sqrt(max(1.0 - s.cos_n * s.cos_n, 0.0));
    s.n = sign_n * acos(s.cos_n);
    return true;
}

// The cosine (from V) of the hemisphere's boundary on the slice's +dir side
// (side = 1) or -dir side (side = -1): where each side's horizon search
// starts.
float cao_slice_open_cos(cao_slice s, float side)
{
    return -side * s.sin_n; // cos(n + side pi/2)
}

// One side's half of eq. (10), 1/4 (-cos(2 h - n) + cos n + 2 h sin n), for
// the horizon of cosine c on that side (side = 1: h = acos c; -1: h = -acos
// c). cos(2 h - n) is expanded through cos 2h = 2 c^2 - 1 and sin 2h = 2 c
// sin h, so a side costs one acos and one sqrt where the direct form costs
// an acos and a cos. A horizon within CAO_HORIZON_OPEN_SNAP of its
// hemisphere's boundary is taken at the boundary itself, h = n + side pi/2:
// there the direct form is stationary in h, this one is not, and an open
// plane's taps (which lie on the boundary to rounding) would read acos's
// rounding (5e-5 of AO on an open floor with llvmpipe) instead of 1.
float cao_inner_half(float c, float side, cao_slice s)
{
    float open_cos = cao_slice_open_cos(s, side);
    if (c <= open_cos + CAO_HORIZON_OPEN_SNAP)
        return 0.5 * (s.cos_n + (s.n + side * CAO_HALF_PI) * s.sin_n);
    float h = side * acos(c);
    float sin_h = side * sqrt(max(1.0 - c * c, 0.0));
    float cos_2h_n = (2.0 * c * c - 1.0) * s.cos_n + 2.0 * c * sin_h * s.sin_n;
    return 0.25 * (-cos_2h_n + s.cos_n + 2.0 * h * s.sin_n);
}

// (|n_p| a, |n_p| a_open) of a slice whose highest horizons have cosines
// c_minus (-dir side) and c_plus (+dir side), clamped to 1 (cao_inner_half
// clamps them to the normal's hemisphere); a_open = cos n + n sin n is the
// same for h = n -+ pi/2.
vec2 cao_slice_arc(cao_slice s, float c_minus, float c_plus)
{
    float a = cao_inner_half(min(c_minus, 1.0), -1.0, s) +
              cao_inner_half(min(c_plus, 1.0), 1.0, s);
    return s.np_len * vec2(a, s.cos_n + s.n * s.sin_n);
}
