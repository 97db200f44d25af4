/* glh.c - see glh.h. */
#include "glh.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* Expands `#include "x.glsl"` lines (one level) into a new malloc'd string;
 * NULL with a message if a file is unknown. compile_stage repeats it for
 * includes that include (cao_constants.h from common.glsl). */
static char *expand_includes(glh_shader_find find, const char *file,
                             const char *text, char *err, size_t errlen)
{
    size_t cap = strlen(text) + 1, len = 0;
    const char *p = text;
    for (const char *q = text; (q = strstr(q, "#include \"")); q++) {
        const char *name = q + 10, *end = strchr(name, '"');
        char buf[128];
        size_t n = end ? (size_t)(end - name) : 0;
        if (!end || n >= sizeof buf)
            break;
        memcpy(buf, name, n);
        buf[n] = '\0';
        const char *inc = find(buf);
        if (!inc) {
            snprintf(err, errlen, "%s: unknown include \"%s\"", file, buf);
            return NULL;
        }
        cap += strlen(inc);
    }
    char *out = malloc(cap);
    if (!out) {
        snprintf(err, errlen, "%s: out of memory", file);
        return NULL;
    }
    const char *q;
    while ((q = strstr(p, "#include \""))) {
        memcpy(out + len, p, (size_t)(q - p));
        len += (size_t)(q - p);
        const char *name = q + 10, *end = strchr(name, '"');
        char buf[128];
        size_t n = (size_t)(end - name);
        memcpy(buf, name, n);
        buf[n] = '\0';
        const char *inc = find(buf);
        size_t m = strlen(inc);
        memcpy(out + len, inc, m);
        len += m;
        p = end + 1;
    }
    strcpy(out + len, p);
    return out;
}

static GLuint compile_stage(glh_shader_find find, GLenum stage,
                            const char *file, const char *defines, char *err,
                            size_t errlen)
{
    const char *text = find(file);
    if (!text) {
        snprintf(err, errlen, "shader %s is not embedded", file);
        return 0;
    }
    char *body = expand_includes(find, file, text, err, errlen);
    for (int depth = 1; body && strstr(body, "#include \"") && depth < 4;
         depth++) {
        char *deeper = expand_includes(find, file, body, err, errlen);
        free(body);
        body = deeper;
    }
    if (!body)
        return 0;
    const char *parts[3] = {"#version 450 core\n", defines ? defines : "",
                            body};
    GLuint s = glCreateShader(stage);
    glShaderSource(s, 3, parts, NULL);
    glCompileShader(s);
    free(body);
    GLint ok = 0;
    glGetShaderiv(s, GL_COMPILE_STATUS, &ok);
    if (!ok) {
        char log[2048] = "";
        glGetShaderInfoLog(s, (GLsizei)sizeof log, NULL, log);
        snprintf(err, errlen, "%s: compile failed: %s", file, log);
        glDeleteShader(s);
        return 0;
    }
    return s;
}

GLuint glh_program(glh_shader_find find, const char *vert_file,
                   const char *frag_file, const char *defines, char *err,
                   size_t errlen)
{
    GLuint vs =
        compile_stage(find, GL_VERTEX_SHADER, vert_file, defines, err, errlen);
    if (!vs)
        return 0;
    GLuint fs = compile_stage(find, GL_FRAGMENT_SHADER, frag_file, defines, err,
                              errlen);
    if (!fs) {
        glDeleteShader(vs);
        return 0;
    }
    GLuint p = glCreateProgram();
    glAttachShader(p, vs);
    glAttachShader(p, fs);
    glLinkProgram(p);
    glDeleteShader(vs);
    glDeleteShader(fs);
    GLint ok = 0;
    glGetProgramiv(p, GL_LINK_STATUS, &ok);
    if (!ok) {
        char log[2048] = "";
        glGetProgramInfoLog(p, (GLsizei)sizeof log, NULL, log);
        snprintf(err, errlen, "%s + %s: link failed: %s", vert_file, frag_file,
                 log);
        glDeleteProgram(p);
        return 0;
    }
    return p;
}

GLuint glh_texture(GLenum internal_format, int width, int height)
{
    GLuint t = 0;
    glCreateTextures(GL_TEXTURE_2D, 1, &t);
    glTextureStorage2D(t, 1, internal_format, width, height);
    glTextureParameteri(t, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTextureParameteri(t, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glTextureParameteri(t, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    glTextureParameteri(t, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    return t;
}

size_t glh_texel_bytes(GLenum f)
{
    switch (f) {
    case GL_R8: return 1;
    case GL_R16F:
    case GL_RG8: return 2;
    case GL_RGBA8:
    case GL_R32F:
    case GL_RG16F:
    case GL_DEPTH_COMPONENT32F:
    case GL_DEPTH24_STENCIL8: return 4;
    case GL_RGBA16F:
    case GL_RG32F: return 8;
    case GL_RGBA32F: return 16;
    default: return 4;
    }
}

static const char *framebuffer_status_name(GLenum s)
{
    switch (s) {
    case GL_FRAMEBUFFER_INCOMPLETE_ATTACHMENT: return "incomplete attachment";
    case GL_FRAMEBUFFER_INCOMPLETE_MISSING_ATTACHMENT:
        return "missing attachment";
    case GL_FRAMEBUFFER_UNSUPPORTED: return "unsupported format combination";
    default: return "incomplete";
    }
}

GLuint glh_framebuffer(const GLuint *colors, int n_colors, GLuint depth,
                       char *err, size_t errlen)
{
    GLuint fb = 0;
    GLenum bufs[8];
    glCreateFramebuffers(1, &fb);
    for (int i = 0; i < n_colors && i < 8; i++) {
        glNamedFramebufferTexture(fb, (GLenum)(GL_COLOR_ATTACHMENT0 + i),
                                  colors[i], 0);
        bufs[i] = (GLenum)(GL_COLOR_ATTACHMENT0 + i);
    }
    glNamedFramebufferDrawBuffers(fb, n_colors, bufs);
    if (depth)
        glNamedFramebufferTexture(fb, GL_DEPTH_ATTACHMENT, depth, 0);
    GLenum status = glCheckNamedFramebufferStatus(fb, GL_FRAMEBUFFER);
    if (status != GL_FRAMEBUFFER_COMPLETE) {
        snprintf(err, errlen, "framebuffer %s (0x%x)",
                 framebuffer_status_name(status), (unsigned)status);
        glDeleteFramebuffers(1, &fb);
        return 0;
    }
    return fb;
}

void glh_read_texture(GLuint tex, GLenum format, int width, int height,
                      int channels, float *out)
{
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glGetTextureImage(tex, 0, format, GL_FLOAT,
                      (GLsizei)((size_t)width * (size_t)height *
                                (size_t)channels * sizeof(float)),
                      out);
}

GLuint glh_empty_vao(void)
{
    GLuint vao = 0;
    glCreateVertexArrays(1, &vao);
    return vao;
}
