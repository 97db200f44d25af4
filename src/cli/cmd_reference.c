/* cmd_reference.c - `curvao reference`: the Embree ground truth. */
#include "cli_cmds.h"
#include "pipeline.h"
#include "util.h"
#include "img.h"
#include "reference.h"

#include <getopt.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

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
    "  --out DIR            output directory (created)\n"
    "  --size WxH           image size (default 1280x720)\n"
    "  --spp N              AO rays per pixel (max when adaptive; default "
    "256)\n"
    "  --target-stderr E    stop a pixel once its standard error is below E\n"
    "  --seed S             sample seed (default 0)\n"
    "  --threads N          0 = all cores (default)\n"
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
    char *end;
    optind = 1;
    int idx = 0;
    while ((c = getopt_long(argc, argv, "", longs, &idx)) != -1) {
        bool bad = false;
        switch (c) {
        case 's': scene_path = optarg; break;
        case 'o': out = optarg; break;
        case 'z': bad = !util_parse_size(optarg, &d.width, &d.height); break;
        case 'n':
            d.spp = (int)strtol(optarg, &end, 10);
            bad = *end || d.spp < 1;
            break;
        case 'e':
            d.target_stderr = strtof(optarg, &end);
            bad = *end || !(d.target_stderr > 0);
            break;
        case 'd':
            d.seed = (uint32_t)strtoul(optarg, &end, 10);
            bad = *end != '\0';
            break;
        case 't':
            d.threads = (int)strtol(optarg, &end, 10);
            bad = *end || d.threads < 0;
            break;
        case 'c': d.cache_dir = optarg; break;
        case 'C': d.cache_dir = NULL; break;
        case 'q': d.quiet = true; break;
        case 'h': fputs(k_usage, stdout); return CLI_OK;
        default: fputs(k_usage, stderr); return CLI_USAGE;
        }
        if (bad) {
            fprintf(stderr, "curvao reference: --%s: bad value \"%s\"\n%s",
                    longs[idx].name, optarg, k_usage);
            return CLI_USAGE;
        }
    }
    if (!scene_path || !out || optind < argc) {
        fprintf(stderr, "curvao reference: --scene and --out are required\n%s",
                k_usage);
        return CLI_USAGE;
    }
    scene s;
    scene_error se;
    if (!scene_load(scene_path, &s, &se)) {
        fprintf(stderr, "curvao reference: %s\n", se.msg);
        return CLI_USAGE;
    }
    char err[1024];
    ref_image img;
    ref_stats st;
    bool ok = ref_render(&s, &d, &img, &st, err, sizeof err);
    if (ok) {
        ok = util_make_dirs(out, err, sizeof err) &&
             ref_write_dir(&img, out, err, sizeof err) &&
             img_write_in(out, "ao.png", img.width, img.height, 1, img.ao, err,
                          sizeof err);
        if (!d.quiet)
            fprintf(stderr, "reference %s: cache key %s%s\n", scene_path,
                    st.cache_key, st.from_cache ? " (from cache)" : "");
        ref_image_free(&img);
    }
    scene_free(&s);
    if (!ok) {
        fprintf(stderr, "curvao reference: %s\n", err);
        return CLI_FAILED;
    }
    return CLI_OK;
}
