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
       to silence it).  Contraction into FMA: under clang, rtri.h turns it
       off for its own code (#pragma STDC FP_CONTRACT OFF, restored to the
       command line's setting at its end), so clang's default
       -ffp-contract=on changes nothing.  gcc ignores that pragma; its
       -ffp-contract=fast (the default in GNU modes, with an FMA target:
       -march=native on x86-64, every aarch64) and clang's =fast are safe
       for the watertight test, whose edge signs are written so that fusion
       cannot change them, but can change the last bits of Moller-Trumbore's
       and the plane test's results, differently at two call sites of the
       same routine; build with -ffp-contract=off (or -std=c99/c11, which
       implies it in gcc) if you need those bitwise reproducible.

   THE ROUTINES, WHAT THEY COST, WHEN TO PICK THEM
     int rtri_moller_f(const rtri_rayf *ray, rtri_vec3f v0, rtri_vec3f v1,
                       rtri_vec3f v2, unsigned flags, rtri_hitf *hit);
       Two cross products and four dot products per test (one cross and two
       dot products when the first barycentric test fails, as it does on
       most tests: an early exit that predicts well), one division only
       for hits; for a hit, t is recomputed in double from the plane through
       v0 (e2.(s x e1)/det cancels on thin triangles and long rays).  Needs
       nothing but the three vertices: pick it when triangles change every
       frame or memory is tight.  Not watertight: a ray aimed at a shared
       edge can miss both triangles by rounding.

     int rtri_plane_prepare_f(rtri_planef *tri, rtri_vec3f v0, rtri_vec3f v1,
                              rtri_vec3f v2);
     int rtri_plane_f(const rtri_rayf *ray, const rtri_planef *tri,
                      unsigned flags, rtri_hitf *hit);
       The method of the classic answer "precompute the plane and an in-plane
       frame": prepare stores the unit normal n, the anchor vertex v0 and two
       in-plane vectors n1, n2 (the dual basis of the edges: the barycentric
       coordinates as two more planes, as in Havel & Herout 2010, in place of
       the answer's orthonormal frame and slopes) in 48 bytes (float) or 96
       (double).  A test is two dot products and a division for
       t = n.(v0-org) / n.dir, then two dot products for u, v: the fewest
       operations of the three and no cross product.  Unlike the answer's
       code it evaluates n.(v0-org) rather than n_d - n.org (which cancels
       for a triangle far from the coordinate origin) and moves the hit point
       along dir, not along n.  Pick it when the same triangles are tested
       many times.  prepare returns 0 for a zero-area or non-finite triangle,
       and such a prepared triangle never hits.  Not watertight.

     int rtri_watertight_f(const rtri_rayf *ray, rtri_vec3f v0, rtri_vec3f v1,
                           rtri_vec3f v2, unsigned flags, rtri_hitf *hit);
       Translates the vertices to the ray origin, permutes so the dominant
       axis of dir is z, shears so the ray is the z axis, and evaluates three
       2D edge functions whose signs are exact (float: the products of floats
       are formed exactly in double; double: when a result is within
       rounding of zero it is recomputed with an error-free FMA formula).
       So every point is classified consistently on both sides of a shared
       edge: no ray slips through a closed mesh.  For a hit, t is that of
       the plane through v0, computed in double relative to v0 (accurate on
       slivers and far from the coordinate origin), and it is accepted only
       when it exceeds tmin by more than a bound on its own rounding error
       (derived in the code): a reported hit is never behind the origin in
       exact arithmetic.  (A ray restarted at a computed hit point may still
       hit the same triangle when its origin rounded to the front side:
       offset the origin or raise tmin for that.)  It returns early when
       the ray lies outside the bounding box of the sheared triangle (exact,
       so the verdict is the same).  About the cost of Moller-Trumbore.  Pick it for rendering closed meshes, inside/outside
       tests, and anywhere a missed hit is a bug.

     rtri_vec3f rtri_hit_point_f(const rtri_rayf *ray, const rtri_hitf *hit);
       org + t*dir.
     float rtri_hit_distance_f(const rtri_rayf *ray, const rtri_hitf *hit);
       t*|dir|, the distance from the ray origin (overflow-safe norm).
     rtri_vec3f rtri_vec3_f(float x, float y, float z);
     rtri_rayf rtri_ray_f(rtri_vec3f org, rtri_vec3f dir);   tmin 0, tmax inf

     Every name above exists with _d for double.  All functions are
     static inline, allocate nothing, touch no global state: thread-safe.

   BATCH: ONE RAY AGAINST MANY TRIANGLES
     Build a set once (from a soup or an indexed mesh), query it per ray:
       rtri_batchf set;
       size_t i;
       int err = rtri_batch_build_f(&set, RTRI_BATCH_VERTS, xyz, nverts, 0,
                                    idx, 0, ntris, NULL, 0);
       if (err) fprintf(stderr, "%s\n", rtri_batch_error(err));
       if (rtri_batch_watertight_f(&set, &ray, 0, &hit, &i)) ... triangle i
       rtri_batch_free_f(&set);

     int rtri_batch_build_f(rtri_batchf *set, unsigned kind,
                            const float *verts, size_t nverts, size_t vstride,
                            const unsigned *idx, size_t istride, size_t ntris,
                            void *mem, size_t mem_bytes);
       kind: RTRI_BATCH_VERTS for the Moller and watertight queries, or
       RTRI_BATCH_PLANE for the plane query (each triangle prepared by
       rtri_plane_prepare_f).  Vertex k is at byte offset k*vstride of verts
       (0: packed x,y,z); triangle j's three indices at byte offset j*istride
       of idx (0: packed); idx NULL: a soup, triangle j is vertices 3j..3j+2.
       Strides must be multiples of the element size.  Every index is
       checked before anything is read or allocated: one >= nverts returns
       RTRI_BATCH_EINDEX with set->bad = that triangle.  mem NULL: memory
       from RTRI_MALLOC, released by rtri_batch_free_f; otherwise the
       caller's buffer (any alignment) of rtri_batch_bytes_f(kind, ntris)
       bytes, which rtri_batch_free_f leaves alone.  Returns RTRI_BATCH_OK
       (0) or a negative code; rtri_batch_error(code) gives its message.
     Layout: structure-of-arrays blocks of 16 triangles (float) or 8
       (double), 64-byte aligned, the last one padded with zero triangles
       (which never hit).  Bytes per triangle: VERTS 36 (float) / 72
       (double): v0, v1, v2; PLANE 48 / 96: n, v0, n1, n2; plus 63 bytes
       of alignment slack per set.
     int rtri_batch_moller_f(const rtri_batchf *set, const rtri_rayf *ray,
                             unsigned flags, rtri_hitf *hit, size_t *index);
     int rtri_batch_plane_f(...), rtri_batch_watertight_f(...): the same.
       The closest hit in (tmin, tmax): returns 1 and fills *hit and *index
       (index may be NULL); a miss returns 0 and writes nothing.  tmax
       shrinks as hits are found.  flags: RTRI_CULL_BACK, RTRI_CULL_FRONT;
       RTRI_ANY_HIT stops at the first triangle (in index order) that hits,
       for shadow rays; RTRI_NO_UV leaves hit->u and hit->v unwritten.  A
       query on a set of the other kind, or a NULL set, is a miss.
     What they return: exactly what the scalar routine returns in the loop
         for (i = 0; i < n; i++)
             if (rtri_moller_f(&r, v0[i], v1[i], v2[i], flags, &h)) {
                 r.tmax = h.t; best = i;   (RTRI_ANY_HIT: and stop)
             }
       the same index and bitwise the same t, u, v, front.  A block of lanes
       runs the scalar routine's combined test on every triangle (Moller,
       plane: the same expressions in the same order; watertight: a filter
       proved never to drop a triangle whose edge signs the scalar test can
       accept), and each lane that passes is confirmed, in index order, by
       the scalar routine itself, which also computes the hit record.  So
       barycentrics are computed for the few confirmed triangles only and
       RTRI_NO_UV saves nothing measurable.  Caveat: with gcc's FMA
       contraction (its default in GNU modes with an FMA target such as
       -march=native or any aarch64, or -ffp-contract=fast anywhere)
       compilers fuse the same source differently at different inlining
       sites, so two calls of the scalar rtri_moller_f or rtri_plane_f can
       already differ in the last bit, and the batch agrees with a user's
       loop only up to that.  clang's default (-ffp-contract=on) does not
       reach rtri.h's code (see NUMERICAL CONTRACT): every path equals the
       scalar loop bit for bit there (tests/batch, test_batch_clang_*).  The
       watertight batch keeps the scalar verdicts under any contraction and
       never leaks (tests/batch checks it in every build).
     Cost (bench/batch_bench.c, one core of an AMD EPYC Zen2, gcc 12 -O3
       -march=native -ffp-contract=off, AVX2 path, random rays, closest
       hit, 1,000 to 100,000 triangles; docs/batch-run.md): float 0.81-0.87
       ns per ray-triangle test (plane), 1.00-1.19 (Moller, watertight),
       i.e. 17-26x GLM's glm::intersectRayTriangle loop in the same process;
       double 1.70-2.19 (plane), 2.04-2.36 (Moller, watertight), 9-12x GLM.
       Contraction into FMA (gcc's GNU-mode default) is 8-15% faster still.
       At 1,000,000 triangles (36 MB, past the caches) the loop is bound by
       memory: float 2.71-3.60 ns, 1.26-1.31x the time to read the same set
       and 1.29x bytes/triangle over the measured read bandwidth (double
       1.24-1.26x).  Without -march (x86-64 SSE2) and RTRI_NO_SIMD: float
       2.0-2.6 ns (8-10x GLM), double 4.2-5.3 ns (3.8-4.8x GLM).
     Code paths, chosen at compile time (RTRI_BATCH_PATH names the one
       compiled: "avx2", "neon" or "portable"): with __AVX2__ (-mavx2,
       -march=native on x86-64) the per-block tests use AVX2 intrinsics
       (rtri__vmask_*, 8-19% faster than the compiler's own vectorization
       of the portable loops, measured before they worked two registers at
       a time, which gained another 7-11%); on aarch64 (__ARM_NEON, which
       every aarch64 target defines) the same tests in NEON intrinsics,
       4 floats or 2 doubles per register; otherwise, or with
       RTRI_NO_SIMD, plain C loops over the 16 or 8 lanes of a block, which
       gcc and clang vectorize (SSE2 at -O2 on x86-64).  Every path returns
       the same hits (tests/batch compares each with the scalar loop, and
       the AVX2 and NEON lane masks with the portable ones).  The NEON path
       is tested under QEMU user mode only (cmake --workflow --preset
       test-aarch64, a cross build); it has not been timed on Arm hardware.
       As a rough cost proxy (instructions counted under QEMU, not a
       timing), gcc 12 -O3 runs about as many per block on it as on its own
       vectorization of the portable loops (float Moller: 382 vs 374 when
       no lane passes).
       No AVX-512 intrinsics yet.  The flags are tested once per block
       outside the lane arithmetic (constant and run-time flags measure the
       same).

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
     RTRI_MALLOC(n), RTRI_FREE(p)  the batch sets' allocator when the caller
                                gives no memory (define both or neither;
                                default malloc and free from <stdlib.h>)
     RTRI_NO_BATCH              leave out the batch section
     RTRI_NO_SIMD               force the portable batch path (no AVX2 or
                                NEON intrinsics even where __AVX2__ or
                                __ARM_NEON is defined)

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

/* No contraction into FMA inside rtri.h where the compiler lets a header say
   so: clang honours the C99 pragma under its default -ffp-contract=on, so
   the scalar routines, the portable lanes and the intrinsics round alike and
   the batch answers equal the scalar loop's bit for bit (-ffp-contract=fast
   overrides pragmas; gcc ignores them, see NUMERICAL CONTRACT).  DEFAULT at
   the end of the header restores the command line's setting. */
#if defined(__clang__)
#define RTRI__FP_PRAGMAS
#pragma STDC FP_CONTRACT OFF
#endif

#if defined(__FAST_MATH__) && !defined(RTRI_NO_FAST_MATH_WARNING)
#warning "rtri.h: -ffast-math breaks NaN handling and watertightness; rtri needs IEEE semantics"
#endif

#ifndef RTRI_DEF
#define RTRI_DEF static inline
#endif

/* private kernels that must be specialized on constant arguments */
#if defined(__GNUC__)
#define RTRI__KERNEL static inline __attribute__((always_inline))
#elif defined(_MSC_VER)
#define RTRI__KERNEL static __forceinline
#else
#define RTRI__KERNEL static inline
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
/* +-1 with the sign of x, without a branch (a data-dependent select on the
   facing of random triangles mispredicts half the time) */
RTRI_DEF float rtri__sign_f(float x) { return copysignf(1.0f, x); }
RTRI_DEF double rtri__sign_d(double x) { return copysign(1.0, x); }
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

/* t where the ray org + t*dir meets the plane through p0 with normal
   (p1-p0) x (p2-p0), in double, for the hit paths of Moller-Trumbore and the
   watertight test: edges relative to p0 keep it accurate on slivers and far
   from the coordinate origin, where e2.(s x e1)/det and sum(e_i z_i)/det
   cancel.  *dt bounds its rounding error, derived from its own operations:
   f = fl(p - p0): 1 rounding; n_k = f1_j f2_l - f1_l f2_j: <= 4 more on
   N_k = |f1_j f2_l| + |f1_l f2_j|; num = n.q with q = fl(p0 - org) and
   den = n.dir: 3 more each, on sum (N_k + |n_k|)|q_k| resp. |dir_k|;
   t = num/den: |dt| <= (dnum + |t| dden) / (|den| - dden) + u|t|.
   Returns 0 when |den| is within its error bound (the plane's tilt
   against the ray is unknown). */
RTRI_DEF int rtri__plane_t(double p0x, double p0y, double p0z, double p1x,
                           double p1y, double p1z, double p2x, double p2y,
                           double p2z, double ox, double oy, double oz,
                           double dx, double dy, double dz, double *t,
                           double *dt)
{
    double qx = p0x - ox, qy = p0y - oy, qz = p0z - oz;
    double f1x = p1x - p0x, f1y = p1y - p0y, f1z = p1z - p0z;
    double f2x = p2x - p0x, f2y = p2y - p0y, f2z = p2z - p0z;
    double nx = f1y * f2z - f1z * f2y, ny = f1z * f2x - f1x * f2z;
    double nz = f1x * f2y - f1y * f2x;
    double bx = fabs(f1y * f2z) + fabs(f1z * f2y) + fabs(nx);
    double by = fabs(f1z * f2x) + fabs(f1x * f2z) + fabs(ny);
    double bz = fabs(f1x * f2y) + fabs(f1y * f2x) + fabs(nz);
    double num = nx * qx + ny * qy + nz * qz;
    double den = nx * dx + ny * dy + nz * dz;
    double dnum = RTRI__GAMMA(d, 9) * (bx * fabs(qx) + by * fabs(qy) + bz * fabs(qz));
    double dden = RTRI__GAMMA(d, 8) * (bx * fabs(dx) + by * fabs(dy) + bz * fabs(dz));
    if (!(fabs(den) > dden)) return 0;
    *t = num / den;
    *dt = (dnum + fabs(*t) * dden) / (fabs(den) - dden) * (1.0 + RTRI__GAMMA(d, 2)) +
          RTRI__U_d * fabs(*t);
    return 1;
}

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
        int kx, ky, kz; /* kz: dominant axis of dir; kx, ky follow it cyclically */ \
        int flip;       /* dir[kz] < 0: the 2D frame is mirrored */           \
        T sx, sy;       /* shear: x' = x - sx z, y' = y - sy z */             \
        T ox, oy, oz;   /* origin, permuted */                                \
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
/* Branch-light: everything is computed, then one combined test, which a     \
   closest-hit loop predicts well (most triangles miss); the divisions are   \
   done for hits only. */                                                     \
RTRI_DEF int rtri_moller_##S(const rtri_ray##S *ray, rtri_vec3##S v0,         \
                             rtri_vec3##S v1, rtri_vec3##S v2,                \
                             unsigned flags, rtri_hit##S *hit)                \
{                                                                             \
    rtri_vec3##S e1 = rtri__sub_##S(v1, v0), e2 = rtri__sub_##S(v2, v0);      \
    rtri_vec3##S p = rtri__cross_##S(ray->dir, e2);                           \
    rtri_vec3##S s = rtri__sub_##S(ray->org, v0);                             \
    rtri_vec3##S q;                                                           \
    T det = rtri__dot_##S(e1, p); /* = -dot(dir, e1 x e2): > 0 on the front */ \
    int front = det > 0;                                                      \
    T sgn = rtri__sign_##S(det), adet = rtri__abs_##S(det);                   \
    T u = sgn * rtri__dot_##S(s, p);        /* u * adet */                    \
    T v, tn, t;                                                               \
    /* one early exit: most tests of a ray against small triangles have u  \
       outside [0, adet], so this branch predicts well on random and camera  \
       rays alike (1,000 triangles, gcc 12 -O2: 10.2 -> 7.1 ns per test on   \
       both); u <= adet follows from the full test (v >= 0, u + v <= adet),  \
       so no verdict changes.  A second exit, on v, measured slower. */      \
    if ((u >= 0) + (u <= adet) != 2) return 0;                                \
    q = rtri__cross_##S(s, e1);                                               \
    v = sgn * rtri__dot_##S(ray->dir, q); /* v * adet */                      \
    tn = sgn * rtri__dot_##S(e2, q);      /* t * adet */                      \
    /* adet: exactly zero (parallel), NaN and infinity fail; NaN anywhere     \
       else fails its comparison */                                           \
    /* a count, not a chain of &: gcc -march=native and clang split such a  \
       chain into branches that mispredict on random triangles */             \
    int ok = (adet > 0) + (adet <= RTRI__MAX_##S) + (u >= 0) + (v >= 0) +     \
             (u + v <= adet) + (tn > ray->tmin * adet) +                      \
             (tn < ray->tmax * adet) == 7;                                    \
    if (flags & RTRI_CULL_BACK) ok &= front;                                  \
    if (flags & RTRI_CULL_FRONT) ok &= !front;                                \
    if (!ok) return 0;                                                        \
    /* hit path: e2.(s x e1)/det cancels on caps and long rays; report t of   \
       the triangle's plane instead (rtri__plane_t), falling back to it only  \
       when that plane's tilt against the ray is lost in rounding */          \
    {                                                                         \
        double tp, dtp;                                                       \
        if (rtri__plane_t(v0.x, v0.y, v0.z, v1.x, v1.y, v1.z, v2.x, v2.y, v2.z, \
                          ray->org.x, ray->org.y, ray->org.z, ray->dir.x,     \
                          ray->dir.y, ray->dir.z, &tp, &dtp))                 \
            t = (T)tp;                                                        \
        else                                                                  \
            t = tn / adet;                                                    \
    }                                                                         \
    if (!(t > ray->tmin && t < ray->tmax)) return 0; /* t itself, rounded */  \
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
    T num = rtri__dot_##S(tri->n, q);                                         \
    T det = rtri__dot_##S(tri->n, ray->dir); /* < 0 on the front face */      \
    /* Divide first: a zero det gives +-inf or NaN, which fail the interval   \
       test below, as does NaN from any non-finite input or from a prepared   \
       degenerate triangle (n = 0). */                                        \
    T t = num / det, u, v;                                                    \
    int front = det < 0, ok;                                                  \
    /* hit point relative to v0, then its coordinates in the dual frame */    \
    p = rtri_vec3_##S(t * ray->dir.x - q.x, t * ray->dir.y - q.y,             \
                      t * ray->dir.z - q.z);                                  \
    u = rtri__dot_##S(tri->n1, p);                                            \
    /* one early exit, as in rtri_moller (u <= 1 follows from the full      \
       test): 1,000 triangles, gcc 12 -O2, 6.7 -> 5.9 ns per test, random and \
       camera rays alike */                                                   \
    if ((u >= 0) + (u <= 1) != 2) return 0;                                   \
    v = rtri__dot_##S(tri->n2, p);                                            \
    ok = (t > ray->tmin) + (t < ray->tmax) + (u >= 0) + (v >= 0) +            \
         (u + v <= 1) == 5; /* a count: see rtri_moller */                    \
    if (flags & RTRI_CULL_BACK) ok &= front;                                  \
    if (flags & RTRI_CULL_FRONT) ok &= !front;                                \
    if (!ok) return 0;                                                        \
    hit->t = t; hit->u = u; hit->v = v; hit->front = front;                   \
    return 1;                                                                 \
}                                                                             \
                                                                              \
/* ---------------- watertight (Woop, Benthin & Wald 2013) ---------------- */ \
/* per-ray part: returns 0 for a zero, NaN or infinite direction */           \
RTRI_DEF int rtri__wt_setup_##S(rtri__wtray##S *r, const rtri_ray##S *ray)    \
{                                                                             \
    T ax = rtri__abs_##S(ray->dir.x), ay = rtri__abs_##S(ray->dir.y);         \
    T az = rtri__abs_##S(ray->dir.z), dx, dy, dz;                             \
    /* one branch on the dominant axis; kx, ky follow kz cyclically */        \
    if (ax > ay && ax > az) {                                                 \
        r->kx = 1; r->ky = 2; r->kz = 0;                                      \
        dx = ray->dir.y; dy = ray->dir.z; dz = ray->dir.x;                    \
        r->ox = ray->org.y; r->oy = ray->org.z; r->oz = ray->org.x;           \
    } else if (ay > az) {                                                     \
        r->kx = 2; r->ky = 0; r->kz = 1;                                      \
        dx = ray->dir.z; dy = ray->dir.x; dz = ray->dir.y;                    \
        r->ox = ray->org.z; r->oy = ray->org.x; r->oz = ray->org.y;           \
    } else {                                                                  \
        r->kx = 0; r->ky = 1; r->kz = 2;                                      \
        dx = ray->dir.x; dy = ray->dir.y; dz = ray->dir.z;                    \
        r->ox = ray->org.x; r->oy = ray->org.y; r->oz = ray->org.z;           \
    }                                                                         \
    /* zero, NaN or infinite dominant component */                            \
    if (!(rtri__abs_##S(dz) > 0 && rtri__abs_##S(dz) <= RTRI__MAX_##S)) return 0; \
    /* instead of swapping kx and ky to keep the winding (as the paper does), \
       remember the mirror and flip the front/back verdict */                 \
    r->flip = dz < 0;                                                         \
    dz = (T)1 / dz;                                                           \
    r->sx = dx * dz;                                                          \
    r->sy = dy * dz;                                                          \
    return 1;                                                                 \
}                                                                             \
                                                                              \
/* The 2D verdict and the plane's t must describe one point: org + t*dir    \
   within the triangle's bounding box, widened by the 2D test's error (16u   \
   of the largest |vertex - org|, as the BVH's box test) and by t's.  A ray  \
   almost in the triangle's plane can pass the 2D test (its rounded shear is \
   a slightly different direction) while the plane meets the exact ray far  \
   from the triangle: such a "hit" is no point of the triangle, a miss. */   \
RTRI_DEF int rtri__wt_near_##S(const rtri__wtray##S *r, const rtri_ray##S *ray, \
                               T px0, T py0, T pz0, T px1, T py1, T pz1,      \
                               T px2, T py2, T pz2, double t, double dt)      \
{                                                                             \
    const double v[3][3] = {{px0, py0, pz0}, {px1, py1, pz1}, {px2, py2, pz2}}; \
    const double o[3] = {r->ox, r->oy, r->oz};                                \
    const double d[3] = {RTRI__COMP(ray->dir, r->kx), RTRI__COMP(ray->dir, r->ky), \
                         RTRI__COMP(ray->dir, r->kz)};                        \
    double m = 0, dmax = 0, margin;                                           \
    int a, i;                                                                 \
    for (a = 0; a < 3; a++) {                                                 \
        for (i = 0; i < 3; i++) {                                             \
            double e = fabs(v[i][a] - o[a]);                                  \
            m = e > m ? e : m;                                                \
        }                                                                     \
        dmax = fabs(d[a]) > dmax ? fabs(d[a]) : dmax;                         \
    }                                                                         \
    /* 16u m (the 2D test), t's error along dir, 4 roundings of p */         \
    margin = 16.0 * RTRI__U_##S * m + dt * dmax + 4.0 * RTRI__U_d * (m + fabs(t) * dmax); \
    for (a = 0; a < 3; a++) {                                                 \
        double p = o[a] + t * d[a];                                           \
        double lo = v[0][a] < v[1][a] ? v[0][a] : v[1][a];                    \
        double hi = v[0][a] > v[1][a] ? v[0][a] : v[1][a];                    \
        lo = v[2][a] < lo ? v[2][a] : lo;                                     \
        hi = v[2][a] > hi ? v[2][a] : hi;                                     \
        if (!(p >= lo - margin && p <= hi + margin)) return 0;                \
    }                                                                         \
    return 1;                                                                 \
}                                                                             \
                                                                              \
/* the hit path of the watertight test: t, its bound, the stores */         \
RTRI_DEF int rtri__wt_finish_##S(const rtri__wtray##S *r, const rtri_ray##S *ray, \
                                 T px0, T py0, T pz0, T px1, T py1, T pz1,    \
                                 T px2, T py2, T pz2, double e1, double e2,   \
                                 double det, int front, rtri_hit##S *hit)     \
{                                                                             \
    double t;                                                                 \
    T tf;                                                                     \
    /* The hit is decided.  The reported t is that of the plane through v0  \
       (rtri__plane_t), with its error bound: t must surely exceed tmin. */   \
    double dt;                                                                \
    if (!rtri__plane_t(px0, py0, pz0, px1, py1, pz1, px2, py2, pz2,          \
                       r->ox, r->oy, r->oz, RTRI__COMP(ray->dir, r->kx),      \
                       RTRI__COMP(ray->dir, r->ky), RTRI__COMP(ray->dir, r->kz), \
                       &t, &dt))                                              \
        return 0; /* the plane is too uncertain to place the hit */          \
    if (!(t - dt > (double)ray->tmin && t < (double)ray->tmax)) return 0;     \
    if (!rtri__wt_near_##S(r, ray, px0, py0, pz0, px1, py1, pz1, px2, py2, pz2, t, dt)) \
        return 0;                                                             \
    tf = (T)t;                                                                \
    if (!(tf > ray->tmin && tf < ray->tmax)) return 0;                        \
    hit->t = tf; hit->u = (T)(e1 / det); hit->v = (T)(e2 / det);              \
    hit->front = front;                                                       \
    return 1;                                                                 \
}                                                                             \
                                                                              \
/* per-triangle part, on the vertices' (kx, ky, kz) components */             \
RTRI__KERNEL int rtri__wt_core_##S(const rtri__wtray##S *r, const rtri_ray##S *ray, \
                               T px0, T py0, T pz0, T px1, T py1, T pz1,      \
                               T px2, T py2, T pz2, unsigned flags,           \
                               rtri_hit##S *hit)                              \
{                                                                             \
    /* vertices relative to the origin, sheared: the ray is the +z axis */    \
    T c0 = pz0 - r->oz, c1 = pz1 - r->oz, c2 = pz2 - r->oz;                   \
    T x0 = (px0 - r->ox) - r->sx * c0;                                        \
    T x1 = (px1 - r->ox) - r->sx * c1;                                        \
    T x2 = (px2 - r->ox) - r->sx * c2, y0, y1, y2;                            \
    T blo = x0 < x1 ? x0 : x1, bhi = x0 > x1 ? x0 : x1;                       \
    blo = x2 < blo ? x2 : blo; bhi = x2 > bhi ? x2 : bhi;                     \
    /* early exits: the ray (the origin here) outside the bounding box of   \
       the projected vertices, which holds the triangle; exact, so no        \
       verdict changes, and taken on most tests (predictable branches) */    \
    if ((blo > 0) + (bhi < 0) != 0) return 0;                                 \
    y0 = (py0 - r->oy) - r->sy * c0;                                          \
    y1 = (py1 - r->oy) - r->sy * c1;                                          \
    y2 = (py2 - r->oy) - r->sy * c2;                                          \
    blo = y0 < y1 ? y0 : y1; bhi = y0 > y1 ? y0 : y1;                         \
    blo = y2 < blo ? y2 : blo; bhi = y2 > bhi ? y2 : bhi;                     \
    if ((blo > 0) + (bhi < 0) != 0) return 0;                                 \
    /* 2D edge functions with exact signs; e0/det is the weight of v0 */      \
    double e0 = rtri__edge_##S(x2, y1, y2, x1);                               \
    double e1 = rtri__edge_##S(x0, y2, y0, x2);                               \
    double e2 = rtri__edge_##S(x1, y0, y1, x0);                               \
    double det = e0 + e1 + e2;                                                \
    double lo = e0 < e1 ? e0 : e1, hi = e0 > e1 ? e0 : e1; /* minsd, maxsd */ \
    int front = (det > 0) != r->flip, ok;                                     \
    lo = e2 < lo ? e2 : lo;                                                   \
    hi = e2 > hi ? e2 : hi;                                                   \
    /* inside: all edge functions of one sign.  NaN in any of them makes det  \
       NaN, which fails; so do a zero (degenerate or parallel) and an         \
       infinite det.  The interval is tested on the hit path. */              \
    ok = ((lo >= 0) | (hi <= 0)) + (fabs(det) > 0) + (fabs(det) <= DBL_MAX) == 3; \
    if (flags & RTRI_CULL_BACK) ok &= front;                                  \
    if (flags & RTRI_CULL_FRONT) ok &= !front;                                \
    if (!ok) return 0;                                                        \
    return rtri__wt_finish_##S(r, ray, px0, py0, pz0, px1, py1, pz1, px2, py2, pz2, \
                               e1, e2, det, front, hit);                      \
}                                                                             \
                                                                              \
/* per-triangle part; tmin and tmax come from ray.  One branch on the         \
   dominant axis (the same for every triangle a ray meets), three inlined     \
   copies of the core: no selects, no copies through memory. */               \
RTRI_DEF int rtri__wt_test_##S(const rtri__wtray##S *r, const rtri_ray##S *ray, \
                               rtri_vec3##S v0, rtri_vec3##S v1,              \
                               rtri_vec3##S v2, unsigned flags,               \
                               rtri_hit##S *hit)                              \
{                                                                             \
    switch (r->kz) {                                                          \
    case 0: return rtri__wt_core_##S(r, ray, v0.y, v0.z, v0.x, v1.y, v1.z, v1.x, v2.y, v2.z, v2.x, flags, hit); \
    case 1: return rtri__wt_core_##S(r, ray, v0.z, v0.x, v0.y, v1.z, v1.x, v1.y, v2.z, v2.x, v2.y, flags, hit); \
    default: return rtri__wt_core_##S(r, ray, v0.x, v0.y, v0.z, v1.x, v1.y, v1.z, v2.x, v2.y, v2.z, flags, hit); \
    }                                                                         \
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

/* ---------------- batch: one ray against many triangles ---------------- */
#ifndef RTRI_NO_BATCH
#include <stddef.h>
#include <stdint.h>
#if !defined(RTRI_MALLOC) && !defined(RTRI_FREE)
#include <stdlib.h>
#define RTRI_MALLOC(n) malloc(n)
#define RTRI_FREE(p) free(p)
#elif !defined(RTRI_MALLOC) || !defined(RTRI_FREE)
#error "rtri.h: define both RTRI_MALLOC and RTRI_FREE, or neither"
#endif

#define RTRI_ANY_HIT 4u /* batch: stop at the first hit (occlusion rays) */
#define RTRI_NO_UV   8u /* batch: hit->u, hit->v are not written */

#define RTRI_BATCH_VERTS 1u /* layout for rtri_batch_moller_* and _watertight_* */
#define RTRI_BATCH_PLANE 2u /* layout for rtri_batch_plane_* */

#define RTRI_BATCH_OK      0
#define RTRI_BATCH_EARG   -1 /* NULL pointer, bad kind or stride, size overflow */
#define RTRI_BATCH_EINDEX -2 /* an index >= nverts; set->bad names the triangle */
#define RTRI_BATCH_ENOMEM -3 /* RTRI_MALLOC returned NULL */
#define RTRI_BATCH_ESPACE -4 /* caller memory smaller than rtri_batch_bytes_* */

RTRI_DEF const char *rtri_batch_error(int code)
{
    switch (code) {
    case RTRI_BATCH_OK: return "ok";
    case RTRI_BATCH_EARG: return "rtri batch: bad argument (NULL pointer, unknown kind, "
                                 "stride too small or not a multiple of the element size, "
                                 "or size overflow)";
    case RTRI_BATCH_EINDEX: return "rtri batch: vertex index out of range (see set->bad)";
    case RTRI_BATCH_ENOMEM: return "rtri batch: out of memory";
    case RTRI_BATCH_ESPACE: return "rtri batch: memory given is smaller than rtri_batch_bytes_*";
    default: return "rtri batch: unknown error code";
    }
}

/* Software prefetch of the block RTRI__AHEAD blocks ahead (VERTS sets): on
   a 1M-triangle float set (36 MB, past the caches) it took the watertight
   query from 4.6 to 2.7 ns per test and Moller from 3.2 to 2.9 on the
   development machine; the plane query is faster without it. */
#if defined(__GNUC__)
#define RTRI__PREFETCH(p) __builtin_prefetch(p)
#else
#define RTRI__PREFETCH(p) ((void)(p))
#endif
#define RTRI__AHEAD 6

/* lanes per block: 16 floats or 8 doubles (two AVX2 registers, one AVX-512
   register; measured 5-10% faster than 8/4 for float with AVX2, and 3.7x for
   the double plane test, which gcc 12 does not vectorize at 4 lanes) */
#define RTRI__W_f 16
#define RTRI__W_d 8
/* The portable lane masks, 0 or 1: int for float; double for double, which
   gcc 12 vectorizes for plain x86-64 SSE2 (no 64-bit integer compares there;
   a long long mask left the Moller and plane lanes scalar: 9.7 -> 5.3 ns
   (Moller), 7.3 -> 4.3 ns (plane), 10 -> 5 ns (watertight) per test at -O2).
   "Any lane alive" is an OR inside the lane loop for int (10% faster for
   float than a second loop) and a max after it for double (gcc 12 vectorizes
   no floating-point max reduction inside the loop). */
#define RTRI__MW_f int
#define RTRI__MW_d double
#define RTRI__ANY_IN_f(a, m) ((a) |= (m))
#define RTRI__ANY_IN_d(a, m) ((void)0)
#define RTRI__ANY_OUT_f(a, m) ((void)0)
#define RTRI__ANY_OUT_d(a, m) ((a) = (m) > (a) ? (m) : (a))
/* smallest positive subnormal (FLT_TRUE_MIN is C11) */
#define RTRI__TINY_f (FLT_MIN * FLT_EPSILON)
#define RTRI__TINY_d (DBL_MIN * DBL_EPSILON)
#define RTRI__ALIGN 64

/* The public Moller and plane queries: the kernel over blocks of KIND
   (MASK, TEST, AHEAD as in RTRI__BATCH_SCAN below), and the public function
   calling two copies of it, without culling (the usual case, no culling
   code at all) and with it, whether the caller's flags are constant or not. */
#define RTRI__BATCH_QUERY(NAME, S, T, KIND, AHEAD, MASK, TEST)                \
RTRI__KERNEL int rtri__batch_##NAME##_k_##S(const rtri_batch##S *set,         \
                                            const rtri_ray##S *ray0,          \
                                            unsigned flags, rtri_hit##S *hit, \
                                            size_t *index, int cb, int cf)    \
{                                                                             \
    RTRI__BATCH_VARS(S);                                                      \
    RTRI__BATCH_START(KIND);                                                  \
    RTRI__BATCH_SCAN(S, T, KIND, AHEAD, MASK, TEST);                          \
}                                                                             \
RTRI_DEF int rtri_batch_##NAME##_##S(const rtri_batch##S *set,                \
                                     const rtri_ray##S *ray0, unsigned flags, \
                                     rtri_hit##S *hit, size_t *index)         \
{                                                                             \
    if (!(flags & (RTRI_CULL_BACK | RTRI_CULL_FRONT)))                        \
        return rtri__batch_##NAME##_k_##S(set, ray0, flags, hit, index, 0, 0); \
    return rtri__batch_##NAME##_k_##S(set, ray0, flags, hit, index,           \
                                      (flags & RTRI_CULL_BACK) != 0,          \
                                      (flags & RTRI_CULL_FRONT) != 0);        \
}

/* The three batch queries share their frame: RTRI__BATCH_VARS declares
   (cull flags, the working ray whose tmax shrinks, the hit records, the best
   index), RTRI__BATCH_START rejects a bad call and copies the ray, and
   RTRI__BATCH_SCAN walks the blocks: MASK gives the lanes of block b that
   may hit, and each lane k whose bit is set is tested, in index order, by
   the scalar routine TEST (which fills h); a hit shrinks ray.tmax, or ends
   an any-hit query.  AHEAD: prefetch RTRI__AHEAD blocks ahead (1 or 0). */
#define RTRI__BATCH_VARS(S)                                                   \
    const unsigned cull = flags & (RTRI_CULL_BACK | RTRI_CULL_FRONT);         \
    rtri_ray##S ray;                                                          \
    rtri_hit##S h, best;                                                      \
    size_t bl, k, besti = 0;                                                  \
    int found = 0
#define RTRI__BATCH_START(KIND)                                               \
    if (!set || !ray0 || !hit || set->kind != (KIND)) return 0;               \
    ray = *ray0;                                                              \
    best.t = best.u = best.v = 0; best.front = 0
#define RTRI__BATCH_SCAN(S, T, KIND, AHEAD, MASK, TEST)                       \
    for (bl = 0; bl < set->nblocks; bl++) {                                   \
        const T *b = set->blocks + bl * rtri__batch_bsize_##S(KIND);          \
        unsigned mask;                                                        \
        if ((AHEAD) && bl + RTRI__AHEAD < set->nblocks)                       \
            rtri__prefetch_##S(b + RTRI__AHEAD * rtri__batch_bsize_##S(KIND)); \
        mask = (MASK);                                                        \
        if (!mask) continue;                                                  \
        for (k = 0; k < RTRI__W_##S; k++) {                                   \
            size_t i = bl * RTRI__W_##S + k;                                  \
            if (!((mask >> k) & 1u) || i >= set->count) continue;             \
            if (TEST) {                                                       \
                found = 1; best = h; besti = i;                               \
                if (flags & RTRI_ANY_HIT) goto done;                          \
                ray.tmax = h.t;                                               \
            }                                                                 \
        }                                                                     \
    }                                                                         \
done:                                                                         \
    return rtri__batch_end_##S(found, flags, &best, besti, hit, index)

#define RTRI__DEFINE_BATCH(T, S)                                              \
typedef struct rtri_batch##S {                                                \
    T *blocks;      /* 64-byte aligned blocks of RTRI__W_##S triangles */     \
    size_t count;   /* triangles */                                           \
    size_t nblocks;                                                           \
    unsigned kind;  /* RTRI_BATCH_VERTS or RTRI_BATCH_PLANE */                \
    size_t bad;     /* after RTRI_BATCH_EINDEX: first bad triangle */         \
    void *alloc;    /* from RTRI_MALLOC, NULL if the caller gave memory */    \
} rtri_batch##S;                                                              \
                                                                              \
/* Ts per block: VERTS v0 v1 v2 (9 arrays), PLANE n a n1 n2 (12 arrays) */    \
RTRI_DEF size_t rtri__batch_bsize_##S(unsigned kind)                          \
{                                                                             \
    return (kind == RTRI_BATCH_PLANE ? 12u : 9u) * (size_t)RTRI__W_##S;       \
}                                                                             \
                                                                              \
RTRI_DEF size_t rtri_batch_bytes_##S(unsigned kind, size_t ntris)            \
{                                                                             \
    size_t w = (size_t)RTRI__W_##S, nb = ntris / w + (ntris % w != 0);        \
    size_t per = rtri__batch_bsize_##S(kind) * sizeof(T);                     \
    if (kind != RTRI_BATCH_VERTS && kind != RTRI_BATCH_PLANE) return 0;       \
    if (nb > ((size_t)-1 - RTRI__ALIGN) / per) return 0;                      \
    return nb * per + (RTRI__ALIGN - 1); /* slack to align the start */       \
}                                                                             \
                                                                              \
RTRI_DEF rtri_vec3##S rtri__batch_vert_##S(const T *verts, size_t vs,         \
                                           size_t i)                          \
{                                                                             \
    const T *p = (const T *)(const void *)((const unsigned char *)verts + i * vs); \
    return rtri_vec3_##S(p[0], p[1], p[2]);                                   \
}                                                                             \
                                                                              \
RTRI_DEF int rtri_batch_build_##S(rtri_batch##S *set, unsigned kind,          \
                                  const T *verts, size_t nverts,              \
                                  size_t vstride, const unsigned *idx,        \
                                  size_t istride, size_t ntris, void *mem,    \
                                  size_t mem_bytes)                           \
{                                                                             \
    size_t w = (size_t)RTRI__W_##S, vs = vstride ? vstride : 3 * sizeof(T);   \
    size_t is = istride ? istride : 3 * sizeof(unsigned), need, bs, i, j, off; \
    unsigned char *base;                                                      \
    T *blk;                                                                   \
    if (!set) return RTRI_BATCH_EARG;                                         \
    set->blocks = 0; set->count = 0; set->nblocks = 0; set->kind = kind;      \
    set->bad = 0; set->alloc = 0;                                             \
    if ((kind != RTRI_BATCH_VERTS && kind != RTRI_BATCH_PLANE) ||             \
        (ntris && !verts) || vs < 3 * sizeof(T) || vs % sizeof(T) ||          \
        is < 3 * sizeof(unsigned) || is % sizeof(unsigned))                   \
        return RTRI_BATCH_EARG;                                               \
    need = rtri_batch_bytes_##S(kind, ntris);                                 \
    if (!need) return RTRI_BATCH_EARG;                                        \
    /* validate every index before anything is read or allocated */          \
    if (!idx) {                                                               \
        if (nverts / 3 < ntris) { set->bad = nverts / 3; return RTRI_BATCH_EINDEX; } \
    } else {                                                                  \
        for (i = 0; i < ntris; i++) {                                         \
            const unsigned *t = (const unsigned *)(const void *)              \
                ((const unsigned char *)idx + i * is);                        \
            if (t[0] >= nverts || t[1] >= nverts || t[2] >= nverts) {         \
                set->bad = i;                                                 \
                return RTRI_BATCH_EINDEX;                                     \
            }                                                                 \
        }                                                                     \
    }                                                                         \
    if (mem) {                                                                \
        if (mem_bytes < need) return RTRI_BATCH_ESPACE;                       \
        base = (unsigned char *)mem;                                          \
    } else {                                                                  \
        base = (unsigned char *)RTRI_MALLOC(need);                            \
        if (!base) return RTRI_BATCH_ENOMEM;                                  \
        set->alloc = base;                                                    \
    }                                                                         \
    off = (size_t)((RTRI__ALIGN - (uintptr_t)base % RTRI__ALIGN) % RTRI__ALIGN); \
    blk = (T *)(void *)(base + off);                                          \
    bs = rtri__batch_bsize_##S(kind);                                         \
    set->count = ntris;                                                       \
    set->nblocks = ntris / w + (ntris % w != 0);                              \
    set->blocks = blk;                                                        \
    /* padding lanes are all zero: a zero triangle or plane never hits */     \
    for (i = 0; i < set->nblocks * bs; i++) blk[i] = 0;                       \
    for (i = 0; i < ntris; i++) {                                             \
        T *b = blk + (i / w) * bs + i % w;                                    \
        rtri_vec3##S v[3];                                                    \
        for (j = 0; j < 3; j++) {                                             \
            size_t vi = idx ? (size_t)((const unsigned *)(const void *)       \
                                   ((const unsigned char *)idx + i * is))[j]  \
                            : 3 * i + j;                                      \
            v[j] = rtri__batch_vert_##S(verts, vs, vi);                       \
        }                                                                     \
        if (kind == RTRI_BATCH_VERTS) {                                       \
            for (j = 0; j < 3; j++) {                                         \
                b[(3 * j + 0) * w] = v[j].x;                                  \
                b[(3 * j + 1) * w] = v[j].y;                                  \
                b[(3 * j + 2) * w] = v[j].z;                                  \
            }                                                                 \
        } else {                                                              \
            rtri_plane##S p;                                                  \
            rtri_plane_prepare_##S(&p, v[0], v[1], v[2]); /* 0s if flat */    \
            b[0 * w] = p.n.x;  b[1 * w] = p.n.y;  b[2 * w] = p.n.z;            \
            b[3 * w] = p.a.x;  b[4 * w] = p.a.y;  b[5 * w] = p.a.z;            \
            b[6 * w] = p.n1.x; b[7 * w] = p.n1.y; b[8 * w] = p.n1.z;           \
            b[9 * w] = p.n2.x; b[10 * w] = p.n2.y; b[11 * w] = p.n2.z;         \
        }                                                                     \
    }                                                                         \
    return RTRI_BATCH_OK;                                                     \
}                                                                             \
                                                                              \
RTRI_DEF void rtri_batch_free_##S(rtri_batch##S *set)                         \
{                                                                             \
    if (!set) return;                                                         \
    if (set->alloc) RTRI_FREE(set->alloc);                                    \
    set->blocks = 0; set->count = 0; set->nblocks = 0; set->alloc = 0;        \
}                                                                             \
                                                                              \
/* every 64-byte line of the VERTS block at b */                              \
RTRI__KERNEL void rtri__prefetch_##S(const T *b)                              \
{                                                                             \
    const char *c = (const char *)(const void *)b;                            \
    size_t i, n = rtri__batch_bsize_##S(RTRI_BATCH_VERTS) * sizeof(T);        \
    for (i = 0; i < n; i += 64) RTRI__PREFETCH(c + i);                        \
}                                                                             \
                                                                              \
/* three consecutive arrays c, c+1, c+2 of a block, lane k */                 \
RTRI_DEF rtri_vec3##S rtri__lane_##S(const T *b, size_t c, size_t k)          \
{                                                                             \
    return rtri_vec3_##S(b[c * RTRI__W_##S + k], b[(c + 1) * RTRI__W_##S + k], \
                         b[(c + 2) * RTRI__W_##S + k]);                       \
}                                                                             \
                                                                              \
/* Per-block lane masks, bit k = lane k may hit.  Portable forms: loops the   \
   compiler vectorizes; AVX2 forms (rtri__vmask_*) below. */                  \
RTRI__KERNEL unsigned rtri__pmask_moller_##S(const T *b, const rtri_ray##S *rp,   \
                                         int cb, int cf)                      \
{                                                                             \
    rtri_ray##S ray = *rp;                                                    \
    unsigned mask = 0;                                                        \
    size_t k;                                                                 \
        RTRI__MW_##S m[RTRI__W_##S], any = 0;                                 \
        /* rtri_moller_##S's combined test, statement for statement: a lane  \
           and the scalar routine agree to the bit under the same flags */    \
        for (k = 0; k < RTRI__W_##S; k++) {                                   \
            rtri_vec3##S v0 = rtri__lane_##S(b, 0, k);                        \
            rtri_vec3##S e1 = rtri__sub_##S(rtri__lane_##S(b, 3, k), v0);     \
            rtri_vec3##S e2 = rtri__sub_##S(rtri__lane_##S(b, 6, k), v0);     \
            rtri_vec3##S p = rtri__cross_##S(ray.dir, e2);                    \
            rtri_vec3##S s = rtri__sub_##S(ray.org, v0);                      \
            rtri_vec3##S q = rtri__cross_##S(s, e1);                          \
            T det = rtri__dot_##S(e1, p);                                     \
            int front = det > 0;                                              \
            T sgn = rtri__sign_##S(det), adet = rtri__abs_##S(det);           \
            T u = sgn * rtri__dot_##S(s, p);                                  \
            T v = sgn * rtri__dot_##S(ray.dir, q);                            \
            T tn = sgn * rtri__dot_##S(e2, q);                                \
            m[k] = ((adet > 0) & (adet <= RTRI__MAX_##S) & (u >= 0) &         \
                    (v >= 0) & (u + v <= adet) & (tn > ray.tmin * adet) &     \
                    (tn < ray.tmax * adet) & !((cb & !front) | (cf & front))) \
                   ? 1 : 0;                                                   \
            RTRI__ANY_IN_##S(any, m[k]);                                      \
        }                                                                     \
        for (k = 0; k < RTRI__W_##S; k++) RTRI__ANY_OUT_##S(any, m[k]);       \
    if (any > 0)                                                              \
        for (k = 0; k < RTRI__W_##S; k++) mask |= (unsigned)(m[k] != 0) << k; \
    return mask;                                                              \
}                                                                             \
                                                                              \
                                                                              \
RTRI__KERNEL unsigned rtri__pmask_plane_##S(const T *b, const rtri_ray##S *rp,    \
                                        int cb, int cf)                       \
{                                                                             \
    rtri_ray##S ray = *rp;                                                    \
    unsigned mask = 0;                                                        \
    size_t k;                                                                 \
        RTRI__MW_##S m[RTRI__W_##S], any = 0;                                 \
        /* rtri_plane_##S's arithmetic, statement for statement */            \
        for (k = 0; k < RTRI__W_##S; k++) {                                   \
            rtri_vec3##S n = rtri__lane_##S(b, 0, k);                         \
            rtri_vec3##S q = rtri__sub_##S(rtri__lane_##S(b, 3, k), ray.org), p; \
            T num = rtri__dot_##S(n, q);                                      \
            T det = rtri__dot_##S(n, ray.dir);                                \
            T t = num / det, u, v;                                            \
            int front = det < 0;                                              \
            p = rtri_vec3_##S(t * ray.dir.x - q.x, t * ray.dir.y - q.y,       \
                              t * ray.dir.z - q.z);                           \
            u = rtri__dot_##S(rtri__lane_##S(b, 6, k), p);                    \
            v = rtri__dot_##S(rtri__lane_##S(b, 9, k), p);                    \
            m[k] = ((t > ray.tmin) & (t < ray.tmax) & (u >= 0) & (v >= 0) &   \
                    (u + v <= 1) & !((cb & !front) | (cf & front))) ? 1 : 0;  \
            RTRI__ANY_IN_##S(any, m[k]);                                      \
        }                                                                     \
        for (k = 0; k < RTRI__W_##S; k++) RTRI__ANY_OUT_##S(any, m[k]);       \
    if (any > 0)                                                              \
        for (k = 0; k < RTRI__W_##S; k++) mask |= (unsigned)(m[k] != 0) << k; \
    return mask;                                                              \
}                                                                             \
                                                                              \
                                                                              \
/* Watertight lane filter, proved conservative: it rejects a triangle only    \
   when two edge functions certainly have opposite signs in                   \
   rtri__wt_test_##S.  a, b, c (vertex - origin) are single subtractions, so  \
   lane and scalar agree on them; let m = max |a|,|b|,|c|, u the unit         \
   roundoff, |sx|, |sy| <= 1 + 2u.  x = a - sx c is within 3.01 u m of exact, \
   fused or not, so lane and scalar x differ by <= 6.02 u m, |x| <= 2.01 m.   \
   The scalar edge (exact sign) and the lane's exact edge differ by           \
   <= 2*2*2.01m*6.02um = 48.5 u m^2; the lane's rounded edge adds             \
   <= 16.3 u m^2: 64.8 u m^2 < 80 u m^2 = the bound (16 subnormal steps       \
   cover products that underflow; m^2 overflowing makes the bound inf; a      \
   NaN makes its edges uncertain).  Survivors go to the exact scalar test. */ \
RTRI_DEF unsigned rtri__pmask_wt_##S(const T *b, const rtri__wtray##S *rp,    \
                                     size_t ox, size_t oy, size_t oz)         \
{                                                                             \
    const T gam = (T)(80.0 * RTRI__U_##S), tiny = (T)(16 * RTRI__TINY_##S);   \
    const size_t w = (size_t)RTRI__W_##S;                                     \
    rtri__wtray##S r = *rp;                                                   \
    unsigned mask = 0;                                                        \
    size_t k;                                                                 \
        const T *X0 = b + ox, *Y0 = b + oy, *Z0 = b + oz;                     \
        const T *X1 = X0 + 3 * w, *Y1 = Y0 + 3 * w, *Z1 = Z0 + 3 * w;         \
        const T *X2 = X0 + 6 * w, *Y2 = Y0 + 6 * w, *Z2 = Z0 + 6 * w;         \
        RTRI__MW_##S m[RTRI__W_##S], any = 0;                                 \
        for (k = 0; k < RTRI__W_##S; k++) {                                   \
            T a0 = X0[k] - r.ox, b0 = Y0[k] - r.oy, c0 = Z0[k] - r.oz;        \
            T a1 = X1[k] - r.ox, b1 = Y1[k] - r.oy, c1 = Z1[k] - r.oz;        \
            T a2 = X2[k] - r.ox, b2 = Y2[k] - r.oy, c2 = Z2[k] - r.oz;        \
            T x0 = a0 - r.sx * c0, y0 = b0 - r.sy * c0;                       \
            T x1 = a1 - r.sx * c1, y1 = b1 - r.sy * c1;                       \
            T x2 = a2 - r.sx * c2, y2 = b2 - r.sy * c2;                       \
            T e0 = x2 * y1 - y2 * x1, e1 = x0 * y2 - y0 * x2;                 \
            T e2 = x1 * y0 - y1 * x0, mm = rtri__abs_##S(a0), g, bound;       \
            g = rtri__abs_##S(b0); mm = g > mm ? g : mm;                      \
            g = rtri__abs_##S(c0); mm = g > mm ? g : mm;                      \
            g = rtri__abs_##S(a1); mm = g > mm ? g : mm;                      \
            g = rtri__abs_##S(b1); mm = g > mm ? g : mm;                      \
            g = rtri__abs_##S(c1); mm = g > mm ? g : mm;                      \
            g = rtri__abs_##S(a2); mm = g > mm ? g : mm;                      \
            g = rtri__abs_##S(b2); mm = g > mm ? g : mm;                      \
            g = rtri__abs_##S(c2); mm = g > mm ? g : mm;                      \
            bound = gam * mm * mm + tiny;                                     \
            m[k] = !(((e0 > bound) | (e1 > bound) | (e2 > bound)) &           \
                     ((e0 < -bound) | (e1 < -bound) | (e2 < -bound))) ? 1 : 0; \
            RTRI__ANY_IN_##S(any, m[k]);                                      \
        }                                                                     \
        for (k = 0; k < RTRI__W_##S; k++) RTRI__ANY_OUT_##S(any, m[k]);       \
    if (any > 0)                                                              \
        for (k = 0; k < RTRI__W_##S; k++) mask |= (unsigned)(m[k] != 0) << k; \
    return mask;                                                              \
}                                                                             \
                                                                              \
                                                                              \
/* Shared by the three queries: the lanes of a block whose mask bit is set \
   are confirmed, in index order, by the scalar routine (which writes h),    \
   exactly as the loop  if (hit) ray.tmax = h.t  would. */                   \
                                                                              \
RTRI_DEF int rtri__batch_end_##S(int found, unsigned flags,                   \
                                 const rtri_hit##S *best, size_t besti,       \
                                 rtri_hit##S *hit, size_t *index)             \
{                                                                             \
    if (!found) return 0;                                                     \
    hit->t = best->t; hit->front = best->front;                               \
    if (!(flags & RTRI_NO_UV)) { hit->u = best->u; hit->v = best->v; }        \
    if (index) *index = besti;                                                \
    return 1;                                                                 \
}                                                                             \
                                                                              \
/* the scalar plane test on lane k of a PLANE block */                       \
RTRI_DEF int rtri__plane_lane_##S(const rtri_ray##S *ray, const T *b, size_t k, \
                                  unsigned cull, rtri_hit##S *h)              \
{                                                                             \
    rtri_plane##S tri;                                                        \
    tri.n = rtri__lane_##S(b, 0, k); tri.a = rtri__lane_##S(b, 3, k);         \
    tri.n1 = rtri__lane_##S(b, 6, k); tri.n2 = rtri__lane_##S(b, 9, k);       \
    return rtri_plane_##S(ray, &tri, cull, h);                                \
}                                                                             \
                                                                              \
RTRI__BATCH_QUERY(moller, S, T, RTRI_BATCH_VERTS, 1,                         \
                  RTRI__BMASK(moller, S)(b, &ray, cb, cf),                    \
                  rtri_moller_##S(&ray, rtri__lane_##S(b, 0, k),              \
                                  rtri__lane_##S(b, 3, k),                    \
                                  rtri__lane_##S(b, 6, k), cull, &h))         \
                                                                              \
RTRI__BATCH_QUERY(plane, S, T, RTRI_BATCH_PLANE, 0,                           \
                  RTRI__BMASK(plane, S)(b, &ray, cb, cf),                     \
                  rtri__plane_lane_##S(&ray, b, k, cull, &h))                 \
                                                                              \
RTRI_DEF int rtri_batch_watertight_##S(const rtri_batch##S *set,              \
                                       const rtri_ray##S *ray0,               \
                                       unsigned flags, rtri_hit##S *hit,      \
                                       size_t *index)                         \
{                                                                             \
    RTRI__BATCH_VARS(S);                                                      \
    rtri__wtray##S r;                                                         \
    size_t w = (size_t)RTRI__W_##S, ox, oy, oz;                               \
    RTRI__BATCH_START(RTRI_BATCH_VERTS);                                      \
    if (!rtri__wt_setup_##S(&r, &ray)) return 0;                              \
    if (!rtri__finite3_##S(ray.org)) return 0; /* a miss in the scalar too */ \
    ox = (size_t)r.kx * w; oy = (size_t)r.ky * w; oz = (size_t)r.kz * w;      \
    RTRI__BATCH_SCAN(S, T, RTRI_BATCH_VERTS, 1,                               \
                     RTRI__BMASK(wt, S)(b, &r, ox, oy, oz),                   \
                     rtri__wt_test_##S(&r, &ray, rtri__lane_##S(b, 0, k),     \
                                       rtri__lane_##S(b, 3, k),               \
                                       rtri__lane_##S(b, 6, k), cull, &h));   \
}


/* The explicit paths, chosen at compile time: AVX2 (x86-64, by __AVX2__, e.g.
   -march=native or -mavx2) and NEON (aarch64, by __ARM_NEON, which every
   aarch64 target has); RTRI_NO_SIMD turns them off.  Same per-block masks
   as the portable loops, with a movemask instead of a lane array.  Moller
   and plane use the scalar routines' operations in the same order; the
   watertight filter is the conservative one, which holds however the
   compiler contracts.  One body (RTRI__DEFINE_BATCH_SIMD) over a macro
   layer RTRI__V*_f / _d per instruction set. */
#if (defined(__AVX2__) || (defined(__ARM_NEON) && defined(__aarch64__))) && \
    !defined(RTRI_NO_SIMD)
#if defined(__AVX2__)
#include <immintrin.h>
#define RTRI_BATCH_PATH "avx2"
#define RTRI__BMASK(name, S) rtri__vmask_##name##_##S
#define RTRI__VT_f __m256
#define RTRI__VT_d __m256d
#define RTRI__VL_f 8
#define RTRI__VL_d 4
#define RTRI__VSET_f _mm256_set1_ps
#define RTRI__VSET_d _mm256_set1_pd
#define RTRI__VLD_f _mm256_load_ps
#define RTRI__VLD_d _mm256_load_pd
#define RTRI__VADD_f _mm256_add_ps
#define RTRI__VADD_d _mm256_add_pd
#define RTRI__VSUB_f _mm256_sub_ps
#define RTRI__VSUB_d _mm256_sub_pd
#define RTRI__VMUL_f _mm256_mul_ps
#define RTRI__VMUL_d _mm256_mul_pd
#define RTRI__VDIV_f _mm256_div_ps
#define RTRI__VDIV_d _mm256_div_pd
#define RTRI__VAND_f _mm256_and_ps
#define RTRI__VAND_d _mm256_and_pd
#define RTRI__VOR_f _mm256_or_ps
#define RTRI__VOR_d _mm256_or_pd
#define RTRI__VANDN_f _mm256_andnot_ps /* ~a & b */
#define RTRI__VANDN_d _mm256_andnot_pd
#define RTRI__VMAX_f _mm256_max_ps
#define RTRI__VMAX_d _mm256_max_pd
#define RTRI__VCMP_f _mm256_cmp_ps
#define RTRI__VCMP_d _mm256_cmp_pd
#define RTRI__VMSK_f _mm256_movemask_ps
#define RTRI__VMSK_d _mm256_movemask_pd
/* C's <, >, <=, >= : false when either side is NaN (ordered, quiet) */
#define RTRI__GT _CMP_GT_OQ
#define RTRI__LT _CMP_LT_OQ
#define RTRI__GE _CMP_GE_OQ
#define RTRI__LE _CMP_LE_OQ
#else
/* NEON on aarch64 (32-bit Arm NEON has no vdivq or float64x2_t: portable
   path there).  4 float or 2 double lanes per register.  No vfmaq or vmlaq:
   the lanes multiply and add as separately rounded operations, like the
   scalar routines (gcc's vmulq and vaddq are plain C vector arithmetic, so
   -ffp-contract=fast may fuse them exactly as it may fuse the scalar code). */
#include <arm_neon.h>
#define RTRI_BATCH_PATH "neon"
#define RTRI__BMASK(name, S) rtri__vmask_##name##_##S
#define RTRI__VT_f float32x4_t
#define RTRI__VT_d float64x2_t
#define RTRI__VL_f 4
#define RTRI__VL_d 2
#define RTRI__VSET_f vdupq_n_f32
#define RTRI__VSET_d vdupq_n_f64
#define RTRI__VLD_f vld1q_f32
#define RTRI__VLD_d vld1q_f64
#define RTRI__VADD_f vaddq_f32
#define RTRI__VADD_d vaddq_f64
#define RTRI__VSUB_f vsubq_f32
#define RTRI__VSUB_d vsubq_f64
#define RTRI__VMUL_f vmulq_f32
#define RTRI__VMUL_d vmulq_f64
#define RTRI__VDIV_f vdivq_f32
#define RTRI__VDIV_d vdivq_f64
/* NaN-propagating (fmax), where _mm256_max_ps returns its second operand:
   the watertight filter's bound is conservative either way (a NaN bound
   fails every comparison and keeps the lane) */
#define RTRI__VMAX_f vmaxq_f32
#define RTRI__VMAX_d vmaxq_f64
/* bitwise logic: NEON has it on integer vectors, so through reinterprets */
#define RTRI__VU_f(a) vreinterpretq_u32_f32(a)
#define RTRI__VU_d(a) vreinterpretq_u64_f64(a)
#define RTRI__VAND_f(a, b) vreinterpretq_f32_u32(vandq_u32(RTRI__VU_f(a), RTRI__VU_f(b)))
#define RTRI__VAND_d(a, b) vreinterpretq_f64_u64(vandq_u64(RTRI__VU_d(a), RTRI__VU_d(b)))
#define RTRI__VOR_f(a, b) vreinterpretq_f32_u32(vorrq_u32(RTRI__VU_f(a), RTRI__VU_f(b)))
#define RTRI__VOR_d(a, b) vreinterpretq_f64_u64(vorrq_u64(RTRI__VU_d(a), RTRI__VU_d(b)))
/* ~a & b, as _mm256_andnot: vbicq(x, y) is x & ~y */
#define RTRI__VANDN_f(a, b) vreinterpretq_f32_u32(vbicq_u32(RTRI__VU_f(b), RTRI__VU_f(a)))
#define RTRI__VANDN_d(a, b) vreinterpretq_f64_u64(vbicq_u64(RTRI__VU_d(b), RTRI__VU_d(a)))
/* RTRI__VCMP_f(a, b, RTRI__GT) pastes the predicate: RTRI__GT_f(a, b), a
   lane mask of all ones or zeros.  FCMGT, FCMGE and the swapped forms for
   < and <= are false when either side is NaN, as C's comparisons are. */
#define RTRI__VCMP_f(a, b, p) vreinterpretq_f32_u32(p##_f(a, b))
#define RTRI__VCMP_d(a, b, p) vreinterpretq_f64_u64(p##_d(a, b))
#define RTRI__GT_f vcgtq_f32
#define RTRI__GT_d vcgtq_f64
#define RTRI__LT_f vcltq_f32
#define RTRI__LT_d vcltq_f64
#define RTRI__GE_f vcgeq_f32
#define RTRI__GE_d vcgeq_f64
#define RTRI__LE_f vcleq_f32
#define RTRI__LE_d vcleq_f64
#define RTRI__VMSK_f rtri__nmsk_f
#define RTRI__VMSK_d rtri__nmsk_d
/* movemask: bit k = lane k, for masks whose lanes are all ones or zeros
   (comparisons and their and/or): keep bit k of lane k, add across */
RTRI_DEF int rtri__nmsk_f(float32x4_t m)
{
    static const uint32_t bit[4] = {1, 2, 4, 8};
    return (int)vaddvq_u32(vandq_u32(vreinterpretq_u32_f32(m), vld1q_u32(bit)));
}
RTRI_DEF int rtri__nmsk_d(float64x2_t m)
{
    static const uint64_t bit[2] = {1, 2};
    return (int)vaddvq_u64(vandq_u64(vreinterpretq_u64_f64(m), vld1q_u64(bit)));
}
#endif
/* The explicit kernels, one body for every instruction set.  A step tests
   RTRI__NV registers of lanes at once (rtri__bv##S), every operation below
   working on both, so their independent work is interleaved instruction by
   instruction: measured 10-12% faster (AVX2 on Zen 2, float and double)
   than one register's whole test after the other's, an order gcc does not
   change on x86-64.  A block is one step (AVX2) or several (NEON). */
#define RTRI__NV 2
#define RTRI__CH_f (RTRI__NV * RTRI__VL_f) /* lanes per step */
#define RTRI__CH_d (RTRI__NV * RTRI__VL_d)
#define RTRI__VGT_f(a, b) RTRI__VCMP_f(a, b, RTRI__GT)
#define RTRI__VLT_f(a, b) RTRI__VCMP_f(a, b, RTRI__LT)
#define RTRI__VGE_f(a, b) RTRI__VCMP_f(a, b, RTRI__GE)
#define RTRI__VLE_f(a, b) RTRI__VCMP_f(a, b, RTRI__LE)
#define RTRI__VGT_d(a, b) RTRI__VCMP_d(a, b, RTRI__GT)
#define RTRI__VLT_d(a, b) RTRI__VCMP_d(a, b, RTRI__LT)
#define RTRI__VGE_d(a, b) RTRI__VCMP_d(a, b, RTRI__GE)
#define RTRI__VLE_d(a, b) RTRI__VCMP_d(a, b, RTRI__LE)
#define RTRI__B(op, S) rtri__bv_##op##_##S
#define RTRI__BV_OP2(S, name, OP)                                             \
RTRI__KERNEL rtri__bv##S RTRI__B(name, S)(rtri__bv##S a, rtri__bv##S b)       \
{                                                                             \
    rtri__bv##S o;                                                            \
    int i;                                                                    \
    for (i = 0; i < RTRI__NV; i++) o.r[i] = OP(a.r[i], b.r[i]);           \
    return o;                                                                 \
}
#define RTRI__DEFINE_BATCH_SIMD(T, S)                                         \
typedef struct { RTRI__VT_##S r[RTRI__NV]; } rtri__bv##S; /* one step */                 \
RTRI__BV_OP2(S, add, RTRI__VADD_##S)                                          \
RTRI__BV_OP2(S, sub, RTRI__VSUB_##S)                                          \
RTRI__BV_OP2(S, mul, RTRI__VMUL_##S)                                          \
RTRI__BV_OP2(S, div, RTRI__VDIV_##S)                                          \
RTRI__BV_OP2(S, and, RTRI__VAND_##S)                                          \
RTRI__BV_OP2(S, or, RTRI__VOR_##S)                                            \
RTRI__BV_OP2(S, andn, RTRI__VANDN_##S) /* ~a & b */                           \
RTRI__BV_OP2(S, max, RTRI__VMAX_##S)                                          \
RTRI__BV_OP2(S, gt, RTRI__VGT_##S)                                            \
RTRI__BV_OP2(S, lt, RTRI__VLT_##S)                                            \
RTRI__BV_OP2(S, ge, RTRI__VGE_##S)                                            \
RTRI__BV_OP2(S, le, RTRI__VLE_##S)                                            \
RTRI__KERNEL rtri__bv##S RTRI__B(set, S)(T x)                                 \
{                                                                             \
    rtri__bv##S o;                                                            \
    int i;                                                                    \
    for (i = 0; i < RTRI__NV; i++) o.r[i] = RTRI__VSET_##S(x);            \
    return o;                                                                 \
}                                                                             \
RTRI__KERNEL rtri__bv##S RTRI__B(ld, S)(const T *p) /* 64-byte aligned */     \
{                                                                             \
    rtri__bv##S o;                                                            \
    int i;                                                                    \
    for (i = 0; i < RTRI__NV; i++) o.r[i] = RTRI__VLD_##S(p + i * RTRI__VL_##S); \
    return o;                                                                 \
}                                                                             \
RTRI__KERNEL unsigned RTRI__B(msk, S)(rtri__bv##S a) /* bit k = lane k */     \
{                                                                             \
    unsigned m = 0;                                                           \
    int i;                                                                    \
    for (i = 0; i < RTRI__NV; i++)                                        \
        m |= (unsigned)RTRI__VMSK_##S(a.r[i]) << (i * RTRI__VL_##S);          \
    return m;                                                                 \
}                                                                             \
RTRI__KERNEL rtri__bv##S RTRI__B(dot, S)(rtri__bv##S ax, rtri__bv##S ay, rtri__bv##S az, \
                                         rtri__bv##S bx, rtri__bv##S by, rtri__bv##S bz) \
{ /* (ax*bx + ay*by) + az*bz, as rtri__dot_##S */                             \
    return RTRI__B(add, S)(RTRI__B(add, S)(RTRI__B(mul, S)(ax, bx), RTRI__B(mul, S)(ay, by)), \
                           RTRI__B(mul, S)(az, bz));                          \
}                                                                             \
RTRI__KERNEL rtri__bv##S RTRI__B(cull, S)(rtri__bv##S ok, rtri__bv##S front, int cb, int cf) \
{ /* drops back faces if cb, front faces if cf */                             \
    if (cb) ok = RTRI__B(and, S)(ok, front);                                  \
    if (cf) ok = RTRI__B(andn, S)(front, ok);                                 \
    return ok;                                                                \
}                                                                             \
RTRI__KERNEL unsigned rtri__vmask_moller_##S(const T *b, const rtri_ray##S *ray, int cb, int cf) \
{                                                                             \
    const size_t w = (size_t)RTRI__W_##S;                                     \
    const rtri__bv##S ox = RTRI__B(set, S)(ray->org.x), oy = RTRI__B(set, S)(ray->org.y); \
    const rtri__bv##S oz = RTRI__B(set, S)(ray->org.z), dx = RTRI__B(set, S)(ray->dir.x); \
    const rtri__bv##S dy = RTRI__B(set, S)(ray->dir.y), dz = RTRI__B(set, S)(ray->dir.z); \
    const rtri__bv##S zero = RTRI__B(set, S)((T)0), one = RTRI__B(set, S)((T)1); \
    const rtri__bv##S sign = RTRI__B(set, S)((T)-0.0), big = RTRI__B(set, S)(RTRI__MAX_##S); \
    unsigned mask = 0;                                                        \
    size_t h;                                                                 \
    for (h = 0; h < w; h += RTRI__CH_##S) {                                   \
        const T *c = b + h;                                                   \
        rtri__bv##S v0x = RTRI__B(ld, S)(c), v0y = RTRI__B(ld, S)(c + w);     \
        rtri__bv##S v0z = RTRI__B(ld, S)(c + 2 * w);                          \
        rtri__bv##S e1x = RTRI__B(sub, S)(RTRI__B(ld, S)(c + 3 * w), v0x);    \
        rtri__bv##S e1y = RTRI__B(sub, S)(RTRI__B(ld, S)(c + 4 * w), v0y);    \
        rtri__bv##S e1z = RTRI__B(sub, S)(RTRI__B(ld, S)(c + 5 * w), v0z);    \
        rtri__bv##S e2x = RTRI__B(sub, S)(RTRI__B(ld, S)(c + 6 * w), v0x);    \
        rtri__bv##S e2y = RTRI__B(sub, S)(RTRI__B(ld, S)(c + 7 * w), v0y);    \
        rtri__bv##S e2z = RTRI__B(sub, S)(RTRI__B(ld, S)(c + 8 * w), v0z);    \
        /* p = dir x e2, s = org - v0, q = s x e1 */                          \
        rtri__bv##S px = RTRI__B(sub, S)(RTRI__B(mul, S)(dy, e2z), RTRI__B(mul, S)(dz, e2y)); \
        rtri__bv##S py = RTRI__B(sub, S)(RTRI__B(mul, S)(dz, e2x), RTRI__B(mul, S)(dx, e2z)); \
        rtri__bv##S pz = RTRI__B(sub, S)(RTRI__B(mul, S)(dx, e2y), RTRI__B(mul, S)(dy, e2x)); \
        rtri__bv##S sx = RTRI__B(sub, S)(ox, v0x), sy = RTRI__B(sub, S)(oy, v0y); \
        rtri__bv##S sz = RTRI__B(sub, S)(oz, v0z);                            \
        rtri__bv##S qx = RTRI__B(sub, S)(RTRI__B(mul, S)(sy, e1z), RTRI__B(mul, S)(sz, e1y)); \
        rtri__bv##S qy = RTRI__B(sub, S)(RTRI__B(mul, S)(sz, e1x), RTRI__B(mul, S)(sx, e1z)); \
        rtri__bv##S qz = RTRI__B(sub, S)(RTRI__B(mul, S)(sx, e1y), RTRI__B(mul, S)(sy, e1x)); \
        rtri__bv##S det = RTRI__B(dot, S)(e1x, e1y, e1z, px, py, pz);         \
        rtri__bv##S sgn = RTRI__B(or, S)(RTRI__B(and, S)(det, sign), one); /* copysign */ \
        rtri__bv##S adet = RTRI__B(andn, S)(sign, det);                   /* fabs */ \
        rtri__bv##S u = RTRI__B(mul, S)(sgn, RTRI__B(dot, S)(sx, sy, sz, px, py, pz)); \
        rtri__bv##S v = RTRI__B(mul, S)(sgn, RTRI__B(dot, S)(dx, dy, dz, qx, qy, qz)); \
        rtri__bv##S tn = RTRI__B(mul, S)(sgn, RTRI__B(dot, S)(e2x, e2y, e2z, qx, qy, qz)); \
        rtri__bv##S ok = RTRI__B(and, S)(RTRI__B(gt, S)(adet, zero), RTRI__B(le, S)(adet, big)); \
        ok = RTRI__B(and, S)(ok, RTRI__B(ge, S)(u, zero));                    \
        ok = RTRI__B(and, S)(ok, RTRI__B(ge, S)(v, zero));                    \
        ok = RTRI__B(and, S)(ok, RTRI__B(le, S)(RTRI__B(add, S)(u, v), adet)); \
        ok = RTRI__B(and, S)(ok, RTRI__B(gt, S)(tn, RTRI__B(mul, S)(RTRI__B(set, S)(ray->tmin), adet))); \
        ok = RTRI__B(and, S)(ok, RTRI__B(lt, S)(tn, RTRI__B(mul, S)(RTRI__B(set, S)(ray->tmax), adet))); \
        ok = RTRI__B(cull, S)(ok, RTRI__B(gt, S)(det, zero), cb, cf);         \
        mask |= RTRI__B(msk, S)(ok) << h;                                     \
    }                                                                         \
    return mask;                                                              \
}                                                                             \
RTRI__KERNEL unsigned rtri__vmask_plane_##S(const T *b, const rtri_ray##S *ray, int cb, int cf) \
{                                                                             \
    const size_t w = (size_t)RTRI__W_##S;                                     \
    const rtri__bv##S ox = RTRI__B(set, S)(ray->org.x), oy = RTRI__B(set, S)(ray->org.y); \
    const rtri__bv##S oz = RTRI__B(set, S)(ray->org.z), dx = RTRI__B(set, S)(ray->dir.x); \
    const rtri__bv##S dy = RTRI__B(set, S)(ray->dir.y), dz = RTRI__B(set, S)(ray->dir.z); \
    const rtri__bv##S zero = RTRI__B(set, S)((T)0), one = RTRI__B(set, S)((T)1); \
    unsigned mask = 0;                                                        \
    size_t h;                                                                 \
    for (h = 0; h < w; h += RTRI__CH_##S) {                                   \
        const T *c = b + h;                                                   \
        rtri__bv##S nx = RTRI__B(ld, S)(c), ny = RTRI__B(ld, S)(c + w);       \
        rtri__bv##S nz = RTRI__B(ld, S)(c + 2 * w);                           \
        rtri__bv##S qx = RTRI__B(sub, S)(RTRI__B(ld, S)(c + 3 * w), ox);      \
        rtri__bv##S qy = RTRI__B(sub, S)(RTRI__B(ld, S)(c + 4 * w), oy);      \
        rtri__bv##S qz = RTRI__B(sub, S)(RTRI__B(ld, S)(c + 5 * w), oz);      \
        rtri__bv##S num = RTRI__B(dot, S)(nx, ny, nz, qx, qy, qz);            \
        rtri__bv##S det = RTRI__B(dot, S)(nx, ny, nz, dx, dy, dz);            \
        rtri__bv##S t = RTRI__B(div, S)(num, det);                            \
        rtri__bv##S px = RTRI__B(sub, S)(RTRI__B(mul, S)(t, dx), qx);         \
        rtri__bv##S py = RTRI__B(sub, S)(RTRI__B(mul, S)(t, dy), qy);         \
        rtri__bv##S pz = RTRI__B(sub, S)(RTRI__B(mul, S)(t, dz), qz);         \
        rtri__bv##S u = RTRI__B(dot, S)(RTRI__B(ld, S)(c + 6 * w), RTRI__B(ld, S)(c + 7 * w), \
                                        RTRI__B(ld, S)(c + 8 * w), px, py, pz); \
        rtri__bv##S v = RTRI__B(dot, S)(RTRI__B(ld, S)(c + 9 * w), RTRI__B(ld, S)(c + 10 * w), \
                                        RTRI__B(ld, S)(c + 11 * w), px, py, pz); \
        rtri__bv##S ok = RTRI__B(and, S)(RTRI__B(gt, S)(t, RTRI__B(set, S)(ray->tmin)), \
                                         RTRI__B(lt, S)(t, RTRI__B(set, S)(ray->tmax))); \
        ok = RTRI__B(and, S)(ok, RTRI__B(ge, S)(u, zero));                    \
        ok = RTRI__B(and, S)(ok, RTRI__B(ge, S)(v, zero));                    \
        ok = RTRI__B(and, S)(ok, RTRI__B(le, S)(RTRI__B(add, S)(u, v), one)); \
        ok = RTRI__B(cull, S)(ok, RTRI__B(lt, S)(det, zero), cb, cf);         \
        mask |= RTRI__B(msk, S)(ok) << h;                                     \
    }                                                                         \
    return mask;                                                              \
}                                                                             \
/* one vertex of the watertight filter, at p in its block: a, b, c = vertex  \
   - origin (o[0..2]), the sheared x = a - sx c, y = b - sy c (o[3], o[4]),   \
   and mm = max |a|, |b|, |c| (o[5]: the sign bit), folded in that order    \
   into mm unless first (a constant: the branch compiles away). */           \
RTRI__KERNEL void RTRI__B(wtv, S)(const T *p, size_t ox, size_t oy, size_t oz, \
                                  const rtri__bv##S *o, int first,            \
                                  rtri__bv##S *x, rtri__bv##S *y,             \
                                  rtri__bv##S *mm)                            \
{                                                                             \
    rtri__bv##S a = RTRI__B(sub, S)(RTRI__B(ld, S)(p + ox), o[0]);            \
    rtri__bv##S b = RTRI__B(sub, S)(RTRI__B(ld, S)(p + oy), o[1]);            \
    rtri__bv##S c = RTRI__B(sub, S)(RTRI__B(ld, S)(p + oz), o[2]);            \
    *x = RTRI__B(sub, S)(a, RTRI__B(mul, S)(o[3], c));                        \
    *y = RTRI__B(sub, S)(b, RTRI__B(mul, S)(o[4], c));                        \
    a = RTRI__B(andn, S)(o[5], a);                                            \
    *mm = first ? a : RTRI__B(max, S)(*mm, a);                                \
    *mm = RTRI__B(max, S)(*mm, RTRI__B(andn, S)(o[5], b));                    \
    *mm = RTRI__B(max, S)(*mm, RTRI__B(andn, S)(o[5], c));                    \
}                                                                             \
/* the conservative filter of rtri__pmask_wt_##S (derivation there) */        \
RTRI__KERNEL unsigned rtri__vmask_wt_##S(const T *b, const rtri__wtray##S *r, size_t ox, \
                                         size_t oy, size_t oz)                \
{                                                                             \
    const size_t w = (size_t)RTRI__W_##S;                                     \
    const rtri__bv##S gam = RTRI__B(set, S)((T)(80.0 * RTRI__U_##S));         \
    const rtri__bv##S tiny = RTRI__B(set, S)((T)(16 * RTRI__TINY_##S));       \
    const rtri__bv##S sign = RTRI__B(set, S)((T)-0.0);                        \
    rtri__bv##S o[6]; /* the ray: origin, shear, and the sign bit */        \
    unsigned mask = 0;                                                        \
    size_t h;                                                                 \
    o[0] = RTRI__B(set, S)(r->ox); o[1] = RTRI__B(set, S)(r->oy);             \
    o[2] = RTRI__B(set, S)(r->oz); o[3] = RTRI__B(set, S)(r->sx);             \
    o[4] = RTRI__B(set, S)(r->sy); o[5] = sign;                               \
    for (h = 0; h < w; h += RTRI__CH_##S) {                                   \
        const T *c = b + h;                                                   \
        /* vertex by vertex (fewer registers spilled: 11-13% faster, AVX2) */ \
        rtri__bv##S x0, y0, x1, y1, x2, y2, e0, e1, e2, mm;                   \
        rtri__bv##S bound, nbound, pos, neg;                                  \
        RTRI__B(wtv, S)(c, ox, oy, oz, o, 1, &x0, &y0, &mm);                  \
        RTRI__B(wtv, S)(c + 3 * w, ox, oy, oz, o, 0, &x1, &y1, &mm);          \
        RTRI__B(wtv, S)(c + 6 * w, ox, oy, oz, o, 0, &x2, &y2, &mm);          \
        e0 = RTRI__B(sub, S)(RTRI__B(mul, S)(x2, y1), RTRI__B(mul, S)(y2, x1)); \
        e1 = RTRI__B(sub, S)(RTRI__B(mul, S)(x0, y2), RTRI__B(mul, S)(y0, x2)); \
        e2 = RTRI__B(sub, S)(RTRI__B(mul, S)(x1, y0), RTRI__B(mul, S)(y1, x0)); \
        bound = RTRI__B(add, S)(RTRI__B(mul, S)(RTRI__B(mul, S)(gam, mm), mm), tiny); \
        nbound = RTRI__B(or, S)(bound, sign); /* -bound */                    \
        pos = RTRI__B(or, S)(RTRI__B(or, S)(RTRI__B(gt, S)(e0, bound), RTRI__B(gt, S)(e1, bound)), \
                             RTRI__B(gt, S)(e2, bound));                      \
        neg = RTRI__B(or, S)(RTRI__B(or, S)(RTRI__B(lt, S)(e0, nbound), RTRI__B(lt, S)(e1, nbound)), \
                             RTRI__B(lt, S)(e2, nbound));                     \
        /* keep unless an edge is surely positive and another surely negative */ \
        mask |= (~RTRI__B(msk, S)(RTRI__B(and, S)(pos, neg)) &                \
                 ((1u << RTRI__CH_##S) - 1u)) << h;                           \
    }                                                                         \
    return mask;                                                              \
}

RTRI__DEFINE_BATCH_SIMD(float, f)
RTRI__DEFINE_BATCH_SIMD(double, d)
#else
#define RTRI_BATCH_PATH "portable"
#define RTRI__BMASK(name, S) rtri__pmask_##name##_##S
#endif

RTRI__DEFINE_BATCH(float, f)
RTRI__DEFINE_BATCH(double, d)
#endif /* RTRI_NO_BATCH */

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

#ifdef RTRI__FP_PRAGMAS
#pragma STDC FP_CONTRACT DEFAULT
#endif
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
