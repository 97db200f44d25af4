/* test_scene_errors.c - every kind of bad scene file gets one line naming the
 * file, the JSON path and what was expected; the CLI exits with 2 and
 * writes nothing. */
#include "pipeline.h"
#include "scene.h"

#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <cmocka.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#define CAMERA "\"camera\": {\"eye\": [0,1,3], \"target\": [0,0,0]}"
#define AO "\"ao\": {\"radius\": 0.5}"
#define PLANE "{\"type\": \"plane\", \"size\": [4,4]}"

typedef struct bad_case {
    const char *json;
    const char *path_in_message; /* the JSON path the message must name */
    const char *what;            /* and a word of what was expected */
} bad_case;

static const bad_case k_cases[] = {
    {"{" CAMERA ", " AO ", \"objects\": [" PLANE "], \"lights\": []}", "lights",
     "unknown key"},
    {"{\"camera\": {\"eye\": [0,1,3], \"target\": [0,0,0], \"fov\": 40}, " AO
     ", \"objects\": [" PLANE "]}",
     "camera.fov", "unknown key"},
    {"{" CAMERA ", " AO
     ", \"objects\": [{\"type\": \"sphere\", \"radius\": 1, \"colour\": 1}]}",
     "objects[0].colour", "unknown key"},
    {"{" CAMERA ", " AO ", \"objects\": [{\"type\": \"sphere\", \"radius\": 1, "
     "\"transform\": {\"move\": [1,0,0]}}]}",
     "objects[0].transform.move", "unknown key"},
    {"{\"camera\": {\"eye\": \"here\", \"target\": [0,0,0]}, " AO
     ", \"objects\": [" PLANE "]}",
     "camera.eye", "expected an array of 3 numbers, got \"here\""},
    {"{" CAMERA ", \"ao\": {\"radius\": \"big\"}, \"objects\": [" PLANE "]}",
     "ao.radius", "expected a number, got \"big\""},
    {"{" CAMERA ", " AO
     ", \"objects\": [{\"type\": \"sphere\", \"radius\": -1}]}",
     "objects[0].radius", "expected a finite number > 0, got -1"},
    {"{" CAMERA ", \"ao\": {\"radius\": -0.5}, \"objects\": [" PLANE "]}",
     "ao.radius", "expected a finite number >= 1e-30, got -0.5"},
    {"{" CAMERA
     ", \"ao\": {\"radius\": 0.5, \"method\": 3}, \"objects\": [" PLANE "]}",
     "ao.method", "expected a string, got 3"},
    {"{\"camera\": {\"eye\": [0,1,3], \"target\": [0,0,0], \"fov_y_deg\": "
     "180}, " AO ", \"objects\": [" PLANE "]}",
     "camera.fov_y_deg", "(0, 180)"},
    {"{\"camera\": {\"eye\": [0,1,3], \"target\": [0,0,0], \"fov_y_deg\": "
     "0}, " AO ", \"objects\": [" PLANE "]}",
     "camera.fov_y_deg", "(0, 180), got 0"},
    {"{\"camera\": {\"eye\": [0,1,3], \"target\": [0,0,0], \"near\": 5, "
     "\"far\": 5}, " AO ", \"objects\": [" PLANE "]}",
     "camera.near", "near < far"},
    {"{" CAMERA ", " AO ", \"objects\": [{\"type\": \"mesh\", \"path\": "
     "\"/nonexistent/bunny.ply\"}]}",
     "objects[0].path", "cannot read mesh /nonexistent/bunny.ply"},
    {"{" CAMERA ", " AO ", \"objects\": [{\"type\": \"teapot\"}]}",
     "objects[0].type", "expected plane, box"},
    {"{" CAMERA ", " AO ", \"objects\": []}", "objects",
     "expected a non-empty array"},
    {"{" CAMERA ", " AO "}", "objects", "missing (expected a non-empty array)"},
    {"{" CAMERA ", " AO ", \"objects\": {\"type\": \"plane\"}}", "objects",
     "expected a non-empty array, got an object"},
    {"{" CAMERA ", " AO ", \"objects\": [" PLANE ", [1, 2]]}", "objects[1]",
     "expected an object, got an array of 2"},
    {"{\"camera\": {\"eye\": [0, \"1\", 3], \"target\": [0,0,0]}, " AO
     ", \"objects\": [" PLANE "]}",
     "camera.eye", "element 1: expected a finite number, got \"1\""},
    {"{" CAMERA ", " AO
     ", \"objects\": [{\"type\": \"sphere\", \"radius\": 1, \"inside\": 1}]}",
     "objects[0].inside", "expected true or false, got 1"},
    {"{" CAMERA ", " AO ", \"objects\": [{\"type\": \"sphere\", \"radius\": 1, "
     "\"segments\": 6.5}]}",
     "objects[0].segments", "expected an integer in [4, 4096], got 6.5"},
    {"{" CAMERA ", " AO ", \"objects\": [{\"type\": \"sphere\", \"radius\": 1, "
     "\"segments\": \"a string much longer than forty characters, cut\"}]}",
     "objects[0].segments",
     "got \"a string much longer than forty characte...\""},
    {"[1, 2, 3]", "(root)", "expected an object, got an array of 3"},
    {"{" AO ", \"objects\": [" PLANE "]}", "camera", "missing"},
    {"{" CAMERA ", " AO ", \"objects\": [" PLANE ",]}", "line 1, column",
     "invalid JSON"},
    {"{\"camera\": {\"eye\": [0,1,3], \"target\": [0,0,0], \"fov_y_deg\": "
     "190}, " AO ", \"objects\": [" PLANE "]}",
     "camera.fov_y_deg", "(0, 180), got 190"},
    {"{" CAMERA ", \"camera_path\": {\"orbit\": {\"center\": [0,0,0], "
     "\"radius\": 0, \"height\": 1, \"seconds\": 4}}, " AO
     ", \"objects\": [" PLANE "]}",
     "camera_path.orbit.radius", "expected a finite number > 0, got 0"},
    /* ao.method is a method spec, checked as every tool loads the scene
       (pipe_load_scene): a bad value, a key given twice, an empty list
       after ':' and an empty item. */
    {"{" CAMERA ", \"ao\": {\"radius\": 0.5, \"method\": "
     "\"gtao:slices=99\"}, \"objects\": [" PLANE "]}",
     "ao.method", "\"gtao:slices=99\": slices: expected an integer 1..64"},
    {"{" CAMERA ", \"ao\": {\"radius\": 0.5, \"method\": "
     "\"curv:steps=6,steps=8\"}, \"objects\": [" PLANE "]}",
     "ao.method", "steps: given twice (steps=6, then steps=8"},
    {"{" CAMERA ", \"ao\": {\"radius\": 0.5, \"method\": \"curv:\"}, "
     "\"objects\": [" PLANE "]}",
     "ao.method", "\"curv:\": expected key=value after ':'"},
    {"{" CAMERA ", \"ao\": {\"radius\": 0.5, \"method\": "
     "\"curv:steps=6,\"}, \"objects\": [" PLANE "]}",
     "ao.method", "setting 2 is empty"},
    {"{" CAMERA ", \"ao\": {\"radius\": 0.5, \"method\": \"nope\"}, "
     "\"objects\": [" PLANE "]}",
     "ao.method", "unknown method \"nope\""},
};

static void test_messages_name_file_path_and_expectation(void **state)
{
    (void)state;
    for (size_t i = 0; i < sizeof k_cases / sizeof k_cases[0]; i++) {
        scene s;
        scene_error e = {{0}};
        bool ok = scene_load_string("bad.json", k_cases[i].json, &s, &e);
        if (ok && !pipe_check_scene_method(&s, "bad.json", &e)) {
            scene_free(&s); /* as pipe_load_scene does */
            memset(&s, 0, sizeof s);
            ok = false;
        }
        printf("case %zu: %s\n", i, e.msg);
        assert_false(ok);
        assert_non_null(strstr(e.msg, "bad.json: "));
        assert_non_null(strstr(e.msg, k_cases[i].path_in_message));
        assert_non_null(strstr(e.msg, k_cases[i].what));
        assert_null(strchr(e.msg, '\n'));
        assert_null(s.mesh.positions); /* nothing left allocated */
    }
}

static void test_missing_file(void **state)
{
    (void)state;
    scene s;
    scene_error e;
    assert_false(scene_load("/nonexistent/scene.json", &s, &e));
    assert_non_null(strstr(e.msg, "/nonexistent/scene.json: cannot open"));
}

/* A mesh file that assimp reads but that holds no triangle (an OBJ of one
   line) is named by its object, beside a floor that would draw. */
static void test_mesh_without_triangles(void **state)
{
    (void)state;
    char dir[] = "/tmp/curvao-lines-XXXXXX", obj[512], json[1024];
    assert_non_null(mkdtemp(dir));
    snprintf(obj, sizeof obj, "%s/line.obj", dir);
    FILE *f = fopen(obj, "w");
    assert_non_null(f);
    fputs("v 0 0 0\nv 1 0 0\nv 0 1 0\nl 1 2\nl 2 3\n", f);
    assert_int_equal(fclose(f), 0);
    snprintf(json, sizeof json,
             "{" CAMERA ", " AO ", \"objects\": [" PLANE
             ", {\"type\": \"mesh\", \"path\": \"%s\"}]}",
             obj);
    scene s;
    scene_error e = {{0}};
    bool ok = scene_load_string("lines.json", json, &s, &e);
    printf("%s\n", e.msg);
    remove(obj);
    rmdir(dir);
    assert_false(ok);
    assert_non_null(strstr(e.msg, "lines.json: objects[1]: expected a mesh "
                                  "with at least one triangle, got none"));
}

static int run_cli(const char *scene_path, const char *out_dir)
{
    char cmd[4096];
    snprintf(cmd, sizeof cmd,
             "'%s' render --scene '%s' --out '%s' --size 64x64 2>/dev/null",
             CURVAO_CLI_PATH, scene_path, out_dir);
    int status = system(cmd);
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

static void test_cli_exits_2_and_writes_nothing(void **state)
{
    (void)state;
    char dir[] = "/tmp/curvao-bad-XXXXXX";
    assert_non_null(mkdtemp(dir));
    for (size_t i = 0; i < sizeof k_cases / sizeof k_cases[0]; i++) {
        char scene_path[256], out[256];
        snprintf(scene_path, sizeof scene_path, "%s/bad%zu.json", dir, i);
        snprintf(out, sizeof out, "%s/out%zu", dir, i);
        FILE *f = fopen(scene_path, "w");
        assert_non_null(f);
        fputs(k_cases[i].json, f);
        fclose(f);
        assert_int_equal(run_cli(scene_path, out), 2);
        struct stat st;
        assert_int_not_equal(stat(out, &st), 0); /* no output directory */
        unlink(scene_path);
    }
    char out[256];
    snprintf(out, sizeof out, "%s/out-missing", dir);
    assert_int_equal(run_cli("/nonexistent/scene.json", out), 2);
    rmdir(dir);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_messages_name_file_path_and_expectation),
        cmocka_unit_test(test_missing_file),
        cmocka_unit_test(test_mesh_without_triangles),
        cmocka_unit_test(test_cli_exits_2_and_writes_nothing),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
