/* exact_rng.h - the random numbers of tests/exact (xorshift64*, fixed
   seeds: every run draws the same cases). */
#ifndef RTRI_EXACT_RNG_H
#define RTRI_EXACT_RNG_H
#include <stdint.h>

static uint64_t rng_state = 0x9e3779b97f4a7c15ull;
static uint64_t rnd(void)
{
    uint64_t x = rng_state;
    x ^= x >> 12;
    x ^= x << 25;
    x ^= x >> 27;
    rng_state = x;
    return x * 0x2545f4914f6cdd1dull;
}
/* uniform in [0, 1), 53 random bits */
static double unif(void) { return (double)(rnd() >> 11) / 9007199254740992.0; }
#endif
