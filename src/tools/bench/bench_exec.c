/* bench_exec.c - one benchmark session: the run's id and directories, the
 * GL context, the scenes in order with their sweeps, the stiff set, the
 * precompute timings, then the reports (bench_report.c, bench_plot.c). */
#include "bench_internal.h"
#include "bench_plot.h"
#include "outdir.h"
#include "scene.h"
#include "util.h"

#include <ctype.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdio.h>
#include <string.h>
#include <sys/stat.h>
#include <sys/utsname.h>
#include <time.h>
#include <unistd.h>

void bench_log(const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    vfprintf(stderr, fmt, ap);
    va_end(ap);
    fputc('\n', stderr);
}

/* c may follow a whole directory name in a path (so that "x.tmp.12" is not
 * taken for the start of "x.tmp.123"). */
static bool name_ends(char c)
{
    return !(isalnum((unsigned char)c) || c == '.' || c == '_' || c == '-');
}

void bench_final_path(const bench_env *e, const char *text, char *out, size_t n)
{
    /* The images first: inside the run directory it is the same rename,
       outside it its own temporary (bench_execute). */
    const char *from[2] = {e->images_dir, e->run.dir};
    const char *to[2] = {e->final_images, e->final_dir};
    size_t k = 0;
    if (n == 0)
        return;
    for (const char *p = text; *p && k + 1 < n;) {
        bool swapped = false;
        for (int i = 0; i < 2 && !swapped; i++) {
            size_t len = strlen(from[i]), room = n - k;
            if (len == 0 || strncmp(p, from[i], len) != 0 || !name_ends(p[len]))
                continue;
            int w = snprintf(out + k, room, "%s", to[i]);
            k += w < 0 ? 0 : ((size_t)w < room ? (size_t)w : room - 1);
            p += len;
            swapped = true;
        }
        if (!swapped)
            out[k++] = *p++;
    }
    out[k] = '\0';
}

void bench_write_failed(bench_env *e, const char *fmt, ...)
{
    char raw[1024], msg[sizeof e->write_failure];
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(raw, sizeof raw, fmt, ap);
    va_end(ap);
    bench_final_path(e, raw, msg, sizeof msg);
    bench_log("bench: %s", msg);
    if (e->write_failures++ == 0) {
        /* bench_execute's closing line goes on after it */
        size_t len = strlen(msg);
        while (len > 0 &&
               (msg[len - 1] == '.' || isspace((unsigned char)msg[len - 1])))
            msg[--len] = '\0';
        memcpy(e->write_failure, msg, sizeof msg);
    }
}

static void describe_machine(bench_run *run, const ctx *c, ctx_backend b)
{
    struct utsname u;
    char model[128] = "";
    FILE *f = fopen("/proc/cpuinfo", "r");
    char line[256];
    while (f && fgets(line, sizeof line, f))
        if (strncmp(line, "model name", 10) == 0) {
            char *colon = strchr(line, ':');
            snprintf(model, sizeof model, "%.127s", colon ? colon + 2 : line);
            model[strcspn(model, "\n")] = '\0';
            break;
        }
    if (f)
        fclose(f);
    uname(&u);
    snprintf(run->machine, sizeof run->machine, "%s, %ld cores, %s", model,
             sysconf(_SC_NPROCESSORS_ONLN), u.machine);
    snprintf(run->renderer, sizeof run->renderer, "%s", ctx_renderer(c));
    snprintf(run->backend, sizeof run->backend, "%s", ctx_backend_name(b));
}

typedef bool (*report_writer)(const bench_run *run, const char *path, char *err,
                              size_t errlen);

/* Writes run.dir/name with the writer; a failure is recorded (nothing is
 * published then), and the other reports are still tried, so that the log
 * lists every file that failed. */
static void write_report(bench_env *e, const char *name, report_writer write)
{
    char path[1024], err[1024];
    snprintf(path, sizeof path, "%s/%s", e->run.dir, name);
    if (!write(&e->run, path, err, sizeof err))
        bench_write_failed(e, "%s", err);
}

/* results.json names the run's final directory, not the temporary one (the
 * run written is always the bench_env's own). */
static bool write_json_final(const bench_run *run, const char *path, char *err,
                             size_t errlen)
{
    const bench_env *e =
        (const bench_env *)((const char *)run - offsetof(bench_env, run));
    bench_run shown = *run;
    snprintf(shown.dir, sizeof shown.dir, "%s", e->final_dir);
    return bench_write_json(&shown, path, err, errlen);
}

/* False when gnuplot is missing: a tool the plots need, not a failed
 * write, so the tables are still published without the plots (and the exit
 * status says so); failed writes are in e->write_failures. */
static bool write_reports(bench_env *e)
{
    write_report(e, "results.csv", bench_write_csv);
    write_report(e, "results.json", write_json_final);
    write_report(e, "results.md", bench_write_markdown);
    write_report(e, "summary.md", bench_write_summary);
    char err[1024];
    bool ok = bench_gnuplot_available(err, sizeof err);
    if (!ok)
        bench_log("bench: plots: %s", err);
    else if (!bench_plot_all(&e->run, e->images_dir, err, sizeof err))
        bench_write_failed(e, "plots: %s", err);
    if (e->o->paths) {
        double t0 = util_now_s();
        if (!bench_write_path_outputs(e, ok, err, sizeof err))
            bench_write_failed(e, "path outputs: %s", err);
        bench_log("bench: path: plots and path_frames.csv took %.1f s",
                  util_now_s() - t0);
    }
    bench_print_markdown(&e->run, stdout);
    return ok;
}

/* The run's id (given, or the start time) and where its files go. */
static void name_run(bench_env *e)
{
    const bench_opts *o = e->o;
    time_t now = time(NULL);
    if (o->run_id)
        snprintf(e->run.id, sizeof e->run.id, "%s", o->run_id);
    else
        strftime(e->run.id, sizeof e->run.id, "%Y%m%d-%H%M%S", localtime(&now));
    if (o->out_dir)
        snprintf(e->run.dir, sizeof e->run.dir, "%s", o->out_dir);
    else
        snprintf(e->run.dir, sizeof e->run.dir, "bench/results/%s", e->run.id);
    if (o->images_dir)
        snprintf(e->images_dir, sizeof e->images_dir, "%s", o->images_dir);
    else
        snprintf(e->images_dir, sizeof e->images_dir, "%s/images", e->run.dir);
}

/* The scene loads, and every method of o takes it (pipe_check_method:
 * a per-vertex smoothing over its work bound is bad input too); has_path
 * (if given) is set when it has a camera_path. */
static bool validate_scene(const bench_opts *o, const char *path,
                           bool *has_path, char *err, size_t errlen)
{
    scene s;
    scene_error se;
    if (!pipe_load_scene(path, &s, &se)) {
        util_set_error(err, errlen, "%s", se.msg);
        return false;
    }
    if (has_path && scene_has_path(&s))
        *has_path = true;
    bool ok = true;
    for (int i = 0; ok && i < o->method_count; i++) {
        pipe_method m;
        ok = pipe_parse_method(o->methods[i], &m, err, errlen) &&
             pipe_check_method(&m, &s, err, errlen);
    }
    for (int i = 0; ok && o->paths && i < o->path_method_count; i++) {
        pipe_method m;
        ok = pipe_parse_method(o->path_methods[i], &m, err, errlen) &&
             pipe_check_method(&m, &s, err, errlen);
    }
    scene_free(&s);
    return ok;
}

bool bench_validate(const bench_opts *o, char *err, size_t errlen)
{
    if (o->scene_count < 1) {
        util_set_error(err, errlen, "no scene to run");
        return false;
    }
    for (int i = 0; i < o->method_count; i++) {
        pipe_method m;
        if (!pipe_parse_method(o->methods[i], &m, err, errlen))
            return false;
        if (m.kind != PIPE_KIND_AO) {
            util_set_error(err, errlen,
                           "--method %s: raytrace is the reference, not a row",
                           o->methods[i]);
            return false;
        }
    }
    for (int i = 0; o->paths && i < o->path_method_count; i++) {
        pipe_method m;
        char msg[512];
        if (!pipe_parse_method(o->path_methods[i], &m, msg, sizeof msg) ||
            m.kind != PIPE_KIND_AO) {
            util_set_error(
                err, errlen, "path method \"%s\": %s", o->path_methods[i],
                m.kind != PIPE_KIND_AO ? "raytrace is the reference" : msg);
            return false;
        }
    }
    bool any_path = false;
    for (int i = 0; i < o->scene_count; i++)
        if (!validate_scene(o, o->scenes[i], &any_path, err, errlen))
            return false;
    if (o->paths && !any_path) {
        util_set_error(err, errlen,
                       "--path: no scene has a camera_path (README: scene "
                       "files)");
        return false;
    }
    /* The stiff set runs the sheet's presets, not o's methods. */
    bench_opts stiff_opts = {.method_count = 0};
    if (!o->stiff_dir)
        return true;
    struct stat st;
    if (stat(o->stiff_dir, &st) != 0 || !S_ISDIR(st.st_mode)) {
        util_set_error(err, errlen,
                       "--stiff: expected a directory of the stiff scenes "
                       "(%s.json, ...), got \"%s\"",
                       bench_stiff_scenes[0].name, o->stiff_dir);
        return false;
    }
    for (int i = 0; i < bench_stiff_scene_count; i++) {
        char path[4096];
        snprintf(path, sizeof path, "%s/%s.json", o->stiff_dir,
                 bench_stiff_scenes[i].name);
        if (!validate_scene(&stiff_opts, path, NULL, err, errlen)) {
            size_t len = errlen ? strlen(err) : 0;
            if (len + 1 < errlen)
                util_set_error(err + len, errlen - len, " (--stiff %s)",
                               o->stiff_dir);
            return false;
        }
    }
    return true;
}

/* A path under dir ("dir/x" or dir itself) gets its rest in *rest. */
static bool path_under(const char *path, const char *dir, const char **rest)
{
    size_t n = strlen(dir);
    while (n > 1 && dir[n - 1] == '/')
        n--;
    if (strncmp(path, dir, n) != 0 || (path[n] != '/' && path[n] != '\0'))
        return false;
    *rest = path + n;
    return true;
}

/* The run directory (and the images directory when it lies elsewhere)
 * become temporaries that bench_execute renames into place at the end. */
static bool begin_outputs(bench_env *e, outdir *od, outdir *oi,
                          bool *own_images, char *err, size_t errlen)
{
    /* Room for ".tmp.<pid>" and "/images" after the names given. */
    const bench_opts *o = e->o;
    size_t out_max = sizeof e->run.dir - 33,
           img_max = sizeof e->images_dir - 33;
    if (o->out_dir && strlen(o->out_dir) > out_max) {
        util_set_error(err, errlen, "--out: path too long (at most %zu bytes)",
                       out_max);
        return false;
    }
    if (o->images_dir && strlen(o->images_dir) > img_max) {
        util_set_error(err, errlen,
                       "--images: path too long (at most %zu bytes)", img_max);
        return false;
    }
    snprintf(e->final_dir, sizeof e->final_dir, "%s", e->run.dir);
    snprintf(e->final_images, sizeof e->final_images, "%s", e->images_dir);
    const char *rest = NULL;
    *own_images = !path_under(e->final_images, e->final_dir, &rest);
    if (!outdir_begin(od, e->final_dir, err, errlen))
        return false;
    bool ok = strlen(od->tmp) < sizeof e->run.dir;
    if (ok)
        snprintf(e->run.dir, sizeof e->run.dir, "%s", od->tmp);
    if (ok && *own_images) {
        ok = outdir_begin(oi, e->final_images, err, errlen);
        if (ok && strlen(oi->tmp) >= sizeof e->images_dir) {
            outdir_abort(oi);
            ok = false;
        }
        if (ok)
            snprintf(e->images_dir, sizeof e->images_dir, "%s", oi->tmp);
    } else if (ok) {
        int len = snprintf(e->images_dir, sizeof e->images_dir, "%s%s", od->tmp,
                           rest);
        ok = len > 0 && (size_t)len < sizeof e->images_dir &&
             util_make_dirs(e->images_dir, err, errlen);
    }
    if (!ok) {
        if (!err[0])
            util_set_error(err, errlen, "%s: path too long", e->final_dir);
        outdir_abort(od);
    }
    return ok;
}

bench_status bench_execute(const bench_opts *o, char *err, size_t errlen)
{
    bench_env e;
    memset(&e, 0, sizeof e);
    e.o = o;
    name_run(&e);
    if (errlen)
        err[0] = '\0';
    if (!bench_validate(o, err, errlen))
        return BENCH_STATUS_BAD_INPUT;
    outdir od, oi;
    bool own_images = false;
    if (!begin_outputs(&e, &od, &oi, &own_images, err, errlen))
        return BENCH_STATUS_BAD_INPUT;
    if (!ctx_create(o->backend, &e.c, err, errlen)) {
        outdir_abort(&od);
        if (own_images)
            outdir_abort(&oi);
        return BENCH_STATUS_SETUP_FAILED;
    }
    describe_machine(&e.run, e.c, o->backend);
    bench_log("bench: %s on %s (%s backend)", e.run.machine, e.run.renderer,
              e.run.backend);
    double t0 = util_now_s();
    for (int i = 0; o->still && i < o->scene_count; i++) {
        bench_scene sd;
        char why[1024];
        if (bench_scene_load(&e, o->scenes[i], o->width, o->height,
                             o->target_stderr, &sd, why, sizeof why)) {
            bench_run_scene(&e, &sd);
            if (i == 0 && o->sweeps) {
                bench_run_resolution_sweep(&e, &sd);
                bench_run_radius_sweep(&e, &sd);
            }
        } else {
            bench_fail(&e, sd.name, "main", "", "%s", why);
        }
        bench_scene_free(&sd);
    }
    if (o->stiff_dir)
        bench_run_stiff(&e);
    if (o->precompute)
        bench_run_precompute_all(&e);
    if (o->paths)
        bench_run_paths(&e);
    bool ok = write_reports(&e);
    /* A failed write publishes nothing: a half-written directory would pass
       for a run's results, and the earlier output at --out stays. */
    bool published = false;
    if (e.write_failures == 0) {
        char msg[1024];
        published = outdir_commit(&od, msg, sizeof msg) &&
                    (!own_images || outdir_commit(&oi, msg, sizeof msg));
        if (!published) {
            bench_log("bench: %s", msg);
            ok = false;
        }
    }
    outdir_abort(&od); /* what did not go into place */
    if (own_images)
        outdir_abort(&oi);
    if (published)
        bench_log("bench: results in %s, plots and sheets in %s", e.final_dir,
                  e.final_images);
    bench_log("bench: %zu rows in %.0f s", e.run.count, util_now_s() - t0);
    if (e.failures && published)
        bench_log("bench: %d run(s) failed (listed in results.json and "
                  "results.md): exit status 1",
                  e.failures);
    else if (e.failures)
        bench_log("bench: %d run(s) failed (logged above)", e.failures);
    if (e.write_failures)
        util_set_error(err, errlen,
                       "%s; nothing published at %s%s%s, left as %s (%d "
                       "failed write%s, logged above)",
                       e.write_failure, e.final_dir, own_images ? " nor " : "",
                       own_images ? e.final_images : "",
                       own_images ? "they were" : "it was", e.write_failures,
                       e.write_failures == 1 ? "" : "s");
    for (int s = 0; s < 2; s++)
        glDeleteTextures(2, e.targets[s]);
    bench_run_free(&e.run);
    ctx_destroy(e.c);
    if (e.write_failures)
        return BENCH_STATUS_WRITE_FAILED;
    if (!ok)
        return BENCH_STATUS_REPORT_FAILED;
    return e.failures ? BENCH_STATUS_RUN_FAILED : BENCH_STATUS_OK;
}
