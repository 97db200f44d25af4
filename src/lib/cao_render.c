/* cao_render.c - the pass runner: checks the caller's frame, takes the GL
 * state (cao_gl_state.c), runs the context's passes in order (each into
 * its target, through a small cache of framebuffers) and gives the state
 * back (curvao.h, GL STATE). */
#include "cao_internal.h"

#include <stdio.h>
#include <string.h>

static GLuint source_texture(const cao_context *ctx, const cao_frame *f,
                             const cao__pass *pass, cao__source src)
{
    const cao__tile_grid *g = &ctx->grids[pass->grid];
    switch (src) {
    case CAO__SRC_CURVATURE: return f->curvature_texture;
    case CAO__SRC_NOISE: return ctx->noise_tex;
    case CAO__SRC_TEMP0: return ctx->temp_tex[0];
    case CAO__SRC_TEMP1: return ctx->temp_tex[1];
    case CAO__SRC_QUADRIC: return ctx->quadric_tex;
    case CAO__SRC_HALF_AO: return ctx->half_ao_tex;
    case CAO__SRC_HALF_DEPTH: return ctx->half_depth_tex;
    case CAO__SRC_TILE_CLASSES: return g->classes_tex;
    case CAO__SRC_TILE_MASK: return g->mask_tex;
    case CAO__SRC_DEPTH_MIP: return ctx->depth_mip_tex;
    default: return 0;
    }
}

static GLuint target_texture(const cao_context *ctx, const cao_frame *f,
                             const cao__pass *pass)
{
    const cao__target dst = pass->target;
    const cao__tile_grid *g = &ctx->grids[pass->grid];
    if (dst == CAO__DST_TEMP0)
        return ctx->temp_tex[0];
    if (dst == CAO__DST_TEMP1)
        return ctx->temp_tex[1];
    if (dst == CAO__DST_NORMALS)
        return ctx->normals_tex;
    if (dst == CAO__DST_HALF_DEPTH)
        return ctx->half_depth_tex;
    if (dst == CAO__DST_HALF_NORMAL)
        return ctx->half_normal_tex;
    if (dst == CAO__DST_HALF_AO)
        return ctx->half_ao_tex;
    if (dst == CAO__DST_TILE_CLASSES)
        return g->classes_tex;
    if (dst == CAO__DST_TILE_MASK)
        return g->mask_tex;
    if (dst == CAO__DST_TILE_RUNS)
        return g->runs_tex;
    return f->output_texture ? f->output_texture : ctx->output_tex;
}

/* The output and the normals are full size; the rest are the method's
   scratch at its working size (cao_halfres.c). */
static bool target_is_full_size(const cao_context *ctx, cao__target dst)
{
    return dst == CAO__DST_OUTPUT || dst == CAO__DST_NORMALS ||
           (ctx->work_w == ctx->desc.width && ctx->work_h == ctx->desc.height);
}

/* Units 0 and 1: the depth and normals a pass reads (the caller's, the
   reconstructed normals, or the half-size pair). */
static void bind_geometry(const cao_context *ctx, const cao_frame *f,
                          const cao__pass *pass, GLuint linear_depth)
{
    if (pass->half_inputs) {
        glBindTextureUnit(0, ctx->half_depth_tex);
        glBindTextureUnit(1, ctx->half_normal_tex);
        return;
    }
    glBindTextureUnit(0, linear_depth);
    glBindTextureUnit(1,
                      f->normal_texture ? f->normal_texture : ctx->normals_tex);
}

/* The tile-resolution targets of a tile grid (cao_crease_mask.c): drawn
   with no depth test. */
static bool target_is_tiles(cao__target dst)
{
    return dst == CAO__DST_TILE_CLASSES || dst == CAO__DST_TILE_MASK ||
           dst == CAO__DST_TILE_RUNS;
}

/* The depth buffer a pass is drawn with, and the depth state for it. The
   fullscreen triangle lies on the far plane (fullscreen.vert): GL_GREATER
   passes exactly the pixels whose stored depth is nearer, i.e. geometry.
   Full-size passes test against the caller's z-buffer, if any: reverse-Z
   (far at window depth 0) moves the triangle to 0 by the depth range and
   GL_LESS does the same. Half-size passes test against the library's
   half-size one, which the downsample writes (GL_ALWAYS, 0 on geometry, 1 on
   background, standard depth range). */
static GLuint depth_test_for(const cao_context *ctx, const cao__pass *pass,
                             bool full, GLuint zbuffer, bool reverse)
{
    GLuint z = target_is_tiles(pass->target) ? 0
               : full                        ? zbuffer
                                             : ctx->half_zbuffer;
    bool writes = pass->target == CAO__DST_HALF_DEPTH;
    if (!z) {
        glDisable(GL_DEPTH_TEST);
        return 0;
    }
    bool rev = full && reverse;
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(writes ? GL_ALWAYS : (rev ? GL_LESS : GL_GREATER));
    glDepthRangef(0.0f, rev ? 0.0f : 1.0f);
    glDepthMask(writes ? GL_TRUE : GL_FALSE);
    return z;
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

/* ---- Frame validation ----------------------------------------------------
 * Each caller texture is checked for what its role needs: a GL_TEXTURE_2D
 * (no array, cube map, rectangle or multisample texture), an internal format
 * the passes read correctly, and the context's size. A texture that passed
 * is remembered by (name, role) in ctx->checked, so steady-state frames make
 * no GL query; a name not seen before (or any after cao_resize) is checked
 * anew. Aliasing (an input that is also the output) is checked every frame,
 * by name only. */
typedef enum tex_role {
    ROLE_DEPTH = 1, /* linear depth (CAO_DEPTH_LINEAR) */
    ROLE_HW_DEPTH,  /* a depth buffer (CAO_DEPTH_HARDWARE) */
    ROLE_NORMAL,
    ROLE_CURVATURE,
    ROLE_ZBUFFER,
    ROLE_OUTPUT,
} tex_role;

typedef struct role_def {
    const char *field;    /* "depth_texture" */
    const char *expected; /* for messages */
    GLenum formats[6];    /* accepted internal formats, 0-terminated */
} role_def;

static const role_def k_roles[] = {
    [ROLE_DEPTH] = {"depth_texture",
                    "GL_R32F or GL_R16F (linear depth, frame.depth_kind "
                    "CAO_DEPTH_LINEAR)",
                    {GL_R32F, GL_R16F}},
    [ROLE_HW_DEPTH] = {"depth_texture",
                       "a GL_DEPTH_COMPONENT* or GL_DEPTH*_STENCIL8 format "
                       "(a depth buffer, frame.depth_kind CAO_DEPTH_HARDWARE)",
                       {GL_DEPTH_COMPONENT16, GL_DEPTH_COMPONENT24,
                        GL_DEPTH_COMPONENT32, GL_DEPTH_COMPONENT32F,
                        GL_DEPTH24_STENCIL8, GL_DEPTH32F_STENCIL8}},
    [ROLE_NORMAL] = {"normal_texture",
                     "GL_RGB16F, GL_RGB32F, GL_RGBA16F or GL_RGBA32F",
                     {GL_RGB16F, GL_RGB32F, GL_RGBA16F, GL_RGBA32F}},
    [ROLE_CURVATURE] = {"curvature_texture",
                        "GL_RG32F or GL_RG16F",
                        {GL_RG32F, GL_RG16F}},
    [ROLE_ZBUFFER] = {"zbuffer_texture",
                      "a GL_DEPTH_COMPONENT* or GL_DEPTH*_STENCIL8 format",
                      {GL_DEPTH_COMPONENT16, GL_DEPTH_COMPONENT24,
                       GL_DEPTH_COMPONENT32, GL_DEPTH_COMPONENT32F,
                       GL_DEPTH24_STENCIL8, GL_DEPTH32F_STENCIL8}},
    [ROLE_OUTPUT] = {"output_texture",
                     "GL_R16F or GL_R32F",
                     {GL_R16F, GL_R32F}},
};

/* A few names for messages; others are printed in hex. */
static const char *enum_name(GLenum e)
{
    switch (e) {
    case GL_TEXTURE_1D: return "GL_TEXTURE_1D";
    case GL_TEXTURE_2D: return "GL_TEXTURE_2D";
    case GL_TEXTURE_3D: return "GL_TEXTURE_3D";
    case GL_TEXTURE_1D_ARRAY: return "GL_TEXTURE_1D_ARRAY";
    case GL_TEXTURE_2D_ARRAY: return "GL_TEXTURE_2D_ARRAY";
    case GL_TEXTURE_RECTANGLE: return "GL_TEXTURE_RECTANGLE";
    case GL_TEXTURE_CUBE_MAP: return "GL_TEXTURE_CUBE_MAP";
    case GL_TEXTURE_CUBE_MAP_ARRAY: return "GL_TEXTURE_CUBE_MAP_ARRAY";
    case GL_TEXTURE_BUFFER: return "GL_TEXTURE_BUFFER";
    case GL_TEXTURE_2D_MULTISAMPLE: return "GL_TEXTURE_2D_MULTISAMPLE";
    case GL_TEXTURE_2D_MULTISAMPLE_ARRAY:
        return "GL_TEXTURE_2D_MULTISAMPLE_ARRAY";
    case GL_R8: return "GL_R8";
    case GL_RGBA8: return "GL_RGBA8";
    case GL_RGB8: return "GL_RGB8";
    case GL_RG8: return "GL_RG8";
    case GL_R16F: return "GL_R16F";
    case GL_R32F: return "GL_R32F";
    case GL_RG16F: return "GL_RG16F";
    case GL_RG32F: return "GL_RG32F";
    case GL_RGB16F: return "GL_RGB16F";
    case GL_RGB32F: return "GL_RGB32F";
    case GL_RGBA16F: return "GL_RGBA16F";
    case GL_RGBA32F: return "GL_RGBA32F";
    case GL_R32UI: return "GL_R32UI";
    case GL_R32I: return "GL_R32I";
    case GL_R11F_G11F_B10F: return "GL_R11F_G11F_B10F";
    case GL_RGB10_A2: return "GL_RGB10_A2";
    case GL_DEPTH_COMPONENT16: return "GL_DEPTH_COMPONENT16";
    case GL_DEPTH_COMPONENT24: return "GL_DEPTH_COMPONENT24";
    case GL_DEPTH_COMPONENT32: return "GL_DEPTH_COMPONENT32";
    case GL_DEPTH_COMPONENT32F: return "GL_DEPTH_COMPONENT32F";
    case GL_DEPTH24_STENCIL8: return "GL_DEPTH24_STENCIL8";
    case GL_DEPTH32F_STENCIL8: return "GL_DEPTH32F_STENCIL8";
    default: return NULL;
    }
}

static const char *describe(GLenum e, char *buf, size_t n)
{
    const char *name = enum_name(e);
    if (name)
        return name;
    snprintf(buf, n, "0x%04x", (unsigned)e);
    return buf;
}

static bool was_checked(const cao_context *ctx, GLuint tex, tex_role role)
{
    for (int i = 0; i < CAO__MAX_CHECKED; i++)
        if (ctx->checked[i].name == tex && ctx->checked[i].role == (int)role)
            return true;
    return false;
}

static void remember_checked(cao_context *ctx, GLuint tex, tex_role role)
{
    ctx->checked[ctx->checked_next] = (struct cao__checked_tex){tex, role};
    ctx->checked_next = (ctx->checked_next + 1) % CAO__MAX_CHECKED;
}

void cao__forget_checked(cao_context *ctx)
{
    memset(ctx->checked, 0, sizeof ctx->checked);
    ctx->checked_next = 0;
}

/* A caller texture for role: required or 0, a texture, 2-D, the role's
 * format, the context's size. */
static cao_result check_texture(cao_context *ctx, GLuint tex, tex_role role,
                                bool required)
{
    const role_def *r = &k_roles[role];
    if (!tex)
        return required ? cao__refuse(ctx, "frame.%s is required", r->field)
                        : CAO_OK;
    if (was_checked(ctx, tex, role))
        return CAO_OK;
    if (!glIsTexture(tex))
        return cao__refuse(ctx, "frame.%s: %u is not a texture", r->field, tex);
    char buf[16];
    GLint target = 0;
    glGetTextureParameteriv(tex, GL_TEXTURE_TARGET, &target);
    if (target != GL_TEXTURE_2D)
        return cao__refuse(ctx,
                           "frame.%s: expected a GL_TEXTURE_2D (no array, "
                           "cube map, rectangle or multisample texture), got "
                           "%s",
                           r->field, describe((GLenum)target, buf, sizeof buf));
    GLint format = 0;
    glGetTextureLevelParameteriv(tex, 0, GL_TEXTURE_INTERNAL_FORMAT, &format);
    bool known = false;
    for (int i = 0; i < 6 && r->formats[i]; i++)
        known = known || (GLint)r->formats[i] == format;
    if (!known)
        return cao__refuse(ctx, "frame.%s: expected %s, got %s", r->field,
                           r->expected,
                           describe((GLenum)format, buf, sizeof buf));
    GLint w = 0, h = 0;
    glGetTextureLevelParameteriv(tex, 0, GL_TEXTURE_WIDTH, &w);
    glGetTextureLevelParameteriv(tex, 0, GL_TEXTURE_HEIGHT, &h);
    if (w != ctx->desc.width || h != ctx->desc.height)
        return cao__refuse(ctx, "frame.%s is %dx%d, the context %dx%d",
                           r->field, w, h, ctx->desc.width, ctx->desc.height);
    remember_checked(ctx, tex, role);
    return CAO_OK;
}

/* An input that the passes also write: a feedback loop (undefined reads). */
static cao_result check_not_written(cao_context *ctx, const cao_frame *f,
                                    GLuint tex, const char *field)
{
    if (!tex)
        return CAO_OK;
    GLuint out = f->output_texture ? f->output_texture : ctx->output_tex;
    if (tex == out)
        return cao__refuse(ctx,
                           "frame.%s: texture %u is also the output%s (a "
                           "feedback loop): expected a texture the passes do "
                           "not write",
                           field, tex,
                           f->output_texture ? " (frame.output_texture)"
                                             : " (cao_output_texture)");
    if (tex == ctx->temp_tex[0] || tex == ctx->temp_tex[1])
        return cao__refuse(ctx,
                           "frame.%s: texture %u is the library's scratch "
                           "target (a feedback loop)",
                           field, tex);
    return CAO_OK;
}

static cao_result validate_frame(cao_context *ctx, const cao_frame *f)
{
    if (!f)
        return cao__refuse(ctx, "frame is NULL");
    if (check_not_written(ctx, f, f->depth_texture, "depth_texture") ||
        check_not_written(ctx, f, f->normal_texture, "normal_texture") ||
        check_not_written(ctx, f, f->curvature_texture, "curvature_texture") ||
        check_not_written(ctx, f, f->zbuffer_texture, "zbuffer_texture"))
        return CAO_ERROR_INVALID_ARGUMENT;
    if (f->output_texture && (f->output_texture == ctx->temp_tex[0] ||
                              f->output_texture == ctx->temp_tex[1]))
        return cao__refuse(ctx,
                           "frame.output_texture: texture %u is the "
                           "library's scratch target (a feedback loop)",
                           f->output_texture);
    if (f->depth_kind != CAO_DEPTH_LINEAR &&
        f->depth_kind != CAO_DEPTH_HARDWARE)
        return cao__check_projection(ctx, f); /* refuses, naming the field */
    bool curv = ctx->desc.source == CAO_SOURCE_TEXTURE;
    tex_role depth_role =
        f->depth_kind == CAO_DEPTH_HARDWARE ? ROLE_HW_DEPTH : ROLE_DEPTH;
    /* normal_texture 0: reconstructed from depth (cao_normals.c) */
    if (check_texture(ctx, f->depth_texture, depth_role, true) ||
        check_texture(ctx, f->normal_texture, ROLE_NORMAL, false) ||
        check_texture(ctx, f->curvature_texture, ROLE_CURVATURE, curv) ||
        check_texture(ctx, f->zbuffer_texture, ROLE_ZBUFFER, false) ||
        check_texture(ctx, f->output_texture, ROLE_OUTPUT, false))
        return CAO_ERROR_INVALID_ARGUMENT;
    return cao__check_projection(ctx, f);
}

static cao_result run_passes(cao_context *ctx, const cao_frame *frame,
                             int first, int count);

/* Checks the frame; the first valid depth-only frame adds the normals pass
   (pass 0) before any range is read, so that it runs in this frame too. */
static cao_result prepare(cao_context *ctx, const cao_frame *frame)
{
    if (!ctx)
        return CAO_ERROR_INVALID_ARGUMENT;
    if (ctx->status != CAO_OK)
        return ctx->status;
    if (validate_frame(ctx, frame) != CAO_OK)
        return CAO_ERROR_INVALID_ARGUMENT;
    if (!frame->normal_texture && !ctx->normals_tex)
        return cao__normals_ensure(ctx);
    return CAO_OK;
}

cao_result cao_render(cao_context *ctx, const cao_frame *frame)
{
    cao_result r = prepare(ctx, frame);
    return r != CAO_OK ? r : run_passes(ctx, frame, 0, ctx->pass_count);
}

cao_result cao_render_passes(cao_context *ctx, const cao_frame *frame,
                             int first, int count)
{
    cao_result r = prepare(ctx, frame);
    return r != CAO_OK ? r : run_passes(ctx, frame, first, count);
}

/* Whether the tiled passes of a runs pass's grid are depth-tested, so that
   it may leave out the tiles with no geometry (cao__grid_runs_frame): by
   the caller's z-buffer where they draw the full size, by the library's
   half-size one where they draw the working size at half size. */
static bool tiles_depth_tested(const cao_context *ctx, const cao__pass *pass,
                               GLuint zbuffer)
{
    return (ctx->grids[pass->grid].full_size ? zbuffer : ctx->half_zbuffer) !=
           0;
}

/* What the pixels that a depth-tested pass rejects keep: background's
   normal (downsample_normal.frag) or background's AO, 1. */
static void clear_rejected(GLuint fbo, cao__target target)
{
    static const float facing[4] = {0, 0, 1, 0};
    static const float open[4] = {1, 1, 1, 1};
    glClearNamedFramebufferfv(fbo, GL_COLOR, 0,
                              target == CAO__DST_HALF_NORMAL ? facing : open);
}

/* One full-screen triangle, or one quad per tile (tiles.vert, which
   collapses the tiles the pass does not run on). */
static void draw_pass(const cao_context *ctx, const cao__pass *pass)
{
    const cao__tile_grid *g = &ctx->grids[pass->grid];
    if (pass->tiles != CAO__TILES_NONE)
        glDrawArrays(GL_TRIANGLES, 0, 6 * g->w * g->h);
    else
        glDrawArrays(GL_TRIANGLES, 0, 3);
}

static cao_result run_passes(cao_context *ctx, const cao_frame *frame,
                             int first, int count)
{
    /* count > pass_count - first, not first + count > pass_count: the
       sum can overflow (first = INT_MAX). */
    if (first < 0 || count < 0 || first > ctx->pass_count ||
        count > ctx->pass_count - first)
        return cao__refuse(ctx,
                           "passes: first %d, count %d: expected a range "
                           "within [0, %d)",
                           first, count, ctx->pass_count);
    cao__gl_state saved = cao__gl_state_take();
    glBindVertexArray(ctx->vao);
    glViewport(0, 0, ctx->desc.width, ctx->desc.height);
    /* Hardware depth: the prefilter runs with a range that starts at the
       first pass, so a pass-by-pass profile counts it in pass 0; every
       later pass (the normals from depth, the half-size downsample, the
       method's own) reads the linear depth it wrote. */
    const GLuint depth = cao__linear_depth(ctx, frame, first == 0 && count > 0);
    if (!depth) {
        cao__gl_state_give_back(&saved);
        return ctx->status != CAO_OK ? ctx->status : CAO_ERROR_INVALID_ARGUMENT;
    }
    const GLuint zbuffer = frame->zbuffer_texture;
    /* Reverse-Z: the caller's z-buffer is far at window depth 0. */
    const bool reverse =
        zbuffer &&
        cao__far_window_depth(frame->proj, frame->depth_zero_to_one) == 0;
    /* What view-position reconstruction needs (common.glsl). */
    float proj[4], proj2[4];
    cao__proj_uniforms(frame->proj, proj, proj2);
    cao_result result = CAO_OK;
    for (int i = first; i < first + count && result == CAO_OK; i++) {
        const cao__pass *pass = &ctx->passes[i];
        if (pass->skip_with_normals && frame->normal_texture)
            continue;
        if (pass->target == CAO__DST_DEPTH_MIP) {
            /* From the depth the method's passes read: the half-size one
               at resolution_scale 0.5, else the (linearised) full one. */
            cao__depth_mip_run(ctx, pass,
                               pass->half_inputs ? ctx->half_depth_tex : depth);
            continue;
        }
        if (pass->target == CAO__DST_FOOTPRINT) {
            bind_geometry(ctx, frame, pass, depth);
            cao__footprint_run(ctx, pass);
            continue;
        }
        bool full = target_is_full_size(ctx, pass->target);
        GLuint z = depth_test_for(ctx, pass, full, zbuffer, reverse);
        GLuint fbo =
            cao__framebuffer_for(ctx, target_texture(ctx, frame, pass), z);
        if (!fbo) {
            result = CAO_ERROR_INVALID_ARGUMENT;
            break;
        }
        if (target_is_tiles(pass->target))
            glViewport(0, 0,
                       pass->target == CAO__DST_TILE_CLASSES
                           ? ctx->grids[pass->grid].classes_w
                           : ctx->grids[pass->grid].w,
                       ctx->grids[pass->grid].h);
        else if (full)
            glViewport(0, 0, ctx->desc.width, ctx->desc.height);
        else
            glViewport(0, 0, ctx->work_w, ctx->work_h);
        bind_geometry(ctx, frame, pass, depth);
        if (z && pass->target != CAO__DST_HALF_DEPTH && !pass->keeps_target)
            clear_rejected(fbo, pass->target);
        /* the program for a depth-tested frame, if the pass has one */
        glUseProgram(z && pass->depth_tested_program
                         ? pass->depth_tested_program
                         : pass->program);
        if (pass->proj_location >= 0)
            glProgramUniform4fv(pass->program, pass->proj_location, 1, proj);
        if (pass->proj2_location >= 0)
            glProgramUniform4fv(pass->program, pass->proj2_location, 1, proj2);
        cao__frame_noise_upload(ctx, pass, frame->frame_index);
        if (pass->target == CAO__DST_TILE_RUNS)
            cao__grid_runs_frame(ctx, pass->grid,
                                 tiles_depth_tested(ctx, pass, zbuffer));
        glBindTextureUnit(2, source_texture(ctx, frame, pass, pass->unit2));
        glBindTextureUnit(3, source_texture(ctx, frame, pass, pass->unit3));
        if (pass->tiles != CAO__TILES_NONE)
            glBindTextureUnit(CAO__TILE_MASK_UNIT,
                              ctx->grids[pass->grid].runs_tex);
        if (ctx->footprint_tex)
            glBindTextureUnit(CAO__FOOTPRINT_UNIT, ctx->footprint_tex);
        glBindFramebuffer(GL_DRAW_FRAMEBUFFER, fbo);
        if (pass->depth_border)
            glBindSampler(0, ctx->border_sampler);
        draw_pass(ctx, pass);
        if (pass->depth_border)
            glBindSampler(0, 0);
    }
    cao__gl_state_give_back(&saved);
    return result;
}
