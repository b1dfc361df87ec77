#include "nn_rng.h"

static uint64_t splitmix64(uint64_t *x)
{
    uint64_t z = (*x += 0x9e3779b97f4a7c15ULL);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    return z ^ (z >> 31);
}

/* FNV-1a, folded into the SplitMix state so that ("ab", "c") and ("a", "bc")
 * give different streams. */
static void mix_string(uint64_t *x, const char *s)
{
    uint64_t h = 0xcbf29ce484222325ULL;
    for (; s && *s; s++) h = (h ^ (unsigned char)*s) * 0x100000001b3ULL;
    *x ^= h;
    (void)splitmix64(x);
}

void nn_rng_init(nn_rng *r, uint64_t seed, const char *node, const char *phase)
{
    uint64_t x = seed;
    mix_string(&x, node);
    mix_string(&x, phase);
    r->state = splitmix64(&x);
    r->inc = splitmix64(&x) | 1u;
    (void)nn_rng_u32(r);
}

uint32_t nn_rng_u32(nn_rng *r)
{
    uint64_t old = r->state;
    r->state = old * 6364136223846793005ULL + r->inc;
    uint32_t xorshifted = (uint32_t)(((old >> 18u) ^ old) >> 27u);
    uint32_t rot = (uint32_t)(old >> 59u);
    return (xorshifted >> rot) | (xorshifted << ((-rot) & 31u));
}

double nn_rng_float(nn_rng *r)
{
    uint64_t hi = nn_rng_u32(r) >> 5, lo = nn_rng_u32(r) >> 6;
    return (double)(hi * 67108864ULL + lo) * (1.0 / 9007199254740992.0);
}

static uint64_t rng_u64(nn_rng *r)
{
    uint64_t hi = nn_rng_u32(r);
    return (hi << 32) | nn_rng_u32(r);
}

int64_t nn_rng_int(nn_rng *r, int64_t lo, int64_t hi)
{
    uint64_t span = (uint64_t)hi - (uint64_t)lo; /* hi - lo, without overflow */
    if (span == UINT64_MAX) return (int64_t)rng_u64(r);
    uint64_t n = span + 1, reject_below = (0 - n) % n; /* 2^64 mod n */
    uint64_t x;
    do x = rng_u64(r); while (x < reject_below); /* what is left is a multiple of n */
    return (int64_t)((uint64_t)lo + x % n);
}
