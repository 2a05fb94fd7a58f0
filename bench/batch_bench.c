/* batch_bench.c - speed of rtri's batch queries (one ray against n
   triangles) against the scalar routines in a loop and GLM's
   glm::intersectRayTriangle loop, measured side by side in one process.

   Every timed kernel is also checked: each batch answer (index and t) is
   compared with the scalar routine of the same method in a plain closest-hit
   loop on the same rays; the program exits 1 on any difference.

   Memory bound: a pseudo-kernel reads every byte of the set once per ray,
   interleaved with the kernels ("x strm" = kernel time / that time); on a
   shared machine this is fairer than a bandwidth measured at another time.

   Scene: a random soup of n small triangles in [-1,1]^3 (size shrinking as
   n^(-1/3), so a ray meets about the same number at every n); rays start in
   the box with uniform random directions.  Reported: ns per ray-triangle
   test (median of the repetitions, run interleaved), the ratio to GLM's loop
   of the same precision, bytes per triangle of the layout, and for the
   memory-bound sizes the bound bytes/triangle / read bandwidth, the
   bandwidth measured here by streaming a 256 MiB buffer (best of the
   repetitions: the limit is what the memory can give).

   Usage: batch_bench [--quick] [--reps N] [--max N]
     --quick: up to 1000 triangles, few rays, one repetition (the CTest smoke
     run: it checks the answers, its times mean nothing). */
#define _POSIX_C_SOURCE 199309L
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "rtri.h"

#ifndef RTRI_BB_FLAGS
#define RTRI_BB_FLAGS "(unknown flags)"
#endif

long rtri_bb_glm_f(const float *tri, size_t n, const float *o, const float *d, float *t);
long rtri_bb_glm_d(const double *tri, size_t n, const double *o, const double *d, double *t);

static double now(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts); /* CPU time: a shared machine preempts us */
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

static uint64_t rng_s = 0x5EED5EEDull;
static double urand(void)
{
    uint64_t z = (rng_s += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return (double)((z ^ (z >> 31)) >> 11) * (1.0 / 9007199254740992.0);
}

static int cmp_double(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return x < y ? -1 : x > y;
}
static double median(double *v, int n)
{
    qsort(v, (size_t)n, sizeof *v, cmp_double);
    return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

/* read bandwidth of one core: sum of a 256 MiB buffer of 64-bit words */
static volatile uint64_t bb_sink;
static double read_bandwidth(int reps)
{
    size_t n = (256u << 20) / 8, i;
    uint64_t *buf = (uint64_t *)malloc(n * sizeof *buf);
    double best[16];
    int r;
    if (!buf) return 0;
    for (i = 0; i < n; i++) buf[i] = i * 0x9E3779B97F4A7C15ull;
    if (reps > 16) reps = 16;
    for (r = 0; r < reps; r++) {
        /* eight independent sums: the loop is never the limit, the memory is */
        uint64_t s0 = 0, s1 = 0, s2 = 0, s3 = 0, s4 = 0, s5 = 0, s6 = 0, s7 = 0;
        double t0 = now(), t1;
        for (i = 0; i < n; i += 8) {
            s0 += buf[i]; s1 += buf[i + 1]; s2 += buf[i + 2]; s3 += buf[i + 3];
            s4 += buf[i + 4]; s5 += buf[i + 5]; s6 += buf[i + 6]; s7 += buf[i + 7];
        }
        t1 = now();
        bb_sink = s0 + s1 + s2 + s3 + s4 + s5 + s6 + s7;
        best[r] = (double)(n * sizeof *buf) / (t1 - t0);
    }
    free(buf);
    /* the limit is the best the memory gave, not a typical run */
    qsort(best, (size_t)reps, sizeof *best, cmp_double);
    return best[reps - 1];
}

/* the memory bound of one query, measured beside it: read every byte of
   a set once (eight independent sums, so the loop is never the limit) */
static long stream_bytes(const void *p, size_t bytes)
{
    const uint64_t *w = (const uint64_t *)p;
    size_t n = bytes / 64 * 8, i;
    uint64_t s0 = 0, s1 = 0, s2 = 0, s3 = 0, s4 = 0, s5 = 0, s6 = 0, s7 = 0;
    for (i = 0; i < n; i += 8) {
        s0 += w[i]; s1 += w[i + 1]; s2 += w[i + 2]; s3 += w[i + 3];
        s4 += w[i + 4]; s5 += w[i + 5]; s6 += w[i + 6]; s7 += w[i + 7];
    }
    return (long)((s0 + s1 + s2 + s3 + s4 + s5 + s6 + s7) & 1);
}

static volatile unsigned bb_runtime_flags = 0; /* 0, but unknown to the compiler */

enum { K_BATCH, K_SCALAR, K_GLM, K_STREAM };
enum { M_MOLLER, M_PLANE, M_WATERTIGHT };

/* One body, generated for float and double. */
#define BB_DEFINE(T, S)                                                         \
typedef struct {                                                                \
    const char *name;                                                           \
    int kind, method;                                                           \
    long (*fn)(const rtri_batch##S *, const rtri_ray##S *, T *);                \
    unsigned layout;                                                            \
} kernel_##S;                                                                   \
static long kb_moller_##S(const rtri_batch##S *b, const rtri_ray##S *r, T *t)   \
{ rtri_hit##S h; size_t i; if (!rtri_batch_moller_##S(b, r, 0, &h, &i)) return -1; *t = h.t; return (long)i; } \
static long kb_moller_rt_##S(const rtri_batch##S *b, const rtri_ray##S *r, T *t) \
{ rtri_hit##S h; size_t i; if (!rtri_batch_moller_##S(b, r, bb_runtime_flags, &h, &i)) return -1; *t = h.t; return (long)i; } \
static long kb_moller_nouv_##S(const rtri_batch##S *b, const rtri_ray##S *r, T *t) \
{ rtri_hit##S h; size_t i; if (!rtri_batch_moller_##S(b, r, RTRI_NO_UV, &h, &i)) return -1; *t = h.t; return (long)i; } \
static long kb_plane_##S(const rtri_batch##S *b, const rtri_ray##S *r, T *t)    \
{ rtri_hit##S h; size_t i; if (!rtri_batch_plane_##S(b, r, 0, &h, &i)) return -1; *t = h.t; return (long)i; } \
static long kb_wt_##S(const rtri_batch##S *b, const rtri_ray##S *r, T *t)       \
{ rtri_hit##S h; size_t i; if (!rtri_batch_watertight_##S(b, r, 0, &h, &i)) return -1; *t = h.t; return (long)i; } \
static long kb_wt_any_##S(const rtri_batch##S *b, const rtri_ray##S *r, T *t)   \
{ rtri_hit##S h; size_t i; if (!rtri_batch_watertight_##S(b, r, RTRI_ANY_HIT, &h, &i)) return -1; *t = h.t; return (long)i; } \
static long kb_moller_any_##S(const rtri_batch##S *b, const rtri_ray##S *r, T *t) \
{ rtri_hit##S h; size_t i; if (!rtri_batch_moller_##S(b, r, RTRI_ANY_HIT, &h, &i)) return -1; *t = h.t; return (long)i; } \
static long kb_wt_rt_##S(const rtri_batch##S *b, const rtri_ray##S *r, T *t)    \
{ rtri_hit##S h; size_t i; if (!rtri_batch_watertight_##S(b, r, bb_runtime_flags, &h, &i)) return -1; *t = h.t; return (long)i; } \
static const kernel_##S kernels_##S[] = {                                       \
    {"batch moller", K_BATCH, M_MOLLER, kb_moller_##S, RTRI_BATCH_VERTS},       \
    {"batch moller runtime flags", K_BATCH, M_MOLLER, kb_moller_rt_##S, RTRI_BATCH_VERTS}, \
    {"batch moller NO_UV", K_BATCH, M_MOLLER, kb_moller_nouv_##S, RTRI_BATCH_VERTS}, \
    {"batch plane", K_BATCH, M_PLANE, kb_plane_##S, RTRI_BATCH_PLANE},          \
    {"batch watertight", K_BATCH, M_WATERTIGHT, kb_wt_##S, RTRI_BATCH_VERTS},   \
    {"batch watertight runtime flags", K_BATCH, M_WATERTIGHT, kb_wt_rt_##S, RTRI_BATCH_VERTS}, \
    {"batch moller ANY_HIT", K_BATCH, M_MOLLER + 3, kb_moller_any_##S, RTRI_BATCH_VERTS}, \
    {"batch watertight ANY_HIT", K_BATCH, M_WATERTIGHT + 3, kb_wt_any_##S, RTRI_BATCH_VERTS}, \
    {"stream: read the VERTS set", K_STREAM, M_MOLLER, 0, RTRI_BATCH_VERTS},     \
    {"stream: read the PLANE set", K_STREAM, M_MOLLER, 0, RTRI_BATCH_PLANE},     \
    {"scalar moller loop", K_SCALAR, M_MOLLER, 0, 0},                           \
    {"scalar watertight loop", K_SCALAR, M_WATERTIGHT, 0, 0},                   \
    {"glm loop", K_GLM, M_MOLLER, 0, 0}};                                       \
enum { NK_##S = sizeof kernels_##S / sizeof kernels_##S[0] };                   \
                                                                                \
/* the scalar routine of a method in the closest-hit loop (also the check) */  \
static long scalar_loop_##S(int method, const T *tri, const rtri_plane##S *pl,  \
                            size_t n, const rtri_ray##S *r0, T *t)              \
{                                                                               \
    rtri_ray##S r = *r0;                                                        \
    int any = method >= 3; /* 3 + method: stop at the first hit */             \
    rtri_hit##S h;                                                              \
    long best = -1;                                                             \
    size_t i;                                                                   \
    if (any) method -= 3;                                                       \
    for (i = 0; i < n; i++) {                                                   \
        const T *p = tri + 9 * i;                                               \
        rtri_vec3##S a = rtri_vec3_##S(p[0], p[1], p[2]);                       \
        rtri_vec3##S b = rtri_vec3_##S(p[3], p[4], p[5]);                       \
        rtri_vec3##S c = rtri_vec3_##S(p[6], p[7], p[8]);                       \
        int got = method == M_MOLLER ? rtri_moller_##S(&r, a, b, c, 0, &h)      \
                : method == M_PLANE ? rtri_plane_##S(&r, pl + i, 0, &h)         \
                : rtri_watertight_##S(&r, a, b, c, 0, &h);                      \
        if (got) { best = (long)i; r.tmax = h.t; if (any) break; }              \
    }                                                                           \
    *t = r.tmax;                                                                \
    return best;                                                                \
}                                                                               \
                                                                                \
static int run_size_##S(size_t n, int reps, double bw, const char *prec, int quick) \
{                                                                               \
    size_t i, k, nrays, nslow, nv;                                              \
    double size = 1.5 / cbrt((double)n), tests_batch = quick ? 2e5 : 2e7;       \
    double tests_slow = quick ? 2e4 : 2e6;                                      \
    T *tri = (T *)malloc(9 * n * sizeof(T));                                    \
    rtri_plane##S *pl = (rtri_plane##S *)malloc(n * sizeof *pl);                \
    rtri_ray##S *rays;                                                          \
    long *ref[6];                                                               \
    T *reft[6];                                                                 \
    rtri_batch##S verts, planes;                                                \
    double times[NK_##S][32];                                                   \
    int bad = 0, rep, m;                                                        \
    if (!tri || !pl) { fprintf(stderr, "out of memory\n"); return 1; }          \
    for (i = 0; i < n; i++) {                                                   \
        double cx = 2 * urand() - 1, cy = 2 * urand() - 1, cz = 2 * urand() - 1; \
        for (k = 0; k < 3; k++) {                                               \
            tri[9 * i + 3 * k] = (T)(cx + size * (urand() - 0.5));              \
            tri[9 * i + 3 * k + 1] = (T)(cy + size * (urand() - 0.5));          \
            tri[9 * i + 3 * k + 2] = (T)(cz + size * (urand() - 0.5));          \
        }                                                                       \
        rtri_plane_prepare_##S(pl + i, rtri_vec3_##S(tri[9 * i], tri[9 * i + 1], tri[9 * i + 2]), \
                               rtri_vec3_##S(tri[9 * i + 3], tri[9 * i + 4], tri[9 * i + 5]), \
                               rtri_vec3_##S(tri[9 * i + 6], tri[9 * i + 7], tri[9 * i + 8])); \
    }                                                                           \
    if (rtri_batch_build_##S(&verts, RTRI_BATCH_VERTS, tri, 3 * n, 0, NULL, 0, n, NULL, 0) || \
        rtri_batch_build_##S(&planes, RTRI_BATCH_PLANE, tri, 3 * n, 0, NULL, 0, n, NULL, 0)) { \
        fprintf(stderr, "batch build failed\n");                                \
        return 1;                                                               \
    }                                                                           \
    nrays = (size_t)(tests_batch / (double)n);                                  \
    if (nrays < 16) nrays = 16;                                                 \
    if (nrays > 200000) nrays = 200000;                                         \
    nslow = (size_t)(tests_slow / (double)n);                                   \
    if (nslow < 2) nslow = 2;                                                   \
    if (nslow > nrays) nslow = nrays;                                           \
    nv = nslow; /* rays checked against the scalar loop */                      \
    rays = (rtri_ray##S *)malloc(nrays * sizeof *rays);                         \
    for (i = 0; i < nrays; i++) {                                               \
        double x, y, z, q;                                                      \
        do { x = 2 * urand() - 1; y = 2 * urand() - 1; z = 2 * urand() - 1;     \
             q = x * x + y * y + z * z; } while (q > 1 || q < 1e-4);            \
        rays[i] = rtri_ray_##S(rtri_vec3_##S((T)(2 * urand() - 1), (T)(2 * urand() - 1), \
                                             (T)(2 * urand() - 1)),             \
                               rtri_vec3_##S((T)x, (T)y, (T)z));                \
    }                                                                           \
    for (m = 0; m < 6; m++) {                                                   \
        ref[m] = (long *)malloc(nv * sizeof(long));                             \
        reft[m] = (T *)malloc(nv * sizeof(T));                                  \
        for (i = 0; i < nv; i++)                                                \
            ref[m][i] = scalar_loop_##S(m, tri, pl, n, rays + i, reft[m] + i);  \
    }                                                                           \
    for (rep = 0; rep < reps; rep++) {                                          \
        for (k = 0; k < NK_##S; k++) {                                          \
            const kernel_##S *K = &kernels_##S[k];                              \
            size_t nr = K->kind == K_BATCH || K->kind == K_STREAM ? nrays : nslow, j; \
            const rtri_batch##S *set = K->layout == RTRI_BATCH_PLANE ? &planes : &verts; \
            long sum = 0;                                                       \
            double t0 = now(), t1;                                              \
            for (j = 0; j < nr; j++) {                                          \
                T t = 0;                                                        \
                long idx;                                                       \
                if (K->kind == K_BATCH) idx = K->fn(set, rays + j, &t);         \
                else if (K->kind == K_STREAM)                                   \
                    idx = stream_bytes(set->blocks, rtri_batch_bytes_##S(set->kind, set->count) - 63); /* less the slack */ \
                else if (K->kind == K_SCALAR)                                   \
                    idx = scalar_loop_##S(K->method, tri, pl, n, rays + j, &t); \
                else                                                            \
                    idx = rtri_bb_glm_##S(tri, n, &rays[j].org.x, &rays[j].dir.x, &t); \
                sum += idx;                                                     \
                if (rep == 0 && K->kind == K_BATCH && j < nv &&                 \
                    (idx != ref[K->method][j] || (idx >= 0 && t != reft[K->method][j]))) { \
                    if (bad++ < 10)                                             \
                        fprintf(stderr, "MISMATCH %s n=%zu ray %zu: %s gives %ld t=%.9g, scalar %ld t=%.9g\n", \
                                prec, n, j, K->name, idx, (double)t, ref[K->method][j], \
                                (double)reft[K->method][j]);                    \
                }                                                               \
            }                                                                   \
            t1 = now();                                                         \
            bb_sink = (uint64_t)sum;                                            \
            times[k][rep] = (t1 - t0) * 1e9 / ((double)nr * (double)n);         \
        }                                                                       \
    }                                                                           \
    {                                                                           \
        double med[NK_##S], glm, strm[3] = {0, 0, 0};                           \
        for (k = 0; k < NK_##S; k++) med[k] = median(times[k], reps);           \
        glm = med[NK_##S - 1];                                                  \
        for (k = 0; k < NK_##S; k++)                                            \
            if (kernels_##S[k].kind == K_STREAM) strm[kernels_##S[k].layout] = med[k]; \
        for (k = 0; k < NK_##S; k++) {                                          \
            const kernel_##S *K = &kernels_##S[k];                              \
            int batchy = K->kind == K_BATCH || K->kind == K_STREAM;             \
            double bpt = batchy ? (double)rtri_batch_bytes_##S(K->layout, n) / (double)n \
                                : 9.0 * sizeof(T);                              \
            printf("%-6s %8zu  %-32s %8.3f %8.1fx %7.1f", prec, n, K->name, med[k], glm / med[k], bpt); \
            if (K->kind == K_BATCH) printf(" %6.2fx", med[k] / strm[K->layout]); \
            else printf("        ");                                            \
            if (bw > 0 && batchy) printf(" %8.3f", bpt / bw * 1e9);             \
            else printf("         ");                                           \
            printf("   rays %zu\n", batchy ? nrays : nslow);                    \
        }                                                                       \
    }                                                                           \
    printf("%-6s %8zu  checked %zu rays x %d batch kernels against the scalar loops: %s\n", \
           prec, n, nv, 8, bad ? "MISMATCH" : "identical index and t");        \
    for (m = 0; m < 6; m++) { free(ref[m]); free(reft[m]); }                    \
    rtri_batch_free_##S(&verts);                                                \
    rtri_batch_free_##S(&planes);                                               \
    free(rays); free(tri); free(pl);                                            \
    return bad != 0;                                                            \
}

BB_DEFINE(float, f)
BB_DEFINE(double, d)

int main(int argc, char **argv)
{
    size_t sizes[] = {100, 1000, 10000, 100000, 1000000}, maxn = 1000000;
    int reps = 5, quick = 0, i, bad = 0;
    double bw;
    char model[256] = "unknown CPU";
    FILE *f = fopen("/proc/cpuinfo", "r");
    if (f) {
        char line[512];
        while (fgets(line, sizeof line, f))
            if (strncmp(line, "model name", 10) == 0) {
                char *c = strchr(line, ':');
                if (c) { snprintf(model, sizeof model, "%s", c + 2); model[strcspn(model, "\n")] = 0; }
                break;
            }
        fclose(f);
    }
    for (i = 1; i < argc; i++) {
        if (!strcmp(argv[i], "--quick")) { quick = 1; reps = 1; maxn = 1000; }
        else if (!strcmp(argv[i], "--reps") && i + 1 < argc) reps = atoi(argv[++i]);
        else if (!strcmp(argv[i], "--max") && i + 1 < argc) maxn = (size_t)atof(argv[++i]);
        else { fprintf(stderr, "usage: %s [--quick] [--reps N] [--max N]\n", argv[0]); return 2; }
    }
    if (reps < 1) reps = 1;
    if (reps > 32) reps = 32;
    printf("rtri batch bench: %s; compiler %s; flags %s; %s path\n", model,
#ifdef __VERSION__
           __VERSION__,
#else
           "?",
#endif
           RTRI_BB_FLAGS,
#ifdef RTRI_NO_SIMD
           "RTRI_NO_SIMD (portable)"
#else
           "default"
#endif
    );
    bw = quick ? 0 : read_bandwidth(reps);
    if (bw > 0) printf("read bandwidth, one core, 256 MiB: %.2f GB/s (best of %d)\n", bw * 1e-9, reps);
    printf("%-6s %8s  %-32s %8s %9s %7s %7s %8s\n", "prec", "n", "kernel", "ns/test", "vs GLM",
           "B/tri", "x strm", "bw_ns");
    printf("  x strm: time over the time to read the same set (measured beside it);\n"
           "  bw_ns: bytes/triangle over the 256 MiB read bandwidth\n");
    for (i = 0; i < 5 && sizes[i] <= maxn; i++) bad |= run_size_f(sizes[i], reps, bw, "float", quick);
    for (i = 0; i < 5 && sizes[i] <= maxn; i++) bad |= run_size_d(sizes[i], reps, bw, "double", quick);
    return bad;
}
