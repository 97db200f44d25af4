/* bench_exec.c - one benchmark session: the run's id and directories, the
 * GL context, the scenes in order with their sweeps, the stiff set, the
 * precompute timings, then the reports (bench_report.c, bench_plot.c). */
#include "bench_internal.h"
#include "bench_plot.h"
#include "util.h"

#include <stdarg.h>
#include <stdio.h>
#include <string.h>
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

/* Writes run->dir/name with the writer; a failure is logged, not fatal for
 * the other reports. */
static bool write_report(const bench_run *run, const char *name,
                         report_writer write)
{
    char path[1024], err[512];
    snprintf(path, sizeof path, "%s/%s", run->dir, name);
    if (write(run, path, err, sizeof err))
        return true;
    bench_log("bench: %s", err);
    return false;
}

static bool write_reports(bench_env *e)
{
    bool ok = write_report(&e->run, "results.csv", bench_write_csv);
    ok = write_report(&e->run, "results.json", bench_write_json) && ok;
    ok = write_report(&e->run, "results.md", bench_write_markdown) && ok;
    char err[512];
    if (!bench_plot_all(&e->run, e->images_dir, err, sizeof err)) {
        bench_log("bench: plots: %s", err);
        ok = false;
    }
    bench_print_markdown(&e->run, stdout);
    bench_log("bench: results in %s, plots and sheets in %s", e->run.dir,
              e->images_dir);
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

bench_status bench_execute(const bench_opts *o, char *err, size_t errlen)
{
    bench_env e;
    memset(&e, 0, sizeof e);
    e.o = o;
    name_run(&e);
    if (!util_make_dirs(e.run.dir, err, errlen) ||
        !util_make_dirs(e.images_dir, err, errlen) ||
        !ctx_create(o->backend, &e.c, err, errlen))
        return BENCH_STATUS_SETUP_FAILED;
    describe_machine(&e.run, e.c, o->backend);
    bench_log("bench: %s on %s (%s backend)", e.run.machine, e.run.renderer,
              e.run.backend);
    double t0 = util_now_s();
    for (int i = 0; i < o->scene_count; i++) {
        bench_scene sd;
        if (bench_scene_load(&e, o->scenes[i], o->width, o->height,
                             o->target_stderr, &sd)) {
            bench_run_scene(&e, &sd);
            if (i == 0 && o->sweeps) {
                bench_run_resolution_sweep(&e, &sd);
                bench_run_radius_sweep(&e, &sd);
            }
        }
        bench_scene_free(&sd);
    }
    if (o->stiff_dir)
        bench_run_stiff(&e);
    if (o->precompute)
        bench_run_precompute_all(&e);
    bool ok = write_reports(&e);
    bench_log("bench: %zu rows in %.0f s", e.run.count, util_now_s() - t0);
    for (int s = 0; s < 2; s++)
        glDeleteTextures(2, e.targets[s]);
    bench_run_free(&e.run);
    ctx_destroy(e.c);
    return ok ? BENCH_STATUS_OK : BENCH_STATUS_REPORT_FAILED;
}
