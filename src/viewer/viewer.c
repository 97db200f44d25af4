/* viewer.c - see viewer.h. One GLFW window (GL 4.5 core); the scene's
 * G-buffer through the gpu wing, AO through curvao.h alone (cao_create,
 * cao_render, cao_output_texture, the method and knob tables), the gpu
 * wing's composite (shade.frag) into a kept RGBA16F picture that is blitted
 * to the window under the control panel.
 *
 * Redraw only what changed: camera motion redraws the G-buffer, then AO and
 * composite; a knob or R change re-runs only cao_render and the composite on
 * the kept G-buffer; a display change only the composite; otherwise the kept
 * picture is blitted and the panel drawn. */
#include "viewer.h"

#include "cao_gl.h"
#include "curvao.h"
#include "glh.h"
#include "gpu_shaders.h"
#include "img.h"
#include "pipeline.h"
#include "scene.h"
#include "ui.h"
#include "util.h"

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

#include <cjson/cJSON.h>
#include <getopt.h>
#include <libgen.h>
#include <limits.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define VIEW_TIMING_FRAMES 30
#define VIEW_OK 0
#define VIEW_FAILED 1
#define VIEW_USAGE 2

static const char k_usage[] =
    "usage: curvao view --scene FILE [options]\n"
    "\n"
    "An interactive window (GLFW, OpenGL 4.5 core): the shaded scene with AO\n"
    "through the library, and a control panel (method, its knobs, R, display,\n"
    "AO-pass ms and fps).\n"
    "\n"
    "  --scene FILE        scene file (JSON, schema in README.md)\n"
    "  --state FILE        start from a state saved by the viewer (a scene\n"
    "                      file with the camera and \"ao.method\"); same as\n"
    "                      --scene\n"
    "  --size WxH          picture size (default 960x540)\n"
    "  --method SPEC       AO method (default: the scene's \"ao.method\", "
    "else\n"
    "                      curv); as `curvao render --help` lists\n"
    "  --display MODE      shaded (default: Lambert x AO, as render's\n"
    "                      shaded.png) or ao (AO only, as render's ao.png)\n"
    "  --save PREFIX       where F12 / S saves: PREFIX-N.png and "
    "PREFIX-N.json\n"
    "                      (default curvao-view)\n"
    "\n"
    "mouse: left drag orbits around the camera target, right or middle drag\n"
    "pans, the wheel zooms. keys: F12 or S saves the picture and the state\n"
    "(`curvao render --scene PREFIX-N.json --size WxH` reproduces it), A\n"
    "toggles AO only / shaded, Escape or Q closes.\n"
    "\n"
    "test mode (no input needed):\n"
    "  --frames N          draw N frames, then exit 0\n"
    "  --screenshot FILE   at exit, write the picture (PNG, no panel)\n"
    "  --save-state FILE   at exit, write the state (scene JSON)\n"
    "  --window-shot FILE  at exit, write the window with the panel (PNG)\n"
    "  --stats             at exit, print frames, fps and AO-pass ms\n"
    "  --animate WHAT      every frame, as a user would: knob (moves R a\n"
    "                      little, as a dragged slider does: cao_create, the\n"
    "                      AO pass and the composite on the kept G-buffer),\n"
    "                      still (the AO pass and composite again on the\n"
    "                      same context: a knob change without cao_create)\n"
    "                      or orbit (turns the camera: the G-buffer too);\n"
    "                      prints fps and AO-pass ms at exit\n";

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
static void camera_to_orbit(viewer *vw)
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

static void orbit(viewer *vw, double dx, double dy)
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

static void on_scroll(GLFWwindow *w, double xo, double yo)
{
    (void)xo;
    viewer *vw = glfwGetWindowUserPointer(w);
    if (!ui_wants_mouse())
        vw->scroll += yo;
}

static void on_key(GLFWwindow *w, int key, int scancode, int action, int mods)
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
    else if (key == GLFW_KEY_ESCAPE || key == GLFW_KEY_Q)
        glfwSetWindowShouldClose(w, GLFW_TRUE);
}

static void handle_mouse(viewer *vw)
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
        vw->button = ui_wants_mouse() ? -2 : pressed;
        dx = dy = 0;
    }
    if (vw->button == GLFW_MOUSE_BUTTON_LEFT && (dx != 0 || dy != 0))
        orbit(vw, dx, dy);
    else if (vw->button > 0 && (dx != 0 || dy != 0))
        pan(vw, dx, dy);
    if (vw->scroll != 0) {
        zoom(vw, vw->scroll);
        vw->scroll = 0;
    }
}

/* ---- AO, G-buffer, picture ---------------------------------------------- */

static void *gl_loader(const char *name)
{
    return (void *)glfwGetProcAddress(name);
}

/* The AO context for the panel's desc and R: cao_create (programs built,
 * and llvmpipe compiles them again at their first draw), or one of the last
 * VIEW_AO_CACHE contexts when the desc is one seen before (an integer slider
 * dragged back and forth, a method flipped and back). */
static bool make_ao(viewer *vw)
{
    cao_desc d;
    memset(&d, 0, sizeof d);
    d = vw->ui.desc;
    d.width = vw->o.width;
    d.height = vw->o.height;
    d.radius = vw->ui.radius;
    d.get_proc_address = gl_loader;
    vw->tick++;
    vw->ao_dirty = true;
    ao_slot *lru = &vw->cache[0];
    for (int i = 0; i < VIEW_AO_CACHE; i++) {
        ao_slot *sl = &vw->cache[i];
        if (sl->ao && memcmp(&sl->desc, &d, sizeof d) == 0) {
            sl->used = vw->tick;
            vw->ao = sl->ao;
            vw->ao_cache_hits++;
            return true;
        }
        if (sl->used < lru->used)
            lru = sl;
    }
    cao_destroy(lru->ao);
    memset(lru, 0, sizeof *lru);
    vw->ao = NULL;
    cao_context *ao = NULL;
    if (cao_create(&d, &ao) != CAO_OK) {
        snprintf(vw->message, sizeof vw->message, "cao_create: %s",
                 cao_last_error(ao));
        cao_destroy(ao);
        return false;
    }
    lru->desc = d;
    lru->ao = ao;
    lru->used = vw->tick;
    vw->ao = ao;
    vw->message[0] = '\0';
    return true;
}

/* The G-buffer; with per-vertex curvature when the method reads it. */
static bool make_view(viewer *vw, char *err, size_t n)
{
    bool mesh = vw->ui.desc.source == CAO_SOURCE_TEXTURE;
    /* per-vertex curvature is smoothed at a fraction of R: recomputed when
       R changes, as `render` of the saved state would */
    if (vw->have_view && (vw->v.vertex_curvature != NULL) == mesh &&
        (!mesh || vw->view_radius == vw->ui.radius))
        return true;
    vw->view_radius = vw->ui.radius;
    if (vw->have_view)
        pipe_view_destroy(&vw->v);
    vw->have_view = false;
    vw->s.ao_radius = vw->ui.radius;
    float smooth =
        mesh ? (vw->method.smooth >= 0 ? vw->method.smooth : 0.25f) : -1.0f;
    if (!pipe_view_create(&vw->s, vw->o.width, vw->o.height, true, smooth,
                          &vw->v, err, n))
        return false;
    vw->have_view = true;
    vw->gbuf_dirty = true;
    return true;
}

static double median_ms(const viewer *vw)
{
    double t[VIEW_TIMING_FRAMES];
    int n = vw->ao_n;
    memcpy(t, vw->ao_ms, sizeof t);
    for (int i = 1; i < n; i++)
        for (int j = i; j > 0 && t[j - 1] > t[j]; j--) {
            double x = t[j];
            t[j] = t[j - 1];
            t[j - 1] = x;
        }
    return n ? (n % 2 ? t[n / 2] : 0.5 * (t[n / 2 - 1] + t[n / 2])) : 0;
}

static void redraw(viewer *vw)
{
    if (vw->gbuf_dirty) {
        scene_view_matrix(&vw->s.camera, vw->v.view);
        gbuf_draw(&vw->v.gbuffer, vw->v.view, vw->v.proj);
        vw->ui.gbuf_runs++;
        vw->gbuf_dirty = false;
        vw->ao_dirty = true;
    }
    if (vw->ao_dirty && vw->ao) {
        cao_frame f = pipe_frame(&vw->v);
        glFinish();
        double t0 = util_now_s();
        cao_result r = cao_render(vw->ao, &f);
        glFinish();
        double ms = 1e3 * (util_now_s() - t0);
        if (r != CAO_OK)
            snprintf(vw->message, sizeof vw->message, "cao_render: %s",
                     cao_last_error(vw->ao));
        vw->ao_ms[vw->ao_i] = ms;
        vw->ao_i = (vw->ao_i + 1) % VIEW_TIMING_FRAMES;
        if (vw->ao_n < VIEW_TIMING_FRAMES)
            vw->ao_n++;
        vw->ui.ao_ms = median_ms(vw);
        vw->ui.ao_runs++;
        vw->pic_dirty = true;
    }
    vw->ao_dirty = false;
    if (vw->pic_dirty) {
        GLuint ao_tex = vw->ao ? cao_output_texture(vw->ao) : 0;
        bool ao_only = vw->ui.display == UI_DISPLAY_AO && ao_tex;
        GLuint p = ao_only ? vw->aoview_prog : vw->shade_prog;
        glBindFramebuffer(GL_FRAMEBUFFER, vw->pic_fbo);
        glViewport(0, 0, vw->o.width, vw->o.height);
        glDisable(GL_DEPTH_TEST);
        glDisable(GL_BLEND);
        glDisable(GL_SCISSOR_TEST);
        glUseProgram(p);
        GLint loc = glGetUniformLocation(p, "u_size");
        if (loc >= 0)
            glProgramUniform2i(p, loc, vw->o.width, vw->o.height);
        const GLuint units[4] = {vw->v.gbuffer.depth_tex,
                                 vw->v.gbuffer.normal_tex,
                                 vw->v.gbuffer.albedo_tex, ao_tex};
        for (GLuint u = 0; u < 4; u++)
            glBindTextureUnit(u, units[u]);
        glBindVertexArray(vw->vao);
        glDrawArrays(GL_TRIANGLES, 0, 3);
        glBindVertexArray(0);
        glUseProgram(0);
        vw->pic_dirty = false;
    }
}

/* ---- state and screenshot ---------------------------------------------- */

/* The panel's method as a spec the pipeline parses back ("curv:step=auto"). */
static void method_spec(const viewer *vw, char *out, size_t n)
{
    const cao_desc *d = &vw->ui.desc;
    const cao_method_info *mi = cao_method_info_of(d->method);
    snprintf(out, n, "%s", mi ? mi->name : "curv");
    char sep = ':';
    for (int k = 0; mi && k < CAO_KNOB_COUNT_; k++) {
        if (!(mi->knobs & (1u << k)))
            continue;
        const cao_knob_info *ki = cao_knob_info_of((cao_knob)k);
        double v = cao_knob_get(d, (cao_knob)k);
        if (v == 0)
            continue; /* the default */
        char val[48];
        if (k == CAO_KNOB_SOURCE)
            snprintf(val, sizeof val, "%s",
                     v == CAO_SOURCE_TEXTURE ? "mesh" : "screen");
        else if (ki->names)
            snprintf(val, sizeof val, "%s", ki->names[(int)v - 1]);
        else if (ki->special_word && v == ki->special_value)
            snprintf(val, sizeof val, "%s", ki->special_word);
        else if (ki->zero_stored_as != 0 && v == ki->zero_stored_as)
            snprintf(val, sizeof val, "0");
        else if (ki->is_integer)
            snprintf(val, sizeof val, "%d", (int)v);
        else
            snprintf(val, sizeof val, "%.9g", v);
        size_t l = strlen(out);
        snprintf(out + l, n - l, "%c%s=%s", sep, ki->key, val);
        sep = ',';
    }
    if (d->source == CAO_SOURCE_TEXTURE && vw->method.smooth >= 0) {
        size_t l = strlen(out);
        snprintf(out + l, n - l, ",smooth=%.9g", (double)vw->method.smooth);
    }
}

static cJSON *vec3_json(const float v[3])
{
    cJSON *a = cJSON_CreateArray();
    for (int i = 0; i < 3; i++)
        cJSON_AddItemToArray(a, cJSON_CreateNumber((double)v[i]));
    return a;
}

static char *read_text(const char *path)
{
    FILE *f = fopen(path, "rb");
    if (!f)
        return NULL;
    fseek(f, 0, SEEK_END);
    long n = ftell(f);
    fseek(f, 0, SEEK_SET);
    char *buf = n >= 0 ? malloc((size_t)n + 1) : NULL;
    if (buf && fread(buf, 1, (size_t)n, f) != (size_t)n) {
        free(buf);
        buf = NULL;
    }
    if (buf)
        buf[n] = '\0';
    fclose(f);
    return buf;
}

/* The scene file with the current camera, R and method: same schema, so
 * `curvao render --scene FILE` reproduces the picture. Relative mesh paths
 * become absolute (the state may be saved elsewhere). */
static bool save_state(const viewer *vw, const char *path, char *err, size_t n)
{
    char *text = read_text(vw->o.scene);
    cJSON *root = text ? cJSON_Parse(text) : NULL;
    free(text);
    if (!root) {
        snprintf(err, n, "%s: cannot re-read the scene", vw->o.scene);
        return false;
    }
    const scene_camera *c = &vw->s.camera;
    cJSON *cam = cJSON_CreateObject();
    cJSON_AddItemToObject(cam, "eye", vec3_json(c->eye));
    cJSON_AddItemToObject(cam, "target", vec3_json(c->target));
    cJSON_AddItemToObject(cam, "up", vec3_json(c->up));
    cJSON_AddNumberToObject(cam, "fov_y_deg", (double)c->fov_y_deg);
    cJSON_AddNumberToObject(cam, "near", (double)c->near_z);
    cJSON_AddNumberToObject(cam, "far", (double)c->far_z);
    cJSON_ReplaceItemInObject(root, "camera", cam);
    char spec[200];
    method_spec(vw, spec, sizeof spec);
    cJSON *ao = cJSON_CreateObject();
    cJSON_AddNumberToObject(ao, "radius", (double)vw->ui.radius);
    cJSON_AddStringToObject(ao, "method", spec);
    cJSON_ReplaceItemInObject(root, "ao", ao);
    char dir_buf[PATH_MAX];
    snprintf(dir_buf, sizeof dir_buf, "%s", vw->o.scene);
    const char *dir = dirname(dir_buf);
    cJSON *objs = cJSON_GetObjectItemCaseSensitive(root, "objects");
    cJSON *o;
    cJSON_ArrayForEach(o, objs)
    {
        cJSON *p = cJSON_GetObjectItemCaseSensitive(o, "path");
        if (!cJSON_IsString(p) || p->valuestring[0] == '/')
            continue;
        char joined[PATH_MAX * 2], abs_path[PATH_MAX];
        snprintf(joined, sizeof joined, "%s/%s", dir, p->valuestring);
        if (realpath(joined, abs_path))
            cJSON_ReplaceItemInObject(o, "path", cJSON_CreateString(abs_path));
    }
    char *out = cJSON_Print(root);
    cJSON_Delete(root);
    if (!out) {
        snprintf(err, n, "out of memory");
        return false;
    }
    char tmp[PATH_MAX + 8];
    snprintf(tmp, sizeof tmp, "%s.tmp", path);
    FILE *f = fopen(tmp, "wb");
    bool ok = f && fputs(out, f) >= 0 && fputc('\n', f) != EOF;
    ok = f && fclose(f) == 0 && ok;
    ok = ok && rename(tmp, path) == 0;
    free(out);
    if (!ok) {
        remove(tmp);
        snprintf(err, n, "%s: cannot write", path);
    }
    return ok;
}

/* The kept picture (no panel), top row first, as `render` writes it. */
static bool save_picture(const viewer *vw, const char *path, char *err,
                         size_t n)
{
    int w = vw->o.width, h = vw->o.height;
    float *rgb = malloc((size_t)w * (size_t)h * 3 * sizeof *rgb);
    if (!rgb) {
        snprintf(err, n, "out of memory");
        return false;
    }
    glh_read_texture(vw->pic_tex, GL_RGB, w, h, 3, rgb);
    size_t row = (size_t)w * 3;
    for (int y = 0; y < h / 2; y++)
        for (size_t i = 0; i < row; i++) {
            float *a = rgb + row * (size_t)y + i,
                  *b = rgb + row * (size_t)(h - 1 - y) + i;
            float t = *a;
            *a = *b;
            *b = t;
        }
    bool ok = img_write(path, w, h, 3, rgb, err, n);
    free(rgb);
    return ok;
}

/* The back buffer (picture and panel), before the swap. */
static bool save_window(const char *path, int w, int h, char *err, size_t n)
{
    float *rgb = malloc((size_t)w * (size_t)h * 3 * sizeof *rgb);
    if (!rgb) {
        snprintf(err, n, "out of memory");
        return false;
    }
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadPixels(0, 0, w, h, GL_RGB, GL_FLOAT, rgb);
    size_t row = (size_t)w * 3;
    for (int y = 0; y < h / 2; y++)
        for (size_t i = 0; i < row; i++) {
            float *a = rgb + row * (size_t)y + i,
                  *b = rgb + row * (size_t)(h - 1 - y) + i;
            float t = *a;
            *a = *b;
            *b = t;
        }
    bool ok = img_write(path, w, h, 3, rgb, err, n);
    free(rgb);
    return ok;
}

static void save_numbered(viewer *vw)
{
    char png[PATH_MAX], json[PATH_MAX], err[1024];
    vw->save_count++;
    snprintf(png, sizeof png, "%s-%d.png", vw->o.save_prefix, vw->save_count);
    snprintf(json, sizeof json, "%s-%d.json", vw->o.save_prefix,
             vw->save_count);
    if (save_picture(vw, png, err, sizeof err) &&
        save_state(vw, json, err, sizeof err))
        snprintf(vw->message, sizeof vw->message, "saved %.240s and %.240s",
                 png, json);
    else
        snprintf(vw->message, sizeof vw->message, "save failed: %.400s", err);
    fprintf(stderr, "curvao view: %s\n", vw->message);
}

/* ---- set-up and loop ---------------------------------------------------- */

static int parse_args(int argc, char **argv, view_opts *o)
{
    static const struct option longs[] = {
        {"scene", required_argument, NULL, 's'},
        {"state", required_argument, NULL, 't'},
        {"size", required_argument, NULL, 'z'},
        {"method", required_argument, NULL, 'm'},
        {"save", required_argument, NULL, 'p'},
        {"frames", required_argument, NULL, 'f'},
        {"screenshot", required_argument, NULL, 'c'},
        {"save-state", required_argument, NULL, 'j'},
        {"animate", required_argument, NULL, 'a'},
        {"display", required_argument, NULL, 'd'},
        {"window-shot", required_argument, NULL, 'w'},
        {"stats", no_argument, NULL, 'S'},
        {"help", no_argument, NULL, 'h'},
        {NULL, 0, NULL, 0}};
    memset(o, 0, sizeof *o);
    o->width = 960;
    o->height = 540;
    o->save_prefix = "curvao-view";
    int c;
    optind = 1;
    while ((c = getopt_long(argc, argv, "", longs, NULL)) != -1) {
        switch (c) {
        case 's':
        case 't': o->scene = optarg; break;
        case 'm': o->method = optarg; break;
        case 'p': o->save_prefix = optarg; break;
        case 'c': o->screenshot = optarg; break;
        case 'j': o->save_state = optarg; break;
        case 'w': o->window_shot = optarg; break;
        case 'S': o->stats = true; break;
        case 'h': fputs(k_usage, stdout); return -1;
        case 'z':
            if (!util_parse_size(optarg, &o->width, &o->height)) {
                fprintf(stderr,
                        "curvao view: --size: expected WxH, got \"%s\"\n",
                        optarg);
                return VIEW_USAGE;
            }
            break;
        case 'f': {
            char *end;
            long n = strtol(optarg, &end, 10);
            if (*end || n < 1 || n > 1000000) {
                fprintf(stderr,
                        "curvao view: --frames: expected 1..1000000, got "
                        "\"%s\"\n",
                        optarg);
                return VIEW_USAGE;
            }
            o->frames = (int)n;
            break;
        }
        case 'd':
            if (strcmp(optarg, "shaded") == 0)
                o->display = UI_DISPLAY_SHADED;
            else if (strcmp(optarg, "ao") == 0)
                o->display = UI_DISPLAY_AO;
            else {
                fprintf(stderr,
                        "curvao view: --display: expected shaded or ao, got "
                        "\"%s\"\n",
                        optarg);
                return VIEW_USAGE;
            }
            break;
        case 'a':
            if (strcmp(optarg, "knob") == 0)
                o->anim = ANIM_KNOB;
            else if (strcmp(optarg, "still") == 0)
                o->anim = ANIM_STILL;
            else if (strcmp(optarg, "orbit") == 0)
                o->anim = ANIM_ORBIT;
            else {
                fprintf(stderr,
                        "curvao view: --animate: expected knob, still or "
                        "orbit, got "
                        "\"%s\"\n",
                        optarg);
                return VIEW_USAGE;
            }
            break;
        default: fputs(k_usage, stderr); return VIEW_USAGE;
        }
    }
    if (!o->scene || optind < argc) {
        fprintf(stderr, "curvao view: %s\n",
                optind < argc ? "unexpected argument"
                              : "--scene (or --state) is required");
        fputs(k_usage, stderr);
        return VIEW_USAGE;
    }
    return VIEW_OK;
}

static bool gl_setup(viewer *vw, char *err, size_t n)
{
    const char *missing = NULL;
    if (!cao__gl_load(gl_loader, &missing)) {
        snprintf(err, n, "OpenGL function %s is missing", missing);
        return false;
    }
    vw->blit = (void (*)(GLuint, GLuint, GLint, GLint, GLint, GLint, GLint,
                         GLint, GLint, GLint, GLbitfield,
                         GLenum))glfwGetProcAddress("glBlitNamedFramebuffer");
    if (!vw->blit) {
        snprintf(err, n, "OpenGL function glBlitNamedFramebuffer is missing");
        return false;
    }
    vw->shade_prog =
        glh_program(gpu_shader_find, "fullscreen.vert", "shade.frag",
                    "#define CAO_SHADE_AO 1\n", err, n);
    vw->aoview_prog = vw->shade_prog
                          ? glh_program(gpu_shader_find, "fullscreen.vert",
                                        "view_ao.frag", NULL, err, n)
                          : 0;
    if (!vw->aoview_prog)
        return false;
    vw->vao = glh_empty_vao();
    vw->pic_tex = glh_texture(GL_RGBA16F, vw->o.width, vw->o.height);
    vw->pic_fbo = glh_framebuffer(&vw->pic_tex, 1, 0, err, n);
    return vw->pic_fbo != 0;
}

static void gl_teardown(viewer *vw)
{
    for (int i = 0; i < VIEW_AO_CACHE; i++)
        cao_destroy(vw->cache[i].ao);
    memset(vw->cache, 0, sizeof vw->cache);
    vw->ao = NULL;
    if (vw->have_view)
        pipe_view_destroy(&vw->v);
    vw->have_view = false;
    if (vw->pic_fbo)
        glDeleteFramebuffers(1, &vw->pic_fbo);
    if (vw->pic_tex)
        glDeleteTextures(1, &vw->pic_tex);
    if (vw->vao)
        glDeleteVertexArrays(1, &vw->vao);
    if (vw->shade_prog)
        glDeleteProgram(vw->shade_prog);
    if (vw->aoview_prog)
        glDeleteProgram(vw->aoview_prog);
}

/* Returns the UI_CHANGED_* bits a user's edit would give. */
static unsigned animate(viewer *vw, int frame)
{
    if (vw->o.anim == ANIM_KNOB) {
        /* R back and forth by +-10 %, as a dragged slider does */
        float base = vw->ui.radius_lo * 10.0f;
        vw->ui.radius = base * (1.0f + 0.1f * sinf(0.2f * (float)frame));
        return UI_CHANGED_RADIUS; /* the panel's path: view, then AO */
    } else if (vw->o.anim == ANIM_STILL) {
        vw->ao_dirty = true; /* same context: the AO pass + composite only */
    } else if (vw->o.anim == ANIM_ORBIT) {
        orbit(vw, 4.0, 0.0);
    }
    return 0;
}

static void print_anim_report(const viewer *vw)
{
    double dt = util_now_s() - vw->anim_t0;
    if (vw->anim_frames < 1 || dt <= 0)
        return;
    printf("view: renderer %s\n", (const char *)glGetString(GL_RENDERER));
    printf("view: %s at %dx%d: %d frames in %.2f s = %.1f fps; AO pass "
           "median %.2f ms (last %d); AO runs %d, G-buffer draws %d, AO "
           "contexts reused %d\n",
           vw->o.anim == ANIM_KNOB    ? "knob"
           : vw->o.anim == ANIM_STILL ? "still"
           : vw->o.anim == ANIM_ORBIT ? "orbit"
                                      : "session",
           vw->o.width, vw->o.height, vw->anim_frames, dt, vw->anim_frames / dt,
           vw->ui.ao_ms, vw->ao_n, vw->ui.ao_runs, vw->ui.gbuf_runs,
           vw->ao_cache_hits);
}

static int run(viewer *vw)
{
    char err[2048] = "";
    if (!glfwInit()) {
        fprintf(stderr, "curvao view: cannot initialise GLFW (no display?)\n");
        return VIEW_FAILED;
    }
    glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 4);
    glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 5);
    glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
    glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
    glfwWindowHint(GLFW_RESIZABLE, GLFW_FALSE);
    vw->win =
        glfwCreateWindow(vw->o.width, vw->o.height, "curvao view", NULL, NULL);
    if (!vw->win) {
        fprintf(stderr, "curvao view: cannot open a GL 4.5 core window\n");
        glfwTerminate();
        return VIEW_FAILED;
    }
    glfwMakeContextCurrent(vw->win);
    glfwSwapInterval(vw->o.frames ? 0 : 1);
    glfwSetWindowUserPointer(vw->win, vw);
    glfwSetScrollCallback(vw->win, on_scroll);
    glfwSetKeyCallback(vw->win, on_key);
    bool ok = gl_setup(vw, err, sizeof err) && ui_init(vw->win);
    ok = ok && make_view(vw, err, sizeof err);
    if (ok && !make_ao(vw))
        snprintf(err, sizeof err, "%s", vw->message);
    ok = ok && vw->ao;
    glfwGetCursorPos(vw->win, &vw->mouse_x, &vw->mouse_y);
    vw->button = -1;
    vw->fps_t0 = util_now_s();
    vw->ui.message = vw->message;
    for (int frame = 0; ok && !glfwWindowShouldClose(vw->win); frame++) {
        if (vw->o.frames && frame >= vw->o.frames)
            break;
        /* Idle (nothing redrawn for a few frames, no button held): sleep
           until an event instead of spinning on a shared machine. */
        if (!vw->o.frames && vw->idle_frames > 3)
            glfwWaitEventsTimeout(0.5);
        else
            glfwPollEvents();
        if (frame == 1)
            vw->anim_t0 = util_now_s(); /* after the first (compiling) frame */
        unsigned ch = 0;
        if (frame >= 1) {
            ch = animate(vw, frame);
            vw->anim_frames++;
        }
        ch |= ui_frame(&vw->ui);
        if (ch & (UI_CHANGED_METHOD | UI_CHANGED_RADIUS)) {
            vw->s.ao_radius = vw->ui.radius;
            if (!(ok = make_view(vw, err, sizeof err)))
                break;
            make_ao(vw);
        }
        if (vw->want_ao_toggle) {
            vw->ui.display = vw->ui.display == UI_DISPLAY_AO ? UI_DISPLAY_SHADED
                                                             : UI_DISPLAY_AO;
            ch |= UI_CHANGED_DISPLAY;
            vw->want_ao_toggle = false;
        }
        if (ch & UI_CHANGED_DISPLAY)
            vw->pic_dirty = true;
        handle_mouse(vw);
        bool busy = ch || vw->gbuf_dirty || vw->ao_dirty || vw->pic_dirty ||
                    vw->button != -1 || vw->want_save || ui_wants_mouse() ||
                    ui_wants_keyboard();
        vw->idle_frames = busy ? 0 : vw->idle_frames + 1;
        redraw(vw);
        if ((ch & UI_SAVE) || vw->want_save) {
            save_numbered(vw);
            vw->want_save = false;
        }
        int fw, fh;
        glfwGetFramebufferSize(vw->win, &fw, &fh);
        glBindFramebuffer(GL_FRAMEBUFFER, 0);
        glViewport(0, 0, fw, fh);
        vw->blit(vw->pic_fbo, 0, 0, 0, vw->o.width, vw->o.height, 0, 0, fw, fh,
                 GL_COLOR_BUFFER_BIT, GL_NEAREST);
        ui_draw();
        if (vw->o.window_shot && vw->o.frames && frame == vw->o.frames - 1)
            ok = save_window(vw->o.window_shot, fw, fh, err, sizeof err);
        glfwSwapBuffers(vw->win);
        vw->fps_frames++;
        double now = util_now_s();
        if (now - vw->fps_t0 >= 0.5) {
            vw->ui.fps = vw->fps_frames / (now - vw->fps_t0);
            vw->fps_t0 = now;
            vw->fps_frames = 0;
        }
    }
    if (ok && (vw->o.anim != ANIM_NONE || vw->o.stats))
        print_anim_report(vw);
    if (ok && vw->o.screenshot)
        ok = save_picture(vw, vw->o.screenshot, err, sizeof err);
    if (ok && vw->o.save_state)
        ok = save_state(vw, vw->o.save_state, err, sizeof err);
    if (ok && glGetError() != GL_NO_ERROR) {
        snprintf(err, sizeof err, "a GL error was raised");
        ok = false;
    }
    ui_shutdown();
    gl_teardown(vw);
    glfwDestroyWindow(vw->win);
    glfwTerminate();
    if (!ok) {
        fprintf(stderr, "curvao view: %s\n", err[0] ? err : "failed");
        return VIEW_FAILED;
    }
    return VIEW_OK;
}

int viewer_main(int argc, char **argv)
{
    viewer *vw = calloc(1, sizeof *vw);
    if (!vw)
        return VIEW_FAILED;
    int rc = parse_args(argc, argv, &vw->o);
    if (rc != VIEW_OK) {
        free(vw);
        return rc < 0 ? VIEW_OK : rc;
    }
    scene_error se;
    if (!scene_load(vw->o.scene, &vw->s, &se)) {
        fprintf(stderr, "curvao view: %s\n", se.msg);
        free(vw);
        return VIEW_USAGE;
    }
    const char *spec = vw->o.method         ? vw->o.method
                       : vw->s.ao_method[0] ? vw->s.ao_method
                                            : "curv";
    char err[512];
    if (!pipe_parse_method(spec, &vw->method, err, sizeof err) ||
        vw->method.kind != PIPE_KIND_AO) {
        fprintf(stderr, "curvao view: %s\n",
                vw->method.kind != PIPE_KIND_AO ? "--method: raytrace is not "
                                                  "interactive"
                                                : err);
        scene_free(&vw->s);
        free(vw);
        return VIEW_USAGE;
    }
    vw->ui.desc = vw->method.desc;
    vw->ui.radius = vw->s.ao_radius;
    vw->ui.display = vw->o.display;
    vw->ui.radius_lo = vw->s.ao_radius / 10.0f;
    vw->ui.radius_hi = vw->s.ao_radius * 4.0f;
    camera_to_orbit(vw);
    rc = run(vw);
    scene_free(&vw->s);
    free(vw);
    return rc;
}
