// crytek.frag - sphere-sampling SSAO, the one users start from.
//
// Implements Mittring, "Finding Next Gen - CryEngine 2", SIGGRAPH 2007
// course "Advanced Real-Time Rendering in 3D Graphics and Games", ch. 8,
// section "Screen-Space Ambient Occlusion"; docs/DESIGN.md section 4:
// CAO_SAMPLES points in a sphere of radius R around the pixel's view-space
// point, the kernel randomly rotated per pixel with a 4x4 tile (done as a
// reflection in a random plane, reflect(kernel, random unit vector), as in
// Kajalin's ShaderX7 chapter on the same CryEngine 2 shader), each point
// projected to the screen and compared with the depth buffer there:
//   occluded  iff  eps < d_sample - d_buffer < R      (range check)
//   AO = 1 - occluded / CAO_SAMPLES.
// Faithful to the classic method, the whole sphere is sampled with no regard
// for the normal, so an open plane facing the camera reads about 0.5 (half
// the sphere lies under it; lighter at grazing angles, where the surface
// covering a sample lies more than R in front and fails the range check)
// and a crease darker still: what users of the method know. It is not the
// cosine-weighted visibility of docs/DESIGN.md section 1.
// Departures, labelled:
//   - the kernel is a fixed stratified set made here (Fibonacci directions,
//     radii r = u^(1/3) with u a golden-ratio sequence: uniform in the
//     ball's volume); the course publishes no kernel;
//   - sample points are projected with the true projection; the original
//     shader scales a screen-space kernel by 1/depth, the same on the axis
//     and slightly different off it;
//   - the range check is a hard cut at R; a failed check, a sample behind
//     the camera, outside the image or on background counts as open;
//   - no normal input: the method reads depth only (as the original).
// Per frame (CAO_FRAME_NOISE, noise=frame; docs/DESIGN.md 4.1): the
// reflected kernel is also turned by u_frame_noise, a rotation drawn per
// frame from a low-discrepancy sequence (src/lib/cao_frame_noise.c), the
// identity at frame 0. Departure: Mittring's tile is the same every frame.
// Knobs: CAO_SAMPLES (#define), u_radius (R). The blur is blur.frag.
#define CAO_NOISE_PLANES 1 // ssao_common.glsl: this pass's noise is planes
#include "common.glsl"
#include "ssao_common.glsl"

#ifdef CAO_FRAME_NOISE
uniform mat4 u_frame_noise; // this frame's turn of the kernel (upper 3x3)
#endif

#ifndef CAO_SAMPLES
#define CAO_SAMPLES 16 // cao_desc default
#endif

// The buffer must lie this far (relative to the sample's depth) in front of
// a sample to occlude it: above R32F depth resolution and the chord error
// of finely tessellated surfaces, far below R in any scene we render.
#define CAO_CRYTEK_DEPTH_EPS_REL 1e-3
#define CAO_GOLDEN_ANGLE 2.39996322972865 // pi (3 - sqrt 5)
#define CAO_GOLDEN_FRAC 0.61803398874989

// Kernel point k of CAO_SAMPLES in the unit ball.
vec3 kernel_point(int k)
{
    float u = (float(k) + 0.5) / float(CAO_SAMPLES);
    float z = 1.0 - 2.0 * u;
    float rho = sqrt(max(0.0, 1.0 - z * z));
    float phi = CAO_GOLDEN_ANGLE * float(k);
    float r = pow(fract((float(k) + 0.5) * CAO_GOLDEN_FRAC), 1.0 / 3.0);
    return r * vec3(rho * cos(phi), rho * sin(phi), z);
}

bool occludes(vec3 S)
{
    float ds = -S.z;
    if (!(ds > 0.0))
        return false;
    ivec2 q = ivec2(floor(cao_project(S)));
    float db = cao_depth(q); // 0 (background) outside the image
    if (cao_is_background(db))
        return false;
    float in_front = ds - db;
    return in_front > CAO_CRYTEK_DEPTH_EPS_REL * ds && in_front < u_radius;
}

void main()
{
    ivec2 p = ivec2(gl_FragCoord.xy);
    float d = cao_depth(p);
    if (cao_is_background(d)) {
        cao_write_ao(1.0);
        return;
    }
    vec3 P = cao_view_pos_at(p, d);
    vec3 plane = cao_noise(p).xyz;
    plane *= inversesqrt(max(dot(plane, plane), 1e-12));
    int occluded = 0;
    for (int k = 0; k < CAO_SAMPLES; k++) {
        vec3 offset = reflect(kernel_point(k), plane);
#ifdef CAO_FRAME_NOISE
        offset = mat3(u_frame_noise) * offset;
#endif
        vec3 S = P + u_radius * offset;
        occluded += occludes(S) ? 1 : 0;
    }
    cao_write_ao(1.0 - float(occluded) / float(CAO_SAMPLES));
}
