/* scene_json.h - strict reading of cJSON values for scene files: every
 * accessor checks type and range and, on failure, writes one line
 * "FILE: JSON.PATH: expected WHAT, got WHAT" into the error. Unknown keys are
 * errors.
 * Internal to the scene component. */
#ifndef CURVAO_SCENE_JSON_H
#define CURVAO_SCENE_JSON_H

#include "scene.h"

#include <cjson/cJSON.h>

typedef struct sj_ctx {
    const char *file;
    scene_error *err;
} sj_ctx;

/* buf = "path.key" ("key" at the root): the JSON path errors name. */
void sj_join_path(char *buf, size_t n, const char *path, const char *key);
bool sj_fail(const sj_ctx *c, const char *path, const char *fmt, ...)
    __attribute__((format(printf, 3, 4)));
/* sj_fail with ", got WHAT" after the message: what the file holds there
   instead (got), the value itself where it is short (a number, a string cut
   at 40 characters, true or false, "an array of N"), else its kind ("an
   object", "null"; "nothing" for NULL). */
bool sj_fail_got(const sj_ctx *c, const char *path, const cJSON *got,
                 const char *fmt, ...) __attribute__((format(printf, 4, 5)));
/* Fails on any key of obj that is not in the NULL-terminated list. */
bool sj_only_keys(const sj_ctx *c, const cJSON *obj, const char *path,
                  const char *const *allowed);
bool sj_object(const sj_ctx *c, const cJSON *parent, const char *key,
               const char *path, bool required, const cJSON **out);
/* The same; a value of another type is refused with what it is and the
   hint (what the object holds), e.g. "expected an object, got an array
   (HINT)". */
bool sj_object_hinted(const sj_ctx *c, const cJSON *parent, const char *key,
                      const char *path, bool required, const char *hint,
                      const cJSON **out);
/* A number in [lo, hi] (open ends when the open flag is set); def if absent
 * and not required. The range is checked on the float stored: values that
 * overflow, or underflow to zero or a subnormal, are refused. */
bool sj_number(const sj_ctx *c, const cJSON *obj, const char *key,
               const char *path, bool required, double def, double lo,
               double hi, bool open_lo, float *out);
bool sj_int(const sj_ctx *c, const cJSON *obj, const char *key,
            const char *path, int def, int lo, int hi, int *out);
bool sj_bool(const sj_ctx *c, const cJSON *obj, const char *key,
             const char *path, bool def, bool *out);
/* n numbers, each in [lo, hi] as the float stored (non-zero values that
 * underflow a float are refused too). */
bool sj_vec(const sj_ctx *c, const cJSON *obj, const char *key,
            const char *path, bool required, int n, const float *def, double lo,
            double hi, float *out);
/* Fails on a key that appears twice in any object of the tree under node
 * (naming its JSON path). */
bool sj_check_tree(const sj_ctx *c, const cJSON *node, const char *path);
bool sj_string(const sj_ctx *c, const cJSON *obj, const char *key,
               const char *path, bool required, const char **out);

#endif
