/* rtri.h - v0.1.0 - ray-triangle intersection in one header, C99 and C++11,
   float and double.  MIT licence (see the end of this file).

   WHAT IT DOES
     Does this ray hit this triangle, where, and how far along the ray?
     Three routines answer it, each in float and double:

       rtri_moller_f      Moller-Trumbore (1997): no precomputation.
       rtri_plane_f       the plane + in-plane frame test: precompute once per
                          triangle with rtri_plane_prepare_f, then each test
                          needs no cross product.
       rtri_watertight_f  Woop, Benthin & Wald (JCGT 2013): never lets a ray
                          slip through a shared edge or vertex of a mesh.

     and a batch form of each: one ray against a set of many triangles.
     Names: types end in f or d (rtri_rayf), functions in _f or _d
     (rtri_ray_f, which makes an rtri_rayf).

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

     The header includes itself once per precision (the function bodies
     are ordinary lines of C, so debuggers, coverage and compiler messages
     point into them): keep its name rtri.h, or include it by a path the
     compiler can open again from the header's own directory.

   CONFIGURATION (define before including)
     RTRI_DEF                   storage of every function, default static
                                inline (static works too: unused functions
                                do not warn)
     RTRI_MALLOC(n), RTRI_FREE(p)  the batch sets' allocator when the caller
                                gives no memory (define both or neither;
                                default malloc and free from <stdlib.h>)
     RTRI_NO_BATCH              leave out the batch section
     RTRI_NO_SIMD               the portable batch lanes even where AVX2 or
                                NEON is available
     RTRI_GLM                   C++: include <glm/glm.hpp> and enable the
                                GLM overloads (they are on anyway when GLM
                                was included before rtri.h)
     RTRI_NO_GLM                C++: no GLM overloads
     RTRI_NO_FAST_MATH_WARNING  no #warning under -ffast-math
     rtri.h needs FLT_EVAL_METHOD 0 (float arithmetic in float): on 32-bit
     x86 compile with -msse2 -mfpmath=sse; x87 excess precision is an
     #error, since the float error bounds below would not hold.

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
     - -ffast-math lets the compiler drop NaN checks and reorder the
       watertight arithmetic; rtri.h warns.
     - Contraction into FMA (the one place where the compiler's choices show
       in the results).  clang: rtri.h turns it off for its own code
       (#pragma STDC FP_CONTRACT OFF, restored at its end), so clang's
       default -ffp-contract=on changes nothing; only -ffp-contract=fast
       overrides the pragma.  gcc ignores the pragma and contracts by
       default in GNU modes with an FMA target (-march=native on x86-64,
       every aarch64), as does -ffp-contract=fast anywhere.  That is safe
       for the watertight test, whose edge signs are written so that fusion
       cannot change them, but it can change the last bits of
       Moller-Trumbore's and the plane test's results, differently at two
       call sites of the same routine, and so between a batch query and a
       user's loop of the scalar routine.  Build with -ffp-contract=off (or
       -std=c99/c11, which implies it in gcc) if you need those bitwise
       reproducible.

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
       so the verdict is the same).  About the cost of Moller-Trumbore.
       Pick it for rendering closed meshes, inside/outside tests, and
       anywhere a missed hit is a bug.

     rtri_vec3f rtri_hit_point_f(const rtri_rayf *ray, const rtri_hitf *hit);
       org + t*dir.
     float rtri_hit_distance_f(const rtri_rayf *ray, const rtri_hitf *hit);
       t*|dir|, the distance from the ray origin (overflow-safe norm).
     rtri_vec3f rtri_vec3_f(float x, float y, float z);
     rtri_rayf rtri_ray_f(rtri_vec3f org, rtri_vec3f dir);   tmin 0, tmax inf

     Every name above exists with _d (types: d) for double.  These
     allocate nothing; no function of rtri.h touches global state, so all
     are thread-safe.

     C++ and GLM: in C++ the same header also offers overloads in namespace
     rtri taking glm::vec3 or glm::dvec3 when GLM is visible (see
     CONFIGURATION):
       rtri_rayf r = rtri::make_ray(glm::vec3(1,0,0), glm::vec3(-0.2f,0,1));
       rtri_hitf h;
       if (rtri::watertight(r, a, b, c, h)) glm::vec3 p = rtri::hit_point(r, h);
     rtri::moller, rtri::watertight, rtri::plane_prepare, rtri::plane,
     rtri::hit_point, rtri::hit_distance, rtri::to_glm, rtri::vec; flags is
     the last argument, default 0.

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
       (double): each coordinate of a block is one 64-byte line, blocks
       64-byte aligned, the last one padded with zero triangles (which
       never hit).  Bytes per triangle: VERTS 36 (float) / 72 (double):
       v0, v1, v2; PLANE 48 / 96: n, v0, n1, n2; plus 63 bytes of alignment
       slack per set.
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
       the same index and bitwise the same t, u, v, front (up to FMA
       contraction, see NUMERICAL CONTRACT; the watertight batch keeps the
       scalar verdicts under any contraction).  A block of lanes runs the
       scalar routine's combined test on every triangle (Moller, plane: the
       same expressions in the same order; watertight: a filter proved
       never to drop a triangle whose edge signs the scalar test can
       accept), and each lane that passes is confirmed, in index order, by
       the scalar routine itself, which also computes the hit record.  So
       barycentrics are computed for the few confirmed triangles only and
       RTRI_NO_UV saves nothing measurable.
     Code paths, chosen at compile time (RTRI_BATCH_PATH names the one
       compiled): "avx2" with __AVX2__ (-mavx2, -march=native on x86-64),
       "neon" on aarch64 (every aarch64 target has it), otherwise or with
       RTRI_NO_SIMD "portable": plain C loops over the lanes, which gcc and
       clang vectorize (SSE2 at -O2 on x86-64).  The lane tests are written
       once, over a small layer of vector operations with one definition
       per path, and every path returns the same hits (tests/batch).  The
       NEON path is tested under QEMU only, not timed on Arm hardware.
       Timings, and the measurements behind the design: docs/design.md.

   REVISION HISTORY
     0.1.0  Moller-Trumbore, plane, watertight; float and double; GLM;
            batch queries (portable, AVX2, NEON).
*/
#if !defined(RTRI__REAL)
/* ================= the public head, read once ================= */
#ifndef RTRI_H
#define RTRI_H

#define RTRI_VERSION_MAJOR 0
#define RTRI_VERSION_MINOR 1
#define RTRI_VERSION_PATCH 0

#include <float.h>
/* x87 excess precision (FLT_EVAL_METHOD 1 or 2, or TS 18661-3's 64, 128:
   float evaluated wider) rounds twice, which the float error bounds do not
   cover.  Allowed: 0; 16 and 32 (only _Float16 is widened: gcc with an
   AVX512-FP16 target); -1 (indeterminate, clang under some fast-math
   modes: left to the -ffast-math warning).  Before <math.h>, so that it is
   the first error where a 32-bit libc is missing. */
#if defined(FLT_EVAL_METHOD) && FLT_EVAL_METHOD != 0 && FLT_EVAL_METHOD != -1 && \
    FLT_EVAL_METHOD != 16 && FLT_EVAL_METHOD != 32
#error "rtri.h needs FLT_EVAL_METHOD 0 (on 32-bit x86: -msse2 -mfpmath=sse)"
#endif
#include <math.h>


/* see NUMERICAL CONTRACT: clang honours this under -ffp-contract=on */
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
/* every function: a user's RTRI_DEF static must not warn for the unused ones */
#if defined(__GNUC__)
#define RTRI__API RTRI_DEF __attribute__((unused))
#else
#define RTRI__API RTRI_DEF
#endif
/* private kernels that must be specialized on constant arguments */
#if defined(__GNUC__)
#define RTRI__KERNEL static inline __attribute__((always_inline))
#elif defined(_MSC_VER)
#define RTRI__KERNEL static __forceinline
#else
#define RTRI__KERNEL static inline
#endif
/* a cast C++ -Wold-style-cast accepts */
#if defined(__cplusplus)
#define RTRI__CAST(T, x) static_cast<T>(x)
#else
#define RTRI__CAST(T, x) ((T)(x))
#endif
/* a pointer to the bytes at p, and back: through void *, which C++ allows
   with static_cast and -Wcast-align does not question */
#define RTRI__BYTES(p) RTRI__CAST(const unsigned char *, RTRI__CAST(const void *, p))
#define RTRI__AT(T, p) RTRI__CAST(const T *, RTRI__CAST(const void *, p))
/* a pointer's address, for its alignment */
#if defined(__cplusplus)
#define RTRI__ADDRESS(p) reinterpret_cast<uintptr_t>(p)
#else
#define RTRI__ADDRESS(p) ((uintptr_t)(p))
#endif

#define RTRI_CULL_BACK  1u /* ignore hits on the back face (dot(dir, n) > 0) */
#define RTRI_CULL_FRONT 2u /* ignore hits on the front face (dot(dir, n) < 0) */

/* unit roundoff of double, and gamma(n) = n u / (1 - n u): a bound on the
   relative error of n roundings */
#define RTRI__UNIT_ROUNDOFF_D (DBL_EPSILON * 0.5)
#define RTRI__GAMMA(n) ((n) * RTRI__UNIT_ROUNDOFF_D / (1.0 - (n) * RTRI__UNIT_ROUNDOFF_D))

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
RTRI__API int rtri__plane_t(double p0x, double p0y, double p0z, double p1x,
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
    double dnum = RTRI__GAMMA(9) * (bx * fabs(qx) + by * fabs(qy) + bz * fabs(qz));
    double dden = RTRI__GAMMA(8) * (bx * fabs(dx) + by * fabs(dy) + bz * fabs(dz));
    if (!(fabs(den) > dden)) return 0;
    *t = num / den;
    *dt = (dnum + fabs(*t) * dden) / (fabs(den) - dden) * (1.0 + RTRI__GAMMA(2)) +
          RTRI__UNIT_ROUNDOFF_D * fabs(*t);
    return 1;
}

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

RTRI__API const char *rtri_batch_error(int code)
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

/* blocks start on a cache line; each coordinate array of a block is one */
#define RTRI__ALIGN 64
/* the VERTS query prefetches the block this many ahead (sets past the
   caches; the plane query is faster without) */
#define RTRI__PREFETCH_AHEAD 6
#if defined(__GNUC__)
#define RTRI__PREFETCH(p) __builtin_prefetch(p)
#else
#define RTRI__PREFETCH(p) ((void)(p))
#endif

/* The lane backend: "simd" (AVX2 or NEON intrinsics) where available, and
   "portable" (plain C the compiler vectorizes) always, as the reference the
   tests compare the explicit one with.  32-bit Arm NEON has no vdivq or
   float64x2_t: portable there. */
#if !defined(RTRI_NO_SIMD) && defined(__AVX2__)
#include <immintrin.h>
#define RTRI_BATCH_PATH "avx2"
#define RTRI__SIMD_AVX2
#elif !defined(RTRI_NO_SIMD) && defined(__ARM_NEON) && defined(__aarch64__)
#include <arm_neon.h>
#define RTRI_BATCH_PATH "neon"
#define RTRI__SIMD_NEON
#else
#define RTRI_BATCH_PATH "portable"
#endif
#endif /* RTRI_NO_BATCH */

/* the header, once more for each precision: RTRI__SELF is its own name when
   the compiler can open that again (a relative path may not reopen from the
   header's directory), else "rtri.h", found there first */
#if defined(__has_include)
#if __has_include(__FILE__)
#define RTRI__SELF __FILE__
#endif
#endif
#ifndef RTRI__SELF
#define RTRI__SELF "rtri.h"
#endif

#if defined(__cplusplus) && !defined(RTRI_NO_GLM)
#if defined(RTRI_GLM) && !defined(GLM_VERSION)
#include <glm/glm.hpp>
#endif
#if defined(GLM_VERSION)
#define RTRI_HAS_GLM 1
#endif
#endif

#define RTRI__REAL float
#define RTRI__DOUBLE 0
#define RTRI__FN(name) name##_f
#define RTRI__TYPE(name) name##f
#define RTRI__MATH(name) name##f
#define RTRI__REAL_MAX FLT_MAX
#define RTRI__REAL_INF HUGE_VALF
#define RTRI__UNIT_ROUNDOFF (RTRI__CAST(double, FLT_EPSILON) * 0.5)
#define RTRI__REAL_TINY (FLT_MIN * FLT_EPSILON) /* FLT_TRUE_MIN is C11 */
#define RTRI__TO_REAL(x) RTRI__CAST(float, x)
#define RTRI__TO_DOUBLE(x) RTRI__CAST(double, x)
#define RTRI__BLOCK_LANES 16
#include RTRI__SELF
#undef RTRI__REAL
#undef RTRI__DOUBLE
#undef RTRI__FN
#undef RTRI__TYPE
#undef RTRI__MATH
#undef RTRI__REAL_MAX
#undef RTRI__REAL_INF
#undef RTRI__UNIT_ROUNDOFF
#undef RTRI__REAL_TINY
#undef RTRI__TO_REAL
#undef RTRI__TO_DOUBLE
#undef RTRI__BLOCK_LANES

#define RTRI__REAL double
#define RTRI__DOUBLE 1
#define RTRI__FN(name) name##_d
#define RTRI__TYPE(name) name##d
#define RTRI__MATH(name) name
#define RTRI__REAL_MAX DBL_MAX
#define RTRI__REAL_INF HUGE_VAL
#define RTRI__UNIT_ROUNDOFF RTRI__UNIT_ROUNDOFF_D
#define RTRI__REAL_TINY (DBL_MIN * DBL_EPSILON)
#define RTRI__TO_REAL(x) (x)
#define RTRI__TO_DOUBLE(x) (x)
#define RTRI__BLOCK_LANES 8
#include RTRI__SELF
#undef RTRI__REAL
#undef RTRI__DOUBLE
#undef RTRI__FN
#undef RTRI__TYPE
#undef RTRI__MATH
#undef RTRI__REAL_MAX
#undef RTRI__REAL_INF
#undef RTRI__UNIT_ROUNDOFF
#undef RTRI__REAL_TINY
#undef RTRI__TO_REAL
#undef RTRI__TO_DOUBLE
#undef RTRI__BLOCK_LANES

/* no private macro outlives the header (tests/compile checks the list) */
#undef RTRI__API
#undef RTRI__KERNEL
#undef RTRI__CAST
#undef RTRI__BYTES
#undef RTRI__AT
#undef RTRI__ADDRESS
#undef RTRI__UNIT_ROUNDOFF_D
#undef RTRI__GAMMA
#undef RTRI__ALIGN
#undef RTRI__PREFETCH_AHEAD
#undef RTRI__PREFETCH
#undef RTRI__SIMD_AVX2
#undef RTRI__SIMD_NEON
#undef RTRI__SELF
#ifdef RTRI__FP_PRAGMAS
#undef RTRI__FP_PRAGMAS
#pragma STDC FP_CONTRACT DEFAULT
#endif
#endif /* RTRI_H */

#elif !defined(RTRI__OP)
/* ====== one precision: RTRI__REAL, RTRI__FN(name), RTRI__TYPE(name) ====== */

typedef struct RTRI__TYPE(rtri_vec3) {
    RTRI__REAL x, y, z;
} RTRI__TYPE(rtri_vec3);
typedef struct RTRI__TYPE(rtri_ray) {
    RTRI__TYPE(rtri_vec3) org, dir; /* point org + t*dir, tmin < t < tmax */
    RTRI__REAL tmin, tmax;
} RTRI__TYPE(rtri_ray);
typedef struct RTRI__TYPE(rtri_hit) {
    RTRI__REAL t, u, v; /* org + t*dir = (1-u-v)*v0 + u*v1 + v*v2 */
    int front;          /* 1 if dot(dir, (v1-v0)x(v2-v0)) < 0 */
} RTRI__TYPE(rtri_hit);
typedef struct RTRI__TYPE(rtri_plane) {
    RTRI__TYPE(rtri_vec3) n;  /* unit normal, along (v1-v0)x(v2-v0) */
    RTRI__TYPE(rtri_vec3) a;  /* anchor vertex v0 */
    RTRI__TYPE(rtri_vec3) n1; /* u = n1.(p - v0) for p in the plane */
    RTRI__TYPE(rtri_vec3) n2; /* v = n2.(p - v0) */
} RTRI__TYPE(rtri_plane);

/* the watertight test's per-ray part, shared with the batch and BVH forms */
typedef struct RTRI__TYPE(rtri__wtray) {
    int kx, ky, kz;      /* kz: dominant axis of dir; kx, ky follow it cyclically */
    int flip;            /* dir[kz] < 0: the 2D frame is mirrored */
    RTRI__REAL sx, sy;     /* shear: x' = x - sx z, y' = y - sy z */
    RTRI__REAL ox, oy, oz; /* origin, permuted */
} RTRI__TYPE(rtri__wtray);

/* +-1 with the sign of x, without a branch (a data-dependent select on the
   facing of random triangles mispredicts half the time) */
RTRI__API RTRI__REAL RTRI__FN(rtri__sign)(RTRI__REAL x)
{
    return RTRI__MATH(copysign)(1, x);
}

/* a*b - c*d with the exact sign (and exactly 0 only when the exact value is
   0), in double */
RTRI__API double RTRI__FN(rtri__edge)(RTRI__REAL a, RTRI__REAL b, RTRI__REAL c,
                                      RTRI__REAL d)
{
#if !RTRI__DOUBLE
    /* each product of two floats has at most 48 significant bits, so it is
       exact in double; only the subtraction rounds, which keeps the sign.
       FMA contraction cannot change that either: fusing an exact product
       is the identity. */
    return RTRI__TO_DOUBLE(a) * RTRI__TO_DOUBLE(b) - RTRI__TO_DOUBLE(c) * RTRI__TO_DOUBLE(d);
#else
    /* if the computed difference is within its rounding error of zero,
       |e - exact| <= u(|ab| + |cd|) + u|e| (also when ab - cd is contracted
       into an FMA), recompute with Kahan's FMA formula, whose relative error
       is at most 2u (Jeannerod, Louvet & Muller 2013), so its sign is exact */
    double ab = a * b, cd = c * d, e = ab - cd;
    if (fabs(e) <= 2.0 * RTRI__UNIT_ROUNDOFF_D * (fabs(ab) + fabs(cd))) {
        double err = fma(-c, d, cd); /* cd - c*d, exactly */
        e = fma(a, b, -cd) + err;
    }
    return e;
#endif
}

RTRI__API RTRI__TYPE(rtri_vec3) RTRI__FN(rtri_vec3)(RTRI__REAL x, RTRI__REAL y, RTRI__REAL z)
{
    RTRI__TYPE(rtri_vec3) r;
    r.x = x;
    r.y = y;
    r.z = z;
    return r;
}

RTRI__API RTRI__TYPE(rtri_ray) RTRI__FN(rtri_ray)(RTRI__TYPE(rtri_vec3) org,
                                                  RTRI__TYPE(rtri_vec3) dir)
{
    RTRI__TYPE(rtri_ray) r;
    r.org = org;
    r.dir = dir;
    r.tmin = 0;
    r.tmax = RTRI__REAL_INF;
    return r;
}

RTRI__API RTRI__TYPE(rtri_vec3) RTRI__FN(rtri__sub)(RTRI__TYPE(rtri_vec3) a,
                                                    RTRI__TYPE(rtri_vec3) b)
{
    return RTRI__FN(rtri_vec3)(a.x - b.x, a.y - b.y, a.z - b.z);
}

RTRI__API RTRI__REAL RTRI__FN(rtri__dot)(RTRI__TYPE(rtri_vec3) a, RTRI__TYPE(rtri_vec3) b)
{
    return a.x * b.x + a.y * b.y + a.z * b.z;
}

RTRI__API RTRI__TYPE(rtri_vec3) RTRI__FN(rtri__cross)(RTRI__TYPE(rtri_vec3) a,
                                                      RTRI__TYPE(rtri_vec3) b)
{
    return RTRI__FN(rtri_vec3)(a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z,
                               a.x * b.y - a.y * b.x);
}

/* NaN-safe: false for NaN and +-infinity */
RTRI__API int RTRI__FN(rtri__finite)(RTRI__REAL x)
{
    return RTRI__MATH(fabs)(x) <= RTRI__REAL_MAX;
}

RTRI__API int RTRI__FN(rtri__finite3)(RTRI__TYPE(rtri_vec3) v)
{
    return RTRI__FN(rtri__finite)(v.x) && RTRI__FN(rtri__finite)(v.y) &&
           RTRI__FN(rtri__finite)(v.z);
}

/* component k (0, 1, 2) of v */
RTRI__API RTRI__REAL RTRI__FN(rtri__component)(RTRI__TYPE(rtri_vec3) v, int k)
{
    return k == 0 ? v.x : (k == 1 ? v.y : v.z);
}

RTRI__API RTRI__TYPE(rtri_vec3) RTRI__FN(rtri_hit_point)(const RTRI__TYPE(rtri_ray) *ray,
                                                         const RTRI__TYPE(rtri_hit) *hit)
{
    return RTRI__FN(rtri_vec3)(ray->org.x + hit->t * ray->dir.x,
                               ray->org.y + hit->t * ray->dir.y,
                               ray->org.z + hit->t * ray->dir.z);
}

/* |v| scaled by the largest component, so it neither overflows nor
   underflows before the square root */
RTRI__API RTRI__REAL RTRI__FN(rtri__norm)(RTRI__TYPE(rtri_vec3) v)
{
    RTRI__REAL ax = RTRI__MATH(fabs)(v.x), ay = RTRI__MATH(fabs)(v.y);
    RTRI__REAL az = RTRI__MATH(fabs)(v.z);
    RTRI__REAL m = ax > ay ? (ax > az ? ax : az) : (ay > az ? ay : az);
    if (!(m > 0) || !(m <= RTRI__REAL_MAX)) return m;
    ax /= m;
    ay /= m;
    az /= m;
    return m * RTRI__MATH(sqrt)(ax * ax + ay * ay + az * az);
}

RTRI__API RTRI__REAL RTRI__FN(rtri_hit_distance)(const RTRI__TYPE(rtri_ray) *ray,
                                                 const RTRI__TYPE(rtri_hit) *hit)
{
    return hit->t * RTRI__FN(rtri__norm)(ray->dir);
}

/* ---------------- Moller-Trumbore ---------------- */
/* Branch-light: everything is computed, then one combined test, which a
   closest-hit loop predicts well (most triangles miss); the divisions are
   done for hits only. */
RTRI__API int RTRI__FN(rtri_moller)(const RTRI__TYPE(rtri_ray) *ray, RTRI__TYPE(rtri_vec3) v0,
                                    RTRI__TYPE(rtri_vec3) v1, RTRI__TYPE(rtri_vec3) v2,
                                    unsigned flags, RTRI__TYPE(rtri_hit) *hit)
{
    RTRI__TYPE(rtri_vec3) e1 = RTRI__FN(rtri__sub)(v1, v0), e2 = RTRI__FN(rtri__sub)(v2, v0);
    RTRI__TYPE(rtri_vec3) p = RTRI__FN(rtri__cross)(ray->dir, e2);
    RTRI__TYPE(rtri_vec3) s = RTRI__FN(rtri__sub)(ray->org, v0);
    RTRI__TYPE(rtri_vec3) q;
    RTRI__REAL det = RTRI__FN(rtri__dot)(e1, p); /* = -dot(dir, e1 x e2): > 0 on the front */
    int front = det > 0, ok;
    RTRI__REAL sgn = RTRI__FN(rtri__sign)(det), adet = RTRI__MATH(fabs)(det);
    RTRI__REAL u = sgn * RTRI__FN(rtri__dot)(s, p); /* u * adet */
    RTRI__REAL v, tn, t;
    double tp, dtp;
    /* one early exit, on u, which most tests against small triangles fail
       (a branch that predicts well; a second one, on v, measured slower);
       u <= adet follows from the full test, so no verdict changes */
    if ((u >= 0) + (u <= adet) != 2) return 0;
    q = RTRI__FN(rtri__cross)(s, e1);
    v = sgn * RTRI__FN(rtri__dot)(ray->dir, q); /* v * adet */
    tn = sgn * RTRI__FN(rtri__dot)(e2, q);      /* t * adet */
    /* adet: exactly zero (parallel), NaN and infinity fail; NaN anywhere
       else fails its comparison.  A count, not a chain of &&: compilers
       split such a chain into branches that mispredict on random triangles */
    ok = (adet > 0) + (adet <= RTRI__REAL_MAX) + (u >= 0) + (v >= 0) + (u + v <= adet) +
         (tn > ray->tmin * adet) + (tn < ray->tmax * adet) == 7;
    if (flags & RTRI_CULL_BACK) ok &= front;
    if (flags & RTRI_CULL_FRONT) ok &= !front;
    if (!ok) return 0;
    /* hit path: e2.(s x e1)/det cancels on caps and long rays; report t of
       the triangle's plane instead (rtri__plane_t), falling back to it only
       when that plane's tilt against the ray is lost in rounding */
    if (rtri__plane_t(RTRI__TO_DOUBLE(v0.x), RTRI__TO_DOUBLE(v0.y), RTRI__TO_DOUBLE(v0.z),
                      RTRI__TO_DOUBLE(v1.x), RTRI__TO_DOUBLE(v1.y), RTRI__TO_DOUBLE(v1.z),
                      RTRI__TO_DOUBLE(v2.x), RTRI__TO_DOUBLE(v2.y), RTRI__TO_DOUBLE(v2.z),
                      RTRI__TO_DOUBLE(ray->org.x), RTRI__TO_DOUBLE(ray->org.y),
                      RTRI__TO_DOUBLE(ray->org.z), RTRI__TO_DOUBLE(ray->dir.x),
                      RTRI__TO_DOUBLE(ray->dir.y), RTRI__TO_DOUBLE(ray->dir.z), &tp, &dtp))
        t = RTRI__TO_REAL(tp);
    else
        t = tn / adet;
    if (!(t > ray->tmin && t < ray->tmax)) return 0; /* t itself, rounded */
    hit->t = t;
    hit->u = u / adet;
    hit->v = v / adet;
    hit->front = front;
    return 1;
}

/* ---------------- plane + in-plane frame ---------------- */
/* Computed in double for both precisions: the cross product of float edges
   is then exact up to one rounding per component, so zero area is caught
   exactly for float input. */
RTRI__API int RTRI__FN(rtri_plane_prepare)(RTRI__TYPE(rtri_plane) *tri, RTRI__TYPE(rtri_vec3) v0,
                                           RTRI__TYPE(rtri_vec3) v1, RTRI__TYPE(rtri_vec3) v2)
{
    double x0 = RTRI__TO_DOUBLE(v0.x), y0 = RTRI__TO_DOUBLE(v0.y), z0 = RTRI__TO_DOUBLE(v0.z);
    double e1x = RTRI__TO_DOUBLE(v1.x) - x0, e1y = RTRI__TO_DOUBLE(v1.y) - y0;
    double e1z = RTRI__TO_DOUBLE(v1.z) - z0, e2x = RTRI__TO_DOUBLE(v2.x) - x0;
    double e2y = RTRI__TO_DOUBLE(v2.y) - y0, e2z = RTRI__TO_DOUBLE(v2.z) - z0;
    double nx = e1y * e2z - e1z * e2y, ny = e1z * e2x - e1x * e2z;
    double nz = e1x * e2y - e1y * e2x;
    double nn = nx * nx + ny * ny + nz * nz, len, inn;
    RTRI__TYPE(rtri_plane) r;
    static const RTRI__TYPE(rtri_plane) zero = {{0, 0, 0}, {0, 0, 0}, {0, 0, 0}, {0, 0, 0}};
    *tri = zero; /* a zero normal makes every test a miss */
    if (!RTRI__FN(rtri__finite3)(v0) || !RTRI__FN(rtri__finite3)(v1) ||
        !RTRI__FN(rtri__finite3)(v2))
        return 0;
    if (!(nn > 0 && nn <= DBL_MAX)) return 0;
    len = sqrt(nn);
    inn = 1.0 / nn;
    r.n = RTRI__FN(rtri_vec3)(RTRI__TO_REAL(nx / len), RTRI__TO_REAL(ny / len),
                              RTRI__TO_REAL(nz / len));
    r.a = v0;
    /* n1 = (e2 x N)/|N|^2, n2 = (N x e1)/|N|^2: n1.e1 = n2.e2 = 1,
       n1.e2 = n2.e1 = 0 */
    r.n1 = RTRI__FN(rtri_vec3)(RTRI__TO_REAL((e2y * nz - e2z * ny) * inn),
                               RTRI__TO_REAL((e2z * nx - e2x * nz) * inn),
                               RTRI__TO_REAL((e2x * ny - e2y * nx) * inn));
    r.n2 = RTRI__FN(rtri_vec3)(RTRI__TO_REAL((ny * e1z - nz * e1y) * inn),
                               RTRI__TO_REAL((nz * e1x - nx * e1z) * inn),
                               RTRI__TO_REAL((nx * e1y - ny * e1x) * inn));
    /* a sliver can need in-plane vectors too long for the precision */
    if (!RTRI__FN(rtri__finite3)(r.n1) || !RTRI__FN(rtri__finite3)(r.n2)) return 0;
    *tri = r;
    return 1;
}

RTRI__API int RTRI__FN(rtri_plane)(const RTRI__TYPE(rtri_ray) *ray, const RTRI__TYPE(rtri_plane) *tri,
                                   unsigned flags, RTRI__TYPE(rtri_hit) *hit)
{
    RTRI__TYPE(rtri_vec3) q = RTRI__FN(rtri__sub)(tri->a, ray->org), p;
    RTRI__REAL num = RTRI__FN(rtri__dot)(tri->n, q);
    RTRI__REAL det = RTRI__FN(rtri__dot)(tri->n, ray->dir); /* < 0 on the front face */
    /* Divide first: a zero det gives +-inf or NaN, which fail the interval
       test below, as does NaN from any non-finite input or from a prepared
       degenerate triangle (n = 0). */
    RTRI__REAL t = num / det, u, v;
    int front = det < 0, ok;
    /* hit point relative to v0, then its coordinates in the dual frame */
    p = RTRI__FN(rtri_vec3)(t * ray->dir.x - q.x, t * ray->dir.y - q.y, t * ray->dir.z - q.z);
    u = RTRI__FN(rtri__dot)(tri->n1, p);
    /* one early exit, as in rtri_moller (u <= 1 follows from the full test) */
    if ((u >= 0) + (u <= 1) != 2) return 0;
    v = RTRI__FN(rtri__dot)(tri->n2, p);
    /* a count: see rtri_moller */
    ok = (t > ray->tmin) + (t < ray->tmax) + (u >= 0) + (v >= 0) + (u + v <= 1) == 5;
    if (flags & RTRI_CULL_BACK) ok &= front;
    if (flags & RTRI_CULL_FRONT) ok &= !front;
    if (!ok) return 0;
    hit->t = t;
    hit->u = u;
    hit->v = v;
    hit->front = front;
    return 1;
}

/* ---------------- watertight (Woop, Benthin & Wald 2013) ---------------- */
/* per-ray part: returns 0 for a zero, NaN or infinite direction */
RTRI__API int RTRI__FN(rtri__wt_setup)(RTRI__TYPE(rtri__wtray) *r, const RTRI__TYPE(rtri_ray) *ray)
{
    RTRI__REAL ax = RTRI__MATH(fabs)(ray->dir.x), ay = RTRI__MATH(fabs)(ray->dir.y);
    RTRI__REAL az = RTRI__MATH(fabs)(ray->dir.z), dx, dy, dz;
    /* one branch on the dominant axis; kx, ky follow kz cyclically */
    if (ax > ay && ax > az) {
        r->kx = 1; r->ky = 2; r->kz = 0;
        dx = ray->dir.y; dy = ray->dir.z; dz = ray->dir.x;
        r->ox = ray->org.y; r->oy = ray->org.z; r->oz = ray->org.x;
    } else if (ay > az) {
        r->kx = 2; r->ky = 0; r->kz = 1;
        dx = ray->dir.z; dy = ray->dir.x; dz = ray->dir.y;
        r->ox = ray->org.z; r->oy = ray->org.x; r->oz = ray->org.y;
    } else {
        r->kx = 0; r->ky = 1; r->kz = 2;
        dx = ray->dir.x; dy = ray->dir.y; dz = ray->dir.z;
        r->ox = ray->org.x; r->oy = ray->org.y; r->oz = ray->org.z;
    }
    /* zero, NaN or infinite dominant component */
    if (!(RTRI__MATH(fabs)(dz) > 0 && RTRI__MATH(fabs)(dz) <= RTRI__REAL_MAX)) return 0;
    /* instead of swapping kx and ky to keep the winding (as the paper does),
       remember the mirror and flip the front/back verdict */
    r->flip = dz < 0;
    dz = 1 / dz;
    r->sx = dx * dz;
    r->sy = dy * dz;
    return 1;
}

/* the hit path of the watertight test: t, its bound, the stores */
RTRI__API int RTRI__FN(rtri__wt_finish)(const RTRI__TYPE(rtri__wtray) *r,
                                        const RTRI__TYPE(rtri_ray) *ray, RTRI__REAL px0,
                                        RTRI__REAL py0, RTRI__REAL pz0, RTRI__REAL px1,
                                        RTRI__REAL py1, RTRI__REAL pz1, RTRI__REAL px2,
                                        RTRI__REAL py2, RTRI__REAL pz2, double e1, double e2,
                                        double det, int front, RTRI__TYPE(rtri_hit) *hit)
{
    double t, dt;
    RTRI__REAL tf;
    /* The hit is decided.  The reported t is that of the plane through v0
       (rtri__plane_t), with its error bound: t must surely exceed tmin. */
    if (!rtri__plane_t(RTRI__TO_DOUBLE(px0), RTRI__TO_DOUBLE(py0), RTRI__TO_DOUBLE(pz0),
                       RTRI__TO_DOUBLE(px1), RTRI__TO_DOUBLE(py1), RTRI__TO_DOUBLE(pz1),
                       RTRI__TO_DOUBLE(px2), RTRI__TO_DOUBLE(py2), RTRI__TO_DOUBLE(pz2),
                       RTRI__TO_DOUBLE(r->ox), RTRI__TO_DOUBLE(r->oy), RTRI__TO_DOUBLE(r->oz),
                       RTRI__TO_DOUBLE(RTRI__FN(rtri__component)(ray->dir, r->kx)),
                       RTRI__TO_DOUBLE(RTRI__FN(rtri__component)(ray->dir, r->ky)),
                       RTRI__TO_DOUBLE(RTRI__FN(rtri__component)(ray->dir, r->kz)), &t, &dt))
        return 0; /* the plane is too uncertain to place the hit */
    if (!(t - dt > RTRI__TO_DOUBLE(ray->tmin) && t < RTRI__TO_DOUBLE(ray->tmax))) return 0;
    tf = RTRI__TO_REAL(t);
    if (!(tf > ray->tmin && tf < ray->tmax)) return 0;
    hit->t = tf;
    hit->u = RTRI__TO_REAL(e1 / det);
    hit->v = RTRI__TO_REAL(e2 / det);
    hit->front = front;
    return 1;
}

/* per-triangle part, on the vertices' (kx, ky, kz) components */
RTRI__KERNEL int RTRI__FN(rtri__wt_core)(const RTRI__TYPE(rtri__wtray) *r,
                                         const RTRI__TYPE(rtri_ray) *ray, RTRI__REAL px0,
                                         RTRI__REAL py0, RTRI__REAL pz0, RTRI__REAL px1,
                                         RTRI__REAL py1, RTRI__REAL pz1, RTRI__REAL px2,
                                         RTRI__REAL py2, RTRI__REAL pz2, unsigned flags,
                                         RTRI__TYPE(rtri_hit) *hit)
{
    /* vertices relative to the origin, sheared: the ray is the +z axis */
    RTRI__REAL c0 = pz0 - r->oz, c1 = pz1 - r->oz, c2 = pz2 - r->oz;
    RTRI__REAL x0 = (px0 - r->ox) - r->sx * c0;
    RTRI__REAL x1 = (px1 - r->ox) - r->sx * c1;
    RTRI__REAL x2 = (px2 - r->ox) - r->sx * c2, y0, y1, y2;
    RTRI__REAL blo = x0 < x1 ? x0 : x1, bhi = x0 > x1 ? x0 : x1;
    double e0, e1, e2, det, lo, hi;
    int front, ok;
    blo = x2 < blo ? x2 : blo;
    bhi = x2 > bhi ? x2 : bhi;
    /* early exits: the ray (the origin here) outside the bounding box of
       the projected vertices, which holds the triangle; exact, so no
       verdict changes, and taken on most tests (predictable branches) */
    if ((blo > 0) + (bhi < 0) != 0) return 0;
    y0 = (py0 - r->oy) - r->sy * c0;
    y1 = (py1 - r->oy) - r->sy * c1;
    y2 = (py2 - r->oy) - r->sy * c2;
    blo = y0 < y1 ? y0 : y1;
    bhi = y0 > y1 ? y0 : y1;
    blo = y2 < blo ? y2 : blo;
    bhi = y2 > bhi ? y2 : bhi;
    if ((blo > 0) + (bhi < 0) != 0) return 0;
    /* 2D edge functions with exact signs; e0/det is the weight of v0 */
    e0 = RTRI__FN(rtri__edge)(x2, y1, y2, x1);
    e1 = RTRI__FN(rtri__edge)(x0, y2, y0, x2);
    e2 = RTRI__FN(rtri__edge)(x1, y0, y1, x0);
    det = e0 + e1 + e2;
    lo = e0 < e1 ? e0 : e1; /* minsd, maxsd */
    hi = e0 > e1 ? e0 : e1;
    front = (det > 0) != r->flip;
    lo = e2 < lo ? e2 : lo;
    hi = e2 > hi ? e2 : hi;
    /* inside: all edge functions of one sign.  NaN in any of them makes det
       NaN, which fails; so do a zero (degenerate or parallel) and an
       infinite det.  The interval is tested on the hit path. */
    ok = ((lo >= 0) | (hi <= 0)) + (fabs(det) > 0) + (fabs(det) <= DBL_MAX) == 3;
    if (flags & RTRI_CULL_BACK) ok &= front;
    if (flags & RTRI_CULL_FRONT) ok &= !front;
    if (!ok) return 0;
    return RTRI__FN(rtri__wt_finish)(r, ray, px0, py0, pz0, px1, py1, pz1, px2, py2, pz2, e1,
                                     e2, det, front, hit);
}

/* per-triangle part; tmin and tmax come from ray.  One branch on the
   dominant axis (the same for every triangle a ray meets), three inlined
   copies of the core: no selects, no copies through memory. */
RTRI__API int RTRI__FN(rtri__wt_test)(const RTRI__TYPE(rtri__wtray) *r,
                                      const RTRI__TYPE(rtri_ray) *ray, RTRI__TYPE(rtri_vec3) v0,
                                      RTRI__TYPE(rtri_vec3) v1, RTRI__TYPE(rtri_vec3) v2,
                                      unsigned flags, RTRI__TYPE(rtri_hit) *hit)
{
    switch (r->kz) {
    case 0:
        return RTRI__FN(rtri__wt_core)(r, ray, v0.y, v0.z, v0.x, v1.y, v1.z, v1.x, v2.y, v2.z,
                                       v2.x, flags, hit);
    case 1:
        return RTRI__FN(rtri__wt_core)(r, ray, v0.z, v0.x, v0.y, v1.z, v1.x, v1.y, v2.z, v2.x,
                                       v2.y, flags, hit);
    default:
        return RTRI__FN(rtri__wt_core)(r, ray, v0.x, v0.y, v0.z, v1.x, v1.y, v1.z, v2.x, v2.y,
                                       v2.z, flags, hit);
    }
}

RTRI__API int RTRI__FN(rtri_watertight)(const RTRI__TYPE(rtri_ray) *ray, RTRI__TYPE(rtri_vec3) v0,
                                        RTRI__TYPE(rtri_vec3) v1, RTRI__TYPE(rtri_vec3) v2,
                                        unsigned flags, RTRI__TYPE(rtri_hit) *hit)
{
    RTRI__TYPE(rtri__wtray) r;
    if (!RTRI__FN(rtri__wt_setup)(&r, ray)) return 0;
    return RTRI__FN(rtri__wt_test)(&r, ray, v0, v1, v2, flags, hit);
}

/* ---------------- batch: one ray against many triangles ---------------- */
#ifndef RTRI_NO_BATCH
typedef struct RTRI__TYPE(rtri_batch) {
    RTRI__REAL *blocks; /* 64-byte aligned blocks of RTRI__BLOCK_LANES triangles */
    size_t count;       /* triangles */
    size_t nblocks;
    unsigned kind;      /* RTRI_BATCH_VERTS or RTRI_BATCH_PLANE */
    size_t bad;         /* after RTRI_BATCH_EINDEX: first bad triangle */
    void *alloc;        /* from RTRI_MALLOC, NULL if the caller gave memory */
} RTRI__TYPE(rtri_batch);

/* reals per block: VERTS v0 v1 v2 (9 arrays), PLANE n a n1 n2 (12 arrays) */
RTRI__API size_t RTRI__FN(rtri__batch_bsize)(unsigned kind)
{
    return (kind == RTRI_BATCH_PLANE ? 12u : 9u) * RTRI__BLOCK_LANES;
}

RTRI__API size_t RTRI__FN(rtri_batch_bytes)(unsigned kind, size_t ntris)
{
    size_t w = RTRI__BLOCK_LANES, nb = ntris / w + (ntris % w != 0);
    size_t per = RTRI__FN(rtri__batch_bsize)(kind) * sizeof(RTRI__REAL);
    if (kind != RTRI_BATCH_VERTS && kind != RTRI_BATCH_PLANE) return 0;
    if (nb > (SIZE_MAX - RTRI__ALIGN) / per) return 0;
    return nb * per + (RTRI__ALIGN - 1); /* slack to align the start */
}

RTRI__API RTRI__TYPE(rtri_vec3) RTRI__FN(rtri__batch_vert)(const RTRI__REAL *verts, size_t vs,
                                                           size_t i)
{
    const RTRI__REAL *p = RTRI__AT(RTRI__REAL, RTRI__BYTES(verts) + i * vs);
    return RTRI__FN(rtri_vec3)(p[0], p[1], p[2]);
}

/* the three indices of triangle i at byte stride is */
RTRI__API const unsigned *RTRI__FN(rtri__batch_tri)(const unsigned *idx, size_t is, size_t i)
{
    return RTRI__AT(unsigned, RTRI__BYTES(idx) + i * is);
}

RTRI__API int RTRI__FN(rtri_batch_build)(RTRI__TYPE(rtri_batch) *set, unsigned kind,
                                         const RTRI__REAL *verts, size_t nverts, size_t vstride,
                                         const unsigned *idx, size_t istride, size_t ntris,
                                         void *mem, size_t mem_bytes)
{
    size_t w = RTRI__BLOCK_LANES, vs = vstride ? vstride : 3 * sizeof(RTRI__REAL);
    size_t is = istride ? istride : 3 * sizeof(unsigned), need, bs, i, j, off;
    unsigned char *base;
    RTRI__REAL *blk;
    if (!set) return RTRI_BATCH_EARG;
    set->blocks = 0;
    set->count = 0;
    set->nblocks = 0;
    set->kind = kind;
    set->bad = 0;
    set->alloc = 0;
    if ((kind != RTRI_BATCH_VERTS && kind != RTRI_BATCH_PLANE) || (ntris && !verts) ||
        vs < 3 * sizeof(RTRI__REAL) || vs % sizeof(RTRI__REAL) || is < 3 * sizeof(unsigned) ||
        is % sizeof(unsigned))
        return RTRI_BATCH_EARG;
    need = RTRI__FN(rtri_batch_bytes)(kind, ntris);
    if (!need) return RTRI_BATCH_EARG;
    /* validate every index before anything is read or allocated */
    if (!idx) {
        if (nverts / 3 < ntris) {
            set->bad = nverts / 3;
            return RTRI_BATCH_EINDEX;
        }
    } else {
        for (i = 0; i < ntris; i++) {
            const unsigned *t = RTRI__FN(rtri__batch_tri)(idx, is, i);
            if (t[0] >= nverts || t[1] >= nverts || t[2] >= nverts) {
                set->bad = i;
                return RTRI_BATCH_EINDEX;
            }
        }
    }
    if (mem) {
        if (mem_bytes < need) return RTRI_BATCH_ESPACE;
        base = RTRI__CAST(unsigned char *, mem);
    } else {
        base = RTRI__CAST(unsigned char *, RTRI_MALLOC(need));
        if (!base) return RTRI_BATCH_ENOMEM;
        set->alloc = base;
    }
    off = (RTRI__ALIGN - RTRI__ADDRESS(base) % RTRI__ALIGN) % RTRI__ALIGN;
    blk = RTRI__CAST(RTRI__REAL *, RTRI__CAST(void *, base + off));
    bs = RTRI__FN(rtri__batch_bsize)(kind);
    set->count = ntris;
    set->nblocks = ntris / w + (ntris % w != 0);
    set->blocks = blk;
    /* padding lanes are all zero: a zero triangle or plane never hits */
    for (i = 0; i < set->nblocks * bs; i++) blk[i] = 0;
    for (i = 0; i < ntris; i++) {
        RTRI__REAL *b = blk + (i / w) * bs + i % w;
        RTRI__TYPE(rtri_vec3) v[3];
        for (j = 0; j < 3; j++) {
            size_t vi = idx ? RTRI__FN(rtri__batch_tri)(idx, is, i)[j] : 3 * i + j;
            v[j] = RTRI__FN(rtri__batch_vert)(verts, vs, vi);
        }
        if (kind == RTRI_BATCH_VERTS) {
            for (j = 0; j < 3; j++) {
                b[(3 * j + 0) * w] = v[j].x;
                b[(3 * j + 1) * w] = v[j].y;
                b[(3 * j + 2) * w] = v[j].z;
            }
        } else {
            RTRI__TYPE(rtri_plane) p;
            RTRI__FN(rtri_plane_prepare)(&p, v[0], v[1], v[2]); /* 0s if flat */
            b[0 * w] = p.n.x;
            b[1 * w] = p.n.y;
            b[2 * w] = p.n.z;
            b[3 * w] = p.a.x;
            b[4 * w] = p.a.y;
            b[5 * w] = p.a.z;
            b[6 * w] = p.n1.x;
            b[7 * w] = p.n1.y;
            b[8 * w] = p.n1.z;
            b[9 * w] = p.n2.x;
            b[10 * w] = p.n2.y;
            b[11 * w] = p.n2.z;
        }
    }
    return RTRI_BATCH_OK;
}

RTRI__API void RTRI__FN(rtri_batch_free)(RTRI__TYPE(rtri_batch) *set)
{
    if (!set) return;
    if (set->alloc) RTRI_FREE(set->alloc);
    set->blocks = 0;
    set->count = 0;
    set->nblocks = 0;
    set->alloc = 0;
}

/* every 64-byte line of the VERTS block at b */
RTRI__KERNEL void RTRI__FN(rtri__prefetch)(const RTRI__REAL *b)
{
    const unsigned char *c = RTRI__BYTES(b);
    size_t i, n = RTRI__FN(rtri__batch_bsize)(RTRI_BATCH_VERTS) * sizeof(RTRI__REAL);
    for (i = 0; i < n; i += 64) RTRI__PREFETCH(c + i);
}

/* three consecutive arrays c, c+1, c+2 of a block, lane k */
RTRI__API RTRI__TYPE(rtri_vec3) RTRI__FN(rtri__lane)(const RTRI__REAL *b, size_t c, size_t k)
{
    return RTRI__FN(rtri_vec3)(b[c * RTRI__BLOCK_LANES + k], b[(c + 1) * RTRI__BLOCK_LANES + k],
                               b[(c + 2) * RTRI__BLOCK_LANES + k]);
}

/* ---- the lane operations, one set per backend ----
   A backend defines a vector type RTRI__VEC of RTRI__STEP reals, a mask
   type RTRI__VMASK, and the operations below as RTRI__OP(name); the block
   tests (the lane pass, further down) are written once over them.
     vec:  set(x) load(p: 64-byte aligned) add sub mul div max neg abs
           sign (copysign(1, x))
     mask: gt lt ge le (C's comparisons: false on NaN) and or andnot
           (~a & b)
     a block's mask, type RTRI__ACC: acc_start, acc_put(acc, h, mask of
           the step at lane h), acc_bits (bit k = lane k)
   An AVX-512 backend would be one more such set: __m512 / __m512d with
   __mmask16 / __mmask8 masks, one register per step. */

/* portable: a step is one lane, in plain C, and the block tests' loop over
   the steps is the loop gcc and clang vectorize (SSE2 at -O2 on x86-64).
   The mask of a block is gathered in an array (lanes int for float, double
   for double: what gcc 12 vectorizes for SSE2, which has no 64-bit integer
   compares; see docs/design.md), with "any lane alive" folded in the same
   loop for int and after it for double (the reductions gcc 12 vectorizes);
   the bits are built only when one is, as most blocks have none. */
#if RTRI__DOUBLE
typedef double RTRI__TYPE(rtri__portable_mask_lane);
#else
typedef int RTRI__TYPE(rtri__portable_mask_lane);
#endif
typedef struct RTRI__TYPE(rtri__portable_acc) {
    RTRI__TYPE(rtri__portable_mask_lane) lane[RTRI__BLOCK_LANES], any;
} RTRI__TYPE(rtri__portable_acc);
#define RTRI__VEC RTRI__REAL
#define RTRI__VMASK int /* 0 or 1 */
#define RTRI__ACC RTRI__TYPE(rtri__portable_acc)
#define RTRI__STEP 1
#define RTRI__OP(name) RTRI__FN(rtri__portable_##name)
RTRI__KERNEL RTRI__VEC RTRI__OP(set)(RTRI__REAL x) { return x; }
RTRI__KERNEL RTRI__VEC RTRI__OP(load)(const RTRI__REAL *p) { return *p; }
RTRI__KERNEL RTRI__VEC RTRI__OP(add)(RTRI__VEC a, RTRI__VEC b) { return a + b; }
RTRI__KERNEL RTRI__VEC RTRI__OP(sub)(RTRI__VEC a, RTRI__VEC b) { return a - b; }
RTRI__KERNEL RTRI__VEC RTRI__OP(mul)(RTRI__VEC a, RTRI__VEC b) { return a * b; }
RTRI__KERNEL RTRI__VEC RTRI__OP(div)(RTRI__VEC a, RTRI__VEC b) { return a / b; }
RTRI__KERNEL RTRI__VEC RTRI__OP(max)(RTRI__VEC a, RTRI__VEC b) { return a > b ? a : b; }
RTRI__KERNEL RTRI__VEC RTRI__OP(neg)(RTRI__VEC a) { return -a; }
RTRI__KERNEL RTRI__VEC RTRI__OP(abs)(RTRI__VEC a) { return RTRI__MATH(fabs)(a); }
RTRI__KERNEL RTRI__VEC RTRI__OP(sign)(RTRI__VEC a) { return RTRI__FN(rtri__sign)(a); }
RTRI__KERNEL RTRI__VMASK RTRI__OP(gt)(RTRI__VEC a, RTRI__VEC b) { return a > b; }
RTRI__KERNEL RTRI__VMASK RTRI__OP(lt)(RTRI__VEC a, RTRI__VEC b) { return a < b; }
RTRI__KERNEL RTRI__VMASK RTRI__OP(ge)(RTRI__VEC a, RTRI__VEC b) { return a >= b; }
RTRI__KERNEL RTRI__VMASK RTRI__OP(le)(RTRI__VEC a, RTRI__VEC b) { return a <= b; }
RTRI__KERNEL RTRI__VMASK RTRI__OP(and)(RTRI__VMASK a, RTRI__VMASK b) { return a & b; }
RTRI__KERNEL RTRI__VMASK RTRI__OP(or)(RTRI__VMASK a, RTRI__VMASK b) { return a | b; }
RTRI__KERNEL RTRI__VMASK RTRI__OP(andnot)(RTRI__VMASK a, RTRI__VMASK b) { return (1 - a) & b; }
RTRI__KERNEL void RTRI__OP(acc_start)(RTRI__ACC *acc) { acc->any = 0; }
RTRI__KERNEL void RTRI__OP(acc_put)(RTRI__ACC *acc, size_t h, RTRI__VMASK ok)
{
#if RTRI__DOUBLE
    acc->lane[h] = ok ? 1 : 0;
#else
    acc->lane[h] = ok;
    acc->any |= ok;
#endif
}
RTRI__KERNEL unsigned RTRI__OP(acc_bits)(RTRI__ACC *acc)
{
    unsigned bits = 0;
    int k;
#if RTRI__DOUBLE
    for (k = 0; k < RTRI__BLOCK_LANES; k++) acc->any = acc->lane[k] > acc->any ? acc->lane[k] : acc->any;
#endif
    if (acc->any > 0)
        for (k = 0; k < RTRI__BLOCK_LANES; k++) bits |= RTRI__CAST(unsigned, acc->lane[k] != 0) << k;
    return bits;
}
#include RTRI__SELF
#undef RTRI__VEC
#undef RTRI__VMASK
#undef RTRI__ACC
#undef RTRI__STEP
#undef RTRI__OP

#if defined(RTRI__SIMD_AVX2) || defined(RTRI__SIMD_NEON)
/* simd: a step is two registers, every operation working on both, so their
   independent work interleaves instruction by instruction (measured faster
   than one register's whole test after the other's: docs/design.md) */
#define RTRI__SIMD_REGS 2
#if defined(RTRI__SIMD_AVX2) && RTRI__DOUBLE
typedef __m256d RTRI__TYPE(rtri__simd_reg);
#define RTRI__SIMD_REG_LANES 4
#define RTRI__AVX(op) _mm256_##op##_pd
#elif defined(RTRI__SIMD_AVX2)
typedef __m256 RTRI__TYPE(rtri__simd_reg);
#define RTRI__SIMD_REG_LANES 8
#define RTRI__AVX(op) _mm256_##op##_ps
#elif RTRI__DOUBLE
typedef float64x2_t RTRI__TYPE(rtri__simd_reg);
#define RTRI__SIMD_REG_LANES 2
#define RTRI__NEON(op) op##_f64
#define RTRI__NEON_BITS(op) op##_u64
#define RTRI__NEON_AS_BITS vreinterpretq_u64_f64
#define RTRI__NEON_AS_REAL vreinterpretq_f64_u64
#else
typedef float32x4_t RTRI__TYPE(rtri__simd_reg);
#define RTRI__SIMD_REG_LANES 4
#define RTRI__NEON(op) op##_f32
#define RTRI__NEON_BITS(op) op##_u32
#define RTRI__NEON_AS_BITS vreinterpretq_u32_f32
#define RTRI__NEON_AS_REAL vreinterpretq_f32_u32
#endif
typedef struct RTRI__TYPE(rtri__simd_vec) {
    RTRI__TYPE(rtri__simd_reg) reg[RTRI__SIMD_REGS];
} RTRI__TYPE(rtri__simd_vec);
#define RTRI__VEC RTRI__TYPE(rtri__simd_vec)
#define RTRI__VMASK RTRI__TYPE(rtri__simd_vec) /* lanes of all ones or zeros */
#define RTRI__STEP (RTRI__SIMD_REGS * RTRI__SIMD_REG_LANES)
#define RTRI__OP(name) RTRI__FN(rtri__simd_##name)
#if defined(RTRI__SIMD_AVX2)
#define RTRI__SIMD_SET(x) RTRI__AVX(set1)(x)
#define RTRI__SIMD_LOAD(p) RTRI__AVX(load)(p)
#define RTRI__SIMD_ADD(a, b) RTRI__AVX(add)(a, b)
#define RTRI__SIMD_SUB(a, b) RTRI__AVX(sub)(a, b)
#define RTRI__SIMD_MUL(a, b) RTRI__AVX(mul)(a, b)
#define RTRI__SIMD_DIV(a, b) RTRI__AVX(div)(a, b)
#define RTRI__SIMD_MAX(a, b) RTRI__AVX(max)(a, b) /* a > b ? a : b */
#define RTRI__SIMD_AND(a, b) RTRI__AVX(and)(a, b)
#define RTRI__SIMD_OR(a, b) RTRI__AVX(or)(a, b)
#define RTRI__SIMD_XOR(a, b) RTRI__AVX(xor)(a, b)
#define RTRI__SIMD_ANDNOT(a, b) RTRI__AVX(andnot)(a, b) /* ~a & b */
/* ordered, quiet: false when either side is NaN, as C's comparisons are */
#define RTRI__SIMD_GT(a, b) RTRI__AVX(cmp)(a, b, _CMP_GT_OQ)
#define RTRI__SIMD_LT(a, b) RTRI__AVX(cmp)(a, b, _CMP_LT_OQ)
#define RTRI__SIMD_GE(a, b) RTRI__AVX(cmp)(a, b, _CMP_GE_OQ)
#define RTRI__SIMD_LE(a, b) RTRI__AVX(cmp)(a, b, _CMP_LE_OQ)
#define RTRI__SIMD_BITS(a) RTRI__CAST(unsigned, RTRI__AVX(movemask)(a))
#else
/* NEON: no vfmaq or vmlaq, so the lanes multiply and add as separately
   rounded operations, like the scalar routines; bitwise logic on integer
   vectors, through reinterprets */
#define RTRI__SIMD_SET(x) RTRI__NEON(vdupq_n)(x)
#define RTRI__SIMD_LOAD(p) RTRI__NEON(vld1q)(p)
#define RTRI__SIMD_ADD(a, b) RTRI__NEON(vaddq)(a, b)
#define RTRI__SIMD_SUB(a, b) RTRI__NEON(vsubq)(a, b)
#define RTRI__SIMD_MUL(a, b) RTRI__NEON(vmulq)(a, b)
#define RTRI__SIMD_DIV(a, b) RTRI__NEON(vdivq)(a, b)
/* NaN-propagating, where AVX2 returns b: the watertight filter is
   conservative either way (a NaN bound fails every comparison) */
#define RTRI__SIMD_MAX(a, b) RTRI__NEON(vmaxq)(a, b)
#define RTRI__NEON_LOGIC(op, a, b)                                            \
    RTRI__NEON_AS_REAL(RTRI__NEON_BITS(op)(RTRI__NEON_AS_BITS(a), RTRI__NEON_AS_BITS(b)))
#define RTRI__SIMD_AND(a, b) RTRI__NEON_LOGIC(vandq, a, b)
#define RTRI__SIMD_OR(a, b) RTRI__NEON_LOGIC(vorrq, a, b)
#define RTRI__SIMD_XOR(a, b) RTRI__NEON_LOGIC(veorq, a, b)
#define RTRI__SIMD_ANDNOT(a, b) RTRI__NEON_LOGIC(vbicq, b, a) /* vbicq(x, y) = x & ~y */
/* FCMGT, FCMGE and their swapped forms: false when either side is NaN */
#define RTRI__SIMD_GT(a, b) RTRI__NEON_AS_REAL(RTRI__NEON(vcgtq)(a, b))
#define RTRI__SIMD_LT(a, b) RTRI__NEON_AS_REAL(RTRI__NEON(vcltq)(a, b))
#define RTRI__SIMD_GE(a, b) RTRI__NEON_AS_REAL(RTRI__NEON(vcgeq)(a, b))
#define RTRI__SIMD_LE(a, b) RTRI__NEON_AS_REAL(RTRI__NEON(vcleq)(a, b))
/* movemask: keep bit k of lane k, add across */
RTRI__KERNEL unsigned RTRI__FN(rtri__neon_bits)(RTRI__TYPE(rtri__simd_reg) m)
{
#if RTRI__DOUBLE
    static const uint64_t bit[2] = {1, 2};
    return RTRI__CAST(unsigned, vaddvq_u64(vandq_u64(RTRI__NEON_AS_BITS(m), vld1q_u64(bit))));
#else
    static const uint32_t bit[4] = {1, 2, 4, 8};
    return vaddvq_u32(vandq_u32(RTRI__NEON_AS_BITS(m), vld1q_u32(bit))); /* uint32_t: no cast (-Wuseless-cast) */
#endif
}
#define RTRI__SIMD_BITS(a) RTRI__FN(rtri__neon_bits)(a)
#endif
RTRI__KERNEL RTRI__VEC RTRI__OP(set)(RTRI__REAL x)
{
    RTRI__VEC o;
    int i;
    for (i = 0; i < RTRI__SIMD_REGS; i++) o.reg[i] = RTRI__SIMD_SET(x);
    return o;
}
RTRI__KERNEL RTRI__VEC RTRI__OP(load)(const RTRI__REAL *p)
{
    RTRI__VEC o;
    int i;
    for (i = 0; i < RTRI__SIMD_REGS; i++) o.reg[i] = RTRI__SIMD_LOAD(p + i * RTRI__SIMD_REG_LANES);
    return o;
}
RTRI__KERNEL RTRI__VEC RTRI__OP(add)(RTRI__VEC a, RTRI__VEC b)
{
    RTRI__VEC o;
    int i;
    for (i = 0; i < RTRI__SIMD_REGS; i++) o.reg[i] = RTRI__SIMD_ADD(a.reg[i], b.reg[i]);
    return o;
}
RTRI__KERNEL RTRI__VEC RTRI__OP(sub)(RTRI__VEC a, RTRI__VEC b)
{
    RTRI__VEC o;
    int i;
    for (i = 0; i < RTRI__SIMD_REGS; i++) o.reg[i] = RTRI__SIMD_SUB(a.reg[i], b.reg[i]);
    return o;
}
RTRI__KERNEL RTRI__VEC RTRI__OP(mul)(RTRI__VEC a, RTRI__VEC b)
{
    RTRI__VEC o;
    int i;
    for (i = 0; i < RTRI__SIMD_REGS; i++) o.reg[i] = RTRI__SIMD_MUL(a.reg[i], b.reg[i]);
    return o;
}
RTRI__KERNEL RTRI__VEC RTRI__OP(div)(RTRI__VEC a, RTRI__VEC b)
{
    RTRI__VEC o;
    int i;
    for (i = 0; i < RTRI__SIMD_REGS; i++) o.reg[i] = RTRI__SIMD_DIV(a.reg[i], b.reg[i]);
    return o;
}
RTRI__KERNEL RTRI__VEC RTRI__OP(max)(RTRI__VEC a, RTRI__VEC b)
{
    RTRI__VEC o;
    int i;
    for (i = 0; i < RTRI__SIMD_REGS; i++) o.reg[i] = RTRI__SIMD_MAX(a.reg[i], b.reg[i]);
    return o;
}
RTRI__KERNEL RTRI__VMASK RTRI__OP(gt)(RTRI__VEC a, RTRI__VEC b)
{
    RTRI__VEC o;
    int i;
    for (i = 0; i < RTRI__SIMD_REGS; i++) o.reg[i] = RTRI__SIMD_GT(a.reg[i], b.reg[i]);
    return o;
}
RTRI__KERNEL RTRI__VMASK RTRI__OP(lt)(RTRI__VEC a, RTRI__VEC b)
{
    RTRI__VEC o;
    int i;
    for (i = 0; i < RTRI__SIMD_REGS; i++) o.reg[i] = RTRI__SIMD_LT(a.reg[i], b.reg[i]);
    return o;
}
RTRI__KERNEL RTRI__VMASK RTRI__OP(ge)(RTRI__VEC a, RTRI__VEC b)
{
    RTRI__VEC o;
    int i;
    for (i = 0; i < RTRI__SIMD_REGS; i++) o.reg[i] = RTRI__SIMD_GE(a.reg[i], b.reg[i]);
    return o;
}
RTRI__KERNEL RTRI__VMASK RTRI__OP(le)(RTRI__VEC a, RTRI__VEC b)
{
    RTRI__VEC o;
    int i;
    for (i = 0; i < RTRI__SIMD_REGS; i++) o.reg[i] = RTRI__SIMD_LE(a.reg[i], b.reg[i]);
    return o;
}
RTRI__KERNEL RTRI__VMASK RTRI__OP(and)(RTRI__VMASK a, RTRI__VMASK b)
{
    RTRI__VEC o;
    int i;
    for (i = 0; i < RTRI__SIMD_REGS; i++) o.reg[i] = RTRI__SIMD_AND(a.reg[i], b.reg[i]);
    return o;
}
RTRI__KERNEL RTRI__VMASK RTRI__OP(or)(RTRI__VMASK a, RTRI__VMASK b)
{
    RTRI__VEC o;
    int i;
    for (i = 0; i < RTRI__SIMD_REGS; i++) o.reg[i] = RTRI__SIMD_OR(a.reg[i], b.reg[i]);
    return o;
}
RTRI__KERNEL RTRI__VMASK RTRI__OP(andnot)(RTRI__VMASK a, RTRI__VMASK b)
{
    RTRI__VEC o;
    int i;
    for (i = 0; i < RTRI__SIMD_REGS; i++) o.reg[i] = RTRI__SIMD_ANDNOT(a.reg[i], b.reg[i]);
    return o;
}
/* the sign bit: -x, |x| and copysign(1, x) as bit operations */
RTRI__KERNEL RTRI__VEC RTRI__OP(neg)(RTRI__VEC a)
{
    RTRI__VEC o;
    int i;
    for (i = 0; i < RTRI__SIMD_REGS; i++) o.reg[i] = RTRI__SIMD_XOR(a.reg[i], RTRI__SIMD_SET(RTRI__TO_REAL(-0.0)));
    return o;
}
RTRI__KERNEL RTRI__VEC RTRI__OP(abs)(RTRI__VEC a)
{
    RTRI__VEC o;
    int i;
    for (i = 0; i < RTRI__SIMD_REGS; i++) o.reg[i] = RTRI__SIMD_ANDNOT(RTRI__SIMD_SET(RTRI__TO_REAL(-0.0)), a.reg[i]);
    return o;
}
RTRI__KERNEL RTRI__VEC RTRI__OP(sign)(RTRI__VEC a)
{
    RTRI__VEC o;
    int i;
    for (i = 0; i < RTRI__SIMD_REGS; i++)
        o.reg[i] = RTRI__SIMD_OR(RTRI__SIMD_AND(a.reg[i], RTRI__SIMD_SET(RTRI__TO_REAL(-0.0))), RTRI__SIMD_SET(1));
    return o;
}
/* a block's mask, bit k = lane k, gathered step by step */
typedef struct RTRI__TYPE(rtri__simd_acc) {
    unsigned bits;
} RTRI__TYPE(rtri__simd_acc);
#define RTRI__ACC RTRI__TYPE(rtri__simd_acc)
RTRI__KERNEL void RTRI__OP(acc_start)(RTRI__ACC *acc) { acc->bits = 0; }
RTRI__KERNEL void RTRI__OP(acc_put)(RTRI__ACC *acc, size_t h, RTRI__VMASK ok)
{
    int i;
    for (i = 0; i < RTRI__SIMD_REGS; i++)
        acc->bits |= RTRI__SIMD_BITS(ok.reg[i]) << (h + RTRI__CAST(size_t, i * RTRI__SIMD_REG_LANES));
}
RTRI__KERNEL unsigned RTRI__OP(acc_bits)(RTRI__ACC *acc) { return acc->bits; }
#include RTRI__SELF
#undef RTRI__VEC
#undef RTRI__VMASK
#undef RTRI__ACC
#undef RTRI__STEP
#undef RTRI__OP
#undef RTRI__SIMD_REGS
#undef RTRI__SIMD_REG_LANES
#undef RTRI__AVX
#undef RTRI__NEON
#undef RTRI__NEON_BITS
#undef RTRI__NEON_AS_BITS
#undef RTRI__NEON_AS_REAL
#undef RTRI__NEON_LOGIC
#undef RTRI__SIMD_SET
#undef RTRI__SIMD_LOAD
#undef RTRI__SIMD_ADD
#undef RTRI__SIMD_SUB
#undef RTRI__SIMD_MUL
#undef RTRI__SIMD_DIV
#undef RTRI__SIMD_MAX
#undef RTRI__SIMD_AND
#undef RTRI__SIMD_OR
#undef RTRI__SIMD_XOR
#undef RTRI__SIMD_ANDNOT
#undef RTRI__SIMD_GT
#undef RTRI__SIMD_LT
#undef RTRI__SIMD_GE
#undef RTRI__SIMD_LE
#undef RTRI__SIMD_BITS
/* the queries use the explicit lanes */
#define RTRI__BLOCK_MASK(name) RTRI__FN(rtri__simd_mask_##name)
#else
#define RTRI__BLOCK_MASK(name) RTRI__FN(rtri__portable_mask_##name)
#endif

/* the result of a query: the best hit, if any, to the caller */
RTRI__API int RTRI__FN(rtri__batch_end)(int found, unsigned flags,
                                        const RTRI__TYPE(rtri_hit) *best, size_t besti,
                                        RTRI__TYPE(rtri_hit) *hit, size_t *index)
{
    if (!found) return 0;
    hit->t = best->t;
    hit->front = best->front;
    if (!(flags & RTRI_NO_UV)) {
        hit->u = best->u;
        hit->v = best->v;
    }
    if (index) *index = besti;
    return 1;
}

/* the scalar plane test on lane k of a PLANE block */
RTRI__API int RTRI__FN(rtri__plane_lane)(const RTRI__TYPE(rtri_ray) *ray, const RTRI__REAL *b,
                                         size_t k, unsigned cull, RTRI__TYPE(rtri_hit) *h)
{
    RTRI__TYPE(rtri_plane) tri;
    tri.n = RTRI__FN(rtri__lane)(b, 0, k);
    tri.a = RTRI__FN(rtri__lane)(b, 3, k);
    tri.n1 = RTRI__FN(rtri__lane)(b, 6, k);
    tri.n2 = RTRI__FN(rtri__lane)(b, 9, k);
    return RTRI__FN(rtri_plane)(ray, &tri, cull, h);
}

/* The three queries share one block walk: per block, the lane mask of the
   method (bit k: lane k may hit), then each set lane in index order tested
   by the scalar routine, exactly as the loop  if (hit) ray.tmax = h.t
   would.  method: 0 Moller, 1 plane, 2 watertight (a constant after
   inlining, as are cb and cf, the culling flags, so each public query gets
   its own kernel without branches on them). */
RTRI__KERNEL int RTRI__FN(rtri__batch_scan)(const RTRI__TYPE(rtri_batch) *set,
                                            const RTRI__TYPE(rtri_ray) *ray0, unsigned flags,
                                            RTRI__TYPE(rtri_hit) *hit, size_t *index,
                                            int method, int cb, int cf)
{
    const unsigned cull = flags & (RTRI_CULL_BACK | RTRI_CULL_FRONT);
    const unsigned kind = method == 1 ? RTRI_BATCH_PLANE : RTRI_BATCH_VERTS;
    const size_t bsize = RTRI__FN(rtri__batch_bsize)(kind);
    RTRI__TYPE(rtri_ray) ray;
    RTRI__TYPE(rtri__wtray) r;
    RTRI__TYPE(rtri_hit) h, best;
    size_t bl, k, besti = 0, ox = 0, oy = 0, oz = 0;
    int found = 0;
    if (!set || !ray0 || !hit || set->kind != kind) return 0;
    ray = *ray0;
    best.t = best.u = best.v = 0;
    best.front = 0;
    if (method == 2) {
        if (!RTRI__FN(rtri__wt_setup)(&r, &ray)) return 0;
        if (!RTRI__FN(rtri__finite3)(ray.org)) return 0; /* a miss in the scalar too */
        ox = RTRI__CAST(size_t, r.kx) * RTRI__BLOCK_LANES;
        oy = RTRI__CAST(size_t, r.ky) * RTRI__BLOCK_LANES;
        oz = RTRI__CAST(size_t, r.kz) * RTRI__BLOCK_LANES;
    }
    for (bl = 0; bl < set->nblocks; bl++) {
        const RTRI__REAL *b = set->blocks + bl * bsize;
        unsigned mask;
        if (method != 1 && bl + RTRI__PREFETCH_AHEAD < set->nblocks)
            RTRI__FN(rtri__prefetch)(b + RTRI__PREFETCH_AHEAD * bsize);
        if (method == 0)
            mask = RTRI__BLOCK_MASK(moller)(b, &ray, cb, cf);
        else if (method == 1)
            mask = RTRI__BLOCK_MASK(plane)(b, &ray, cb, cf);
        else
            mask = RTRI__BLOCK_MASK(wt)(b, &r, ox, oy, oz);
        if (!mask) continue;
        for (k = 0; k < RTRI__BLOCK_LANES; k++) {
            size_t i = bl * RTRI__BLOCK_LANES + k;
            int ok;
            if (!((mask >> k) & 1u) || i >= set->count) continue;
            if (method == 0)
                ok = RTRI__FN(rtri_moller)(&ray, RTRI__FN(rtri__lane)(b, 0, k),
                                           RTRI__FN(rtri__lane)(b, 3, k),
                                           RTRI__FN(rtri__lane)(b, 6, k), cull, &h);
            else if (method == 1)
                ok = RTRI__FN(rtri__plane_lane)(&ray, b, k, cull, &h);
            else
                ok = RTRI__FN(rtri__wt_test)(&r, &ray, RTRI__FN(rtri__lane)(b, 0, k),
                                             RTRI__FN(rtri__lane)(b, 3, k),
                                             RTRI__FN(rtri__lane)(b, 6, k), cull, &h);
            if (!ok) continue;
            found = 1;
            best = h;
            besti = i;
            if (flags & RTRI_ANY_HIT)
                return RTRI__FN(rtri__batch_end)(found, flags, &best, besti, hit, index);
            ray.tmax = h.t;
        }
    }
    return RTRI__FN(rtri__batch_end)(found, flags, &best, besti, hit, index);
}

/* without culling (the usual case: no culling code at all) or with it,
   whether the caller's flags are constant or not */
RTRI__KERNEL int RTRI__FN(rtri__batch_query)(const RTRI__TYPE(rtri_batch) *set,
                                             const RTRI__TYPE(rtri_ray) *ray, unsigned flags,
                                             RTRI__TYPE(rtri_hit) *hit, size_t *index, int method)
{
    if (!(flags & (RTRI_CULL_BACK | RTRI_CULL_FRONT)))
        return RTRI__FN(rtri__batch_scan)(set, ray, flags, hit, index, method, 0, 0);
    return RTRI__FN(rtri__batch_scan)(set, ray, flags, hit, index, method,
                                      (flags & RTRI_CULL_BACK) != 0, (flags & RTRI_CULL_FRONT) != 0);
}

RTRI__API int RTRI__FN(rtri_batch_moller)(const RTRI__TYPE(rtri_batch) *set,
                                          const RTRI__TYPE(rtri_ray) *ray, unsigned flags,
                                          RTRI__TYPE(rtri_hit) *hit, size_t *index)
{
    return RTRI__FN(rtri__batch_query)(set, ray, flags, hit, index, 0);
}

RTRI__API int RTRI__FN(rtri_batch_plane)(const RTRI__TYPE(rtri_batch) *set,
                                         const RTRI__TYPE(rtri_ray) *ray, unsigned flags,
                                         RTRI__TYPE(rtri_hit) *hit, size_t *index)
{
    return RTRI__FN(rtri__batch_query)(set, ray, flags, hit, index, 1);
}

/* the watertight filter ignores the culling flags (the scalar test applies them) */
RTRI__API int RTRI__FN(rtri_batch_watertight)(const RTRI__TYPE(rtri_batch) *set,
                                              const RTRI__TYPE(rtri_ray) *ray, unsigned flags,
                                              RTRI__TYPE(rtri_hit) *hit, size_t *index)
{
    return RTRI__FN(rtri__batch_scan)(set, ray, flags, hit, index, 2, 0, 0);
}
#undef RTRI__BLOCK_MASK
#endif /* RTRI_NO_BATCH */

/* ---------------- C++: GLM overloads ---------------- */
#if defined(RTRI_HAS_GLM)
namespace rtri {
template <glm::qualifier Q>
inline RTRI__TYPE(rtri_vec3) vec(const glm::vec<3, RTRI__REAL, Q> &v)
{
    return RTRI__FN(rtri_vec3)(v.x, v.y, v.z);
}
inline glm::vec<3, RTRI__REAL, glm::defaultp> to_glm(const RTRI__TYPE(rtri_vec3) &v)
{
    return glm::vec<3, RTRI__REAL, glm::defaultp>(v.x, v.y, v.z);
}
template <glm::qualifier Q>
inline RTRI__TYPE(rtri_ray) make_ray(const glm::vec<3, RTRI__REAL, Q> &org,
                                     const glm::vec<3, RTRI__REAL, Q> &dir, RTRI__REAL tmin = 0,
                                     RTRI__REAL tmax = RTRI__REAL_INF)
{
    RTRI__TYPE(rtri_ray) r = RTRI__FN(rtri_ray)(vec(org), vec(dir));
    r.tmin = tmin;
    r.tmax = tmax;
    return r;
}
template <glm::qualifier Q>
inline bool moller(const RTRI__TYPE(rtri_ray) &ray, const glm::vec<3, RTRI__REAL, Q> &v0,
                   const glm::vec<3, RTRI__REAL, Q> &v1, const glm::vec<3, RTRI__REAL, Q> &v2,
                   RTRI__TYPE(rtri_hit) &hit, unsigned flags = 0)
{
    return RTRI__FN(rtri_moller)(&ray, vec(v0), vec(v1), vec(v2), flags, &hit) != 0;
}
template <glm::qualifier Q>
inline bool watertight(const RTRI__TYPE(rtri_ray) &ray, const glm::vec<3, RTRI__REAL, Q> &v0,
                       const glm::vec<3, RTRI__REAL, Q> &v1, const glm::vec<3, RTRI__REAL, Q> &v2,
                       RTRI__TYPE(rtri_hit) &hit, unsigned flags = 0)
{
    return RTRI__FN(rtri_watertight)(&ray, vec(v0), vec(v1), vec(v2), flags, &hit) != 0;
}
template <glm::qualifier Q>
inline bool plane_prepare(RTRI__TYPE(rtri_plane) &tri, const glm::vec<3, RTRI__REAL, Q> &v0,
                          const glm::vec<3, RTRI__REAL, Q> &v1, const glm::vec<3, RTRI__REAL, Q> &v2)
{
    return RTRI__FN(rtri_plane_prepare)(&tri, vec(v0), vec(v1), vec(v2)) != 0;
}
inline bool plane(const RTRI__TYPE(rtri_ray) &ray, const RTRI__TYPE(rtri_plane) &tri,
                  RTRI__TYPE(rtri_hit) &hit, unsigned flags = 0)
{
    return RTRI__FN(rtri_plane)(&ray, &tri, flags, &hit) != 0;
}
inline glm::vec<3, RTRI__REAL, glm::defaultp> hit_point(const RTRI__TYPE(rtri_ray) &ray,
                                                        const RTRI__TYPE(rtri_hit) &hit)
{
    return to_glm(RTRI__FN(rtri_hit_point)(&ray, &hit));
}
inline RTRI__REAL hit_distance(const RTRI__TYPE(rtri_ray) &ray, const RTRI__TYPE(rtri_hit) &hit)
{
    return RTRI__FN(rtri_hit_distance)(&ray, &hit);
}
} /* namespace rtri */
#endif /* RTRI_HAS_GLM */

#else
/* ====== the block tests of one precision over one lane backend:
   RTRI__VEC, RTRI__VMASK, RTRI__ACC, RTRI__STEP, RTRI__OP(name) ====== */

/* (ax*bx + ay*by) + az*bz, as rtri__dot */
RTRI__KERNEL RTRI__VEC RTRI__OP(dot)(RTRI__VEC ax, RTRI__VEC ay, RTRI__VEC az, RTRI__VEC bx,
                                     RTRI__VEC by, RTRI__VEC bz)
{
    return RTRI__OP(add)(RTRI__OP(add)(RTRI__OP(mul)(ax, bx), RTRI__OP(mul)(ay, by)),
                         RTRI__OP(mul)(az, bz));
}

/* drops back faces if cb, front faces if cf */
RTRI__KERNEL RTRI__VMASK RTRI__OP(cull)(RTRI__VMASK ok, RTRI__VMASK front, int cb, int cf)
{
    if (cb) ok = RTRI__OP(and)(ok, front);
    if (cf) ok = RTRI__OP(andnot)(front, ok);
    return ok;
}

/* rtri_moller's combined test, operation for operation, on a VERTS block:
   a lane and the scalar routine agree to the bit under the same flags */
RTRI__KERNEL unsigned RTRI__OP(mask_moller)(const RTRI__REAL *b, const RTRI__TYPE(rtri_ray) *ray,
                                            int cb, int cf)
{
    const size_t w = RTRI__BLOCK_LANES;
    const RTRI__VEC ox = RTRI__OP(set)(ray->org.x), oy = RTRI__OP(set)(ray->org.y);
    const RTRI__VEC oz = RTRI__OP(set)(ray->org.z), dx = RTRI__OP(set)(ray->dir.x);
    const RTRI__VEC dy = RTRI__OP(set)(ray->dir.y), dz = RTRI__OP(set)(ray->dir.z);
    const RTRI__VEC zero = RTRI__OP(set)(0), big = RTRI__OP(set)(RTRI__REAL_MAX);
    const RTRI__VEC tmin = RTRI__OP(set)(ray->tmin), tmax = RTRI__OP(set)(ray->tmax);
    RTRI__ACC acc;
    size_t h;
    RTRI__OP(acc_start)(&acc);
    for (h = 0; h < w; h += RTRI__STEP) {
        const RTRI__REAL *c = b + h;
        RTRI__VEC v0x = RTRI__OP(load)(c), v0y = RTRI__OP(load)(c + w);
        RTRI__VEC v0z = RTRI__OP(load)(c + 2 * w);
        RTRI__VEC e1x = RTRI__OP(sub)(RTRI__OP(load)(c + 3 * w), v0x);
        RTRI__VEC e1y = RTRI__OP(sub)(RTRI__OP(load)(c + 4 * w), v0y);
        RTRI__VEC e1z = RTRI__OP(sub)(RTRI__OP(load)(c + 5 * w), v0z);
        RTRI__VEC e2x = RTRI__OP(sub)(RTRI__OP(load)(c + 6 * w), v0x);
        RTRI__VEC e2y = RTRI__OP(sub)(RTRI__OP(load)(c + 7 * w), v0y);
        RTRI__VEC e2z = RTRI__OP(sub)(RTRI__OP(load)(c + 8 * w), v0z);
        /* p = dir x e2, s = org - v0, q = s x e1 */
        RTRI__VEC px = RTRI__OP(sub)(RTRI__OP(mul)(dy, e2z), RTRI__OP(mul)(dz, e2y));
        RTRI__VEC py = RTRI__OP(sub)(RTRI__OP(mul)(dz, e2x), RTRI__OP(mul)(dx, e2z));
        RTRI__VEC pz = RTRI__OP(sub)(RTRI__OP(mul)(dx, e2y), RTRI__OP(mul)(dy, e2x));
        RTRI__VEC sx = RTRI__OP(sub)(ox, v0x), sy = RTRI__OP(sub)(oy, v0y);
        RTRI__VEC sz = RTRI__OP(sub)(oz, v0z);
        RTRI__VEC qx = RTRI__OP(sub)(RTRI__OP(mul)(sy, e1z), RTRI__OP(mul)(sz, e1y));
        RTRI__VEC qy = RTRI__OP(sub)(RTRI__OP(mul)(sz, e1x), RTRI__OP(mul)(sx, e1z));
        RTRI__VEC qz = RTRI__OP(sub)(RTRI__OP(mul)(sx, e1y), RTRI__OP(mul)(sy, e1x));
        RTRI__VEC det = RTRI__OP(dot)(e1x, e1y, e1z, px, py, pz);
        RTRI__VEC sgn = RTRI__OP(sign)(det), adet = RTRI__OP(abs)(det);
        RTRI__VEC u = RTRI__OP(mul)(sgn, RTRI__OP(dot)(sx, sy, sz, px, py, pz));
        RTRI__VEC v = RTRI__OP(mul)(sgn, RTRI__OP(dot)(dx, dy, dz, qx, qy, qz));
        RTRI__VEC tn = RTRI__OP(mul)(sgn, RTRI__OP(dot)(e2x, e2y, e2z, qx, qy, qz));
        RTRI__VMASK ok = RTRI__OP(and)(RTRI__OP(gt)(adet, zero), RTRI__OP(le)(adet, big));
        ok = RTRI__OP(and)(ok, RTRI__OP(ge)(u, zero));
        ok = RTRI__OP(and)(ok, RTRI__OP(ge)(v, zero));
        ok = RTRI__OP(and)(ok, RTRI__OP(le)(RTRI__OP(add)(u, v), adet));
        ok = RTRI__OP(and)(ok, RTRI__OP(gt)(tn, RTRI__OP(mul)(tmin, adet)));
        ok = RTRI__OP(and)(ok, RTRI__OP(lt)(tn, RTRI__OP(mul)(tmax, adet)));
        ok = RTRI__OP(cull)(ok, RTRI__OP(gt)(det, zero), cb, cf);
        RTRI__OP(acc_put)(&acc, h, ok);
    }
    return RTRI__OP(acc_bits)(&acc);
}

/* rtri_plane's arithmetic, operation for operation, on a PLANE block */
RTRI__KERNEL unsigned RTRI__OP(mask_plane)(const RTRI__REAL *b, const RTRI__TYPE(rtri_ray) *ray,
                                           int cb, int cf)
{
    const size_t w = RTRI__BLOCK_LANES;
    const RTRI__VEC ox = RTRI__OP(set)(ray->org.x), oy = RTRI__OP(set)(ray->org.y);
    const RTRI__VEC oz = RTRI__OP(set)(ray->org.z), dx = RTRI__OP(set)(ray->dir.x);
    const RTRI__VEC dy = RTRI__OP(set)(ray->dir.y), dz = RTRI__OP(set)(ray->dir.z);
    const RTRI__VEC zero = RTRI__OP(set)(0), one = RTRI__OP(set)(1);
    const RTRI__VEC tmin = RTRI__OP(set)(ray->tmin), tmax = RTRI__OP(set)(ray->tmax);
    RTRI__ACC acc;
    size_t h;
    RTRI__OP(acc_start)(&acc);
    for (h = 0; h < w; h += RTRI__STEP) {
        const RTRI__REAL *c = b + h;
        RTRI__VEC nx = RTRI__OP(load)(c), ny = RTRI__OP(load)(c + w);
        RTRI__VEC nz = RTRI__OP(load)(c + 2 * w);
        RTRI__VEC qx = RTRI__OP(sub)(RTRI__OP(load)(c + 3 * w), ox);
        RTRI__VEC qy = RTRI__OP(sub)(RTRI__OP(load)(c + 4 * w), oy);
        RTRI__VEC qz = RTRI__OP(sub)(RTRI__OP(load)(c + 5 * w), oz);
        RTRI__VEC num = RTRI__OP(dot)(nx, ny, nz, qx, qy, qz);
        RTRI__VEC det = RTRI__OP(dot)(nx, ny, nz, dx, dy, dz);
        RTRI__VEC t = RTRI__OP(div)(num, det);
        RTRI__VEC px = RTRI__OP(sub)(RTRI__OP(mul)(t, dx), qx);
        RTRI__VEC py = RTRI__OP(sub)(RTRI__OP(mul)(t, dy), qy);
        RTRI__VEC pz = RTRI__OP(sub)(RTRI__OP(mul)(t, dz), qz);
        RTRI__VEC u = RTRI__OP(dot)(RTRI__OP(load)(c + 6 * w), RTRI__OP(load)(c + 7 * w),
                                    RTRI__OP(load)(c + 8 * w), px, py, pz);
        RTRI__VEC v = RTRI__OP(dot)(RTRI__OP(load)(c + 9 * w), RTRI__OP(load)(c + 10 * w),
                                    RTRI__OP(load)(c + 11 * w), px, py, pz);
        RTRI__VMASK ok = RTRI__OP(and)(RTRI__OP(gt)(t, tmin), RTRI__OP(lt)(t, tmax));
        ok = RTRI__OP(and)(ok, RTRI__OP(ge)(u, zero));
        ok = RTRI__OP(and)(ok, RTRI__OP(ge)(v, zero));
        ok = RTRI__OP(and)(ok, RTRI__OP(le)(RTRI__OP(add)(u, v), one));
        ok = RTRI__OP(cull)(ok, RTRI__OP(lt)(det, zero), cb, cf);
        RTRI__OP(acc_put)(&acc, h, ok);
    }
    return RTRI__OP(acc_bits)(&acc);
}

/* the ray of the watertight filter, broadcast */
typedef struct {
    RTRI__VEC ox, oy, oz; /* origin, permuted */
    RTRI__VEC sx, sy;     /* shear */
} RTRI__OP(wt_lanes_ray);

/* one vertex of the watertight filter, at p in its block: a, b, c = vertex
   - origin, the sheared x = a - sx c, y = b - sy c, and max |a|, |b|, |c|
   folded into *mm in that order (or starting it, if first: a constant, the
   branch compiles away) */
RTRI__KERNEL void RTRI__OP(wt_vertex)(const RTRI__REAL *p, size_t ox, size_t oy, size_t oz,
                                      const RTRI__OP(wt_lanes_ray) *r, int first, RTRI__VEC *x,
                                      RTRI__VEC *y, RTRI__VEC *mm)
{
    RTRI__VEC a = RTRI__OP(sub)(RTRI__OP(load)(p + ox), r->ox);
    RTRI__VEC b = RTRI__OP(sub)(RTRI__OP(load)(p + oy), r->oy);
    RTRI__VEC c = RTRI__OP(sub)(RTRI__OP(load)(p + oz), r->oz);
    *x = RTRI__OP(sub)(a, RTRI__OP(mul)(r->sx, c));
    *y = RTRI__OP(sub)(b, RTRI__OP(mul)(r->sy, c));
    a = RTRI__OP(abs)(a);
    *mm = first ? a : RTRI__OP(max)(*mm, a);
    *mm = RTRI__OP(max)(*mm, RTRI__OP(abs)(b));
    *mm = RTRI__OP(max)(*mm, RTRI__OP(abs)(c));
}

/* Watertight lane filter on a VERTS block, proved conservative: it rejects
   a triangle only when two edge functions certainly have opposite signs in
   rtri__wt_test.  a, b, c (vertex - origin) are single subtractions, so
   lane and scalar agree on them; let m = max |a|,|b|,|c|, u the unit
   roundoff, |sx|, |sy| <= 1 + 2u.  x = a - sx c is within 3.01 u m of
   exact, fused or not, so lane and scalar x differ by <= 6.02 u m,
   |x| <= 2.01 m.  The scalar edge (exact sign) and the lane's exact edge
   differ by <= 2*2*2.01m*6.02um = 48.5 u m^2; the lane's rounded edge adds
   <= 16.3 u m^2: 64.8 u m^2 < 80 u m^2 = the bound (16 subnormal steps
   cover products that underflow; m^2 overflowing makes the bound inf; a
   NaN makes its edges uncertain).  Survivors go to the exact scalar test.
   ox, oy, oz: the offsets of the kx, ky, kz coordinate arrays in a block
   (k * RTRI__BLOCK_LANES).  Vertex by vertex: fewer registers spilled. */
RTRI__KERNEL unsigned RTRI__OP(mask_wt)(const RTRI__REAL *b, const RTRI__TYPE(rtri__wtray) *wr,
                                        size_t ox, size_t oy, size_t oz)
{
    const size_t w = RTRI__BLOCK_LANES;
    const RTRI__VEC gam = RTRI__OP(set)(RTRI__TO_REAL(80.0 * RTRI__UNIT_ROUNDOFF));
    const RTRI__VEC tiny = RTRI__OP(set)(16 * RTRI__REAL_TINY);
    const RTRI__VMASK all = RTRI__OP(le)(gam, gam);
    RTRI__OP(wt_lanes_ray) r;
    RTRI__ACC acc;
    size_t h;
    RTRI__OP(acc_start)(&acc);
    r.ox = RTRI__OP(set)(wr->ox);
    r.oy = RTRI__OP(set)(wr->oy);
    r.oz = RTRI__OP(set)(wr->oz);
    r.sx = RTRI__OP(set)(wr->sx);
    r.sy = RTRI__OP(set)(wr->sy);
    for (h = 0; h < w; h += RTRI__STEP) {
        const RTRI__REAL *c = b + h;
        RTRI__VEC x0, y0, x1, y1, x2, y2, e0, e1, e2, mm, bound, nbound;
        RTRI__VMASK pos, neg;
        RTRI__OP(wt_vertex)(c, ox, oy, oz, &r, 1, &x0, &y0, &mm);
        RTRI__OP(wt_vertex)(c + 3 * w, ox, oy, oz, &r, 0, &x1, &y1, &mm);
        RTRI__OP(wt_vertex)(c + 6 * w, ox, oy, oz, &r, 0, &x2, &y2, &mm);
        e0 = RTRI__OP(sub)(RTRI__OP(mul)(x2, y1), RTRI__OP(mul)(y2, x1));
        e1 = RTRI__OP(sub)(RTRI__OP(mul)(x0, y2), RTRI__OP(mul)(y0, x2));
        e2 = RTRI__OP(sub)(RTRI__OP(mul)(x1, y0), RTRI__OP(mul)(y1, x0));
        bound = RTRI__OP(add)(RTRI__OP(mul)(RTRI__OP(mul)(gam, mm), mm), tiny);
        nbound = RTRI__OP(neg)(bound);
        pos = RTRI__OP(or)(RTRI__OP(or)(RTRI__OP(gt)(e0, bound), RTRI__OP(gt)(e1, bound)),
                           RTRI__OP(gt)(e2, bound));
        neg = RTRI__OP(or)(RTRI__OP(or)(RTRI__OP(lt)(e0, nbound), RTRI__OP(lt)(e1, nbound)),
                           RTRI__OP(lt)(e2, nbound));
        /* keep unless an edge is surely positive and another surely negative */
        RTRI__OP(acc_put)(&acc, h, RTRI__OP(andnot)(RTRI__OP(and)(pos, neg), all));
    }
    return RTRI__OP(acc_bits)(&acc);
}
#endif /* the passes */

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
