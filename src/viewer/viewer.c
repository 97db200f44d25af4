/* viewer.c - see viewer.h: the options and the main loop. One GLFW window
 * (GL 4.5 core); the scene's G-buffer through the gpu wing, AO through curvao.h
 * alone (cao_create, cao_render, cao_output_texture, the method and knob
 * tables), the gpu wing's composite (shade.frag) into a kept RGBA16F picture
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

#include <getopt.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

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
        viewer_orbit(vw, 4.0, 0.0);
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
    glfwSetScrollCallback(vw->win, viewer_on_scroll);
    glfwSetKeyCallback(vw->win, viewer_on_key);
    bool ok = viewer_gl_setup(vw, err, sizeof err) && ui_init(vw->win);
    ok = ok && viewer_make_view(vw, err, sizeof err);
    if (ok && !viewer_make_ao(vw))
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
            if (!(ok = viewer_make_view(vw, err, sizeof err)))
                break;
            viewer_make_ao(vw);
        }
        if (vw->want_ao_toggle) {
            vw->ui.display = vw->ui.display == UI_DISPLAY_AO ? UI_DISPLAY_SHADED
                                                             : UI_DISPLAY_AO;
            ch |= UI_CHANGED_DISPLAY;
            vw->want_ao_toggle = false;
        }
        if (ch & UI_CHANGED_DISPLAY)
            vw->pic_dirty = true;
        viewer_handle_mouse(vw);
        bool busy = ch || vw->gbuf_dirty || vw->ao_dirty || vw->pic_dirty ||
                    vw->button != -1 || vw->want_save || ui_wants_mouse() ||
                    ui_wants_keyboard();
        vw->idle_frames = busy ? 0 : vw->idle_frames + 1;
        viewer_redraw(vw);
        if ((ch & UI_SAVE) || vw->want_save) {
            viewer_save_numbered(vw);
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
            ok = viewer_save_window(vw->o.window_shot, fw, fh, err, sizeof err);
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
        ok = viewer_save_picture(vw, vw->o.screenshot, err, sizeof err);
    if (ok && vw->o.save_state)
        ok = viewer_save_state(vw, vw->o.save_state, err, sizeof err);
    if (ok && glGetError() != GL_NO_ERROR) {
        snprintf(err, sizeof err, "a GL error was raised");
        ok = false;
    }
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
    viewer_camera_to_orbit(vw);
    rc = run(vw);
    scene_free(&vw->s);
    free(vw);
    return rc;
}
