/* cao_gl_state.c - the GL state cao_render takes from the caller and gives
 * back (curvao.h, GL STATE): what it puts back as it found it, what it sets
 * for its own passes, and the texture units it leaves unbound. */
#include "cao_internal.h"

/* Switches that would make a pass write nothing or something else, and
   that a renderer may leave on: a stencil test against its depth-stencil
   buffer (attached for the depth test), rasterizer discard (which stops
   the passes' clears too), a logic op (applied to the tile masks' R8
   targets), a polygon offset (moves the passes' depth, which is tested
   against the caller's buffer) and clip distances the library's vertex
   shaders do not write. Each is off for the passes and put back after;
   a colour mask off on draw buffer 0 is handled beside them. */
static const GLenum k_raster_switches[] = {
    GL_STENCIL_TEST,        GL_RASTERIZER_DISCARD, GL_COLOR_LOGIC_OP,
    GL_POLYGON_OFFSET_FILL, GL_CLIP_DISTANCE0,     GL_CLIP_DISTANCE1,
    GL_CLIP_DISTANCE2,      GL_CLIP_DISTANCE3,     GL_CLIP_DISTANCE4,
    GL_CLIP_DISTANCE5,      GL_CLIP_DISTANCE6,     GL_CLIP_DISTANCE7,
};
#define K_RASTER_SWITCH_COUNT                                                  \
    (sizeof k_raster_switches / sizeof *k_raster_switches)
_Static_assert(K_RASTER_SWITCH_COUNT <= 32, "one bit a switch in an unsigned");

/* Turns the switches off, and sets the clip control (a GL_UPPER_LEFT origin
   would flip the tiled passes' quads, tiles.vert), polygon mode and colour
   mask the passes assume, keeping the caller's in s. */
static void take_raster_state(cao__gl_state *s)
{
    s->switches_on = 0;
    for (unsigned i = 0; i < K_RASTER_SWITCH_COUNT; i++)
        if (glIsEnabled(k_raster_switches[i])) {
            s->switches_on |= 1u << i;
            glDisable(k_raster_switches[i]);
        }
    glGetIntegerv(GL_CLIP_ORIGIN, &s->clip_origin);
    glGetIntegerv(GL_CLIP_DEPTH_MODE, &s->clip_depth_mode);
    glClipControl(GL_LOWER_LEFT, GL_NEGATIVE_ONE_TO_ONE);
    /* core profiles keep one mode for both faces; room for two anyway */
    GLint mode[2] = {GL_FILL, GL_FILL};
    glGetIntegerv(GL_POLYGON_MODE, mode);
    s->polygon_mode = mode[0];
    glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
    glGetBooleani_v(GL_COLOR_WRITEMASK, 0, s->color_mask);
    glColorMaski(0, GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
}

static void give_back_raster_state(const cao__gl_state *s)
{
    for (unsigned i = 0; i < K_RASTER_SWITCH_COUNT; i++)
        if (s->switches_on & (1u << i))
            glEnable(k_raster_switches[i]);
    glClipControl((GLenum)s->clip_origin, (GLenum)s->clip_depth_mode);
    glPolygonMode(GL_FRONT_AND_BACK, (GLenum)s->polygon_mode);
    glColorMaski(0, s->color_mask[0], s->color_mask[1], s->color_mask[2],
                 s->color_mask[3]);
}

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
    take_raster_state(&s);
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
    give_back_raster_state(s);
}

/* Pixel-pack state read by glGetTextureImage: a pack buffer bound would
   take the read into it (and leave the caller's memory unwritten), and a
   row length or skip would lay the texels out otherwise. */
static const GLenum k_pack_params[] = {
    GL_PACK_ALIGNMENT,   GL_PACK_ROW_LENGTH,   GL_PACK_SKIP_ROWS,
    GL_PACK_SKIP_PIXELS, GL_PACK_IMAGE_HEIGHT, GL_PACK_SKIP_IMAGES,
    GL_PACK_SWAP_BYTES,  GL_PACK_LSB_FIRST,
};
#define K_PACK_PARAM_COUNT (sizeof k_pack_params / sizeof *k_pack_params)
_Static_assert(K_PACK_PARAM_COUNT ==
                   sizeof((cao__pack_state *)0)->params / sizeof(GLint),
               "cao__pack_state keeps one value per pack parameter");

cao__pack_state cao__pack_state_take(void)
{
    cao__pack_state s;
    glGetIntegerv(GL_PIXEL_PACK_BUFFER_BINDING, &s.buffer);
    glBindBuffer(GL_PIXEL_PACK_BUFFER, 0);
    for (unsigned i = 0; i < K_PACK_PARAM_COUNT; i++) {
        glGetIntegerv(k_pack_params[i], &s.params[i]);
        /* tightly packed rows of whole texels, from the image's corner */
        glPixelStorei(k_pack_params[i], i == 0 ? 1 : 0);
    }
    return s;
}

void cao__pack_state_give_back(const cao__pack_state *s)
{
    for (unsigned i = 0; i < K_PACK_PARAM_COUNT; i++)
        glPixelStorei(k_pack_params[i], s->params[i]);
    glBindBuffer(GL_PIXEL_PACK_BUFFER, (GLuint)s->buffer);
}
