/* mesh_load.c - see mesh_load.h. */
#include "mesh_load.h"

#include <assimp/cimport.h>
#include <assimp/postprocess.h>
#include <assimp/scene.h>
#include <limits.h>
#include <math.h>
#include <sys/stat.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <zlib.h>

static bool ends_with(const char *s, const char *suffix)
{
    size_t n = strlen(s), m = strlen(suffix);
    return n >= m && strcmp(s + n - m, suffix) == 0;
}

/* Reads a whole gzip file; *out malloc'd. */
static bool inflate_file(const char *path, char **out, size_t *len, char *why,
                         size_t whylen)
{
    gzFile f = gzopen(path, "rb");
    if (!f) {
        snprintf(why, whylen, "cannot open");
        return false;
    }
    size_t cap = 1 << 22, n = 0;
    char *buf = malloc(cap);
    int got;
    while (buf && (got = gzread(f, buf + n, (unsigned)(cap - n))) > 0) {
        n += (size_t)got;
        if (n == cap) {
            char *b2 = realloc(buf, cap * 2);
            if (!b2) {
                free(buf);
                buf = NULL;
                break;
            }
            buf = b2;
            cap *= 2;
        }
    }
    int errnum = 0;
    char gzmsg[256] = "";
    if (buf) {
        /* gzerror's string belongs to f: copy it before gzclose frees it. */
        const char *m = gzerror(f, &errnum);
        snprintf(gzmsg, sizeof gzmsg, "%s", m ? m : "read error");
    }
    int closed = gzclose(f);
    if (buf && errnum >= 0 && closed != Z_OK) {
        errnum = closed;
        snprintf(gzmsg, sizeof gzmsg, "%s",
                 closed == Z_BUF_ERROR ? "unexpected end of file"
                                       : "read error");
    }
    if (!buf || errnum < 0) {
        snprintf(why, whylen, "gzip: %s (truncated or corrupt file?)",
                 buf ? gzmsg : "out of memory");
        free(buf);
        return false;
    }
    if (n == 0) {
        snprintf(why, whylen, "empty file (nothing after decompression)");
        free(buf);
        return false;
    }
    if (n > UINT_MAX) {
        snprintf(why, whylen, "expected at most %u bytes after decompression",
                 UINT_MAX);
        free(buf);
        return false;
    }
    *out = buf;
    *len = n;
    return true;
}

static bool finite3(struct aiVector3D v)
{
    return isfinite(v.x) && isfinite(v.y) && isfinite(v.z);
}

/* What the importer's own validation may let through: every face's indices
 * within its mesh, positions finite and, as the file gave them (raw), normals
 * finite. After post-processing (!raw) only the triangle meshes drawn are
 * checked, and normals are not: a degenerate triangle's generated normal may
 * be NaN, which append_mesh replaces. */
static bool check_imported(const struct aiScene *sc, bool raw, char *why,
                           size_t whylen)
{
    for (unsigned m = 0; m < sc->mNumMeshes; m++) {
        const struct aiMesh *am = sc->mMeshes[m];
        if (!am || (!raw && !(am->mPrimitiveTypes & aiPrimitiveType_TRIANGLE)))
            continue;
        if (am->mNumVertices && !am->mVertices) {
            snprintf(why, whylen, "mesh %u has no positions", m);
            return false;
        }
        for (unsigned v = 0; v < am->mNumVertices; v++) {
            if (!finite3(am->mVertices[v])) {
                snprintf(why, whylen,
                         "mesh %u, vertex %u: expected a finite position", m,
                         v);
                return false;
            }
            if (raw && am->mNormals && !finite3(am->mNormals[v])) {
                snprintf(why, whylen,
                         "mesh %u, vertex %u: expected a finite normal", m, v);
                return false;
            }
        }
        for (unsigned f = 0; f < am->mNumFaces; f++) {
            const struct aiFace *face = &am->mFaces[f];
            for (unsigned k = 0; k < face->mNumIndices; k++)
                if (face->mIndices[k] >= am->mNumVertices) {
                    snprintf(
                        why, whylen,
                        "mesh %u, face %u: index %u out of range (expected "
                        "< %u vertices)",
                        m, f, face->mIndices[k], am->mNumVertices);
                    return false;
                }
        }
    }
    return true;
}

static const struct aiScene *import(const char *path, char *why, size_t whylen)
{
    /* Imported with validation alone (it refuses out-of-range indices and
       the like), checked as the file gave it (the later steps would merge
       or drop a NaN vertex silently), then post-processed. */
    const unsigned flags = aiProcess_ValidateDataStructure;
    const unsigned post =
        aiProcess_Triangulate | aiProcess_JoinIdenticalVertices |
        aiProcess_GenSmoothNormals | aiProcess_PreTransformVertices |
        aiProcess_FindDegenerates | aiProcess_SortByPType;
    const struct aiScene *sc = NULL;
    struct stat st;
    if (stat(path, &st) != 0) {
        snprintf(why, whylen, "cannot open");
        return NULL;
    }
    if (!S_ISREG(st.st_mode)) {
        snprintf(why, whylen, "expected a regular file");
        return NULL;
    }
    if (st.st_size == 0) {
        snprintf(why, whylen, "empty file");
        return NULL;
    }
    if (ends_with(path, ".gz")) {
        char *data = NULL, hint[16] = "";
        size_t len = 0;
        if (!inflate_file(path, &data, &len, why, whylen))
            return NULL;
        const char *dot = path + strlen(path) - 3;
        while (dot > path && dot[-1] != '.' && dot[-1] != '/')
            dot--;
        snprintf(hint, sizeof hint, "%.*s",
                 (int)(path + strlen(path) - 3 - dot), dot);
        sc = aiImportFileFromMemory(data, (unsigned)len, flags, hint);
        free(data);
    } else {
        sc = aiImportFile(path, flags);
    }
    if (sc && sc->mNumMeshes && !check_imported(sc, true, why, whylen)) {
        aiReleaseImport(sc);
        return NULL;
    }
    if (sc && sc->mNumMeshes && !(sc = aiApplyPostProcessing(sc, post))) {
        snprintf(why, whylen, "assimp: %s", aiGetErrorString());
        return NULL;
    }
    if (!sc || !sc->mNumMeshes) {
        snprintf(why, whylen, "assimp: %s",
                 sc ? "no meshes in file" : aiGetErrorString());
        if (sc)
            aiReleaseImport(sc);
        return NULL;
    }
    return sc;
}

static void bounds(const struct aiScene *sc, double lo[3], double hi[3])
{
    for (int k = 0; k < 3; k++) {
        lo[k] = INFINITY;
        hi[k] = -INFINITY;
    }
    for (unsigned m = 0; m < sc->mNumMeshes; m++)
        for (unsigned v = 0; v < sc->mMeshes[m]->mNumVertices; v++) {
            const struct aiVector3D p = sc->mMeshes[m]->mVertices[v];
            const double c[3] = {p.x, p.y, p.z};
            for (int k = 0; k < 3; k++) {
                lo[k] = fmin(lo[k], c[k]);
                hi[k] = fmax(hi[k], c[k]);
            }
        }
}

static void append_mesh(shape_builder *b, const struct aiMesh *am,
                        const double centre[3], double scale)
{
    uint32_t base = b->mesh.vertex_count;
    for (unsigned v = 0; v < am->mNumVertices; v++) {
        const struct aiVector3D p = am->mVertices[v];
        float pos[3] = {(float)((p.x - centre[0]) * scale),
                        (float)((p.y - centre[1]) * scale),
                        (float)((p.z - centre[2]) * scale)};
        float n[3] = {0, 1, 0};
        if (am->mNormals) {
            const struct aiVector3D q = am->mNormals[v];
            double l =
                sqrt((double)q.x * q.x + (double)q.y * q.y + (double)q.z * q.z);
            if (l > 0 && isfinite(l)) {
                n[0] = (float)(q.x / l);
                n[1] = (float)(q.y / l);
                n[2] = (float)(q.z / l);
            }
        }
        shape_vertex(b, pos, n);
    }
    for (unsigned f = 0; f < am->mNumFaces; f++) {
        const struct aiFace *face = &am->mFaces[f];
        if (face->mNumIndices == 3)
            shape_triangle(b, base + face->mIndices[0],
                           base + face->mIndices[1], base + face->mIndices[2]);
    }
}

bool mesh_load(shape_builder *b, const char *path, float fit, char *why,
               size_t whylen)
{
    const struct aiScene *sc = import(path, why, whylen);
    if (!sc)
        return false;
    if (!check_imported(sc, false, why, whylen)) {
        aiReleaseImport(sc);
        return false;
    }
    double lo[3], hi[3], centre[3], diag2 = 0;
    bounds(sc, lo, hi);
    for (int k = 0; k < 3; k++) {
        centre[k] = 0.5 * (lo[k] + hi[k]);
        diag2 += (hi[k] - lo[k]) * (hi[k] - lo[k]);
    }
    double scale = 1.0;
    if (fit > 0) {
        if (!(diag2 > 0)) {
            snprintf(why, whylen, "mesh has an empty bounding box; cannot fit");
            aiReleaseImport(sc);
            return false;
        }
        scale = fit / sqrt(diag2);
    } else {
        centre[0] = centre[1] = centre[2] = 0;
    }
    for (unsigned m = 0; m < sc->mNumMeshes; m++)
        if (sc->mMeshes[m]->mPrimitiveTypes & aiPrimitiveType_TRIANGLE)
            append_mesh(b, sc->mMeshes[m], centre, scale);
    aiReleaseImport(sc);
    return true;
}
