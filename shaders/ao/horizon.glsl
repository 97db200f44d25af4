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
    float cos_n = clamp(dot(np, V) / s.np_len, -1.0, 1.0);
    s.n = (dot(np, s.ortho) < 0.0 ? -1.0 : 1.0) * acos(cos_n);
    s.cos_n = cos(s.n);
    s.sin_n = sin(s.n);
    return true;
}

// The cosine (from V) of the hemisphere's boundary on the slice's +dir side
// (side = 1) or -dir side (side = -1): where each side's horizon search
// starts.
float cao_slice_open_cos(cao_slice s, float side)
{
    return cos(s.n + side * CAO_HALF_PI);
}

// Eq. (10): the cosine-weighted visible arc of slice s between the
// horizons h1 (-dir side) and h2 (+dir side).
float cao_inner_integral(float h1, float h2, cao_slice s)
{
    return 0.25 * (-cos(2.0 * h1 - s.n) + s.cos_n + 2.0 * h1 * s.sin_n) +
           0.25 * (-cos(2.0 * h2 - s.n) + s.cos_n + 2.0 * h2 * s.sin_n);
}

// (|n_p| a, |n_p| a_open) of a slice whose highest horizons have cosines
// c_minus (-dir side) and c_plus (+dir side), clamped to the normal's
// hemisphere; a_open = cos n + n sin n is the same for h = n -+ pi/2.
vec2 cao_slice_arc(cao_slice s, float c_minus, float c_plus)
{
    float h1 = -acos(clamp(c_minus, -1.0, 1.0));
    float h2 = acos(clamp(c_plus, -1.0, 1.0));
    h1 = s.n + max(h1 - s.n, -CAO_HALF_PI);
    h2 = s.n + min(h2 - s.n, CAO_HALF_PI);
    return s.np_len *
           vec2(cao_inner_integral(h1, h2, s), s.cos_n + s.n * s.sin_n);
}
