/* cao_ssao.c - set-up of the screen-space baselines (the SSAO family of the
 * method table): hbao.frag or crytek.frag + blur.frag twice, gtao.frag
 * alone or followed by 1-3 denoise.frag passes.
 *
 * What it does: compiles the method's programs
 * with the knobs that bound loops as #defines, sets their constant uniforms
 * once (R, angle bias, blur direction), makes the 4x4 noise tile from
 * desc.seed, the two blur scratch targets only when the method blurs, and
 * adds the passes (hbao and gtao: the depth MIP chain's pass first,
 * cao_depth_mip.c, read by the AO pass on unit 3):
 *     hbao/crytek, blur on:  ao -> temp0, blur-h temp0 -> temp1,
 *                            blur-v temp1 -> output
 *     blur off, gtao:        ao -> output
 *     gtao:denoise=N:        ao -> temp0, then N denoise passes between
 *                            temp0 and temp1, the last -> output
 * With noise=frame (the default) the AO program is compiled with
 * CAO_FRAME_NOISE and reads u_frame_noise, which the runner sets from
 * cao_frame.frame_index (cao_frame_noise.c); noise=fixed compiles the
 * shader without it, exactly as before per-frame noise existed.
 * What it does not: run anything (cao_module.c runs the passes) or set the
 * per-frame uniforms u_proj and u_size (the runner sets them).
 *
 * GTAO ignores desc.blur_radius: its own filter is the denoiser (XeGTAO's
 * edge-aware 3x3, docs/DESIGN.md 4.2), off by default so that the default
 * GTAO is compared noise-limited as before.
 *
 * Noise tile: 4x4 RGBA16F (see shaders/ssao_common.glsl for why 4x4). For
 * hbao and gtao the 16 rotations and the 16 jitters are each a shuffled set
 * of 16 strata with a random offset inside each stratum. Departure from
 * NVIDIA's sample (independent uniform draws): stratified, a tile covers
 * the rotation range evenly, which is what the 4x4-period blur averages.
 * Crytek's tile holds random unit vectors (the kernel's reflection planes).
 */
#include "cao_internal.h"

#include <math.h>
#include <stdio.h>

#define SSAO_NOISE_TEXELS (CAO_NOISE_SIZE * CAO_NOISE_SIZE)

/* --- A small deterministic PRNG: xorshift32 seeded through a hash ------ */

typedef struct ssao_rng {
    uint32_t state;
} ssao_rng;

/* lowbias32 (Wellons): spreads nearby seeds (1, 2, 3) apart. */
static uint32_t ssao_hash(uint32_t x)
{
    x ^= x >> 16;
    x *= 0x7feb352dU;
    x ^= x >> 15;
    x *= 0x846ca68bU;
    x ^= x >> 16;
    return x;
}

static ssao_rng ssao_rng_make(uint32_t seed)
{
    uint32_t s = ssao_hash(seed);
    return (ssao_rng){s ? s : 0x9e3779b9U}; /* xorshift's state must be != 0 */
}

static uint32_t ssao_rng_next(ssao_rng *r)
{
    uint32_t x = r->state;
    x ^= x << 13;
    x ^= x >> 17;
    x ^= x << 5;
    return r->state = x;
}

/* Uniform in [0, 1): the top 24 bits, exact in a float. */
static double ssao_rng_unit(ssao_rng *r)
{
    return (double)(ssao_rng_next(r) >> 8) * (1.0 / 16777216.0);
}

/* perm[0..n-1] = a random permutation of 0..n-1 (Fisher-Yates). */
static void ssao_shuffle(ssao_rng *r, int *perm, int n)
{
    for (int i = 0; i < n; i++)
        perm[i] = i;
    for (int i = n - 1; i > 0; i--) {
        int j = (int)(ssao_rng_next(r) % (uint32_t)(i + 1));
        int t = perm[i];
        perm[i] = perm[j];
        perm[j] = t;
    }
}

/* --- Noise tiles ------------------------------------------------------- */

/* hbao, gtao: (cos a, sin a, jitter, 0), a stratified in [0, angle_range),
 * jitter stratified in [0, 1). */
static void fill_rotation_noise(uint32_t seed, double angle_range,
                                float texels[SSAO_NOISE_TEXELS][4])
{
    ssao_rng r = ssao_rng_make(seed);
    int rot[SSAO_NOISE_TEXELS], jit[SSAO_NOISE_TEXELS];
    ssao_shuffle(&r, rot, SSAO_NOISE_TEXELS);
    ssao_shuffle(&r, jit, SSAO_NOISE_TEXELS);
    for (int i = 0; i < SSAO_NOISE_TEXELS; i++) {
        double a =
            angle_range * (rot[i] + ssao_rng_unit(&r)) / SSAO_NOISE_TEXELS;
        double j = (jit[i] + ssao_rng_unit(&r)) / SSAO_NOISE_TEXELS;
        texels[i][0] = (float)cos(a);
        texels[i][1] = (float)sin(a);
        texels[i][2] = (float)j;
        texels[i][3] = 0.0f;
    }
}

/* crytek: uniformly distributed unit vectors (z uniform in [-1, 1]). */
static void fill_plane_noise(uint32_t seed, float texels[SSAO_NOISE_TEXELS][4])
{
    ssao_rng r = ssao_rng_make(seed);
    for (int i = 0; i < SSAO_NOISE_TEXELS; i++) {
        double z = 2.0 * ssao_rng_unit(&r) - 1.0;
        double phi = 2.0 * M_PI * ssao_rng_unit(&r);
        double rho = sqrt(fmax(0.0, 1.0 - z * z));
        texels[i][0] = (float)(rho * cos(phi));
        texels[i][1] = (float)(rho * sin(phi));
        texels[i][2] = (float)z;
        texels[i][3] = 0.0f;
    }
}

static cao_result make_noise_texture(cao_context *ctx,
                                     float texels[SSAO_NOISE_TEXELS][4])
{
    ctx->noise_tex = glh_texture(GL_RGBA16F, CAO_NOISE_SIZE, CAO_NOISE_SIZE);
    if (!ctx->noise_tex)
        return cao__fail(ctx, CAO_ERROR_GL, "noise texture: creation failed");
    glTextureSubImage2D(ctx->noise_tex, 0, 0, 0, CAO_NOISE_SIZE, CAO_NOISE_SIZE,
                        GL_RGBA, GL_FLOAT, texels);
    size_t bytes = glh_texel_bytes(GL_RGBA16F) * SSAO_NOISE_TEXELS;
    ctx->texture_bytes += bytes;
    ctx->noise_bytes += bytes;
    return CAO_OK;
}

/* --- Programs and passes ----------------------------------------------- */

static float bias_radians(float bias_deg)
{
    return bias_deg > 0.0f ? bias_deg * (float)(M_PI / 180.0) : 0.0f;
}

/* The #defines of the method's loop bounds (every knob it reads that the
 * shader takes at compile time) and of per-frame noise. */
static void knob_defines(const cao_context *ctx, char *out, size_t n)
{
    static const struct {
        cao_knob knob;
        const char *define;
    } k_defines[] = {{CAO_KNOB_DIRECTIONS, "CAO_DIRECTIONS"},
                     {CAO_KNOB_STEPS, "CAO_STEPS"},
                     {CAO_KNOB_SAMPLES, "CAO_SAMPLES"},
                     {CAO_KNOB_SLICES, "CAO_SLICES"}};
    size_t len = 0;
    out[0] = '\0';
    for (size_t i = 0; i < sizeof k_defines / sizeof k_defines[0]; i++)
        if (ctx->def->info.knobs & (1u << k_defines[i].knob) && len < n)
            len += (size_t)snprintf(
                out + len, n - len, "#define %s %d\n", k_defines[i].define,
                (int)cao_knob_get(&ctx->desc, k_defines[i].knob));
    if (ctx->def->info.knobs & (1u << CAO_KNOB_NOISE) &&
        ctx->desc.noise == CAO_NOISE_FRAME && len < n)
        snprintf(out + len, n - len, "#define CAO_FRAME_NOISE 1\n");
}

/* The method's AO program, with its constant uniforms set; 0 on error. */
static GLuint make_ao_program(cao_context *ctx)
{
    const cao_desc *d = &ctx->desc;
    char defines[256];
    knob_defines(ctx, defines, sizeof defines);
    GLuint p = cao__program(ctx, ctx->def->shader, defines);
    if (!p)
        return 0;
    cao__uniform1f(p, "u_radius", d->radius);
    cao__uniform1f(p, "u_bias_rad", bias_radians(d->bias_deg));
    return p;
}

static cao_result make_noise(cao_context *ctx)
{
    float texels[SSAO_NOISE_TEXELS][4];
    const cao_desc *d = &ctx->desc;
    switch (ctx->def->noise) {
    case CAO__NOISE_PLANES: fill_plane_noise(d->seed, texels); break;
    case CAO__NOISE_ROTATION_DIRECTIONS:
    case CAO__NOISE_ROTATION_SLICES:
        fill_rotation_noise(d->seed, cao__noise_angle_range(ctx), texels);
        break;
    default: return CAO_OK;
    }
    return make_noise_texture(ctx, texels);
}

static GLuint make_blur_program(cao_context *ctx, float dx, float dy)
{
    char defines[64];
    snprintf(defines, sizeof defines, "#define CAO_BLUR_RADIUS %d\n",
             ctx->desc.blur_radius);
    GLuint p = cao__program(ctx, "blur.frag", defines);
    if (p)
        cao__uniform2f(p, "u_blur_dir", dx, dy);
    return p;
}

static bool method_blurs(const cao_context *ctx)
{
    return ctx->def->blurs && ctx->desc.blur_radius > 0;
}

static int denoise_passes(const cao_context *ctx)
{
    return ctx->def->info.knobs & (1u << CAO_KNOB_DENOISE)
               ? ctx->desc.denoise_passes
               : 0;
}

/* Unit 3 of the AO pass: the depth MIP chain, for a method that reads its
 * far samples from it (hbao, gtao), else nothing. */
static cao__source far_samples(const cao_context *ctx)
{
    return ctx->def->depth_mip ? CAO__SRC_DEPTH_MIP : CAO__SRC_NONE;
}

/* ao -> temp0, then n denoise passes alternating temp0 -> temp1 -> temp0,
 * the last into the output. XeGTAO blurs harder in the passes before the
 * last (a fifth of the centre weight): two programs, the final one made
 * with CAO_DENOISE_FINAL; only the final one when n = 1. */
static cao_result add_denoise_passes(cao_context *ctx, GLuint ao, int n)
{
    GLuint mid = n > 1 ? cao__program(ctx, "denoise.frag", NULL) : 0;
    GLuint last =
        (n == 1 || mid)
            ? cao__program(ctx, "denoise.frag", "#define CAO_DENOISE_FINAL 1\n")
            : 0;
    if (!last || !cao__temp_target(ctx, 0) ||
        (n > 1 && !cao__temp_target(ctx, 1)))
        return ctx->status;
    cao__add_pass(ctx, ctx->def->info.name, CAO_PASS_AO, ao, CAO__SRC_NOISE,
                  far_samples(ctx), CAO__DST_TEMP0);
    static const cao__source k_src[2] = {CAO__SRC_TEMP0, CAO__SRC_TEMP1};
    static const cao__target k_dst[2] = {CAO__DST_TEMP1, CAO__DST_TEMP0};
    for (int i = 0; i < n; i++) {
        bool final = i == n - 1;
        cao__add_pass(ctx, final ? "denoise" : "denoise-pre", CAO_PASS_BLUR,
                      final ? last : mid, k_src[i % 2], CAO__SRC_NONE,
                      final ? CAO__DST_OUTPUT : k_dst[i % 2]);
    }
    return ctx->status;
}

cao_result cao__setup_ssao(cao_context *ctx)
{
    GLuint ao = make_ao_program(ctx);
    if (!ao || make_noise(ctx) != CAO_OK)
        return ctx->status;
    /* The chain's pass goes in front of the AO pass that reads it. */
    if (ctx->def->depth_mip && cao__depth_mip_setup(ctx) != CAO_OK)
        return ctx->status;
    const char *name = ctx->def->info.name;
    if (denoise_passes(ctx) > 0)
        return add_denoise_passes(ctx, ao, denoise_passes(ctx));
    if (!method_blurs(ctx)) {
        cao__add_pass(ctx, name, CAO_PASS_AO, ao, CAO__SRC_NOISE,
                      far_samples(ctx), CAO__DST_OUTPUT);
        return ctx->status;
    }
    GLuint blur_h = make_blur_program(ctx, 1.0f, 0.0f);
    GLuint blur_v = blur_h ? make_blur_program(ctx, 0.0f, 1.0f) : 0;
    if (!blur_v || !cao__temp_target(ctx, 0) || !cao__temp_target(ctx, 1))
        return ctx->status;
    cao__add_pass(ctx, name, CAO_PASS_AO, ao, CAO__SRC_NOISE, far_samples(ctx),
                  CAO__DST_TEMP0);
    cao__add_pass(ctx, "blur-h", CAO_PASS_BLUR, blur_h, CAO__SRC_TEMP0,
                  CAO__SRC_NONE, CAO__DST_TEMP1);
    cao__add_pass(ctx, "blur-v", CAO_PASS_BLUR, blur_v, CAO__SRC_TEMP1,
                  CAO__SRC_NONE, CAO__DST_OUTPUT);
    return ctx->status;
}
