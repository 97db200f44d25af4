/* test_viewer_display.c - `curvao view` under Xvfb, what its displays
 * show: the split view's halves against `render` of each method, and the
 * divider dragged with xdotool; inside a sphere (kappa1 = kappa2 = 1/r,
 * closed form): the T_h slider against the C oracle, the kappa displays
 * against the colour map of 1/r; the live error against `curvao
 * reference` of the same view. Round trips, sessions and playback:
 * test_viewer.c. Skipped with a message where xvfb-run is missing or no X
 * server starts. */
#include "curvao_math.h"
#include "img.h"

#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <cmocka.h>

#include <math.h>
#include <stdbool.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "viewer_fixture.h"

/* Split view: left of the divider is method A's `render`, right of it
 * method B's (each side its own AO context on the one G-buffer), and the
 * two differ, so neither half can pass by showing the other method. */
static void test_view_split(void **state)
{
    (void)state;
    const char *a = "curv:step=auto", *b = "hbao:dirs=4,steps=4";
    char cmd[2048], shot[512], out[2][512], png[2][600];
    snprintf(shot, sizeof shot, "%s/split-view.png", th_viewer_dir());
    snprintf(cmd, sizeof cmd,
             TH_XVFB "%s view --scene %s/scene.json --size 320x180 --method %s "
                     "--split %s --divider 0.5 --display ao --frames 4 "
                     "--screenshot %s",
             CURVAO_CLI_PATH, th_viewer_dir(), a, b, shot);
    assert_int_equal(th_viewer_run(cmd), 0);
    for (int i = 0; i < 2; i++) {
        snprintf(out[i], sizeof out[i], "%s/split-%c", th_viewer_dir(),
                 'a' + i);
        snprintf(cmd, sizeof cmd,
                 "%s render --scene %s/scene.json --size 320x180 --method %s "
                 "--out %s",
                 CURVAO_CLI_PATH, th_viewer_dir(), i ? b : a, out[i]);
        assert_int_equal(th_viewer_run(cmd), 0);
        snprintf(png[i], sizeof png[i], "%s/ao.png", out[i]);
    }
    double left = th_max_diff_cols(shot, png[0], 0, 160),
           right = th_max_diff_cols(shot, png[1], 160, 320),
           left_b = th_max_diff_cols(shot, png[1], 0, 160),
           right_a = th_max_diff_cols(shot, png[0], 160, 320);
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
    th_viewer_write("inside.json", k_inside, path, n);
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
    snprintf(shot, sizeof shot, "%s/%s.png", th_viewer_dir(), tag);
    snprintf(cmd, sizeof cmd,
             TH_XVFB "%s view --scene %s --size 320x180 --method curv-cap "
                     "--display ao --frames 4 %s --screenshot %s "
                     "--save-state %s/%s.json",
             CURVAO_CLI_PATH, scene, extra, shot, th_viewer_dir(), tag);
    assert_int_equal(th_viewer_run(cmd), 0);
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
             CURVAO_CLI_PATH, th_viewer_dir(), th_viewer_dir());
    assert_int_equal(th_viewer_run(cmd), 0);
    snprintf(a, sizeof a, "%s/th-moved.png", th_viewer_dir());
    snprintf(b, sizeof b, "%s/th-render/ao.png", th_viewer_dir());
    assert_true(th_max_diff(a, b) <= 1.0 / 255 + 1e-6);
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
        snprintf(shot, sizeof shot, "%s/k%d.png", th_viewer_dir(), k);
        snprintf(cmd, sizeof cmd,
                 TH_XVFB "%s view --scene %s --size 320x180 --method curv "
                         "--display k%d --curv-range %g --frames 3 "
                         "--screenshot %s",
                 CURVAO_CLI_PATH, scene, k, range, shot);
        assert_int_equal(th_viewer_run(cmd), 0);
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
    snprintf(shot, sizeof shot, "%s/le-ao.png", th_viewer_dir());
    snprintf(eshot, sizeof eshot, "%s/le-err.png", th_viewer_dir());
    snprintf(log, sizeof log, "%s/le.log", th_viewer_dir());
    for (int i = 0; i < 2; i++) {
        snprintf(cmd, sizeof cmd,
                 TH_XVFB
                 "%s view --scene %s/scene.json --size 320x180 --method "
                 "curv-ball --display %s --live-error --wait-reference "
                 "--frames 3 --stats --screenshot %s > %s",
                 CURVAO_CLI_PATH, th_viewer_dir(), i ? "error" : "ao",
                 i ? eshot : shot, log);
        assert_int_equal(th_viewer_run(cmd), 0);
    }
    snprintf(cmd, sizeof cmd,
             "%s reference --scene %s/scene.json --size 80x45 --spp 256 "
             "--no-cache --quiet --out %s/le-ref",
             CURVAO_CLI_PATH, th_viewer_dir(), th_viewer_dir());
    assert_int_equal(th_viewer_run(cmd), 0);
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
    snprintf(ref, sizeof ref, "%s/le-ref/ao.exr", th_viewer_dir());
    assert_true(img_read(ref, &rw, &rh, &rc, &r, err, sizeof err));
    snprintf(ref, sizeof ref, "%s/le-ref/depth.exr", th_viewer_dir());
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

/* The divider dragged with the mouse (xdotool): the saved picture splits
 * where the drag ended, left of it method A's render, right of it B's. */
static const char k_divider_session[] =
    "set -e\n"
    "\"$1\" view --scene \"$2\" --size 640x360 --method curv:step=auto "
    "--split hbao:dirs=4,steps=4 --divider 0.75 --display ao --save "
    "\"$3/dv\" &\n" TH_XDOTOOL_FIND_WINDOW
    /* the first frames compile both sides' programs, from a cold shader
       cache in a fresh clone: the drag starts after them */
    "sleep 3\n"
    "xdotool mousemove --window \"$w\" 480 300 mousedown 1\n"
    "sleep 0.5\n"
    "for x in 500 520 540 560; do\n"
    "  xdotool mousemove --window \"$w\" $x 300; sleep 0.5\n"
    "done\n"
    /* frames see the button still down at x = 560: under a loaded CI
       machine (ctest -j2) 0.2 s steps and a 1 s hold once left the
       divider near x = 500 */
    "sleep 3\n"
    "xdotool mouseup 1\n"
    "sleep 1\n"
    "xdotool key --window \"$w\" F12\n"
    "sleep 1\n" TH_XDOTOOL_CLOSE_WINDOW;

static void test_view_divider_drag(void **state)
{
    (void)state;
    th_viewer_xdotool("divider.sh", k_divider_session, CURVAO_CLI_PATH);
    char cmd[2048], shot[512], png[2][600];
    for (int i = 0; i < 2; i++) {
        snprintf(cmd, sizeof cmd,
                 "%s render --scene %s/scene.json --size 640x360 --method %s "
                 "--out %s/dv-%c",
                 CURVAO_CLI_PATH, th_viewer_dir(),
                 i ? "hbao:dirs=4,steps=4" : "curv:step=auto", th_viewer_dir(),
                 'a' + i);
        assert_int_equal(th_viewer_run(cmd), 0);
        snprintf(png[i], sizeof png[i], "%s/dv-%c/ao.png", th_viewer_dir(),
                 'a' + i);
    }
    snprintf(shot, sizeof shot, "%s/dv-1.png", th_viewer_dir());
    double left = th_max_diff_cols(shot, png[0], 0, 560),
           right = th_max_diff_cols(shot, png[1], 560, 640),
           moved = th_max_diff_cols(shot, png[1], 480, 560);
    print_message("divider drag: [0, 560) vs A %.6f, [560, 640) vs B %.6f; "
                  "[480, 560) vs B %.4f (was B's before the drag)\n",
                  left, right, moved);
    assert_true(left <= 1.0 / 255 + 1e-6);
    assert_true(right <= 1.0 / 255 + 1e-6);
    assert_true(moved > 4.0 / 255);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_view_split),
        cmocka_unit_test(test_view_t_h_slider),
        cmocka_unit_test(test_view_curvature_display),
        cmocka_unit_test(test_view_live_error),
        cmocka_unit_test(test_view_divider_drag),
    };
    return TH_VIEWER_RUN_TESTS(tests);
}
