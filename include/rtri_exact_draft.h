/* rtri_exact_draft.h - exact predicates, point-in-mesh and mesh check for
   rtri (issue 11).  A draft to be pasted into rtri.h; include rtri.h first.
   C99 and C++11, depends only on the C standard library.

   ---- manual text (for rtri.h's manual) ----------------------------------

   POINT IN MESH: INSIDE, OUTSIDE, ON THE SURFACE
     int rtri_inside_brute_d(const double *verts, size_t nverts,
                             const unsigned *idx, size_t ntris,
                             const double p[3]);
     int rtri_inside_brute_f(const float *verts, size_t nverts,
                             const unsigned *idx, size_t ntris,
                             const float p[3]);
       verts: x, y, z per vertex (packed); idx: three indices per triangle
       (packed), or NULL for a soup (triangle j = vertices 3j, 3j+1, 3j+2).
       Returns 1 when p is inside, 0 outside, RTRI_ON_SURFACE (2) when p
       lies exactly on a triangle (its interior, an edge or a vertex), and
       RTRI_INSIDE_EINPUT (-1) for an index >= nverts or a non-finite p or
       vertex.  Exact for every finite input (float vertices convert to
       double exactly): the answer is never wrong, however close p is to the
       surface.  Brute force, O(ntris): the reference for the BVH query.
     int rtri_winding_brute_d(..., const double p[3], int *winding);
     int rtri_winding_brute_f(..., const float p[3], int *winding);
       The same return value, and *winding = the winding number of the
       surface around p (when the return value is 0 or 1).

     The rule.  Both count the crossings of the ray p + t*(1,0,0), t > 0,
     with the triangles.  A crossing is back-facing when the ray passes
     from the triangle's back side to its front side (it sees the back
     face: dot(dir, (v1-v0) x (v2-v0)) > 0), front-facing otherwise; winding = back-facing minus front-facing
     crossings (+1 inside a closed mesh whose normals point outwards, -1
     inside one whose normals point inwards), inside = the crossing count is
     odd.  A ray through an edge or a vertex is decided by symbolic
     perturbation: p is moved by (0, e, e^2) for an infinitely small e > 0,
     so the ray meets no edge and no vertex.  In practice an edge function
     (v - u) x (p - u) in the (y, z) plane that is exactly zero takes the
     sign fixed by the edge's two endpoints alone: that of z(u) - z(v), or
     when it is 0 of y(v) - y(u) (0 only for an edge parallel to the ray),
     opposite for the two directions of the edge.  So a point on an edge
     shared by two consistently oriented triangles belongs to exactly one of
     them, a vertex to exactly one triangle of each sheet of its fan, and a
     triangle parallel to the ray or of zero area is never crossed.  Every sign (the three edge functions and the side of
     the plane) comes from an exact orientation predicate.
     What it means:
       - closed mesh (every edge used by an even number of triangles, see
         rtri_mesh_check): the parity is the even-odd inside, exact for
         every p not on the surface, whatever the mesh's zero-area or
         self-intersecting triangles;
       - closed and consistently oriented (every edge used equally often in
         both directions): the winding number is exact too; nonzero
         winding = inside by the nonzero rule, which also answers sensibly
         for overlapping closed parts (a union of meshes);
       - open mesh (boundary edges): both answers depend on the ray; the
         even-odd answer is that of this ray (along +x) only, the winding
         number is the signed count of sheets crossed.  Neither is an
         inside in any geometric sense; repair the mesh or use a
         generalized winding number.

   EXACT PREDICATES (private, for the BVH and the watertight tie-break)
     int rtri__orient2d(double ax, double ay, double bx, double by,
                        double cx, double cy);
       the exact sign (-1, 0, +1) of (a - c) x (b - c): +1 when a, b, c turn
       counterclockwise.
     int rtri__orient3d(const double a[3], const double b[3],
                        const double c[3], const double d[3]);
       the exact sign of det[a - d; b - d; c - d] = (a - d).((b-a) x (c-a)):
       +1 when d lies behind the plane of a, b, c (on the side opposite to
       the normal (b-a) x (c-a)).
     Both are exact for all finite doubles (subnormals, 1e-300 next to
     1e300 included).  A floating-point evaluation with a proven error
     bound answers almost every call; when the sign is in doubt the
     determinant is summed exactly as a floating-point expansion (two-sum,
     two-product), after scaling the coordinates by a power of two into a
     range where no product can overflow or underflow; the rare inputs
     whose exponents span too much for that (more than about 640 binades in
     3D) are summed as expansions of (double, exponent) pairs.  No
     allocation, no global state.
     int rtri__cross_axis_d(const double p[3], int axis, const double a[3],
                            const double b[3], const double c[3]);
       one triangle against the ray p + t*e_axis, t > 0 (axis 0, 1, 2; the
       perturbation is along the next two axes, cyclically): 0 no crossing,
       +1 a back-facing crossing, -1 a front-facing one (the winding
       contribution), RTRI_ON_SURFACE when p lies on the closed triangle.
     int rtri__cross_bbox_d(const double p[3], int axis, const double a[3],
                            const double b[3], const double c[3]);
       0 when the triangle can neither be crossed by that ray nor hold p
       (p outside the triangle's box in the two other axes, or beyond its
       far end along the axis): exact comparisons, for a BVH leaf to call
       before rtri__cross_axis_d.  _f forms take floats.

   MESH CHECK
     size_t rtri_mesh_check_bytes(size_t ntris);
     int rtri_mesh_check(const unsigned *idx, size_t istride, size_t ntris,
                         size_t nverts, void *mem, size_t mem_bytes,
                         rtri_mesh_report *rep);
       Sorts the triangles' edges (heapsort, O(n log n), no recursion) and
       reports in *rep: edges (distinct undirected edges), boundary_edges
       (used by one triangle), nonmanifold_edges (three or more),
       inconsistent_edges (two triangles using it in the same direction),
       odd_edges (an odd number of uses), unbalanced_edges (not equally often
       in both directions), degenerate_tris (two equal indices: skipped, they
       bound nothing), closed (1: every edge used exactly twice, once in each
       direction: a closed, consistently oriented 2-manifold), parity_ok
       (odd_edges == 0: the even-odd answer is exact) and winding_ok
       (unbalanced_edges == 0: the winding number is exact).  The check is
       combinatorial: it does not look at coordinates.  Triangle j's indices
       are at byte offset j*istride of idx (0: packed).  mem NULL: memory
       from RTRI_MALLOC, freed before returning; otherwise a caller buffer
       (any alignment) of rtri_mesh_check_bytes(ntris) bytes (36 per
       triangle).  Returns RTRI_MESH_OK (0), RTRI_MESH_EARG (NULL idx or rep,
       bad stride, size overflow), RTRI_MESH_EINDEX (an index >= nverts),
       RTRI_MESH_ENOMEM or RTRI_MESH_ESPACE.

   ---- end of manual text -------------------------------------------------
*/
#ifndef RTRI_EXACT_DRAFT_H
#define RTRI_EXACT_DRAFT_H

#ifndef RTRI_H
#error "include rtri.h before rtri_exact_draft.h"
#endif

#include <float.h>
#include <math.h>
#include <stddef.h>
#include <stdint.h>
#if !defined(RTRI_MALLOC) && !defined(RTRI_FREE)
#include <stdlib.h>
#define RTRI_MALLOC(n) malloc(n)
#define RTRI_FREE(p) free(p)
#endif

#ifdef __cplusplus
#define RTRI__XCAST(T, x) static_cast<T>(x)
#define RTRI__XPCAST(T, x) reinterpret_cast<T>(x)
#else
#define RTRI__XCAST(T, x) ((T)(x))
#define RTRI__XPCAST(T, x) ((T)(x))
#endif

#define RTRI_ON_SURFACE 2
#define RTRI_INSIDE_EINPUT -1

/* ---- error-free transformations ---- */

/* x + y = a + b exactly, x = fl(a + b) (Knuth; any order of magnitudes, no
   overflow assumed) */
RTRI_DEF void rtri__two_sum(double a, double b, double *x, double *y)
{
    double s = a + b;
    double bv = s - a;
    double av = s - bv;
    *x = s;
    *y = (a - av) + (b - bv);
}

/* x + y = a * b exactly, x = fl(a * b), when the product neither overflows
   nor has bits below 2^-1074 (the callers guarantee it).  With a hardware
   FMA the error is one fma; else Dekker's split, because a software fma()
   is a slow library call.  Contraction into FMA needs the instruction, so
   where Dekker's split is compiled no compiler can fuse split * a - a
   (which would break the split); its other products are exact, so fusing
   them would change nothing anyway.  (clang defines __FMA__ but not
   __FP_FAST_FMA.) */
#if defined(FP_FAST_FMA) || defined(__FP_FAST_FMA) || defined(__FMA__) || \
    defined(__ARM_FEATURE_FMA)
#define RTRI__EXACT_FMA 1
#else
#define RTRI__EXACT_FMA 0
#endif
RTRI_DEF void rtri__two_prod(double a, double b, double *x, double *y)
{
#if RTRI__EXACT_FMA
    double p = a * b;
    *x = p;
    *y = fma(a, b, -p);
#else
    const double split = 134217729.0; /* 2^27 + 1 */
    double p = a * b;
    double ca = split * a, cb = split * b;
    double ahi = ca - (ca - a), bhi = cb - (cb - b);
    double alo = a - ahi, blo = b - bhi;
    *x = p;
    *y = ((ahi * bhi - p) + ahi * blo + alo * bhi) + alo * blo;
#endif
}

/* e[0..n): a nonoverlapping expansion, increasing magnitude, no zeros.
   Adds b exactly (Shewchuk's Grow-Expansion with zero elimination), in
   place; returns the new length (at most n + 1). */
RTRI_DEF int rtri__grow(double *e, int n, double b)
{
    double q = b, h;
    int i, k = 0;
    for (i = 0; i < n; i++) {
        rtri__two_sum(q, e[i], &q, &h);
        if (h != 0.0) e[k++] = h;
    }
    if (q != 0.0) e[k++] = q;
    return k;
}

/* adds x*y exactly to the expansion */
RTRI_DEF int rtri__grow_prod2(double *e, int n, double x, double y)
{
    double h, l;
    rtri__two_prod(x, y, &h, &l);
    n = rtri__grow(e, n, l);
    return rtri__grow(e, n, h);
}

/* adds x*y*z exactly to the expansion */
RTRI_DEF int rtri__grow_prod3(double *e, int n, double x, double y, double z)
{
    double h, l, h1, l1, h2, l2;
    rtri__two_prod(x, y, &h, &l);
    rtri__two_prod(h, z, &h1, &l1);
    rtri__two_prod(l, z, &h2, &l2);
    n = rtri__grow(e, n, l2);
    n = rtri__grow(e, n, l1);
    n = rtri__grow(e, n, h2);
    return rtri__grow(e, n, h1);
}

/* adds s * det[p; q; r] (s = +1 or -1) exactly: six triple products */
RTRI_DEF int rtri__grow_det3(double *e, int n, double s, const double *p,
                             const double *q, const double *r)
{
    n = rtri__grow_prod3(e, n, s * p[0], q[1], r[2]);
    n = rtri__grow_prod3(e, n, -s * p[0], q[2], r[1]);
    n = rtri__grow_prod3(e, n, -s * p[1], q[0], r[2]);
    n = rtri__grow_prod3(e, n, s * p[1], q[2], r[0]);
    n = rtri__grow_prod3(e, n, s * p[2], q[0], r[1]);
    return rtri__grow_prod3(e, n, -s * p[2], q[1], r[0]);
}

RTRI_DEF int rtri__expansion_sign(const double *e, int n)
{
    /* nonoverlapping: the largest component outweighs all the others */
    if (n == 0) return 0;
    return e[n - 1] > 0.0 ? 1 : -1;
}

/* ---- wide expansions: components m * 2^e with an int exponent ----
   For inputs whose exponents span more than a double's products can hold
   (1e-300 next to 1e300): the same algorithms with an unbounded exponent. */

typedef struct rtri__wide {
    double m; /* 0, or 0.5 <= |m| < 1 */
    int e;
} rtri__wide;

RTRI_DEF rtri__wide rtri__wide_make(double x, int e)
{
    rtri__wide w;
    int k = 0;
    w.m = frexp(x, &k);
    w.e = x == 0.0 ? 0 : e + k;
    return w;
}

/* the exact two-sum of an unbounded exponent range: both are brought into
   a frame where the larger is in [0.5, 1); a smaller one more than 1000
   binades below is already its error term (it lies below half an ulp of
   the larger: x = a, y = b is what round-to-nearest two-sum returns) */
RTRI_DEF void rtri__wide_two_sum(rtri__wide a, rtri__wide b, rtri__wide *x,
                                 rtri__wide *y)
{
    rtri__wide big = a, small = b;
    double s, t;
    if (b.m == 0.0) {
        *x = a;
        *y = b;
        return;
    }
    if (a.m == 0.0) {
        *x = b;
        *y = a;
        return;
    }
    if (b.e > a.e) {
        big = b;
        small = a;
    }
    if (big.e - small.e > 1000) {
        *x = big;
        *y = small;
        return;
    }
    /* ldexp is exact: the scaled smaller has |m| >= 2^-1001, bits >= 2^-1054 */
    rtri__two_sum(big.m, ldexp(small.m, small.e - big.e), &s, &t);
    *x = rtri__wide_make(s, big.e);
    *y = rtri__wide_make(t, big.e);
}

RTRI_DEF int rtri__wide_grow(rtri__wide *e, int n, rtri__wide b)
{
    rtri__wide q = b, h;
    int i, k = 0;
    for (i = 0; i < n; i++) {
        rtri__wide_two_sum(q, e[i], &q, &h);
        if (h.m != 0.0) e[k++] = h;
    }
    if (q.m != 0.0) e[k++] = q;
    return k;
}

/* adds s * x * y (* z when z is not NULL) exactly; mantissas in [0.5, 1)
   make every two-product exact */
RTRI_DEF int rtri__wide_grow_prod(rtri__wide *e, int n, double s, double x,
                                  double y, const double *z)
{
    rtri__wide wx = rtri__wide_make(s * x, 0), wy = rtri__wide_make(y, 0);
    rtri__wide wz, h, l, part[4];
    double ph, pl;
    int i, np = 2;
    if (wx.m == 0.0 || wy.m == 0.0) return n;
    rtri__two_prod(wx.m, wy.m, &ph, &pl);
    h = rtri__wide_make(ph, wx.e + wy.e);
    l = rtri__wide_make(pl, wx.e + wy.e);
    part[0] = l;
    part[1] = h;
    if (z) {
        wz = rtri__wide_make(*z, 0);
        if (wz.m == 0.0) return n;
        rtri__two_prod(l.m, wz.m, &ph, &pl);
        part[0] = rtri__wide_make(pl, l.e + wz.e);
        part[1] = rtri__wide_make(ph, l.e + wz.e);
        rtri__two_prod(h.m, wz.m, &ph, &pl);
        part[2] = rtri__wide_make(pl, h.e + wz.e);
        part[3] = rtri__wide_make(ph, h.e + wz.e);
        np = 4;
    }
    for (i = 0; i < np; i++) n = rtri__wide_grow(e, n, part[i]);
    return n;
}

RTRI_DEF int rtri__wide_det3(rtri__wide *e, int n, double s, const double *p,
                             const double *q, const double *r)
{
    n = rtri__wide_grow_prod(e, n, s, p[0], q[1], &r[2]);
    n = rtri__wide_grow_prod(e, n, -s, p[0], q[2], &r[1]);
    n = rtri__wide_grow_prod(e, n, -s, p[1], q[0], &r[2]);
    n = rtri__wide_grow_prod(e, n, s, p[1], q[2], &r[0]);
    n = rtri__wide_grow_prod(e, n, s, p[2], q[0], &r[1]);
    return rtri__wide_grow_prod(e, n, -s, p[2], q[1], &r[0]);
}

RTRI_DEF int rtri__wide_sign(const rtri__wide *e, int n)
{
    if (n == 0) return 0;
    return e[n - 1].m > 0.0 ? 1 : -1;
}

/* exponent range of the nonzero values: *lo, *hi of frexp; 0 if all zero */
RTRI_DEF int rtri__exp_range(const double *v, int n, int *lo, int *hi)
{
    int i, k, any = 0;
    for (i = 0; i < n; i++) {
        if (v[i] == 0.0) continue;
        (void)frexp(v[i], &k);
        if (!any || k < *lo) *lo = k;
        if (!any || k > *hi) *hi = k;
        any = 1;
    }
    return any;
}

/* 1 when every value is 0 or lo <= |v| < hi: then the expansions need no
   scaling (comparisons only: frexp and ldexp are library calls that would
   cost more than the exact sum itself) */
RTRI_DEF int rtri__in_range(const double *v, int n, double lo, double hi)
{
    int i;
    for (i = 0; i < n; i++) {
        double a = fabs(v[i]);
        if (a != 0.0 && !(a >= lo && a < hi)) return 0;
    }
    return 1;
}

/* ---- orient2d ---- */

/* exact sign of (a - c) x (b - c), without the fast path */
RTRI_DEF int rtri__orient2d_exact(double ax, double ay, double bx, double by,
                                  double cx, double cy)
{
    double v[6];
    double e[16];
    rtri__wide w[16];
    int lo = 0, hi = 0, i, n = 0;
    double dx1, dx2, dy1, dy2, t1, t2, t3, t4;
    v[0] = ax; v[1] = ay; v[2] = bx; v[3] = by; v[4] = cx; v[5] = cy;
    /* 1e-145 > 2^-484 and 1e150 < 2^500: the conditions below hold as is */
    if (!rtri__in_range(v, 6, 1e-145, 1e150)) {
        if (!rtri__exp_range(v, 6, &lo, &hi)) return 0;
        if (hi - lo > 984) {
            /* products of two could not all be exact in double: wide sum of
               the six monomials a x b + b x c + c x a */
            n = rtri__wide_grow_prod(w, n, 1.0, ax, by, NULL);
            n = rtri__wide_grow_prod(w, n, -1.0, ay, bx, NULL);
            n = rtri__wide_grow_prod(w, n, 1.0, bx, cy, NULL);
            n = rtri__wide_grow_prod(w, n, -1.0, by, cx, NULL);
            n = rtri__wide_grow_prod(w, n, 1.0, cx, ay, NULL);
            n = rtri__wide_grow_prod(w, n, -1.0, cy, ax, NULL);
            return rtri__wide_sign(w, n);
        }
        /* scale so |v| < 2^500: products < 2^1000, and every value's lowest bit
           (>= 2^(lo - 53) before scaling) is >= 2^-537, so products' bits are
           >= 2^-1074: two-products and sums are exact */
        for (i = 0; i < 6; i++) v[i] = ldexp(v[i], 500 - hi);
    }
    /* differences first: when they are exact (common), two products */
    rtri__two_sum(v[0], -v[4], &dx1, &t1);
    rtri__two_sum(v[1], -v[5], &dy1, &t2);
    rtri__two_sum(v[2], -v[4], &dx2, &t3);
    rtri__two_sum(v[3], -v[5], &dy2, &t4);
    if (t1 == 0.0 && t2 == 0.0 && t3 == 0.0 && t4 == 0.0) {
        n = rtri__grow_prod2(e, n, dx1, dy2);
        n = rtri__grow_prod2(e, n, -dy1, dx2);
        return rtri__expansion_sign(e, n);
    }
    /* the six monomials a x b + b x c + c x a */
    n = rtri__grow_prod2(e, n, v[0], v[3]);
    n = rtri__grow_prod2(e, n, -v[1], v[2]);
    n = rtri__grow_prod2(e, n, v[2], v[5]);
    n = rtri__grow_prod2(e, n, -v[3], v[4]);
    n = rtri__grow_prod2(e, n, v[4], v[1]);
    n = rtri__grow_prod2(e, n, -v[5], v[0]);
    return rtri__expansion_sign(e, n);
}

/* bounds of the fast paths, u = 2^-53 the unit roundoff:
   orient2d: each monomial passes through 4 roundings (2 differences, a
   product, the subtraction) so |error| <= gamma_4 (|P| + |Q|) on the exact
   products; with |P| <= |l|/(1 - gamma_3) and the 2 roundings of the
   bound's own computation, (4 + 64u)u (|l| + |r|) covers it. */
#define RTRI__O2_BOUND ((4.0 + 64.0 * (DBL_EPSILON * 0.5)) * (DBL_EPSILON * 0.5))
/* orient3d: 8 roundings per monomial (3 differences, 2 products, the minor's
   subtraction, 2 additions): gamma_8 on the exact permanent, which exceeds
   the computed one (5 roundings) by at most (1-u)^-8: (8 + 256u)u. */
#define RTRI__O3_BOUND ((8.0 + 256.0 * (DBL_EPSILON * 0.5)) * (DBL_EPSILON * 0.5))
/* an underflowing product errs by up to 2^-1075 absolute, not relative;
   DBL_MIN = 2^-1022 per unit of the factors it is multiplied by afterwards
   covers the few such errors (differences and sums of subnormals are
   exact).  A normal number: a subnormal operand would cost a microcode
   assist (about 100 cycles on Intel) on every call. */
#define RTRI__TINY DBL_MIN

RTRI_DEF int rtri__orient2d(double ax, double ay, double bx, double by,
                            double cx, double cy)
{
    double acx = ax - cx, bcx = bx - cx, acy = ay - cy, bcy = by - cy;
    double l = acx * bcy, r = acy * bcx, det = l - r;
    double bound = RTRI__O2_BOUND * (fabs(l) + fabs(r)) + RTRI__TINY;
    /* an overflow makes the bound inf or NaN: both comparisons fail */
    if (det > bound) return 1;
    if (-det > bound) return -1;
    return rtri__orient2d_exact(ax, ay, bx, by, cx, cy);
}

/* ---- orient3d ---- */

RTRI_DEF int rtri__orient3d_exact(const double *a, const double *b,
                                  const double *c, const double *d)
{
    double v[12], e[100], ad[3], bd[3], cd[3];
    int lo = 0, hi = 0, i, n = 0, exact_diff = 1;
    for (i = 0; i < 3; i++) {
        v[i] = a[i];
        v[3 + i] = b[i];
        v[6 + i] = c[i];
        v[9 + i] = d[i];
    }
    /* 1e-91 > 2^-305 and 1e100 < 2^335: the conditions below hold as is */
    if (!rtri__in_range(v, 12, 1e-91, 1e100)) {
        if (!rtri__exp_range(v, 12, &lo, &hi)) return 0;
        if (hi - lo > 640) {
            /* the 24 monomials of det[a 1; b 1; c 1; d 1] with an unbounded
               exponent: 96 components at most */
            rtri__wide w[100];
            n = rtri__wide_det3(w, n, -1.0, b, c, d);
            n = rtri__wide_det3(w, n, 1.0, a, c, d);
            n = rtri__wide_det3(w, n, -1.0, a, b, d);
            n = rtri__wide_det3(w, n, 1.0, a, b, c);
            return rtri__wide_sign(w, n);
        }
        /* scale so |v| < 2^335: triple products < 2^1005, 96 of them sum below
           2^1012; lowest bits >= 2^(lo - 53 + 335 - hi) >= 2^-358, so triple
           products have no bits below 2^-1074 */
        for (i = 0; i < 12; i++) v[i] = ldexp(v[i], 335 - hi);
    }
    for (i = 0; i < 3; i++) {
        double t;
        rtri__two_sum(v[i], -v[9 + i], &ad[i], &t);
        if (t != 0.0) exact_diff = 0;
        rtri__two_sum(v[3 + i], -v[9 + i], &bd[i], &t);
        if (t != 0.0) exact_diff = 0;
        rtri__two_sum(v[6 + i], -v[9 + i], &cd[i], &t);
        if (t != 0.0) exact_diff = 0;
    }
    if (exact_diff) {
        /* the common case (meshes on a grid, nearby points): 6 monomials */
        n = rtri__grow_det3(e, n, 1.0, ad, bd, cd);
        return rtri__expansion_sign(e, n);
    }
    n = rtri__grow_det3(e, n, -1.0, v + 3, v + 6, v + 9);
    n = rtri__grow_det3(e, n, 1.0, v, v + 6, v + 9);
    n = rtri__grow_det3(e, n, -1.0, v, v + 3, v + 9);
    n = rtri__grow_det3(e, n, 1.0, v, v + 3, v + 6);
    return rtri__expansion_sign(e, n);
}

RTRI_DEF int rtri__orient3d(const double a[3], const double b[3],
                            const double c[3], const double d[3])
{
    double adx = a[0] - d[0], ady = a[1] - d[1], adz = a[2] - d[2];
    double bdx = b[0] - d[0], bdy = b[1] - d[1], bdz = b[2] - d[2];
    double cdx = c[0] - d[0], cdy = c[1] - d[1], cdz = c[2] - d[2];
    double p1 = bdy * cdz, p2 = bdz * cdy, p3 = bdz * cdx;
    double p4 = bdx * cdz, p5 = bdx * cdy, p6 = bdy * cdx;
    double det = adx * (p1 - p2) + ady * (p3 - p4) + adz * (p5 - p6);
    double perm = fabs(adx) * (fabs(p1) + fabs(p2)) +
                  fabs(ady) * (fabs(p3) + fabs(p4)) +
                  fabs(adz) * (fabs(p5) + fabs(p6));
    double bound = RTRI__O3_BOUND * perm +
                   (1.0 + fabs(adx) + fabs(ady) + fabs(adz)) * RTRI__TINY;
    if (det > bound) return 1;
    if (-det > bound) return -1;
    return rtri__orient3d_exact(a, b, c, d);
}

/* ---- one triangle against an axis ray, with the tie-break ---- */

RTRI_DEF double rtri__min3d(double a, double b, double c)
{
    double m = a < b ? a : b;
    return m < c ? m : c;
}

RTRI_DEF double rtri__max3d(double a, double b, double c)
{
    double m = a > b ? a : b;
    return m > c ? m : c;
}

RTRI_DEF int rtri__cross_bbox_d(const double p[3], int axis, const double a[3],
                                const double b[3], const double c[3])
{
    int i = (axis + 1) % 3, j = (axis + 2) % 3;
    if (p[i] < rtri__min3d(a[i], b[i], c[i]) || p[i] > rtri__max3d(a[i], b[i], c[i]))
        return 0;
    if (p[j] < rtri__min3d(a[j], b[j], c[j]) || p[j] > rtri__max3d(a[j], b[j], c[j]))
        return 0;
    /* the whole triangle behind p along the axis: no crossing at t > 0, and
       p is not on it */
    if (p[axis] > rtri__max3d(a[axis], b[axis], c[axis])) return 0;
    return 1;
}

/* the sign an exactly zero edge function of the edge u -> v takes when the
   point moves by (e, e^2) in the (i, j) plane: (v - u) x (P' - u) gains
   e (u_j - v_j) + e^2 (v_i - u_i).  Only the endpoints count, and the sign
   flips with the edge's direction; 0 for an edge seen end on. */
RTRI_DEF int rtri__tie_sign(double ui, double uj, double vi, double vj)
{
    if (uj != vj) return uj > vj ? 1 : -1;
    if (vi != ui) return vi > ui ? 1 : -1;
    return 0;
}

/* p in the closed projection of the triangle along axis k (the box test
   and no two edge functions of opposite signs; all three zero means the
   projection is a segment or a point through p, the box decides) */
RTRI_DEF int rtri__in_closed_proj_d(const double p[3], int k, const double a[3],
                                    const double b[3], const double c[3])
{
    int i = (k + 1) % 3, j = (k + 2) % 3, e0, e1, e2;
    if (p[i] < rtri__min3d(a[i], b[i], c[i]) || p[i] > rtri__max3d(a[i], b[i], c[i]))
        return 0;
    if (p[j] < rtri__min3d(a[j], b[j], c[j]) || p[j] > rtri__max3d(a[j], b[j], c[j]))
        return 0;
    e0 = rtri__orient2d(b[i], b[j], c[i], c[j], p[i], p[j]);
    e1 = rtri__orient2d(c[i], c[j], a[i], a[j], p[i], p[j]);
    e2 = rtri__orient2d(a[i], a[j], b[i], b[j], p[i], p[j]);
    return !((e0 < 0 || e1 < 0 || e2 < 0) && (e0 > 0 || e1 > 0 || e2 > 0));
}

/* p on the closed triangle, exactly; also for zero-area triangles (then the
   union of its edges).  Coplanar, and in the closed projection along each
   axis: along an axis where the normal's component is nonzero that is
   equivalent; for a zero-area triangle, a point off its segment falls
   outside it in some projection. */
RTRI_DEF int rtri__on_triangle_d(const double p[3], const double a[3],
                                 const double b[3], const double c[3])
{
    int k;
    if (rtri__orient3d(a, b, c, p) != 0) return 0;
    for (k = 0; k < 3; k++)
        if (!rtri__in_closed_proj_d(p, k, a, b, c)) return 0;
    return 1;
}

/* Why the parity is right.  Move p to p' = p + e*e_i + e^2*e_j (i, j the
   axes after `axis`, e > 0 infinitely small).  rtri__tie_sign gives the
   exact sign of each edge function at p', which is never zero for an edge
   not seen end on, so the ray from p' passes through no edge and no vertex
   of any triangle: it meets the surface only inside triangles whose
   projection has nonzero area (n_axis != 0), each transversally.  The
   three perturbed edge functions sum to n_axis (the e terms cancel), so
   they agree in sign only for such a triangle, and then their common sign
   is sign(n_axis): a triangle parallel to the ray or of zero area is never
   counted (total contribution 0, correctly: the perturbed ray does not
   meet it).  The crossing is at t = orient3d(a, b, c, p) / n_axis, t > 0
   iff the signs agree; orient3d at p' has the sign at p unless that is 0,
   and then p lies on the closed triangle (RTRI_ON_SURFACE).  So the count
   is the count of a generic ray from p'; for a closed mesh (every edge
   used an even number of times: a mod-2 cycle) its parity is whether p'
   is inside, and p' is on the same side as p when p is off the surface.
   With consistent orientation the signed count (back-facing +1,
   front-facing -1) is the intersection number of the ray with the
   oriented cycle, i.e. the winding number.  The tie rule depends only on
   an edge's endpoints, so the triangles sharing an edge or a vertex decide
   it alike. */
RTRI_DEF int rtri__cross_axis_d(const double p[3], int axis, const double a[3],
                                const double b[3], const double c[3])
{
    int i = (axis + 1) % 3, j = (axis + 2) % 3;
    int e0, e1, e2, s0, s1, s2, o;
    if (!rtri__cross_bbox_d(p, axis, a, b, c)) return 0;
    e0 = rtri__orient2d(b[i], b[j], c[i], c[j], p[i], p[j]); /* edge b -> c */
    e1 = rtri__orient2d(c[i], c[j], a[i], a[j], p[i], p[j]); /* edge c -> a */
    e2 = rtri__orient2d(a[i], a[j], b[i], b[j], p[i], p[j]); /* edge a -> b */
    if (e0 != 0 && e1 != 0 && e2 != 0) {
        /* strictly inside or outside the projection: no tie */
        if (e0 != e1 || e1 != e2) return 0;
        o = rtri__orient3d(a, b, c, p);
        if (o == 0) return RTRI_ON_SURFACE;
        return o == e0 ? e0 : 0;
    }
    /* two signs opposite: outside the closed projection */
    if ((e0 < 0 || e1 < 0 || e2 < 0) && (e0 > 0 || e1 > 0 || e2 > 0)) return 0;
    o = rtri__orient3d(a, b, c, p);
    if (o == 0) {
        /* in the closed projection and in the plane: on the triangle when
           the projection has area (some e != 0); otherwise ask the other
           axes */
        if (e0 != 0 || e1 != 0 || e2 != 0) return RTRI_ON_SURFACE;
        return rtri__on_triangle_d(p, a, b, c) ? RTRI_ON_SURFACE : 0;
    }
    s0 = e0 != 0 ? e0 : rtri__tie_sign(b[i], b[j], c[i], c[j]);
    s1 = e1 != 0 ? e1 : rtri__tie_sign(c[i], c[j], a[i], a[j]);
    s2 = e2 != 0 ? e2 : rtri__tie_sign(a[i], a[j], b[i], b[j]);
    if (s0 == 0 || s0 != s1 || s1 != s2) return 0;
    return o == s0 ? s0 : 0;
}

RTRI_DEF void rtri__to_d3(const float *f, double *d)
{
    d[0] = RTRI__XCAST(double, f[0]);
    d[1] = RTRI__XCAST(double, f[1]);
    d[2] = RTRI__XCAST(double, f[2]);
}

/* the four points of an _f call in double (exact) */
RTRI_DEF void rtri__to_d4(const float *p, const float *a, const float *b,
                          const float *c, double d[4][3])
{
    rtri__to_d3(p, d[0]);
    rtri__to_d3(a, d[1]);
    rtri__to_d3(b, d[2]);
    rtri__to_d3(c, d[3]);
}

RTRI_DEF int rtri__cross_axis_f(const float p[3], int axis, const float a[3],
                                const float b[3], const float c[3])
{
    double d[4][3];
    rtri__to_d4(p, a, b, c, d);
    return rtri__cross_axis_d(d[0], axis, d[1], d[2], d[3]);
}

RTRI_DEF int rtri__cross_bbox_f(const float p[3], int axis, const float a[3],
                                const float b[3], const float c[3])
{
    double d[4][3];
    rtri__to_d4(p, a, b, c, d);
    return rtri__cross_bbox_d(d[0], axis, d[1], d[2], d[3]);
}

/* ---- brute-force point in mesh ---- */

RTRI_DEF int rtri__finite3(const double *v)
{
    return fabs(v[0]) <= DBL_MAX && fabs(v[1]) <= DBL_MAX && fabs(v[2]) <= DBL_MAX;
}

/* the shared loop: verts either double (vd) or float (vf) */
RTRI_DEF int rtri__brute(const double *vd, const float *vf, size_t nverts,
                         const unsigned *idx, size_t ntris, const double p[3],
                         int axis, size_t *count, int *winding)
{
    size_t t, k, cnt = 0;
    int w = 0;
    if (!rtri__finite3(p)) return RTRI_INSIDE_EINPUT;
    for (t = 0; t < ntris; t++) {
        double v[3][3];
        int r;
        for (k = 0; k < 3; k++) {
            size_t vi = idx ? RTRI__XCAST(size_t, idx[3 * t + k]) : 3 * t + k;
            if (vi >= nverts) return RTRI_INSIDE_EINPUT;
            if (vd) {
                v[k][0] = vd[3 * vi];
                v[k][1] = vd[3 * vi + 1];
                v[k][2] = vd[3 * vi + 2];
            } else {
                rtri__to_d3(vf + 3 * vi, v[k]);
            }
            if (!rtri__finite3(v[k])) return RTRI_INSIDE_EINPUT;
        }
        r = rtri__cross_axis_d(p, axis, v[0], v[1], v[2]);
        if (r == RTRI_ON_SURFACE) return RTRI_ON_SURFACE;
        if (r != 0) {
            cnt++;
            w += r;
        }
    }
    *count = cnt;
    *winding = w;
    return RTRI__XCAST(int, cnt & 1u);
}

RTRI_DEF int rtri_winding_brute_d(const double *verts, size_t nverts,
                                  const unsigned *idx, size_t ntris,
                                  const double p[3], int *winding)
{
    size_t cnt;
    if (!verts && nverts) return RTRI_INSIDE_EINPUT;
    return rtri__brute(verts, NULL, nverts, idx, ntris, p, 0, &cnt, winding);
}

RTRI_DEF int rtri_inside_brute_d(const double *verts, size_t nverts,
                                 const unsigned *idx, size_t ntris,
                                 const double p[3])
{
    int w;
    return rtri_winding_brute_d(verts, nverts, idx, ntris, p, &w);
}

RTRI_DEF int rtri_winding_brute_f(const float *verts, size_t nverts,
                                  const unsigned *idx, size_t ntris,
                                  const float p[3], int *winding)
{
    double pd[3];
    size_t cnt;
    if (!verts && nverts) return RTRI_INSIDE_EINPUT;
    rtri__to_d3(p, pd);
    return rtri__brute(NULL, verts, nverts, idx, ntris, pd, 0, &cnt, winding);
}

RTRI_DEF int rtri_inside_brute_f(const float *verts, size_t nverts,
                                 const unsigned *idx, size_t ntris,
                                 const float p[3])
{
    int w;
    return rtri_winding_brute_f(verts, nverts, idx, ntris, p, &w);
}

/* ---- mesh check ---- */

#define RTRI_MESH_OK      0
#define RTRI_MESH_EARG   -1 /* NULL idx or rep, bad stride, size overflow */
#define RTRI_MESH_EINDEX -2 /* an index >= nverts */
#define RTRI_MESH_ENOMEM -3 /* RTRI_MALLOC returned NULL */
#define RTRI_MESH_ESPACE -4 /* caller memory smaller than rtri_mesh_check_bytes */

typedef struct rtri_mesh_report {
    size_t edges;              /* distinct undirected edges */
    size_t boundary_edges;     /* used by exactly one triangle */
    size_t nonmanifold_edges;  /* used by three or more triangles */
    size_t inconsistent_edges; /* used by two triangles in the same direction */
    size_t odd_edges;          /* used an odd number of times */
    size_t unbalanced_edges;   /* used unequally often in the two directions */
    size_t degenerate_tris;    /* two equal indices (skipped) */
    int closed;     /* every edge used exactly twice, once in each direction */
    int parity_ok;  /* odd_edges == 0: even-odd inside is exact */
    int winding_ok; /* unbalanced_edges == 0: the winding number is exact */
} rtri_mesh_report;

typedef struct rtri__edge {
    unsigned lo, hi, fwd; /* fwd: 1 when the triangle runs lo -> hi */
} rtri__edge;

RTRI_DEF size_t rtri_mesh_check_bytes(size_t ntris)
{
    if (ntris > (SIZE_MAX - 16) / (3 * sizeof(rtri__edge))) return 0;
    return 3 * ntris * sizeof(rtri__edge) + sizeof(rtri__edge);
}

RTRI_DEF int rtri__edge_less(const rtri__edge *x, const rtri__edge *y)
{
    return x->lo < y->lo || (x->lo == y->lo && x->hi < y->hi);
}

RTRI_DEF void rtri__edge_sift(rtri__edge *e, size_t root, size_t n)
{
    for (;;) {
        size_t child = 2 * root + 1;
        rtri__edge tmp;
        if (child >= n) return;
        if (child + 1 < n && rtri__edge_less(&e[child], &e[child + 1])) child++;
        if (!rtri__edge_less(&e[root], &e[child])) return;
        tmp = e[root];
        e[root] = e[child];
        e[child] = tmp;
        root = child;
    }
}

/* heapsort: O(n log n), in place, no recursion */
RTRI_DEF void rtri__edge_sort(rtri__edge *e, size_t n)
{
    size_t i;
    if (n < 2) return;
    for (i = n / 2; i-- > 0;) rtri__edge_sift(e, i, n);
    for (i = n - 1; i > 0; i--) {
        rtri__edge tmp = e[0];
        e[0] = e[i];
        e[i] = tmp;
        rtri__edge_sift(e, 0, i);
    }
}

RTRI_DEF int rtri_mesh_check(const unsigned *idx, size_t istride, size_t ntris,
                             size_t nverts, void *mem, size_t mem_bytes,
                             rtri_mesh_report *rep)
{
    size_t need = rtri_mesh_check_bytes(ntris), t, n = 0, i, off;
    rtri__edge *e;
    void *own = NULL;
    if (!idx || !rep || need == 0) return RTRI_MESH_EARG;
    if (istride == 0) istride = 3 * sizeof(unsigned);
    if (istride < 3 * sizeof(unsigned) || istride % sizeof(unsigned) != 0)
        return RTRI_MESH_EARG;
    if (ntris > 0 && (ntris - 1) > (SIZE_MAX - 3 * sizeof(unsigned)) / istride)
        return RTRI_MESH_EARG;
    for (t = 0; t < ntris; t++) {
        const unsigned *tri = idx + t * (istride / sizeof(unsigned));
        if (tri[0] >= nverts || tri[1] >= nverts || tri[2] >= nverts)
            return RTRI_MESH_EINDEX;
    }
    if (!mem) {
        own = RTRI_MALLOC(need);
        if (!own) return RTRI_MESH_ENOMEM;
        mem = own;
        mem_bytes = need;
    }
    if (mem_bytes < need) return RTRI_MESH_ESPACE;
    off = RTRI__XCAST(size_t, (sizeof(unsigned) -
                               RTRI__XPCAST(uintptr_t, mem) % sizeof(unsigned)) %
                                  sizeof(unsigned));
    e = RTRI__XCAST(rtri__edge *, RTRI__XCAST(void *, RTRI__XCAST(char *, mem) + off));
    rep->edges = rep->boundary_edges = rep->nonmanifold_edges = 0;
    rep->inconsistent_edges = rep->odd_edges = rep->unbalanced_edges = 0;
    rep->degenerate_tris = 0;
    for (t = 0; t < ntris; t++) {
        const unsigned *tri = idx + t * (istride / sizeof(unsigned));
        int k;
        if (tri[0] == tri[1] || tri[1] == tri[2] || tri[2] == tri[0]) {
            rep->degenerate_tris++;
            continue;
        }
        for (k = 0; k < 3; k++) {
            unsigned u = tri[k], v = tri[(k + 1) % 3];
            e[n].lo = u < v ? u : v;
            e[n].hi = u < v ? v : u;
            e[n].fwd = u < v ? 1u : 0u;
            n++;
        }
    }
    rtri__edge_sort(e, n);
    for (i = 0; i < n;) {
        size_t j = i, fwd = 0, uses;
        while (j < n && e[j].lo == e[i].lo && e[j].hi == e[i].hi) {
            fwd += e[j].fwd;
            j++;
        }
        uses = j - i;
        rep->edges++;
        if (uses == 1) rep->boundary_edges++;
        if (uses >= 3) rep->nonmanifold_edges++;
        if (uses == 2 && fwd != 1) rep->inconsistent_edges++;
        if (uses % 2 != 0) rep->odd_edges++;
        if (2 * fwd != uses) rep->unbalanced_edges++;
        i = j;
    }
    rep->parity_ok = rep->odd_edges == 0;
    rep->winding_ok = rep->unbalanced_edges == 0;
    rep->closed = rep->boundary_edges == 0 && rep->nonmanifold_edges == 0 &&
                  rep->inconsistent_edges == 0;
    if (own) RTRI_FREE(own);
    return RTRI_MESH_OK;
}

#undef RTRI__XCAST
#undef RTRI__XPCAST
#undef RTRI__EXACT_FMA
#undef RTRI__O2_BOUND
#undef RTRI__O3_BOUND
#undef RTRI__TINY

#endif /* RTRI_EXACT_DRAFT_H */
