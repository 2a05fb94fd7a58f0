/* Peers written in C: cglm's glm_ray_triangle (float; when cglm is found)
   and a textbook Moller-Trumbore (float and double from one macro body),
   each in the same closest-hit loop as rtri's kernels.  A peer that knows
   no interval is given one the way a user would: accept its t only when
   tmin < t < tmax, then shrink tmax. */
#include <math.h>
#include <string.h>
#include "bench.h"
#ifdef RB_HAVE_CGLM
#include <cglm/cglm.h>
#endif

/* Moller & Trumbore (1997), as printed in the paper and most textbooks:
   reciprocal of the determinant first, barycentrics compared with 0 and 1.
   Only an exactly zero determinant is rejected (the paper's EPSILON is what
   cglm does; see rb_cglm below). */
#define RB_DEFINE_TEXTBOOK(T, S)                                              \
static int rb_tb_test_##S(const T *o, const T *d, const T *v, T *t)           \
{                                                                             \
    T e1[3], e2[3], p[3], s[3], q[3], det, inv, u, w;                         \
    int k;                                                                    \
    for (k = 0; k < 3; k++) {                                                 \
        e1[k] = v[3 + k] - v[k];                                              \
        e2[k] = v[6 + k] - v[k];                                              \
        s[k] = o[k] - v[k];                                                   \
    }                                                                         \
    p[0] = d[1] * e2[2] - d[2] * e2[1];                                       \
    p[1] = d[2] * e2[0] - d[0] * e2[2];                                       \
    p[2] = d[0] * e2[1] - d[1] * e2[0];                                       \
    det = e1[0] * p[0] + e1[1] * p[1] + e1[2] * p[2];                         \
    if (det == 0) return 0;                                                   \
    inv = (T)1 / det;                                                         \
    u = (s[0] * p[0] + s[1] * p[1] + s[2] * p[2]) * inv;                      \
    if (u < 0 || u > 1) return 0;                                             \
    q[0] = s[1] * e1[2] - s[2] * e1[1];                                       \
    q[1] = s[2] * e1[0] - s[0] * e1[2];                                       \
    q[2] = s[0] * e1[1] - s[1] * e1[0];                                       \
    w = (d[0] * q[0] + d[1] * q[1] + d[2] * q[2]) * inv;                      \
    if (w < 0 || u + w > 1) return 0;                                         \
    *t = (e2[0] * q[0] + e2[1] * q[1] + e2[2] * q[2]) * inv;                  \
    return 1;                                                                 \
}                                                                             \
static void rb_textbook_##S(const rb_scene *sc, const void *prep, size_t r0,  \
                            size_t r1, rb_hit *out)                           \
{                                                                             \
    size_t r, i, n = sc->ntris;                                               \
    const T *tv = sc->t##S, *rv = sc->r##S;                                   \
    (void)prep;                                                               \
    for (r = r0; r < r1; r++) {                                               \
        T tmin = 0, tmax = (T)HUGE_VAL, t;                                    \
        uint32_t best = RB_MISS;                                              \
        if (sc->tint) {                                                       \
            tmin = (T)sc->tint[2 * r];                                        \
            tmax = (T)sc->tint[2 * r + 1];                                    \
        }                                                                     \
        for (i = 0; i < n; i++) {                                             \
            if (rb_tb_test_##S(rv + 6 * r, rv + 6 * r + 3, tv + 9 * i, &t) && \
                t > tmin && t < tmax) {                                       \
                tmax = t;                                                     \
                best = (uint32_t)i;                                           \
            }                                                                 \
        }                                                                     \
        out[r].prim = best;                                                   \
        out[r].t = best == RB_MISS ? HUGE_VAL : (double)tmax;                 \
    }                                                                         \
}

RB_DEFINE_TEXTBOOK(float, f)
RB_DEFINE_TEXTBOOK(double, d)

#ifdef RB_HAVE_CGLM
/* glm_ray_triangle rejects |det| < 1e-6 (absolute) and t <= 1e-6; it takes
   non-const float[3]: we pass pointers into the scene, which it only reads. */
static void rb_cglm(const rb_scene *sc, const void *prep, size_t r0, size_t r1, rb_hit *out)
{
    size_t r, i, n = sc->ntris;
    float *tv = (float *)sc->tf, *rv = (float *)sc->rf;
    (void)prep;
    for (r = r0; r < r1; r++) {
        float tmin = 0, tmax = (float)HUGE_VAL, t;
        uint32_t best = RB_MISS;
        if (sc->tint) {
            tmin = (float)sc->tint[2 * r];
            tmax = (float)sc->tint[2 * r + 1];
        }
        for (i = 0; i < n; i++) {
            if (glm_ray_triangle(rv + 6 * r, rv + 6 * r + 3, tv + 9 * i, tv + 9 * i + 3, tv + 9 * i + 6, &t) &&
                t > tmin && t < tmax) {
                tmax = t;
                best = (uint32_t)i;
            }
        }
        out[r].prim = best;
        out[r].t = best == RB_MISS ? HUGE_VAL : (double)tmax;
    }
}
#endif

void rb_register_peers(void)
{
    rb_kernel k;
    memset(&k, 0, sizeof k);
    k.group = "peer";
    k.name = "textbook_mt_f"; k.precision = 32; k.run = rb_textbook_f;
    k.note = "textbook Moller-Trumbore written in the bench (1/det first, no epsilon)";
    rb_register(&k);
    k.name = "textbook_mt_d"; k.precision = 64; k.run = rb_textbook_d;
    rb_register(&k);
#ifdef RB_HAVE_CGLM
    k.name = "cglm_f"; k.precision = 32; k.run = rb_cglm;
    k.note = "cglm 0.8 glm_ray_triangle (absolute epsilon 1e-6 on det and t)";
    rb_register(&k);
#endif
}
