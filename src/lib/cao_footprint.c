/* cao_footprint.c - the block means of the normals that curv's crease term
 * reads its pixel's normal from (docs/DESIGN.md 10.2; shaders/ao/
 * footprint.frag, footprint.glsl): one RGBA16F texture of half the working
 * size, per 2 x 2 block (the sum of its geometry pixels' unit normals, their
 * count) / 4. A bilinear fetch at a pixel's centre blends the four blocks
 * around it: the mean normal over about 3 x 3 px, which a sub-pixel camera
 * move changes continuously where the pixel's own interpolated normal jumps
 * at every triangle edge.
 *
 * What it makes: the texture (GL_LINEAR, clamped), a framebuffer for it, one
 * program, and one pass of target CAO__DST_FOOTPRINT that the runner draws
 * with no depth test over the whole texture, from the depth and normals the
 * method reads. The runner binds the texture on unit CAO__FOOTPRINT_UNIT for
 * every pass of such a context (a caller may run the passes one call at a
 * time). Only curv with its crease term and filter=on has any of it ("make
 * only what is used"). */
#include "cao_internal.h"

/* Half the working size, at least 1: the block of texel (x, y) is pixels
   2x..2x+1; a last odd row or column is left to the clamp of the fetch. */
static int blocks(int work)
{
    return work / 2 > 0 ? work / 2 : 1;
}

static void delete_target(cao_context *ctx)
{
    if (ctx->footprint_fbo)
        glDeleteFramebuffers(1, &ctx->footprint_fbo);
    if (ctx->footprint_tex)
        glDeleteTextures(1, &ctx->footprint_tex);
    ctx->footprint_fbo = ctx->footprint_tex = 0;
}

static cao_result make_target(cao_context *ctx)
{
    int w = blocks(ctx->work_w), h = blocks(ctx->work_h);
    GLuint t = cao__owned_texture(ctx, GL_RGBA16F, w, h);
    if (!t)
        return cao__fail(ctx, CAO_ERROR_GL, "footprint normals: no texture");
    ctx->footprint_tex = t;
    glTextureParameteri(t, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTextureParameteri(t, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTextureParameteri(t, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    glTextureParameteri(t, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    glCreateFramebuffers(1, &ctx->footprint_fbo);
    GLuint fbo = ctx->footprint_fbo;
    glNamedFramebufferTexture(fbo, GL_COLOR_ATTACHMENT0, t, 0);
    GLenum status = glCheckNamedFramebufferStatus(fbo, GL_DRAW_FRAMEBUFFER);
    if (status != GL_FRAMEBUFFER_COMPLETE)
        return cao__fail(ctx, CAO_ERROR_GL,
                         "footprint normals: %dx%d target is not renderable "
                         "(framebuffer status 0x%04x)",
                         w, h, (unsigned)status);
    return CAO_OK;
}

cao_result cao__footprint_setup(cao_context *ctx)
{
    ctx->footprint_program = cao__program(ctx, "footprint.frag", NULL);
    if (!ctx->footprint_program || make_target(ctx) != CAO_OK)
        return ctx->status;
    cao__add_pass(ctx, "footprint", CAO_PASS_PREFILTER, ctx->footprint_program,
                  CAO__SRC_NONE, CAO__SRC_NONE, CAO__DST_FOOTPRINT);
    return ctx->status;
}

/* From the depth and normals the method reads (units 0 and 1, bound by the
   runner); no depth test, every texel written. */
void cao__footprint_run(cao_context *ctx, const cao__pass *pass)
{
    glDisable(GL_DEPTH_TEST);
    glUseProgram(pass->program);
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, ctx->footprint_fbo);
    glViewport(0, 0, blocks(ctx->work_w), blocks(ctx->work_h));
    glDrawArrays(GL_TRIANGLES, 0, 3);
}

/* cao_resize deleted the target (cao__footprint_delete); made again at the
   new working size if the method has one. */
void cao__footprint_resize(cao_context *ctx)
{
    if (ctx->footprint_program)
        make_target(ctx);
}

void cao__footprint_delete(cao_context *ctx)
{
    delete_target(ctx);
}

uint32_t cao_footprint_normals(const cao_context *ctx)
{
    return ctx ? ctx->footprint_tex : 0;
}
