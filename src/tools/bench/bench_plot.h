/* bench_plot.h - the benchmark's plots through gnuplot (pngcairo), and the
 * gnuplot helpers the comparison sheets share. */
#ifndef CURVAO_BENCH_PLOT_H
#define CURVAO_BENCH_PLOT_H

#include "bench.h"

#include <stdbool.h>
#include <stddef.h>
#include <stdio.h>

/* Writes .dat files and plots.gp into run->dir/plots/ and runs gnuplot to
 * produce, in out_dir: error_vs_time_<scene>.png per scene with MAIN rows
 * (with the Pareto front), fps_vs_pixels.png (RESOLUTION rows and the
 * matching MAIN rows of the first scene that has RESOLUTION rows),
 * time_vs_radius.png and error_vs_radius.png (likewise for RADIUS rows:
 * AO time, and RMSE against the reference traced at each radius). Plots
 * without rows are skipped. False with a message when gnuplot is missing or
 * fails. */
bool bench_plot_all(const bench_run *run, const char *out_dir, char *err,
                    size_t n);

/* --- shared with bench_sheet.c ------------------------------------------- */

/* False with "install gnuplot-nox" when no gnuplot is on PATH (looked up
   once a process). */
bool bench_gnuplot_available(char *err, size_t n);
/* Runs `gnuplot script`, stderr into log_path; false with the log's first
 * line on failure. */
bool bench_gnuplot_run(const char *script, const char *log_path, char *err,
                       size_t n);
/* Writes s as a gnuplot single-quoted string (quotes doubled). */
void bench_gp_string(FILE *f, const char *s);
/* Copies name into out with every character outside [A-Za-z0-9._-] as '_'. */
void bench_file_stem(const char *name, char *out, size_t n);

#endif
