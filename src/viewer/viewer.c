/* viewer.c - see viewer.h: the options and the main loop. One GLFW window
 * (GL 4.5 core); the scene's G-buffer through the gpu wing, AO through curvao.h
 * alone (cao_create, cao_render, cao_output_texture, the method and knob
 * tables), the gpu wing's composite (shade.frag) into a kept RGBA8 picture
 * that is blitted to the window under the control panel.
 *
 * Redraw only what changed: camera motion redraws the G-buffer, then AO and
 * composite; a knob or R change re-runs only cao_render and the composite on
 * the kept G-buffer; a display change only the composite; otherwise the kept
 * picture is blitted and the panel drawn. The camera is in viewer_camera.c,
 * the GL side and the redraw in viewer_render.c, saving in viewer_state.c;
 * viewer_internal.h is what they share. */
#include "viewer.h"

#include "util.h"
#include "viewer_internal.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define VIEW_OK 0
#define VIEW_FAILED 1
#define VIEW_USAGE 2

/* Returns the UI_CHANGED_* bits a user's edit would give. */
static unsigned animate(viewer *vw, int frame)
{
    unsigned ch = 0;
    if (frame == 2 && !isnan(vw->o.t_h_frac)) {
        /* the T_h / R slider, moved as the panel moves it */
        ui_set_t_h_fraction(&vw->ui.desc, vw->ui.radius, vw->o.t_h_frac);
        ch |= UI_CHANGED_METHOD;
    }
    if (vw->o.anim == ANIM_KNOB) {
        /* R back and forth by +-10 %, as a dragged slider does */
        float base = vw->ui.radius_lo * 10.0f;
        vw->ui.radius = base * (1.0f + 0.1f * sinf(0.2f * (float)frame));
        ch |= UI_CHANGED_RADIUS; /* the panel's path: view, then AO */
    } else if (vw->o.anim == ANIM_STILL) {
        vw->ao_dirty = true; /* same context: the AO pass + composite only */
    } else if (vw->o.anim == ANIM_ORBIT) {
        viewer_orbit(vw, 4.0, 0.0);
    }
    return ch;
}

static void print_anim_report(const viewer *vw)
{
    double dt = util_now_s() - vw->anim_t0;
    if (vw->anim_frames < 1 || dt <= 0)
        return;
    printf("view: renderer %s\n", (const char *)glGetString(GL_RENDERER));
    printf("view: %s%s at %dx%d: %d frames in %.2f s = %.1f fps; AO pass "
           "median %.2f ms (last %d); AO runs %d, G-buffer draws %d, AO "
           "contexts reused %d\n",
           vw->o.anim == ANIM_KNOB    ? "knob"
           : vw->o.anim == ANIM_STILL ? "still"
           : vw->o.anim == ANIM_ORBIT ? "orbit"
                                      : "session",
           vw->ui.split ? " (split)" : "", vw->o.width, vw->o.height,
           vw->anim_frames, dt, vw->anim_frames / dt, vw->ui.ao_ms, vw->ao_n,
           vw->ui.ao_runs, vw->ui.gbuf_runs, vw->ao_cache_hits);
    /* what exists beyond the plain view: made only when used */
    printf("view: made: curvature pass %d, false colour %d, error textures "
           "%d, right AO context %d, reference jobs %d\n",
           vw->curv_prog != 0, vw->diverge_prog != 0,
           (vw->err_tex[0] != 0) + (vw->err_tex[1] != 0), vw->ao_b != NULL,
           vw->ref.jobs);
    if (vw->ui.path.has)
        printf("view: camera path at %.9g s of %.9g%s\n", (double)vw->ui.path.t,
               (double)vw->ui.path.duration,
               vw->ui.path.playing ? " (playing)" : "");
    const ui_error *e = &vw->ui.error;
    if (e->on)
        printf("view: live error: %s\n", e->status);
    if (e->on && e->have)
        printf("view: live error: rmse %.6f edge %.6f%s\n", e->rmse[0],
               e->edge[0], vw->ui.split ? " (left)" : "");
    if (e->on && e->have && vw->ui.split)
        printf("view: live error: rmse %.6f edge %.6f (right)\n", e->rmse[1],
               e->edge[1]);
}

/* What an edit in the panel (or a key) calls for; false on a fatal error. */
static bool apply_changes(viewer *vw, unsigned ch, char *err, size_t n)
{
    if (vw->want_ao_toggle) {
        vw->ui.display =
            vw->ui.display == UI_DISPLAY_AO ? UI_DISPLAY_SHADED : UI_DISPLAY_AO;
        ch |= UI_CHANGED_DISPLAY;
        vw->want_ao_toggle = false;
    }
    if (ch & UI_CHANGED_RADIUS) {
        vw->view_gen++; /* the reference depends on R */
        vw->view_changed_t = util_now_s();
    }
    if (ch & (UI_CHANGED_METHOD | UI_CHANGED_RADIUS | UI_CHANGED_SPLIT)) {
        vw->s.ao_radius = vw->ui.radius;
        if (!viewer_make_view(vw, err, n))
            return false;
        if (ch & (UI_CHANGED_METHOD | UI_CHANGED_RADIUS))
            viewer_make_ao(vw);
        if (ch & (UI_CHANGED_SPLIT | UI_CHANGED_RADIUS))
            viewer_make_ao_b(vw);
        vw->curv_dirty = true; /* estimator, tap step or R */
    }
    if (vw->ui.display == UI_DISPLAY_ERROR)
        vw->ui.error.on = true; /* the display needs it */
    if (ch & (UI_CHANGED_DISPLAY | UI_CHANGED_ERROR | UI_CHANGED_SPLIT)) {
        vw->pic_dirty = true;
        vw->curv_dirty = true;
        vw->metrics_dirty = true;
    }
    return true;
}

/* The kept picture to the window, the split's divider, the panel. */
static void present(viewer *vw, int *fw, int *fh)
{
    glfwGetFramebufferSize(vw->win, fw, fh);
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    glViewport(0, 0, *fw, *fh);
    vw->blit(vw->pic_fbo, 0, 0, 0, vw->o.width, vw->o.height, 0, 0, *fw, *fh,
             GL_COLOR_BUFFER_BIT, GL_NEAREST);
    if (vw->ui.split) {
        int x = (int)(vw->ui.divider * (float)*fw + 0.5f);
        glEnable(GL_SCISSOR_TEST);
        vw->scissor(x - 1, 0, 2, *fh);
        glClearColor(1.0f, 1.0f, 1.0f, 1.0f);
        glClear(GL_COLOR_BUFFER_BIT);
        glDisable(GL_SCISSOR_TEST);
    }
    ui_draw();
}

/* GLFW's own description of its last error ("X11: The DISPLAY environment
   variable is missing"), or a word when it has none. */
static const char *glfw_why(void)
{
    const char *desc = NULL;
    return glfwGetError(&desc) != GLFW_NO_ERROR && desc ? desc
                                                        : "no reason given";
}

static bool open_window(viewer *vw)
{
    if (!glfwInit()) {
        fprintf(stderr,
                "curvao view: cannot initialise GLFW: %s (the viewer needs a "
                "display: a desktop session, or xvfb-run)\n",
                glfw_why());
        return false;
    }
    glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 4);
    glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 5);
    glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
    glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
    glfwWindowHint(GLFW_RESIZABLE, GLFW_FALSE);
    vw->win =
        glfwCreateWindow(vw->o.width, vw->o.height, "curvao view", NULL, NULL);
    if (!vw->win) {
        fprintf(stderr, "curvao view: cannot open a GL 4.5 core window: %s\n",
                glfw_why());
        glfwTerminate();
        return false;
    }
    glfwMakeContextCurrent(vw->win);
    glfwSwapInterval(vw->o.frames ? 0 : 1);
    glfwSetWindowUserPointer(vw->win, vw);
    glfwSetScrollCallback(vw->win, viewer_on_scroll);
    glfwSetKeyCallback(vw->win, viewer_on_key);
    return true;
}

/* Idle (nothing redrawn for a few frames, no button held): sleep until an
 * event instead of spinning on a shared machine; a little while the
 * reference is traced, for its progress bar. */
static void wait_events(viewer *vw)
{
    if (!vw->o.frames && vw->idle_frames > 3)
        glfwWaitEventsTimeout(vw->ref.running ? 0.1 : 0.5);
    else
        glfwPollEvents();
}

static bool frame_step(viewer *vw, int frame, bool last, char *err, size_t n)
{
    wait_events(vw);
    if (frame == 1)
        vw->anim_t0 = util_now_s(); /* after the first (compiling) frame */
    unsigned ch = 0;
    if (frame >= 1) {
        ch = animate(vw, frame);
        vw->anim_frames++;
    }
    viewer_ref_poll(vw);
    ch |= ui_frame(&vw->ui);
    if (!apply_changes(vw, ch, err, n))
        return false;
    viewer_handle_mouse(vw);
    viewer_path_step(vw, ch);
    bool busy = ch || vw->gbuf_dirty || vw->ao_dirty || vw->pic_dirty ||
                vw->ui.path.playing || vw->button != -1 || vw->want_save ||
                ui_wants_mouse() || ui_wants_keyboard();
    vw->idle_frames = busy ? 0 : vw->idle_frames + 1;
    viewer_redraw(vw);
    if ((ch & UI_SAVE) || vw->want_save) {
        viewer_save_numbered(vw);
        vw->want_save = false;
    }
    int fw, fh;
    present(vw, &fw, &fh);
    if (vw->o.window_shot && last &&
        !viewer_save_window(vw->o.window_shot, fw, fh, err, n))
        return false;
    glfwSwapBuffers(vw->win);
    vw->fps_frames++;
    double now = util_now_s();
    if (now - vw->fps_t0 >= 0.5) {
        vw->ui.fps = vw->fps_frames / (now - vw->fps_t0);
        vw->fps_t0 = now;
        vw->fps_frames = 0;
    }
    return true;
}

static int run(viewer *vw)
{
    char err[2048] = "";
    if (!open_window(vw))
        return VIEW_FAILED;
    bool ok = viewer_gl_setup(vw, err, sizeof err) && ui_init(vw->win);
    ok = ok && viewer_make_view(vw, err, sizeof err);
    if (ok && !(viewer_make_ao(vw) && viewer_make_ao_b(vw)))
        snprintf(err, sizeof err, "%s", vw->message);
    ok = ok && vw->ao && (!vw->ui.split || vw->ao_b);
    viewer_ref_init(vw);
    viewer_path_init(vw);
    glfwGetCursorPos(vw->win, &vw->mouse_x, &vw->mouse_y);
    vw->button = -1;
    vw->fps_t0 = util_now_s();
    vw->ui.message = vw->message;
    vw->curv_dirty = true;
    for (int frame = 0; ok && !glfwWindowShouldClose(vw->win); frame++) {
        bool last = vw->o.frames && frame >= vw->o.frames - 1 &&
                    !viewer_ref_pending(vw);
        ok = frame_step(vw, frame, last, err, sizeof err);
        if (last)
            break;
    }
    if (ok && (vw->o.anim != ANIM_NONE || vw->o.stats))
        print_anim_report(vw);
    if (ok && vw->o.screenshot)
        ok = viewer_save_picture(vw, vw->o.screenshot, err, sizeof err);
    if (ok && vw->o.save_state)
        ok = viewer_save_state(vw, vw->o.save_state, err, sizeof err);
    if (ok && glGetError() != GL_NO_ERROR) {
        snprintf(err, sizeof err, "a GL error was raised");
        ok = false;
    }
    viewer_ref_shutdown(vw);
    ui_shutdown();
    viewer_gl_teardown(vw);
    glfwDestroyWindow(vw->win);
    glfwTerminate();
    if (!ok) {
        fprintf(stderr, "curvao view: %s\n", err[0] ? err : "failed");
        return VIEW_FAILED;
    }
    return VIEW_OK;
}

/* The method specs: --method (or the scene's, or curv) and --split. */
static bool parse_methods(viewer *vw)
{
    const char *spec = vw->o.method         ? vw->o.method
                       : vw->s.ao_method[0] ? vw->s.ao_method
                                            : "curv";
    char err[512];
    const char *opt = vw->o.method ? "--method" : "the scene's ao.method";
    for (int side = 0; side < 2; side++) {
        pipe_method *m = side == 0 ? &vw->method : &vw->method_b;
        if (side == 1) {
            if (!vw->o.split)
                break;
            spec = vw->o.split;
            opt = "--split";
        }
        if (!pipe_parse_method(spec, m, err, sizeof err)) {
            fprintf(stderr, "curvao view: %s: %s\n", opt, err);
            return false;
        }
        if (m->kind != PIPE_KIND_AO) {
            fprintf(stderr, "curvao view: %s: raytrace is not interactive\n",
                    opt);
            return false;
        }
    }
    if ((vw->o.play || !isnan(vw->o.time)) && !scene_has_path(&vw->s)) {
        fprintf(stderr,
                "curvao view: %s: %s has no \"camera_path\" (expected a "
                "scene with one)\n",
                vw->o.play ? "--play" : "--time", vw->o.scene);
        return false;
    }
    const cao_method_info *mi = cao_method_info_of(vw->method.desc.method);
    if (!isnan(vw->o.t_h_frac) && !(mi && (mi->knobs & (1u << CAO_KNOB_T_H)))) {
        fprintf(stderr,
                "curvao view: --t-h-fraction: expected a method with a t_h "
                "knob (curv-ball, curv-cap, curv-paper), got %s\n",
                mi ? mi->name : "?");
        return false;
    }
    return true;
}

static void init_model(viewer *vw)
{
    ui_model *m = &vw->ui;
    m->desc = vw->method.desc;
    m->desc_b = vw->method_b.desc;
    if (!vw->o.split)
        m->desc_b.method = CAO_METHOD_GTAO; /* what the panel's split offers
                                               first: the strongest baseline */
    m->split = vw->o.split != NULL;
    m->divider = vw->o.divider;
    m->radius = vw->s.ao_radius;
    m->display = vw->o.display;
    m->radius_lo = vw->s.ao_radius / 10.0f;
    m->radius_hi = vw->s.ao_radius * 4.0f;
    /* kappa R = 2 is where the ball model's occlusion reaches 1 */
    m->curv_range =
        vw->o.curv_range > 0 ? vw->o.curv_range : 2.0f / vw->s.ao_radius;
    m->err_range = 0.25f;
    m->error.on = vw->o.live_error || m->display == UI_DISPLAY_ERROR;
}

int viewer_main(int argc, char **argv)
{
    viewer *vw = calloc(1, sizeof *vw);
    if (!vw)
        return VIEW_FAILED;
    int rc = viewer_parse_args(argc, argv, &vw->o);
    if (rc != VIEW_OK) {
        free(vw);
        return rc < 0 ? VIEW_OK : rc;
    }
    scene_error se;
    if (!pipe_load_scene(vw->o.scene, &vw->s, &se)) {
        fprintf(stderr, "curvao view: %s\n", se.msg);
        free(vw);
        return VIEW_USAGE;
    }
    if (!parse_methods(vw)) {
        scene_free(&vw->s);
        free(vw);
        return VIEW_USAGE;
    }
    init_model(vw);
    viewer_camera_to_orbit(vw);
    rc = run(vw);
    scene_free(&vw->s);
    free(vw);
    return rc;
}
