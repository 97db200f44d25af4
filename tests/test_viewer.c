/* test_viewer.c - `curvao view` under Xvfb: the viewer in its test mode
 * (--frames N: draws, saves and exits without input) on a scene written
 * here (support/viewer_fixture.c, not one of the repository's), then
 * `curvao render` of the state it saved must give the same picture within
 * 1/255 per pixel; shaded and AO only, with the camera as the scene has it
 * and after an orbit, a knob change, per-vertex curvature, and a restart
 * from the saved state; a session driven by xdotool (drag, wheel, F12,
 * Escape); camera path playback against `render --time`; what each option
 * makes; without a display, the reason. The split view, T_h slider, kappa
 * and error displays:
 * test_viewer_display.c. Skipped with a message where xvfb-run is missing
 * or no X server starts. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <cmocka.h>

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "harness.h"
#include "viewer_fixture.h"

/* view -> screenshot + state; render of the state -> the same picture. */
static void round_trip(const char *tag, const char *method, const char *display,
                       const char *extra, const char *render_file)
{
    char cmd[2048], shot[512], state[512], out[512], rendered[600];
    snprintf(shot, sizeof shot, "%s/%s-view.png", th_viewer_dir(), tag);
    snprintf(state, sizeof state, "%s/%s-state.json", th_viewer_dir(), tag);
    snprintf(out, sizeof out, "%s/%s-render", th_viewer_dir(), tag);
    snprintf(
        cmd, sizeof cmd,
        TH_XVFB "%s view --scene %s/scene.json --size 320x180 --method %s "
                "--display %s --frames 4 %s --screenshot %s --save-state %s",
        CURVAO_CLI_PATH, th_viewer_dir(), method, display, extra, shot, state);
    assert_int_equal(th_viewer_run(cmd), 0);
    snprintf(cmd, sizeof cmd, "%s render --scene %s --size 320x180 --out %s",
             CURVAO_CLI_PATH, state, out);
    assert_int_equal(th_viewer_run(cmd), 0);
    snprintf(rendered, sizeof rendered, "%s/%s", out, render_file);
    double d = th_max_diff(shot, rendered);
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
    snprintf(a, sizeof a, "%s/moved-view.png", th_viewer_dir());
    snprintf(b, sizeof b, "%s/moved-again.png", th_viewer_dir());
    snprintf(cmd, sizeof cmd,
             TH_XVFB "%s view --state %s/moved-state.json --size 320x180 "
                     "--frames 2 --screenshot %s",
             CURVAO_CLI_PATH, th_viewer_dir(), b);
    assert_int_equal(th_viewer_run(cmd), 0);
    double d = th_max_diff(a, b);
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
    "&\n" TH_XDOTOOL_FIND_WINDOW
    "xdotool mousemove --window \"$w\" 560 250 mousedown 1\n"
    "for x in 550 540 530 520 510; do\n"
    "  xdotool mousemove --window \"$w\" $x 240; sleep 0.2\n"
    "done\n"
    "xdotool mouseup 1\n"
    "sleep 0.5\n"
    "xdotool mousemove --window \"$w\" 500 200 click 4\n"
    "sleep 0.5\n"
    "xdotool key --window \"$w\" F12\n"
    "sleep 1\n" TH_XDOTOOL_CLOSE_WINDOW;

static void test_view_xdotool_session(void **state)
{
    (void)state;
    th_viewer_xdotool("session.sh", k_session, CURVAO_CLI_PATH);
    char cmd[2048], json[512], out[512], a[512], b[600];
    snprintf(json, sizeof json, "%s/xd-1.json", th_viewer_dir());
    snprintf(a, sizeof a, "%s/xd-1.png", th_viewer_dir());
    snprintf(out, sizeof out, "%s/xd-render", th_viewer_dir());
    /* the drag moved the camera away from the scene file's */
    snprintf(cmd, sizeof cmd, "grep -q '\"eye\":.*0.4000000059604645, 1.1' %s",
             json);
    assert_int_not_equal(th_viewer_run(cmd), 0);
    snprintf(cmd, sizeof cmd, "%s render --scene %s --size 640x360 --out %s",
             CURVAO_CLI_PATH, json, out);
    assert_int_equal(th_viewer_run(cmd), 0);
    snprintf(b, sizeof b, "%s/shaded.png", out);
    double d = th_max_diff(a, b);
    print_message("xdotool: max |view - render| = %.6f (%.2f/255)\n", d,
                  d * 255);
    assert_true(d <= 1.0 / 255 + 1e-6);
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
    th_viewer_write("path.json", k_path_scene, scene, sizeof scene);
    for (int play = 0; play < 2; play++) {
        snprintf(shot, sizeof shot, "%s/path-%d.png", th_viewer_dir(), play);
        snprintf(log, sizeof log, "%s/path-%d.log", th_viewer_dir(), play);
        snprintf(cmd, sizeof cmd,
                 TH_XVFB "%s view --scene %s --size 320x180 --method "
                         "hbao:dirs=4,steps=4 %s --frames 6 --stats "
                         "--screenshot %s > %s",
                 CURVAO_CLI_PATH, scene, play ? "--play" : "--time 1.7", shot,
                 log);
        assert_int_equal(th_viewer_run(cmd), 0);
        double t = -1, dur = -1;
        int gbuf = -1;
        FILE *f = fopen(log, "r");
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
        snprintf(out, sizeof out, "%s/path-render-%d", th_viewer_dir(), play);
        snprintf(cmd, sizeof cmd,
                 "%s render --scene %s --size 320x180 --method "
                 "hbao:dirs=4,steps=4 --time %.9g --out %s",
                 CURVAO_CLI_PATH, scene, t, out);
        assert_int_equal(th_viewer_run(cmd), 0);
        snprintf(png, sizeof png, "%s/shaded.png", out);
        double d = th_max_diff(shot, png);
        print_message("path: max |view - render --time| = %.6f\n", d);
        assert_true(d <= 1.0 / 255 + 1e-6);
    }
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
        snprintf(log, sizeof log, "%s/made-%zu.log", th_viewer_dir(), i);
        snprintf(cmd, sizeof cmd,
                 TH_XVFB "%s view --scene %s/scene.json --size 160x90 --method "
                         "curv %s --frames 3 --stats > %s",
                 CURVAO_CLI_PATH, th_viewer_dir(), k_cases[i].extra, log);
        assert_int_equal(th_viewer_run(cmd), 0);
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

/* Without a display the viewer says why, in GLFW's words, and what to do;
 * exit 1 (the environment, not the input). */
static void test_view_without_display(void **state)
{
    (void)state;
    char cmd[2048], log[512], text[1024] = "";
    snprintf(log, sizeof log, "%s/no-display.txt", th_viewer_dir());
    snprintf(cmd, sizeof cmd,
             "env -u DISPLAY -u WAYLAND_DISPLAY %s view --scene %s/scene.json "
             "--size 160x90 --frames 1 2> %s",
             CURVAO_CLI_PATH, th_viewer_dir(), log);
    assert_int_equal(th_viewer_run(cmd), 1);
    th_read_text(log, text, sizeof text);
    print_message("%s", text);
    assert_non_null(strstr(text, "curvao view: cannot initialise GLFW: "));
    assert_null(strstr(text, "no reason given"));
    assert_non_null(strstr(text, "xvfb-run"));
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_view_shaded_round_trip),
        cmocka_unit_test(test_view_ao_round_trip),
        cmocka_unit_test(test_view_orbit_round_trip),
        cmocka_unit_test(test_view_knob_round_trip),
        cmocka_unit_test(test_view_state_restart),
        cmocka_unit_test(test_view_mesh_source_round_trip),
        cmocka_unit_test(test_view_xdotool_session),
        cmocka_unit_test(test_view_camera_path),
        cmocka_unit_test(test_view_made_when_used),
        cmocka_unit_test(test_view_without_display),
    };
    return TH_VIEWER_RUN_TESTS(tests);
}
