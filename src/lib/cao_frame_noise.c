/* cao_frame_noise.c - noise=frame: how hbao, gtao and crytek move their
 * per-pixel noise from frame to frame (docs/DESIGN.md 4.1).
 *
 * The 4x4 tile (cao_ssao.c) stays; each frame offsets it by one point of a
 * low-discrepancy sequence, indexed by frame_index mod CAO_NOISE_FRAME_PERIOD
 * (cao_constants.h), so that an average over frames (TAA, or the tests'
 * mean over 16 frames) sees that many well-spread patterns per pixel:
 *   - hbao, gtao: the rotation of every pixel's directions / slices turns
 *     by u1 * (the tile's angle range) and its step jitter moves by u2
 *     (mod 1), (u1, u2) the R2 sequence (Roberts 2018, the plastic number;
 *     XeGTAO offsets its Hilbert-R2 noise the same way, 64 frames);
 *   - crytek: its reflected kernel is turned by a rotation Q_k =
 *     S(u_k) S(u_0)^-1, S Shoemake's uniform rotation of a point u of the
 *     3-D R sequence (Haar-distributed for uniform u), so the kernel's
 *     orientation, not only its screen rotation, changes.
 * Frame 0 of the sequence is the point 0: no turn, no shift, Q = I, set
 * exactly, so frame 0 is the noise=fixed picture to the bit (the shaders'
 * arithmetic with these values is exact: rotate by (1, 0), add 0, multiply
 * by I).
 * What it does not: build the tile or the programs (cao_ssao.c). */
#include "cao_internal.h"

#include <math.h>

/* R2: 1/g and 1/g^2, g the plastic number (x^3 = x + 1). */
#define FRAME_R2_A1 0.75487766624669276005
#define FRAME_R2_A2 0.56984029099805326591
/* The 3-D R sequence: 1/h, 1/h^2, 1/h^3, h the root of x^4 = x + 1. */
#define FRAME_R3_A1 0.81917251339616443970
#define FRAME_R3_A2 0.67104360670378920748
#define FRAME_R3_A3 0.54970047790197026856

static double frac(double x)
{
    return x - floor(x);
}

double cao__noise_angle_range(const cao_context *ctx)
{
    switch (ctx->def->noise) {
    case CAO__NOISE_ROTATION_DIRECTIONS:
        return 2.0 * M_PI / ctx->desc.directions;
    case CAO__NOISE_ROTATION_SLICES: /* a slice covers both sides */
        return M_PI / ctx->desc.slices;
    default: return 0.0;
    }
}

/* (cos, sin) of the frame's turn and its jitter shift. */
static void rotation_offset(const cao_context *ctx, uint32_t k, float out[3])
{
    if (k == 0) {
        out[0] = 1.0f, out[1] = 0.0f, out[2] = 0.0f;
        return;
    }
    double a = frac(k * FRAME_R2_A1) * cao__noise_angle_range(ctx);
    out[0] = (float)cos(a);
    out[1] = (float)sin(a);
    out[2] = (float)frac(k * FRAME_R2_A2);
}

/* Column-major 3x3 rotation of the unit quaternion (x, y, z, w). */
static void quaternion_matrix(const double q[4], double m[9])
{
    double x = q[0], y = q[1], z = q[2], w = q[3];
    m[0] = 1 - 2 * (y * y + z * z);
    m[1] = 2 * (x * y + z * w);
    m[2] = 2 * (x * z - y * w);
    m[3] = 2 * (x * y - z * w);
    m[4] = 1 - 2 * (x * x + z * z);
    m[5] = 2 * (y * z + x * w);
    m[6] = 2 * (x * z + y * w);
    m[7] = 2 * (y * z - x * w);
    m[8] = 1 - 2 * (x * x + y * y);
}

/* Q_k as a column-major mat4 (the GL table has ProgramUniformMatrix4fv). */
static void kernel_rotation(uint32_t k, float out[16])
{
    for (int i = 0; i < 16; i++)
        out[i] = (i % 5 == 0) ? 1.0f : 0.0f;
    if (k == 0)
        return;
    double u1 = frac(k * FRAME_R3_A1), u2 = frac(k * FRAME_R3_A2),
           u3 = frac(k * FRAME_R3_A3);
    double q[4] = {
        sqrt(1 - u1) * sin(2 * M_PI * u2), sqrt(1 - u1) * cos(2 * M_PI * u2),
        sqrt(u1) * sin(2 * M_PI * u3), sqrt(u1) * cos(2 * M_PI * u3)};
    double m[9];
    quaternion_matrix(q, m);
    /* S(u_0) = S(0, 0, 0) is the quaternion (0, 1, 0, 0), a half turn about
       y, diag(-1, 1, -1): its inverse on the right negates columns 0, 2. */
    for (int c = 0; c < 3; c++)
        for (int r = 0; r < 3; r++)
            out[4 * c + r] = (float)(c == 1 ? m[3 * c + r] : -m[3 * c + r]);
}

void cao__frame_noise_upload(const cao_context *ctx, const cao__pass *pass,
                             uint32_t frame_index)
{
    if (pass->frame_location < 0)
        return; /* noise=fixed, or a pass without noise */
    uint32_t k = frame_index % CAO_NOISE_FRAME_PERIOD;
    if (ctx->def->noise == CAO__NOISE_PLANES) {
        float m[16];
        kernel_rotation(k, m);
        glProgramUniformMatrix4fv(pass->program, pass->frame_location, 1,
                                  GL_FALSE, m);
    } else {
        float v[3];
        rotation_offset(ctx, k, v);
        glProgramUniform3fv(pass->program, pass->frame_location, 1, v);
    }
}
