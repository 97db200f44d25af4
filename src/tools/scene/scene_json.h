/* scene_json.h - strict reading of cJSON values for scene files: every
 * accessor checks type and range and, on failure, writes one line
 * "FILE: JSON.PATH: expected WHAT" into the error. Unknown keys are errors.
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
/* Fails on any key of obj that is not in the NULL-terminated list. */
bool sj_only_keys(const sj_ctx *c, const cJSON *obj, const char *path,
                  const char *const *allowed);
bool sj_object(const sj_ctx *c, const cJSON *parent, const char *key,
               const char *path, bool required, const cJSON **out);
/* A number in [lo, hi] (open ends when the open flag is set); def if absent
 * and not required. */
bool sj_number(const sj_ctx *c, const cJSON *obj, const char *key,
               const char *path, bool required, double def, double lo,
               double hi, bool open_lo, float *out);
bool sj_int(const sj_ctx *c, const cJSON *obj, const char *key,
            const char *path, int def, int lo, int hi, int *out);
bool sj_bool(const sj_ctx *c, const cJSON *obj, const char *key,
             const char *path, bool def, bool *out);
bool sj_vec(const sj_ctx *c, const cJSON *obj, const char *key,
            const char *path, bool required, int n, const float *def,
            float *out);
bool sj_string(const sj_ctx *c, const cJSON *obj, const char *key,
               const char *path, bool required, const char **out);

#endif
