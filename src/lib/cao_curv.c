/* cao_curv.c - set-up of the curvature family (curv-ball, curv-cap,
 * curv-paper, curv): one full-screen pass each, the method table's shader with
 * the estimator and curvature source chosen at compile time; no noise, no
 * blur, no scratch targets. */
#include "cao_internal.h"

#include <stdio.h>

cao_result cao__setup_curvature(cao_context *ctx)
{
    const cao_desc *d = &ctx->desc;
    char defines[160];
    snprintf(defines, sizeof defines,
             "#define CAO_ESTIMATOR %d\n#define CAO_CREASE %d\n%s",
             (int)d->estimator, (int)d->crease,
             d->source == CAO_SOURCE_TEXTURE ? "#define CAO_SOURCE_TEXTURE 1\n"
                                             : "");
    GLuint p = cao__program(ctx, ctx->def->shader, defines);
    if (!p)
        return ctx->status;
    cao__uniform1f(p, "u_radius", d->radius);
    cao__uniform1f(p, "u_t_h", d->t_h);
    cao__uniform1i(p, "u_tap_step", d->tap_step);
    cao__add_pass(ctx, ctx->def->info.name, CAO_PASS_AO, p,
                  d->source == CAO_SOURCE_TEXTURE ? CAO__SRC_CURVATURE
                                                  : CAO__SRC_NONE,
                  CAO__SRC_NONE, CAO__DST_OUTPUT);
    return ctx->status;
}
