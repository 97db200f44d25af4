/* bench_gnuplot.c - the gnuplot helpers the benchmark's plots
 * (bench_plot.c, bench_path_report.c) and comparison sheets
 * (bench_sheet.c) share: is gnuplot there, run a script with its log,
 * quote a string for a script, a file stem from a name. Declared in
 * bench_plot.h. */
#include "bench_plot.h"
#include "util.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/wait.h>

#define GNUPLOT_PATH_MAX 1400

bool bench_gnuplot_available(char *err, size_t n)
{
    /* asked before every sheet and plot set: one shell a process answers
       it (the bench calls it from its main thread only) */
    static int found = -1;
    if (found < 0)
        found = system("command -v gnuplot >/dev/null 2>&1") == 0;
    if (found)
        return true;
    util_set_error(err, n,
                   "gnuplot not found: install gnuplot-nox "
                   "(apt-get install gnuplot-nox) to get plots and sheets");
    return false;
}

/* Single-quoted for the shell; a quote inside becomes '\''. */
static void shell_quote(const char *s, char *out, size_t n)
{
    size_t k = 0;
    if (n == 0)
        return;
    out[k++] = '\'';
    for (; *s && k + 5 < n; s++) {
        if (*s == '\'') {
            memcpy(out + k, "'\\''", 4);
            k += 4;
        } else {
            out[k++] = *s;
        }
    }
    if (k + 1 < n)
        out[k++] = '\'';
    out[k] = '\0';
}

static void first_line_of(const char *path, char *line, size_t n)
{
    line[0] = '\0';
    FILE *f = fopen(path, "r");
    if (!f)
        return;
    if (fgets(line, (int)n, f))
        line[strcspn(line, "\n")] = '\0';
    fclose(f);
}

bool bench_gnuplot_run(const char *script, const char *log_path, char *err,
                       size_t n)
{
    char qs[GNUPLOT_PATH_MAX], ql[GNUPLOT_PATH_MAX],
        cmd[2 * GNUPLOT_PATH_MAX + 32];
    shell_quote(script, qs, sizeof qs);
    shell_quote(log_path, ql, sizeof ql);
    snprintf(cmd, sizeof cmd, "gnuplot %s >%s 2>&1", qs, ql);
    int status = system(cmd);
    if (status != -1 && WIFEXITED(status) && WEXITSTATUS(status) == 0)
        return true;
    char line[512];
    first_line_of(log_path, line, sizeof line);
    util_set_error(err, n, "gnuplot %s failed (see %s): %s", script, log_path,
                   line[0] ? line : "no message");
    return false;
}

void bench_gp_string(FILE *f, const char *s)
{
    fputc('\'', f);
    for (; *s; s++) {
        if (*s == '\'')
            fputc('\'', f);
        fputc(*s, f);
    }
    fputc('\'', f);
}

void bench_file_stem(const char *name, char *out, size_t n)
{
    size_t k = 0;
    for (; *name && k + 1 < n; name++) {
        char c = *name;
        bool keep = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') ||
                    (c >= '0' && c <= '9') || c == '.' || c == '_' || c == '-';
        out[k++] = keep ? c : '_';
    }
    if (n)
        out[k] = '\0';
}
