/* fuzz_scene.c - libFuzzer target: scene JSON text -> scene_load_string ->
 * the camera path sampled -> scene_free. The input is any bytes; it is
 * handed to the parser as a NUL-terminated string (so text after an embedded
 * NUL is what the parser would see from a file too: scene_load reads the file
 * into such a string).
 *
 * Meshes: mesh_load is wrapped at link time (-Wl,--wrap=mesh_load, see
 * fuzz/CMakeLists.txt); __wrap_mesh_load below never touches the file
 * system or assimp. It refuses a path containing "fail" (the error path of
 * build_mesh) and otherwise appends a tetrahedron honouring fit, as the real
 * loader would a tiny mesh. Asset names still resolve through
 * scene_asset_path, which only builds a path. */
#include "mesh_load.h"
#include "scene.h"

#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

bool __wrap_mesh_load(shape_builder *b, const char *path, float fit, char *why,
                      size_t whylen);

bool __wrap_mesh_load(shape_builder *b, const char *path, float fit, char *why,
                      size_t whylen)
{
    if (strstr(path, "fail")) {
        snprintf(why, whylen, "fuzz stub: refused");
        return false;
    }
    float s = fit > 0 ? fit * 0.5f : 1.0f;
    static const float k_p[4][3] = {
        {1, 1, 1}, {1, -1, -1}, {-1, 1, -1}, {-1, -1, 1}};
    uint32_t v[4];
    for (int i = 0; i < 4; i++) {
        const float p[3] = {k_p[i][0] * s, k_p[i][1] * s, k_p[i][2] * s};
        const float n[3] = {k_p[i][0] * 0.57735027f, k_p[i][1] * 0.57735027f,
                            k_p[i][2] * 0.57735027f};
        v[i] = shape_vertex(b, p, n);
    }
    shape_triangle(b, v[0], v[1], v[2]);
    shape_triangle(b, v[0], v[3], v[1]);
    shape_triangle(b, v[0], v[2], v[3]);
    shape_triangle(b, v[1], v[3], v[2]);
    return true;
}

/* A loaded camera path is evaluated too, under the sanitizers, before and
 * past its ends included: every camera on it must be finite. */
static void sample_path(const scene *s)
{
    double d = scene_path_duration(s);
    for (int i = -1; i <= 17; i++) {
        scene_camera c;
        scene_camera_at(s, d * i / 16.0, &c);
        for (int k = 0; k < 3; k++)
            if (!isfinite(c.eye[k]) || !isfinite(c.target[k]))
                abort();
    }
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    char *text = malloc(size + 1);
    if (!text)
        return 0;
    memcpy(text, data, size);
    text[size] = '\0';
    scene s;
    scene_error err;
    /* A directory that does not exist: relative mesh paths resolve under it. */
    if (scene_load_string("/nonexistent/fuzz/scene.json", text, &s, &err)) {
        sample_path(&s);
        scene_free(&s);
    } else if (memchr(err.msg, '\0', sizeof err.msg) == NULL)
        abort(); /* the one-line message must be terminated */
    free(text);
    return 0;
}
