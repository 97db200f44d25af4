/* bench_temporal.c - see bench_temporal.h. The definitions are README's
 * ("Camera paths and temporal stability") and docs/DESIGN.md section 12; an
 * independent script can recompute every number from the EXRs the path suite
 * writes. */
#include "bench_temporal.h"
#include "bench.h"

#include <cglm/cglm.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

/* Pixel (x, y), top row first, to NDC: the convention of scene.h. */
static void pixel_ndc(int x, int y, int w, int h, float *nx, float *ny)
{
    *nx = (2.0f * (float)x + 1.0f) / (float)w - 1.0f;
    *ny = 1.0f - (2.0f * (float)y + 1.0f) / (float)h;
}

/* The view-space point at linear depth d on pixel NDC (nx, ny): the
 * projection's x, y and w rows solved for x and y at z = -d, so perspective
 * and orthographic (and off-centre) projections are handled alike. */
static void unproject(const float p[16], float nx, float ny, float d, vec4 out)
{
    float z = -d;
    float wc = p[3] * 0 + p[11] * z + p[15]; /* clip w; p[3], p[7] are 0 */
    out[0] = (nx * wc - p[8] * z - p[12]) / p[0];
    out[1] = (ny * wc - p[9] * z - p[13]) / p[5];
    out[2] = z;
    out[3] = 1.0f;
}

/* The point's continuous pixel position (top row first, pixel centres at
 * integers) and its linear depth in the camera (view, proj); false behind
 * it. */
static bool project(mat4 view, mat4 proj, vec4 world, int w, int h, float *px,
                    float *py, float *depth)
{
    vec4 v, clip;
    glm_mat4_mulv(view, world, v);
    glm_mat4_mulv(proj, v, clip);
    if (!(clip[3] > 0.0f) || !(-v[2] > 0.0f))
        return false;
    float nx = clip[0] / clip[3], ny = clip[1] / clip[3];
    *px = (nx + 1.0f) * 0.5f * (float)w - 0.5f;
    *py = (1.0f - ny) * 0.5f * (float)h - 0.5f;
    *depth = -v[2];
    return isfinite(*px) && isfinite(*py);
}

static bool tap_matches(float tap_depth, float expected)
{
    return tap_depth > 0.0f && fabsf(tap_depth - expected) <=
                                   (float)BENCH_REPROJ_DEPTH_TOL * expected;
}

/* Bilinear sample of prev at (px, py) with the disocclusion test; false
 * when a tap is outside, background or another surface. */
static bool sample_prev(const float *val, const float *var, const float *depth,
                        int w, int h, float px, float py, float expected,
                        float *out, float *out_var)
{
    float fx = floorf(px), fy = floorf(py);
    if (fx < 0.0f || fy < 0.0f || fx + 1.0f > (float)(w - 1) ||
        fy + 1.0f > (float)(h - 1))
        return false;
    int x0 = (int)fx, y0 = (int)fy;
    float tx = px - fx, ty = py - fy;
    float wt[4] = {(1 - tx) * (1 - ty), tx * (1 - ty), (1 - tx) * ty, tx * ty};
    size_t idx[4] = {(size_t)y0 * (size_t)w + (size_t)x0, 0, 0, 0};
    idx[1] = idx[0] + 1;
    idx[2] = idx[0] + (size_t)w;
    idx[3] = idx[2] + 1;
    float s = 0, sv = 0;
    for (int k = 0; k < 4; k++) {
        if (!tap_matches(depth[idx[k]], expected))
            return false;
        s += wt[k] * val[idx[k]];
        if (var)
            sv += wt[k] * wt[k] * var[idx[k]];
    }
    *out = s;
    *out_var = sv;
    return true;
}

size_t bench_reproject(const float *prev_val, const float *prev_var,
                       const float *prev_depth, const bench_cam *prev,
                       const float *cur_depth, const bench_cam *cur, int w,
                       int h, float *out, float *out_var, unsigned char *valid)
{
    /* cglm wants its matrices aligned: bench_cam's arrays need not be. */
    mat4 inv_view, prev_view, prev_proj;
    memcpy(prev_view, prev->view, sizeof prev_view);
    memcpy(prev_proj, prev->proj, sizeof prev_proj);
    memcpy(inv_view, cur->view, sizeof inv_view);
    glm_mat4_inv(inv_view, inv_view);
    size_t count = 0;
    for (int y = 0; y < h; y++)
        for (int x = 0; x < w; x++) {
            size_t i = (size_t)y * (size_t)w + (size_t)x;
            valid[i] = 0;
            out[i] = 0;
            if (out_var)
                out_var[i] = 0;
            if (!(cur_depth[i] > 0.0f))
                continue;
            float nx, ny, px, py, d;
            vec4 v, world;
            pixel_ndc(x, y, w, h, &nx, &ny);
            unproject(cur->proj, nx, ny, cur_depth[i], v);
            glm_mat4_mulv(inv_view, v, world);
            if (!project(prev_view, prev_proj, world, w, h, &px, &py, &d))
                continue;
            float s, sv;
            if (!sample_prev(prev_val, prev_var, prev_depth, w, h, px, py, d,
                             &s, &sv))
                continue;
            out[i] = s;
            if (out_var)
                out_var[i] = sv;
            valid[i] = 1;
            count++;
        }
    return count;
}

bool bench_flicker_add(bench_flicker_acc *acc, const float *prev_val,
                       const float *prev_var, const float *prev_depth,
                       const bench_cam *prev, const float *cur_val,
                       const float *cur_var, const float *cur_depth,
                       const bench_cam *cur, int w, int h)
{
    size_t n = (size_t)w * (size_t)h;
    float *re = malloc(n * sizeof *re);
    float *re_var = prev_var ? malloc(n * sizeof *re_var) : NULL;
    unsigned char *valid = malloc(n);
    bool ok = re && valid && (!prev_var || re_var);
    if (ok) {
        bench_reproject(prev_val, prev_var, prev_depth, prev, cur_depth, cur, w,
                        h, re, re_var, valid);
        for (size_t i = 0; i < n; i++) {
            if (!valid[i])
                continue;
            double d = (double)cur_val[i] - (double)re[i];
            acc->sq += d * d;
            acc->noise += (cur_var ? (double)cur_var[i] : 0.0) +
                          (re_var ? (double)re_var[i] : 0.0);
            acc->pixels++;
        }
    }
    free(re);
    free(re_var);
    free(valid);
    return ok;
}

double bench_flicker_rms(const bench_flicker_acc *acc, bool noise_corrected)
{
    if (acc->pixels == 0)
        return -1.0;
    double ms = acc->sq / (double)acc->pixels;
    if (noise_corrected)
        ms -= acc->noise / (double)acc->pixels;
    return sqrt(ms > 0 ? ms : 0);
}

bool bench_still_noise(const float *const *frames, int count, size_t n,
                       const unsigned char *mask, double *mean, double *p95)
{
    *mean = *p95 = NAN;
    if (count < 2)
        return false;
    double *sd = malloc((n ? n : 1) * sizeof *sd);
    if (!sd)
        return false;
    size_t m = 0;
    double sum = 0;
    for (size_t i = 0; i < n; i++) {
        if (mask && !mask[i])
            continue;
        /* Deviations from the first frame, mean removed: identical frames
           give exactly 0 (a plain sum of squares need not). */
        double md = 0, ss = 0;
        for (int f = 1; f < count; f++)
            md += (double)frames[f][i] - (double)frames[0][i];
        md /= count;
        for (int f = 0; f < count; f++) {
            double d = (double)frames[f][i] - (double)frames[0][i] - md;
            ss += d * d;
        }
        sd[m] = sqrt(ss / count);
        sum += sd[m++];
    }
    if (m > 0) {
        *mean = sum / (double)m;
        *p95 = bench_quantile(sd, m, 0.95);
    }
    free(sd);
    return true;
}
