/* cmd_reference.c - `curvao reference`: the Embree ground truth. */
#include "cli_cmds.h"
#include "pipeline.h"
#include "outdir.h"
#include "util.h"
#include "img.h"
#include "reference.h"

#include <getopt.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* Bounds on what scales the work (the usage text says them too). */
#define REF_CLI_MAX_SPP 1048576
#define REF_CLI_MAX_THREADS 4096
/* k_usage spells the bounds out; these keep it honest. */
_Static_assert(UTIL_MAX_SIZE == 16384, "k_usage says --size 1..16384");
_Static_assert(REF_CLI_MAX_SPP == 1048576, "k_usage says --spp 1..1048576");
_Static_assert(REF_CLI_MAX_THREADS == 4096, "k_usage says --threads 0..4096");

static const char k_usage[] =
    "usage: curvao reference --scene FILE --out DIR [options]\n"
    "\n"
    "Ray-traced reference AO: per pixel a primary ray through the pixel\n"
    "centre, then cosine-distributed rays of length R (the scene's "
    "ao.radius),\n"
    "binary visibility. Writes DIR/ao.exr, stderr.exr, depth.exr, normal.exr\n"
    "and ao.png. Finished renders are cached (see --cache).\n"
    "\n"
    "  --scene FILE         scene file (JSON)\n"
    "  --out DIR            output directory (created; not the root, at most\n"
    "                       1000 bytes)\n"
    "  --size WxH           image size, 1..16384 each (default 1280x720)\n"
    "  --spp N              AO rays per pixel, 1..1048576 (max when adaptive;\n"
    "                       default 256)\n"
    "  --target-stderr E    stop a pixel once its standard error is below E,\n"
    "                       in (0, 1]\n"
    "  --seed S             sample seed, 0..4294967295 (default 0)\n"
    "  --threads N          0..4096, 0 = all cores (default)\n"
    "  --cache DIR          cache directory (default $CURVAO_CACHE_DIR, else\n"
    "                       the source tree's .cache/reference); --no-cache\n"
    "                       to bypass\n"
    "  --quiet              no progress on stderr\n"
    "  --help               this text\n";

int cli_cmd_reference(int argc, char **argv)
{
    static const struct option longs[] = {
        {"scene", required_argument, NULL, 's'},
        {"out", required_argument, NULL, 'o'},
        {"size", required_argument, NULL, 'z'},
        {"spp", required_argument, NULL, 'n'},
        {"target-stderr", required_argument, NULL, 'e'},
        {"seed", required_argument, NULL, 'd'},
        {"threads", required_argument, NULL, 't'},
        {"cache", required_argument, NULL, 'c'},
        {"no-cache", no_argument, NULL, 'C'},
        {"quiet", no_argument, NULL, 'q'},
        {"help", no_argument, NULL, 'h'},
        {NULL, 0, NULL, 0}};
    const char *scene_path = NULL, *out = NULL;
    ref_desc d = {0};
    d.width = 1280;
    d.height = 720;
    d.cache_dir = ref_cache_dir();
    int c;
    char err[1024];
    optind = 1;
    int idx = 0;
    while ((c = getopt_long(argc, argv, "", longs, &idx)) != -1) {
        const char *expected = NULL;
        long v;
        switch (c) {
        case 's': scene_path = optarg; break;
        case 'o':
            if (!util_check_out_dir(optarg, err, sizeof err)) {
                fprintf(stderr, "curvao reference: --out: %s\n", err);
                return CLI_USAGE;
            }
            out = optarg;
            break;
        case 'z':
            if (!util_parse_size(optarg, &d.width, &d.height))
                expected = "WxH with W and H integers in [1, " UTIL_STR(
                    UTIL_MAX_SIZE) "]";
            break;
        case 'n':
            if (util_parse_long(optarg, 1, REF_CLI_MAX_SPP, &v))
                d.spp = (int)v;
            else
                expected = "an integer in [1, " UTIL_STR(REF_CLI_MAX_SPP) "]";
            break;
        case 'e':
            if (!ref_parse_target_stderr(optarg, &d.target_stderr))
                expected = "a number in (0, 1]";
            break;
        case 'd':
            if (util_parse_long(optarg, 0, (long)UINT32_MAX, &v))
                d.seed = (uint32_t)v;
            else
                expected = "an integer in [0, 4294967295]";
            break;
        case 't':
            if (util_parse_long(optarg, 0, REF_CLI_MAX_THREADS, &v))
                d.threads = (int)v;
            else
                expected = "an integer in [0, " UTIL_STR(
                    REF_CLI_MAX_THREADS) "] (0 = all cores)";
            break;
        case 'c': d.cache_dir = optarg; break;
        case 'C': d.cache_dir = NULL; break;
        case 'q': d.quiet = true; break;
        case 'h': fputs(k_usage, stdout); return CLI_OK;
        default: /* getopt has said which option */
            fputs("curvao reference: see curvao reference --help\n", stderr);
            return CLI_USAGE;
        }
        if (expected) {
            fprintf(stderr, "curvao reference: --%s: expected %s, got \"%s\"\n",
                    longs[idx].name, expected, optarg);
            return CLI_USAGE;
        }
    }
    if (!scene_path || !out || optind < argc) {
        fprintf(stderr,
                "curvao reference: %s\ncurvao reference: see curvao "
                "reference --help\n",
                optind < argc ? "unexpected argument"
                              : "--scene and --out are required");
        return CLI_USAGE;
    }
    scene s;
    scene_error se;
    if (!pipe_load_scene(scene_path, &s, &se)) {
        fprintf(stderr, "curvao reference: %s\n", se.msg);
        return CLI_USAGE;
    }
    /* The whole directory appears at once or not at all. */
    outdir od;
    if (!outdir_begin(&od, out, err, sizeof err)) {
        fprintf(stderr, "curvao reference: --out %s\n", err);
        scene_free(&s);
        return CLI_USAGE;
    }
    ref_image img;
    ref_stats st;
    bool ok = ref_render(&s, &d, &img, &st, err, sizeof err);
    if (ok) {
        ok = ref_write_dir(&img, od.tmp, err, sizeof err) &&
             img_write_in(od.tmp, "ao.png", img.width, img.height, 1, img.ao,
                          err, sizeof err) &&
             outdir_commit(&od, err, sizeof err);
        if (!d.quiet)
            fprintf(stderr, "reference %s: cache key %s%s\n", scene_path,
                    st.cache_key, st.from_cache ? " (from cache)" : "");
        ref_image_free(&img);
    }
    scene_free(&s);
    if (!ok) {
        outdir_abort(&od);
        fprintf(stderr, "curvao reference: %s\n", err);
        return CLI_FAILED;
    }
    return CLI_OK;
}
