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

enum { UI_DISPLAY_SHADED = 0, UI_DISPLAY_AO = 1 };

/* What the panel shows and edits. */
typedef struct ui_model {
    cao_desc desc; /* method and knobs as stored (0 = default) */
    float radius;  /* AO radius R, world units */
    float radius_lo, radius_hi;
    int display;  /* UI_DISPLAY_* */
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
};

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
