/* bench_path_report.c - the path suite's own outputs: its table in
 * results.md (bench_print_path_markdown), OUT/path_frames.csv
 * (every timed frame of every path run: what the frame-time figures are
 * computed from) and two gnuplot plots per scene in the images directory:
 * frametime_<scene>.png (frame time along the path, one line per method)
 * and flicker_vs_time_<scene>.png (motion flicker against AO time, the
 * temporal counterpart of error_vs_time; the reference's own flicker, less
 * its noise, is the dashed line: a method's excess is its height above
 * it). The rows themselves go to results.csv/json with the others
 * (bench_report.c). */
#include "bench_internal.h"
#include "bench_plot.h"
#include "util.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

static bool write_frames_csv(const bench_run *run, char *err, size_t n)
{
    char path[700], tmp[720];
    snprintf(path, sizeof path, "%s/path_frames.csv", run->dir);
    snprintf(tmp, sizeof tmp, "%s.tmp", path);
    FILE *f = fopen(tmp, "w");
    if (!f) {
        util_set_error(err, n, "%s: cannot write", tmp);
        return false;
    }
    fputs("run_id,scene,setting,frame,t_s,frame_ms,ao_ms\n", f);
    for (size_t i = 0; i < run->trace_count; i++) {
        const bench_path_trace *t = &run->traces[i];
        for (int k = 0; k < t->frames; k++)
            fprintf(f, "%s,%s,\"%s\",%d,%.6f,%.4f,%.4f\n", run->id, t->scene,
                    t->setting, k, t->t_s[k], t->frame_ms[k], t->ao_ms[k]);
    }
    bool ok = !ferror(f);
    ok = fclose(f) == 0 && ok;
    if (ok && rename(tmp, path) != 0)
        ok = false;
    if (!ok) {
        remove(tmp);
        util_set_error(err, n, "%s: cannot write", path);
    }
    return ok;
}

/* frametime_<scene>: one data block per trace of the scene. */
static bool plot_frametime(const bench_run *run, const char *scene,
                           const char *plots, const char *images, FILE *gp)
{
    char stem[80], dat[900], png[1200];
    bench_file_stem(scene, stem, sizeof stem);
    snprintf(dat, sizeof dat, "%s/frametime_%s.dat", plots, stem);
    snprintf(png, sizeof png, "%s/frametime_%s.png", images, stem);
    FILE *f = fopen(dat, "w");
    if (!f)
        return false;
    fputs("reset\nset output ", gp);
    bench_gp_string(gp, png);
    fprintf(gp,
            "\nset title 'Frame time along the camera path - %s "
            "(G-buffer + AO + composite)'\n",
            scene);
    fputs("set grid\nset key outside right top box\nset xlabel 'path time, "
          "s'\nset ylabel 'frame time, ms'\nset yrange [0:*]\nplot ",
          gp);
    int block = 0;
    for (size_t i = 0; i < run->trace_count; i++) {
        const bench_path_trace *t = &run->traces[i];
        if (strcmp(t->scene, scene) != 0)
            continue;
        for (int k = 0; k < t->frames; k++)
            fprintf(f, "%.6f %.4f\n", t->t_s[k], t->frame_ms[k]);
        fputs("\n\n", f);
        if (block)
            fputs(", \\\n  ", gp);
        bench_gp_string(gp, dat);
        fprintf(gp, " index %d using 1:2 with lines lw 1.5 title ", block);
        bench_gp_string(gp, t->label);
        block++;
    }
    fputc('\n', gp);
    bool ok = !ferror(f);
    return fclose(f) == 0 && ok;
}

/* flicker_vs_time_<scene>: a point per method, the reference as a line. */
static bool plot_flicker(const bench_run *run, const char *scene,
                         const char *plots, const char *images, FILE *gp)
{
    char stem[80], dat[900], png[1200];
    bench_file_stem(scene, stem, sizeof stem);
    snprintf(dat, sizeof dat, "%s/flicker_%s.dat", plots, stem);
    snprintf(png, sizeof png, "%s/flicker_vs_time_%s.png", images, stem);
    FILE *f = fopen(dat, "w");
    if (!f)
        return false;
    double ref = -1;
    for (size_t i = 0; i < run->count; i++) {
        const bench_row *r = &run->rows[i];
        if (r->kind != BENCH_KIND_PATH || strcmp(r->scene, scene) != 0)
            continue;
        if (strcmp(r->method, "raytrace") == 0) {
            ref = r->flicker_ref;
            continue;
        }
        if (r->flicker < 0 || !(r->ao.median > 0))
            continue;
        fprintf(f, "%.6g %.6g \"%s\"\n", r->ao.median, r->flicker, r->label);
    }
    bool ok = !ferror(f);
    ok = fclose(f) == 0 && ok;
    fputs("reset\nset output ", gp);
    bench_gp_string(gp, png);
    fprintf(gp, "\nset title 'Motion flicker against AO time - %s'\n", scene);
    fputs("set logscale x\nset grid\nset key outside right top box\n"
          "set xlabel 'AO time along the path, ms (median, log scale)'\n"
          "set ylabel 'RMS change against the reprojected previous frame'\n"
          "set yrange [0:*]\nset offsets graph 0.1, graph 0.3, graph 0.1, 0\n"
          "plot ",
          gp);
    bench_gp_string(gp, dat);
    fputs(" using 1:2 with points pt 7 ps 1.4 title 'methods', \\\n  ", gp);
    bench_gp_string(gp, dat);
    fputs(" using 1:2:3 with labels offset 0,0.8 font ',8' notitle", gp);
    if (ref >= 0)
        fprintf(gp,
                ", \\\n  %.6g with lines dt 2 lw 1.5 lc 'black' title "
                "'reference, less its own noise'",
                ref);
    fputc('\n', gp);
    return ok;
}

bool bench_write_path_outputs(const bench_env *e, bool with_plots, char *err,
                              size_t errlen)
{
    const bench_run *run = &e->run;
    if (!write_frames_csv(run, err, errlen))
        return false;
    if (run->trace_count == 0 || !with_plots)
        return true;
    char plots[700], script[800], log[800];
    snprintf(plots, sizeof plots, "%s/plots", run->dir);
    if (!util_make_dirs(plots, err, errlen))
        return false;
    snprintf(script, sizeof script, "%s/path_plots.gp", plots);
    snprintf(log, sizeof log, "%s/path_plots.log", plots);
    FILE *gp = fopen(script, "w");
    if (!gp) {
        util_set_error(err, errlen, "%s: cannot write", script);
        return false;
    }
    fputs("set terminal pngcairo size 960,540 font 'sans,10'\n", gp);
    bool ok = true;
    for (size_t i = 0; ok && i < run->count; i++) {
        const bench_row *r = &run->rows[i];
        if (r->kind != BENCH_KIND_PATH ||
            bench_scene_seen_before(run, i, BENCH_KIND_PATH))
            continue;
        ok = plot_frametime(run, r->scene, plots, e->images_dir, gp) &&
             plot_flicker(run, r->scene, plots, e->images_dir, gp);
    }
    ok = fclose(gp) == 0 && ok;
    if (!ok) {
        util_set_error(err, errlen, "%s: cannot write the plot data", plots);
        return false;
    }
    return bench_gnuplot_run(script, log, err, errlen);
}

static void md_cell(FILE *f, double v, const char *fmt)
{
    if (v < 0 || !isfinite(v))
        fputs(" - |", f);
    else {
        fputc(' ', f);
        fprintf(f, fmt, v);
        fputs(" |", f);
    }
}

void bench_print_path_markdown(const bench_run *run, FILE *f)
{
    bool any = false;
    for (size_t i = 0; i < run->count; i++) {
        const bench_row *r = &run->rows[i];
        if (r->kind != BENCH_KIND_PATH)
            continue;
        if (!bench_scene_seen_before(run, i, BENCH_KIND_PATH)) {
            if (!any)
                fputs("\n## Camera paths: frame time and temporal stability\n"
                      "\nFrame = G-buffer + AO + composite along the whole "
                      "path; flicker over consecutive 30 fps frames "
                      "(README: Camera paths and temporal stability); "
                      "excess = flicker - the reference's flicker less its "
                      "own noise.\n",
                      f);
            any = true;
            fprintf(f,
                    "\n### %s (%dx%d, %d frames; motion at the reference's "
                    "size)\n\n| setting | frame ms median | p95 | p99 | 1 %% "
                    "low fps | AO ms median | AO p99 | flicker | excess | "
                    "still noise mean | p95 |\n|---|---|---|---|---|---|---|"
                    "---|---|---|---|\n",
                    r->scene, r->width, r->height, r->path_frames);
        }
        fprintf(f, "| %s |", r->setting);
        bool ref = strcmp(r->method, "raytrace") == 0;
        md_cell(f, ref ? -1 : r->frame.median, "%.1f");
        md_cell(f, r->frame_p95, "%.1f");
        md_cell(f, r->frame_p99, "%.1f");
        md_cell(f, r->fps_low1, "%.1f");
        md_cell(f, ref ? -1 : r->ao.median, "%.2f");
        md_cell(f, r->ao_p99, "%.2f");
        md_cell(f, r->flicker, "%.4f");
        if (ref)
            fprintf(f, " (%.4f less noise) |", r->flicker_ref);
        else if (isfinite(r->flicker_excess))
            fprintf(f, " %+.4f |", r->flicker_excess);
        else
            fputs(" - |", f);
        md_cell(f, r->still_noise_mean, "%.5f");
        md_cell(f, r->still_noise_p95, "%.5f");
        fputc('\n', f);
    }
}
