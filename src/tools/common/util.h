/* util.h - helpers every tool component needs: a printf-style error message
 * into a caller's buffer, a monotonic clock, mkdir -p, sizes, a hash.
 * Prefix `util_`. */
#ifndef CURVAO_UTIL_H
#define CURVAO_UTIL_H

#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>

/* vsnprintf into err (nothing if err is NULL or errlen 0). */
void util_set_error(char *err, size_t errlen, const char *fmt, ...)
    __attribute__((format(printf, 3, 4)));
/* Seconds on CLOCK_MONOTONIC. */
double util_now_s(void);
/* mkdir -p: creates dir and its parents (mode 0755 less the umask); an
 * existing directory is fine. False with a message for "" or a name too
 * long. */
bool util_make_dirs(const char *dir, char *err, size_t errlen);
/* "WxH" with 1 <= W, H <= 16384. */
bool util_parse_size(const char *text, int *width, int *height);

/* 64-bit FNV-1a, chainable: h = util_fnv1a(UTIL_FNV1A_BASIS, a, na), then
 * h = util_fnv1a(h, b, nb). Cheap and stable across runs and machines (the
 * scene content hash and the reference cache key are stored on disk). */
#define UTIL_FNV1A_BASIS 0xcbf29ce484222325ull
uint64_t util_fnv1a(uint64_t h, const void *data, size_t n);

#endif
