/* test_hostile_scene.c - hostile input to the scene reader and the render /
 * reference command lines (issue 15): broken meshes, numbers that overflow
 * or underflow a float, tessellation that would run away, sloppy JSON,
 * files that are not files, and out-of-range options. Each gets one line
 * naming the file or option, what was expected, no crash, and from the CLI
 * exit 2 with nothing written. Every input is generated here. */
#include "scene.h"

#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <cmocka.h>
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#define CAMERA "\"camera\": {\"eye\": [0,1,3], \"target\": [0,0,0]}"
#define AO "\"ao\": {\"radius\": 0.5}"
#define PLANE "{\"type\": \"plane\", \"size\": [4,4]}"
#define SCENE_WITH(obj) "{" CAMERA ", " AO ", \"objects\": [" obj "]}"

static char g_dir[] = "/tmp/curvao-hostile-XXXXXX";

static int setup(void **state)
{
    (void)state;
    return mkdtemp(g_dir) ? 0 : -1;
}

static int teardown(void **state)
{
    (void)state;
    char cmd[256];
    snprintf(cmd, sizeof cmd, "rm -rf '%s'", g_dir);
    return system(cmd) == 0 ? 0 : -1;
}

/* One printable line: no newline, no escape or other control byte. */
static void assert_one_printable_line(const char *msg)
{
    for (const unsigned char *p = (const unsigned char *)msg; *p; p++)
        assert_true(*p >= 0x20 && *p != 0x7f);
}

static void expect_refused(const char *json, const char *path, const char *what)
{
    scene s;
    scene_error e = {{0}};
    bool ok = scene_load_string("hostile.json", json, &s, &e);
    printf("  %s\n", e.msg);
    assert_false(ok);
    assert_non_null(strstr(e.msg, "hostile.json: "));
    assert_non_null(strstr(e.msg, path));
    assert_non_null(strstr(e.msg, what));
    assert_one_printable_line(e.msg);
    assert_null(s.mesh.positions);
}

static void write_file(const char *path, const void *data, size_t n)
{
    FILE *f = fopen(path, "wb");
    assert_non_null(f);
    assert_int_equal(fwrite(data, 1, n, f), n);
    fclose(f);
}

/* A scene with one mesh object at an absolute path; refused naming it. */
static void expect_mesh_refused(const char *mesh_path, const char *what)
{
    char json[2048];
    snprintf(json, sizeof json,
             "{" CAMERA ", " AO
             ", \"objects\": [{\"type\": \"mesh\", \"path\": \"%s\"}]}",
             mesh_path);
    expect_refused(json, mesh_path, what);
}

#define PLY_HEADER(nv, nf)                                                     \
    "ply\nformat ascii 1.0\nelement vertex " #nv "\nproperty float x\n"        \
    "property float y\nproperty float z\nelement face " #nf "\n"               \
    "property list uchar int vertex_indices\nend_header\n"

static const char k_good_ply[] = PLY_HEADER(4, 2) "0 0 0\n1 0 0\n1 1 0\n0 1 0\n"
                                                  "3 0 1 2\n3 0 2 3\n";

static void test_mesh_good_ply_loads(void **state)
{
    (void)state; /* the control: the same kind of file, well formed */
    char path[256], json[1024];
    snprintf(path, sizeof path, "%s/good.ply", g_dir);
    write_file(path, k_good_ply, strlen(k_good_ply));
    snprintf(json, sizeof json,
             "{" CAMERA ", " AO
             ", \"objects\": [{\"type\": \"mesh\", \"path\": \"%s\"}]}",
             path);
    scene s;
    scene_error e = {{0}};
    assert_true(scene_load_string("good.json", json, &s, &e));
    assert_int_equal(s.mesh.index_count, 6);
    scene_free(&s);
}

static void test_mesh_truncated_and_empty_gz(void **state)
{
    (void)state;
    /* A PLY big enough that half its gzip stream is cut mid-deflate. */
    char ply[256], gz[256], cmd[1024];
    snprintf(ply, sizeof ply, "%s/big.ply", g_dir);
    snprintf(gz, sizeof gz, "%s/big.ply.gz", g_dir);
    FILE *f = fopen(ply, "w");
    assert_non_null(f);
    fprintf(f, "ply\nformat ascii 1.0\nelement vertex 3000\nproperty float x\n"
               "property float y\nproperty float z\nelement face 1000\n"
               "property list uchar int vertex_indices\nend_header\n");
    for (int i = 0; i < 3000; i++)
        fprintf(f, "%d.%d %d 0.%d\n", i, i * 7 % 1000, i % 13, i * 31 % 977);
    for (int i = 0; i < 1000; i++)
        fprintf(f, "3 %d %d %d\n", 3 * i, 3 * i + 1, 3 * i + 2);
    fclose(f);
    snprintf(cmd, sizeof cmd, "gzip -nc '%s' > '%s'", ply, gz);
    assert_int_equal(system(cmd), 0);
    struct stat st;
    assert_int_equal(stat(gz, &st), 0);
    assert_int_equal(truncate(gz, st.st_size / 2), 0);
    expect_mesh_refused(gz, "truncated");

    char empty[256];
    snprintf(empty, sizeof empty, "%s/empty.ply.gz", g_dir);
    write_file(empty, "", 0);
    expect_mesh_refused(empty, "empty file");
    snprintf(empty, sizeof empty, "%s/empty.ply", g_dir);
    write_file(empty, "", 0);
    expect_mesh_refused(empty, "empty file");
}

static void test_mesh_face_index_out_of_range(void **state)
{
    (void)state;
    static const char *const bodies[] = {
        PLY_HEADER(3, 1) "0 0 0\n1 0 0\n0 1 0\n3 0 1 1000000\n",
        PLY_HEADER(3, 1) "0 0 0\n1 0 0\n0 1 0\n3 0 -7 2\n",
    };
    for (int i = 0; i < 2; i++) {
        char path[256];
        snprintf(path, sizeof path, "%s/badindex%d.ply", g_dir, i);
        write_file(path, bodies[i], strlen(bodies[i]));
        expect_mesh_refused(path, "cannot read mesh");
    }
}

/* Binary little-endian PLY, 3 vertices with one coordinate non-finite. */
static void test_mesh_nonfinite_positions(void **state)
{
    (void)state;
    static const char header[] =
        "ply\nformat binary_little_endian 1.0\nelement vertex 3\n"
        "property float x\nproperty float y\nproperty float z\n"
        "element face 1\nproperty list uchar int vertex_indices\nend_header\n";
    const float bad[2] = {NAN, INFINITY};
    for (int i = 0; i < 2; i++) {
        unsigned char buf[512];
        size_t n = strlen(header);
        memcpy(buf, header, n);
        float v[9] = {0, 0, 0, 1, 0, 0, 0, 1, 0};
        v[4] = bad[i];
        memcpy(buf + n, v, sizeof v);
        n += sizeof v;
        buf[n++] = 3;
        int32_t idx[3] = {0, 1, 2};
        memcpy(buf + n, idx, sizeof idx);
        n += sizeof idx;
        char path[256];
        snprintf(path, sizeof path, "%s/nonfinite%d.ply", g_dir, i);
        write_file(path, buf, n);
        expect_mesh_refused(path, "finite");
    }
}

/* The same with a NaN normal given by the file (not one assimp makes). */
static void test_mesh_nonfinite_normals(void **state)
{
    (void)state;
    static const char header[] =
        "ply\nformat binary_little_endian 1.0\nelement vertex 3\n"
        "property float x\nproperty float y\nproperty float z\n"
        "property float nx\nproperty float ny\nproperty float nz\n"
        "element face 1\nproperty list uchar int vertex_indices\nend_header\n";
    unsigned char buf[512];
    size_t n = strlen(header);
    memcpy(buf, header, n);
    float v[18] = {0, 0, 0, 0, 0, 1, 1, 0, 0, 0, 0, 1, 0, 1, 0, 0, 0, 1};
    v[10] = NAN;
    memcpy(buf + n, v, sizeof v);
    n += sizeof v;
    buf[n++] = 3;
    int32_t idx[3] = {0, 1, 2};
    memcpy(buf + n, idx, sizeof idx);
    n += sizeof idx;
    char path[256];
    snprintf(path, sizeof path, "%s/nannormal.ply", g_dir);
    write_file(path, buf, n);
    expect_mesh_refused(path, "finite normal");
}

static void test_numbers_checked_as_floats(void **state)
{
    (void)state;
    expect_refused("{\"camera\": {\"eye\": [3e38,0,0], \"target\": "
                   "[-3e38,0,0]}, " AO ", \"objects\": [" PLANE "]}",
                   "camera.eye", "1e+12");
    expect_refused(
        "{\"camera\": {\"eye\": [1e39,0,0], \"target\": [0,0,0]}, " AO
        ", \"objects\": [" PLANE "]}",
        "camera.eye", "32-bit float");
    expect_refused(SCENE_WITH("{\"type\": \"plane\", \"size\": [4,4], "
                              "\"transform\": {\"translate\": [1e39,0,0]}}"),
                   "objects[0].transform.translate", "element 0");
    expect_refused(SCENE_WITH("{\"type\": \"plane\", \"size\": [1e39,4]}"),
                   "objects[0].size", "element 0");
    expect_refused(SCENE_WITH("{\"type\": \"plane\", \"size\": [4,4], "
                              "\"albedo\": [1e39,0.5,0.5]}"),
                   "objects[0].albedo", "[0, 1]");
    expect_refused(SCENE_WITH("{\"type\": \"plane\", \"size\": [4,4], "
                              "\"albedo\": [0.5,-0.5,0.5]}"),
                   "objects[0].albedo", "element 1");
    expect_refused(SCENE_WITH("{\"type\": \"sphere\", \"radius\": 1e39}"),
                   "objects[0].radius", "got 1e+39");
    expect_refused(SCENE_WITH("{\"type\": \"sphere\", \"radius\": 1e-46}"),
                   "objects[0].radius", "32-bit float");
    expect_refused("{" CAMERA ", \"ao\": {\"radius\": 1e-46}, \"objects\": "
                   "[" PLANE "]}",
                   "ao.radius", "32-bit float");
    expect_refused("{\"camera\": {\"eye\": [0,1,3], \"target\": [0,0,0], "
                   "\"near\": 1e-46}, " AO ", \"objects\": [" PLANE "]}",
                   "camera.near", "32-bit float");
    /* a subnormal field of view is named as such, not as ">= -1e30" */
    expect_refused("{\"camera\": {\"eye\": [0,1,3], \"target\": [0,0,0], "
                   "\"fov_y_deg\": 1e-40}, " AO ", \"objects\": [" PLANE "]}",
                   "camera.fov_y_deg", "not representable as a 32-bit float");
    /* a normal float, but below the library's range for R (curvao.h), which
       cao_create would refuse after the output was begun (exit 1) */
    expect_refused("{" CAMERA ", \"ao\": {\"radius\": 1e-31}, \"objects\": "
                   "[" PLANE "]}",
                   "ao.radius", ">= 1e-30");
    /* derived: each coordinate in range, the products not */
    expect_refused(SCENE_WITH("{\"type\": \"plane\", \"size\": [1e12,1e12], "
                              "\"transform\": {\"scale\": 1e12}}"),
                   "objects[0]", "world positions within");
    expect_refused("{\"camera\": {\"eye\": [1e12,1e12,1e12], \"target\": "
                   "[1e12,1e12,1e12]}, " AO ", \"objects\": [" PLANE "]}",
                   "camera", "eye != target");
}

static void test_tessellation_bounded(void **state)
{
    (void)state;
    expect_refused(SCENE_WITH("{\"type\": \"cylinder\", \"radius\": 1e-30, "
                              "\"height\": 1e12}"),
                   "objects[0]", "at most 16777216 triangles");
    expect_refused(SCENE_WITH("{\"type\": \"cylinder\", \"radius\": 1e-3, "
                              "\"height\": 1e3, \"segments\": 4096}"),
                   "objects[0]", "at most 16777216 triangles");
}

static void test_json_strictness(void **state)
{
    (void)state;
    expect_refused(SCENE_WITH(PLANE) " trailing", "line 1, column",
                   "expected the end of the file");
    expect_refused(SCENE_WITH(PLANE) "{}", "line 1, column",
                   "expected the end of the file");
    expect_refused("{" CAMERA ", " CAMERA ", " AO ", \"objects\": [" PLANE "]}",
                   "hostile.json: camera: ", "duplicate key");
    expect_refused(SCENE_WITH("{\"type\": \"sphere\", \"radius\": 1, "
                              "\"radius\": 2}"),
                   "objects[0].radius", "duplicate key");
    expect_refused(SCENE_WITH("{\"type\": \"plane\", \"size\": [4,4], "
                              "\"transform\": {\"scale\": 1, \"scale\": 2}}"),
                   "objects[0].transform.scale", "duplicate key");
    /* a huge object is refused quickly (no quadratic duplicate scan) */
    size_t cap = 4u << 20, n = 0;
    char *big = malloc(cap);
    assert_non_null(big);
    n += (size_t)snprintf(
        big, cap, "{" CAMERA ", " AO ", \"objects\": [" PLANE "], \"x\": {");
    for (int i = 0; i < 200000; i++)
        n += (size_t)snprintf(big + n, cap - n, "%s\"k%d\": 0", i ? ", " : "",
                              i);
    snprintf(big + n, cap - n, "}}");
    expect_refused(big, "x", "unknown key");
    free(big);
    /* control characters in keys are printed escaped, never raw */
    expect_refused("{" CAMERA ", " AO ", \"objects\": [" PLANE
                   "], \"a\\nb\": 1}",
                   "a\\nb", "unknown key");
    expect_refused("{" CAMERA ", " AO ", \"objects\": [" PLANE
                   "], \"\\u001b[31mred\": 1}",
                   "\\x1b[31mred", "unknown key");
}

static void test_scene_file_not_text_or_not_regular(void **state)
{
    (void)state;
    char path[256];
    static const char with_nul[] = SCENE_WITH(PLANE) "\n\0 garbage";
    snprintf(path, sizeof path, "%s/nul.json", g_dir);
    write_file(path, with_nul, sizeof with_nul - 1);
    scene s;
    scene_error e = {{0}};
    assert_false(scene_load(path, &s, &e));
    printf("  %s\n", e.msg);
    assert_non_null(strstr(e.msg, "line 2, column 1"));
    assert_non_null(strstr(e.msg, "NUL"));

    snprintf(path, sizeof path, "%s/fifo.json", g_dir);
    assert_int_equal(mkfifo(path, 0600), 0);
    alarm(20); /* a hang is a failure, not a stuck test */
    assert_false(scene_load(path, &s, &e));
    alarm(0);
    printf("  %s\n", e.msg);
    assert_non_null(strstr(e.msg, path));
    assert_non_null(strstr(e.msg, "regular file"));

    assert_false(scene_load(g_dir, &s, &e)); /* a directory */
    assert_non_null(strstr(e.msg, "regular file"));
}

/* The CLI: exit 2, nothing written (no output directory). */
static int run(const char *args)
{
    char cmd[8192];
    snprintf(cmd, sizeof cmd, "'%s' %s 2>'%s/stderr.txt'", CURVAO_CLI_PATH,
             args, g_dir);
    int status = system(cmd);
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

/* cmd on a scene of this text: exit 2, word in the message, no output. */
static void expect_cli_refused_in(const char *json, const char *cmd,
                                  const char *opts, const char *word)
{
    char scene_path[256], out[256], args[6144], msg[1024] = "";
    snprintf(scene_path, sizeof scene_path, "%s/custom.json", g_dir);
    write_file(scene_path, json, strlen(json));
    snprintf(out, sizeof out, "%s/out", g_dir);
    snprintf(args, sizeof args, "%s --scene '%s' --size 16x16 --out '%s' %s",
             cmd, scene_path, out, opts);
    int rc = run(args);
    char err_path[300];
    snprintf(err_path, sizeof err_path, "%s/stderr.txt", g_dir);
    FILE *f = fopen(err_path, "r");
    if (f) {
        if (!fgets(msg, sizeof msg, f))
            msg[0] = '\0';
        fclose(f);
    }
    printf("  %s %s -> %d: %s", cmd, opts, rc, msg);
    assert_int_equal(rc, 2);
    assert_non_null(strstr(msg, word));
    struct stat st;
    assert_int_not_equal(stat(out, &st), 0);
}

static void expect_cli_refused(const char *cmd, const char *opts,
                               const char *word)
{
    expect_cli_refused_in(SCENE_WITH(PLANE), cmd, opts, word);
}

static void test_cli_options_bounded(void **state)
{
    (void)state;
    expect_cli_refused("render", "--size 4294967297x1", "--size");
    expect_cli_refused("render", "--size 64x36junk", "16384");
    expect_cli_refused("render", "--size ' 64x36'", "--size");
    expect_cli_refused("reference", "--size 64x-36", "--size");
    expect_cli_refused("reference", "--spp 4294967297", "1048576");
    expect_cli_refused("reference", "--spp 1048577", "1048576");
    expect_cli_refused("reference", "--spp ''", "--spp");
    expect_cli_refused("reference", "--seed -1", "--seed");
    expect_cli_refused("reference", "--seed 4294967296", "--seed");
    expect_cli_refused("reference", "--target-stderr inf", "--target-stderr");
    expect_cli_refused("reference", "--threads 99999999999", "--threads");
}

/* The control beside a refusal: render of the last custom.json (what
   expect_cli_refused_in wrote) with method into g_dir/out_name exits 0 and
   writes its output. */
static void expect_cli_renders(const char *out_name, const char *method)
{
    char scene_path[256], out[256], args[2048];
    snprintf(scene_path, sizeof scene_path, "%s/custom.json", g_dir);
    snprintf(out, sizeof out, "%s/%s", g_dir, out_name);
    snprintf(args, sizeof args,
             "render --scene '%s' --size 16x16 --out '%s' --method %s",
             scene_path, out, method);
    assert_int_equal(run(args), 0);
    struct stat st;
    assert_int_equal(stat(out, &st), 0);
}

/* Method specs: a key given twice, an empty list after ':' and empty
 * items are refused as ambiguous, by render and bench alike; the control
 * (the same keys once each) runs. */
static void test_cli_method_spec_strict(void **state)
{
    (void)state;
    static const char *const cmds[] = {"render", "bench --quick"};
    for (int i = 0; i < 2; i++) {
        expect_cli_refused(cmds[i], "--method curv:steps=6,steps=8",
                           "--method curv:steps=6,steps=8: steps: given "
                           "twice (steps=6, then steps=8");
        expect_cli_refused(cmds[i], "--method curv:",
                           "--method curv:: expected key=value after ':'");
        expect_cli_refused(cmds[i], "--method curv:,steps=6",
                           "setting 1 is empty");
        expect_cli_refused(cmds[i], "--method curv:steps=6,",
                           "setting 2 is empty");
        expect_cli_refused(cmds[i], "--method gtao:slices=2,,steps=4",
                           "setting 2 is empty");
    }
    /* a tool key (source) and a library knob are each "given" once too */
    expect_cli_refused("render", "--method curv-ball:source=mesh,source=screen",
                       "source: given twice");
    /* a spec too long to keep is refused, not cut to another spec */
    char opts[400] = "--method curv:steps=6";
    while (strlen(opts) < 200)
        strcat(opts, ",mask=on");
    expect_cli_refused("render", opts,
                       "--method: expected a method spec of at most 159 "
                       "characters");
    expect_cli_renders("out-spec-ok", "curv:steps=6,crease=off");
}

/* A bad "ao.method" in the file is bad input whenever the file is read:
 * by render with and without --method, by reference (which renders no
 * method at all) and by bench; one line naming the file and the path. */
static void test_cli_scene_method_checked_by_every_command(void **state)
{
    (void)state;
    static const char *const methods[] = {"gtao:slices=99",
                                          "curv:steps=6,steps=8", "curv:"};
    static const char *const runs[][2] = {
        {"render", ""},
        {"render", "--method curv"},
        {"reference", "--spp 1 --no-cache --quiet"},
        {"bench", "--quick --method curv"},
    };
    for (int m = 0; m < 3; m++) {
        char json[1024];
        snprintf(json, sizeof json,
                 "{" CAMERA ", \"ao\": {\"radius\": 0.5, \"method\": "
                 "\"%s\"}, \"objects\": [" PLANE "]}",
                 methods[m]);
        for (size_t r = 0; r < sizeof runs / sizeof runs[0]; r++)
            expect_cli_refused_in(json, runs[r][0], runs[r][1],
                                  "custom.json: ao.method: \"");
    }
}

/* A per-vertex smoothing whose work is over vcurv's bound: a 512-segment
 * sphere (about 130k vertices) with a radius that covers it means every
 * vertex visits every other, ~1.7e10 visits. render refuses it before any
 * output, naming the knob, the bound and a smooth that fits. */
static void test_cli_smoothing_work_bounded(void **state)
{
    (void)state;
    expect_cli_refused_in(
        SCENE_WITH("{\"type\": \"sphere\", \"radius\": 1, \"segments\": "
                   "512}"),
        "render", "--method curv-ball:source=mesh,smooth=1000",
        "smooth: expected a smoothing whose work fits the bound of 1e+09");
    /* The control: the default smoothing (R / 4) on the same scene runs. */
    expect_cli_renders("out-ok", "curv-ball:source=mesh");
}

static void test_cli_out_root_and_too_long(void **state)
{
    (void)state;
    char scene_path[256], args[6144];
    snprintf(scene_path, sizeof scene_path, "%s/good.json", g_dir);
    write_file(scene_path, SCENE_WITH(PLANE), strlen(SCENE_WITH(PLANE)));
    static const char *const roots[] = {"/", "//", "/./.."};
    for (int i = 0; i < 3; i++) {
        snprintf(args, sizeof args,
                 "render --scene '%s' --size 16x16 --out '%s'", scene_path,
                 roots[i]);
        assert_int_equal(run(args), 2);
        snprintf(args, sizeof args,
                 "reference --scene '%s' --size 16x16 --spp 1 --no-cache "
                 "--quiet --out '%s'",
                 scene_path, roots[i]);
        assert_int_equal(run(args), 2);
    }
    /* 11 components of 100 bytes: over the limit, refused before any part of
       the tree is made */
    char out[2048];
    int n = snprintf(out, sizeof out, "%s", g_dir);
    for (int i = 0; i < 11; i++) {
        n += snprintf(out + n, sizeof out - (size_t)n, "/");
        for (int k = 0; k < 100; k++)
            out[n++] = (char)('a' + i);
        out[n] = '\0';
    }
    const char *cmds[] = {"render", "reference"};
    for (int i = 0; i < 2; i++) {
        snprintf(args, sizeof args, "%s --scene '%s' --size 16x16 --out '%s'",
                 cmds[i], scene_path, out);
        assert_int_equal(run(args), 2);
        char first[512];
        snprintf(first, sizeof first, "%.*s", (int)strlen(g_dir) + 101, out);
        struct stat st;
        assert_int_not_equal(stat(first, &st), 0);
    }
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_mesh_good_ply_loads),
        cmocka_unit_test(test_mesh_truncated_and_empty_gz),
        cmocka_unit_test(test_mesh_face_index_out_of_range),
        cmocka_unit_test(test_mesh_nonfinite_positions),
        cmocka_unit_test(test_mesh_nonfinite_normals),
        cmocka_unit_test(test_numbers_checked_as_floats),
        cmocka_unit_test(test_tessellation_bounded),
        cmocka_unit_test(test_json_strictness),
        cmocka_unit_test(test_scene_file_not_text_or_not_regular),
        cmocka_unit_test(test_cli_options_bounded),
        cmocka_unit_test(test_cli_method_spec_strict),
        cmocka_unit_test(test_cli_scene_method_checked_by_every_command),
        cmocka_unit_test(test_cli_smoothing_work_bounded),
        cmocka_unit_test(test_cli_out_root_and_too_long),
    };
    return cmocka_run_group_tests(tests, setup, teardown);
}
