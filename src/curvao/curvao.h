/* curvao.h - screen-space ambient occlusion from curvature, and its peers.
 *
 * WHAT IT DOES
 *   Given a deferred G-buffer (linear view depth or the hardware depth
 *   buffer, and view-space normals, as GL textures you own; or depth alone,
 *   the normals then reconstructed) and the projection (perspective or
 *   orthographic), writes ambient occlusion (AO, cosine-weighted visibility
 *   in [0,1], 1 = open) into a GL texture, at full or half resolution
 *   (cao_desc.resolution_scale; half by default for CAO_METHOD_CURV, full
 *   for the others):
 *     - CAO_METHOD_CURV (the default): curvature at the scale of R plus the
 *       creases and contacts that curvature cannot see, each in closed form
 *       (docs/DESIGN.md sections 2 and 10): the curvature term where the
 *       surface is alone, and on the tiles where the G-buffer shows a
 *       crease or another surface within reach (10.1) the horizon of four
 *       fixed slices (the screen axes and diagonals) through GTAO's slice
 *       integral instead (10.6, 10.7). At half size by default, upsampled
 *       with the full-size depth and normals as guide (13.2, 13.3). No
 *       noise, no blur.
 *     - CAO_METHOD_CURV_BALL / _CAP / _PAPER: per pixel, principal curvatures
 *       from the G-buffer by a least-squares fit of the shape operator, then
 *       the occlusion of the local shape in closed form (Hattori, Kubo,
 *       Morishima; see docs/DESIGN.md sections 2-3). One full-screen pass, no
 *       noise, no blur.
 *     - CAO_METHOD_HBAO, _CRYTEK, _GTAO: the screen-space baselines that the
 *       curvature methods are compared with. Their noise moves with
 *       cao_frame.frame_index (desc.noise); GTAO can be followed by XeGTAO's
 *       edge-aware denoiser (desc.denoise_passes).
 *   Background pixels (depth <= 0) get AO = 1 and cost no sampling work.
 *
 * WHAT IT DOES NOT
 *   It never creates a GL context or window, never loads files, and never
 *   writes your framebuffers or textures except the output you pass (it
 *   does rebind texture units 0-5 and other state: GL STATE below). It
 *   needs an OpenGL 4.5 core context current on the calling thread:
 *   cao_create returns CAO_ERROR_NO_CONTEXT when none is current (or it is
 *   older than 4.5, or a function is missing).
 *
 * HOW TO USE
 *     cao_desc desc = {0};                  // zero = documented defaults
 *     desc.method = CAO_METHOD_CURV;       // 0 would mean the same
 *     desc.radius = 0.5f;                   // AO radius R, world units
 *     desc.width = w; desc.height = h;
 *     cao_context *ao = NULL;
 *     if (cao_create(&desc, &ao) != CAO_OK) {
 *         puts(cao_last_error(ao)); cao_destroy(ao); return; } // yours too
 *     ...per frame:
 *     cao_frame f = {0};
 *     f.depth_texture = my_linear_depth;    // GL_R32F, 0 = background
 *     f.normal_texture = my_normals;        // RGB(A)16F/32F, unit, view space
 *     memcpy(f.proj, my_projection, sizeof f.proj); // column-major 4x4
 *     cao_render(ao, &f);                   // AO in cao_output_texture(ao)
 *     ...
 *     cao_destroy(ao);
 *   A failed cao_create still returns a context that is safe to pass to
 *   every function (they do nothing and return the stored error), so
 *   cao_last_error() always has a message; it is the caller's to
 *   cao_destroy like any other.
 *
 * CONVENTIONS (docs/DESIGN.md section 1)
 *   Linear depth is the positive distance along -Z of view space (not the
 *   distance to the eye), in the units of desc.radius: with a view matrix
 *   that scales, give R in view units. Normals are unit, in the same view
 *   space, and face the camera (n.z > 0 on a surface seen head-on): the
 *   library does not flip them, so a renderer that draws back faces or
 *   two-sided materials turns each normal to the camera's side of its
 *   triangle before writing it (src/sample/postprocess_sample.c does).
 *   A context is used with the GL context that was current at cao_create,
 *   on the thread where it is current: its VAO and framebuffers are
 *   container objects, which GL does not share between contexts.
 *
 * NULL AND BAD ARGUMENTS
 *   No function crashes on a NULL pointer or an out-of-range number:
 *     cao_create(NULL, &out)      CAO_ERROR_INVALID_ARGUMENT, *out a failed
 *                                 context with the message "desc is NULL"
 *     cao_create(&desc, NULL)     CAO_ERROR_INVALID_ARGUMENT, nothing made
 *                                 (nowhere to return a context)
 *     cao_resize(NULL, ...)       CAO_ERROR_INVALID_ARGUMENT
 *     cao_render(NULL, ...), cao_render_passes(NULL, ...)
 *                                 CAO_ERROR_INVALID_ARGUMENT
 *     cao_render(ctx, NULL)       CAO_ERROR_INVALID_ARGUMENT, "frame is NULL"
 *     cao_render_passes           first < 0, count < 0 or a range past the
 *                                 last pass (no overflow for INT_MAX):
 *                                 CAO_ERROR_INVALID_ARGUMENT
 *     cao_get_resources(NULL, out)  CAO_ERROR_INVALID_ARGUMENT, *out zeroed
 *     cao_get_resources(ctx, NULL)  CAO_ERROR_INVALID_ARGUMENT
 *     cao_destroy(NULL)           nothing
 *     cao_output_texture(NULL)    0
 *     cao_last_error(NULL)        "no context"
 *     cao_pass_count(NULL)        0; cao_pass_name(NULL or bad index) "";
 *                                 cao_pass_kind_of(NULL or bad index) 0
 *     cao_desc_defaults(NULL)     the defaults of the zero desc
 *     cao_method_name(unknown)    "unknown"; cao_method_from_name(NULL or
 *                                 unknown) CAO_METHOD_DEFAULT (0)
 *     cao_method_info_of, cao_knob_info_of (unknown)   NULL
 *     cao_knob_from_key(m, NULL)  CAO_KNOB_COUNT_; cao_knob_get(NULL, k) 0
 *     cao_knob_set(NULL desc or value, unknown knob)
 *                                 CAO_ERROR_INVALID_ARGUMENT (why may be
 *                                 NULL)
 *   A refused call (CAO_ERROR_INVALID_ARGUMENT on a valid context) leaves
 *   the context usable, with the reason in cao_last_error.
 *
 * THE DESC
 *   cao_create (and cao_resize) check every field after the defaults are
 *   filled in: method a known one; width, height 1..CAO_MAX_SIZE; radius a
 *   finite number in [1e-30, 1e30] (t_h's range); and every knob, also the
 *   ones the method does not read, must be 0 (the default) or in its
 *   documented range (cao_knob_info_of(k)->min..max, or its special value:
 *   CAO_TAP_STEP_AUTO, bias_deg / blur_radius < 0); resolution_scale 0 (the
 *   method's default), 1 or 0.5. So estimator = 99, resolution_scale = 0.25,
 *   source = 99, tap_step = -5, t_h = inf or NaN are refused with the
 *   field's name, whatever the method. A knob in range that the method
 *   does not read is ignored (its value has no effect).
 *
 * THE FRAME'S TEXTURES
 *   cao_render refuses (CAO_ERROR_INVALID_ARGUMENT, the field and what was
 *   expected in cao_last_error) a texture that is not a GL_TEXTURE_2D
 *   (arrays, cube maps, rectangles and multisample textures are refused),
 *   has another size than the context, or another internal format than:
 *     depth_texture      GL_R32F or GL_R16F (depth_kind CAO_DEPTH_LINEAR);
 *                        GL_DEPTH_COMPONENT16/24/32/32F,
 *                        GL_DEPTH24_STENCIL8 or GL_DEPTH32F_STENCIL8
 *                        (CAO_DEPTH_HARDWARE; compare mode GL_NONE)
 *     normal_texture     GL_RGB16F, GL_RGB32F, GL_RGBA16F or GL_RGBA32F
 *                        (or 0: normals reconstructed from depth)
 *     curvature_texture  GL_RG32F or GL_RG16F
 *     zbuffer_texture    GL_DEPTH_COMPONENT16/24/32/32F, GL_DEPTH24_STENCIL8
 *                        or GL_DEPTH32F_STENCIL8
 *     output_texture     GL_R16F or GL_R32F
 *   depth_kind other than CAO_DEPTH_LINEAR or _HARDWARE, and a proj with a
 *   NaN or Inf, a zero P[0][0] or P[1][1], or no inverse (for hardware
 *   depth: z and w rows that cannot be solved for depth), are refused the
 *   same way, naming frame.depth_kind or frame.proj.
 *   zbuffer_texture: its background is the far value proj implies (1, or 0
 *   for reverse-Z), as for hardware depth. It may be the same texture as a
 *   CAO_DEPTH_HARDWARE depth_texture (a forward renderer's one buffer): only
 *   the linearising pass samples that, with nothing attached, and later
 *   passes attach it for a read-only depth test.
 *   An input that is also the output (frame.output_texture, or
 *   cao_output_texture when that is 0) is refused: a feedback loop. A
 *   texture is checked when a frame names it for the first time (per role,
 *   a few names remembered; cao_resize forgets them), so steady-state
 *   frames make no GL queries: if you delete a texture and create another
 *   under the same name, call cao_resize (even to the same size) so that
 *   the new one is checked.
 *
 * GL STATE
 *   cao_render binds its own program, framebuffer, VAO, textures (units 0-5)
 *   and viewport, disables blending, scissor and face culling, and restores
 *   the framebuffer binding, viewport, program, VAO, active texture unit,
 *   depth test enable, depth function, depth mask and blend function it
 *   found. Texture units 0-5 are left unbound, with no sampler object
 *   (a sampler of yours bound there does not apply to its textures);
 *   blending, scissor and culling are left disabled. State that would
 *   have its passes write nothing or something else is set for them and
 *   put back as it was: the stencil test, rasterizer discard, the colour
 *   logic op, polygon offset fill and clip distances 0-7 (off), the colour
 *   mask of draw buffer 0 (all on), the polygon mode (fill) and the clip
 *   control (GL_LOWER_LEFT, GL_NEGATIVE_ONE_TO_ONE). cao_tile_share reads
 *   back with no pixel-pack buffer and tightly packed rows, and puts the
 *   caller's pack buffer and pack parameters back.
 *   It never writes the depth buffer you pass.
 */
#ifndef CURVAO_H
#define CURVAO_H

#include <stddef.h>
#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

#define CAO_VERSION_STRING "0.1.0"

typedef enum cao_result {
    CAO_OK = 0,
    CAO_ERROR_INVALID_ARGUMENT,
    CAO_ERROR_GL,     /* a GL call failed; message says which */
    CAO_ERROR_SHADER, /* a program failed to compile or link */
    CAO_ERROR_OUT_OF_MEMORY,
    /* cao_create: no GL context current on this thread, one older than
       4.5, or functions missing; the message says which */
    CAO_ERROR_NO_CONTEXT,
} cao_result;

typedef enum cao_method {
    CAO_METHOD_DEFAULT = 0, /* = CAO_METHOD_CURV */
    /* exact for rays of length R against the osculating sphere */
    CAO_METHOD_CURV_BALL,
    /* exact for the paper's cut sphere: T_h * kappa / 2 per slice */
    CAO_METHOD_CURV_CAP,
    CAO_METHOD_CURV_PAPER, /* the paper's eq. (2)+(5) as printed, clamped */
    CAO_METHOD_HBAO,       /* Bavoil/Sainz horizon-based AO + bilateral blur */
    CAO_METHOD_CRYTEK,     /* Mittring 2007 sphere-sampling SSAO + blur */
    CAO_METHOD_GTAO,       /* Jimenez et al. 2016 ground-truth-based AO */
    CAO_METHOD_FLOOR,      /* not AO: reads the G-buffer once, writes 1; the
                              cost floor every pass is compared with */
    /* curvature at the scale of R plus the creases and contacts it cannot
       see (wedge closed form); deterministic, no noise, no blur */
    CAO_METHOD_CURV,
    CAO_METHOD_COUNT_
} cao_method;

typedef enum cao_estimator {
    CAO_ESTIMATOR_DEFAULT = 0, /* = CAO_ESTIMATOR_FIT */
    /* 5 taps, least-squares shape operator: kappa1, kappa2 */
    CAO_ESTIMATOR_FIT,
    CAO_ESTIMATOR_DIV, /* 3 taps, forward differences: mean curvature only */
    CAO_ESTIMATOR_COUNT_
} cao_estimator;

typedef enum cao_curvature_source {
    CAO_SOURCE_DEFAULT = 0, /* = CAO_SOURCE_SCREEN */
    CAO_SOURCE_SCREEN,      /* estimate from depth and normals */
    /* read kappa1, kappa2 from cao_frame.curvature_texture (per-vertex
     * curvature rasterised by the caller) */
    CAO_SOURCE_TEXTURE,
} cao_curvature_source;

#define CAO_TAP_STEP_AUTO (-1)

/* The shape the curvature term of curv stands for (docs/DESIGN.md 2). */
typedef enum cao_shape_model {
    CAO_SHAPE_DEFAULT = 0, /* = CAO_SHAPE_BALL */
    /* the osculating sphere of each normal slice, averaged over slices */
    CAO_SHAPE_BALL,
    /* the surface k1 x^2 + k2 y^2 + k1 z^2 = 2z for rays of length R,
       exact on spheres and cylinders (a 2-D table built at create time) */
    CAO_SHAPE_QUADRIC,
} cao_shape_model;

/* How curv reads the other surfaces near a pixel, on the tiles that have
   one (docs/DESIGN.md 10.6). */
typedef enum cao_horizon_model {
    CAO_HORIZON_DEFAULT = 0, /* = CAO_HORIZON_SLICE */
    /* the highest of desc.steps taps (4 by default) on each side of
       desc.slices fixed slices
       (4: the screen axes and diagonals; 2: the axes), through GTAO's
       slice integral (creases, contacts and the surface's own shape at
       once; the curvature term decides the other tiles) */
    CAO_HORIZON_SLICE,
    /* a crease's far face extrapolated as a half-plane (wedge closed form)
       and contacts as quarter-horizon shares, both beside the curvature */
    CAO_HORIZON_WEDGE,
} cao_horizon_model;

/* An on/off knob; 0 = the method's default. */
typedef enum cao_switch {
    CAO_SWITCH_DEFAULT = 0,
    CAO_ON,
    CAO_OFF,
} cao_switch;

/* How hbao, gtao and crytek pick their per-pixel noise from frame to frame
 * (docs/DESIGN.md 4.1). */
typedef enum cao_noise_mode {
    CAO_NOISE_DEFAULT = 0, /* = CAO_NOISE_FRAME */
    /* the tile's rotations and jitters are offset by cao_frame.frame_index
       (a low-discrepancy sequence with period CAO_NOISE_FRAME_PERIOD of
       cao_constants.h): what a renderer that accumulates over frames (TAA)
       ships. Frame 0 is exactly the CAO_NOISE_FIXED picture. */
    CAO_NOISE_FRAME,
    CAO_NOISE_FIXED, /* the same tile every frame: frame_index is ignored */
} cao_noise_mode;

/* Defaults (what a 0 in cao_desc means) and limits of every knob, named
 * once: cao_desc_defaults, cao_create's checks and the tools' help text all
 * read these (through cao_knob_info_of). */
#define CAO_DEFAULT_RADIUS 1.0f
#define CAO_DEFAULT_TAP_STEP 1
#define CAO_MAX_TAP_STEP 64
#define CAO_DEFAULT_DIRECTIONS 16 /* hbao: NVIDIA SDK 10 sample */
#define CAO_MAX_DIRECTIONS 64
#define CAO_DEFAULT_HBAO_STEPS 8 /* hbao: NVIDIA SDK 10 sample */
#define CAO_DEFAULT_GTAO_STEPS 3
#define CAO_MAX_STEPS 64
#define CAO_DEFAULT_BIAS_DEG 30.0f /* hbao: NVIDIA SDK 10 sample */
#define CAO_MAX_BIAS_DEG 89.9f
#define CAO_DEFAULT_SAMPLES 16 /* crytek */
#define CAO_MAX_SAMPLES 256
#define CAO_DEFAULT_SLICES 2 /* gtao */
#define CAO_MAX_SLICES 64
#define CAO_DEFAULT_BLUR_RADIUS 4 /* hbao, crytek */
#define CAO_MAX_BLUR_RADIUS 32
#define CAO_MAX_DENOISE_PASSES 3 /* gtao, as XeGTAO's 0..3 */
#define CAO_DEFAULT_SEED 1u
/* curv's slices: the screen axes and the diagonals. Against the two axes
   (main job 20261223-190542, 1280 x 720, both at half size): RMSE lower on
   all nine bench scenes, for 1.1-1.25x the AO time; flicker under motion
   lower than the two axes at full size (the default before) on seven of
   nine (docs/DESIGN.md 10.7). */
#define CAO_DEFAULT_CURV_SLICES 4
/* curv's horizon taps on each side of a slice: 4, the default (those of
   cao_constants.h), 6 (those and two on the outer half) or 8 (those and
   one between each two and past the last), measured with four slices. Six
   reach the duck's contact (contact capture 0.61 -> 0.70) with objects'
   edge band under HBAO's, eight reach 0.74 on the duck but take objects'
   edge band above HBAO's; six cost 1.1-1.3x four's AO time, which put
   curv past GTAO 1 x 2's on Suzanne and the dragon (main job
   20261225-025729, docs/DESIGN.md 13.12, 13.13). */
#define CAO_DEFAULT_CURV_STEPS 4
/* curv's resolution_scale: half size. With four slices the AO time at full
   size is 0.44-0.62x GTAO 2 x 3's, past the half the method is for; at
   half size 0.29-0.39x, with RMSE lower or within 0.001 on six of nine
   scenes and higher where the detail is fine (the CAD engine 0.057
   against 0.029, Suzanne 0.035 against 0.029, the truck 0.042 against
   0.037; docs/DESIGN.md 10.7, 13.3). */
#define CAO_DEFAULT_CURV_SCALE 0.5f
#define CAO_MAX_SIZE 16384 /* width and height */

typedef struct cao_desc {
    cao_method method; /* 0: CAO_METHOD_CURV */
    float radius;      /* AO radius R, world units; 0: CAO_DEFAULT_RADIUS */
    int width, height; /* output size in pixels, 1..CAO_MAX_SIZE; required */

    /* curvature methods */
    cao_estimator estimator;     /* 0: CAO_ESTIMATOR_FIT */
    cao_curvature_source source; /* 0: CAO_SOURCE_SCREEN */
    float t_h;                   /* the paper's threshold T_h; 0: radius */
    /* pixel distance of the curvature taps, 1..CAO_MAX_TAP_STEP; 0: 1;
     * CAO_TAP_STEP_AUTO: a quarter of R projected at each pixel's depth
     * (curvature at the scale of the AO) */
    int tap_step;
    /* curv: the crease term (with horizon=wedge: the wedge closed form;
       with horizon=slice only the fit's leaving out of taps across a
       crease); 0: CAO_ON */
    cao_switch crease;
    /* curv: the contact term (the horizon of other surfaces; with
       horizon=slice the whole crease-tile term); 0: CAO_ON */
    cao_switch contact;
    /* curv: the crease and contact terms only on the tiles where the
       G-buffer shows a crease or another surface within their reach
       (docs/DESIGN.md 10.1; CAO_OFF: on every pixel, the same AO for more
       work); 0: CAO_ON */
    cao_switch crease_mask;
    /* curv, horizon=wedge: the crease term reads the pixel's normal as the
       mean over its 3 px footprint (docs/DESIGN.md 10.2), which a sub-pixel
       camera move changes continuously (CAO_OFF: the point sample;
       measured: flicker lower on six of nine scenes, contacts narrower
       than 2 px lighter); 0: CAO_ON */
    cao_switch tap_filter;
    /* curv: the shape of the curvature term; 0: CAO_SHAPE_BALL (measured:
       the quadric table gives the same RMSE within 0.0005 on the built-in
       scenes once creases are left to the crease term, and costs a table) */
    cao_shape_model shape;
    /* curv: how the crease tiles read other surfaces; 0:
       CAO_HORIZON_SLICE (measured: RMSE lower on all nine bench scenes
       than CAO_HORIZON_WEDGE, docs/DESIGN.md 10.6) */
    cao_horizon_model horizon;
    /* curv, horizon=slice: a silhouette seen edge-on whose surface faces the
       pixel's is taken to go on behind it, so that the floor under an
       overhang sees the hidden underside (docs/DESIGN.md 13.11); 0:
       CAO_OFF (measured: RMSE lower under overhangs, the rock's 0.050 ->
       0.023, but motion flicker higher, Suzanne's excess 2.8x, and the
       crease pass 15-33 % slower) */
    cao_switch overhang;

    /* screen-space baselines (0 = the CAO_DEFAULT_* above) */
    int directions;  /* hbao */
    int steps;       /* hbao (default 8), gtao (default 3), curv (4, 6 or
                        8, default 4: horizon taps a slice side) */
    float bias_deg;  /* hbao angle bias, degrees; < 0 means none */
    int samples;     /* crytek */
    int slices;      /* gtao (default 2), curv (2 or 4, default 4) */
    int blur_radius; /* hbao, crytek: px; < 0 turns the blur off */
    uint32_t seed;   /* noise texture seed */
    /* hbao, gtao, crytek: 0: CAO_NOISE_FRAME */
    cao_noise_mode noise;
    /* gtao: passes of the depth-aware 3x3 denoiser after the AO pass
       (XeGTAO's, docs/DESIGN.md 4.2), 0..CAO_MAX_DENOISE_PASSES; 0: none */
    int denoise_passes;

    /* The size the AO passes run at, as a share of width/height: 1 or 0.5;
       0: the method's default, CAO_DEFAULT_CURV_SCALE (0.5) for
       CAO_METHOD_CURV, 1 for the others. At 0.5 a depth-aware downsample (the
       nearest depth of each 2x2, with its normal) feeds the method at ceil(w/2)
       x ceil(h/2) (its blur too), and a joint bilateral upsample guided by the
       full-size depth and normals writes full-size AO (docs/DESIGN.md 13.2).
       The half-size targets and the two passes exist only at 0.5. Any other
       value is refused (desc.resolution_scale: expected 1 or 0.5). */
    float resolution_scale;

    /* GL function loader; NULL: eglGetProcAddress, looked up at run time
       (the library links no GL or EGL library). Pass OSMesaGetProcAddress
       (cast), glfwGetProcAddress, ... for other contexts. */
    void *(*get_proc_address)(const char *name);
} cao_desc;

/* What cao_frame.depth_texture holds (docs/DESIGN.md 11). */
typedef enum cao_depth_kind {
    /* GL_R32F/R16F positive linear view depth, 0 = background */
    CAO_DEPTH_LINEAR = 0,
    /* the depth buffer itself (GL_DEPTH_COMPONENT16/24/32/32F,
       GL_DEPTH24_STENCIL8, GL_DEPTH32F_STENCIL8) as written with frame.proj:
       standard or reverse-Z, finite or infinite far, perspective or
       orthographic all follow from proj. Background = the far value the
       buffer was cleared to (window depth 1, or 0 where proj maps far to 0
       as reverse-Z does). A prefilter pass linearises it into the library's
       own R32F target, which every method then reads; pass, program and
       target exist only once a frame of this kind was rendered. */
    CAO_DEPTH_HARDWARE = 1,
} cao_depth_kind;

typedef struct cao_frame {
    /* formats accepted: THE FRAME'S TEXTURES at the top of this file */
    uint32_t depth_texture; /* by depth_kind: GL_R32F linear view depth, > 0,
                               0 = background; or the hardware depth buffer */
    /* view-space unit normals in .xyz, RGB(A)16F/32F; 0: reconstructed from
       depth_texture by a prefilter pass (docs/DESIGN.md 13.1). The first
       frame with 0 compiles that pass and allocates its RGBA16F target
       (cao_get_resources then lists them, cao_pass_count grows by one and
       pass 0 is "normals"); a later frame that gives normals skips it. */
    uint32_t normal_texture;
    uint32_t curvature_texture; /* GL_RG32F kappa1, kappa2 (source=texture) */
    uint32_t zbuffer_texture;   /* optional: the G-buffer's depth buffer
                                   (GL_DEPTH_COMPONENT*, cleared to far). With
                                   it, background pixels are rejected by the
                                   depth test before any shading; without it
                                   each pass returns early on them (a branch,
                                   which CPU rasterisers do not skip). */
    /* column-major projection matrix used for the G-buffer: perspective or
       orthographic (any P with P[0][3] = P[1][3] = 0, as both are); finite
       and invertible, else the frame is refused */
    float proj[16];
    uint32_t output_texture; /* optional GL_R16F/R32F target of the same size;
                                0: the library's own (cao_output_texture) */
    /* The frame's number, 0 = the first: with noise CAO_NOISE_FRAME, hbao,
       gtao and crytek offset their noise by it (period
       CAO_NOISE_FRAME_PERIOD), so that an average over frames (TAA) sees
       more directions than one tile holds. Frame 0, and any frame with
       CAO_NOISE_FIXED, gives the still-frame picture. The curvature methods
       and floor ignore it (their output does not depend on it, to the bit). */
    uint32_t frame_index;
    /* CAO_DEPTH_LINEAR (0, default): depth_texture is GL_R32F positive linear
       view depth. CAO_DEPTH_HARDWARE: depth_texture is the depth buffer
       (GL_DEPTH_COMPONENT16/24/32/32F, GL_DEPTH24_STENCIL8 or
       GL_DEPTH32F_STENCIL8) as written with
       frame.proj; reverse-Z, infinite far and orthographic follow from
       proj (cao_depth_kind above; docs/DESIGN.md 11). */
    uint32_t depth_kind;
    /* nonzero: the depth was written with glClipControl(GL_LOWER_LEFT,
       GL_ZERO_TO_ONE) (reverse-Z setups); 0: GL's default -1..1 NDC depth.
       Read for CAO_DEPTH_HARDWARE and to tell which end of zbuffer_texture
       is far. glDepthRange is assumed (0, 1). */
    uint32_t depth_zero_to_one;
} cao_frame;

/* The most programs and passes a context has (cao_resources). */
#define CAO_MAX_PROGRAMS 16
#define CAO_MAX_PASSES 16

/* What a context allocated and compiled (for --report-resources). */
typedef struct cao_resources {
    int programs; /* programs compiled */
    const char *program_names[CAO_MAX_PROGRAMS];
    int passes; /* passes per cao_render, in order */
    const char *pass_names[CAO_MAX_PASSES];
    size_t texture_bytes; /* GPU memory of textures the library owns */
    int noise_textures;
    int blur_targets; /* scratch R16F targets (hbao/crytek blur, gtao denoise)
                       */
} cao_resources;

typedef struct cao_context cao_context;

/* NULL desc: a failed context in *out; NULL out: INVALID_ARGUMENT, nothing
 * made. Every desc field is range-checked (THE DESC above). */
cao_result cao_create(const cao_desc *desc, cao_context **out);
/* NULL ctx: INVALID_ARGUMENT. A bad size is refused, the context kept.
 * Every size-dependent texture is made anew, the output among them: call
 * cao_output_texture (and cao_reconstructed_normals, cao_depth_mip,
 * cao_footprint_normals) again after it. A texture the GL cannot allocate
 * fails the context (CAO_ERROR_OUT_OF_MEMORY, as cao_create would). */
cao_result cao_resize(cao_context *ctx, int width, int height);
/* A new AO radius R for the next frames, without rebuilding anything (a
 * dragged slider): every pass reads R as a uniform. T_h follows it when the
 * desc left t_h at 0. A radius cao_create would refuse is refused, the
 * context kept as it was. NULL ctx: INVALID_ARGUMENT. */
cao_result cao_set_radius(cao_context *ctx, float radius);
/* NULL ctx or frame: INVALID_ARGUMENT. Textures are checked as in THE
 * FRAME'S TEXTURES above. */
cao_result cao_render(cao_context *ctx, const cao_frame *frame);
/* Profiling: the passes cao_render runs, and running a range of them
 * (later passes read what earlier ones wrote, so run them in order). */
int cao_pass_count(const cao_context *ctx);
const char *cao_pass_name(const cao_context *ctx, int index);
cao_result cao_render_passes(cao_context *ctx, const cao_frame *frame,
                             int first, int count);
void cao_destroy(cao_context *ctx);

uint32_t cao_output_texture(const cao_context *ctx); /* GL_R16F AO */
/* The normals reconstructed from depth (GL_RGBA16F, view space, .xyz) by
 * the last frame that gave normal_texture = 0; 0 before any such frame or
 * for a NULL context. Yours to read (a forward renderer may light with
 * them), not to write. */
uint32_t cao_reconstructed_normals(const cao_context *ctx);
/* The depth MIP chain that hbao and gtao read their far samples from
 * (GL_R32F, docs/DESIGN.md 15): mip level k-1 of this texture is level k of
 * the linear depth the method's passes read (the half-size depth at
 * resolution_scale 0.5, the linearised one for CAO_DEPTH_HARDWARE), its
 * texel (x, y) the depth at pixel (min(x 2^k + 2^(k-1), w - 1), likewise
 * y), the one nearest the centre of the block it covers; 0 for background
 * and past the image (level 0 is ceil(w / 32) 16 wide, so that each level
 * halves the one before exactly). As the last cao_render wrote it; *levels
 * (if not NULL) gets its level count. 0 (and *levels 0) for a NULL context
 * or a method that reads none. Yours to read, not to write. */
uint32_t cao_depth_mip(const cao_context *ctx, int *levels);
/* The block means curv's crease term reads its pixels' normals from
 * (GL_RGBA16F, half the working size, docs/DESIGN.md 10.2): texel (x, y)
 * holds (the sum of the unit normals of the geometry pixels of the 2 x 2
 * block from (2x, 2y), their count) / 4. As the last cao_render wrote it; 0
 * for a NULL context or a method that reads none (curv with filter=off or
 * without its crease term). Yours to read, not to write. */
uint32_t cao_footprint_normals(const cao_context *ctx);
/* The message of the most recent failure ("" if none): a failed create
 * (the context then refuses everything) or a refused call (bad frame,
 * texture of the wrong size; the context stays usable). */
const char *cao_last_error(const cao_context *ctx);
/* NULL out: INVALID_ARGUMENT; NULL ctx: INVALID_ARGUMENT, *out zeroed. */
cao_result cao_get_resources(const cao_context *ctx, cao_resources *out);
/* Fills desc's zeroes with the documented defaults (what cao_create uses);
 * NULL: the defaults of the zero desc. Values are copied, not checked. */
cao_desc cao_desc_defaults(const cao_desc *desc);

/* "curv", "curv-ball", "hbao", ...; "default" for CAO_METHOD_DEFAULT,
 * "unknown" out of range */
const char *cao_method_name(cao_method m);
cao_method cao_method_from_name(const char *name); /* 0 if unknown or NULL */

/* The method table (each method's knobs, their defaults and limits):
   curvao_methods.h, included at the end of this header. */

/* How a pass of a context is used (profiling splits AO from blur). */
typedef enum cao_pass_kind {
    CAO_PASS_AO = 1, /* computes AO (or the floor value) */
    CAO_PASS_BLUR,   /* filters the AO of an earlier pass */
    /* prepares the method's input: normals from depth, the half-size
       downsample (docs/DESIGN.md 11) */
    CAO_PASS_PREFILTER,
    CAO_PASS_UPSAMPLE, /* half-size AO to full size (resolution_scale 0.5) */
    /* builds the depth MIP chain hbao and gtao read far samples from
       (docs/DESIGN.md 15); a kind of its own, after the others, so that no
       existing value moves */
    CAO_PASS_DEPTH_MIP,
} cao_pass_kind;
cao_pass_kind cao_pass_kind_of(const cao_context *ctx, int index); /* 0: none */

/* Diagnostics: the share (0..1) of the last frame's tiles holding geometry
 * on which the method ran its per-tile pass - curv's crease and contact
 * term runs only where the G-buffer shows a crease or another surface
 * within reach (docs/DESIGN.md 10.1); *share = -1 for a method without one.
 * Reads back from the GL (a stall): for benchmarks, not for every frame;
 * the pixel-pack state is left as it was (GL STATE). */
cao_result cao_tile_share(cao_context *ctx, double *share);

#ifdef __cplusplus
}
#endif

#include "curvao_methods.h"
#endif
