/* cao_crease_mask.c - curv's crease and contact term as a second pass that
 * runs only on the tiles where the G-buffer shows a jump within reach
 * (docs/DESIGN.md 10.1). Three passes after curv.frag's curvature pass:
 *   classify (crease_classify.frag, one fragment per tile): a jump in the
 *     tile (a crease or another surface) and the reach of its pixels' taps;
 *   dilate (crease_dilate.frag, per tile): the tiles within that reach of a
 *     jump, along their row and column;
 *   crease (tiles.vert + crease.frag, one instanced quad per tile): the
 *     wedge and contact occlusion on the marked tiles, multiplied into the
 *     AO by blending; unmarked tiles collapse and cost no shading.
 * The tile targets are at the working size's tile resolution, so half
 * resolution (cao_halfres.c) runs the mask on the half-size G-buffer. */
#include "cao_internal.h"

#include <stdlib.h>

static void make_tile_targets(cao_context *ctx)
{
    ctx->tiles_w = (ctx->work_w + CAO_CREASE_TILE_PX - 1) / CAO_CREASE_TILE_PX;
    ctx->tiles_h = (ctx->work_h + CAO_CREASE_TILE_PX - 1) / CAO_CREASE_TILE_PX;
    ctx->tile_classes_tex =
        cao__owned_texture(ctx, GL_RG16F, ctx->tiles_w, ctx->tiles_h);
    ctx->tile_mask_tex =
        cao__owned_texture(ctx, GL_R8, ctx->tiles_w, ctx->tiles_h);
}

static bool add_mask_pass(cao_context *ctx, const char *name, GLuint program,
                          cao__source unit2, cao__target target)
{
    return program && cao__add_pass(ctx, name, CAO_PASS_AO, program, unit2,
                                    CAO__SRC_NONE, target);
}

/* The crease pass itself, multiplied into the curvature pass's AO: drawn
   per tile from the mask on unit 2 (tiled), or with mask=off on every pixel
   as one full-screen triangle - the ablation row that shows what the mask
   saves (the AO is the same). */
static cao_result add_crease_pass(cao_context *ctx, const char *defines,
                                  bool tiled)
{
    GLuint crease = cao__program_vs(
        ctx, tiled ? "tiles.vert" : "fullscreen.vert", "crease.frag", defines);
    if (!crease)
        return ctx->status;
    cao__uniform1f(crease, "u_radius", ctx->desc.radius);
    cao__uniform1i(crease, "u_tap_step", ctx->desc.tap_step);
    if (!cao__add_pass(ctx, "crease", CAO_PASS_AO, crease,
                       tiled ? CAO__SRC_TILE_MASK : CAO__SRC_NONE,
                       CAO__SRC_NONE, CAO__DST_OUTPUT))
        return ctx->status;
    ctx->passes[ctx->pass_count - 1].tiled = tiled;
    ctx->passes[ctx->pass_count - 1].multiply = true;
    return CAO_OK;
}

cao_result cao__crease_setup(cao_context *ctx, const char *defines)
{
    const cao_desc *d = &ctx->desc;
    if (d->crease_mask == CAO_OFF)
        return add_crease_pass(ctx, defines, false);
    make_tile_targets(ctx);
    if (!ctx->tile_classes_tex || !ctx->tile_mask_tex)
        return cao__fail(ctx, CAO_ERROR_GL,
                         "crease mask: could not allocate the %dx%d tile "
                         "targets",
                         ctx->tiles_w, ctx->tiles_h);
    GLuint classify = cao__program(ctx, "crease_classify.frag", defines);
    if (classify)
        cao__uniform1f(classify, "u_radius", d->radius);
    if (!add_mask_pass(ctx, "crease-classify", classify, CAO__SRC_NONE,
                       CAO__DST_TILE_CLASSES) ||
        !add_mask_pass(ctx, "crease-dilate",
                       cao__program(ctx, "crease_dilate.frag", defines),
                       CAO__SRC_TILE_CLASSES, CAO__DST_TILE_MASK))
        return ctx->status;
    return add_crease_pass(ctx, defines, true);
}

void cao__crease_resize(cao_context *ctx)
{
    if (ctx->tiles_w)
        make_tile_targets(ctx);
}

void cao__crease_delete(cao_context *ctx)
{
    GLuint tex[2] = {ctx->tile_classes_tex, ctx->tile_mask_tex};
    glDeleteTextures(2, tex);
    ctx->tile_classes_tex = ctx->tile_mask_tex = 0;
}

cao_result cao_tile_share(cao_context *ctx, double *share)
{
    if (!ctx || !share)
        return CAO_ERROR_INVALID_ARGUMENT;
    *share = -1.0;
    if (ctx->status != CAO_OK)
        return ctx->status;
    if (!ctx->tile_mask_tex)
        return CAO_OK;
    size_t n = (size_t)ctx->tiles_w * (size_t)ctx->tiles_h;
    float *classes = malloc(sizeof *classes * 2 * n);
    unsigned char *mask = malloc(n);
    if (!classes || !mask) {
        free(classes);
        free(mask);
        return cao__refuse(ctx, "cao_tile_share: out of memory");
    }
    GLint alignment = 4; /* rows of R8 texels are not 4-byte multiples */
    glGetIntegerv(GL_PACK_ALIGNMENT, &alignment);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glGetTextureImage(ctx->tile_classes_tex, 0, GL_RG, GL_FLOAT,
                      (GLsizei)(sizeof *classes * 2 * n), classes);
    glGetTextureImage(ctx->tile_mask_tex, 0, GL_RED, GL_UNSIGNED_BYTE,
                      (GLsizei)n, mask);
    glPixelStorei(GL_PACK_ALIGNMENT, alignment);
    size_t geometry = 0, marked = 0;
    for (size_t i = 0; i < n; i++) {
        geometry += classes[2 * i] > 0.5f;
        marked += mask[i] > 127;
    }
    free(classes);
    free(mask);
    *share = geometry ? (double)marked / (double)geometry : 0.0;
    return CAO_OK;
}
