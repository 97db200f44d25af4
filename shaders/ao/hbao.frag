// hbao.frag - horizon-based ambient occlusion, the SSAO baseline.
//
// Implements Bavoil, Sainz, Dimitrov, "Image-Space Horizon-Based Ambient
// Occlusion", SIGGRAPH 2008 talk (and the ShaderX7 chapter; Sainz GDC 2008
// calls the precursor "horizon split AO"), docs/DESIGN.md section 4:
//   AO = 1 - (1/N_d) sum_dirs sum_steps W(r_i) (sin h_i - sin h_{i-1}),
//   h_0 = t + bias (tangent angle plus angle bias), h_i the running horizon
//   (highest elevation so far), W(r) = 1 - r^2/R^2, samples with r >= R
//   ignored. This per-step attenuation is the talk's; without W it collapses
//   to 1 - (1/N_d) sum (sin h - sin t). Angles are elevations above the view
//   plane (view-space z is the zenith), as in the talk.
// N_d = CAO_DIRECTIONS directions, rotated per pixel by the noise tile (and
// per frame with CAO_FRAME_NOISE, noise=frame: ssao_common.glsl);
// N_s = CAO_STEPS steps each, the first one jittered, out to the projected
// radius of R, samples snapped to pixel centres (as NVIDIA's SDK 10 sample).
// The tangent t comes from the G-buffer normal: the tangent of the surface
// inside the slice plane (the plane through the eye that holds the screen
// direction) - the same vector the talk gets from depth derivatives along
// the direction, so a plane's samples inside the slice lie exactly on it.
// Samples snapped to pixel centres leave the slice a little and can rise
// above t on a plane: that false occlusion is part of what the bias is for
// (bias off: an open plane reads 0.97 in tests/test_ssao.c).
// Departures, labelled:
//   - a radius under N_s + 1 px gets fewer steps, so that each is >= 1 px;
//     under 2 px no step fits and AO = 1;
//   - no cap on the screen radius (the SDK sample's GL port caps it at
//     100 px, its MaxRadiusPixels, for cost: samples that far apart thrash
//     the texture cache): far steps read a coarser level of the depth MIP
//     chain instead (cao_far_sample, ssao_common.glsl; docs/DESIGN.md 15;
//     HBAO+ gets the same locality from deinterleaved depth). The radius
//     is bounded by the image's diagonal only: no step beyond it lands in
//     the image;
//   - no contrast/strength multiplier (the SDK sample has one): AO is the
//     formula as is, so it can be compared with the reference;
//   - the angle bias is added to the angle (as the talk), not to tan(t).
// Knobs: CAO_DIRECTIONS, CAO_STEPS (#defines: loop bounds fixed at compile
// time), u_radius (R, world units), u_bias_rad (angle bias, radians, >= 0).
// The bilateral blur is a separate pass (blur.frag).
#include "common.glsl"
#include "ssao_common.glsl"

#ifndef CAO_DIRECTIONS
#define CAO_DIRECTIONS 16 // NVIDIA SDK 10 sample
#endif
#ifndef CAO_STEPS
#define CAO_STEPS 8 // NVIDIA SDK 10 sample
#endif

uniform float u_bias_rad;

// The surface tangent at P in the slice plane through P's view ray (unit
// direction V, from the camera) and screen direction dir, pointing the way
// the samples go; its sine of elevation. Departure from the sample: the
// plane is spanned by V, not by P, so that an orthographic view (parallel
// rays) gets the right slice too (docs/DESIGN.md 11); for a perspective
// one V = P / |P| and nothing changes.
float sin_tangent(vec3 V, vec3 N, vec2 dir)
{
    vec3 D = vec3(dir, 0.0);
    vec3 ortho = D - dot(D, V) * V; // the slice's direction at P, across V
    vec3 T = cross(cross(V, D), N);
    if (!(dot(T, T) > 1e-20)) // tangent plane holds the view ray: edge-on
        T = ortho;
    if (dot(T, ortho) < 0.0)
        T = -T;
    return T.z * inversesqrt(dot(T, T));
}

// Occlusion along one direction: the talk's per-step horizon accumulation.
float occlusion_along(ivec2 p, vec3 P, vec3 N, vec2 dir, float step_px,
                      float jitter, int n_steps)
{
    float R2 = u_radius * u_radius;
    float t = asin(clamp(sin_tangent(-cao_to_eye_at(p), N, dir), -1.0, 1.0));
    float sin_h = sin(min(t + u_bias_rad, 0.5 * CAO_PI_F));
    float occ = 0.0;
    vec2 centre = vec2(p) + 0.5;
    for (int s = 1; s <= CAO_STEPS; s++) {
        if (s > n_steps)
            break;
        // Offsets (jitter + s) * step: >= 1 px, so never the pixel itself.
        float t = step_px * (jitter + float(s));
        vec3 q = cao_far_sample(ivec2(floor(centre + dir * t)), t);
        if (cao_is_background(q.x))
            continue;
        vec3 D = cao_view_pos(q.yz, q.x) - P;
        float r2 = dot(D, D);
        if (!(r2 < R2) || !(r2 > 0.0))
            continue;
        float sin_e = D.z * inversesqrt(r2);
        if (sin_e > sin_h) {
            occ += (1.0 - r2 / R2) * (sin_e - sin_h);
            sin_h = sin_e;
        }
    }
    return occ;
}

void main()
{
    ivec2 p = ivec2(gl_FragCoord.xy);
    float d = cao_depth(p);
    if (cao_is_background(d)) {
        cao_write_ao(1.0);
        return;
    }
    float radius_px =
        min(u_radius * cao_pixels_per_unit(d), length(vec2(u_size)));
    // Step = radius / (n + 1) as in the SDK sample; n <= radius - 1 keeps
    // every step >= 1 px.
    int n_steps = min(CAO_STEPS, int(radius_px) - 1);
    if (n_steps < 1) {
        cao_write_ao(1.0);
        return;
    }
    float step_px = radius_px / float(n_steps + 1);
    vec3 P = cao_view_pos_at(p, d);
    vec3 N = cao_normal(p);
    vec3 rnd = cao_rotation_noise(p); // this frame's (direction, jitter)
    const float turn = 2.0 * CAO_PI_F / float(CAO_DIRECTIONS);
    vec2 turn_cs = vec2(cos(turn), sin(turn));
    vec2 dir = rnd.xy;
    float occ = 0.0;
    for (int i = 0; i < CAO_DIRECTIONS; i++) {
        occ += occlusion_along(p, P, N, dir, step_px, rnd.z, n_steps);
        dir = cao_rotate(dir, turn_cs);
    }
    cao_write_ao(1.0 - occ / float(CAO_DIRECTIONS));
}
