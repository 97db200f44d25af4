/* viewer_args.c - `curvao view`'s command line: the usage text and the
 * options (viewer_internal.h's view_opts). Returns 0, -1 after --help, or 2
 * with one line naming the option and what it expected. */
#include "viewer_internal.h"

#include "util.h"

#include <getopt.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static const char k_usage[] =
    "usage: curvao view --scene FILE [options]\n"
    "\n"
    "An interactive window (GLFW, OpenGL 4.5 core): the shaded scene with AO\n"
    "through the library, and a control panel (method, its knobs, R, split\n"
    "compare, display, live error against the ray-traced reference, AO-pass\n"
    "ms and fps).\n"
    "\n"
    "  --scene FILE        scene file (JSON, schema in README.md)\n"
    "  --state FILE        start from a state saved by the viewer (a scene\n"
    "                      file with the camera and \"ao.method\"); same as\n"
    "                      --scene\n"
    "  --size WxH          picture size (default 960x540)\n"
    "  --method SPEC       AO method (default: the scene's \"ao.method\", "
    "else\n"
    "                      curv); as `curvao render --help` lists\n"
    "  --split SPEC        split-screen compare: SPEC on the right of the\n"
    "                      divider, --method on the left\n"
    "  --divider F         the divider's x as a share of the width (0.5)\n"
    "  --display MODE      shaded (default: Lambert x AO, as render's\n"
    "                      shaded.png), ao (AO only, as render's ao.png),\n"
    "                      k1 or k2 (principal curvature, false colour) or\n"
    "                      error (AO - reference, false colour)\n"
    "  --curv-range K      |kappa| at the ends of the colour map (2 / R)\n"
    "  --live-error        trace the reference and show RMSE and edge RMSE\n"
    "  --time T            start T seconds along the scene's camera_path\n"
    "  --play              start playing the camera_path (P or the panel's\n"
    "                      button plays / pauses; a drag takes over)\n"
    "  --save PREFIX       where F12 / S saves: PREFIX-N.png and "
    "PREFIX-N.json\n"
    "                      (default curvao-view)\n"
    "\n"
    "mouse: left drag orbits around the camera target (on the split's\n"
    "divider it moves the divider), right or middle drag pans, the wheel\n"
    "zooms. keys: F12 or S saves the picture and the state (`curvao render\n"
    "--scene PREFIX-N.json --size WxH` reproduces it), A toggles AO only /\n"
    "shaded, P plays / pauses the camera path, Escape or Q closes.\n"
    "\n"
    "test mode (no input needed):\n"
    "  --frames N          draw N frames, then exit 0\n"
    "  --screenshot FILE   at exit, write the picture (PNG, no panel)\n"
    "  --save-state FILE   at exit, write the state (scene JSON)\n"
    "  --window-shot FILE  at exit, write the window with the panel (PNG)\n"
    "  --stats             at exit, print frames, fps, AO-pass ms (and the\n"
    "                      live error's RMSE)\n"
    "  --wait-reference    with --live-error: go on drawing past N frames\n"
    "                      until the reference is in\n"
    "  --t-h-fraction F    at frame 2, move the T_h / R slider to F\n"
    "  --animate WHAT      every frame, as a user would: knob (moves R a\n"
    "                      little, as a dragged slider does: cao_set_radius,\n"
    "                      the AO pass and the composite on the kept\n"
    "                      G-buffer),\n"
    "                      still (the AO pass and composite again on the\n"
    "                      same context: a knob change without cao_create)\n"
    "                      or orbit (turns the camera: the G-buffer too);\n"
    "                      prints fps and AO-pass ms at exit\n";

#define ARGS_USAGE 2

static bool parse_float(const char *opt, const char *text, float lo, float hi,
                        float *out)
{
    double v;
    if (!util_parse_in_range(text, (double)lo, (double)hi, &v)) {
        fprintf(stderr,
                "curvao view: %s: expected a number in %g..%g, got "
                "\"%s\"\n",
                opt, (double)lo, (double)hi, text);
        return false;
    }
    *out = (float)v;
    return true;
}

static bool parse_display(const char *text, int *out)
{
    static const char *const names[UI_DISPLAY_COUNT_] = {"shaded", "ao", "k1",
                                                         "k2", "error"};
    for (int i = 0; i < UI_DISPLAY_COUNT_; i++)
        if (strcmp(text, names[i]) == 0) {
            *out = i;
            return true;
        }
    fprintf(stderr,
            "curvao view: --display: expected shaded, ao, k1, k2 or error, "
            "got \"%s\"\n",
            text);
    return false;
}

static bool parse_anim(const char *text, view_anim *out)
{
    if (strcmp(text, "knob") == 0)
        *out = ANIM_KNOB;
    else if (strcmp(text, "still") == 0)
        *out = ANIM_STILL;
    else if (strcmp(text, "orbit") == 0)
        *out = ANIM_ORBIT;
    else {
        fprintf(stderr,
                "curvao view: --animate: expected knob, still or orbit, got "
                "\"%s\"\n",
                text);
        return false;
    }
    return true;
}

static bool parse_frames(const char *text, int *out)
{
    char *end;
    long n = strtol(text, &end, 10);
    if (end == text || *end || n < 1 || n > 1000000) {
        fprintf(stderr,
                "curvao view: --frames: expected 1..1000000, got \"%s\"\n",
                text);
        return false;
    }
    *out = (int)n;
    return true;
}

static void defaults(view_opts *o)
{
    memset(o, 0, sizeof *o);
    o->width = 960;
    o->height = 540;
    o->save_prefix = "curvao-view";
    o->divider = 0.5f;
    o->t_h_frac = NAN;
    o->time = NAN;
}

int viewer_parse_args(int argc, char **argv, view_opts *o)
{
    static const struct option longs[] = {
        {"scene", required_argument, NULL, 's'},
        {"state", required_argument, NULL, 't'},
        {"size", required_argument, NULL, 'z'},
        {"method", required_argument, NULL, 'm'},
        {"split", required_argument, NULL, 'B'},
        {"divider", required_argument, NULL, 'D'},
        {"save", required_argument, NULL, 'p'},
        {"frames", required_argument, NULL, 'f'},
        {"screenshot", required_argument, NULL, 'c'},
        {"save-state", required_argument, NULL, 'j'},
        {"animate", required_argument, NULL, 'a'},
        {"display", required_argument, NULL, 'd'},
        {"curv-range", required_argument, NULL, 'K'},
        {"live-error", no_argument, NULL, 'E'},
        {"wait-reference", no_argument, NULL, 'W'},
        {"t-h-fraction", required_argument, NULL, 'T'},
        {"window-shot", required_argument, NULL, 'w'},
        {"stats", no_argument, NULL, 'S'},
        {"play", no_argument, NULL, 'P'},
        {"time", required_argument, NULL, 'U'},
        {"help", no_argument, NULL, 'h'},
        {NULL, 0, NULL, 0}};
    defaults(o);
    int c;
    bool ok = true;
    optind = 1;
    while (ok && (c = getopt_long(argc, argv, "", longs, NULL)) != -1) {
        switch (c) {
        case 's':
        case 't': o->scene = optarg; break;
        case 'm': o->method = optarg; break;
        case 'B': o->split = optarg; break;
        case 'p': o->save_prefix = optarg; break;
        case 'c': o->screenshot = optarg; break;
        case 'j': o->save_state = optarg; break;
        case 'w': o->window_shot = optarg; break;
        case 'S': o->stats = true; break;
        case 'E': o->live_error = true; break;
        case 'W': o->wait_reference = true; break;
        case 'P': o->play = true; break;
        case 'U': {
            float t;
            ok = parse_float("--time", optarg, 0.0f, 1e6f, &t);
            if (ok)
                o->time = t;
            break;
        }
        case 'h': fputs(k_usage, stdout); return -1;
        case 'z':
            ok = util_parse_size(optarg, &o->width, &o->height);
            if (!ok)
                fprintf(stderr,
                        "curvao view: --size: expected WxH, got \"%s\"\n",
                        optarg);
            break;
        case 'f': ok = parse_frames(optarg, &o->frames); break;
        case 'D':
            ok = parse_float("--divider", optarg, 0.0f, 1.0f, &o->divider);
            break;
        case 'K':
            ok = parse_float("--curv-range", optarg, 1e-6f, 1e6f,
                             &o->curv_range);
            break;
        case 'T':
            ok = parse_float("--t-h-fraction", optarg, 1e-3f, 100.0f,
                             &o->t_h_frac);
            break;
        case 'd': ok = parse_display(optarg, &o->display); break;
        case 'a': ok = parse_anim(optarg, &o->anim); break;
        default: /* getopt has said which option */
            fputs("curvao view: see curvao view --help\n", stderr);
            return ARGS_USAGE;
        }
    }
    if (!ok)
        return ARGS_USAGE;
    if (!o->scene || optind < argc) {
        fprintf(stderr, "curvao view: %s\n",
                optind < argc ? "unexpected argument"
                              : "--scene (or --state) is required");
        fputs("curvao view: see curvao view --help\n", stderr);
        return ARGS_USAGE;
    }
    if (o->wait_reference && !o->live_error && o->display != UI_DISPLAY_ERROR) {
        fprintf(stderr, "curvao view: --wait-reference: expected with "
                        "--live-error or --display error\n");
        return ARGS_USAGE;
    }
    return 0;
}
