/* bench_failures.c - runs that failed inside a session: recorded as they
 * happen (bench_fail), listed in results.json ("failures") and results.md
 * ("Failed runs"), and counted into the session's status, so that a method
 * that fails on one scene costs exit 1 while the other rows are still
 * written (README, "The command line": 0 ok, 1 a run failed). */
#include "bench_internal.h"

#include <cjson/cJSON.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

bool bench_add_failure(bench_run *run, const char *scene, const char *stage,
                       const char *setting, const char *error)
{
    if (run->failure_count == run->failure_cap) {
        size_t cap = run->failure_cap ? 2 * run->failure_cap : 8;
        bench_failure *f = realloc(run->failures, cap * sizeof *f);
        if (!f)
            return false;
        run->failures = f;
        run->failure_cap = cap;
    }
    bench_failure *f = &run->failures[run->failure_count++];
    snprintf(f->scene, sizeof f->scene, "%s", scene ? scene : "");
    snprintf(f->stage, sizeof f->stage, "%s", stage ? stage : "");
    snprintf(f->setting, sizeof f->setting, "%s", setting ? setting : "");
    snprintf(f->error, sizeof f->error, "%s", error ? error : "");
    return true;
}

void bench_fail(bench_env *e, const char *scene, const char *stage,
                const char *setting, const char *fmt, ...)
{
    char msg[512];
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(msg, sizeof msg, fmt, ap);
    va_end(ap);
    bench_log("bench: %s%s%s%s%s (%s)", scene, scene[0] ? ": " : "", setting,
              setting[0] ? ": " : "", msg, stage);
    e->failures++;
    if (!bench_add_failure(&e->run, scene, stage, setting, msg))
        bench_log("bench: out of memory recording the failure above");
}

bool bench_json_add_failures(const bench_run *run, cJSON *root)
{
    cJSON *list = cJSON_AddArrayToObject(root, "failures");
    bool ok = list != NULL;
    for (size_t i = 0; ok && i < run->failure_count; i++) {
        const bench_failure *f = &run->failures[i];
        cJSON *o = cJSON_CreateObject();
        ok = o && cJSON_AddItemToArray(list, o);
        if (!ok)
            cJSON_Delete(o);
        ok = ok && cJSON_AddStringToObject(o, "scene", f->scene) &&
             cJSON_AddStringToObject(o, "stage", f->stage) &&
             cJSON_AddStringToObject(o, "setting", f->setting) &&
             cJSON_AddStringToObject(o, "error", f->error);
    }
    return ok;
}

/* Markdown table cells hold no bare '|' and no line break. */
static void md_cell(FILE *f, const char *s)
{
    for (; *s; s++) {
        if (*s == '|')
            fputc('\\', f);
        fputc(*s == '\n' || *s == '\r' ? ' ' : *s, f);
    }
}

void bench_print_failures(const bench_run *run, FILE *f)
{
    if (!run->failure_count)
        return;
    fprintf(f,
            "\n## Failed runs\n\n%zu run(s) failed; their rows are missing "
            "above and the session's exit status is 1.\n\n"
            "| scene | stage | method / setting | error |\n"
            "|---|---|---|---|\n",
            run->failure_count);
    for (size_t i = 0; i < run->failure_count; i++) {
        const bench_failure *r = &run->failures[i];
        fputs("| ", f);
        md_cell(f, r->scene);
        fputs(" | ", f);
        md_cell(f, r->stage);
        fputs(" | ", f);
        if (r->setting[0]) {
            fputc('`', f);
            md_cell(f, r->setting);
            fputc('`', f);
        }
        fputs(" | ", f);
        md_cell(f, r->error);
        fputs(" |\n", f);
    }
}
