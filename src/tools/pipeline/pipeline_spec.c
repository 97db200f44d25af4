/* pipeline_spec.c - the method spec: "NAME:KEY=VALUE,..." <-> pipe_method
 * (cao_desc through the library's knob table, plus the keys the tools add),
 * its help text, and scenes loaded with their ao.method checked as one
 * (pipeline.h). */
#include "pipeline.h"
#include "util.h"

#include <stdio.h>
#include <string.h>

/* Default per-vertex smoothing radius, as a fraction of the AO radius:
 * scanned meshes are noisy (docs/DESIGN.md section 3), and AO only needs
 * curvature at the scale of R. */
#define PIPE_DEFAULT_SMOOTH 0.25f

/* Keys the tools add to a method spec; the rest are the library's knobs
 * (cao_knob_info_of), parsed and range-checked by the library. */
typedef struct tool_key {
    const char *key, *expected;
    bool (*apply)(pipe_method *m, const char *value);
    /* its default as a spec spells it, for the help; NULL: none to show,
       or (scale) the method's, from the library's defaults */
    const char *dflt;
} tool_key;

static bool k_smooth(pipe_method *m, const char *v)
{
    double x;
    if (!util_parse_in_range(v, 0, 1e3, &x))
        return false;
    m->smooth = (float)x;
    return true;
}
static bool k_spp(pipe_method *m, const char *v)
{
    double x;
    if (!util_parse_in_range(v, 1, 1 << 20, &x) || x != (int)x)
        return false;
    m->spp = (int)x;
    return true;
}
static bool k_stderr(pipe_method *m, const char *v)
{
    double x;
    if (!util_parse_in_range(v, 1e-9, 1, &x))
        return false;
    m->target_stderr = (float)x;
    return true;
}
static bool k_seed(pipe_method *m, const char *v)
{
    double x;
    if (!util_parse_in_range(v, 0, 1 << 30, &x) || x != (int)x)
        return false;
    m->seed = (unsigned)x;
    return true;
}
/* source=mesh: the library reads a curvature texture, which the pipeline
   fills from per-vertex curvature. */
static bool k_source(pipe_method *m, const char *v)
{
    m->mesh_source = strcmp(v, "mesh") == 0;
    m->desc.source = m->mesh_source ? CAO_SOURCE_TEXTURE : CAO_SOURCE_SCREEN;
    return m->mesh_source || strcmp(v, "screen") == 0;
}

/* normals=depth: the frame gives the library no normal texture, so it
   reconstructs normals from depth (cao_frame.normal_texture = 0). */
static bool k_normals(pipe_method *m, const char *v)
{
    m->normals_from_depth = strcmp(v, "depth") == 0;
    return m->normals_from_depth || strcmp(v, "gbuffer") == 0;
}
/* scale=0.5: cao_desc.resolution_scale (the library checks the value too;
   the two it takes are spelled out here for the message). */
static bool k_scale(pipe_method *m, const char *v)
{
    if (strcmp(v, "1") != 0 && strcmp(v, "0.5") != 0)
        return false;
    m->desc.resolution_scale = strcmp(v, "1") == 0 ? 1.0f : 0.5f;
    return true;
}

#define PIPE_AO_KEYS                                                           \
    {"normals", "gbuffer or depth (reconstructed from depth)", k_normals,      \
     "gbuffer"},                                                               \
    {                                                                          \
        "scale", "1 or 0.5 (the AO at half resolution)", k_scale, NULL         \
    }
static const tool_key k_curv_keys[] = {
    {"source", "screen or mesh", k_source, "screen"},
    /* PIPE_DEFAULT_SMOOTH */
    {"smooth", "a number 0..1000 (fraction of R)", k_smooth, "0.25"},
    PIPE_AO_KEYS,
    {NULL, NULL, NULL, NULL}};
static const tool_key k_ao_keys[] = {PIPE_AO_KEYS, {NULL, NULL, NULL, NULL}};
static const tool_key k_ray_keys[] = {
    {"spp", "an integer 1..1048576", k_spp, NULL},
    {"stderr", "a number in (0, 1]", k_stderr, NULL},
    {"seed", "an integer 0..2^30", k_seed, NULL},
    {NULL, NULL, NULL, NULL}};
static const tool_key *tool_keys_for(const pipe_method *m)
{
    if (m->kind == PIPE_KIND_RAYTRACE)
        return k_ray_keys;
    const cao_method_info *mi = cao_method_info_of(m->desc.method);
    return mi && mi->family == CAO_FAMILY_CURVATURE ? k_curv_keys : k_ao_keys;
}

/* A tool key replaces the library's knob of the same name (source=mesh
 * stands for the library's source=texture). */
static bool is_tool_key(const tool_key *tools, const char *key)
{
    for (const tool_key *t = tools; t->key; t++)
        if (strcmp(t->key, key) == 0)
            return true;
    return false;
}

/* "a, b, c": the keys the method takes, for messages. */
static void list_keys(const pipe_method *m, char *out, size_t n)
{
    out[0] = '\0';
    for (const tool_key *t = tool_keys_for(m); t->key; t++)
        snprintf(out + strlen(out), n - strlen(out), "%s%s", out[0] ? ", " : "",
                 t->key);
    const cao_method_info *mi =
        m->kind == PIPE_KIND_AO ? cao_method_info_of(m->desc.method) : NULL;
    for (int k = 0; mi && k < CAO_KNOB_COUNT_; k++) {
        const char *key = cao_knob_info_of((cao_knob)k)->key;
        if ((mi->knobs & (1u << k)) && !is_tool_key(tool_keys_for(m), key))
            snprintf(out + strlen(out), n - strlen(out), "%s%s",
                     out[0] ? ", " : "", key);
    }
}

/* One key=value of a spec; who names the spec in messages ("--method
 * SPEC", or the quoted spec of a scene's ao.method). */
static bool apply_param(pipe_method *m, const char *who, const char *key,
                        const char *value, char *err, size_t errlen)
{
    for (const tool_key *t = tool_keys_for(m); t->key; t++) {
        if (strcmp(t->key, key) != 0)
            continue;
        if (t->apply(m, value))
            return true;
        snprintf(err, errlen, "%s: %s: expected %s, got \"%s\"", who, key,
                 t->expected, value);
        return false;
    }
    cao_knob k = m->kind == PIPE_KIND_AO
                     ? cao_knob_from_key(m->desc.method, key)
                     : CAO_KNOB_COUNT_;
    if (k != CAO_KNOB_COUNT_) {
        char why[160];
        if (cao_knob_set(&m->desc, k, value, why, sizeof why) == CAO_OK)
            return true;
        snprintf(err, errlen, "%s: %s: %s, got \"%s\"", who, key, why, value);
        return false;
    }
    char keys[256];
    list_keys(m, keys, sizeof keys);
    snprintf(err, errlen, "%s: unknown parameter \"%s\" (expected %s)", who,
             key, keys[0] ? keys : "none");
    return false;
}

/* The settings after ':', split on every comma by hand: strtok would skip
   empty items, so "curv:,steps=6" and "curv:steps=6," would pass as
   "curv:steps=6". Each key once: with two values for one key, which one
   was meant is a guess. */
static bool apply_params(pipe_method *m, const char *who, char *params,
                         char *err, size_t errlen)
{
    if (!*params) {
        snprintf(err, errlen,
                 "%s: expected key=value after ':' (or the bare method name "
                 "for its defaults), got nothing",
                 who);
        return false;
    }
    /* At most one item per two characters of the 160-byte spec. */
    const char *keys[80], *values[80];
    _Static_assert(sizeof((pipe_method *)0)->spec <= 2 * 80,
                   "room for every item of a spec");
    int n = 0;
    for (char *kv = params;; n++) {
        char *comma = strchr(kv, ',');
        if (comma)
            *comma = '\0';
        if (!*kv) {
            snprintf(err, errlen,
                     "%s: setting %d is empty (expected key=value, "
                     "separated by single commas)",
                     who, n + 1);
            return false;
        }
        char *eq = strchr(kv, '=');
        if (!eq) {
            snprintf(err, errlen, "%s: \"%s\": expected key=value", who, kv);
            return false;
        }
        *eq = '\0';
        for (int i = 0; i < n; i++)
            if (strcmp(keys[i], kv) == 0) {
                snprintf(err, errlen,
                         "%s: %s: given twice (%s=%s, then %s=%s; expected "
                         "each key once)",
                         who, kv, kv, values[i], kv, eq + 1);
                return false;
            }
        keys[n] = kv;
        values[n] = eq + 1;
        if (!apply_param(m, who, kv, eq + 1, err, errlen))
            return false;
        if (!comma)
            return true;
        kv = comma + 1;
    }
}

/* "curv-ball, curv-cap, ... or raytrace", from the method table. */
static void list_methods(char *out, size_t n)
{
    out[0] = '\0';
    for (int i = 1; i < CAO_METHOD_COUNT_; i++) {
        const cao_method_info *mi = cao_method_info_of((cao_method)i);
        if (mi)
            snprintf(out + strlen(out), n - strlen(out), "%s, ", mi->name);
    }
    snprintf(out + strlen(out), n - strlen(out), "or raytrace");
}

/* pipe_parse_method, with messages that name the spec as the command line
 * gave it (from_file false: "--method SPEC") or as a scene file holds it
 * (from_file true: "\"SPEC\"", after the file and ao.method). */
static bool parse_spec(const char *spec, bool from_file, pipe_method *out,
                       char *err, size_t errlen)
{
    memset(out, 0, sizeof *out);
    out->smooth = PIPE_DEFAULT_SMOOTH;
    /* cut to fit, a spec would be parsed as another one */
    if (strlen(spec) >= sizeof out->spec) {
        snprintf(err, errlen,
                 "%s: expected a method spec of at most %zu characters, got "
                 "%zu",
                 from_file ? "ao.method" : "--method", sizeof out->spec - 1,
                 strlen(spec));
        return false;
    }
    snprintf(out->spec, sizeof out->spec, "%s", spec);
    char who[sizeof out->spec + 16];
    snprintf(who, sizeof who, from_file ? "\"%s\"" : "--method %s", out->spec);
    char buf[sizeof out->spec];
    snprintf(buf, sizeof buf, "%s", spec);
    char *params = strchr(buf, ':');
    if (params)
        *params++ = '\0';
    if (strcmp(buf, "raytrace") == 0) {
        out->kind = PIPE_KIND_RAYTRACE;
    } else {
        out->desc.method = cao_method_from_name(buf);
        if (out->desc.method == CAO_METHOD_DEFAULT) {
            char names[256];
            list_methods(names, sizeof names);
            snprintf(err, errlen, "%s: unknown method \"%s\" (expected %s)",
                     from_file ? who : "--method", buf, names);
            return false;
        }
    }
    return !params || apply_params(out, who, params, err, errlen);
}

bool pipe_parse_method(const char *spec, pipe_method *out, char *err,
                       size_t errlen)
{
    return parse_spec(spec, false, out, err, errlen);
}

/* Whether spec parses, with the message worded for a scene file's
   ao.method: the spec quoted, not "--method SPEC". */
static bool check_spec_text(const char *spec, char *err, size_t errlen)
{
    pipe_method m;
    return parse_spec(spec, true, &m, err, errlen);
}

bool pipe_check_scene_method(const scene *s, const char *path, scene_error *err)
{
    char why[sizeof err->msg / 2];
    if (!s->ao_method[0] || check_spec_text(s->ao_method, why, sizeof why))
        return true;
    snprintf(err->msg, sizeof err->msg, "%s: ao.method: %s", path, why);
    return false;
}

bool pipe_load_scene(const char *path, scene *out, scene_error *err)
{
    if (!scene_load(path, out, err))
        return false;
    if (pipe_check_scene_method(out, path, err))
        return true;
    scene_free(out);
    return false;
}

/* One "key=  what it must be [default]" line of the help. */
static void print_key(FILE *f, const char *key, const char *expected,
                      const char *dflt)
{
    char k[32];
    snprintf(k, sizeof k, "%s=", key);
    fprintf(f, "      %-12s%s", k, expected);
    if (dflt && *dflt)
        fprintf(f, " [%s]", dflt);
    fputc('\n', f);
}

void pipe_knob_text(cao_knob k, double v, char *out, size_t n)
{
    const cao_knob_info *ki = cao_knob_info_of(k);
    if (ki && ki->names && v >= 1)
        snprintf(out, n, "%s", ki->names[(int)v - 1]);
    else if (ki && ki->special_word && v == ki->special_value)
        snprintf(out, n, "%s", ki->special_word);
    else if (ki && ki->zero_stored_as != 0 && v == ki->zero_stored_as)
        snprintf(out, n, "0");
    else if (ki && ki->is_integer)
        snprintf(out, n, "%d", (int)v);
    else
        snprintf(out, n, "%.9g", v);
}

/* The default of knob k for method m, as a spec spells it: what the zero
   desc's defaults hold (cao_desc_defaults). */
static void knob_default(cao_method m, cao_knob k, char *out, size_t n)
{
    cao_desc d = cao_desc_defaults(&(cao_desc){.method = m});
    if (k == CAO_KNOB_T_H) /* follows the scene's R (cao_desc.t_h 0) */
        snprintf(out, n, "R");
    else
        pipe_knob_text(k, cao_knob_get(&d, k), out, n);
}

/* A tool key's default for method m ("" where it has none to show). */
static void tool_default(cao_method m, const tool_key *t, char *out, size_t n)
{
    cao_desc d = cao_desc_defaults(&(cao_desc){.method = m});
    if (t->dflt)
        snprintf(out, n, "%s", t->dflt);
    else if (t->apply == k_scale)
        snprintf(out, n, "%g", (double)d.resolution_scale);
    else
        out[0] = '\0';
}

void pipe_print_method_help(FILE *f)
{
    fputs("methods (--method NAME or NAME:KEY=VALUE,...; [the default]):\n", f);
    for (int i = 1; i < CAO_METHOD_COUNT_; i++) {
        const cao_method_info *mi = cao_method_info_of((cao_method)i);
        if (!mi)
            continue;
        fprintf(f, "  %-12s%s\n", mi->name, mi->summary);
        pipe_method m = {.kind = PIPE_KIND_AO, .desc.method = mi->method};
        const tool_key *tools = tool_keys_for(&m);
        char dflt[64];
        for (const tool_key *t = tools; t->key; t++) {
            tool_default(mi->method, t, dflt, sizeof dflt);
            print_key(f, t->key, t->expected, dflt);
        }
        for (int k = 0; k < CAO_KNOB_COUNT_; k++) {
            const cao_knob_info *ki = cao_knob_info_of((cao_knob)k);
            if (!(mi->knobs & (1u << k)) || is_tool_key(tools, ki->key))
                continue;
            knob_default(mi->method, (cao_knob)k, dflt, sizeof dflt);
            print_key(f, ki->key,
                      cao_knob_expected_for(mi->method, (cao_knob)k), dflt);
        }
    }
    fprintf(f, "  %-12s%s\n", "raytrace",
            "the Embree reference (binary visibility, rays of length R)");
    for (const tool_key *t = k_ray_keys; t->key; t++)
        print_key(f, t->key, t->expected, NULL);
}

bool pipe_is_curvature(const pipe_method *m)
{
    const cao_method_info *mi =
        m->kind == PIPE_KIND_AO ? cao_method_info_of(m->desc.method) : NULL;
    return mi && mi->family == CAO_FAMILY_CURVATURE;
}
