/* bench_presets.c - what the benchmark runs when not told: the scenes, the
 * method presets of a full and a quick run, the sweeps' and the sheets'
 * methods, the stiff set, and the other defaults. */
#include "bench_internal.h"
#include "util.h"

#include <limits.h>
#include <stdio.h>
#include <string.h>
#include <unistd.h>

/* The source tree the build came from (src/tools/CMakeLists.txt). */
#ifndef CURVAO_SOURCE_DIR
#define CURVAO_SOURCE_DIR ""
#endif

static const char *const k_default_scenes[] = {
    "bench/scenes/spheres.json", "bench/scenes/room.json",
    "bench/scenes/suzanne.json", "bench/scenes/dragon.json"};

/* Presets: the first of each method is its default, shown in the sheets. */
/* curv's ablation rows: the hidden underside of silhouettes, off by
   default (overhang=on, docs/DESIGN.md 13.11), six and eight horizon taps a
   slice side instead of four (steps=6, steps=8: 13.12, 13.13), overhang=on
   with eight, the curvature term alone
   (contact=off), the two screen axes without the diagonals (slices=2,
   docs/DESIGN.md 10.7), the crease tiles read as wedges and quarter-horizon
   shares instead of slices (horizon=wedge, 10.6), and that without its crease
   half, the crease tiles' mask (the same AO on every pixel: what the mask
   saves, 10.1); the normals=depth rows price depth-only input for curv and gtao
   (docs/DESIGN.md 11), the scale rows the other size for both (curv runs
   at half size by default, 13.2, 13.3). */
static const char *const k_full_methods[] = {"curv",
                                             "curv:overhang=on",
                                             "curv:steps=6",
                                             "curv:steps=8",
                                             "curv:overhang=on,steps=8",
                                             "curv:contact=off",
                                             "curv:slices=2",
                                             "curv:horizon=wedge",
                                             "curv:horizon=wedge,crease=off",
                                             "curv:mask=off",
                                             "curv:shape=quadric",
                                             "curv:normals=depth",
                                             "curv:scale=1",
                                             "curv-ball",
                                             "curv-ball:est=div",
                                             "curv-ball:step=auto",
                                             "curv-ball:source=mesh",
                                             "curv-cap",
                                             "curv-paper",
                                             "hbao",
                                             "hbao:dirs=8,steps=6",
                                             "hbao:dirs=4,steps=4,blur=2",
                                             "crytek",
                                             "crytek:samples=8",
                                             "gtao",
                                             "gtao:denoise=1",
                                             "gtao:slices=4,steps=6",
                                             "gtao:slices=1,steps=2",
                                             "gtao:normals=depth",
                                             "gtao:scale=0.5"};
static const char *const k_quick_methods[] = {"curv",
                                              "curv-ball",
                                              "curv-ball:est=div",
                                              "curv-ball:step=auto",
                                              "curv-ball:source=mesh",
                                              "curv-cap",
                                              "curv-paper",
                                              "hbao:dirs=8,steps=4",
                                              "crytek:samples=8",
                                              "gtao"};
static const char *const k_sweep_methods[] = {"floor",
                                              "curv",
                                              "curv-ball",
                                              "curv-ball:step=auto",
                                              "hbao:dirs=8,steps=6",
                                              "crytek:samples=8",
                                              "gtao"};
static const char *const k_sheet_methods[] = {
    "curv",   "curv-ball", "curv-ball:step=auto", "curv-paper", "hbao",
    "crytek", "gtao"};
/* The path suite: the default curvature method, its screen-space
   curvature term alone (contact=off: the same estimate without the horizon
   of the crease tiles), the screen-space and the per-vertex curvature
   (issue: the screen-space estimate must be no less stable than the
   per-vertex one), GTAO with its per-frame noise and with
   its denoiser (what users ship), HBAO: README's motion table and one cheap
   point more for the flicker plot (curv-ball); curv at full size, and with
   the two axes alone at full size (the default before), what the half size
   and the diagonals do under motion (docs/DESIGN.md 10.7); curv with the
   hidden undersides (overhang=on), what that term costs in flicker
   (docs/DESIGN.md 13.11), and with six taps a side (steps=6, 13.13).
   gtao:noise=fixed, in the set before, cost as much as gtao and is left to
   --path-method (the suite's 3-minute budget, docs/DESIGN.md 12). */
static const char *const k_path_methods[] = {
    "curv",         "curv:overhang=on",
    "curv:steps=6", "curv:contact=off",
    "curv:scale=1", "curv:slices=2,scale=1",
    "curv-ball",    "curv-ball:source=mesh",
    "gtao",         "gtao:denoise=1",
    "hbao"};
static const char *const k_quick_path_methods[] = {"curv", "gtao",
                                                   "gtao:denoise=1"};
static const char *const k_summary_path_methods[] = {
    "curv", "curv:contact=off", "curv-ball:source=mesh",
    "gtao", "gtao:denoise=1",   "hbao"};
/* gtao:scale=0.5: GTAO at half size, the cheapest preset near curv's
   cost. */
static const char *const k_summary_methods[] = {
    "curv", "curv-ball:step=auto", "gtao:slices=1,steps=2",
    "gtao", "gtao:scale=0.5",      "hbao"};
_Static_assert(sizeof k_sheet_methods / sizeof *k_sheet_methods ==
                   BENCH_SHEET_PANELS,
               "BENCH_SHEET_PANELS counts k_sheet_methods");

#define COUNT(a) ((int)(sizeof(a) / sizeof *(a)))

/* The default stiff directory, relative to the source tree. */
static const char k_default_stiff[] = "bench/scenes/stiff";
/* Where the resolved defaults live (the options point into it). */
static char k_resolved[COUNT(k_default_scenes) + 1][4096];

static bool exists_in(const char *dir, const char *rel, char *out, size_t n)
{
    int len = snprintf(out, n, "%s/%s", dir, rel);
    return len > 0 && (size_t)len < n && access(out, F_OK) == 0;
}

void bench_resolve_default(const char *rel, char *out, size_t n)
{
    if (CURVAO_SOURCE_DIR[0] && exists_in(CURVAO_SOURCE_DIR, rel, out, n))
        return;
    char exe[4096];
    ssize_t len = readlink("/proc/self/exe", exe, sizeof exe - 1);
    if (len > 0) {
        exe[len] = '\0';
        /* The executable's folder and up to four above it (build/src/cli,
           an install's bin, ...). */
        for (int up = 0; up <= 4; up++) {
            char *slash = strrchr(exe, '/');
            if (!slash || slash == exe)
                break;
            *slash = '\0';
            if (exists_in(exe, rel, out, n))
                return;
        }
    }
    snprintf(out, n, "%s", rel);
}

const bench_list bench_sweep_methods = {k_sweep_methods,
                                        COUNT(k_sweep_methods)};
const bench_list bench_sheet_methods = {k_sheet_methods,
                                        COUNT(k_sheet_methods)};
const bench_list bench_summary_methods = {k_summary_methods,
                                          COUNT(k_summary_methods)};
const bench_list bench_summary_path_methods = {k_summary_path_methods,
                                               COUNT(k_summary_path_methods)};

/* From a few pixels, where the baselines' steps crowd together, to more
   than the sweep's image height (issue 14: radii users set). */
const double bench_radius_px[] = {10, 25, 50, 100, 200, 500};
const int bench_radius_px_count = COUNT(bench_radius_px);

/* scale_1 is the base that the scaled copies must match. */
const bench_stiff_scene bench_stiff_scenes[] = {
    {"scale_1", BENCH_STIFF_BASE},     {"scale_1e-4", BENCH_STIFF_SCALED},
    {"scale_1e4", BENCH_STIFF_SCALED}, {"near_far", BENCH_STIFF_OTHER},
    {"plane_80", BENCH_STIFF_OTHER},   {"plane_89", BENCH_STIFF_OTHER},
    {"plane_89_9", BENCH_STIFF_OTHER}, {"thin", BENCH_STIFF_OTHER},
    {"coincident", BENCH_STIFF_OTHER}, {"degenerate", BENCH_STIFF_OTHER}};
const int bench_stiff_scene_count = COUNT(bench_stiff_scenes);

/* A panel shows one method with its curvature taps either at their default
 * spacing or at the scale of R (step=auto); quick runs measure other presets
 * than the panels' own, so the first measured preset of the panel's method
 * and tap scale fills it. Per-vertex curvature (source=mesh) has no panel. */
int bench_sheet_panel(const pipe_method *m)
{
    if (m->kind != PIPE_KIND_AO || m->mesh_source)
        return -1;
    bool auto_step = m->desc.tap_step == CAO_TAP_STEP_AUTO;
    for (int i = 0; i < COUNT(k_sheet_methods); i++) {
        pipe_method p;
        char err[256];
        if (pipe_parse_method(k_sheet_methods[i], &p, err, sizeof err) &&
            p.desc.method == m->desc.method &&
            (p.desc.tap_step == CAO_TAP_STEP_AUTO) == auto_step)
            return i;
    }
    return -1;
}

void bench_opts_init(bench_opts *o)
{
    memset(o, 0, sizeof *o);
    o->stiff_dir = k_default_stiff; /* resolved by bench_opts_defaults */
    o->sweeps = true;
    o->precompute = true;
    o->still = true;
}

bool bench_parse_sizes(const char *list, bench_opts *o)
{
    char buf[256];
    snprintf(buf, sizeof buf, "%s", list);
    o->size_count = 0;
    for (char *s = strtok(buf, ","); s; s = strtok(NULL, ",")) {
        if (o->size_count == BENCH_MAX_SIZES ||
            !util_parse_size(s, &o->sizes[o->size_count][0],
                             &o->sizes[o->size_count][1]))
            return false;
        o->size_count++;
    }
    return o->size_count > 0;
}

const char *const *bench_default_path_methods(bool quick, int *count)
{
    *count = quick ? COUNT(k_quick_path_methods) : COUNT(k_path_methods);
    return quick ? k_quick_path_methods : k_path_methods;
}

void bench_opts_defaults(bench_opts *o)
{
    if (o->scene_count == 0)
        for (int i = 0; i < COUNT(k_default_scenes); i++) {
            bench_resolve_default(k_default_scenes[i], k_resolved[i],
                                  sizeof k_resolved[i]);
            o->scenes[o->scene_count++] = k_resolved[i];
        }
    if (o->stiff_dir == k_default_stiff) {
        char *d = k_resolved[COUNT(k_default_scenes)];
        bench_resolve_default(k_default_stiff, d, sizeof k_resolved[0]);
        o->stiff_dir = d;
    }
    if (o->method_count == 0) {
        const char *const *m = o->quick ? k_quick_methods : k_full_methods;
        int n = o->quick ? COUNT(k_quick_methods) : COUNT(k_full_methods);
        for (int i = 0; i < n; i++)
            o->methods[o->method_count++] = m[i];
    }
    if (o->width == 0) {
        o->width = o->quick ? 480 : 1280;
        o->height = o->quick ? 270 : 720;
    }
    /* Modest: the reference is traced at every radius of the sweep. */
    if (o->radius_width == 0) {
        o->radius_width = o->quick ? 240 : 480;
        o->radius_height = o->quick ? 135 : 270;
    }
    if (o->size_count == 0)
        bench_parse_sizes(o->quick ? "240x135,480x270,960x540"
                                   : "640x360,1280x720,1920x1080,3840x2160",
                          o);
    if (o->frames == 0)
        o->frames = o->quick ? 8 : 30;
    if (o->seconds == 0)
        o->seconds = o->quick ? 0.5 : 1.5;
    if (o->target_stderr == 0)
        o->target_stderr = o->quick ? 0.02f : 0.01f;
    o->max_spp = o->quick ? 256 : 1024;
    if (o->path_method_count == 0) {
        int n;
        const char *const *m = bench_default_path_methods(o->quick, &n);
        for (int i = 0; i < n; i++)
            o->path_methods[o->path_method_count++] = m[i];
    }
    /* 30 frames over the path (7.5 per second of a 4 s one). 120 (30 fps,
       the example) took 4x the time for the same figures within
       this machine's run-to-run noise: every fourth frame of a 120-frame
       run moved a row's median frame time by 0.7 % and p99 by 5 % (medians
       over the rows), two runs of the same 120 frames moved them by 41 %
       (docs/DESIGN.md 12). */
    if (o->path_frames == 0)
        o->path_frames = o->quick ? 24 : 30;
    if (o->path_width == 0) {
        o->path_width = o->quick ? 320 : 640;
        o->path_height = o->quick ? 180 : 360;
    }
    /* The motion capture is traced too: small, and few frames (README). */
    if (o->motion_frames == 0)
        o->motion_frames = o->quick ? 4 : 12;
    if (o->motion_width == 0) {
        o->motion_width = o->quick ? 160 : 320;
        o->motion_height = o->quick ? 90 : 180;
    }
    if (o->motion_ref_spp == 0)
        o->motion_ref_spp = o->quick ? 64 : 256;
}
