/* cao_curv.c - set-up of the curvature family (curv-ball, curv-cap,
 * curv-paper, curv): one full-screen pass each, the method table's shader with
 * the estimator and curvature source chosen at compile time; no noise, no
 * blur, no scratch targets. curv with its crease and contact term on runs
 * its shader twice, on complementary tiles, the second time with that term
 * (cao_crease_mask.c); with mask=off once, with the term, full screen. */
#include "cao_internal.h"

#include "curvao_math.h"

#include <stdio.h>
#include <stdlib.h>

/* The two-curvature table (cao_quadric_table, docs/DESIGN.md 2) as a
 * GL_LINEAR texture: built once, size-independent, only for shape=quadric. */
static cao_result make_quadric_table(cao_context *ctx)
{
    const int n = CAO_QUADRIC_TABLE_N;
    float *table = malloc(sizeof *table * (size_t)n * (size_t)n);
    if (!table)
        return cao__fail(ctx, CAO_ERROR_OUT_OF_MEMORY,
                         "quadric table: out of memory");
    cao_quadric_table(n, table);
    GLuint tex = glh_texture(GL_R16F, n, n);
    if (tex) {
        glTextureSubImage2D(tex, 0, 0, 0, n, n, GL_RED, GL_FLOAT, table);
        glTextureParameteri(tex, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
        glTextureParameteri(tex, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    }
    free(table);
    if (!tex)
        return cao__fail(ctx, CAO_ERROR_GL, "quadric table: creation failed");
    ctx->quadric_tex = tex;
    size_t bytes = glh_texel_bytes(GL_R16F) * (size_t)n * (size_t)n;
    ctx->texture_bytes += bytes;
    ctx->noise_bytes += bytes;
    return CAO_OK;
}

/* The method's shader as one pass: full screen, or on the marked or the
   unmarked tiles of curv's crease mask. */
static bool add_curv_pass(cao_context *ctx, const char *name,
                          const char *defines, cao__tiles tiles, bool quadric)
{
    const cao_desc *d = &ctx->desc;
    const char *frag = ctx->def->shader;
    GLuint p =
        tiles == CAO__TILES_NONE
            ? cao__program(ctx, frag, defines)
            : cao__tiled_program(ctx, frag, defines, CAO__GRID_CREASE, tiles);
    if (!p)
        return false;
    cao__uniform1f(p, "u_radius", d->radius);
    cao__uniform1f(p, "u_t_h", d->t_h);
    cao__uniform1i(p, "u_tap_step", d->tap_step);
    return cao__add_grid_pass(
        ctx, name, CAO_PASS_AO, p,
        d->source == CAO_SOURCE_TEXTURE ? CAO__SRC_CURVATURE : CAO__SRC_NONE,
        quadric ? CAO__SRC_QUADRIC : CAO__SRC_NONE, CAO__DST_OUTPUT,
        CAO__GRID_CREASE, tiles);
}

/* The slice horizon's pass (the one just added) reads depth through a
   sampler whose border is 0, background: its 32 gathers a pixel then need
   no test that their texels lie in the image, which cost 1.3 ms of the
   spheres' 16 ms pass at 1280 x 720 (docs/DESIGN.md 13.8). */
static bool read_depth_past_image_as_background(cao_context *ctx)
{
    if (!ctx->border_sampler) {
        glCreateSamplers(1, &ctx->border_sampler);
        if (!ctx->border_sampler) {
            cao__fail(ctx, CAO_ERROR_GL, "crease pass: no sampler object");
            return false;
        }
        GLuint s = ctx->border_sampler;
        glSamplerParameteri(s, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
        glSamplerParameteri(s, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
        /* the border colour's default is (0, 0, 0, 0) */
        glSamplerParameteri(s, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_BORDER);
        glSamplerParameteri(s, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_BORDER);
    }
    ctx->passes[ctx->pass_count - 1].depth_border = true;
    return true;
}

/* The crease and contact term's pass on the tiles the mask marks (or full
   screen), with its depth read past the image as background for the
   slice horizon. */
static bool add_crease_pass(cao_context *ctx, const char *defines,
                            cao__tiles tiles, bool quadric, bool slice)
{
    return add_curv_pass(ctx, "crease", defines, tiles, quadric) &&
           (!slice || read_depth_past_image_as_background(ctx));
}

cao_result cao__setup_curvature(cao_context *ctx)
{
    const cao_desc *d = &ctx->desc;
    bool quadric = d->shape == CAO_SHAPE_QUADRIC &&
                   (ctx->def->info.knobs & (1u << CAO_KNOB_SHAPE));
    if (quadric && make_quadric_table(ctx) != CAO_OK)
        return ctx->status;
    /* curv's crease and contact term: in the same shader as the curvature
       term; with the mask, only on the tiles that need it
       (cao_crease_mask.c). horizon=slice reads both as one horizon, which
       contact=off turns off (crease=off then only stops the fit leaving
       out taps across a crease); horizon=wedge runs with either half on. */
    bool slice = d->horizon != CAO_HORIZON_WEDGE;
    bool creases = (ctx->def->info.knobs & (1u << CAO_KNOB_CREASE)) &&
                   (slice ? d->contact == CAO_ON
                          : d->crease == CAO_ON || d->contact == CAO_ON);
    /* the wedge's pixel normal over its footprint (cao_footprint.c); the
       horizons read the point normal, so only horizon=wedge with crease=on
       makes one */
    bool footprint =
        creases && !slice && d->crease == CAO_ON && d->tap_filter == CAO_ON;
    if (footprint && cao__footprint_setup(ctx) != CAO_OK)
        return ctx->status;
    /* at half size (CAO_HALF_SIZE) the fit leaves out normals that mix a
       crease's two faces (downsample_normal.frag flags them in .w; a
       caller's .w means nothing, so only there), and the slice horizon's
       nearest tap keeps two pixels off (curv_horizon.glsl) */
    char defines[320];
    snprintf(defines, sizeof defines,
             "#define CAO_ESTIMATOR %d\n#define CAO_CREASE %d\n"
             "#define CAO_CONTACT %d\n#define CAO_SHAPE %d\n"
             "#define CAO_HORIZON %d\n#define CAO_CURV_SLICES %d\n"
             "#define CAO_CURV_STEPS %d\n%s%s%s%s",
             (int)d->estimator, (int)d->crease, (int)d->contact, (int)d->shape,
             slice ? 1 : 2, d->slices, d->steps,
             d->source == CAO_SOURCE_TEXTURE ? "#define CAO_SOURCE_TEXTURE 1\n"
                                             : "",
             footprint ? "#define CAO_FOOTPRINT 1\n" : "",
             cao__halfres_on(ctx) ? "#define CAO_HALF_SIZE 1\n" : "",
             slice && d->overhang == CAO_ON ? "#define CAO_OVERHANG 1\n" : "");
    const char *name = ctx->def->info.name;
    if (!creases) {
        add_curv_pass(ctx, name, defines, CAO__TILES_NONE, quadric);
        return ctx->status;
    }
    static const char crease_term[] = "#define CAO_CREASE_TERM 1\n";
    char with_crease[sizeof defines + sizeof crease_term];
    snprintf(with_crease, sizeof with_crease, "%s%s", defines, crease_term);
    if (d->crease_mask == CAO_OFF) {
        add_crease_pass(ctx, with_crease, CAO__TILES_NONE, quadric, slice);
        return ctx->status;
    }
    if (cao__crease_mask_setup(ctx, defines) == CAO_OK &&
        add_curv_pass(ctx, name, defines, CAO__TILES_UNMARKED, quadric))
        add_crease_pass(ctx, with_crease, CAO__TILES_MARKED, quadric, slice);
    return ctx->status;
}
