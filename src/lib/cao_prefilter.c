/* cao_prefilter.c - what the frame's projection and depth kind need before
 * any method runs: the checks on proj (finite, invertible), the uniforms
 * every pass reconstructs view positions from (common.glsl, perspective or
 * orthographic), and for CAO_DEPTH_HARDWARE the prefilter pass that
 * linearises the caller's depth buffer into the library's own R32F target
 * (linearize.frag; docs/DESIGN.md 11). The pass, its program and its target
 * are made at the first hardware-depth frame, so a context fed linear depth
 * never has them ("make only what is used"). */
#include "cao_internal.h"

#include <math.h>

/* Column-major element P[col][row]. */
#define P_(m, col, row) ((double)(m)[(col)*4 + (row)])

void cao__proj_uniforms(const float proj[16], float u_proj[4], float u_proj2[4])
{
    u_proj[0] = proj[0];   /* P[0][0] */
    u_proj[1] = proj[5];   /* P[1][1] */
    u_proj[2] = proj[8];   /* P[2][0] */
    u_proj[3] = proj[9];   /* P[2][1] */
    u_proj2[0] = proj[12]; /* P[3][0] */
    u_proj2[1] = proj[13]; /* P[3][1] */
    u_proj2[2] = proj[11]; /* P[2][3] */
    u_proj2[3] = proj[15]; /* P[3][3] */
}

static double det3(double a, double b, double c, double d, double e, double f,
                   double g, double h, double i)
{
    return a * (e * i - f * h) - b * (d * i - f * g) + c * (d * h - e * g);
}

/* Laplace expansion along the first column (the determinant of the
   transpose is the same, so the storage order does not matter). */
static double det4(const float *m)
{
    double det = 0;
    for (int r = 0; r < 4; r++) {
        double minor[9];
        int k = 0;
        for (int c = 1; c < 4; c++)
            for (int rr = 0; rr < 4; rr++)
                if (rr != r)
                    minor[k++] = P_(m, c, rr);
        double sub = det3(minor[0], minor[3], minor[6], minor[1], minor[4],
                          minor[7], minor[2], minor[5], minor[8]);
        det += ((r & 1) ? -1.0 : 1.0) * P_(m, 0, r) * sub;
    }
    return det;
}

/* |det| against Hadamard's bound (the product of the column norms), so the
   test does not depend on the projection's scale. */
static bool invertible(const float *m)
{
    double bound = 1;
    for (int c = 0; c < 4; c++) {
        double n2 = 0;
        for (int r = 0; r < 4; r++)
            n2 += P_(m, c, r) * P_(m, c, r);
        bound *= sqrt(n2);
    }
    return bound > 0 && fabs(det4(m)) > 1e-12 * bound;
}

/* d(z_window) = (z_ndc P[3][3] - P[3][2]) / (z_ndc P[2][3] - P[2][2]), as
   linearize.frag computes it. */
static double linear_depth(const float *m, double zw, bool zero_to_one)
{
    double zn = zero_to_one ? zw : 2 * zw - 1;
    return (zn * P_(m, 3, 3) - P_(m, 3, 2)) / (zn * P_(m, 2, 3) - P_(m, 2, 2));
}

float cao__far_window_depth(const float proj[16], bool zero_to_one)
{
    /* Depth grows toward window depth 1 for standard projections and
       toward 0 for reverse-Z; two interior points tell them apart, also
       with an infinite far plane (where window 0 or 1 is d = inf). */
    double d_lo = linear_depth(proj, 0.25, zero_to_one);
    double d_hi = linear_depth(proj, 0.75, zero_to_one);
    return d_hi < d_lo ? 0.0f : 1.0f;
}

cao_result cao__check_projection(cao_context *ctx, const cao_frame *f)
{
    if (f->depth_kind != CAO_DEPTH_LINEAR &&
        f->depth_kind != CAO_DEPTH_HARDWARE)
        return cao__refuse(ctx,
                           "frame.depth_kind: expected CAO_DEPTH_LINEAR (0) "
                           "or CAO_DEPTH_HARDWARE (1), got %u",
                           (unsigned)f->depth_kind);
    for (int i = 0; i < 16; i++)
        if (!isfinite(f->proj[i]))
            return cao__refuse(ctx,
                               "frame.proj[%d] is %g: expected a finite "
                               "projection matrix",
                               i, (double)f->proj[i]);
    if (f->proj[0] == 0 || f->proj[5] == 0)
        return cao__refuse(ctx,
                           "frame.proj: expected nonzero x and y scales "
                           "P[0][0], P[1][1] (got %g, %g)",
                           (double)f->proj[0], (double)f->proj[5]);
    if (!invertible(f->proj))
        return cao__refuse(ctx, "frame.proj: expected an invertible "
                                "projection matrix, got a singular one");
    /* The z and w rows, solved for d, need P[2][2] P[3][3] != P[3][2]
       P[2][3] (a 2x2 determinant); invertible P with the zero P[0][3],
       P[1][3] of every projection implies it, a skewed one may not. */
    double zw_det = P_(f->proj, 2, 2) * P_(f->proj, 3, 3) -
                    P_(f->proj, 3, 2) * P_(f->proj, 2, 3);
    if (f->depth_kind == CAO_DEPTH_HARDWARE &&
        !(fabs(zw_det) > 1e-12 * (fabs(P_(f->proj, 2, 2) * P_(f->proj, 3, 3)) +
                                  fabs(P_(f->proj, 3, 2) * P_(f->proj, 2, 3)))))
        return cao__refuse(ctx, "frame.proj: its z and w rows cannot be solved "
                                "for linear depth (P[2][2] P[3][3] = P[3][2] "
                                "P[2][3]), needed with CAO_DEPTH_HARDWARE");
    return CAO_OK;
}

static void make_linear_target(cao_context *ctx)
{
    ctx->linear_depth_tex =
        glh_texture(GL_R32F, ctx->desc.width, ctx->desc.height);
    ctx->texture_bytes += glh_texel_bytes(GL_R32F) * (size_t)ctx->desc.width *
                          (size_t)ctx->desc.height;
}

static bool make_prefilter(cao_context *ctx)
{
    if (ctx->linearize_program)
        return true;
    ctx->linearize_program = cao__program(ctx, "linearize.frag", NULL);
    if (!ctx->linearize_program)
        return false;
    make_linear_target(ctx);
    return true;
}

void cao__prefilter_resize(cao_context *ctx)
{
    if (ctx->linearize_program)
        make_linear_target(ctx);
}

void cao__prefilter_delete(cao_context *ctx)
{
    if (ctx->linear_depth_tex)
        glDeleteTextures(1, &ctx->linear_depth_tex);
    ctx->linear_depth_tex = 0;
}

/* The prefilter pass: no depth test (the caller's depth buffer is sampled,
   so it must not be attached), every pixel written. */
static bool run_prefilter(cao_context *ctx, const cao_frame *f)
{
    GLuint fbo = cao__framebuffer_for(ctx, ctx->linear_depth_tex, 0);
    if (!fbo)
        return false;
    GLuint p = ctx->linearize_program;
    float rows[4] = {f->proj[10], f->proj[14], f->proj[11], f->proj[15]};
    bool zero_to_one = f->depth_zero_to_one != 0;
    glProgramUniform4fv(p, glGetUniformLocation(p, "u_depth_rows"), 1, rows);
    cao__uniform1f(p, "u_zero_to_one", zero_to_one ? 1.0f : 0.0f);
    cao__uniform1f(p, "u_far_window",
                   cao__far_window_depth(f->proj, zero_to_one));
    glDisable(GL_DEPTH_TEST);
    glUseProgram(p);
    glBindTextureUnit(0, f->depth_texture);
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, fbo);
    glDrawArrays(GL_TRIANGLES, 0, 3);
    return true;
}

GLuint cao__linear_depth(cao_context *ctx, const cao_frame *f, bool run)
{
    if (f->depth_kind != CAO_DEPTH_HARDWARE)
        return f->depth_texture;
    if (!make_prefilter(ctx))
        return 0;
    if (run && !run_prefilter(ctx, f))
        return 0;
    return ctx->linear_depth_tex;
}
