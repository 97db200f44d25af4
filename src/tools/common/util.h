/* util.h - helpers every tool component needs: a printf-style error message
 * into a caller's buffer, a monotonic clock, mkdir -p, sizes. Prefix `util_`. */
#ifndef CURVAO_UTIL_H
#define CURVAO_UTIL_H

#include <stdbool.h>
#include <stddef.h>

/* vsnprintf into err (nothing if err is NULL or errlen 0). */
void util_set_error(char *err, size_t errlen, const char *fmt, ...)
    __attribute__((format(printf, 3, 4)));
/* Seconds on CLOCK_MONOTONIC. */
double util_now_s(void);
/* mkdir -p: creates dir and its parents. */
bool util_make_dirs(const char *dir, char *err, size_t errlen);
/* "WxH" with 1 <= W, H <= 16384. */
bool util_parse_size(const char *text, int *width, int *height);

#endif
