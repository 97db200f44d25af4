/* outdir.c - see outdir.h. */
#ifndef _GNU_SOURCE
#define _GNU_SOURCE /* renameat2, nftw */
#endif

#include "outdir.h"
#include "util.h"

#include <dirent.h>
#include <errno.h>
#include <fcntl.h>
#include <ftw.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <sys/types.h>
#include <time.h>
#include <unistd.h>

bool outdir_pid_alive(long pid)
{
    if (pid <= 0)
        return false;
    return kill((pid_t)pid, 0) == 0 || errno == EPERM;
}

static int remove_one(const char *path, const struct stat *sb, int flag,
                      struct FTW *ftw)
{
    (void)sb, (void)flag, (void)ftw;
    remove(path); /* unlink or rmdir; what fails shows in the final check */
    return 0;
}

bool outdir_remove_tree(const char *path)
{
    struct stat sb;
    if (lstat(path, &sb) != 0)
        return errno == ENOENT;
    if (S_ISDIR(sb.st_mode))
        nftw(path, remove_one, 16, FTW_DEPTH | FTW_PHYS);
    else
        unlink(path);
    return lstat(path, &sb) != 0 && errno == ENOENT;
}

/* Splits path into its parent ("." when none) and last component. */
static bool split_path(const char *path, char *parent, size_t np, char *base,
                       size_t nb)
{
    size_t len = strlen(path);
    while (len > 1 && path[len - 1] == '/')
        len--;
    size_t slash = len;
    while (slash > 0 && path[slash - 1] != '/')
        slash--;
    size_t blen = len - slash;
    if (blen == 0 || blen >= nb)
        return false;
    memcpy(base, path + slash, blen);
    base[blen] = '\0';
    if (slash == 0) {
        if (np < 2)
            return false;
        strcpy(parent, ".");
    } else {
        size_t plen = slash > 1 ? slash - 1 : 1; /* "/x" -> "/" */
        if (plen >= np)
            return false;
        memcpy(parent, path, plen);
        parent[plen] = '\0';
    }
    return true;
}

/* NAME is BASE.tmp.<pid>... (any BASE when base is NULL); the pid or -1. */
static long stale_pid(const char *name, const char *base)
{
    const char *p;
    if (base) {
        size_t bl = strlen(base);
        if (strncmp(name, base, bl) != 0 || strncmp(name + bl, ".tmp.", 5) != 0)
            return -1;
        p = name + bl + 5;
    } else {
        const char *t = strstr(name, ".tmp.");
        if (!t || t == name)
            return -1;
        p = t + 5;
    }
    char *end;
    errno = 0;
    long pid = strtol(p, &end, 10);
    return end == p || errno != 0 || pid <= 0 ? -1 : pid;
}

int outdir_sweep_in(const char *parent, const char *base, double max_age_s)
{
    DIR *dir = opendir(parent);
    if (!dir)
        return 0;
    int removed = 0;
    time_t now = time(NULL);
    struct dirent *de;
    while ((de = readdir(dir)) != NULL) {
        long pid = stale_pid(de->d_name, base);
        if (pid < 0 || pid == (long)getpid())
            continue;
        char full[8192];
        int n = snprintf(full, sizeof full, "%s/%s", parent, de->d_name);
        struct stat sb;
        if (n < 0 || (size_t)n >= sizeof full || lstat(full, &sb) != 0)
            continue;
        bool old = difftime(now, sb.st_mtime) > max_age_s;
        if (!old && outdir_pid_alive(pid))
            continue;
        if (outdir_remove_tree(full))
            removed++;
    }
    closedir(dir);
    return removed;
}

int outdir_sweep_stale(const char *path, double max_age_s)
{
    char parent[4096], base[1024];
    if (!split_path(path, parent, sizeof parent, base, sizeof base))
        return 0;
    return outdir_sweep_in(parent, base, max_age_s);
}

static bool bad_final(const char *final)
{
    size_t len = strlen(final);
    while (len > 1 && final[len - 1] == '/')
        len--;
    size_t slash = len;
    while (slash > 0 && final[slash - 1] != '/')
        slash--;
    const char *b = final + slash;
    size_t blen = len - slash;
    return blen == 0 || (blen == 1 && b[0] == '.') ||
           (blen == 2 && b[0] == '.' && b[1] == '.') ||
           (blen == 1 && b[0] == '/');
}

/* What stands at final: nothing (or an empty directory), an earlier output
 * (it has the marker), a directory of someone else's, or no directory. */
typedef enum { FINAL_FREE, FINAL_OURS, FINAL_FOREIGN, FINAL_BAD } final_kind;

static final_kind classify(const char *final, char *err, size_t errlen)
{
    struct stat sb;
    if (lstat(final, &sb) != 0)
        return FINAL_FREE;
    if (!S_ISDIR(sb.st_mode)) {
        util_set_error(err, errlen, "%s: exists and is not a directory", final);
        return FINAL_BAD;
    }
    char marker[4200];
    snprintf(marker, sizeof marker, "%s/%s", final, OUTDIR_MARKER);
    if (access(marker, F_OK) == 0)
        return FINAL_OURS;
    DIR *dir = opendir(final);
    if (!dir) {
        util_set_error(err, errlen, "%s: cannot read directory: %s", final,
                       strerror(errno));
        return FINAL_BAD;
    }
    struct dirent *de;
    bool empty = true;
    while (empty && (de = readdir(dir)) != NULL)
        empty = strcmp(de->d_name, ".") == 0 || strcmp(de->d_name, "..") == 0;
    closedir(dir);
    return empty ? FINAL_FREE : FINAL_FOREIGN;
}

/* Moves each entry of from (the marker aside) into to, replacing an entry
 * of the same name (a directory in one exchange); then removes from. */
static bool merge_into(const char *from, const char *to, char *err,
                       size_t errlen)
{
    DIR *dir = opendir(from);
    if (!dir) {
        util_set_error(err, errlen, "%s: cannot read directory: %s", from,
                       strerror(errno));
        return false;
    }
    bool ok = true;
    struct dirent *de;
    while (ok && (de = readdir(dir)) != NULL) {
        if (strcmp(de->d_name, ".") == 0 || strcmp(de->d_name, "..") == 0 ||
            strcmp(de->d_name, OUTDIR_MARKER) == 0)
            continue;
        char src[8192], dst[8192];
        snprintf(src, sizeof src, "%s/%s", from, de->d_name);
        snprintf(dst, sizeof dst, "%s/%s", to, de->d_name);
        if (rename(src, dst) == 0)
            continue;
        int e = errno;
        if ((e == ENOTEMPTY || e == EEXIST || e == EISDIR || e == ENOTDIR) &&
            renameat2(AT_FDCWD, src, AT_FDCWD, dst, RENAME_EXCHANGE) == 0) {
            outdir_remove_tree(src); /* the entry it replaced */
            continue;
        }
        util_set_error(err, errlen, "%s: cannot rename into place: %s", dst,
                       strerror(errno));
        ok = false;
    }
    closedir(dir);
    if (ok)
        outdir_remove_tree(from);
    return ok;
}

bool outdir_begin(outdir *d, const char *final, char *err, size_t errlen)
{
    memset(d, 0, sizeof *d);
    size_t len = strlen(final);
    if (len == 0 || bad_final(final)) {
        util_set_error(err, errlen,
                       "\"%s\": expected a directory name (not \"/\", \".\" "
                       "or \"..\")",
                       final);
        return false;
    }
    while (len > 1 && final[len - 1] == '/')
        len--;
    char parent[4096], base[1024];
    int n = snprintf(d->tmp, sizeof d->tmp, "%.*s.tmp.%ld", (int)len, final,
                     (long)getpid());
    if (len >= sizeof d->final || n < 0 || (size_t)n >= sizeof d->tmp ||
        !split_path(final, parent, sizeof parent, base, sizeof base)) {
        util_set_error(err, errlen, "%.64s...: path too long", final);
        d->tmp[0] = '\0';
        return false;
    }
    memcpy(d->final, final, len);
    d->final[len] = '\0';
    if (classify(d->final, err, errlen) == FINAL_BAD ||
        !util_make_dirs(parent, err, errlen)) {
        d->tmp[0] = '\0';
        return false;
    }
    outdir_sweep_stale(d->final, OUTDIR_STALE_AGE_S);
    outdir_remove_tree(d->tmp); /* an earlier failure of this pid */
    if (mkdir(d->tmp, 0755) != 0) {
        util_set_error(err, errlen, "%s: cannot create directory: %s", d->tmp,
                       strerror(errno));
        d->tmp[0] = '\0';
        return false;
    }
    char marker[4200];
    snprintf(marker, sizeof marker, "%s/%s", d->tmp, OUTDIR_MARKER);
    FILE *f = fopen(marker, "w");
    if (!f || fputs("curvao output directory\n", f) < 0 || fclose(f) != 0) {
        util_set_error(err, errlen, "%s: cannot write: %s", marker,
                       strerror(errno));
        outdir_remove_tree(d->tmp);
        d->tmp[0] = '\0';
        return false;
    }
    return true;
}

bool outdir_commit(outdir *d, char *err, size_t errlen)
{
    if (!d->tmp[0]) {
        util_set_error(err, errlen, "%s: no output in progress", d->final);
        return false;
    }
    if (rename(d->tmp, d->final) == 0) { /* final absent (or empty) */
        d->tmp[0] = '\0';
        return true;
    }
    int e = errno;
    if (e == ENOTEMPTY || e == EEXIST) {
        switch (classify(d->final, err, errlen)) {
        case FINAL_OURS:
            if (renameat2(AT_FDCWD, d->tmp, AT_FDCWD, d->final,
                          RENAME_EXCHANGE) != 0)
                break;
            outdir_remove_tree(d->tmp); /* now the old output */
            d->tmp[0] = '\0';
            return true;
        case FINAL_FOREIGN:
            if (!merge_into(d->tmp, d->final, err, errlen))
                return false;
            d->tmp[0] = '\0';
            return true;
        case FINAL_FREE: /* emptied meanwhile: try once more */
            if (rename(d->tmp, d->final) != 0)
                break;
            d->tmp[0] = '\0';
            return true;
        case FINAL_BAD: return false;
        }
        e = errno;
    }
    util_set_error(err, errlen, "%s: cannot rename %s into place: %s", d->final,
                   d->tmp, strerror(e));
    return false;
}

void outdir_abort(outdir *d)
{
    if (d->tmp[0])
        outdir_remove_tree(d->tmp);
    d->tmp[0] = '\0';
}
