/* cmd_render.c - `curvao render`: one scene, one method, its images. */
#include "cli_cmds.h"
#include "pipeline.h"
#include "outdir.h"
#include "util.h"
#include "img.h"
#include "composite.h"
#include "glh.h"
#include "reference.h"

#include <getopt.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* k_usage spells the bound out; this keeps it honest. */
_Static_assert(UTIL_MAX_SIZE == 16384, "k_usage says --size 1..16384");

static const char k_usage[] =
    "usage: curvao render --scene FILE --out DIR [options]\n"
    "\n"
    "Renders the scene's G-buffer and writes DIR/shaded.png (Lambert). With\n"
    "--method also DIR/ao.exr, DIR/ao.png and DIR/shaded.png = Lambert x AO;\n"
    "curvature methods also write DIR/curvature.exr (kappa1 >= kappa2).\n"
    "\n"
    "  --scene FILE        scene file (JSON, schema in README.md)\n"
    "  --out DIR           output directory (created; not the root, at most\n"
    "                      1000 bytes)\n"
    "  --size WxH          image size, 1..16384 each (default 1280x720)\n"
    "  --backend NAME      egl (default) or osmesa\n"
    "  --method SPEC       an AO method and its settings (methods below);\n"
    "                      default: the scene's \"ao.method\" when it has one\n"
    "  --time T            render the camera T seconds along the scene's\n"
    "                      \"camera_path\" (0 <= T <= its duration)\n"
    "  --gbuffer           also write normal.exr, depth.exr, gbuffer.png\n"
    "  --depth KIND        the depth the AO library is given: linear (the\n"
    "                      G-buffer's R32F linear depth, default), hw (the\n"
    "                      depth buffer, standard) or hw-reverse (reverse-Z,\n"
    "                      infinite far, glClipControl ZERO_TO_ONE)\n"
    "  --report-resources  print passes, programs and GPU bytes allocated\n"
    "  --help              this text\n";

static void print_usage(FILE *f)
{
    fputs(k_usage, f);
    fputc('\n', f);
    pipe_print_method_help(f);
}

typedef struct render_opts {
    const char *scene, *out;
    int width, height;
    ctx_backend backend;
    bool has_method, gbuffer, report, has_time;
    double time; /* --time: seconds along the scene's camera path */
    pipe_method method;
    pipe_depth depth;
} render_opts;

static int parse_args(int argc, char **argv, render_opts *o)
{
    static const struct option longs[] = {
        {"scene", required_argument, NULL, 's'},
        {"out", required_argument, NULL, 'o'},
        {"size", required_argument, NULL, 'z'},
        {"backend", required_argument, NULL, 'b'},
        {"method", required_argument, NULL, 'm'},
        {"time", required_argument, NULL, 't'},
        {"gbuffer", no_argument, NULL, 'g'},
        {"depth", required_argument, NULL, 'd'},
        {"report-resources", no_argument, NULL, 'r'},
        {"help", no_argument, NULL, 'h'},
        {NULL, 0, NULL, 0}};
    char err[512];
    memset(o, 0, sizeof *o);
    o->width = 1280;
    o->height = 720;
    int c;
    optind = 1;
    while ((c = getopt_long(argc, argv, "", longs, NULL)) != -1) {
        switch (c) {
        case 's': o->scene = optarg; break;
        case 'o':
            if (!util_check_out_dir(optarg, err, sizeof err)) {
                fprintf(stderr, "curvao render: --out: %s\n", err);
                return CLI_USAGE;
            }
            o->out = optarg;
            break;
        case 't': {
            if (!util_parse_double(optarg, false, &o->time)) {
                fprintf(stderr,
                        "curvao render: --time: expected a finite number of "
                        "seconds, got \"%s\"\n",
                        optarg);
                return CLI_USAGE;
            }
            o->has_time = true;
            break;
        }
        case 'g': o->gbuffer = true; break;
        case 'd':
            if (!pipe_parse_depth(optarg, &o->depth)) {
                fprintf(stderr,
                        "curvao render: --depth: expected linear, hw or "
                        "hw-reverse, got \"%s\"\n",
                        optarg);
                return CLI_USAGE;
            }
            break;
        case 'r': o->report = true; break;
        case 'h': print_usage(stdout); return -1;
        case 'z':
            if (!util_parse_size(optarg, &o->width, &o->height)) {
                fprintf(stderr,
                        "curvao render: --size: expected WxH with W and H "
                        "integers in [1, %d], got \"%s\"\n",
                        UTIL_MAX_SIZE, optarg);
                return CLI_USAGE;
            }
            break;
        case 'b':
            if (!ctx_backend_from_name(optarg, &o->backend)) {
                fprintf(stderr,
                        "curvao render: --backend: expected egl or osmesa, got "
                        "\"%s\"\n",
                        optarg);
                return CLI_USAGE;
            }
            break;
        case 'm':
            if (!pipe_parse_method(optarg, &o->method, err, sizeof err)) {
                fprintf(stderr, "curvao render: %s\n", err);
                return CLI_USAGE;
            }
            o->has_method = true;
            break;
        default: /* getopt has said which option */
            fprintf(stderr, "curvao render: see curvao render --help\n");
            return CLI_USAGE;
        }
    }
    if (!o->scene || !o->out || optind < argc) {
        fprintf(stderr, "curvao render: %s\n",
                optind < argc ? "unexpected argument"
                              : "--scene and --out are required");
        fprintf(stderr, "curvao render: see curvao render --help\n");
        return CLI_USAGE;
    }
    return CLI_OK;
}

/* Everything a render writes, computed before anything is written. */
typedef struct render_images {
    int w, h;
    float *shaded, *ao, *curvature, *normal, *depth, *gbuffer_rgb;
} render_images;

static void free_images(render_images *im)
{
    free(im->shaded);
    free(im->ao);
    free(im->curvature);
    free(im->normal);
    free(im->depth);
    free(im->gbuffer_rgb);
}

static float *alloc_px(const render_images *im, int channels)
{
    return calloc((size_t)im->w * (size_t)im->h * (size_t)channels,
                  sizeof(float));
}

static bool read_gbuffer(const pipe_view *v, render_images *im)
{
    size_t n = (size_t)im->w * (size_t)im->h;
    float *rgba = alloc_px(im, 4);
    im->normal = alloc_px(im, 3);
    im->depth = alloc_px(im, 1);
    im->gbuffer_rgb = alloc_px(im, 3);
    if (!rgba || !im->normal || !im->depth || !im->gbuffer_rgb) {
        free(rgba);
        return false;
    }
    comp_read(v->gbuffer.normal_tex, GL_RGBA, im->w, im->h, 4, rgba);
    comp_read(v->gbuffer.depth_tex, GL_RED, im->w, im->h, 1, im->depth);
    for (size_t i = 0; i < n; i++)
        for (int k = 0; k < 3; k++) {
            im->normal[3 * i + (size_t)k] = rgba[4 * i + (size_t)k];
            /* Normals as colour: [-1,1] -> [0,1], background black. */
            im->gbuffer_rgb[3 * i + (size_t)k] =
                im->depth[i] > 0 ? 0.5f * rgba[4 * i + (size_t)k] + 0.5f : 0;
        }
    free(rgba);
    return true;
}

/* AO through the library; the AO texture stays alive for shading. */
static bool run_library(const render_opts *o, const scene *s,
                        const pipe_view *v, const ctx *c, render_images *im,
                        char *err, size_t n)
{
    cao_context *ao = NULL;
    if (pipe_create_ao(&o->method, s, v, c, &ao) != CAO_OK) {
        snprintf(err, n, "%s: %s", o->method.spec, cao_last_error(ao));
        cao_destroy(ao);
        return false;
    }
    cao_frame f = pipe_frame_for(&o->method, v);
    bool ok = cao_render(ao, &f) == CAO_OK && ctx_check(o->method.spec, err, n);
    if (ok && o->report)
        pipe_print_resources(o->method.spec, ao, v);
    im->ao = alloc_px(im, 1);
    im->shaded = alloc_px(im, 3);
    ok = ok && im->ao && im->shaded;
    if (ok) {
        comp_read(cao_output_texture(ao), GL_RED, im->w, im->h, 1, im->ao);
        ok =
            comp_shade(&v->gbuffer, cao_output_texture(ao), im->shaded, err, n);
    }
    if (ok && pipe_is_curvature(&o->method)) {
        /* The curvature the method used: rasterised per-vertex values, or
           the screen-space estimate with the method's estimator and taps. */
        cao_desc d = cao_desc_defaults(&o->method.desc);
        im->curvature = alloc_px(im, 2);
        ok = im->curvature != NULL;
        if (ok && o->method.mesh_source)
            comp_read(v->gbuffer.curvature_tex, GL_RG, im->w, im->h, 2,
                      im->curvature);
        else if (ok)
            ok =
                comp_curvature(&v->gbuffer, v->proj, (int)d.estimator,
                               d.tap_step, s->ao_radius, im->curvature, err, n);
    }
    cao_destroy(ao);
    return ok;
}

/* AO from the ray tracer, uploaded so the shaded image uses it. */
static bool run_raytrace(const render_opts *o, const scene *s,
                         const pipe_view *v, render_images *im, char *err,
                         size_t n)
{
    ref_desc d = {0};
    d.width = im->w;
    d.height = im->h;
    d.spp = o->method.spp;
    d.target_stderr = o->method.target_stderr;
    d.seed = o->method.seed;
    d.cache_dir = ref_cache_dir();
    ref_image r;
    if (!ref_render(s, &d, &r, NULL, err, n))
        return false;
    im->ao = r.ao;
    r.ao = NULL;
    ref_image_free(&r);
    im->shaded = alloc_px(im, 3);
    float *gl_order = alloc_px(im, 1);
    if (!im->shaded || !gl_order) {
        free(gl_order);
        snprintf(err, n, "out of memory");
        return false;
    }
    for (int y = 0; y < im->h; y++)
        memcpy(gl_order + (size_t)y * (size_t)im->w,
               im->ao + (size_t)(im->h - 1 - y) * (size_t)im->w,
               (size_t)im->w * sizeof(float));
    GLuint tex = glh_texture(GL_R32F, im->w, im->h);
    glTextureSubImage2D(tex, 0, 0, 0, im->w, im->h, GL_RED, GL_FLOAT, gl_order);
    free(gl_order);
    bool ok = comp_shade(&v->gbuffer, tex, im->shaded, err, n);
    glDeleteTextures(1, &tex);
    return ok;
}

/* Into d, the output's temporary sibling (outdir.h). */
static bool write_images(const render_opts *o, const char *d,
                         const render_images *im, char *err, size_t n)
{
    int w = im->w, h = im->h;
    if (!img_write_in(d, "shaded.png", w, h, 3, im->shaded, err, n))
        return false;
    if (im->ao && (!img_write_in(d, "ao.exr", w, h, 1, im->ao, err, n) ||
                   !img_write_in(d, "ao.png", w, h, 1, im->ao, err, n)))
        return false;
    if (im->curvature &&
        !img_write_in(d, "curvature.exr", w, h, 2, im->curvature, err, n))
        return false;
    if (o->gbuffer &&
        (!img_write_in(d, "normal.exr", w, h, 3, im->normal, err, n) ||
         !img_write_in(d, "depth.exr", w, h, 1, im->depth, err, n) ||
         !img_write_in(d, "gbuffer.png", w, h, 3, im->gbuffer_rgb, err, n)))
        return false;
    return true;
}

static int render(const render_opts *o, const scene *s)
{
    char err[2048] = "";
    /* The whole directory appears at once or not at all. */
    outdir od;
    if (!outdir_begin(&od, o->out, err, sizeof err)) {
        fprintf(stderr, "curvao render: --out %s\n", err);
        return CLI_USAGE;
    }
    ctx *c = NULL;
    if (!ctx_create(o->backend, &c, err, sizeof err)) {
        fprintf(stderr, "curvao render: %s\n", err);
        outdir_abort(&od);
        return CLI_FAILED;
    }
    pipe_view v;
    float smooth =
        o->has_method && o->method.mesh_source ? o->method.smooth : -1;
    render_images im = {o->width, o->height, NULL, NULL,
                        NULL,     NULL,      NULL, NULL};
    bool ok = pipe_view_create_depth(s, o->width, o->height, true, smooth,
                                     o->depth, &v, err, sizeof err);
    if (ok) {
        if (!o->has_method) {
            im.shaded = alloc_px(&im, 3);
            ok = im.shaded &&
                 comp_shade(&v.gbuffer, 0, im.shaded, err, sizeof err);
        } else if (o->method.kind == PIPE_KIND_RAYTRACE) {
            ok = run_raytrace(o, s, &v, &im, err, sizeof err);
        } else {
            ok = run_library(o, s, &v, c, &im, err, sizeof err);
        }
        ok = ok && (!o->gbuffer || read_gbuffer(&v, &im));
        ok = ok && ctx_check("render", err, sizeof err);
        ok = ok && write_images(o, od.tmp, &im, err, sizeof err);
        pipe_view_destroy(&v);
    }
    free_images(&im);
    ctx_destroy(c);
    ok = ok && outdir_commit(&od, err, sizeof err);
    if (!ok) {
        outdir_abort(&od);
        fprintf(stderr, "curvao render: %s\n", err[0] ? err : "failed");
        return CLI_FAILED;
    }
    return CLI_OK;
}

/* --time: the path's camera becomes the scene's, hash included, so a
 * raytrace frame is not served the still camera's cached reference. */
static bool use_path_time(const render_opts *o, scene *s)
{
    if (!scene_has_path(s)) {
        fprintf(stderr,
                "curvao render: --time: %s has no \"camera_path\" (expected "
                "a scene with one)\n",
                o->scene);
        return false;
    }
    double d = scene_path_duration(s);
    if (!(o->time >= 0 && o->time <= d)) {
        fprintf(stderr,
                "curvao render: --time: expected seconds in [0, %g] (the "
                "camera_path of %s), got %g\n",
                d, o->scene, o->time);
        return false;
    }
    scene_use_camera_at(s, o->time);
    return true;
}

int cli_cmd_render(int argc, char **argv)
{
    render_opts o;
    int rc = parse_args(argc, argv, &o);
    if (rc != CLI_OK)
        return rc < 0 ? CLI_OK : rc;
    scene s;
    scene_error se;
    if (!pipe_load_scene(o.scene, &s, &se)) {
        fprintf(stderr, "curvao render: %s\n", se.msg);
        return CLI_USAGE;
    }
    if (o.has_time && !use_path_time(&o, &s)) {
        scene_free(&s);
        return CLI_USAGE;
    }
    if (!o.has_method && s.ao_method[0]) {
        /* The scene's own method (a state saved by `curvao view`). */
        char err[512];
        if (!pipe_parse_method(s.ao_method, &o.method, err, sizeof err)) {
            fprintf(stderr, "curvao render: %s: ao.method: %s\n", o.scene, err);
            scene_free(&s);
            return CLI_USAGE;
        }
        o.has_method = true;
    }
    char err[1024];
    if (o.has_method && !pipe_check_method(&o.method, &s, err, sizeof err)) {
        fprintf(stderr, "curvao render: %s\n", err);
        scene_free(&s);
        return CLI_USAGE;
    }
    rc = render(&o, &s);
    scene_free(&s);
    return rc;
}
