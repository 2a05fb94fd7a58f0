/* batch_masks.c - how much of a batch query is its lane filter: the median
   ns per ray-triangle test of rtri_batch_{plane,moller,watertight}_{f,d}
   beside the same query's block masks alone (every block of the set, no
   scalar confirmation, no tmax updates), on a random soup like the bench's
   speed scenes (triangles in [-1,1]^3 sized so a ray crossing the cube
   meets 3; rays from a sphere of radius 3 aimed into the cube).  The mask
   pass is what a query costs with nothing left but its vector work: the
   floor that the block tests' operation count sets (docs/avx512.md).
   The lane backend is chosen at compile time: the CMake target
   rtri_batch_masks has the bench's flags (-O3 -march=native with
   -DRTRI_BENCH_OPT=-O3 -DRTRI_BENCH_MARCH=native), or by hand:
     gcc -std=c99 -O3 -march=native -ffp-contract=off -Iinclude bench/batch_masks.c -o batch_masks -lm
   Usage: batch_masks [triangles (default 1000)] [reps (default 21)] */
#define _POSIX_C_SOURCE 199309L
#define RTRI_IMPLEMENTATION
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <time.h>
#include "rtri.h"

/* the lane backend's block masks (rtri.h's internal kernels), no culling;
   the condition rtri.h uses to compile its explicit path */
#if (defined(__AVX512F__) || defined(__AVX2__) || (defined(__ARM_NEON) && defined(__aarch64__))) && \
    !defined(RTRI_NO_SIMD)
#define BM_MASK(name) rtri__simd_mask_##name
#else
#define BM_MASK(name) rtri__portable_mask_##name
#endif

static double now(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}
static unsigned long long rs = 12345;
static double srand1(void) /* uniform in [-1, 1) */
{
    rs = rs * 6364136223846793005ull + 1442695040888963407ull;
    return (double)(rs >> 11) * (2.0 / 9007199254740992.0) - 1;
}
static int cmpd(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return x < y ? -1 : x > y;
}
static double median(double *v, int n)
{
    qsort(v, (size_t)n, sizeof *v, cmpd);
    return v[n / 2];
}

/* the soup (float values, also used as the double set) and the rays */
static float *make_soup(size_t n)
{
    float *t = (float *)malloc(9 * n * sizeof *t);
    double *off = (double *)malloc(9 * n * sizeof *off), area = 0, scale;
    size_t i;
    int k;
    if (!t || !off) exit(2);
    for (i = 0; i < 9 * n; i++) off[i] = srand1();
    for (i = 0; i < n; i++) {
        const double *o = off + 9 * i;
        double e1[3], e2[3], c[3];
        for (k = 0; k < 3; k++) {
            e1[k] = o[3 + k] - o[k];
            e2[k] = o[6 + k] - o[k];
        }
        c[0] = e1[1] * e2[2] - e1[2] * e2[1];
        c[1] = e1[2] * e2[0] - e1[0] * e2[2];
        c[2] = e1[0] * e2[1] - e1[1] * e2[0];
        area += 0.5 * sqrt(c[0] * c[0] + c[1] * c[1] + c[2] * c[2]);
    }
    scale = sqrt(8.0 * 3.0 / (double)n / (area / (double)n)); /* 3 triangles per chord */
    for (i = 0; i < n; i++) {
        double c[3];
        for (k = 0; k < 3; k++) c[k] = srand1();
        for (k = 0; k < 9; k++) t[9 * i + k] = (float)(c[k % 3] + scale * off[9 * i + k]);
    }
    free(off);
    return t;
}
static void make_ray(float o[3], float d[3])
{
    double u[3], l;
    int k;
    do {
        for (k = 0; k < 3; k++) u[k] = srand1();
        l = sqrt(u[0] * u[0] + u[1] * u[1] + u[2] * u[2]);
    } while (l > 1 || l < 1e-3);
    for (k = 0; k < 3; k++) {
        o[k] = (float)(3 * u[k] / l);
        d[k] = (float)(srand1() - o[k]);
    }
}

/* float and double: the queries, and their masks over every block of the
   set with the mask kernels inlined into the block loop (method 0 plane,
   1 Moller, 2 watertight) as the query inlines them; *count: hits, or
   blocks with a lane set (printed, so the work is not optimized away) */
typedef int (*query_f)(const rtri_batchf *, const rtri_rayf *, unsigned, rtri_hitf *, size_t *);
typedef int (*query_d)(const rtri_batchd *, const rtri_rayd *, unsigned, rtri_hitd *, size_t *);
static double queries_f(const rtri_batchf *set, const rtri_rayf *rays, size_t nr, query_f query, size_t *count)
{
    double t0 = now();
    size_t r, c = 0, idx;
    rtri_hitf h;
    for (r = 0; r < nr; r++) c += (size_t)query(set, rays + r, 0, &h, &idx);
    *count = c;
    return now() - t0;
}
static double queries_d(const rtri_batchd *set, const rtri_rayd *rays, size_t nr, query_d query, size_t *count)
{
    double t0 = now();
    size_t r, c = 0, idx;
    rtri_hitd h;
    for (r = 0; r < nr; r++) c += (size_t)query(set, rays + r, 0, &h, &idx);
    *count = c;
    return now() - t0;
}
static double masks_f(const rtri_batchf *set, const rtri_rayf *rays, size_t nr, int method, size_t *count)
{
    const size_t lanes = 16, bsize = rtri__batch_bsize_f(set->kind);
    double t0 = now();
    size_t r, bl, c = 0;
    for (r = 0; r < nr; r++) {
        const rtri_rayf *ray = rays + r;
        rtri__wtrayf w;
        if (method == 0)
            for (bl = 0; bl < set->nblocks; bl++) c += BM_MASK(plane_f)(set->blocks + bl * bsize, ray, 0, 0) != 0;
        else if (method == 1)
            for (bl = 0; bl < set->nblocks; bl++) c += BM_MASK(moller_f)(set->blocks + bl * bsize, ray, 0, 0) != 0;
        else if (rtri__wt_setup_f(&w, ray))
            for (bl = 0; bl < set->nblocks; bl++)
                c += BM_MASK(wt_f)(set->blocks + bl * bsize, &w, (size_t)w.kx * lanes, (size_t)w.ky * lanes,
                                   (size_t)w.kz * lanes) != 0;
    }
    *count = c;
    return now() - t0;
}
static double masks_d(const rtri_batchd *set, const rtri_rayd *rays, size_t nr, int method, size_t *count)
{
    const size_t lanes = 8, bsize = rtri__batch_bsize_d(set->kind);
    double t0 = now();
    size_t r, bl, c = 0;
    for (r = 0; r < nr; r++) {
        const rtri_rayd *ray = rays + r;
        rtri__wtrayd w;
        if (method == 0)
            for (bl = 0; bl < set->nblocks; bl++) c += BM_MASK(plane_d)(set->blocks + bl * bsize, ray, 0, 0) != 0;
        else if (method == 1)
            for (bl = 0; bl < set->nblocks; bl++) c += BM_MASK(moller_d)(set->blocks + bl * bsize, ray, 0, 0) != 0;
        else if (rtri__wt_setup_d(&w, ray))
            for (bl = 0; bl < set->nblocks; bl++)
                c += BM_MASK(wt_d)(set->blocks + bl * bsize, &w, (size_t)w.kx * lanes, (size_t)w.ky * lanes,
                                   (size_t)w.kz * lanes) != 0;
    }
    *count = c;
    return now() - t0;
}

int main(int argc, char **argv)
{
    const size_t n = argc > 1 ? (size_t)atol(argv[1]) : 1000;
    const int reps = argc > 2 ? atoi(argv[2]) : 21;
    const size_t nr = n >= 1000000 ? 2 : 2000000 / n; /* about 2e6 tests per repetition */
    static const char *names[3] = {"plane", "moller", "watertight"};
    const query_f qf[3] = {rtri_batch_plane_f, rtri_batch_moller_f, rtri_batch_watertight_f};
    const query_d qd[3] = {rtri_batch_plane_d, rtri_batch_moller_d, rtri_batch_watertight_d};
    float *soup = make_soup(n);
    double *soupd = (double *)malloc(9 * n * sizeof *soupd);
    rtri_rayf *rays = (rtri_rayf *)malloc(nr * sizeof *rays);
    rtri_rayd *raysd = (rtri_rayd *)malloc(nr * sizeof *raysd);
    double *tq = (double *)malloc((size_t)reps * sizeof *tq), *tm = (double *)malloc((size_t)reps * sizeof *tm);
    size_t i;
    int m, prec, rep;
    if (n == 0 || reps < 1 || !soupd || !rays || !raysd || !tq || !tm) {
        fprintf(stderr, "usage: batch_masks [triangles >= 1] [reps >= 1]\n");
        return 2;
    }
    for (i = 0; i < 9 * n; i++) soupd[i] = soup[i];
    for (i = 0; i < nr; i++) {
        float o[3], d[3];
        make_ray(o, d);
        rays[i].org = rtri_vec3_f(o[0], o[1], o[2]);
        rays[i].dir = rtri_vec3_f(d[0], d[1], d[2]);
        rays[i].tmin = 0;
        rays[i].tmax = INFINITY;
        raysd[i].org = rtri_vec3_d(o[0], o[1], o[2]);
        raysd[i].dir = rtri_vec3_d(d[0], d[1], d[2]);
        raysd[i].tmin = 0;
        raysd[i].tmax = INFINITY;
    }
    printf("batch path %s, %zu triangles x %zu rays, median of %d repetitions, ns per test\n",
           RTRI_BATCH_PATH, n, nr, reps);
    printf("%-18s %9s %9s %7s %8s %13s\n", "query", "query", "masks", "share", "hits", "blocks/ray");
    for (prec = 0; prec < 2; prec++)
        for (m = 0; m < 3; m++) {
            const unsigned kind = m == 0 ? RTRI_BATCH_PLANE : RTRI_BATCH_VERTS;
            rtri_batchf sf;
            rtri_batchd sd;
            size_t hits = 0, blocks = 0;
            double q, k;
            if (prec == 0 ? rtri_batch_build_f(&sf, kind, soup, 3 * n, 0, NULL, 0, n, NULL, 0)
                          : rtri_batch_build_d(&sd, kind, soupd, 3 * n, 0, NULL, 0, n, NULL, 0)) {
                fprintf(stderr, "batch_masks: the build failed\n");
                return 1;
            }
            for (rep = 0; rep < reps; rep++) {
                tq[rep] = prec == 0 ? queries_f(&sf, rays, nr, qf[m], &hits) : queries_d(&sd, raysd, nr, qd[m], &hits);
                tm[rep] = prec == 0 ? masks_f(&sf, rays, nr, m, &blocks) : masks_d(&sd, raysd, nr, m, &blocks);
            }
            q = median(tq, reps) * 1e9 / (double)(n * nr);
            k = median(tm, reps) * 1e9 / (double)(n * nr);
            printf("%-16s_%c %9.3f %9.3f %6.0f%% %8zu %6.2f of %zu\n", names[m], prec ? 'd' : 'f', q, k,
                   100 * k / q, hits, (double)blocks / (double)nr, prec == 0 ? sf.nblocks : sd.nblocks);
            if (prec == 0) rtri_batch_free_f(&sf);
            else rtri_batch_free_d(&sd);
        }
    free(soup);
    free(soupd);
    free(rays);
    free(raysd);
    free(tq);
    free(tm);
    return 0;
}
