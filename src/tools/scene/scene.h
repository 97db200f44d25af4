/* scene.h - scenes for the curvao tools: JSON scene files, analytic shapes
 * tessellated into triangles, meshes through assimp, and the camera.
 *
 * What it does: scene_load() parses a scene file (schema in README.md),
 * tessellates every object in world space into one shared triangle list with
 * exact analytic per-vertex normals, and fills in the camera and AO radius.
 * The rasteriser and the ray-traced reference both draw exactly these
 * triangles, so they see the same surface.
 *
 * What it does not: no GL. Errors are reported as one line naming the file,
 * the JSON path and what was expected (scene_error); nothing is allocated on
 * failure.
 *
 * Conventions (docs/DESIGN.md section 1): world space is right-handed, y up.
 * Image rows are top row first everywhere in the tools; pixel (x, y) has its
 * centre at NDC ((2x+1)/W - 1, 1 - (2y+1)/H).
 */
#ifndef CURVAO_SCENE_H
#define CURVAO_SCENE_H

#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>

/* Documented bounds (README's scene schema), checked on the float stored:
 * every world coordinate and length (eye, target, translate, sizes, radii,
 * near/far, ao.radius, and each vertex after its transform) within
 * +-SCENE_MAX_COORD (far below what a float or Embree's ray checks
 * overflow); rotations within +-SCENE_MAX_ROTATE_DEG; one analytic shape at
 * most SCENE_MAX_SHAPE_TRIANGLES triangles (a 4096-segment sphere), the
 * whole scene at most SCENE_MAX_TRIANGLES. */
#define SCENE_MAX_COORD 1e12
/* The smallest ao.radius: the library's (curvao.h: desc.radius, like t_h,
 * in [1e-30, 1e30]), so that a scene every tool accepts is one the library
 * runs, not a cao_create failure (exit 1) after the output was begun. */
#define SCENE_MIN_AO_RADIUS 1e-30
#define SCENE_MAX_ROTATE_DEG 1e6
#define SCENE_MAX_SHAPE_TRIANGLES (1u << 24)
#define SCENE_MAX_TRIANGLES (1u << 26)
/* Scene files larger than this are refused before they are read. */
#define SCENE_MAX_FILE_BYTES (64l << 20)

typedef enum scene_projection {
    SCENE_PERSPECTIVE = 0,
    SCENE_ORTHOGRAPHIC, /* parallel rays along the view direction */
} scene_projection;

typedef struct scene_camera {
    float eye[3], target[3], up[3];
    float fov_y_deg;     /* vertical field of view, degrees, in (0, 180);
                            perspective only */
    float near_z, far_z; /* clip planes, 0 < near < far */
    /* Hashed only when orthographic (scene.c), so perspective scenes keep
       the content hash, and cached references, they had before. */
    scene_projection projection;
    float ortho_height; /* world-space height of the view volume */
} scene_camera;

/* One object's range in the shared triangle list. */
typedef struct scene_object {
    uint32_t first_index; /* into scene_mesh.indices */
    uint32_t index_count;
    float albedo[3];
} scene_object;

/* All objects, world space, indexed triangles. Vertices are never shared
 * between objects. */
typedef struct scene_mesh {
    float *positions;  /* 3 floats per vertex */
    float *normals;    /* 3 floats per vertex, unit */
    uint32_t *indices; /* 3 per triangle */
    uint32_t vertex_count;
    uint32_t index_count;
} scene_mesh;

/* A camera path (README's "camera_path"; scene_path.c): keyframes
 * interpolated by non-uniform Catmull-Rom, or an orbit. Bounds, checked on
 * the float stored: at most SCENE_PATH_MAX_KEYS keys, times and the orbit's
 * seconds within [0, SCENE_PATH_MAX_SECONDS], |turns| at most
 * SCENE_PATH_MAX_TURNS. */
#define SCENE_PATH_MAX_KEYS 1024
#define SCENE_PATH_MAX_SECONDS 1e6
#define SCENE_PATH_MAX_TURNS 1e4

typedef enum scene_path_kind {
    SCENE_PATH_NONE = 0,
    SCENE_PATH_KEYFRAMES,
    SCENE_PATH_ORBIT
} scene_path_kind;

typedef struct scene_path_key {
    float t; /* seconds, strictly increasing along the path */
    float eye[3], target[3];
} scene_path_key;

typedef struct scene_path {
    scene_path_kind kind;
    scene_path_key *keys; /* SCENE_PATH_KEYFRAMES: key_count >= 2 keys */
    uint32_t key_count;
    /* SCENE_PATH_ORBIT: eye = center + (radius sin a, height, radius cos a),
       a = start_deg + 360 turns t / seconds, looking at center */
    float center[3], radius, height, seconds, start_deg, turns;
} scene_path;

typedef struct scene {
    char file[1024];     /* the name it was loaded under */
    scene_camera camera; /* the still camera */
    scene_path path;     /* kind SCENE_PATH_NONE without "camera_path" */
    float ao_radius;     /* R, world units */
    char ao_method[160]; /* "ao.method": the method spec to render with when
                            none is given ("" if absent; saved by `view`) */
    scene_mesh mesh;
    scene_object *objects;
    uint32_t object_count;
    uint64_t content_hash; /* FNV-1a over triangles, camera and R (not the
                              path: still-frame references stay valid) */
    double mesh_load_s;    /* seconds spent in assimp */
} scene;

typedef struct scene_error {
    char msg[1024];
} scene_error;

/* Loads and tessellates. On failure returns false, fills err (one line:
 * "FILE: JSON.PATH: what was expected") and leaves *out zeroed. */
bool scene_load(const char *path, scene *out, scene_error *err);
/* The text of a scene file, as scene_load reads it: a regular file of at
 * most SCENE_MAX_FILE_BYTES with no NUL byte, NUL-terminated; the caller
 * frees it. NULL with err filled on failure. */
char *scene_read_file(const char *path, scene_error *err);
/* Parses from a string; name is used in messages and to resolve relative
 * mesh paths (its directory). */
bool scene_load_string(const char *name, const char *json, scene *out,
                       scene_error *err);
void scene_free(scene *s);
/* A view of s (sharing its mesh and objects: never scene_free it) seen
 * from cam, with the content hash that camera gives: one frame of a path,
 * for the reference and its cache. */
void scene_with_camera(const scene *s, const scene_camera *cam, scene *out);
/* The same with AO radius R (sharing the mesh and objects) and the content
 * hash that R gives, so that a reference traced at R is cached under its
 * own key (the bench's radius sweep). */
void scene_with_radius(const scene *s, float radius, scene *out);

/* Whether the scene has a "camera_path". */
bool scene_has_path(const scene *s);
/* The path's length in seconds; 0 without a path. */
double scene_path_duration(const scene *s);
/* The camera at scene time t seconds, t clamped to [0, duration] (before a
 * first key at t > 0: the first key's camera); fov/near/far/up are the still
 * camera's. Without a path: s->camera. */
void scene_camera_at(const scene *s, double t, scene_camera *out);
/* Makes the camera at t the scene's camera and re-hashes content_hash, so
 * that what is keyed by the hash (the reference cache) sees this frame's
 * camera, not the still one. */
void scene_use_camera_at(scene *s, double t);

/* Column-major 4x4 matrices (cglm layout), OpenGL clip conventions. */
void scene_view_matrix(const scene_camera *cam, float out[16]);
void scene_proj_matrix(const scene_camera *cam, int width, int height,
                       float out[16]);

/* The mesh assets shipped by name ("dragon", "dragon-res2", "suzanne",
 * "suzanne-subdiv"): resolves to a file path, or NULL with a message that
 * says how to fetch it. */
const char *scene_asset_path(const char *name, char *buf, size_t n);

#endif
