/* cao_crease_mask.c - curv's crease and contact term runs only on the tiles
 * where the G-buffer shows a jump within reach (docs/DESIGN.md 10.1). Three
 * passes at tile resolution, then curv.frag twice, on complementary tiles:
 *   classify (crease_classify.frag, one fragment per tile): a jump in the
 *     tile (a crease or another surface) and the reach of its pixels' taps;
 *   dilate (crease_dilate.frag, per tile): the tiles within that reach of a
 *     jump, along their row and column;
 *   runs (crease_runs.frag, per tile): the mask as runs along each row, so
 *     that the two passes below draw one quad per run (tiles.vert);
 *   curv (tiles.vert, the unmarked tiles): the curvature term alone;
 *   crease (tiles.vert, the marked tiles): curv.frag with the crease and
 *     contact term too (CAO_CREASE_TERM), on the taps the fit has read.
 * Each tile is shaded once, by one of the two; a collapsed tile costs no
 * shading. The tile targets are at the working size's tile resolution, so
 * half resolution (cao_halfres.c) runs the mask on the half-size
 * G-buffer. */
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
    ctx->tile_runs_tex =
        cao__owned_texture(ctx, GL_R16F, ctx->tiles_w, ctx->tiles_h);
}

static bool add_mask_pass(cao_context *ctx, const char *name, GLuint program,
                          cao__source unit2, cao__source unit3,
                          cao__target target)
{
    return program &&
           cao__add_pass(ctx, name, CAO_PASS_AO, program, unit2, unit3, target);
}

/* A program drawn per tile (tiles.vert): on the tiles the mask marks, or
   on the others. */
GLuint cao__tiled_program(cao_context *ctx, const char *frag_file,
                          const char *defines, cao__tiles tiles)
{
    GLuint p = cao__program_vs(ctx, "tiles.vert", frag_file, defines);
    if (p)
        cao__uniform1i(p, "u_tiles_wanted", tiles == CAO__TILES_MARKED);
    return p;
}

static bool add_runs_pass(cao_context *ctx, const char *defines)
{
    GLuint runs = cao__program(ctx, "crease_runs.frag", defines);
    ctx->tile_runs_program = runs;
    ctx->tile_runs_skip_location =
        runs ? glGetUniformLocation(runs, "u_skip_empty") : -1;
    return add_mask_pass(ctx, "crease-runs", runs, CAO__SRC_TILE_CLASSES,
                         CAO__SRC_TILE_MASK, CAO__DST_TILE_RUNS);
}

cao_result cao__crease_mask_setup(cao_context *ctx, const char *defines)
{
    const cao_desc *d = &ctx->desc;
    make_tile_targets(ctx);
    if (!ctx->tile_classes_tex || !ctx->tile_mask_tex || !ctx->tile_runs_tex)
        return cao__fail(ctx, CAO_ERROR_GL,
                         "crease mask: could not allocate the %dx%d tile "
                         "targets",
                         ctx->tiles_w, ctx->tiles_h);
    GLuint classify = cao__program(ctx, "crease_classify.frag", defines);
    if (classify)
        cao__uniform1f(classify, "u_radius", d->radius);
    if (add_mask_pass(ctx, "crease-classify", classify, CAO__SRC_NONE,
                      CAO__SRC_NONE, CAO__DST_TILE_CLASSES) &&
        add_mask_pass(ctx, "crease-dilate",
                      cao__program(ctx, "crease_dilate.frag", defines),
                      CAO__SRC_TILE_CLASSES, CAO__SRC_NONE, CAO__DST_TILE_MASK))
        add_runs_pass(ctx, defines);
    return ctx->status;
}

/* Per frame: whether the curvature passes are depth-tested against a depth
   buffer (the caller's, or at half size the library's). Then the tiles
   whose samples saw no geometry are left out: the passes' clear has
   written 1 there, and a feature thinner than the sample spacing keeps it.
   Without one nothing else writes those pixels, so they are drawn. */
void cao__crease_runs_frame(const cao_context *ctx, bool depth_tested)
{
    if (ctx->tile_runs_skip_location >= 0)
        glProgramUniform1i(ctx->tile_runs_program, ctx->tile_runs_skip_location,
                           depth_tested ? 1 : 0);
}

void cao__crease_resize(cao_context *ctx)
{
    if (ctx->tiles_w)
        make_tile_targets(ctx);
}

void cao__crease_delete(cao_context *ctx)
{
    GLuint tex[3] = {ctx->tile_classes_tex, ctx->tile_mask_tex,
                     ctx->tile_runs_tex};
    glDeleteTextures(3, tex);
    ctx->tile_classes_tex = ctx->tile_mask_tex = ctx->tile_runs_tex = 0;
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
