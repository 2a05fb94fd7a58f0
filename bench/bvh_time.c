/* bvh_time.c - rays per second of rtri_bvh_intersect_{f,d} on a generated
   noisy sphere, to compare the BVH's box and leaf test forms (AVX2,
   AVX-512, portable), which are chosen at compile time.  Not part of the
   CMake build: compile once per set of flags and run the binaries
   interleaved, e.g.
     for f in "-mavx2 -mfma" "-mavx512f" "-mavx512f -mavx512vl"; do
       gcc -std=c99 -O3 $f -ffp-contract=off -Iinclude -Itools bench/bvh_time.c -o bvh_$(echo $f | tr -dc a-z0-9) -lm
     done
   Usage: bvh_time [triangles (default 200000)] [reps (default 7)]
   Prints the median ns per ray of closest-hit and any-hit queries and a
   checksum of the hits (the same on every form). */
#define _POSIX_C_SOURCE 199309L
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <time.h>
#include "rtri.h"
#include "gen_mesh.h"

static double now(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}
static unsigned long long rs = 12345;
static double urand(void)
{
    rs = rs * 6364136223846793005ull + 1442695040888963407ull;
    return (double)(rs >> 11) * (1.0 / 9007199254740992.0);
}
static int cmpd(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return x < y ? -1 : x > y;
}

#define NR 20000
#define BT_DEFINE(T, S)                                                                 \
static void bt_##S(const rtri_mesh *m, const double *rays, int reps)                   \
{                                                                                      \
    T *v = (T *)malloc(m->nverts * 3 * sizeof(T));                                     \
    rtri_bvh##S bvh;                                                                   \
    double tc[64], ta[64];                                                             \
    unsigned long sum = 0;                                                             \
    size_t i;                                                                          \
    int rep, any;                                                                      \
    for (i = 0; i < m->nverts * 3; i++) v[i] = (T)m->pos[i];                           \
    if (rtri_bvh_build_##S(&bvh, v, m->nverts, 0, m->tri, 0, m->ntris, 0)) exit(1);    \
    for (rep = 0; rep < reps; rep++)                                                   \
        for (any = 0; any < 2; any++) {                                                \
            double t0 = now();                                                         \
            for (i = 0; i < NR; i++) {                                                 \
                const double *q = rays + 6 * i;                                        \
                rtri_ray##S ray = rtri_ray_##S(rtri_vec3_##S((T)q[0], (T)q[1], (T)q[2]), \
                                               rtri_vec3_##S((T)q[3], (T)q[4], (T)q[5])); \
                rtri_hit##S h;                                                         \
                size_t idx;                                                            \
                if (rtri_bvh_intersect_##S(&bvh, &ray, any ? RTRI_ANY_HIT : 0, &h, &idx)) \
                    sum += any ? 1 : idx;                                              \
            }                                                                          \
            (any ? ta : tc)[rep] = (now() - t0) / NR * 1e9;                            \
        }                                                                              \
    qsort(tc, (size_t)reps, sizeof *tc, cmpd);                                         \
    qsort(ta, (size_t)reps, sizeof *ta, cmpd);                                         \
    printf("%s %-8s closest %7.1f ns/ray  any %7.1f ns/ray  (checksum %lu)\n", #T,      \
           RTRI_BATCH_PATH, tc[reps / 2], ta[reps / 2], sum);                          \
    rtri_bvh_free_##S(&bvh);                                                           \
    free(v);                                                                           \
}
BT_DEFINE(float, f)
BT_DEFINE(double, d)

int main(int argc, char **argv)
{
    rtri_mesh m;
    size_t n = argc > 1 ? (size_t)atol(argv[1]) : 200000, i;
    int reps = argc > 2 ? atoi(argv[2]) : 7;
    double *rays = (double *)malloc(6 * NR * sizeof(double));
    if (reps < 1 || reps > 64) reps = 7;
    if (!rtri_gen_noisy_sphere(&m, n, 1)) {
        fprintf(stderr, "bvh_time: %s\n", m.error);
        return 1;
    }
    /* from a sphere of radius 3 towards a point within 1.2 of the centre */
    for (i = 0; i < NR; i++) {
        double *q = rays + 6 * i, a = 6.283185307179586 * urand(), z = 2 * urand() - 1;
        double r = 3 * sqrt(1 - z * z);
        q[0] = r * cos(a); q[1] = r * sin(a); q[2] = 3 * z;
        q[3] = 2.4 * urand() - 1.2 - q[0]; q[4] = 2.4 * urand() - 1.2 - q[1]; q[5] = 2.4 * urand() - 1.2 - q[2];
    }
    printf("%zu triangles, %d rays, %d reps\n", m.ntris, NR, reps);
    bt_f(&m, rays, reps);
    bt_d(&m, rays, reps);
    free(rays);
    rtri_mesh_free(&m);
    return 0;
}
