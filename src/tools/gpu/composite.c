/* composite.c - see composite.h. */
#include "composite.h"

#include "glh.h"
#include "gpu_shaders.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

void comp_read(GLuint tex, GLenum format, int width, int height, int channels,
               float *out)
{
    glh_read_texture(tex, format, width, height, channels, out);
    size_t row = (size_t)width * (size_t)channels;
    float *tmp = malloc(row * sizeof *tmp);
    if (!tmp)
        return;
    for (int y = 0; y < height / 2; y++) {
        float *a = out + row * (size_t)y,
              *b = out + row * (size_t)(height - 1 - y);
        memcpy(tmp, a, row * sizeof *tmp);
        memcpy(a, b, row * sizeof *tmp);
        memcpy(b, tmp, row * sizeof *tmp);
    }
    free(tmp);
}

/* Draws one full-screen pass of `program` into a fresh texture of `format`
 * and reads it back; textures on units 0-3 as given (0 = unbound). */
static bool run_pass(const gbuf *g, GLuint program, GLenum format,
                     GLenum read_format, int channels, const GLuint units[4],
                     float *out, char *err, size_t errlen)
{
    GLuint tex = glh_texture(format, g->width, g->height);
    GLuint fbo = glh_framebuffer(&tex, 1, 0, err, errlen);
    if (!fbo) {
        glDeleteTextures(1, &tex);
        return false;
    }
    GLuint vao = glh_empty_vao();
    glBindFramebuffer(GL_FRAMEBUFFER, fbo);
    glViewport(0, 0, g->width, g->height);
    glDisable(GL_DEPTH_TEST);
    glUseProgram(program);
    GLint loc = glGetUniformLocation(program, "u_size");
    if (loc >= 0)
        glProgramUniform2i(program, loc, g->width, g->height);
    for (GLuint u = 0; u < 4; u++)
        glBindTextureUnit(u, units[u]);
    glBindVertexArray(vao);
    glDrawArrays(GL_TRIANGLES, 0, 3);
    glBindVertexArray(0);
    glUseProgram(0); /* the caller deletes the program next */
    comp_read(tex, read_format, g->width, g->height, channels, out);
    glDeleteVertexArrays(1, &vao);
    glDeleteFramebuffers(1, &fbo);
    glDeleteTextures(1, &tex);
    return true;
}

bool comp_shade(const gbuf *g, GLuint ao_tex, float *rgb, char *err,
                size_t errlen)
{
    if (!g->albedo_tex) {
        snprintf(err, errlen, "shading needs a G-buffer with albedo");
        return false;
    }
    GLuint p =
        glh_program(gpu_shader_find, "fullscreen.vert", "shade.frag",
                    ao_tex ? "#define CAO_SHADE_AO 1\n" : NULL, err, errlen);
    if (!p)
        return false;
    const GLuint units[4] = {g->depth_tex, g->normal_tex, g->albedo_tex,
                             ao_tex};
    bool ok = run_pass(g, p, GL_RGBA16F, GL_RGB, 3, units, rgb, err, errlen);
    glDeleteProgram(p);
    return ok;
}

void comp_curvature_uniforms(GLuint p, const float proj[16], int tap_step,
                             float radius)
{
    /* common.glsl's u_proj and u_proj2 (docs/DESIGN.md 11), as the
       library sets them */
    const float pp[4] = {proj[0], proj[5], proj[8], proj[9]};
    const float pp2[4] = {proj[12], proj[13], proj[11], proj[15]};
    glProgramUniform4fv(p, glGetUniformLocation(p, "u_proj"), 1, pp);
    glProgramUniform4fv(p, glGetUniformLocation(p, "u_proj2"), 1, pp2);
    GLint loc = glGetUniformLocation(p, "u_tap_step");
    if (loc >= 0)
        glProgramUniform1i(p, loc, tap_step);
    loc = glGetUniformLocation(p, "u_radius");
    if (loc >= 0)
        glProgramUniform1f(p, loc, radius);
}

bool comp_curvature(const gbuf *g, const float proj[16], int estimator,
                    int tap_step, float radius, float *k, char *err,
                    size_t errlen)
{
    char defines[64];
    snprintf(defines, sizeof defines, "#define CAO_ESTIMATOR %d\n", estimator);
    GLuint p = glh_program(gpu_shader_find, "fullscreen.vert",
                           "curv_debug.frag", defines, err, errlen);
    if (!p)
        return false;
    comp_curvature_uniforms(p, proj, tap_step, radius);
    const GLuint units[4] = {g->depth_tex, g->normal_tex, 0, 0};
    bool ok = run_pass(g, p, GL_RG32F, GL_RG, 2, units, k, err, errlen);
    glDeleteProgram(p);
    return ok;
}

bool comp_shader_create(int width, int height, comp_shader *out, char *err,
                        size_t errlen)
{
    memset(out, 0, sizeof *out);
    out->program = glh_program(gpu_shader_find, "fullscreen.vert", "shade.frag",
                               "#define CAO_SHADE_AO 1\n", err, errlen);
    if (!out->program)
        return false;
    out->tex = glh_texture(GL_RGBA8, width, height);
    out->fbo = glh_framebuffer(&out->tex, 1, 0, err, errlen);
    if (!out->fbo) {
        comp_shader_destroy(out);
        return false;
    }
    out->vao = glh_empty_vao();
    out->width = width;
    out->height = height;
    GLint loc = glGetUniformLocation(out->program, "u_size");
    if (loc >= 0)
        glProgramUniform2i(out->program, loc, width, height);
    return true;
}

void comp_shader_draw(const comp_shader *c, const gbuf *g, GLuint ao_tex)
{
    glBindFramebuffer(GL_FRAMEBUFFER, c->fbo);
    glViewport(0, 0, c->width, c->height);
    glDisable(GL_DEPTH_TEST);
    glUseProgram(c->program);
    const GLuint units[4] = {g->depth_tex, g->normal_tex, g->albedo_tex,
                             ao_tex};
    for (GLuint u = 0; u < 4; u++)
        glBindTextureUnit(u, units[u]);
    glBindVertexArray(c->vao);
    glDrawArrays(GL_TRIANGLES, 0, 3);
    glBindVertexArray(0);
    glUseProgram(0);
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
}

void comp_shader_destroy(comp_shader *c)
{
    if (c->vao)
        glDeleteVertexArrays(1, &c->vao);
    if (c->fbo)
        glDeleteFramebuffers(1, &c->fbo);
    if (c->tex)
        glDeleteTextures(1, &c->tex);
    if (c->program)
        glDeleteProgram(c->program);
    memset(c, 0, sizeof *c);
}
