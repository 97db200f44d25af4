/* cao_normals.c - normals from depth for frames without a normal texture
 * (cao_frame.normal_texture = 0; docs/DESIGN.md 13.1). The first such frame
 * compiles normals_from_depth.frag, allocates its RGBA16F target and puts the
 * pass first in the list; contexts that are always given normals never make
 * any of it ("make only what is used"). */
#include "cao_internal.h"

static void make_normals_target(cao_context *ctx)
{
    ctx->normals_tex =
        cao__owned_texture(ctx, GL_RGBA16F, ctx->desc.width, ctx->desc.height);
}

cao_result cao__normals_ensure(cao_context *ctx)
{
    if (ctx->normals_tex)
        return CAO_OK;
    GLuint p = cao__program(ctx, "normals_from_depth.frag", NULL);
    if (!p)
        return ctx->status;
    make_normals_target(ctx);
    if (!ctx->normals_tex)
        return cao__fail(ctx, CAO_ERROR_GL,
                         "normals from depth: could not allocate a %dx%d "
                         "GL_RGBA16F target",
                         ctx->desc.width, ctx->desc.height);
    if (!cao__add_pass(ctx, "normals", CAO_PASS_PREFILTER, p, CAO__SRC_NONE,
                       CAO__SRC_NONE, CAO__DST_NORMALS))
        return ctx->status;
    ctx->passes[ctx->pass_count - 1].skip_with_normals = true;
    /* every other pass reads what it writes */
    cao__move_last_pass_first(ctx);
    return CAO_OK;
}

/* cao_resize deleted the old target and kept its name as the flag that one
   existed. */
void cao__normals_resize(cao_context *ctx)
{
    if (ctx->normals_tex)
        make_normals_target(ctx);
}
