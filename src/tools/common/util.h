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
/* The largest image side the tools accept (--size, presets). */
#define UTIL_MAX_SIZE 16384
/* A macro's value as a string literal, so that a message says the
 * bound the code checks: UTIL_STR(UTIL_MAX_SIZE) is "16384". */
#define UTIL_STR_(x) #x
#define UTIL_STR(x) UTIL_STR_(x)
/* An output directory's longest path and component, checked up front so
 * nothing is truncated and no partial tree is made: room is left for the
 * file names and temporary suffixes written inside it. */
#define UTIL_MAX_OUT_PATH 1000
#define UTIL_MAX_NAME 255
/* "WxH" with 1 <= W, H <= UTIL_MAX_SIZE, decimal digits only, nothing
 * after the height. */
bool util_parse_size(const char *text, int *width, int *height);
/* A decimal integer in [lo, hi], the whole string (no blanks, no '+', no
 * trailing text); false on overflow or out of range. */
bool util_parse_long(const char *text, long lo, long hi, long *out);
/* A finite number, the whole string (strtod's syntax, no trailing text);
 * with positive, also > 0. False otherwise, *out unchanged. */
bool util_parse_double(const char *text, bool positive, double *out);
/* A number in [lo, hi], the whole string as util_parse_double reads it.
 * False otherwise, *out unchanged. */
bool util_parse_in_range(const char *text, double lo, double hi, double *out);
/* util_parse_double for a float: also within the float's range, and
 * with positive, > 0 once rounded to a float. */
bool util_parse_float(const char *text, bool positive, float *out);
/* An --out directory: not empty, at most UTIL_MAX_OUT_PATH bytes with
 * components of at most UTIL_MAX_NAME, not the root. False with a message
 * (what was expected). Creates nothing. */
bool util_check_out_dir(const char *dir, char *err, size_t errlen);
/* Rewrites control characters in msg (in place, at most cap bytes) as
 * \n, \t, \r or \xHH, so a message is always one printable line. */
void util_escape_controls(char *msg, size_t cap);

/* 64-bit FNV-1a, chainable: h = util_fnv1a(UTIL_FNV1A_BASIS, a, na), then
 * h = util_fnv1a(h, b, nb). Cheap and stable across runs and machines (the
 * scene content hash and the reference cache key are stored on disk). */
#define UTIL_FNV1A_BASIS 0xcbf29ce484222325ull
uint64_t util_fnv1a(uint64_t h, const void *data, size_t n);

#endif
