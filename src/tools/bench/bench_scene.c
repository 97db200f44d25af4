/* bench_scene.c - a scene as the benchmark measures it: loaded at one size
 * with its ray-traced reference, the raster G-buffer, and the masks and
 * radius in pixels every row's error and label use; and the same scene at
 * another size and AO radius (the radius sweep). */
#include "bench_internal.h"
#include "composite.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

void bench_scene_stem(const char *path, char *out, size_t n)
{
    const char *base = strrchr(path, '/');
    base = base ? base + 1 : path;
    snprintf(out, n, "%s", base);
    char *dot = strrchr(out, '.');
    if (dot)
        *dot = '\0';
}

float *bench_alloc_image(int w, int h, int c)
{
    return calloc((size_t)w * (size_t)h * (size_t)c, sizeof(float));
}

/* Median depth of the geometry pixels, for the radius in pixels. */
static double median_depth(const float *depth, size_t n)
{
    double *d = malloc(n * sizeof *d);
    int count = 0;
    for (size_t i = 0; d && i < n; i++)
        if (depth[i] > 0)
            d[count++] = depth[i];
    bench_stat s = count ? bench_stat_of(d, count) : (bench_stat){1, 1, 1, 0};
    free(d);
    return s.median;
}

/* The reference (traced or cached), the G-buffer, masks and radius in
   pixels of sd's scene at sd's size. */
static bool prepare(const bench_env *e, float target_stderr, bench_scene *sd,
                    char *err, size_t errlen)
{
    int w = sd->w, h = sd->h;
    ref_desc rd = {0};
    rd.width = w;
    rd.height = h;
    rd.spp = e->o->max_spp;
    rd.target_stderr = target_stderr;
    rd.cache_dir = ref_cache_dir();
    char why[1024];
    if (!ref_render(&sd->s, &rd, &sd->ref, &sd->ref_stats, why, sizeof why)) {
        snprintf(err, errlen, "reference: %s", why);
        return false;
    }
    bench_log("bench: %s: reference %s (key %s, %.2f Mrays/s)", sd->name,
              sd->ref_stats.from_cache ? "from cache" : "traced",
              sd->ref_stats.cache_key, sd->ref_stats.mrays_per_s);
    /* No albedo: the timed frames carry only what AO needs. */
    if (!pipe_view_create_depth(&sd->s, w, h, false, -1, e->o->depth, &sd->view,
                                err, errlen))
        return false;
    size_t n = (size_t)w * (size_t)h;
    sd->depth = bench_alloc_image(w, h, 1);
    if (sd->depth)
        comp_read(sd->view.gbuffer.depth_tex, GL_RED, w, h, 1, sd->depth);
    sd->geometry =
        sd->depth ? bench_geometry_mask(sd->depth, sd->ref.depth, n) : NULL;
    sd->edge =
        sd->depth ? bench_edge_band(sd->depth, w, h, BENCH_EDGE_BAND_PX) : NULL;
    if (!sd->geometry || !sd->edge) {
        snprintf(err, errlen, "out of memory for the scene's masks");
        return false;
    }
    sd->radius_px = sd->s.ao_radius * bench_pixels_per_unit(sd);
    return true;
}

double bench_pixels_per_unit(const bench_scene *sd)
{
    /* At the median depth: over clip w (the depth itself when perspective,
       1 when orthographic). */
    const float *P = sd->view.proj;
    size_t n = (size_t)sd->w * (size_t)sd->h;
    return 0.5 * sd->h * P[5] / (P[15] - P[11] * median_depth(sd->depth, n));
}

bool bench_scene_load(const bench_env *e, const char *path, int w, int h,
                      float target_stderr, bench_scene *sd, char *err,
                      size_t errlen)
{
    scene_error se;
    memset(sd, 0, sizeof *sd);
    sd->path = path;
    sd->w = w;
    sd->h = h;
    bench_scene_stem(path, sd->name, sizeof sd->name);
    if (!pipe_load_scene(path, &sd->s, &se)) {
        snprintf(err, errlen, "%s", se.msg);
        return false;
    }
    bench_log("bench: %s: %u triangles (mesh load %.2f s)", sd->name,
              sd->s.mesh.index_count / 3, sd->s.mesh_load_s);
    return prepare(e, target_stderr, sd, err, errlen);
}

bool bench_scene_at(const bench_env *e, const bench_scene *base, int w, int h,
                    float radius, bench_scene *sd, char *err, size_t errlen)
{
    memset(sd, 0, sizeof *sd);
    sd->path = base->path;
    sd->w = w;
    sd->h = h;
    sd->borrowed = true;
    snprintf(sd->name, sizeof sd->name, "%s", base->name);
    scene_with_radius(&base->s, radius, &sd->s);
    return prepare(e, e->o->target_stderr, sd, err, errlen);
}

bool bench_scene_mesh_view(bench_scene *sd, float smooth, char *err,
                           size_t errlen)
{
    if (sd->has_mesh_view && sd->mesh_smooth == smooth)
        return true;
    /* Another smoothing radius is another curvature: made anew, so that no
       method reads the curvature of another's setting. */
    if (sd->has_mesh_view)
        pipe_view_destroy(&sd->mesh_view);
    sd->has_mesh_view = false;
    if (!pipe_view_create_depth(&sd->s, sd->w, sd->h, false, smooth,
                                sd->view.depth, &sd->mesh_view, err, errlen))
        return false;
    sd->has_mesh_view = true;
    sd->mesh_smooth = smooth;
    bench_log("bench: %s: per-vertex curvature %.3f s for %u vertices",
              sd->name, sd->mesh_view.vcurv_s, sd->s.mesh.vertex_count);
    return true;
}

void bench_scene_free(bench_scene *sd)
{
    pipe_view_destroy(&sd->view);
    if (sd->has_mesh_view)
        pipe_view_destroy(&sd->mesh_view);
    ref_image_free(&sd->ref);
    free(sd->depth);
    free(sd->geometry);
    free(sd->edge);
    if (!sd->borrowed)
        scene_free(&sd->s);
}
