/* test_boxes.c - the BVH's box test (rtri__bvh_boxes) is conservative for the
   exact ray, checked in exact rational arithmetic (GMP): whenever the exact
   ray org + t dir, t in [tmin, tfar], meets a stored box, the box test
   enters it.  The rays are aimed at the boxes' corners, edges and faces
   (so the exact entry and exit are equal or nearly so), from the coordinate
   origin (where the ray's part of the widening is zero and only the
   parameter margins keep such rays in), with zero and -0 components running
   in a box's face plane, flat boxes, scales from 2^-40 to 2^40 (float) or
   2^-300 to 2^300 (double), t near the subnormal range (a quarter of the
   rays), tmin 0, positive or negative and tfar at the aimed point.  Each build takes the box test's forms its flags select:
   RAISED (the portable loop, and rays with tmin < 0), SCALED (AVX2 without
   FMA, and rays with a zero component), FUSED (FMA).  Empty slots ([+inf,
   -inf]) must never be entered.  The trees' boxes carry the build's
   widening; here the stored box is the test's box as it is, which is the
   harder case (no node widening around the aimed point). */
#include <float.h>
#include <gmp.h>
#include <math.h>
#include <stdio.h>
#include <string.h>
#include "rtri.h"
#include "rtri_test.h"

#if defined(RTRI_TEST_PRECISION_d)
typedef double real;
#define P(name) name##_d
#define T(name) name##d
#define SCALE_EXP 300
#define TINY_T_EXP 1070 /* the t scale of the underflow family: near the subnormal 2^-1074 */
#define MAX_EXP DBL_MAX_EXP
#else
typedef float real;
#define P(name) name##_f
#define T(name) name##f
#define SCALE_EXP 40
#define TINY_T_EXP 145 /* near the subnormal 2^-149 */
#define MAX_EXP FLT_MAX_EXP
#endif

/* t in [lo, hi] of the exact ray on one axis, or all t / no t */
typedef struct {
    int all, none;
    mpq_t lo, hi;
} slab;

/* does org + t dir meet [blo, bhi] (per axis) for some t in [tmin, tfar]?
   tmin may be -inf, tfar +inf */
static int exact_meets(const real blo[3], const real bhi[3], const real o[3], const real d[3], real tmin,
                       real tfar)
{
    mpq_t enter, leave, a, b, q;
    int a_i, has_enter = 0, has_leave = 0, meets = 1;
    mpq_inits(enter, leave, a, b, q, NULL);
    if (tmin > -HUGE_VAL) { mpq_set_d(enter, (double)tmin); has_enter = 1; }
    if (tfar < HUGE_VAL) { mpq_set_d(leave, (double)tfar); has_leave = 1; }
    for (a_i = 0; a_i < 3 && meets; a_i++) {
        if (d[a_i] == 0) {
            /* the coordinate stays org's */
            if (!(blo[a_i] <= o[a_i] && o[a_i] <= bhi[a_i])) meets = 0;
            continue;
        }
        /* (blo - o) / d and (bhi - o) / d, exactly */
        mpq_set_d(a, (double)blo[a_i]);
        mpq_set_d(q, (double)o[a_i]);
        mpq_sub(a, a, q);
        mpq_set_d(b, (double)bhi[a_i]);
        mpq_sub(b, b, q);
        mpq_set_d(q, (double)d[a_i]);
        mpq_div(a, a, q);
        mpq_div(b, b, q);
        if (d[a_i] < 0) mpq_swap(a, b);
        if (!has_enter || mpq_cmp(a, enter) > 0) { mpq_set(enter, a); has_enter = 1; }
        if (!has_leave || mpq_cmp(b, leave) < 0) { mpq_set(leave, b); has_leave = 1; }
    }
    if (meets && has_enter && has_leave && mpq_cmp(enter, leave) > 0) meets = 0;
    mpq_clears(enter, leave, a, b, q, NULL);
    return meets;
}

static real pow2(int e) { return (real)ldexp(1.0, e); }

int main(void)
{
    rtri_test_rng rng = {20261224u};
    long trials = 200000, met = 0, tight = 0, missed = 0, empty_entered = 0, forms[3] = {0, 0, 0}, tiny_t = 0;
    long i;
    T(rtri__bvh_node) node;
    for (i = 0; i < trials; i++) {
        real c[3], h[3], lo[3], hi[3], target[3], o[3], d[3], tmin, tfar, t_aim, tnear[8];
        T(rtri_ray) ray;
        T(rtri__bvh_ray) br;
        int a, k, scale = (int)(rtri_test_next(&rng) % (2 * SCALE_EXP + 1)) - SCALE_EXP;
        unsigned kind = (unsigned)(rtri_test_next(&rng) % 3u), mask, m2;
        /* a box at scale 2^scale, some axes flat */
        for (a = 0; a < 3; a++) {
            c[a] = (real)((2 * rtri_test_uniform(&rng) - 1) * (double)pow2(scale));
            h[a] = rtri_test_next(&rng) % 5u == 0 ? 0
                                                   : (real)(rtri_test_uniform(&rng) *
                                                            (double)pow2(scale - (int)(rtri_test_next(&rng) % 20u)));
            lo[a] = c[a] - h[a];
            hi[a] = c[a] + h[a];
        }
        /* aimed at a corner (kind 0), an edge (1) or a face (2) point */
        for (a = 0; a < 3; a++) {
            int on_bound = (int)a >= (int)kind; /* kind axes free, the rest on a bound */
            if (on_bound)
                target[a] = rtri_test_next(&rng) & 1u ? lo[a] : hi[a];
            else
                target[a] = (real)((double)lo[a] + rtri_test_uniform(&rng) * ((double)hi[a] - (double)lo[a]));
        }
        /* from the coordinate origin, or from a point farther out */
        for (a = 0; a < 3; a++) {
            if (rtri_test_next(&rng) & 1u)
                o[a] = 0;
            else
                o[a] = (real)((double)target[a] +
                              (2 * rtri_test_uniform(&rng) - 1) * (double)pow2(scale + 2 - (int)(rtri_test_next(&rng) % 8u)));
            d[a] = (real)((double)target[a] - (double)o[a]);
        }
        /* a zero component, the ray then running in the target's bound plane */
        if (rtri_test_next(&rng) % 4u == 0) {
            a = (int)(rtri_test_next(&rng) % 3u);
            o[a] = target[a];
            d[a] = rtri_test_next(&rng) & 1u ? (real)0 : -(real)0;
        }
        if (d[0] == 0 && d[1] == 0 && d[2] == 0) continue;
        /* t scale: dir times a power of two (exact), the aimed point at
           t_aim = 2^-k.  A quarter of the rays have t near the subnormal
           range (the underflow family: slab parameters and the ray's
           products that underflow, which the box test's absolute margins
           are for), dir kept finite, and the origin moved back along the
           ray to t_aim = 2^-k f, f in [1, 2) (rounded: the ray passes
           within rounding of the aimed point), so that the parameters are
           not on the subnormal grid */
        t_aim = 0;
        if (rtri_test_next(&rng) % 4u == 0) {
            int e, emax = -100000;
            for (a = 0; a < 3; a++)
                if (d[a] != 0) {
                    (void)frexp((double)d[a], &e);
                    emax = e > emax ? e : emax;
                }
            k = TINY_T_EXP - (int)(rtri_test_next(&rng) % 40u);
            if (k > MAX_EXP - 1 - emax) k = MAX_EXP - 1 - emax; /* dir stays finite */
        } else {
            k = (int)(rtri_test_next(&rng) % 21u) - 10;
        }
        if (k > 20) {
            double f = 1 + rtri_test_uniform(&rng);
            for (a = 0; a < 3; a++)
                o[a] = (real)((double)target[a] - f * ((double)target[a] - (double)o[a]));
            t_aim = (real)ldexp(f, -k);
        }
        for (a = 0; a < 3; a++) d[a] = (real)ldexp((double)d[a], k);
        if (t_aim == 0) t_aim = pow2(-k);
        switch (rtri_test_next(&rng) % 4u) {
        case 0: tmin = 0; break;
        case 1: tmin = -t_aim; break; /* -1 in units of the aimed point's t */
        case 2: tmin = t_aim * (real)0.5; break;
        default: tmin = -(real)HUGE_VAL; break;
        }
        tfar = rtri_test_next(&rng) & 1u ? (real)HUGE_VAL : t_aim; /* at the aimed point */
        if (!(tmin <= tfar)) continue;
        ray.org = P(rtri_vec3)(o[0], o[1], o[2]);
        ray.dir = P(rtri_vec3)(d[0], d[1], d[2]);
        ray.tmin = tmin;
        ray.tmax = tfar;
        if (!P(rtri__bvh_ray_setup)(&br, 0, &ray)) continue;
        if (k > 20) tiny_t++;
        forms[br.form]++;
        memset(&node, 0, sizeof node);
        for (k = 0; k < 8; k++)
            for (a = 0; a < 3; a++) {
                node.bounds[2 * a][k] = k == 0 ? lo[a] : (real)HUGE_VAL;
                node.bounds[2 * a + 1][k] = k == 0 ? hi[a] : -(real)HUGE_VAL;
            }
        node.used = 1u;
        mask = P(rtri__bvh_boxes)(&node, &br, tfar, tnear);
        node.used = 0xFFu;
        m2 = P(rtri__bvh_boxes)(&node, &br, tfar, tnear);
        if (m2 & ~1u) empty_entered++;
        if (exact_meets(lo, hi, o, d, tmin, tfar)) {
            met++;
            /* near-tangent: the box shrunk by one unit of its extent is missed */
            {
                real slo[3], shi[3];
                for (a = 0; a < 3; a++) {
                    real e = (real)((double)(hi[a] - lo[a]) * 1e-3);
                    slo[a] = lo[a] + e;
                    shi[a] = hi[a] - e;
                }
                if (!exact_meets(slo, shi, o, d, tmin, tfar)) tight++;
            }
            if (!(mask & 1u)) {
                missed++;
                if (missed <= 10)
                    printf("missed: box [%a %a %a]-[%a %a %a] org %a %a %a dir %a %a %a tmin %a tfar %a form %d\n",
                           (double)lo[0], (double)lo[1], (double)lo[2], (double)hi[0], (double)hi[1],
                           (double)hi[2], (double)o[0], (double)o[1], (double)o[2], (double)d[0], (double)d[1],
                           (double)d[2], (double)tmin, (double)tfar, br.form);
            }
        }
    }
    printf("%ld rays meet their box exactly, %ld of them only within 1e-3 of its extent; forms raised %ld, "
           "scaled %ld, fused %ld; %ld rays with t near the subnormal range\n",
           met, tight, forms[0], forms[1], forms[2], tiny_t);
    CHECK(missed == 0, "%ld of %ld rays that meet a box exactly were not let in", missed, met);
    CHECK(empty_entered == 0, "an empty slot was entered by %ld rays", empty_entered);
    /* every form this build has was taken */
    CHECK(forms[0] > 0, "no ray took the raised form");
#if (defined(__AVX2__) || defined(__AVX512F__)) && !defined(RTRI_NO_SIMD)
    CHECK(forms[1] > 0, "no ray took the scaled form");
#endif
#if defined(__FMA__) && !defined(RTRI_NO_SIMD)
    CHECK(forms[2] > 0, "no ray took the fused form");
#endif
    /* the family must reach the cases it is for */
    CHECK(tight > met / 20, "only %ld of %ld meeting rays are near-tangent", tight, met);
    CHECK(tiny_t > trials / 8, "only %ld rays in the underflow family", tiny_t);
    return rtri_test_summary("test_boxes");
}
