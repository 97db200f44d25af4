/* outdir.h - whole-directory atomic outputs: a run writes into a temporary
 * sibling of its output directory and renames it into place in one step, so
 * a reader sees the old directory or the new one, never a mix; temporaries
 * of killed runs are removed by the next run. Prefix `outdir_`.
 *
 *   outdir d;
 *   if (!outdir_begin(&d, "bench/results/x", err, n)) ...   // d.tmp exists
 *   ... write everything under d.tmp ...
 *   if (!outdir_commit(&d, err, n)) ...   // d.tmp is now "bench/results/x"
 *   (or outdir_abort(&d) on failure: d.tmp removed, the final untouched)
 *
 * The temporary is FINAL.tmp.<pid>, with a marker file (OUTDIR_MARKER).
 * The commit is one rename when FINAL is absent or empty, and one exchange
 * (renameat2 RENAME_EXCHANGE) when FINAL carries the marker (an earlier
 * output, whose contents are then removed). A FINAL that is a directory of
 * someone else's (non-empty, no marker: a shared images/ folder, a folder
 * holding a log) is never deleted: each top-level entry of the temporary is
 * moved into it whole, replacing one of the same name, and other entries
 * stay. */
#ifndef CURVAO_OUTDIR_H
#define CURVAO_OUTDIR_H

#include <stdbool.h>
#include <stddef.h>

#define OUTDIR_MARKER ".curvao-output"
/* A temporary whose run is still alive is left alone unless it is older
 * than this (a pid reused by another process). */
#define OUTDIR_STALE_AGE_S (24.0 * 3600.0)

typedef struct outdir {
    char final[4096];
    char tmp[4096]; /* "" once committed or aborted */
} outdir;

/* Checks final (not "", "/", ".", "..", nor ending in them; an existing
 * final must be a directory), makes its parent, removes stale temporaries
 * of final (outdir_sweep_stale) and creates d->tmp with the marker. False
 * with a message (nothing created). */
bool outdir_begin(outdir *d, const char *final, char *err, size_t errlen);
/* Puts d->tmp in final's place (above); false with a message, d->tmp then
 * left for outdir_abort. */
bool outdir_commit(outdir *d, char *err, size_t errlen);
/* Removes d->tmp and everything in it; final is untouched. */
void outdir_abort(outdir *d);

/* Removes the siblings of path named BASE.tmp.<pid>[anything] (BASE =
 * path's last component) whose process <pid> is not alive, or which are
 * older than max_age_s; files and whole directories. Returns how many. */
int outdir_sweep_stale(const char *path, double max_age_s);
/* The same over the entries of directory parent named BASE.tmp.<pid>...;
 * base NULL matches any name holding ".tmp.<pid>" (the reference cache). */
int outdir_sweep_in(const char *parent, const char *base, double max_age_s);
/* rm -rf path (not following links); true when nothing is left. */
bool outdir_remove_tree(const char *path);
/* Whether process pid exists (kill(pid, 0) succeeds or is refused). */
bool outdir_pid_alive(long pid);

#endif
