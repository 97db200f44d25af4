/* util.c - see util.h. */
#include "util.h"

#include <errno.h>
#include <float.h>
#include <limits.h>
#include <math.h>
#include <stdarg.h>
#include <stdbool.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <time.h>

void util_set_error(char *err, size_t errlen, const char *fmt, ...)
{
    if (!err || errlen == 0)
        return;
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(err, errlen, fmt, ap);
    va_end(ap);
}

double util_now_s(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

bool util_make_dirs(const char *dir, char *err, size_t errlen)
{
    char buf[4096];
    size_t len = strlen(dir);
    if (len == 0 || len >= sizeof buf) {
        util_set_error(err, errlen, "\"%s\": bad directory name", dir);
        return false;
    }
    memcpy(buf, dir, len + 1);
    /* Each '/' after the first character ends a parent; the last one ends at
       the terminator. A leading '/' is the root, never created. */
    for (size_t i = 1; i <= len; i++) {
        if (buf[i] != '/' && buf[i] != '\0')
            continue;
        char saved = buf[i];
        buf[i] = '\0';
        if (mkdir(buf, 0755) != 0 && errno != EEXIST) {
            util_set_error(err, errlen, "%s: cannot create directory: %s", buf,
                           strerror(errno));
            return false;
        }
        buf[i] = saved;
    }
    return true;
}

bool util_parse_long(const char *text, long lo, long hi, long *out)
{
    /* Decimal only, the whole string, no leading blanks or '+'; strtol's
       overflow (ERANGE) and values outside [lo, hi] are refused. */
    if (!text || !((text[0] >= '0' && text[0] <= '9') ||
                   (text[0] == '-' && text[1] >= '0' && text[1] <= '9')))
        return false;
    char *end;
    errno = 0;
    long v = strtol(text, &end, 10);
    if (errno == ERANGE || *end != '\0' || v < lo || v > hi)
        return false;
    *out = v;
    return true;
}

/* strtod over the whole string, finite. */
static bool parse_finite(const char *text, double *out)
{
    if (!text || !*text)
        return false;
    char *end;
    double v = strtod(text, &end);
    if (*end != '\0' || !isfinite(v))
        return false;
    *out = v;
    return true;
}

bool util_parse_double(const char *text, bool positive, double *out)
{
    double v;
    if (!parse_finite(text, &v) || (positive && !(v > 0)))
        return false;
    *out = v;
    return true;
}

bool util_parse_in_range(const char *text, double lo, double hi, double *out)
{
    double v;
    if (!parse_finite(text, &v) || !(v >= lo && v <= hi))
        return false;
    *out = v;
    return true;
}

bool util_parse_float(const char *text, bool positive, float *out)
{
    double v;
    if (!util_parse_double(text, positive, &v) || fabs(v) > FLT_MAX)
        return false;
    /* positive holds for the float too: 1e-50 is > 0 as a double and 0 as
       a float, which strtof's callers refused before this parser */
    float f = (float)v;
    if (positive && !(f > 0))
        return false;
    *out = f;
    return true;
}

bool util_parse_size(const char *text, int *width, int *height)
{
    const char *x = text ? strchr(text, 'x') : NULL;
    char wbuf[32];
    long w, h;
    if (!x || (size_t)(x - text) >= sizeof wbuf)
        return false;
    memcpy(wbuf, text, (size_t)(x - text));
    wbuf[x - text] = '\0';
    if (!util_parse_long(wbuf, 1, UTIL_MAX_SIZE, &w) ||
        !util_parse_long(x + 1, 1, UTIL_MAX_SIZE, &h))
        return false;
    *width = (int)w;
    *height = (int)h;
    return true;
}

bool util_check_out_dir(const char *dir, char *err, size_t errlen)
{
    size_t len = dir ? strlen(dir) : 0;
    if (len == 0) {
        util_set_error(err, errlen, "expected a directory name, got \"\"");
        return false;
    }
    if (len > UTIL_MAX_OUT_PATH) {
        util_set_error(err, errlen,
                       "expected a path of at most %d bytes, got %zu bytes",
                       UTIL_MAX_OUT_PATH, len);
        return false;
    }
    /* Each component must fit a file name; checked before anything is
       created, so a refusal leaves no partial tree. */
    for (const char *p = dir; *p;) {
        size_t n = strcspn(p, "/");
        if (n > UTIL_MAX_NAME) {
            util_set_error(err, errlen,
                           "expected path components of at most %d bytes, "
                           "got one of %zu bytes",
                           UTIL_MAX_NAME, n);
            return false;
        }
        p += n;
        p += strspn(p, "/");
    }
    /* The root (however spelt: "/", "//", "/./..") is never an output
       directory. */
    char real[PATH_MAX];
    bool root = strspn(dir, "/") == len;
    if (!root && realpath(dir, real))
        root = strcmp(real, "/") == 0;
    if (root) {
        util_set_error(err, errlen,
                       "expected a directory other than the root, got \"%s\"",
                       dir);
        return false;
    }
    return true;
}

void util_escape_controls(char *msg, size_t cap)
{
    if (!msg || cap == 0)
        return;
    char out[4096];
    size_t o = 0;
    for (const unsigned char *p = (const unsigned char *)msg;
         *p && o + 7 < sizeof out; p++) {
        if (*p >= 0x20 && *p != 0x7f) {
            out[o++] = (char)*p;
            continue;
        }
        const char *e = *p == '\n'   ? "\\n"
                        : *p == '\t' ? "\\t"
                        : *p == '\r' ? "\\r"
                                     : NULL;
        if (e)
            o += (size_t)snprintf(out + o, sizeof out - o, "%s", e);
        else
            o += (size_t)snprintf(out + o, sizeof out - o, "\\x%02x", *p);
    }
    out[o] = '\0';
    snprintf(msg, cap, "%s", out);
}

uint64_t util_fnv1a(uint64_t h, const void *data, size_t n)
{
    const unsigned char *p = data;
    for (size_t i = 0; i < n; i++)
        h = (h ^ p[i]) * 0x100000001b3ull;
    return h;
}
