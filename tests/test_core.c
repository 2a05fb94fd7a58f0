/* test_core.c - unit tests of the three scalar routines.  This one source is
   compiled twice: with RTRI_TEST_PRECISION_f (float) and _d (double). */
#include <float.h>
#include <math.h>
#include <string.h>

#include "rtri.h"
#include "rtri_test.h"

#if defined(RTRI_TEST_PRECISION_f)
typedef float real;
#define R(name) rtri_##name##_f   /* functions */
#define RT(name) rtri_##name##f   /* types */
#define REAL_EPS FLT_EPSILON
#define REAL_MAX FLT_MAX
#define REAL_MIN FLT_MIN
#define PREC "float"
#else
typedef double real;
#define R(name) rtri_##name##_d
#define RT(name) rtri_##name##d
#define REAL_EPS DBL_EPSILON
#define REAL_MAX DBL_MAX
#define REAL_MIN DBL_MIN
#define PREC "double"
#endif

typedef RT(vec3) vec3;
typedef RT(ray) ray_t;
typedef RT(hit) hit_t;
typedef long double ld;

static vec3 V(double x, double y, double z) { return R(vec3)((real)x, (real)y, (real)z); }

/* ---- the three routines behind one signature ---- */
static int plane_adapter(const ray_t *ray, vec3 a, vec3 b, vec3 c, unsigned flags, hit_t *hit)
{
    RT(plane) tri;
    R(plane_prepare)(&tri, a, b, c); /* a degenerate triangle prepares to "never hits" */
    return R(plane)(ray, &tri, flags, hit);
}
typedef int (*routine_fn)(const ray_t *, vec3, vec3, vec3, unsigned, hit_t *);
static const struct { const char *name; routine_fn fn; } routines[] = {
    {"moller", R(moller)}, {"plane", plane_adapter}, {"watertight", R(watertight)}};
#define NROUTINES 3

static ray_t make_ray(vec3 o, vec3 d, real tmin, real tmax)
{
    ray_t r = R(ray)(o, d);
    r.tmin = tmin;
    r.tmax = tmax;
    return r;
}

/* A call that must miss: returns 0 and leaves *hit byte-for-byte untouched. */
static int sentinel_miss(routine_fn fn, const ray_t *ray, vec3 a, vec3 b, vec3 c, unsigned flags)
{
    hit_t hit, before;
    memset(&hit, 0xA5, sizeof hit);
    before = hit;
    return fn(ray, a, b, c, flags, &hit) == 0 && memcmp(&hit, &before, sizeof hit) == 0;
}

static int finite_real(real x) { return x - x == 0; }

/* A reported hit is finite with u, v >= 0 and u + v <= 1 up to one rounding. */
static int hit_is_sane(const hit_t *h)
{
    return finite_real(h->t) && finite_real(h->u) && finite_real(h->v) && h->u >= 0 &&
           h->v >= 0 && h->u + h->v <= 1 + 2 * REAL_EPS && (h->front == 0 || h->front == 1);
}

/* Independent reference: Cramer's rule in long double on the same (rounded)
   inputs, solving org + t dir = v0 + u (v1-v0) + v (v2-v0). */
typedef struct { ld t, u, v, det; int ok; } ref_t;
static ld det3(ld a[3], ld b[3], ld c[3])
{
    return a[0] * (b[1] * c[2] - b[2] * c[1]) - b[0] * (a[1] * c[2] - a[2] * c[1]) +
           c[0] * (a[1] * b[2] - a[2] * b[1]);
}
static ref_t reference(const ray_t *r, vec3 a, vec3 b, vec3 c)
{
    ld nd[3] = {-(ld)r->dir.x, -(ld)r->dir.y, -(ld)r->dir.z};
    ld e1[3] = {(ld)b.x - a.x, (ld)b.y - a.y, (ld)b.z - a.z};
    ld e2[3] = {(ld)c.x - a.x, (ld)c.y - a.y, (ld)c.z - a.z};
    ld s[3] = {(ld)r->org.x - a.x, (ld)r->org.y - a.y, (ld)r->org.z - a.z};
    ref_t out;
    out.det = det3(nd, e1, e2);
    out.ok = out.det != 0;
    out.t = out.ok ? det3(s, e1, e2) / out.det : 0;
    out.u = out.ok ? det3(nd, s, e2) / out.det : 0;
    out.v = out.ok ? det3(nd, e1, s) / out.det : 0;
    return out;
}

/* ---- 1. the seed document's three worked examples ---- */
static void test_seed_examples(void)
{
    static const double ex[3][15] = {
        /* v0, v1, v2, origin, direction */
        {-2, 2, 6, 2, 2, 6, 0, -4, 6, 1, 0, 0, -0.2, 0, 1},
        {-2, 2, 1, 2, 2, 1, 0, -4, 1, 0, 0, 0, 0, 0, 1},
        {-10, -2.3, 0, 4.4, 20.3, 9.5, 9.8, -10, 0, 0, 0, 0, 0.68, -1.14, 1.82}};
    /* the answers as the seed document prints them, to two decimals */
    static const double seed_point[3][3] = {{-0.2, 0, 6}, {0, 0, 1}, {0.67, -1.12, 1.79}};
    static const double seed_dist[3] = {6.12, 1, 2.22};
    int e, k, i;
    for (e = 0; e < 3; e++) {
        const double *x = ex[e];
        vec3 a = V(x[0], x[1], x[2]), b = V(x[3], x[4], x[5]), c = V(x[6], x[7], x[8]);
        ray_t ray = R(ray)(V(x[9], x[10], x[11]), V(x[12], x[13], x[14]));
        ref_t ref = reference(&ray, a, b, c);
        ld refp[3], refd;
        refp[0] = (ld)ray.org.x + ref.t * ray.dir.x;
        refp[1] = (ld)ray.org.y + ref.t * ray.dir.y;
        refp[2] = (ld)ray.org.z + ref.t * ray.dir.z;
        refd = ref.t * sqrtl((ld)ray.dir.x * ray.dir.x + (ld)ray.dir.y * ray.dir.y +
                             (ld)ray.dir.z * ray.dir.z);
        for (k = 0; k < NROUTINES; k++) {
            hit_t h;
            int ok = routines[k].fn(&ray, a, b, c, 0, &h);
            real pt[3], dist;
            vec3 p;
            CHECK(ok, "%s %s example %d: no hit", routines[k].name, PREC, e + 1);
            if (!ok) continue;
            p = R(hit_point)(&ray, &h);
            pt[0] = p.x; pt[1] = p.y; pt[2] = p.z;
            dist = R(hit_distance)(&ray, &h);
            CHECK(h.front == 1, "%s example %d: front face expected", routines[k].name, e + 1);
            for (i = 0; i < 3; i++) {
                /* to the two decimals the seed gives: rounding to 0.01 recovers its digits */
                CHECK(fabs(floor((double)pt[i] * 100 + 0.5) / 100 - seed_point[e][i]) < 1e-9,
                      "%s %s example %d: point[%d] = %.6f, seed says %.2f", routines[k].name,
                      PREC, e + 1, i, (double)pt[i], seed_point[e][i]);
                /* tight: t is accurate to a few dozen roundings here (cond(t) < 10 for these
                   fat, non-grazing triangles), and the point adds one rounding per coordinate */
                CHECK(fabsl(pt[i] - refp[i]) <= 64 * REAL_EPS * (fabsl(refp[i]) + fabsl(ref.t) *
                      (fabsl((ld)ray.dir.x) + fabsl((ld)ray.dir.y) + fabsl((ld)ray.dir.z)) +
                      fabsl((ld)ray.org.x) + fabsl((ld)ray.org.y) + fabsl((ld)ray.org.z)),
                      "%s %s example %d: point[%d] = %.17g, reference %.17Lg", routines[k].name,
                      PREC, e + 1, i, (double)pt[i], refp[i]);
            }
            CHECK(fabs(floor((double)dist * 100 + 0.5) / 100 - seed_dist[e]) < 1e-9,
                  "%s %s example %d: distance %.6f, seed says %.2f", routines[k].name, PREC,
                  e + 1, (double)dist, seed_dist[e]);
            /* same bound as t, plus a few roundings for the norm */
            CHECK(fabsl(dist - refd) <= 64 * REAL_EPS * refd, "%s %s example %d: distance %.17g, reference %.17Lg",
                  routines[k].name, PREC, e + 1, (double)dist, refd);
            CHECK(fabsl(h.t - ref.t) <= 64 * REAL_EPS * ref.t, "%s %s example %d: t %.17g ref %.17Lg",
                  routines[k].name, PREC, e + 1, (double)h.t, ref.t);
            CHECK(hit_is_sane(&h), "%s example %d: insane hit", routines[k].name, e + 1);
        }
    }
    /* example 1 in closed form: t = 6 exactly, point (-0.2, 0, 6), distance sqrt(37.44) */
    {
        vec3 a = V(-2, 2, 6), b = V(2, 2, 6), c = V(0, -4, 6);
        ray_t ray = R(ray)(V(1, 0, 0), V(-0.2, 0, 1));
        for (k = 0; k < NROUTINES; k++) {
            hit_t h;
            if (!routines[k].fn(&ray, a, b, c, 0, &h)) continue; /* reported above */
            /* dir.z = 1 and the plane z = 6 are exact, so t = 6 up to the routine's rounding */
            CHECK(fabs((double)h.t - 6.0) <= 8 * REAL_EPS * 6, "%s t = %.17g", routines[k].name, (double)h.t);
            /* sqrt(37.44) = 6 * sqrt(1 + 0.2^2); 0.2 is rounded to the precision first */
            CHECK(fabs((double)R(hit_distance)(&ray, &h) - 6.0 * sqrt(1.0 + (double)ray.dir.x * (double)ray.dir.x))
                      <= 16 * REAL_EPS * 6.2, "%s distance %.17g", routines[k].name,
                  (double)R(hit_distance)(&ray, &h));
        }
    }
}

/* ---- 2. edges and vertices are inside; just outside is outside ---- */
static void test_edges_vertices(void)
{
    /* binary-exact triangle and targets: every routine computes them exactly */
    static const double tri[2][9] = {{0, 0, 0, 1, 0, 0, 0, 1, 0},
                                     {2, 4, 8, 6, 4, 8, 2, 12, 8}};
    static const double bary[7][2] = {{0, 0}, {1, 0}, {0, 1}, {0.5, 0}, {0, 0.5}, {0.5, 0.5}, {0.25, 0.25}};
    int t, i, k, side;
    for (t = 0; t < 2; t++) {
        const double *x = tri[t];
        vec3 a = V(x[0], x[1], x[2]), b = V(x[3], x[4], x[5]), c = V(x[6], x[7], x[8]);
        for (i = 0; i < 7; i++) {
            double u = bary[i][0], v = bary[i][1];
            double px = x[0] + u * (x[3] - x[0]) + v * (x[6] - x[0]);
            double py = x[1] + u * (x[4] - x[1]) + v * (x[7] - x[1]);
            double pz = x[2];
            for (side = 0; side < 2; side++) {
                double dz = side ? 1 : -1;
                ray_t ray = R(ray)(V(px, py, pz - 4 * dz), V(0, 0, dz));
                for (k = 0; k < NROUTINES; k++) {
                    hit_t h;
                    int ok = routines[k].fn(&ray, a, b, c, 0, &h);
                    CHECK(ok, "%s %s: tri %d target (%g,%g) side %d must hit", routines[k].name, PREC, t, u, v, side);
                    if (!ok) continue;
                    CHECK(h.t == 4 && h.u == (real)u && h.v == (real)v,
                          "%s: t=%g u=%g v=%g expected 4 %g %g", routines[k].name, (double)h.t,
                          (double)h.u, (double)h.v, u, v);
                    /* n = (0,0,+); dir.z > 0 is the back face */
                    CHECK(h.front == (dz < 0), "%s front=%d dz=%g", routines[k].name, h.front, dz);
                }
            }
        }
        /* just outside each edge (by 1e-3 of the edge length) misses, just inside hits */
        for (i = 0; i < 6; i++) {
            static const double off[6][2] = {{0.3, -1e-3}, {-1e-3, 0.3}, {0.5005, 0.5005},
                                             {0.3, 1e-3}, {1e-3, 0.3}, {0.4995, 0.4995}};
            double u = off[i][0], v = off[i][1];
            double px = x[0] + u * (x[3] - x[0]) + v * (x[6] - x[0]);
            double py = x[1] + u * (x[4] - x[1]) + v * (x[7] - x[1]);
            ray_t ray = R(ray)(V(px, py, x[2] + 3), V(0, 0, -1));
            for (k = 0; k < NROUTINES; k++) {
                if (i < 3) {
                    CHECK(sentinel_miss(routines[k].fn, &ray, a, b, c, 0), "%s: (%g,%g) is outside",
                          routines[k].name, u, v);
                } else {
                    hit_t h;
                    CHECK(routines[k].fn(&ray, a, b, c, 0, &h), "%s: (%g,%g) is inside", routines[k].name, u, v);
                }
            }
        }
    }
}

/* ---- 3. interval, behind the origin, culling, parallel ---- */
static void test_interval_culling_parallel(void)
{
    vec3 a = V(-2, 2, 1), b = V(2, 2, 1), c = V(0, -4, 1); /* seed example 2: t = 1 exactly */
    vec3 o = V(0, 0, 0), d = V(0, 0, 1);
    int k;
    for (k = 0; k < NROUTINES; k++) {
        routine_fn fn = routines[k].fn;
        const char *nm = routines[k].name;
        ray_t r;
        hit_t h;
        r = make_ray(o, d, 0, 1);
        CHECK(sentinel_miss(fn, &r, a, b, c, 0), "%s: t == tmax is outside (strict)", nm);
        r = make_ray(o, d, 0, (real)1.0001);
        CHECK(fn(&r, a, b, c, 0, &h) && h.t == 1, "%s: tmax just above t", nm);
        r = make_ray(o, d, 1, R(ray)(o, d).tmax);
        CHECK(sentinel_miss(fn, &r, a, b, c, 0), "%s: t == tmin is outside (strict)", nm);
        r = make_ray(o, d, (real)0.9999, 2);
        CHECK(fn(&r, a, b, c, 0, &h), "%s: tmin just below t", nm);
        r = make_ray(o, d, 0, (real)0.5);
        CHECK(sentinel_miss(fn, &r, a, b, c, 0), "%s: t beyond tmax", nm);
        r = make_ray(o, d, -10, 10);
        CHECK(fn(&r, a, b, c, 0, &h) && h.t == 1, "%s: negative tmin allowed", nm);
        /* behind the origin */
        r = R(ray)(V(0, 0, 2), d);
        CHECK(sentinel_miss(fn, &r, a, b, c, 0), "%s: triangle behind the origin", nm);
        r = R(ray)(o, V(0, 0, -1));
        CHECK(sentinel_miss(fn, &r, a, b, c, 0), "%s: ray pointing away", nm);
        /* n = (4,0,0)x(2,-6,0) = (0,0,-24): dir +z hits the front face */
        r = R(ray)(o, d);
        CHECK(fn(&r, a, b, c, 0, &h) && h.front == 1, "%s: front face", nm);
        CHECK(fn(&r, a, b, c, RTRI_CULL_BACK, &h) && h.front == 1, "%s: cull back keeps front", nm);
        CHECK(sentinel_miss(fn, &r, a, b, c, RTRI_CULL_FRONT), "%s: cull front", nm);
        CHECK(fn(&r, a, c, b, 0, &h) && h.front == 0, "%s: reversed winding is the back face", nm);
        CHECK(sentinel_miss(fn, &r, a, c, b, RTRI_CULL_BACK), "%s: cull back", nm);
        CHECK(fn(&r, a, c, b, RTRI_CULL_FRONT, &h) && h.front == 0, "%s: cull front keeps back", nm);
        CHECK(sentinel_miss(fn, &r, a, c, b, RTRI_CULL_BACK | RTRI_CULL_FRONT), "%s: cull both", nm);
        /* parallel: above the plane, and inside the plane */
        r = R(ray)(V(-5, 0, 0.5), V(1, 0, 0));
        CHECK(sentinel_miss(fn, &r, a, b, c, 0), "%s: parallel above the plane", nm);
        r = R(ray)(V(-5, 0, 1), V(1, 0, 0));
        CHECK(sentinel_miss(fn, &r, a, b, c, 0), "%s: parallel inside the plane", nm);
        /* origin exactly on the triangle: t = 0 is not > tmin = 0 */
        r = R(ray)(V(0, 0, 1), V(0.3, 0.2, 1));
        CHECK(sentinel_miss(fn, &r, a, b, c, 0), "%s: origin on the triangle", nm);
        r = R(ray)(a, V(0.3, 0.2, 1));
        CHECK(sentinel_miss(fn, &r, a, b, c, 0), "%s: origin at a vertex", nm);
    }
}

/* ---- 4. degenerate triangles and non-finite input ---- */
static void test_degenerate_nonfinite(void)
{
    vec3 a = V(-2, 2, 1), b = V(2, 2, 1), c = V(0, -4, 1);
    static const double rays[4][6] = {{0, 0, 0, 0, 0, 1}, {0.1, 0.2, -3, 0.01, 0.02, 1},
                                      {0.5, 0, 0, 0, 0, 1}, {1, 1, -1, 0, -1, 1}};
    int k, i, j, w;
    for (k = 0; k < NROUTINES; k++) {
        routine_fn fn = routines[k].fn;
        const char *nm = routines[k].name;
        for (i = 0; i < 4; i++) {
            ray_t r = R(ray)(V(rays[i][0], rays[i][1], rays[i][2]), V(rays[i][3], rays[i][4], rays[i][5]));
            /* repeated vertices, all equal, exactly collinear (x axis and a diagonal) */
            CHECK(sentinel_miss(fn, &r, a, a, c, 0), "%s: v0 == v1", nm);
            CHECK(sentinel_miss(fn, &r, a, b, a, 0), "%s: v0 == v2", nm);
            CHECK(sentinel_miss(fn, &r, a, b, b, 0), "%s: v1 == v2 (ray %d)", nm, i);
            CHECK(sentinel_miss(fn, &r, a, a, a, 0), "%s: all equal", nm);
            CHECK(sentinel_miss(fn, &r, V(-1, 0, 1), V(0.5, 0, 1), V(3, 0, 1), 0), "%s: collinear on x (ray %d)", nm, i);
            CHECK(sentinel_miss(fn, &r, V(-1, -1, 0), V(1, 1, 2), V(2, 2, 3), 0), "%s: collinear diagonal (ray %d)", nm, i);
        }
        /* a zero direction */
        {
            ray_t r = R(ray)(V(0, 0, 0), V(0, 0, 0));
            CHECK(sentinel_miss(fn, &r, a, b, c, 0), "%s: zero direction", nm);
        }
        /* every input NaN or infinite, one at a time, on a case that hits */
        for (w = 0; w < 3; w++) {
            real bad = w == 0 ? (real)NAN : (w == 1 ? (real)INFINITY : -(real)INFINITY);
            for (j = 0; j < 17; j++) {
                vec3 vv[3];
                ray_t r = R(ray)(V(0.1, 0.2, 0), V(0.05, -0.1, 1));
                real *slot;
                int expect_hit = 0;
                vv[0] = a; vv[1] = b; vv[2] = c;
                if (j < 9) slot = j % 3 == 0 ? &vv[j / 3].x : (j % 3 == 1 ? &vv[j / 3].y : &vv[j / 3].z);
                else if (j < 12) slot = j == 9 ? &r.org.x : (j == 10 ? &r.org.y : &r.org.z);
                else if (j < 15) slot = j == 12 ? &r.dir.x : (j == 13 ? &r.dir.y : &r.dir.z);
                else if (j == 15) { slot = &r.tmin; expect_hit = w == 2; } /* tmin = -inf is valid */
                else { slot = &r.tmax; expect_hit = w == 1; }              /* tmax = +inf is valid */
                *slot = bad;
                if (expect_hit) {
                    hit_t h;
                    CHECK(fn(&r, vv[0], vv[1], vv[2], 0, &h) && hit_is_sane(&h), "%s: input %d = %g must still hit", nm, j, (double)bad);
                } else {
                    CHECK(sentinel_miss(fn, &r, vv[0], vv[1], vv[2], 0), "%s: input %d = %g must miss", nm, j, (double)bad);
                }
            }
        }
        /* near the overflow threshold and in the denormal range: no NaN or infinite hit */
        for (i = 0; i < 2; i++) {
            real s = i == 0 ? REAL_MAX / 8 : REAL_MIN * 64 * REAL_EPS; /* huge, or denormal */
            vec3 A = R(vec3)(-2 * s, 2 * s, s), B = R(vec3)(2 * s, 2 * s, s), C = R(vec3)(0, -4 * s, s);
            ray_t r = R(ray)(R(vec3)(0, 0, 0), V(0, 0, 1));
            hit_t h;
            if (fn(&r, A, B, C, 0, &h))
                CHECK(hit_is_sane(&h), "%s: scale %g gives t=%g u=%g v=%g", nm, (double)s, (double)h.t, (double)h.u, (double)h.v);
            r = R(ray)(R(vec3)(-REAL_MAX, 0, 0), R(vec3)(REAL_MAX, 0, REAL_MAX));
            /* a miss is fine; a hit must be sane */
            if (fn(&r, A, B, C, 0, &h))
                CHECK(hit_is_sane(&h), "%s: huge ray gives t=%g", nm, (double)h.t);
        }
    }
    /* prepare reports degenerate and non-finite triangles */
    {
        RT(plane) tri;
        CHECK(R(plane_prepare)(&tri, a, b, c) == 1, "prepare: a good triangle");
        CHECK(R(plane_prepare)(&tri, a, a, c) == 0, "prepare: repeated vertex");
        CHECK(R(plane_prepare)(&tri, V(-1, -1, 0), V(1, 1, 2), V(2, 2, 3)) == 0, "prepare: collinear");
        CHECK(R(plane_prepare)(&tri, a, b, V(0, NAN, 1)) == 0, "prepare: NaN");
        CHECK(R(plane_prepare)(&tri, a, b, V(0, INFINITY, 1)) == 0, "prepare: infinity");
    }
}

/* ---- 5. random well-conditioned cases: routines, reference and precisions agree ---- */
static void test_random_agreement(void)
{
    rtri_test_rng rng = {12345};
    int n, k, hits = 0, misses = 0, cases = 0;
    for (n = 0; n < 4000; n++) {
        double P[3][3], b0, b1, b2, e1[3], e2[3], nrm[3], area2, lmax = 0, q[3], dir[3], org[3], dist, dn, cosang;
        int i, inside;
        vec3 a, b, c;
        ray_t ray;
        ref_t ref;
        for (i = 0; i < 9; i++) P[i / 3][i % 3] = rtri_test_uniform(&rng) * 2 - 1;
        for (i = 0; i < 3; i++) { e1[i] = P[1][i] - P[0][i]; e2[i] = P[2][i] - P[0][i]; }
        nrm[0] = e1[1] * e2[2] - e1[2] * e2[1];
        nrm[1] = e1[2] * e2[0] - e1[0] * e2[2];
        nrm[2] = e1[0] * e2[1] - e1[1] * e2[0];
        area2 = sqrt(nrm[0] * nrm[0] + nrm[1] * nrm[1] + nrm[2] * nrm[2]);
        for (i = 0; i < 3; i++) {
            double l = 0;
            int j;
            for (j = 0; j < 3; j++) l += (P[(i + 1) % 3][j] - P[i][j]) * (P[(i + 1) % 3][j] - P[i][j]);
            if (l > lmax) lmax = l;
        }
        if (area2 < 0.2 * lmax) continue; /* keep fat triangles only */
        /* a target point with barycentric margin >= 0.02 inside or outside */
        b1 = rtri_test_uniform(&rng) * 1.4 - 0.2;
        b2 = rtri_test_uniform(&rng) * 1.4 - 0.2;
        b0 = 1 - b1 - b2;
        {
            double m = b0 < b1 ? (b0 < b2 ? b0 : b2) : (b1 < b2 ? b1 : b2);
            if (fabs(m) < 0.02) continue;
            inside = m > 0;
        }
        for (i = 0; i < 3; i++) q[i] = b0 * P[0][i] + b1 * P[1][i] + b2 * P[2][i];
        /* a direction at least 0.2 in cosine from the plane, origin 0.5 .. 2 away */
        for (i = 0; i < 3; i++) dir[i] = rtri_test_uniform(&rng) * 2 - 1;
        dn = sqrt(dir[0] * dir[0] + dir[1] * dir[1] + dir[2] * dir[2]);
        cosang = (dir[0] * nrm[0] + dir[1] * nrm[1] + dir[2] * nrm[2]) / (dn * area2);
        if (fabs(cosang) < 0.2 || dn < 0.1) continue;
        dist = 0.5 + 1.5 * rtri_test_uniform(&rng);
        for (i = 0; i < 3; i++) org[i] = q[i] - dir[i] / dn * dist;
        if (rtri_test_uniform(&rng) < 0.2) for (i = 0; i < 3; i++) dir[i] = -dir[i]; /* target behind */
        a = V(P[0][0], P[0][1], P[0][2]); b = V(P[1][0], P[1][1], P[1][2]); c = V(P[2][0], P[2][1], P[2][2]);
        ray = R(ray)(V(org[0], org[1], org[2]), V(dir[0] * 3, dir[1] * 3, dir[2] * 3)); /* |dir| != 1 */
        ref = reference(&ray, a, b, c);
        cases++;
        {
            int expect = inside && ref.t > 0;
            int front = (ld)ray.dir.x * ((ld)(b.y - a.y) * (c.z - a.z) - (ld)(b.z - a.z) * (c.y - a.y)) +
                        (ld)ray.dir.y * ((ld)(b.z - a.z) * (c.x - a.x) - (ld)(b.x - a.x) * (c.z - a.z)) +
                        (ld)ray.dir.z * ((ld)(b.x - a.x) * (c.y - a.y) - (ld)(b.y - a.y) * (c.x - a.x)) < 0;
            hit_t hk[NROUTINES];
            if (expect) hits++; else misses++;
            for (k = 0; k < NROUTINES; k++) {
                int ok = routines[k].fn(&ray, a, b, c, 0, &hk[k]);
                CHECK(ok == expect, "%s %s case %d: got %d expected %d", routines[k].name, PREC, n, ok, expect);
                if (!ok || !expect) continue;
                CHECK(hit_is_sane(&hk[k]), "%s case %d insane", routines[k].name, n);
                CHECK(hk[k].front == front, "%s case %d: front %d expected %d", routines[k].name, n, hk[k].front, front);
                /* cond(t) <= ~40 here (cos >= 0.2, origin >= 0.5 away in a scene of size 2),
                   times at most ~25 roundings in any routine */
                CHECK(fabsl(hk[k].t - ref.t) <= 1024 * REAL_EPS * ref.t, "%s case %d: t %.17g ref %.17Lg",
                      routines[k].name, n, (double)hk[k].t, ref.t);
                /* u, v are area ratios: fat triangles (area >= 0.1 longest edge^2) and the
                   same cosine filter bound their condition number by ~100, times ~25 roundings */
                CHECK(fabsl(hk[k].u - ref.u) <= 4096 * REAL_EPS && fabsl(hk[k].v - ref.v) <= 4096 * REAL_EPS,
                      "%s case %d: u %g v %g ref %Lg %Lg", routines[k].name, n, (double)hk[k].u,
                      (double)hk[k].v, ref.u, ref.v);
            }
            /* float and double agree: the other precision on the same (rounded) input */
            {
                rtri_rayd rd = rtri_ray_d(rtri_vec3_d(ray.org.x, ray.org.y, ray.org.z),
                                          rtri_vec3_d(ray.dir.x, ray.dir.y, ray.dir.z));
                rtri_rayf rf = rtri_ray_f(rtri_vec3_f((float)ray.org.x, (float)ray.org.y, (float)ray.org.z),
                                          rtri_vec3_f((float)ray.dir.x, (float)ray.dir.y, (float)ray.dir.z));
                rtri_vec3d ad = rtri_vec3_d(a.x, a.y, a.z), bd = rtri_vec3_d(b.x, b.y, b.z), cd = rtri_vec3_d(c.x, c.y, c.z);
                rtri_vec3f af = rtri_vec3_f((float)a.x, (float)a.y, (float)a.z), bf = rtri_vec3_f((float)b.x, (float)b.y, (float)b.z),
                           cf = rtri_vec3_f((float)c.x, (float)c.y, (float)c.z);
                rtri_hitd hd = {0, 0, 0, 0};
                rtri_hitf hf = {0, 0, 0, 0};
                int okd = rtri_watertight_d(&rd, ad, bd, cd, 0, &hd);
                int okf = rtri_watertight_f(&rf, af, bf, cf, 0, &hf);
                CHECK(okd == okf && okd == expect, "case %d: float %d double %d expected %d", n, okf, okd, expect);
                /* both within their t bound above of the same t, after float rounding of the input
                   (cond(t) <= 40 times one float rounding of each input) */
                if (okd && okf)
                    CHECK(fabs((double)hf.t - hd.t) <= 2048 * FLT_EPSILON * hd.t, "case %d: t float %.9g double %.17g", n, (double)hf.t, hd.t);
            }
        }
    }
    CHECK(cases > 1000 && hits > 200 && misses > 200, "enough cases: %d (%d hits, %d misses)", cases, hits, misses);
}

/* ---- 6. watertight: t is accepted only when the exact t exceeds tmin ---- */
/* Restarting a ray at its own computed hit point puts the origin within
   rounding of the plane, on either side.  Where the exact t is <= 0 (the
   origin is already past the plane) the watertight test must miss; where it
   is positive, a hit is legitimate (offset the origin to avoid it). */
static void test_watertight_conservative_t(void)
{
    rtri_test_rng rng = {777};
    int n, i, behind = 0, total = 0, wrong = 0, moller_wrong = 0;
    for (n = 0; n < 4000; n++) {
        double P[9], o[3], d[3];
        vec3 a, b, c;
        ray_t ray, ray2;
        hit_t h, h2;
        ref_t ref2;
        for (i = 0; i < 9; i++) P[i] = rtri_test_uniform(&rng) * 2 - 1;
        for (i = 0; i < 3; i++) { o[i] = rtri_test_uniform(&rng) * 6 - 3; d[i] = (P[i] + P[3 + i] + P[6 + i]) / 3 - o[i]; }
        a = V(P[0], P[1], P[2]); b = V(P[3], P[4], P[5]); c = V(P[6], P[7], P[8]);
        ray = R(ray)(V(o[0], o[1], o[2]), V(d[0], d[1], d[2]));
        if (!R(watertight)(&ray, a, b, c, 0, &h)) continue;
        ray2 = R(ray)(R(hit_point)(&ray, &h), ray.dir);
        ref2 = reference(&ray2, a, b, c);
        total++;
        if (ref2.t > 0) continue;
        behind++; /* the exact intersection is at or behind the new origin */
        if (R(watertight)(&ray2, a, b, c, 0, &h2)) wrong++;
        if (R(moller)(&ray2, a, b, c, 0, &h2)) moller_wrong++;
    }
    CHECK(total > 1000 && behind > 100, "enough cases: %d hits, %d restarted behind", total, behind);
    CHECK(wrong == 0, "watertight: %d of %d restarted rays hit behind their origin", wrong, behind);
    printf("restarted behind the surface: %d rays; Moller-Trumbore hits %d of them, watertight %d\n",
           behind, moller_wrong, wrong);
}

int main(void)
{
    test_seed_examples();
    test_edges_vertices();
    test_interval_culling_parallel();
    test_degenerate_nonfinite();
    test_random_agreement();
    test_watertight_conservative_t();
    return rtri_test_summary("test_core_" PREC);
}
