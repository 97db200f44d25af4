/* reference.c - ray-traced reference AO with Embree 3 (see reference.h).
 *
 * What it does: one Embree triangle geometry holding exactly the scene's
 * triangles; per pixel a primary ray through the pixel centre (tnear/tfar =
 * the camera's near/far planes, as the rasteriser clips; rays parallel to the
 * view direction for an orthographic camera); at the hit, AO rays
 * in packets of 16 (rtcOccluded16), cosine-distributed about the interpolated
 * shading normal, length R, binary visibility, no falloff. Pixels are shared
 * out in 16x16 tiles through an atomic counter to the tools' thread pool
 * (pool.h).
 *
 * What it does not: no falloff, no anti-aliasing, no GL.
 *
 * Choices, and why:
 * - Hemisphere about the shading normal (what the G-buffer holds): the
 *   geometric normal flipped to face the camera, the shading normal to the
 *   geometric normal's side. Rays start off the surface along the
 *   camera-facing *geometric* normal, by an offset proportional to the scene's
 *   scale (max(distance to camera, R)) plus a few float ulps of the hit's
 *   coordinates, so a scene scaled by 1e-4 or 1e4 gives the same AO. Where
 *   shading and geometric normals differ, some rays point below the geometric
 *   surface: they are counted as cast like any other (they usually hit the
 *   surface they start from and count as occluded), as a rasteriser's
 *   hemisphere about the shading normal would see them.
 * - The hit point is rebuilt from the triangle and the barycentrics, not from
 *   org + t*dir, so it lies on the triangle's plane to float precision.
 * - The primary ray's direction has a forward component of exactly 1, so its
 *   t is the linear view depth.
 * - Samples and the adaptive stop: ref_sampler.c; files and the cache:
 *   ref_cache.c.
 * - Rays: rtcOccluded16, one origin per packet. The Embree device and scene
 *   (robust intersection, the BVH quality and its measurements):
 *   ref_embree.c.
 */
#define _POSIX_C_SOURCE 200809L

#include "ref_internal.h"
#include "pool.h"
#include "util.h"

#include <embree3/rtcore.h>
#include <float.h>
#include <math.h>
#include <pmmintrin.h>
#include <pthread.h>
#include <stdatomic.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>
#include <xmmintrin.h>

#define REF_TILE                                                               \
    16 /* pixels per tile side: small enough to balance 2 threads              \
          on 64x64 images, large enough to amortise the counter */

/* Offset of AO ray origins along the geometric normal, relative to the
 * scene's length scale max(distance to camera, R): far below any feature the
 * AO radius resolves (bias ~1e-4 in AO), far above float noise (~1e-7). */
#define REF_OFFSET_REL 1e-4
/* ...plus this many float ulps of the hit's largest coordinate: rounding the
 * origin to float moves it by up to 0.5 ulp per axis (0.87 ulp along the
 * normal), and 2 ulps keeps it off the surface. Measured on a plane at 5000
 * (ulp 4.9e-4 > the relative offset): 0 ulps self-occludes, 0.5 already
 * clears; the bias this costs there is 0.0009 in AO for R = 0.8. */
#define REF_OFFSET_ULPS 2.0

/* Progress appears only once a run has lasted this long: short runs and
 * tests stay quiet even when not asked to. */
#define REF_PROGRESS_DELAY_S 1.0
#define REF_PROGRESS_TTY_PERIOD_S 0.25

/* small helpers: in double, as the hit point and its frame are rebuilt
 * in double before rounding the ray origins to float (cglm is float only) */

static double dot3(const double a[3], const double b[3])
{
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

static void cross3(const double a[3], const double b[3], double out[3])
{
    out[0] = a[1] * b[2] - a[2] * b[1];
    out[1] = a[2] * b[0] - a[0] * b[2];
    out[2] = a[0] * b[1] - a[1] * b[0];
}

/* Normalises in place; returns false (and leaves v) if v is ~zero. */
static bool normalize3(double v[3])
{
    double len = sqrt(dot3(v, v));
    if (!(len > 1e-300))
        return false;
    for (int i = 0; i < 3; i++)
        v[i] /= len;
    return true;
}

/* ------------------------------------------------------------------ */
/* the tracing job                                                      */

typedef struct ref_job {
    const scene *s;
    RTCScene rtc;
    ref_camera cam;
    ref_image *img;
    int spp;
    float target_stderr;
    uint32_t seed;
    int tiles_x, tile_count;
    uint64_t tile_stride; /* tile_stride(): the order tiles are traced in */
    atomic_int next_tile;
    atomic_uint_fast64_t rays, ao_rays, pixels_done;
    atomic_int *cancel, *progress; /* ref_desc's, NULL = none */
    /* progress */
    bool quiet, tty, printed;
    int last_decile;
    double t0, last_print;
    pthread_mutex_t progress_lock;
} ref_job;

typedef struct ref_hit {
    double p[3];  /* world position on the triangle */
    double ns[3]; /* shading normal, unit, facing the camera */
    double ng[3]; /* geometric normal, unit, facing the camera */
    float depth;  /* linear view depth */
    double dist;  /* distance from the eye */
} ref_hit;

static bool trace_primary(const ref_job *job, struct RTCIntersectContext *ctx,
                          int x, int y, ref_hit *hit)
{
    const ref_image *img = job->img;
    double d[3], org[3];
    ref_camera_ray(&job->cam, x, y, img->width, img->height, org, d);

    struct RTCRayHit rh;
    memset(&rh, 0, sizeof rh);
    rh.ray.org_x = (float)org[0];
    rh.ray.org_y = (float)org[1];
    rh.ray.org_z = (float)org[2];
    rh.ray.dir_x = (float)d[0];
    rh.ray.dir_y = (float)d[1];
    rh.ray.dir_z = (float)d[2];
    rh.ray.tnear = job->cam.near_z;
    rh.ray.tfar = job->cam.far_z;
    rh.ray.mask = 0xffffffffu;
    rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
    rtcIntersect1(job->rtc, ctx, &rh);
    if (rh.hit.geomID == RTC_INVALID_GEOMETRY_ID)
        return false;

    const scene_mesh *m = &job->s->mesh;
    const uint32_t *tri = m->indices + 3u * rh.hit.primID;
    double u = (double)rh.hit.u, v = (double)rh.hit.v, w = 1.0 - u - v;
    double e1[3], e2[3];
    for (int i = 0; i < 3; i++) {
        double p0 = m->positions[3u * tri[0] + (unsigned)i];
        double p1 = m->positions[3u * tri[1] + (unsigned)i];
        double p2 = m->positions[3u * tri[2] + (unsigned)i];
        hit->p[i] = w * p0 + u * p1 + v * p2;
        e1[i] = p1 - p0;
        e2[i] = p2 - p0;
        hit->ns[i] = w * m->normals[3u * tri[0] + (unsigned)i] +
                     u * m->normals[3u * tri[1] + (unsigned)i] +
                     v * m->normals[3u * tri[2] + (unsigned)i];
    }
    cross3(e1, e2, hit->ng);
    if (!normalize3(hit->ng)) /* Embree does not report degenerate triangles */
        return false;
    if (dot3(hit->ng, d) > 0.0)
        for (int i = 0; i < 3; i++)
            hit->ng[i] = -hit->ng[i];
    if (!normalize3(hit->ns))
        memcpy(hit->ns, hit->ng, sizeof hit->ns);
    /* The shading normal goes to the camera's side of the triangle (ng,
       already facing it), as the G-buffer does (gbuffer.frag): at a
       silhouette it may face slightly away from the ray and still belong
       to a triangle that faces the camera (docs/DESIGN.md 10.5). */
    if (dot3(hit->ns, hit->ng) < 0.0)
        for (int i = 0; i < 3; i++)
            hit->ns[i] = -hit->ns[i];
    hit->depth = rh.ray.tfar;
    hit->dist = (double)rh.ray.tfar * sqrt(dot3(d, d));
    return true;
}

/* Tangent frame of unit n (Duff et al. 2017, branchless). */
static void tangent_frame(const double n[3], double t[3], double b[3])
{
    double sign = copysign(1.0, n[2]);
    double a = -1.0 / (sign + n[2]);
    double c = n[0] * n[1] * a;
    t[0] = 1.0 + sign * n[0] * n[0] * a;
    t[1] = sign * c;
    t[2] = -sign * n[0];
    b[0] = c;
    b[1] = sign + n[1] * n[1] * a;
    b[2] = -n[1];
}

/* Traces AO rays first..first+count-1 (count <= 16) of the pixel's sequence;
 * returns how many were unoccluded. */
static int trace_ao_batch(const ref_job *job, struct RTCIntersectContext *ctx,
                          const float org[3], const double n[3],
                          const double t[3], const double b[3], uint32_t seed,
                          uint32_t first, int count)
{
    struct RTCRay16 rays;
    int valid[16];
    float R = job->s->ao_radius;
    for (int j = 0; j < 16; j++) {
        valid[j] = j < count ? -1 : 0;
        float u1 = 0.5f, u2 = 0.5f;
        if (j < count)
            ref_sample2d(first + (uint32_t)j, seed, &u1, &u2);
        double l[3];
        ref_cosine_dir(u1, u2, l);
        double lx = l[0], ly = l[1], lz = l[2];
        rays.org_x[j] = org[0];
        rays.org_y[j] = org[1];
        rays.org_z[j] = org[2];
        rays.dir_x[j] = (float)(lx * t[0] + ly * b[0] + lz * n[0]);
        rays.dir_y[j] = (float)(lx * t[1] + ly * b[1] + lz * n[1]);
        rays.dir_z[j] = (float)(lx * t[2] + ly * b[2] + lz * n[2]);
        rays.tnear[j] = 0.0f;
        rays.tfar[j] = R;
        rays.time[j] = 0.0f;
        rays.mask[j] = 0xffffffffu;
        rays.id[j] = (unsigned)j;
        rays.flags[j] = 0;
    }
    rtcOccluded16(valid, job->rtc, ctx, &rays);
    int open = 0;
    for (int j = 0; j < count; j++)
        open += rays.tfar[j] >= 0.0f; /* occluded rays get tfar = -inf */
    return open;
}

/* Returns the number of AO rays traced. */
static int shade_pixel(const ref_job *job,
                       struct RTCIntersectContext *ctx_primary,
                       struct RTCIntersectContext *ctx_ao, int x, int y)
{
    ref_image *img = job->img;
    size_t i = (size_t)y * (size_t)img->width + (size_t)x;
    ref_hit hit;
    if (!trace_primary(job, ctx_primary, x, y, &hit)) {
        img->ao[i] = 1.0f;
        img->stderr_[i] = 0.0f;
        img->depth[i] = 0.0f;
        img->normal[3 * i + 0] = img->normal[3 * i + 1] =
            img->normal[3 * i + 2] = 0.0f;
        return 0;
    }
    const ref_camera *c = &job->cam;
    img->depth[i] = hit.depth;
    img->normal[3 * i + 0] = (float)dot3(hit.ns, c->right);
    img->normal[3 * i + 1] = (float)dot3(hit.ns, c->up);
    img->normal[3 * i + 2] = (float)-dot3(hit.ns, c->fwd);

    double R = (double)job->s->ao_radius;
    double coord = fmax(fabs(hit.p[0]), fmax(fabs(hit.p[1]), fabs(hit.p[2])));
    double eps = REF_OFFSET_REL * fmax(hit.dist, R) +
                 REF_OFFSET_ULPS * FLT_EPSILON * coord;
    float org[3];
    for (int k = 0; k < 3; k++)
        org[k] = (float)(hit.p[k] + eps * hit.ng[k]);
    double t[3], b[3];
    tangent_frame(hit.ns, t, b);

    uint32_t seed = ref_pixel_seed(x, y, job->seed);
    int n = 0, open = 0;
    for (int count;
         (count = ref_next_batch(job->spp, job->target_stderr, n, open)) > 0;
         n += count)
        open += trace_ao_batch(job, ctx_ao, org, hit.ns, t, b, seed,
                               (uint32_t)n, count);
    img->ao[i] = (float)open / (float)n;
    img->stderr_[i] = (float)ref_binomial_stderr(open, n);
    return n;
}

static void format_eta(double s, char *buf, size_t n)
{
    if (s >= 3600.0)
        snprintf(buf, n, "%dh%02dm", (int)(s / 3600.0),
                 (int)fmod(s / 60.0, 60.0));
    else if (s >= 60.0)
        snprintf(buf, n, "%dm%02ds", (int)(s / 60.0), (int)fmod(s, 60.0));
    else
        snprintf(buf, n, "%.0fs", s);
}

static void report_progress(ref_job *job, uint64_t pixels)
{
    uint64_t total = (uint64_t)job->img->width * (uint64_t)job->img->height;
    uint64_t done = atomic_fetch_add(&job->pixels_done, pixels) + pixels;
    if (job->progress)
        atomic_store(job->progress, (int)(done * 1000 / total));
    if (job->quiet)
        return;
    double t = util_now_s(), elapsed = t - job->t0;
    if (elapsed < REF_PROGRESS_DELAY_S)
        return;
    pthread_mutex_lock(&job->progress_lock);
    double frac = (double)done / (double)total;
    int decile = (int)(frac * 10.0);
    bool due = job->tty ? (t - job->last_print >= REF_PROGRESS_TTY_PERIOD_S ||
                           done == total)
                        : decile > job->last_decile;
    if (due) {
        char eta[32];
        format_eta(elapsed * (1.0 - frac) / fmax(frac, 1e-9), eta, sizeof eta);
        double mrays = (double)atomic_load(&job->rays) / elapsed * 1e-6;
        fprintf(stderr, "%sreference: %5.1f%%  %6.2f Mrays/s  ETA %-8s%s",
                job->tty ? "\r" : "", 100.0 * frac, mrays, eta,
                job->tty ? "" : "\n");
        fflush(stderr);
        job->last_print = t;
        job->last_decile = decile;
        job->printed = true;
    }
    pthread_mutex_unlock(&job->progress_lock);
}

static uint64_t gcd_u64(uint64_t a, uint64_t b)
{
    while (b) {
        uint64_t t = a % b;
        a = b;
        b = t;
    }
    return a;
}

/* Tiles are traced k * stride mod count: a fixed stride through all tiles
 * (coprime with their count, so every tile comes once), spreading the expensive
 * tiles (geometry) and the cheap ones (background) over the run. The progress
 * share and ETA, which count pixels, then track the work. The image does
 * not depend on the order: samples are seeded by pixel. */
static uint64_t tile_stride(int count)
{
    /* About the golden ratio of the count, nudged to be coprime. */
    uint64_t stride = (uint64_t)((double)count * 0.6180339887) | 1u;
    while (count > 1 && gcd_u64(stride, (uint64_t)count) != 1)
        stride += 2;
    return stride;
}

static void render_tile(ref_job *job, struct RTCIntersectContext *cp,
                        struct RTCIntersectContext *ca, int tile)
{
    int x0 = (tile % job->tiles_x) * REF_TILE,
        y0 = (tile / job->tiles_x) * REF_TILE;
    int x1 = x0 + REF_TILE < job->img->width ? x0 + REF_TILE : job->img->width;
    int y1 =
        y0 + REF_TILE < job->img->height ? y0 + REF_TILE : job->img->height;
    uint64_t ao_rays = 0;
    for (int y = y0; y < y1; y++)
        for (int x = x0; x < x1; x++)
            ao_rays += (uint64_t)shade_pixel(job, cp, ca, x, y);
    uint64_t pixels = (uint64_t)(x1 - x0) * (uint64_t)(y1 - y0);
    atomic_fetch_add(&job->ao_rays, ao_rays);
    atomic_fetch_add(&job->rays, ao_rays + pixels);
    report_progress(job, pixels);
}

/* Flush-to-zero and denormals-are-zero, Embree's advice for speed in every
 * thread that traces; denormals never matter for visibility. (The
 * _MM_SET_*_MODE macros trip -Wconversion, hence the bits by hand.) */
static void set_ftz_daz(void)
{
    _mm_setcsr(_mm_getcsr() | _MM_FLUSH_ZERO_ON |
               0x0040u /* _MM_DENORMALS_ZERO_ON */);
}

static void *worker(void *arg)
{
    ref_job *job = arg;
    set_ftz_daz();
    struct RTCIntersectContext cp, ca;
    rtcInitIntersectContext(&cp);
    cp.flags = RTC_INTERSECT_CONTEXT_FLAG_COHERENT;
    rtcInitIntersectContext(&ca);
    ca.flags = RTC_INTERSECT_CONTEXT_FLAG_INCOHERENT;
    for (;;) {
        if (job->cancel && atomic_load(job->cancel))
            break;
        int k = atomic_fetch_add(&job->next_tile, 1);
        if (k >= job->tile_count)
            break;
        int tile =
            (int)(((uint64_t)k * job->tile_stride) % (uint64_t)job->tile_count);
        render_tile(job, &cp, &ca, tile);
    }
    return NULL;
}

/* ------------------------------------------------------------------ */
/* ref_render                                                           */

static bool validate(const scene *s, const ref_desc *d, char *err, size_t n)
{
    if (!s || !d) {
        util_set_error(err, n, "ref_render: scene and desc are required");
        return false;
    }
    if (d->width <= 0 || d->height <= 0 || d->width > 65536 ||
        d->height > 65536) {
        util_set_error(err, n,
                       "ref_render: image size %dx%d out of range (1..65536)",
                       d->width, d->height);
        return false;
    }
    if (d->spp < 0 || d->threads < 0 || !(d->target_stderr >= 0.0f)) {
        util_set_error(
            err, n,
            "ref_render: spp, threads and target_stderr must not be negative");
        return false;
    }
    if (!(s->ao_radius > 0.0f) || !isfinite(s->ao_radius)) {
        util_set_error(err, n, "ref_render: AO radius must be positive, got %g",
                       (double)s->ao_radius);
        return false;
    }
    if (s->mesh.index_count % 3 != 0) {
        util_set_error(err, n,
                       "ref_render: index count %u is not a multiple of 3",
                       s->mesh.index_count);
        return false;
    }
    for (uint32_t i = 0; i < s->mesh.index_count; i++)
        if (s->mesh.indices[i] >= s->mesh.vertex_count) {
            util_set_error(err, n, "ref_render: index %u out of range", i);
            return false;
        }
    return true;
}

static bool trace_image(const scene *s, const ref_desc *d, ref_image *out,
                        ref_stats *st, char *err, size_t n)
{
    int threads = d->threads > 0 ? d->threads : pool_default_workers();
    ref_embree e;
    if (!ref_embree_open(&e, d->threads, err, n))
        return false;

    unsigned int csr = _mm_getcsr(); /* the build runs partly on this thread */
    set_ftz_daz();
    double t0 = util_now_s();
    bool ok = ref_embree_build(&e, &s->mesh, d->bvh_quality);
    double t1 = util_now_s();
    if (!ok) {
        util_set_error(err, n, "ref_render: %s", e.msg);
    } else if (!ref_image_alloc(out, d->width, d->height)) {
        util_set_error(err, n, "ref_render: out of memory");
        ok = false;
    } else {
        ref_job job;
        memset(&job, 0, sizeof job);
        job.s = s;
        job.rtc = e.scene;
        job.img = out;
        job.spp = ref_resolved_spp(d);
        job.target_stderr = d->target_stderr;
        job.seed = d->seed;
        job.tiles_x = (d->width + REF_TILE - 1) / REF_TILE;
        job.tile_count = job.tiles_x * ((d->height + REF_TILE - 1) / REF_TILE);
        job.tile_stride = tile_stride(job.tile_count);
        atomic_init(&job.next_tile, 0);
        atomic_init(&job.rays, 0);
        atomic_init(&job.ao_rays, 0);
        atomic_init(&job.pixels_done, 0);
        job.quiet = d->quiet;
        job.cancel = d->cancel;
        job.progress = d->progress;
        job.tty = isatty(STDERR_FILENO) != 0;
        job.last_decile = 0;
        job.t0 = t1;
        pthread_mutex_init(&job.progress_lock, NULL);
        ref_camera_from_scene(&s->camera, d->width, d->height, &job.cam);

        /* The calling thread traces as worker 0: its FTZ/DAZ is set above
           and restored below. */
        pool_run(threads, worker, &job, 0);
        double t2 = util_now_s();
        pthread_mutex_destroy(&job.progress_lock);
        if (job.tty && job.printed)
            fputc('\n', stderr);
        if (e.msg[0]) {
            util_set_error(err, n, "ref_render: %s", e.msg);
            ok = false;
        } else if (d->cancel && atomic_load(d->cancel)) {
            util_set_error(err, n, "ref_render: cancelled");
            ok = false;
        }
        st->bvh_build_s = t1 - t0;
        st->trace_s = t2 - t1;
        st->rays = (uint64_t)atomic_load(&job.rays);
        st->ao_rays = (uint64_t)atomic_load(&job.ao_rays);
        st->mrays_per_s =
            st->trace_s > 0.0 ? (double)st->rays / st->trace_s * 1e-6 : 0.0;
        if (!ok)
            ref_image_free(out);
    }
    _mm_setcsr(csr);
    ref_embree_close(&e);
    return ok;
}

bool ref_parse_target_stderr(const char *text, float *out)
{
    float v;
    if (!util_parse_float(text, true, &v) || v > 1.0f)
        return false;
    *out = v;
    return true;
}

bool ref_render(const scene *s, const ref_desc *d, ref_image *out,
                ref_stats *st_out, char *err, size_t n)
{
    ref_stats st;
    memset(&st, 0, sizeof st);
    if (out)
        memset(out, 0, sizeof *out);
    if (!out) {
        util_set_error(err, n, "ref_render: out is required");
        return false;
    }
    if (!validate(s, d, err, n))
        return false;
    ref_cache_key(s, d, st.cache_key);

    if (d->cache_dir &&
        ref_cache_load(d->cache_dir, st.cache_key, d->width, d->height, out)) {
        st.from_cache = true;
        if (!d->quiet)
            fprintf(stderr, "reference: %dx%d loaded from cache %s/%s\n",
                    d->width, d->height, d->cache_dir, st.cache_key);
    } else {
        if (!trace_image(s, d, out, &st, err, n))
            return false;
        if (!d->quiet)
            fprintf(stderr,
                    "reference: %dx%d, %u triangles, BVH %.3f s, trace %.3f s, "
                    "%llu rays (%llu AO), %.2f Mrays/s\n",
                    d->width, d->height, s->mesh.index_count / 3,
                    st.bvh_build_s, st.trace_s, (unsigned long long)st.rays,
                    (unsigned long long)st.ao_rays, st.mrays_per_s);
        char msg[512];
        if (d->cache_dir &&
            !ref_cache_store(d->cache_dir, st.cache_key, out, msg, sizeof msg))
            fprintf(stderr, "reference: warning: result not cached: %s\n", msg);
    }
    if (st_out)
        *st_out = st;
    return true;
}
