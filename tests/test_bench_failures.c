/* test_bench_failures.c - a method run that fails inside a bench scene
 * (issue 15): the session's status is BENCH_STATUS_RUN_FAILED (exit 1 from
 * `curvao bench`, src/cli/cmd_bench.c), the other methods' rows are still
 * measured and written, and the failure is listed in results.json
 * ("failures") and results.md ("Failed runs"); in the path suite, the
 * scene's other presets still get their rows.
 *
 * The failure is real library behaviour reached through a link-time seam:
 * this executable links with -Wl,--wrap=pipe_create_ao, and for one spec
 * the wrapper hands the library a desc with an unknown method, which
 * cao_create refuses with its own message (as it would refuse any desc it
 * cannot run). Nothing in src/ knows about the seam.
 *
 * A failure in the second half of a row's timing (the methods timed again
 * in reverse order, bench_run.c) keeps the row with its first half.
 *
 * What it does not: bad input (exit 2 before any work:
 * test_hostile_outputs.c), timing.
 */
/* cmocka needs these first, in this order */
// clang-format off
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <setjmp.h>
#include <cmocka.h>
// clang-format on

#include <cjson/cJSON.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#include "bench_exec.h"
#include "outdir.h"
#include "pipeline.h"

/* The spec whose context creation fails; NULL: none. Its first
   g_fail_after creations succeed (the main rows create a method twice:
   once for each half of its timing). */
static const char *g_fail_spec;
static int g_fail_after, g_created;

cao_result __real_pipe_create_ao(const pipe_method *m, const scene *s,
                                 const pipe_view *v, const ctx *c,
                                 cao_context **out);
cao_result __wrap_pipe_create_ao(const pipe_method *m, const scene *s,
                                 const pipe_view *v, const ctx *c,
                                 cao_context **out);

cao_result __wrap_pipe_create_ao(const pipe_method *m, const scene *s,
                                 const pipe_view *v, const ctx *c,
                                 cao_context **out)
{
    if (!g_fail_spec || strcmp(m->spec, g_fail_spec) != 0 ||
        g_created++ < g_fail_after)
        return __real_pipe_create_ao(m, s, v, c, out);
    pipe_method bad = *m;
    bad.desc.method = (cao_method)999;
    return __real_pipe_create_ao(&bad, s, v, c, out);
}

static char *read_all(const char *path)
{
    FILE *f = fopen(path, "rb");
    if (!f)
        return NULL;
    fseek(f, 0, SEEK_END);
    long n = ftell(f);
    fseek(f, 0, SEEK_SET);
    char *text = n >= 0 ? malloc((size_t)n + 1) : NULL;
    if (text && fread(text, 1, (size_t)n, f) != (size_t)n) {
        free(text);
        text = NULL;
    }
    if (text)
        text[n] = '\0';
    fclose(f);
    return text;
}

/* A string member of a JSON object, or NULL. */
static const char *string_field(const cJSON *object, const char *key)
{
    return cJSON_GetStringValue(cJSON_GetObjectItemCaseSensitive(object, key));
}

#define GOOD_SPEC "gtao:slices=1,steps=2"
#define BAD_SPEC "crytek:samples=8"

/* One quick session on the spheres with both specs into out: the still
   methods at 96x54, or with paths the path suite alone (its small sizes). */
static bench_status run_session(const char *out, bool paths)
{
    bench_opts o;
    bench_opts_init(&o);
    o.scenes[o.scene_count++] = CURVAO_SOURCE_DIR "/bench/scenes/spheres.json";
    const char **specs = paths ? o.path_methods : o.methods;
    int *spec_count = paths ? &o.path_method_count : &o.method_count;
    specs[(*spec_count)++] = GOOD_SPEC;
    specs[(*spec_count)++] = BAD_SPEC;
    if (paths) {
        o.paths = true;
        o.still = false;
        o.path_frames = 3;
        o.path_width = 64;
        o.path_height = 36;
        o.motion_frames = 2;
        o.motion_width = 32;
        o.motion_height = 18;
        o.motion_ref_spp = 8;
    } else {
        o.width = 96;
        o.height = 54;
        o.frames = 2;
        o.seconds = 0.02;
    }
    o.quick = true;
    o.sweeps = false;
    o.precompute = false;
    o.stiff_dir = NULL;
    o.out_dir = out;
    o.run_id = paths ? "failures-path-test" : "failures-test";
    bench_opts_defaults(&o);
    char err[1024] = "";
    bench_status st = bench_execute(&o, err, sizeof err);
    if (err[0])
        printf("  bench_execute: %s\n", err);
    return st;
}

/* A fresh output directory: root (a mkdtemp template) made, out set to
   its "out". */
static void make_out_dir(char *root, char *out, size_t n)
{
    assert_non_null(mkdtemp(root));
    snprintf(out, n, "%s/out", root);
}

/* One session in which spec's contexts fail after its first `after`
   creations (spec NULL: none fails); the seam is reset afterwards. */
static bench_status run_failing(const char *out, bool paths, const char *spec,
                                int after)
{
    g_fail_spec = spec;
    g_fail_after = after;
    g_created = 0;
    bench_status st = run_session(out, paths);
    g_fail_spec = NULL;
    g_fail_after = 0;
    return st;
}

/* The number of timed frames in the main row of spec (ao_samples), or
   -1 if there is none. */
static int main_row_samples(const cJSON *root, const char *spec)
{
    const cJSON *row;
    cJSON_ArrayForEach(row, cJSON_GetObjectItemCaseSensitive(root, "rows"))
    {
        const char *s = string_field(row, "setting");
        const char *kind = string_field(row, "kind");
        if (s && kind && strcmp(s, spec) == 0 && strcmp(kind, "main") == 0)
            return (int)cJSON_GetNumberValue(
                cJSON_GetObjectItemCaseSensitive(row, "ao_samples"));
    }
    return -1;
}

/* The rows' settings in results.json, and its failures array. */
static void read_results(const char *out, cJSON **root, cJSON **failures,
                         bool *good_row, bool *bad_row)
{
    char path[1024];
    snprintf(path, sizeof path, "%s/results.json", out);
    char *text = read_all(path);
    assert_non_null(text);
    *root = cJSON_Parse(text);
    free(text);
    assert_non_null(*root);
    *failures = cJSON_GetObjectItemCaseSensitive(*root, "failures");
    assert_true(cJSON_IsArray(*failures));
    const cJSON *rows = cJSON_GetObjectItemCaseSensitive(*root, "rows");
    assert_true(cJSON_IsArray(rows));
    *good_row = *bad_row = false;
    const cJSON *row;
    cJSON_ArrayForEach(row, rows)
    {
        const char *s = string_field(row, "setting");
        *good_row |= s && strcmp(s, GOOD_SPEC) == 0;
        *bad_row |= s && strcmp(s, BAD_SPEC) == 0;
    }
}

static void test_method_failure_is_exit_1_and_recorded(void **state)
{
    (void)state;
    char root_dir[] = "/tmp/curvao-bench-fail-XXXXXX", out[512], path[1024];
    make_out_dir(root_dir, out, sizeof out);

    assert_int_equal(run_failing(out, false, BAD_SPEC, 0),
                     BENCH_STATUS_RUN_FAILED);

    cJSON *root, *failures;
    bool good_row, bad_row;
    read_results(out, &root, &failures, &good_row, &bad_row);
    assert_true(good_row); /* the other method still measured */
    assert_false(bad_row);
    assert_int_equal(cJSON_GetArraySize(failures), 1);
    const cJSON *f = cJSON_GetArrayItem(failures, 0);
    const char *scene = string_field(f, "scene");
    const char *setting = string_field(f, "setting");
    const char *stage = string_field(f, "stage");
    const char *error = string_field(f, "error");
    assert_non_null(scene);
    assert_non_null(setting);
    assert_non_null(stage);
    assert_non_null(error);
    printf("  recorded: %s / %s / %s: %s\n", scene, stage, setting, error);
    assert_string_equal(scene, "spheres");
    assert_string_equal(setting, BAD_SPEC);
    assert_string_equal(stage, "main");
    assert_non_null(strstr(error, "desc.method")); /* the library's words */
    cJSON_Delete(root);

    /* The CSV holds the good row only; the Markdown lists the failure. */
    snprintf(path, sizeof path, "%s/results.csv", out);
    char *csv = read_all(path);
    assert_non_null(csv);
    assert_non_null(strstr(csv, "\"" GOOD_SPEC "\""));
    assert_null(strstr(csv, BAD_SPEC));
    free(csv);
    snprintf(path, sizeof path, "%s/results.md", out);
    char *md = read_all(path);
    assert_non_null(md);
    const char *section = strstr(md, "## Failed runs");
    assert_non_null(section);
    assert_non_null(strstr(section, "`" BAD_SPEC "`"));
    assert_non_null(strstr(section, "desc.method"));
    free(md);
    assert_true(outdir_remove_tree(root_dir));
}

/* The control: the same session with nothing failing is OK, with an empty
 * failures array, no such section, and both rows. */
static void test_no_failure_is_ok(void **state)
{
    (void)state;
    char root_dir[] = "/tmp/curvao-bench-fail-XXXXXX", out[512], path[1024];
    make_out_dir(root_dir, out, sizeof out);
    assert_int_equal(run_failing(out, false, NULL, 0), BENCH_STATUS_OK);
    cJSON *root, *failures;
    bool good_row, bad_row;
    read_results(out, &root, &failures, &good_row, &bad_row);
    assert_true(good_row);
    assert_true(bad_row);
    assert_int_equal(cJSON_GetArraySize(failures), 0);
    /* a frame from each half of the timing, pooled (o.frames = 2) */
    assert_int_equal(main_row_samples(root, "floor"), 2);
    assert_int_equal(main_row_samples(root, GOOD_SPEC), 2);
    assert_int_equal(main_row_samples(root, BAD_SPEC), 2);
    cJSON_Delete(root);
    snprintf(path, sizeof path, "%s/results.md", out);
    char *md = read_all(path);
    assert_non_null(md);
    assert_null(strstr(md, "## Failed runs"));
    free(md);
    assert_true(outdir_remove_tree(root_dir));
}

/* A method whose context fails for the second half of its timing (the
 * methods timed again in reverse order) keeps its row, with the first
 * half's frame, and the failure is recorded. */
static void test_second_half_failure_keeps_the_row(void **state)
{
    (void)state;
    char root_dir[] = "/tmp/curvao-bench-fail-XXXXXX", out[512];
    make_out_dir(root_dir, out, sizeof out);
    assert_int_equal(run_failing(out, false, BAD_SPEC, 1),
                     BENCH_STATUS_RUN_FAILED);

    cJSON *root, *failures;
    bool good_row, bad_row;
    read_results(out, &root, &failures, &good_row, &bad_row);
    assert_true(good_row);
    assert_true(bad_row);
    assert_int_equal(main_row_samples(root, GOOD_SPEC), 2);
    assert_int_equal(main_row_samples(root, BAD_SPEC), 1);
    assert_int_equal(cJSON_GetArraySize(failures), 1);
    const char *setting =
        string_field(cJSON_GetArrayItem(failures, 0), "setting");
    assert_non_null(setting);
    assert_string_equal(setting, BAD_SPEC);
    cJSON_Delete(root);
    assert_true(outdir_remove_tree(root_dir));
}

/* The path suite: one preset whose context fails is recorded (stage
 * "path") and left out, and the scene's other preset and the reference
 * still get their path rows - one failing preset used to drop the scene's
 * whole path suite. */
static void test_path_preset_failure_keeps_the_others(void **state)
{
    (void)state;
    char root_dir[] = "/tmp/curvao-bench-fail-XXXXXX", out[512];
    make_out_dir(root_dir, out, sizeof out);
    assert_int_equal(run_failing(out, true, BAD_SPEC, 0),
                     BENCH_STATUS_RUN_FAILED);

    cJSON *root, *failures;
    bool good_row, bad_row;
    read_results(out, &root, &failures, &good_row, &bad_row);
    assert_true(good_row);
    assert_false(bad_row);
    bool reference_row = false;
    const cJSON *row;
    cJSON_ArrayForEach(row, cJSON_GetObjectItemCaseSensitive(root, "rows"))
    {
        const char *m = string_field(row, "method");
        reference_row |= m && strcmp(m, "raytrace") == 0;
    }
    assert_true(reference_row);
    assert_int_equal(cJSON_GetArraySize(failures), 1);
    const cJSON *f = cJSON_GetArrayItem(failures, 0);
    const char *stage = string_field(f, "stage");
    const char *setting = string_field(f, "setting");
    assert_non_null(stage);
    assert_non_null(setting);
    printf("  recorded: %s / %s\n", stage, setting);
    assert_string_equal(stage, "path");
    assert_string_equal(setting, BAD_SPEC);
    cJSON_Delete(root);
    assert_true(outdir_remove_tree(root_dir));
}

int main(void)
{
    /* The bench runs gnuplot as a child, which inherits a sanitizer build's
       ASan preload (tests/CMakeLists.txt) and would fail its own leak check
       at exit (gnuplot's leaks, not ours): children run without it, as the
       scripted tests do. This process's options were read at start-up. */
    const char *asan = getenv("ASAN_OPTIONS");
    if (getenv("LD_PRELOAD") && (!asan || !strstr(asan, "detect_leaks=0")))
        setenv("ASAN_OPTIONS", "detect_leaks=0", 1);
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_method_failure_is_exit_1_and_recorded),
        cmocka_unit_test(test_no_failure_is_ok),
        cmocka_unit_test(test_second_half_failure_keeps_the_row),
        cmocka_unit_test(test_path_preset_failure_keeps_the_others),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
