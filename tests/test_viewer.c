/* test_viewer.c - `curvao view` under Xvfb: the viewer in its test mode
 * (--frames N: draws, saves and exits without input) on a scene written
 * here (not one of the repository's), then `curvao render` of the state it
 * saved must give the same picture within 1/255 per pixel; shaded and AO
 * only, with the camera as the scene has it and after an orbit; and a
 * session driven by xdotool (drag, wheel, F12, Escape). The split view's
 * halves against `render` of each method; inside a sphere (kappa1 = kappa2
 * = 1/r, closed form): the T_h slider against the C oracle, the kappa
 * displays against the colour map of 1/r; the live error against `curvao
 * reference` of the same view; camera path playback against `render
 * --time`; what each option makes; the divider dragged with xdotool. Skipped
 * with a message where xvfb-run is missing or no X server starts. */
#include "curvao_math.h"
#include "img.h"

#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <cmocka.h>

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#define XVFB "xvfb-run -a -s \"-screen 0 1280x1024x24\" "

static char g_dir[256];

static const char k_scene[] =
    "{\"camera\": {\"eye\": [0.4, 1.1, 2.6], \"target\": [0, 0.4, 0],\n"
    "            \"up\": [0, 1, 0], \"fov_y_deg\": 45, \"near\": 0.05,\n"
    "            \"far\": 50},\n"
    " \"ao\": {\"radius\": 0.3},\n"
    " \"objects\": [\n"
    "  {\"type\": \"plane\", \"size\": [6, 6]},\n"
    "  {\"type\": \"sphere\", \"radius\": 0.4, \"segments\": 48,\n"
    "   \"transform\": {\"translate\": [-0.5, 0.4, 0]}},\n"
    "  {\"type\": \"torus\", \"major\": 0.35, \"minor\": 0.12, \"segments\": "
    "48,\n"
    "   \"albedo\": [0.8, 0.5, 0.3],\n"
    "   \"transform\": {\"translate\": [0.5, 0.12, 0.2]}},\n"
    "  {\"type\": \"box\", \"size\": [0.4, 0.6, 0.4],\n"
    "   \"transform\": {\"translate\": [0.1, 0.3, -0.6], \"rotate_deg\": [0, "
    "30, 0]}}]}\n";

static int run(const char *cmd)
{
    int st = system(cmd);
    return WIFEXITED(st) ? WEXITSTATUS(st) : -1;
}

static int setup(void **state)
{
    (void)state;
    snprintf(g_dir, sizeof g_dir, "/tmp/curvao_test_viewer_XXXXXX");
    if (!mkdtemp(g_dir))
        return -1;
    char path[512];
    snprintf(path, sizeof path, "%s/scene.json", g_dir);
    FILE *f = fopen(path, "w");
    if (!f)
        return -1;
    fputs(k_scene, f);
    fclose(f);
    return 0;
}

static int teardown(void **state)
{
    (void)state;
    char cmd[512];
    snprintf(cmd, sizeof cmd, "rm -rf '%s'", g_dir);
    return run(cmd) == 0 ? 0 : -1;
}

/* Why the tests cannot run here, or NULL. */
static const char *no_x_reason(void)
{
    if (run("command -v xvfb-run >/dev/null 2>&1") != 0)
        return "xvfb-run not installed (Debian: xvfb, xauth)";
    if (run(XVFB "true >/dev/null 2>&1") != 0)
        return "xvfb-run cannot start an X server";
    return NULL;
}

/* Largest |a - b| over the first min(channels) channels, columns
 * [x0, x1) (x1 <= 0: all). */
static double max_diff_cols(const char *a_path, const char *b_path, int x0,
                            int x1)
{
    char err[512];
    int aw, ah, ac, bw, bh, bc;
    float *a = NULL, *b = NULL;
    if (!img_read(a_path, &aw, &ah, &ac, &a, err, sizeof err) ||
        !img_read(b_path, &bw, &bh, &bc, &b, err, sizeof err)) {
        print_error("%s\n", err);
        free(a);
        return 1e9;
    }
    double d = 0;
    int c = ac < bc ? ac : bc;
    if (aw != bw || ah != bh) {
        d = 1e9;
    } else {
        for (size_t i = 0; i < (size_t)aw * (size_t)ah; i++) {
            int x = (int)(i % (size_t)aw);
            if (x < x0 || (x1 > 0 && x >= x1))
                continue;
            for (int k = 0; k < c; k++)
                d = fmax(d, fabs((double)a[i * (size_t)ac + (size_t)k] -
                                 (double)b[i * (size_t)bc + (size_t)k]));
        }
    }
    free(a);
    free(b);
    return d;
}

static double max_diff(const char *a_path, const char *b_path)
{
    return max_diff_cols(a_path, b_path, 0, 0);
}

/* view -> screenshot + state; render of the state -> the same picture. */
static void round_trip(const char *tag, const char *method, const char *display,
                       const char *extra, const char *render_file)
{
    char cmd[2048], shot[512], state[512], out[512], rendered[600];
    snprintf(shot, sizeof shot, "%s/%s-view.png", g_dir, tag);
    snprintf(state, sizeof state, "%s/%s-state.json", g_dir, tag);
    snprintf(out, sizeof out, "%s/%s-render", g_dir, tag);
    snprintf(cmd, sizeof cmd,
             XVFB "%s view --scene %s/scene.json --size 320x180 --method %s "
                  "--display %s --frames 4 %s --screenshot %s --save-state %s",
             CURVAO_CLI_PATH, g_dir, method, display, extra, shot, state);
    assert_int_equal(run(cmd), 0);
    snprintf(cmd, sizeof cmd, "%s render --scene %s --size 320x180 --out %s",
             CURVAO_CLI_PATH, state, out);
    assert_int_equal(run(cmd), 0);
    snprintf(rendered, sizeof rendered, "%s/%s", out, render_file);
    double d = max_diff(shot, rendered);
    print_message("%s: max |view - render| = %.6f (%.2f/255)\n", tag, d,
                  d * 255);
    assert_true(d <= 1.0 / 255 + 1e-6);
}

static void test_view_shaded_round_trip(void **state)
{
    (void)state;
    round_trip("shaded", "curv", "shaded", "", "shaded.png");
}

static void test_view_ao_round_trip(void **state)
{
    (void)state;
    round_trip("ao", "curv:step=auto", "ao", "", "ao.png");
}

static void test_view_orbit_round_trip(void **state)
{
    (void)state;
    round_trip("orbit", "hbao:dirs=4,steps=4", "shaded", "--animate orbit",
               "shaded.png");
}

/* --state: the viewer started from a saved state (camera, R, method from
 * the file, no --method) shows the picture it was saved from. */
static void test_view_state_restart(void **state)
{
    (void)state;
    round_trip("moved", "gtao:slices=3", "shaded", "--animate orbit",
               "shaded.png");
    char cmd[2048], a[512], b[512];
    snprintf(a, sizeof a, "%s/moved-view.png", g_dir);
    snprintf(b, sizeof b, "%s/moved-again.png", g_dir);
    snprintf(cmd, sizeof cmd,
             XVFB "%s view --state %s/moved-state.json --size 320x180 "
                  "--frames 2 --screenshot %s",
             CURVAO_CLI_PATH, g_dir, b);
    assert_int_equal(run(cmd), 0);
    double d = max_diff(a, b);
    print_message("state restart: max |view - view --state| = %.6f\n", d);
    assert_true(d <= 1.0 / 255 + 1e-6);
}

static void test_view_knob_round_trip(void **state)
{
    (void)state;
    round_trip("knob", "hbao:dirs=8,blur=0", "ao", "--animate knob", "ao.png");
}

/* Per-vertex curvature (source=mesh): smoothed at a fraction of R, so an
 * R change recomputes it, as render of the state does. */
static void test_view_mesh_source_round_trip(void **state)
{
    (void)state;
    round_trip("mesh", "curv-ball:source=mesh", "ao", "--animate knob",
               "ao.png");
}

/* A user's session through xdotool: left drag (orbit), wheel (zoom), F12
 * (picture + state), Escape (close: exit 0); render of the saved state
 * gives the saved picture. */
static const char k_session[] =
    "set -e\n"
    "\"$1\" view --scene \"$2\" --size 640x360 --method curv --save \"$3/xd\" "
    "&\n"
    "pid=$!\n"
    "w=\n"
    "for i in $(seq 1 150); do\n"
    "  w=$(xdotool search --name 'curvao view' 2>/dev/null | head -1) || true\n"
    "  [ -n \"$w\" ] && break\n"
    "  sleep 0.2\n"
    "done\n"
    "[ -n \"$w\" ] || { kill $pid; exit 3; }\n"
    "sleep 1\n"
    "xdotool mousemove --window \"$w\" 560 250 mousedown 1\n"
    "for x in 550 540 530 520 510; do\n"
    "  xdotool mousemove --window \"$w\" $x 240; sleep 0.2\n"
    "done\n"
    "xdotool mouseup 1\n"
    "sleep 0.5\n"
    "xdotool mousemove --window \"$w\" 500 200 click 4\n"
    "sleep 0.5\n"
    "xdotool key --window \"$w\" F12\n"
    "sleep 1\n"
    /* Escape closes the window. On a loaded machine the first send can
       miss (BadWindow while the window is remapped after the save): then
       send it once more, to the window found anew; wait checks the
       viewer's own exit status. */
    "xdotool key --window \"$w\" Escape 2>/dev/null || true\n"
    "for i in $(seq 1 50); do kill -0 $pid 2>/dev/null || break; sleep 0.1; "
    "done\n"
    "if kill -0 $pid 2>/dev/null; then\n"
    "  w=$(xdotool search --name 'curvao view' | head -1)\n"
    "  xdotool key --window \"$w\" Escape\n"
    "fi\n"
    "wait $pid\n";

static void test_view_xdotool_session(void **state)
{
    (void)state;
    if (run("command -v xdotool >/dev/null 2>&1") != 0) {
        print_message("SKIP: xdotool not installed\n");
        skip();
    }
    char path[512], cmd[2048], json[512], out[512], a[512], b[600];
    snprintf(path, sizeof path, "%s/session.sh", g_dir);
    FILE *f = fopen(path, "w");
    assert_non_null(f);
    fputs(k_session, f);
    fclose(f);
    snprintf(cmd, sizeof cmd, XVFB "bash %s %s %s/scene.json %s", path,
             CURVAO_CLI_PATH, g_dir, g_dir);
    assert_int_equal(run(cmd), 0);
    snprintf(json, sizeof json, "%s/xd-1.json", g_dir);
    snprintf(a, sizeof a, "%s/xd-1.png", g_dir);
    snprintf(out, sizeof out, "%s/xd-render", g_dir);
    /* the drag moved the camera away from the scene file's */
    snprintf(cmd, sizeof cmd, "grep -q '\"eye\":.*0.4000000059604645, 1.1' %s",
             json);
    assert_int_not_equal(run(cmd), 0);
    snprintf(cmd, sizeof cmd, "%s render --scene %s --size 640x360 --out %s",
             CURVAO_CLI_PATH, json, out);
    assert_int_equal(run(cmd), 0);
    snprintf(b, sizeof b, "%s/shaded.png", out);
    double d = max_diff(a, b);
    print_message("xdotool: max |view - render| = %.6f (%.2f/255)\n", d,
                  d * 255);
    assert_true(d <= 1.0 / 255 + 1e-6);
}

/* Split view: left of the divider is method A's `render`, right of it
 * method B's (each side its own AO context on the one G-buffer), and the
 * two differ, so neither half can pass by showing the other method. */
static void test_view_split(void **state)
{
    (void)state;
    const char *a = "curv:step=auto", *b = "hbao:dirs=4,steps=4";
    char cmd[2048], shot[512], out[2][512], png[2][600];
    snprintf(shot, sizeof shot, "%s/split-view.png", g_dir);
    snprintf(cmd, sizeof cmd,
             XVFB "%s view --scene %s/scene.json --size 320x180 --method %s "
                  "--split %s --divider 0.5 --display ao --frames 4 "
                  "--screenshot %s",
             CURVAO_CLI_PATH, g_dir, a, b, shot);
    assert_int_equal(run(cmd), 0);
    for (int i = 0; i < 2; i++) {
        snprintf(out[i], sizeof out[i], "%s/split-%c", g_dir, 'a' + i);
        snprintf(cmd, sizeof cmd,
                 "%s render --scene %s/scene.json --size 320x180 --method %s "
                 "--out %s",
                 CURVAO_CLI_PATH, g_dir, i ? b : a, out[i]);
        assert_int_equal(run(cmd), 0);
        snprintf(png[i], sizeof png[i], "%s/ao.png", out[i]);
    }
    double left = max_diff_cols(shot, png[0], 0, 160),
           right = max_diff_cols(shot, png[1], 160, 320),
           left_b = max_diff_cols(shot, png[1], 0, 160),
           right_a = max_diff_cols(shot, png[0], 160, 320);
    print_message("split: left vs A %.6f, right vs B %.6f; left vs B %.4f, "
                  "right vs A %.4f\n",
                  left, right, left_b, right_a);
    assert_true(left <= 1.0 / 255 + 1e-6);
    assert_true(right <= 1.0 / 255 + 1e-6);
    assert_true(left_b > 4.0 / 255 && right_a > 4.0 / 255);
}

/* Inside a sphere of radius 2 seen from its centre: every pixel is the
 * inner surface, kappa1 = kappa2 = +1/2 (concave), R = 1. */
static const char k_inside[] =
    "{\"camera\": {\"eye\": [0, 0, 0], \"target\": [0, 0, -1],\n"
    "            \"up\": [0, 1, 0], \"fov_y_deg\": 40, \"near\": 0.05,\n"
    "            \"far\": 50},\n"
    " \"ao\": {\"radius\": 1.0},\n"
    " \"objects\": [{\"type\": \"sphere\", \"radius\": 2, \"segments\": 256,\n"
    "   \"inside\": true}]}\n";
#define INSIDE_KAPPA 0.5

static void write_inside(char *path, size_t n)
{
    snprintf(path, n, "%s/inside.json", g_dir);
    FILE *f = fopen(path, "w");
    assert_non_null(f);
    fputs(k_inside, f);
    fclose(f);
}

/* Mean of channel 0..2 over the 9x9 pixels about the centre. */
static void centre_rgb(const char *path, double rgb[3])
{
    char err[512];
    int w, h, c;
    float *px = NULL;
    rgb[0] = rgb[1] = rgb[2] = -1;
    if (!img_read(path, &w, &h, &c, &px, err, sizeof err)) {
        print_error("%s\n", err);
        return;
    }
    rgb[0] = rgb[1] = rgb[2] = 0;
    for (int y = h / 2 - 4; y <= h / 2 + 4; y++)
        for (int x = w / 2 - 4; x <= w / 2 + 4; x++)
            for (int k = 0; k < 3; k++)
                rgb[k] += px[((size_t)y * (size_t)w + (size_t)x) * (size_t)c +
                             (size_t)(k < c ? k : 0)] /
                          81.0;
    free(px);
}

static double view_centre_ao(const char *scene, const char *tag,
                             const char *extra)
{
    char cmd[2048], shot[512];
    snprintf(shot, sizeof shot, "%s/%s.png", g_dir, tag);
    snprintf(cmd, sizeof cmd,
             XVFB "%s view --scene %s --size 320x180 --method curv-cap "
                  "--display ao --frames 4 %s --screenshot %s "
                  "--save-state %s/%s.json",
             CURVAO_CLI_PATH, scene, extra, shot, g_dir, tag);
    assert_int_equal(run(cmd), 0);
    double rgb[3];
    centre_rgb(shot, rgb);
    return rgb[0];
}

/* The T_h / R slider (through the test hook, the panel's own setter) moves
 * curv-cap's AO as the oracle's cut sphere says, and the saved state
 * renders the same picture. */
static void test_view_t_h_slider(void **state)
{
    (void)state;
    char scene[512], cmd[2048], a[512], b[600];
    write_inside(scene, sizeof scene);
    double k = INSIDE_KAPPA, frac = 0.4;
    double at_r = view_centre_ao(scene, "th-default", ""),
           moved = view_centre_ao(scene, "th-moved", "--t-h-fraction 0.4");
    double want_r = 1.0 - cao_occlusion_cap((float)k, (float)k, 1.0f),
           want = 1.0 - cao_occlusion_cap((float)k, (float)k, (float)frac);
    print_message("T_h: AO %.4f at T_h = R (oracle %.4f), %.4f at T_h = "
                  "0.4 R (oracle %.4f)\n",
                  at_r, want_r, moved, want);
    assert_true(fabs(at_r - want_r) <= 0.02);
    assert_true(fabs(moved - want) <= 0.02);
    assert_true(fabs(moved - at_r) > 0.1); /* the slider did something */
    snprintf(cmd, sizeof cmd,
             "%s render --scene %s/th-moved.json --size 320x180 --out "
             "%s/th-render",
             CURVAO_CLI_PATH, g_dir, g_dir);
    assert_int_equal(run(cmd), 0);
    snprintf(a, sizeof a, "%s/th-moved.png", g_dir);
    snprintf(b, sizeof b, "%s/th-render/ao.png", g_dir);
    assert_true(max_diff(a, b) <= 1.0 / 255 + 1e-6);
}

/* view_diverge.frag's map of t in [-1, 1] (the shader's constants). */
static void diverge(double t, double rgb[3])
{
    static const double lo[3] = {59, 76, 192}, mid[3] = {221, 221, 221},
                        hi[3] = {180, 4, 38};
    t = fmax(-1.0, fmin(1.0, t));
    for (int i = 0; i < 3; i++)
        rgb[i] =
            (mid[i] + (t < 0 ? -t * (lo[i] - mid[i]) : t * (hi[i] - mid[i]))) /
            255.0;
}

/* The kappa displays inside the sphere: both curvatures +1/r, shown at
 * t = kappa / range of the diverging map (red side: concave). */
static void test_view_curvature_display(void **state)
{
    (void)state;
    char scene[512], cmd[2048], shot[512];
    write_inside(scene, sizeof scene);
    double range = 1.0, want[3], got[3];
    diverge(INSIDE_KAPPA / range, want);
    for (int k = 1; k <= 2; k++) {
        snprintf(shot, sizeof shot, "%s/k%d.png", g_dir, k);
        snprintf(cmd, sizeof cmd,
                 XVFB "%s view --scene %s --size 320x180 --method curv "
                      "--display k%d --curv-range %g --frames 3 "
                      "--screenshot %s",
                 CURVAO_CLI_PATH, scene, k, range, shot);
        assert_int_equal(run(cmd), 0);
        centre_rgb(shot, got);
        print_message("k%d display: (%.3f %.3f %.3f), map of 1/r (%.3f %.3f "
                      "%.3f)\n",
                      k, got[0], got[1], got[2], want[0], want[1], want[2]);
        for (int i = 0; i < 3; i++)
            assert_true(fabs(got[i] - want[i]) <= 5.0 / 255);
    }
}

/* The live error on the test scene (curv-ball misses the contacts: an
 * RMSE near 0.1): the viewer's reference (a quarter of the window, 256
 * spp, seed 0) is `curvao reference` of the same view at that size. The
 * RMSE it prints is that of its AO (the ao display's screenshot) against
 * this image nearest-upsampled, over geometry pixels (not background in
 * the error display, nor in the reference); the error display shows
 * AO - reference through the map at every one of them. */
static void test_view_live_error(void **state)
{
    (void)state;
    char cmd[2048], shot[512], eshot[512], ref[600], log[512], err[512];
    snprintf(shot, sizeof shot, "%s/le-ao.png", g_dir);
    snprintf(eshot, sizeof eshot, "%s/le-err.png", g_dir);
    snprintf(log, sizeof log, "%s/le.log", g_dir);
    for (int i = 0; i < 2; i++) {
        snprintf(cmd, sizeof cmd,
                 XVFB "%s view --scene %s/scene.json --size 320x180 --method "
                      "curv-ball --display %s --live-error --wait-reference "
                      "--frames 3 --stats --screenshot %s > %s",
                 CURVAO_CLI_PATH, g_dir, i ? "error" : "ao", i ? eshot : shot,
                 log);
        assert_int_equal(run(cmd), 0);
    }
    snprintf(cmd, sizeof cmd,
             "%s reference --scene %s/scene.json --size 80x45 --spp 256 "
             "--no-cache --quiet --out %s/le-ref",
             CURVAO_CLI_PATH, g_dir, g_dir);
    assert_int_equal(run(cmd), 0);
    double rmse = -1, edge = -1;
    FILE *f = fopen(log, "r");
    assert_non_null(f);
    char line[512];
    while (fgets(line, sizeof line, f))
        if (sscanf(line, "view: live error: rmse %lf edge %lf", &rmse, &edge) ==
            2)
            break;
    fclose(f);
    int w, h, c, ew, eh, ec, rw, rh, rc, dw, dh, dc;
    float *ao = NULL, *e = NULL, *r = NULL, *rd = NULL;
    assert_true(img_read(shot, &w, &h, &c, &ao, err, sizeof err));
    assert_true(img_read(eshot, &ew, &eh, &ec, &e, err, sizeof err));
    snprintf(ref, sizeof ref, "%s/le-ref/ao.exr", g_dir);
    assert_true(img_read(ref, &rw, &rh, &rc, &r, err, sizeof err));
    snprintf(ref, sizeof ref, "%s/le-ref/depth.exr", g_dir);
    assert_true(img_read(ref, &dw, &dh, &dc, &rd, err, sizeof err));
    assert_true(ew == w && eh == h && rw == 80 && rh == 45);
    double sum = 0, worst = 0;
    size_t m = 0;
    for (int y = 0; y < h; y++)
        for (int x = 0; x < w; x++) {
            size_t i = (size_t)y * (size_t)w + (size_t)x,
                   j = (size_t)(y * rh / h) * (size_t)rw + (size_t)(x * rw / w);
            const float *ep = e + i * (size_t)ec;
            bool background =
                fabs(ep[0] - 0.08) < 0.01 && fabs(ep[1] - 0.08) < 0.01;
            if (background || !(rd[j * (size_t)dc] > 0))
                continue;
            double d = ao[i * (size_t)c] - r[j * (size_t)rc], map[3];
            sum += d * d;
            m++;
            diverge(d / 0.25, map); /* --display error's default range */
            for (int k = 0; k < 3; k++)
                worst = fmax(worst, fabs(ep[k] - map[k]));
        }
    free(ao);
    free(e);
    free(r);
    free(rd);
    double want = m ? sqrt(sum / (double)m) : -1;
    print_message("live error: rmse %.5f (from the images %.5f, %zu px), "
                  "edge band %.5f; error display vs the map: max %.4f\n",
                  rmse, want, m, edge, worst);
    assert_true(want > 0.02); /* a case with an error to measure */
    assert_true(fabs(rmse - want) <= 0.003);
    assert_true(edge > rmse); /* the edge band is where the errors are */
    assert_true(worst <= 0.02);
}

/* The test scene with a camera_path (keyframes, 3 s). */
static const char k_path_scene[] =
    "{\"camera\": {\"eye\": [0.4, 1.1, 2.6], \"target\": [0, 0.4, 0],\n"
    "            \"up\": [0, 1, 0], \"fov_y_deg\": 45, \"near\": 0.05,\n"
    "            \"far\": 50},\n"
    " \"camera_path\": {\"keyframes\": [\n"
    "   {\"t\": 0, \"eye\": [0.4, 1.1, 2.6], \"target\": [0, 0.4, 0]},\n"
    "   {\"t\": 1.5, \"eye\": [1.8, 1.3, 1.9], \"target\": [0, 0.3, 0]},\n"
    "   {\"t\": 3, \"eye\": [2.4, 0.9, -0.4], \"target\": [0, 0.3, 0]}]},\n"
    " \"ao\": {\"radius\": 0.3},\n"
    " \"objects\": [\n"
    "  {\"type\": \"plane\", \"size\": [6, 6]},\n"
    "  {\"type\": \"sphere\", \"radius\": 0.4, \"segments\": 48,\n"
    "   \"transform\": {\"translate\": [-0.5, 0.4, 0]}},\n"
    "  {\"type\": \"torus\", \"major\": 0.35, \"minor\": 0.12, \"segments\": "
    "48,\n"
    "   \"transform\": {\"translate\": [0.5, 0.12, 0.2]}}]}\n";

/* Playback: the viewer at path time t (--time, or wherever --play got to,
 * which it prints) shows what `render --time t` draws; playing moves the
 * camera every frame. */
static void test_view_camera_path(void **state)
{
    (void)state;
    char scene[512], cmd[2048], shot[512], log[512], out[512], png[600];
    snprintf(scene, sizeof scene, "%s/path.json", g_dir);
    FILE *f = fopen(scene, "w");
    assert_non_null(f);
    fputs(k_path_scene, f);
    fclose(f);
    for (int play = 0; play < 2; play++) {
        snprintf(shot, sizeof shot, "%s/path-%d.png", g_dir, play);
        snprintf(log, sizeof log, "%s/path-%d.log", g_dir, play);
        snprintf(cmd, sizeof cmd,
                 XVFB "%s view --scene %s --size 320x180 --method "
                      "hbao:dirs=4,steps=4 %s --frames 6 --stats "
                      "--screenshot %s > %s",
                 CURVAO_CLI_PATH, scene, play ? "--play" : "--time 1.7", shot,
                 log);
        assert_int_equal(run(cmd), 0);
        double t = -1, dur = -1;
        int gbuf = -1;
        f = fopen(log, "r");
        assert_non_null(f);
        char line[512];
        while (fgets(line, sizeof line, f)) {
            sscanf(line, "view: camera path at %lf s of %lf", &t, &dur);
            const char *g = strstr(line, "G-buffer draws ");
            if (g)
                sscanf(g, "G-buffer draws %d", &gbuf);
        }
        fclose(f);
        print_message("path (%s): t = %.9g of %g, G-buffer draws %d\n",
                      play ? "play" : "--time 1.7", t, dur, gbuf);
        assert_true(dur == 3.0 && t >= 0 && t <= 3.0);
        if (!play)
            assert_true(fabs(t - 1.7) < 1e-6);
        else
            assert_true(gbuf >= 5); /* a new camera every frame */
        snprintf(out, sizeof out, "%s/path-render-%d", g_dir, play);
        snprintf(cmd, sizeof cmd,
                 "%s render --scene %s --size 320x180 --method "
                 "hbao:dirs=4,steps=4 --time %.9g --out %s",
                 CURVAO_CLI_PATH, scene, t, out);
        assert_int_equal(run(cmd), 0);
        snprintf(png, sizeof png, "%s/shaded.png", out);
        double d = max_diff(shot, png);
        print_message("path: max |view - render --time| = %.6f\n", d);
        assert_true(d <= 1.0 / 255 + 1e-6);
    }
}

/* The divider dragged with the mouse (xdotool): the saved picture splits
 * where the drag ended, left of it method A's render, right of it B's. */
static const char k_divider_session[] =
    "set -e\n"
    "\"$1\" view --scene \"$2\" --size 640x360 --method curv:step=auto "
    "--split hbao:dirs=4,steps=4 --divider 0.75 --display ao --save "
    "\"$3/dv\" &\n"
    "pid=$!\n"
    "w=\n"
    "for i in $(seq 1 150); do\n"
    "  w=$(xdotool search --name 'curvao view' 2>/dev/null | head -1) || true\n"
    "  [ -n \"$w\" ] && break\n"
    "  sleep 0.2\n"
    "done\n"
    "[ -n \"$w\" ] || { kill $pid; exit 3; }\n"
    "sleep 1\n"
    "xdotool mousemove --window \"$w\" 480 300 mousedown 1\n"
    "for x in 500 520 540 560; do\n"
    "  xdotool mousemove --window \"$w\" $x 300; sleep 0.2\n"
    "done\n"
    "sleep 1\n" /* a frame sees the button still down at x = 560 */
    "xdotool mouseup 1\n"
    "sleep 1\n"
    "xdotool key --window \"$w\" F12\n"
    "sleep 1\n"
    /* Escape closes the window. On a loaded machine the first send can
       miss (BadWindow while the window is remapped after the save): then
       send it once more, to the window found anew; wait checks the
       viewer's own exit status. */
    "xdotool key --window \"$w\" Escape 2>/dev/null || true\n"
    "for i in $(seq 1 50); do kill -0 $pid 2>/dev/null || break; sleep 0.1; "
    "done\n"
    "if kill -0 $pid 2>/dev/null; then\n"
    "  w=$(xdotool search --name 'curvao view' | head -1)\n"
    "  xdotool key --window \"$w\" Escape\n"
    "fi\n"
    "wait $pid\n";

static void test_view_divider_drag(void **state)
{
    (void)state;
    if (run("command -v xdotool >/dev/null 2>&1") != 0) {
        print_message("SKIP: xdotool not installed\n");
        skip();
    }
    char path[512], cmd[2048], shot[512], png[2][600];
    snprintf(path, sizeof path, "%s/divider.sh", g_dir);
    FILE *f = fopen(path, "w");
    assert_non_null(f);
    fputs(k_divider_session, f);
    fclose(f);
    snprintf(cmd, sizeof cmd, XVFB "bash %s %s %s/scene.json %s", path,
             CURVAO_CLI_PATH, g_dir, g_dir);
    assert_int_equal(run(cmd), 0);
    for (int i = 0; i < 2; i++) {
        snprintf(cmd, sizeof cmd,
                 "%s render --scene %s/scene.json --size 640x360 --method %s "
                 "--out %s/dv-%c",
                 CURVAO_CLI_PATH, g_dir,
                 i ? "hbao:dirs=4,steps=4" : "curv:step=auto", g_dir, 'a' + i);
        assert_int_equal(run(cmd), 0);
        snprintf(png[i], sizeof png[i], "%s/dv-%c/ao.png", g_dir, 'a' + i);
    }
    snprintf(shot, sizeof shot, "%s/dv-1.png", g_dir);
    double left = max_diff_cols(shot, png[0], 0, 560),
           right = max_diff_cols(shot, png[1], 560, 640),
           moved = max_diff_cols(shot, png[1], 480, 560);
    print_message("divider drag: [0, 560) vs A %.6f, [560, 640) vs B %.6f; "
                  "[480, 560) vs B %.4f (was B's before the drag)\n",
                  left, right, moved);
    assert_true(left <= 1.0 / 255 + 1e-6);
    assert_true(right <= 1.0 / 255 + 1e-6);
    assert_true(moved > 4.0 / 255);
}

/* Made only when used: a plain session makes none of the displays'
 * programs, the split's context or the reference thread; each option
 * makes its own and nothing else. */
static void test_view_made_when_used(void **state)
{
    (void)state;
    static const struct {
        const char *extra, *want;
    } k_cases[] = {
        {"--display shaded", "curvature pass 0, false colour 0, error "
                             "textures 0, right AO context 0, reference "
                             "jobs 0"},
        {"--display k2", "curvature pass 1, false colour 1, error textures "
                         "0, right AO context 0, reference jobs 0"},
        {"--split gtao --display ao", "curvature pass 0, false colour 0, "
                                      "error textures 0, right AO context "
                                      "1, reference jobs 0"},
        {"--live-error --wait-reference", "curvature pass 0, false colour "
                                          "0, error textures 0, right AO "
                                          "context 0, reference jobs 1"},
        {"--display error --wait-reference", "curvature pass 0, false "
                                             "colour 1, error textures 1, "
                                             "right AO context 0, reference "
                                             "jobs 1"},
    };
    for (size_t i = 0; i < sizeof k_cases / sizeof k_cases[0]; i++) {
        char cmd[2048], log[512], line[512], made[512] = "";
        snprintf(log, sizeof log, "%s/made-%zu.log", g_dir, i);
        snprintf(cmd, sizeof cmd,
                 XVFB "%s view --scene %s/scene.json --size 160x90 --method "
                      "curv %s --frames 3 --stats > %s",
                 CURVAO_CLI_PATH, g_dir, k_cases[i].extra, log);
        assert_int_equal(run(cmd), 0);
        FILE *f = fopen(log, "r");
        assert_non_null(f);
        while (fgets(line, sizeof line, f))
            if (strncmp(line, "view: made: ", 12) == 0)
                snprintf(made, sizeof made, "%s", line + 12);
        fclose(f);
        made[strcspn(made, "\n")] = '\0';
        print_message("%s: %s\n", k_cases[i].extra, made);
        assert_string_equal(made, k_cases[i].want);
    }
}

int main(void)
{
    const char *why = no_x_reason();
    if (why) {
        /* ctest's SKIP_RETURN_CODE: reported as skipped, not failed */
        printf("SKIP: %s\n", why);
        return 77;
    }
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_view_shaded_round_trip),
        cmocka_unit_test(test_view_ao_round_trip),
        cmocka_unit_test(test_view_orbit_round_trip),
        cmocka_unit_test(test_view_knob_round_trip),
        cmocka_unit_test(test_view_state_restart),
        cmocka_unit_test(test_view_mesh_source_round_trip),
        cmocka_unit_test(test_view_xdotool_session),
        cmocka_unit_test(test_view_split),
        cmocka_unit_test(test_view_t_h_slider),
        cmocka_unit_test(test_view_curvature_display),
        cmocka_unit_test(test_view_live_error),
        cmocka_unit_test(test_view_camera_path),
        cmocka_unit_test(test_view_made_when_used),
        cmocka_unit_test(test_view_divider_drag),
    };
    return cmocka_run_group_tests(tests, setup, teardown);
}
