/* families.h - seeded, reproducible stress cases for ray-triangle routines
   (rtri's tests and bench; not part of the library).  C99, libm only.

   API (stable: the bench includes it too)
     rtri_acc_case c;
     rtri_acc_family_case(family, is_float, seed, i, &c);
       fills case i (any 64-bit index, independent of the others) of family
       F for float (is_float = 1: every value is a float, stored as double,
       so the case is exactly representable in both) or double (0).
     c.ex        the inputs as an rtri_exact_case (org, dir, v0, v1, v2,
                 tmin, tmax), ready for rtri_exact_solve (exact.h)
     c.kind      sub-kind inside the family (see rtri_acc_kind_name)
     c.range_limited  1 when the values are so large or so small that
                 intermediate over- or underflow may make any routine in this
                 precision miss (near FLT_MAX/DBL_MAX, subnormals, t near
                 overflow): a miss there is not a robust false miss, but a hit
                 must still be finite and right
     rtri_acc_family_name(F), RTRI_FAM_COUNT, rtri_acc_kind_name(F, kind)

   Families
     RTRI_FAM_RANDOM   unit-cube triangles, rays aimed at points in and around
                       them (barycentrics in [-0.3, 1.3]), |dir| in [0.1, 10];
                       a quarter with a finite [tmin, tmax] around the target,
                       a quarter pointing away (the target behind the origin)
     RTRI_FAM_EDGE     rays aimed at a vertex (exactly) or at a point of an edge
                       computed in the working precision, and rays along an
                       axis through a vertex (exactly on it)
     RTRI_FAM_GRAZING  rays at 1e-1 ... 1e-7 radians to the plane
     RTRI_FAM_SCALE    triangles 1e-18 ... 1e18 (float), 1e-150 ... 1e150
                       (double) across, proportional distances; every other
                       case the direction scaled with them
     RTRI_FAM_FAR      unit triangles offset 1e2 ... 1e6 from the coordinate
                       origin, ray origin at distance 0.5 ... 3
     RTRI_FAM_NEAR     ray origin 1e-6 ... 1e-2 from the plane (unit triangle)
     RTRI_FAM_SLIVER   needles (one edge 1e-7 ... 1e-2 of the others) and caps
                       (height 1e-7 ... 1e-2 of the length)
     RTRI_FAM_DEGENERATE  repeated vertex, collinear, all-equal, zero dir,
                       NaN, +-infinity, subnormals, near FLT_MAX/DBL_MAX,
                       odd intervals (NaN, empty, reversed), extreme |dir| */
#ifndef RTRI_ACC_FAMILIES_H
#define RTRI_ACC_FAMILIES_H

#include <float.h>
#include <math.h>
#include "exact_case.h"

enum {
    RTRI_FAM_RANDOM = 0,
    RTRI_FAM_EDGE,
    RTRI_FAM_GRAZING,
    RTRI_FAM_SCALE,
    RTRI_FAM_FAR,
    RTRI_FAM_NEAR,
    RTRI_FAM_SLIVER,
    RTRI_FAM_DEGENERATE,
    RTRI_FAM_COUNT
};

typedef struct rtri_acc_case {
    rtri_exact_case ex;
    int family, kind, range_limited;
} rtri_acc_case;

static inline const char *rtri_acc_family_name(int f)
{
    static const char *n[] = {"random", "edge", "grazing", "scale", "far", "near", "sliver", "degenerate"};
    return f >= 0 && f < RTRI_FAM_COUNT ? n[f] : "?";
}

static inline const char *rtri_acc_kind_name(int f, int kind)
{
    static const char *deg[] = {"repeated vertex", "collinear", "all equal", "zero dir", "NaN",
                                "infinity", "subnormal", "near max", "odd interval", "extreme dir"};
    static const char *edge[] = {"at vertex", "at edge point", "axis ray through vertex"};
    static const char *sl[] = {"needle", "cap"};
    if (f == RTRI_FAM_DEGENERATE && kind >= 0 && kind < 10) return deg[kind];
    if (f == RTRI_FAM_EDGE && kind >= 0 && kind < 3) return edge[kind];
    if (f == RTRI_FAM_SLIVER && kind >= 0 && kind < 2) return sl[kind];
    if (f == RTRI_FAM_RANDOM) return kind == 2 ? "behind origin" : kind ? "finite interval" : "open ray";
    return "";
}

/* ---- internals: splitmix64 keyed by (seed, family, precision, i) ---- */
typedef struct { unsigned long long s; } rtri_acc__rng;
static inline unsigned long long rtri_acc__next(rtri_acc__rng *r)
{
    unsigned long long z = (r->s += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
}
static inline double rtri_acc__uni(rtri_acc__rng *r) /* [0, 1) */
{
    return (double)(rtri_acc__next(r) >> 11) * (1.0 / 9007199254740992.0);
}
static inline double rtri_acc__range(rtri_acc__rng *r, double lo, double hi)
{
    return lo + (hi - lo) * rtri_acc__uni(r);
}
static inline double rtri_acc__logu(rtri_acc__rng *r, double lo_exp10, double hi_exp10)
{
    return pow(10.0, rtri_acc__range(r, lo_exp10, hi_exp10));
}
/* round to the working precision */
/* Through a volatile: gcc 12.2 at -O2 (SLP vectorizer) was seen to drop the
   (double)(float)x round trip for two neighbouring components. */
static inline double rtri_acc__R(int is_float, double x)
{
    volatile float f;
    if (!is_float) return x;
    f = (float)x;
    return (double)f;
}
static inline void rtri_acc__R3(int is_float, double v[3])
{
    v[0] = rtri_acc__R(is_float, v[0]);
    v[1] = rtri_acc__R(is_float, v[1]);
    v[2] = rtri_acc__R(is_float, v[2]);
}
static inline void rtri_acc__unit(rtri_acc__rng *r, double v[3]) /* random unit vector */
{
    double l;
    do {
        v[0] = rtri_acc__range(r, -1, 1);
        v[1] = rtri_acc__range(r, -1, 1);
        v[2] = rtri_acc__range(r, -1, 1);
        l = v[0] * v[0] + v[1] * v[1] + v[2] * v[2];
    } while (l > 1 || l < 1e-4);
    l = sqrt(l);
    v[0] /= l; v[1] /= l; v[2] /= l;
}
static inline void rtri_acc__cube(rtri_acc__rng *r, double v[3], double s, const double off[3])
{
    int k;
    for (k = 0; k < 3; k++) v[k] = off[k] + s * rtri_acc__uni(r);
}
static inline void rtri_acc__cross(const double a[3], const double b[3], double c[3])
{
    c[0] = a[1] * b[2] - a[2] * b[1];
    c[1] = a[2] * b[0] - a[0] * b[2];
    c[2] = a[0] * b[1] - a[1] * b[0];
}
static inline double rtri_acc__dot(const double a[3], const double b[3])
{
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}
static inline void rtri_acc__normalize(double a[3])
{
    double l = sqrt(rtri_acc__dot(a, a));
    if (l > 0) { a[0] /= l; a[1] /= l; a[2] /= l; }
}
/* point with barycentrics (1-u-v, u, v) */
static inline void rtri_acc__bary(const rtri_exact_case *c, double u, double v, double p[3])
{
    int k;
    for (k = 0; k < 3; k++)
        p[k] = c->v0[k] + u * (c->v1[k] - c->v0[k]) + v * (c->v2[k] - c->v0[k]);
}
static inline void rtri_acc__target_bary(rtri_acc__rng *r, const rtri_exact_case *c, double p[3])
{
    double u = rtri_acc__range(r, -0.3, 1.3); /* two statements: argument order is unspecified */
    double v = rtri_acc__range(r, -0.3, 1.3);
    rtri_acc__bary(c, u, v, p);
}
/* aim: org = p - t0 * dir with dir = unit * len; then round */
static inline void rtri_acc__aim(rtri_acc__rng *r, rtri_exact_case *c, const double p[3],
                                 const double unit[3], double dist, int is_float)
{
    double len = rtri_acc__logu(r, -1, 1);
    int k;
    for (k = 0; k < 3; k++) {
        c->dir[k] = unit[k] * len;
        c->org[k] = p[k] - unit[k] * dist;
    }
    rtri_acc__R3(is_float, c->dir);
    rtri_acc__R3(is_float, c->org);
}
static inline void rtri_acc__round_tri(int is_float, rtri_exact_case *c)
{
    rtri_acc__R3(is_float, c->v0);
    rtri_acc__R3(is_float, c->v1);
    rtri_acc__R3(is_float, c->v2);
}

static inline void rtri_acc_family_case(int family, int is_float, unsigned long long seed,
                                        unsigned long long i, rtri_acc_case *out)
{
    rtri_acc__rng r;
    rtri_exact_case *c = &out->ex;
    double zero[3] = {0, 0, 0}, p[3], u[3], n[3], w[3], e[3];
    double big = is_float ? (double)FLT_MAX : DBL_MAX;
    int k;
    r.s = seed ^ (0xA24BAED4963EE407ull * (unsigned long long)(family + 1)) ^
          (is_float ? 0x9FB21C651E98DF25ull : 0) ^ (i * 0xD6E8FEB86659FD93ull);
    (void)rtri_acc__next(&r);
    out->family = family;
    out->kind = 0;
    out->range_limited = 0;
    c->tmin = 0;
    c->tmax = HUGE_VAL;
    /* the default: a unit-cube triangle and a ray aimed at a point around it */
    rtri_acc__cube(&r, c->v0, 1, zero);
    rtri_acc__cube(&r, c->v1, 1, zero);
    rtri_acc__cube(&r, c->v2, 1, zero);
    rtri_acc__round_tri(is_float, c);
    rtri_acc__target_bary(&r, c, p);
    rtri_acc__unit(&r, u);
    switch (family) {
    default:
    case RTRI_FAM_RANDOM: {
        double dist = rtri_acc__range(&r, 0.5, 3);
        rtri_acc__aim(&r, c, p, u, dist, is_float);
        double pick = rtri_acc__uni(&r);
        if (pick < 0.25) { /* the target behind the origin: every answer is a miss */
            out->kind = 2;
            for (k = 0; k < 3; k++) c->dir[k] = -c->dir[k];
        } else if (pick < 0.5) {
            /* the target is at t ~ dist/len: an interval that may or may not contain it */
            double tt = dist / sqrt(rtri_acc__dot(c->dir, c->dir));
            out->kind = 1;
            c->tmin = rtri_acc__R(is_float, tt * rtri_acc__range(&r, 0, 1.2));
            c->tmax = rtri_acc__R(is_float, tt * rtri_acc__range(&r, 0.8, 2));
        }
        break;
    }
    case RTRI_FAM_EDGE: {
        const double *vs[3];
        int a = (int)(rtri_acc__next(&r) % 3), b = (a + 1) % 3;
        vs[0] = c->v0; vs[1] = c->v1; vs[2] = c->v2;
        out->kind = (int)(rtri_acc__next(&r) % 3);
        if (out->kind == 1) {
            /* p = A + s (B - A), every operation rounded to the working precision */
            double s = rtri_acc__R(is_float, rtri_acc__uni(&r));
            for (k = 0; k < 3; k++)
                p[k] = rtri_acc__R(is_float, vs[a][k] + rtri_acc__R(is_float, s * rtri_acc__R(is_float, vs[b][k] - vs[a][k])));
        } else
            for (k = 0; k < 3; k++) p[k] = vs[a][k];
        if (out->kind == 2) {
            /* along an axis, power-of-two length */
            int ax = (int)(rtri_acc__next(&r) % 3);
            double len = ldexp(1.0, (int)(rtri_acc__next(&r) % 5) - 2);
            double sg = (rtri_acc__next(&r) & 1) ? 1 : -1;
            for (k = 0; k < 3; k++) {
                c->dir[k] = k == ax ? sg * len : 0;
                c->org[k] = p[k] - c->dir[k];
            }
            /* the other two coordinates of org are those of p: the line passes
               exactly through the vertex, whatever the rounding of org[ax] */
            c->org[ax] = rtri_acc__R(is_float, c->org[ax]);
        } else {
            /* org around, dir = p - org in the working precision */
            double dist = rtri_acc__range(&r, 0.5, 3), len = rtri_acc__logu(&r, -1, 1);
            for (k = 0; k < 3; k++) c->org[k] = p[k] - u[k] * dist;
            rtri_acc__R3(is_float, c->org);
            for (k = 0; k < 3; k++) c->dir[k] = rtri_acc__R(is_float, (p[k] - c->org[k]) * len);
        }
        break;
    }
    case RTRI_FAM_GRAZING: {
        double alpha = rtri_acc__logu(&r, -7, -1), dist = rtri_acc__range(&r, 0.5, 3);
        double sg = (rtri_acc__next(&r) & 1) ? 1 : -1;
        for (k = 0; k < 3; k++) { e[k] = c->v1[k] - c->v0[k]; w[k] = c->v2[k] - c->v0[k]; }
        rtri_acc__cross(e, w, n);
        rtri_acc__normalize(n);
        /* w: a random in-plane unit vector */
        rtri_acc__cross(n, u, w);
        rtri_acc__normalize(w);
        for (k = 0; k < 3; k++) u[k] = cos(alpha) * w[k] + sg * sin(alpha) * n[k];
        rtri_acc__aim(&r, c, p, u, dist, is_float);
        break;
    }
    case RTRI_FAM_SCALE: {
        /* the whole range of the contract's scale (issue 11): the scene
           1e-18 ... 1e18 (float), 1e-150 ... 1e150 (double), log-uniform;
           every other case scales the direction with it */
        double lim = is_float ? 18 : 150, s = rtri_acc__logu(&r, -lim, lim), off[3];
        double dist = rtri_acc__range(&r, 0.5, 3) * s, ds = (i & 1) ? s : 1;
        for (k = 0; k < 3; k++) off[k] = s * rtri_acc__range(&r, -1, 1);
        rtri_acc__cube(&r, c->v0, s, off);
        rtri_acc__cube(&r, c->v1, s, off);
        rtri_acc__cube(&r, c->v2, s, off);
        rtri_acc__round_tri(is_float, c);
        rtri_acc__target_bary(&r, c, p);
        rtri_acc__aim(&r, c, p, u, dist, is_float);
        for (k = 0; k < 3; k++) c->dir[k] *= ds;
        rtri_acc__R3(is_float, c->dir);
        break;
    }
    case RTRI_FAM_FAR: {
        double off[3], D = rtri_acc__logu(&r, 2, 6), dist = rtri_acc__range(&r, 0.5, 3);
        rtri_acc__unit(&r, off);
        for (k = 0; k < 3; k++) off[k] *= D;
        rtri_acc__cube(&r, c->v0, 1, off);
        rtri_acc__cube(&r, c->v1, 1, off);
        rtri_acc__cube(&r, c->v2, 1, off);
        rtri_acc__round_tri(is_float, c);
        rtri_acc__target_bary(&r, c, p);
        rtri_acc__aim(&r, c, p, u, dist, is_float);
        break;
    }
    case RTRI_FAM_NEAR: {
        double h = rtri_acc__logu(&r, -6, -2), cs;
        for (k = 0; k < 3; k++) { e[k] = c->v1[k] - c->v0[k]; w[k] = c->v2[k] - c->v0[k]; }
        rtri_acc__cross(e, w, n);
        rtri_acc__normalize(n);
        cs = rtri_acc__dot(u, n);
        if (fabs(cs) < 0.3) { /* keep away from grazing: that is another family */
            for (k = 0; k < 3; k++) u[k] += (cs < 0 ? -1 : 1) * n[k];
            rtri_acc__normalize(u);
            cs = rtri_acc__dot(u, n);
        }
        rtri_acc__aim(&r, c, p, u, h / fabs(cs), is_float);
        break;
    }
    case RTRI_FAM_SLIVER: {
        double ratio = rtri_acc__logu(&r, -7, -2), L = rtri_acc__range(&r, 0.5, 1.5), dir2[3];
        out->kind = (int)(rtri_acc__next(&r) & 1);
        rtri_acc__unit(&r, w);
        rtri_acc__unit(&r, dir2);
        if (out->kind == 0) { /* needle: v1 - v0 short, v2 far */
            for (k = 0; k < 3; k++) {
                c->v1[k] = c->v0[k] + ratio * L * w[k];
                c->v2[k] = c->v0[k] + L * dir2[k];
            }
        } else { /* cap: v2 close to the middle of the long edge v0 v1 */
            rtri_acc__cross(w, dir2, n);
            rtri_acc__normalize(n);
            for (k = 0; k < 3; k++) {
                c->v1[k] = c->v0[k] + L * w[k];
                c->v2[k] = c->v0[k] + L * rtri_acc__range(&r, 0.2, 0.8) * w[k] + ratio * L * n[k];
            }
        }
        rtri_acc__round_tri(is_float, c);
        rtri_acc__target_bary(&r, c, p);
        rtri_acc__aim(&r, c, p, u, rtri_acc__range(&r, 0.5, 3), is_float);
        break;
    }
    case RTRI_FAM_DEGENERATE: {
        double dist = rtri_acc__range(&r, 0.5, 3);
        out->kind = (int)(i % 10);
        rtri_acc__aim(&r, c, p, u, dist, is_float);
        switch (out->kind) {
        case 0: /* repeated vertex */
            if (i & 16) for (k = 0; k < 3; k++) c->v2[k] = c->v0[k];
            else for (k = 0; k < 3; k++) c->v1[k] = c->v2[k];
            break;
        case 1: { /* exactly collinear: small integers times a power of two */
            double a0[3], d0[3];
            for (k = 0; k < 3; k++) {
                a0[k] = ldexp((double)(int)(rtri_acc__next(&r) % 2001) - 1000, -10);
                d0[k] = ldexp((double)(int)(rtri_acc__next(&r) % 2001) - 1000, -10);
                c->v0[k] = a0[k];
                c->v1[k] = a0[k] + 2 * d0[k];
                c->v2[k] = a0[k] + 3 * d0[k];
            }
            /* aim at the middle of the segment */
            for (k = 0; k < 3; k++) p[k] = a0[k] + d0[k];
            rtri_acc__aim(&r, c, p, u, dist, is_float);
            break;
        }
        case 2: /* all equal */
            for (k = 0; k < 3; k++) c->v1[k] = c->v2[k] = c->v0[k];
            break;
        case 3: /* zero direction */
            c->dir[0] = c->dir[1] = c->dir[2] = 0;
            if (i & 16) c->dir[1] = -0.0;
            break;
        case 4: case 5: { /* NaN or +-infinity in one of the 15 coordinates or the interval */
            int slot = (int)(rtri_acc__next(&r) % 17);
            double bad = out->kind == 4 ? (double)NAN : ((i & 32) ? -HUGE_VAL : HUGE_VAL);
            double *f[5];
            f[0] = c->org; f[1] = c->dir; f[2] = c->v0; f[3] = c->v1; f[4] = c->v2;
            if (slot < 15) f[slot / 3][slot % 3] = bad;
            else if (slot == 15) c->tmin = bad;
            else c->tmax = bad;
            break;
        }
        case 6: { /* everything subnormal (or nearly) */
            double s = is_float ? ldexp(1.0, -140) : ldexp(1.0, -1065);
            for (k = 0; k < 3; k++) {
                c->v0[k] *= s; c->v1[k] *= s; c->v2[k] *= s; c->org[k] *= s;
            }
            if (i & 16) for (k = 0; k < 3; k++) c->dir[k] *= s;
            rtri_acc__round_tri(is_float, c);
            rtri_acc__R3(is_float, c->org);
            rtri_acc__R3(is_float, c->dir);
            out->range_limited = 1;
            break;
        }
        case 7: { /* near the largest finite value: products overflow */
            double s = big * 0.25;
            for (k = 0; k < 3; k++) {
                c->v0[k] = s * (2 * c->v0[k] - 1); c->v1[k] = s * (2 * c->v1[k] - 1);
                c->v2[k] = s * (2 * c->v2[k] - 1); c->org[k] = s * rtri_acc__range(&r, -1, 1);
                if (i & 16) c->dir[k] *= s;
            }
            rtri_acc__round_tri(is_float, c);
            rtri_acc__R3(is_float, c->org);
            rtri_acc__R3(is_float, c->dir);
            out->range_limited = 1;
            break;
        }
        case 8: { /* odd intervals */
            int m = (int)(rtri_acc__next(&r) % 4);
            double tt = dist / sqrt(rtri_acc__dot(c->dir, c->dir));
            if (m == 0) { c->tmin = c->tmax = rtri_acc__R(is_float, tt); }
            else if (m == 1) { c->tmin = rtri_acc__R(is_float, 2 * tt); c->tmax = rtri_acc__R(is_float, 0.5 * tt); }
            else if (m == 2) { c->tmin = -HUGE_VAL; c->tmax = HUGE_VAL; }
            else { c->tmin = -HUGE_VAL; c->tmax = -rtri_acc__R(is_float, tt); }
            break;
        }
        case 9: { /* extreme direction lengths: t near overflow or underflow */
            double s = (i & 16) ? (is_float ? 1e-36 : 1e-300) : (is_float ? 1e36 : 1e300);
            for (k = 0; k < 3; k++) c->dir[k] *= s;
            rtri_acc__R3(is_float, c->dir);
            out->range_limited = 1;
            break;
        }
        }
        break;
    }
    }
}

#endif
