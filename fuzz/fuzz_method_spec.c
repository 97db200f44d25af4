/* fuzz_method_spec.c - libFuzzer target for the method-spec parsers.
 *
 * Two inputs in one: the whole input as a NUL-terminated string goes to
 * pipe_parse_method (the tools' "--method hbao:dirs=8,steps=6"); then the
 * first byte picks a knob of the library's table (cao_knob_info_of; one past
 * the last is CAO_KNOB_COUNT_, which must be refused) and a method, and the
 * rest is that knob's value text for cao_knob_set. A value that is accepted
 * must read back through cao_knob_get as a finite number inside the knob's
 * documented range (or its special/zero stand-in); anything else aborts, so
 * libFuzzer reports it. Neither parser needs a GL context. */
#include "curvao.h"
#include "pipeline.h"

#include <math.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

static void check_knob(const uint8_t *data, size_t size)
{
    if (size < 1)
        return;
    cao_knob k = (cao_knob)(data[0] % (CAO_KNOB_COUNT_ + 1));
    cao_method m = (cao_method)(1 + (data[0] / (CAO_KNOB_COUNT_ + 1)) %
                                        (CAO_METHOD_COUNT_ - 1));
    char *value = malloc(size);
    if (!value)
        return;
    memcpy(value, data + 1, size - 1);
    value[size - 1] = '\0';
    cao_desc d;
    memset(&d, 0, sizeof d);
    d.method = m;
    char why[160];
    why[0] = '\0';
    cao_result r = cao_knob_set(&d, k, value, why, sizeof why);
    const cao_knob_info *ki = cao_knob_info_of(k);
    if (k == CAO_KNOB_COUNT_ ? (r == CAO_OK || ki != NULL) : ki == NULL)
        abort(); /* unknown knob accepted, or a known one without info */
    if (r == CAO_OK) {
        double v = cao_knob_get(&d, k);
        /* float knobs are stored as float: compare with the bounds as
           float too (89.9f is a little above 89.9). */
        double lo = ki->is_integer ? ki->min : (double)(float)ki->min;
        double hi = ki->is_integer ? ki->max : (double)(float)ki->max;
        bool in_range = v >= lo && v <= hi;
        bool special = ki->special_word && v == ki->special_value;
        bool zero = ki->zero_stored_as != 0 && v == ki->zero_stored_as;
        if (!isfinite(v) || !(in_range || special || zero))
            abort(); /* accepted a value outside the documented range */
    } else if (memchr(why, '\0', sizeof why) == NULL) {
        abort();
    }
    free(value);
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    char *spec = malloc(size + 1);
    if (!spec)
        return 0;
    memcpy(spec, data, size);
    spec[size] = '\0';
    pipe_method m;
    char err[512];
    err[0] = '\0';
    if (!pipe_parse_method(spec, &m, err, sizeof err) &&
        memchr(err, '\0', sizeof err) == NULL)
        abort();
    free(spec);
    check_knob(data, size);
    return 0;
}
