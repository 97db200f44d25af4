/* test_hostile_outputs.c - what a hostile or unlucky user does to the
 * outputs (issue 15): the benchmark's exit codes (bad input, including a
 * smoothing over its work bound; a run that fails inside a scene is
 * test_bench_failures.c), its one-line errors for bad option values, and
 * default paths, an output it cannot write in full (nothing published), the
 * reference cache's corrupt and wrong-content entries and the temporaries of
 * killed runs, and whole-directory atomic output directories (outdir.h);
 * the reference command's --target-stderr range.
 *
 * What it does not: scene-file errors (test_scene_errors.c); the cache key
 * (test_reference_io.c).
 */
#ifndef _GNU_SOURCE
#define _GNU_SOURCE
#endif

/* cmocka needs these first, in this order */
// clang-format off
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <setjmp.h>
#include <cmocka.h>
// clang-format on

#include <dirent.h>
#include <fcntl.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include "bench_exec.h"
#include "harness.h"
#include "img.h"
#include "outdir.h"
#include "ref_internal.h"

static bool exists(const char *path)
{
    struct stat sb;
    return lstat(path, &sb) == 0;
}

static void write_text(const char *path, const char *text)
{
    FILE *f = fopen(path, "w");
    assert_non_null(f);
    fputs(text, f);
    assert_int_equal(fclose(f), 0);
}

/* A pid that no process has: a child that has been reaped. */
static long dead_pid(void)
{
    pid_t p = fork();
    assert_true(p >= 0);
    if (p == 0)
        _exit(0);
    int st;
    waitpid(p, &st, 0);
    return (long)p;
}

/* How many entries of dir hold ".tmp." in their name. */
static int count_tmp(const char *dir)
{
    DIR *d = opendir(dir);
    assert_non_null(d);
    int n = 0;
    struct dirent *de;
    while ((de = readdir(d)) != NULL)
        n += strstr(de->d_name, ".tmp") != NULL;
    closedir(d);
    return n;
}

static void make_scratch(char *dir)
{
    assert_non_null(mkdtemp(dir));
}

/* ------------------------------------------------------------------ */
/* outdir                                                              */

static void test_outdir_commit_abort_refuse(void **state)
{
    (void)state;
    char root[] = "/tmp/curvao-outdir-XXXXXX", final[256], path[4200];
    char err[512];
    make_scratch(root);
    snprintf(final, sizeof final, "%s/out", root);
    outdir d;
    assert_true(outdir_begin(&d, final, err, sizeof err));
    assert_false(exists(final)); /* nothing in place while running */
    snprintf(path, sizeof path, "%s/a.txt", d.tmp);
    write_text(path, "first");
    assert_true(outdir_commit(&d, err, sizeof err));
    snprintf(path, sizeof path, "%s/a.txt", final);
    assert_true(exists(path));
    snprintf(path, sizeof path, "%s/%s", final, OUTDIR_MARKER);
    assert_true(exists(path));

    /* A second run replaces the earlier output as a whole. */
    assert_true(outdir_begin(&d, final, err, sizeof err));
    snprintf(path, sizeof path, "%s/b.txt", d.tmp);
    write_text(path, "second");
    assert_true(outdir_commit(&d, err, sizeof err));
    snprintf(path, sizeof path, "%s/a.txt", final);
    assert_false(exists(path));
    snprintf(path, sizeof path, "%s/b.txt", final);
    assert_true(exists(path));
    assert_int_equal(count_tmp(root), 0);

    /* Abort leaves the final as it was. */
    assert_true(outdir_begin(&d, final, err, sizeof err));
    outdir_abort(&d);
    assert_true(exists(path));
    assert_int_equal(count_tmp(root), 0);

    /* A directory of the user's own is never deleted: the output is moved
       into it entry by entry. */
    char mine[256];
    snprintf(mine, sizeof mine, "%s/mine", root);
    assert_int_equal(mkdir(mine, 0755), 0);
    snprintf(path, sizeof path, "%s/keep.txt", mine);
    write_text(path, "keep");
    assert_true(outdir_begin(&d, mine, err, sizeof err));
    snprintf(path, sizeof path, "%s/sub", d.tmp);
    assert_int_equal(mkdir(path, 0755), 0);
    assert_true(outdir_commit(&d, err, sizeof err));
    snprintf(path, sizeof path, "%s/keep.txt", mine);
    assert_true(exists(path));
    snprintf(path, sizeof path, "%s/sub", mine);
    assert_true(exists(path));
    assert_int_equal(count_tmp(root), 0);
    /* A file is no output directory; nor are "/", "." and "..". */
    snprintf(path, sizeof path, "%s/keep.txt", mine);
    assert_false(outdir_begin(&d, path, err, sizeof err));
    assert_false(outdir_begin(&d, "/", err, sizeof err));
    assert_false(outdir_begin(&d, ".", err, sizeof err));
    assert_false(outdir_begin(&d, "a/..", err, sizeof err));
    assert_false(outdir_begin(&d, "", err, sizeof err));
    assert_true(outdir_remove_tree(root));
}

static void test_outdir_sweeps_stale(void **state)
{
    (void)state;
    char root[] = "/tmp/curvao-outdir-XXXXXX", path[512], file[600];
    make_scratch(root);
    long dead = dead_pid();
    /* A killed run's temporary, with a file-level temporary inside. */
    snprintf(path, sizeof path, "%s/out.tmp.%ld", root, dead);
    assert_int_equal(mkdir(path, 0755), 0);
    snprintf(file, sizeof file, "%s/stderr.tmp%ld.exr", path, dead);
    write_text(file, "partial");
    /* A live run's (our parent's) is left alone. */
    char live[512];
    snprintf(live, sizeof live, "%s/out.tmp.%ld", root, (long)getppid());
    assert_int_equal(mkdir(live, 0755), 0);
    char final[256], err[256];
    snprintf(final, sizeof final, "%s/out", root);
    outdir d;
    assert_true(outdir_begin(&d, final, err, sizeof err));
    assert_false(exists(path));
    assert_true(exists(live));
    outdir_abort(&d);
    assert_true(outdir_remove_tree(root));
}

/* ------------------------------------------------------------------ */
/* the reference cache                                                 */

enum { CW = 8, CH = 4 };

static void fill_image(ref_image *img, float ao)
{
    assert_true(ref_image_alloc(img, CW, CH));
    for (int i = 0; i < CW * CH; i++) {
        img->ao[i] = ao + 0.001f * (float)i;
        img->stderr_[i] = 0.01f;
        img->depth[i] = 2.0f + 0.1f * (float)i;
        img->normal[3 * i] = 0, img->normal[3 * i + 1] = 0;
        img->normal[3 * i + 2] = 1;
    }
}

static void test_cache_wrong_content_refused_and_replaced(void **state)
{
    (void)state;
    char cache[] = "/tmp/curvao-cache-XXXXXX", err[512], path[512];
    make_scratch(cache);
    const char *key = "00000000deadbeef";
    ref_image good, got;
    fill_image(&good, 0.5f);
    assert_true(ref_cache_store(cache, key, &good, err, sizeof err));
    assert_true(ref_cache_load(cache, key, CW, CH, &got));
    assert_memory_equal(got.ao, good.ao, sizeof(float) * CW * CH);
    ref_image_free(&got);

    /* A valid EXR of the right size with wrong content (AO 6.2). */
    float wrong[CW * CH];
    for (int i = 0; i < CW * CH; i++)
        wrong[i] = 6.2f;
    snprintf(path, sizeof path, "%s/%s/ao.exr", cache, key);
    assert_true(img_write(path, CW, CH, 1, wrong, err, sizeof err));
    assert_false(ref_cache_load(cache, key, CW, CH, &got));

    /* The recomputed entry replaces it: the next run hits. */
    assert_true(ref_cache_store(cache, key, &good, err, sizeof err));
    assert_true(ref_cache_load(cache, key, CW, CH, &got));
    assert_memory_equal(got.ao, good.ao, sizeof(float) * CW * CH);
    ref_image_free(&got);
    assert_int_equal(count_tmp(cache), 0);
    ref_image_free(&good);
    assert_true(outdir_remove_tree(cache));
}

static void test_cache_corrupt_entry_replaced(void **state)
{
    (void)state;
    char cache[] = "/tmp/curvao-cache-XXXXXX", err[512], path[512];
    make_scratch(cache);
    const char *key = "0123456789abcdef";
    ref_image good, got;
    fill_image(&good, 0.25f);
    assert_true(ref_cache_store(cache, key, &good, err, sizeof err));
    /* Truncate one file: a corrupt entry. */
    snprintf(path, sizeof path, "%s/%s/depth.exr", cache, key);
    write_text(path, "not an exr");
    assert_false(ref_cache_load(cache, key, CW, CH, &got));
    assert_true(ref_cache_store(cache, key, &good, err, sizeof err));
    assert_true(ref_cache_load(cache, key, CW, CH, &got));
    assert_memory_equal(got.depth, good.depth, sizeof(float) * CW * CH);
    ref_image_free(&got);
    ref_image_free(&good);
    assert_true(outdir_remove_tree(cache));
}

static void test_cache_stale_temporaries_removed(void **state)
{
    (void)state;
    char cache[] = "/tmp/curvao-cache-XXXXXX", stale[512], live[512];
    char file[600];
    make_scratch(cache);
    snprintf(stale, sizeof stale, "%s/00000000000000aa.tmp.%ld", cache,
             dead_pid());
    assert_int_equal(mkdir(stale, 0755), 0);
    snprintf(file, sizeof file, "%s/ao.exr", stale);
    write_text(file, "half");
    snprintf(live, sizeof live, "%s/00000000000000bb.tmp.%ld", cache,
             (long)getppid());
    assert_int_equal(mkdir(live, 0755), 0);
    ref_image got;
    assert_false(ref_cache_load(cache, "00000000000000cc", CW, CH, &got));
    assert_false(exists(stale));
    assert_true(exists(live)); /* a run still writing it */
    assert_true(outdir_remove_tree(cache));
}

/* ------------------------------------------------------------------ */
/* the benchmark                                                       */

static void test_bench_defaults_found_from_elsewhere(void **state)
{
    (void)state;
    char cwd[4096];
    assert_non_null(getcwd(cwd, sizeof cwd));
    assert_int_equal(chdir("/"), 0);
    bench_opts o;
    bench_opts_init(&o);
    bench_opts_defaults(&o);
    assert_true(o.scene_count >= 1);
    for (int i = 0; i < o.scene_count; i++) {
        assert_int_equal(access(o.scenes[i], R_OK), 0);
    }
    assert_non_null(o.stiff_dir);
    char path[4200];
    snprintf(path, sizeof path, "%s/scale_1.json", o.stiff_dir);
    assert_int_equal(access(path, R_OK), 0);
    assert_int_equal(chdir(cwd), 0);
}

/* curvao bench ARGS run from /tmp; its exit status. */
static int run_bench(const char *args)
{
    char cmd[8192];
    /* The bench runs gnuplot; in sanitizer builds the ASan runtime preloaded
       for this test would put gnuplot's own leaks under LeakSanitizer (as
       tests/CMakeLists.txt says for the scripted tests), so the child runs
       without the leak check. */
    snprintf(cmd, sizeof cmd,
             "cd /tmp && ASAN_OPTIONS=detect_leaks=0 '%s' bench %s "
             ">/dev/null 2>&1",
             CURVAO_CLI_PATH, args);
    int status = system(cmd);
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

#define SMALL_RUN                                                              \
    "--quick --no-stiff --no-sweeps --no-precompute --size 96x54 "             \
    "--method curv --frames 2 --seconds 0.02"

static void test_bench_bad_scene_exits_2_before_work(void **state)
{
    (void)state;
    char root[] = "/tmp/curvao-bench-XXXXXX", bad[512], out[512], args[4096];
    make_scratch(root);
    const char *good = CURVAO_SOURCE_DIR "/bench/scenes/spheres.json";
    snprintf(bad, sizeof bad, "%s/bad.json", root);
    write_text(bad, "{\"camera\": ");
    snprintf(out, sizeof out, "%s/out", root);
    const char *scenes[][2] = {{"/nonexistent/scene.json", NULL},
                               {bad, NULL},
                               {good, bad},
                               {good, "/nonexistent/scene.json"}};
    for (size_t i = 0; i < sizeof scenes / sizeof *scenes; i++) {
        int n = snprintf(args, sizeof args, SMALL_RUN " --out '%s'", out);
        for (int k = 0; k < 2 && scenes[i][k]; k++)
            n += snprintf(args + n, sizeof args - (size_t)n, " --scene '%s'",
                          scenes[i][k]);
        assert_int_equal(run_bench(args), 2);
        assert_false(exists(out)); /* nothing written */
        assert_int_equal(count_tmp(root), 0);
    }
    /* So is a per-vertex smoothing over vcurv's work bound on a good scene
       (a 512-segment sphere covered by the radius: ~1.7e10 visits). */
    char sphere[512];
    snprintf(sphere, sizeof sphere, "%s/sphere.json", root);
    write_text(sphere, "{\"camera\": {\"eye\": [0,1,3], \"target\": [0,0,0]},"
                       " \"ao\": {\"radius\": 0.5}, \"objects\": [{\"type\": "
                       "\"sphere\", \"radius\": 1, \"segments\": 512}]}");
    snprintf(args, sizeof args,
             "--quick --no-stiff --no-sweeps --no-precompute --size 96x54 "
             "--method curv --method curv-ball:source=mesh,smooth=1000 "
             "--scene '%s' --scene '%s' --out '%s'",
             good, sphere, out);
    assert_int_equal(run_bench(args), 2);
    assert_false(exists(out));
    assert_int_equal(count_tmp(root), 0);
    /* A bad stiff directory is bad input too. */
    snprintf(args, sizeof args,
             "--quick --no-sweeps --no-precompute --size 96x54 --method curv "
             "--scene '%s' --stiff /nonexistent --out '%s'",
             good, out);
    assert_int_equal(run_bench(args), 2);
    assert_false(exists(out));
    /* So is "/" as the output directory, or one too long to hold (not
       truncated into a partial tree). */
    snprintf(args, sizeof args, SMALL_RUN " --scene '%s' --out /", good);
    assert_int_equal(run_bench(args), 2);
    char longdir[1200];
    int n = snprintf(longdir, sizeof longdir, "%s", root);
    for (int i = 0; i < 10; i++)
        n += snprintf(longdir + n, sizeof longdir - (size_t)n, "/%s",
                      "dddddddddddddddddddddddddddddddddddddddddddddddddd"
                      "ddddddddddddddddddddddddddddddddddddddddddddddddd");
    snprintf(args, sizeof args, SMALL_RUN " --scene '%s' --out '%s'", good,
             longdir);
    assert_int_equal(run_bench(args), 2);
    assert_int_equal(count_tmp(root), 0);
    char first[700];
    snprintf(first, sizeof first, "%.*s", (int)(strlen(root) + 101), longdir);
    assert_false(exists(first));
    assert_true(outdir_remove_tree(root));
}

static void test_bench_output_atomic_from_tmp(void **state)
{
    (void)state;
    char root[] = "/tmp/curvao-bench-XXXXXX", out[512], stale[600];
    char args[4096], path[700];
    make_scratch(root);
    snprintf(out, sizeof out, "%s/out", root);
    /* What a killed run left: a partial temporary. */
    snprintf(stale, sizeof stale, "%s.tmp.%ld", out, dead_pid());
    assert_int_equal(mkdir(stale, 0755), 0);
    snprintf(path, sizeof path, "%s/results.csv", stale);
    write_text(path, "partial");
    snprintf(args, sizeof args,
             SMALL_RUN " --scene '%s/bench/scenes/spheres.json' --out '%s'",
             CURVAO_SOURCE_DIR, out);
    assert_int_equal(run_bench(args), 0);
    assert_false(exists(stale));
    snprintf(path, sizeof path, "%s/results.csv", out);
    assert_true(exists(path));
    snprintf(path, sizeof path, "%s/images", out);
    assert_true(exists(path));
    assert_int_equal(count_tmp(root), 0);
    assert_int_equal(count_tmp(out), 0);
    /* Running again into the same directory replaces it. */
    assert_int_equal(run_bench(args), 0);
    snprintf(path, sizeof path, "%s/results.json", out);
    assert_true(exists(path));
    assert_int_equal(count_tmp(root), 0);
    /* A directory of the user's own (here holding the run's log, as
       bench_smoke.sh has it) keeps what it had, and gets the results. */
    char mine[600];
    snprintf(mine, sizeof mine, "%s/mine", root);
    assert_int_equal(mkdir(mine, 0755), 0);
    snprintf(path, sizeof path, "%s/keep.txt", mine);
    write_text(path, "keep");
    snprintf(args, sizeof args,
             SMALL_RUN " --scene '%s/bench/scenes/spheres.json' --out '%s'",
             CURVAO_SOURCE_DIR, mine);
    assert_int_equal(run_bench(args), 0);
    assert_true(exists(path));
    snprintf(path, sizeof path, "%s/results.csv", mine);
    assert_true(exists(path));
    assert_int_equal(count_tmp(root), 0);
    assert_true(outdir_remove_tree(root));
}

/* A bad option value: exit 2 and one line that names the option, what it
   expected and what it got, not the whole usage text. */
static void test_bench_bad_option_values(void **state)
{
    (void)state;
    static const char *const cases[][2] = {
        {"--frames abc",
         "--frames: expected an integer in [1, 64], got \"abc\""},
        {"--frames 0", "--frames: expected an integer in [1, 64], got \"0\""},
        {"--path-frames 1",
         "--path-frames: expected an integer in [2, 10000], got \"1\""},
        {"--size 12", "--size: expected WxH with W and H integers in [1, "
                      "16384], got \"12\""},
        {"--sizes 640x360,2", "--sizes: expected a list of at most 8 sizes"},
        {"--seconds inf", "--seconds: expected a number of seconds > 0"},
        {"--target-stderr x",
         "--target-stderr: expected a number in (0, 1], got \"x\""},
        /* > 0 as a double, 0 as the float it is kept in */
        {"--target-stderr 1e-50", "--target-stderr: expected a number in (0, "
                                  "1], got \"1e-50\""},
        /* AO is in [0, 1]: a standard error above 1 means nothing (the
           range raytrace:stderr= takes) */
        {"--target-stderr 2",
         "--target-stderr: expected a number in (0, 1], got \"2\""},
        {"--backend vulkan",
         "--backend: expected egl or osmesa, got \"vulkan\""},
        {"--depth z", "--depth: expected linear, hw or hw-reverse"},
        {"--stiff /nonexistent", "--stiff: expected a directory"},
        {"--motion-spp 0", "--motion-spp: expected an integer in [1, 4096]"},
        /* a value a method narrows its knob against, refused as it is
           parsed, not as a failed row */
        {"--method curv:steps=5", "steps: expected 4, 6 or 8"},
        {"--method curv:slices=3", "slices: expected 2 or 4"},
    };
    char root[] = "/tmp/curvao-bench-XXXXXX", err[512], cmd[4096];
    make_scratch(root);
    snprintf(err, sizeof err, "%s/stderr.txt", root);
    for (size_t i = 0; i < sizeof cases / sizeof *cases; i++) {
        snprintf(cmd, sizeof cmd,
                 "cd /tmp && ASAN_OPTIONS=detect_leaks=0 '%s' bench %s "
                 "--out '%s/out' >/dev/null 2>'%s'",
                 CURVAO_CLI_PATH, cases[i][0], root, err);
        int status = system(cmd);
        char text[2048] = "";
        size_t n = th_read_text(err, text, sizeof text);
        printf("%s: %s", cases[i][0], text);
        assert_true(WIFEXITED(status) && WEXITSTATUS(status) == 2);
        assert_non_null(strstr(text, cases[i][1]));
        size_t lines = 0;
        for (size_t k = 0; k < n; k++)
            lines += text[k] == '\n';
        assert_int_equal(lines, 1);
        snprintf(cmd, sizeof cmd, "%s/out", root);
        assert_false(exists(cmd)); /* nothing written */
    }
    assert_true(outdir_remove_tree(root));
}

/* sh -c cmd's exit status (or -1) and stderr (into text); its files limited
 * to limit bytes (RLIMIT_FSIZE, SIGXFSZ ignored, both kept through exec: a
 * write past it fails with EFBIG, as one on a full disk fails). */
static int run_limited(const char *cmd, rlim_t limit, char *text, size_t size)
{
    int fds[2];
    assert_int_equal(pipe(fds), 0);
    pid_t p = fork();
    assert_true(p >= 0);
    if (p == 0) {
        struct rlimit rl = {limit, limit};
        int devnull = open("/dev/null", O_WRONLY);
        if (devnull < 0 || dup2(devnull, 1) < 0 || dup2(fds[1], 2) < 0 ||
            setrlimit(RLIMIT_FSIZE, &rl) != 0 ||
            signal(SIGXFSZ, SIG_IGN) == SIG_ERR)
            _exit(127);
        close(fds[0]);
        execl("/bin/sh", "sh", "-c", cmd, (char *)NULL);
        _exit(127);
    }
    close(fds[1]);
    /* drained to the end, so that the child never blocks on a full pipe */
    size_t n = 0;
    ssize_t got;
    char chunk[4096];
    while ((got = read(fds[0], chunk, sizeof chunk)) > 0)
        for (ssize_t i = 0; i < got && n + 1 < size; i++)
            text[n++] = chunk[i];
    text[n] = '\0';
    close(fds[0]);
    int status;
    assert_int_equal(waitpid(p, &status, 0), p);
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

/* An output the bench cannot write in full (every file past 4 KB refused,
   as by a full disk): exit 1, one line that names the file and says that
   nothing was published, and nothing is: the earlier output at --out stays
   as it was, no temporary is left. */
static void test_bench_failed_write_publishes_nothing(void **state)
{
    (void)state;
    char root[] = "/tmp/curvao-bench-XXXXXX", out[512], path[700];
    char cmd[4096], want[700];
    static char text[1 << 16];
    make_scratch(root);
    snprintf(out, sizeof out, "%s/out", root);
    assert_int_equal(mkdir(out, 0755), 0); /* an earlier run's output */
    snprintf(path, sizeof path, "%s/%s", out, OUTDIR_MARKER);
    write_text(path, "curvao output directory\n");
    snprintf(path, sizeof path, "%s/results.csv", out);
    write_text(path, "earlier");
    snprintf(cmd, sizeof cmd,
             "cd /tmp && ASAN_OPTIONS=detect_leaks=0 '%s' bench " SMALL_RUN
             " --scene '%s/bench/scenes/spheres.json' --out '%s'",
             CURVAO_CLI_PATH, CURVAO_SOURCE_DIR, out);
    int rc = run_limited(cmd, 4096, text, sizeof text);
    printf("%s", text);
    assert_int_equal(rc, 1);
    snprintf(want, sizeof want, "; nothing published at %s, left as it was",
             out);
    const char *last = strstr(text, "curvao bench: ");
    assert_non_null(last);
    assert_non_null(strstr(last, want));
    assert_non_null(strstr(last, root));             /* it names the file */
    assert_null(strstr(last + 1, "curvao bench: ")); /* one line */
    assert_null(strstr(last, ".tmp.")); /* not by the temporary's name */
    assert_null(strstr(text, "bench: results in"));
    char got[64] = "";
    th_read_text(path, got, sizeof got);
    assert_string_equal(got, "earlier");
    snprintf(path, sizeof path, "%s/results.json", out);
    assert_false(exists(path));
    assert_int_equal(count_tmp(root), 0);
    assert_int_equal(count_tmp(out), 0);
    assert_true(outdir_remove_tree(root));
}

/* The reference's --target-stderr takes (0, 1] too: AO is in [0, 1]. */
static void test_reference_target_stderr_range(void **state)
{
    (void)state;
    char root[] = "/tmp/curvao-ref-XXXXXX", err[512], cmd[4096], out[600];
    char ao[700];
    make_scratch(root);
    snprintf(err, sizeof err, "%s/stderr.txt", root);
    snprintf(out, sizeof out, "%s/out", root);
    snprintf(ao, sizeof ao, "%s/ao.exr", out);
    /* the last, 1 itself, is accepted (16 x 9 pixels: a moment's tracing) */
    static const char *const values[] = {"2", "0", "-0.5", "x", "nan", "1"};
    const size_t count = sizeof values / sizeof *values;
    for (size_t i = 0; i < count; i++) {
        snprintf(cmd, sizeof cmd,
                 "cd /tmp && ASAN_OPTIONS=detect_leaks=0 '%s' reference "
                 "--scene '%s/bench/scenes/spheres.json' --size 16x9 "
                 "--no-cache --quiet --target-stderr '%s' --out '%s' "
                 ">/dev/null 2>'%s'",
                 CURVAO_CLI_PATH, CURVAO_SOURCE_DIR, values[i], out, err);
        int status = system(cmd);
        char text[2048] = "", want[200];
        th_read_text(err, text, sizeof text);
        printf("--target-stderr %s: %s\n", values[i], text);
        assert_true(WIFEXITED(status));
        assert_int_equal(WEXITSTATUS(status), i + 1 == count ? 0 : 2);
        assert_int_equal(exists(ao), i + 1 == count);
        if (i + 1 == count)
            break;
        snprintf(want, sizeof want,
                 "curvao reference: --target-stderr: expected a number in "
                 "(0, 1], got \"%s\"\n",
                 values[i]);
        assert_string_equal(text, want); /* one line */
    }
    assert_true(outdir_remove_tree(root));
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_outdir_commit_abort_refuse),
        cmocka_unit_test(test_outdir_sweeps_stale),
        cmocka_unit_test(test_cache_wrong_content_refused_and_replaced),
        cmocka_unit_test(test_cache_corrupt_entry_replaced),
        cmocka_unit_test(test_cache_stale_temporaries_removed),
        cmocka_unit_test(test_bench_defaults_found_from_elsewhere),
        cmocka_unit_test(test_bench_bad_scene_exits_2_before_work),
        cmocka_unit_test(test_bench_output_atomic_from_tmp),
        cmocka_unit_test(test_bench_bad_option_values),
        cmocka_unit_test(test_bench_failed_write_publishes_nothing),
        cmocka_unit_test(test_reference_target_stderr_range),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
