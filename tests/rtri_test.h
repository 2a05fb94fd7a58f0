/* rtri_test.h - the tiny test harness of rtri's own tests (not part of the library).
   CHECK(cond, ...) counts a check and prints the message when it fails;
   rtri_test_summary() prints "N passed, N failed" and returns the exit code. */
#ifndef RTRI_TEST_H
#define RTRI_TEST_H
#include <stdio.h>

static long rtri_test_pass_count, rtri_test_fail_count;

#define CHECK(cond, ...)                                                   \
    do {                                                                   \
        if (cond) {                                                        \
            rtri_test_pass_count++;                                        \
        } else {                                                           \
            rtri_test_fail_count++;                                        \
            if (rtri_test_fail_count <= 50) {                              \
                printf("FAIL %s:%d: %s: ", __FILE__, __LINE__, #cond);     \
                printf(__VA_ARGS__);                                       \
                printf("\n");                                              \
            }                                                              \
        }                                                                  \
    } while (0)

static inline int rtri_test_summary(const char *name)
{
    printf("%s: %ld passed, %ld failed\n", name, rtri_test_pass_count, rtri_test_fail_count);
    return rtri_test_fail_count == 0 && rtri_test_pass_count > 0 ? 0 : 1;
}

/* splitmix64: small, seedable, reproducible on every platform */
typedef struct { unsigned long long s; } rtri_test_rng;
static inline unsigned long long rtri_test_next(rtri_test_rng *r)
{
    unsigned long long z = (r->s += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
}
/* uniform double in [0, 1) with 53 random bits */
static inline double rtri_test_uniform(rtri_test_rng *r)
{
    return (double)(rtri_test_next(r) >> 11) * (1.0 / 9007199254740992.0);
}
#endif
