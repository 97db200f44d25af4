/* cao_halfres.c - the method at half resolution (cao_desc.resolution_scale
 * = 0.5; docs/DESIGN.md 13.2): a depth-aware downsample of the G-buffer
 * (downsample_depth.frag) in front of the method's passes, which then read
 * and write half-size images, and a joint bilateral upsample
 * (upsample_ao.frag) into the full-size output behind them. At scale 1
 * nothing here allocates or adds anything. */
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

static bool add_downsample_first(cao_context *ctx)
{
    GLuint p = cao__program(ctx, "downsample_depth.frag", NULL);
    if (!p || !cao__add_pass(ctx, "downsample", CAO_PASS_PREFILTER, p,
                             CAO__SRC_NONE, CAO__SRC_NONE, CAO__DST_HALF))
        return false;
    cao__move_last_pass_first(ctx);
    return true;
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
    GLuint up = cao__program(ctx, "upsample_ao.frag", NULL);
    if (!up ||
        !cao__add_pass(ctx, "upsample", CAO_PASS_UPSAMPLE, up, CAO__SRC_HALF_AO,
                       CAO__SRC_HALF_DEPTH, CAO__DST_OUTPUT))
        return ctx->status;
    return CAO_OK;
}

/* After cao_resize deleted every target: the half-size ones again, at the
   new working size. */
void cao__halfres_resize(cao_context *ctx)
{
    if (!cao__halfres_on(ctx))
        return;
    make_half_targets(ctx);
}
