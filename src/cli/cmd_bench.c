/* cmd_bench.c - `curvao bench`: the command line of the benchmark. The
 * options become a bench_opts (bench_exec.h); the bench wing runs it
 * (src/tools/bench: presets, timing, measuring, sweeps, suites, reports) and
 * this file turns its status into the exit code: 0 ok, 1 a run failed or an
 * output could not be written (then nothing is published), 2 bad usage or a
 * bad scene or output directory (checked before any work).
 */
#include "bench.h"
#include "bench_exec.h"
#include "cli_cmds.h"
#include "pipeline.h"
#include "reference.h"
#include "util.h"

#include <getopt.h>
#include <stdbool.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static const char k_usage[] =
    "usage: curvao bench [options]\n"
    "\n"
    "Times every method and preset on every scene and measures its error\n"
    "against the ray-traced reference (cached in $CURVAO_CACHE_DIR, else\n"
    "the source tree's .cache/reference); sweeps resolution and AO\n"
    "radius; runs the stiff scenes for the stability table. Writes\n"
    "OUT/results.csv, results.json, results.md and per-scene EXRs; plots and\n"
    "comparison sheets go to IMAGES.\n"
    "\n"
    "  --scene FILE        a scene (repeatable; default: the built-in four)\n"
    "  --method SPEC       a method preset (repeatable; default: all presets;\n"
    "                      methods and their settings below, raytrace aside:\n"
    "                      it is the reference)\n"
    "  --size WxH          main resolution (default 1280x720; quick 480x270)\n"
    "  --sizes LIST        resolution sweep, e.g. 640x360,1920x1080\n"
    "  --no-sweeps         skip the resolution and radius sweeps\n"
    "  --radius-size WxH   the radius sweep's size (default 480x270; quick\n"
    "                      240x135): time and error against a reference\n"
    "                      traced at each radius, about 10 to 500 px\n"
    "  --no-precompute     skip timing the per-vertex curvature precompute\n"
    "                      (each scene, and the full dragon unless --quick)\n"
    "  --stiff DIR         stiff scenes (default bench/scenes/stiff of the\n"
    "                      source tree)\n"
    "  --no-stiff          skip the stability table\n"
    "  --id ID             run id in every row (default: the start time,\n"
    "                      YYYYmmdd-HHMMSS)\n"
    "  --out DIR           results (default bench/results/<run id>)\n"
    "  --images DIR        plots and sheets (default OUT/images)\n"
    "  --frames N          timed frames per measurement (default 30)\n"
    "  --seconds S         time budget per measurement (default 1.5)\n"
    "  --target-stderr E   reference accuracy, in (0, 1] (default 0.01;\n"
    "                      quick 0.02)\n"
    "  --backend NAME      egl (default) or osmesa\n"
    "  --depth KIND        depth handed to the library: linear (default), hw\n"
    "                      or hw-reverse (as for render)\n"
    "  --quick             small sizes, fewer presets and frames (CI)\n"
    "  --report-resources  print passes, programs and bytes per method\n"
    "  --path              also the path suite: every scene with a "
    "camera_path\n"
    "                      flown by each path preset (frame-time "
    "distribution,\n"
    "                      motion flicker, still-camera noise; the log says\n"
    "                      where its time went, per scene and stage)\n"
    "  --path-only         the path suite alone\n"
    "  --path-method SPEC  a path preset (repeatable; default: the path\n"
    "                      presets listed below)\n"
    "  --path-frames N     frames over the whole path (default 30; quick 24)\n"
    "  --path-size WxH     path resolution (default 640x360; quick 320x180)\n"
    "  --motion-frames N   consecutive 30 fps frames for flicker, 2..64\n"
    "                      (default 12; quick 4)\n"
    "  --motion-size WxH   their size, traced too (default 320x180)\n"
    "  --motion-spp N      the reference's rays per pixel there (default 256)\n"
    "  --help              this text\n";

/* The default path presets, from the list the bench runs (bench_presets.c),
   not a copy of it. */
static void print_path_presets(FILE *f, bool quick)
{
    int n;
    const char *const *m = bench_default_path_methods(quick, &n);
    fputs(quick ? "  quick:" : "path presets (--path-method), default:", f);
    for (int i = 0; i < n; i++)
        fprintf(f, "%s %s", i ? "," : "", m[i]);
    fputc('\n', f);
}

static void print_usage(FILE *f)
{
    fputs(k_usage, f);
    fputc('\n', f);
    print_path_presets(f, false);
    print_path_presets(f, true);
    fputc('\n', f);
    pipe_print_method_help(f);
}

/* Room for what an option's value should have been. */
enum { EXPECT_LEN = 160 };

/* An integer option within [lo, hi]; otherwise expect says what it should
   have been. */
static void expect_int(const char *text, long lo, long hi, int *out,
                       char *expect)
{
    long v;
    if (util_parse_long(text, lo, hi, &v))
        *out = (int)v;
    else
        snprintf(expect, EXPECT_LEN, "an integer in [%ld, %ld]", lo, hi);
}

/* A WxH option, likewise. */
static void expect_size(const char *text, int *w, int *h, char *expect)
{
    if (!util_parse_size(text, w, h))
        snprintf(expect, EXPECT_LEN, "WxH with W and H integers in [1, %d]",
                 UTIL_MAX_SIZE);
}

static int parse_args(int argc, char **argv, bench_opts *o)
{
    static const struct option longs[] = {
        {"scene", required_argument, NULL, 's'},
        {"method", required_argument, NULL, 'm'},
        {"size", required_argument, NULL, 'z'},
        {"sizes", required_argument, NULL, 'Z'},
        {"no-sweeps", no_argument, NULL, 'W'},
        {"radius-size", required_argument, NULL, 'R'},
        {"no-precompute", no_argument, NULL, 'P'},
        {"stiff", required_argument, NULL, 'S'},
        {"no-stiff", no_argument, NULL, 'N'},
        {"out", required_argument, NULL, 'o'},
        {"id", required_argument, NULL, 'I'},
        {"images", required_argument, NULL, 'i'},
        {"frames", required_argument, NULL, 'f'},
        {"seconds", required_argument, NULL, 't'},
        {"target-stderr", required_argument, NULL, 'e'},
        {"backend", required_argument, NULL, 'b'},
        {"depth", required_argument, NULL, 'd'},
        {"quick", no_argument, NULL, 'q'},
        {"report-resources", no_argument, NULL, 'r'},
        {"path", no_argument, NULL, 'p'},
        {"path-only", no_argument, NULL, 'O'},
        {"path-method", required_argument, NULL, 'M'},
        {"path-frames", required_argument, NULL, 'F'},
        {"path-size", required_argument, NULL, 'Y'},
        {"motion-frames", required_argument, NULL, 'k'},
        {"motion-size", required_argument, NULL, 'y'},
        {"motion-spp", required_argument, NULL, 'x'},
        {"help", no_argument, NULL, 'h'},
        {NULL, 0, NULL, 0}};
    bench_opts_init(o);
    char err[512];
    int c;
    optind = 1;
    int idx = 0;
    while ((c = getopt_long(argc, argv, "", longs, &idx)) != -1) {
        /* what the option's value should have been, when it is not */
        char expect[EXPECT_LEN] = "";
        pipe_method m;
        switch (c) {
        case 's':
            if (o->scene_count == BENCH_MAX_SCENES)
                snprintf(expect, sizeof expect, "at most %d scenes",
                         BENCH_MAX_SCENES);
            else
                o->scenes[o->scene_count++] = optarg;
            break;
        case 'm':
            if (!pipe_parse_method(optarg, &m, err, sizeof err) ||
                m.kind != PIPE_KIND_AO) {
                fprintf(stderr, "curvao bench: %s\n",
                        m.kind != PIPE_KIND_AO
                            ? "--method: raytrace is the reference, not a row"
                            : err);
                return CLI_USAGE;
            }
            if (o->method_count == BENCH_MAX_METHODS)
                snprintf(expect, sizeof expect, "at most %d methods",
                         BENCH_MAX_METHODS);
            else
                o->methods[o->method_count++] = optarg;
            break;
        case 'z': expect_size(optarg, &o->width, &o->height, expect); break;
        case 'Z':
            if (!bench_parse_sizes(optarg, o))
                snprintf(expect, sizeof expect,
                         "a list of at most %d sizes WxH,WxH,... with W and H "
                         "integers in [1, %d]",
                         BENCH_MAX_SIZES, UTIL_MAX_SIZE);
            break;
        case 'W': o->sweeps = false; break;
        case 'R':
            expect_size(optarg, &o->radius_width, &o->radius_height, expect);
            break;
        case 'P': o->precompute = false; break;
        case 'S': o->stiff_dir = optarg; break;
        case 'N': o->stiff_dir = NULL; break;
        case 'o': o->out_dir = optarg; break;
        case 'I':
            o->run_id = optarg;
            if (!*optarg || strlen(optarg) >= sizeof(((bench_run *)0)->id))
                snprintf(expect, sizeof expect,
                         "a non-empty id of at most %zu characters",
                         sizeof(((bench_run *)0)->id) - 1);
            break;
        case 'i': o->images_dir = optarg; break;
        case 'f':
            expect_int(optarg, 1, BENCH_MAX_FRAMES, &o->frames, expect);
            break;
        case 't':
            if (!util_parse_double(optarg, true, &o->seconds))
                snprintf(expect, sizeof expect, "a number of seconds > 0");
            break;
        case 'e':
            if (!ref_parse_target_stderr(optarg, &o->target_stderr))
                snprintf(expect, sizeof expect, "a number in (0, 1]");
            break;
        case 'b':
            if (!ctx_backend_from_name(optarg, &o->backend))
                snprintf(expect, sizeof expect, "egl or osmesa");
            break;
        case 'd':
            if (!pipe_parse_depth(optarg, &o->depth))
                snprintf(expect, sizeof expect, "linear, hw or hw-reverse");
            break;
        case 'q': o->quick = true; break;
        case 'r': o->report_resources = true; break;
        case 'p': o->paths = true; break;
        case 'O':
            o->paths = true;
            o->still = o->sweeps = o->precompute = false;
            o->stiff_dir = NULL;
            break;
        case 'M':
            if (o->path_method_count == BENCH_MAX_METHODS)
                snprintf(expect, sizeof expect, "at most %d path methods",
                         BENCH_MAX_METHODS);
            else
                o->path_methods[o->path_method_count++] = optarg;
            break;
        case 'F':
            expect_int(optarg, 2, BENCH_MAX_PATH_FRAMES, &o->path_frames,
                       expect);
            break;
        case 'Y':
            expect_size(optarg, &o->path_width, &o->path_height, expect);
            break;
        case 'k':
            expect_int(optarg, 2, BENCH_MAX_MOTION_FRAMES, &o->motion_frames,
                       expect);
            break;
        case 'y':
            expect_size(optarg, &o->motion_width, &o->motion_height, expect);
            break;
        case 'x':
            expect_int(optarg, 1, BENCH_MAX_MOTION_SPP, &o->motion_ref_spp,
                       expect);
            break;
        case 'h': print_usage(stdout); return -1;
        default:
            fprintf(stderr, "curvao bench: see curvao bench --help\n");
            return CLI_USAGE;
        }
        if (expect[0]) {
            fprintf(stderr,
                    "curvao bench: --%s: expected %s, got \"%s\" (curvao "
                    "bench --help lists the options)\n",
                    longs[idx].name, expect, optarg);
            return CLI_USAGE;
        }
    }
    if (optind < argc) {
        fprintf(stderr, "curvao bench: unexpected argument \"%s\"\n",
                argv[optind]);
        return CLI_USAGE;
    }
    bench_opts_defaults(o);
    return CLI_OK;
}

int cli_cmd_bench(int argc, char **argv)
{
    bench_opts o;
    int rc = parse_args(argc, argv, &o);
    if (rc != CLI_OK)
        return rc < 0 ? CLI_OK : rc;
    char err[1024] = "";
    switch (bench_execute(&o, err, sizeof err)) {
    case BENCH_STATUS_OK: return CLI_OK;
    case BENCH_STATUS_BAD_INPUT:
        fprintf(stderr, "curvao bench: %s\n", err);
        return CLI_USAGE;
    case BENCH_STATUS_SETUP_FAILED:
    case BENCH_STATUS_WRITE_FAILED:
        fprintf(stderr, "curvao bench: %s\n", err);
        return CLI_FAILED;
    case BENCH_STATUS_REPORT_FAILED:
    case BENCH_STATUS_RUN_FAILED: break;
    }
    return CLI_FAILED;
}
