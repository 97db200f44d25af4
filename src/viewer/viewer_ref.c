/* viewer_ref.c - the live error (docs/DESIGN.md section 14): the
 * ray-traced reference of the current view and R, from the reference cache
 * where the bench left one for this camera, else traced on demand at a
 * quarter of the window (each way, VIEW_REF_SPP rays per pixel) by one
 * pthread (Embree traces from any thread) that is cancelled when the view
 * changes and restarted once it has been still for VIEW_REF_SETTLE_S. The
 * window never waits on it: viewer_ref_poll only reads its atomics. The
 * metrics are the bench's (bench.h): RMSE over geometry pixels and over its
 * edge band, against the reference nearest-upsampled to the window. */
#include "viewer_internal.h"

#include "bench.h"
#include "composite.h"
#include "util.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define VIEW_REF_SCALE                                                         \
    4 /* the traced reference: 1/4 of the window each way                      \
       */
#define VIEW_REF_SPP                                                           \
    256 /* stderr <= 0.5/16 per pixel: well under the errors                   \
           of the methods compared (bench: 0.03 - 0.2) */
#define VIEW_REF_SETTLE_S 0.25 /* an orbit is not traced frame by frame */

static void *ref_worker(void *arg)
{
    view_ref *r = arg;
    r->ok = ref_render(&r->s, &r->d, &r->img, NULL, r->err, sizeof r->err);
    atomic_store(&r->finished, 1);
    return NULL;
}

void viewer_ref_init(viewer *vw)
{
    view_ref *r = &vw->ref;
    atomic_init(&r->cancel, 0);
    atomic_init(&r->progress, 0);
    atomic_init(&r->finished, 0);
    r->loaded_camera = vw->s.camera;
    r->loaded_radius = vw->s.ao_radius;
    vw->ui.error.progress = -1;
    snprintf(vw->ui.error.status, sizeof vw->ui.error.status, "no reference");
}

static void publish(viewer *vw, ref_image *img, unsigned long gen)
{
    view_ref *r = &vw->ref;
    ref_image_free(&r->have);
    r->have = *img;
    memset(img, 0, sizeof *img);
    r->have_gen = gen;
    r->failed = false;
    vw->metrics_dirty = true;
    vw->ref_ready_frames = 0;
}

/* The bench's reference of this very view (the scene file's camera and R,
 * the window's size), full or --quick settings (bench_presets.c). */
static bool from_cache(viewer *vw)
{
    view_ref *r = &vw->ref;
    if (memcmp(&vw->s.camera, &r->loaded_camera, sizeof r->loaded_camera) ||
        vw->ui.radius != r->loaded_radius)
        return false; /* the scene's content hash is of the loaded view */
    static const struct {
        int spp;
        float target_stderr;
    } k_bench[2] = {{1024, 0.01f}, {256, 0.02f}};
    for (int i = 0; i < 2; i++) {
        ref_desc d = {0};
        d.width = vw->o.width;
        d.height = vw->o.height;
        d.spp = k_bench[i].spp;
        d.target_stderr = k_bench[i].target_stderr;
        d.cache_dir = ref_cache_dir();
        ref_image img;
        if (ref_cache_lookup(&vw->s, &d, &img)) {
            publish(vw, &img, vw->view_gen);
            snprintf(vw->ui.error.status, sizeof vw->ui.error.status,
                     "reference from the cache: %dx%d, the bench's (%d spp, "
                     "stderr %.2g)",
                     d.width, d.height, d.spp, (double)d.target_stderr);
            return true;
        }
    }
    return false;
}

static void start_job(viewer *vw)
{
    view_ref *r = &vw->ref;
    r->s = vw->s; /* the mesh is shared, read only, by both threads */
    r->s.ao_radius = vw->ui.radius;
    memset(&r->d, 0, sizeof r->d);
    r->d.width =
        vw->o.width / VIEW_REF_SCALE > 0 ? vw->o.width / VIEW_REF_SCALE : 1;
    r->d.height =
        vw->o.height / VIEW_REF_SCALE > 0 ? vw->o.height / VIEW_REF_SCALE : 1;
    r->d.spp = VIEW_REF_SPP;
    r->d.threads = 1; /* the other core draws the window */
    r->d.quiet = true;
    r->d.cancel = &r->cancel;
    r->d.progress = &r->progress;
    atomic_store(&r->cancel, 0);
    atomic_store(&r->progress, 0);
    atomic_store(&r->finished, 0);
    r->gen = vw->view_gen;
    r->t0 = util_now_s();
    r->running = pthread_create(&r->thread, NULL, ref_worker, r) == 0;
    r->jobs += r->running;
    snprintf(vw->ui.error.status, sizeof vw->ui.error.status,
             r->running ? "tracing the reference: %dx%d, %d spp, 1 thread"
                        : "cannot start the reference thread",
             r->d.width, r->d.height, r->d.spp);
}

static void finish_job(viewer *vw)
{
    view_ref *r = &vw->ref;
    pthread_join(r->thread, NULL);
    r->running = false;
    if (r->ok && r->gen == vw->view_gen) {
        publish(vw, &r->img, r->gen);
        snprintf(vw->ui.error.status, sizeof vw->ui.error.status,
                 "reference traced: %dx%d, %d spp, %.1f s (nearest-upsampled)",
                 r->d.width, r->d.height, r->d.spp, util_now_s() - r->t0);
        return;
    }
    ref_image_free(&r->img);
    if (!r->ok && !atomic_load(&r->cancel)) {
        r->failed = true;
        r->failed_gen = r->gen;
        snprintf(vw->ui.error.status, sizeof vw->ui.error.status, "%s", r->err);
    }
}

void viewer_ref_poll(viewer *vw)
{
    view_ref *r = &vw->ref;
    ui_error *e = &vw->ui.error;
    if (r->running && atomic_load(&r->finished))
        finish_job(vw);
    e->progress = -1;
    if (r->running) {
        if (!e->on || r->gen != vw->view_gen)
            atomic_store(&r->cancel, 1);
        else
            e->progress = atomic_load(&r->progress) / 1000.0;
        return;
    }
    if (!e->on)
        return;
    if (r->have.ao && r->have_gen == vw->view_gen) {
        vw->ref_ready_frames++;
        return;
    }
    if (r->have.ao) { /* of another view: no error shown until the next */
        ref_image_free(&r->have);
        vw->metrics_dirty = true;
    }
    /* a G-buffer draw is due: it bumps view_gen, so wait for that view */
    if (vw->gbuf_dirty || (r->failed && r->failed_gen == vw->view_gen) ||
        from_cache(vw))
        return;
    if (!vw->o.frames &&
        util_now_s() - vw->view_changed_t < VIEW_REF_SETTLE_S) {
        snprintf(e->status, sizeof e->status, "waiting for the view to stop");
        return;
    }
    start_job(vw);
}

bool viewer_ref_pending(const viewer *vw)
{
    const view_ref *r = &vw->ref;
    if (!vw->o.wait_reference || !vw->ui.error.on)
        return false;
    if (r->failed && r->failed_gen == vw->view_gen)
        return false;
    /* the panel shows the metrics a frame after they are computed */
    return !(r->have.ao && r->have_gen == vw->view_gen) ||
           vw->ref_ready_frames < 2;
}

static float *image(float **p, size_t n)
{
    if (!*p)
        *p = malloc(n * sizeof **p);
    return *p;
}

/* The reference nearest-upsampled to the window: ao into vw->ref_up, depth
 * into depth_up. */
static void upsample(viewer *vw, float *depth_up)
{
    const ref_image *ref = &vw->ref.have;
    int w = vw->o.width, h = vw->o.height;
    for (int y = 0; y < h; y++) {
        int ry = (int)((long)y * ref->height / h);
        for (int x = 0; x < w; x++) {
            int rx = (int)((long)x * ref->width / w);
            size_t i = (size_t)y * (size_t)w + (size_t)x,
                   j = (size_t)ry * (size_t)ref->width + (size_t)rx;
            vw->ref_up[i] = ref->ao[j];
            depth_up[i] = ref->depth[j];
        }
    }
}

/* The geometry mask and the edge band of this view (the bench's). */
static bool make_masks(viewer *vw, size_t n)
{
    if (vw->masks_gen == vw->view_gen && vw->geometry)
        return true;
    int w = vw->o.width, h = vw->o.height;
    comp_read(vw->v.gbuffer.depth_tex, GL_RED, w, h, 1, vw->depth_cpu);
    upsample(vw, vw->err_cpu); /* err_cpu: scratch for the depth */
    free(vw->geometry);
    free(vw->edge);
    vw->geometry = bench_geometry_mask(vw->depth_cpu, vw->err_cpu, n);
    vw->edge = bench_edge_band(vw->depth_cpu, w, h, BENCH_EDGE_BAND_PX);
    vw->masks_gen = vw->view_gen;
    return vw->geometry && vw->edge;
}

static void clear_error_images(viewer *vw, size_t n)
{
    memset(vw->err_cpu, 0, n * sizeof *vw->err_cpu);
    for (int side = 0; side < (vw->ui.split ? 2 : 1); side++)
        viewer_display_upload_error(vw, side, vw->err_cpu);
}

void viewer_ref_metrics(viewer *vw)
{
    vw->metrics_dirty = false;
    ui_error *e = &vw->ui.error;
    int w = vw->o.width, h = vw->o.height;
    size_t n = (size_t)w * (size_t)h;
    bool show = vw->ui.display == UI_DISPLAY_ERROR;
    if (!image(&vw->depth_cpu, n) || !image(&vw->ao_cpu, n) ||
        !image(&vw->ref_up, n) || !image(&vw->err_cpu, n))
        return;
    const view_ref *r = &vw->ref;
    e->have = false;
    if (!r->have.ao || r->have_gen != vw->view_gen || !make_masks(vw, n)) {
        if (show)
            clear_error_images(vw, n);
        return;
    }
    for (int side = 0; side < (vw->ui.split ? 2 : 1); side++) {
        cao_context *ao = side == 0 ? vw->ao : vw->ao_b;
        if (!ao)
            continue;
        comp_read(cao_output_texture(ao), GL_RED, w, h, 1, vw->ao_cpu);
        bench_error all =
                        bench_error_of(vw->ao_cpu, vw->ref_up, vw->geometry, n),
                    edge = bench_error_of(vw->ao_cpu, vw->ref_up, vw->edge, n);
        e->rmse[side] = all.rmse;
        e->edge[side] = edge.rmse;
        if (!show)
            continue;
        for (size_t i = 0; i < n; i++)
            vw->err_cpu[i] =
                vw->geometry[i] ? vw->ao_cpu[i] - vw->ref_up[i] : 0.0f;
        viewer_display_upload_error(vw, side, vw->err_cpu);
    }
    e->have = true;
}

void viewer_ref_shutdown(viewer *vw)
{
    view_ref *r = &vw->ref;
    if (r->running) {
        atomic_store(&r->cancel, 1);
        pthread_join(r->thread, NULL);
        r->running = false;
        ref_image_free(&r->img);
    }
    ref_image_free(&r->have);
    free(vw->depth_cpu);
    free(vw->ao_cpu);
    free(vw->ref_up);
    free(vw->err_cpu);
    free(vw->geometry);
    free(vw->edge);
    vw->depth_cpu = vw->ao_cpu = vw->ref_up = vw->err_cpu = NULL;
    vw->geometry = vw->edge = NULL;
}
