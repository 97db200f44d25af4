// ssao_common.glsl - what the screen-space baselines (hbao.frag, crytek.frag,
// gtao.frag) share: the tiled per-pixel noise and the projection of a
// view-space point to pixels. Included after common.glsl (no #version, no
// main, no includes of its own: the library expands includes one level).
//
// Noise: a 4x4 RGBA16F tile made in C (src/cao_ssao.c) from desc.seed and
// read with texelFetch at (pixel mod 4), so no sampler wrap state is needed.
// Its meaning is per method:
//   hbao, gtao: .xy = (cos, sin) of the per-pixel rotation, .z = jitter of
//               the first step in [0,1);
//   crytek:     .xyz = a unit vector, the plane the kernel is reflected in.
// Why 4x4 and not NVIDIA's 64x64: the default 4 px bilateral blur spans 9 px,
// more than two whole periods of a 4x4 tile, so the tile's pattern averages
// out completely; a 64x64 random texture leaves low-frequency noise that a
// 9-tap blur cannot remove. (HBAO+ interleaves a 4x4 pattern too.) The size,
// CAO_NOISE_SIZE, is in cao_constants.h, read by the C side that fills it.
// Per-frame noise (CAO_FRAME_NOISE, the knob noise=frame; docs/DESIGN.md
// 4.1): u_frame_noise offsets the tile each frame, set by the runner from
// cao_frame.frame_index (src/lib/cao_frame_noise.c); frame 0's offset is
// exactly none. Without CAO_FRAME_NOISE (noise=fixed) the tile is used as is.

layout(binding = 2) uniform sampler2D u_noise;

vec4 cao_noise(ivec2 p)
{
    // Pixels are >= 0, so the mask is the modulo.
    return texelFetch(u_noise, p & ivec2(CAO_NOISE_SIZE - 1), 0);
}

// Rotates 2D vector v by the angle whose (cos, sin) is cs.
vec2 cao_rotate(vec2 v, vec2 cs)
{
    return vec2(cs.x * v.x - cs.y * v.y, cs.y * v.x + cs.x * v.y);
}

#if defined(CAO_FRAME_NOISE) && !defined(CAO_NOISE_PLANES)
// hbao, gtao: (cos, sin) of this frame's turn of every pixel's rotation (a
// share of the tile's angle range), and the shift of the step jitter.
uniform vec3 u_frame_noise;
#endif

// hbao, gtao: the pixel's first direction (unit, .xy) and its step jitter in
// [0, 1) (.z), the tile's turned and shifted for this frame.
vec3 cao_rotation_noise(ivec2 p)
{
    vec4 rnd = cao_noise(p);
    vec2 dir = rnd.xy * inversesqrt(max(dot(rnd.xy, rnd.xy), 1e-12));
    float jitter = rnd.z;
#if defined(CAO_FRAME_NOISE) && !defined(CAO_NOISE_PLANES)
    dir = cao_rotate(dir, u_frame_noise.xy);
    jitter = fract(jitter + u_frame_noise.z);
#endif
    return vec3(dir, jitter);
}

// Continuous pixel coordinates of view-space point v (v.z < 0): the inverse
// of cao_view_pos, ndc = (v.xy P[0][0],P[1][1] - d P[2][0],P[2][1] +
// P[3][0],P[3][1]) / w(d) (perspective: v.xy P / d - P[2][*]).
vec2 cao_project(vec3 v)
{
    float d = -v.z;
    vec2 ndc = (v.xy * u_proj.xy - d * u_proj.zw + u_proj2.xy) / cao_clip_w(d);
    return (ndc * 0.5 + 0.5) * vec2(u_size);
}

// hbao, gtao: the depth MIP chain (depth_mip.frag, src/lib/cao_depth_mip.c;
// docs/DESIGN.md 15) on unit 3: its level k - 1 is level k of u_depth, the
// texel at c holding the depth of pixel min(c 2^k + 2^(k-1), u_size - 1),
// the one nearest the centre of the 2^k x 2^k block it covers.
layout(binding = 3) uniform sampler2D u_depth_mip;

// A sample at pixel q, dist_px from the pixel being shaded: (depth, the
// position of the pixel centre it was read at). Near samples read u_depth
// at q; one dist_px away reads level floor(log2 dist_px) - LOG2_OFFSET,
// texels 1/16 to 1/8 of the distance wide (SAO's choice of level, McGuire
// et al. 2012 section 3), so that the texels the far samples of nearby
// pixels touch are few and close in memory whatever R is in pixels; the
// sample moves to the centre pixel of q's texel, by at most a texel.
// Depth 0 outside the image.
vec3 cao_far_sample(ivec2 q, float dist_px)
{
    if (!cao_in_image(q))
        return vec3(0.0);
    int lod =
        clamp(int(floor(log2(max(dist_px, 1.0)))) - CAO_DEPTH_MIP_LOG2_OFFSET,
              0, textureQueryLevels(u_depth_mip));
    if (lod == 0)
        return vec3(texelFetch(u_depth, q, 0).r, vec2(q) + 0.5);
    ivec2 c = q >> lod;
    float d = texelFetch(u_depth_mip, c, lod - 1).r;
    ivec2 s = min((c << lod) + (1 << (lod - 1)), u_size - 1);
    return vec3(d, vec2(s) + 0.5);
}
