/* viewer_state.c - saving: the state as a scene file that `curvao render`
 * reads back (camera, R, the panel's method as a spec), the kept picture and
 * the window as PNG, and the numbered F12 / S saves. */
#include "viewer_internal.h"

#include "glh.h"
#include "img.h"

#include <cjson/cJSON.h>
#include <libgen.h>
#include <limits.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* ---- state and screenshot ---------------------------------------------- */

/* The panel's method as a spec the pipeline parses back ("curv:step=auto"). */
static void method_spec(const viewer *vw, char *out, size_t n)
{
    const cao_desc *d = &vw->ui.desc;
    const cao_method_info *mi = cao_method_info_of(d->method);
    snprintf(out, n, "%s", mi ? mi->name : "curv");
    char sep = ':';
    for (int k = 0; mi && k < CAO_KNOB_COUNT_; k++) {
        if (!(mi->knobs & (1u << k)))
            continue;
        const cao_knob_info *ki = cao_knob_info_of((cao_knob)k);
        double v = cao_knob_get(d, (cao_knob)k);
        if (v == 0)
            continue; /* the default */
        char val[48];
        if (k == CAO_KNOB_SOURCE) /* the tools' key: mesh, not texture */
            snprintf(val, sizeof val, "%s",
                     v == CAO_SOURCE_TEXTURE ? "mesh" : "screen");
        else
            pipe_knob_text((cao_knob)k, v, val, sizeof val);
        size_t l = strlen(out);
        snprintf(out + l, n - l, "%c%s=%s", sep, ki->key, val);
        sep = ',';
    }
    if (d->source == CAO_SOURCE_TEXTURE && vw->method.smooth >= 0) {
        size_t l = strlen(out);
        snprintf(out + l, n - l, ",smooth=%.9g", (double)vw->method.smooth);
    }
}

static cJSON *vec3_json(const float v[3])
{
    cJSON *a = cJSON_CreateArray();
    for (int i = 0; i < 3; i++)
        cJSON_AddItemToArray(a, cJSON_CreateNumber((double)v[i]));
    return a;
}

/* The scene file with the current camera, R and method: same schema, so
 * `curvao render --scene FILE` reproduces the picture. Relative mesh paths
 * become absolute (the state may be saved elsewhere). */
bool viewer_save_state(const viewer *vw, const char *path, char *err, size_t n)
{
    scene_error e;
    char *text = scene_read_file(vw->o.scene, &e);
    if (!text) {
        snprintf(err, n, "%s", e.msg);
        return false;
    }
    cJSON *root = cJSON_Parse(text);
    free(text);
    if (!root) {
        snprintf(err, n, "%s: cannot re-read the scene", vw->o.scene);
        return false;
    }
    const scene_camera *c = &vw->s.camera;
    cJSON *cam = cJSON_CreateObject();
    cJSON_AddItemToObject(cam, "eye", vec3_json(c->eye));
    cJSON_AddItemToObject(cam, "target", vec3_json(c->target));
    cJSON_AddItemToObject(cam, "up", vec3_json(c->up));
    if (c->projection == SCENE_ORTHOGRAPHIC) {
        cJSON_AddStringToObject(cam, "projection", "orthographic");
        cJSON_AddNumberToObject(cam, "height", (double)c->ortho_height);
    } else {
        cJSON_AddNumberToObject(cam, "fov_y_deg", (double)c->fov_y_deg);
    }
    cJSON_AddNumberToObject(cam, "near", (double)c->near_z);
    cJSON_AddNumberToObject(cam, "far", (double)c->far_z);
    cJSON_ReplaceItemInObject(root, "camera", cam);
    char spec[200];
    method_spec(vw, spec, sizeof spec);
    cJSON *ao = cJSON_CreateObject();
    cJSON_AddNumberToObject(ao, "radius", (double)vw->ui.radius);
    cJSON_AddStringToObject(ao, "method", spec);
    cJSON_ReplaceItemInObject(root, "ao", ao);
    char dir_buf[PATH_MAX];
    snprintf(dir_buf, sizeof dir_buf, "%s", vw->o.scene);
    const char *dir = dirname(dir_buf);
    cJSON *objs = cJSON_GetObjectItemCaseSensitive(root, "objects");
    cJSON *o;
    cJSON_ArrayForEach(o, objs)
    {
        cJSON *p = cJSON_GetObjectItemCaseSensitive(o, "path");
        if (!cJSON_IsString(p) || p->valuestring[0] == '/')
            continue;
        char joined[PATH_MAX * 2], abs_path[PATH_MAX];
        snprintf(joined, sizeof joined, "%s/%s", dir, p->valuestring);
        if (realpath(joined, abs_path))
            cJSON_ReplaceItemInObject(o, "path", cJSON_CreateString(abs_path));
    }
    char *out = cJSON_Print(root);
    cJSON_Delete(root);
    if (!out) {
        snprintf(err, n, "out of memory");
        return false;
    }
    char tmp[PATH_MAX + 8];
    snprintf(tmp, sizeof tmp, "%s.tmp", path);
    FILE *f = fopen(tmp, "wb");
    bool ok = f && fputs(out, f) >= 0 && fputc('\n', f) != EOF;
    ok = f && fclose(f) == 0 && ok;
    ok = ok && rename(tmp, path) == 0;
    free(out);
    if (!ok) {
        remove(tmp);
        snprintf(err, n, "%s: cannot write", path);
    }
    return ok;
}

/* GL rows (bottom first) to an image file (top first); frees rgb. */
static bool write_flipped(const char *path, int w, int h, float *rgb, char *err,
                          size_t n)
{
    size_t row = (size_t)w * 3;
    for (int y = 0; y < h / 2; y++)
        for (size_t i = 0; i < row; i++) {
            float *a = rgb + row * (size_t)y + i,
                  *b = rgb + row * (size_t)(h - 1 - y) + i;
            float t = *a;
            *a = *b;
            *b = t;
        }
    bool ok = img_write(path, w, h, 3, rgb, err, n);
    free(rgb);
    return ok;
}
/* The kept picture (no panel), top row first, as `render` writes it. */
bool viewer_save_picture(const viewer *vw, const char *path, char *err,
                         size_t n)
{
    int w = vw->o.width, h = vw->o.height;
    float *rgb = malloc((size_t)w * (size_t)h * 3 * sizeof *rgb);
    if (!rgb) {
        snprintf(err, n, "out of memory");
        return false;
    }
    glh_read_texture(vw->pic_tex, GL_RGB, w, h, 3, rgb);
    return write_flipped(path, w, h, rgb, err, n);
}

/* The back buffer (picture and panel), before the swap. */
bool viewer_save_window(const char *path, int w, int h, char *err, size_t n)
{
    float *rgb = malloc((size_t)w * (size_t)h * 3 * sizeof *rgb);
    if (!rgb) {
        snprintf(err, n, "out of memory");
        return false;
    }
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadPixels(0, 0, w, h, GL_RGB, GL_FLOAT, rgb);
    return write_flipped(path, w, h, rgb, err, n);
}

void viewer_save_numbered(viewer *vw)
{
    char png[PATH_MAX], json[PATH_MAX], err[1024];
    vw->save_count++;
    snprintf(png, sizeof png, "%s-%d.png", vw->o.save_prefix, vw->save_count);
    snprintf(json, sizeof json, "%s-%d.json", vw->o.save_prefix,
             vw->save_count);
    if (viewer_save_picture(vw, png, err, sizeof err) &&
        viewer_save_state(vw, json, err, sizeof err))
        snprintf(vw->message, sizeof vw->message, "saved %.240s and %.240s",
                 png, json);
    else
        snprintf(vw->message, sizeof vw->message, "save failed: %.400s", err);
    fprintf(stderr, "curvao view: %s\n", vw->message);
}
