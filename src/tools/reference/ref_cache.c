/* ref_cache.c - reference images on disk: the four EXR files of a render,
 * and the cache of finished renders under their key (see reference.h).
 *
 * An entry is cache_dir/<key>/ holding ao.exr, stderr.exr, depth.exr and
 * normal.exr; the key hashes everything the image depends on (the scene's
 * content hash, size, spp, target_stderr, seed and REF_CACHE_VERSION), so a
 * lookup never needs to check what made an entry. Beside the images,
 * entry.json holds the size and an FNV-1a checksum of each plane's floats;
 * a lookup whose files disagree with it (or lack it) is a miss, and the
 * store that follows replaces the entry. Temporaries <key>.tmp.<pid> of
 * killed runs are removed by the next lookup or store.
 */
#ifndef _GNU_SOURCE
#define _GNU_SOURCE /* renameat2 */
#endif

#include "ref_internal.h"
#include "util.h"

#include "img.h"
#include "outdir.h"

#include <cjson/cJSON.h>

#include <errno.h>
#include <fcntl.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

/* Bump whenever the image a given key produces changes (sampling, offsets,
 * estimator, file layout), so old cache entries are never reused. 2: the
 * shading normal flipped to the camera's side of its triangle, not by its
 * own facing (reference.c). */
#define REF_CACHE_VERSION 2u

static const char *const ref_file_names[4] = {"ao.exr", "stderr.exr",
                                              "depth.exr", "normal.exr"};
static const char *const ref_plane_keys[4] = {"ao", "stderr", "depth",
                                              "normal"};
#define REF_ENTRY_META "entry.json"
/* A temporary entry older than this is a leftover even if its pid lives. */
#define REF_STALE_AGE_S 600.0

static float **image_plane(ref_image *img, int k)
{
    switch (k) {
    case 0: return &img->ao;
    case 1: return &img->stderr_;
    case 2: return &img->depth;
    default: return &img->normal;
    }
}

static int plane_channels(int k)
{
    return k == 3 ? 3 : 1;
}

void ref_image_free(ref_image *img)
{
    if (!img)
        return;
    for (int k = 0; k < 4; k++)
        free(*image_plane(img, k));
    memset(img, 0, sizeof *img);
}

bool ref_image_alloc(ref_image *img, int w, int h)
{
    memset(img, 0, sizeof *img);
    img->width = w;
    img->height = h;
    size_t px = (size_t)w * (size_t)h;
    for (int k = 0; k < 4; k++) {
        *image_plane(img, k) =
            malloc(px * (size_t)plane_channels(k) * sizeof(float));
        if (!*image_plane(img, k)) {
            ref_image_free(img);
            return false;
        }
    }
    return true;
}

static bool join_path(char *buf, size_t n, const char *dir, const char *name)
{
    int len = snprintf(buf, n, "%s/%s", dir, name);
    return len >= 0 && (size_t)len < n;
}

/* mkdir -p: the default cache (.cache/reference) may lack its parent. */
bool ref_write_dir(const ref_image *img, const char *dir, char *err, size_t n)
{
    if (!util_make_dirs(dir, err, n))
        return false;
    for (int k = 0; k < 4; k++) {
        char path[4096];
        if (!join_path(path, sizeof path, dir, ref_file_names[k])) {
            util_set_error(err, n, "%s: path too long", dir);
            return false;
        }
        const float *px = *image_plane((ref_image *)img, k);
        if (!img_write(path, img->width, img->height, plane_channels(k), px,
                       err, n))
            return false;
    }
    return true;
}

static uint64_t plane_checksum(const ref_image *img, int k)
{
    size_t count =
        (size_t)img->width * (size_t)img->height * (size_t)plane_channels(k);
    const float *px = *image_plane((ref_image *)img, k);
    return util_fnv1a(UTIL_FNV1A_BASIS, px, count * sizeof(float));
}

/* entry.json: {"version", "width", "height", "fnv1a": {"ao": "hex", ...}}. */
static bool write_meta(const ref_image *img, const char *dir, char *err,
                       size_t n)
{
    char path[4096];
    if (!join_path(path, sizeof path, dir, REF_ENTRY_META)) {
        util_set_error(err, n, "%s: path too long", dir);
        return false;
    }
    FILE *f = fopen(path, "w");
    if (!f) {
        util_set_error(err, n, "%s: cannot write: %s", path, strerror(errno));
        return false;
    }
    fprintf(f,
            "{\"version\": %u, \"width\": %d, \"height\": %d, "
            "\"fnv1a\": {",
            REF_CACHE_VERSION, img->width, img->height);
    for (int k = 0; k < 4; k++)
        fprintf(f, "%s\"%s\": \"%016llx\"", k ? ", " : "", ref_plane_keys[k],
                (unsigned long long)plane_checksum(img, k));
    fputs("}}\n", f);
    if (ferror(f) | (fclose(f) != 0)) {
        util_set_error(err, n, "%s: cannot write: %s", path, strerror(errno));
        return false;
    }
    return true;
}

/* Whether dir's entry.json describes img (size and every checksum); why not
 * in why. */
static bool check_meta(const ref_image *img, const char *dir, char *why,
                       size_t n)
{
    char path[4096], text[1024];
    FILE *f = join_path(path, sizeof path, dir, REF_ENTRY_META)
                  ? fopen(path, "rb")
                  : NULL;
    if (!f) {
        util_set_error(why, n, "no %s", REF_ENTRY_META);
        return false;
    }
    size_t len = fread(text, 1, sizeof text - 1, f);
    fclose(f);
    text[len] = '\0';
    cJSON *root = cJSON_Parse(text);
    const cJSON *sums = cJSON_GetObjectItemCaseSensitive(root, "fnv1a");
    const cJSON *jw = cJSON_GetObjectItemCaseSensitive(root, "width");
    const cJSON *jh = cJSON_GetObjectItemCaseSensitive(root, "height");
    bool ok = cJSON_IsObject(sums) && cJSON_IsNumber(jw) &&
              cJSON_IsNumber(jh) && jw->valuedouble == img->width &&
              jh->valuedouble == img->height;
    if (!ok)
        util_set_error(why, n, "%s unreadable or of another size",
                       REF_ENTRY_META);
    for (int k = 0; ok && k < 4; k++) {
        const cJSON *v =
            cJSON_GetObjectItemCaseSensitive(sums, ref_plane_keys[k]);
        char want[17];
        snprintf(want, sizeof want, "%016llx",
                 (unsigned long long)plane_checksum(img, k));
        ok = cJSON_IsString(v) && strcmp(v->valuestring, want) == 0;
        if (!ok)
            util_set_error(why, n, "%s: checksum mismatch", ref_file_names[k]);
    }
    cJSON_Delete(root);
    return ok;
}

/* All four files, each of the expected size; anything else is a miss. */
static bool read_dir(const char *dir, int w, int h, ref_image *out)
{
    if (!ref_image_alloc(out, w, h))
        return false;
    for (int k = 0; k < 4; k++) {
        char path[4096], msg[256];
        int rw = 0, rh = 0, rc = 0;
        float *px = NULL;
        if (!join_path(path, sizeof path, dir, ref_file_names[k]) ||
            !img_read(path, &rw, &rh, &rc, &px, msg, sizeof msg) || rw != w ||
            rh != h || rc != plane_channels(k)) {
            free(px);
            ref_image_free(out);
            return false;
        }
        float **plane = image_plane(out, k);
        free(*plane);
        *plane = px;
    }
    return true;
}

int ref_resolved_spp(const ref_desc *d)
{
    return d->spp > 0 ? d->spp : REF_DEFAULT_SPP;
}

void ref_cache_key(const scene *s, const ref_desc *d, char key[17])
{
    uint32_t version = REF_CACHE_VERSION, seed = d->seed, stderr_bits;
    int32_t w = d->width, h = d->height, spp = ref_resolved_spp(d);
    float target = d->target_stderr > 0.0f ? d->target_stderr : 0.0f;
    memcpy(&stderr_bits, &target, sizeof stderr_bits);
    uint64_t k = UTIL_FNV1A_BASIS;
    k = util_fnv1a(k, &version, sizeof version);
    k = util_fnv1a(k, &s->content_hash, sizeof s->content_hash);
    k = util_fnv1a(k, &w, sizeof w);
    k = util_fnv1a(k, &h, sizeof h);
    k = util_fnv1a(k, &spp, sizeof spp);
    k = util_fnv1a(k, &stderr_bits, sizeof stderr_bits);
    k = util_fnv1a(k, &seed, sizeof seed);
    snprintf(key, 17, "%016llx", (unsigned long long)k);
}

/* Writes the entry beside its final name and renames it into place, so an
 * interrupted run leaves only a .tmp.<pid> directory that no lookup reads. */
bool ref_cache_store(const char *cache_dir, const char *key,
                     const ref_image *img, char *err, size_t n)
{
    char tmp[4096], final[4096], name[64];
    snprintf(name, sizeof name, "%s.tmp.%ld", key, (long)getpid());
    if (!util_make_dirs(cache_dir, err, n))
        return false;
    if (!join_path(tmp, sizeof tmp, cache_dir, name) ||
        !join_path(final, sizeof final, cache_dir, key)) {
        util_set_error(err, n, "%s: path too long", cache_dir);
        return false;
    }
    outdir_sweep_in(cache_dir, NULL, REF_STALE_AGE_S); /* killed runs' */
    outdir_remove_tree(tmp); /* a leftover of an earlier failure in this pid */
    if (mkdir(tmp, 0777) != 0) {
        util_set_error(err, n, "%s: cannot create directory: %s", tmp,
                       strerror(errno));
        return false;
    }
    if (!ref_write_dir(img, tmp, err, n) || !write_meta(img, tmp, err, n)) {
        outdir_remove_tree(tmp);
        return false;
    }
    if (rename(tmp, final) == 0)
        return true;
    int e = errno;
    if (e == EEXIST || e == ENOTEMPTY) {
        /* Another run stored the key first (a valid entry: keep it), or the
           entry is corrupt: swap ours in, in one step, and drop the old. */
        ref_image have;
        if (ref_cache_load(cache_dir, key, img->width, img->height, &have)) {
            ref_image_free(&have);
            outdir_remove_tree(tmp);
            return true;
        }
        if (renameat2(AT_FDCWD, tmp, AT_FDCWD, final, RENAME_EXCHANGE) == 0) {
            outdir_remove_tree(tmp); /* the corrupt entry, now at tmp */
            return true;
        }
        e = errno;
    }
    outdir_remove_tree(tmp);
    util_set_error(err, n, "%s: cannot rename into place: %s", final,
                   strerror(e));
    return false;
}

bool ref_cache_load(const char *cache_dir, const char *key, int w, int h,
                    ref_image *out)
{
    char dir[4096];
    struct stat sb;
    outdir_sweep_in(cache_dir, NULL, REF_STALE_AGE_S); /* killed runs' */
    if (!join_path(dir, sizeof dir, cache_dir, key) || stat(dir, &sb) != 0 ||
        !S_ISDIR(sb.st_mode))
        return false;
    char why[256] = "files missing, unreadable or of another size";
    if (read_dir(dir, w, h, out) && check_meta(out, dir, why, sizeof why))
        return true;
    ref_image_free(out);
    fprintf(stderr, "reference: cache entry %s is corrupt (%s): recomputing\n",
            dir, why);
    return false;
}

bool ref_cache_lookup(const scene *s, const ref_desc *d, ref_image *out)
{
    memset(out, 0, sizeof *out);
    if (!s || !d || !d->cache_dir || d->width <= 0 || d->height <= 0)
        return false;
    char key[17];
    ref_cache_key(s, d, key);
    return ref_cache_load(d->cache_dir, key, d->width, d->height, out);
}

#ifndef CURVAO_CACHE_DIR
#define CURVAO_CACHE_DIR ".cache/reference"
#endif

const char *ref_cache_dir(void)
{
    const char *env = getenv("CURVAO_CACHE_DIR");
    return env && *env ? env : CURVAO_CACHE_DIR;
}
