/* scene.c - scene files: parsing (strict: unknown keys, wrong types and bad
 * values are errors), per-object transforms, hashing; the camera is in
 * scene_camera.c, the camera path in scene_path.c. */
#include "scene.h"

#include "mesh_load.h"
#include "scene_camera.h"
#include "scene_json.h"
#include "scene_path.h"
#include "shapes.h"
#include "util.h"

#include <cglm/cglm.h>
#include <fcntl.h>
#include <libgen.h>
#include <math.h>
#include <stddef.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <time.h>
#include <unistd.h>

#ifndef CURVAO_ASSET_DIR
#define CURVAO_ASSET_DIR ".cache/meshes"
#endif

#define DEFAULT_SEGMENTS 96
#define DEFAULT_ALBEDO 0.8f

static bool parse_ao(const sj_ctx *c, const cJSON *root, float *radius,
                     char *method, size_t method_len)
{
    static const char *const keys[] = {"radius", "method", NULL};
    const cJSON *o;
    const char *m = NULL;
    if (!sj_object(c, root, "ao", "", true, &o) ||
        !sj_only_keys(c, o, "ao", keys) ||
        !sj_number(c, o, "radius", "ao", true, 0, SCENE_MIN_AO_RADIUS,
                   SCENE_MAX_COORD, false, radius) ||
        !sj_string(c, o, "method", "ao", false, &m))
        return false;
    if (m && strlen(m) >= method_len)
        return sj_fail(c, "ao.method",
                       "expected a method spec of at most %zu "
                       "characters",
                       method_len - 1);
    if (m)
        snprintf(method, method_len, "%s", m);
    return true;
}

/* M = T * Rz * Ry * Rx * S; normals by the inverse transpose. */
static bool parse_transform(const sj_ctx *c, const cJSON *obj, const char *path,
                            mat4 m)
{
    static const char *const keys[] = {"translate", "rotate_deg", "scale",
                                       NULL};
    static const float zero[3] = {0, 0, 0};
    char p[128];
    snprintf(p, sizeof p, "%s.transform", path);
    glm_mat4_identity(m);
    const cJSON *o;
    if (!sj_object(c, obj, "transform", path, false, &o))
        return false;
    if (!o)
        return true;
    float t[3], r[3], s[3] = {1, 1, 1};
    if (!sj_only_keys(c, o, p, keys) ||
        !sj_vec(c, o, "translate", p, false, 3, zero, -SCENE_MAX_COORD,
                SCENE_MAX_COORD, t) ||
        !sj_vec(c, o, "rotate_deg", p, false, 3, zero, -SCENE_MAX_ROTATE_DEG,
                SCENE_MAX_ROTATE_DEG, r))
        return false;
    const cJSON *sc = cJSON_GetObjectItemCaseSensitive(o, "scale");
    if (cJSON_IsNumber(sc)) {
        if (!sj_number(c, o, "scale", p, true, 1, 0, SCENE_MAX_COORD, true,
                       &s[0]))
            return false;
        s[1] = s[2] = s[0];
    } else if (sc && !sj_vec(c, o, "scale", p, true, 3, NULL, 0,
                             SCENE_MAX_COORD, s)) {
        return false;
    }
    for (int k = 0; k < 3; k++)
        if (!(s[k] > 0))
            return sj_fail(c, p, "scale: expected positive factors");
    glm_translate(m, t);
    glm_rotate_z(m, glm_rad(r[2]), m);
    glm_rotate_y(m, glm_rad(r[1]), m);
    glm_rotate_x(m, glm_rad(r[0]), m);
    glm_scale(m, s);
    return true;
}

static void transform_vertices(scene_mesh *mesh, uint32_t first, mat4 m)
{
    mat3 nm;
    glm_mat4_pick3(m, nm);
    glm_mat3_inv(nm, nm);
    glm_mat3_transpose(nm);
    for (uint32_t v = first; v < mesh->vertex_count; v++) {
        float *p = mesh->positions + 3 * (size_t)v;
        float *n = mesh->normals + 3 * (size_t)v;
        glm_mat4_mulv3(m, p, 1.0f, p);
        glm_mat3_mulv(nm, n, n);
        glm_vec3_normalize(n);
    }
}

/* After the transform, on the floats drawn: positions finite and within
 * SCENE_MAX_COORD, normals finite. */
static bool check_vertices(const sj_ctx *c, const char *path,
                           const scene_mesh *mesh, uint32_t first)
{
    for (uint32_t v = first; v < mesh->vertex_count; v++) {
        const float *p = mesh->positions + 3 * (size_t)v;
        const float *n = mesh->normals + 3 * (size_t)v;
        for (int k = 0; k < 3; k++) {
            if (!isfinite(p[k]) || fabsf(p[k]) > SCENE_MAX_COORD)
                return sj_fail(c, path,
                               "expected world positions within +-%g after "
                               "the transform, got %g (vertex %u)",
                               SCENE_MAX_COORD, (double)p[k], v - first);
            if (!isfinite(n[k]))
                return sj_fail(c, path,
                               "expected finite normals after the transform "
                               "(vertex %u; is the scale too extreme?)",
                               v - first);
        }
    }
    return true;
}

typedef struct object_ctx {
    const sj_ctx *c;
    const cJSON *obj;
    const char *path;
    const char *scene_dir;
    shape_builder *b;
} object_ctx;

static bool shape_keys(const object_ctx *o, const char *const *extra)
{
    const char *keys[16] = {"type", "transform", "albedo"};
    int n = 3;
    for (const char *const *e = extra; *e && n < 15; e++)
        keys[n++] = *e;
    keys[n] = NULL;
    return sj_only_keys(o->c, o->obj, o->path, keys);
}

static bool build_plane(const object_ctx *o)
{
    static const char *const k[] = {"size", NULL};
    float size[2];
    if (!shape_keys(o, k) || !sj_vec(o->c, o->obj, "size", o->path, true, 2,
                                     NULL, 0, SCENE_MAX_COORD, size))
        return false;
    if (!(size[0] > 0 && size[1] > 0))
        return sj_fail(o->c, o->path, "size: expected positive numbers");
    shape_plane(o->b, size[0], size[1]);
    return true;
}

static bool build_box(const object_ctx *o)
{
    static const char *const k[] = {"size", NULL};
    float size[3];
    if (!shape_keys(o, k) || !sj_vec(o->c, o->obj, "size", o->path, true, 3,
                                     NULL, 0, SCENE_MAX_COORD, size))
        return false;
    if (!(size[0] > 0 && size[1] > 0 && size[2] > 0))
        return sj_fail(o->c, o->path, "size: expected positive numbers");
    shape_box(o->b, size);
    return true;
}

static bool build_sphere(const object_ctx *o)
{
    static const char *const k[] = {"radius", "segments", "inside", NULL};
    float r;
    int seg;
    bool inside;
    if (!shape_keys(o, k) ||
        !sj_number(o->c, o->obj, "radius", o->path, true, 0, 0, SCENE_MAX_COORD,
                   true, &r) ||
        !sj_int(o->c, o->obj, "segments", o->path, DEFAULT_SEGMENTS, 4, 4096,
                &seg) ||
        !sj_bool(o->c, o->obj, "inside", o->path, false, &inside))
        return false;
    shape_sphere(o->b, r, seg, inside);
    return true;
}

static bool build_cylinder(const object_ctx *o)
{
    static const char *const k[] = {"radius", "height", "segments", "inside",
                                    NULL};
    float r, h;
    int seg;
    bool inside;
    if (!shape_keys(o, k) ||
        !sj_number(o->c, o->obj, "radius", o->path, true, 0, 0, SCENE_MAX_COORD,
                   true, &r) ||
        !sj_number(o->c, o->obj, "height", o->path, true, 0, 0, SCENE_MAX_COORD,
                   true, &h) ||
        !sj_int(o->c, o->obj, "segments", o->path, DEFAULT_SEGMENTS, 3, 4096,
                &seg) ||
        !sj_bool(o->c, o->obj, "inside", o->path, false, &inside))
        return false;
    /* rows from the aspect, in double, bounded before any conversion */
    double tris = 2.0 * seg * shape_cylinder_rows(r, h, seg);
    if (!(tris <= SCENE_MAX_SHAPE_TRIANGLES))
        return sj_fail(o->c, o->path,
                       "expected at most %u triangles (2 x segments x rows, "
                       "rows = segments x height / (2 pi radius)), got %.3g",
                       SCENE_MAX_SHAPE_TRIANGLES, tris);
    shape_cylinder(o->b, r, h, seg, inside);
    return true;
}

static bool build_torus(const object_ctx *o)
{
    static const char *const k[] = {"major", "minor", "segments", NULL};
    float major, minor;
    int seg;
    if (!shape_keys(o, k) ||
        !sj_number(o->c, o->obj, "major", o->path, true, 0, 0, SCENE_MAX_COORD,
                   true, &major) ||
        !sj_number(o->c, o->obj, "minor", o->path, true, 0, 0, SCENE_MAX_COORD,
                   true, &minor) ||
        !sj_int(o->c, o->obj, "segments", o->path, DEFAULT_SEGMENTS, 3, 4096,
                &seg))
        return false;
    if (minor >= major)
        return sj_fail(o->c, o->path, "expected minor < major");
    shape_torus(o->b, major, minor, seg);
    return true;
}

static bool build_bowl(const object_ctx *o)
{
    static const char *const k[] = {"radius", "depth", "segments", NULL};
    float r, d;
    int seg;
    if (!shape_keys(o, k) ||
        !sj_number(o->c, o->obj, "radius", o->path, true, 0, 0, SCENE_MAX_COORD,
                   true, &r) ||
        !sj_number(o->c, o->obj, "depth", o->path, true, 0, 0, SCENE_MAX_COORD,
                   true, &d) ||
        !sj_int(o->c, o->obj, "segments", o->path, DEFAULT_SEGMENTS, 4, 4096,
                &seg))
        return false;
    if (d > 2 * r)
        return sj_fail(o->c, o->path, "depth: expected at most 2 * radius");
    shape_bowl(o->b, r, d, seg);
    return true;
}

static bool build_wedge(const object_ctx *o)
{
    static const char *const k[] = {"size", "angle_deg", NULL};
    float size[2], angle;
    if (!shape_keys(o, k) ||
        !sj_vec(o->c, o->obj, "size", o->path, true, 2, NULL, 0,
                SCENE_MAX_COORD, size) ||
        !sj_number(o->c, o->obj, "angle_deg", o->path, true, 0, 0, 180, true,
                   &angle))
        return false;
    if (!(size[0] > 0 && size[1] > 0))
        return sj_fail(o->c, o->path, "size: expected positive numbers");
    shape_wedge(o->b, size[0], size[1], glm_rad(angle));
    return true;
}

static bool build_mesh(const object_ctx *o)
{
    static const char *const k[] = {"path", "asset", "fit", NULL};
    const char *path, *asset;
    float fit;
    char buf[2048], why[512];
    if (!shape_keys(o, k) ||
        !sj_string(o->c, o->obj, "path", o->path, false, &path) ||
        !sj_string(o->c, o->obj, "asset", o->path, false, &asset) ||
        !sj_number(o->c, o->obj, "fit", o->path, false, 0, 0, SCENE_MAX_COORD,
                   false, &fit))
        return false;
    if (!path == !asset)
        return sj_fail(o->c, o->path, "expected exactly one of path, asset");
    if (asset) {
        path = scene_asset_path(asset, buf, sizeof buf);
        if (!path)
            return sj_fail(o->c, o->path, "asset: %s", buf);
    } else if (path[0] != '/') {
        snprintf(buf, sizeof buf, "%s/%s", o->scene_dir, path);
        path = buf;
    }
    if (!mesh_load(o->b, path, fit, why, sizeof why)) {
        char key_path[300];
        sj_join_path(key_path, sizeof key_path, o->path,
                     asset ? "asset" : "path");
        return sj_fail(o->c, key_path, "cannot read mesh %s: %s", path, why);
    }
    return true;
}

typedef bool (*build_fn)(const object_ctx *o);

static const struct {
    const char *type;
    build_fn build;
} k_types[] = {
    {"plane", build_plane},   {"box", build_box},
    {"sphere", build_sphere}, {"cylinder", build_cylinder},
    {"torus", build_torus},   {"bowl", build_bowl},
    {"wedge", build_wedge},   {"mesh", build_mesh},
};

static bool parse_object(const sj_ctx *c, const cJSON *obj, int index,
                         const char *scene_dir, shape_builder *b,
                         scene_object *out, double *mesh_s)
{
    char path[64];
    snprintf(path, sizeof path, "objects[%d]", index);
    if (!cJSON_IsObject(obj))
        return sj_fail_got(c, path, obj, "expected an object");
    const char *type;
    static const float grey[3] = {DEFAULT_ALBEDO, DEFAULT_ALBEDO,
                                  DEFAULT_ALBEDO};
    if (!sj_string(c, obj, "type", path, true, &type) ||
        !sj_vec(c, obj, "albedo", path, false, 3, grey, 0, 1, out->albedo))
        return false;
    mat4 m;
    if (!parse_transform(c, obj, path, m))
        return false;
    object_ctx o = {c, obj, path, scene_dir, b};
    uint32_t first_vertex = b->mesh.vertex_count;
    out->first_index = b->mesh.index_count;
    for (size_t i = 0; i < sizeof k_types / sizeof k_types[0]; i++) {
        if (strcmp(type, k_types[i].type) != 0)
            continue;
        clock_t t0 = clock();
        if (!k_types[i].build(&o))
            return false;
        if (k_types[i].build == build_mesh)
            *mesh_s += (double)(clock() - t0) / CLOCKS_PER_SEC;
        if (b->failed)
            return sj_fail(c, path, "out of memory while tessellating");
        transform_vertices(&b->mesh, first_vertex, m);
        if (!check_vertices(c, path, &b->mesh, first_vertex))
            return false;
        out->index_count = b->mesh.index_count - out->first_index;
        /* a file of lines or points: said here, where the object is named */
        if (k_types[i].build == build_mesh && out->index_count == 0)
            return sj_fail(c, path,
                           "expected a mesh with at least one triangle, got "
                           "none (only lines or points)");
        if (b->mesh.index_count / 3 > SCENE_MAX_TRIANGLES)
            return sj_fail(c, path,
                           "expected at most %u triangles in the scene, got "
                           "%u so far",
                           SCENE_MAX_TRIANGLES, b->mesh.index_count / 3);
        return true;
    }
    char type_path[300];
    sj_join_path(type_path, sizeof type_path, path, "type");
    return sj_fail(c, type_path,
                   "expected plane, box, sphere, cylinder, torus, bowl, wedge "
                   "or mesh, got \"%s\"",
                   type);
}

static bool parse_objects(const sj_ctx *c, const cJSON *root,
                          const char *scene_dir, scene *s)
{
    const cJSON *arr = cJSON_GetObjectItemCaseSensitive(root, "objects");
    if (!arr)
        return sj_fail(c, "objects", "missing (expected a non-empty array)");
    if (!cJSON_IsArray(arr) || cJSON_GetArraySize(arr) == 0)
        return sj_fail_got(c, "objects", arr, "expected a non-empty array");
    int n = cJSON_GetArraySize(arr);
    s->objects = calloc((size_t)n, sizeof *s->objects);
    shape_builder b = {0};
    int i = 0;
    bool ok = s->objects != NULL;
    for (const cJSON *o = arr->child; ok && o; o = o->next, i++)
        ok = parse_object(c, o, i, scene_dir, &b, &s->objects[i],
                          &s->mesh_load_s);
    s->mesh = b.mesh;
    s->object_count = (uint32_t)i;
    if (ok && s->mesh.index_count == 0)
        return sj_fail(c, "objects", "expected at least one triangle");
    return ok;
}

static uint64_t fnv1a(uint64_t h, const void *data, size_t n)
{
    return util_fnv1a(h, data, n); /* the tools' one FNV-1a (util.h) */
}

/* Not over the camera path: a path added to a scene leaves its still-frame
 * references (keyed by this hash) valid. */
static uint64_t content_hash(const scene *s)
{
    uint64_t h = 0xcbf29ce484222325ull;
    h = fnv1a(h, s->mesh.positions, 3 * sizeof(float) * s->mesh.vertex_count);
    h = fnv1a(h, s->mesh.normals, 3 * sizeof(float) * s->mesh.vertex_count);
    h = fnv1a(h, s->mesh.indices, sizeof(uint32_t) * s->mesh.index_count);
    h = fnv1a(h, &s->camera, offsetof(scene_camera, projection));
    if (s->camera.projection == SCENE_ORTHOGRAPHIC) {
        h = fnv1a(h, &s->camera.projection, sizeof s->camera.projection);
        h = fnv1a(h, &s->camera.ortho_height, sizeof s->camera.ortho_height);
    }
    return fnv1a(h, &s->ao_radius, sizeof s->ao_radius);
}

bool scene_load_string(const char *name, const char *json, scene *out,
                       scene_error *err)
{
    static const char *const keys[] = {"camera", "camera_path", "ao", "objects",
                                       NULL};
    memset(out, 0, sizeof *out);
    sj_ctx c = {name, err};
    const char *end = NULL;
    cJSON *root = cJSON_ParseWithOpts(json, &end, false);
    const char *trailing = NULL;
    if (root && end) {
        end += strspn(end, " \t\r\n");
        if (*end) { /* text after the JSON value */
            trailing = end;
            cJSON_Delete(root);
            root = NULL;
        }
    }
    if (!root) {
        const char *at = trailing ? trailing : cJSON_GetErrorPtr();
        int line = 1;
        for (const char *p = json; at && p < at; p++)
            line += *p == '\n';
        int col = 1;
        for (const char *p = at; p && p > json && p[-1] != '\n'; p--)
            col++;
        snprintf(err->msg, sizeof err->msg, "%s: line %d, column %d: %s", name,
                 line, col,
                 trailing ? "invalid JSON (expected the end of the file after "
                            "the JSON value)"
                          : "invalid JSON");
        util_escape_controls(err->msg, sizeof err->msg);
        return false;
    }
    char dir_buf[1024];
    snprintf(dir_buf, sizeof dir_buf, "%s", name);
    const char *dir = dirname(dir_buf);
    bool ok =
        cJSON_IsObject(root)
            ? sj_check_tree(&c, root, "") && sj_only_keys(&c, root, "", keys)
            : sj_fail_got(&c, "(root)", root, "expected an object");
    ok = ok && scene_parse_camera(&c, root, &out->camera) &&
         scene_parse_path(&c, root, &out->camera, &out->path) &&
         parse_ao(&c, root, &out->ao_radius, out->ao_method,
                  sizeof out->ao_method) &&
         parse_objects(&c, root, dir, out);
    cJSON_Delete(root);
    if (!ok) {
        scene_free(out);
        return false;
    }
    snprintf(out->file, sizeof out->file, "%s", name);
    out->content_hash = content_hash(out);
    return true;
}

void scene_use_camera_at(scene *s, double t)
{
    scene_camera cam;
    scene_camera_at(s, t, &cam);
    scene_with_camera(s, &cam, s);
}

static char *read_fail(scene_error *err, const char *path, const char *what)
{
    snprintf(err->msg, sizeof err->msg, "%s: %s", path, what);
    util_escape_controls(err->msg, sizeof err->msg);
    return NULL;
}

char *scene_read_file(const char *path, scene_error *err)
{
    /* O_NONBLOCK: a FIFO must not block the open; then only a regular file
       is read (fstat on what was opened, no race). */
    int fd = open(path, O_RDONLY | O_NONBLOCK | O_CLOEXEC);
    if (fd < 0)
        return read_fail(err, path, "cannot open scene file");
    struct stat st;
    if (fstat(fd, &st) != 0 || !S_ISREG(st.st_mode)) {
        close(fd);
        return read_fail(err, path,
                         "cannot read scene file (expected a regular file)");
    }
    if (st.st_size > SCENE_MAX_FILE_BYTES) {
        close(fd);
        char what[128];
        snprintf(what, sizeof what,
                 "cannot read scene file (expected at most %ld bytes)",
                 SCENE_MAX_FILE_BYTES);
        return read_fail(err, path, what);
    }
    size_t n = (size_t)st.st_size, got = 0;
    char *text = malloc(n + 1);
    while (text && got < n) {
        ssize_t r = read(fd, text + got, n - got);
        if (r <= 0)
            break;
        got += (size_t)r;
    }
    close(fd);
    if (!text || got != n) {
        free(text);
        return read_fail(err, path, "cannot read scene file");
    }
    text[n] = '\0';
    const char *nul = memchr(text, '\0', n);
    if (nul) { /* cJSON would stop there and accept what follows */
        int line = 1, col = 1;
        for (const char *p = text; p < nul; p++) {
            col = *p == '\n' ? 1 : col + 1;
            line += *p == '\n';
        }
        snprintf(err->msg, sizeof err->msg,
                 "%s: line %d, column %d: invalid JSON (NUL byte; expected "
                 "text)",
                 path, line, col);
        util_escape_controls(err->msg, sizeof err->msg);
        free(text);
        return NULL;
    }
    return text;
}

bool scene_load(const char *path, scene *out, scene_error *err)
{
    memset(out, 0, sizeof *out);
    char *text = scene_read_file(path, err);
    if (!text)
        return false;
    bool ok = scene_load_string(path, text, out, err);
    free(text);
    return ok;
}

void scene_free(scene *s)
{
    free(s->mesh.positions);
    free(s->mesh.normals);
    free(s->mesh.indices);
    free(s->objects);
    scene_path_free(&s->path);
    memset(s, 0, sizeof *s);
}

void scene_with_camera(const scene *s, const scene_camera *cam, scene *out)
{
    if (out != s)
        *out = *s;
    out->camera = *cam;
    out->content_hash = content_hash(out);
}

void scene_with_radius(const scene *s, float radius, scene *out)
{
    if (out != s)
        *out = *s;
    out->ao_radius = radius;
    out->content_hash = content_hash(out);
}
