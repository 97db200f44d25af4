/* cao_context.c - the AO library's context: creation from a desc (with the
 * method table's defaults and checks), programs, passes and targets the
 * set-up functions ask for, resize, destroy, errors and resource
 * accounting. The pass runner is cao_render.c; what each method builds is
 * cao_curv.c and cao_ssao.c. */
#include "cao_internal.h"

#include <dlfcn.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

cao_result cao__fail(cao_context *ctx, cao_result code, const char *fmt, ...)
{
    if (ctx->status == CAO_OK) {
        va_list ap;
        va_start(ap, fmt);
        vsnprintf(ctx->error, sizeof ctx->error, fmt, ap);
        va_end(ap);
        ctx->status = code;
    }
    return ctx->status;
}

cao_result cao__refuse(cao_context *ctx, const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(ctx->error, sizeof ctx->error, fmt, ap);
    va_end(ap);
    return CAO_ERROR_INVALID_ARGUMENT;
}

GLuint cao__program(cao_context *ctx, const char *frag_file,
                    const char *defines)
{
    return cao__program_vs(ctx, "fullscreen.vert", frag_file, defines);
}

GLuint cao__program_vs(cao_context *ctx, const char *vert_file,
                       const char *frag_file, const char *defines)
{
    if (ctx->program_count == CAO__MAX_PROGRAMS) {
        cao__fail(ctx, CAO_ERROR_INVALID_ARGUMENT, "too many programs");
        return 0;
    }
    char err[2048];
    GLuint p = glh_program(cao__shader_find, vert_file, frag_file, defines, err,
                           sizeof err);
    if (!p) {
        cao__fail(ctx, CAO_ERROR_SHADER, "%s", err);
        return 0;
    }
    ctx->program_names[ctx->program_count] = frag_file;
    ctx->programs[ctx->program_count++] = p;
    return p;
}

/* u_size changes only with the context's size: set at set-up and resize,
 * not per frame. It is the size of what the pass reads on units 0 and 1. */
static void set_program_size(const cao_context *ctx, const cao__pass *pass,
                             GLuint program)
{
    GLint loc = glGetUniformLocation(program, "u_size");
    if (loc < 0)
        return;
    if (pass->half_inputs)
        glProgramUniform2i(program, loc, ctx->work_w, ctx->work_h);
    else
        glProgramUniform2i(program, loc, ctx->desc.width, ctx->desc.height);
}

void cao__set_pass_size(const cao_context *ctx, const cao__pass *pass)
{
    set_program_size(ctx, pass, pass->program);
    if (pass->depth_tested_program)
        set_program_size(ctx, pass, pass->depth_tested_program);
}

bool cao__add_pass(cao_context *ctx, const char *name, cao_pass_kind kind,
                   GLuint program, cao__source unit2, cao__source unit3,
                   cao__target target)
{
    if (ctx->pass_count == CAO__MAX_PASSES)
        return cao__fail(ctx, CAO_ERROR_INVALID_ARGUMENT, "too many passes"),
               false;
    ctx->passes[ctx->pass_count++] = (cao__pass){
        .name = name,
        .kind = kind,
        .program = program,
        .unit2 = unit2,
        .unit3 = unit3,
        .target = target,
        .proj_location = glGetUniformLocation(program, "u_proj"),
        .proj2_location = glGetUniformLocation(program, "u_proj2"),
        .frame_location = glGetUniformLocation(program, "u_frame_noise"),
        .tiles = CAO__TILES_NONE,
        .grid = CAO__GRID_CREASE,
    };
    cao__set_pass_size(ctx, &ctx->passes[ctx->pass_count - 1]);
    return true;
}

GLuint cao__owned_texture(cao_context *ctx, GLenum format, int w, int h)
{
    GLuint tex = glh_texture(format, w, h);
    /* A storage the GL could not allocate leaves the texture without levels
       (GL_OUT_OF_MEMORY, which glGetError would also take from the
       caller's queue): its width reads 0. */
    GLint width = 0;
    if (tex)
        glGetTextureLevelParameteriv(tex, 0, GL_TEXTURE_WIDTH, &width);
    if (width != w) {
        glDeleteTextures(1, &tex);
        return 0;
    }
    ctx->texture_bytes += glh_texel_bytes(format) * (size_t)w * (size_t)h;
    return tex;
}

void cao__move_last_pass_first(cao_context *ctx)
{
    cao__pass last = ctx->passes[ctx->pass_count - 1];
    memmove(&ctx->passes[1], &ctx->passes[0],
            sizeof ctx->passes[0] * (size_t)(ctx->pass_count - 1));
    ctx->passes[0] = last;
}

/* The output texture at the desc's size; a failed context if the GL could
   not allocate it (who names the call: "cao_create" or "cao_resize"). */
static cao_result make_output(cao_context *ctx, const char *who)
{
    ctx->output_tex =
        cao__owned_texture(ctx, GL_R16F, ctx->desc.width, ctx->desc.height);
    if (!ctx->output_tex)
        return cao__fail(ctx, CAO_ERROR_OUT_OF_MEMORY,
                         "%s: could not allocate the %dx%d GL_R16F output "
                         "texture",
                         who, ctx->desc.width, ctx->desc.height);
    return CAO_OK;
}

/* Scratch targets are read and written by the method's own passes, so they
   have its working size (half at resolution_scale 0.5). */
bool cao__temp_target(cao_context *ctx, int index)
{
    if (!ctx->temp_tex[index])
        ctx->temp_tex[index] =
            cao__owned_texture(ctx, GL_R16F, ctx->work_w, ctx->work_h);
    return true;
}

void cao__uniform1f(GLuint program, const char *name, float v)
{
    GLint loc = glGetUniformLocation(program, name);
    if (loc >= 0)
        glProgramUniform1f(program, loc, v);
}

void cao__uniform1i(GLuint program, const char *name, int v)
{
    GLint loc = glGetUniformLocation(program, name);
    if (loc >= 0)
        glProgramUniform1i(program, loc, v);
}

void cao__uniform2f(GLuint program, const char *name, float x, float y)
{
    GLint loc = glGetUniformLocation(program, name);
    if (loc >= 0)
        glProgramUniform2f(program, loc, x, y);
}

cao_result cao__setup_floor(cao_context *ctx)
{
    GLuint p = cao__program(ctx, "floor.frag", NULL);
    if (!p)
        return ctx->status;
    cao__add_pass(ctx, "floor", CAO_PASS_AO, p, CAO__SRC_NONE, CAO__SRC_NONE,
                  CAO__DST_OUTPUT);
    return ctx->status;
}

/* The default loader: eglGetProcAddress, found at run time in whatever
 * EGL the process has loaded (or libEGL.so.1), so that the library links
 * no EGL of its own and a program that never uses EGL never loads it. */
typedef void (*(*egl_get_proc_fn)(const char *))(void);

static void *default_loader(const char *name)
{
    static egl_get_proc_fn get_proc;
    if (!get_proc) {
        void *sym = dlsym(RTLD_DEFAULT, "eglGetProcAddress");
        if (!sym) {
            void *lib = dlopen("libEGL.so.1", RTLD_LAZY | RTLD_GLOBAL);
            sym = lib ? dlsym(lib, "eglGetProcAddress") : NULL;
        }
        if (!sym)
            return NULL;
        *(void **)(void *)&get_proc = sym;
    }
    union {
        void (*fn)(void);
        void *obj;
    } u;
    u.fn = get_proc(name);
    return u.obj;
}

cao_result cao_create(const cao_desc *desc, cao_context **out)
{
    static cao_context oom = {.status = CAO_ERROR_OUT_OF_MEMORY,
                              .error = "out of memory"};
    if (!out)
        return CAO_ERROR_INVALID_ARGUMENT; /* nowhere to return a context */
    cao_context *ctx = calloc(1, sizeof *ctx);
    *out = ctx ? ctx : &oom;
    if (!ctx)
        return CAO_ERROR_OUT_OF_MEMORY;
    if (!desc)
        return cao__fail(ctx, CAO_ERROR_INVALID_ARGUMENT, "desc is NULL");
    ctx->desc = cao_desc_defaults(desc);
    ctx->t_h_follows_radius = desc->t_h == 0;
    char why[256];
    if (!cao__check_desc(&ctx->desc, why, sizeof why))
        return cao__fail(ctx, CAO_ERROR_INVALID_ARGUMENT, "%s", why);
    ctx->def = cao__method_def_of(ctx->desc.method);
    const char *missing = NULL;
    if (!cao__gl_load(desc->get_proc_address ? desc->get_proc_address
                                             : default_loader,
                      &missing))
        return cao__fail(ctx, CAO_ERROR_NO_CONTEXT,
                         "OpenGL 4.5 function %s not found: is a 4.5 core "
                         "context current (and the right get_proc_address "
                         "given)?",
                         missing);
    /* The functions of a GL library load without any context current (they
       are dispatch stubs); the context itself must answer. */
    const GLubyte *version = glGetString(GL_VERSION);
    if (!version)
        return cao__fail(ctx, CAO_ERROR_NO_CONTEXT,
                         "no OpenGL context is current on this thread "
                         "(glGetString(GL_VERSION) returned NULL): make a "
                         "4.5 core context current before cao_create");
    GLint major = 0, minor = 0;
    glGetIntegerv(GL_MAJOR_VERSION, &major);
    glGetIntegerv(GL_MINOR_VERSION, &minor);
    if (major < 4 || (major == 4 && minor < 5))
        return cao__fail(ctx, CAO_ERROR_NO_CONTEXT,
                         "the current context is \"%s\" (GL %d.%d): "
                         "expected OpenGL 4.5 or later",
                         (const char *)version, (int)major, (int)minor);
    ctx->vao = glh_empty_vao();
    if (make_output(ctx, "cao_create") != CAO_OK)
        return ctx->status;
    cao__halfres_work_size(ctx);
    if (ctx->def->setup(ctx) != CAO_OK)
        return ctx->status;
    return cao__halfres_on(ctx) ? cao__halfres_setup(ctx) : CAO_OK;
}

/* Every size-dependent texture (glDeleteTextures ignores 0). */
static void delete_targets(cao_context *ctx)
{
    GLuint tex[4] = {ctx->output_tex, ctx->temp_tex[0], ctx->temp_tex[1],
                     ctx->normals_tex};
    glDeleteTextures(4, tex);
    ctx->output_tex = ctx->temp_tex[0] = ctx->temp_tex[1] = 0;
    cao__prefilter_delete(ctx);
    for (int g = 0; g < CAO__GRID_COUNT; g++)
        cao__grid_delete(ctx, (cao__grid)g);
    cao__depth_mip_delete(ctx);
    cao__footprint_delete(ctx);
    cao__halfres_delete(ctx);
    /* normals_tex is remade below if it existed: keep the name as a flag */
    cao__delete_framebuffers(ctx);
}

cao_result cao_resize(cao_context *ctx, int width, int height)
{
    if (!ctx)
        return CAO_ERROR_INVALID_ARGUMENT;
    if (ctx->status != CAO_OK)
        return ctx->status;
    cao_desc d = ctx->desc;
    d.width = width;
    d.height = height;
    char why[256];
    if (!cao__check_desc(&d, why, sizeof why))
        return cao__refuse(ctx, "cao_resize: %s", why);
    bool temp[2] = {ctx->temp_tex[0] != 0, ctx->temp_tex[1] != 0};
    delete_targets(ctx);
    cao__forget_checked(ctx); /* sizes are checked against the new ones */
    ctx->desc = d;
    /* Size-independent textures (noise) stay; targets are made anew. */
    ctx->texture_bytes = ctx->noise_bytes;
    if (make_output(ctx, "cao_resize") != CAO_OK)
        return ctx->status;
    cao__halfres_work_size(ctx);
    for (int i = 0; i < 2; i++)
        if (temp[i])
            cao__temp_target(ctx, i);
    cao__prefilter_resize(ctx);
    cao__depth_mip_resize(ctx);
    cao__footprint_resize(ctx);
    cao__normals_resize(ctx);
    cao__halfres_resize(ctx);
    cao__crease_resize(ctx);
    for (int i = 0; i < ctx->pass_count; i++)
        cao__set_pass_size(ctx, &ctx->passes[i]);
    return CAO_OK;
}

cao_result cao_set_radius(cao_context *ctx, float radius)
{
    if (!ctx)
        return CAO_ERROR_INVALID_ARGUMENT;
    if (ctx->status != CAO_OK)
        return ctx->status;
    cao_desc d = ctx->desc;
    d.radius = radius;
    if (ctx->t_h_follows_radius)
        d.t_h = radius;
    char why[256];
    if (!cao__check_desc(&d, why, sizeof why))
        return cao__refuse(ctx, "cao_set_radius: %s", why);
    ctx->desc = d;
    for (int i = 0; i < ctx->program_count; i++) {
        cao__uniform1f(ctx->programs[i], "u_radius", d.radius);
        if (ctx->t_h_follows_radius)
            cao__uniform1f(ctx->programs[i], "u_t_h", d.t_h);
    }
    return CAO_OK;
}

void cao_destroy(cao_context *ctx)
{
    if (!ctx || ctx->status == CAO_ERROR_OUT_OF_MEMORY)
        return;
    /* A context refused with NO_CONTEXT made no GL object, and there may be
       no GL context to call. */
    if (cao__gl.loaded && ctx->status != CAO_ERROR_NO_CONTEXT) {
        delete_targets(ctx);
        ctx->normals_tex = 0;
        if (ctx->noise_tex)
            glDeleteTextures(1, &ctx->noise_tex);
        if (ctx->quadric_tex)
            glDeleteTextures(1, &ctx->quadric_tex);
        if (ctx->border_sampler)
            glDeleteSamplers(1, &ctx->border_sampler);
        for (int i = 0; i < ctx->program_count; i++)
            glDeleteProgram(ctx->programs[i]);
        if (ctx->vao)
            glDeleteVertexArrays(1, &ctx->vao);
    }
    free(ctx);
}

uint32_t cao_output_texture(const cao_context *ctx)
{
    return ctx ? ctx->output_tex : 0;
}

uint32_t cao_reconstructed_normals(const cao_context *ctx)
{
    return ctx ? ctx->normals_tex : 0;
}

const char *cao_last_error(const cao_context *ctx)
{
    if (!ctx)
        return "no context";
    return ctx->error;
}

cao_result cao_get_resources(const cao_context *ctx, cao_resources *out)
{
    if (!out)
        return CAO_ERROR_INVALID_ARGUMENT;
    memset(out, 0, sizeof *out);
    if (!ctx)
        return CAO_ERROR_INVALID_ARGUMENT;
    out->programs = ctx->program_count;
    for (int i = 0; i < ctx->program_count; i++)
        out->program_names[i] = ctx->program_names[i];
    /* The hardware-depth prefilter runs before the method's passes. */
    if (ctx->linearize_program)
        out->pass_names[out->passes++] = "linearize";
    for (int i = 0; i < ctx->pass_count; i++)
        out->pass_names[out->passes++] = ctx->passes[i].name;
    out->texture_bytes = ctx->texture_bytes;
    out->noise_textures = ctx->noise_tex != 0;
    out->blur_targets = (ctx->temp_tex[0] != 0) + (ctx->temp_tex[1] != 0);
    return ctx->status;
}
