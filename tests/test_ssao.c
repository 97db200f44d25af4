/* test_ssao.c - the screen-space baselines (hbao, crytek, gtao) against
 * closed forms (docs/DESIGN.md section 2) on rasterised scenes, their halo
 * artefact measured, and their behaviour on hostile G-buffers.
 *
 *   - open plane: no false self-occlusion (hbao, gtao with and without
 *     its denoiser: mean AO >= 0.98;
 *     crytek's ~0.5 printed: it samples the whole sphere by design);
 *   - inside a sphere of radius rho, R = 0.8 rho: AO = 1 - (R/2rho)^2 = 0.84
 *     (gtao at 4x8 and 8x16 asserted within 0.03, hbao printed);
 *   - floor beside a wall: occlusion (arccos c - c sqrt(1 - c^2))/pi,
 *     c = min(1, s/R), along a line of pixels: table printed, mean error
 *     bounded loosely, and shrinking as gtao/hbao take more samples;
 *   - halo: a sphere far in front of a wall; the wall's true AO is 1; the
 *     darkening in a band around the silhouette printed per method;
 *   - synthetic G-buffers with NaN/Inf/zero/back-facing normals, depths at
 *     near/far and 1e6 jumps: output finite, in [0,1], background exactly 1;
 *   - resources: only what a method uses is made.
 * What it does not: compare with the ray-traced reference (the benchmark
 * does), or time anything. Runs in about a second on llvmpipe.
 * CURVAO_TEST_ONLY=pattern runs the matching tests only.
 */
#include "harness.h"

#include <cglm/cglm.h>
#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <cmocka.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

enum { W = 128, H = 128 };

/* --- A rendered scene and what we know about its pixels ---------------- */

typedef struct probe {
    scene s;
    pipe_view v;
    float *depth;  /* top row first */
    float *normal; /* view space, 3 per pixel */
    mat4 inv_view;
} probe;

static void probe_open(probe *p, const char *json)
{
    th_scene(json, &p->s);
    th_view(&p->s, W, H, &p->v);
    p->depth = th_read_depth(&p->v);
    p->normal = th_read_normals(&p->v);
    mat4 view;
    memcpy(view, p->v.view, sizeof view);
    glm_mat4_inv(view, p->inv_view);
}

static void probe_close(probe *p)
{
    free(p->depth);
    free(p->normal);
    pipe_view_destroy(&p->v);
    scene_free(&p->s);
}

static bool has_geometry(const probe *p, int i)
{
    return p->depth[i] > 0;
}

/* World position of the surface seen through pixel (x, y), top row first. */
static void world_pos(const probe *p, int x, int y, vec3 out)
{
    const float *P = p->v.proj;
    float d = p->depth[y * W + x];
    float ndc_x = (2.0f * (float)x + 1.0f) / W - 1.0f;
    float ndc_y = 1.0f - (2.0f * (float)y + 1.0f) / H;
    vec4 view = {(ndc_x + P[8]) * d / P[0], (ndc_y + P[9]) * d / P[5], -d, 1};
    vec4 w;
    glm_mat4_mulv((vec4 *)p->inv_view, view, w);
    glm_vec3_copy(w, out);
}

/* Projected length of R in pixels at pixel i's depth. */
static double radius_px(const probe *p, int i)
{
    return 0.5 * H * p->v.proj[5] * p->s.ao_radius / p->depth[i];
}

/* --- Open plane: no false self-occlusion ------------------------------- */

/* A 40 x 40 floor from (0, 1.5, 3), R = 0.5. */
static const char *k_plane =
    "{\"camera\": {\"eye\": [0, 1.5, 3], \"target\": [0, 0, 0], \"fov_y_deg\": "
    "50,"
    " \"near\": 0.05, \"far\": 100}, \"ao\": {\"radius\": 0.5},"
    " \"objects\": [{\"type\": \"plane\", \"size\": [40, 40]}]}";

/* Pixels where R covers at least this many pixels: the methods sample
 * there (the far floor, where R shrinks below 2 px, is trivially open). */
#define PLANE_MIN_RADIUS_PX 6.0

static void test_plane_has_no_self_occlusion(void **state)
{
    (void)state;
    probe p;
    probe_open(&p, k_plane);
    unsigned char *all = calloc(W * H, 1), *near = calloc(W * H, 1);
    assert_non_null(all);
    assert_non_null(near);
    int n_near = 0;
    for (int i = 0; i < W * H; i++) {
        all[i] = has_geometry(&p, i);
        near[i] = all[i] && radius_px(&p, i) >= PLANE_MIN_RADIUS_PX;
        n_near += near[i];
    }
    assert_true(n_near > W * H / 4);
    const char *specs[] = {"hbao",           "hbao:bias=0,blur=0",    "gtao",
                           "gtao:slices=4",  "gtao:slices=8,steps=8", "crytek",
                           "gtao:denoise=1", "gtao:denoise=3"};
    enum { N = sizeof specs / sizeof specs[0] };
    double m_near[N], m_all[N];
    printf("open plane (%d px with R >= %.0f px):\n", n_near,
           PLANE_MIN_RADIUS_PX);
    for (int k = 0; k < N; k++) {
        float *ao = th_run(&p.s, &p.v, specs[k]);
        m_all[k] = th_mean(ao, all, W * H);
        m_near[k] = th_mean(ao, near, W * H);
        printf("  %-22s mean AO %.4f (all geometry %.4f)\n", specs[k],
               m_near[k], m_all[k]);
        free(ao);
    }
    /* crytek reads ~0.5 facing the camera by design (lighter at grazing
     * angles, where the range check rejects samples under the plane); hbao
     * without its bias shows the false occlusion the bias exists for
     * (samples snapped to pixel centres leave the slice): both printed
     * only. gtao divides by the open-hemisphere value of its own slices
     * (gtao.frag), so an open plane reads 1 whatever the slice count. */
    for (int k = 0; k < N; k++) {
        if (strncmp(specs[k], "crytek", 6) == 0 || strstr(specs[k], "bias=0"))
            continue;
        assert_true(m_near[k] >= 0.98);
        assert_true(m_all[k] >= 0.98);
    }
    free(all);
    free(near);
    probe_close(&p);
}

/* --- Inside a sphere: the ball closed form ----------------------------- */

/* rho = 2, R = 1.6 = 0.8 rho; the camera near the wall looks across the
 * centre at the far side, which then faces it. R projects to about 28 px
 * there: only pixels whose whole projected disc of R lies inside the image
 * are measured (a screen-space method sees nothing beyond the border). */
static const char *k_inside =
    "{\"camera\": {\"eye\": [0, 0, 1.95], \"target\": [0, 0, -2], "
    "\"fov_y_deg\": 90,"
    " \"near\": 0.05, \"far\": 100}, \"ao\": {\"radius\": 1.6},"
    " \"objects\": [{\"type\": \"sphere\", \"radius\": 2, \"inside\": true,"
    " \"segments\": 512}]}";

/* The sphere curves towards the camera, so R's disc on the surface projects
 * wider than R at the pixel's depth: keep a margin. */
#define INSIDE_DISC_MARGIN 1.5

static void test_inside_sphere(void **state)
{
    (void)state;
    probe p;
    probe_open(&p, k_inside);
    const double rho = 2.0, R = p.s.ao_radius;
    const double truth = 1.0 - (R / (2 * rho)) * (R / (2 * rho));
    const char *specs[] = {
        "gtao", "gtao:slices=4,steps=8", "gtao:slices=8,steps=16",
        "hbao", "hbao:bias=0,blur=0",    "crytek"};
    enum { N = sizeof specs / sizeof specs[0] };
    double m[N];
    unsigned char *inner = calloc(W * H, 1);
    assert_non_null(inner);
    int n_inner = 0;
    for (int y = 0; y < H; y++)
        for (int x = 0; x < W; x++) {
            int i = y * W + x;
            double r = INSIDE_DISC_MARGIN * radius_px(&p, i);
            inner[i] = has_geometry(&p, i) && x + 0.5 > r && W - x - 0.5 > r &&
                       y + 0.5 > r && H - y - 0.5 > r;
            n_inner += inner[i];
        }
    assert_true(n_inner > 400);
    printf("inside a sphere, R = 0.8 rho: truth AO %.4f (%d px)\n", truth,
           n_inner);
    for (int k = 0; k < N; k++) {
        float *ao = th_run(&p.s, &p.v, specs[k]);
        m[k] = th_mean(ao, inner, W * H);
        printf("  %-22s mean AO %.4f (error %+.4f)\n", specs[k], m[k],
               m[k] - truth);
        free(ao);
    }
    /* GTAO converges towards the truth as it takes more samples (its search
     * reaches every point within R: gtao.frag projects R at the nearest
     * depth such a point can have). Its default 2 slices x 3 steps place
     * the farthest sample short of R on average and stay ~0.06 high. */
    assert_true(m[0] - truth > m[1] - truth);
    assert_true(m[1] - truth > m[2] - truth);
    assert_true(fabs(m[1] - truth) < 0.03);
    assert_true(fabs(m[2] - truth) < 0.03);
    free(inner);
    probe_close(&p);
}

/* --- Floor beside a wall ------------------------------------------------ */

/* Wall: front face z = 0, x in [-2, 2], y in [0, 2] (R = 0.5: 4R high, 8R
 * wide); floor y = 0. The centre column sees the floor from the wall's foot
 * towards the camera. */
static const char *k_wall =
    "{\"camera\": {\"eye\": [0, 1.2, 2.2], \"target\": [0, 0, 0.4], "
    "\"fov_y_deg\": 40,"
    " \"near\": 0.05, \"far\": 100}, \"ao\": {\"radius\": 0.5},"
    " \"objects\": [{\"type\": \"plane\", \"size\": [20, 20]},"
    " {\"type\": \"box\", \"size\": [4, 2, 0.4], \"transform\": "
    "{\"translate\": [0, 1, -0.2]}}]}";

#define WALL_BAND_COLUMNS 16 /* columns around the centre: |x| << 2 - R */
#define WALL_BINS 8          /* s in [0, 1.6 R) */

static double wall_occlusion(double s, double R)
{
    double c = fmin(1.0, s / R);
    return (acos(c) - c * sqrt(1.0 - c * c)) / M_PI;
}

typedef struct wall_stats {
    double mae; /* per-pixel mean |AO - truth| over the band */
    double bin_mean[WALL_BINS];
    int bin_count[WALL_BINS];
} wall_stats;

static wall_stats wall_measure(const probe *p, const float *ao)
{
    wall_stats st = {0};
    const double R = p->s.ao_radius, bin_w = 1.6 * R / WALL_BINS;
    double err = 0;
    int n = 0;
    for (int y = 0; y < H; y++)
        for (int x = W / 2 - WALL_BAND_COLUMNS / 2;
             x < W / 2 + WALL_BAND_COLUMNS / 2; x++) {
            int i = y * W + x;
            if (!has_geometry(p, i))
                continue;
            vec3 w;
            world_pos(p, x, y, w);
            double s = w[2];
            if (fabs(w[1]) > 1e-3 || !(s > 1e-3) || s >= 1.6 * R)
                continue; /* not floor in front of the wall */
            double truth = 1.0 - wall_occlusion(s, R);
            err += fabs(ao[i] - truth);
            n++;
            int b = (int)(s / bin_w);
            st.bin_mean[b] += ao[i];
            st.bin_count[b]++;
        }
    assert_true(n > 100);
    for (int b = 0; b < WALL_BINS; b++)
        if (st.bin_count[b])
            st.bin_mean[b] /= st.bin_count[b];
    st.mae = err / n;
    return st;
}

/* Loose: the baselines measure other things than cosine-weighted
 * visibility (HBAO: attenuated solid angle about the view axis with a 30
 * degree bias), so only gross failure is caught here. */
#define WALL_MAX_MAE 0.2

static void test_wall_profile(void **state)
{
    (void)state;
    probe p;
    probe_open(&p, k_wall);
    const double R = p.s.ao_radius, bin_w = 1.6 * R / WALL_BINS;
    const char *specs[] = {
        "gtao:slices=1,steps=2",      "gtao",  "gtao:slices=8,steps=16",
        "hbao:dirs=4,steps=2,blur=0", "hbao",  "hbao:dirs=32,steps=16,blur=0",
        "hbao:bias=0,blur=0",         "crytek"};
    enum { N = sizeof specs / sizeof specs[0] };
    wall_stats st[N];
    for (int k = 0; k < N; k++) {
        float *ao = th_run(&p.s, &p.v, specs[k]);
        st[k] = wall_measure(&p, ao);
        free(ao);
    }
    printf("floor beside a wall, R = %.2f: mean AO per bin of s; columns:\n",
           R);
    for (int k = 0; k < N; k++)
        printf("  m%d = %s\n", k, specs[k]);
    printf("  s/R   truth");
    for (int k = 0; k < N; k++)
        printf("       m%d", k);
    printf("\n");
    for (int b = 0; b < WALL_BINS; b++) {
        double s = (b + 0.5) * bin_w;
        printf("  %.2f  %.3f", s / R, 1.0 - wall_occlusion(s, R));
        for (int k = 0; k < N; k++)
            printf(" %8.3f", st[k].bin_count[b] ? st[k].bin_mean[b] : NAN);
        printf("\n");
    }
    printf("  |err|     ");
    for (int k = 0; k < N; k++)
        printf(" %7.4f", st[k].mae);
    printf("   (per-pixel mean |AO - truth|)\n");
    for (int k = 0; k < N; k++)
        if (strncmp(specs[k], "crytek", 6) != 0)
            assert_true(st[k].mae < WALL_MAX_MAE);
    /* More samples, less error: gtao 0 < 1 < 2, hbao 3 > 5. */
    assert_true(st[1].mae < st[0].mae);
    assert_true(st[2].mae < st[1].mae);
    assert_true(st[5].mae < st[3].mae);
    probe_close(&p);
}

/* --- Halo: a foreground sphere darkens the distant wall ---------------- */

/* Wall z = -6 facing the camera, sphere (radius 0.6) at z = -2.5: the gap,
 * 2.9, is far more than R = 0.4, so the wall's true AO is 1 everywhere. */
static const char *k_halo =
    "{\"camera\": {\"eye\": [0, 0, 0], \"target\": [0, 0, -1], \"fov_y_deg\": "
    "40,"
    " \"near\": 0.05, \"far\": 100}, \"ao\": {\"radius\": 0.4},"
    " \"objects\": [{\"type\": \"box\", \"size\": [20, 20, 0.5],"
    " \"transform\": {\"translate\": [0, 0, -6.25]}},"
    " {\"type\": \"sphere\", \"radius\": 0.6, \"segments\": 128,"
    " \"transform\": {\"translate\": [0, 0, -2.5]}}]}";

#define HALO_BAND_PX 4       /* wall pixels this close to a sphere pixel */
#define HALO_WALL_DEPTH 5.0f /* deeper than this: wall */

static bool is_sphere(const probe *p, int x, int y)
{
    if (x < 0 || y < 0 || x >= W || y >= H)
        return false;
    float d = p->depth[y * W + x];
    return d > 0 && d < HALO_WALL_DEPTH;
}

/* Chebyshev distance in pixels from (x, y) to the nearest sphere pixel,
 * searched out to `reach`; reach + 1 when there is none. */
static int sphere_distance(const probe *p, int x, int y, int reach)
{
    int best = reach + 1;
    for (int dy = -reach; dy <= reach; dy++)
        for (int dx = -reach; dx <= reach; dx++) {
            int r = abs(dx) > abs(dy) ? abs(dx) : abs(dy);
            if (r < best && is_sphere(p, x + dx, y + dy))
                best = r;
        }
    return best;
}

/* band: wall pixels within HALO_BAND_PX of the silhouette; open_wall: wall
 * pixels more than 3 HALO_BAND_PX away (the method's plain-wall value). */
static void halo_masks(const probe *p, unsigned char *band,
                       unsigned char *open_wall)
{
    const int reach = 3 * HALO_BAND_PX;
    for (int y = 0; y < H; y++)
        for (int x = 0; x < W; x++) {
            int i = y * W + x;
            bool wall = p->depth[i] > HALO_WALL_DEPTH;
            int r = wall ? sphere_distance(p, x, y, reach) : 0;
            band[i] = wall && r <= HALO_BAND_PX;
            open_wall[i] = wall && r > reach;
        }
}

static void test_halo_band(void **state)
{
    (void)state;
    probe p;
    probe_open(&p, k_halo);
    unsigned char *band = calloc(W * H, 1), *open_wall = calloc(W * H, 1);
    assert_non_null(band);
    assert_non_null(open_wall);
    halo_masks(&p, band, open_wall);
    int n_band = 0, n_open = 0;
    for (int i = 0; i < W * H; i++) {
        n_band += band[i];
        n_open += open_wall[i];
    }
    assert_true(n_band > 50);
    assert_true(n_open > 1000);
    const char *specs[] = {"hbao",   "hbao:blur=0",
                           "crytek", "crytek:blur=0",
                           "gtao",   "gtao:slices=8,steps=16"};
    printf("halo (true wall AO = 1): mean darkening 1 - AO, %d band px "
           "(<= %d px from the silhouette), %d open-wall px\n",
           n_band, HALO_BAND_PX, n_open);
    for (size_t k = 0; k < sizeof specs / sizeof specs[0]; k++) {
        float *a = th_run(&p.s, &p.v, specs[k]);
        float *b = th_run(&p.s, &p.v, specs[k]);
        double dark = 1.0 - th_mean(a, band, W * H);
        double dark_open = 1.0 - th_mean(a, open_wall, W * H);
        printf("  %-22s band %.4f   open wall %.4f   band - open %+.4f\n",
               specs[k], dark, dark_open, dark - dark_open);
        assert_memory_equal(a, b, sizeof(float) * W * H); /* deterministic */
        assert_true(isfinite(dark) && dark >= 0 && dark <= 1);
        assert_true(isfinite(dark_open) && dark_open >= 0 && dark_open <= 1);
        free(a);
        free(b);
    }
    free(band);
    free(open_wall);
    probe_close(&p);
}

/* --- Hostile G-buffers -------------------------------------------------- */

enum { XW = 64, XH = 64 };

/* Per 8x8 block (GL order), one kind of trouble. Returns whether the pixel
 * is background (AO must be exactly 1). */
static bool hostile_pixel(int x, int y, float *depth, float n[4])
{
    const float inf = INFINITY, nan = NAN;
    int kind = (y / 8) * 8 + x / 8, checker = (x + y) & 1;
    n[0] = 0;
    n[1] = 0;
    n[2] = 1;
    n[3] = 0;
    *depth = 2.0f + 0.01f * (float)x;
    switch (kind % 16) {
    case 0: *depth = nan; return true;
    case 1: *depth = inf; return true;
    case 2: *depth = -1.0f; return true;
    case 3: *depth = 0.0f; return true;
    case 4: n[0] = n[1] = n[2] = nan; return false;
    case 5: n[0] = n[1] = n[2] = 0; return false;
    case 6: n[2] = -1; return false; /* back-facing */
    case 7:
        n[0] = 1;
        n[2] = 0;
        return false; /* edge-on */
    case 8: n[0] = inf; return false;
    case 9: *depth = 1e-4f; return false; /* at the near plane */
    case 10: *depth = 1e6f; return false; /* far */
    case 11: *depth = checker ? 1.0f : 1e6f; return false; /* 1e6 jumps */
    case 12:
        *depth = checker ? 1e-4f : 1e6f;
        n[2] = checker ? -1.0f : 1.0f;
        return false;
    case 13:
        if (checker) {
            *depth = 0;
            return true;
        }
        return false;
    case 14:
        n[0] = 1e30f;
        n[1] = -1e30f;
        return false;
    default: *depth = 1e-30f; return false; /* denormal-ish, > 0 */
    }
}

static void test_hostile_gbuffers(void **state)
{
    (void)state;
    float *depth = malloc(sizeof(float) * XW * XH);
    float *normal = malloc(sizeof(float) * 4 * XW * XH);
    bool *bg = malloc(sizeof(bool) * XW * XH);
    assert_non_null(depth);
    assert_non_null(normal);
    assert_non_null(bg);
    for (int y = 0; y < XH; y++)
        for (int x = 0; x < XW; x++)
            bg[y * XW + x] = hostile_pixel(x, y, &depth[y * XW + x],
                                           &normal[4 * (y * XW + x)]);
    mat4 proj;
    glm_perspective(glm_rad(60.0f), 1.0f, 1e-4f, 1e7f, proj);
    const char *specs[] = {"hbao",
                           "hbao:bias=0,blur=0",
                           "hbao:dirs=3,steps=1",
                           "crytek",
                           "crytek:samples=1,blur=1",
                           "gtao",
                           "gtao:slices=1,steps=1",
                           "gtao:slices=7,steps=9"};
    for (size_t k = 0; k < sizeof specs / sizeof specs[0]; k++) {
        float *ao =
            th_run_arrays(depth, normal, XW, XH, (float *)proj, 0.5f, specs[k]);
        int bad = 0, bg_wrong = 0;
        for (int i = 0; i < XW * XH; i++) {
            bad += !(isfinite(ao[i]) && ao[i] >= 0 && ao[i] <= 1);
            bg_wrong += bg[i] && ao[i] != 1.0f;
        }
        printf("hostile G-buffer, %-22s %d bad, %d background != 1\n", specs[k],
               bad, bg_wrong);
        assert_int_equal(bad, 0);
        assert_int_equal(bg_wrong, 0);
        free(ao);
    }
    free(depth);
    free(normal);
    free(bg);
}

/* --- Only what is used is made ------------------------------------------ */

static cao_resources resources_of(cao_method m, int blur_radius)
{
    cao_desc d = {0};
    d.method = m;
    d.width = W;
    d.height = H;
    d.blur_radius = blur_radius;
    d.get_proc_address = ctx_loader(th_context());
    cao_context *ao = NULL;
    if (cao_create(&d, &ao) != CAO_OK)
        fail_msg("%s: %s", cao_method_name(m), cao_last_error(ao));
    cao_resources r;
    assert_int_equal(cao_get_resources(ao, &r), CAO_OK);
    cao_destroy(ao);
    return r;
}

static void test_resources(void **state)
{
    (void)state;
    const size_t target = 2u * W * H; /* one R16F target */
    const size_t noise = 8u * 4 * 4;  /* 4x4 RGBA16F */
    /* hbao and gtao: the depth MIP chain's pass, program and target too
       (tests/test_depth_mip.c); crytek reads no chain. */
    const size_t chain = th_depth_mip_bytes(W, H);
    cao_resources r = resources_of(CAO_METHOD_HBAO, 0);
    assert_int_equal(r.passes, 4);
    assert_int_equal(r.programs, 4);
    assert_int_equal(r.noise_textures, 1);
    assert_int_equal(r.blur_targets, 2);
    assert_int_equal(r.texture_bytes, 3 * target + noise + chain);
    r = resources_of(CAO_METHOD_HBAO, -1);
    assert_int_equal(r.passes, 2);
    assert_int_equal(r.programs, 2);
    assert_int_equal(r.blur_targets, 0);
    assert_int_equal(r.texture_bytes, target + noise + chain);
    r = resources_of(CAO_METHOD_CRYTEK, 2);
    assert_int_equal(r.passes, 3);
    assert_int_equal(r.blur_targets, 2);
    assert_int_equal(r.texture_bytes, 3 * target + noise);
    /* GTAO ignores the blur (see src/cao_ssao.c). */
    r = resources_of(CAO_METHOD_GTAO, 4);
    assert_int_equal(r.passes, 2);
    assert_int_equal(r.programs, 2);
    assert_int_equal(r.noise_textures, 1);
    assert_int_equal(r.blur_targets, 0);
    assert_int_equal(r.texture_bytes, target + noise + chain);
}

static void test_bad_knobs_are_refused(void **state)
{
    (void)state;
    cao_desc d = {0};
    d.method = CAO_METHOD_HBAO;
    d.width = W;
    d.height = H;
    d.directions = 65;
    d.get_proc_address = ctx_loader(th_context());
    cao_context *ao = NULL;
    assert_int_equal(cao_create(&d, &ao), CAO_ERROR_INVALID_ARGUMENT);
    assert_non_null(strstr(cao_last_error(ao), "directions"));
    cao_destroy(ao);
    d.directions = 0;
    d.bias_deg = 90;
    assert_int_equal(cao_create(&d, &ao), CAO_ERROR_INVALID_ARGUMENT);
    assert_non_null(strstr(cao_last_error(ao), "bias_deg"));
    cao_destroy(ao);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_plane_has_no_self_occlusion),
        cmocka_unit_test(test_inside_sphere),
        cmocka_unit_test(test_wall_profile),
        cmocka_unit_test(test_halo_band),
        cmocka_unit_test(test_hostile_gbuffers),
        cmocka_unit_test(test_resources),
        cmocka_unit_test(test_bad_knobs_are_refused),
    };
    th_test_filter_from_env(); /* e.g. CURVAO_TEST_ONLY="test_wall*" */
    return cmocka_run_group_tests(tests, NULL, th_group_teardown);
}
