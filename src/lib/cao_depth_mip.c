/* cao_depth_mip.c - the depth MIP chain that hbao and gtao read their far
 * samples from (docs/DESIGN.md 15; shaders/ao/depth_mip.frag), so that
 * their cost stays flat as R grows in pixels: a sample d px away reads a
 * level whose texels are d/8 to d/16 px wide (ssao_common.glsl), as SAO
 * (McGuire, Mara, Luebke, HPG 2012) and XeGTAO do.
 *
 * What it makes: one R32F texture of CAO_DEPTH_MIP_LEVELS mip levels, its
 * level j holding depth level k = j + 1 of the working-size linear depth
 * (the caller's, the linearised one for CAO_DEPTH_HARDWARE, the half-size
 * one at resolution_scale 0.5): texel c the depth of the pixel nearest the
 * centre of the 2^k x 2^k block it covers (depth_mip.frag says why that
 * pixel); a framebuffer per level; one program and one pass of kind
 * CAO_PASS_DEPTH_MIP, which the runner hands to cao__depth_mip_run to draw
 * level by level. Only a method whose row in the method table says
 * depth_mip has any of it ("make only what is used").
 *
 * Sizes: the level sizes are exact halvings of a level 0 padded to
 * ceil(w / 2^L) 2^(L-1) (L = CAO_DEPTH_MIP_LEVELS), so texel i of level k
 * covers working pixels [i 2^k, (i + 1) 2^k) at every level, also for odd
 * sizes; texels of the padding past the image are background. The padding
 * costs at most 2^(L-1) - 1 texels per row and column of level 0.
 *
 * Every level reads the working depth on unit 0, never the chain, so no
 * level is read while another of the same texture is drawn.
 */
#include "cao_internal.h"

#include <string.h>

#define LEVELS CAO_DEPTH_MIP_LEVELS

static int padded_base(int work)
{
    int top = (work + (1 << LEVELS) - 1) >> LEVELS; /* ceil(w / 2^L) >= 1 */
    return top << (LEVELS - 1);
}

static void delete_chain(cao_context *ctx)
{
    for (int j = 0; j < LEVELS; j++)
        if (ctx->depth_mip_fbo[j])
            glDeleteFramebuffers(1, &ctx->depth_mip_fbo[j]);
    memset(ctx->depth_mip_fbo, 0, sizeof ctx->depth_mip_fbo);
    if (ctx->depth_mip_tex)
        glDeleteTextures(1, &ctx->depth_mip_tex);
    ctx->depth_mip_tex = 0;
}

static cao_result make_chain(cao_context *ctx)
{
    int w = padded_base(ctx->work_w), h = padded_base(ctx->work_h);
    ctx->depth_mip_w = w;
    ctx->depth_mip_h = h;
    glCreateTextures(GL_TEXTURE_2D, 1, &ctx->depth_mip_tex);
    if (!ctx->depth_mip_tex)
        return cao__fail(ctx, CAO_ERROR_GL, "depth MIP chain: no texture");
    GLuint t = ctx->depth_mip_tex;
    glTextureStorage2D(t, LEVELS, GL_R32F, w, h);
    /* Mipmapped minification: every level is part of the complete texture
       the AO pass's texelFetch reads (nothing is filtered). */
    glTextureParameteri(t, GL_TEXTURE_MIN_FILTER, GL_NEAREST_MIPMAP_NEAREST);
    glTextureParameteri(t, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glTextureParameteri(t, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    glTextureParameteri(t, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    for (int j = 0; j < LEVELS; j++) {
        size_t lw = (size_t)(w >> j), lh = (size_t)(h >> j);
        ctx->texture_bytes += glh_texel_bytes(GL_R32F) * lw * lh;
        glCreateFramebuffers(1, &ctx->depth_mip_fbo[j]);
        GLuint fbo = ctx->depth_mip_fbo[j];
        glNamedFramebufferTexture(fbo, GL_COLOR_ATTACHMENT0, t, j);
        GLenum status = glCheckNamedFramebufferStatus(fbo, GL_DRAW_FRAMEBUFFER);
        if (status != GL_FRAMEBUFFER_COMPLETE)
            return cao__fail(ctx, CAO_ERROR_GL,
                             "depth MIP chain: level %d (%zux%zu) is not "
                             "renderable (framebuffer status 0x%04x)",
                             j + 1, lw, lh, (unsigned)status);
    }
    return CAO_OK;
}

cao_result cao__depth_mip_setup(cao_context *ctx)
{
    ctx->depth_mip_program = cao__program(ctx, "depth_mip.frag", NULL);
    if (!ctx->depth_mip_program || make_chain(ctx) != CAO_OK)
        return ctx->status;
    cao__add_pass(ctx, "depth-mip", CAO_PASS_DEPTH_MIP, ctx->depth_mip_program,
                  CAO__SRC_NONE, CAO__SRC_NONE, CAO__DST_DEPTH_MIP);
    return ctx->status;
}

/* Every level from the depth the method reads (unit 0); no depth test,
   every texel written. */
void cao__depth_mip_run(cao_context *ctx, const cao__pass *pass, GLuint depth)
{
    GLuint p = pass->program;
    GLint level = glGetUniformLocation(p, "u_level");
    glDisable(GL_DEPTH_TEST);
    glUseProgram(p);
    glBindTextureUnit(0, depth);
    for (int j = 0; j < LEVELS; j++) {
        glProgramUniform1i(p, level, j + 1);
        glBindFramebuffer(GL_DRAW_FRAMEBUFFER, ctx->depth_mip_fbo[j]);
        glViewport(0, 0, ctx->depth_mip_w >> j, ctx->depth_mip_h >> j);
        glDrawArrays(GL_TRIANGLES, 0, 3);
    }
}

/* cao_resize deleted the chain (cao__depth_mip_delete); made again at the
   new working size if the method has one. */
void cao__depth_mip_resize(cao_context *ctx)
{
    if (ctx->depth_mip_program)
        make_chain(ctx);
}

void cao__depth_mip_delete(cao_context *ctx)
{
    delete_chain(ctx);
}

uint32_t cao_depth_mip(const cao_context *ctx, int *levels)
{
    uint32_t tex = ctx ? ctx->depth_mip_tex : 0;
    if (levels)
        *levels = tex ? LEVELS : 0;
    return tex;
}
