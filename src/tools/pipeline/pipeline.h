/* pipeline.h - scene -> G-buffer -> AO, as every tool runs it: method specs
 * ("hbao:dirs=8,steps=6") to a cao_desc, a view (camera matrices, G-buffer,
 * per-vertex curvature when a method reads it) and the AO context on it.
 * Prefix `pipe_`. */
#ifndef CURVAO_PIPELINE_H
#define CURVAO_PIPELINE_H

#include "ctx.h"
#include "curvao.h"
#include "gbuffer.h"
#include "scene.h"

#include <stdbool.h>
#include <stddef.h>
#include <stdio.h>

typedef enum pipe_kind {
    PIPE_KIND_AO = 0,   /* a cao_method (curvature or SSAO) */
    PIPE_KIND_RAYTRACE, /* the Embree reference */
} pipe_kind;

typedef struct pipe_method {
    char spec[160]; /* as given, for labels */
    pipe_kind kind;
    cao_desc desc;    /* method and parameters; radius/size filled later */
    bool mesh_source; /* curv-*:source=mesh (per-vertex curvature) */
    /* normals=depth: frames give no normal texture, the library
       reconstructs them from depth */
    bool normals_from_depth;
    float smooth; /* per-vertex smoothing radius as a fraction of R; <0 off */
    int spp;      /* raytrace */
    float target_stderr;
    unsigned seed;
} pipe_method;

/* "NAME" or "NAME:KEY=VALUE,...": false with one line naming the spec and
 * what was wrong for an unknown name or key, a bad value, an empty list
 * after ':' or an empty item, and a key given twice (which value was meant
 * would be a guess). */
bool pipe_parse_method(const char *spec, pipe_method *out, char *err,
                       size_t errlen);
/* scene_load, then its ao.method checked as a method spec, so that a bad one
 * is bad input whichever tool reads the file and whatever method it is
 * given ("FILE: ao.method: ..."; *out freed). Every tool loads scenes
 * through this: the scene wing cannot check a spec itself, since the
 * pipeline sits above it (docs/ARCHITECTURE.md). */
bool pipe_load_scene(const char *path, scene *out, scene_error *err);
/* The check alone, for a scene loaded otherwise (scene_load_string). */
bool pipe_check_scene_method(const scene *s, const char *path,
                             scene_error *err);
/* What pipe_parse_method accepts, for usage texts: every method of the
 * library's table with its summary and knobs, the keys the tools add
 * (source, smooth) and raytrace with its own. */
void pipe_print_method_help(FILE *f);
/* The value v of knob k as a method spec spells it (the value's name, the
 * special word, "0" for a zero stored otherwise, or the number), for help
 * texts and specs written back (the viewer's saved state). */
void pipe_knob_text(cao_knob k, double v, char *out, size_t n);

/* What the AO library is handed as depth (--depth; docs/DESIGN.md 11). */
typedef enum pipe_depth {
    PIPE_DEPTH_LINEAR = 0, /* "linear": the G-buffer's R32F linear depth */
    PIPE_DEPTH_HW,         /* "hw": the depth buffer, standard -1..1 NDC */
    /* "hw-reverse": the depth buffer, reverse-Z with an infinite far plane
       (a finite one when orthographic), glClipControl ZERO_TO_ONE, cleared
       to 0, GL_GREATER */
    PIPE_DEPTH_HW_REVERSE,
} pipe_depth;

/* "linear", "hw", "hw-reverse"; false (and *out untouched) otherwise. */
bool pipe_parse_depth(const char *name, pipe_depth *out);
const char *pipe_depth_name(pipe_depth d);

/* What pipe_view_create would refuse of the method on this scene as bad
 * input rather than fail at: a per-vertex smoothing (source=mesh, smooth)
 * whose estimated work on the scene's mesh exceeds vcurv's bound
 * (VCURV_MAX_SMOOTH_VISITS). False with one line naming the spec, the knob,
 * the bound, the estimate and a smooth that fits. Costs a weld and the
 * sampled walks (vcurv_smooth_work); free for every other method. Tools
 * call it before any output, so that such a spec exits 2 with nothing
 * written. */
bool pipe_check_method(const pipe_method *m, const scene *s, char *err,
                       size_t errlen);

/* One scene on one context: G-buffer (+ per-vertex curvature when a method
 * needs it), camera matrices. */
typedef struct pipe_view {
    int width, height;
    pipe_depth depth;
    float view[16], proj[16]; /* proj: as the depth buffer was written */
    gbuf gbuffer;
    float *vertex_curvature; /* NULL unless a method reads it */
    double vcurv_s;          /* per-vertex curvature precompute, seconds */
} pipe_view;

bool pipe_view_create(const scene *s, int width, int height, bool albedo,
                      float mesh_smooth, pipe_view *out, char *err,
                      size_t errlen);
/* The same, with the depth buffer written and handed to the library as
 * depth says (pipe_view_create: PIPE_DEPTH_LINEAR). */
bool pipe_view_create_depth(const scene *s, int width, int height, bool albedo,
                            float mesh_smooth, pipe_depth depth, pipe_view *out,
                            char *err, size_t errlen);
/* A view of the same scene as `like` at another size, with its depth kind
 * and a copy of its per-vertex curvature (not computed again: the path
 * suite's timing and motion views share one). */
bool pipe_view_create_like(const scene *s, const pipe_view *like, int width,
                           int height, bool albedo, pipe_view *out, char *err,
                           size_t errlen);
void pipe_view_destroy(pipe_view *v);

/* The method is of the curvature family (the library's method table). */
bool pipe_is_curvature(const pipe_method *m);

/* Fills desc's size, radius and loader for this view and creates it. */
cao_result pipe_create_ao(const pipe_method *m, const scene *s,
                          const pipe_view *v, const ctx *c, cao_context **out);
/* cao_frame for the view's G-buffer. */
cao_frame pipe_frame(const pipe_view *v);
/* The same as the method's runs see it: without normals for
   normals=depth. m may be NULL (pipe_frame). */
cao_frame pipe_frame_for(const pipe_method *m, const pipe_view *v);

void pipe_print_resources(const char *label, const cao_context *ao,
                          const pipe_view *v);

#endif
