/* gbuffer.c - see gbuffer.h. */
#include "gbuffer.h"

#include "glh.h"
#include "gpu_shaders.h"

#include <stdio.h>
#include <string.h>

static GLuint upload(const void *data, size_t bytes)
{
    GLuint b = 0;
    glCreateBuffers(1, &b);
    glNamedBufferStorage(b, (GLsizeiptr)bytes, data, 0);
    return b;
}

static void attribute(GLuint vao, GLuint index, GLuint buffer, GLint size)
{
    glVertexArrayVertexBuffer(vao, index, buffer, 0,
                              (GLsizei)((size_t)size * sizeof(float)));
    glEnableVertexArrayAttrib(vao, index);
    glVertexArrayAttribFormat(vao, index, size, GL_FLOAT, GL_FALSE, 0);
    glVertexArrayAttribBinding(vao, index, index);
}

static bool create_geometry(gbuf *g, const scene *s, const float *curv)
{
    const scene_mesh *m = &s->mesh;
    size_t vbytes = 3 * sizeof(float) * m->vertex_count;
    glCreateVertexArrays(1, &g->vao);
    g->buffers[0] = upload(m->positions, vbytes);
    g->buffers[1] = upload(m->normals, vbytes);
    g->buffers[2] = upload(m->indices, sizeof(uint32_t) * m->index_count);
    attribute(g->vao, 0, g->buffers[0], 3);
    attribute(g->vao, 1, g->buffers[1], 3);
    g->buffer_bytes = 2 * vbytes + sizeof(uint32_t) * m->index_count;
    if (curv) {
        size_t cbytes = 2 * sizeof(float) * m->vertex_count;
        g->buffers[3] = upload(curv, cbytes);
        attribute(g->vao, 2, g->buffers[3], 2);
        g->buffer_bytes += cbytes;
    }
    glVertexArrayElementBuffer(g->vao, g->buffers[2]);
    return true;
}

static GLuint add_texture(gbuf *g, GLenum format)
{
    g->texture_bytes +=
        glh_texel_bytes(format) * (size_t)g->width * (size_t)g->height;
    return glh_texture(format, g->width, g->height);
}

bool gbuf_create(const gbuf_desc *desc, const scene *s, gbuf *out, char *err,
                 size_t errlen)
{
    memset(out, 0, sizeof *out);
    gbuf *g = out;
    g->width = desc->width;
    g->height = desc->height;
    g->depth = desc->depth;
    g->scene = s;
    GLuint colors[4];
    int n = 0;
    char defines[128] = "";
    /* fp32 normals: curvature from 1-px differences of fp16 normals is off
       by up to ~8 % on gentle curvature (fp16 rounds each component by
       2.4e-4 while the normal turns ~0.01 rad per pixel). The library takes
       either; a renderer with fp16 normals can use a larger tap step. */
    colors[n++] = g->normal_tex = add_texture(g, GL_RGBA32F);
    colors[n++] = g->depth_tex = add_texture(g, GL_R32F);
    if (desc->albedo) {
        snprintf(defines + strlen(defines), sizeof defines - strlen(defines),
                 "#define CAO_GBUF_ALBEDO %d\n", n);
        colors[n++] = g->albedo_tex = add_texture(g, GL_RGBA8);
    }
    if (desc->vertex_curvature) {
        snprintf(defines + strlen(defines), sizeof defines - strlen(defines),
                 "#define CAO_GBUF_CURVATURE %d\n", n);
        colors[n++] = g->curvature_tex = add_texture(g, GL_RG32F);
    }
    g->attachments = n;
    g->zbuffer_tex = add_texture(g, GL_DEPTH_COMPONENT32F);
    g->fbo = glh_framebuffer(colors, n, g->zbuffer_tex, err, errlen);
    g->program = glh_program(gpu_shader_find, "gbuffer.vert", "gbuffer.frag",
                             defines, err, errlen);
    if (!g->fbo || !g->program) {
        gbuf_destroy(g);
        return false;
    }
    return create_geometry(g, s, desc->vertex_curvature);
}

void gbuf_draw(const gbuf *g, const float view[16], const float proj[16])
{
    static const float zero[4] = {0, 0, 0, 0};
    const bool reverse = g->depth == GBUF_DEPTH_REVERSE;
    const float far_value = reverse ? 0.0f : 1.0f;
    glBindFramebuffer(GL_FRAMEBUFFER, g->fbo);
    glViewport(0, 0, g->width, g->height);
    for (int i = 0; i < g->attachments; i++)
        glClearNamedFramebufferfv(g->fbo, GL_COLOR, i, zero);
    glClearNamedFramebufferfv(g->fbo, GL_DEPTH, 0, &far_value);
    if (reverse) /* float depth keeps its precision near 0, i.e. far away */
        glClipControl(GL_LOWER_LEFT, GL_ZERO_TO_ONE);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(reverse ? GL_GREATER : GL_LESS);
    glDepthMask(GL_TRUE);
    glDisable(GL_CULL_FACE);
    glUseProgram(g->program);
    glProgramUniformMatrix4fv(g->program,
                              glGetUniformLocation(g->program, "u_view"), 1,
                              GL_FALSE, view);
    glProgramUniformMatrix4fv(g->program,
                              glGetUniformLocation(g->program, "u_proj"), 1,
                              GL_FALSE, proj);
    GLint albedo = glGetUniformLocation(g->program, "u_albedo");
    glBindVertexArray(g->vao);
    const scene *s = g->scene;
    for (uint32_t i = 0; i < s->object_count; i++) {
        const scene_object *o = &s->objects[i];
        if (albedo >= 0)
            glProgramUniform3fv(g->program, albedo, 1, o->albedo);
        glDrawElements(GL_TRIANGLES, (GLsizei)o->index_count, GL_UNSIGNED_INT,
                       (const void *)(sizeof(uint32_t) * o->first_index));
    }
    glBindVertexArray(0);
    glDisable(GL_DEPTH_TEST);
    if (reverse)
        glClipControl(GL_LOWER_LEFT, GL_NEGATIVE_ONE_TO_ONE);
}

void gbuf_destroy(gbuf *g)
{
    GLuint tex[5] = {g->normal_tex, g->depth_tex, g->zbuffer_tex, g->albedo_tex,
                     g->curvature_tex};
    glDeleteTextures(5, tex);
    if (g->fbo)
        glDeleteFramebuffers(1, &g->fbo);
    if (g->program)
        glDeleteProgram(g->program);
    if (g->vao)
        glDeleteVertexArrays(1, &g->vao);
    glDeleteBuffers(4, g->buffers);
    memset(g, 0, sizeof *g);
}
