/* reference.h - the ray-traced ground truth AO (Embree 3).
 *
 * What it does: for every pixel of the scene's camera, one primary ray through
 * the pixel centre finds the visible surface point; from there cosine-
 * distributed rays of length R (scene->ao_radius) test binary visibility
 * (Landis 2002, the paper's eq. 1, no falloff) about the interpolated shading
 * normal facing the camera; AO = the unoccluded share (docs/DESIGN.md section
 * 1). It also writes the linear view depth, the view-space shading normal and a
 * per-pixel standard error, and keeps finished renders in an on-disk cache.
 *
 * What it does not: no GL, no falloff variants, no anti-aliasing (one primary
 * ray per pixel, through the centre, exactly what the rasteriser samples).
 *
 * Images are top row first; pixel (x, y) is centred at NDC
 * ((2x+1)/W - 1, 1 - (2y+1)/H), the same camera as scene_view_matrix /
 * scene_proj_matrix. Background pixels: ao 1, stderr 0, depth 0, normal 0.
 *
 * Results depend only on the scene, the size, spp, target_stderr and seed:
 * never on the thread count.
 */
#ifndef CURVAO_REFERENCE_H
#define CURVAO_REFERENCE_H

#include <stdatomic.h>
#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>

#include "scene.h"

/* Zero-initialise; 0 means the documented default. */
typedef struct ref_desc {
    int width, height;     /* required, > 0 */
    int spp;               /* AO rays per pixel (the maximum when adaptive);
                              0 = REF_DEFAULT_SPP */
    float target_stderr;   /* 0 = off; else trace batches of REF_BATCH rays
                              (at least REF_ADAPTIVE_MIN_SPP) until the pixel's
                              standard error is below this or spp is reached */
    uint32_t seed;         /* any value; same seed, same image */
    int threads;           /* 0 = all cores */
    bool quiet;            /* no progress and no summary on stderr */
    const char *cache_dir; /* NULL = no cache; else entries cache_dir/<key>/ */
    int bvh_quality;       /* ref_bvh_quality; does not change the image */
    /* For a caller on another thread (the viewer's worker), NULL = none;
       neither changes the image or the cache key. Once *cancel is non-zero
       no new tile starts and ref_render fails with "cancelled" (nothing
       cached); *progress gets the share of pixels traced, in 1/1000. */
    atomic_int *cancel;
    atomic_int *progress;
} ref_desc;

/* A --target-stderr: a number in (0, 1] once kept as a float (AO is in
 * [0, 1], so a standard error above 1 stops nothing; 1e-50 rounds to 0).
 * False otherwise, *out unchanged. */
bool ref_parse_target_stderr(const char *text, float *out);

typedef enum ref_bvh_quality {
    REF_BVH_DEFAULT = 0, /* the fastest total on the dragon (reference.c) */
    REF_BVH_LOW,
    REF_BVH_MEDIUM,
    REF_BVH_HIGH
} ref_bvh_quality;

#define REF_DEFAULT_SPP 256
#define REF_BATCH 16            /* one rtcOccluded16 packet */
#define REF_ADAPTIVE_MIN_SPP 32 /* a binomial estimate from fewer is noise */

typedef struct ref_image {
    int width, height;
    float *ao;      /* 1 per pixel, [0,1], 1 = open */
    float *stderr_; /* 1 per pixel, standard error of ao (see reference.c) */
    float *depth;   /* 1 per pixel, linear view depth (> 0), 0 = background */
    float *normal;  /* 3 per pixel, view space, unit, facing the camera */
} ref_image;

typedef struct ref_stats {
    double bvh_build_s, trace_s, mrays_per_s;
    uint64_t rays;    /* primary + AO rays traced (0 on a cache hit) */
    uint64_t ao_rays; /* AO rays alone */
    bool from_cache;
    char cache_key[17]; /* 16 hex digits, always filled */
} ref_stats;

/* Renders (or loads from the cache). On failure returns false with a one-line
 * message in err and *out zeroed. st may be NULL. */
bool ref_render(const scene *s, const ref_desc *d, ref_image *out,
                ref_stats *st, char *err, size_t n);
void ref_image_free(ref_image *img);

/* Writes ao.exr, stderr.exr, depth.exr (1 channel) and normal.exr (3) into
 * dir, creating dir and its parents if they do not exist. */
bool ref_write_dir(const ref_image *img, const char *dir, char *err, size_t n);

/* The cache alone: true with *out filled when d->cache_dir holds the render
 * ref_render(s, d) would give; never traces (false, *out zeroed, else). */
bool ref_cache_lookup(const scene *s, const ref_desc *d, ref_image *out);

/* The cache key of a render, 16 hex digits + NUL (what ref_stats reports). */
void ref_cache_key(const scene *s, const ref_desc *d, char key[17]);
/* Where reference renders are cached: $CURVAO_CACHE_DIR if set, else the
 * build's CURVAO_CACHE_DIR (the source tree's .cache/reference), so that
 * every working directory shares one cache. */
const char *ref_cache_dir(void);

#endif
