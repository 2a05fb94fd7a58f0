/* rtri's batch queries (one ray against a prepared set of triangles), float
   and double from one macro body, in the same harness as the scalar loops:
   prepare() builds the set from the scene's triangle soup (timed as prepare
   time), run() asks rtri_batch_X once per ray.

   Compiled once per instruction set (bench/CMakeLists.txt), each time with
   RB_ISA naming it and that set's flags: portable (RTRI_NO_SIMD), avx2
   (-mavx2 -mfma), avx512 (-mavx512f -mavx512vl ...: rtri.h's AVX-512 path;
   the note says which path each build took, from RTRI_BATCH_PATH), neon
   (aarch64).  main.c registers a build only when the CPU has its
   instructions (__builtin_cpu_supports), so nothing here runs elsewhere.
   Kernel names: batch_<isa>_<method>_<f|d>. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "rtri.h"
#include "bench.h"

#ifndef RB_ISA
#define RB_ISA portable
#endif
#define RB_STR2(x) #x
#define RB_STR(x) RB_STR2(x)
#define RB_CAT3(a, b, c) a##b##c
#define RB_REG_NAME(isa) RB_CAT3(rb_register_batch_, isa, )
#define RB_NOTE " (" RB_STR(RB_ISA) " build, " RTRI_BATCH_PATH " path)"

#ifndef RTRI_NO_BATCH
#define RB_DEFINE_BATCH(T, S)                                                 \
static void rb_batch_release_##S(void *p)                                     \
{                                                                             \
    if (!p) return;                                                           \
    rtri_batch_free_##S((rtri_batch##S *)p);                                  \
    free(p);                                                                  \
}                                                                             \
static void *rb_batch_build_##S(const rb_scene *s, unsigned kind)             \
{                                                                             \
    rtri_batch##S *set = (rtri_batch##S *)malloc(sizeof *set);                \
    int err;                                                                  \
    if (!set) return NULL;                                                    \
    err = rtri_batch_build_##S(set, kind, s->t##S, 3 * s->ntris, 0, NULL, 0,  \
                               s->ntris, NULL, 0);                            \
    if (err != RTRI_BATCH_OK) {                                               \
        fprintf(stderr, "rtri_bench: %s\n", rtri_batch_error(err));           \
        free(set);                                                            \
        return NULL;                                                          \
    }                                                                         \
    return set;                                                               \
}                                                                             \
static void *rb_batch_prep_verts_##S(const rb_scene *s)                       \
{                                                                             \
    return rb_batch_build_##S(s, RTRI_BATCH_VERTS);                           \
}                                                                             \
static void *rb_batch_prep_plane_##S(const rb_scene *s)                       \
{                                                                             \
    return rb_batch_build_##S(s, RTRI_BATCH_PLANE);                           \
}

/* the per-ray loop; QUERY is rtri_batch_moller_f etc. */
#define RB_DEFINE_BATCH_RUN(T, S, NAME)                                       \
static void rb_batch_##NAME##_##S(const rb_scene *s, const void *prep,        \
                                  size_t r0, size_t r1, rb_hit *out)          \
{                                                                             \
    const rtri_batch##S *set = (const rtri_batch##S *)prep;                   \
    size_t r;                                                                 \
    for (r = r0; r < r1; r++) {                                               \
        const T *q = s->r##S + 6 * r;                                         \
        rtri_ray##S ray = rtri_ray_##S(rtri_vec3_##S(q[0], q[1], q[2]),       \
                                       rtri_vec3_##S(q[3], q[4], q[5]));      \
        rtri_hit##S h;                                                        \
        size_t idx;                                                           \
        if (s->tint) {                                                        \
            ray.tmin = (T)s->tint[2 * r];                                     \
            ray.tmax = (T)s->tint[2 * r + 1];                                 \
        }                                                                     \
        if (rtri_batch_##NAME##_##S(set, &ray, 0, &h, &idx)) {                \
            out[r].prim = (uint32_t)idx;                                      \
            out[r].t = (double)h.t;                                           \
        } else {                                                              \
            out[r].prim = RB_MISS;                                            \
            out[r].t = HUGE_VAL;                                              \
        }                                                                     \
    }                                                                         \
}

#define RB_REGISTER_BATCH(T, S)                                               \
static void rb_register_batch_##S(void)                                       \
{                                                                             \
    rb_kernel k;                                                              \
    memset(&k, 0, sizeof k);                                                  \
    k.group = "batch";                                                        \
    k.precision = (int)sizeof(T) * 8;                                         \
    k.release = rb_batch_release_##S;                                         \
    k.prepare = rb_batch_prep_verts_##S;                                      \
    k.name = "batch_" RB_STR(RB_ISA) "_moller_" #S;                           \
    k.run = rb_batch_moller_##S;                                              \
    k.note = "rtri_batch_moller" RB_NOTE;                                     \
    rb_register(&k);                                                          \
    k.name = "batch_" RB_STR(RB_ISA) "_watertight_" #S;                       \
    k.run = rb_batch_watertight_##S;                                          \
    k.note = "rtri_batch_watertight" RB_NOTE;                                 \
    rb_register(&k);                                                          \
    k.prepare = rb_batch_prep_plane_##S;                                      \
    k.name = "batch_" RB_STR(RB_ISA) "_plane_" #S;                            \
    k.run = rb_batch_plane_##S;                                               \
    k.note = "rtri_batch_plane" RB_NOTE;                                      \
    rb_register(&k);                                                          \
}

RB_DEFINE_BATCH(float, f)
RB_DEFINE_BATCH_RUN(float, f, moller)
RB_DEFINE_BATCH_RUN(float, f, plane)
RB_DEFINE_BATCH_RUN(float, f, watertight)
RB_REGISTER_BATCH(float, f)
RB_DEFINE_BATCH(double, d)
RB_DEFINE_BATCH_RUN(double, d, moller)
RB_DEFINE_BATCH_RUN(double, d, plane)
RB_DEFINE_BATCH_RUN(double, d, watertight)
RB_REGISTER_BATCH(double, d)
#endif

void RB_REG_NAME(RB_ISA)(void);
void RB_REG_NAME(RB_ISA)(void)
{
#ifndef RTRI_NO_BATCH
    rb_register_batch_f();
    rb_register_batch_d();
#endif
}
