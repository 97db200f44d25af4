// crease.glsl - occlusion by a second surface that the pixel's own
// curvature cannot see: a crease (two faces meeting at an edge: flat-shaded
// faces, a floor meeting a wall, a fillet narrower than a pixel) or another
// object within reach (contact). Included after common.glsl.
//
// The model: the other surface is a half-plane, the tangent plane of a tap
// that lies on it (its view position and G-buffer normal), meeting the
// pixel's own tangent plane at a line - the wedge of docs/DESIGN.md section
// 2. The wedge's occlusion for rays of length R is in closed form:
//   occlusion = [S(min(c,1)) - cos(gamma) q^2 S(v)] / pi,
//   S(u) = acos u - u sqrt(1 - u^2), gamma = pi - beta,
//   q^2 = 1 - c^2 sin^2 gamma, v = c cos(gamma) / q, c = s / R,
// with s the distance from the pixel to the edge along its tangent plane and
// beta the interior opening angle (pi: flat, pi/2: floor and wall). The C
// oracle is cao_occlusion_wedge() (src/lib/cao_closed_forms.c).
//
// Departures, all labelled:
//   - the second surface is extrapolated from one tap as an unbounded
//     half-plane: exact for a crease between planar faces, an approximation
//     for a curved or finite occluder (a sphere's tangent plane at the tap);
//   - a tap is read as "another surface" only when its normal differs from
//     the pixel's by more than CAO_CREASE_COS (a crease) or it lies off the
//     pixel's plane (a contact): gentle turns are left to the curvature
//     term, so nothing is counted twice; every such decision hands over
//     linearly instead of switching, where a switch drew a line that
//     flickered under camera motion (docs/DESIGN.md 10.3);
//   - several taps that reveal the same plane (normals within
//     CAO_CREASE_SAME_PLANE_COS and offsets within CAO_CREASE_SAME_PLANE_R x R)
//     are one crease (the largest occlusion); different planes combine as
//     independent occluders, 1 - prod(1 - o_i), which is exact for
//     orthogonal walls meeting at a corner (0.75 at c = 0);
//   - contact readings are quarter-horizon shares of disjoint quarters of
//     the azimuths, so they add (and their sum combines with the creases as
//     one more independent occluder). A direction whose crease hands over
//     to its contact reading (cao_crease_straightness) splits its occlusion
//     between the two in that proportion. Departure from the first
//     version, which combined every direction as an independent occluder
//     and so read a pit too open (1 - (1 - o)^4 for 4 o; on the nine
//     scenes at 640 x 360 RMSE lower on six, by up to 1.2 %, the engine
//     0.1229 -> 0.1214, none higher by more than 0.0001).

#ifndef CAO_CREASE
#define CAO_CREASE 1
#endif
#ifndef CAO_CONTACT
#define CAO_CONTACT 1
#endif

// S(u) of the wedge form: the area-like term of a disk segment, pi at -1.
float cao_segment(float u)
{
    u = clamp(u, -1.0, 1.0);
    return acos(u) - u * sqrt(max(1.0 - u * u, 0.0));
}

// Occlusion of a wedge whose edge is at c = s / R from the pixel, for
// cosine-weighted rays of length R; the opening enters as gamma = pi - beta
// (the angle between the two faces' normals) by its cosine and sine, which
// are the normals' dot product and its complement - no trigonometry.
float cao_occlusion_wedge_cs(float c, float cg, float sg)
{
    c = max(c, 0.0);
    float q2 = 1.0 - c * c * sg * sg;
    if (!(q2 > 0.0))
        return 0.0;
    float q = sqrt(q2);
    float o = (cao_segment(min(c, 1.0)) - cg * q2 * cao_segment(c * cg / q)) /
              CAO_PI_F;
    return clamp(o, 0.0, 1.0);
}

// The half-plane a tap reveals: its occlusion, or -1 when the tap does not
// lie on a face that meets the pixel's plane at an edge between them -
// beyond the crease's reach, a face parallel to the pixel's but raised off
// its plane (a step, a terrace), a convex edge, a face whose edge is not
// between them - and so may still be another surface, read as a horizon
// (cao_contact_from_tap, which finds nothing below the pixel's plane);
// 0 when it lies on the pixel's own plane. Departure from the first
// version, which returned 0 for a raised parallel face and for taps out of
// reach: both are surfaces above the pixel (docs/DESIGN.md 10.3).
// pc, nc: the pixel's view position and normal; pq, nq: the tap's.
float cao_wedge_from_tap(vec3 pc, vec3 nc, vec3 pq, vec3 nq)
{
#if CAO_CREASE != 1
    return -1.0; // crease=off: every tap is at most a contact
#endif
    vec3 v = pq - pc;
    float reach = CAO_CREASE_REACH_R * u_radius;
    if (!(dot(v, v) <= reach * reach))
        return -1.0;
    float cg = clamp(dot(nc, nq), -1.0, 1.0); // cos(gamma), gamma = pi - beta
    if (cg > CAO_CREASE_COS)
        return cao_rises_off_plane(nc, v) ? -1.0 : 0.0;
    vec3 w = nq - cg * nc; // the tap normal's part in the pixel's plane
    float sg = length(w);  // sin(gamma)
    if (!(sg > 1e-6))
        return -1.0; // parallel planes: no edge to meet
    // u = -w / sg points from the pixel toward the edge, along the pixel's
    // plane; the edge lies where the tap's plane meets the pixel's:
    // s = dot(nq, v) / dot(nq, u), dot(nq, u) = -sg.
    float along = -dot(w, v) / sg; // the tap's distance along u
    float s = dot(nq, v) / -sg;
    // A crease has its edge between the pixel and the tap (a floor point,
    // the wall's foot, the tap on the wall). Elsewhere the tap's plane is
    // no face of a crease - a sphere's tangent plane meets the floor beyond
    // the tap - and extrapolating it would darken what it does not reach.
    float slack = CAO_CREASE_SLACK_R * u_radius;
    // Departure: an overhang (beta < pi/2) leans back over the pixel's
    // plane and its taps project behind the edge (along < s), so it fails
    // this test and reads as a contact. Accepting it when the tap is above
    // the plane lowered RMSE on all seven scenes swept (mean 0.100 -> 0.096)
    // but broke scale invariance on the stiff set (821 floor pixels by the
    // spheres' undersides moved by up to 0.55 under 1e-4 scaling), so it is
    // not done.
    bool between = s <= along + slack;
    if (!(s >= -slack && between))
        return -1.0;
    return cao_occlusion_wedge_cs(max(s, 0.0) / u_radius, cg, sg);
}

// Contact: a tap on another surface (no crease between it and the pixel)
// is not extrapolated - an object's tangent plane reaches far past the
// object - but read as a horizon, as GTAO reads its samples: a point at
// elevation h above the pixel's plane blocks the directions below h across
// the quarter of azimuths the tap stands for, a cosine-weighted share
// sin^2(h) / 4. Rays are R long, but a point beyond R still stands for the
// surface between it and the pixel, which rises to the same elevation
// within R if it is connected to the pixel's; an object far in front of the
// pixel is not, and would cast a halo. Departure, as GTAO's falloff: the
// share counts fully within R and fades linearly to 0 at
// CAO_CONTACT_FALLOFF_R x R (also no step at R, where a point crossing it
// switched a quarter of the horizon on and off as the camera moved).
// The weight of a point dist away: 1 within R, falling linearly to 0 at
// falloff_r x R (falloff_r > 1); the horizons of both readings use it
// (CAO_CONTACT_FALLOFF_R here, CAO_HORIZON_FALLOFF_R in
// curv_horizon.glsl).
float cao_falloff(float dist, float falloff_r)
{
    return clamp((falloff_r * u_radius - dist) / ((falloff_r - 1.0) * u_radius),
                 0.0, 1.0);
}

// The share itself, for a point dist away whose elevation above the
// pixel's plane has sine rise (none below the plane).
float cao_horizon_share(float dist, float rise)
{
#if CAO_CONTACT != 1
    return 0.0; // contact=off
#endif
    float fade = cao_falloff(dist, CAO_CONTACT_FALLOFF_R);
    float sin_h = max(rise, 0.0);
    return fade * 0.25 * sin_h * sin_h;
}

float cao_contact_from_tap(vec3 pc, vec3 nc, vec3 pq)
{
    vec3 v = pq - pc;
    float dist = length(v);
    if (!(dist > 0.0))
        return 0.0;
    return cao_horizon_share(dist, dot(nc, v) / dist);
}

// The view position of the point at pixel q from its depth alone (the
// horizon needs no normal); false for background.
bool cao_point_at(ivec2 q, out vec3 pos)
{
    float dq = cao_depth(q);
    pos = cao_view_pos_at(q, dq);
    return !cao_is_background(dq);
}

// The close tap's reading counts only what rises off the pixel's plane:
// a point a pixel or two away that lies within the crease angle of it is
// the same surface curving, the curvature term's, and its elevation there
// is of the order of the G-buffer's rounding. The share hands over linearly
// from the mask's angle (CAO_CREASE_MASK_SIN, below which the tile mask
// sees no jump and may leave the pixel out) to the crease angle.
float cao_close_contact_at(ivec2 q, vec3 pc, vec3 nh)
{
    vec3 pq;
    if (!cao_point_at(q, pq))
        return 0.0;
    vec3 v = pq - pc;
    float dist = length(v);
    if (!(dist > 0.0))
        return 0.0;
    float rise = dot(nh, v) / dist;
    float w = clamp((rise - CAO_CREASE_MASK_SIN) /
                        (CAO_CREASE_SIN - CAO_CREASE_MASK_SIN),
                    0.0, 1.0);
    return w * cao_horizon_share(dist, rise);
}

float cao_contact_at(ivec2 q, vec3 pc, vec3 nh)
{
    vec3 pq;
    return cao_point_at(q, pq) ? cao_contact_from_tap(pc, nh, pq) : 0.0;
}

// The horizon along dir from the taps between the pixel and the far tap:
// the near tap (the curvature fit's) and two read for the horizon only, a
// close one and one between the near and the far tap
// (CAO_CONTACT_CLOSE_FAR, CAO_CONTACT_MID_FAR: the maximum of too few
// samples reads the horizon too low).
float cao_inner_contact(ivec2 p, ivec2 dir, vec3 pc, vec3 nh, cao_tap near,
                        int far_px)
{
    float contact = near.valid ? cao_contact_from_tap(pc, nh, near.pos) : 0.0;
    int close_px = max(int(float(far_px) * CAO_CONTACT_CLOSE_FAR + 0.5), 1);
    int mid_px = max(int(float(far_px) * CAO_CONTACT_MID_FAR), 1);
    contact = max(contact, cao_close_contact_at(p + dir * close_px, pc, nh));
    return max(contact, cao_contact_at(p + dir * mid_px, pc, nh));
}

// How straight the surface runs from the pixel to its near tap: 1 when the
// tap's normal is within acos(CAO_CREASE_STRAIGHT_COS) (2 degrees) of the
// pixel's (flat faces before a crease turn by 0) or past the crease angle
// (the crease lies before the near tap), 0 from acos(CAO_CREASE_BENT_COS)
// (8 degrees) on: a smooth bend, which the curvature term sees, so the far
// tap's turn is the same bend and no crease. Linear in the cosine between:
// a hard switch at one angle made creases come and go on smooth low-poly
// models as the camera moved (docs/DESIGN.md 10.3).
float cao_crease_straightness(vec3 nc, cao_tap near)
{
    float cn = dot(nc, near.n);
    if (!near.valid || cn < CAO_CREASE_COS)
        return 1.0;
    return clamp((cn - CAO_CREASE_BENT_COS) /
                     (CAO_CREASE_STRAIGHT_COS - CAO_CREASE_BENT_COS),
                 0.0, 1.0);
}

// The taps in direction dir: the far one (far_px) is a crease (the same
// surface turning, cao_wedge_from_tap), a contact or nothing; the nearer
// ones (cao_inner_contact) can only be contacts: an occluder nearer than
// the far tap's reach, which rays of length R meet first. Where the surface
// bends smoothly on the way (cao_crease_straightness < 1) the far tap's
// crease hands over to its contact reading. Returns the occlusion; plane
// receives the crease's plane (w = -1e30 for contacts, which never merge).
// nc is the pixel's normal for creases, nh for the contacts' horizon (the
// same but with filter=on: docs/DESIGN.md 10.2). wedge_share receives the
// part of the occlusion that is a crease's (the straightness, 0 for a
// contact), the rest is a horizon share.
float cao_crease_tap(ivec2 p, ivec2 dir, vec3 pc, vec3 nc, vec3 nh,
                     cao_tap near, int far_px, out vec4 plane,
                     out float wedge_share)
{
    plane = vec4(0.0, 0.0, 0.0, -1e30);
    wedge_share = 0.0;
    float contact = cao_inner_contact(p, dir, pc, nh, near, far_px);
    cao_tap far = cao_read_tap(p + dir * far_px);
    if (!far.valid)
        return contact;
    // The far tap's contact reading for every far tap, also where a
    // straight run's crease does not use it: branching around it (two call
    // sites) made the spheres' crease pass slower on llvmpipe, 45.2 -> 46.6
    // ms at 1280 x 720 (three interleaved runs each).
    float far_contact = cao_contact_from_tap(pc, nh, far.pos);
    float straight = cao_crease_straightness(nc, near);
    float occ =
        straight > 0.0 ? cao_wedge_from_tap(pc, nc, far.pos, far.n) : -1.0;
    if (occ >= 0.0) {
        plane = vec4(far.n, dot(far.n, far.pos));
        wedge_share = straight;
        return max(contact, mix(far_contact, occ, straight));
    }
    return max(contact, far_contact);
}

bool cao_same_plane(vec4 a, vec4 b)
{
    return dot(a.xyz, b.xyz) > CAO_CREASE_SAME_PLANE_COS &&
           abs(a.w - b.w) < CAO_CREASE_SAME_PLANE_R * u_radius;
}

// Pixels along each screen axis from the pixel to where its tangent plane
// is CAO_CREASE_FAR x R away (cao_plane_pixels, common.glsl).
ivec2 cao_crease_tap_distance(ivec2 p, vec3 pc, vec3 nc)
{
    return cao_plane_pixels(p, pc, nc, CAO_CREASE_FAR * u_radius,
                            CAO_CREASE_MAX_PX);
}

// Two taps' occlusions when they reveal the same plane become one crease
// (the larger), kept in the earlier tap's slot: a plane found twice is
// counted once.
void cao_merge_same_plane(inout float occ_later, inout float occ_earlier,
                          vec4 plane_later, vec4 plane_earlier)
{
    if (occ_later > 0.0 && occ_earlier > 0.0 &&
        cao_same_plane(plane_later, plane_earlier)) {
        occ_earlier = max(occ_later, occ_earlier);
        occ_later = 0.0;
    }
}

// Crease and contact occlusion at pixel p from one tap along each of the
// four screen axes, far_px pixels away (per axis); nc and nh as for
// cao_crease_tap.
// A plane found twice is one crease (its larger occlusion); distinct planes
// combine as independent occluders, contact shares add (header).
// The six pairs are written out, not looped over arrays: llvmpipe keeps a
// dynamically indexed array in memory and gathers it per lane, which made
// this merge cost more than all of the pass's taps (spheres 960x540: the
// pass 86 -> 57 ms with it removed).
float cao_crease_occlusion(ivec2 p, vec3 pc, vec3 nc, vec3 nh, cao_tap near[4],
                           ivec2 far_px)
{
    vec4 pl0, pl1, pl2, pl3, a;
    float o0 =
        cao_crease_tap(p, ivec2(1, 0), pc, nc, nh, near[0], far_px.x, pl0, a.x);
    float o1 = cao_crease_tap(p, ivec2(-1, 0), pc, nc, nh, near[1], far_px.x,
                              pl1, a.y);
    float o2 =
        cao_crease_tap(p, ivec2(0, 1), pc, nc, nh, near[2], far_px.y, pl2, a.z);
    float o3 = cao_crease_tap(p, ivec2(0, -1), pc, nc, nh, near[3], far_px.y,
                              pl3, a.w);
    cao_merge_same_plane(o1, o0, pl1, pl0);
    cao_merge_same_plane(o2, o0, pl2, pl0);
    cao_merge_same_plane(o2, o1, pl2, pl1);
    cao_merge_same_plane(o3, o0, pl3, pl0);
    cao_merge_same_plane(o3, o1, pl3, pl1);
    cao_merge_same_plane(o3, o2, pl3, pl2);
    vec4 o = vec4(o0, o1, o2, o3);
    vec4 wedge = a * o, horizon = o - wedge;
    float contacts = min(dot(horizon, vec4(1.0)), 1.0);
    vec4 open = 1.0 - wedge;
    return 1.0 - (1.0 - contacts) * open.x * open.y * open.z * open.w;
}
