/* scene_json.c - see scene_json.h. */
#include "scene_json.h"

#include "util.h"

#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <string.h>

bool sj_fail(const sj_ctx *c, const char *path, const char *fmt, ...)
{
    char what[512];
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(what, sizeof what, fmt, ap);
    va_end(ap);
    snprintf(c->err->msg, sizeof c->err->msg, "%s: %s: %s", c->file, path,
             what);
    /* keys and strings from the file may hold control characters */
    util_escape_controls(c->err->msg, sizeof c->err->msg);
    return false;
}

void sj_join_path(char *buf, size_t n, const char *path, const char *key)
{
    snprintf(buf, n, "%s%s%s", path, path[0] ? "." : "", key);
}

bool sj_only_keys(const sj_ctx *c, const cJSON *obj, const char *path,
                  const char *const *allowed)
{
    for (const cJSON *it = obj->child; it; it = it->next) {
        bool known = false;
        for (const char *const *a = allowed; *a && !known; a++)
            known = strcmp(*a, it->string) == 0;
        if (!known) {
            char p[256], list[512] = "";
            sj_join_path(p, sizeof p, path, it->string);
            for (const char *const *a = allowed; *a; a++) {
                strncat(list, *a, sizeof list - strlen(list) - 3);
                if (a[1])
                    strncat(list, ", ", sizeof list - strlen(list) - 1);
            }
            return sj_fail(c, p, "unknown key (expected one of: %s)", list);
        }
    }
    return true;
}

#define SJ_DUP_SCAN 64

bool sj_check_tree(const sj_ctx *c, const cJSON *node, const char *path)
{
    char p[256];
    int i = 0;
    for (const cJSON *it = node->child; it; it = it->next, i++) {
        if (cJSON_IsObject(node)) {
            sj_join_path(p, sizeof p, path, it->string);
            /* Quadratic, so only over the first SJ_DUP_SCAN members: no
               schema object allows more than 16 keys, so an object longer
               than that has an unknown key (refused by sj_only_keys) or a
               duplicate among its first 17 members (refused here). */
            for (const cJSON *prev = node->child; prev != it && i < SJ_DUP_SCAN;
                 prev = prev->next)
                if (strcmp(prev->string, it->string) == 0)
                    return sj_fail(c, p,
                                   "duplicate key (expected each key once)");
        } else {
            snprintf(p, sizeof p, "%s[%d]", path[0] ? path : "(root)", i);
        }
        if ((cJSON_IsObject(it) || cJSON_IsArray(it)) &&
            !sj_check_tree(c, it, p))
            return false;
    }
    return true;
}

static const cJSON *member(const cJSON *obj, const char *key)
{
    return cJSON_GetObjectItemCaseSensitive(obj, key);
}

/* What a JSON value is, for "got ..." in a message. */
static const char *json_kind(const cJSON *v)
{
    if (cJSON_IsArray(v))
        return "an array";
    if (cJSON_IsNumber(v))
        return "a number";
    if (cJSON_IsString(v))
        return "a string";
    if (cJSON_IsBool(v))
        return "a boolean";
    if (cJSON_IsNull(v))
        return "null";
    return "an object";
}

#define SJ_GOT_STRING_MAX 40 /* characters of a string quoted back */

/* What v is, for "got ...": the value itself where it is short (a number, a
   string cut at SJ_GOT_STRING_MAX characters on a UTF-8 boundary, true or
   false, "an array of N"), else its kind; "nothing" for NULL. */
static const char *sj_got(const cJSON *v, char *buf, size_t n)
{
    if (cJSON_IsNumber(v))
        snprintf(buf, n, "%g", v->valuedouble);
    else if (cJSON_IsString(v)) {
        size_t len = strlen(v->valuestring), cut = len;
        if (cut > SJ_GOT_STRING_MAX) /* not inside a UTF-8 sequence */
            for (cut = SJ_GOT_STRING_MAX;
                 cut > 0 && ((unsigned char)v->valuestring[cut] & 0xC0) == 0x80;
                 cut--)
                ;
        snprintf(buf, n, "\"%.*s%s\"", (int)cut, v->valuestring,
                 cut < len ? "..." : "");
    } else if (cJSON_IsBool(v))
        snprintf(buf, n, "%s", cJSON_IsTrue(v) ? "true" : "false");
    else if (cJSON_IsArray(v))
        snprintf(buf, n, "an array of %d", cJSON_GetArraySize(v));
    else
        snprintf(buf, n, "%s", v ? json_kind(v) : "nothing");
    return buf;
}

bool sj_fail_got(const sj_ctx *c, const char *path, const cJSON *got,
                 const char *fmt, ...)
{
    char what[400], value[64];
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(what, sizeof what, fmt, ap);
    va_end(ap);
    return sj_fail(c, path, "%s, got %s", what,
                   sj_got(got, value, sizeof value));
}

bool sj_object_hinted(const sj_ctx *c, const cJSON *parent, const char *key,
                      const char *path, bool required, const char *hint,
                      const cJSON **out)
{
    char p[256];
    sj_join_path(p, sizeof p, path, key);
    const cJSON *v = member(parent, key);
    *out = NULL;
    if (!v)
        return required ? sj_fail(c, p, "missing (expected an object)") : true;
    if (!cJSON_IsObject(v))
        return sj_fail(c, p, "expected an object, got %s%s%s%s", json_kind(v),
                       hint ? " (" : "", hint ? hint : "", hint ? ")" : "");
    *out = v;
    return true;
}

bool sj_object(const sj_ctx *c, const cJSON *parent, const char *key,
               const char *path, bool required, const cJSON **out)
{
    return sj_object_hinted(c, parent, key, path, required, NULL, out);
}

bool sj_number(const sj_ctx *c, const cJSON *obj, const char *key,
               const char *path, bool required, double def, double lo,
               double hi, bool open_lo, float *out)
{
    char p[256];
    sj_join_path(p, sizeof p, path, key);
    const cJSON *v = member(obj, key);
    if (!v) {
        if (required)
            return sj_fail(c, p, "missing (expected a number)");
        *out = (float)def;
        return true;
    }
    if (!cJSON_IsNumber(v))
        return sj_fail_got(c, p, v, "expected a number");
    double x = v->valuedouble;
    /* Checked on the value stored: a double that overflows a float, or a
       non-zero one that underflows to zero or a subnormal, is refused, not
       rounded into range (1e-46 would become 0, 1e39 inf). */
    float f = (float)x;
    bool as_float = isfinite(f) && (x == 0 || fpclassify(f) == FP_NORMAL);
    if (!isfinite(x) || !as_float || f < lo || f > hi || (open_lo && f == lo)) {
        const char *why = isfinite(x) && !as_float
                              ? " (not representable as a 32-bit float)"
                              : "";
        if (hi >= 1e12) { /* a bound for sanity, not part of the meaning */
            char upper[64] = "";
            if (f > hi || !isfinite(f))
                snprintf(upper, sizeof upper, " and at most %g", hi);
            return sj_fail(c, p, "expected a finite number %s %g%s, got %g%s",
                           open_lo ? ">" : ">=", lo, upper, x, why);
        }
        return sj_fail(c, p, "expected a number in %s%g, %g], got %g%s",
                       open_lo ? "(" : "[", lo, hi, x, why);
    }
    *out = f;
    return true;
}

bool sj_int(const sj_ctx *c, const cJSON *obj, const char *key,
            const char *path, int def, int lo, int hi, int *out)
{
    char p[256];
    sj_join_path(p, sizeof p, path, key);
    const cJSON *v = member(obj, key);
    if (!v) {
        *out = def;
        return true;
    }
    if (!cJSON_IsNumber(v) || v->valuedouble != floor(v->valuedouble) ||
        v->valuedouble < lo || v->valuedouble > hi)
        return sj_fail_got(c, p, v, "expected an integer in [%d, %d]", lo, hi);
    *out = (int)v->valuedouble;
    return true;
}

bool sj_bool(const sj_ctx *c, const cJSON *obj, const char *key,
             const char *path, bool def, bool *out)
{
    char p[256];
    sj_join_path(p, sizeof p, path, key);
    const cJSON *v = member(obj, key);
    if (!v) {
        *out = def;
        return true;
    }
    if (!cJSON_IsBool(v))
        return sj_fail_got(c, p, v, "expected true or false");
    *out = cJSON_IsTrue(v);
    return true;
}

bool sj_vec(const sj_ctx *c, const cJSON *obj, const char *key,
            const char *path, bool required, int n, const float *def, double lo,
            double hi, float *out)
{
    char p[256];
    sj_join_path(p, sizeof p, path, key);
    const cJSON *v = member(obj, key);
    if (!v) {
        if (required)
            return sj_fail(c, p, "missing (expected an array of %d numbers)",
                           n);
        memcpy(out, def, (size_t)n * sizeof *out);
        return true;
    }
    if (!cJSON_IsArray(v) || cJSON_GetArraySize(v) != n)
        return sj_fail_got(c, p, v, "expected an array of %d numbers", n);
    int i = 0;
    for (const cJSON *e = v->child; e; e = e->next, i++) {
        if (!cJSON_IsNumber(e) || !isfinite(e->valuedouble))
            return sj_fail_got(c, p, e, "element %d: expected a finite number",
                               i);
        double x = e->valuedouble;
        float f = (float)x;
        /* on the stored float, like sj_number */
        if (!isfinite(f) || (x != 0 && fpclassify(f) != FP_NORMAL) || f < lo ||
            f > hi)
            return sj_fail(c, p,
                           "element %d: expected a number in [%g, %g] "
                           "representable as a 32-bit float, got %g",
                           i, lo, hi, x);
        out[i] = f;
    }
    return true;
}

bool sj_string(const sj_ctx *c, const cJSON *obj, const char *key,
               const char *path, bool required, const char **out)
{
    char p[256];
    sj_join_path(p, sizeof p, path, key);
    const cJSON *v = member(obj, key);
    *out = NULL;
    if (!v)
        return required ? sj_fail(c, p, "missing (expected a string)") : true;
    if (!cJSON_IsString(v))
        return sj_fail_got(c, p, v, "expected a string");
    *out = v->valuestring;
    return true;
}
