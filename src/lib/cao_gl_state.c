/* cao_gl_state.c - the GL state cao_render takes from the caller and gives
 * back (curvao.h, GL STATE): what it puts back as it found it, what it sets
 * for its own passes, and the texture units it leaves unbound. */
#include "cao_internal.h"

cao__gl_state cao__gl_state_take(void)
{
    cao__gl_state s;
    glGetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &s.fbo);
    glGetIntegerv(GL_VIEWPORT, s.viewport);
    glGetIntegerv(GL_CURRENT_PROGRAM, &s.program);
    glGetIntegerv(GL_VERTEX_ARRAY_BINDING, &s.vao);
    glGetIntegerv(GL_ACTIVE_TEXTURE, &s.active_texture);
    glGetIntegerv(GL_DEPTH_FUNC, &s.depth_func);
    glGetIntegerv(GL_BLEND_SRC_RGB, &s.blend[0]);
    glGetIntegerv(GL_BLEND_DST_RGB, &s.blend[1]);
    glGetIntegerv(GL_BLEND_SRC_ALPHA, &s.blend[2]);
    glGetIntegerv(GL_BLEND_DST_ALPHA, &s.blend[3]);
    glGetFloatv(GL_DEPTH_RANGE, s.depth_range);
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
    glDisable(GL_BLEND);
    glDisable(GL_SCISSOR_TEST);
    glDisable(GL_CULL_FACE);
    /* A sampler object bound to a unit overrides its texture's filtering
       and wrapping: none of the caller's may apply to the library's
       textures (test_api_render). */
    for (GLuint unit = 0; unit <= CAO__FOOTPRINT_UNIT; unit++)
        glBindSampler(unit, 0);
    return s;
}

void cao__gl_state_give_back(const cao__gl_state *s)
{
    /* sampler 0 is still bound on each unit: take bound it, and a pass
       that reads through the border sampler unbinds it after its draw */
    for (GLuint unit = 0; unit <= CAO__FOOTPRINT_UNIT; unit++)
        glBindTextureUnit(unit, 0);
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, (GLuint)s->fbo);
    glViewport(s->viewport[0], s->viewport[1], s->viewport[2], s->viewport[3]);
    glUseProgram((GLuint)s->program);
    glBindVertexArray((GLuint)s->vao);
    glActiveTexture((GLenum)s->active_texture);
    glDepthFunc((GLenum)s->depth_func);
    glBlendFuncSeparate((GLenum)s->blend[0], (GLenum)s->blend[1],
                        (GLenum)s->blend[2], (GLenum)s->blend[3]);
    glDepthRangef(s->depth_range[0], s->depth_range[1]);
    glDepthMask(s->depth_mask);
    if (s->depth_test)
        glEnable(GL_DEPTH_TEST);
    else
        glDisable(GL_DEPTH_TEST);
}
