/* cao_methods.c - the method table: what each method is, which knobs it
 * reads (with their defaults and limits), which shader and set-up build it.
 * cao_create, cao_desc_defaults, the range checks, the C oracle and the
 * tools' spec parser all read this table; nothing else switches on the
 * method. To add a method: an enum value in curvao.h, a row in k_methods
 * below, its shader in shaders/ao/, and a set-up function (or an existing
 * one) - docs/ARCHITECTURE.md has the recipe. */
#include "cao_internal.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define KNOB(k) (1u << (k))
#define NO_DEFAULTS                                                            \
    {                                                                          \
        {CAO_KNOB_COUNT_, 0}, {CAO_KNOB_COUNT_, 0},                            \
        {                                                                      \
            CAO_KNOB_COUNT_, 0                                                 \
        }                                                                      \
    }
/* The size the AO passes run at when desc.resolution_scale is 0. */
#define FULL_SIZE 1.0f
#define CURV_KNOBS                                                             \
    (KNOB(CAO_KNOB_ESTIMATOR) | KNOB(CAO_KNOB_SOURCE) | KNOB(CAO_KNOB_T_H) |   \
     KNOB(CAO_KNOB_TAP_STEP))

static const cao__method_def k_methods[CAO_METHOD_COUNT_] = {
    [CAO_METHOD_CURV_BALL] = {{CAO_METHOD_CURV_BALL, "curv-ball",
                               CAO_FAMILY_CURVATURE,
                               "osculating sphere, rays of length R: "
                               "(kappa R / 2)^2 per slice",
                               CURV_KNOBS},
                              "curv_ball.frag",
                              cao__setup_curvature,
                              CAO__MODEL_BALL,
                              CAO__NOISE_NONE,
                              false,
                              false,
                              NO_DEFAULTS,
                              FULL_SIZE},
    [CAO_METHOD_CURV_CAP] = {{CAO_METHOD_CURV_CAP, "curv-cap",
                              CAO_FAMILY_CURVATURE,
                              "the paper's cut sphere, exact: kappa T_h / 2 "
                              "per slice",
                              CURV_KNOBS},
                             "curv_cap.frag",
                             cao__setup_curvature,
                             CAO__MODEL_CAP,
                             CAO__NOISE_NONE,
                             false,
                             false,
                             NO_DEFAULTS,
                             FULL_SIZE},
    [CAO_METHOD_CURV_PAPER] = {{CAO_METHOD_CURV_PAPER, "curv-paper",
                                CAO_FAMILY_CURVATURE,
                                "the paper's eq. (2)+(5) as printed, clamped",
                                CURV_KNOBS},
                               "curv_paper.frag",
                               cao__setup_curvature,
                               CAO__MODEL_PAPER,
                               CAO__NOISE_NONE,
                               false,
                               false,
                               NO_DEFAULTS,
                               FULL_SIZE},
    [CAO_METHOD_HBAO] = {{CAO_METHOD_HBAO, "hbao", CAO_FAMILY_SSAO,
                          "Bavoil/Sainz horizon-based AO + bilateral blur",
                          KNOB(CAO_KNOB_DIRECTIONS) | KNOB(CAO_KNOB_STEPS) |
                              KNOB(CAO_KNOB_BIAS_DEG) |
                              KNOB(CAO_KNOB_BLUR_RADIUS) | KNOB(CAO_KNOB_SEED) |
                              KNOB(CAO_KNOB_NOISE)},
                         "hbao.frag",
                         cao__setup_ssao,
                         CAO__MODEL_NONE,
                         CAO__NOISE_ROTATION_DIRECTIONS,
                         true,
                         true,
                         NO_DEFAULTS,
                         FULL_SIZE},
    [CAO_METHOD_CRYTEK] = {{CAO_METHOD_CRYTEK, "crytek", CAO_FAMILY_SSAO,
                            "Mittring 2007 sphere-sampling SSAO + blur",
                            KNOB(CAO_KNOB_SAMPLES) |
                                KNOB(CAO_KNOB_BLUR_RADIUS) |
                                KNOB(CAO_KNOB_SEED) | KNOB(CAO_KNOB_NOISE)},
                           "crytek.frag",
                           cao__setup_ssao,
                           CAO__MODEL_NONE,
                           CAO__NOISE_PLANES,
                           true,
                           false,
                           NO_DEFAULTS,
                           FULL_SIZE},
    [CAO_METHOD_GTAO] = {{CAO_METHOD_GTAO, "gtao", CAO_FAMILY_SSAO,
                          "Jimenez et al. 2016 ground-truth-based AO",
                          KNOB(CAO_KNOB_SLICES) | KNOB(CAO_KNOB_STEPS) |
                              KNOB(CAO_KNOB_SEED) | KNOB(CAO_KNOB_NOISE) |
                              KNOB(CAO_KNOB_DENOISE)},
                         "gtao.frag",
                         cao__setup_ssao,
                         CAO__MODEL_NONE,
                         CAO__NOISE_ROTATION_SLICES,
                         false,
                         true,
                         {{CAO_KNOB_STEPS, CAO_DEFAULT_GTAO_STEPS},
                          {CAO_KNOB_COUNT_, 0},
                          {CAO_KNOB_COUNT_, 0}},
                         FULL_SIZE},
    [CAO_METHOD_FLOOR] = {{CAO_METHOD_FLOOR, "floor", CAO_FAMILY_FLOOR,
                           "not AO: reads the G-buffer once, writes 1 (the "
                           "cost floor)",
                           0},
                          "floor.frag",
                          cao__setup_floor,
                          CAO__MODEL_NONE,
                          CAO__NOISE_NONE,
                          false,
                          false,
                          NO_DEFAULTS,
                          FULL_SIZE},
    [CAO_METHOD_CURV] = {{CAO_METHOD_CURV, "curv", CAO_FAMILY_CURVATURE,
                          "curvature at the scale of R (ball model) + "
                          "creases and contacts (GTAO's slice integral)",
                          KNOB(CAO_KNOB_TAP_STEP) | KNOB(CAO_KNOB_CREASE) |
                              KNOB(CAO_KNOB_CONTACT) | KNOB(CAO_KNOB_SHAPE) |
                              KNOB(CAO_KNOB_MASK) | KNOB(CAO_KNOB_FILTER) |
                              KNOB(CAO_KNOB_HORIZON) | KNOB(CAO_KNOB_SLICES) |
                              KNOB(CAO_KNOB_STEPS) | KNOB(CAO_KNOB_OVERHANG)},
                         "curv.frag",
                         cao__setup_curvature,
                         CAO__MODEL_BALL,
                         CAO__NOISE_NONE,
                         false,
                         false,
                         {{CAO_KNOB_TAP_STEP, CAO_TAP_STEP_AUTO},
                          {CAO_KNOB_SLICES, CAO_DEFAULT_CURV_SLICES},
                          {CAO_KNOB_STEPS, CAO_DEFAULT_CURV_STEPS}},
                         CAO_DEFAULT_CURV_SCALE},
};

static const char *const k_estimator_names[] = {"fit", "div", NULL};
static const char *const k_source_names[] = {"screen", "texture", NULL};
static const char *const k_switch_names[] = {"on", "off", NULL};
static const char *const k_shape_names[] = {"ball", "quadric", NULL};
static const char *const k_horizon_names[] = {"slice", "wedge", NULL};
static const char *const k_noise_names[] = {"frame", "fixed", NULL};

/* Knobs: public info, where the value lives in cao_desc, its default. */
typedef struct knob_def {
    cao_knob_info info;
    const char *field; /* cao_desc's name for it, for messages */
    size_t offset;
    bool is_float;
    double def; /* what 0 becomes, unless the method's row says otherwise;
                   NAN: computed (t_h = radius) */
} knob_def;

#define INT_KNOB(field, key, expected, lo, hi, def)                            \
    {                                                                          \
        {key, expected, lo, hi, 1, NULL, NULL, 0, 0}, #field,                  \
            offsetof(cao_desc, field), false, def                              \
    }

static const knob_def k_knobs[CAO_KNOB_COUNT_] = {
    [CAO_KNOB_ESTIMATOR] = {{"est", "fit or div", 1, 2, 1, k_estimator_names,
                             NULL, 0, 0},
                            "estimator",
                            offsetof(cao_desc, estimator),
                            false,
                            CAO_ESTIMATOR_FIT},
    [CAO_KNOB_SOURCE] = {{"source", "screen or texture", 1, 2, 1,
                          k_source_names, NULL, 0, 0},
                         "source",
                         offsetof(cao_desc, source),
                         false,
                         CAO_SOURCE_SCREEN},
    [CAO_KNOB_T_H] = {{"t_h", "a positive number (world units)", 1e-30, 1e30, 0,
                       NULL, NULL, 0, 0},
                      "t_h",
                      offsetof(cao_desc, t_h),
                      true,
                      NAN},
    [CAO_KNOB_TAP_STEP] = {{"step", "an integer 1..64 or auto (R/4 projected)",
                            1, CAO_MAX_TAP_STEP, 1, NULL, "auto",
                            CAO_TAP_STEP_AUTO, 0},
                           "tap_step",
                           offsetof(cao_desc, tap_step),
                           false,
                           CAO_DEFAULT_TAP_STEP},
    [CAO_KNOB_DIRECTIONS] =
        INT_KNOB(directions, "dirs", "an integer 1..64", 1, CAO_MAX_DIRECTIONS,
                 CAO_DEFAULT_DIRECTIONS),
    [CAO_KNOB_STEPS] = INT_KNOB(steps, "steps", "an integer 1..64", 1,
                                CAO_MAX_STEPS, CAO_DEFAULT_HBAO_STEPS),
    [CAO_KNOB_BIAS_DEG] = {{"bias", "degrees in [0, 89.9] (0 = none)", 0,
                            CAO_MAX_BIAS_DEG, 0, NULL, NULL, 0, -1},
                           "bias_deg",
                           offsetof(cao_desc, bias_deg),
                           true,
                           CAO_DEFAULT_BIAS_DEG},
    [CAO_KNOB_SAMPLES] = INT_KNOB(samples, "samples", "an integer 1..256", 1,
                                  CAO_MAX_SAMPLES, CAO_DEFAULT_SAMPLES),
    [CAO_KNOB_SLICES] = INT_KNOB(slices, "slices", "an integer 1..64", 1,
                                 CAO_MAX_SLICES, CAO_DEFAULT_SLICES),
    [CAO_KNOB_BLUR_RADIUS] = {{"blur", "an integer 0..32 (0 = off)", 0,
                               CAO_MAX_BLUR_RADIUS, 1, NULL, NULL, 0, -1},
                              "blur_radius",
                              offsetof(cao_desc, blur_radius),
                              false,
                              CAO_DEFAULT_BLUR_RADIUS},
    [CAO_KNOB_SEED] = INT_KNOB(seed, "seed", "an integer 0..2^30", 0, 1 << 30,
                               CAO_DEFAULT_SEED),
    [CAO_KNOB_CREASE] = {{"crease", "on or off", 1, 2, 1, k_switch_names, NULL,
                          0, 0},
                         "crease",
                         offsetof(cao_desc, crease),
                         false,
                         CAO_ON},
    [CAO_KNOB_SHAPE] = {{"shape", "ball or quadric", 1, 2, 1, k_shape_names,
                         NULL, 0, 0},
                        "shape",
                        offsetof(cao_desc, shape),
                        false,
                        CAO_SHAPE_BALL},
    [CAO_KNOB_CONTACT] = {{"contact", "on or off", 1, 2, 1, k_switch_names,
                           NULL, 0, 0},
                          "contact",
                          offsetof(cao_desc, contact),
                          false,
                          CAO_ON},
    [CAO_KNOB_MASK] = {{"mask", "on or off", 1, 2, 1, k_switch_names, NULL, 0,
                        0},
                       "crease_mask",
                       offsetof(cao_desc, crease_mask),
                       false,
                       CAO_ON},
    [CAO_KNOB_FILTER] = {{"filter", "on or off", 1, 2, 1, k_switch_names, NULL,
                          0, 0},
                         "tap_filter",
                         offsetof(cao_desc, tap_filter),
                         false,
                         CAO_ON},
    [CAO_KNOB_HORIZON] = {{"horizon", "slice or wedge", 1, 2, 1,
                           k_horizon_names, NULL, 0, 0},
                          "horizon",
                          offsetof(cao_desc, horizon),
                          false,
                          CAO_HORIZON_SLICE},
    [CAO_KNOB_OVERHANG] = {{"overhang", "on or off", 1, 2, 1, k_switch_names,
                            NULL, 0, 0},
                           "overhang",
                           offsetof(cao_desc, overhang),
                           false,
                           CAO_OFF},
    [CAO_KNOB_NOISE] = {{"noise", "frame or fixed", 1, 2, 1, k_noise_names,
                         NULL, 0, 0},
                        "noise",
                        offsetof(cao_desc, noise),
                        false,
                        CAO_NOISE_FRAME},
    /* 0 is a real setting (off) and also the default, so it needs no
       zero_stored_as. */
    [CAO_KNOB_DENOISE] =
        INT_KNOB(denoise_passes, "denoise", "an integer 0..3 (passes; 0 = off)",
                 0, CAO_MAX_DENOISE_PASSES, 0),
};

const cao__method_def *cao__method_def_of(cao_method m)
{
    if (m <= CAO_METHOD_DEFAULT || m >= CAO_METHOD_COUNT_ ||
        !k_methods[m].info.name)
        return NULL;
    return &k_methods[m];
}

const cao_method_info *cao_method_info_of(cao_method m)
{
    const cao__method_def *d = cao__method_def_of(m);
    return d ? &d->info : NULL;
}

const char *cao_method_name(cao_method m)
{
    if (m == CAO_METHOD_DEFAULT)
        return "default";
    const cao_method_info *i = cao_method_info_of(m);
    return i ? i->name : "unknown";
}

cao_method cao_method_from_name(const char *name)
{
    for (int m = 1; name && m < CAO_METHOD_COUNT_; m++)
        if (k_methods[m].info.name && strcmp(name, k_methods[m].info.name) == 0)
            return (cao_method)m;
    return CAO_METHOD_DEFAULT;
}

const cao_knob_info *cao_knob_info_of(cao_knob k)
{
    return k >= 0 && k < CAO_KNOB_COUNT_ ? &k_knobs[k].info : NULL;
}

cao_knob cao_knob_from_key(cao_method m, const char *key)
{
    const cao_method_info *mi = cao_method_info_of(m);
    for (int k = 0; mi && key && k < CAO_KNOB_COUNT_; k++)
        if ((mi->knobs & KNOB(k)) && strcmp(k_knobs[k].info.key, key) == 0)
            return (cao_knob)k;
    return CAO_KNOB_COUNT_;
}

double cao_knob_get(const cao_desc *desc, cao_knob k)
{
    if (!desc || k < 0 || k >= CAO_KNOB_COUNT_)
        return 0;
    const char *p = (const char *)desc + k_knobs[k].offset;
    if (k_knobs[k].is_float)
        return *(const float *)(const void *)p;
    if (k == CAO_KNOB_SEED)
        return *(const uint32_t *)(const void *)p;
    return *(const int *)(const void *)p;
}

static void knob_store(cao_desc *desc, cao_knob k, double v)
{
    char *p = (char *)desc + k_knobs[k].offset;
    if (k_knobs[k].is_float)
        *(float *)(void *)p = (float)v;
    else if (k == CAO_KNOB_SEED)
        *(uint32_t *)(void *)p = (uint32_t)v;
    else
        *(int *)(void *)p = (int)v;
}

/* The value text stands for, or NAN. */
static double knob_parse(const knob_def *kd, const char *text)
{
    const cao_knob_info *i = &kd->info;
    for (int n = 0; i->names && i->names[n]; n++)
        if (strcmp(text, i->names[n]) == 0)
            return n + 1;
    if (i->names)
        return NAN;
    if (i->special_word && strcmp(text, i->special_word) == 0)
        return i->special_value;
    char *end;
    double v = strtod(text, &end);
    if (*text == '\0' || *end != '\0' || !isfinite(v))
        return NAN;
    if (i->is_integer && v != floor(v))
        return NAN;
    if (!(v >= i->min && v <= i->max))
        return NAN;
    /* t_h is stored as a float: a value that rounds to 0 or inf is not in
       range once stored. */
    if (kd->is_float && !(isfinite((float)v) && ((float)v != 0 || v == 0)))
        return NAN;
    return v == 0 && i->zero_stored_as != 0 ? i->zero_stored_as : v;
}

/* The default of knob k for method m (the computed ones: t_h follows R,
   steps depend on the method). */
static double knob_default(cao_knob k, cao_method m, const cao_desc *d)
{
    const cao__method_def *md = cao__method_def_of(m);
    for (int i = 0; md && i < CAO__MAX_METHOD_DEFAULTS &&
                    md->defaults[i].knob != CAO_KNOB_COUNT_;
         i++)
        if (md->defaults[i].knob == k)
            return md->defaults[i].value;
    if (k == CAO_KNOB_T_H)
        return d->radius;
    return k_knobs[k].def;
}

cao_desc cao_desc_defaults(const cao_desc *desc)
{
    cao_desc d = desc ? *desc : (cao_desc){0};
    if (d.method == CAO_METHOD_DEFAULT)
        d.method = CAO_METHOD_CURV;
    if (d.radius == 0)
        d.radius = CAO_DEFAULT_RADIUS;
    const cao__method_def *md = cao__method_def_of(d.method);
    if (d.resolution_scale == 0)
        d.resolution_scale = md ? md->resolution_scale : FULL_SIZE;
    for (int k = 0; k < CAO_KNOB_COUNT_; k++)
        if (cao_knob_get(&d, (cao_knob)k) == 0)
            knob_store(&d, (cao_knob)k,
                       knob_default((cao_knob)k, d.method, &d));
    return d;
}

/* Knobs whose range a method narrows to a few values: curv's slices are
   fixed screen directions on the pixel lattice, the two axes or those and
   the two diagonals; its taps on a slice side are the four of
   cao_constants.h (the default), those and two on the outer half, or
   those and one between each two and past the last (curv_horizon.glsl). */
#define FEW_VALUES_MAX 3
static const struct few_valued {
    cao_method method;
    cao_knob knob;
    int count;
    int values[FEW_VALUES_MAX]; /* ascending */
    const char *expected;
} k_few_valued[] = {
    {CAO_METHOD_CURV,
     CAO_KNOB_SLICES,
     2,
     {2, 4},
     "2 or 4 (the screen axes, or those and the diagonals)"},
    {CAO_METHOD_CURV,
     CAO_KNOB_STEPS,
     3,
     {4, 6, 8},
     "4, 6 or 8 (horizon taps a slice side)"},
};
#define FEW_VALUED_COUNT (sizeof k_few_valued / sizeof *k_few_valued)

/* The row of k_few_valued for method m and knob k, or NULL. */
static const struct few_valued *few_valued_of(cao_method m, cao_knob k)
{
    for (size_t i = 0; i < FEW_VALUED_COUNT; i++)
        if (k_few_valued[i].method == m && k_few_valued[i].knob == k)
            return &k_few_valued[i];
    return NULL;
}

const char *cao_knob_expected_for(cao_method m, cao_knob k)
{
    const cao_knob_info *ki = cao_knob_info_of(k);
    if (!ki || !cao_method_info_of(m))
        return NULL;
    const struct few_valued *f = few_valued_of(m, k);
    return f ? f->expected : ki->expected;
}

int cao_knob_values_for(cao_method m, cao_knob k, double *values, int max)
{
    const struct few_valued *f = few_valued_of(m, k);
    if (!f)
        return 0;
    for (int i = 0; values && i < f->count && i < max; i++)
        values[i] = f->values[i];
    return f->count;
}

static bool few_valued_holds(const struct few_valued *f, double v)
{
    for (int i = 0; i < f->count; i++)
        if (v == f->values[i])
            return true;
    return false;
}

cao_result cao_knob_set(cao_desc *desc, cao_knob k, const char *value,
                        char *why, size_t whylen)
{
    if (!desc || !value || k < 0 || k >= CAO_KNOB_COUNT_) {
        if (why && whylen)
            snprintf(why, whylen, "no such knob");
        return CAO_ERROR_INVALID_ARGUMENT;
    }
    double v = knob_parse(&k_knobs[k], value);
    /* in range, and where desc's method narrows the knob, one of its few */
    const struct few_valued *f = few_valued_of(desc->method, k);
    if (isnan(v) || (f && !few_valued_holds(f, v))) {
        if (why && whylen)
            snprintf(why, whylen, "expected %s",
                     f ? f->expected : k_knobs[k].info.expected);
        return CAO_ERROR_INVALID_ARGUMENT;
    }
    knob_store(desc, k, v);
    return CAO_OK;
}

/* d's knobs that its method narrows to a few values hold one of them; else
   the message says which field, what the method accepts and what it got. */
static bool few_valued_ok(const cao_desc *d, const char *method_name, char *why,
                          size_t n)
{
    for (size_t i = 0; i < FEW_VALUED_COUNT; i++) {
        const struct few_valued *f = &k_few_valued[i];
        if (f->method != d->method)
            continue;
        double v = cao_knob_get(d, f->knob);
        if (!few_valued_holds(f, v)) {
            snprintf(why, n, "desc.%s (%s): expected %s, got %g",
                     k_knobs[f->knob].field, method_name, f->expected, v);
            return false;
        }
    }
    return true;
}

/* A stored value is in range: within [min, max], or a special value the
   knob documents (auto, or what 0 is stored as: none / off). */
static bool knob_in_range(const knob_def *kd, double v)
{
    const cao_knob_info *i = &kd->info;
    if (i->special_word && v == i->special_value)
        return true;
    if (i->zero_stored_as != 0 && v < 0)
        return true; /* "< 0 means none / off" (curvao.h) */
    return v >= i->min && v <= i->max && (!i->is_integer || v == floor(v));
}

bool cao__check_desc(const cao_desc *d, char *why, size_t n)
{
    const cao_method_info *mi = cao_method_info_of(d->method);
    if (!mi) {
        snprintf(why, n, "desc.method: unknown method %d", (int)d->method);
        return false;
    }
    if (d->width <= 0 || d->height <= 0 || d->width > CAO_MAX_SIZE ||
        d->height > CAO_MAX_SIZE) {
        snprintf(why, n, "desc.width/height: expected 1..%d, got %dx%d",
                 CAO_MAX_SIZE, d->width, d->height);
        return false;
    }
    /* The range of t_h (which defaults to R): a float R below it is a
       denormal or 0 for the shaders, above it overflows R^2 terms. */
    const cao_knob_info *th = &k_knobs[CAO_KNOB_T_H].info;
    if (!(d->radius >= th->min && d->radius <= th->max)) {
        snprintf(why, n,
                 "desc.radius: expected a finite number in [%g, %g], "
                 "got %g",
                 th->min, th->max, (double)d->radius);
        return false;
    }
    /* Two sizes only: the downsample and upsample are 2x2 filters
       (docs/DESIGN.md 13.2). */
    if (d->resolution_scale != 1.0f && d->resolution_scale != 0.5f) {
        snprintf(why, n,
                 "desc.resolution_scale: expected 1 or 0.5 (0 = the "
                 "method's default), "
                 "got %g",
                 (double)d->resolution_scale);
        return false;
    }
    /* Every knob, read or not: a knob the method does not read is ignored,
       but it must still be 0 (the default) or a value in its range, so that
       garbage in a desc is refused rather than carried silently. */
    for (int k = 0; k < CAO_KNOB_COUNT_; k++) {
        double v = cao_knob_get(d, (cao_knob)k);
        if (!knob_in_range(&k_knobs[k], v)) {
            snprintf(why, n, "desc.%s (%s%s): expected %s, got %g",
                     k_knobs[k].field, mi->name,
                     mi->knobs & KNOB(k) ? "" : ", which ignores it",
                     k_knobs[k].info.expected, v);
            return false;
        }
    }
    return few_valued_ok(d, mi->name, why, n);
}
