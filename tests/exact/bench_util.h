/* bench_util.h - what the tests/exact timing programs (bench_exact.c,
   bench_crossings.c) share: their random numbers (xorshift64, a fixed
   seed: every run times the same cases) and a monotonic clock. */
#ifndef RTRI_BENCH_UTIL_H
#define RTRI_BENCH_UTIL_H
#include <stdint.h>
#include <time.h>

static uint64_t s = 88172645463325252ull;
static double unif(void)
{
    s ^= s << 13;
    s ^= s >> 7;
    s ^= s << 17;
    return (double)(s >> 11) / 9007199254740992.0;
}
static double now(void)
{
    struct timespec t;
    clock_gettime(CLOCK_MONOTONIC, &t);
    return (double)t.tv_sec + 1e-9 * (double)t.tv_nsec;
}
#endif
