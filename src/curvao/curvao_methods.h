/* curvao_methods.h - the method table of curvao.h: what each method is,
 * which knobs it reads, and what each knob accepts.
 *
 * WHAT IT DOES
 *   The one place the library and its tools (bench, render, the viewer)
 *   look up a method's name, family and knobs, a knob's key, range, names
 *   and special word, and what a method narrows a knob to (curv's slices:
 *   2 or 4; steps: 4, 6 or 8). Method specs such as "hbao:dirs=8,blur=0" are
 *   parsed against it, one knob at a time, with cao_knob_from_key and
 *   cao_knob_set; help text and UIs are built from it.
 *
 * WHAT IT DOES NOT
 *   No GL: nothing here needs a context. It does not check a whole desc
 *   (cao_create does, and says which field).
 *
 * HOW TO USE
 *   Included by curvao.h; include either. For each knob k a method reads
 *   (cao_method_info_of(m)->knobs & (1u << k)), cao_knob_info_of(k) says
 *   what it is, cao_knob_get reads it from a desc and cao_knob_set writes
 *   it from text.
 */
#ifndef CURVAO_METHODS_H
#define CURVAO_METHODS_H

#include "curvao.h"

#include <stddef.h>
#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

typedef enum cao_family {
    CAO_FAMILY_CURVATURE = 1, /* curvature from the G-buffer, closed form */
    CAO_FAMILY_SSAO,          /* screen-space sampling baselines */
    CAO_FAMILY_FLOOR,         /* the cost floor, not AO */
} cao_family;

typedef enum cao_knob {
    CAO_KNOB_ESTIMATOR, /* "est": fit | div */
    CAO_KNOB_SOURCE,    /* "source": screen | texture */
    CAO_KNOB_T_H,       /* "t_h" */
    CAO_KNOB_TAP_STEP,  /* "step": 1..64 | auto */
    CAO_KNOB_DIRECTIONS,
    CAO_KNOB_STEPS,
    CAO_KNOB_BIAS_DEG, /* "bias" */
    CAO_KNOB_SAMPLES,
    CAO_KNOB_SLICES,
    CAO_KNOB_BLUR_RADIUS, /* "blur" */
    CAO_KNOB_SEED,
    CAO_KNOB_CREASE,   /* "crease": on | off */
    CAO_KNOB_SHAPE,    /* "shape": ball | quadric */
    CAO_KNOB_CONTACT,  /* "contact": on | off */
    CAO_KNOB_NOISE,    /* "noise": frame | fixed */
    CAO_KNOB_DENOISE,  /* "denoise": 0..3 passes */
    CAO_KNOB_MASK,     /* "mask": on | off (curv's crease tiles) */
    CAO_KNOB_FILTER,   /* "filter": on | off (curv's footprint normal) */
    CAO_KNOB_HORIZON,  /* "horizon": slice | wedge (curv's crease tiles) */
    CAO_KNOB_OVERHANG, /* "overhang": on | off (curv's hidden undersides) */
    CAO_KNOB_COUNT_
} cao_knob;

typedef struct cao_knob_info {
    const char *key;      /* as in a method spec ("dirs") */
    const char *expected; /* what a value must be, for messages and help */
    double min, max;      /* accepted numeric range (inclusive) */
    int is_integer;
    /* Enumerated knobs: names of the values 1, 2, ... ("fit", "div"),
       NULL-terminated; NULL for numeric knobs. */
    const char *const *names;
    /* A word that stands for a special value ("auto" -> CAO_TAP_STEP_AUTO),
       or NULL. */
    const char *special_word;
    double special_value;
    /* What a literal 0 in a spec means when 0 is a real setting (bias 0 =
       none, blur 0 = off): stored as this value (0 in the desc would mean
       the default). 0 when 0 is simply out of range or the default. */
    double zero_stored_as;
} cao_knob_info;

typedef struct cao_method_info {
    cao_method method;
    const char *name; /* "curv-ball" */
    cao_family family;
    const char *summary; /* one line */
    uint32_t knobs;      /* bit (1u << cao_knob) for each knob it reads */
} cao_method_info;

/* NULL for CAO_METHOD_DEFAULT, _COUNT_ or anything unknown. */
const cao_method_info *cao_method_info_of(cao_method m);
const cao_knob_info *cao_knob_info_of(cao_knob k); /* NULL if unknown */
/* What method m accepts for knob k, for help and messages: the knob's own
   `expected`, or where m narrows it to a few values (curv's slices: 2 or
   4; steps: 4, 6 or 8) what those are. NULL if m or k is unknown. */
const char *cao_knob_expected_for(cao_method m, cao_knob k);
/* The values method m accepts for knob k where it narrows the knob to a
   few (curv's slices: 2, 4; steps: 4, 6, 8), ascending, for a UI's choice
   list: writes up to max of them to values and returns how many m accepts;
   0 where m takes the knob's whole range (a slider), or m or k is
   unknown. */
int cao_knob_values_for(cao_method m, cao_knob k, double *values, int max);
/* The knob a method reads under key ("dirs"), or CAO_KNOB_COUNT_. */
cao_knob cao_knob_from_key(cao_method m, const char *key);
/* The knob's value in desc (0 = default, as stored). */
double cao_knob_get(const cao_desc *desc, cao_knob k);
/* Parses value text for knob k ("8", "auto", "div") into desc, checking its
 * range and, where desc->method narrows the knob to a few values
 * (cao_knob_values_for: curv's steps=5 is refused), that it is one of them;
 * on failure returns CAO_ERROR_INVALID_ARGUMENT, leaves desc as it was and
 * writes "expected ..." into why. */
cao_result cao_knob_set(cao_desc *desc, cao_knob k, const char *value,
                        char *why, size_t whylen);

#ifdef __cplusplus
}
#endif
#endif
