/* viewer_fixture.c - see viewer_fixture.h. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <cmocka.h>

#include "viewer_fixture.h"
#include "img.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/wait.h>
#include <unistd.h>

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

const char *th_viewer_dir(void)
{
    return g_dir;
}

int th_viewer_run(const char *cmd)
{
    int st = system(cmd);
    return WIFEXITED(st) ? WEXITSTATUS(st) : -1;
}

int th_viewer_setup(void **state)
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

int th_viewer_teardown(void **state)
{
    (void)state;
    char cmd[512];
    snprintf(cmd, sizeof cmd, "rm -rf '%s'", g_dir);
    return th_viewer_run(cmd) == 0 ? 0 : -1;
}

const char *th_viewer_no_x_reason(void)
{
    if (th_viewer_run("command -v xvfb-run >/dev/null 2>&1") != 0)
        return "xvfb-run not installed (Debian: xvfb, xauth)";
    if (th_viewer_run(TH_XVFB "true >/dev/null 2>&1") != 0)
        return "xvfb-run cannot start an X server";
    return NULL;
}

bool th_viewer_skip_without_x(void)
{
    const char *why = th_viewer_no_x_reason();
    if (why)
        printf("SKIP: %s\n", why);
    return why != NULL;
}

void th_viewer_write(const char *name, const char *text, char *path, size_t n)
{
    snprintf(path, n, "%s/%s", g_dir, name);
    FILE *f = fopen(path, "w");
    assert_non_null(f);
    fputs(text, f);
    fclose(f);
}

void th_viewer_xdotool(const char *name, const char *script, const char *cli)
{
    if (th_viewer_run("command -v xdotool >/dev/null 2>&1") != 0) {
        print_message("SKIP: xdotool not installed\n");
        skip();
    }
    char path[512], cmd[2048];
    th_viewer_write(name, script, path, sizeof path);
    snprintf(cmd, sizeof cmd, TH_XVFB "bash %s %s %s/scene.json %s", path, cli,
             g_dir, g_dir);
    assert_int_equal(th_viewer_run(cmd), 0);
}

double th_max_diff_cols(const char *a_path, const char *b_path, int x0, int x1)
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

double th_max_diff(const char *a_path, const char *b_path)
{
    return th_max_diff_cols(a_path, b_path, 0, 0);
}
