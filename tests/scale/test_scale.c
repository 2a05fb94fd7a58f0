/* test_scale.c - the contract at every scale (issue 11, part 3): the seed's
   three examples with the scene (vertices and origin) scaled by 10^k or
   2^k, the direction scaled with it or not, through every routine: scalar
   Moller, plane, watertight; the batch queries; the BVH.  Compiled once per
   precision (RTRI_TEST_PRECISION_f / _d). */
#include <float.h>
#include <math.h>
#include <string.h>

#include "rtri.h"
#include "rtri_test.h"

#if defined(RTRI_TEST_PRECISION_f)
typedef float real;
#define R(name) rtri_##name##_f
#define RT(name) rtri_##name##f
#define REAL_EPS FLT_EPSILON
#define PREC "float"
#define K10_LO -18 /* the range issue 11 asks for */
#define K10_HI 18
#define K10_END_LO -37 /* the ends of the range stated in the manual */
#define K10_END_HI 37
#ifndef K2_LO
#define K2_LO -120 /* every 2^k keeping the examples' coordinates normal */
#endif
#ifndef K2_HI
#define K2_HI 120
#endif
#else
typedef double real;
#define R(name) rtri_##name##_d
#define RT(name) rtri_##name##d
#define REAL_EPS DBL_EPSILON
#define PREC "double"
#define K10_LO -150
#define K10_HI 150
#define K10_END_LO -305
#define K10_END_HI 305
#ifndef K2_LO
#define K2_LO -1015
#endif
#ifndef K2_HI
#define K2_HI 1016
#endif
#endif

typedef RT(vec3) vec3;
typedef RT(ray) ray_t;
typedef RT(hit) hit_t;
typedef long double ld;

struct example { double v[3][3], org[3], dir[3]; };
static const struct example examples[3] = {
    {{{-2, 2, 6}, {2, 2, 6}, {0, -4, 6}}, {1, 0, 0}, {-0.2, 0, 1}},
    {{{-2, 2, 1}, {2, 2, 1}, {0, -4, 1}}, {0, 0, 0}, {0, 0, 1}},
    {{{-10, -2.3, 0}, {4.4, 20.3, 9.5}, {9.8, -10, 0}}, {0, 0, 0}, {0.68, -1.14, 1.82}},
};

/* one scaled instance, in the routine's precision */
struct inst { vec3 v[3]; ray_t ray; };

static real scaled(double x, int k, int pow10)
{
    /* 10^k: x * 10^k rounded once from long double (powl is exact enough:
       the reference below uses the rounded inputs, not 10^k) */
    if (pow10) return (real)((ld)x * powl(10.0L, (ld)k));
    return (real)ldexp(x, k); /* exact: the example's x rounded first */
}

static struct inst make(const struct example *e, int k, int dirk, int pow10)
{
    struct inst in;
    int i;
    for (i = 0; i < 3; i++)
        in.v[i] = R(vec3)(pow10 ? scaled(e->v[i][0], k, 1) : (real)ldexp((real)e->v[i][0], k),
                          pow10 ? scaled(e->v[i][1], k, 1) : (real)ldexp((real)e->v[i][1], k),
                          pow10 ? scaled(e->v[i][2], k, 1) : (real)ldexp((real)e->v[i][2], k));
    if (pow10)
        in.ray = R(ray)(R(vec3)(scaled(e->org[0], k, 1), scaled(e->org[1], k, 1), scaled(e->org[2], k, 1)),
                        R(vec3)(scaled(e->dir[0], dirk, 1), scaled(e->dir[1], dirk, 1),
                                scaled(e->dir[2], dirk, 1)));
    else
        in.ray = R(ray)(R(vec3)((real)ldexp((real)e->org[0], k), (real)ldexp((real)e->org[1], k),
                                (real)ldexp((real)e->org[2], k)),
                        R(vec3)((real)ldexp((real)e->dir[0], dirk), (real)ldexp((real)e->dir[1], dirk),
                                (real)ldexp((real)e->dir[2], dirk)));
    return in;
}

/* the exact answer for the rounded inputs, by Cramer's rule in long double
   (64-bit significand, exponents to +-16382: the triple products of every
   scale tested fit): org + t dir = v0 + u e1 + v e2 */
struct ref { ld t, u, v, p[3]; };
static ld det3(const ld a[3], const ld b[3], const ld c[3])
{
    return a[0] * (b[1] * c[2] - b[2] * c[1]) - a[1] * (b[0] * c[2] - b[2] * c[0]) +
           a[2] * (b[0] * c[1] - b[1] * c[0]);
}
static struct ref reference(const struct inst *in)
{
    ld e1[3], e2[3], s[3], nd[3], d;
    struct ref r;
    int i;
    const real *v0 = &in->v[0].x, *v1 = &in->v[1].x, *v2 = &in->v[2].x;
    const real *o = &in->ray.org.x, *dr = &in->ray.dir.x;
    for (i = 0; i < 3; i++) {
        e1[i] = (ld)v1[i] - v0[i];
        e2[i] = (ld)v2[i] - v0[i];
        s[i] = (ld)o[i] - v0[i];
        nd[i] = -(ld)dr[i];
    }
    /* u e1 + v e2 - t dir = s */
    d = det3(e1, e2, nd);
    r.u = det3(s, e2, nd) / d;
    r.v = det3(e1, s, nd) / d;
    r.t = det3(e1, e2, s) / d;
    for (i = 0; i < 3; i++) r.p[i] = (ld)o[i] + r.t * dr[i];
    return r;
}

static int plane_fn(const ray_t *ray, vec3 a, vec3 b, vec3 c, unsigned flags, hit_t *hit)
{
    RT(plane) pre;
    return R(plane_prepare)(&pre, a, b, c) && R(plane)(ray, &pre, flags, hit);
}

/* the batch and the BVH over the scaled triangle and a decoy beside it
   (shifted by 3 triangle widths in x: never hit by these rays) */
static int batch_fn(const ray_t *ray, vec3 a, vec3 b, vec3 c, int method, hit_t *hit)
{
    real xyz[18];
    const vec3 *v[3];
    RT(batch) set;
    size_t idx = 99;
    int i, ok;
    v[0] = &a; v[1] = &b; v[2] = &c;
    for (i = 0; i < 3; i++) {
        real w = (real)(8 * (fabs((double)a.x) + fabs((double)b.x) + fabs((double)c.x)));
        xyz[3 * i] = v[i]->x + w;
        xyz[3 * i + 1] = v[i]->y;
        xyz[3 * i + 2] = v[i]->z;
        xyz[9 + 3 * i] = v[i]->x;
        xyz[9 + 3 * i + 1] = v[i]->y;
        xyz[9 + 3 * i + 2] = v[i]->z;
    }
    if (R(batch_build)(&set, method == 1 ? RTRI_BATCH_PLANE : RTRI_BATCH_VERTS, xyz, 6, 0, NULL, 0,
                       2, NULL, 0) != RTRI_BATCH_OK)
        return -1;
    ok = method == 0 ? R(batch_moller)(&set, ray, 0, hit, &idx)
                     : method == 1 ? R(batch_plane)(&set, ray, 0, hit, &idx)
                                   : R(batch_watertight)(&set, ray, 0, hit, &idx);
    R(batch_free)(&set);
    if (ok && idx != 1) return -2;
    return ok;
}
static int bvh_fn(const ray_t *ray, vec3 a, vec3 b, vec3 c, hit_t *hit)
{
    real xyz[9];
    RT(bvh) bvh;
    size_t idx = 99;
    int ok;
    xyz[0] = a.x; xyz[1] = a.y; xyz[2] = a.z;
    xyz[3] = b.x; xyz[4] = b.y; xyz[5] = b.z;
    xyz[6] = c.x; xyz[7] = c.y; xyz[8] = c.z;
    if (R(bvh_build)(&bvh, xyz, 3, 0, NULL, 0, 1, 0) != RTRI_BATCH_OK) return -1;
    ok = R(bvh_intersect)(&bvh, ray, 0, hit, &idx);
    R(bvh_free)(&bvh);
    if (ok && idx != 0) return -2;
    return ok;
}

static const char *names[6] = {"moller", "plane", "watertight", "batch moller", "batch plane",
                               "batch watertight"};

/* all six answers (and the BVH's, index 6) for one instance */
static void answers(const struct inst *in, int ok[7], hit_t h[7])
{
    int m;
    ok[0] = R(moller)(&in->ray, in->v[0], in->v[1], in->v[2], 0, &h[0]);
    ok[1] = plane_fn(&in->ray, in->v[0], in->v[1], in->v[2], 0, &h[1]);
    ok[2] = R(watertight)(&in->ray, in->v[0], in->v[1], in->v[2], 0, &h[2]);
    for (m = 0; m < 3; m++) ok[3 + m] = batch_fn(&in->ray, in->v[0], in->v[1], in->v[2], m, &h[3 + m]);
    ok[6] = bvh_fn(&in->ray, in->v[0], in->v[1], in->v[2], &h[6]);
}

static int same_hit(const hit_t *a, const hit_t *b)
{
    return memcmp(&a->t, &b->t, sizeof a->t) == 0 && memcmp(&a->u, &b->u, sizeof a->u) == 0 &&
           memcmp(&a->v, &b->v, sizeof a->v) == 0 && a->front == b->front;
}

/* 10^k: every routine hits, within the tolerance, of the exact answer.
   Tolerance, relative to the scale: t, u, v are ratios of sums of at most
   6 products of rounded differences (about 20 roundings of eps/2 each, on
   terms at most 3x the result for these well-shaped examples: < 30 eps),
   t from the plane in double for float, so 64 eps of t, of 1 for u and v
   (barycentrics are scale-free), and of |org| + t|dir| for the hit point. */
static void check_pow10(int k, int dirk)
{
    int e, i, j;
    for (e = 0; e < 3; e++) {
        struct inst in = make(&examples[e], k, dirk, 1);
        struct ref r = reference(&in);
        int ok[7];
        hit_t h[7];
        answers(&in, ok, h);
        for (j = 0; j < 7; j++) {
            const char *nm = j < 6 ? names[j] : "bvh";
            ld tol = 64 * (ld)REAL_EPS;
            CHECK(ok[j] == 1, "%s %s example %d, scene 10^%d, dir 10^%d: no hit (%d)", nm, PREC,
                  e + 1, k, dirk, ok[j]);
            if (ok[j] != 1) continue;
            CHECK(fabsl(h[j].t - r.t) <= tol * r.t, "%s %s ex %d 10^%d/10^%d: t %.9Lg ref %.9Lg", nm,
                  PREC, e + 1, k, dirk, (ld)h[j].t, r.t);
            CHECK(fabsl(h[j].u - r.u) <= tol && fabsl(h[j].v - r.v) <= tol,
                  "%s %s ex %d 10^%d/10^%d: u, v %.9Lg %.9Lg ref %.9Lg %.9Lg", nm, PREC, e + 1, k,
                  dirk, (ld)h[j].u, (ld)h[j].v, r.u, r.v);
            CHECK(h[j].front == 1, "%s ex %d: front face", nm, e + 1);
            {
                vec3 p = R(hit_point)(&in.ray, &h[j]);
                const real *pp = &p.x, *o = &in.ray.org.x, *d = &in.ray.dir.x;
                for (i = 0; i < 3; i++) {
                    ld sc = fabsl((ld)o[i]) + r.t * fabsl((ld)d[i]) + fabsl(r.p[i]);
                    CHECK(fabsl(pp[i] - r.p[i]) <= tol * sc,
                          "%s %s ex %d 10^%d/10^%d: point[%d] %.9Lg ref %.9Lg", nm, PREC, e + 1, k,
                          dirk, i, (ld)pp[i], r.p[i]);
                }
            }
            /* the batch and the BVH: the scalar routine's answer, to the bit */
            if (j >= 3) {
                int s = j < 6 ? j - 3 : 2;
                CHECK(same_hit(&h[j], &h[s]), "%s %s ex %d 10^%d/10^%d: not the scalar's hit", nm,
                      PREC, e + 1, k, dirk);
            }
        }
    }
}

/* 2^k: exact scaling, so every answer is the unit scale's, to the bit,
   with t times 2^(k - dirk) */
static void check_pow2(int k, int dirk)
{
    int e, j;
    for (e = 0; e < 3; e++) {
        struct inst in1 = make(&examples[e], 0, 0, 0), in = make(&examples[e], k, dirk, 0);
        int ok1[7], ok[7];
        hit_t h1[7], h[7];
        answers(&in1, ok1, h1);
        answers(&in, ok, h);
        for (j = 0; j < 7; j++) {
            const char *nm = j < 6 ? names[j] : "bvh";
            hit_t want = h1[j];
            CHECK(ok1[j] == 1 && ok[j] == 1, "%s %s example %d, scene 2^%d, dir 2^%d: no hit (%d)",
                  nm, PREC, e + 1, k, dirk, ok[j]);
            if (ok1[j] != 1 || ok[j] != 1) continue;
            want.t = (real)ldexp(want.t, k - dirk);
            CHECK(same_hit(&h[j], &want), "%s %s ex %d 2^%d/2^%d: t %.17g u %.17g v %.17g, want %.17g %.17g %.17g",
                  nm, PREC, e + 1, k, dirk, (double)h[j].t, (double)h[j].u, (double)h[j].v,
                  (double)want.t, (double)want.u, (double)want.v);
        }
    }
}

/* past the ends: a coordinate that overflows to infinity is a miss
   (non-finite input); no answer is ever NaN or infinite */
static void check_beyond(int k, int dirk)
{
    int e, j;
    for (e = 0; e < 3; e++) {
        struct inst in = make(&examples[e], k, dirk, 1);
        int ok[7];
        hit_t h[7];
        memset(h, 0, sizeof h);
        answers(&in, ok, h);
        for (j = 0; j < 7; j++) {
            const char *nm = j < 6 ? names[j] : "bvh";
            CHECK(ok[j] == 0 || ok[j] == 1, "%s: build failed (%d)", nm, ok[j]);
            if (ok[j] == 1)
                CHECK(h[j].t - h[j].t == 0 && h[j].u - h[j].u == 0 && h[j].v - h[j].v == 0,
                      "%s %s ex %d 10^%d/10^%d: a hit with NaN or inf", nm, PREC, e + 1, k, dirk);
        }
    }
}

int main(void)
{
    int k;
    for (k = K10_LO; k <= K10_HI; k++) {
        check_pow10(k, 0); /* the scene scales, dir stays */
        check_pow10(k, k); /* dir scales with it */
        check_pow10(0, k); /* dir alone */
    }
    check_pow10(K10_END_LO, 0);
    check_pow10(K10_END_HI, 0);
    check_pow10(K10_END_LO, K10_END_LO);
    check_pow10(K10_END_HI, K10_END_HI);
    for (k = K2_LO; k <= K2_HI; k++) {
        check_pow2(k, 0);
        check_pow2(k, k);
    }
    for (k = K10_END_HI + 1; k <= K10_END_HI + 6; k++) {
        check_beyond(k, 0);
        check_beyond(k, k);
        check_beyond(-k, 0);
        check_beyond(-k, -k);
    }
    return rtri_test_summary("test_scale_" PREC);
}
