/* viewer_camera.c - the viewer's camera: orbit angles about the scene
 * camera's target, pan and zoom, and the GLFW input that drives them (the
 * wheel and keys by callback, ImGui chaining to these; buttons polled). */
#include "viewer_internal.h"

#include <math.h>

/* ---- camera ------------------------------------------------------------- */

static void sub3(const float a[3], const float b[3], float o[3])
{
    for (int i = 0; i < 3; i++)
        o[i] = a[i] - b[i];
}
static float len3(const float a[3])
{
    return sqrtf(a[0] * a[0] + a[1] * a[1] + a[2] * a[2]);
}
static void cross3(const float a[3], const float b[3], float o[3])
{
    o[0] = a[1] * b[2] - a[2] * b[1];
    o[1] = a[2] * b[0] - a[0] * b[2];
    o[2] = a[0] * b[1] - a[1] * b[0];
}
static void norm3(float a[3])
{
    float l = len3(a);
    for (int i = 0; l > 0 && i < 3; i++)
        a[i] /= l;
}

/* Orbit angles from the scene's eye and target (about world y). */
void viewer_camera_to_orbit(viewer *vw)
{
    float d[3];
    sub3(vw->s.camera.eye, vw->s.camera.target, d);
    vw->dist = len3(d);
    vw->pitch = asinf(fmaxf(-1.0f, fminf(1.0f, d[1] / vw->dist)));
    vw->yaw = atan2f(d[0], d[2]);
}

static void orbit_to_camera(viewer *vw)
{
    scene_camera *c = &vw->s.camera;
    float cp = cosf(vw->pitch);
    c->eye[0] = c->target[0] + vw->dist * cp * sinf(vw->yaw);
    c->eye[1] = c->target[1] + vw->dist * sinf(vw->pitch);
    c->eye[2] = c->target[2] + vw->dist * cp * cosf(vw->yaw);
    c->up[0] = 0;
    c->up[1] = 1;
    c->up[2] = 0;
    vw->gbuf_dirty = true;
}

void viewer_orbit(viewer *vw, double dx, double dy)
{
    vw->yaw -= (float)dx * 0.01f;
    vw->pitch += (float)dy * 0.01f;
    vw->pitch = fmaxf(-1.55f, fminf(1.55f, vw->pitch));
    orbit_to_camera(vw);
}

static void pan(viewer *vw, double dx, double dy)
{
    scene_camera *c = &vw->s.camera;
    float f[3], r[3], u[3];
    sub3(c->target, c->eye, f);
    norm3(f);
    cross3(f, c->up, r);
    norm3(r);
    cross3(r, f, u);
    /* one pixel at the target's distance */
    float px = 2.0f * vw->dist *
               tanf(c->fov_y_deg * 0.5f * 3.14159265f / 180.0f) /
               (float)vw->o.height;
    for (int i = 0; i < 3; i++) {
        float m = (-(float)dx * r[i] + (float)dy * u[i]) * px;
        c->target[i] += m;
        c->eye[i] += m;
    }
    vw->gbuf_dirty = true;
}

static void zoom(viewer *vw, double steps)
{
    vw->dist *= powf(0.9f, (float)steps);
    vw->dist = fmaxf(vw->dist, 2.0f * vw->s.camera.near_z);
    orbit_to_camera(vw);
}

/* ---- GLFW callbacks (ImGui chains to these) ---------------------------- */

void viewer_on_scroll(GLFWwindow *w, double xo, double yo)
{
    (void)xo;
    viewer *vw = glfwGetWindowUserPointer(w);
    if (!ui_wants_mouse())
        vw->scroll += yo;
}

void viewer_on_key(GLFWwindow *w, int key, int scancode, int action, int mods)
{
    (void)scancode;
    (void)mods;
    viewer *vw = glfwGetWindowUserPointer(w);
    if (action != GLFW_PRESS || ui_wants_keyboard())
        return;
    if (key == GLFW_KEY_F12 || key == GLFW_KEY_S)
        vw->want_save = true;
    else if (key == GLFW_KEY_A)
        vw->want_ao_toggle = true;
    else if (key == GLFW_KEY_P)
        vw->want_play_toggle = true;
    else if (key == GLFW_KEY_ESCAPE || key == GLFW_KEY_Q)
        glfwSetWindowShouldClose(w, GLFW_TRUE);
}

/* A left press within a few pixels of the split's divider line grabs it. */
static bool on_divider(const viewer *vw, double x, int button)
{
    int w, h;
    glfwGetWindowSize(vw->win, &w, &h);
    return vw->ui.split && button == GLFW_MOUSE_BUTTON_LEFT &&
           fabs(x - (double)vw->ui.divider * (double)w) <= 6.0;
}

static void drag_divider(viewer *vw, double x)
{
    int w, h;
    glfwGetWindowSize(vw->win, &w, &h);
    float d = w > 0 ? (float)(x / w) : 0.5f;
    d = fmaxf(0.0f, fminf(1.0f, d));
    if (d != vw->ui.divider) {
        vw->ui.divider = d;
        vw->pic_dirty = true; /* the composite only: both AO are kept */
    }
}

void viewer_handle_mouse(viewer *vw)
{
    double x, y;
    glfwGetCursorPos(vw->win, &x, &y);
    double dx = x - vw->mouse_x, dy = y - vw->mouse_y;
    vw->mouse_x = x;
    vw->mouse_y = y;
    int pressed = -1;
    for (int b = GLFW_MOUSE_BUTTON_LEFT; b <= GLFW_MOUSE_BUTTON_MIDDLE; b++)
        if (glfwGetMouseButton(vw->win, b) == GLFW_PRESS)
            pressed = b;
    if (pressed < 0) {
        vw->button = -1;
    } else if (vw->button < 0) {
        /* a drag starts outside the panel, or not at all; motion before
           the press is not part of it */
        vw->button = ui_wants_mouse()             ? -2
                     : on_divider(vw, x, pressed) ? VIEW_DRAG_DIVIDER
                                                  : pressed;
        dx = dy = 0;
    }
    if (vw->button == VIEW_DRAG_DIVIDER) {
        drag_divider(vw, x);
    } else if (vw->button == GLFW_MOUSE_BUTTON_LEFT && (dx != 0 || dy != 0))
        viewer_orbit(vw, dx, dy);
    else if (vw->button > 0 && (dx != 0 || dy != 0))
        pan(vw, dx, dy);
    if (vw->scroll != 0) {
        viewer_path_pause(vw);
        zoom(vw, vw->scroll);
        vw->scroll = 0;
    }
}
