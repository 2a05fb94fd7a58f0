/* rtri's scalar routines in the closest-hit loop, float and double from one
   macro body.  Each loop is what a user writes with the public API:
       if (rtri_X(&ray, ..., &hit)) ray.tmax = hit.t;                       */
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include "rtri.h"
#include "bench.h"

#define RB_V(S, p, k) rtri_vec3_##S((p)[k], (p)[(k) + 1], (p)[(k) + 2])

/* the loop shared by all routines: TEST is the call for triangle i */
#define RB_CLOSEST_LOOP(T, S, TEST)                                           \
    size_t r, i, n = s->ntris;                                                \
    const T *tv = s->t##S, *rv = s->r##S;                                     \
    (void)tv;                                                                 \
    for (r = r0; r < r1; r++) {                                               \
        const T *q = rv + 6 * r;                                              \
        rtri_ray##S ray = rtri_ray_##S(rtri_vec3_##S(q[0], q[1], q[2]),       \
                                       rtri_vec3_##S(q[3], q[4], q[5]));      \
        rtri_hit##S h;                                                        \
        uint32_t best = RB_MISS;                                              \
        if (s->tint) {                                                        \
            ray.tmin = (T)s->tint[2 * r];                                     \
            ray.tmax = (T)s->tint[2 * r + 1];                                 \
        }                                                                     \
        for (i = 0; i < n; i++) {                                             \
            if (TEST) {                                                       \
                ray.tmax = h.t;                                               \
                best = (uint32_t)i;                                           \
            }                                                                 \
        }                                                                     \
        out[r].prim = best;                                                   \
        out[r].t = best == RB_MISS ? HUGE_VAL : (double)ray.tmax;             \
    }

#define RB_DEFINE_RTRI_KERNELS(T, S)                                          \
static void rb_moller_##S(const rb_scene *s, const void *prep, size_t r0,     \
                          size_t r1, rb_hit *out)                             \
{                                                                             \
    (void)prep;                                                               \
    {                                                                         \
        RB_CLOSEST_LOOP(T, S, rtri_moller_##S(&ray, RB_V(S, tv + 9 * i, 0),      \
                                              RB_V(S, tv + 9 * i, 3),            \
                                              RB_V(S, tv + 9 * i, 6), 0, &h))    \
    }                                                                         \
}                                                                             \
static void rb_watertight_##S(const rb_scene *s, const void *prep, size_t r0, \
                              size_t r1, rb_hit *out)                         \
{                                                                             \
    (void)prep;                                                               \
    {                                                                         \
        RB_CLOSEST_LOOP(T, S, rtri_watertight_##S(&ray, RB_V(S, tv + 9 * i, 0),  \
                                                  RB_V(S, tv + 9 * i, 3),        \
                                                  RB_V(S, tv + 9 * i, 6), 0, &h)) \
    }                                                                         \
}                                                                             \
static void *rb_plane_prepare_##S(const rb_scene *s)                          \
{                                                                             \
    rtri_plane##S *pl = (rtri_plane##S *)malloc((s->ntris ? s->ntris : 1) *   \
                                                sizeof *pl);                  \
    const T *tv = s->t##S;                                                    \
    size_t i;                                                                 \
    if (!pl) return NULL;                                                     \
    for (i = 0; i < s->ntris; i++) /* a degenerate one is stored as "never hits" */ \
        (void)rtri_plane_prepare_##S(&pl[i], RB_V(S, tv + 9 * i, 0),             \
                                     RB_V(S, tv + 9 * i, 3), RB_V(S, tv + 9 * i, 6)); \
    return pl;                                                                \
}                                                                             \
static void rb_plane_##S(const rb_scene *s, const void *prep, size_t r0,      \
                         size_t r1, rb_hit *out)                              \
{                                                                             \
    const rtri_plane##S *pl = (const rtri_plane##S *)prep;                    \
    RB_CLOSEST_LOOP(T, S, rtri_plane_##S(&ray, &pl[i], 0, &h))                \
}                                                                             \
static void rb_register_rtri_##S(void)                                        \
{                                                                             \
    rb_kernel k;                                                              \
    memset(&k, 0, sizeof k);                                                  \
    k.group = "rtri";                                                         \
    k.precision = (int)sizeof(T) * 8;                                         \
    k.name = "rtri_moller_" #S; k.run = rb_moller_##S;                        \
    k.note = "Moller-Trumbore, no precomputation";                            \
    rb_register(&k);                                                          \
    k.name = "rtri_plane_" #S; k.run = rb_plane_##S;                          \
    k.prepare = rb_plane_prepare_##S; k.release = free;                       \
    k.note = "plane + in-plane frame, rtri_plane_prepare once per triangle";  \
    rb_register(&k);                                                          \
    k.name = "rtri_watertight_" #S; k.run = rb_watertight_##S;                \
    k.prepare = NULL; k.release = NULL;                                       \
    k.note = "watertight (Woop, Benthin & Wald 2013)";                        \
    rb_register(&k);                                                          \
}

RB_DEFINE_RTRI_KERNELS(float, f)
RB_DEFINE_RTRI_KERNELS(double, d)

void rb_register_rtri(void)
{
    rb_register_rtri_f();
    rb_register_rtri_d();
}
