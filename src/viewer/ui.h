/* ui.h - the viewer's control panel: Dear ImGui (Debian's libimgui, its
 * GLFW and OpenGL 3 backends) behind a C face; all C++ is in ui.cpp.
 * Prefix `ui_`. */
#ifndef CURVAO_UI_H
#define CURVAO_UI_H

#include "curvao.h"

#include <stdbool.h>

#ifdef __cplusplus
extern "C" {
#endif

typedef struct GLFWwindow GLFWwindow;

/* What the picture shows (docs/DESIGN.md section 14): render's
 * shaded.png, its ao.png, a principal curvature (curv_debug.frag) or the
 * signed error AO - reference, the last two in a diverging colour map. */
enum {
    UI_DISPLAY_SHADED = 0,
    UI_DISPLAY_AO,
    UI_DISPLAY_K1,
    UI_DISPLAY_K2,
    UI_DISPLAY_ERROR,
    UI_DISPLAY_COUNT_
};

/* The live error against the ray-traced reference (viewer_ref.c). */
typedef struct ui_error {
    bool on;          /* the panel's "live error" (or the error display) */
    double progress;  /* tracing: 0..1; < 0 not tracing */
    bool have;        /* a reference for this view and R is ready */
    double rmse[2];   /* geometry pixels, method A and (split) B */
    double edge[2];   /* the bench's edge band (BENCH_EDGE_BAND_PX) */
    char status[320]; /* where the reference came from */
} ui_error;

/* The scene's "camera_path" (viewer_path.c): played at real time. */
typedef struct ui_path {
    bool has;       /* the scene has one (else no widgets) */
    float duration; /* seconds */
    float t;        /* seconds along it */
    bool playing;
} ui_path;

/* What the panel shows and edits. */
typedef struct ui_model {
    cao_desc desc; /* method and knobs as stored (0 = default) */
    float radius;  /* AO radius R, world units */
    float radius_lo, radius_hi;
    int display;      /* UI_DISPLAY_* */
    float curv_range; /* |kappa| at the ends of the colour map, 1/world */
    float err_range;  /* |AO - reference| at the ends of the colour map */
    bool split;       /* split-screen compare: desc left, desc_b right */
    cao_desc desc_b;
    float divider; /* the split's x, 0..1 of the width */
    ui_error error;
    ui_path path;
    double ao_ms; /* median AO pass, ms (glFinish timing) */
    double fps;
    int ao_runs;         /* AO passes run so far */
    int gbuf_runs;       /* G-buffer redraws so far */
    const char *message; /* last status line ("" none) */
} ui_model;

/* Bits ui_frame returns. */
enum {
    UI_CHANGED_METHOD = 1, /* desc.method or a knob */
    UI_CHANGED_RADIUS = 2,
    UI_CHANGED_DISPLAY = 4,
    UI_SAVE = 8,
    UI_CHANGED_SPLIT = 16, /* split on/off, desc_b or one of its knobs */
    UI_CHANGED_ERROR = 32, /* live error on/off */
    UI_CHANGED_PATH = 64,  /* the path's time slider, play / pause */
};

/* The T_h slider's two faces (docs/DESIGN.md section 14): world units,
 * or a fraction of R (stored as world units, the knob's unit). Both the
 * panel and the test mode's --t-h-fraction go through these. */
bool ui_set_t_h(cao_desc *d, float t_h);
bool ui_set_t_h_fraction(cao_desc *d, float radius, float fraction);

/* Installs ImGui's callbacks on win (chaining to those already set). */
bool ui_init(GLFWwindow *win);
void ui_shutdown(void);
/* Builds the panel for this frame; returns UI_CHANGED_* bits. */
unsigned ui_frame(ui_model *m);
/* Draws the panel into the bound (default) framebuffer. */
void ui_draw(void);
bool ui_wants_mouse(void);
bool ui_wants_keyboard(void);

#ifdef __cplusplus
}
#endif

#endif
