// footprint.glsl - the pixel's normal over its footprint (docs/DESIGN.md
// 10.2): one bilinear fetch, at the pixel's centre, of the 2 x 2 block means
// of footprint.frag (cao_footprint.c), i.e. the coverage-weighted mean of
// the unit normals of the 3 x 3 pixels around it, tent-weighted. Included
// after common.glsl by curv.frag with the crease term and filter=on.
//
// Departure from the point sample: the crease half of the crease and
// contact term compares this mean, not the pixel's interpolated normal, with
// its taps' normals. That normal is a point sample of a field that jumps at
// every triangle edge and, on dense meshes, varies below a pixel: a
// sub-pixel camera move changes which triangle the pixel reads, and the
// creases found against it come and go.

layout(binding = 5) uniform sampler2D u_footprint; // (sum n, count) / 4

// +Z where the normals cancel, as for a zero normal (the pixel's own block
// always weighs in, so only opposite normals can).
vec3 cao_footprint_normal(ivec2 p)
{
    return cao_unit_or_z(
        texture(u_footprint, (vec2(p) + 0.5) / vec2(u_size)).xyz);
}
