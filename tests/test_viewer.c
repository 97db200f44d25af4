/* test_viewer.c - `curvao view` under Xvfb: the viewer in its test mode
 * (--frames N: draws, saves and exits without input) on a scene written
 * here (not one of the repository's), then `curvao render` of the state it
 * saved must give the same picture within 1/255 per pixel; shaded and AO
 * only, with the camera as the scene has it and after an orbit; and a
 * session driven by xdotool (drag, wheel, F12, Escape). Skipped
 * with a message where xvfb-run is missing or no X server starts. */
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

/* Largest |a - b| over the first min(channels) channels. */
static double max_diff(const char *a_path, const char *b_path)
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
        for (size_t i = 0; i < (size_t)aw * (size_t)ah; i++)
            for (int k = 0; k < c; k++)
                d = fmax(d, fabs((double)a[i * (size_t)ac + (size_t)k] -
                                 (double)b[i * (size_t)bc + (size_t)k]));
    }
    free(a);
    free(b);
    return d;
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
    "xdotool key --window \"$w\" Escape\n"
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
    };
    return cmocka_run_group_tests(tests, setup, teardown);
}
