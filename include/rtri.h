/* rtri.h - v0.1.0 - ray-triangle intersection in one header, C99 and C++11,
   float and double.  MIT licence (see the end of this file).

   WHAT IT DOES
     Does this ray hit this triangle, where, and how far along the ray?
     Three routines answer it, each in float (_f) and double (_d):

       rtri_moller_f      Moller-Trumbore (1997): no precomputation.
       rtri_plane_f       the plane + in-plane frame test: precompute once per
                          triangle with rtri_plane_prepare_f, then each test
                          needs no cross product.
       rtri_watertight_f  Woop, Benthin & Wald (JCGT 2013): never lets a ray
                          slip through a shared edge or vertex of a mesh.

   USAGE (copy this file next to your code; nothing to compile or link
   except the C maths library, -lm, on some systems)

       #include "rtri.h"
       rtri_vec3f v0 = rtri_vec3_f(-2, 2, 6), v1 = rtri_vec3_f(2, 2, 6),
                  v2 = rtri_vec3_f(0, -4, 6);
       rtri_rayf ray = rtri_ray_f(rtri_vec3_f(1, 0, 0),
                                  rtri_vec3_f(-0.2f, 0, 1));
       rtri_hitf hit;
       if (rtri_watertight_f(&ray, v0, v1, v2, 0, &hit)) {
           rtri_vec3f p = rtri_hit_point_f(&ray, &hit);  (-0.2, 0, 6)
           float dist = rtri_hit_distance_f(&ray, &hit);  6.12
       }

   NUMERICAL CONTRACT (the same for every routine and both precisions)
     - A ray is org + t*dir for tmin < t < tmax.  dir need not be unit
       length: t is measured in units of |dir|; rtri_hit_distance_* returns
       t*|dir|.  rtri_ray_f(org, dir) sets tmin = 0, tmax = +infinity, so
       hits behind the origin are misses.
     - A hit is a point inside the triangle or on its edges or vertices.
       The routine returns 1 and fills *hit with t, u, v and front, where
           org + t*dir = (1-u-v)*v0 + u*v1 + v*v2.
       On a miss it returns 0 and leaves *hit untouched, so a closest-hit
       loop is:   if (rtri_moller_f(&ray, a, b, c, 0, &hit)) ray.tmax = hit.t;
     - Winding: the front face is the side (v1-v0) x (v2-v0) points to; the
       ray hits the front face when dot(dir, n) < 0 (hit.front = 1).
       flags: 0, RTRI_CULL_BACK (ignore back faces), RTRI_CULL_FRONT.
     - No absolute epsilon anywhere: only an exactly zero determinant counts
       as parallel, whatever the scale of the scene.
     - NaN or infinity in any input, a zero direction, a zero-area or
       non-finite triangle: a miss.  A reported hit has finite t, u, v with
       u >= 0, v >= 0, u + v <= 1 (to one rounding).  Exactly repeated
       vertices are a miss in every routine; rtri_plane_prepare_* rejects any
       triangle whose area is zero.  A triangle with distinct but collinear
       vertices has no interior: Moller-Trumbore and the watertight test may
       report a hit only for a ray passing within rounding of its segment.
     - Compiled with -ffast-math the compiler may drop NaN checks and reorder
       the watertight arithmetic; rtri.h warns (define RTRI_NO_FAST_MATH_WARNING
       to silence it).  Contraction into FMA (-ffp-contract=fast, gcc's
       default in GNU mode) is safe: the watertight edge tests are written so
       that it cannot change their signs.

   THE ROUTINES, WHAT THEY COST, WHEN TO PICK THEM
     int rtri_moller_f(const rtri_rayf *ray, rtri_vec3f v0, rtri_vec3f v1,
                       rtri_vec3f v2, unsigned flags, rtri_hitf *hit);
       Two cross products and four dot products per test, one division only
       for hits.  Needs nothing but the three vertices: pick it when triangles
       change every frame or memory is tight.  Not watertight: a ray aimed at
       a shared edge can miss both triangles by rounding.

     int rtri_plane_prepare_f(rtri_planef *tri, rtri_vec3f v0, rtri_vec3f v1,
                              rtri_vec3f v2);
     int rtri_plane_f(const rtri_rayf *ray, const rtri_planef *tri,
                      unsigned flags, rtri_hitf *hit);
       The method of the classic answer "precompute the plane and an in-plane
       frame": prepare stores the unit normal n, the anchor vertex v0 and two
       in-plane vectors n1, n2 (the dual basis of the edges, i.e. the
       barycentric coordinates as two more planes, Havel & Herout 2010) in
       48 bytes (float) or 96 (double).  A test is then two dot products for
       t = n.(v0-org) / n.dir, which rejects triangles behind the ray or past
       tmax early, and two more for u, v.  Pick it when the same triangles are
       tested many times.  prepare returns 0 for a zero-area or non-finite
       triangle, and such a prepared triangle never hits.  Not watertight.

     int rtri_watertight_f(const rtri_rayf *ray, rtri_vec3f v0, rtri_vec3f v1,
                           rtri_vec3f v2, unsigned flags, rtri_hitf *hit);
       Translates the vertices to the ray origin, permutes so the dominant
       axis of dir is z, shears so the ray is the z axis, and evaluates three
       2D edge functions whose signs are exact (float: the products of floats
       are formed exactly in double; double: when a result is within
       rounding of zero it is recomputed with an error-free FMA formula).
       So every point is classified consistently on both sides of a shared
       edge: no ray slips through a closed mesh.  t is accepted only when it
       exceeds tmin by more than a bound on its own rounding error (derived
       in the code), so a ray leaving a surface does not hit it again.  About
       the cost of Moller-Trumbore.  Pick it for rendering closed meshes,
       inside/outside tests, and anywhere a missed hit is a bug.

     rtri_vec3f rtri_hit_point_f(const rtri_rayf *ray, const rtri_hitf *hit);
       org + t*dir.
     float rtri_hit_distance_f(const rtri_rayf *ray, const rtri_hitf *hit);
       t*|dir|, the distance from the ray origin (overflow-safe norm).
     rtri_vec3f rtri_vec3_f(float x, float y, float z);
     rtri_rayf rtri_ray_f(rtri_vec3f org, rtri_vec3f dir);   tmin 0, tmax inf

     Every name above exists with _d for double.  All functions are
     static inline, allocate nothing, touch no global state: thread-safe.

   C++ AND GLM
     In C++ the same header also offers overloads in namespace rtri taking
     glm::vec3 or glm::dvec3 when GLM is visible: include <glm/glm.hpp>
     before rtri.h, or define RTRI_GLM (rtri.h then includes GLM itself).
     Define RTRI_NO_GLM to turn them off.
       rtri_rayf r = rtri::make_ray(glm::vec3(1,0,0), glm::vec3(-0.2f,0,1));
       rtri_hitf h;
       if (rtri::watertight(r, a, b, c, h)) glm::vec3 p = rtri::hit_point(r, h);
     rtri::moller, rtri::watertight, rtri::plane_prepare, rtri::plane,
     rtri::hit_point, rtri::to_glm, rtri::vec; flags is the last argument,
     default 0.

   CONFIGURATION (define before including)
     RTRI_DEF                   storage of every function, default static inline
     RTRI_NO_GLM                no GLM overloads in C++
     RTRI_GLM                   include <glm/glm.hpp> and enable the overloads
     RTRI_NO_FAST_MATH_WARNING  no #warning under -ffast-math

   REVISION HISTORY
     0.1.0  Moller-Trumbore, plane, watertight; float and double; GLM.
*/
#ifndef RTRI_H
#define RTRI_H

#define RTRI_VERSION_MAJOR 0
#define RTRI_VERSION_MINOR 1
#define RTRI_VERSION_PATCH 0

#include <float.h>
#include <math.h>

#if defined(__FAST_MATH__) && !defined(RTRI_NO_FAST_MATH_WARNING)
#warning "rtri.h: -ffast-math breaks NaN handling and watertightness; rtri needs IEEE semantics"
#endif

#ifndef RTRI_DEF
#define RTRI_DEF static inline
#endif

#define RTRI_CULL_BACK  1u /* ignore hits on the back face (dot(dir, n) > 0) */
#define RTRI_CULL_FRONT 2u /* ignore hits on the front face (dot(dir, n) < 0) */

/* ---- precision-specific primitives (the only hand-written twins) ---- */

#define RTRI__MAX_f FLT_MAX
#define RTRI__MAX_d DBL_MAX
#define RTRI__INF_f HUGE_VALF
#define RTRI__INF_d HUGE_VAL
/* unit roundoff u = eps/2 of the precision */
#define RTRI__U_f ((double)FLT_EPSILON * 0.5)
#define RTRI__U_d (DBL_EPSILON * 0.5)

RTRI_DEF float rtri__abs_f(float x) { return fabsf(x); }
RTRI_DEF double rtri__abs_d(double x) { return fabs(x); }
RTRI_DEF float rtri__sqrt_f(float x) { return sqrtf(x); }
RTRI_DEF double rtri__sqrt_d(double x) { return sqrt(x); }

/* a*b - c*d with the exact sign (and exactly 0 only when the exact value is 0).
   float: each product of two floats has at most 48 significant bits, so it is
   exact in double; only the subtraction rounds, which keeps the sign.  FMA
   contraction cannot change that either, since fusing an exact product is
   the identity. */
RTRI_DEF double rtri__edge_f(float a, float b, float c, float d)
{
    return (double)a * (double)b - (double)c * (double)d;
}

/* double: if the computed difference is within its rounding error of zero,
   |e - exact| <= u(|ab| + |cd|) + u|e| (also when ab - cd is contracted into
   an FMA), recompute with Kahan's FMA formula, whose relative error is at most
   2u (Jeannerod, Louvet & Muller 2013), so its sign is exact. */
RTRI_DEF double rtri__edge_d(double a, double b, double c, double d)
{
    double ab = a * b, cd = c * d, e = ab - cd;
    if (fabs(e) <= 2.0 * RTRI__U_d * (fabs(ab) + fabs(cd))) {
        double err = fma(-c, d, cd); /* cd - c*d, exactly */
        e = fma(a, b, -cd) + err;
    }
    return e;
}

/* gamma(n) = n u / (1 - n u): bound on the relative error of n roundings */
#define RTRI__GAMMA(S, n) ((n) * RTRI__U_##S / (1.0 - (n) * RTRI__U_##S))

/* ---- everything else: one body, generated for float and double ---- */

#define RTRI__DEFINE_TYPES(T, S)                                              \
    typedef struct rtri_vec3##S { T x, y, z; } rtri_vec3##S;                  \
    typedef struct rtri_ray##S {                                              \
        rtri_vec3##S org, dir; /* point org + t*dir, tmin < t < tmax */       \
        T tmin, tmax;                                                         \
    } rtri_ray##S;                                                            \
    typedef struct rtri_hit##S {                                              \
        T t, u, v; /* org + t*dir = (1-u-v)*v0 + u*v1 + v*v2 */               \
        int front; /* 1 if dot(dir, (v1-v0)x(v2-v0)) < 0 */                  \
    } rtri_hit##S;                                                            \
    typedef struct rtri_plane##S {                                            \
        rtri_vec3##S n;  /* unit normal, along (v1-v0)x(v2-v0) */             \
        rtri_vec3##S a;  /* anchor vertex v0 */                               \
        rtri_vec3##S n1; /* u = n1.(p - v0) for p in the plane */             \
        rtri_vec3##S n2; /* v = n2.(p - v0) */                                \
    } rtri_plane##S;

RTRI__DEFINE_TYPES(float, f)
RTRI__DEFINE_TYPES(double, d)

/* private per-ray setup of the watertight test, shared with batch forms */
#define RTRI__DEFINE_WT_TYPES(T, S)                                           \
    typedef struct rtri__wtray##S {                                           \
        int kx, ky, kz; /* permutation: kz is the dominant axis of dir */     \
        T sx, sy, sz;   /* shear: x' = x - sx z, y' = y - sy z, z' = sz z */  \
        T ox, oy, oz;   /* permuted origin */                                 \
    } rtri__wtray##S;

RTRI__DEFINE_WT_TYPES(float, f)
RTRI__DEFINE_WT_TYPES(double, d)

#define RTRI__COMP(v, k) ((k) == 0 ? (v).x : ((k) == 1 ? (v).y : (v).z))

#define RTRI__DEFINE_FUNCS(T, S)                                              \
                                                                              \
RTRI_DEF rtri_vec3##S rtri_vec3_##S(T x, T y, T z)                            \
{                                                                             \
    rtri_vec3##S r;                                                           \
    r.x = x; r.y = y; r.z = z;                                                \
    return r;                                                                 \
}                                                                             \
                                                                              \
RTRI_DEF rtri_ray##S rtri_ray_##S(rtri_vec3##S org, rtri_vec3##S dir)         \
{                                                                             \
    rtri_ray##S r;                                                            \
    r.org = org; r.dir = dir; r.tmin = 0; r.tmax = RTRI__INF_##S;             \
    return r;                                                                 \
}                                                                             \
                                                                              \
RTRI_DEF rtri_vec3##S rtri__sub_##S(rtri_vec3##S a, rtri_vec3##S b)           \
{                                                                             \
    return rtri_vec3_##S(a.x - b.x, a.y - b.y, a.z - b.z);                    \
}                                                                             \
RTRI_DEF T rtri__dot_##S(rtri_vec3##S a, rtri_vec3##S b)                      \
{                                                                             \
    return a.x * b.x + a.y * b.y + a.z * b.z;                                 \
}                                                                             \
RTRI_DEF rtri_vec3##S rtri__cross_##S(rtri_vec3##S a, rtri_vec3##S b)         \
{                                                                             \
    return rtri_vec3_##S(a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z,        \
                         a.x * b.y - a.y * b.x);                              \
}                                                                             \
/* NaN-safe: false for NaN and +-infinity */                                  \
RTRI_DEF int rtri__finite_##S(T x) { return rtri__abs_##S(x) <= RTRI__MAX_##S; } \
RTRI_DEF int rtri__finite3_##S(rtri_vec3##S v)                                \
{                                                                             \
    return rtri__finite_##S(v.x) && rtri__finite_##S(v.y) &&                  \
           rtri__finite_##S(v.z);                                             \
}                                                                             \
                                                                              \
RTRI_DEF rtri_vec3##S rtri_hit_point_##S(const rtri_ray##S *ray,              \
                                         const rtri_hit##S *hit)              \
{                                                                             \
    return rtri_vec3_##S(ray->org.x + hit->t * ray->dir.x,                    \
                         ray->org.y + hit->t * ray->dir.y,                    \
                         ray->org.z + hit->t * ray->dir.z);                   \
}                                                                             \
                                                                              \
/* |v| scaled by the largest component, so it neither overflows nor          \
   underflows before the square root */                                       \
RTRI_DEF T rtri__norm_##S(rtri_vec3##S v)                                     \
{                                                                             \
    T ax = rtri__abs_##S(v.x), ay = rtri__abs_##S(v.y), az = rtri__abs_##S(v.z); \
    T m = ax > ay ? (ax > az ? ax : az) : (ay > az ? ay : az);                \
    if (!(m > 0) || !(m <= RTRI__MAX_##S)) return m;                          \
    ax /= m; ay /= m; az /= m;                                                \
    return m * rtri__sqrt_##S(ax * ax + ay * ay + az * az);                   \
}                                                                             \
                                                                              \
RTRI_DEF T rtri_hit_distance_##S(const rtri_ray##S *ray,                      \
                                 const rtri_hit##S *hit)                      \
{                                                                             \
    return hit->t * rtri__norm_##S(ray->dir);                                 \
}                                                                             \
                                                                              \
/* ---------------- Moller-Trumbore ---------------- */                       \
RTRI_DEF int rtri_moller_##S(const rtri_ray##S *ray, rtri_vec3##S v0,         \
                             rtri_vec3##S v1, rtri_vec3##S v2,                \
                             unsigned flags, rtri_hit##S *hit)                \
{                                                                             \
    rtri_vec3##S e1 = rtri__sub_##S(v1, v0), e2 = rtri__sub_##S(v2, v0);      \
    rtri_vec3##S p = rtri__cross_##S(ray->dir, e2);                           \
    T det = rtri__dot_##S(e1, p); /* = -dot(dir, e1 x e2): > 0 on the front */ \
    int front = det > 0;                                                      \
    T sgn = front ? (T)1 : (T)-1, adet = det * sgn;                           \
    rtri_vec3##S s, q;                                                        \
    T u, v, t;                                                                \
    if ((flags & RTRI_CULL_BACK) && !front) return 0;                         \
    if ((flags & RTRI_CULL_FRONT) && front) return 0;                         \
    /* parallel (exactly zero), NaN or infinite determinant */                \
    if (!(adet > 0 && adet <= RTRI__MAX_##S)) return 0;                       \
    s = rtri__sub_##S(ray->org, v0);                                          \
    u = sgn * rtri__dot_##S(s, p); /* u * adet */                             \
    if (!(u >= 0 && u <= adet)) return 0;                                     \
    q = rtri__cross_##S(s, e1);                                               \
    v = sgn * rtri__dot_##S(ray->dir, q); /* v * adet */                      \
    if (!(v >= 0 && u + v <= adet)) return 0;                                 \
    t = sgn * rtri__dot_##S(e2, q) / adet;                                    \
    if (!(t > ray->tmin && t < ray->tmax)) return 0;                          \
    hit->t = t; hit->u = u / adet; hit->v = v / adet; hit->front = front;     \
    return 1;                                                                 \
}                                                                             \
                                                                              \
/* ---------------- plane + in-plane frame ---------------- */                \
/* Computed in double for both precisions: the cross product of float edges  \
   is then exact up to one rounding per component, so zero area is caught    \
   exactly for float input. */                                                \
RTRI_DEF int rtri_plane_prepare_##S(rtri_plane##S *tri, rtri_vec3##S v0,      \
                                    rtri_vec3##S v1, rtri_vec3##S v2)         \
{                                                                             \
    double e1x = (double)v1.x - (double)v0.x, e1y = (double)v1.y - (double)v0.y; \
    double e1z = (double)v1.z - (double)v0.z, e2x = (double)v2.x - (double)v0.x; \
    double e2y = (double)v2.y - (double)v0.y, e2z = (double)v2.z - (double)v0.z; \
    double nx = e1y * e2z - e1z * e2y, ny = e1z * e2x - e1x * e2z;            \
    double nz = e1x * e2y - e1y * e2x;                                        \
    double nn = nx * nx + ny * ny + nz * nz, len, inn;                        \
    rtri_plane##S r;                                                          \
    static const rtri_plane##S zero = {{0, 0, 0}, {0, 0, 0}, {0, 0, 0}, {0, 0, 0}}; \
    *tri = zero; /* a zero normal makes every test a miss */                  \
    if (!rtri__finite3_##S(v0) || !rtri__finite3_##S(v1) ||                   \
        !rtri__finite3_##S(v2))                                               \
        return 0;                                                             \
    if (!(nn > 0 && nn <= DBL_MAX)) return 0;                                 \
    len = sqrt(nn); inn = 1.0 / nn;                                           \
    r.n = rtri_vec3_##S((T)(nx / len), (T)(ny / len), (T)(nz / len));         \
    r.a = v0;                                                                 \
    /* n1 = (e2 x N)/|N|^2, n2 = (N x e1)/|N|^2: n1.e1 = n2.e2 = 1,           \
       n1.e2 = n2.e1 = 0 */                                                   \
    r.n1 = rtri_vec3_##S((T)((e2y * nz - e2z * ny) * inn),                    \
                         (T)((e2z * nx - e2x * nz) * inn),                    \
                         (T)((e2x * ny - e2y * nx) * inn));                   \
    r.n2 = rtri_vec3_##S((T)((ny * e1z - nz * e1y) * inn),                    \
                         (T)((nz * e1x - nx * e1z) * inn),                    \
                         (T)((nx * e1y - ny * e1x) * inn));                   \
    /* a sliver can need in-plane vectors too long for T */                   \
    if (!rtri__finite3_##S(r.n1) || !rtri__finite3_##S(r.n2)) return 0;       \
    *tri = r;                                                                 \
    return 1;                                                                 \
}                                                                             \
                                                                              \
RTRI_DEF int rtri_plane_##S(const rtri_ray##S *ray, const rtri_plane##S *tri, \
                            unsigned flags, rtri_hit##S *hit)                 \
{                                                                             \
    rtri_vec3##S q = rtri__sub_##S(tri->a, ray->org), p;                      \
    T num = rtri__dot_##S(tri->n, q);        /* t = num / det */              \
    T det = rtri__dot_##S(tri->n, ray->dir); /* < 0 on the front face */      \
    int front = det < 0;                                                      \
    T sgn = front ? (T)-1 : (T)1, adet = det * sgn, snum = num * sgn, u, v, t; \
    if ((flags & RTRI_CULL_BACK) && !front) return 0;                         \
    if ((flags & RTRI_CULL_FRONT) && front) return 0;                         \
    if (!(adet > 0 && adet <= RTRI__MAX_##S)) return 0;                       \
    /* the plane is behind tmin or beyond tmax: done before u, v */           \
    if (!(snum > ray->tmin * adet && snum < ray->tmax * adet)) return 0;      \
    /* p = det * (hit point - v0) = num*dir - det*q */                        \
    p = rtri_vec3_##S(num * ray->dir.x - det * q.x, num * ray->dir.y - det * q.y, \
                      num * ray->dir.z - det * q.z);                          \
    u = sgn * rtri__dot_##S(tri->n1, p); /* u * adet */                       \
    v = sgn * rtri__dot_##S(tri->n2, p); /* v * adet */                       \
    if (!(u >= 0 && v >= 0 && u + v <= adet)) return 0;                       \
    t = snum / adet;                                                          \
    if (!(t > ray->tmin && t < ray->tmax)) return 0;                          \
    hit->t = t; hit->u = u / adet; hit->v = v / adet; hit->front = front;     \
    return 1;                                                                 \
}                                                                             \
                                                                              \
/* ---------------- watertight (Woop, Benthin & Wald 2013) ---------------- */ \
/* per-ray part: returns 0 for a zero, NaN or infinite direction */           \
RTRI_DEF int rtri__wt_setup_##S(rtri__wtray##S *r, const rtri_ray##S *ray)    \
{                                                                             \
    T ax = rtri__abs_##S(ray->dir.x), ay = rtri__abs_##S(ray->dir.y);         \
    T az = rtri__abs_##S(ray->dir.z), dz;                                     \
    int kz = ax > ay ? (ax > az ? 0 : 2) : (ay > az ? 1 : 2), kx, ky;         \
    kx = kz == 2 ? 0 : kz + 1;                                                \
    ky = kx == 2 ? 0 : kx + 1;                                                \
    dz = RTRI__COMP(ray->dir, kz);                                            \
    if (dz < 0) { int k = kx; kx = ky; ky = k; } /* keep the winding */       \
    if (!(rtri__abs_##S(dz) > 0 && rtri__abs_##S(dz) <= RTRI__MAX_##S)) return 0; \
    r->kx = kx; r->ky = ky; r->kz = kz;                                       \
    r->sx = RTRI__COMP(ray->dir, kx) / dz;                                    \
    r->sy = RTRI__COMP(ray->dir, ky) / dz;                                    \
    r->sz = (T)1 / dz;                                                        \
    r->ox = RTRI__COMP(ray->org, kx);                                         \
    r->oy = RTRI__COMP(ray->org, ky);                                         \
    r->oz = RTRI__COMP(ray->org, kz);                                         \
    return 1;                                                                 \
}                                                                             \
                                                                              \
/* per-triangle part; tmin/tmax come from ray */                              \
RTRI_DEF int rtri__wt_test_##S(const rtri__wtray##S *r, const rtri_ray##S *ray, \
                               rtri_vec3##S v0, rtri_vec3##S v1,              \
                               rtri_vec3##S v2, unsigned flags,               \
                               rtri_hit##S *hit)                              \
{                                                                             \
    /* vertices relative to the origin, permuted, sheared: the ray is +z */  \
    T a0 = RTRI__COMP(v0, r->kx) - r->ox, b0 = RTRI__COMP(v0, r->ky) - r->oy; \
    T c0 = RTRI__COMP(v0, r->kz) - r->oz;                                     \
    T a1 = RTRI__COMP(v1, r->kx) - r->ox, b1 = RTRI__COMP(v1, r->ky) - r->oy; \
    T c1 = RTRI__COMP(v1, r->kz) - r->oz;                                     \
    T a2 = RTRI__COMP(v2, r->kx) - r->ox, b2 = RTRI__COMP(v2, r->ky) - r->oy; \
    T c2 = RTRI__COMP(v2, r->kz) - r->oz;                                     \
    T x0 = a0 - r->sx * c0, y0 = b0 - r->sy * c0;                             \
    T x1 = a1 - r->sx * c1, y1 = b1 - r->sy * c1;                             \
    T x2 = a2 - r->sx * c2, y2 = b2 - r->sy * c2;                             \
    /* 2D edge functions with exact signs; e0/det is the weight of v0 */      \
    double e0 = rtri__edge_##S(x2, y1, y2, x1);                               \
    double e1 = rtri__edge_##S(x0, y2, y0, x2);                               \
    double e2 = rtri__edge_##S(x1, y0, y1, x0);                               \
    double det, sgn, adet, tn, t, mx, my, mc, mz, me, dx, dy, dz, de, dt;     \
    int front;                                                                \
    T tf;                                                                     \
    if (!((e0 >= 0 && e1 >= 0 && e2 >= 0) || (e0 <= 0 && e1 <= 0 && e2 <= 0))) \
        return 0; /* outside, or NaN */                                       \
    det = e0 + e1 + e2; /* > 0 on the front face */                           \
    front = det > 0;                                                          \
    if ((flags & RTRI_CULL_BACK) && !front) return 0;                         \
    if ((flags & RTRI_CULL_FRONT) && front) return 0;                         \
    sgn = front ? 1.0 : -1.0;                                                 \
    adet = det * sgn;                                                         \
    if (!(adet > 0 && adet <= DBL_MAX)) return 0;                             \
    /* scaled depths z_i = sz c_i; t = sum(e_i z_i) / det */                  \
    tn = e0 * (double)(r->sz * c0) + e1 * (double)(r->sz * c1) +              \
         e2 * (double)(r->sz * c2);                                           \
    t = tn * sgn / adet;                                                      \
    if (!(t > (double)ray->tmin && t < (double)ray->tmax)) return 0;          \
    /* Conservative bound on |t - exact t| (cf. pbrt-v4, sec. 6.8.4).         \
       x_i = fl(fl(v-o) - fl(sx) c_i) with |sx| <= 1: at most 5 roundings on  \
       magnitudes <= |x_i| + 2|c_i|; likewise y_i; z_i: 3 roundings.         \
       Edge e = x y' - y x' with coordinate errors dx, dy: de below.         \
       T = sum e_i z_i: error dt_num; det = sum e_i: error 3 de + 2 roundings; \
       t = T/det: |dt| <= (dt_num + |t| ddet)/|det| plus one rounding. */     \
    mx = fabs((double)x0); if (fabs((double)x1) > mx) mx = fabs((double)x1);  \
    if (fabs((double)x2) > mx) mx = fabs((double)x2);                         \
    my = fabs((double)y0); if (fabs((double)y1) > my) my = fabs((double)y1);  \
    if (fabs((double)y2) > my) my = fabs((double)y2);                         \
    mc = fabs((double)c0); if (fabs((double)c1) > mc) mc = fabs((double)c1);  \
    if (fabs((double)c2) > mc) mc = fabs((double)c2);                         \
    mz = mc * fabs((double)r->sz);                                            \
    me = fabs(e0); if (fabs(e1) > me) me = fabs(e1);                          \
    if (fabs(e2) > me) me = fabs(e2);                                         \
    dx = RTRI__GAMMA(S, 5) * (mx + 2.0 * mc);                                 \
    dy = RTRI__GAMMA(S, 5) * (my + 2.0 * mc);                                 \
    dz = RTRI__GAMMA(S, 3) * mz;                                              \
    de = 2.0 * (RTRI__GAMMA(S, 2) * mx * my + dy * mx + dx * my + dx * dy);   \
    dt = 3.0 * (RTRI__GAMMA(S, 3) * me * mz + de * mz + dz * me + de * dz);   \
    dt = (dt + fabs(t) * (3.0 * de + RTRI__GAMMA(S, 2) * 3.0 * me)) / adet;   \
    dt = dt * (1.0 + RTRI__GAMMA(S, 4)) + RTRI__U_##S * fabs(t);              \
    if (!(t - dt > (double)ray->tmin)) return 0;                              \
    tf = (T)t;                                                                \
    if (!(tf > ray->tmin && tf < ray->tmax)) return 0;                        \
    hit->t = tf; hit->u = (T)(e1 / det); hit->v = (T)(e2 / det);              \
    hit->front = front;                                                       \
    return 1;                                                                 \
}                                                                             \
                                                                              \
RTRI_DEF int rtri_watertight_##S(const rtri_ray##S *ray, rtri_vec3##S v0,     \
                                 rtri_vec3##S v1, rtri_vec3##S v2,            \
                                 unsigned flags, rtri_hit##S *hit)            \
{                                                                             \
    rtri__wtray##S r;                                                         \
    if (!rtri__wt_setup_##S(&r, ray)) return 0;                               \
    return rtri__wt_test_##S(&r, ray, v0, v1, v2, flags, hit);                \
}

RTRI__DEFINE_FUNCS(float, f)
RTRI__DEFINE_FUNCS(double, d)

/* ---------------- C++: GLM overloads ---------------- */
#if defined(__cplusplus) && !defined(RTRI_NO_GLM)
#if defined(RTRI_GLM) && !defined(GLM_VERSION)
#include <glm/glm.hpp>
#endif
#if defined(GLM_VERSION)
#define RTRI_HAS_GLM 1
#define RTRI__DEFINE_GLM(T, S)                                                \
template <glm::qualifier Q>                                                   \
inline rtri_vec3##S vec(const glm::vec<3, T, Q> &v)                           \
{                                                                             \
    return rtri_vec3_##S(v.x, v.y, v.z);                                      \
}                                                                             \
inline glm::vec<3, T, glm::defaultp> to_glm(const rtri_vec3##S &v)            \
{                                                                             \
    return glm::vec<3, T, glm::defaultp>(v.x, v.y, v.z);                      \
}                                                                             \
template <glm::qualifier Q>                                                   \
inline rtri_ray##S make_ray(const glm::vec<3, T, Q> &org,                     \
                            const glm::vec<3, T, Q> &dir, T tmin = 0,         \
                            T tmax = RTRI__INF_##S)                           \
{                                                                             \
    rtri_ray##S r = rtri_ray_##S(vec(org), vec(dir));                         \
    r.tmin = tmin; r.tmax = tmax;                                             \
    return r;                                                                 \
}                                                                             \
template <glm::qualifier Q>                                                   \
inline bool moller(const rtri_ray##S &ray, const glm::vec<3, T, Q> &v0,       \
                   const glm::vec<3, T, Q> &v1, const glm::vec<3, T, Q> &v2,  \
                   rtri_hit##S &hit, unsigned flags = 0)                      \
{                                                                             \
    return rtri_moller_##S(&ray, vec(v0), vec(v1), vec(v2), flags, &hit) != 0; \
}                                                                             \
template <glm::qualifier Q>                                                   \
inline bool watertight(const rtri_ray##S &ray, const glm::vec<3, T, Q> &v0,   \
                       const glm::vec<3, T, Q> &v1,                           \
                       const glm::vec<3, T, Q> &v2, rtri_hit##S &hit,         \
                       unsigned flags = 0)                                    \
{                                                                             \
    return rtri_watertight_##S(&ray, vec(v0), vec(v1), vec(v2), flags, &hit) != 0; \
}                                                                             \
template <glm::qualifier Q>                                                   \
inline bool plane_prepare(rtri_plane##S &tri, const glm::vec<3, T, Q> &v0,    \
                          const glm::vec<3, T, Q> &v1,                        \
                          const glm::vec<3, T, Q> &v2)                        \
{                                                                             \
    return rtri_plane_prepare_##S(&tri, vec(v0), vec(v1), vec(v2)) != 0;      \
}                                                                             \
inline bool plane(const rtri_ray##S &ray, const rtri_plane##S &tri,           \
                  rtri_hit##S &hit, unsigned flags = 0)                       \
{                                                                             \
    return rtri_plane_##S(&ray, &tri, flags, &hit) != 0;                      \
}                                                                             \
inline glm::vec<3, T, glm::defaultp> hit_point(const rtri_ray##S &ray,        \
                                               const rtri_hit##S &hit)        \
{                                                                             \
    return to_glm(rtri_hit_point_##S(&ray, &hit));                            \
}                                                                             \
inline T hit_distance(const rtri_ray##S &ray, const rtri_hit##S &hit)         \
{                                                                             \
    return rtri_hit_distance_##S(&ray, &hit);                                 \
}

namespace rtri {
RTRI__DEFINE_GLM(float, f)
RTRI__DEFINE_GLM(double, d)
} /* namespace rtri */
#endif /* GLM_VERSION */
#endif /* __cplusplus */

#endif /* RTRI_H */

/*
MIT License

Copyright (c) 2026 the rtri authors

Permission is hereby granted, free of charge, to any person obtaining a copy
of this software and associated documentation files (the "Software"), to deal
in the Software without restriction, including without limitation the rights
to use, copy, modify, merge, publish, distribute, sublicense, and/or sell
copies of the Software, and to permit persons to whom the Software is
furnished to do so, subject to the following conditions:

The above copyright notice and this permission notice shall be included in all
copies or substantial portions of the Software.

THE SOFTWARE IS PROVIDED "AS IS", WITHOUT WARRANTY OF ANY KIND, EXPRESS OR
IMPLIED, INCLUDING BUT NOT LIMITED TO THE WARRANTIES OF MERCHANTABILITY,
FITNESS FOR A PARTICULAR PURPOSE AND NONINFRINGEMENT. IN NO EVENT SHALL THE
AUTHORS OR COPYRIGHT HOLDERS BE LIABLE FOR ANY CLAIM, DAMAGES OR OTHER
LIABILITY, WHETHER IN AN ACTION OF CONTRACT, TORT OR OTHERWISE, ARISING FROM,
OUT OF OR IN CONNECTION WITH THE SOFTWARE OR THE USE OR OTHER DEALINGS IN THE
SOFTWARE.
*/
