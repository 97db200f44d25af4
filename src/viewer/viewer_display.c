/* viewer_display.c - the kept picture (docs/DESIGN.md section 14): the
 * display mode's full-screen pass over the G-buffer and AO, once, or on
 * each side of the split's divider (scissored, each side with its own AO
 * context's output); the curvature pass (curv_debug.frag, the estimator the
 * curvature methods use) and the false-colour map (view_diverge.frag) for
 * the kappa and signed-error displays. Their programs and textures are made
 * at the first use of those displays, never otherwise. */
#include "viewer_internal.h"

#include "composite.h"
#include "glh.h"
#include "gpu_shaders.h"

#include <stdio.h>
#include <string.h>

#define UNIT_VALUE 4 /* view_diverge.frag's u_value */

static GLuint ao_tex_of(const viewer *vw, int side)
{
    cao_context *ao = side == 0 ? vw->ao : vw->ao_b;
    return ao ? cao_output_texture(ao) : 0;
}

static bool ensure_diverge(viewer *vw)
{
    char err[1024];
    if (!vw->diverge_prog)
        vw->diverge_prog =
            glh_program(gpu_shader_find, "fullscreen.vert", "view_diverge.frag",
                        NULL, err, sizeof err);
    if (!vw->diverge_prog)
        snprintf(vw->message, sizeof vw->message, "%.500s", err);
    return vw->diverge_prog != 0;
}

/* The program for `mode` with its uniforms set; *value: the texture the
 * false-colour map reads (0 for the others). */
static GLuint program_for(viewer *vw, int mode, int side, GLuint *value)
{
    *value = 0;
    bool ao = ao_tex_of(vw, side) != 0;
    if (mode == UI_DISPLAY_AO && ao)
        return vw->aoview_prog;
    bool curv = mode == UI_DISPLAY_K1 || mode == UI_DISPLAY_K2;
    if (!(curv || mode == UI_DISPLAY_ERROR) || !ensure_diverge(vw))
        return vw->shade_prog;
    GLuint p = vw->diverge_prog;
    *value = curv ? vw->curv_tex : vw->err_tex[side];
    glProgramUniform1i(p, glGetUniformLocation(p, "u_channel"),
                       mode == UI_DISPLAY_K2 ? 1 : 0);
    glProgramUniform1f(p, glGetUniformLocation(p, "u_range"),
                       curv ? vw->ui.curv_range : vw->ui.err_range);
    return p;
}

static void draw_side(viewer *vw, int side, int x0, int x1)
{
    if (x1 <= x0)
        return;
    GLuint value;
    GLuint p = program_for(vw, vw->ui.display, side, &value);
    vw->scissor(x0, 0, x1 - x0, vw->o.height);
    glUseProgram(p);
    GLint loc = glGetUniformLocation(p, "u_size");
    if (loc >= 0)
        glProgramUniform2i(p, loc, vw->o.width, vw->o.height);
    const GLuint units[5] = {vw->v.gbuffer.depth_tex, vw->v.gbuffer.normal_tex,
                             vw->v.gbuffer.albedo_tex, ao_tex_of(vw, side),
                             value};
    for (GLuint u = 0; u < 5; u++)
        glBindTextureUnit(u, units[u]);
    glDrawArrays(GL_TRIANGLES, 0, 3);
}

/* The split's divider in pixels: the left side is x < divider_px. */
static int divider_px(const viewer *vw)
{
    float x = vw->ui.divider * (float)vw->o.width + 0.5f;
    return x < 0 ? 0 : x > (float)vw->o.width ? vw->o.width : (int)x;
}

void viewer_display_draw(viewer *vw)
{
    glBindFramebuffer(GL_FRAMEBUFFER, vw->pic_fbo);
    glViewport(0, 0, vw->o.width, vw->o.height);
    glDisable(GL_DEPTH_TEST);
    glDisable(GL_BLEND);
    glEnable(GL_SCISSOR_TEST);
    glBindVertexArray(vw->vao);
    if (vw->ui.split) {
        int d = divider_px(vw);
        draw_side(vw, 0, 0, d);
        draw_side(vw, 1, d, vw->o.width);
    } else {
        draw_side(vw, 0, 0, vw->o.width);
    }
    glBindVertexArray(0);
    glUseProgram(0);
    glDisable(GL_SCISSOR_TEST);
}

/* The method's estimator and tap step (the left side's; a baseline's
 * desc has none: the defaults), as `render` writes curvature.exr. */
static void curvature_knobs(const viewer *vw, int *estimator, int *tap_step)
{
    cao_desc d = vw->ui.desc;
    d.radius = vw->ui.radius;
    d = cao_desc_defaults(&d);
    *estimator = d.estimator > 0 ? (int)d.estimator : (int)CAO_ESTIMATOR_FIT;
    *tap_step = d.tap_step != 0 ? d.tap_step : 1;
}

static bool ensure_curvature(viewer *vw, int estimator)
{
    char err[1024], defines[64];
    if (vw->curv_prog && vw->curv_estimator != estimator) {
        glDeleteProgram(vw->curv_prog);
        vw->curv_prog = 0;
    }
    if (!vw->curv_prog) {
        snprintf(defines, sizeof defines, "#define CAO_ESTIMATOR %d\n",
                 estimator);
        vw->curv_prog =
            glh_program(gpu_shader_find, "fullscreen.vert", "curv_debug.frag",
                        defines, err, sizeof err);
        vw->curv_estimator = estimator;
    }
    if (vw->curv_prog && !vw->curv_tex) {
        vw->curv_tex = glh_texture(GL_RG32F, vw->o.width, vw->o.height);
        vw->curv_fbo = glh_framebuffer(&vw->curv_tex, 1, 0, err, sizeof err);
    }
    if (!vw->curv_prog || !vw->curv_fbo) {
        snprintf(vw->message, sizeof vw->message, "%.500s", err);
        return false;
    }
    return true;
}

void viewer_display_curvature(viewer *vw)
{
    int estimator, tap_step;
    curvature_knobs(vw, &estimator, &tap_step);
    vw->curv_dirty = false;
    if (!ensure_curvature(vw, estimator))
        return;
    GLuint p = vw->curv_prog;
    comp_curvature_uniforms(p, vw->v.proj, tap_step, vw->ui.radius);
    GLint loc = glGetUniformLocation(p, "u_size");
    if (loc >= 0)
        glProgramUniform2i(p, loc, vw->o.width, vw->o.height);
    glBindFramebuffer(GL_FRAMEBUFFER, vw->curv_fbo);
    glViewport(0, 0, vw->o.width, vw->o.height);
    glDisable(GL_DEPTH_TEST);
    glUseProgram(p);
    glBindTextureUnit(0, vw->v.gbuffer.depth_tex);
    glBindTextureUnit(1, vw->v.gbuffer.normal_tex);
    glBindVertexArray(vw->vao);
    glDrawArrays(GL_TRIANGLES, 0, 3);
    glBindVertexArray(0);
    glUseProgram(0);
    vw->pic_dirty = true;
}

/* err_top: width*height signed errors, top row first (the reference's
 * order); the texture is in GL's (bottom row first). */
void viewer_display_upload_error(viewer *vw, int side, const float *err_top)
{
    int w = vw->o.width, h = vw->o.height;
    if (!vw->err_tex[side])
        vw->err_tex[side] = glh_texture(GL_R32F, w, h);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
    for (int y = 0; y < h; y++)
        glTextureSubImage2D(vw->err_tex[side], 0, 0, h - 1 - y, w, 1, GL_RED,
                            GL_FLOAT, err_top + (size_t)y * (size_t)w);
    vw->pic_dirty = true;
}

void viewer_display_teardown(viewer *vw)
{
    if (vw->diverge_prog)
        glDeleteProgram(vw->diverge_prog);
    if (vw->curv_prog)
        glDeleteProgram(vw->curv_prog);
    if (vw->curv_fbo)
        glDeleteFramebuffers(1, &vw->curv_fbo);
    if (vw->curv_tex)
        glDeleteTextures(1, &vw->curv_tex);
    for (int i = 0; i < 2; i++)
        if (vw->err_tex[i])
            glDeleteTextures(1, &vw->err_tex[i]);
    vw->diverge_prog = vw->curv_prog = vw->curv_fbo = vw->curv_tex = 0;
    vw->err_tex[0] = vw->err_tex[1] = 0;
}
