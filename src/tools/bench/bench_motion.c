/* bench_motion.c - see bench_motion.h. The metric definitions are
 * bench_temporal.h's; this file renders what they are computed from and
 * writes it out.
 *
 * The reference's own noise: its frame-to-frame RMS includes the Monte
 * Carlo noise of both frames. Each frame is the mean of two independent
 * half-renders A and B, and each pixel's variance is (A - B)^2 / 4 (an
 * unbiased estimate: the tracer's binomial stderr overstates the error of
 * its Sobol samples, measured 0.016 against a raw flicker of 0.011 on the
 * dragon); the reprojected previous sample's is the bilinear weights' sum
 * of w^2 var. Their mean is subtracted from the mean square before the root
 * (bench_flicker_rms); the subtracted amount is reported beside it
 * (ref_noise_rms) so that a reader sees how large the correction was.
 *
 * The presets of one G-buffer (bench_path.c) are captured frame by frame
 * together: a motion frame's G-buffer is drawn and its depth read once, then
 * every preset renders and reads its AO; the still camera's G-buffer is
 * drawn once for all 16 frames of all of them. A redraw gives the same
 * G-buffer to the bit, so the frames are those of one preset at a time
 * (checked: every flicker and still-noise figure of a nine-scene run equal
 * to the digit, docs/DESIGN.md 12), and the G-buffer is not paid 28 times
 * per preset. */
#include "bench_motion.h"

#include "composite.h"
#include "img.h"
#include "bench_plot.h"
#include "util.h"

#include <cjson/cJSON.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

static void cam_of(const scene_camera *c, int w, int h, bench_cam *out)
{
    scene_view_matrix(c, out->view);
    scene_proj_matrix(c, w, h, out->proj);
}

/* One EXR, its time counted as BENCH_STAGE_EXR. */
static bool write_exr(bench_env *e, const char *dir, const char *name, int w,
                      int h, const float *img)
{
    char err[1024];
    double t0 = util_now_s();
    bool ok = img_write_in(dir, name, w, h, 1, img, err, sizeof err);
    e->path_stage_s[BENCH_STAGE_EXR] += util_now_s() - t0;
    if (!ok)
        bench_write_failed(e, "%s", err);
    return ok;
}

static bool write_frame(bench_env *e, const char *dir, const char *what, int k,
                        int w, int h, const float *img)
{
    char name[64];
    snprintf(name, sizeof name, "%s_%02d.exr", what, k);
    return write_exr(e, dir, name, w, h, img);
}

static cJSON *float_array(const float *v, int n)
{
    cJSON *a = cJSON_CreateArray();
    for (int i = 0; a && i < n; i++)
        cJSON_AddItemToArray(a, cJSON_CreateNumber((double)v[i]));
    return a;
}

/* cameras.json: what reprojection needs, frame by frame. */
static bool write_cameras(bench_env *e, const bench_motion *mo)
{
    cJSON *root = cJSON_CreateObject(), *frames = cJSON_CreateArray();
    cJSON_AddStringToObject(root, "scene", mo->scene);
    cJSON_AddNumberToObject(root, "width", mo->width);
    cJSON_AddNumberToObject(root, "height", mo->height);
    cJSON_AddNumberToObject(root, "fps", BENCH_MOTION_FPS);
    cJSON_AddStringToObject(root, "matrices",
                            "column-major, OpenGL clip space; pixel (x, y) "
                            "top row first at NDC ((2x+1)/W-1, 1-(2y+1)/H)");
    cJSON_AddItemToObject(root, "frames", frames);
    for (int k = 0; k < mo->frames; k++) {
        cJSON *f = cJSON_CreateObject();
        cJSON_AddNumberToObject(f, "index", k);
        cJSON_AddNumberToObject(f, "t", mo->t0 + (double)k / BENCH_MOTION_FPS);
        cJSON_AddItemToObject(f, "eye", float_array(mo->scams[k].eye, 3));
        cJSON_AddItemToObject(f, "target", float_array(mo->scams[k].target, 3));
        cJSON_AddItemToObject(f, "view", float_array(mo->cams[k].view, 16));
        cJSON_AddItemToObject(f, "proj", float_array(mo->cams[k].proj, 16));
        cJSON_AddItemToArray(frames, f);
    }
    char *text = cJSON_Print(root);
    cJSON_Delete(root);
    char path[1200];
    snprintf(path, sizeof path, "%s/cameras.json", mo->dir);
    FILE *fp = text ? fopen(path, "w") : NULL;
    bool ok = fp && fputs(text, fp) >= 0;
    if (fp)
        ok = fclose(fp) == 0 && ok;
    free(text);
    if (!ok)
        bench_write_failed(e, "%s: cannot write", path);
    return ok;
}

/* One motion frame of the reference: two independent halves of the rays
 * (seeds 2k and 2k + 1), their mean as the frame and (A - B)^2 / 4 as its
 * per-pixel variance: unbiased whatever the sampler, where the binomial
 * stderr overstates the error of the tracer's stratified (Sobol) samples
 * and would over-correct. */
static bool trace_half(const bench_env *e, const scene *fs,
                       const bench_motion *mo, uint32_t seed, ref_image *out)
{
    char err[1024];
    ref_desc rd = {0};
    rd.width = mo->width;
    rd.height = mo->height;
    rd.spp = mo->ref_spp / 2 > 0 ? mo->ref_spp / 2 : 1;
    rd.seed = seed;
    rd.cache_dir = ref_cache_dir();
    rd.quiet = e->o->quick;
    if (ref_render(fs, &rd, out, NULL, err, sizeof err))
        return true;
    bench_log("bench: path reference: %s", err);
    return false;
}

static bool trace_reference(bench_env *e, const scene *s, bench_motion *mo,
                            int k)
{
    char err[1024];
    scene fs;
    scene_with_camera(s, &mo->scams[k], &fs);
    ref_image b = {0};
    if (!trace_half(e, &fs, mo, 2u * (uint32_t)k, &mo->ref[k]) ||
        !trace_half(e, &fs, mo, 2u * (uint32_t)k + 1u, &b)) {
        ref_image_free(&b);
        return false;
    }
    size_t n = (size_t)mo->width * (size_t)mo->height;
    mo->ref_var[k] = malloc(n * sizeof(float));
    bool ok = mo->ref_var[k] != NULL;
    for (size_t i = 0; ok && i < n; i++) {
        float a = mo->ref[k].ao[i], d = a - b.ao[i];
        mo->ref[k].ao[i] = 0.5f * (a + b.ao[i]);
        mo->ref_var[k][i] = 0.25f * d * d;
        mo->ref[k].stderr_[i] = 0.5f * fabsf(d); /* what stderr_NN.exr holds */
    }
    ref_image_free(&b);
    char dir[1100];
    snprintf(dir, sizeof dir, "%s/reference", mo->dir);
    if (ok && !util_make_dirs(dir, err, sizeof err)) {
        bench_write_failed(e, "%s", err);
        return false;
    }
    return ok &&
           write_frame(e, dir, "ao", k, mo->width, mo->height, mo->ref[k].ao) &&
           write_frame(e, dir, "stderr", k, mo->width, mo->height,
                       mo->ref[k].stderr_) &&
           write_frame(e, dir, "depth", k, mo->width, mo->height,
                       mo->ref[k].depth);
}

/* The reference's motion frames and its flicker, raw and less its noise. */
static bool trace_reference_frames(bench_env *e, const scene *s,
                                   bench_motion *mo)
{
    bench_flicker_acc acc = {0};
    for (int k = 0; k < mo->frames; k++) {
        if (!trace_reference(e, s, mo, k))
            return false;
        if (k > 0 &&
            !bench_flicker_add(&acc, mo->ref[k - 1].ao, mo->ref_var[k - 1],
                               mo->ref[k - 1].depth, &mo->cams[k - 1],
                               mo->ref[k].ao, mo->ref_var[k], mo->ref[k].depth,
                               &mo->cams[k], mo->width, mo->height))
            return false;
    }
    mo->ref_flicker_raw = bench_flicker_rms(&acc, false);
    mo->ref_flicker = bench_flicker_rms(&acc, true);
    mo->ref_noise_rms =
        acc.pixels ? sqrt(acc.noise / (double)acc.pixels) : -1.0;
    return true;
}

bool bench_motion_begin(bench_env *e, const scene *s, const char *name,
                        bench_motion *mo)
{
    const bench_opts *o = e->o;
    memset(mo, 0, sizeof *mo);
    snprintf(mo->scene, sizeof mo->scene, "%s", name);
    mo->width = o->motion_width;
    mo->height = o->motion_height;
    mo->frames = o->motion_frames;
    mo->ref_spp = o->motion_ref_spp;
    char err[1024];
    snprintf(mo->dir, sizeof mo->dir, "%s/path/%s", e->run.dir, name);
    if (!util_make_dirs(mo->dir, err, sizeof err)) {
        bench_write_failed(e, "%s", err);
        return false;
    }
    /* Centred on the path's middle, inside it when it is long enough. */
    double span = (double)(mo->frames - 1) / BENCH_MOTION_FPS;
    mo->t0 = fmax(0.0, 0.5 * (scene_path_duration(s) - span));
    for (int k = 0; k < mo->frames; k++) {
        scene_camera_at(s, mo->t0 + (double)k / BENCH_MOTION_FPS,
                        &mo->scams[k]);
        cam_of(&mo->scams[k], mo->width, mo->height, &mo->cams[k]);
    }
    bench_log("bench: path: %s reference, %d frames at %dx%d, %d spp", name,
              mo->frames, mo->width, mo->height, mo->ref_spp);
    bench_stage_clock clk = bench_stage_start(e);
    bool ok = trace_reference_frames(e, s, mo);
    bench_stage_stop(e, BENCH_STAGE_REFERENCE, clk);
    return ok && write_cameras(e, mo);
}

/* The view's G-buffer at camera cam (one draw for every preset of the
 * frame) and its linear depth, read back. */
static void draw_gbuffer(pipe_view *v, const bench_cam *cam, float *depth)
{
    memcpy(v->view, cam->view, sizeof v->view);
    memcpy(v->proj, cam->proj, sizeof v->proj);
    gbuf_draw(&v->gbuffer, v->view, v->proj);
    comp_read(v->gbuffer.depth_tex, GL_RED, v->width, v->height, 1, depth);
}

/* The method's AO on the view's current G-buffer (R32F: the arithmetic,
 * not R16F steps), read back. */
static bool capture(cao_context *ao, const pipe_method *m, const pipe_view *v,
                    GLuint target, uint32_t frame_index, float *out)
{
    cao_frame f = pipe_frame_for(m, v);
    f.frame_index = frame_index;
    f.output_texture = target;
    if (cao_render(ao, &f) != CAO_OK)
        return false;
    comp_read(target, GL_RED, v->width, v->height, 1, out);
    return true;
}

static int panel_of(const pipe_method *m)
{
    if (strcmp(m->spec, cao_method_name(CAO_METHOD_CURV)) == 0)
        return 0;
    if (strcmp(m->spec, "gtao") == 0)
        return 1;
    return -1;
}

/* One preset's state through the motion and still frames. */
typedef struct motion_run {
    bench_path_preset *p;
    cao_context *ao;
    char dir[1300]; /* OUT/path/<scene>/<method> */
    float *frame[2];
    bench_flicker_acc acc;
} motion_run;

/* Motion frame k of every preset on one G-buffer: each one's flicker
 * against its own reprojected previous frame. */
static bool motion_frame(bench_env *e, bench_motion *mo, pipe_view *v,
                         GLuint target, float *const depth[2], int k,
                         motion_run *runs, int count)
{
    size_t n = (size_t)mo->width * (size_t)mo->height;
    int c = k & 1, p = c ^ 1;
    draw_gbuffer(v, &mo->cams[k], depth[c]);
    bool ok = mo->depth_written || write_frame(e, mo->dir, "depth", k,
                                               mo->width, mo->height, depth[c]);
    for (int j = 0; ok && j < count; j++) {
        motion_run *mr = &runs[j];
        ok = capture(mr->ao, &mr->p->m, v, target, (uint32_t)k, mr->frame[c]) &&
             write_frame(e, mr->dir, "ao", k, mo->width, mo->height,
                         mr->frame[c]);
        if (ok && k > 0)
            ok = bench_flicker_add(&mr->acc, mr->frame[p], NULL, depth[p],
                                   &mo->cams[k - 1], mr->frame[c], NULL,
                                   depth[c], &mo->cams[k], mo->width,
                                   mo->height);
        int panel = panel_of(&mr->p->m);
        if (ok && panel >= 0 && !mo->panels[panel][k]) {
            mo->panels[panel][k] = malloc(n * sizeof(float));
            if (mo->panels[panel][k])
                memcpy(mo->panels[panel][k], mr->frame[c], n * sizeof(float));
        }
    }
    return ok;
}

/* K consecutive frames, frame by frame for all presets at once. */
static bool measure_motion(bench_env *e, bench_motion *mo, pipe_view *v,
                           GLuint target, motion_run *runs, int count)
{
    size_t n = (size_t)mo->width * (size_t)mo->height;
    float *depth[2] = {malloc(n * sizeof(float)), malloc(n * sizeof(float))};
    bool ok = depth[0] && depth[1];
    for (int k = 0; ok && k < mo->frames; k++)
        ok = motion_frame(e, mo, v, target, depth, k, runs, count);
    if (ok)
        mo->depth_written = true;
    for (int j = 0; ok && j < count; j++) {
        bench_row *r = &runs[j].p->row;
        r->flicker = bench_flicker_rms(&runs[j].acc, false);
        r->flicker_ref = mo->ref_flicker;
        if (r->flicker >= 0 && mo->ref_flicker >= 0)
            r->flicker_excess = r->flicker - mo->ref_flicker;
    }
    free(depth[0]);
    free(depth[1]);
    return ok;
}

/* BENCH_STILL_FRAMES frames of the still camera, frame index 0, 1, ...,
 * of one preset on the still G-buffer: the per-pixel standard deviation
 * over geometry pixels. */
static bool still_of(bench_env *e, const pipe_view *v, GLuint target,
                     const unsigned char *mask, motion_run *mr)
{
    size_t n = (size_t)v->width * (size_t)v->height;
    float *frames[BENCH_STILL_FRAMES] = {0};
    bool ok = true;
    for (int k = 0; ok && k < BENCH_STILL_FRAMES; k++) {
        frames[k] = malloc(n * sizeof(float));
        ok =
            frames[k] &&
            capture(mr->ao, &mr->p->m, v, target, (uint32_t)k, frames[k]) &&
            write_frame(e, mr->dir, "still", k, v->width, v->height, frames[k]);
    }
    bench_row *r = &mr->p->row;
    ok = ok &&
         bench_still_noise((const float *const *)frames, BENCH_STILL_FRAMES, n,
                           mask, &r->still_noise_mean, &r->still_noise_p95);
    for (int k = 0; k < BENCH_STILL_FRAMES; k++)
        free(frames[k]);
    return ok;
}

/* The still camera's G-buffer is drawn once: every frame of every preset
 * sees the same one, as a redraw would give. */
static bool measure_still(bench_env *e, bench_motion *mo, const scene *s,
                          pipe_view *v, GLuint target, motion_run *runs,
                          int count)
{
    size_t n = (size_t)v->width * (size_t)v->height;
    unsigned char *mask = malloc(n);
    float *depth = malloc(n * sizeof *depth);
    bool ok = mask && depth;
    if (ok) {
        bench_cam cam;
        cam_of(&s->camera, v->width, v->height, &cam);
        draw_gbuffer(v, &cam, depth);
    }
    if (ok && !mo->still_depth_written) {
        ok = write_exr(e, mo->dir, "still_depth.exr", v->width, v->height,
                       depth);
        mo->still_depth_written = ok;
    }
    for (size_t i = 0; ok && i < n; i++)
        mask[i] = depth[i] > 0.0f;
    for (int j = 0; ok && j < count; j++)
        ok = still_of(e, v, target, mask, &runs[j]);
    free(mask);
    free(depth);
    return ok;
}

/* Each preset's context on the view and its frames' folder. */
static bool begin_run(bench_env *e, const bench_motion *mo, const scene *s,
                      const pipe_view *v, bench_path_preset *p, motion_run *mr)
{
    memset(mr, 0, sizeof *mr);
    mr->p = p;
    char stem[160], err[1024];
    if (pipe_create_ao(&p->m, s, v, e->c, &mr->ao) != CAO_OK) {
        bench_log("bench: path %s: %s", p->m.spec, cao_last_error(mr->ao));
        return false;
    }
    bench_file_stem(p->m.spec, stem, sizeof stem);
    snprintf(mr->dir, sizeof mr->dir, "%s/%s", mo->dir, stem);
    if (!util_make_dirs(mr->dir, err, sizeof err)) {
        bench_write_failed(e, "%s", err);
        return false;
    }
    size_t n = (size_t)v->width * (size_t)v->height;
    mr->frame[0] = malloc(n * sizeof(float));
    mr->frame[1] = malloc(n * sizeof(float));
    if (!mr->frame[0] || !mr->frame[1]) {
        bench_log("bench: path %s: out of memory", p->m.spec);
        return false;
    }
    return true;
}

bool bench_motion_measure(bench_env *e, bench_motion *mo, const scene *s,
                          pipe_view *v, bench_path_preset *const *ps, int count)
{
    motion_run *runs = calloc((size_t)(count > 0 ? count : 1), sizeof *runs);
    if (!runs)
        return false;
    bench_stage_clock clk = bench_stage_start(e);
    bool ok = true;
    for (int j = 0; ok && j < count; j++)
        ok = begin_run(e, mo, s, v, ps[j], &runs[j]);
    GLuint target = glh_texture(GL_R32F, v->width, v->height);
    bench_stage_stop(e, BENCH_STAGE_SETUP, clk);
    clk = bench_stage_start(e);
    ok = ok && measure_motion(e, mo, v, target, runs, count);
    bench_stage_stop(e, BENCH_STAGE_MOTION, clk);
    clk = bench_stage_start(e);
    ok = ok && measure_still(e, mo, s, v, target, runs, count);
    bench_stage_stop(e, BENCH_STAGE_STILL, clk);
    glDeleteTextures(1, &target);
    char err[1024];
    for (int j = 0; j < count; j++) {
        cao_destroy(runs[j].ao);
        free(runs[j].frame[0]);
        free(runs[j].frame[1]);
    }
    free(runs);
    if (!ctx_check("path motion", err, sizeof err)) {
        bench_log("bench: path: %s", err);
        ok = false;
    }
    for (int j = 0; ok && j < count; j++) {
        const bench_row *r = &ps[j]->row;
        bench_log("bench: path %-26s frame %6.1f ms (p99 %6.1f, 1%% low "
                  "%5.1f fps)  flicker %.4f (excess %+.4f)  still noise %.4f",
                  ps[j]->m.spec, r->frame.median, r->frame_p99, r->fps_low1,
                  r->flicker, r->flicker_excess, r->still_noise_mean);
    }
    return ok;
}

void bench_motion_reference_row(const bench_motion *mo, bench_row *r)
{
    r->flicker = mo->ref_flicker_raw;
    r->flicker_ref = mo->ref_flicker;
    r->ref_noise_rms = mo->ref_noise_rms;
    r->path_frames = mo->frames;
    bench_log("bench: path %-26s flicker %.4f raw, %.4f less its own noise "
              "(%.4f RMS)",
              r->setting, mo->ref_flicker_raw, mo->ref_flicker,
              mo->ref_noise_rms);
}

/* Panels side by side with a white gap: curv | gtao | reference. */
#define GIF_GAP 2
static bool write_animation(bench_env *e, const bench_motion *mo)
{
    if (mo->frames < 1 || mo->frames > BENCH_MOTION_MAX_FRAMES)
        return false;
    for (int k = 0; k < mo->frames; k++)
        if (!mo->panels[0][k] || !mo->panels[1][k])
            return true; /* a panel's method was not in the path presets */
    int w = mo->width, h = mo->height;
    int gw = BENCH_MOTION_PANELS * w + (BENCH_MOTION_PANELS - 1) * GIF_GAP;
    size_t n = (size_t)gw * (size_t)h;
    float **frames = calloc((size_t)mo->frames, sizeof *frames);
    bool ok = frames != NULL;
    for (int k = 0; ok && k < mo->frames; k++) {
        frames[k] = malloc(n * sizeof(float));
        if (!(ok = frames[k] != NULL))
            break;
        const float *src[BENCH_MOTION_PANELS] = {
            mo->panels[0][k], mo->panels[1][k], mo->ref[k].ao};
        for (int y = 0; y < h; y++)
            for (int x = 0; x < gw; x++) {
                int p = x / (w + GIF_GAP), px = x % (w + GIF_GAP);
                frames[k][(size_t)y * (size_t)gw + (size_t)x] =
                    px < w ? src[p][(size_t)y * (size_t)w + (size_t)px] : 1.0f;
            }
    }
    char path[1300], err[1024];
    snprintf(path, sizeof path, "%s/motion_%s.gif", e->images_dir, mo->scene);
    if (ok && !img_write_animation(path, gw, h, 1, (const float *const *)frames,
                                   mo->frames, BENCH_MOTION_GIF_FPS, err,
                                   sizeof err)) {
        bench_write_failed(e, "%s", err);
        ok = false;
    }
    for (int k = 0; frames && k < mo->frames; k++)
        free(frames[k]);
    free(frames);
    return ok;
}

bool bench_motion_finish(bench_env *e, bench_motion *mo)
{
    bench_stage_clock clk = bench_stage_start(e);
    bool ok = write_animation(e, mo);
    bench_stage_stop(e, BENCH_STAGE_GIF, clk);
    return ok;
}

void bench_motion_free(bench_motion *mo)
{
    for (int k = 0; k < BENCH_MOTION_MAX_FRAMES; k++) {
        ref_image_free(&mo->ref[k]);
        free(mo->ref_var[k]);
        for (int p = 0; p < BENCH_MOTION_PANELS; p++)
            free(mo->panels[p][k]);
    }
    memset(mo, 0, sizeof *mo);
}
