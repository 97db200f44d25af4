/* cao_halfres.c - the method at half resolution (cao_desc.resolution_scale
 * = 0.5; docs/DESIGN.md 13.2): a depth-aware downsample of the G-buffer
 * (downsample_depth.frag) in front of the method's passes, which then read
 * and write half-size images, and an upsample into the full-size output
 * behind them. The upsample runs on tiles of CAO_UPSAMPLE_TILE_PX
 * full-size pixels (docs/DESIGN.md 13.5): a classify pass
 * (upsample_classify.frag) says per tile whether the half-size depth its
 * pixels read is one surface, crease_runs.frag turns that into runs, and
 * upsample_ao.frag draws the bilinear interpolation on those tiles and the
 * joint bilateral upsample on the others. With mask=off the bilateral one
 * runs full screen. At scale 1 nothing here allocates or adds anything. */
#include "cao_internal.h"

bool cao__halfres_on(const cao_context *ctx)
{
    return ctx->desc.resolution_scale == 0.5f;
}

/* Rounded up, so that every full-size pixel has its 2x2 block. */
void cao__halfres_work_size(cao_context *ctx)
{
    bool half = cao__halfres_on(ctx);
    ctx->work_w = half ? (ctx->desc.width + 1) / 2 : ctx->desc.width;
    ctx->work_h = half ? (ctx->desc.height + 1) / 2 : ctx->desc.height;
}

static void make_half_targets(cao_context *ctx)
{
    /* Depth stays 32-bit: the method reconstructs positions from it. */
    ctx->half_depth_tex =
        cao__owned_texture(ctx, GL_R32F, ctx->work_w, ctx->work_h);
    ctx->half_normal_tex =
        cao__owned_texture(ctx, GL_RGBA16F, ctx->work_w, ctx->work_h);
    ctx->half_ao_tex =
        cao__owned_texture(ctx, GL_R16F, ctx->work_w, ctx->work_h);
    /* The downsample marks background in it, so that the method's passes
       skip those pixels by the depth test as full-size passes do with the
       caller's z-buffer (llvmpipe runs both sides of a branch: an early
       return on background saves nothing there). */
    ctx->half_zbuffer = cao__owned_texture(ctx, GL_DEPTH_COMPONENT32F,
                                           ctx->work_w, ctx->work_h);
}

/* The method's passes (already in the list) read the half-size depth and
   normals, and what wrote the output now writes the half-size AO. */
static void redirect_method_passes(cao_context *ctx)
{
    for (int i = 0; i < ctx->pass_count; i++) {
        cao__pass *pass = &ctx->passes[i];
        pass->half_inputs = true;
        if (pass->target == CAO__DST_OUTPUT)
            pass->target = CAO__DST_HALF_AO;
        cao__set_pass_size(ctx, pass);
    }
}

/* The downsample in two passes (docs/DESIGN.md 13.6): the nearest depth of
   each block, which also writes the half-size depth buffer, then the
   normals, depth-tested against it, so that the three gathers and the mean
   of normals run only where there is geometry. In one pass they ran on
   every block: 2.0 of curv's 5.1 ms on a figure that covers 5 % of the
   picture (960 x 540). Put in front of the method's passes, in that
   order. */
static bool add_downsample_first(cao_context *ctx)
{
    GLuint depth = cao__program(ctx, "downsample_depth.frag", NULL);
    GLuint normal = cao__program(ctx, "downsample_normal.frag", NULL);
    if (!depth || !normal ||
        !cao__add_pass(ctx, "downsample-normals", CAO_PASS_PREFILTER, normal,
                       CAO__SRC_NONE, CAO__SRC_NONE, CAO__DST_HALF_NORMAL))
        return false;
    cao__move_last_pass_first(ctx);
    if (!cao__add_pass(ctx, "downsample", CAO_PASS_PREFILTER, depth,
                       CAO__SRC_NONE, CAO__SRC_NONE, CAO__DST_HALF_DEPTH))
        return false;
    cao__move_last_pass_first(ctx);
    return true;
}

/* The upsample's grid: tiles of CAO_UPSAMPLE_TILE_PX full-size pixels, two
   R8 classes per tile (upsample_classify.frag, one for each half of its
   rows), which are its mask too. Two per tile, so that the pass spreads
   over more than one of llvmpipe's 64 x 64 bins, each drawn by one thread:
   one fragment per tile fitted one bin at 960 x 540. */
static bool make_upsample_grid(cao_context *ctx)
{
    cao__tile_grid *g = &ctx->grids[CAO__GRID_UPSAMPLE];
    g->tile_px = CAO_UPSAMPLE_TILE_PX;
    g->full_size = true;
    g->w = (ctx->desc.width + CAO_UPSAMPLE_TILE_PX - 1) / CAO_UPSAMPLE_TILE_PX;
    g->h = (ctx->desc.height + CAO_UPSAMPLE_TILE_PX - 1) / CAO_UPSAMPLE_TILE_PX;
    return cao__grid_make(ctx, CAO__GRID_UPSAMPLE, GL_R8, false, 2);
}

/* A pass on the upsample's grid, added last. */
static bool add_upsample_grid_pass(cao_context *ctx, const char *name,
                                   GLuint program, cao__source unit2,
                                   cao__source unit3, cao__target target,
                                   cao__tiles tiles)
{
    return cao__add_grid_pass(ctx, name, CAO_PASS_UPSAMPLE, program, unit2,
                              unit3, target, CAO__GRID_UPSAMPLE, tiles);
}

/* Classify (reading the half-size depth, so with the half-size inputs and
   size), runs, then the bilinear tiles and the bilateral ones. */
static void add_tiled_upsample(cao_context *ctx)
{
    if (!make_upsample_grid(ctx)) {
        cao__fail(ctx, CAO_ERROR_GL,
                  "upsample: could not allocate the %dx%d tile targets",
                  ctx->grids[CAO__GRID_UPSAMPLE].w,
                  ctx->grids[CAO__GRID_UPSAMPLE].h);
        return;
    }
    GLuint classify = cao__program(ctx, "upsample_classify.frag", NULL);
    if (!add_upsample_grid_pass(ctx, "upsample-classify", classify,
                                CAO__SRC_NONE, CAO__SRC_NONE,
                                CAO__DST_TILE_CLASSES, CAO__TILES_NONE))
        return;
    cao__pass *classify_pass = &ctx->passes[ctx->pass_count - 1];
    classify_pass->half_inputs = true;
    cao__set_pass_size(ctx, classify_pass);
    /* The classes are the mask (crease_runs.frag, CAO_RUNS_HALVES). */
    if (!cao__add_runs_pass(ctx, CAO__GRID_UPSAMPLE,
                            "#define CAO_RUNS_HALVES 1\n",
                            CAO__SRC_TILE_CLASSES, CAO__SRC_TILE_CLASSES))
        return;
    GLuint bilinear = cao__tiled_program(
        ctx, "upsample_ao.frag", "#define CAO_UPSAMPLE_BILINEAR 1\n",
        CAO__GRID_UPSAMPLE, CAO__TILES_UNMARKED);
    GLuint bilinear_tested =
        cao__tiled_program(ctx, "upsample_ao.frag",
                           "#define CAO_UPSAMPLE_BILINEAR 1\n#define "
                           "CAO_UPSAMPLE_DEPTH_TESTED 1\n",
                           CAO__GRID_UPSAMPLE, CAO__TILES_UNMARKED);
    GLuint bilateral = cao__tiled_program(
        ctx, "upsample_ao.frag", NULL, CAO__GRID_UPSAMPLE, CAO__TILES_MARKED);
    if (!bilinear_tested ||
        !add_upsample_grid_pass(ctx, "upsample", bilinear, CAO__SRC_HALF_AO,
                                CAO__SRC_HALF_DEPTH, CAO__DST_OUTPUT,
                                CAO__TILES_UNMARKED))
        return;
    cao__pass *pass = &ctx->passes[ctx->pass_count - 1];
    pass->depth_tested_program = bilinear_tested;
    cao__set_pass_size(ctx, pass);
    add_upsample_grid_pass(ctx, "upsample-edges", bilateral, CAO__SRC_HALF_AO,
                           CAO__SRC_HALF_DEPTH, CAO__DST_OUTPUT,
                           CAO__TILES_MARKED);
}

cao_result cao__halfres_setup(cao_context *ctx)
{
    make_half_targets(ctx);
    if (!ctx->half_depth_tex || !ctx->half_normal_tex || !ctx->half_ao_tex ||
        !ctx->half_zbuffer)
        return cao__fail(ctx, CAO_ERROR_GL,
                         "resolution_scale 0.5: could not allocate the "
                         "%dx%d targets",
                         ctx->work_w, ctx->work_h);
    redirect_method_passes(ctx);
    if (!add_downsample_first(ctx))
        return ctx->status;
    if (ctx->desc.crease_mask == CAO_OFF) {
        GLuint up = cao__program(ctx, "upsample_ao.frag", NULL);
        if (up)
            cao__add_pass(ctx, "upsample", CAO_PASS_UPSAMPLE, up,
                          CAO__SRC_HALF_AO, CAO__SRC_HALF_DEPTH,
                          CAO__DST_OUTPUT);
        return ctx->status;
    }
    add_tiled_upsample(ctx);
    return ctx->status;
}

/* After cao_resize deleted every target: the half-size ones again, at the
   new working size, and the upsample's tile grid. */
void cao__halfres_resize(cao_context *ctx)
{
    if (!cao__halfres_on(ctx))
        return;
    make_half_targets(ctx);
    if (ctx->grids[CAO__GRID_UPSAMPLE].w)
        make_upsample_grid(ctx);
}

void cao__halfres_delete(cao_context *ctx)
{
    GLuint tex[4] = {ctx->half_depth_tex, ctx->half_normal_tex,
                     ctx->half_ao_tex, ctx->half_zbuffer};
    glDeleteTextures(4, tex);
    ctx->half_depth_tex = ctx->half_normal_tex = ctx->half_ao_tex = 0;
    ctx->half_zbuffer = 0;
}
