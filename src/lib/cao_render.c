/* cao_render.c - the pass runner: checks the caller's frame, saves the GL
 * state it changes, runs the context's passes in order (each into its
 * target, through a small cache of framebuffers) and puts the state back
 * (curvao.h, GL STATE). */
#include "cao_internal.h"

#include <string.h>

/* The GL state cao_render changes and puts back (see curvao.h). */
typedef struct saved_state {
    GLint fbo, viewport[4], program, vao, active_texture, depth_func;
    GLboolean depth_test, depth_mask;
} saved_state;

static saved_state save_state(void)
{
    saved_state s;
    glGetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &s.fbo);
    glGetIntegerv(GL_VIEWPORT, s.viewport);
    glGetIntegerv(GL_CURRENT_PROGRAM, &s.program);
    glGetIntegerv(GL_VERTEX_ARRAY_BINDING, &s.vao);
    glGetIntegerv(GL_ACTIVE_TEXTURE, &s.active_texture);
    glGetIntegerv(GL_DEPTH_FUNC, &s.depth_func);
    GLint mask = GL_TRUE;
    glGetIntegerv(GL_DEPTH_WRITEMASK, &mask);
    s.depth_mask = mask ? GL_TRUE : GL_FALSE;
    s.depth_test = glIsEnabled(GL_DEPTH_TEST);
    /* A program deleted while bound stays current until unbound; binding
       it back after ours would be an error. */
    GLint deleted = GL_FALSE;
    if (s.program)
        glGetProgramiv((GLuint)s.program, GL_DELETE_STATUS, &deleted);
    if (deleted)
        s.program = 0;
    return s;
}

static void restore_state(const saved_state *s)
{
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, (GLuint)s->fbo);
    glViewport(s->viewport[0], s->viewport[1], s->viewport[2], s->viewport[3]);
    glUseProgram((GLuint)s->program);
    glBindVertexArray((GLuint)s->vao);
    glActiveTexture((GLenum)s->active_texture);
    glDepthFunc((GLenum)s->depth_func);
    glDepthMask(s->depth_mask);
    if (s->depth_test)
        glEnable(GL_DEPTH_TEST);
    else
        glDisable(GL_DEPTH_TEST);
}

static GLuint source_texture(const cao_context *ctx, const cao_frame *f,
                             cao__source src)
{
    switch (src) {
    case CAO__SRC_CURVATURE: return f->curvature_texture;
    case CAO__SRC_NOISE: return ctx->noise_tex;
    case CAO__SRC_TEMP0: return ctx->temp_tex[0];
    case CAO__SRC_TEMP1: return ctx->temp_tex[1];
    case CAO__SRC_QUADRIC: return ctx->quadric_tex;
    default: return 0;
    }
}

static GLuint target_texture(const cao_context *ctx, const cao_frame *f,
                             cao__target dst)
{
    if (dst == CAO__DST_TEMP0)
        return ctx->temp_tex[0];
    if (dst == CAO__DST_TEMP1)
        return ctx->temp_tex[1];
    return f->output_texture ? f->output_texture : ctx->output_tex;
}

GLuint cao__framebuffer_for(cao_context *ctx, GLuint color, GLuint depth)
{
    for (int i = 0; i < CAO__MAX_FBOS; i++)
        if (ctx->fbos[i].fbo && ctx->fbos[i].color == color &&
            ctx->fbos[i].depth == depth)
            return ctx->fbos[i].fbo;
    struct cao__fbo_entry *e = &ctx->fbos[ctx->fbo_next];
    ctx->fbo_next = (ctx->fbo_next + 1) % CAO__MAX_FBOS;
    if (e->fbo)
        glDeleteFramebuffers(1, &e->fbo);
    char err[256];
    e->color = color;
    e->depth = depth;
    e->fbo = glh_framebuffer(&color, 1, depth, err, sizeof err);
    if (!e->fbo) {
        cao__refuse(ctx,
                    "frame.output_texture/zbuffer_texture: %s (a "
                    "colour-renderable and a depth format?)",
                    err);
        e->color = e->depth = 0;
    }
    return e->fbo;
}

void cao__delete_framebuffers(cao_context *ctx)
{
    for (int i = 0; i < CAO__MAX_FBOS; i++)
        if (ctx->fbos[i].fbo)
            glDeleteFramebuffers(1, &ctx->fbos[i].fbo);
    memset(ctx->fbos, 0, sizeof ctx->fbos);
}

int cao_pass_count(const cao_context *ctx)
{
    return ctx ? ctx->pass_count : 0;
}

const char *cao_pass_name(const cao_context *ctx, int index)
{
    return ctx && index >= 0 && index < ctx->pass_count
               ? ctx->passes[index].name
               : "";
}

cao_pass_kind cao_pass_kind_of(const cao_context *ctx, int index)
{
    return ctx && index >= 0 && index < ctx->pass_count
               ? ctx->passes[index].kind
               : (cao_pass_kind)0;
}

/* Texture names that exist and have the context's size; a wrong size would
 * read or write outside what the passes assume. */
static cao_result check_texture(cao_context *ctx, GLuint tex, const char *name,
                                bool required)
{
    if (!tex)
        return required ? cao__refuse(ctx, "frame.%s is required", name)
                        : CAO_OK;
    if (!glIsTexture(tex))
        return cao__refuse(ctx, "frame.%s: %u is not a texture", name, tex);
    GLint w = 0, h = 0;
    glGetTextureLevelParameteriv(tex, 0, GL_TEXTURE_WIDTH, &w);
    glGetTextureLevelParameteriv(tex, 0, GL_TEXTURE_HEIGHT, &h);
    if (w != ctx->desc.width || h != ctx->desc.height)
        return cao__refuse(ctx, "frame.%s is %dx%d, the context %dx%d", name, w,
                           h, ctx->desc.width, ctx->desc.height);
    return CAO_OK;
}

static cao_result validate_frame(cao_context *ctx, const cao_frame *f)
{
    if (!f)
        return cao__refuse(ctx, "frame is NULL");
    bool curv = ctx->desc.source == CAO_SOURCE_TEXTURE;
    if (check_texture(ctx, f->depth_texture, "depth_texture", true) ||
        check_texture(ctx, f->normal_texture, "normal_texture", true) ||
        check_texture(ctx, f->curvature_texture, "curvature_texture", curv) ||
        check_texture(ctx, f->zbuffer_texture, "zbuffer_texture", false) ||
        check_texture(ctx, f->output_texture, "output_texture", false))
        return CAO_ERROR_INVALID_ARGUMENT;
    return CAO_OK;
}

cao_result cao_render(cao_context *ctx, const cao_frame *frame)
{
    return cao_render_passes(ctx, frame, 0, cao_pass_count(ctx));
}

cao_result cao_render_passes(cao_context *ctx, const cao_frame *frame,
                             int first, int count)
{
    if (!ctx)
        return CAO_ERROR_INVALID_ARGUMENT;
    if (ctx->status != CAO_OK)
        return ctx->status;
    if (first < 0 || count < 0 || first + count > ctx->pass_count)
        return cao__refuse(ctx, "passes [%d, %d) outside [0, %d)", first,
                           first + count, ctx->pass_count);
    if (validate_frame(ctx, frame) != CAO_OK)
        return CAO_ERROR_INVALID_ARGUMENT;
    saved_state saved = save_state();
    const GLuint zbuffer = frame->zbuffer_texture;
    if (zbuffer) {
        /* The triangle lies on the far plane: GL_GREATER passes exactly the
           pixels whose stored depth is nearer, i.e. geometry. */
        glEnable(GL_DEPTH_TEST);
        glDepthFunc(GL_GREATER);
        glDepthMask(GL_FALSE);
    } else {
        glDisable(GL_DEPTH_TEST);
    }
    glDisable(GL_BLEND);
    glDisable(GL_SCISSOR_TEST);
    glDisable(GL_CULL_FACE);
    glBindVertexArray(ctx->vao);
    glViewport(0, 0, ctx->desc.width, ctx->desc.height);
    glBindTextureUnit(0, frame->depth_texture);
    glBindTextureUnit(1, frame->normal_texture);
    /* (P[0][0], P[1][1], P[2][0], P[2][1]): what view-position
       reconstruction needs (common.glsl). */
    const float proj[4] = {frame->proj[0], frame->proj[5], frame->proj[8],
                           frame->proj[9]};
    cao_result result = CAO_OK;
    for (int i = first; i < first + count && result == CAO_OK; i++) {
        const cao__pass *pass = &ctx->passes[i];
        GLuint fbo = cao__framebuffer_for(
            ctx, target_texture(ctx, frame, pass->target), zbuffer);
        if (!fbo) {
            result = CAO_ERROR_INVALID_ARGUMENT;
            break;
        }
        if (zbuffer) {
            /* Rejected pixels keep this: background AO = 1. */
            static const float open[4] = {1, 1, 1, 1};
            glClearNamedFramebufferfv(fbo, GL_COLOR, 0, open);
        }
        glUseProgram(pass->program);
        if (pass->proj_location >= 0)
            glProgramUniform4fv(pass->program, pass->proj_location, 1, proj);
        glBindTextureUnit(2, source_texture(ctx, frame, pass->unit2));
        glBindTextureUnit(3, source_texture(ctx, frame, pass->unit3));
        glBindFramebuffer(GL_DRAW_FRAMEBUFFER, fbo);
        glDrawArrays(GL_TRIANGLES, 0, 3);
    }
    for (GLuint unit = 0; unit < 4; unit++)
        glBindTextureUnit(unit, 0);
    restore_state(&saved);
    return result;
}
