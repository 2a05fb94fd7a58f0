/* exact_case.h - the types of exact.h without GMP: a ray-triangle case, its
   exact answer, and the robustness rule.  See exact.h for the meaning of
   every field.  C99, libm only. */
#ifndef RTRI_ACC_EXACT_CASE_H
#define RTRI_ACC_EXACT_CASE_H

#include <math.h>

enum {
    RTRI_EX_INVALID = 0,
    RTRI_EX_DEGENERATE,
    RTRI_EX_PARALLEL,
    RTRI_EX_INSIDE,
    RTRI_EX_EDGE,
    RTRI_EX_OUTSIDE
};

/* A case is "within rounding" when a margin (margin_edge: sideways distance
   of the ray from the nearest edge line seen along the ray; margin_t:
   distance of an interval end from the plane; both in units of S) is below
   RTRI_EXACT_K unit roundoffs.  2^7 = 128 covers the first-order rounding of
   the inputs of every rtri routine (each coordinate is rounded a handful of
   times on magnitudes up to 3 S before one 2x2 or 3x3 determinant) with a
   safety factor of a few: perturbing the inputs by less than that cannot
   change a robust verdict, so a backward-stable routine gets it right. */
#define RTRI_EXACT_K 128.0

typedef struct rtri_exact_case {
    double org[3], dir[3], v0[3], v1[3], v2[3];
    double tmin, tmax;
} rtri_exact_case;

typedef struct rtri_exact {
    int verdict, hit, repeated, vertex;
    double t, t_lo, u, v, w;
    double margin_bary, margin_edge, margin_t, cond_t;
} rtri_exact;

static inline const char *rtri_exact_verdict_name(int v)
{
    static const char *n[] = {"invalid", "degenerate", "parallel", "inside", "edge", "outside"};
    return v >= 0 && v <= RTRI_EX_OUTSIDE ? n[v] : "?";
}

/* 1 if the exact verdict is stable under perturbations of RTRI_EXACT_K unit
   roundoffs (of the precision the case was made for) of the problem size */
static inline int rtri_exact_robust(const rtri_exact *e, double unit_roundoff)
{
    double thr = RTRI_EXACT_K * unit_roundoff;
    switch (e->verdict) {
    case RTRI_EX_INVALID: return 1;
    case RTRI_EX_DEGENERATE: return e->repeated; /* collinear: rounding can give it area */
    case RTRI_EX_PARALLEL: return 0;             /* any tilt of one rounding makes it hit far away */
    case RTRI_EX_EDGE: return 0;
    case RTRI_EX_OUTSIDE: return e->margin_edge < -thr;
    default: /* inside: then t decides */
        return e->margin_edge > thr && fabs(e->margin_t) > thr;
    }
}

#endif
