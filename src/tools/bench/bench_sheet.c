/* bench_sheet.c - the comparison sheet of one scene: a row of panels (the
 * caller's order, e.g. Lambert only | reference | curvature models | hbao |
 * crytek | gtao), under each method panel its signed error against the
 * reference on a diverging colour map with the edge band outlined, titles
 * and a colour-bar legend; and full-resolution signed-error PNGs.
 *
 * The sheet's pixels are composed here (panels box-filtered down to
 * SHEET_PANEL_W wide, so a sheet stays a few hundred KB) and written raw;
 * gnuplot only lays text over them, drawing the raster one image pixel per
 * screen pixel. It measures nothing and computes no metric.
 *
 * Colour map: blue = negative = the method is too dark (over-occludes),
 * white = 0, red = too bright; linear in sRGB between ColorBrewer RdBu's end
 * colours, clamped at +-BENCH_SHEET_ERROR_RANGE. AO and RGB panels are shown
 * as data (no transfer curve), like img_write's PNGs. */
#include "bench_sheet.h"
#include "util.h"

#include "bench_plot.h"
#include "pipeline.h"
#include "img.h"

#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* Panel width: eight panels make a sheet ~2.7k px wide, a few hundred KB.
 * A sheet over SHEET_MAX_BYTES (noisy panels compress badly) is drawn again
 * with narrower panels, down to SHEET_PANEL_W_MIN. */
#define SHEET_PANEL_W 320
#define SHEET_PANEL_W_MIN 160
#define SHEET_MAX_BYTES (400L * 1024L)
#define SHEET_GAP 12
#define SHEET_HEADER_H 40 /* sheet title */
#define SHEET_TITLE_H 22  /* panel titles */
#define SHEET_LEGEND_H 56
#define SHEET_BAR_W 256
#define SHEET_BAR_H 14
#define SHEET_PATH_MAX 1400
/* The band is outlined over the error; half-blended so the error under a
 * band squeezed to 1-2 px by the down-scaling stays visible. */
#define SHEET_OUTLINE_BLEND 0.6f

static const float NEG_END[3] = {33.0f / 255.0f, 102.0f / 255.0f,
                                 172.0f / 255.0f};
static const float POS_END[3] = {178.0f / 255.0f, 24.0f / 255.0f,
                                 43.0f / 255.0f};
static const float NO_DATA[3] = {0.78f, 0.78f, 0.78f};
static const float OUTLINE[3] = {0.0f, 0.75f, 0.0f};
static const float FRAME[3] = {0.6f, 0.6f,
                               0.6f}; /* AO's white meets the page */

static void error_colour(float e, float rgb[3])
{
    if (!isfinite(e)) {
        memcpy(rgb, NO_DATA, sizeof NO_DATA);
        return;
    }
    float t = fabsf(e) / BENCH_SHEET_ERROR_RANGE;
    t = t > 1.0f ? 1.0f : t;
    const float *end = e < 0.0f ? NEG_END : POS_END;
    for (int c = 0; c < 3; c++)
        rgb[c] = 1.0f + t * (end[c] - 1.0f);
}

static void blend(float rgb[3], const float over[3], float a)
{
    for (int c = 0; c < 3; c++)
        rgb[c] += a * (over[c] - rgb[c]);
}

/* A band pixel with a 4-neighbour outside the band; the image border does
 * not end the band. */
static bool band_boundary(const unsigned char *band, int w, int h, int x, int y)
{
    if (!band[(size_t)y * (size_t)w + (size_t)x])
        return false;
    const int dx[4] = {-1, 1, 0, 0}, dy[4] = {0, 0, -1, 1};
    for (int k = 0; k < 4; k++) {
        int nx = x + dx[k], ny = y + dy[k];
        if (nx >= 0 && ny >= 0 && nx < w && ny < h &&
            !band[(size_t)ny * (size_t)w + (size_t)nx])
            return true;
    }
    return false;
}

bool bench_write_error_png(const char *path, const float *signed_error,
                           const unsigned char *edge_band, int w, int h,
                           char *err, size_t n)
{
    if (w <= 0 || h <= 0) {
        util_set_error(err, n, "%s: empty image", path);
        return false;
    }
    size_t count = (size_t)w * (size_t)h;
    float *rgb = malloc(count * 3 * sizeof *rgb);
    if (!rgb) {
        util_set_error(err, n, "%s: out of memory", path);
        return false;
    }
    for (int y = 0; y < h; y++)
        for (int x = 0; x < w; x++) {
            size_t i = (size_t)y * (size_t)w + (size_t)x;
            error_colour(signed_error[i], rgb + 3 * i);
            if (edge_band && band_boundary(edge_band, w, h, x, y))
                memcpy(rgb + 3 * i, OUTLINE, sizeof OUTLINE);
        }
    bool ok = img_write(path, w, h, 3, rgb, err, n);
    free(rgb);
    return ok;
}

/* --- composing the sheet -------------------------------------------- */

typedef struct canvas {
    int w, h;
    unsigned char *px; /* RGB, top row first */
} canvas;

typedef struct layout {
    int pw, ph;         /* panel size */
    int row1_y, row2_y; /* top of the images */
    bool has_errors;
} layout;

static unsigned char to_byte(float v)
{
    v = v < 0.0f ? 0.0f : (v > 1.0f ? 1.0f : v);
    return (unsigned char)lrintf(v * 255.0f);
}

static void put(canvas *c, int x, int y, const float rgb[3])
{
    unsigned char *p = c->px + 3 * ((size_t)y * (size_t)c->w + (size_t)x);
    for (int k = 0; k < 3; k++)
        p[k] = to_byte(rgb[k]);
}

/* Source rows/columns [lo, hi) that panel pixel i covers. */
static void footprint(int i, int src, int dst, int *lo, int *hi)
{
    *lo = (int)((long)i * src / dst);
    *hi = (int)((long)(i + 1) * src / dst);
    if (*hi <= *lo)
        *hi = *lo + 1;
}

/* Mean of the finite values of channel ch over the footprint; NaN if none. */
static float box_mean(const float *img, int channels, int ch, int w, int x0,
                      int x1, int y0, int y1)
{
    double sum = 0.0;
    int count = 0;
    for (int y = y0; y < y1; y++)
        for (int x = x0; x < x1; x++) {
            float v =
                img[((size_t)y * (size_t)w + (size_t)x) * (size_t)channels +
                    (size_t)ch];
            if (isfinite(v)) {
                sum += v;
                count++;
            }
        }
    return count ? (float)(sum / count) : NAN;
}

/* A panel pixel is in the band when at least half its footprint is. */
static unsigned char *shrink_band(const unsigned char *band, int w, int h,
                                  int pw, int ph)
{
    unsigned char *small = malloc((size_t)pw * (size_t)ph);
    if (!small)
        return NULL;
    for (int py = 0; py < ph; py++)
        for (int px = 0; px < pw; px++) {
            int x0, x1, y0, y1, in = 0;
            footprint(px, w, pw, &x0, &x1);
            footprint(py, h, ph, &y0, &y1);
            for (int y = y0; y < y1; y++)
                for (int x = x0; x < x1; x++)
                    in += band[(size_t)y * (size_t)w + (size_t)x] != 0;
            small[(size_t)py * (size_t)pw + (size_t)px] =
                (unsigned char)(2 * in >= (x1 - x0) * (y1 - y0));
        }
    return small;
}

static void draw_image_panel(canvas *c, const layout *l, int x0,
                             const bench_panel *p, int w, int h)
{
    for (int py = 0; py < l->ph; py++)
        for (int px = 0; px < l->pw; px++) {
            int sx0, sx1, sy0, sy1;
            footprint(px, w, l->pw, &sx0, &sx1);
            footprint(py, h, l->ph, &sy0, &sy1);
            float rgb[3];
            for (int k = 0; k < 3; k++)
                rgb[k] = p->ao ? box_mean(p->ao, 1, 0, w, sx0, sx1, sy0, sy1)
                               : box_mean(p->rgb, 3, k, w, sx0, sx1, sy0, sy1);
            if (!isfinite(rgb[0]) || !isfinite(rgb[1]) || !isfinite(rgb[2]))
                memcpy(rgb, NO_DATA, sizeof NO_DATA);
            put(c, x0 + px, l->row1_y + py, rgb);
        }
}

static void draw_error_panel(canvas *c, const layout *l, int x0,
                             const float *error, const unsigned char *band,
                             int w, int h)
{
    for (int py = 0; py < l->ph; py++)
        for (int px = 0; px < l->pw; px++) {
            int sx0, sx1, sy0, sy1;
            footprint(px, w, l->pw, &sx0, &sx1);
            footprint(py, h, l->ph, &sy0, &sy1);
            float rgb[3];
            error_colour(box_mean(error, 1, 0, w, sx0, sx1, sy0, sy1), rgb);
            if (band && band_boundary(band, l->pw, l->ph, px, py))
                blend(rgb, OUTLINE, SHEET_OUTLINE_BLEND);
            put(c, x0 + px, l->row2_y + py, rgb);
        }
}

/* A 1 px frame just outside the panel at (x0, y0). */
static void draw_frame(canvas *c, int x0, int y0, int pw, int ph)
{
    for (int x = x0 - 1; x <= x0 + pw; x++) {
        put(c, x, y0 - 1, FRAME);
        put(c, x, y0 + ph, FRAME);
    }
    for (int y = y0; y < y0 + ph; y++) {
        put(c, x0 - 1, y, FRAME);
        put(c, x0 + pw, y, FRAME);
    }
}

static void draw_colour_bar(canvas *c, int x0, int y0)
{
    for (int x = 0; x < SHEET_BAR_W; x++) {
        float rgb[3];
        float e = BENCH_SHEET_ERROR_RANGE *
                  (2.0f * ((float)x + 0.5f) / SHEET_BAR_W - 1.0f);
        error_colour(e, rgb);
        for (int y = 0; y < SHEET_BAR_H; y++)
            put(c, x0 + x, y0 + y, rgb);
    }
}

static int panel_x(const layout *l, int i)
{
    return SHEET_GAP + i * (l->pw + SHEET_GAP);
}

static layout plan(int width, int height, const bench_panel *panels, int n,
                   int panel_w, int *canvas_w, int *canvas_h)
{
    layout l;
    l.pw = width < panel_w ? width : panel_w;
    l.ph = (int)lround((double)height * l.pw / width);
    l.ph = l.ph < 1 ? 1 : l.ph;
    l.has_errors = false;
    for (int i = 0; i < n; i++)
        l.has_errors = l.has_errors || panels[i].signed_error;
    l.row1_y = SHEET_HEADER_H + SHEET_TITLE_H;
    l.row2_y = l.row1_y + l.ph + SHEET_TITLE_H;
    *canvas_w = panel_x(&l, n);
    int bottom = l.has_errors ? l.row2_y + l.ph : l.row1_y + l.ph;
    *canvas_h = bottom + SHEET_GAP + SHEET_LEGEND_H;
    return l;
}

static bool compose(canvas *c, const layout *l, int width, int height,
                    const bench_panel *panels, int n,
                    const unsigned char *edge_band)
{
    memset(c->px, 255, (size_t)c->w * (size_t)c->h * 3);
    unsigned char *band =
        edge_band ? shrink_band(edge_band, width, height, l->pw, l->ph) : NULL;
    if (edge_band && !band)
        return false;
    for (int i = 0; i < n; i++) {
        int x0 = panel_x(l, i);
        if (panels[i].ao || panels[i].rgb) {
            draw_image_panel(c, l, x0, &panels[i], width, height);
            draw_frame(c, x0, l->row1_y, l->pw, l->ph);
        }
        if (panels[i].signed_error) {
            draw_error_panel(c, l, x0, panels[i].signed_error, band, width,
                             height);
            draw_frame(c, x0, l->row2_y, l->pw, l->ph);
        }
    }
    draw_colour_bar(c, SHEET_GAP, c->h - SHEET_LEGEND_H + 8);
    free(band);
    return true;
}

/* --- text through gnuplot -------------------------------------------- */

/* A label whose top edge sits at canvas row top (gnuplot's y points up). */
static void gp_label(FILE *f, const canvas *c, const char *text, double x,
                     int top, const char *align, const char *font)
{
    fputs("set label ", f);
    bench_gp_string(f, text);
    fprintf(f, " at %g,%d %s font '%s' front\n", x, c->h - 1 - top - 8, align,
            font);
}

static void write_labels(FILE *f, const canvas *c, const layout *l,
                         const char *scene_title, const bench_panel *panels,
                         int n)
{
    gp_label(f, c, scene_title, SHEET_GAP, 10, "left", ",15");
    for (int i = 0; i < n; i++) {
        double mid = panel_x(l, i) + l->pw / 2.0;
        gp_label(f, c, panels[i].title ? panels[i].title : "", mid,
                 l->row1_y - SHEET_TITLE_H + 4, "center", ",10");
        if (panels[i].signed_error) {
            char t[256];
            snprintf(t, sizeof t, "%s - reference",
                     panels[i].title ? panels[i].title : "");
            gp_label(f, c, t, mid, l->row2_y - SHEET_TITLE_H + 4, "center",
                     ",10");
        }
    }
    int bar_top = c->h - SHEET_LEGEND_H + 8, below = bar_top + SHEET_BAR_H + 4;
    char lo[32], hi[32];
    snprintf(lo, sizeof lo, "-%.1f", (double)BENCH_SHEET_ERROR_RANGE);
    snprintf(hi, sizeof hi, "+%.1f", (double)BENCH_SHEET_ERROR_RANGE);
    gp_label(f, c, lo, SHEET_GAP, below, "left", ",9");
    gp_label(f, c, "0", SHEET_GAP + SHEET_BAR_W / 2.0, below, "center", ",9");
    gp_label(f, c, hi, SHEET_GAP + SHEET_BAR_W, below, "right", ",9");
    char legend[400];
    snprintf(legend, sizeof legend,
             "signed error = method - reference AO, clamped at +-%.1f:  "
             "blue = too dark (over-occluded),  white = 0,  red = too bright.  "
             "Green outline = edge band.  Grey = no geometry.",
             (double)BENCH_SHEET_ERROR_RANGE);
    gp_label(f, c, legend, SHEET_GAP + SHEET_BAR_W + 16, bar_top - 2, "left",
             ",10");
}

static bool write_script(const char *script, const char *raw, const char *png,
                         const canvas *c, const layout *l,
                         const char *scene_title, const bench_panel *panels,
                         int n)
{
    FILE *f = fopen(script, "w");
    if (!f)
        return false;
    fprintf(f,
            "# Written by curvao bench (bench_sheet.c); run with gnuplot.\n"
            "set terminal pngcairo size %d,%d font 'DejaVu Sans,10' "
            "noenhanced\nset output ",
            c->w, c->h);
    bench_gp_string(f, png);
    fprintf(f,
            "\nset lmargin at screen 0\nset rmargin at screen 1\n"
            "set tmargin at screen 1\nset bmargin at screen 0\n"
            "unset border\nunset tics\nunset key\n"
            "set xrange [-0.5:%g]\nset yrange [-0.5:%g]\n",
            c->w - 0.5, c->h - 0.5);
    write_labels(f, c, l, scene_title, panels, n);
    fputs("plot ", f);
    bench_gp_string(f, raw);
    fprintf(f,
            " binary array=(%d,%d) flipy format='%%uchar%%uchar%%uchar' "
            "with rgbimage\nset output\n",
            c->w, c->h);
    bool ok = !ferror(f);
    ok = fclose(f) == 0 && ok;
    return ok;
}

static bool write_raw(const char *path, const canvas *c)
{
    FILE *f = fopen(path, "wb");
    if (!f)
        return false;
    size_t bytes = (size_t)c->w * (size_t)c->h * 3;
    bool ok = fwrite(c->px, 1, bytes, f) == bytes;
    ok = fclose(f) == 0 && ok;
    return ok;
}

static void stem_of(const char *path, char *out, size_t n)
{
    const char *base = strrchr(path, '/');
    base = base ? base + 1 : path;
    char tmp[256];
    snprintf(tmp, sizeof tmp, "%s", base);
    char *dot = strrchr(tmp, '.');
    if (dot && dot != tmp)
        *dot = '\0';
    bench_file_stem(tmp, out, n);
}

/* One attempt at panel width panel_w; *bytes is the PNG's size. */
static bool draw_sheet(const char *path_png, const char *tmp_png,
                       const char *work_dir, const char *stem,
                       const char *scene_title, int width, int height,
                       const bench_panel *panels, int n,
                       const unsigned char *edge_band, int panel_w, long *bytes,
                       char *err, size_t errlen)
{
    char raw[SHEET_PATH_MAX], script[SHEET_PATH_MAX], log[SHEET_PATH_MAX];
    snprintf(raw, sizeof raw, "%s/%s.rgb", work_dir, stem);
    snprintf(script, sizeof script, "%s/%s.gp", work_dir, stem);
    snprintf(log, sizeof log, "%s/%s.log", work_dir, stem);
    canvas c;
    layout l = plan(width, height, panels, n, panel_w, &c.w, &c.h);
    c.px = malloc((size_t)c.w * (size_t)c.h * 3);
    if (!c.px || !compose(&c, &l, width, height, panels, n, edge_band)) {
        free(c.px);
        util_set_error(err, errlen, "%s: out of memory", path_png);
        return false;
    }
    bool written =
        write_raw(raw, &c) &&
        write_script(script, raw, tmp_png, &c, &l, scene_title, panels, n);
    int write_errno = errno;
    free(c.px);
    if (!written) {
        util_set_error(err, errlen, "%s: cannot write the sheet's data: %s",
                       work_dir, strerror(write_errno));
        remove(raw); /* an intermediate, partial too: never left behind */
        return false;
    }
    bool ok = bench_gnuplot_run(script, log, err, errlen);
    remove(raw); /* a few MB each; the script and log stay for diagnosis */
    /* An empty image is gnuplot's write failing without failing itself. */
    FILE *f = ok ? fopen(tmp_png, "rb") : NULL;
    if (ok && (!f || fseek(f, 0, SEEK_END) != 0 || (*bytes = ftell(f)) <= 0)) {
        util_set_error(err, errlen, "%s: gnuplot wrote no image", tmp_png);
        ok = false;
    }
    if (f)
        fclose(f);
    return ok;
}

bool bench_write_sheet(const char *path_png, const char *scene_title, int width,
                       int height, const bench_panel *panels, int n,
                       const unsigned char *edge_band, const char *work_dir,
                       char *err, size_t errlen)
{
    if (width <= 0 || height <= 0 || n <= 0) {
        util_set_error(err, errlen, "%s: no panels", path_png);
        return false;
    }
    if (!bench_gnuplot_available(err, errlen) ||
        !util_make_dirs(work_dir, err, errlen))
        return false;
    char stem[200], tmp_png[SHEET_PATH_MAX];
    stem_of(path_png, stem, sizeof stem);
    snprintf(tmp_png, sizeof tmp_png, "%s.tmp.png", path_png);
    long bytes = 0;
    int pw = width < SHEET_PANEL_W ? width : SHEET_PANEL_W;
    for (;;) {
        if (!draw_sheet(path_png, tmp_png, work_dir, stem, scene_title, width,
                        height, panels, n, edge_band, pw, &bytes, err,
                        errlen)) {
            remove(tmp_png);
            return false;
        }
        int narrower = pw * 4 / 5;
        if (bytes <= SHEET_MAX_BYTES || narrower < SHEET_PANEL_W_MIN)
            break;
        pw = narrower;
    }
    if (rename(tmp_png, path_png) != 0) {
        util_set_error(err, errlen, "%s: cannot rename into place", path_png);
        remove(tmp_png);
        return false;
    }
    return true;
}
