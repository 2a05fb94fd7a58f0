/* exact.h - exact reference answer for one ray-triangle case (rtri's tests
   and bench; not part of the library).  C99, needs GMP (libgmp) and MPFR.

   Every float and double is a rational number, so the intersection of a ray
   with a triangle given in floating point has an exact answer.  This header
   computes it with GMP rationals (Cramer's rule on the Moller-Trumbore
   system, no rounding at all), classifies the case, and rounds t, u, v
   correctly to double.

   API (stable: the bench includes it too)
     rtri_exact_case c = {org, dir, v0, v1, v2, tmin, tmax}   (doubles; a
         float case simply holds floats converted to double, exactly)
     rtri_exact e;
     rtri_exact_solve(&c, &e);
     e.verdict   RTRI_EX_INVALID     NaN/inf input, zero dir, NaN interval
                 RTRI_EX_DEGENERATE  zero area (e.repeated: two vertices equal)
                 RTRI_EX_PARALLEL    dot(dir, normal) == 0 exactly
                 RTRI_EX_INSIDE      line meets the open triangle
                 RTRI_EX_EDGE        line meets an edge or vertex (e.vertex)
                 RTRI_EX_OUTSIDE     line meets the plane outside
     e.hit       1 iff INSIDE or EDGE and tmin < t < tmax, exactly
     e.t, e.u, e.v   correctly rounded (when the line meets the plane);
                 e.t_lo = the rounded value of (t - e.t): t = e.t + e.t_lo to
                 about 106 bits, so errors of a double t can be measured
     e.w         1 - u - v (rounded)
     e.margin_bary   min(u, v, 1-u-v): > 0 inside, < 0 outside
     e.margin_edge   the triangle seen along the ray (projected on the plane
                 perpendicular to dir): signed distance from the ray to the
                 nearest projected edge line (min over edges of weight x
                 projected altitude), divided by S = the largest distance from
                 the ray origin to a vertex.  > 0 inside, < 0 outside: how far
                 the ray or a vertex must move sideways, in units of S, to
                 change the verdict
     e.margin_t  min(t - tmin, tmax - t) * |dir . n| / (|n| S): the distance
                 of the interval ends org + tmin dir, org + tmax dir from the
                 plane along its normal n, in units of S; > 0 when t is
                 inside the interval
     e.cond_t    absolute condition number of t under componentwise relative
                 perturbations of all inputs: |dt| <= cond_t * delta + O(delta^2)
                 when every input x moves by at most delta*|x|
     rtri_exact_robust(&e, unit_roundoff) says whether the verdict survives
                 every perturbation of RTRI_EXACT_K unit roundoffs of the
                 problem size ("well inside / well outside"); a wrong answer
                 on a robust case is a real bug, a wrong answer on any other
                 case is "within rounding of an edge".
   The margins and cond_t are approximations (about double precision, from
   values scaled by powers of two); only verdict, hit, t, u, v are exact. */
#ifndef RTRI_ACC_EXACT_H
#define RTRI_ACC_EXACT_H

#include <float.h>
#include <math.h>
#include <gmp.h>
#include <mpfr.h>

#include "exact_case.h"

/* q rounded to the nearest double (ties to even), subnormals included */
static inline double rtri_exact__round(const mpq_t q)
{
    mpfr_exp_t emin = mpfr_get_emin(), emax = mpfr_get_emax();
    mpfr_t x;
    double r;
    int inex;
    mpfr_set_emin(-1073); /* IEEE double: smallest subnormal 2^-1074 = 0.1b x 2^-1073 */
    mpfr_set_emax(1024);
    mpfr_init2(x, 53);
    inex = mpfr_set_q(x, q, MPFR_RNDN);
    inex = mpfr_subnormalize(x, inex, MPFR_RNDN);
    (void)inex;
    r = mpfr_get_d(x, MPFR_RNDN);
    mpfr_clear(x);
    mpfr_set_emin(emin);
    mpfr_set_emax(emax);
    return r;
}

static inline int rtri_exact__finite(double x) { return fabs(x) <= DBL_MAX; }

/* approximate value of q * 2^-e as a double (no overflow for moderate e) */
static inline double rtri_exact__scaled(const mpq_t q, long e)
{
    mpfr_t x;
    double r;
    mpfr_init2(x, 60);
    mpfr_set_q(x, q, MPFR_RNDN);
    mpfr_mul_2si(x, x, -e, MPFR_RNDN);
    r = mpfr_get_d(x, MPFR_RNDN);
    mpfr_clear(x);
    return r;
}

static inline double rtri_exact__norm3(const double a[3])
{
    return sqrt(a[0] * a[0] + a[1] * a[1] + a[2] * a[2]);
}

static inline void rtri_exact_solve(const rtri_exact_case *c, rtri_exact *e)
{
    const double *vin[5];
    mpq_t o[3], d[3], a[3], e1[3], e2[3], s[3], p[3], q[3], det, tq, uq, vq, wq, tmp, tmp2;
    int i, k, su, sv, sw;
    e->verdict = RTRI_EX_INVALID;
    e->hit = e->repeated = e->vertex = 0;
    e->t = e->t_lo = e->u = e->v = e->w = 0;
    e->margin_bary = e->margin_edge = e->margin_t = 0;
    e->cond_t = 0;
    vin[0] = c->org; vin[1] = c->dir; vin[2] = c->v0; vin[3] = c->v1; vin[4] = c->v2;
    for (i = 0; i < 5; i++)
        for (k = 0; k < 3; k++)
            if (!rtri_exact__finite(vin[i][k])) return;
    if (c->dir[0] == 0 && c->dir[1] == 0 && c->dir[2] == 0) return;
    if (c->tmin != c->tmin || c->tmax != c->tmax) return;

    for (k = 0; k < 3; k++) {
        mpq_inits(o[k], d[k], a[k], e1[k], e2[k], s[k], p[k], q[k], NULL);
        mpq_set_d(o[k], c->org[k]);
        mpq_set_d(d[k], c->dir[k]);
        mpq_set_d(a[k], c->v0[k]);
        mpq_set_d(e1[k], c->v1[k]);
        mpq_sub(e1[k], e1[k], a[k]);
        mpq_set_d(e2[k], c->v2[k]);
        mpq_sub(e2[k], e2[k], a[k]);
        mpq_sub(s[k], o[k], a[k]);
    }
    mpq_inits(det, tq, uq, vq, wq, tmp, tmp2, NULL);

    /* normal n = e1 x e2 into q[] for now */
    for (k = 0; k < 3; k++) {
        int k1 = (k + 1) % 3, k2 = (k + 2) % 3;
        mpq_mul(tmp, e1[k1], e2[k2]);
        mpq_mul(tmp2, e1[k2], e2[k1]);
        mpq_sub(q[k], tmp, tmp2);
    }
    e->repeated = (c->v0[0] == c->v1[0] && c->v0[1] == c->v1[1] && c->v0[2] == c->v1[2]) ||
                  (c->v0[0] == c->v2[0] && c->v0[1] == c->v2[1] && c->v0[2] == c->v2[2]) ||
                  (c->v1[0] == c->v2[0] && c->v1[1] == c->v2[1] && c->v1[2] == c->v2[2]);
    if (mpq_sgn(q[0]) == 0 && mpq_sgn(q[1]) == 0 && mpq_sgn(q[2]) == 0) {
        e->verdict = RTRI_EX_DEGENERATE;
        goto done;
    }
    /* det = e1 . (d x e2) = -d . n */
    mpq_set_ui(det, 0, 1);
    for (k = 0; k < 3; k++) {
        mpq_mul(tmp, d[k], q[k]);
        mpq_sub(det, det, tmp);
    }
    if (mpq_sgn(det) == 0) {
        e->verdict = RTRI_EX_PARALLEL;
        goto done;
    }
    /* p = d x e2, q = s x e1 */
    for (k = 0; k < 3; k++) {
        int k1 = (k + 1) % 3, k2 = (k + 2) % 3;
        mpq_mul(tmp, d[k1], e2[k2]);
        mpq_mul(tmp2, d[k2], e2[k1]);
        mpq_sub(p[k], tmp, tmp2);
    }
    for (k = 0; k < 3; k++) {
        int k1 = (k + 1) % 3, k2 = (k + 2) % 3;
        mpq_mul(tmp, s[k1], e1[k2]);
        mpq_mul(tmp2, s[k2], e1[k1]);
        mpq_sub(q[k], tmp, tmp2);
    }
    mpq_set_ui(uq, 0, 1); mpq_set_ui(vq, 0, 1); mpq_set_ui(tq, 0, 1);
    for (k = 0; k < 3; k++) {
        mpq_mul(tmp, s[k], p[k]);  mpq_add(uq, uq, tmp);
        mpq_mul(tmp, d[k], q[k]);  mpq_add(vq, vq, tmp);
        mpq_mul(tmp, e2[k], q[k]); mpq_add(tq, tq, tmp);
    }
    mpq_div(uq, uq, det);
    mpq_div(vq, vq, det);
    mpq_div(tq, tq, det);
    mpq_set_ui(wq, 1, 1);
    mpq_sub(wq, wq, uq);
    mpq_sub(wq, wq, vq);
    su = mpq_sgn(uq); sv = mpq_sgn(vq); sw = mpq_sgn(wq);
    if (su > 0 && sv > 0 && sw > 0)
        e->verdict = RTRI_EX_INSIDE;
    else if (su < 0 || sv < 0 || sw < 0)
        e->verdict = RTRI_EX_OUTSIDE;
    else {
        e->verdict = RTRI_EX_EDGE;
        e->vertex = (su == 0) + (sv == 0) + (sw == 0) >= 2;
    }
    e->t = rtri_exact__round(tq);
    if (rtri_exact__finite(e->t)) { /* t beyond DBL_MAX rounds to infinity */
        mpq_set_d(tmp, e->t);
        mpq_sub(tmp, tq, tmp);
        e->t_lo = rtri_exact__round(tmp);
    }
    e->u = rtri_exact__round(uq);
    e->v = rtri_exact__round(vq);
    e->w = rtri_exact__round(wq);
    if (e->verdict != RTRI_EX_OUTSIDE) {
        int above, below;
        if (rtri_exact__finite(c->tmin)) {
            mpq_set_d(tmp, c->tmin);
            above = mpq_cmp(tq, tmp) > 0;
        } else
            above = c->tmin < 0; /* -inf: always; +inf: never */
        if (rtri_exact__finite(c->tmax)) {
            mpq_set_d(tmp, c->tmax);
            below = mpq_cmp(tq, tmp) < 0;
        } else
            below = c->tmax > 0;
        e->hit = above && below;
    }
    {
        /* Margins and the condition number, from the exact values scaled by
           2^-ep (positions) and 2^-ed (direction) so that nothing over- or
           underflows for any finite input of moderate spread. */
        double m = 0, md = 0, op[3], dd[3], vv[3][3], ee[3][3], nn[3], S = 0, len;
        double bw[3], h, dmin = HUGE_VAL, t_s, num, den, lo, hi, dh[3], dl, area2, nl;
        long ep, ed;
        int j;
        for (k = 0; k < 3; k++) {
            if (fabs(c->org[k]) > m) m = fabs(c->org[k]);
            if (fabs(c->v0[k]) > m) m = fabs(c->v0[k]);
            if (fabs(c->v1[k]) > m) m = fabs(c->v1[k]);
            if (fabs(c->v2[k]) > m) m = fabs(c->v2[k]);
            if (fabs(c->dir[k]) > md) md = fabs(c->dir[k]);
        }
        ep = 0;
        if (m > 0) { frexp(m, &i); ep = i; }
        frexp(md, &i);
        ed = i;
        for (k = 0; k < 3; k++) {
            op[k] = ldexp(c->org[k], (int)-ep);
            dd[k] = ldexp(c->dir[k], (int)-ed);
            vv[0][k] = ldexp(c->v0[k], (int)-ep);
            vv[1][k] = ldexp(c->v1[k], (int)-ep);
            vv[2][k] = ldexp(c->v2[k], (int)-ep);
        }
        /* exact edge vectors and normal, scaled */
        for (k = 0; k < 3; k++) {
            mpq_sub(tmp, e2[k], e1[k]); /* v2 - v1: opposite v0 */
            ee[0][k] = rtri_exact__scaled(tmp, ep);
            ee[1][k] = rtri_exact__scaled(e2[k], ep); /* opposite v1: v2 - v0 */
            ee[2][k] = rtri_exact__scaled(e1[k], ep); /* opposite v2: v1 - v0 */
        }
        for (k = 0; k < 3; k++) {
            int k1 = (k + 1) % 3, k2 = (k + 2) % 3;
            mpq_mul(tmp, e1[k1], e2[k2]);
            mpq_mul(tmp2, e1[k2], e2[k1]);
            mpq_sub(tmp, tmp, tmp2);
            nn[k] = rtri_exact__scaled(tmp, 2 * ep);
        }
        for (j = 0; j < 3; j++) {
            double r[3];
            for (k = 0; k < 3; k++) r[k] = vv[j][k] - op[k];
            len = rtri_exact__norm3(r);
            if (len > S) S = len;
        }
        bw[0] = e->w; bw[1] = e->u; bw[2] = e->v;
        /* Seen along the ray: project everything on the plane perpendicular
           to dir.  The ray becomes a point with the same barycentrics; its
           distance to the projected edge line j is w_j 2A' / |e_j'| with
           2A' = |dhat . n| and |e_j'| = |dhat x e_j|.  That is how far the
           ray (or a vertex) must move sideways to change the verdict. */
        dl = rtri_exact__norm3(dd);
        for (k = 0; k < 3; k++) dh[k] = dd[k] / dl;
        area2 = fabs(dh[0] * nn[0] + dh[1] * nn[1] + dh[2] * nn[2]);
        for (j = 0; j < 3; j++) {
            double cr[3], el;
            cr[0] = dh[1] * ee[j][2] - dh[2] * ee[j][1];
            cr[1] = dh[2] * ee[j][0] - dh[0] * ee[j][2];
            cr[2] = dh[0] * ee[j][1] - dh[1] * ee[j][0];
            el = rtri_exact__norm3(cr);
            h = el > 0 ? area2 / el : 0; /* projected altitude onto edge j */
            if (bw[j] * h < dmin) dmin = bw[j] * h;
        }
        e->margin_bary = bw[0] < bw[1] ? (bw[0] < bw[2] ? bw[0] : bw[2]) : (bw[1] < bw[2] ? bw[1] : bw[2]);
        e->margin_edge = S > 0 ? dmin / S : 0;
        /* t in scaled units: positions / 2^ep, direction / 2^ed */
        t_s = ldexp(e->t, (int)(ed - ep));
        /* distances of t to the ends of the interval, in scaled units */
        if (rtri_exact__finite(c->tmin)) lo = ldexp(e->t - c->tmin, (int)(ed - ep));
        else lo = c->tmin < 0 ? HUGE_VAL : -HUGE_VAL;
        if (rtri_exact__finite(c->tmax)) hi = ldexp(c->tmax - e->t, (int)(ed - ep));
        else hi = c->tmax > 0 ? HUGE_VAL : -HUGE_VAL;
        /* the ends of the interval, org + tmin dir and org + tmax dir, are
           this far from the plane (along its normal), relative to S */
        nl = rtri_exact__norm3(nn);
        e->margin_t = (lo < hi ? lo : hi) * (nl > 0 ? area2 * dl / nl : 0) / (S > 0 ? S : 1);
        /* cond_t = (|n|.|o| + |t||n|.|d| + sum |w_i| |n|.|v_i|) / |n.d| */
        num = 0; den = 0;
        for (k = 0; k < 3; k++) {
            double an = fabs(nn[k]);
            num += an * fabs(op[k]) + fabs(t_s) * an * fabs(dd[k]) +
                   an * (fabs(bw[0]) * fabs(vv[0][k]) + fabs(bw[1]) * fabs(vv[1][k]) +
                         fabs(bw[2]) * fabs(vv[2][k]));
            den += nn[k] * dd[k];
        }
        /* back to unscaled t units */
        e->cond_t = den != 0 ? ldexp(num / fabs(den), (int)(ep - ed)) : HUGE_VAL;
    }
done:
    for (k = 0; k < 3; k++) mpq_clears(o[k], d[k], a[k], e1[k], e2[k], s[k], p[k], q[k], NULL);
    mpq_clears(det, tq, uq, vq, wq, tmp, tmp2, NULL);
}

#endif
