/* viewer_fixture.h - what the viewer's tests (test_viewer.c,
 * test_viewer_display.c) share: a scratch folder with the test scene
 * written into it (a cmocka group setup and teardown), why no X server can
 * be had (the tests exit 77, ctest's SKIP_RETURN_CODE), commands run under
 * Xvfb, the pieces of an xdotool session script, and pictures compared
 * pixel by pixel. Include after cmocka.h. */
#ifndef CURVAO_TEST_VIEWER_FIXTURE_H
#define CURVAO_TEST_VIEWER_FIXTURE_H

#include <stdbool.h>
#include <stddef.h>

/* Prefix of a command run under a fresh Xvfb server. */
#define TH_XVFB "xvfb-run -a -s \"-screen 0 1280x1024x24\" "

/* An xdotool session script's first lines after it has started the viewer
 * in the background ($pid): the viewer's window in $w (exit 3 if none
 * shows within 30 s), then a second for it to draw. */
#define TH_XDOTOOL_FIND_WINDOW                                                 \
    "pid=$!\n"                                                                 \
    "w=\n"                                                                     \
    "for i in $(seq 1 150); do\n"                                              \
    "  w=$(xdotool search --name 'curvao view' 2>/dev/null | head -1) || "     \
    "true\n"                                                                   \
    "  [ -n \"$w\" ] && break\n"                                               \
    "  sleep 0.2\n"                                                            \
    "done\n"                                                                   \
    "[ -n \"$w\" ] || { kill $pid; exit 3; }\n"                                \
    "sleep 1\n"

/* Its last lines: Escape closes the window. On a loaded machine the first
 * send can miss (BadWindow while the window is remapped after a save):
 * then it is sent once more, to the window found anew; wait checks the
 * viewer's own exit status. */
#define TH_XDOTOOL_CLOSE_WINDOW                                                \
    "xdotool key --window \"$w\" Escape 2>/dev/null || true\n"                 \
    "for i in $(seq 1 50); do kill -0 $pid 2>/dev/null || break; sleep 0.1; "  \
    "done\n"                                                                   \
    "if kill -0 $pid 2>/dev/null; then\n"                                      \
    "  w=$(xdotool search --name 'curvao view' | head -1)\n"                   \
    "  xdotool key --window \"$w\" Escape\n"                                   \
    "fi\n"                                                                     \
    "wait $pid\n"

/* The scratch folder (made by th_viewer_setup). */
const char *th_viewer_dir(void);

/* Group setup: makes the scratch folder and writes the test scene (a
 * floor, a sphere, a torus with an albedo, a box; R = 0.3) as scene.json
 * in it. Teardown removes the folder. */
int th_viewer_setup(void **state);
int th_viewer_teardown(void **state);

/* Why the tests cannot run here (no xvfb-run, no X server), or NULL. */
const char *th_viewer_no_x_reason(void);
/* true, with "SKIP: <why>" printed, where the tests cannot run here. */
bool th_viewer_skip_without_x(void);

/* A viewer test program's main: ctest's SKIP_RETURN_CODE 77 (reported as
 * skipped, not failed) where no X server starts, else the group run with
 * the scratch folder. */
#define TH_VIEWER_RUN_TESTS(tests)                                             \
    (th_viewer_skip_without_x()                                                \
         ? 77                                                                  \
         : cmocka_run_group_tests(tests, th_viewer_setup, th_viewer_teardown))

/* system(cmd)'s exit status; -1 if it did not exit. */
int th_viewer_run(const char *cmd);

/* Writes text to name in the scratch folder, its path in path[n]; fails
 * the test if it cannot. */
void th_viewer_write(const char *name, const char *text, char *path, size_t n);

/* An xdotool session: skips the test where xdotool is missing, else writes
 * script as name in the scratch folder and runs it under Xvfb as `bash
 * script CLI scene.json folder`; it must exit 0. */
void th_viewer_xdotool(const char *name, const char *script, const char *cli);

/* Largest |a - b| over the first min(channels) channels, columns
 * [x0, x1) (x1 <= 0: all); 1e9 if either cannot be read or the sizes
 * differ. */
double th_max_diff_cols(const char *a_path, const char *b_path, int x0, int x1);
/* The same over all columns. */
double th_max_diff(const char *a_path, const char *b_path);

#endif
