/* rtri's BVH (rtri_bvh_*) and its brute-force twin (rtri_batch_watertight_*)
   for the BVH section of rtri_bench (bench/section_bvh.c), float and double.

   Compiled once per instruction set, like kernels_batch.c (bench/CMakeLists.txt
   passes RB_ISA and that set's flags; -ffp-contract=off), so one run shows the
   portable path beside the SIMD ones; main.c uses a build only where the CPU
   has its instructions.  Exports rb_bvh_ops_<isa>(). */
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include "rtri.h"
#include "bench.h"

#ifndef RB_ISA
#define RB_ISA portable
#endif
#define RB_STR2(x) #x
#define RB_STR(x) RB_STR2(x)
#define RB_CAT2(a, b) a##b
#define RB_OPS_NAME(isa) RB_CAT2(rb_bvh_ops_, isa)

/* the ray r of a set as rtri's ray (T float or double) */
#define RB_BVH_RAY(S, T, set, k, ray)                                          \
    do {                                                                       \
        const T *q_ = (set)->r##S + 6 * (k);                                   \
        ray = rtri_ray_##S(rtri_vec3_##S(q_[0], q_[1], q_[2]),                 \
                           rtri_vec3_##S(q_[3], q_[4], q_[5]));                \
        ray.tmin = (T)(set)->tmin[k];                                          \
        ray.tmax = (T)(set)->tmax[k];                                          \
    } while (0)

#define RB_BVH_DEFINE(T, S)                                                     \
static void *rb_bvh_build_##S(const T *verts, size_t nverts, const unsigned *idx, \
                              size_t ntris, size_t *bytes, size_t *kept, int *err) \
{                                                                               \
    rtri_bvh##S *b = (rtri_bvh##S *)malloc(sizeof *b);                          \
    if (!b) { *err = RTRI_BVH_ENOMEM; return NULL; }                            \
    *err = rtri_bvh_build_##S(b, verts, nverts, 0, idx, 0, ntris, 0);           \
    if (*err != RTRI_BVH_OK) { free(b); return NULL; }                          \
    *bytes = b->bytes;                                                          \
    *kept = b->ntris;                                                           \
    return b;                                                                   \
}                                                                               \
static void rb_bvh_free_##S(void *p)                                            \
{                                                                               \
    if (!p) return;                                                             \
    rtri_bvh_free_##S((rtri_bvh##S *)p);                                        \
    free(p);                                                                    \
}                                                                               \
static void rb_bvh_trace_##S(const void *p, const rb_rayset *set, size_t r0,    \
                             size_t r1, unsigned flags, rb_bvh_hit *out)        \
{                                                                               \
    const rtri_bvh##S *b = (const rtri_bvh##S *)p;                              \
    size_t r;                                                                   \
    for (r = r0; r < r1; r++) {                                                 \
        rtri_ray##S ray;                                                        \
        rtri_hit##S h;                                                          \
        size_t i;                                                               \
        RB_BVH_RAY(S, T, set, r, ray);                                          \
        memset(&h, 0, sizeof h);                                                \
        if (rtri_bvh_intersect_##S(b, &ray, flags, &h, &i)) {                   \
            out[r].prim = (uint32_t)i;                                          \
            out[r].t = (double)h.t;                                             \
            out[r].u = (double)h.u;                                             \
            out[r].v = (double)h.v;                                             \
        } else {                                                                \
            out[r].prim = RB_MISS;                                              \
            out[r].t = HUGE_VAL;                                                \
            out[r].u = out[r].v = 0;                                            \
        }                                                                       \
    }                                                                           \
}                                                                               \
/* the brute-force answer on rays idx[0..n): every triangle of the mesh */     \
static int rb_brute_##S(const T *verts, size_t nverts, const unsigned *tri,     \
                        size_t ntris, const rb_rayset *set, const size_t *which, \
                        size_t n, unsigned flags, rb_bvh_hit *out)              \
{                                                                               \
    rtri_batch##S b;                                                            \
    size_t j;                                                                   \
    if (rtri_batch_build_##S(&b, RTRI_BATCH_VERTS, verts, nverts, 0, tri, 0,    \
                             ntris, NULL, 0) != RTRI_BATCH_OK)                  \
        return 0;                                                               \
    for (j = 0; j < n; j++) {                                                   \
        rtri_ray##S ray;                                                        \
        rtri_hit##S h;                                                          \
        size_t i;                                                               \
        RB_BVH_RAY(S, T, set, which[j], ray);                                   \
        memset(&h, 0, sizeof h);                                                \
        if (rtri_batch_watertight_##S(&b, &ray, flags, &h, &i)) {               \
            out[j].prim = (uint32_t)i;                                          \
            out[j].t = (double)h.t;                                             \
            out[j].u = (double)h.u;                                             \
            out[j].v = (double)h.v;                                             \
        } else {                                                                \
            out[j].prim = RB_MISS;                                              \
            out[j].t = HUGE_VAL;                                                \
            out[j].u = out[j].v = 0;                                            \
        }                                                                       \
    }                                                                           \
    rtri_batch_free_##S(&b);                                                    \
    return 1;                                                                   \
}

RB_BVH_DEFINE(float, f)
RB_BVH_DEFINE(double, d)

static const rb_bvh_ops rb_ops = {
    RB_STR(RB_ISA), RTRI_BATCH_PATH,
    rb_bvh_build_f, rb_bvh_free_f, rb_bvh_trace_f, rb_brute_f,
    rb_bvh_build_d, rb_bvh_free_d, rb_bvh_trace_d, rb_brute_d};

const rb_bvh_ops *RB_OPS_NAME(RB_ISA)(void);
const rb_bvh_ops *RB_OPS_NAME(RB_ISA)(void) { return &rb_ops; }
