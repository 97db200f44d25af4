/* test_scene_path.c - the scene file's "camera_path" (README "Scene files"):
 * keyframes interpolated by non-uniform Catmull-Rom hit every key, are C1
 * with the Barry-Goldman tangents, reproduce motion a quadratic in t on
 * interior segments (that form's exactness) and clamp outside the path; the
 * orbit is the analytic circle looking at its centre; bad paths are one-line
 * errors naming the file and the JSON path with nothing allocated; the path
 * leaves content_hash alone. Ground truth: closed forms only. */
#include "scene.h"

#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <cmocka.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include "harness.h"
#include "img.h"

#define CAMERA                                                                 \
    "\"camera\": {\"eye\": [0,1,3], \"target\": [0,0,0], \"up\": [0,1,0], "    \
    "\"fov_y_deg\": 50, \"near\": 0.1, \"far\": 40}"
#define REST                                                                   \
    "\"ao\": {\"radius\": 0.5}, \"objects\": [{\"type\": \"plane\", "          \
    "\"size\": [4,4]}]"

/* Non-uniform times, the first after 0. */
#define NKEYS 5
static const double k_t[NKEYS] = {0.5, 1.0, 2.5, 2.75, 4.0};
static const double k_eye[NKEYS][3] = {
    {3, 1, 0}, {2, 1.5, 2}, {-1, 2, 3}, {-2, 1.2, 1}, {-3, 1, -2}};
static const double k_target[NKEYS][3] = {
    {0, 0, 0}, {0.2, 0.1, 0}, {0.4, 0.3, -0.2}, {0, 0.5, 0}, {-0.5, 0, 0}};

static void load(const char *json, scene *s)
{
    scene_error e;
    if (!scene_load_string("path.json", json, s, &e))
        fail_msg("%s", e.msg);
}

static void key_json(char *buf, size_t n, const double (*eye)[3],
                     const double (*target)[3], const double *t, int count)
{
    size_t len = (size_t)snprintf(
        buf, n, "{" CAMERA ", " REST ", \"camera_path\": {\"keyframes\": [");
    for (int i = 0; i < count; i++)
        len += (size_t)snprintf(
            buf + len, n - len,
            "%s{\"t\": %.17g, \"eye\": [%.17g, %.17g, %.17g], \"target\": "
            "[%.17g, %.17g, %.17g]}",
            i ? ", " : "", t[i], eye[i][0], eye[i][1], eye[i][2], target[i][0],
            target[i][1], target[i][2]);
    snprintf(buf + len, n - len, "]}}");
}

static void assert_rel(double got, double want, double rel)
{
    double tol = rel * fmax(1.0, fabs(want));
    if (!(fabs(got - want) <= tol))
        fail_msg("got %.9g, expected %.9g (tolerance %.3g)", got, want, tol);
}

static void assert_vec(const float *got, const double *want, double rel)
{
    for (int k = 0; k < 3; k++)
        assert_rel(got[k], want[k], rel);
}

static void load_keys(scene *s)
{
    char json[4096];
    key_json(json, sizeof json, k_eye, k_target, k_t, NKEYS);
    load(json, s);
}

static void test_keys_hit_exactly_and_still_fields_kept(void **state)
{
    (void)state;
    scene s;
    load_keys(&s);
    assert_true(scene_has_path(&s));
    assert_true(scene_path_duration(&s) == k_t[NKEYS - 1]);
    for (int i = 0; i < NKEYS; i++) {
        scene_camera c;
        scene_camera_at(&s, k_t[i], &c);
        assert_vec(c.eye, k_eye[i], 1e-6);
        assert_vec(c.target, k_target[i], 1e-6);
        assert_memory_equal(c.up, s.camera.up, sizeof c.up);
        assert_true(c.fov_y_deg == 50 && c.near_z == 0.1f && c.far_z == 40);
    }
    scene_free(&s);
}

/* The Barry-Goldman tangent at interior key i, from the keys directly. */
static double bg_tangent(const double (*p)[3], int i, int k)
{
    double d0 = k_t[i] - k_t[i - 1], d1 = k_t[i + 1] - k_t[i];
    return (d1 * (p[i][k] - p[i - 1][k]) / d0 +
            d0 * (p[i + 1][k] - p[i][k]) / d1) /
           (d0 + d1);
}

static void test_c1_across_keys(void **state)
{
    (void)state;
    scene s;
    load_keys(&s);
    const double h = 1e-3;
    for (int i = 1; i + 1 < NKEYS; i++) {
        scene_camera a, b, c;
        scene_camera_at(&s, k_t[i] - h, &a);
        scene_camera_at(&s, k_t[i], &b);
        scene_camera_at(&s, k_t[i] + h, &c);
        for (int k = 0; k < 3; k++) {
            /* one-sided differences: error O(h |P''|), float noise
               ~1e-7 |P| / h */
            double left = ((double)b.eye[k] - a.eye[k]) / h;
            double right = ((double)c.eye[k] - b.eye[k]) / h;
            double want = bg_tangent(k_eye, i, k);
            assert_rel(left, want, 0.05);
            assert_rel(right, want, 0.05);
            left = ((double)b.target[k] - a.target[k]) / h;
            right = ((double)c.target[k] - b.target[k]) / h;
            want = bg_tangent(k_target, i, k);
            assert_rel(left, want, 0.05);
            assert_rel(right, want, 0.05);
        }
    }
    scene_free(&s);
}

/* Keys sampled from a quadratic in t: interior tangents of the non-uniform
 * form are exact for it, so every segment between two interior keys is the
 * quadratic itself (and a uniform-in-index Catmull-Rom would not be). */
static void test_quadratic_motion_reproduced(void **state)
{
    (void)state;
    double eye[NKEYS][3], target[NKEYS][3];
    for (int i = 0; i < NKEYS; i++)
        for (int k = 0; k < 3; k++) {
            double t = k_t[i];
            eye[i][k] = 1 + k + (0.5 - k) * t + 0.3 * (k + 1) * t * t;
            target[i][k] = -0.2 * k + 0.1 * t - 0.05 * t * t;
        }
    char json[4096];
    key_json(json, sizeof json, eye, target, k_t, NKEYS);
    scene s;
    load(json, &s);
    for (int i = 1; i + 2 < NKEYS; i++)
        for (int j = 1; j < 8; j++) {
            double t = k_t[i] + (k_t[i + 1] - k_t[i]) * j / 8.0;
            scene_camera c;
            scene_camera_at(&s, t, &c);
            for (int k = 0; k < 3; k++) {
                assert_rel(c.eye[k],
                           1 + k + (0.5 - k) * t + 0.3 * (k + 1) * t * t, 1e-5);
                assert_rel(c.target[k], -0.2 * k + 0.1 * t - 0.05 * t * t,
                           1e-5);
            }
        }
    scene_free(&s);
}

/* Two keys: the reflected ends make it a straight line at constant speed. */
static void test_two_keys_are_linear(void **state)
{
    (void)state;
    static const double t[2] = {1, 3};
    static const double eye[2][3] = {{2, 1, 2}, {-2, 2, 4}};
    static const double target[2][3] = {{0, 0, 0}, {1, 0.5, -1}};
    char json[4096];
    key_json(json, sizeof json, eye, target, t, 2);
    scene s;
    load(json, &s);
    for (int j = 0; j <= 10; j++) {
        double u = j / 10.0, want[3];
        scene_camera c;
        scene_camera_at(&s, 1 + 2 * u, &c);
        for (int k = 0; k < 3; k++)
            want[k] = eye[0][k] + u * (eye[1][k] - eye[0][k]);
        assert_vec(c.eye, want, 1e-6);
        for (int k = 0; k < 3; k++)
            want[k] = target[0][k] + u * (target[1][k] - target[0][k]);
        assert_vec(c.target, want, 1e-6);
    }
    scene_free(&s);
}

/* A straight path through its target: at the one time the eye is on the
 * target the key before stands in, so the view stays finite. */
static void test_exactly_degenerate_time_stays_finite(void **state)
{
    (void)state;
    static const double t[2] = {0, 2};
    static const double eye[2][3] = {{-1, 0, 0}, {1, 0, 0}};
    static const double target[2][3] = {{0, 0, 0}, {0, 0, 0}};
    char json[4096];
    key_json(json, sizeof json, eye, target, t, 2);
    scene s;
    load(json, &s);
    scene_camera c;
    scene_camera_at(&s, 1.0, &c);
    assert_vec(c.eye, eye[0], 1e-6);
    float v[16];
    scene_view_matrix(&c, v);
    for (int k = 0; k < 16; k++)
        assert_true(isfinite(v[k]));
    scene_free(&s);
}

/* Keys 1e-30 s then 1e6 s apart at the coordinate bound: the spline's
 * overshoot is held to +-SCENE_MAX_COORD, every camera finite. */
static void test_uneven_keys_stay_finite(void **state)
{
    (void)state;
    static const double t[4] = {0, 1e-30, 1e6 - 1, 1e6};
    static const double eye[4][3] = {
        {1e12, 1, 0}, {-1e12, 1, 0}, {1e12, 1, 0}, {-1e12, 1, 1}};
    static const double target[4][3] = {
        {0, 0, 0}, {0, 0, 1e12}, {0, 0, -1e12}, {0, 0, 0}};
    char json[4096];
    key_json(json, sizeof json, eye, target, t, 4);
    scene s;
    load(json, &s);
    for (int j = 0; j <= 1000; j++) {
        double at = j < 10 ? 1e-31 * j : 1e6 * j / 1000.0;
        scene_camera c;
        scene_camera_at(&s, at, &c);
        for (int k = 0; k < 3; k++) {
            assert_true(fabsf(c.eye[k]) <= SCENE_MAX_COORD);
            assert_true(fabsf(c.target[k]) <= SCENE_MAX_COORD);
        }
    }
    scene_free(&s);
}

static void test_clamps_outside_the_path(void **state)
{
    (void)state;
    scene s;
    load_keys(&s);
    const double before[] = {-5, 0, 0.25, 0.5 - 1e-9, NAN};
    for (size_t i = 0; i < sizeof before / sizeof before[0]; i++) {
        scene_camera c;
        scene_camera_at(&s, before[i], &c);
        assert_vec(c.eye, k_eye[0], 1e-6);
        assert_vec(c.target, k_target[0], 1e-6);
    }
    const double after[] = {4, 4.5, 1e9, INFINITY};
    for (size_t i = 0; i < sizeof after / sizeof after[0]; i++) {
        scene_camera c;
        scene_camera_at(&s, after[i], &c);
        assert_vec(c.eye, k_eye[NKEYS - 1], 1e-6);
        assert_vec(c.target, k_target[NKEYS - 1], 1e-6);
    }
    scene_free(&s);
}

static void test_no_path_is_the_still_camera(void **state)
{
    (void)state;
    scene s;
    load("{" CAMERA ", " REST "}", &s);
    assert_false(scene_has_path(&s));
    assert_true(scene_path_duration(&s) == 0);
    scene_camera c;
    scene_camera_at(&s, 1.5, &c);
    assert_memory_equal(&c, &s.camera, sizeof c);
    scene_free(&s);
}

/* eye = center + (r sin a, h, r cos a), a = start + 360 turns t / seconds. */
static void check_orbit(const char *orbit, double start_deg, double turns)
{
    static const double center[3] = {0.5, 0.2, -0.3};
    const double r = 2, h = 1, seconds = 4;
    char json[2048];
    snprintf(json, sizeof json,
             "{" CAMERA ", " REST ", \"camera_path\": {\"orbit\": %s}}", orbit);
    scene s;
    load(json, &s);
    assert_true(scene_has_path(&s));
    assert_true(scene_path_duration(&s) == seconds);
    const double ts[] = {0, seconds / 4, seconds / 2, seconds};
    for (size_t i = 0; i < sizeof ts / sizeof ts[0]; i++) {
        double a = (start_deg + 360 * turns * ts[i] / seconds) * M_PI / 180;
        double want[3] = {center[0] + r * sin(a), center[1] + h,
                          center[2] + r * cos(a)};
        scene_camera c;
        scene_camera_at(&s, ts[i], &c);
        assert_vec(c.eye, want, 1e-6);
        assert_vec(c.target, center, 1e-6);
        /* looks at the centre: the view matrix puts it on -z at the
           distance sqrt(r^2 + h^2) */
        float v[16];
        scene_view_matrix(&c, v);
        double p[3];
        for (int k = 0; k < 3; k++)
            p[k] = v[k] * center[0] + v[4 + k] * center[1] +
                   v[8 + k] * center[2] + v[12 + k];
        assert_rel(p[0], 0, 1e-5);
        assert_rel(p[1], 0, 1e-5);
        assert_rel(p[2], -sqrt(r * r + h * h), 1e-5);
    }
    scene_camera c, end;
    scene_camera_at(&s, 1e6, &c);
    scene_camera_at(&s, seconds, &end);
    assert_memory_equal(&c, &end, sizeof c);
    scene_free(&s);
}

static void test_orbit_is_the_analytic_circle(void **state)
{
    (void)state;
    /* start_deg 0: t = 0 on +z, s/4 on +x, s/2 on -z */
    check_orbit("{\"center\": [0.5, 0.2, -0.3], \"radius\": 2, \"height\": 1, "
                "\"seconds\": 4}",
                0, 1);
    check_orbit("{\"center\": [0.5, 0.2, -0.3], \"radius\": 2, \"height\": 1, "
                "\"seconds\": 4, \"start_deg\": 90, \"turns\": -2}",
                90, -2);
}

typedef struct bad_case {
    const char *path_json; /* the "camera_path" value */
    const char *json_path; /* what the message must name */
    const char *what;
} bad_case;

#define K(t, e, g) "{\"t\": " t ", \"eye\": " e ", \"target\": " g "}"
#define K0 K("0", "[0,1,3]", "[0,0,0]")
#define K1 K("1", "[1,1,3]", "[0,0,0]")
#define ORBIT(extra)                                                           \
    "{\"orbit\": {\"center\": [0,0,0], \"height\": 1" extra "}}"

static const bad_case k_bad[] = {
    {"{\"keyframes\": [" K0 "]}", "camera_path.keyframes",
     "expected an array of 2 to 1024 keyframes {t, eye, target}, got an array "
     "of 1"},
    {"{\"keyframes\": [" K("1.5", "[0,1,3]", "[0,0,0]") ", " K("1", "[1,1,3]",
                                                               "[0,0,0]") "]}",
     "camera_path.keyframes[1].t",
     "expected a number greater than keyframes[0].t (1.5)"},
    {"{\"keyframes\": [" K0
     ", " K("1", "[1,1,3]", "[0,0,0]") ", " K("1", "[2,1,3]", "[0,0,0]") "]}",
     "camera_path.keyframes[2].t", "greater than keyframes[1].t (1)"},
    {"{\"keyframes\": [" K0 ", " K("1e30", "[1,1,3]", "[0,0,0]") "]}",
     "camera_path.keyframes[1].t", "[0, 1e+06]"},
    {"{\"keyframes\": [" K0 ", " K("1", "[0,0,0]", "[0,0,0]") "]}",
     "camera_path.keyframes[1]", "expected eye != target"},
    {"{\"keyframes\": [" K0 ", " K("1", "[0,3,0]", "[0,0,0]") "]}",
     "camera_path.keyframes[1]", "not parallel to the view direction"},
    {"{\"keyframes\": [" K0 ", " K1 "], \"speed\": 2}", "camera_path.speed",
     "unknown key"},
    {"{\"keyframes\": [" K0 ", {\"t\": 1, \"eye\": [1,1,3], \"target\": "
     "[0,0,0], \"up\": [0,1,0]}]}",
     "camera_path.keyframes[1].up", "unknown key"},
    {"{\"keyframes\": [" K0 ", " K1 "], \"orbit\": {\"center\": [0,0,0], "
     "\"radius\": 1, \"height\": 1, \"seconds\": 4}}",
     "camera_path", "expected exactly one of keyframes, orbit"},
    {"{}", "camera_path", "expected exactly one of keyframes, orbit"},
    {ORBIT(", \"radius\": 0, \"seconds\": 4"), "camera_path.orbit.radius",
     "expected a finite number > 0, got 0"},
    {ORBIT(", \"radius\": 1, \"seconds\": -1"), "camera_path.orbit.seconds",
     "(0, 1e+06], got -1"},
    {ORBIT(", \"radius\": 1, \"seconds\": 2e6"), "camera_path.orbit.seconds",
     "(0, 1e+06], got 2e+06"},
    {ORBIT(", \"radius\": 1, \"seconds\": 4, \"turns\": 0"),
     "camera_path.orbit.turns", "expected a non-zero number"},
    {ORBIT(", \"radius\": 1, \"seconds\": 4, \"spin\": 1"),
     "camera_path.orbit.spin", "unknown key"},
    {ORBIT(", \"seconds\": 4"), "camera_path.orbit.radius", "missing"},
    {"{\"keyframes\": {\"t\": 0}}", "camera_path.keyframes",
     "expected an array of 2 to 1024 keyframes {t, eye, target}, got an "
     "object"},
    {"{\"keyframes\": [" K0 ", 3]}", "camera_path.keyframes[1]",
     "expected an object {t, eye, target}, got 3"},
    {"{\"keyframes\": [" K0 ", " K("1", "[1,3]", "[0,0,0]") "]}",
     "camera_path.keyframes[1].eye",
     "expected an array of 3 numbers, got an array of 2"},
    {"{\"keyframes\": [" K0 ", {\"eye\": [1,1,3], \"target\": [0,0,0]}]}",
     "camera_path.keyframes[1].t", "missing"},
    {"[1, 2]", "camera_path",
     "expected an object, got an array (the keyframes go in "
     "{\"keyframes\": [...]}"},
    {"3", "camera_path", "{\"keyframes\": [...]} or {\"orbit\": {...}}"},
};

static void test_bad_paths_are_clear_errors(void **state)
{
    (void)state;
    for (size_t i = 0; i < sizeof k_bad / sizeof k_bad[0]; i++) {
        char json[4096];
        snprintf(json, sizeof json,
                 "{" CAMERA ", " REST ", \"camera_path\": %s}",
                 k_bad[i].path_json);
        scene s;
        scene_error e = {{0}};
        bool ok = scene_load_string("bad.json", json, &s, &e);
        printf("case %zu: %s\n", i, e.msg);
        assert_false(ok);
        assert_non_null(strstr(e.msg, "bad.json: "));
        assert_non_null(strstr(e.msg, k_bad[i].json_path));
        assert_non_null(strstr(e.msg, k_bad[i].what));
        assert_null(strchr(e.msg, '\n'));
        assert_null(s.path.keys); /* nothing left allocated */
        assert_null(s.mesh.positions);
        assert_int_equal(s.path.kind, SCENE_PATH_NONE);
    }
}

static void test_key_count_bound(void **state)
{
    (void)state;
    static char json[SCENE_PATH_MAX_KEYS * 80 + 1024];
    size_t len = (size_t)snprintf(json, sizeof json,
                                  "{" CAMERA ", " REST
                                  ", \"camera_path\": {\"keyframes\": [");
    for (int i = 0; i <= SCENE_PATH_MAX_KEYS; i++)
        len += (size_t)snprintf(json + len, sizeof json - len,
                                "%s{\"t\": %d, \"eye\": [%d,1,3], \"target\": "
                                "[0,0,0]}",
                                i ? "," : "", i, i % 5);
    snprintf(json + len, sizeof json - len, "]}}");
    scene s;
    scene_error e;
    assert_false(scene_load_string("bad.json", json, &s, &e));
    assert_non_null(strstr(e.msg, "camera_path.keyframes: expected an array "
                                  "of 2 to 1024 keyframes"));
    assert_non_null(strstr(e.msg, "got an array of 1025"));
    assert_null(s.path.keys);
}

static void test_path_leaves_content_hash(void **state)
{
    (void)state;
    scene plain, keys, orbit;
    load("{" CAMERA ", " REST "}", &plain);
    load_keys(&keys);
    load("{" CAMERA ", " REST
         ", \"camera_path\": " ORBIT(", \"radius\": 1, \"seconds\": 4") "}",
         &orbit);
    assert_true(plain.content_hash == keys.content_hash);
    assert_true(plain.content_hash == orbit.content_hash);
    assert_memory_equal(&plain.camera, &keys.camera, sizeof plain.camera);
    /* a frame of the path is another picture: its hash moves */
    scene_use_camera_at(&keys, 2.0);
    scene_camera c;
    scene_camera_at(&orbit, 2.0, &c);
    assert_true(keys.content_hash != plain.content_hash);
    scene_free(&plain);
    scene_free(&keys);
    scene_free(&orbit);
}

/* `curvao render --time T`: the frame is the path's camera at T (the same
 * depth as a still scene with that camera, from the closed-form orbit), and
 * a scene without a path or a T outside it is exit 2 with nothing written. */
#define TIME_OBJECTS                                                           \
    "\"ao\": {\"radius\": 0.5}, \"objects\": [{\"type\": \"plane\", "          \
    "\"size\": [4,4]}, {\"type\": \"sphere\", \"radius\": 0.5, "               \
    "\"transform\": {\"translate\": [0.3,0.5,0]}}]"

static int cli(const char *dir, const char *scene_file, const char *out,
               const char *extra)
{
    char cmd[4096];
    snprintf(cmd, sizeof cmd,
             "'%s' render --scene '%s/%s' --out '%s/%s' --size 64x36 "
             "--gbuffer %s 2>'%s/stderr.txt'",
             CURVAO_CLI_PATH, dir, scene_file, dir, out, extra, dir);
    int status = system(cmd);
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

static void write_file(const char *dir, const char *name, const char *text)
{
    char p[512];
    snprintf(p, sizeof p, "%s/%s", dir, name);
    FILE *f = fopen(p, "w");
    assert_non_null(f);
    fputs(text, f);
    fclose(f);
}

static float *read_depth(const char *dir, const char *out)
{
    char p[512];
    snprintf(p, sizeof p, "%s/%s/depth.exr", dir, out);
    int w, h, c;
    float *px = NULL;
    char err[512];
    if (!img_read(p, &w, &h, &c, &px, err, sizeof err))
        fail_msg("%s", err);
    assert_true(w == 64 && h == 36 && c == 1);
    return px;
}

static void assert_stderr_has(const char *dir, const char *what)
{
    char p[512], text[2048] = "";
    snprintf(p, sizeof p, "%s/stderr.txt", dir);
    th_read_text(p, text, sizeof text);
    printf("stderr: %s", text);
    assert_non_null(strstr(text, what));
}

static void assert_no_dir(const char *dir, const char *out)
{
    char p[512];
    struct stat st;
    snprintf(p, sizeof p, "%s/%s", dir, out);
    assert_int_not_equal(stat(p, &st), 0);
}

static void test_render_time(void **state)
{
    (void)state;
    char dir[] = "/tmp/curvao-path-XXXXXX";
    assert_non_null(mkdtemp(dir));
    /* a = 90 deg at t = 1 of 4 s: eye = center + (r, h, 0) */
    write_file(dir, "orbit.json",
               "{\"camera\": {\"eye\": [0,1,3], \"target\": [0,0,0]}, "
               "\"camera_path\": {\"orbit\": {\"center\": [0,0.5,0], "
               "\"radius\": 2, \"height\": 1, \"seconds\": 4}}, " TIME_OBJECTS
               "}");
    write_file(dir, "still.json",
               "{\"camera\": {\"eye\": [2,1.5,0], \"target\": "
               "[0,0.5,0]}, " TIME_OBJECTS "}");
    assert_int_equal(cli(dir, "orbit.json", "frame", "--time 1"), 0);
    assert_int_equal(cli(dir, "still.json", "still", ""), 0);
    assert_int_equal(cli(dir, "orbit.json", "t0", ""), 0);
    float *frame = read_depth(dir, "frame"), *still = read_depth(dir, "still");
    float *t0 = read_depth(dir, "t0");
    size_t same = 0, moved = 0;
    for (size_t i = 0; i < 64 * 36; i++) {
        same += fabsf(frame[i] - still[i]) <= 1e-4f * fmaxf(1, still[i]);
        moved += fabsf(t0[i] - frame[i]) > 1e-3f;
    }
    /* float rounding of cos(90 deg) may move an edge pixel, no more */
    assert_true(same >= 64 * 36 - 4);
    assert_true(moved > 64 * 36 / 10); /* without --time: the still camera */
    free(frame);
    free(still);
    free(t0);
    assert_int_equal(cli(dir, "still.json", "bad1", "--time 1"), 2);
    assert_stderr_has(dir, "has no \"camera_path\"");
    assert_no_dir(dir, "bad1");
    assert_int_equal(cli(dir, "orbit.json", "bad2", "--time 4.5"), 2);
    assert_stderr_has(dir, "--time: expected seconds in [0, 4]");
    assert_no_dir(dir, "bad2");
    assert_int_equal(cli(dir, "orbit.json", "bad3", "--time nan"), 2);
    assert_stderr_has(dir, "--time: expected a finite number");
    assert_no_dir(dir, "bad3");
    char cmd[600];
    snprintf(cmd, sizeof cmd, "rm -rf '%s'", dir);
    assert_int_equal(system(cmd), 0);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_keys_hit_exactly_and_still_fields_kept),
        cmocka_unit_test(test_c1_across_keys),
        cmocka_unit_test(test_quadratic_motion_reproduced),
        cmocka_unit_test(test_two_keys_are_linear),
        cmocka_unit_test(test_clamps_outside_the_path),
        cmocka_unit_test(test_uneven_keys_stay_finite),
        cmocka_unit_test(test_exactly_degenerate_time_stays_finite),
        cmocka_unit_test(test_no_path_is_the_still_camera),
        cmocka_unit_test(test_orbit_is_the_analytic_circle),
        cmocka_unit_test(test_bad_paths_are_clear_errors),
        cmocka_unit_test(test_key_count_bound),
        cmocka_unit_test(test_path_leaves_content_hash),
        cmocka_unit_test(test_render_time),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
