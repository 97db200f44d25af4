/* ref_sampler.c - the reference's samples and its adaptive stop (see
 * ref_internal.h).
 *
 * Choices, and why:
 * - Samples: per pixel a shuffled, Owen-scrambled 2D Sobol sequence (Burley
 *   2020, "Practical Hash-based Owen Scrambling"), seeded by a hash of (x, y,
 *   seed): deterministic, independent of thread count and tile order, and
 *   every power-of-two prefix is a (0,m,2)-net, so the batches of 16 stay
 *   well stratified.
 * - Standard error: binomial with the Agresti-Coull-style adjusted share
 *   p~ = (k+1)/(n+2), se = sqrt(p~(1-p~)/n), so a pixel whose rays all agree
 *   still reports an error of about 1/n rather than 0 (the adaptive stop would
 *   otherwise trust 32 identical rays). For scrambled Sobol samples the true
 *   error is well below this (binomial assumes independent rays): on the
 *   sphere interior at 256 spp, measured RMS error 0.0009 vs reported 0.023,
 *   and the RMS error falls 36x from 16 to 256 spp (1/sqrt(spp): 4x).
 */
#include "ref_internal.h"

#include <math.h>

static uint32_t mix32(uint32_t x) /* "lowbias32", C. Wellons */
{
    x ^= x >> 16;
    x *= 0x7feb352du;
    x ^= x >> 15;
    x *= 0x846ca68bu;
    x ^= x >> 16;
    return x;
}

static uint32_t reverse_bits(uint32_t x)
{
    x = ((x >> 1) & 0x55555555u) | ((x & 0x55555555u) << 1);
    x = ((x >> 2) & 0x33333333u) | ((x & 0x33333333u) << 2);
    x = ((x >> 4) & 0x0f0f0f0fu) | ((x & 0x0f0f0f0fu) << 4);
    x = ((x >> 8) & 0x00ff00ffu) | ((x & 0x00ff00ffu) << 8);
    return (x >> 16) | (x << 16);
}

static uint32_t laine_karras_permutation(uint32_t x, uint32_t seed)
{
    x += seed;
    x ^= x * 0x6c50b47cu;
    x ^= x * 0xb82f1e52u;
    x ^= x * 0xc7afe638u;
    x ^= x * 0x8d22f6e6u;
    return x;
}

static uint32_t nested_uniform_scramble(uint32_t x, uint32_t seed)
{
    return reverse_bits(laine_karras_permutation(reverse_bits(x), seed));
}

/* Sobol dimension 1 (the Pascal matrix); dimension 0 is reverse_bits. */
static uint32_t sobol_dim1(uint32_t i)
{
    uint32_t r = 0;
    for (uint32_t v = 1u << 31; i; i >>= 1, v ^= v >> 1)
        if (i & 1u)
            r ^= v;
    return r;
}

static float u32_to_unit(uint32_t x)
{
    return (float)(x >> 8) * 0x1p-24f; /* [0, 1), exact in float */
}

void ref_sample2d(uint32_t index, uint32_t pixel_seed, float *u1, float *u2)
{
    uint32_t i = nested_uniform_scramble(index, pixel_seed);
    uint32_t a = nested_uniform_scramble(reverse_bits(i),
                                         mix32(pixel_seed ^ 0xa511e9b3u));
    uint32_t b =
        nested_uniform_scramble(sobol_dim1(i), mix32(pixel_seed ^ 0x63d83595u));
    *u1 = u32_to_unit(a);
    *u2 = u32_to_unit(b);
}

uint32_t ref_pixel_seed(int x, int y, uint32_t seed)
{
    return mix32(mix32(mix32(seed) ^ (uint32_t)x) ^ (uint32_t)y);
}

/* Cosine-weighted hemisphere about +z (Malley's method: a uniform disc
 * lifted onto the hemisphere). */
void ref_cosine_dir(float u1, float u2, double l[3])
{
    double r = sqrt((double)u1), phi = 2.0 * M_PI * (double)u2;
    l[0] = r * cos(phi);
    l[1] = r * sin(phi);
    l[2] = sqrt(fmax(0.0, 1.0 - (double)u1));
}

double ref_binomial_stderr(int open, int n)
{
    double p = ((double)open + 1.0) / ((double)n + 2.0);
    return sqrt(p * (1.0 - p) / (double)n);
}

int ref_next_batch(int spp, float target_stderr, int n, int open)
{
    if (n >= spp)
        return 0;
    if (target_stderr > 0.0f && n >= REF_ADAPTIVE_MIN_SPP &&
        ref_binomial_stderr(open, n) < (double)target_stderr)
        return 0;
    return spp - n < REF_BATCH ? spp - n : REF_BATCH;
}
