/* bench_sheet.h - comparison sheets (one PNG per scene: every method's AO
 * beside the reference, with its signed error under it) and full-size
 * signed-error images. */
#ifndef CURVAO_BENCH_SHEET_H
#define CURVAO_BENCH_SHEET_H

#include <stdbool.h>
#include <stddef.h>

/* One column of the sheet. Images are width x height, top row first. */
typedef struct bench_panel {
    const char *title;
    const float *ao;  /* 1 channel, or NULL */
    const float *rgb; /* 3 channels (e.g. the Lambert image), or NULL; used
                         when ao is NULL */
    const float *signed_error; /* method - reference, or NULL (no error panel
                                  under it); NaN pixels (e.g. background the
                                  caller masked out) are drawn grey */
} bench_panel;

/* Symmetric range of the error colour map; larger errors are clamped. */
#define BENCH_SHEET_ERROR_RANGE 0.5f

/* Writes path_png (through a temporary name): the panels in the order given
 * in one row, their error maps under them, the edge band's boundary (may be
 * NULL) outlined on each error map, titles and a colour-bar legend. Raw
 * pixels and the gnuplot script go to work_dir. Needs gnuplot. */
bool bench_write_sheet(const char *path_png, const char *scene_title, int width,
                       int height, const bench_panel *panels, int n,
                       const unsigned char *edge_band, const char *work_dir,
                       char *err, size_t errlen);

/* Full-resolution signed error on the sheet's colour map with the edge
 * band's boundary (may be NULL) in green, through img_write. */
bool bench_write_error_png(const char *path, const float *signed_error,
                           const unsigned char *edge_band, int w, int h,
                           char *err, size_t n);

#endif
