// curv_horizon.glsl - curv's slice horizon (horizon=slice, the default):
// on the tiles where the G-buffer shows another surface within reach
// (docs/DESIGN.md 10.1), the occlusion of everything the depth buffer holds
// within R - a crease's other face, a contact, another object and the
// surface's own shape - from the highest of four taps (six with steps=6,
// eight with steps=8) on each side of fixed slices, through GTAO's slice
// integral
// (Jimenez et al. 2016, section 4, eq. (10); horizon.glsl).
// CAO_CURV_SLICES (the slices knob): 4, the default, the screen axes and
// the two diagonals; 2, the axes alone. docs/DESIGN.md 10.6-10.8, 13.12,
// 13.13.
// Included after crease.glsl (cao_falloff) and horizon.glsl.
//
// Departures from GTAO (gtao.frag), labelled:
//   - no noise: the slices are fixed screen directions and the taps sit at
//     fixed fractions of the projected radius (CAO_SLICE_TAP_*: 0.1, 0.25,
//     0.5, 0.8, and with steps=6 0.65 and 0.95 (cao_side_taps); two
//     slices: CAO_SLICE2_TAP_*; no nearer than two pixels
//     at half size, docs/DESIGN.md 13.10), so two frames of a
//     still camera are bit-identical; a tap between pixels mixes the
//     cosines of the two it lies between (read by one gather, for a
//     horizon continuous in the radius: docs/DESIGN.md 10.8); fixed slices are
//     a biased quadrature of the azimuth integral, which the division by the
//     open hemisphere through the same slices keeps exact on planes
//     (horizon.glsl). Its error turns with the camera (a slice is fixed to the
//     screen, not to the surface), which is what flickers under motion: four
//     slices cut that flicker by a half or more (docs/DESIGN.md 10.7);
//   - falloff: a tap's horizon counts fully within R and falls linearly to
//     the open horizon at CAO_HORIZON_FALLOFF_R x R (as XeGTAO's falloff;
//     gtao.frag cuts at R), which measured lower RMSE on eight of nine
//     scenes than the cut (cao_constants.h);
//   - a tap with a gap before it and after it on its side (a thin
//     occluder detached from the pixel's surface), or with the pixel's own
//     plane before it and after it (a thin thing floating in front of the
//     surface), keeps CAO_THIN_OCCLUDER_SHARE of its horizon
//     (cao_slice_side; docs/DESIGN.md 13.9, 13.14);
//   - overhang=on (CAO_OVERHANG; off by default): a silhouette tap whose
//     surface faces the pixel's is taken to go on behind what the camera
//     sees, so that the floor under an overhang sees its hidden underside
//     (cao_underside_cos; docs/DESIGN.md 13.11);
//   - the curvature term is not multiplied in where this runs: the horizon
//     already reads the surface's own concavity, and counting both darkened
//     every concave tile (docs/DESIGN.md 10.6).

#ifndef CAO_CURV_SLICES
#define CAO_CURV_SLICES 4
#endif
// CAO_CURV_STEPS (the steps knob): the taps a slice side reads, 4 (the
// default), 6 or 8 (cao_side_taps).
#ifndef CAO_CURV_STEPS
#define CAO_CURV_STEPS 4
#endif

// The pixel's view ray and its change per pixel step along a slice (an axis
// or a diagonal): cao_view_pos is affine in the pixel centre and in depth,
// so the point m steps along at depth d is (o + m o_step) + d (r + m
// r_step), one multiply-add per component where cao_view_pos_at divides by
// the size and the projection.
struct cao_axis_rays {
    vec3 o, r;           // the pixel's ray: origin and direction (depth 1)
    vec3 o_step, r_step; // their change per step along the slice
};

// The pixel's ray with its change per pixel in x and in y, read once for
// all slices: a slice's step is the sum of those along its axis.
struct cao_pixel_rays {
    vec3 o, r, o_x, r_x, o_y, r_y;
};

cao_pixel_rays cao_pixel_rays_at(ivec2 p)
{
    vec2 c = vec2(p) + 0.5;
    vec3 o = cao_view_ray_origin(c), r = cao_view_ray_dir(c);
    vec2 cx = c + vec2(1.0, 0.0), cy = c + vec2(0.0, 1.0);
    return cao_pixel_rays(o, r, cao_view_ray_origin(cx) - o,
                          cao_view_ray_dir(cx) - r, cao_view_ray_origin(cy) - o,
                          cao_view_ray_dir(cy) - r);
}

cao_axis_rays cao_axis_rays_of(cao_pixel_rays p, ivec2 axis)
{
    vec2 f = vec2(axis);
    return cao_axis_rays(p.o, p.r, f.x * p.o_x + f.y * p.o_y,
                         f.x * p.r_x + f.y * p.r_y);
}

// The ray of the pixel m steps along the slice (m < 0 on the -axis side),
// per unit of linear depth, and the offset from the pixel's point pc of the
// point on it at linear depth dq.
vec3 cao_tap_ray(int m, cao_axis_rays a)
{
    return a.r + float(m) * a.r_step;
}

vec3 cao_tap_offset(float dq, int m, cao_axis_rays a, vec3 pc)
{
    return (a.o + float(m) * a.o_step) + dq * cao_tap_ray(m, a) - pc;
}

// The tap m steps along the slice at linear depth dq: .x the cosine from V of
// its horizon with the falloff applied (open_cos, the hemisphere's boundary,
// when it is background or beyond the falloff), .y the falloff's weight (0 for
// background), which says how far the tap is from being something within reach
// of the pixel.
vec2 cao_slice_tap(float dq, int m, cao_axis_rays a, vec3 pc, vec3 V,
                   float open_cos)
{
    if (cao_is_background(dq))
        return vec2(open_cos, 0.0);
    vec3 D = cao_tap_offset(dq, m, a, pc);
    float dist = length(D);
    if (!(dist > 0.0))
        return vec2(open_cos, 1.0);
    float w = cao_falloff(dist, CAO_HORIZON_FALLOFF_R);
    return vec2(mix(open_cos, dot(D, V) / dist, w), w);
}

#ifdef CAO_OVERHANG
// Departure from GTAO, labelled (overhang=on): the hidden underside. The
// depth buffer holds the front of a silhouette; an underside over the
// pixel (a rock's overhang above the floor) lies behind it, where the
// surface seen edge-on goes on along the view ray. The tap's surface is
// taken to go on that way for CAO_OVERHANG_LENGTH_R x R: the cosine from V
// of the point of that segment nearest the pixel, with the falloff, or -2
// where it is background, out of reach or below the pixel's plane.
// Whether the tap is such a silhouette is cao_underside_weight's to say.
float cao_underside_cos(float dq, int m, cao_axis_rays a, vec3 pc, vec3 V,
                        vec3 N, float open_cos)
{
    if (cao_is_background(dq))
        return -2.0;
    vec3 ray = cao_tap_ray(m, a);
    vec3 D = cao_tap_offset(dq, m, a, pc);
    float toward = -dot(D, ray);
    if (!(toward > 0.0)) // the pixel is not behind the tap: the tap itself
        return -2.0;
    float ray2 = dot(ray, ray);
    float behind = min(toward / ray2,
                       CAO_OVERHANG_LENGTH_R * u_radius * inversesqrt(ray2));
    vec3 E = D + behind * ray;
    float dist = length(E);
    float w = cao_falloff(dist, CAO_HORIZON_FALLOFF_R);
    if (!(w > 0.0) || !(dot(E, N) > 0.0))
        return -2.0;
    return mix(open_cos, dot(E, V) / dist, w);
}

// How far the tap at q is a silhouette with an underside over the pixel
// (normal N): its normal faces N (an underside, not a wall beside the
// pixel) and the camera sees it edge-on (the surface goes on behind it);
// both ramps are continuous (cao_constants.h, CAO_OVERHANG_*).
float cao_underside_weight(ivec2 q, vec3 N)
{
    vec3 nt = cao_normal(q);
    vec3 ray = cao_view_ray_dir(vec2(q) + 0.5);
    float facing = clamp((-dot(nt, N) - CAO_OVERHANG_FACING_LO) /
                             (CAO_OVERHANG_FACING_HI - CAO_OVERHANG_FACING_LO),
                         0.0, 1.0);
    float edge_on = abs(dot(nt, ray)) * inversesqrt(dot(ray, ray));
    return facing *
           clamp((CAO_OVERHANG_EDGE_ON_HI - edge_on) /
                     (CAO_OVERHANG_EDGE_ON_HI - CAO_OVERHANG_EDGE_ON_LO),
                 0.0, 1.0);
}
#endif

// The nearest a tap comes, in steps: at half size CAO_SLICE_TAP_MIN_PX_HALF
// (2: a tap one pixel away read the downsample's error, which flickered;
// cao_constants.h), at full size one.
#ifdef CAO_HALF_SIZE
#define CAO_SLICE_TAP_MIN CAO_SLICE_TAP_MIN_PX_HALF
#else
#define CAO_SLICE_TAP_MIN 1.0
#endif

// The taps' offsets in steps of a slice: CAO_SLICE_TAP_* (CAO_SLICE2_TAP_*
// with two slices) times the radius in steps, at least CAO_SLICE_TAP_MIN,
// not rounded (cao_slice_side reads between pixels).
vec4 cao_slice_taps_px(float radius_px)
{
#if CAO_CURV_SLICES == 4
    vec4 share = vec4(CAO_SLICE_TAP_CLOSE, CAO_SLICE_TAP_NEAR,
                      CAO_SLICE_TAP_MID, CAO_SLICE_TAP_FAR);
#else
    vec4 share = vec4(CAO_SLICE2_TAP_CLOSE, CAO_SLICE2_TAP_NEAR,
                      CAO_SLICE2_TAP_MID, CAO_SLICE2_TAP_FAR);
#endif
    return max(radius_px * share, vec4(CAO_SLICE_TAP_MIN));
}

// A side's taps, nearest first: the four of cao_slice_taps_px; with
// steps=6 those and two more on the outer half, one halfway
// between the last two and one past the last by half their gap (0.1, 0.25,
// 0.5, 0.65, 0.8, 0.95 of the radius with four slices); with steps=8 one
// halfway between each two and one past the last (0.1, 0.175, 0.25, 0.375,
// 0.5, 0.65, 0.8, 0.95). Four taps miss the highest point of a contact's
// horizon between them: on the duck, where the body's underside meets the
// floor, GTAO with 32 steps a side gives contact capture 0.74 and four taps
// 0.61. The outer two buy most of that (six: 0.705, eight: 0.74); the
// inner ones land on the spider's legs over the floor, which the depth
// buffer cannot tell from solid, and took objects' edge band above HBAO's.
// Six are not the default for their time: 1.1-1.3x four's AO time, past
// GTAO 1 x 2's on two scenes (docs/DESIGN.md 13.12, 13.13).
void cao_side_taps(vec4 taps, out float t[CAO_CURV_STEPS])
{
#if CAO_CURV_STEPS == 8
    for (int k = 0; k < 3; ++k) {
        t[2 * k] = taps[k];
        t[2 * k + 1] = 0.5 * (taps[k] + taps[k + 1]);
    }
    t[6] = taps.w;
    t[7] = taps.w + 0.5 * (taps.w - taps.z);
#elif CAO_CURV_STEPS == 6
    for (int k = 0; k < 3; ++k)
        t[k] = taps[k];
    t[3] = 0.5 * (taps.z + taps.w);
    t[4] = taps.w;
    t[5] = taps.w + 0.5 * (taps.w - taps.z);
#else
    for (int k = 0; k < 4; ++k)
        t[k] = taps[k];
#endif
}

// The index of the next of the four taps after tap i, whose gap says
// whether tap i is a thin detached occluder (cao_slice_side): the four's
// spacing stays the measure of thin with six or eight taps, for a tap
// between two of them is read at a finer spacing than a thin occluder is
// defined by (with the next tap's gap instead, the spider's legs on
// objects read thick: its edge band 0.114 -> 0.117 with eight). With six,
// the last of the four has a tap after it (0.95) and reads that one's gap;
// against taking it as thick, as four and eight do: the duck's contact
// 0.705 -> 0.701, objects' edge band 0.107 -> 0.106, the dragon's RMSE
// 0.0312 -> 0.0305, the thin rod of tests/test_thin_occluder.c 1.48x ->
// 1.23x the reference's occlusion at full size. The last tap has none:
// CAO_CURV_STEPS, taken as thick.
int cao_next_of_four(int i)
{
#if CAO_CURV_STEPS == 8
    return (i & 1) == 0 ? i + 2 : i + 1;
#elif CAO_CURV_STEPS == 6
    return i < 2 ? i + 1 : (i < 4 ? 4 : i + 1);
#else
    return i + 1;
#endif
}

// The linear depths at q0 and q0 + s, neighbours along a slice (s an axis
// or a diagonal step, so both lie in one 2x2 block): one textureGather; 0
// outside the image, as cao_depth, since the library binds this pass's
// depth through a sampler with a border of 0 (cao_curv.c), which cost
// nothing where testing each texel cost 1.3 ms of the spheres' 16 ms pass
// at 1280 x 720. s is a constant where this is inlined, so the block's
// corner and the two texels' places in it fold to constants (a corner
// found by min(q0, q1) left a dynamic index into the gathered vec4: 1 ms
// more). docs/DESIGN.md 13.8.
vec2 cao_depth_pair(ivec2 q0, ivec2 s)
{
    ivec2 o0 = -min(s, ivec2(0)), o1 = max(s, ivec2(0));
    vec4 b = cao_depth_block(q0 - o0);
    return vec2(b[o0.x + 2 * o0.y], b[o1.x + 2 * o1.y]);
}

// How far a tap lies on the pixel's own tangent plane: within reach (its
// falloff weight w) and no higher above the open horizon than
// CAO_FLOATING_PLANE_COS in cosine (c its horizon's cosine).
float cao_on_own_plane(float c, float w, float open_cos)
{
    return w * (1.0 - clamp((c - open_cos) / CAO_FLOATING_PLANE_COS, 0.0, 1.0));
}

// The highest horizon on one side (side = 1 along the axis, -1 against
// it): the largest cosine of its taps (cao_side_taps). A tap between two pixels
// of the slice reads both and mixes their cosines by its fraction, so that its
// horizon changes continuously with the projected radius; rounded to the
// nearest pixel, a tap jumped by a pixel where the radius crossed a half step,
// which at the motion frames' radii (a few pixels) moved the far tap by 20 %
// and flickered (docs/DESIGN.md 10.8).
//
// Departure from GTAO, labelled: a thin detached occluder. A tap with a
// gap before it (a nearer tap on the side read background or lay past the
// falloff) and a gap after it (the next tap does) is something that is
// neither connected to the pixel's surface nor wider than the taps'
// spacing - another leg of a spider, seen past the floor far behind. The
// depth buffer holds its front only, and the slice integral takes the
// whole arc below its horizon as solid, where the thing itself covers a
// few degrees of it. Its horizon counts CAO_THIN_OCCLUDER_SHARE of the
// way up from the open one (the gaps are falloff weights, so the share
// changes continuously). The last tap has no tap after it and is taken as
// thick: taken as thin there, the dragon's head seen past a gap in its
// coils read as thin and the dragon's RMSE rose 0.0304 -> 0.0403.
// docs/DESIGN.md 13.9.
//
// The same share goes to a tap floating in front of the pixel's surface:
// the tap before it and the tap after it (the next of the four, as for the
// gap) lie on the pixel's own tangent plane, within reach
// (cao_on_own_plane) - a truck's mirror before its door, a spider's leg
// over the floor next to the pixel. The depth buffer takes the space
// behind such a thing as solid too. Only a neighbour within reach counts
// as on the plane: a tap past the falloff reads the open horizon as well,
// and taken as on the plane it made a bowl's rim and a room's ceiling
// corners thin (docs/DESIGN.md 13.14).
//
// With overhang=on, each tap short of full weight also offers the hidden
// underside behind it (cao_underside_cos), discounted like a thin tap's
// horizon; the highest such candidate of the side is weighed by whether
// its tap is such a silhouette, which reads one normal a side, not one a
// tap (a normal a tap cost 1.8x the pass's time on the spheres).
float cao_slice_side(ivec2 p, ivec2 axis, int side, vec4 taps, cao_axis_rays a,
                     vec3 pc, vec3 V, vec3 N, float open_cos)
{
    // w[n] = 1, on[n] = 0: past the last tap there is no gap and no plane,
    // so it is taken as thick (cao_next_of_four is at most n)
    const int n = CAO_CURV_STEPS;
    float t[n], c[n], w[n + 1], on[n + 1];
    cao_side_taps(taps, t);
    w[n] = 1.0;
    on[n] = 0.0;
#ifdef CAO_OVERHANG
    float under[n]; // each tap's hidden-underside candidate, or -2
#endif
    for (int i = 0; i < n; ++i) {
        float below = floor(t[i]);
        int m = side * int(below);
        vec2 d = cao_depth_pair(p + axis * m, axis * side);
        vec2 t0 = cao_slice_tap(d.x, m, a, pc, V, open_cos);
        vec2 t1 = cao_slice_tap(d.y, m + side, a, pc, V, open_cos);
        float f = t[i] - below;
        c[i] = mix(t0.x, t1.x, f);
        w[i] = mix(t0.y, t1.y, f);
        on[i] = cao_on_own_plane(c[i], w[i], open_cos);
#ifdef CAO_OVERHANG
        under[i] = w[i] < 1.0 ? cao_underside_cos(d.x, m, a, pc, V, N, open_cos)
                              : -2.0;
#endif
    }
    float best = open_cos, gap_before = 0.0, on_before = 1.0; // the pixel
#ifdef CAO_OVERHANG
    float under_best = -2.0;
    int under_tap = 0;
#endif
    for (int i = 0; i < n; ++i) {
        // how far the tap is a thin detached occluder: gaps on both sides,
        // or the pixel's own plane on both sides
        int next = cao_next_of_four(i);
        float detached =
            max(gap_before * (1.0 - w[next]), on_before * on[next]);
        float thin = (1.0 - CAO_THIN_OCCLUDER_SHARE) * detached;
        best = max(best, c[i] - thin * (c[i] - open_cos));
#ifdef CAO_OVERHANG
        // a thin occluder (a spider's leg) has no underside to speak of
        float u = under[i] - detached * (under[i] - open_cos);
        if (under[i] > -2.0 && u > under_best) {
            under_best = u;
            under_tap = i;
        }
#endif
        gap_before = max(gap_before, 1.0 - w[i]);
        on_before = on[i];
    }
#ifdef CAO_OVERHANG
    if (under_best > best) {
        // the tap's pixel, as the first loop read it
        ivec2 q = p + axis * (side * int(floor(t[under_tap])));
        best = mix(best, under_best, cao_underside_weight(q, N));
    }
#endif
    return best;
}

// (|n_p| a, |n_p| a_open) of the slice along screen axis `axis`.
vec2 cao_axis_slice(ivec2 p, ivec2 axis, vec3 pc, vec3 n, vec3 V, vec4 taps,
                    cao_pixel_rays rays)
{
    cao_slice s;
    if (!cao_slice_setup(n, V, vec2(axis), s))
        return vec2(0.0);
    cao_axis_rays a = cao_axis_rays_of(rays, axis);
    float c_minus = cao_slice_side(p, axis, -1, taps, a, pc, V, n,
                                   cao_slice_open_cos(s, -1.0));
    float c_plus = cao_slice_side(p, axis, 1, taps, a, pc, V, n,
                                  cao_slice_open_cos(s, 1.0));
    return cao_slice_arc(s, c_minus, c_plus);
}

// Occlusion at pixel p (linear depth d, view position pc, normal n).
float cao_slice_horizon_occlusion(ivec2 p, float d, vec3 pc, vec3 n)
{
    vec3 V = cao_to_eye_at(p);
    // gtao.frag's search radius, bounded like the crease taps
    float radius_px = min(cao_horizon_radius_px(d), float(CAO_CREASE_MAX_PX));
    vec4 taps = cao_slice_taps_px(radius_px);
    cao_pixel_rays rays = cao_pixel_rays_at(p);
    vec2 vis = cao_axis_slice(p, ivec2(1, 0), pc, n, V, taps, rays) +
               cao_axis_slice(p, ivec2(0, 1), pc, n, V, taps, rays);
#if CAO_CURV_SLICES == 4
    // a diagonal step is sqrt(2) px: the same distances in fewer steps
    vec4 diagonal_taps = cao_slice_taps_px(radius_px * 0.70710678);
    vis += cao_axis_slice(p, ivec2(1, 1), pc, n, V, diagonal_taps, rays) +
           cao_axis_slice(p, ivec2(1, -1), pc, n, V, diagonal_taps, rays);
#endif
    return vis.y > 1e-6 ? clamp(1.0 - vis.x / vis.y, 0.0, 1.0) : 0.0;
}
