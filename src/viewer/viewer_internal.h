/* viewer_internal.h - what the viewer's files share: the options, the
 * viewer's state, and the functions one file gives the others. Private to
 * src/viewer (viewer.h is the room's one public face). */
#ifndef CURVAO_VIEWER_INTERNAL_H
#define CURVAO_VIEWER_INTERNAL_H

#include "cao_gl.h"
#include "curvao.h"
#include "pipeline.h"
#include "reference.h"
#include "scene.h"
#include "ui.h"

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

#include <pthread.h>
#include <stdatomic.h>
#include <stdbool.h>
#include <stddef.h>

#define VIEW_TIMING_FRAMES 30

typedef enum view_anim {
    ANIM_NONE,
    ANIM_KNOB,
    ANIM_STILL,
    ANIM_ORBIT
} view_anim;

typedef struct view_opts {
    const char *scene, *method, *save_prefix, *screenshot, *save_state,
        *window_shot, *split; /* split: the right side's method spec */
    int width, height, frames, display;
    float divider;    /* the split's x, 0..1 */
    float t_h_frac;   /* test hook: T_h / R slider moved at frame 2; NaN none */
    float curv_range; /* 0: 2 / R */
    double time;      /* --time: seconds along the camera path; NaN none */
    bool stats, live_error, wait_reference, play;
    view_anim anim;
} view_opts;

/* The reference worker (viewer_ref.c): one pthread tracing the view at a
 * quarter of the window, cancelled when the view changes. */
typedef struct view_ref {
    pthread_t thread;
    bool running;
    atomic_int cancel, progress, finished;
    scene s; /* shallow copy: the job's camera and R */
    ref_desc d;
    ref_image img; /* the job's result */
    bool ok;
    char err[256];
    unsigned long gen; /* the view generation it traces */
    ref_image have;    /* the ready reference, top row first */
    unsigned long have_gen;
    bool failed; /* a job for failed_gen failed (not cancelled) */
    unsigned long failed_gen;
    double t0;                  /* when the job started */
    int jobs;                   /* jobs started so far */
    scene_camera loaded_camera; /* the scene file's: the cache is keyed on it */
    float loaded_radius;
} view_ref;

#define VIEW_AO_CACHE 8
#define VIEW_DRAG_DIVIDER 100

typedef struct ao_slot {
    cao_desc desc;
    cao_context *ao;
    unsigned long used;
} ao_slot;

typedef struct viewer {
    view_opts o;
    GLFWwindow *win;
    scene s;
    pipe_method method; /* tool keys (source=mesh, smooth) */
    ui_model ui;
    pipe_view v;
    bool have_view;
    float view_radius; /* R the per-vertex curvature was smoothed at */
    cao_context *ao;   /* one of cache[] */
    cao_context *ao_b; /* the split's right side, one of cache[] */
    pipe_method method_b;
    ao_slot cache[VIEW_AO_CACHE];
    unsigned long tick;
    int ao_cache_hits;
    GLuint shade_prog, aoview_prog, vao, pic_tex, pic_fbo;
    /* made at the first use of a false-colour display (viewer_display.c) */
    GLuint diverge_prog, curv_prog, curv_tex, curv_fbo, err_tex[2];
    int curv_estimator; /* what curv_prog was compiled for */
    bool curv_dirty, metrics_dirty;
    /* the live error (viewer_ref.c) */
    view_ref ref;
    unsigned long view_gen; /* bumped on every camera or R change */
    double view_changed_t;
    unsigned long masks_gen;
    float *depth_cpu, *ao_cpu, *ref_up, *err_cpu; /* full size, top first */
    unsigned char *geometry, *edge;
    int ref_ready_frames;
    /* not in the library's GL table: loaded here */
    void (*blit)(GLuint, GLuint, GLint, GLint, GLint, GLint, GLint, GLint,
                 GLint, GLint, GLbitfield, GLenum);
    void (*scissor)(GLint, GLint, GLsizei, GLsizei);
    bool gbuf_dirty, ao_dirty, pic_dirty;
    /* orbit about the target */
    float yaw, pitch, dist;
    double mouse_x, mouse_y;
    double scroll;
    int button; /* -1: none, VIEW_DRAG_DIVIDER: the split's divider */
    bool want_save, want_ao_toggle, want_play_toggle;
    scene_camera still_camera; /* the scene file's: the path is about it */
    double path_clock;         /* wall clock of the last path step */
    int save_count;
    double ao_ms[VIEW_TIMING_FRAMES];
    int ao_n, ao_i;
    double fps_t0;
    int idle_frames; /* frames in a row with nothing redrawn */
    int fps_frames;
    char message[512];
    /* totals for the test mode report */
    double anim_t0;
    int anim_frames;
} viewer;

/* viewer_camera.c: orbit about the target, pan, zoom; GLFW input. */
void viewer_camera_to_orbit(viewer *vw);
void viewer_orbit(viewer *vw, double dx, double dy);
void viewer_on_scroll(GLFWwindow *w, double xo, double yo);
void viewer_on_key(GLFWwindow *w, int key, int scancode, int action, int mods);
void viewer_handle_mouse(viewer *vw);

/* viewer_render.c: GL set-up, the AO context cache, the G-buffer, and the
 * redraw of what changed into the kept picture. */
bool viewer_gl_setup(viewer *vw, char *err, size_t n);
void viewer_gl_teardown(viewer *vw);
bool viewer_make_ao(viewer *vw);
bool viewer_make_ao_b(viewer *vw);
bool viewer_make_view(viewer *vw, char *err, size_t n);
void viewer_redraw(viewer *vw);

/* viewer_display.c: the kept picture from the G-buffer and AO (one side, or
 * the split's two), the curvature pass and the false-colour displays. */
void viewer_display_draw(viewer *vw);
void viewer_display_curvature(viewer *vw);
void viewer_display_upload_error(viewer *vw, int side, const float *err_top);
void viewer_display_teardown(viewer *vw);

/* viewer_ref.c: the live error: the reference (cache or worker thread),
 * the metrics against it (the bench's), the signed error images. */
void viewer_ref_init(viewer *vw);
void viewer_ref_poll(viewer *vw);
void viewer_ref_metrics(viewer *vw);
bool viewer_ref_pending(const viewer *vw);
void viewer_ref_shutdown(viewer *vw);

/* viewer_path.c: the scene's camera path, played at real time. */
void viewer_path_init(viewer *vw);
void viewer_path_step(viewer *vw, unsigned changed);
void viewer_path_pause(viewer *vw);

/* viewer_args.c: the command line. */
int viewer_parse_args(int argc, char **argv, view_opts *o);

/* viewer_state.c: the state JSON and the screenshots. */
bool viewer_save_state(const viewer *vw, const char *path, char *err, size_t n);
bool viewer_save_picture(const viewer *vw, const char *path, char *err,
                         size_t n);
bool viewer_save_window(const char *path, int w, int h, char *err, size_t n);
void viewer_save_numbered(viewer *vw);

#endif
