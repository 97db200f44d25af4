/* viewer_internal.h - what the viewer's files share: the options, the
 * viewer's state, and the functions one file gives the others. Private to
 * src/viewer (viewer.h is the room's one public face). */
#ifndef CURVAO_VIEWER_INTERNAL_H
#define CURVAO_VIEWER_INTERNAL_H

#include "cao_gl.h"
#include "curvao.h"
#include "pipeline.h"
#include "scene.h"
#include "ui.h"

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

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
        *window_shot;
    int width, height, frames, display;
    bool stats;
    view_anim anim;
} view_opts;

#define VIEW_AO_CACHE 8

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
    ao_slot cache[VIEW_AO_CACHE];
    unsigned long tick;
    int ao_cache_hits;
    GLuint shade_prog, aoview_prog, vao, pic_tex, pic_fbo;
    /* not in the library's GL table: loaded here */
    void (*blit)(GLuint, GLuint, GLint, GLint, GLint, GLint, GLint, GLint,
                 GLint, GLint, GLbitfield, GLenum);
    bool gbuf_dirty, ao_dirty, pic_dirty;
    /* orbit about the target */
    float yaw, pitch, dist;
    double mouse_x, mouse_y;
    double scroll;
    int button; /* -1: none */
    bool want_save, want_ao_toggle;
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
bool viewer_make_view(viewer *vw, char *err, size_t n);
void viewer_redraw(viewer *vw);

/* viewer_state.c: the state JSON and the screenshots. */
bool viewer_save_state(const viewer *vw, const char *path, char *err, size_t n);
bool viewer_save_picture(const viewer *vw, const char *path, char *err,
                         size_t n);
bool viewer_save_window(const char *path, int w, int h, char *err, size_t n);
void viewer_save_numbered(viewer *vw);

#endif
