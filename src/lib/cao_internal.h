/* cao_internal.h - what the AO library's files share: the context, the pass
 * list, and the per-method set-up functions. Not installed.
 *
 * A method is a short list of full-screen passes. Each pass names its
 * program, the textures it reads on units 2 and 3 (units 0 and 1 are always
 * the caller's depth and normals) and the target it writes. cao_render runs
 * the list in order; set-up functions build it at cao_create, so a run
 * compiles and allocates only what its method uses.
 */
#ifndef CURVAO_INTERNAL_H
#define CURVAO_INTERNAL_H

#include "curvao.h"
#include "cao_constants.h"
#include "glh.h"

#include <stdbool.h>

/* The library's embedded shaders (shaders/ao, generated). */
const char *cao__shader_find(const char *name);

/* 12 passes at most: normals + the downsample's two (depth, normals) +
   depth MIP + AO + three denoise passes + the upsample's four (its classify
   and runs, its two tiled passes) for gtao, normals + the downsample's two
   + the three mask passes + two AO passes + the upsample's four for curv. The
   hardware-depth prefilter is run outside the list, and cao_resources lists it
   first. */
#define CAO__MAX_PASSES (CAO_MAX_PASSES - 1)
#define CAO__MAX_PROGRAMS CAO_MAX_PROGRAMS
/* Framebuffers kept (cao__framebuffer_for): curv at half size with
   hardware depth and no normals uses 10 plus one per caller output (the
   prefilter, the normals, the downsample's two, three crease-mask targets,
   the half-size AO, two upsample-grid targets), so a benchmark alternating
   two outputs needs 12; a few more for a caller with more outputs. */
#define CAO__MAX_FBOS 16
#define CAO__MAX_CHECKED 8
/* knob defaults a method may set (cao__method_def.defaults) */
#define CAO__MAX_METHOD_DEFAULTS 3

typedef enum cao__source {
    CAO__SRC_NONE = 0,
    CAO__SRC_CURVATURE,  /* frame->curvature_texture */
    CAO__SRC_NOISE,      /* ctx->noise_tex */
    CAO__SRC_TEMP0,      /* ctx->temp_tex[0] */
    CAO__SRC_TEMP1,      /* ctx->temp_tex[1] */
    CAO__SRC_QUADRIC,    /* ctx->quadric_tex: the two-curvature table */
    CAO__SRC_HALF_AO,    /* ctx->half_ao_tex: the AO at half size */
    CAO__SRC_HALF_DEPTH, /* ctx->half_depth_tex */
    /* the pass's tile grid's (cao__tile_grid): classes and mask */
    CAO__SRC_TILE_CLASSES,
    CAO__SRC_TILE_MASK,
    CAO__SRC_DEPTH_MIP, /* ctx->depth_mip_tex: the depth MIP chain */
} cao__source;

typedef enum cao__target {
    CAO__DST_OUTPUT = 0, /* the caller's output texture or the library's */
    CAO__DST_TEMP0,
    CAO__DST_TEMP1,
    CAO__DST_NORMALS, /* ctx->normals_tex (normals from depth) */
    /* ctx->half_depth_tex, and ctx->half_zbuffer written (GL_ALWAYS) */
    CAO__DST_HALF_DEPTH,
    /* ctx->half_normal_tex, depth-tested against ctx->half_zbuffer */
    CAO__DST_HALF_NORMAL,
    CAO__DST_HALF_AO, /* ctx->half_ao_tex */
    /* Targets at the resolution of the pass's tile grid (no depth test):
       curv's crease mask (cao_crease_mask.c), the upsample's
       (cao_halfres.c) */
    CAO__DST_TILE_CLASSES,
    CAO__DST_TILE_MASK,
    CAO__DST_TILE_RUNS,
    /* every level of ctx->depth_mip_tex: the pass is run level by level by
       cao__depth_mip_run, not as one draw */
    CAO__DST_DEPTH_MIP,
    /* ctx->footprint_tex, half the working size (cao__footprint_run) */
    CAO__DST_FOOTPRINT,
} cao__target;

/* The occlusion model a curvature method applies (the oracle and the
   shaders agree on it through the method table). */
typedef enum cao__model {
    CAO__MODEL_NONE = 0,
    CAO__MODEL_BALL,
    CAO__MODEL_CAP,
    CAO__MODEL_PAPER,
} cao__model;

/* The noise tile an SSAO method samples (cao_ssao.c). */
typedef enum cao__noise {
    CAO__NOISE_NONE = 0,
    CAO__NOISE_ROTATION_DIRECTIONS, /* rotations over 2 pi / directions */
    CAO__NOISE_ROTATION_SLICES,     /* rotations over pi / slices */
    CAO__NOISE_PLANES,              /* random unit vectors (crytek) */
} cao__noise;

typedef struct cao_context cao_context;

/* One row of the method table (cao_methods.c). */
typedef struct cao__method_def {
    cao_method_info info; /* public part (cao_method_info_of) */
    const char *shader;   /* its AO pass in shaders/ao/ */
    cao_result (*setup)(cao_context *ctx);
    cao__model model;
    cao__noise noise;
    bool blurs; /* a separable bilateral blur follows (blur_radius > 0) */
    /* its AO pass reads far samples from the depth MIP chain (unit 3;
       cao_depth_mip.c), which is then made */
    bool depth_mip;
    /* Knob defaults of this method that differ from the knob's own (up to
       CAO__MAX_METHOD_DEFAULTS; knob CAO_KNOB_COUNT_ ends a shorter list). */
    struct {
        cao_knob knob;
        double value;
    } defaults[CAO__MAX_METHOD_DEFAULTS];
    /* What desc.resolution_scale = 0 means for it: 1, or 0.5 where the
       half-size run is the better trade (curv, docs/DESIGN.md 13.3). */
    float resolution_scale;
} cao__method_def;

/* The row of m, or NULL when m is not a method. */
const cao__method_def *cao__method_def_of(cao_method m);
/* Checks a desc with its defaults filled in; false with a message. */
bool cao__check_desc(const cao_desc *d, char *why, size_t n);

/* Where a pass draws (cao_crease_mask.c, tiles.vert); the tile mask's runs
   are bound on their own unit, so that units 2 and 3 stay the pass's. */
#define CAO__TILE_MASK_UNIT 4u
/* The grids of tiles a context may draw passes on: curv's crease mask
   (CAO_CREASE_TILE_PX pixels of the working size) and the upsample's
   (CAO_UPSAMPLE_TILE_PX pixels of the full size). */
typedef enum cao__grid {
    CAO__GRID_CREASE = 0,
    CAO__GRID_UPSAMPLE,
    CAO__GRID_COUNT,
} cao__grid;
/* One grid: its size in tiles and pixels, the targets its mask passes
   write (a texel per tile; 0 where the grid is not made) and the runs
   pass's u_skip_empty, set per frame (cao__grid_runs_frame). */
typedef struct cao__tile_grid {
    int w, h;      /* tiles */
    int classes_w; /* texels per row of its classes: w, or 2 w where two
                      fragments classify each tile (the upsample's) */
    int tile_px;   /* pixels per tile side in the image its passes draw */
    /* that image is the full-size output, which the caller's z-buffer
       tests, not the working size (whose depth buffer at half size is the
       library's) */
    bool full_size;
    GLuint classes_tex, mask_tex, runs_tex;
    GLuint runs_program;
    GLint runs_skip_location;
} cao__tile_grid;
/* The footprint normals (cao_footprint.c): bound for every pass of a
   context that has them, on a unit no other pass uses. */
#define CAO__FOOTPRINT_UNIT 5u
typedef enum cao__tiles {
    CAO__TILES_NONE = 0, /* one full-screen triangle */
    CAO__TILES_MARKED,   /* the tiles the mask marks */
    CAO__TILES_UNMARKED, /* the others */
} cao__tiles;

typedef struct cao__pass {
    const char *name; /* for resource reports */
    cao_pass_kind kind;
    GLuint program;
    cao__source unit2, unit3;
    cao__target target;
    GLint proj_location;  /* u_proj, set every frame; -1 if unused */
    GLint proj2_location; /* u_proj2 (common.glsl), likewise */
    /* u_frame_noise (noise=frame only), set every frame from
       cao_frame.frame_index; -1 if the program has none */
    GLint frame_location;
    /* Units 0 and 1 hold the half-size depth and normals (and u_size is
       the half size) rather than the full-size ones: the method's own
       passes at resolution_scale 0.5 (cao_halfres.c). */
    bool half_inputs;
    bool skip_with_normals; /* the normals pass: not run when the frame
                               gives normals (cao_normals.c) */
    /* Drawn as one quad per tile (tiles.vert, instanced, the mask on unit
       4), on the marked or the unmarked tiles, not as one full-screen
       triangle. */
    cao__tiles tiles;
    /* The grid its tiles, its tile-resolution target and its
       CAO__SRC_TILE_* sources belong to. */
    cao__grid grid;
    /* Writes into what an earlier pass of the same target wrote (the other
       tiles) instead of clearing it first. */
    bool keeps_target;
    /* 0, or what runs instead of program when the pass is depth-tested:
       the same shader less its test for background, which the depth test
       has done (the upsample's bilinear tiles: llvmpipe runs both sides of
       a branch, a uniform one too). Only u_size is set on it. */
    GLuint depth_tested_program;
    /* Unit 0 read through ctx->border_sampler: texels past the image read
       0, background, so the pass's gathers need no test of their own
       (curv_horizon.glsl). */
    bool depth_border;
} cao__pass;

struct cao_context {
    const cao__method_def *def; /* the method's row of the table */
    cao_desc desc;              /* defaults filled in */
    bool t_h_follows_radius;    /* the caller's desc left t_h at 0 */
    cao_result status;          /* CAO_OK unless creation failed */
    char error[1024];

    GLuint vao;
    GLuint output_tex; /* the library's own output */
    GLuint noise_tex;
    GLuint quadric_tex; /* curv with shape=quadric only */
    /* Nearest, clamped to a border of 0: a pass with depth_border only */
    GLuint border_sampler;
    GLuint temp_tex[2]; /* at the working size (work_w x work_h) */
    /* The size the method's passes run at: width x height times
       desc.resolution_scale, rounded up (cao_halfres.c). */
    int work_w, work_h;
    GLuint normals_tex;     /* RGBA16F, after a depth-only frame */
    GLuint half_depth_tex;  /* R32F, resolution_scale 0.5 only */
    GLuint half_normal_tex; /* RGBA16F, 0.5 only */
    GLuint half_ao_tex;     /* R16F, 0.5 only */
    GLuint half_zbuffer;    /* DEPTH_COMPONENT32F: 0 on geometry, 1 on
                               background, for the half-size depth test */
    /* Framebuffers by (colour texture, depth texture): the output, the
       scratch targets and up to a few caller outputs, each with or without
       the caller's z-buffer. Rebuilt lazily; a benchmark alternating two
       outputs must not time FBO creation. */
    struct cao__fbo_entry {
        GLuint color, depth, fbo;
    } fbos[CAO__MAX_FBOS];
    int fbo_next;

    GLuint programs[CAO__MAX_PROGRAMS];
    const char *program_names[CAO__MAX_PROGRAMS];
    int program_count;
    cao__pass passes[CAO__MAX_PASSES];
    int pass_count;
    size_t texture_bytes; /* all textures the context owns */
    size_t noise_bytes;   /* the size-independent part of texture_bytes
                             (noise tile, quadric table) */
    /* Caller textures whose target, format and size cao_render has checked
       (name, role), so steady-state frames query nothing; emptied by
       cao_resize (cao_render.c). */
    struct cao__checked_tex {
        GLuint name;
        int role;
    } checked[CAO__MAX_CHECKED];
    int checked_next;

    /* Hardware depth (cao_prefilter.c): made at the first frame with
       CAO_DEPTH_HARDWARE, so a context fed linear depth has none. */
    GLuint linearize_program;
    GLuint linear_depth_tex; /* R32F, the size of the output */

    /* The tile grids: curv's crease mask (cao_crease_mask.c: per tile its
       class, RG16F, and whether the crease pass runs there, R8) and the
       upsample's (cao_halfres.c: per tile whether its half-size depth is
       one surface, R8, which is its mask too). */
    cao__tile_grid grids[CAO__GRID_COUNT];
    /* The depth MIP chain (cao_depth_mip.c): made at cao_create for a
       method whose row says depth_mip, at the working size. */
    GLuint depth_mip_program;
    GLuint depth_mip_tex; /* R32F, CAO_DEPTH_MIP_LEVELS levels */
    GLuint depth_mip_fbo[CAO_DEPTH_MIP_LEVELS]; /* one per level */
    int depth_mip_w, depth_mip_h; /* its level 0 (depth level 1) */
    /* curv's footprint normals (cao_footprint.c): made at cao_create with
       the crease term and filter=on, from the working size. */
    GLuint footprint_program;
    GLuint footprint_tex; /* RGBA16F (sum of normals, count) / 4 per block */
    GLuint footprint_fbo;
};

/* Records a creation error (first one wins: the context stays failed) and
 * returns its code. */
cao_result cao__fail(cao_context *ctx, cao_result code, const char *fmt, ...)
    __attribute__((format(printf, 3, 4)));
/* A refused call (bad frame, bad size): the message is kept for
 * cao_last_error, the context stays usable. */
cao_result cao__refuse(cao_context *ctx, const char *fmt, ...)
    __attribute__((format(printf, 2, 3)));

/* Compiles fullscreen.vert + frag_file with defines; the program is owned by
 * the context. Returns 0 after recording the error. */
GLuint cao__program(cao_context *ctx, const char *frag_file,
                    const char *defines);
/* The same with another vertex shader (tiles.vert). */
GLuint cao__program_vs(cao_context *ctx, const char *vert_file,
                       const char *frag_file, const char *defines);
/* Adds a pass; returns false when the list is full. */
bool cao__add_pass(cao_context *ctx, const char *name, cao_pass_kind kind,
                   GLuint program, cao__source unit2, cao__source unit3,
                   cao__target target);
/* Moves the pass just added to the front (a prefilter the others read). */
void cao__move_last_pass_first(cao_context *ctx);
/* A scratch R16F target at the working size (index 0 or 1). */
bool cao__temp_target(cao_context *ctx, int index);
/* A texture the context owns, counted in texture_bytes; 0 on failure. */
GLuint cao__owned_texture(cao_context *ctx, GLenum format, int w, int h);
/* Sets a pass's u_size: the size of the images on its units 0 and 1. */
void cao__set_pass_size(const cao_context *ctx, const cao__pass *pass);
/* Sets a float/int uniform by name if the program has it. */
void cao__uniform1f(GLuint program, const char *name, float v);
void cao__uniform1i(GLuint program, const char *name, int v);
void cao__uniform2f(GLuint program, const char *name, float x, float y);

/* Per-family set-up (cao_curv.c, cao_ssao.c), named by the method table:
 * compile programs, allocate textures, add passes. Return CAO_OK or a
 * recorded error. */
cao_result cao__setup_curvature(cao_context *ctx);
cao_result cao__setup_ssao(cao_context *ctx);
cao_result cao__setup_floor(cao_context *ctx);

/* Per-frame noise (cao_frame_noise.c): the angle range the method's noise
 * tile spreads its rotations over (2 pi / directions, pi / slices; 0 for
 * other tiles), and the frame's offset uploaded to a pass that reads it. */
double cao__noise_angle_range(const cao_context *ctx);
void cao__frame_noise_upload(const cao_context *ctx, const cao__pass *pass,
                             uint32_t frame_index);

/* curv's crease and contact pass on the tiles that need it
 * (cao_crease_mask.c, docs/DESIGN.md 10.1): the tile targets, the classify
 * and dilate passes and the tiled, multiplying crease pass, with the
 * curvature family's defines; and the tile targets again after a resize. */
cao_result cao__crease_mask_setup(cao_context *ctx, const char *defines);
void cao__crease_resize(cao_context *ctx);

/* Tile grids (cao_crease_mask.c): a program drawn on a grid's marked or
 * unmarked tiles (tiles.vert); a grid's runs pass (crease_runs.frag with
 * defines) added to the list; its u_skip_empty for this frame; its
 * targets made at the grid's size, and deleted. */
GLuint cao__tiled_program(cao_context *ctx, const char *frag_file,
                          const char *defines, cao__grid grid,
                          cao__tiles tiles);
bool cao__add_runs_pass(cao_context *ctx, cao__grid grid, const char *defines,
                        cao__source classes, cao__source mask);
/* cao__add_pass for a pass of the grid (its tile targets and sources are
   the grid's), full screen (CAO__TILES_NONE) or on the marked or unmarked
   tiles, the marked second onto what the unmarked wrote. False, adding
   nothing, where program is 0. */
bool cao__add_grid_pass(cao_context *ctx, const char *name, cao_pass_kind kind,
                        GLuint program, cao__source unit2, cao__source unit3,
                        cao__target target, cao__grid grid, cao__tiles tiles);
void cao__grid_runs_frame(const cao_context *ctx, cao__grid grid,
                          bool depth_tested);
bool cao__grid_make(cao_context *ctx, cao__grid grid, GLenum classes_format,
                    bool own_mask, int classes_per_tile);
void cao__grid_delete(cao_context *ctx, cao__grid grid);

/* Normals from depth (cao_normals.c): the pass, program and target are
 * made by the first frame without normals; cao__normals_resize remakes
 * the target at a new size. */
cao_result cao__normals_ensure(cao_context *ctx);
void cao__normals_resize(cao_context *ctx);

/* cao_gl_state.c: the caller's GL state cao_render changes (curvao.h, GL
   STATE). take saves it and sets the passes' own (no blending, scissor,
   culling or sampler objects on units 0-5); give_back leaves units 0-5
   unbound and puts the rest back. */
typedef struct cao__gl_state {
    GLint fbo, viewport[4], program, vao, active_texture, depth_func;
    GLint blend[4]; /* src rgb, dst rgb, src alpha, dst alpha */
    GLint clip_origin, clip_depth_mode, polygon_mode;
    GLboolean depth_test, depth_mask, color_mask[4];
    /* the switches cao_render turns off for its passes and back on after:
       cao__SWITCHES in cao_gl_state.c, one bit each */
    unsigned switches_on;
    GLfloat depth_range[2];
} cao__gl_state;
cao__gl_state cao__gl_state_take(void);
void cao__gl_state_give_back(const cao__gl_state *s);
/* The pixel-pack state around a read of the library's textures into
   client memory (cao_tile_share): no pack buffer, rows tightly packed. */
typedef struct cao__pack_state {
    GLint buffer, params[8];
} cao__pack_state;
cao__pack_state cao__pack_state_take(void);
void cao__pack_state_give_back(const cao__pack_state *s);

/* Half resolution (cao_halfres.c): the working size from the desc, and
 * after the method's set-up the downsample, the redirection of the
 * method's passes to half size and the upsample. */
void cao__halfres_work_size(cao_context *ctx);
cao_result cao__halfres_setup(cao_context *ctx);
void cao__halfres_resize(cao_context *ctx);
void cao__halfres_delete(cao_context *ctx);
bool cao__halfres_on(const cao_context *ctx);

/* The framebuffer for (colour, depth), from the context's cache or made
 * now; 0 after refusing the call (cao_render.c). */
GLuint cao__framebuffer_for(cao_context *ctx, GLuint color, GLuint depth);
void cao__delete_framebuffers(cao_context *ctx);
/* Forgets which caller textures were checked (cao_render.c). */
void cao__forget_checked(cao_context *ctx);

/* The depth MIP chain (cao_depth_mip.c): its program, target and pass
 * (added to the list now, in front of the AO pass that follows; the
 * half-resolution set-up later makes it read the half-size depth like the
 * method's other passes); running it from the depth the method reads; its
 * target again at a new working size, and deleting it. */
cao_result cao__depth_mip_setup(cao_context *ctx);
void cao__depth_mip_run(cao_context *ctx, const cao__pass *pass, GLuint depth);
void cao__depth_mip_resize(cao_context *ctx);
void cao__depth_mip_delete(cao_context *ctx);
/* curv's footprint normals (cao_footprint.c): program, target and pass;
   run by the runner in place of a draw. */
cao_result cao__footprint_setup(cao_context *ctx);
void cao__footprint_run(cao_context *ctx, const cao__pass *pass);
void cao__footprint_resize(cao_context *ctx);
void cao__footprint_delete(cao_context *ctx);

/* ---- Hardware depth and the projection (cao_prefilter.c) --------------- */
/* The projection's uniforms: u_proj (P[0][0], P[1][1], P[2][0], P[2][1])
   and u_proj2 (P[3][0], P[3][1], P[2][3], P[3][3]), common.glsl. */
void cao__proj_uniforms(const float proj[16], float u_proj[4],
                        float u_proj2[4]);
/* frame.depth_kind and frame.proj usable (finite, invertible, and for
   hardware depth z/w rows solvable); refuses the call otherwise. */
cao_result cao__check_projection(cao_context *ctx, const cao_frame *f);
/* The window depth that means background under proj: 1, or 0 where proj
   maps far to 0 (reverse-Z). */
float cao__far_window_depth(const float proj[16], bool zero_to_one);
/* The linear depth the passes read: the caller's texture, or for hardware
   depth the prefilter's target after running it (run = false: the target
   as last written). 0 after recording an error. */
GLuint cao__linear_depth(cao_context *ctx, const cao_frame *f, bool run);
/* The prefilter's target at the context's size again (cao_resize), and its
   bytes added to texture_bytes; and deleting it. */
void cao__prefilter_resize(cao_context *ctx);
void cao__prefilter_delete(cao_context *ctx);

#endif
