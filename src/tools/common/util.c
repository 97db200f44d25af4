/* util.c - see util.h. */
#include "util.h"

#include <errno.h>
#include <stdarg.h>
#include <stdbool.h>
#include <stdio.h>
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

bool util_parse_size(const char *text, int *width, int *height)
{
    char x;
    int w, h;
    if (sscanf(text, "%d%c%d", &w, &x, &h) != 3 || x != 'x' || w <= 0 ||
        h <= 0 || w > 16384 || h > 16384)
        return false;
    *width = w;
    *height = h;
    return true;
}

uint64_t util_fnv1a(uint64_t h, const void *data, size_t n)
{
    const unsigned char *p = data;
    for (size_t i = 0; i < n; i++)
        h = (h ^ p[i]) * 0x100000001b3ull;
    return h;
}
