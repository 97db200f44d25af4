/* test_noise.c - per-frame noise of the SSAO baselines (noise=frame|fixed)
 * and GTAO's denoiser (gtao:denoise=N); docs/DESIGN.md 4.1-4.2.
 *
 *   - still camera, 16 frames: hbao and gtao inside a sphere (AO = 1 -
 *     (R/2 rho)^2, docs/DESIGN.md 2.3), crytek on a wall facing the camera
 *     (its estimator's value: the share of the ball of radius R in front of
 *     the wall, 1/2 plus the slab its depth tolerance leaves open). With
 *     noise=frame the frames differ and their per-pixel mean is closer to
 *     the closed form than frame 0 alone; with noise=fixed the 16 frames are
 *     bit-identical, and noise=frame's frame 0 (and frame 64, one period on)
 *     is bit-identical to noise=fixed;
 *   - curvature methods (and floor): any frame index, the same bits;
 *   - denoise: the per-pixel standard deviation over frames falls; AO does
 *     not cross a silhouette (a small sphere against the inside of a large
 *     one: the bands just either side of it keep their undenoised mean);
 *     the open plane stays open (tests/test_ssao.c's plane test lists
 *     gtao:denoise=1 and =3);
 *   - resources: the denoiser's passes, programs and targets only when on.
 * CURVAO_TEST_ONLY=pattern runs the matching tests only.
 */
#include "harness.h"

#include "cao_constants.h"
#include "composite.h"
#include "glh.h"

#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <cmocka.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

enum { W = 128, H = 128, FRAMES = 16 };

/* --- 16 frames of one method on one view -------------------------------- */

/* AO of frames[0..n-1] (top row first, W*H floats each) from one context,
 * rendered into an R32F target. */
static float *run_frames(const scene *s, const pipe_view *v, const char *spec,
                         const uint32_t *frames, int n)
{
    cao_context *ao = th_create(spec, s, v);
    GLuint tex = glh_texture(GL_R32F, v->width, v->height);
    size_t px = (size_t)v->width * (size_t)v->height;
    float *out = malloc(sizeof(float) * px * (size_t)n);
    assert_non_null(out);
    for (int f = 0; f < n; f++) {
        cao_frame fr = pipe_frame(v);
        fr.output_texture = tex;
        fr.frame_index = frames[f];
        if (cao_render(ao, &fr) != CAO_OK)
            fail_msg("%s: frame %u: %s", spec, frames[f], cao_last_error(ao));
        comp_read(tex, GL_RED, v->width, v->height, 1, out + px * (size_t)f);
    }
    char err[512];
    if (!ctx_check(spec, err, sizeof err))
        fail_msg("%s", err);
    glDeleteTextures(1, &tex);
    cao_destroy(ao);
    return out;
}

static void first_frames(uint32_t *frames, int n)
{
    for (int f = 0; f < n; f++)
        frames[f] = (uint32_t)f;
}

static float *run_16(const scene *s, const pipe_view *v, const char *spec)
{
    uint32_t frames[FRAMES];
    first_frames(frames, FRAMES);
    return run_frames(s, v, spec, frames, FRAMES);
}

/* Per-pixel mean over the frames. */
static float *frame_mean(const float *frames, int n)
{
    float *m = calloc(W * H, sizeof(float));
    assert_non_null(m);
    for (int i = 0; i < W * H; i++) {
        double sum = 0;
        for (int f = 0; f < n; f++)
            sum += frames[(size_t)f * W * H + (size_t)i];
        m[i] = (float)(sum / n);
    }
    return m;
}

/* Mean over masked pixels of the per-pixel standard deviation over frames. */
static double mean_frame_std(const float *frames, int n,
                             const unsigned char *mask)
{
    double total = 0;
    int count = 0;
    for (int i = 0; i < W * H; i++) {
        if (!mask[i])
            continue;
        double s = 0, s2 = 0;
        for (int f = 0; f < n; f++) {
            double a = frames[(size_t)f * W * H + (size_t)i];
            s += a;
            s2 += a * a;
        }
        double var = s2 / n - (s / n) * (s / n);
        total += sqrt(var > 0 ? var : 0);
        count++;
    }
    assert_true(count > 0);
    return total / count;
}

static double rms_error(const float *ao, const unsigned char *mask,
                        const float *truth)
{
    th_stats st = {0};
    for (int i = 0; i < W * H; i++)
        if (mask[i])
            th_stats_add(&st, ao[i] - truth[i]);
    assert_true(st.n > 0);
    return th_stats_rms(&st);
}

/* Frames whose pictures differ from frame 0 in at least one pixel. */
static int frames_differing(const float *frames, int n)
{
    int k = 0;
    for (int f = 1; f < n; f++)
        k += memcmp(frames, frames + (size_t)f * W * H,
                    sizeof(float) * W * H) != 0;
    return k;
}

/* --- Scenes with a closed form ------------------------------------------ */

/* Inside a sphere, rho = 2, R = 1.6 (tests/test_ssao.c's case). */
static const char *k_inside =
    "{\"camera\": {\"eye\": [0, 0, 1.95], \"target\": [0, 0, -2], "
    "\"fov_y_deg\": 90, \"near\": 0.05, \"far\": 100}, \"ao\": {\"radius\": "
    "1.6}, \"objects\": [{\"type\": \"sphere\", \"radius\": 2, \"inside\": "
    "true, \"segments\": 512}]}";
#define INSIDE_RHO 2.0

/* A floor beside a wall (tests/test_ssao.c's case): wall front face z = 0,
 * x in [-2, 2], 2 high, R = 0.5; the floor's AO has a closed form
 * (docs/DESIGN.md 2.4). */
static const char *k_floor_wall =
    "{\"camera\": {\"eye\": [0, 1.2, 2.2], \"target\": [0, 0, 0.4], "
    "\"fov_y_deg\": 40, \"near\": 0.05, \"far\": 100}, \"ao\": "
    "{\"radius\": 0.5}, \"objects\": [{\"type\": \"plane\", \"size\": [20, "
    "20]}, {\"type\": \"box\", \"size\": [4, 2, 0.4], \"transform\": "
    "{\"translate\": [0, 1, -0.2]}}]}";
/* Floor pixels this far from the wall's ends, and within 1.6 R of it. */
#define FLOOR_WALL_HALF_WIDTH 1.0

/* A wall facing the camera, 3 units away, R = 0.5. */
static const char *k_wall =
    "{\"camera\": {\"eye\": [0, 0, 0], \"target\": [0, 0, -1], \"fov_y_deg\": "
    "40, \"near\": 0.05, \"far\": 100}, \"ao\": {\"radius\": 0.5},"
    " \"objects\": [{\"type\": \"box\", \"size\": [20, 20, 0.5],"
    " \"transform\": {\"translate\": [0, 0, -3.25]}}]}";
#define WALL_DEPTH 3.0
/* crytek.frag's CAO_CRYTEK_DEPTH_EPS_REL: a sample less than this share of
   its depth behind the buffer is not occluded. */
#define CRYTEK_EPS_REL 1e-3

typedef struct view {
    scene s;
    pipe_view v;
    float *depth;
} view;

static void view_open(view *w, const char *json)
{
    th_scene(json, &w->s);
    w->depth = th_view_depth(&w->s, W, H, &w->v);
}

static void view_close(view *w)
{
    free(w->depth);
    pipe_view_destroy(&w->v);
    scene_free(&w->s);
}

/* Pixels whose whole disc of R (times margin) projects inside the image. */
static unsigned char *disc_inside_mask(const view *w, double margin)
{
    unsigned char *m = calloc(W * H, 1);
    assert_non_null(m);
    int n = 0;
    for (int y = 0; y < H; y++)
        for (int x = 0; x < W; x++) {
            int i = y * W + x;
            double d = w->depth[i];
            if (!(d > 0))
                continue;
            double r = margin * 0.5 * H * w->v.proj[5] * w->s.ao_radius / d;
            m[i] = x + 0.5 > r && W - x - 0.5 > r && y + 0.5 > r &&
                   H - y - 0.5 > r;
            n += m[i];
        }
    assert_true(n > 400);
    return m;
}

/* AO inside a sphere of radius rho, rays of length R (docs/DESIGN.md 2.3:
   the ball model is exact there). */
static double inside_sphere_truth(double R, double rho)
{
    return 1.0 - (R / (2.0 * rho)) * (R / (2.0 * rho));
}

/* crytek's estimator on a wall facing the camera: 1 - the share of the ball
   of radius R lying more than e = eps * depth behind the wall (1/2 less the
   slab of thickness e: (3/4)(e/R) - (1/4)(e/R)^3). */
static double crytek_wall_truth(double R, double depth)
{
    double t = CRYTEK_EPS_REL * depth / R;
    return 0.5 + 0.75 * t - 0.25 * t * t * t;
}

/* Floor occlusion at distance s from the wall, rays of length R. */
static double wall_occlusion(double s, double R)
{
    double c = fmin(1.0, s / R);
    return (acos(c) - c * sqrt(1.0 - c * c)) / M_PI;
}

/* --- Still camera: noise moves per frame, and converges ----------------- */

typedef enum truth_kind {
    TRUTH_INSIDE_SPHERE,
    TRUTH_FLOOR_WALL,
    TRUTH_CRYTEK_WALL,
} truth_kind;

typedef struct noise_case {
    const char *method; /* "gtao" */
    truth_kind truth;
    bool converges; /* noise left to average (false: blurred away) */
} noise_case;

static const char *scene_of(truth_kind t)
{
    return t == TRUTH_INSIDE_SPHERE ? k_inside
           : t == TRUTH_FLOOR_WALL  ? k_floor_wall
                                    : k_wall;
}

/* The closed form per pixel, and the pixels it holds for: the sphere
 * curves towards the camera (a wider disc margin, as tests/test_ssao.c),
 * the walls are flat; on the floor only pixels in front of the wall's
 * middle. */
static float *truth_image(const view *w, truth_kind t, unsigned char **mask)
{
    *mask = disc_inside_mask(w, t == TRUTH_INSIDE_SPHERE ? 1.5 : 1.1);
    float *truth = calloc(W * H, sizeof(float));
    assert_non_null(truth);
    const double R = w->s.ao_radius;
    int n = 0;
    for (int y = 0; y < H; y++)
        for (int x = 0; x < W; x++) {
            int i = y * W + x;
            if (t == TRUTH_INSIDE_SPHERE)
                truth[i] = (float)inside_sphere_truth(R, INSIDE_RHO);
            else if (t == TRUTH_CRYTEK_WALL)
                truth[i] = (float)crytek_wall_truth(R, WALL_DEPTH);
            else if ((*mask)[i]) {
                double ray[3], p[3];
                th_pixel_ray_world(&w->v, x, y, ray);
                for (int k = 0; k < 3; k++)
                    p[k] = w->s.camera.eye[k] + w->depth[i] * ray[k];
                bool floor = fabs(p[1]) < 1e-3 && p[2] > 1e-3 &&
                             p[2] < 1.6 * R &&
                             fabs(p[0]) < FLOOR_WALL_HALF_WIDTH;
                (*mask)[i] = floor;
                truth[i] = (float)(1.0 - wall_occlusion(p[2], R));
            }
            n += (*mask)[i];
        }
    assert_true(n > 300);
    return truth;
}

static void check_noise_case(const noise_case *c)
{
    view w;
    view_open(&w, scene_of(c->truth));
    unsigned char *mask = NULL;
    float *truth = truth_image(&w, c->truth, &mask);
    char spec[64];
    const char *sep = strchr(c->method, ':') ? "," : ":";
    snprintf(spec, sizeof spec, "%s%snoise=frame", c->method, sep);
    float *moving = run_16(&w.s, &w.v, spec);
    snprintf(spec, sizeof spec, "%s%snoise=fixed", c->method, sep);
    float *fixed = run_16(&w.s, &w.v, spec);
    float *mean = frame_mean(moving, FRAMES);
    double e_one = rms_error(moving, mask, truth);
    double e_mean = rms_error(mean, mask, truth);
    int differ = frames_differing(moving, FRAMES);
    printf("  %-26s %-13s RMS error frame 0 %.4f, mean of 16 %.4f; "
           "%d of 15 frames differ from frame 0; frame std %.4f\n",
           c->method,
           c->truth == TRUTH_INSIDE_SPHERE ? "inside sphere"
           : c->truth == TRUTH_FLOOR_WALL  ? "floor by wall"
                                           : "facing wall",
           e_one, e_mean, differ, mean_frame_std(moving, FRAMES, mask));
    assert_int_equal(differ, FRAMES - 1);
    if (c->converges)
        assert_true(e_mean < e_one);
    /* noise=fixed: every frame is frame 0; and noise=frame's frame 0 is
       that same picture, to the bit (still-frame results stay comparable). */
    assert_int_equal(frames_differing(fixed, FRAMES), 0);
    assert_memory_equal(moving, fixed, sizeof(float) * W * H);
    /* One period on, the pattern repeats. */
    uint32_t period[2] = {CAO_NOISE_FRAME_PERIOD, CAO_NOISE_FRAME_PERIOD + 1};
    snprintf(spec, sizeof spec, "%s%snoise=frame", c->method, sep);
    float *later = run_frames(&w.s, &w.v, spec, period, 2);
    assert_memory_equal(later, moving, sizeof(float) * W * H * 2);
    free(later);
    free(mean);
    free(moving);
    free(fixed);
    free(truth);
    free(mask);
    view_close(&w);
}

static void test_frames_move_and_converge(void **state)
{
    (void)state;
    /* Inside a sphere AO is the same about every axis, so a rotation
       changes nothing for hbao's 16 directions (frame std ~1e-4; and its
       30 degree bias hides all of that occlusion): hbao is measured beside
       the wall, where direction matters. Its default leaves ~1e-4 of
       frame-to-frame change (the 9-px blur averages the 16 rotations of the
       4x4 tile, ssao_common.glsl; unblurred, 16 directions still leave
       5e-4) and an error that is its bias (RMS 0.14: the 30 degree bias
       is not cosine-weighted visibility), so that more frames do not bring
       it nearer: its frames are only checked to move. Without the bias, 4
       directions, unblurred, it estimates the closed form (RMS 0.05) with
       noise to average. */
    const noise_case cases[] = {
        {"gtao", TRUTH_INSIDE_SPHERE, true},
        {"gtao", TRUTH_FLOOR_WALL, true},
        {"hbao", TRUTH_FLOOR_WALL, false},
        {"hbao:dirs=4,bias=0,blur=0", TRUTH_FLOOR_WALL, true},
        {"crytek", TRUTH_CRYTEK_WALL, true},
        {"crytek:blur=0", TRUTH_CRYTEK_WALL, true}};
    printf("still camera, 16 frames (noise=frame):\n");
    for (size_t k = 0; k < sizeof cases / sizeof cases[0]; k++)
        check_noise_case(&cases[k]);
}

/* --- Curvature methods ignore the frame index --------------------------- */

static void test_curvature_ignores_frame(void **state)
{
    (void)state;
    view w;
    view_open(&w, th_mixed_scene_json(96, ""));
    uint32_t frames[FRAMES];
    first_frames(frames, FRAMES);
    frames[13] = CAO_NOISE_FRAME_PERIOD - 1;
    frames[14] = 12345;
    frames[15] = UINT32_MAX;
    const char *specs[] = {
        "curv",       "curv:shape=quadric",  "curv-ball",         "curv-cap",
        "curv-paper", "curv-ball:step=auto", "curv-ball:est=div", "floor"};
    for (size_t k = 0; k < sizeof specs / sizeof specs[0]; k++) {
        float *ao = run_frames(&w.s, &w.v, specs[k], frames, FRAMES);
        int differ = frames_differing(ao, FRAMES);
        printf("  %-22s %d of 15 frames differ from frame 0\n", specs[k],
               differ);
        assert_int_equal(differ, 0);
        free(ao);
    }
    view_close(&w);
}

/* --- The denoiser ------------------------------------------------------- */

static void test_denoise_lowers_frame_noise(void **state)
{
    (void)state;
    view w;
    view_open(&w, k_inside);
    unsigned char *mask = NULL;
    float *truth = truth_image(&w, TRUTH_INSIDE_SPHERE, &mask);
    const char *specs[] = {"gtao", "gtao:denoise=1", "gtao:denoise=2",
                           "gtao:denoise=3"};
    enum { N = sizeof specs / sizeof specs[0] };
    double sd[N], err[N];
    printf("inside a sphere, truth %.4f, 16 frames:\n", truth[0]);
    for (int k = 0; k < N; k++) {
        float *ao = run_16(&w.s, &w.v, specs[k]);
        sd[k] = mean_frame_std(ao, FRAMES, mask);
        err[k] = rms_error(ao, mask, truth);
        printf("  %-16s per-pixel std over frames %.4f, RMS error of frame "
               "0 %.4f\n",
               specs[k], sd[k], err[k]);
        free(ao);
    }
    for (int k = 1; k < N; k++) {
        assert_true(sd[k] < sd[k - 1]);
        assert_true(err[k] < err[0]);
    }
    free(truth);
    free(mask);
    view_close(&w);
}

/* A small sphere (AO 1: convex, nothing within R) floating inside a large
 * one (AO 0.84) and seen against it: the gap, 1.7, exceeds R = 1.6. */
static const char *k_silhouette =
    "{\"camera\": {\"eye\": [0, 0, 1.9], \"target\": [0, 0, -2], "
    "\"fov_y_deg\": 60, \"near\": 0.05, \"far\": 100}, \"ao\": {\"radius\": "
    "1.6}, \"objects\": [{\"type\": \"sphere\", \"radius\": 2, \"inside\": "
    "true, \"segments\": 256}, {\"type\": \"sphere\", \"radius\": 0.3, "
    "\"segments\": 128}]}";
#define SILHOUETTE_BALL_DEPTH 2.5f /* nearer than this: the small sphere */
#define SILHOUETTE_BAND_PX 2

/* 1: the small sphere, 2: the far wall, 0: neither; top row first. */
static int side_of(const view *w, int x, int y)
{
    if (x < 0 || y < 0 || x >= W || y >= H)
        return 0;
    float d = w->depth[y * W + x];
    return d > 0 ? (d < SILHOUETTE_BALL_DEPTH ? 1 : 2) : 0;
}

/* Pixels of side `side` within SILHOUETTE_BAND_PX (Chebyshev) of the
 * other side. */
static unsigned char *band_mask(const view *w, int side)
{
    unsigned char *m = calloc(W * H, 1);
    assert_non_null(m);
    const int r = SILHOUETTE_BAND_PX;
    for (int y = r; y < H - r; y++)
        for (int x = r; x < W - r; x++) {
            if (side_of(w, x, y) != side)
                continue;
            for (int dy = -r; dy <= r && !m[y * W + x]; dy++)
                for (int dx = -r; dx <= r; dx++)
                    if (side_of(w, x + dx, y + dy) == 3 - side)
                        m[y * W + x] = 1;
        }
    return m;
}

/* The undenoised band means are the reference: filtered across the edge,
 * a band moves towards the other side's value by a share of the contrast
 * (a plain 3x3 box: about a third on the first pixel row; XeGTAO's own leak,
 * unrestricted, moved the sphere's band by 7 % of it after one pass and 17 %
 * after three; denoise.frag's restricted one by 0.2 % and 0.9 %). */
#define SILHOUETTE_MAX_SHIFT 0.05 /* of the contrast across the edge */

static void test_denoise_keeps_edges(void **state)
{
    (void)state;
    view w;
    view_open(&w, k_silhouette);
    unsigned char *ball = band_mask(&w, 1), *wall = band_mask(&w, 2);
    int nb = 0, nw = 0;
    for (int i = 0; i < W * H; i++) {
        nb += ball[i];
        nw += wall[i];
    }
    assert_true(nb > 50 && nw > 50);
    /* Means over 16 frames: the band means of the noise, not of one
       pattern. */
    float *raw = run_16(&w.s, &w.v, "gtao");
    float *raw_mean = frame_mean(raw, FRAMES);
    double raw_ball = th_mean(raw_mean, ball, W * H);
    double raw_wall = th_mean(raw_mean, wall, W * H);
    double contrast = raw_ball - raw_wall;
    printf("silhouette bands (%d px ball, %d px wall, <= %d px from the "
           "edge): undenoised %.4f | %.4f\n",
           nb, nw, SILHOUETTE_BAND_PX, raw_ball, raw_wall);
    assert_true(contrast > 0.05);
    const char *specs[] = {"gtao:denoise=1", "gtao:denoise=3"};
    for (size_t k = 0; k < sizeof specs / sizeof specs[0]; k++) {
        float *dn = run_16(&w.s, &w.v, specs[k]);
        float *dn_mean = frame_mean(dn, FRAMES);
        double b = th_mean(dn_mean, ball, W * H);
        double o = th_mean(dn_mean, wall, W * H);
        printf("  %-16s %.4f | %.4f (shift %+.4f | %+.4f of contrast %.4f)\n",
               specs[k], b, o, (b - raw_ball) / contrast,
               (o - raw_wall) / contrast, contrast);
        assert_true(fabs(b - raw_ball) < SILHOUETTE_MAX_SHIFT * contrast);
        assert_true(fabs(o - raw_wall) < SILHOUETTE_MAX_SHIFT * contrast);
        free(dn_mean);
        free(dn);
    }
    free(raw_mean);
    free(raw);
    free(ball);
    free(wall);
    view_close(&w);
}

/* --- Only what is used is made ------------------------------------------ */

static cao_resources resources_of(const char *spec)
{
    pipe_method m;
    char err[256];
    if (!pipe_parse_method(spec, &m, err, sizeof err))
        fail_msg("%s", err);
    cao_context *ao = th_create_parsed(&m, spec, W, H);
    cao_resources r;
    assert_int_equal(cao_get_resources(ao, &r), CAO_OK);
    cao_destroy(ao);
    return r;
}

static void test_denoise_resources(void **state)
{
    (void)state;
    const size_t target = 2u * W * H; /* one R16F target */
    const size_t noise = 8u * 4 * 4;  /* 4x4 RGBA16F */
    /* Each with the depth MIP chain's pass, program and target. */
    const size_t chain = th_depth_mip_bytes(W, H);
    const struct {
        const char *spec;
        int passes, programs, targets;
    } k[] = {{"gtao", 2, 2, 0},
             {"gtao:noise=fixed", 2, 2, 0},
             {"gtao:denoise=0", 2, 2, 0},
             {"gtao:denoise=1", 3, 3, 1},
             {"gtao:denoise=2", 4, 4, 2},
             {"gtao:denoise=3,noise=fixed", 5, 4, 2},
             {"hbao:noise=fixed", 4, 4, 2}};
    for (size_t i = 0; i < sizeof k / sizeof k[0]; i++) {
        cao_resources r = resources_of(k[i].spec);
        printf("  %-28s %d passes, %d programs, %d targets, %zu bytes\n",
               k[i].spec, r.passes, r.programs, r.blur_targets,
               r.texture_bytes);
        assert_int_equal(r.passes, k[i].passes);
        assert_int_equal(r.programs, k[i].programs);
        assert_int_equal(r.blur_targets, k[i].targets);
        assert_int_equal(r.noise_textures, 1);
        assert_int_equal(r.texture_bytes,
                         (size_t)(1 + k[i].targets) * target + noise + chain);
        if (k[i].passes > 2 && strncmp(k[i].spec, "gtao", 4) == 0)
            assert_string_equal(r.pass_names[r.passes - 1], "denoise");
    }
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_frames_move_and_converge),
        cmocka_unit_test(test_curvature_ignores_frame),
        cmocka_unit_test(test_denoise_lowers_frame_noise),
        cmocka_unit_test(test_denoise_keeps_edges),
        cmocka_unit_test(test_denoise_resources),
    };
    th_test_filter_from_env();
    return cmocka_run_group_tests(tests, NULL, th_group_teardown);
}
