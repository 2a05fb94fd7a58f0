/* test_predicates.c - rtri__orient2d, rtri__orient3d and the general ray's
   edge function rtri__ray_edge and tie determinants rtri__ray_tie_det
   against GMP.

   Every double is an integer times a power of two; per case all
   coordinates are scaled by one power of two into integers (mpz, exact),
   and the determinant's sign is computed with no rounding at all.  The
   answer must equal the predicate's on every case.  Families: random,
   near-degenerate (exactly collinear/coplanar points on an integer lattice,
   scaled by a power of two, then perturbed by up to 2 ulps; nearly
   coplanar rounded constructions), extreme exponents (random exponents over
   the whole range with subnormals and zeros, 1e-300 beside 1e300, points
   near DBL_MAX whose differences overflow, degenerate lattices scaled to
   the subnormal range and to 2^900).

   Usage: test_predicates [scale]   (cases per family = 20000 * scale; the
   default suite runs scale 2, RTRI_LONG_TESTS 100) */
#include <rtri.h>

#include <gmp.h>
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "exact_rng.h"
static double sym(void) { return 2.0 * unif() - 1.0; }
static int rint_in(int lo, int hi) { return lo + (int)(rnd() % (uint64_t)(hi - lo + 1)); }

/* a double with a random 53-bit mantissa and exponent in [elo, ehi] (ldexp
   rounds into the subnormal range, 0 below it) */
static double rand_exp(int elo, int ehi)
{
    double m = 0.5 + 0.5 * unif();
    double x = ldexp(m, rint_in(elo, ehi));
    return (rnd() & 1) ? -x : x;
}

static double perturb(double x, int ulps)
{
    while (ulps > 0) { x = nextafter(x, HUGE_VAL); ulps--; }
    while (ulps < 0) { x = nextafter(x, -HUGE_VAL); ulps++; }
    return x;
}

/* ---- the GMP reference ---- */

static mpz_t R[17], T1, T2, T3, T4;

/* R[i] = v[i] * 2^S exactly, S the smallest shift making all integers */
static void to_mpz(const double *v, int n)
{
    int i, S = 0, e;
    for (i = 0; i < n; i++) {
        if (v[i] == 0.0) continue;
        (void)frexp(v[i], &e);
        if (53 - e > S) S = 53 - e;
    }
    for (i = 0; i < n; i++) {
        double m;
        if (v[i] == 0.0) {
            mpz_set_ui(R[i], 0);
            continue;
        }
        m = ldexp(frexp(v[i], &e), 53); /* integer, |m| < 2^53 */
        mpz_set_d(R[i], m);
        mpz_mul_2exp(R[i], R[i], (mp_bitcnt_t)(e - 53 + S));
    }
}

static int ref2d(const double *v) /* ax ay bx by cx cy */
{
    to_mpz(v, 6);
    mpz_sub(T1, R[0], R[4]);
    mpz_sub(T2, R[3], R[5]);
    mpz_mul(T1, T1, T2);
    mpz_sub(T2, R[1], R[5]);
    mpz_sub(T3, R[2], R[4]);
    mpz_mul(T2, T2, T3);
    mpz_sub(T1, T1, T2);
    return mpz_sgn(T1);
}

static int ref3d(const double *v) /* a b c d, 3 each */
{
    mpz_t d[9];
    int i, s;
    to_mpz(v, 12);
    for (i = 0; i < 9; i++) {
        mpz_init(d[i]);
        mpz_sub(d[i], R[i], R[9 + i % 3]);
    }
    /* d[0..2] = a-d, d[3..5] = b-d, d[6..8] = c-d; det = ad . (bd x cd) */
    mpz_mul(T1, d[4], d[8]);
    mpz_submul(T1, d[5], d[7]);
    mpz_mul(T4, d[0], T1);
    mpz_mul(T1, d[5], d[6]);
    mpz_submul(T1, d[3], d[8]);
    mpz_addmul(T4, d[1], T1);
    mpz_mul(T1, d[3], d[7]);
    mpz_submul(T1, d[4], d[6]);
    mpz_addmul(T4, d[2], T1);
    s = mpz_sgn(T4);
    for (i = 0; i < 9; i++) mpz_clear(d[i]);
    return s;
}

/* E = det[d; u - o; v - o] (v: d o u v, 3 each), the ray's edge function:
   one power-of-two scale for all (E is homogeneous of degree 3) */
static int refE(const double *v)
{
    mpz_t w[6];
    int i, s;
    to_mpz(v, 12);
    for (i = 0; i < 6; i++) {
        mpz_init(w[i]);
        mpz_sub(w[i], R[6 + i], R[3 + i % 3]);
    }
    /* w[0..2] = u - o, w[3..5] = v - o; E = d . (w0 x w1) */
    mpz_mul(T1, w[1], w[5]);
    mpz_submul(T1, w[2], w[4]);
    mpz_mul(T4, R[0], T1);
    mpz_mul(T1, w[2], w[3]);
    mpz_submul(T1, w[0], w[5]);
    mpz_addmul(T4, R[1], T1);
    mpz_mul(T1, w[0], w[4]);
    mpz_submul(T1, w[1], w[3]);
    mpz_addmul(T4, R[2], T1);
    s = mpz_sgn(T4);
    for (i = 0; i < 6; i++) mpz_clear(w[i]);
    return s;
}

/* det[d; e_i; v - u] = d_q (v_p - u_p) - d_p (v_q - u_q), p = i + 1,
   q = i + 2 (v: d u v, 3 each) */
static int refT(const double *v, int i)
{
    int p = (i + 1) % 3, q = (i + 2) % 3;
    to_mpz(v, 9);
    mpz_sub(T2, R[6 + p], R[3 + p]);
    mpz_mul(T1, R[q], T2);
    mpz_sub(T2, R[6 + q], R[3 + q]);
    mpz_submul(T1, R[p], T2);
    return mpz_sgn(T1);
}

/* v: a b c o d tau 1 (3, 3, 3, 3, 3, 1, 1 values): the facing sign(P),
   P = d.((b - a) x (c - a)), and sign(t - tau) for t = N / P,
   N = det[a - o; b - o; c - o]: sign(N 2^S - tau_int P_int) sign(P), every
   value an integer times 2^-S (the last value, 1, gives 2^S) */
static int refT_cmp(const double *v, int *facing)
{
    mpz_t e1[3], e2[3], q[3], n[3], N, P;
    int k, s;
    to_mpz(v, 17);
    mpz_init(N);
    mpz_init(P);
    for (k = 0; k < 3; k++) {
        mpz_init(e1[k]);
        mpz_init(e2[k]);
        mpz_init(q[k]);
        mpz_init(n[k]);
        mpz_sub(e1[k], R[3 + k], R[k]);
        mpz_sub(e2[k], R[6 + k], R[k]);
        mpz_sub(q[k], R[k], R[9 + k]); /* a - o */
    }
    for (k = 0; k < 3; k++) {
        int k1 = (k + 1) % 3, k2 = (k + 2) % 3;
        mpz_mul(n[k], e1[k1], e2[k2]);
        mpz_submul(n[k], e1[k2], e2[k1]);
        mpz_addmul(N, n[k], q[k]);   /* n.(a - o) = det[a - o; b - o; c - o] */
        mpz_addmul(P, n[k], R[12 + k]);
    }
    *facing = mpz_sgn(P);
    mpz_mul(N, N, R[16]);
    mpz_submul(N, R[15], P);
    s = mpz_sgn(N) * *facing;
    for (k = 0; k < 3; k++) {
        mpz_clear(e1[k]);
        mpz_clear(e2[k]);
        mpz_clear(q[k]);
        mpz_clear(n[k]);
    }
    mpz_clear(N);
    mpz_clear(P);
    return s;
}

/* ---- families ---- */

static long errors = 0;

static void check2(const char *fam, const double *v, long *zeros)
{
    int got = rtri__orient2d(v[0], v[1], v[2], v[3], v[4], v[5]);
    int want = ref2d(v);
    if (want == 0) (*zeros)++;
    if (got != want) {
        if (errors < 10)
            printf("  2d %s: got %d want %d for %.17g %.17g %.17g %.17g %.17g %.17g\n", fam,
                   got, want, v[0], v[1], v[2], v[3], v[4], v[5]);
        errors++;
    }
}

static void check3(const char *fam, const double *v, long *zeros)
{
    int got = rtri__orient3d(v, v + 3, v + 6, v + 9);
    int want = ref3d(v);
    if (want == 0) (*zeros)++;
    if (got != want) {
        if (errors < 10) {
            int i;
            printf("  3d %s: got %d want %d for", fam, got, want);
            for (i = 0; i < 12; i++) printf(" %.17g", v[i]);
            printf("\n");
        }
        errors++;
    }
}

static int finite12(const double *v)
{
    int i;
    for (i = 0; i < 12; i++)
        if (!(fabs(v[i]) <= DBL_MAX)) return 0;
    return 1;
}

/* the ray's edge function and tie determinants on the values v (d o u v),
   and again with d replaced by fl(4th point - 1st point) of the case: on
   the lattice families that difference is exact, so E is exactly 0 (the
   ray in the plane of the edge), and the tie determinants with d = fl(v -
   u) are exactly 0 too (the edge parallel to d); and with that d scaled
   down by a random power of two, and half of those with u = fl(o + d)
   (the ray aimed at u, exactly where the sum is exact) */
static void checkE(const char *fam, const double *v3, long *zeros)
{
    double w[12];
    int pass, i;
    for (pass = 0; pass < 3; pass++) {
        memcpy(w, v3, sizeof w);
        if (pass >= 1) {
            /* pass 2: that d scaled by 2^-e, e up to 1000 (E is linear in
               d: scaled apart from the points, unless it underflows) */
            double t[3], sc = pass == 2 ? ldexp(1.0, -rint_in(0, 1000)) : 1.0;
            for (i = 0; i < 3; i++) t[i] = (v3[9 + i] - v3[i]) * sc;
            memcpy(w + 3, v3, 9 * sizeof(double)); /* o u v = points 1, 2, 3 */
            memcpy(w, t, sizeof t);
        }
        if (!finite12(w)) continue;
        {
            int got, want;
            if (pass == 2 && (rnd() & 1)) {
                /* u = fl(o + d): where that sum is exact the ray is aimed
                   exactly at u, E = 0 (the exact parallel check); one ulp
                   off where it is not */
                for (i = 0; i < 3; i++) w[6 + i] = w[3 + i] + w[i];
                if (!finite12(w)) continue;
            }
            got = rtri__ray_edge(w, w + 3, w + 6, w + 9);
            want = refE(w);
            if (want == 0) (*zeros)++;
            if (got != want) {
                if (errors < 10) {
                    printf("  E %s: got %d want %d for", fam, got, want);
                    for (i = 0; i < 12; i++) printf(" %.17g", w[i]);
                    printf("\n");
                }
                errors++;
            }
        }
        /* tie: d u v from w[0..9), and with d = fl(v - u) on pass 1 */
        if (pass == 1)
            for (i = 0; i < 3; i++) w[i] = w[9 + i] - w[6 + i];
        if (pass >= 1) memmove(w + 3, w + 6, 6 * sizeof(double));
        if (!finite12(w)) continue;
        for (i = 0; i < 3; i++) {
            int got = rtri__ray_tie_det(w, i, w + 3, w + 6), want = refT(w, i);
            if (got != want) {
                if (errors < 10)
                    printf("  tie %s axis %d: got %d want %d for %.17g %.17g %.17g  %.17g %.17g %.17g  "
                           "%.17g %.17g %.17g\n", fam, i, got, want, w[0], w[1], w[2], w[3], w[4],
                           w[5], w[6], w[7], w[8]);
                errors++;
            }
        }
    }
}

/* points on an integer lattice line / plane, scaled by 2^k; then up to
   `pert` ulps on one random coordinate */
static int lattice_origin = 0; /* the first point at the origin */

static void lattice2(double *v, int k, int pert)
{
    double ax = lattice_origin ? 0 : rint_in(-(1 << 24), 1 << 24);
    double ay = lattice_origin ? 0 : rint_in(-(1 << 24), 1 << 24);
    double dx = rint_in(-4096, 4096), dy = rint_in(-4096, 4096);
    double s = rint_in(-2048, 2048), t = rint_in(-2048, 2048);
    int i, order = rint_in(0, 2);
    double p[6];
    p[0] = ax; p[1] = ay;
    p[2] = ax + s * dx; p[3] = ay + s * dy;
    p[4] = ax + t * dx; p[5] = ay + t * dy;
    for (i = 0; i < 6; i++) v[i] = ldexp(p[(i + 2 * order) % 6], k);
    if (pert) v[rint_in(0, 5)] = perturb(v[rint_in(0, 5)], rint_in(-pert, pert));
}

static void lattice3(double *v, int k, int pert)
{
    double a[3], e1[3], e2[3];
    int i, j, order = rint_in(0, 3);
    double p[12];
    for (i = 0; i < 3; i++) {
        a[i] = lattice_origin ? 0 : rint_in(-(1 << 20), 1 << 20);
        e1[i] = rint_in(-1024, 1024);
        e2[i] = rint_in(-1024, 1024);
    }
    for (j = 0; j < 4; j++) {
        double s = j == 0 ? 0 : rint_in(-512, 512), t = j == 0 ? 0 : rint_in(-512, 512);
        for (i = 0; i < 3; i++) p[3 * j + i] = a[i] + s * e1[i] + t * e2[i];
    }
    for (i = 0; i < 12; i++) v[i] = ldexp(p[(i + 3 * order) % 12], k);
    if (pert) {
        int c = rint_in(0, 11);
        v[c] = perturb(v[c], rint_in(-pert, pert));
    }
}

int main(int argc, char **argv)
{
    long scale = argc > 1 ? atol(argv[1]) : 5, n = 20000 * scale, i;
    int f, j;
    const char *env = getenv("RTRI_EXACT_SCALE");
    if (env) scale = atol(env), n = 20000 * scale;
    for (j = 0; j < 17; j++) mpz_init(R[j]);
    mpz_init(T1); mpz_init(T2); mpz_init(T3); mpz_init(T4);
    printf("rtri exact predicates against GMP, %ld cases per family (two-product: %s)\n", n,
#if defined(FP_FAST_FMA) || defined(__FP_FAST_FMA) || defined(__FMA__) || defined(__ARM_FEATURE_FMA)
           "fma"
#else
           "Dekker split"
#endif
    );
    for (f = 0; f < 11; f++) {
        const char *name[] = {"random [-1,1]",
                              "lattice, exact degenerate",
                              "lattice, +-2 ulps",
                              "rounded near-degenerate",
                              "random exponents (all)",
                              "1e-300 beside 1e300",
                              "near DBL_MAX (differences overflow)",
                              "lattice degenerate at 2^-1074..2^-1000",
                              "lattice degenerate at 2^900, +-1 ulp",
                              "lattice + a coordinate 2^-500..2^-1000 smaller",
                              "sparse: 0, +-k 2^e1, +-k 2^e2 (k < 8)"};
        long z2 = 0, z3 = 0, zE = 0, before = errors;
        for (i = 0; i < n; i++) {
            double v2[6], v3[12];
            int k;
            switch (f) {
            case 0:
                for (k = 0; k < 6; k++) v2[k] = sym();
                for (k = 0; k < 12; k++) v3[k] = sym();
                break;
            case 1:
                lattice2(v2, rint_in(-60, 60), 0);
                lattice3(v3, rint_in(-60, 60), 0);
                break;
            case 2:
                lattice2(v2, rint_in(-60, 60), 2);
                lattice3(v3, rint_in(-60, 60), 2);
                break;
            case 3: {
                /* c = fl(a + t (b - a)), d = fl(a + s e1 + t e2): within
                   rounding of degenerate, not exact; scaled */
                double t = unif(), s = unif(), sc = ldexp(1.0, rint_in(-40, 40));
                for (k = 0; k < 4; k++) v2[k] = sym() * sc;
                v2[4] = v2[0] + t * (v2[2] - v2[0]);
                v2[5] = v2[1] + t * (v2[3] - v2[1]);
                for (k = 0; k < 9; k++) v3[k] = sym() * sc + (k % 3 == 0 ? 100.0 * sc : 0.0);
                for (k = 0; k < 3; k++)
                    v3[9 + k] = v3[k] + s * (v3[3 + k] - v3[k]) + t * (v3[6 + k] - v3[k]);
                break;
            }
            case 4:
                for (k = 0; k < 6; k++) v2[k] = (rnd() % 8 == 0) ? 0.0 : rand_exp(-1080, 1023);
                for (k = 0; k < 12; k++) v3[k] = (rnd() % 8 == 0) ? 0.0 : rand_exp(-1080, 1023);
                break;
            case 5:
                for (k = 0; k < 6; k++)
                    v2[k] = (rnd() % 5 == 0) ? 0.0 : (rnd() & 1) ? rand_exp(990, 1000) : rand_exp(-1000, -990);
                for (k = 0; k < 12; k++)
                    v3[k] = (rnd() % 5 == 0) ? 0.0 : (rnd() & 1) ? rand_exp(990, 1000) : rand_exp(-1000, -990);
                if (i % 4 == 0) {
                    /* (1e300, 0), (1e300, 1e-300), (0, 0): det = 1e300 * 1e-300 */
                    v2[0] = 1e300; v2[1] = 0; v2[2] = 1e300; v2[3] = 1e-300; v2[4] = 0; v2[5] = 0;
                    if (i % 8 == 0) v2[3] = -1e-300;
                }
                break;
            case 6:
                for (k = 0; k < 6; k++) v2[k] = (rnd() & 1 ? 1 : -1) * (DBL_MAX - ldexp(unif(), 1020));
                for (k = 0; k < 12; k++) v3[k] = (rnd() & 1 ? 1 : -1) * (DBL_MAX - ldexp(unif(), 1020));
                break;
            case 7:
                lattice2(v2, rint_in(-1074, -1050), 0);
                lattice3(v3, rint_in(-1074, -1040), (int)(i % 2));
                break;
            case 8:
                lattice2(v2, 990 - 26 - 13, 1);
                lattice3(v3, rint_in(300, 960 - 21 - 21), 1);
                break;
            case 10: {
                /* many zero products, and products of tiny values that
                   underflow in double: the monomials that decide */
                int e1 = rint_in(-1074, 1020), e2 = rint_in(-1074, 1020);
                for (k = 0; k < 12; k++) {
                    int r = rint_in(0, 3);
                    double m = rint_in(-7, 7);
                    double x = r < 2 ? 0.0 : ldexp(m, r == 2 ? e1 : e2);
                    if (k < 6) v2[k] = x;
                    v3[k] = x;
                }
                break;
            }
            default: {
                /* degenerate lattice through the origin; one of the
                   origin's zero coordinates becomes tiny: the sign is that
                   of tiny * (a minor of large values) */
                int e2 = rint_in(-300, 300), w = rint_in(500, 1000);
                lattice_origin = 1;
                lattice2(v2, e2, 0);
                lattice3(v3, e2 / 2, 0);
                lattice_origin = 0;
                for (k = 0; k < 6; k++)
                    if (v2[k] == 0.0) { v2[k] = rand_exp(e2 - w, e2 - w); break; }
                for (k = 0; k < 12; k++)
                    if (v3[k] == 0.0) { v3[k] = rand_exp(e2 / 2 - w, e2 / 2 - w); break; }
                break;
            }
            }
            check2(name[f], v2, &z2);
            check3(name[f], v3, &z3);
            checkE(name[f], v3, &zE);
        }
        printf("  %-40s 2d: %ld cases (%ld exactly 0), 3d: %ld cases (%ld exactly 0), ray edge "
               "%ld exactly 0: %ld errors\n",
               name[f], n, z2, n, z3, zE, errors - before);
    }
    /* the crossing's t against a bound (rtri__xray_t_cmp, for tmin and
       tmax other than 0 and inf): bounds one to three ulps around the
       rounded t, where rtri__plane_t's error bound cannot decide and the
       wide expansion does; points scaled by 2^e1, the direction by 2^e2;
       a third with t exact (an integer construction), the bound at it or
       up to 3 ulps away */
    {
        long nt = n / 4, before = errors, ties = 0, done = 0;
        for (i = 0; i < nt; i++) {
            double v[17], t0 = 0, dt = 0, sc = ldexp(1.0, rint_in(-300, 300)), sd = ldexp(1.0, rint_in(-300, 300));
            rtri__xray xr;
            int k, want, got, facing;
            for (k = 0; k < 12; k++) v[k] = sym() * sc;
            for (k = 12; k < 15; k++) v[k] = sym() * sd;
            if (i % 3 == 0) {
                /* o near the plane: t small against |a - o| */
                double s = unif(), u = unif() * (1 - s);
                for (k = 0; k < 3; k++)
                    v[9 + k] = v[k] + s * (v[3 + k] - v[k]) + u * (v[6 + k] - v[k]) + 1e-12 * sc * sym();
            }
            if (i % 3 == 1) {
                /* integer triangle and direction, X = a + s (b - a) + u (c - a)
                   (s, u multiples of 1/8: exact), o = X - tau d: t = tau
                   exactly, tau = 4 sc / sd */
                double s = rint_in(0, 4) / 8.0, u = rint_in(0, 4) / 8.0, tau = 4 * sc / sd;
                for (k = 0; k < 9; k++) v[k] = rint_in(-1000, 1000) * sc;
                for (k = 12; k < 15; k++) v[k] = rint_in(-64, 64) * sd;
                for (k = 0; k < 3; k++)
                    v[9 + k] = v[k] + s * (v[3 + k] - v[k]) + u * (v[6 + k] - v[k]) - tau * v[12 + k];
            }
            if (!rtri__plane_t(v[0], v[1], v[2], v[3], v[4], v[5], v[6], v[7], v[8], v[9], v[10], v[11],
                               v[12], v[13], v[14], &t0, &dt))
                continue;
            v[15] = perturb(i % 3 == 1 ? 4 * sc / sd : t0, rint_in(-3, 3));
            v[16] = 1.0;
            if (v[15] == 0.0 || !(fabs(v[15]) <= DBL_MAX)) continue;
            want = refT_cmp(v, &facing);
            if (facing == 0) continue;
            if (!rtri__xray_setup(&xr, v + 9, v + 12, -HUGE_VAL, HUGE_VAL)) continue;
            got = rtri__xray_t_cmp(&xr, v, v + 3, v + 6, facing, v[15]);
            done++;
            if (want == 0) ties++;
            if (got != want) {
                if (errors < 10) printf("  t cmp: got %d want %d (bound %.17g, t %.17g)\n", got, want, v[15], t0);
                errors++;
            }
        }
        printf("  %-40s %ld cases (%ld exactly at the bound): %ld errors\n",
               "t against a bound within 3 ulps", done, ties, errors - before);
        if (done < nt / 2) {
            printf("  FAIL: only %ld of %ld t cases ran\n", done, nt);
            errors++;
        }
    }
    /* signed zeros and all-zero input */
    {
        double z[12] = {0.0, -0.0, 0.0, -0.0, -0.0, 0.0, 0.0, 0.0, -0.0, -0.0, 0.0, 0.0};
        long dummy = 0;
        check2("zeros", z, &dummy);
        check3("zeros", z, &dummy);
        checkE("zeros", z, &dummy);
    }
    for (j = 0; j < 17; j++) mpz_clear(R[j]);
    mpz_clear(T1); mpz_clear(T2); mpz_clear(T3); mpz_clear(T4);
    printf("%s: %ld errors\n", errors ? "FAIL" : "ok", errors);
    return errors ? 1 : 0;
}
