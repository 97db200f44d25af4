/* ref_internal.h - what the reference's four files share, for them alone:
 * reference.c traces, ref_embree.c builds the Embree device and scene it
 * traces, ref_sampler.c picks the rays and decides when a pixel has enough,
 * ref_cache.c holds the images' files and the cache. */
#ifndef CURVAO_REF_INTERNAL_H
#define CURVAO_REF_INTERNAL_H

#include "reference.h"

#include <embree3/rtcore.h>
#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>

/* --- ref_sampler.c ------------------------------------------------------ */

/* The seed of pixel (x, y)'s sequence: a hash of (x, y, seed), so that the
 * image depends on neither the thread count nor the tile order. */
uint32_t ref_pixel_seed(int x, int y, uint32_t seed);
/* Sample `index` of a pixel's 2D sequence, each in [0, 1). */
void ref_sample2d(uint32_t index, uint32_t pixel_seed, float *u1, float *u2);
/* The cosine-distributed direction for (u1, u2) in a frame whose z is the
 * normal: l[2] = cos(theta). */
void ref_cosine_dir(float u1, float u2, double l[3]);
/* Standard error of the open share of n rays (adjusted, never 0). */
double ref_binomial_stderr(int open, int n);
/* How many rays a pixel with n traced (open unoccluded) traces next: up to
 * REF_BATCH, 0 once spp is reached or, with target_stderr > 0, once at
 * least REF_ADAPTIVE_MIN_SPP are in and the error is below the target. */
int ref_next_batch(int spp, float target_stderr, int n, int open);

/* --- ref_cache.c -------------------------------------------------------- */

/* d->spp, or REF_DEFAULT_SPP for 0 (what the key and the tracer use). */
int ref_resolved_spp(const ref_desc *d);
/* Allocates the four planes, uninitialised; false (img zeroed) when memory
 * runs out. */
bool ref_image_alloc(ref_image *img, int w, int h);
/* The entry cache_dir/key if it holds four images of w x h whose FNV-1a
 * checksums match its entry.json; any other content is a miss (false, out
 * zeroed), reported on stderr when the entry exists. Removes stale
 * temporaries (<key>.tmp.<pid> of dead pids, or older than 10 minutes). */
bool ref_cache_load(const char *cache_dir, const char *key, int w, int h,
                    ref_image *out);
/* Stores img (with entry.json) under cache_dir/key atomically (a rename);
 * another run having stored a valid entry first is success; an invalid
 * entry in the way is replaced in one step (renameat2 RENAME_EXCHANGE). */
bool ref_cache_store(const char *cache_dir, const char *key,
                     const ref_image *img, char *err, size_t n);

/* --- ref_embree.c ------------------------------------------------------- */

typedef struct ref_embree {
    RTCDevice dev;
    RTCScene scene;
    char msg[256]; /* the first error Embree reported; "" while none */
} ref_embree;

/* Opens a device with `threads` threads (0 = Embree's default) whose errors
 * land in e->msg, so e must stay where it is until ref_embree_close. False
 * (a message in err, e zeroed) when Embree refuses. */
bool ref_embree_open(ref_embree *e, int threads, char *err, size_t n);
/* Builds e->scene from exactly m's triangles (copied; indices must be in
 * range) with BVH quality bvh_quality (REF_BVH_*; REF_BVH_DEFAULT = the
 * measured best). False with the reason in e->msg. */
bool ref_embree_build(ref_embree *e, const scene_mesh *m, int bvh_quality);
/* Releases the scene and the device; e is zeroed. */
void ref_embree_close(ref_embree *e);

/* --- ref_camera.c ---------------------------------------------------- */

typedef struct ref_camera {
    float eye[3];
    double right[3], up[3], fwd[3]; /* world space, rows of the view matrix */
    double sx, sy, ox, oy; /* view-space x = (ndc_x + ox) * sx at depth 1 */
    /* orthographic: parallel rays, view-space x = (ndc_x - tx) * sx on the
       camera's plane (tx = P[3][0]), direction fwd + ox sx right + ... */
    bool ortho;
    double tx, ty;
    float near_z, far_z;
} ref_camera;

/* From the same matrices the rasteriser uses, so both see the same rays. */
void ref_camera_from_scene(const scene_camera *c, int w, int h,
                           ref_camera *out);
/* World-space origin and direction of the primary ray through pixel (x, y),
 * the direction's forward component exactly 1 (t is linear depth). */
void ref_camera_ray(const ref_camera *c, int x, int y, int w, int h,
                    double org[3], double d[3]);

#endif
