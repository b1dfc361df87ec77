/* nn_rng: deterministic random streams (PCG32, seeded through SplitMix64).
 *
 * Every job draws from streams keyed by (seed, node name, phase), so that what
 * one node draws never depends on what another drew, on thread timing, or on
 * the order jobs run in. */
#ifndef NN_RNG_H
#define NN_RNG_H

#include <stdint.h>

typedef struct nn_rng {
    uint64_t state, inc;
} nn_rng;

/* The stream for (seed, node, phase); node and phase may be NULL. */
void nn_rng_init(nn_rng *r, uint64_t seed, const char *node, const char *phase);

uint32_t nn_rng_u32(nn_rng *r);
/* Uniform in [0, 1), 53 bits. */
double nn_rng_float(nn_rng *r);
/* Uniform integer in [lo, hi], unbiased; lo <= hi. */
int64_t nn_rng_int(nn_rng *r, int64_t lo, int64_t hi);

#endif
