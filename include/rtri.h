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
     RTRI_NO_BATCH              leave out the batch section (and the BVH)
     RTRI_NO_BVH                leave out the BVH section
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
     - Scale.  Scaling the scene (vertices and origin) by 2^k and dir by 2^j
       changes no verdict, no bit of u, v or front, and t by exactly
       2^(k-j), wherever no product of the test over- or underflows;
       Moller-Trumbore and the double watertight test check one quantity
       they compute anyway (det) and outside a safe range rerun the test on
       the scene and dir scaled by exact powers of two to largest
       coordinate in [1/2, 1) (a branch the common case never takes); the
       plane test needs it only in prepare (double).  Not covered: a
       direction scaled against the scene (dir ~ 1/scene^2) so far that
       Moller-Trumbore's t*det (~ scene^3) leaves the range while det stays
       in it (a scene above about 1e13 or below 1e-15 in float, 1e102 and
       1e-108 in double, with dir near 1/scene^2).  Tested (tests/scale:
       the seed's three examples, every routine, batch and BVH, dir
       scaled with the scene and not): scaled by 10^k they hit, within 64 eps of the exact
       answer, for k = -37..37 (float) and -305..305 (double); scaled by
       2^k they give the unit scale's answer to the bit for k = -120..120
       (float) and -1015..1016 (double).  Beyond: a coordinate that
       overflows is non-finite input (a miss); subnormal coordinates lose
       bits and may miss; no hit ever has a NaN or infinite t, u, v.  The
       plane test's in-plane vectors n1, n2 (about 1/size) leave the
       precision's normal range first: its u, v lose last bits past about
       2^120 (float) or 2^1016 (double), and prepare rejects a triangle
       whose n1, n2 overflow.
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
       exact arithmetic, and only when org + t*dir lies within rounding of
       the triangle's bounding box: a ray almost in the triangle's plane can
       pass the 2D test through its rounded shear while the exact ray meets
       the plane far away, and that is a miss.  (A ray restarted at a
       computed hit point may still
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
       compiled): "avx512" with __AVX512F__ (-mavx512f, -march=native on a
       CPU with AVX-512; the batch needs AVX-512F only), "avx2" with
       __AVX2__ (-mavx2, -march=native on x86-64),
       "neon" on aarch64 (every aarch64 target has it), otherwise or with
       RTRI_NO_SIMD "portable": plain C loops over the lanes, which gcc and
       clang vectorize (SSE2 at -O2 on x86-64).  The lane tests are written
       once, over a small layer of vector operations with one definition
       per path, and every path returns the same hits (tests/batch).  The
       NEON path is tested under QEMU only, not timed on Arm hardware.
       Timings, and the measurements behind the design: docs/design.md.

   BVH: ONE RAY AGAINST A WHOLE MESH
     Build a tree once (from a soup or an indexed mesh), trace rays:
       rtri_bvhf bvh;
       size_t i;
       int err = rtri_bvh_build_f(&bvh, xyz, nverts, 0, idx, 0, ntris, 0);
       if (err) fprintf(stderr, "%s\n", rtri_batch_error(err));
       if (rtri_bvh_intersect_f(&bvh, &ray, 0, &hit, &i)) ... triangle i
       rtri_bvh_free_f(&bvh);

     int rtri_bvh_build_f(rtri_bvhf *bvh, const float *verts, size_t nverts,
                          size_t vstride, const unsigned *idx, size_t istride,
                          size_t ntris, unsigned options);
       verts, idx and the strides as rtri_batch_build_f (idx NULL: a soup).
       Every index is checked before anything is read or allocated: one
       >= nverts returns RTRI_BVH_EINDEX with bvh->bad = that triangle;
       RTRI_BVH_EARG for a NULL pointer, a bad stride, a soup with fewer
       than 3 ntris vertices or 2^28 triangles or more; RTRI_BVH_ENOMEM
       when RTRI_MALLOC fails.  rtri_batch_error(code) gives the message
       (one function for both).  options: 0 (reserved).  Triangles with a
       non-finite coordinate or an exactly zero cross product of their
       edges are left out (bvh->ntris of bvh->ninput kept) and never hit.
       The tree: 8 children per node (their boxes as structure of arrays,
       256 bytes a node in float, 448 in double), leaves of at most 8
       triangles in float, 4 in double (one block of lanes, one AVX
       register of the leaf filter), built top-down by the surface area
       heuristic over 16 bins per axis on every axis (8 below 64
       triangles, every boundary below 9), each node's children found by
       splitting its largest child, O(n log n), deterministic: the same
       input gives the same tree bit for bit, on every code path (the
       build's loops use SSE2 on x86, plain C elsewhere or with
       RTRI_NO_SIMD).  bvh->bytes is the memory held (one RTRI_MALLOC
       block); the build also takes temporary blocks of about 90 bytes per
       triangle in float, 160 in double (build time: docs/bvh.md).
     int rtri_bvh_refit_f(rtri_bvhf *bvh, const float *verts, size_t nverts,
                          size_t vstride, const unsigned *idx, size_t istride);
       After the vertices moved: the same triangles (idx as given to the
       build, or NULL for a soup) at new positions.  The leaves' copies and
       every box are recomputed, the tree's shape kept, in O(n) and with
       no allocation; its answers are then those of the batch over the
       moved triangles, as after a build (a tree refit far from the shape
       it was built for traces slower: build again then).  The triangles
       left out by the build stay out.  Every index is checked first
       (RTRI_BVH_EINDEX, bvh->bad); RTRI_BVH_EARG for a NULL pointer, a bad
       stride, too few vertices for a soup, or a kept triangle with a
       non-finite coordinate (bvh->bad = that triangle); on every error
       the tree is left as it was.
     void rtri_bvh_free_f(rtri_bvhf *bvh): releases it; a freed or failed
       tree is empty (every query a miss).
     int rtri_bvh_intersect_f(const rtri_bvhf *bvh, const rtri_rayf *ray,
                              unsigned flags, rtri_hitf *hit, size_t *index);
       The closest hit in (tmin, tmax) by the watertight test, with its
       triangle's index in the input; flags, *hit on a miss, RTRI_NO_UV
       and RTRI_ANY_HIT as for the batch queries.  What it returns: what
       rtri_batch_watertight_f returns over the same triangles, the same
       index and bits of t, u, v, front; ties at exactly equal t go to the
       lowest index, as in the batch's index-order loop.  With
       RTRI_ANY_HIT any hitting triangle may be returned (the first the
       traversal meets), not the lowest index.
       No box that can hold a hit is skipped: a box is widened by the
       watertight test's own rounding (16u of the distance from the ray
       origin), its entry and exit parameters carry Ize's margin (JCGT
       2013), zero and -0 direction components and origins on a box face
       are handled exactly, and boxes entered within 2^-10 of the best
       hit's t are still opened (a ray grazing a triangle within rounding
       of its edge can report its plane's t before the box).  So on a
       closed mesh no ray slips through (tests/bvh: 0 leaks on rays aimed
       at vertices and edges).  Queries are const: any number of threads
       may trace one tree.
     Code paths: the box tests and the leaf filter use AVX2 with __AVX2__;
       with __AVX512F__ the double node's eight boxes take one 512-bit
       register, and with __AVX512VL__ too the float node and the leaves
       compare into mask registers; plain C loops otherwise (RTRI_NO_SIMD
       forces those); every path returns the same hits.  Each leaf lane that passes the filter is
       confirmed by the scalar watertight test, which computes the hit
       record in double: that exact hit path is most of the cost per ray.
       Speed against Embree: docs/bvh.md.

   THE TIE-BREAK RULE (RTRI_TIE_BREAK, flags of rtri_watertight_f/_d, the
   watertight batch query and rtri_bvh_intersect_*)
     Without the flag a triangle's edges and vertices hit (a lone triangle is
     closed).  With it a point exactly on an edge shared by two consistently
     oriented triangles belongs to exactly one of them, and a vertex to
     exactly one triangle of each sheet of its fan, as the ray sees them:
     the test decides in the ray's sheared 2D frame (the ray is the origin),
     and an edge function that is exactly zero there takes the sign it would
     have with the origin moved to (e, e^2), e > 0 infinitely small:
     for the edge from a to b, the sign of y_a - y_b, or when those are
     equal of x_b - x_a (sheared coordinates, compared, not subtracted; -0
     equals +0).  It depends only on the edge's two endpoints as the ray
     sees them and flips with the edge's direction, so the triangles sharing
     the edge decide alike; it applies equally where the float shear puts a
     vertex exactly on the ray.  A ray through a fold (a silhouette edge,
     both triangles on one side of it) hits both or neither.  The flag only
     removes hits (so no leak appears: the covering stays exact in the
     sheared frame) and costs one branch, taken only when an edge function
     is exactly zero.

   POINT IN MESH: INSIDE, OUTSIDE, ON THE SURFACE
     int rtri_bvh_inside_f(const rtri_bvhf *bvh, const float p[3]);
     int rtri_bvh_inside_d(const rtri_bvhd *bvh, const double p[3]);
     int rtri_bvh_winding_f(const rtri_bvhf *bvh, const float p[3], int *winding);
       1 inside, 0 outside, RTRI_ON_SURFACE (2) when p lies exactly on a
       triangle (interior, edge or vertex), RTRI_INSIDE_EINPUT (-1) for a
       NULL argument, a NaN or infinite p, or a tree built from a mesh with a
       non-finite vertex (bvh->nonfinite > 0).  *winding: the winding number
       (when the result is 0 or 1).  Exact for every finite input: a point
       outside the tree's box is outside; else the axis ray from p towards
       the box's nearest face (one of +-x, +-y, +-z: it meets the fewest
       boxes and triangles) is walked through the tree with exact box
       comparisons (when it meets an edge or a vertex exactly, the query
       starts again along the nearest direction of another axis, then of
       the last one, whose ties the rule decides: rays through a vertex
       tend to meet many), and each triangle is decided by exact
       orientation predicates (float vertices convert to double exactly;
       adaptive filters, then expansion arithmetic; a triangle wholly ahead
       of p along the ray needs no orient3d; on x86-64 a leaf's
       triangles first get the edge functions' filter in SIMD, in the
       tree's precision with that precision's error bound, which settles
       the surely crossed and surely missed ones) with the symbolic perturbation
       rule above along that axis (the point moved by e, e^2 on the two
       other axes, whichever the ray's direction).  The
       BVH leaves out triangles of exactly zero area (checked exactly):
       such a triangle is never crossed by the perturbed ray, so the parity
       and winding do not change; only a point on a zero-area triangle that
       touches no other triangle is then reported inside or outside rather
       than on the surface.
     int rtri_inside_brute_f(const float *verts, size_t nverts,
                             const unsigned *idx, size_t ntris, const float p[3]);
     int rtri_winding_brute_f(..., const float p[3], int *winding);  (and _d)
       The same answers by a loop over every triangle (verts packed x, y, z,
       idx packed or NULL for a soup); also RTRI_INSIDE_EINPUT for an index
       >= nverts or a non-finite vertex.  The reference for the BVH query.
     What the answers mean:
       - closed mesh (every edge used an even number of times: parity_ok of
         rtri_mesh_check): the parity is the even-odd inside, exact for every
         p off the surface, whatever zero-area or self-intersecting triangles;
       - closed and consistently oriented (winding_ok): the winding number is
         exact too (+1 inside a mesh whose normals (v1-v0)x(v2-v0) point
         outwards, -1 for inward normals); nonzero winding is the nonzero
         rule's inside, which also answers for overlapping closed parts;
       - open mesh (boundary edges): both answers are those of the ray along
         +x only (even-odd: how many sheets it crosses; winding: their signed
         count).  Neither is an inside in a geometric sense; repair the mesh
         or use a generalized winding number.
     int rtri_bvh_crossings_f(const rtri_bvhf *bvh, const rtri_rayf *ray, int *winding);
       The number of surface crossings of org + t*dir in (tmin, tmax);
       *winding = back-facing (dot(dir, n) > 0) minus front-facing
       crossings.  RTRI_BVH_EARG for a NULL bvh or ray, a zero, NaN or
       infinite direction, a non-finite origin, tmin > tmax.  Exact, in
       float and double alike (float converts to double exactly): every
       sign is decided on the input values by filtered predicates with
       exact expansion fallbacks, so the count and winding are the exact
       ones on every ray that passes through no edge and no vertex, at any
       scale.  A ray exactly through an edge or a vertex follows symbolic
       perturbation: the origin moves to org + e*e_i + e^2*e_j (e > 0
       infinitely small, i and j the two axes other than dir's largest
       component), an exactly zero edge function det[dir; u - org;
       v - org] of the edge u -> v takes the sign of the perturbed one,
       which depends only on the edge's endpoints and dir: a point of an
       edge shared by two consistently oriented triangles is counted once,
       a vertex once per sheet of its fan, a fold the ray grazes 0 or 2
       times (winding 0), and a triangle parallel to the ray or of zero
       area never (the BVH leaves out only triangles of exactly zero
       area).  The perturbation is sideways only: a crossing exactly at
       t = tmin or t = tmax is not in (tmin, tmax) (an origin on the
       surface with tmin = 0: not counted).  The t comparisons are exact
       too (the sign of t from orient3d; other bounds by rtri__plane_t's
       error bound, an exact expansion where it cannot decide).  The
       traversal is the watertight one's (its boxes are conservative for
       the exact ray); 1.1-1.5x its former instructions per ray
       (docs/inside.md).

   MESH CHECK
     int rtri_mesh_check(const unsigned *idx, size_t istride, size_t ntris,
                         size_t nverts, void *mem, size_t mem_bytes,
                         rtri_mesh_report *rep);
     size_t rtri_mesh_check_bytes(size_t ntris);
       Combinatorial (no coordinates): sorts the edges (heapsort, no
       recursion) and reports edges, boundary_edges (one use),
       nonmanifold_edges (three or more), inconsistent_edges (two uses in one
       direction), odd_edges, unbalanced_edges (unequal use in the two
       directions), degenerate_tris (a repeated index: skipped), and the
       verdicts closed (every edge used twice, once each way), parity_ok
       (odd_edges == 0) and winding_ok (unbalanced_edges == 0).  Triangle j's
       indices at byte offset j*istride (0: packed).  mem NULL: RTRI_MALLOC,
       freed before returning; else a buffer of rtri_mesh_check_bytes(ntris)
       (any alignment).  Returns RTRI_MESH_OK (0), RTRI_MESH_EARG,
       RTRI_MESH_EINDEX, RTRI_MESH_ENOMEM or RTRI_MESH_ESPACE.  Part of the
       batch section (RTRI_NO_BATCH leaves it out).
     Private, for other code in the header: rtri__orient2d(ax, ay, bx, by,
       cx, cy) and rtri__orient3d(a, b, c, d), exact signs for all finite
       doubles; rtri__cross_axis_d(p, axis, a, b, c) along axis 0..2 (+x,
       +y, +z) or 3..5 (-x, -y, -z): 0, +1 back-facing, -1 front-facing,
       RTRI_ON_SURFACE; rtri__cross_bbox_d (its box rejection);
       rtri__cross_ray_d(xr, a, b, c) for a general ray set up by
       rtri__xray_setup(xr, org, dir, tmin, tmax): 0, +1 back-facing, -1
       front-facing, exact with the perturbation above (rtri__ray_edge,
       rtri__ray_tie_det: its exact signs).

   REVISION HISTORY
     0.1.0  Moller-Trumbore, plane, watertight; float and double; GLM;
            batch queries (portable, AVX2, NEON).
     next   BVH (rtri_bvh_*); AVX-512 batch path and BVH forms; the watertight test misses where its plane's
            t is no point of the triangle (a ray almost in its plane);
            RTRI_TIE_BREAK; exact point in mesh (rtri_bvh_inside_*,
            rtri_inside_brute_*), rtri_bvh_crossings_*, rtri_mesh_check;
            rtri_bvh_refit_*; a BVH build without the binary tree (about
            2.5x fewer instructions).
*/
#if !defined(RTRI__DOUBLE)
/* ================= the public head, read once ================= */
#ifndef RTRI_H
#define RTRI_H

#define RTRI_VERSION_MAJOR 0
#define RTRI_VERSION_MINOR 1
#define RTRI_VERSION_PATCH 0
/* the version as one number, for #if: major * 10000 + minor * 100 + patch */
#define RTRI_VERSION (RTRI_VERSION_MAJOR * 10000 + RTRI_VERSION_MINOR * 100 + RTRI_VERSION_PATCH)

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
#include <stddef.h>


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
/* the scale rescues, off the common path: inlined, their frame and copies
   would cost every test (measured: rtri_moller_d 21% slower) */
#if defined(__GNUC__)
#define RTRI__COLD static __attribute__((unused, noinline, cold))
#elif defined(_MSC_VER)
#define RTRI__COLD static __declspec(noinline)
#else
#define RTRI__COLD static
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
/* watertight test, batch and BVH: an exactly zero edge function takes the
   sign fixed by the edge's endpoints (see THE TIE-BREAK RULE), so a point of
   an edge or vertex shared by consistently oriented triangles hits one */
#define RTRI_TIE_BREAK 16u

#define RTRI_ON_SURFACE 2      /* inside queries: the point lies on the surface */
#define RTRI_INSIDE_EINPUT -1  /* inside queries: NaN/infinite point or vertex, bad index, NULL */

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

/* ---------------- exact predicates (issue 11) ----------------
   Exact signs of orientation determinants for all finite doubles, and one
   triangle against an axis-aligned ray with the symbolic perturbation
   tie-break: the inside/outside queries' core.  Precision-independent
   (float coordinates convert to double exactly). */
/* ---- error-free transformations ---- */

/* x + y = a + b exactly, x = fl(a + b) (Knuth; any order of magnitudes, no
   overflow assumed) */
RTRI__API void rtri__two_sum(double a, double b, double *x, double *y)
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
RTRI__API void rtri__two_prod(double a, double b, double *x, double *y)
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
RTRI__API int rtri__grow(double *e, int n, double b)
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
RTRI__API int rtri__grow_prod2(double *e, int n, double x, double y)
{
    double h, l;
    rtri__two_prod(x, y, &h, &l);
    n = rtri__grow(e, n, l);
    return rtri__grow(e, n, h);
}

/* adds x*y*z exactly to the expansion */
RTRI__API int rtri__grow_prod3(double *e, int n, double x, double y, double z)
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
RTRI__API int rtri__grow_det3(double *e, int n, double s, const double *p,
                             const double *q, const double *r)
{
    n = rtri__grow_prod3(e, n, s * p[0], q[1], r[2]);
    n = rtri__grow_prod3(e, n, -s * p[0], q[2], r[1]);
    n = rtri__grow_prod3(e, n, -s * p[1], q[0], r[2]);
    n = rtri__grow_prod3(e, n, s * p[1], q[2], r[0]);
    n = rtri__grow_prod3(e, n, s * p[2], q[0], r[1]);
    return rtri__grow_prod3(e, n, -s * p[2], q[1], r[0]);
}

RTRI__API int rtri__expansion_sign(const double *e, int n)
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

RTRI__API rtri__wide rtri__wide_make(double x, int e)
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
RTRI__API void rtri__wide_two_sum(rtri__wide a, rtri__wide b, rtri__wide *x,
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

RTRI__API int rtri__wide_grow(rtri__wide *e, int n, rtri__wide b)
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
RTRI__API int rtri__wide_grow_prod(rtri__wide *e, int n, double s, double x,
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

RTRI__API int rtri__wide_det3(rtri__wide *e, int n, double s, const double *p,
                             const double *q, const double *r)
{
    n = rtri__wide_grow_prod(e, n, s, p[0], q[1], &r[2]);
    n = rtri__wide_grow_prod(e, n, -s, p[0], q[2], &r[1]);
    n = rtri__wide_grow_prod(e, n, -s, p[1], q[0], &r[2]);
    n = rtri__wide_grow_prod(e, n, s, p[1], q[2], &r[0]);
    n = rtri__wide_grow_prod(e, n, s, p[2], q[0], &r[1]);
    return rtri__wide_grow_prod(e, n, -s, p[2], q[1], &r[0]);
}

RTRI__API int rtri__wide_sign(const rtri__wide *e, int n)
{
    if (n == 0) return 0;
    return e[n - 1].m > 0.0 ? 1 : -1;
}

/* exponent range of the nonzero values: *lo, *hi of frexp; 0 if all zero */
RTRI__API int rtri__exp_range(const double *v, int n, int *lo, int *hi)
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
RTRI__API int rtri__in_range(const double *v, int n, double lo, double hi)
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
RTRI__API int rtri__orient2d_exact(double ax, double ay, double bx, double by,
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

RTRI__API int rtri__orient2d(double ax, double ay, double bx, double by,
                            double cx, double cy)
{
    double acx = ax - cx, bcx = bx - cx, acy = ay - cy, bcy = by - cy;
    double l = acx * bcy, r = acy * bcx, det = l - r;
    double bound = RTRI__O2_BOUND * (fabs(l) + fabs(r)) + RTRI__TINY;
    /* an overflow makes the bound inf or NaN: both comparisons fail */
    if (det > bound) return 1;
    if (-det > bound) return -1;
    /* a zero factor in both products (a ray through a vertex or along an
       axis-aligned edge: a fan's triangles meet this twice each): exactly
       0, as a difference is 0 iff the coordinates are equal */
    if (((acx == 0) | (bcy == 0)) & ((acy == 0) | (bcx == 0))) return 0;
    /* an exact zero, common at ties (a ray through a vertex or an edge),
       without the expansion: the four differences exact (two-sum errors
       0), the two products exact as head + tail (no overflow, no
       underflow: each product 0 by a zero factor, or above 1e-270), and
       equal heads and tails; otherwise the expansion decides */
    if (l == r && fabs(l) <= DBL_MAX) {
        double s, e, hl, tl, hr, tr, ok = 0;
        rtri__two_sum(ax, -cx, &s, &e); ok += fabs(e);
        rtri__two_sum(bx, -cx, &s, &e); ok += fabs(e);
        rtri__two_sum(ay, -cy, &s, &e); ok += fabs(e);
        rtri__two_sum(by, -cy, &s, &e); ok += fabs(e);
        if (ok == 0 && (acx == 0 || bcy == 0 || fabs(l) >= 1e-270) &&
            (acy == 0 || bcx == 0 || fabs(r) >= 1e-270)) {
            rtri__two_prod(acx, bcy, &hl, &tl);
            rtri__two_prod(acy, bcx, &hr, &tr);
            if (hl == hr && tl == tr) return 0;
        }
    }
    return rtri__orient2d_exact(ax, ay, bx, by, cx, cy);
}

/* the signs of a triangle's three edge functions at p in the (i, j)
   plane: rtri__orient2d(b, c, p), (c, a, p), (a, b, p), the differences to
   p shared; each fast path is orient2d's own (same operations, same
   bound), the exact one where it cannot decide */
RTRI__KERNEL void rtri__edges2d(const double p[3], int i, int j, const double a[3],
                                const double b[3], const double c[3], int e[3])
{
    double ai = a[i] - p[i], aj = a[j] - p[j], bi = b[i] - p[i], bj = b[j] - p[j];
    double ci = c[i] - p[i], cj = c[j] - p[j];
    double l0 = bi * cj, r0 = bj * ci, l1 = ci * aj, r1 = cj * ai, l2 = ai * bj, r2 = aj * bi;
    double d0 = l0 - r0, d1 = l1 - r1, d2 = l2 - r2;
    double g0 = RTRI__O2_BOUND * (fabs(l0) + fabs(r0)) + RTRI__TINY;
    double g1 = RTRI__O2_BOUND * (fabs(l1) + fabs(r1)) + RTRI__TINY;
    double g2 = RTRI__O2_BOUND * (fabs(l2) + fabs(r2)) + RTRI__TINY;
    e[0] = d0 > g0 ? 1 : -d0 > g0 ? -1 : rtri__orient2d(b[i], b[j], c[i], c[j], p[i], p[j]);
    e[1] = d1 > g1 ? 1 : -d1 > g1 ? -1 : rtri__orient2d(c[i], c[j], a[i], a[j], p[i], p[j]);
    e[2] = d2 > g2 ? 1 : -d2 > g2 ? -1 : rtri__orient2d(a[i], a[j], b[i], b[j], p[i], p[j]);
}

/* ---- orient3d ---- */

RTRI__API int rtri__orient3d_exact(const double *a, const double *b,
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

RTRI__API int rtri__orient3d(const double a[3], const double b[3],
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
    /* all four in one axis-aligned plane (a CAD face, a box): exactly 0
       without the expansion (x - y == 0 exactly iff x == y) */
    if ((adx == 0 && bdx == 0 && cdx == 0) || (ady == 0 && bdy == 0 && cdy == 0) ||
        (adz == 0 && bdz == 0 && cdz == 0))
        return 0;
    return rtri__orient3d_exact(a, b, c, d);
}

/* ---- one triangle against an axis ray, with the tie-break ---- */

RTRI__API double rtri__min3d(double a, double b, double c)
{
    double m = a < b ? a : b;
    return m < c ? m : c;
}

RTRI__API double rtri__max3d(double a, double b, double c)
{
    double m = a > b ? a : b;
    return m > c ? m : c;
}

/* axis 0, 1, 2: the ray p + t e_axis; 3, 4, 5: p - t e_(axis - 3) */
RTRI__API int rtri__cross_bbox_d(const double p[3], int axis, const double a[3],
                                const double b[3], const double c[3])
{
    int k = axis % 3, i = (k + 1) % 3, j = (k + 2) % 3;
    if (p[i] < rtri__min3d(a[i], b[i], c[i]) || p[i] > rtri__max3d(a[i], b[i], c[i]))
        return 0;
    if (p[j] < rtri__min3d(a[j], b[j], c[j]) || p[j] > rtri__max3d(a[j], b[j], c[j]))
        return 0;
    /* the whole triangle behind p along the ray: no crossing at t > 0, and
       p is not on it */
    if (axis < 3 ? p[k] > rtri__max3d(a[k], b[k], c[k]) : p[k] < rtri__min3d(a[k], b[k], c[k]))
        return 0;
    return 1;
}

/* the sign an exactly zero edge function of the edge u -> v takes when the
   point moves by (e, e^2) in the (i, j) plane: (v - u) x (P' - u) gains
   e (u_j - v_j) + e^2 (v_i - u_i).  Only the endpoints count, and the sign
   flips with the edge's direction; 0 for an edge seen end on. */
RTRI__API int rtri__tie_sign(double ui, double uj, double vi, double vj)
{
    if (uj != vj) return uj > vj ? 1 : -1;
    if (vi != ui) return vi > ui ? 1 : -1;
    return 0;
}

/* p in the closed projection of the triangle along axis k (the box test
   and no two edge functions of opposite signs; all three zero means the
   projection is a segment or a point through p, the box decides) */
RTRI__API int rtri__in_closed_proj_d(const double p[3], int k, const double a[3],
                                    const double b[3], const double c[3])
{
    int i = (k + 1) % 3, j = (k + 2) % 3, e[3];
    if (p[i] < rtri__min3d(a[i], b[i], c[i]) || p[i] > rtri__max3d(a[i], b[i], c[i]))
        return 0;
    if (p[j] < rtri__min3d(a[j], b[j], c[j]) || p[j] > rtri__max3d(a[j], b[j], c[j]))
        return 0;
    rtri__edges2d(p, i, j, a, b, c, e);
    return !((e[0] < 0 || e[1] < 0 || e[2] < 0) && (e[0] > 0 || e[1] > 0 || e[2] > 0));
}

/* p on the closed triangle, exactly; also for zero-area triangles (then the
   union of its edges).  Coplanar, and in the closed projection along each
   axis: along an axis where the normal's component is nonzero that is
   equivalent; for a zero-area triangle, a point off its segment falls
   outside it in some projection. */
RTRI__API int rtri__on_triangle_d(const double p[3], const double a[3],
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
   it alike.  The ray p - t e_axis is the same argument with the same
   perturbation: its crossing is ahead when orient3d has the opposite
   sign, and the facing flips. */
/* The ray p + t e_k (neg 0) or p - t e_k (neg 1), t > 0, with i = k + 1
   and j = k + 2 (mod 3), against a triangle whose 2D box along k holds p
   and which is not wholly behind p; ahead: wholly beyond p along the ray
   (then any crossing is at t > 0 and p is not on it: no orient3d).  Along
   -e_k the plane is ahead when p is on the other side of it, and the
   facing flips: both negate the sign.  *tie is set when the ray meets the triangle's closed projection on an
   edge or a vertex (the perturbation decided; p not on the triangle). */
RTRI__KERNEL int rtri__cross_core_d(const double p[3], int i, int j, int neg, int ahead,
                                    const double a[3], const double b[3], const double c[3],
                                    int *tie)
{
    int e[3], e0, e1, e2, s0, s1, s2, o = 0;
    rtri__edges2d(p, i, j, a, b, c, e); /* edges b -> c, c -> a, a -> b */
    e0 = e[0];
    e1 = e[1];
    e2 = e[2];
    if (e0 != 0 && e1 != 0 && e2 != 0) {
        /* strictly inside or outside the projection: no tie */
        if (e0 != e1 || e1 != e2) return 0;
        s0 = neg ? -e0 : e0;
        if (ahead) return s0;
        o = rtri__orient3d(a, b, c, p);
        if (o == 0) return RTRI_ON_SURFACE;
        return o == s0 ? s0 : 0;
    }
    /* two signs opposite: outside the closed projection */
    if ((e0 < 0 || e1 < 0 || e2 < 0) && (e0 > 0 || e1 > 0 || e2 > 0)) return 0;
    if (e0 == 0 && e1 == 0 && e2 == 0) {
        /* the projection is a segment or a point through p: the perturbed
           ray misses the triangle; p may lie on it (ask the other axes) */
        if (ahead || rtri__orient3d(a, b, c, p) != 0) return 0;
        return rtri__on_triangle_d(p, a, b, c) ? RTRI_ON_SURFACE : 0;
    }
    /* in the closed projection, which has area, and in the plane: on the
       triangle */
    if (!ahead && (o = rtri__orient3d(a, b, c, p)) == 0) return RTRI_ON_SURFACE;
    *tie = 1;
    s0 = e0 != 0 ? e0 : rtri__tie_sign(b[i], b[j], c[i], c[j]);
    s1 = e1 != 0 ? e1 : rtri__tie_sign(c[i], c[j], a[i], a[j]);
    s2 = e2 != 0 ? e2 : rtri__tie_sign(a[i], a[j], b[i], b[j]);
    if (s0 == 0 || s0 != s1 || s1 != s2) return 0;
    s0 = neg ? -s0 : s0;
    return ahead || o == s0 ? s0 : 0;
}

/* axis as rtri__cross_bbox_d's */
RTRI__API int rtri__cross_axis_tie_d(const double p[3], int axis, const double a[3],
                                     const double b[3], const double c[3], int *tie)
{
    int k = axis % 3, neg = axis >= 3;
    if (!rtri__cross_bbox_d(p, axis, a, b, c)) return 0;
    return rtri__cross_core_d(p, (k + 1) % 3, (k + 2) % 3, neg,
                              neg ? p[k] > rtri__max3d(a[k], b[k], c[k])
                                  : p[k] < rtri__min3d(a[k], b[k], c[k]),
                              a, b, c, tie);
}

RTRI__API int rtri__cross_axis_d(const double p[3], int axis, const double a[3],
                                const double b[3], const double c[3])
{
    int tie = 0;
    return rtri__cross_axis_tie_d(p, axis, a, b, c, &tie);
}

/* ---- a general ray against a triangle, exactly (rtri_bvh_crossings) ----
   The ray o + t d, any finite direction.  The edge function of the edge
   u -> v is E(u, v) = det[d; u - o; v - o] = d.((u - o) x (v - o)): the
   line passes to the left of the edge (seen along d) when it is positive.
   The three edges' functions sum to d.((b - a) x (c - a)) (expand: with
   o as the origin, b'xc' + c'xa' + a'xb' = (b' - a') x (c' - a')), so they
   can share one nonzero sign only when the triangle faces the ray, and
   then that sign is the facing.  Expanding the differences,
   E(u, v) = D(d, u, v) - D(d, u, o) + D(d, v, o) with D the determinant of
   the raw rows (det[d; o; v] = -D(d, v, o), det[d; o; o] = 0): the exact
   fallback's 18 triple products when u - o, v - o are not exact. */

/* Scales d and the points o, u, v by powers of two for the expansions
   (signs unchanged: E is linear in d and of degree 2 in the points, the
   tie's 2x2 determinants linear in each), into w[0..12).  Returns 1 when
   every value is 0 or in [1e-91, 1e100) (1e-91 > 2^-305, 1e100 < 2^335),
   so triple products are below 2^1005 and their lowest bits (at least
   2^(3 (-305 - 52)) = 2^-1071) are no subnormal's: every two-product and
   sum is exact; 0 when the exponents span too much: the caller takes the
   wide expansions on the unscaled values. */
RTRI__API int rtri__ray_scale(double w[12], const double d[3], const double o[3],
                              const double u[3], const double v[3])
{
    int i, lo = 0, hi = 0;
    for (i = 0; i < 3; i++) {
        w[i] = d[i];
        w[3 + i] = o[i];
        w[6 + i] = u[i];
        w[9 + i] = v[i];
    }
    if (rtri__in_range(w, 12, 1e-91, 1e100)) return 1;
    /* d to a largest |d_k| in [1/2, 1), the points to a largest in
       [2^331, 2^332) (2^332 < 1e100), when the smallest nonzero values
       then stay above 2^-300 (frexp exponents lo, hi: the smallest scales
       to at least 2^(lo - 1 - hi), resp. 2^(lo - 1 + 332 - hi)): no value
       loses bits or becomes 0 */
    if (rtri__exp_range(w, 3, &lo, &hi)) {
        if (hi - lo > 299) return 0;
        for (i = 0; i < 3; i++) w[i] = ldexp(w[i], -hi);
    }
    if (rtri__exp_range(w + 3, 9, &lo, &hi)) {
        if (hi - lo > 631) return 0;
        for (i = 3; i < 12; i++) w[i] = ldexp(w[i], 332 - hi);
    }
    return rtri__in_range(w, 12, 1e-91, 1e100);
}

/* 1 when x is exactly parallel to d (or 0): d x x = 0, each component's
   two products compared as head and tail.  Exact for rtri__ray_scale's
   values and their exact differences: every factor below 2^336 with its
   lowest bit at or above 2^(-305 - 52) = 2^-357, so each product is below
   2^672 with no bit below 2^-714 (or exactly 0). */
RTRI__API int rtri__parallel_exact(const double d[3], const double x[3])
{
    int p;
    for (p = 0; p < 3; p++) {
        int q = (p + 1) % 3;
        double hl, tl, hr, tr;
        rtri__two_prod(d[p], x[q], &hl, &tl);
        rtri__two_prod(d[q], x[p], &hr, &tr);
        if (hl != hr || tl != tr) return 0;
    }
    return 1;
}

/* exact sign of E(u, v) = det[d; u - o; v - o] */
RTRI__API int rtri__ray_edge_exact(const double d[3], const double o[3], const double u[3],
                                   const double v[3])
{
    double w[12], e[72], du[3], dv[3];
    int i, n = 0, exact_diff = 1;
    if (!rtri__ray_scale(w, d, o, u, v)) {
        /* 18 triple products with an unbounded exponent: 72 components */
        rtri__wide x[72];
        n = rtri__wide_det3(x, n, 1.0, d, u, v);
        n = rtri__wide_det3(x, n, -1.0, d, u, o);
        n = rtri__wide_det3(x, n, 1.0, d, v, o);
        return rtri__wide_sign(x, n);
    }
    for (i = 0; i < 3; i++) {
        double t;
        rtri__two_sum(w[6 + i], -w[3 + i], &du[i], &t);
        if (t != 0.0) exact_diff = 0;
        rtri__two_sum(w[9 + i], -w[3 + i], &dv[i], &t);
        if (t != 0.0) exact_diff = 0;
    }
    if (exact_diff) {
        /* a ray aimed exactly at u or v (d = vertex - o): E = 0 without the
           expansion */
        if (rtri__parallel_exact(w, du) || rtri__parallel_exact(w, dv)) return 0;
        /* the common case (a mesh near the origin of the ray): 6 products */
        n = rtri__grow_det3(e, n, 1.0, w, du, dv);
        return rtri__expansion_sign(e, n);
    }
    n = rtri__grow_det3(e, n, 1.0, w, w + 6, w + 9);
    n = rtri__grow_det3(e, n, -1.0, w, w + 6, w + 3);
    n = rtri__grow_det3(e, n, 1.0, w, w + 9, w + 3);
    return rtri__expansion_sign(e, n);
}

/* exact sign of det[d; e_i; v - u] = d_q (v_p - u_p) - d_p (v_q - u_q),
   p = i + 1, q = i + 2 (mod 3) (e_i x w = w_p e_q - w_q e_p) */
RTRI__API int rtri__ray_tie_det(const double d[3], int i, const double u[3], const double v[3])
{
    int p = (i + 1) % 3, q = (i + 2) % 3, n = 0;
    double w[12], e[8];
    double wp = v[p] - u[p], wq = v[q] - u[q], l = d[q] * wp, r = d[p] * wq, det = l - r;
    /* 4 roundings at most per product (a difference, the product, the
       subtraction; orient2d's bound covers 4), DBL_MIN for underflow */
    double bound = RTRI__O2_BOUND * (fabs(l) + fabs(r)) + RTRI__TINY;
    if (det > bound) return 1;
    if (-det > bound) return -1;
    if (!rtri__ray_scale(w, d, u, u, v)) {
        rtri__wide x[8];
        n = rtri__wide_grow_prod(x, n, 1.0, d[q], v[p], NULL);
        n = rtri__wide_grow_prod(x, n, -1.0, d[q], u[p], NULL);
        n = rtri__wide_grow_prod(x, n, -1.0, d[p], v[q], NULL);
        n = rtri__wide_grow_prod(x, n, 1.0, d[p], u[q], NULL);
        return rtri__wide_sign(x, n);
    }
    /* scaled: d = w[0..3), u = w[6..9), v = w[9..12) */
    n = rtri__grow_prod2(e, n, w[q], w[9 + p]);
    n = rtri__grow_prod2(e, n, -w[q], w[6 + p]);
    n = rtri__grow_prod2(e, n, -w[p], w[9 + q]);
    n = rtri__grow_prod2(e, n, w[p], w[6 + q]);
    return rtri__expansion_sign(e, n);
}

/* The sign E(u, v) takes when o moves to o' = o + e e_i + e^2 e_j (e > 0
   infinitely small; i, j the axes other than the ray's dominant axis k):
   E(o') = E - e det[d; e_i; v - u] - e^2 det[d; e_j; v - u], so an exact
   zero takes the sign of the first nonzero term.  Both terms are zero only
   for an edge parallel to d (seen end on): det[d; e_i; w] = e_i.(w x d)
   and likewise for j, so w x d is parallel to e_k, and it is also
   perpendicular to d with d_k != 0: w x d = 0.  Only the endpoints and d
   count, and the sign flips with the edge's direction. */
RTRI__API int rtri__ray_tie_sign(const double d[3], int i, int j, const double u[3],
                                 const double v[3])
{
    int s = rtri__ray_tie_det(d, i, u, v);
    if (s == 0) s = rtri__ray_tie_det(d, j, u, v);
    return -s;
}

/* E(u, v) in double from the differences u' = u - o, v' = v - o, and the
   sign where its error bound decides (0 otherwise, with *sure = 0): the
   roundings are a subset of orient3d's (d exact: 2 differences, 2
   products, the minor's subtraction, the product by d and 2 additions: 7
   of its 8), in the same structure, so RTRI__O3_BOUND on the same
   permanent bounds them; DBL_MIN per unit of |d| for underflowing
   products, as there.  An overflow makes the bound inf or NaN: unsure. */
RTRI__KERNEL int rtri__ray_edge_filter(const double d[3], const double u[3], const double v[3],
                                       int *sure)
{
    double p1 = u[1] * v[2], p2 = u[2] * v[1], p3 = u[2] * v[0];
    double p4 = u[0] * v[2], p5 = u[0] * v[1], p6 = u[1] * v[0];
    double det = d[0] * (p1 - p2) + d[1] * (p3 - p4) + d[2] * (p5 - p6);
    double perm = fabs(d[0]) * (fabs(p1) + fabs(p2)) + fabs(d[1]) * (fabs(p3) + fabs(p4)) +
                  fabs(d[2]) * (fabs(p5) + fabs(p6));
    double bound = RTRI__O3_BOUND * perm + (1.0 + fabs(d[0]) + fabs(d[1]) + fabs(d[2])) * RTRI__TINY;
    *sure = 1;
    if (det > bound) return 1;
    if (-det > bound) return -1;
    *sure = 0;
    return 0;
}

/* the sign of E(u, v): the filter, then the exact sum (tests/exact) */
RTRI__API int rtri__ray_edge(const double d[3], const double o[3], const double u[3],
                             const double v[3])
{
    double uo[3], vo[3];
    int k, sure, s;
    for (k = 0; k < 3; k++) {
        uo[k] = u[k] - o[k];
        vo[k] = v[k] - o[k];
    }
    s = rtri__ray_edge_filter(d, uo, vo, &sure);
    return sure ? s : rtri__ray_edge_exact(d, o, u, v);
}

/* a ray for rtri__cross_ray_d: all in double (float converts exactly) */
typedef struct rtri__xray {
    double o[3], d[3];
    double tmin, tmax;
    int i, j; /* the perturbation's axes: those other than d's dominant one */
} rtri__xray;

/* 0 for a NaN or infinite component or a zero direction */
RTRI__API int rtri__xray_setup(rtri__xray *r, const double o[3], const double d[3], double tmin,
                               double tmax)
{
    int a, k = 0;
    for (a = 0; a < 3; a++) {
        if (!(fabs(o[a]) <= DBL_MAX && fabs(d[a]) <= DBL_MAX)) return 0;
        r->o[a] = o[a];
        r->d[a] = d[a];
        if (fabs(d[a]) > fabs(d[k])) k = a;
    }
    if (d[k] == 0) return 0;
    r->i = (k + 1) % 3;
    r->j = (k + 2) % 3;
    r->tmin = tmin;
    r->tmax = tmax;
    return 1;
}

/* The exact sign of t - bound for the crossing at t = N / P,
   N = n.(a - o) = orient3d(a, b, c, o), P = n.d (of sign s):
   sign(t - bound) = sign(N - bound P) s, both polynomials in the inputs:
   N = -D(b, c, o) + D(a, c, o) - D(a, b, o) + D(a, b, c) (orient3d's
   expansion), P = D(d, a, b) + D(d, b, c) + D(d, c, a) (n = a x b + b x c
   + c x a).  Wide expansions (any exponents; bound P has products of
   four): 96 + 2 * 72 components at most.  Slow, and rare: only for a
   crossing within rtri__plane_t's error bound of tmin or tmax. */
RTRI__API int rtri__xray_t_exact(const rtri__xray *r, const double a[3], const double b[3],
                                 const double c[3], int s, double bound)
{
    rtri__wide p[72], e[240];
    int np = 0, n = 0, i;
    n = rtri__wide_det3(e, n, -1.0, b, c, r->o);
    n = rtri__wide_det3(e, n, 1.0, a, c, r->o);
    n = rtri__wide_det3(e, n, -1.0, a, b, r->o);
    n = rtri__wide_det3(e, n, 1.0, a, b, c);
    if (bound != 0) {
        rtri__wide nb = rtri__wide_make(-bound, 0);
        np = rtri__wide_det3(p, np, 1.0, r->d, a, b);
        np = rtri__wide_det3(p, np, 1.0, r->d, b, c);
        np = rtri__wide_det3(p, np, 1.0, r->d, c, a);
        for (i = 0; i < np; i++) {
            /* mantissas in [1/2, 1): the two-product is exact */
            double ph, pl;
            rtri__two_prod(p[i].m, nb.m, &ph, &pl);
            n = rtri__wide_grow(e, n, rtri__wide_make(pl, p[i].e + nb.e));
            n = rtri__wide_grow(e, n, rtri__wide_make(ph, p[i].e + nb.e));
        }
    }
    return rtri__wide_sign(e, n) * s;
}

/* The sign of t - bound: rtri__plane_t's t and error bound dt where they
   decide (|t - t_exact| <= dt), else (t within dt of the bound, or the
   plane's tilt within its error) rtri__xray_t_exact: exact either way. */
RTRI__API int rtri__xray_t_cmp(const rtri__xray *r, const double a[3], const double b[3],
                               const double c[3], int s, double bound)
{
    double t = 0, dt = 0;
    if (rtri__plane_t(a[0], a[1], a[2], b[0], b[1], b[2], c[0], c[1], c[2], r->o[0], r->o[1],
                      r->o[2], r->d[0], r->d[1], r->d[2], &t, &dt)) {
        if (t - dt > bound) return 1;
        if (t + dt < bound) return -1;
    }
    return rtri__xray_t_exact(r, a, b, c, s, bound);
}

/* Whether the crossing of a triangle the perturbed line crosses with
   facing s (the sign of n.d, n = (b - a) x (c - a)) lies in (tmin, tmax).
   t = n.(a - o) / n.d and n.(a - o) = det[a - o; b - o; c - o] =
   orient3d(a, b, c, o), so t's sign is exact: t > 0 when that has the
   sign s, t = 0 when it is 0 (o on the plane; the origin is not perturbed
   along the ray, so a point on the surface at t = tmin is no crossing in
   (tmin, tmax)).  The signs alone decide tmin = 0, tmax = inf,
   tmin < 0 <= t, t <= 0 < tmax, and every bound for t = 0; the others
   rtri__xray_t_cmp, exactly too. */
RTRI__API int rtri__xray_in_range(const rtri__xray *r, const double a[3], const double b[3],
                                  const double c[3], int s)
{
    int o = rtri__orient3d(a, b, c, r->o);
    int ts = o == 0 ? 0 : o == s ? 1 : -1;
    double lo = r->tmin, hi = r->tmax;
    if (ts == 0) return lo < 0 && hi > 0;
    /* t > tmin */
    if (lo < -DBL_MAX || (lo < 0 && ts > 0) || (lo == 0 && ts > 0)) {
        /* sure */
    } else if (lo >= 0 && ts < 0) {
        return 0;
    } else if (lo > DBL_MAX || rtri__xray_t_cmp(r, a, b, c, s, lo) <= 0) {
        return 0;
    }
    /* t < tmax */
    if (hi > DBL_MAX || (hi >= 0 && ts < 0)) return 1;
    if (hi <= 0 && ts > 0) return 0;
    if (hi < -DBL_MAX) return 0;
    return rtri__xray_t_cmp(r, a, b, c, s, hi) < 0;
}

/* The ray against one triangle with the symbolic perturbation: +1 a
   crossing of a back face (d.n > 0), -1 a front face, 0 none.  Every sign
   exact; see "Why the parity is right" above: the same argument with the
   edge functions E and the perturbation o' = o + e e_i + e^2 e_j.  The
   perturbed line meets no edge and no vertex (E(o') != 0 for every edge
   not parallel to d), so it crosses exactly the triangles whose three
   E(o') share one sign, transversally, once each; their sum is d.n (the
   e terms cancel: the edges' differences sum to 0), so a triangle
   parallel to d or of zero area is never crossed. */
RTRI__API int rtri__cross_ray_d(const rtri__xray *r, const double a[3], const double b[3],
                                const double c[3])
{
    double ao[3], bo[3], co[3];
    int e0, e1, e2, k0, k1, k2, k;
    for (k = 0; k < 3; k++) {
        ao[k] = a[k] - r->o[k];
        bo[k] = b[k] - r->o[k];
        co[k] = c[k] - r->o[k];
    }
    /* edges b -> c, c -> a, a -> b; two sure opposite signs: no crossing */
    e0 = rtri__ray_edge_filter(r->d, bo, co, &k0);
    e1 = rtri__ray_edge_filter(r->d, co, ao, &k1);
    if (e0 * e1 < 0) return 0;
    e2 = rtri__ray_edge_filter(r->d, ao, bo, &k2);
    if (e0 * e2 < 0 || e1 * e2 < 0) return 0;
    if (!k0) e0 = rtri__ray_edge_exact(r->d, r->o, b, c);
    if (!k1) e1 = rtri__ray_edge_exact(r->d, r->o, c, a);
    if (!k2) e2 = rtri__ray_edge_exact(r->d, r->o, a, b);
    if (e0 == 0) e0 = rtri__ray_tie_sign(r->d, r->i, r->j, b, c);
    if (e1 == 0) e1 = rtri__ray_tie_sign(r->d, r->i, r->j, c, a);
    if (e2 == 0) e2 = rtri__ray_tie_sign(r->d, r->i, r->j, a, b);
    if (e0 == 0 || e0 != e1 || e1 != e2) return 0;
    return rtri__xray_in_range(r, a, b, c, e0) ? e0 : 0;
}

RTRI__API void rtri__to_d3(const float *f, double *d)
{
    d[0] = RTRI__CAST(double, f[0]);
    d[1] = RTRI__CAST(double, f[1]);
    d[2] = RTRI__CAST(double, f[2]);
}

/* the four points of an _f call in double (exact) */
RTRI__API void rtri__to_d4(const float *p, const float *a, const float *b,
                          const float *c, double d[4][3])
{
    rtri__to_d3(p, d[0]);
    rtri__to_d3(a, d[1]);
    rtri__to_d3(b, d[2]);
    rtri__to_d3(c, d[3]);
}

RTRI__API int rtri__cross_axis_f(const float p[3], int axis, const float a[3],
                                const float b[3], const float c[3])
{
    double d[4][3];
    rtri__to_d4(p, a, b, c, d);
    return rtri__cross_axis_d(d[0], axis, d[1], d[2], d[3]);
}

RTRI__API int rtri__cross_bbox_f(const float p[3], int axis, const float a[3],
                                const float b[3], const float c[3])
{
    double d[4][3];
    rtri__to_d4(p, a, b, c, d);
    return rtri__cross_bbox_d(d[0], axis, d[1], d[2], d[3]);
}


RTRI__API int rtri__exact_finite3(const double *v)
{
    return fabs(v[0]) <= DBL_MAX && fabs(v[1]) <= DBL_MAX && fabs(v[2]) <= DBL_MAX;
}

#ifndef RTRI_NO_BATCH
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

typedef struct rtri__mesh_edge {
    unsigned lo, hi, fwd; /* fwd: 1 when the triangle runs lo -> hi */
} rtri__mesh_edge;

RTRI__API size_t rtri_mesh_check_bytes(size_t ntris)
{
    if (ntris > (SIZE_MAX - 16) / (3 * sizeof(rtri__mesh_edge))) return 0;
    return 3 * ntris * sizeof(rtri__mesh_edge) + sizeof(rtri__mesh_edge);
}

RTRI__API int rtri__mesh_edge_less(const rtri__mesh_edge *x, const rtri__mesh_edge *y)
{
    return x->lo < y->lo || (x->lo == y->lo && x->hi < y->hi);
}

RTRI__API void rtri__mesh_edge_sift(rtri__mesh_edge *e, size_t root, size_t n)
{
    for (;;) {
        size_t child = 2 * root + 1;
        rtri__mesh_edge tmp;
        if (child >= n) return;
        if (child + 1 < n && rtri__mesh_edge_less(&e[child], &e[child + 1])) child++;
        if (!rtri__mesh_edge_less(&e[root], &e[child])) return;
        tmp = e[root];
        e[root] = e[child];
        e[child] = tmp;
        root = child;
    }
}

/* heapsort: O(n log n), in place, no recursion */
RTRI__API void rtri__mesh_edge_sort(rtri__mesh_edge *e, size_t n)
{
    size_t i;
    if (n < 2) return;
    for (i = n / 2; i-- > 0;) rtri__mesh_edge_sift(e, i, n);
    for (i = n - 1; i > 0; i--) {
        rtri__mesh_edge tmp = e[0];
        e[0] = e[i];
        e[i] = tmp;
        rtri__mesh_edge_sift(e, 0, i);
    }
}

RTRI__API int rtri_mesh_check(const unsigned *idx, size_t istride, size_t ntris,
                             size_t nverts, void *mem, size_t mem_bytes,
                             rtri_mesh_report *rep)
{
    size_t need = rtri_mesh_check_bytes(ntris), t, n = 0, i, off;
    rtri__mesh_edge *e;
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
    off = RTRI__ADDRESS(mem) % sizeof(unsigned); /* (uintptr_t: no cast, -Wuseless-cast) */
    off = (sizeof(unsigned) - off) % sizeof(unsigned);
    e = RTRI__CAST(rtri__mesh_edge *, RTRI__CAST(void *, RTRI__CAST(char *, mem) + off));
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
    rtri__mesh_edge_sort(e, n);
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


/* blocks start on a cache line; each coordinate array of a block is one */
#define RTRI__ALIGN 64
/* the VERTS query prefetches the block this many ahead on sets of more
   than PREFETCH_MIN bytes (past a typical L2; on smaller sets the
   hardware's prefetcher keeps up and the instructions only cost: see
   docs/avx512.md; the plane query is faster without) */
#define RTRI__PREFETCH_AHEAD 6
#define RTRI__PREFETCH_MIN (1u << 20)
#if defined(__GNUC__)
#define RTRI__PREFETCH(p) __builtin_prefetch(p)
#else
#define RTRI__PREFETCH(p) ((void)(p))
#endif

/* index of the lowest set bit of a nonzero mask (the batch's lanes, the
   BVH's children) */
RTRI__API int rtri__lowest_bit(unsigned mask)
{
#if defined(__GNUC__)
    return __builtin_ctz(mask);
#else
    int k = 0;
    while (!((mask >> k) & 1u)) k++;
    return k;
#endif
}

/* The lane backend: "simd" (AVX2 or NEON intrinsics) where available, and
   "portable" (plain C the compiler vectorizes) always, as the reference the
   tests compare the explicit one with.  32-bit Arm NEON has no vdivq or
   float64x2_t: portable there. */
#if !defined(RTRI_NO_SIMD) && defined(__AVX512F__)
#include <immintrin.h>
#define RTRI_BATCH_PATH "avx512"
#define RTRI__SIMD_AVX512
#elif !defined(RTRI_NO_SIMD) && defined(__AVX2__)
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
/* SSE2, every x86-64's baseline: the inside queries' box filters */
#if !defined(RTRI_NO_SIMD) && (defined(__SSE2__) || defined(_M_X64) || \
                               (defined(_M_IX86_FP) && _M_IX86_FP >= 2))
#include <emmintrin.h>
#define RTRI__SSE2
#endif
/* The watertight test's hit path in double (rtri__plane_t and the point
   check, rtri__wt_near) on the three axes as lanes of one AVX register,
   where the batch's AVX2 or AVX-512 path is compiled: the same operations
   on each lane, sums in the scalar's order, so the same bits of t and dt
   and the same verdicts (check_hit_avx in tests/bvh/test_bvh.c compares
   them with the scalar forms) in about a third of the instructions: the
   scalar forms took about 240 of a BVH confirmation's 466 on fandisk's
   primary rays, 335 with these (callgrind, docs/bvh.md). */
#if defined(RTRI__SIMD_AVX2) || defined(RTRI__SIMD_AVX512)
#define RTRI__HIT_AVX
/* (x, y, z, 0) */
RTRI__API __m256d rtri__lanes3(double x, double y, double z) { return _mm256_set_pd(0, z, y, x); }
RTRI__API __m256d rtri__abs_avx(__m256d a) { return _mm256_andnot_pd(_mm256_set1_pd(-0.0), a); }
/* (lane 0 + lane 1) + lane 2: the scalar sum's bits */
RTRI__API double rtri__sum3_avx(__m256d a)
{
    const __m128d lo = _mm256_castpd256_pd128(a), hi = _mm256_extractf128_pd(a, 1);
    return _mm_cvtsd_f64(_mm_add_sd(_mm_add_sd(lo, _mm_unpackhi_pd(lo, lo)), hi));
}
/* the largest lane, of lanes that are >= 0 and not NaN (any order: exact) */
RTRI__API double rtri__max4_avx(__m256d a)
{
    const __m128d m = _mm_max_pd(_mm256_castpd256_pd128(a), _mm256_extractf128_pd(a, 1));
    return _mm_cvtsd_f64(_mm_max_sd(m, _mm_unpackhi_pd(m, m)));
}
/* rtri__plane_t on lanes: p0, p1, p2, o, d as (x, y, z, 0) */
RTRI__API int rtri__plane_t_avx(__m256d p0, __m256d p1, __m256d p2, __m256d o, __m256d d,
                                double *t, double *dt)
{
    const __m256d q = _mm256_sub_pd(p0, o), f1 = _mm256_sub_pd(p1, p0), f2 = _mm256_sub_pd(p2, p0);
    /* n = f1 x f2 = f1.yzx f2.zxy - f1.zxy f2.yzx */
    const __m256d f1_yzx = _mm256_permute4x64_pd(f1, _MM_SHUFFLE(3, 0, 2, 1));
    const __m256d f1_zxy = _mm256_permute4x64_pd(f1, _MM_SHUFFLE(3, 1, 0, 2));
    const __m256d f2_yzx = _mm256_permute4x64_pd(f2, _MM_SHUFFLE(3, 0, 2, 1));
    const __m256d f2_zxy = _mm256_permute4x64_pd(f2, _MM_SHUFFLE(3, 1, 0, 2));
    const __m256d pa = _mm256_mul_pd(f1_yzx, f2_zxy), pb = _mm256_mul_pd(f1_zxy, f2_yzx);
    const __m256d n = _mm256_sub_pd(pa, pb);
    const __m256d b = _mm256_add_pd(_mm256_add_pd(rtri__abs_avx(pa), rtri__abs_avx(pb)), rtri__abs_avx(n));
    const double num = rtri__sum3_avx(_mm256_mul_pd(n, q));
    const double den = rtri__sum3_avx(_mm256_mul_pd(n, d));
    const double dnum = RTRI__GAMMA(9) * rtri__sum3_avx(_mm256_mul_pd(b, rtri__abs_avx(q)));
    const double dden = RTRI__GAMMA(8) * rtri__sum3_avx(_mm256_mul_pd(b, rtri__abs_avx(d)));
    if (!(fabs(den) > dden)) return 0;
    *t = num / den;
    *dt = (dnum + fabs(*t) * dden) / (fabs(den) - dden) * (1.0 + RTRI__GAMMA(2)) +
          RTRI__UNIT_ROUNDOFF_D * fabs(*t);
    return 1;
}
/* rtri__wt_near's verdict on lanes; unit: the 2D test's 16u of its
   precision */
RTRI__API int rtri__wt_near_avx(__m256d p0, __m256d p1, __m256d p2, __m256d o, __m256d d,
                                double t, double dt, double unit)
{
    const __m256d zero = _mm256_setzero_pd();
    /* max(e, m) is e > m ? e : m, the scalar's accumulation */
    __m256d e = _mm256_max_pd(rtri__abs_avx(_mm256_sub_pd(p0, o)), zero);
    double m, dmax, margin;
    __m256d p, mg, above, below;
    e = _mm256_max_pd(rtri__abs_avx(_mm256_sub_pd(p1, o)), e);
    e = _mm256_max_pd(rtri__abs_avx(_mm256_sub_pd(p2, o)), e);
    m = rtri__max4_avx(e);
    dmax = rtri__max4_avx(_mm256_max_pd(rtri__abs_avx(d), zero));
    margin = unit * m + dt * dmax + 4.0 * RTRI__UNIT_ROUNDOFF_D * (m + fabs(t) * dmax);
    p = _mm256_add_pd(o, _mm256_mul_pd(_mm256_set1_pd(t), d));
    mg = _mm256_set1_pd(margin);
    /* p >= v_i - margin for some i as p >= min_i v_i - margin (the rounded
       difference is monotonic in v_i), and so for the high end */
    above = _mm256_cmp_pd(p, _mm256_sub_pd(_mm256_min_pd(_mm256_min_pd(p0, p1), p2), mg), _CMP_GE_OQ);
    below = _mm256_cmp_pd(p, _mm256_add_pd(_mm256_max_pd(_mm256_max_pd(p0, p1), p2), mg), _CMP_LE_OQ);
    return (_mm256_movemask_pd(_mm256_and_pd(above, below)) & 7) == 7;
}
#endif
/* ---- BVH (the section of each precision pass below) ---- */
#ifndef RTRI_NO_BVH
#include <string.h>
#define RTRI_BVH_OK     RTRI_BATCH_OK
#define RTRI_BVH_EARG   RTRI_BATCH_EARG   /* NULL pointer, bad stride, too many triangles */
#define RTRI_BVH_EINDEX RTRI_BATCH_EINDEX /* an index >= nverts; bvh->bad names the triangle */
#define RTRI_BVH_ENOMEM RTRI_BATCH_ENOMEM /* RTRI_MALLOC returned NULL */
/* children per node: one AVX2 register of floats tests all eight boxes */
#define RTRI__BVH_WIDTH 8
/* triangles per leaf: one block of lanes tested together, one AVX register
   of the leaf filter: eight floats or four doubles (the float tree's leaves
   of eight, with rtri__bvh_cost, took 0.84-0.93x the time of leaves of
   four, docs/bvh.md) */
#define RTRI__BVH_LANES (RTRI__DOUBLE ? 4 : 8)
/* a child reference: 0 an empty slot (the root is nobody's child), an
   inner node's index, or RTRI__BVH_LEAF | leaf << 3 | (count - 1) */
#define RTRI__BVH_LEAF 0x80000000u
#define RTRI__BVH_MAX_TRIS (RTRI__CAST(size_t, 1) << 28) /* leaves fit in 28 bits */
/* the SAH's cost of a node visit, in triangle tests (docs/bvh.md) */
#define RTRI__BVH_NODE_COST 3.0
/* and of a leaf: a fixed part and a part per triangle (rtri__bvh_cost); the
   double tree's leaves of four keep the cost of a test per triangle */
#define RTRI__BVH_LEAF_COST_FIXED (RTRI__DOUBLE ? 0.0 : 2.0)
#define RTRI__BVH_LEAF_COST_LANE (RTRI__DOUBLE ? 1.0 : 0.25)
#define RTRI__BVH_BINS 16 /* SAH bins per axis */
/* ranges of at most this many prims get the exact SAH sweep */
#define RTRI__BVH_SMALL 8
/* the build's loops over triangles on a box's lanes at once: SSE2 on x86 */
#if !defined(RTRI_NO_SIMD) && (defined(__SSE2__) || defined(_M_X64))
#include <emmintrin.h>
#define RTRI__BVH_BUILD_SSE2
#endif
/* binary build depth past which splits are median splits, so the
   traversal stack is bounded whatever the input */
#define RTRI__BVH_SAH_DEPTH 48
/* the traversal stack: at most WIDTH - 1 entries pushed per level of a tree
   at most SAH_DEPTH + 30 levels deep */
#define RTRI__BVH_STACK ((RTRI__BVH_WIDTH - 1) * (RTRI__BVH_SAH_DEPTH + 30) + 1)
/* the leaf's scalar confirmations, out of the traversal loop: inlined,
   their three copies of the watertight core crowd the loop's registers */
#if defined(__GNUC__)
#define RTRI__BVH_OUTLINE static __attribute__((unused, noinline))
#elif defined(_MSC_VER)
#define RTRI__BVH_OUTLINE static __declspec(noinline)
#else
#define RTRI__BVH_OUTLINE static
#endif

/* the bits set in m, 0 <= m < 256 (a leaf's lanes): a table of each
   nibble's in a constant (no popcount instruction at the x86-64 baseline) */
RTRI__API int rtri__bvh_count8(unsigned m)
{
    const unsigned long long nibble_bits = 0x4332322132212110ull;
    return RTRI__CAST(int, ((nibble_bits >> (4 * (m & 15u))) & 15u) + ((nibble_bits >> (4 * (m >> 4 & 15u))) & 15u));
}

/* x rounded up to a multiple of 64 (cache lines) */
RTRI__API size_t rtri__bvh_align64(size_t x) { return (x + 63) & ~RTRI__CAST(size_t, 63); }
#endif /* RTRI_NO_BVH */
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

/* the float pass, then the double pass: each defines its precision's macros
   from RTRI__DOUBLE at its start and #undefs them at its end */
#define RTRI__DOUBLE 0
#include RTRI__SELF
#undef RTRI__DOUBLE
#define RTRI__DOUBLE 1
#include RTRI__SELF
#undef RTRI__DOUBLE

/* no private macro outlives the header (tests/compile checks the list) */
#undef RTRI__API
#undef RTRI__KERNEL
#undef RTRI__COLD
#undef RTRI__CAST
#undef RTRI__BYTES
#undef RTRI__AT
#undef RTRI__ADDRESS
#undef RTRI__UNIT_ROUNDOFF_D
#undef RTRI__GAMMA
#undef RTRI__ALIGN
#undef RTRI__PREFETCH_AHEAD
#undef RTRI__PREFETCH_MIN
#undef RTRI__PREFETCH
#undef RTRI__SIMD_AVX2
#undef RTRI__SIMD_AVX512
#undef RTRI__BVH_WIDTH
#undef RTRI__BVH_LANES
#undef RTRI__BVH_LEAF
#undef RTRI__BVH_RAISED
#undef RTRI__BVH_SCALED
#undef RTRI__BVH_FUSED
#undef RTRI__BVH_MAX_TRIS
#undef RTRI__BVH_NODE_COST
#undef RTRI__BVH_LEAF_COST_FIXED
#undef RTRI__BVH_LEAF_COST_LANE
#undef RTRI__BVH_BINS
#undef RTRI__BVH_SMALL
#undef RTRI__BVH_BUILD_SSE2
#undef RTRI__BVH_SAH_DEPTH
#undef RTRI__BVH_STACK
#undef RTRI__BVH_OUTLINE
#undef RTRI__SIMD_NEON
#undef RTRI__SSE2
#undef RTRI__HIT_AVX
#undef RTRI__EXACT_FMA
#undef RTRI__O2_BOUND
#undef RTRI__O3_BOUND
#undef RTRI__TINY
#undef RTRI__SELF
#ifdef RTRI__FP_PRAGMAS
#undef RTRI__FP_PRAGMAS
#pragma STDC FP_CONTRACT DEFAULT
#endif
#endif /* RTRI_H */

#elif !defined(RTRI__OP)
/* ====== one precision: RTRI__REAL, RTRI__FN(name), RTRI__TYPE(name) ====== */

/* the pass macros of this precision (docs/design.md has the table) */
#if !RTRI__DOUBLE
#define RTRI__REAL float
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
#define RTRI__DET_LO 1e-19f /* the scale guards: see "Scale" above rtri_moller */
#define RTRI__DET_HI 1e19f
#define RTRI__SCALE_EXP 16
#else
#define RTRI__REAL double
#define RTRI__FN(name) name##_d
#define RTRI__TYPE(name) name##d
#define RTRI__MATH(name) name
#define RTRI__REAL_MAX DBL_MAX
#define RTRI__REAL_INF HUGE_VAL
#define RTRI__UNIT_ROUNDOFF RTRI__UNIT_ROUNDOFF_D
#define RTRI__REAL_TINY (DBL_MIN * DBL_EPSILON)
#define RTRI__TO_REAL(x) (x) /* no cast: g++ -Wuseless-cast */
#define RTRI__TO_DOUBLE(x) (x)
#define RTRI__BLOCK_LANES 8
#define RTRI__DET_LO 1e-150
#define RTRI__DET_HI 1e150
#define RTRI__SCALE_EXP 128
#endif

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
    double dk[3];          /* dir, permuted, in double: the hit path's plane and point */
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

/* ---------------- scale ---------------- */
/* Scale.  Scaling the scene (vertices and origin) by 2^-es and dir by
   2^-ed is exact and changes no rounding, so it changes no verdict, u or v,
   and t only by 2^(ed-es) -- unless a product overflows or underflows.
   Moller-Trumbore's det, u, v grow as scene^2 * dir and t*det as scene^3,
   the double watertight test's edge functions as scene^2 and its t's
   numerator as scene^3: so each routine checks one quantity it already
   has, det, against RTRI__DET_LO/HI (float 1e-19..1e19, double
   1e-150..1e150), which leave room for every product of the test, t*det
   included, at any scene of ordinary shape whose direction scales with it
   or stays (t*det ~ det^(3/2) or det * scene: float within 1e+-29, double
   1e+-225), and only outside it asks rtri__rescale whether the scale is the
   cause: then it reruns the test on the scene scaled to largest coordinate
   in [1/2, 1) and dir likewise (exact powers of two). */

/* the largest |component| of v and m (infinity propagates; a NaN may be
   dropped, harmless: every test rejects NaN input at any scale) */
RTRI__API RTRI__REAL RTRI__FN(rtri__maxabs)(RTRI__REAL m, RTRI__TYPE(rtri_vec3) v)
{
    RTRI__REAL ax = RTRI__MATH(fabs)(v.x), ay = RTRI__MATH(fabs)(v.y);
    RTRI__REAL az = RTRI__MATH(fabs)(v.z);
    m = ax <= m ? m : ax;
    m = ay <= m ? m : ay;
    return az <= m ? m : az;
}

RTRI__API RTRI__TYPE(rtri_vec3) RTRI__FN(rtri__ldexp3)(RTRI__TYPE(rtri_vec3) v, int e)
{
    return RTRI__FN(rtri_vec3)(RTRI__MATH(ldexp)(v.x, e), RTRI__MATH(ldexp)(v.y, e),
                               RTRI__MATH(ldexp)(v.z, e));
}

/* The rescue's question: is the scale the problem?  *es, *ed: the
   binary exponents (frexp) of the largest |coordinate| of the scene (m)
   and of dir (md).  Returns 1 when either lies outside
   [-RTRI__SCALE_EXP, RTRI__SCALE_EXP] (rescale), 0 when both are inside or
   when m, md is zero or not finite (the test's own verdict stands). */
RTRI__API int RTRI__FN(rtri__rescale)(RTRI__REAL m, RTRI__REAL md, int *es, int *ed)
{
    if (!(m > 0 && m <= RTRI__REAL_MAX && md > 0 && md <= RTRI__REAL_MAX)) return 0;
    (void)RTRI__MATH(frexp)(m, es);
    (void)RTRI__MATH(frexp)(md, ed);
    return (*es < -RTRI__SCALE_EXP) + (*es > RTRI__SCALE_EXP) + (*ed < -RTRI__SCALE_EXP) +
               (*ed > RTRI__SCALE_EXP) != 0;
}

/* ray with the scene scaled by 2^-es, dir by 2^-ed: t scales by 2^(ed-es) */
RTRI__API RTRI__TYPE(rtri_ray) RTRI__FN(rtri__scaled_ray)(const RTRI__TYPE(rtri_ray) *ray, int es,
                                                          int ed)
{
    RTRI__TYPE(rtri_ray) r;
    r.org = RTRI__FN(rtri__ldexp3)(ray->org, -es);
    r.dir = RTRI__FN(rtri__ldexp3)(ray->dir, -ed);
    r.tmin = RTRI__MATH(ldexp)(ray->tmin, ed - es);
    r.tmax = RTRI__MATH(ldexp)(ray->tmax, ed - es);
    return r;
}

/* a hit h of the scaled problem back in the caller's: t by 2^e, checked
   against the caller's interval (ldexp of tmin, tmax may have rounded) */
RTRI__API int RTRI__FN(rtri__unscale_hit)(const RTRI__TYPE(rtri_ray) *ray,
                                          const RTRI__TYPE(rtri_hit) *h, int e,
                                          RTRI__TYPE(rtri_hit) *hit)
{
    RTRI__REAL t = RTRI__MATH(ldexp)(h->t, e);
    if (!(t > ray->tmin && t < ray->tmax && t <= RTRI__REAL_MAX)) return 0;
    hit->t = t;
    hit->u = h->u;
    hit->v = h->v;
    hit->front = h->front;
    return 1;
}

/* ---------------- Moller-Trumbore ---------------- */
RTRI__COLD int RTRI__FN(rtri__moller_wide)(const RTRI__TYPE(rtri_ray) *ray, RTRI__TYPE(rtri_vec3) v0,
                                          RTRI__TYPE(rtri_vec3) v1, RTRI__TYPE(rtri_vec3) v2,
                                          unsigned flags, RTRI__TYPE(rtri_hit) *hit);

/* Branch-light: everything is computed, then one combined test, which a
   closest-hit loop predicts well (most triangles miss); the divisions are
   done for hits only.  wide: 1 in rtri_moller (the scale guards), 0 in
   the rescaled rerun. */
RTRI__KERNEL int RTRI__FN(rtri__moller_core)(const RTRI__TYPE(rtri_ray) *ray,
                                             RTRI__TYPE(rtri_vec3) v0, RTRI__TYPE(rtri_vec3) v1,
                                             RTRI__TYPE(rtri_vec3) v2, unsigned flags,
                                             RTRI__TYPE(rtri_hit) *hit, int wide)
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
       u <= adet follows from the full test, so no verdict changes.  Out of
       the scale guard on det the rejection may be over- or underflow's:
       the rescue decides (here and below, for every verdict; in tail
       position, and cold: the common path keeps no frame for it). */
    if ((u >= 0) + (u <= adet) != 2) {
        if (!wide || (adet >= RTRI__DET_LO) + (adet <= RTRI__DET_HI) == 2) return 0;
        return RTRI__FN(rtri__moller_wide)(ray, v0, v1, v2, flags, hit);
    }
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
    if (wide && (adet >= RTRI__DET_LO) + (adet <= RTRI__DET_HI) != 2)
        return RTRI__FN(rtri__moller_wide)(ray, v0, v1, v2, flags, hit);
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

/* the rescue, the whole answer: when the scale is not the cause, the
   test itself without the guards (the caller's own verdict, recomputed),
   else the test on the rescaled problem.  Called in tail position, so the
   common path keeps no frame for it. */
RTRI__COLD int RTRI__FN(rtri__moller_wide)(const RTRI__TYPE(rtri_ray) *ray, RTRI__TYPE(rtri_vec3) v0,
                                          RTRI__TYPE(rtri_vec3) v1, RTRI__TYPE(rtri_vec3) v2,
                                          unsigned flags, RTRI__TYPE(rtri_hit) *hit)
{
    RTRI__REAL m = RTRI__FN(rtri__maxabs)(0, v0);
    RTRI__TYPE(rtri_ray) r;
    RTRI__TYPE(rtri_hit) h;
    int es, ed;
    m = RTRI__FN(rtri__maxabs)(m, v1);
    m = RTRI__FN(rtri__maxabs)(m, v2);
    m = RTRI__FN(rtri__maxabs)(m, ray->org);
    if (!RTRI__FN(rtri__rescale)(m, RTRI__FN(rtri__maxabs)(0, ray->dir), &es, &ed))
        return RTRI__FN(rtri__moller_core)(ray, v0, v1, v2, flags, hit, 0);
    r = RTRI__FN(rtri__scaled_ray)(ray, es, ed);
    if (!RTRI__FN(rtri__moller_core)(&r, RTRI__FN(rtri__ldexp3)(v0, -es),
                                     RTRI__FN(rtri__ldexp3)(v1, -es),
                                     RTRI__FN(rtri__ldexp3)(v2, -es), flags, &h, 0))
        return 0;
    return RTRI__FN(rtri__unscale_hit)(ray, &h, es - ed, hit);
}

RTRI__API int RTRI__FN(rtri_moller)(const RTRI__TYPE(rtri_ray) *ray, RTRI__TYPE(rtri_vec3) v0,
                                    RTRI__TYPE(rtri_vec3) v1, RTRI__TYPE(rtri_vec3) v2,
                                    unsigned flags, RTRI__TYPE(rtri_hit) *hit)
{
    return RTRI__FN(rtri__moller_core)(ray, v0, v1, v2, flags, hit, 1);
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
    int k = 0;
    RTRI__TYPE(rtri_plane) r;
    static const RTRI__TYPE(rtri_plane) zero = {{0, 0, 0}, {0, 0, 0}, {0, 0, 0}, {0, 0, 0}};
    *tri = zero; /* a zero normal makes every test a miss */
    if (!RTRI__FN(rtri__finite3)(v0) || !RTRI__FN(rtri__finite3)(v1) ||
        !RTRI__FN(rtri__finite3)(v2))
        return 0;
    if (!(nn >= 1e-280 && nn <= 1e280)) {
        /* |N|^2 grows as the fourth power of the scene (double input past
           about 1e77 or below 1e-77): the edges scaled by 2^-k, the largest
           component in [1/2, 1), give N 2^-2k and n1, n2 2^k times too long,
           exactly (scaling only down, no product out of range) */
        double m = fabs(e1x), a[6];
        int i;
        a[0] = e1x; a[1] = e1y; a[2] = e1z; a[3] = e2x; a[4] = e2y; a[5] = e2z;
        for (i = 1; i < 6; i++) m = fabs(a[i]) > m ? fabs(a[i]) : m;
        if (!(m > 0 && m <= DBL_MAX)) return 0;
        (void)frexp(m, &k);
        for (i = 0; i < 6; i++) a[i] = ldexp(a[i], -k);
        e1x = a[0]; e1y = a[1]; e1z = a[2]; e2x = a[3]; e2y = a[4]; e2z = a[5];
        nx = e1y * e2z - e1z * e2y;
        ny = e1z * e2x - e1x * e2z;
        nz = e1x * e2y - e1y * e2x;
        nn = nx * nx + ny * ny + nz * nz;
        if (!(nn > 0)) return 0;
    }
    len = sqrt(nn);
    inn = ldexp(1.0 / nn, -k);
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
    r->dk[0] = RTRI__TO_DOUBLE(dx);
    r->dk[1] = RTRI__TO_DOUBLE(dy);
    r->dk[2] = RTRI__TO_DOUBLE(dz);
    dz = 1 / dz;
    r->sx = dx * dz;
    r->sy = dy * dz;
    return 1;
}

/* The 2D verdict and the plane's t must describe one point: org + t*dir
   within the triangle's bounding box, widened by the 2D test's error (16u
   of the largest |vertex - org|, as the BVH's box test) and by t's.  A ray
   almost in the triangle's plane can pass the 2D test (its rounded shear is
   a slightly different direction) while the plane meets the exact ray far
   from the triangle: such a "hit" is no point of the triangle, a miss. */
RTRI__API int RTRI__FN(rtri__wt_near)(const RTRI__TYPE(rtri__wtray) *r, RTRI__REAL px0,
                                      RTRI__REAL py0, RTRI__REAL pz0, RTRI__REAL px1,
                                      RTRI__REAL py1, RTRI__REAL pz1, RTRI__REAL px2,
                                      RTRI__REAL py2, RTRI__REAL pz2, double t, double dt)
{
    const double v[3][3] = {{RTRI__TO_DOUBLE(px0), RTRI__TO_DOUBLE(py0), RTRI__TO_DOUBLE(pz0)},
                            {RTRI__TO_DOUBLE(px1), RTRI__TO_DOUBLE(py1), RTRI__TO_DOUBLE(pz1)},
                            {RTRI__TO_DOUBLE(px2), RTRI__TO_DOUBLE(py2), RTRI__TO_DOUBLE(pz2)}};
    const double o[3] = {RTRI__TO_DOUBLE(r->ox), RTRI__TO_DOUBLE(r->oy), RTRI__TO_DOUBLE(r->oz)};
    const double *d = r->dk;
    double m = 0, dmax = 0, margin;
    int a, i, inside = 0;
    for (a = 0; a < 3; a++) {
        for (i = 0; i < 3; i++) {
            double e = fabs(v[i][a] - o[a]);
            m = e > m ? e : m;
        }
        dmax = fabs(d[a]) > dmax ? fabs(d[a]) : dmax;
    }
    /* 16u m (the 2D test), t's error along dir, 4 roundings of p */
    margin = 16.0 * RTRI__UNIT_ROUNDOFF * m + dt * dmax +
             4.0 * RTRI__UNIT_ROUNDOFF_D * (m + fabs(t) * dmax);
    for (a = 0; a < 3; a++) {
        /* p >= min_i v_i - margin as "p >= v_i - margin for some i" (the
           rounded difference is monotonic in v_i: the same verdict), and
           so for the high end: comparisons ORed, where the box's min and
           max compiled to branches (gcc sinks the conversions into them)
           that mispredicted on most hits (callgrind's branch simulation:
           0.6 a test on fandisk's primary hits) */
        double p = o[a] + t * d[a];
        int above_low = (p >= v[0][a] - margin) | (p >= v[1][a] - margin) | (p >= v[2][a] - margin);
        int below_high = (p <= v[0][a] + margin) | (p <= v[1][a] + margin) | (p <= v[2][a] + margin);
        inside += above_low + below_high;
    }
    return inside == 6;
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
#if defined(RTRI__HIT_AVX)
    const __m256d p0 = rtri__lanes3(RTRI__TO_DOUBLE(px0), RTRI__TO_DOUBLE(py0), RTRI__TO_DOUBLE(pz0));
    const __m256d p1 = rtri__lanes3(RTRI__TO_DOUBLE(px1), RTRI__TO_DOUBLE(py1), RTRI__TO_DOUBLE(pz1));
    const __m256d p2 = rtri__lanes3(RTRI__TO_DOUBLE(px2), RTRI__TO_DOUBLE(py2), RTRI__TO_DOUBLE(pz2));
    const __m256d o = rtri__lanes3(RTRI__TO_DOUBLE(r->ox), RTRI__TO_DOUBLE(r->oy), RTRI__TO_DOUBLE(r->oz));
    const __m256d d = rtri__lanes3(r->dk[0], r->dk[1], r->dk[2]);
    if (!rtri__plane_t_avx(p0, p1, p2, o, d, &t, &dt)) return 0;
#else
    if (!rtri__plane_t(RTRI__TO_DOUBLE(px0), RTRI__TO_DOUBLE(py0), RTRI__TO_DOUBLE(pz0),
                       RTRI__TO_DOUBLE(px1), RTRI__TO_DOUBLE(py1), RTRI__TO_DOUBLE(pz1),
                       RTRI__TO_DOUBLE(px2), RTRI__TO_DOUBLE(py2), RTRI__TO_DOUBLE(pz2),
                       RTRI__TO_DOUBLE(r->ox), RTRI__TO_DOUBLE(r->oy), RTRI__TO_DOUBLE(r->oz),
                       r->dk[0], r->dk[1], r->dk[2], &t, &dt))
        return 0; /* the plane is too uncertain to place the hit */
#endif
    if (!(t - dt > RTRI__TO_DOUBLE(ray->tmin) && t < RTRI__TO_DOUBLE(ray->tmax))) return 0;
#if defined(RTRI__HIT_AVX)
    if (!rtri__wt_near_avx(p0, p1, p2, o, d, t, dt, 16.0 * RTRI__UNIT_ROUNDOFF)) return 0;
#else
    if (!RTRI__FN(rtri__wt_near)(r, px0, py0, pz0, px1, py1, pz1, px2, py2, pz2, t, dt))
        return 0;
#endif
    tf = RTRI__TO_REAL(t);
    if (!(tf > ray->tmin && tf < ray->tmax)) return 0;
    hit->t = tf;
    hit->u = RTRI__TO_REAL(e1 / det);
    hit->v = RTRI__TO_REAL(e2 / det);
    hit->front = front;
    return 1;
}

/* RTRI_TIE_BREAK: some edge function is exactly zero and none has the
   other sign.  The origin moves to (e, e^2) in the sheared (x, y) plane, e
   infinitely small: E(a, b) = x_a y_b - y_a x_b (e0 = E(2, 1), e1 = E(0, 2),
   e2 = E(1, 0)) becomes E + e (y_a - y_b) + e^2 (x_b - x_a), so a zero E
   takes the sign of y_a - y_b, or when that is 0 of x_b - x_a: fixed by the
   edge's two sheared endpoints, opposite for its two directions.  Compared,
   not subtracted (no rounding; -0 equals +0).  The perturbed functions sum
   to det (the e terms cancel), so a hit keeps det's sign.  Returns 1 when
   the perturbed origin is inside. */
RTRI__COLD int RTRI__FN(rtri__wt_tie)(RTRI__REAL x0, RTRI__REAL y0, RTRI__REAL x1,
                                     RTRI__REAL y1, RTRI__REAL x2, RTRI__REAL y2, double e0,
                                     double e1, double e2)
{
    RTRI__REAL xa[3], ya[3], xb[3], yb[3];
    double e[3];
    int s[3], k;
    e[0] = e0; xa[0] = x2; ya[0] = y2; xb[0] = x1; yb[0] = y1;
    e[1] = e1; xa[1] = x0; ya[1] = y0; xb[1] = x2; yb[1] = y2;
    e[2] = e2; xa[2] = x1; ya[2] = y1; xb[2] = x0; yb[2] = y0;
    for (k = 0; k < 3; k++) {
        if (e[k] != 0)
            s[k] = e[k] > 0 ? 1 : -1;
        else if (ya[k] != yb[k])
            s[k] = ya[k] > yb[k] ? 1 : -1;
        else if (xb[k] != xa[k])
            s[k] = xb[k] > xa[k] ? 1 : -1;
        else
            return 0; /* the edge is a point in 2D: no area (det is 0 anyway) */
    }
    return s[0] == s[1] && s[1] == s[2];
}

#if RTRI__DOUBLE
RTRI__COLD int RTRI__FN(rtri__wt_wide)(const RTRI__TYPE(rtri__wtray) *r,
                                      const RTRI__TYPE(rtri_ray) *ray, RTRI__REAL px0,
                                      RTRI__REAL py0, RTRI__REAL pz0, RTRI__REAL px1,
                                      RTRI__REAL py1, RTRI__REAL pz1, RTRI__REAL px2,
                                      RTRI__REAL py2, RTRI__REAL pz2, unsigned flags,
                                      RTRI__TYPE(rtri_hit) *hit);
#endif

/* per-triangle part, on the vertices' (kx, ky, kz) components; wide: 1 in
   the public test (the scale guard), 0 in the rescaled rerun */
RTRI__KERNEL int RTRI__FN(rtri__wt_core)(const RTRI__TYPE(rtri__wtray) *r,
                                         const RTRI__TYPE(rtri_ray) *ray, RTRI__REAL px0,
                                         RTRI__REAL py0, RTRI__REAL pz0, RTRI__REAL px1,
                                         RTRI__REAL py1, RTRI__REAL pz1, RTRI__REAL px2,
                                         RTRI__REAL py2, RTRI__REAL pz2, unsigned flags,
                                         RTRI__TYPE(rtri_hit) *hit, int wide)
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
    /* RTRI_TIE_BREAK, on the rare hit with an exactly zero edge function */
    if ((flags & RTRI_TIE_BREAK) && ok && ((lo == 0) | (hi == 0)))
        ok = RTRI__FN(rtri__wt_tie)(x0, y0, x1, y1, x2, y2, e0, e1, e2);
    if (flags & RTRI_CULL_BACK) ok &= front;
    if (flags & RTRI_CULL_FRONT) ok &= !front;
#if RTRI__DOUBLE
    /* the scale guard (see "Scale"): the edge functions' products, exact
       in sign only above 2^-969, and t's numerator (scene^3) stay in range
       while |det| (scene^2) does.  float needs none: products of floats are
       exact in double, and their triple products stay far inside it.  The
       batch and BVH filters stay conservative: a rescaled scalar's sheared
       coordinates are 2^-es times the unscaled ones, exactly, so its exact
       edge signs are those the filters' bound was proved against. */
    if (wide && (fabs(det) >= RTRI__DET_LO) + (fabs(det) <= RTRI__DET_HI) != 2)
        return RTRI__FN(rtri__wt_wide)(r, ray, px0, py0, pz0, px1, py1, pz1, px2, py2, pz2, flags,
                                       hit);
#else
    (void)wide;
#endif
    if (!ok) return 0;
    return RTRI__FN(rtri__wt_finish)(r, ray, px0, py0, pz0, px1, py1, pz1, px2, py2, pz2, e1,
                                     e2, det, front, hit);
}

#if RTRI__DOUBLE
/* the rescue, the whole answer (as rtri__moller_wide): the core without
   the guard when the scale is not the cause, else on the scene scaled by
   2^-es (dir unchanged: the shear is that of dir's ratios) */
RTRI__COLD int RTRI__FN(rtri__wt_wide)(const RTRI__TYPE(rtri__wtray) *r,
                                      const RTRI__TYPE(rtri_ray) *ray, RTRI__REAL px0,
                                      RTRI__REAL py0, RTRI__REAL pz0, RTRI__REAL px1,
                                      RTRI__REAL py1, RTRI__REAL pz1, RTRI__REAL px2,
                                      RTRI__REAL py2, RTRI__REAL pz2, unsigned flags,
                                      RTRI__TYPE(rtri_hit) *hit)
{
    RTRI__TYPE(rtri__wtray) rs = *r;
    RTRI__TYPE(rtri_ray) ys;
    RTRI__TYPE(rtri_hit) h;
    RTRI__REAL m = RTRI__FN(rtri__maxabs)(0, RTRI__FN(rtri_vec3)(px0, py0, pz0));
    int es, ed;
    m = RTRI__FN(rtri__maxabs)(m, RTRI__FN(rtri_vec3)(px1, py1, pz1));
    m = RTRI__FN(rtri__maxabs)(m, RTRI__FN(rtri_vec3)(px2, py2, pz2));
    m = RTRI__FN(rtri__maxabs)(m, ray->org);
    if (!RTRI__FN(rtri__rescale)(m, 1, &es, &ed))
        return RTRI__FN(rtri__wt_core)(r, ray, px0, py0, pz0, px1, py1, pz1, px2, py2, pz2, flags,
                                       hit, 0);
    ys = RTRI__FN(rtri__scaled_ray)(ray, es, 0);
    rs.ox = ldexp(r->ox, -es);
    rs.oy = ldexp(r->oy, -es);
    rs.oz = ldexp(r->oz, -es);
    if (!RTRI__FN(rtri__wt_core)(&rs, &ys, ldexp(px0, -es), ldexp(py0, -es), ldexp(pz0, -es),
                                 ldexp(px1, -es), ldexp(py1, -es), ldexp(pz1, -es),
                                 ldexp(px2, -es), ldexp(py2, -es), ldexp(pz2, -es), flags, &h,
                                 0))
        return 0;
    return RTRI__FN(rtri__unscale_hit)(ray, &h, es, hit);
}
#endif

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
                                       v2.x, flags, hit, 1);
    case 1:
        return RTRI__FN(rtri__wt_core)(r, ray, v0.z, v0.x, v0.y, v1.z, v1.x, v1.y, v2.z, v2.x,
                                       v2.y, flags, hit, 1);
    default:
        return RTRI__FN(rtri__wt_core)(r, ray, v0.x, v0.y, v0.z, v1.x, v1.y, v1.z, v2.x, v2.y,
                                       v2.z, flags, hit, 1);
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

/* ---------------- point in mesh, brute force (issue 11) ---------------- */
/* every triangle by rtri__cross_axis_d along the ray p + t e_axis, t > 0;
   verts packed x, y, z; idx NULL: a soup.  Returns 1/0 (the parity),
   RTRI_ON_SURFACE or RTRI_INSIDE_EINPUT; *count, *winding on 0 and 1. */
RTRI__API int RTRI__FN(rtri__brute)(const RTRI__REAL *verts, size_t nverts, const unsigned *idx,
                                    size_t ntris, const double p[3], int axis, size_t *count,
                                    int *winding)
{
    size_t t, k, cnt = 0;
    int w = 0;
    if (!verts && nverts) return RTRI_INSIDE_EINPUT;
    if (!rtri__exact_finite3(p)) return RTRI_INSIDE_EINPUT;
    for (t = 0; t < ntris; t++) {
        double v[3][3];
        int r;
        for (k = 0; k < 3; k++) {
            size_t vi = idx ? RTRI__CAST(size_t, idx[3 * t + k]) : 3 * t + k;
            if (vi >= nverts) return RTRI_INSIDE_EINPUT;
            v[k][0] = RTRI__TO_DOUBLE(verts[3 * vi]);
            v[k][1] = RTRI__TO_DOUBLE(verts[3 * vi + 1]);
            v[k][2] = RTRI__TO_DOUBLE(verts[3 * vi + 2]);
            if (!rtri__exact_finite3(v[k])) return RTRI_INSIDE_EINPUT;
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
    return RTRI__CAST(int, cnt & 1u);
}

RTRI__API int RTRI__FN(rtri_winding_brute)(const RTRI__REAL *verts, size_t nverts,
                                           const unsigned *idx, size_t ntris,
                                           const RTRI__REAL p[3], int *winding)
{
    double pd[3];
    size_t cnt;
    int w = 0, r;
    if (!p) return RTRI_INSIDE_EINPUT;
    pd[0] = RTRI__TO_DOUBLE(p[0]);
    pd[1] = RTRI__TO_DOUBLE(p[1]);
    pd[2] = RTRI__TO_DOUBLE(p[2]);
    r = RTRI__FN(rtri__brute)(verts, nverts, idx, ntris, pd, 0, &cnt, &w);
    if (winding) *winding = w;
    return r;
}

RTRI__API int RTRI__FN(rtri_inside_brute)(const RTRI__REAL *verts, size_t nverts,
                                          const unsigned *idx, size_t ntris, const RTRI__REAL p[3])
{
    return RTRI__FN(rtri_winding_brute)(verts, nverts, idx, ntris, p, RTRI__CAST(int *, NULL));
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
     vec:  set(x) load(p: 64-byte aligned) add sub mul div max min neg
           abs flip(a, s) (a negated where s's sign bit is set)
           maxabs(m, x) (max(m, |x|) for m >= 0)
     mask: gt lt ge le (C's comparisons: false on NaN) and or andnot
           (~a & b)
     a block's mask, type RTRI__ACC: acc_start, acc_put(acc, h, mask of
           the step at lane h), acc_bits (bit k = lane k)
   Backends: portable, then simd (AVX-512, or AVX2 / NEON). */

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
RTRI__KERNEL RTRI__VEC RTRI__OP(min)(RTRI__VEC a, RTRI__VEC b) { return a < b ? a : b; }
RTRI__KERNEL RTRI__VEC RTRI__OP(neg)(RTRI__VEC a) { return -a; }
RTRI__KERNEL RTRI__VEC RTRI__OP(abs)(RTRI__VEC a) { return RTRI__MATH(fabs)(a); }
RTRI__KERNEL RTRI__VEC RTRI__OP(maxabs)(RTRI__VEC m, RTRI__VEC x) { return RTRI__OP(max)(m, RTRI__OP(abs)(x)); }
/* a, negated where s has its sign bit set (a NaN stays a NaN) */
RTRI__KERNEL RTRI__VEC RTRI__OP(flip)(RTRI__VEC a, RTRI__VEC s) { return RTRI__FN(rtri__sign)(s) * a; }
RTRI__KERNEL RTRI__VMASK RTRI__OP(gt)(RTRI__VEC a, RTRI__VEC b) { return a > b; }
RTRI__KERNEL RTRI__VMASK RTRI__OP(lt)(RTRI__VEC a, RTRI__VEC b) { return a < b; }
RTRI__KERNEL RTRI__VMASK RTRI__OP(ge)(RTRI__VEC a, RTRI__VEC b) { return a >= b; }
RTRI__KERNEL RTRI__VMASK RTRI__OP(le)(RTRI__VEC a, RTRI__VEC b) { return a <= b; }
RTRI__KERNEL RTRI__VMASK RTRI__OP(and)(RTRI__VMASK a, RTRI__VMASK b) { return a & b; }
RTRI__KERNEL RTRI__VMASK RTRI__OP(or)(RTRI__VMASK a, RTRI__VMASK b) { return a | b; }
RTRI__KERNEL RTRI__VMASK RTRI__OP(andnot)(RTRI__VMASK a, RTRI__VMASK b) { return (1 - a) & b; }
/* a | ~b; as or(a, andnot(b, 1)) gcc 12 leaves the double Moller lanes
   scalar (2.3x slower), as a | (b ^ 1) it vectorizes them */
RTRI__KERNEL RTRI__VMASK RTRI__OP(orn)(RTRI__VMASK a, RTRI__VMASK b) { return a | (b ^ 1); }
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

#if defined(RTRI__SIMD_AVX512)
/* simd, AVX-512 (AVX-512F only): a step is one register, a whole block (16
   floats, 8 doubles); comparisons give mask registers (__mmask16,
   __mmask8), combined with C's bit operators, and a block's mask is the
   last one itself.  Bit operations on reals through the integer forms
   (_mm512_and_ps needs AVX-512DQ). */
#if RTRI__DOUBLE
#define RTRI__VEC __m512d
#define RTRI__VMASK __mmask8
#define RTRI__Z(op) _mm512_##op##_pd
#define RTRI__ZBITS(a) _mm512_castpd_si512(a)
#define RTRI__ZREAL(a) _mm512_castsi512_pd(a)
#define RTRI__ZCMP(a, b, c) _mm512_cmp_pd_mask(a, b, c)
#else
#define RTRI__VEC __m512
#define RTRI__VMASK __mmask16
#define RTRI__Z(op) _mm512_##op##_ps
#define RTRI__ZBITS(a) _mm512_castps_si512(a)
#define RTRI__ZREAL(a) _mm512_castsi512_ps(a)
#define RTRI__ZCMP(a, b, c) _mm512_cmp_ps_mask(a, b, c)
#endif
#define RTRI__STEP RTRI__BLOCK_LANES
#define RTRI__OP(name) RTRI__FN(rtri__simd_##name)
/* the sign bit of every lane, as integer bits */
#define RTRI__ZSIGN RTRI__ZBITS(RTRI__Z(set1)(RTRI__TO_REAL(-0.0)))
RTRI__KERNEL RTRI__VEC RTRI__OP(set)(RTRI__REAL x) { return RTRI__Z(set1)(x); }
RTRI__KERNEL RTRI__VEC RTRI__OP(load)(const RTRI__REAL *p) { return RTRI__Z(load)(p); }
RTRI__KERNEL RTRI__VEC RTRI__OP(add)(RTRI__VEC a, RTRI__VEC b) { return RTRI__Z(add)(a, b); }
RTRI__KERNEL RTRI__VEC RTRI__OP(sub)(RTRI__VEC a, RTRI__VEC b) { return RTRI__Z(sub)(a, b); }
RTRI__KERNEL RTRI__VEC RTRI__OP(mul)(RTRI__VEC a, RTRI__VEC b) { return RTRI__Z(mul)(a, b); }
RTRI__KERNEL RTRI__VEC RTRI__OP(div)(RTRI__VEC a, RTRI__VEC b) { return RTRI__Z(div)(a, b); }
/* VMAXPS/VMAXPD: a > b ? a : b, b when either is NaN (as AVX2) */
RTRI__KERNEL RTRI__VEC RTRI__OP(max)(RTRI__VEC a, RTRI__VEC b) { return RTRI__Z(max)(a, b); }
RTRI__KERNEL RTRI__VEC RTRI__OP(min)(RTRI__VEC a, RTRI__VEC b) { return RTRI__Z(min)(a, b); }
RTRI__KERNEL RTRI__VEC RTRI__OP(neg)(RTRI__VEC a)
{
    return RTRI__ZREAL(_mm512_xor_si512(RTRI__ZBITS(a), RTRI__ZSIGN));
}
RTRI__KERNEL RTRI__VEC RTRI__OP(abs)(RTRI__VEC a)
{
    return RTRI__ZREAL(_mm512_andnot_si512(RTRI__ZSIGN, RTRI__ZBITS(a)));
}
/* AVX-512DQ's VRANGE, imm 0xb: the larger magnitude, sign cleared, in one
   instruction (a NaN comes out a NaN: the watertight bound is then NaN and
   keeps its lanes) */
RTRI__KERNEL RTRI__VEC RTRI__OP(maxabs)(RTRI__VEC m, RTRI__VEC x)
{
#if defined(__AVX512DQ__)
    return RTRI__Z(range)(m, x, 0xb);
#else
    return RTRI__OP(max)(m, RTRI__OP(abs)(x));
#endif
}
/* a ^ (s & sign bit) in one instruction (0x78: the truth table of
   A ^ (B & C)) */
RTRI__KERNEL RTRI__VEC RTRI__OP(flip)(RTRI__VEC a, RTRI__VEC s)
{
    return RTRI__ZREAL(_mm512_ternarylogic_epi32(RTRI__ZBITS(a), RTRI__ZBITS(s), RTRI__ZSIGN, 0x78));
}
/* ordered, quiet: false when either side is NaN, as C's comparisons are */
RTRI__KERNEL RTRI__VMASK RTRI__OP(gt)(RTRI__VEC a, RTRI__VEC b) { return RTRI__ZCMP(a, b, _CMP_GT_OQ); }
RTRI__KERNEL RTRI__VMASK RTRI__OP(lt)(RTRI__VEC a, RTRI__VEC b) { return RTRI__ZCMP(a, b, _CMP_LT_OQ); }
RTRI__KERNEL RTRI__VMASK RTRI__OP(ge)(RTRI__VEC a, RTRI__VEC b) { return RTRI__ZCMP(a, b, _CMP_GE_OQ); }
RTRI__KERNEL RTRI__VMASK RTRI__OP(le)(RTRI__VEC a, RTRI__VEC b) { return RTRI__ZCMP(a, b, _CMP_LE_OQ); }
RTRI__KERNEL RTRI__VMASK RTRI__OP(and)(RTRI__VMASK a, RTRI__VMASK b) { return RTRI__CAST(RTRI__VMASK, a & b); }
RTRI__KERNEL RTRI__VMASK RTRI__OP(or)(RTRI__VMASK a, RTRI__VMASK b) { return RTRI__CAST(RTRI__VMASK, a | b); }
RTRI__KERNEL RTRI__VMASK RTRI__OP(andnot)(RTRI__VMASK a, RTRI__VMASK b) { return RTRI__CAST(RTRI__VMASK, ~a & b); }
RTRI__KERNEL RTRI__VMASK RTRI__OP(orn)(RTRI__VMASK a, RTRI__VMASK b) { return RTRI__CAST(RTRI__VMASK, a | ~b); }
/* a block's mask: the one step's mask register */
typedef struct RTRI__TYPE(rtri__simd_acc) {
    unsigned bits;
} RTRI__TYPE(rtri__simd_acc);
#define RTRI__ACC RTRI__TYPE(rtri__simd_acc)
RTRI__KERNEL void RTRI__OP(acc_start)(RTRI__ACC *acc) { acc->bits = 0; }
RTRI__KERNEL void RTRI__OP(acc_put)(RTRI__ACC *acc, size_t h, RTRI__VMASK ok)
{
    (void)h; /* always 0: one step per block */
    acc->bits = ok;
}
RTRI__KERNEL unsigned RTRI__OP(acc_bits)(RTRI__ACC *acc) { return acc->bits; }
#include RTRI__SELF
#undef RTRI__VEC
#undef RTRI__VMASK
#undef RTRI__ACC
#undef RTRI__STEP
#undef RTRI__OP
#undef RTRI__Z
#undef RTRI__ZBITS
#undef RTRI__ZREAL
#undef RTRI__ZSIGN
#undef RTRI__ZCMP
#define RTRI__BLOCK_MASK(name) RTRI__FN(rtri__simd_mask_##name)
#elif defined(RTRI__SIMD_AVX2) || defined(RTRI__SIMD_NEON)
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
#define RTRI__SIMD_MIN(a, b) RTRI__AVX(min)(a, b) /* a < b ? a : b */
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
#define RTRI__SIMD_MIN(a, b) RTRI__NEON(vminq)(a, b)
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
RTRI__KERNEL RTRI__VEC RTRI__OP(min)(RTRI__VEC a, RTRI__VEC b)
{
    RTRI__VEC o;
    int i;
    for (i = 0; i < RTRI__SIMD_REGS; i++) o.reg[i] = RTRI__SIMD_MIN(a.reg[i], b.reg[i]);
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
RTRI__KERNEL RTRI__VMASK RTRI__OP(orn)(RTRI__VMASK a, RTRI__VMASK b)
{
    const RTRI__VEC z = RTRI__OP(set)(0);
    return RTRI__OP(or)(a, RTRI__OP(andnot)(b, RTRI__OP(le)(z, z)));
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
RTRI__KERNEL RTRI__VEC RTRI__OP(maxabs)(RTRI__VEC m, RTRI__VEC x) { return RTRI__OP(max)(m, RTRI__OP(abs)(x)); }
RTRI__KERNEL RTRI__VEC RTRI__OP(flip)(RTRI__VEC a, RTRI__VEC s)
{
    RTRI__VEC o;
    int i;
    for (i = 0; i < RTRI__SIMD_REGS; i++)
        o.reg[i] = RTRI__SIMD_XOR(a.reg[i], RTRI__SIMD_AND(s.reg[i], RTRI__SIMD_SET(RTRI__TO_REAL(-0.0))));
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
#undef RTRI__SIMD_MIN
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
    /* the scalar confirmation's flags (the tie rule only narrows the hits,
       so the watertight filter stays conservative) */
    const unsigned cull = flags & (RTRI_CULL_BACK | RTRI_CULL_FRONT | RTRI_TIE_BREAK);
    const unsigned kind = method == 1 ? RTRI_BATCH_PLANE : RTRI_BATCH_VERTS;
    const size_t bsize = RTRI__FN(rtri__batch_bsize)(kind);
    RTRI__TYPE(rtri_ray) ray;
    RTRI__TYPE(rtri__wtray) r;
    RTRI__TYPE(rtri_hit) h, best;
    size_t bl, besti = 0, ox = 0, oy = 0, oz = 0;
    int found = 0, prefetch;
    unsigned last; /* the lanes of the last block that hold triangles */
    if (!set || !ray0 || !hit || set->kind != kind) return 0;
    last = set->count % RTRI__BLOCK_LANES ? (1u << set->count % RTRI__BLOCK_LANES) - 1u : ~0u;
    prefetch = method != 1 && set->nblocks > RTRI__PREFETCH_MIN / (bsize * sizeof(RTRI__REAL));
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
        if (prefetch && bl + RTRI__PREFETCH_AHEAD < set->nblocks)
            RTRI__FN(rtri__prefetch)(b + RTRI__PREFETCH_AHEAD * bsize);
        if (method == 0)
            mask = RTRI__BLOCK_MASK(moller)(b, &ray, cb, cf);
        else if (method == 1)
            mask = RTRI__BLOCK_MASK(plane)(b, &ray, cb, cf);
        else
            mask = RTRI__BLOCK_MASK(wt)(b, &r, ox, oy, oz);
        if (!mask) continue; /* most blocks */
        if (bl + 1 == set->nblocks) mask &= last;
        while (mask) {
            size_t k = RTRI__CAST(size_t, rtri__lowest_bit(mask)), i = bl * RTRI__BLOCK_LANES + k;
            int ok;
            mask &= mask - 1u;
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

/* ---------------- BVH: one ray against a whole mesh ---------------- */
#ifndef RTRI_NO_BVH
/* The box and leaf tests' vector operations: V, a node's eight boxes in one
   or two steps; L, a leaf's lanes (eight floats or four doubles); M, the
   type of their comparisons; R, the ray setup's x, y, z.  AVX2: V and L
   AVX registers, R SSE (float) or AVX (double), comparisons as all-ones
   lanes read by movemask.  AVX-512 (RTRI__BVH_512):
   V one __m512d for the double node (AVX-512F), and with AVX-512VL the
   float node's __m256 and every leaf compare into mask registers
   (RTRI__BVH_VL); without VL those keep their AVX2 forms.  Every form runs
   the same operations in the same order, so the box masks and entry
   parameters are the same bits (tests/bvh). */
#if defined(RTRI__SIMD_AVX2) || defined(RTRI__SIMD_AVX512)
#define RTRI__BVH_SIMD
#if defined(RTRI__SIMD_AVX512) && defined(__AVX512VL__)
#define RTRI__BVH_VL
#endif
#if RTRI__DOUBLE && defined(RTRI__SIMD_AVX512)
#define RTRI__BVH_V __m512d
#define RTRI__BVH_VLANES 8
#define RTRI__BVH_VLOAD _mm512_loadu_pd
#define RTRI__BVH_VSTORE _mm512_storeu_pd
#define RTRI__BVH_VSET _mm512_set1_pd
#define RTRI__BVH_VSUB _mm512_sub_pd
#define RTRI__BVH_VFMSUB _mm512_fmsub_pd
#define RTRI__BVH_VMUL _mm512_mul_pd
#define RTRI__BVH_VADD _mm512_add_pd
#define RTRI__BVH_VMAX _mm512_max_pd
#define RTRI__BVH_VMIN _mm512_min_pd
#define RTRI__BVH_VLE(a, b) _mm512_cmp_pd_mask(a, b, _CMP_LE_OQ)
#define RTRI__BVH_VMASK(m) (m)
#define RTRI__BVH_VABS(a)                                                     \
    _mm512_castsi512_pd(_mm512_andnot_si512(_mm512_castpd_si512(_mm512_set1_pd(-0.0)), _mm512_castpd_si512(a)))
#elif RTRI__DOUBLE
#define RTRI__BVH_V __m256d
#define RTRI__BVH_VLANES 4
#define RTRI__BVH_VLOAD _mm256_loadu_pd
#define RTRI__BVH_VSTORE _mm256_storeu_pd
#define RTRI__BVH_VSET _mm256_set1_pd
#define RTRI__BVH_VSUB _mm256_sub_pd
#if defined(__FMA__)
#define RTRI__BVH_VFMSUB _mm256_fmsub_pd
#endif
#define RTRI__BVH_VMUL _mm256_mul_pd
#define RTRI__BVH_VADD _mm256_add_pd
#define RTRI__BVH_VMAX _mm256_max_pd
#define RTRI__BVH_VMIN _mm256_min_pd
#define RTRI__BVH_VLE(a, b) _mm256_cmp_pd(a, b, _CMP_LE_OQ)
#define RTRI__BVH_VMASK _mm256_movemask_pd
#define RTRI__BVH_VABS(a) _mm256_andnot_pd(_mm256_set1_pd(-0.0), a)
#else
#define RTRI__BVH_V __m256
#define RTRI__BVH_VLANES 8
#define RTRI__BVH_VLOAD _mm256_loadu_ps
#define RTRI__BVH_VSTORE _mm256_storeu_ps
#define RTRI__BVH_VSET _mm256_set1_ps
#define RTRI__BVH_VSUB _mm256_sub_ps
#if defined(__FMA__)
#define RTRI__BVH_VFMSUB _mm256_fmsub_ps
#endif
#define RTRI__BVH_VMUL _mm256_mul_ps
#define RTRI__BVH_VADD _mm256_add_ps
#define RTRI__BVH_VMAX _mm256_max_ps
#define RTRI__BVH_VMIN _mm256_min_ps
#if defined(RTRI__BVH_VL)
#define RTRI__BVH_VLE(a, b) _mm256_cmp_ps_mask(a, b, _CMP_LE_OQ)
#define RTRI__BVH_VMASK(m) (m)
#else
#define RTRI__BVH_VLE(a, b) _mm256_cmp_ps(a, b, _CMP_LE_OQ)
#define RTRI__BVH_VMASK _mm256_movemask_ps
#endif
#define RTRI__BVH_VABS(a) _mm256_andnot_ps(_mm256_set1_ps(-0.0f), a)
#endif
#if RTRI__DOUBLE
#define RTRI__BVH_L __m256d
#define RTRI__BVH_LLOAD _mm256_loadu_pd
#define RTRI__BVH_LSET _mm256_set1_pd
#define RTRI__BVH_LSUB _mm256_sub_pd
#define RTRI__BVH_LMUL _mm256_mul_pd
#define RTRI__BVH_LADD _mm256_add_pd
#define RTRI__BVH_LMAX _mm256_max_pd
#define RTRI__BVH_LMIN _mm256_min_pd
/* the ray setup's: x, y, z and a spare lane; compares as all-ones lanes
   on every path (blend reads their sign bit, as it reads a number's) */
#define RTRI__BVH_R __m256d
#define RTRI__BVH_RSET _mm256_set1_pd
#define RTRI__BVH_RSUB _mm256_sub_pd
#define RTRI__BVH_RMUL _mm256_mul_pd
#define RTRI__BVH_RADD _mm256_add_pd
#define RTRI__BVH_RMAX _mm256_max_pd
#define RTRI__BVH_RABS(a) _mm256_andnot_pd(_mm256_set1_pd(-0.0), a)
#define RTRI__BVH_RSETR _mm256_setr_pd
#define RTRI__BVH_RLOAD _mm256_loadu_pd
#define RTRI__BVH_RSTORE _mm256_storeu_pd
#define RTRI__BVH_RDIV _mm256_div_pd
#define RTRI__BVH_RSWAP2(a) _mm256_permute4x64_pd(a, 0x4E) /* lanes 2 3 0 1 */
#define RTRI__BVH_RSWAP1(a) _mm256_permute_pd(a, 5)        /* lanes 1 0 3 2 */
#define RTRI__BVH_RLE(a, b) _mm256_cmp_pd(a, b, _CMP_LE_OQ)
#define RTRI__BVH_REQ(a, b) _mm256_cmp_pd(a, b, _CMP_EQ_OQ)
#define RTRI__BVH_RNE(a, b) _mm256_cmp_pd(a, b, _CMP_NEQ_UQ)
#define RTRI__BVH_ROR _mm256_or_pd
#define RTRI__BVH_RBLEND _mm256_blendv_pd
#define RTRI__BVH_RSIGNS _mm256_movemask_pd
#define RTRI__BVH_RZERO _mm256_setzero_pd
#define RTRI__BVH_RGT(a, b) _mm256_cmp_pd(a, b, _CMP_GT_OQ)
#define RTRI__BVH_RSHUF(a, imm) _mm256_permute4x64_pd(a, imm)
/* lanes by a run-time order: as pairs of 32-bit halves */
#define RTRI__BVH_RCTL __m256i
#define RTRI__BVH_RPERMV(a, ctl) _mm256_castps_pd(_mm256_permutevar8x32_ps(_mm256_castpd_ps(a), ctl))
#define RTRI__BVH_LABS(a) _mm256_andnot_pd(_mm256_set1_pd(-0.0), a)
#define RTRI__BVH_LNEG(a) _mm256_xor_pd(_mm256_set1_pd(-0.0), a)
#if defined(RTRI__BVH_VL)
#define RTRI__BVH_LGT(a, b) _mm256_cmp_pd_mask(a, b, _CMP_GT_OQ)
#define RTRI__BVH_LLT(a, b) _mm256_cmp_pd_mask(a, b, _CMP_LT_OQ)
#else
#define RTRI__BVH_M __m256d
#define RTRI__BVH_LOR _mm256_or_pd
#define RTRI__BVH_LAND _mm256_and_pd
#define RTRI__BVH_LGT(a, b) _mm256_cmp_pd(a, b, _CMP_GT_OQ)
#define RTRI__BVH_LLT(a, b) _mm256_cmp_pd(a, b, _CMP_LT_OQ)
#define RTRI__BVH_LMASK _mm256_movemask_pd
#endif
#else
#define RTRI__BVH_L __m256
#define RTRI__BVH_LLOAD _mm256_loadu_ps
#define RTRI__BVH_LSET _mm256_set1_ps
#define RTRI__BVH_LSUB _mm256_sub_ps
#define RTRI__BVH_LMUL _mm256_mul_ps
#define RTRI__BVH_LADD _mm256_add_ps
#define RTRI__BVH_LMAX _mm256_max_ps
#define RTRI__BVH_LMIN _mm256_min_ps
/* the ray setup's: x, y, z and a spare lane in SSE */
#define RTRI__BVH_R __m128
#define RTRI__BVH_RSET _mm_set1_ps
#define RTRI__BVH_RSUB _mm_sub_ps
#define RTRI__BVH_RMUL _mm_mul_ps
#define RTRI__BVH_RADD _mm_add_ps
#define RTRI__BVH_RMAX _mm_max_ps
#define RTRI__BVH_RABS(a) _mm_andnot_ps(_mm_set1_ps(-0.0f), a)
#define RTRI__BVH_RSETR _mm_setr_ps
#define RTRI__BVH_RLOAD _mm_loadu_ps
#define RTRI__BVH_RSTORE _mm_storeu_ps
#define RTRI__BVH_RDIV _mm_div_ps
#define RTRI__BVH_RSWAP2(a) _mm_shuffle_ps(a, a, 0x4E)
#define RTRI__BVH_RSWAP1(a) _mm_shuffle_ps(a, a, 0xB1)
#define RTRI__BVH_RLE(a, b) _mm_cmp_ps(a, b, _CMP_LE_OQ)
#define RTRI__BVH_REQ(a, b) _mm_cmp_ps(a, b, _CMP_EQ_OQ)
#define RTRI__BVH_RNE(a, b) _mm_cmp_ps(a, b, _CMP_NEQ_UQ)
#define RTRI__BVH_ROR _mm_or_ps
#define RTRI__BVH_RBLEND _mm_blendv_ps
#define RTRI__BVH_RSIGNS _mm_movemask_ps
#define RTRI__BVH_RZERO _mm_setzero_ps
#define RTRI__BVH_RGT(a, b) _mm_cmp_ps(a, b, _CMP_GT_OQ)
#define RTRI__BVH_RSHUF(a, imm) _mm_shuffle_ps(a, a, imm)
#define RTRI__BVH_RCTL __m128i
#define RTRI__BVH_RPERMV(a, ctl) _mm_permutevar_ps(a, ctl)
#define RTRI__BVH_LABS(a) _mm256_andnot_ps(_mm256_set1_ps(-0.0f), a)
#define RTRI__BVH_LNEG(a) _mm256_xor_ps(_mm256_set1_ps(-0.0f), a)
#define RTRI__BVH_LXOR _mm256_xor_ps
#define RTRI__BVH_LSIGNBIT(a) _mm256_and_ps(_mm256_set1_ps(-0.0f), a)
#if defined(RTRI__BVH_VL)
#define RTRI__BVH_LGT(a, b) _mm256_cmp_ps_mask(a, b, _CMP_GT_OQ)
#define RTRI__BVH_LLT(a, b) _mm256_cmp_ps_mask(a, b, _CMP_LT_OQ)
#else
#define RTRI__BVH_M __m256
#define RTRI__BVH_LOR _mm256_or_ps
#define RTRI__BVH_LAND _mm256_and_ps
#define RTRI__BVH_LGT(a, b) _mm256_cmp_ps(a, b, _CMP_GT_OQ)
#define RTRI__BVH_LLT(a, b) _mm256_cmp_ps(a, b, _CMP_LT_OQ)
#define RTRI__BVH_LMASK _mm256_movemask_ps
#endif
#endif
/* the leaf filter's multiply-adds, c - a b, a b - c and a b + c: one FMA
   each where the target has it (its bound holds either way, see
   rtri__bvh_leaf_filter_k), else the two rounded operations */
#if defined(__FMA__) && RTRI__DOUBLE
#define RTRI__BVH_LFNMADD _mm256_fnmadd_pd
#define RTRI__BVH_LFMSUB _mm256_fmsub_pd
#define RTRI__BVH_LFMADD _mm256_fmadd_pd
#elif defined(__FMA__)
#define RTRI__BVH_LFNMADD _mm256_fnmadd_ps
#define RTRI__BVH_LFMSUB _mm256_fmsub_ps
#define RTRI__BVH_LFMADD _mm256_fmadd_ps
#else
#define RTRI__BVH_LFNMADD(a, b, c) RTRI__BVH_LSUB(c, RTRI__BVH_LMUL(a, b))
#define RTRI__BVH_LFMSUB(a, b, c) RTRI__BVH_LSUB(RTRI__BVH_LMUL(a, b), c)
#define RTRI__BVH_LFMADD(a, b, c) RTRI__BVH_LADD(RTRI__BVH_LMUL(a, b), c)
#endif
#if defined(RTRI__BVH_VL)
/* the leaf's comparisons: a bit per lane of a mask register */
#define RTRI__BVH_M __mmask8
#define RTRI__BVH_LOR(a, b) RTRI__CAST(__mmask8, (a) | (b))
#define RTRI__BVH_LAND(a, b) RTRI__CAST(__mmask8, (a) & (b))
#define RTRI__BVH_LMASK(m) (m)
#endif
#endif
/* max and |x| of numbers (no NaN rule needed where these are used) */
RTRI__API RTRI__REAL RTRI__FN(rtri__bvh_max)(RTRI__REAL a, RTRI__REAL b) { return a > b ? a : b; }
RTRI__API RTRI__REAL RTRI__FN(rtri__bvh_abs)(RTRI__REAL a) { return a < 0 ? -a : a; }
/* the box test's margin per unit of coordinate magnitude (see rtri__bvh_boxes) */
RTRI__API RTRI__REAL RTRI__FN(rtri__bvh_widen)(void) { return RTRI__TO_REAL(16.0 * RTRI__UNIT_ROUNDOFF); }

/* ------------------------------------------------------------------------
   BVH: one ray against a whole mesh
   ------------------------------------------------------------------------ */

/* A node of the tree: the boxes of its up to eight children, structure of
   arrays so one pass of vector operations tests them all.  bounds[2a][k] is
   the low end of child k's box on axis a, bounds[2a + 1][k] the high end;
   an empty slot has the box [+inf, -inf], which no ray enters. */
typedef struct RTRI__TYPE(rtri__bvh_node) {
    RTRI__REAL bounds[6][RTRI__BVH_WIDTH];
    uint32_t child[RTRI__BVH_WIDTH];
    RTRI__REAL reach; /* the largest |coordinate| of the children's boxes */
    /* the slots in use (bit k: child k), which the widened box test cannot
       tell from an empty box */
    uint32_t used;
    /* to a multiple of 64 bytes: 256 (float), 448 (double) */
    uint32_t pad[(64 - (48 * sizeof(RTRI__REAL) + 32 + sizeof(RTRI__REAL) + 4) % 64) % 64 / 4];
} RTRI__TYPE(rtri__bvh_node);

/* A leaf: up to RTRI__BVH_LANES triangles as structure of arrays, v[3i + a][k]
   the coordinate a of vertex i of lane k; unused lanes hold zeros and are
   masked off by the count in the child reference. */
typedef struct RTRI__TYPE(rtri__bvh_leaf) {
    RTRI__REAL v[9][RTRI__BVH_LANES];
} RTRI__TYPE(rtri__bvh_leaf);

typedef struct RTRI__TYPE(rtri_bvh) {
    RTRI__TYPE(rtri__bvh_node) *nodes; /* root first; NULL: no triangle kept */
    size_t nnodes;
    RTRI__TYPE(rtri__bvh_leaf) *leaves; /* leaf blocks, in the order traversal meets them */
    size_t nleaves;
    uint32_t *index;   /* input index of lane k of leaf j at j * RTRI__BVH_LANES + k
                          (below RTRI__BVH_MAX_TRIS: 32 bits, 4 bytes a lane less) */
    size_t ntris;      /* triangles kept (finite, nonzero area) */
    size_t nonfinite;  /* triangles left out for a non-finite coordinate */
    size_t ninput;     /* triangles given */
    size_t bytes;      /* memory held, from RTRI_MALLOC */
    size_t bad;        /* after RTRI_BVH_EINDEX: the first bad triangle */
    void *alloc;
    RTRI__REAL box[6]; /* low x, y, z, high x, y, z: a box holding every triangle (inside queries) */
} RTRI__TYPE(rtri_bvh);

/* A box as the build keeps it: lanes 0-2 hold x, y, z; lane 3 is carried
   along (zero) so the SSE2 forms below work on whole registers. */
typedef struct RTRI__TYPE(rtri__bvh_box) {
    RTRI__REAL lo[4], hi[4];
} RTRI__TYPE(rtri__bvh_box);

/* the fourth lane of a prim's lo and hi: its input index and its bins */
typedef union RTRI__TYPE(rtri__bvh_word) {
    RTRI__REAL r;
    uint32_t u;
    unsigned char b[4];
} RTRI__TYPE(rtri__bvh_word);

/* Per-triangle record of the build, 32 bytes (float) or 64 (double): its
   box, its input index (fits: RTRI__BVH_MAX_TRIS), and the bin of its
   centre on each axis in the last binning, which the partition reads back:
   a triangle goes to the side whose bins hold it, so the sides' boxes are
   the unions of their bins whatever the rounding of the centres. */
typedef struct RTRI__TYPE(rtri__bvh_prim) {
    RTRI__REAL lo[3];
    RTRI__TYPE(rtri__bvh_word) tri; /* .u */
    RTRI__REAL hi[3];
    RTRI__TYPE(rtri__bvh_word) bin; /* .b[axis] */
} RTRI__TYPE(rtri__bvh_prim);

/* prims [first, first + count) as the build splits them: a child of a wide
   node under construction */
typedef struct RTRI__TYPE(rtri__bvh_range) {
    RTRI__TYPE(rtri__bvh_box) box;  /* the triangles' box */
    RTRI__TYPE(rtri__bvh_box) cbox; /* the box of their centres: the binning's range */
    double area;                    /* of box */
    size_t first, count;
    int depth; /* in the binary tree of splits: median splits past RTRI__BVH_SAH_DEPTH */
    int leaf;  /* 1: known to stay a leaf */
} RTRI__TYPE(rtri__bvh_range);

/* a leaf of the tree under construction: prims [first, first + count) */
typedef struct RTRI__TYPE(rtri__bvh_leafrec) {
    uint32_t first, count;
} RTRI__TYPE(rtri__bvh_leafrec);

typedef struct RTRI__TYPE(rtri__bvh_builder) {
    RTRI__TYPE(rtri__bvh_prim) *prims;
    RTRI__TYPE(rtri__bvh_node) *wide; /* the wide nodes, before the copy */
    size_t nwide, wide_cap;
    RTRI__TYPE(rtri__bvh_leafrec) *leaf; /* per leaf, in the order of the tree's array */
    size_t nleaves;
} RTRI__TYPE(rtri__bvh_builder);

/* vertex k (0, 1, 2) of triangle t: from the index array, or 3t + k in a soup */
RTRI__API size_t RTRI__FN(rtri__bvh_corner)(const unsigned *idx, size_t istride, size_t t, int k)
{
    if (!idx) return 3 * t + RTRI__CAST(size_t, k);
    return RTRI__AT(unsigned, RTRI__BYTES(idx) + t * istride)[k];
}

RTRI__API const RTRI__REAL *RTRI__FN(rtri__bvh_vertex)(const RTRI__REAL *verts,
                                                   size_t vstride, size_t k)
{
    return RTRI__AT(RTRI__REAL, RTRI__BYTES(verts) + k * vstride);
}

/* half the surface area of a box (the SAH needs only ratios) */
RTRI__API double RTRI__FN(rtri__bvh_area)(const RTRI__REAL *lo, const RTRI__REAL *hi)
{
    double dx = RTRI__TO_DOUBLE(hi[0]) - RTRI__TO_DOUBLE(lo[0]), dy = RTRI__TO_DOUBLE(hi[1]) - RTRI__TO_DOUBLE(lo[1]);
    double dz = RTRI__TO_DOUBLE(hi[2]) - RTRI__TO_DOUBLE(lo[2]);
    if (!(dx >= 0)) return 0; /* an empty box */
    return dx * dy + dy * dz + dz * dx;
}

RTRI__API void RTRI__FN(rtri__bvh_box_empty)(RTRI__REAL *lo, RTRI__REAL *hi)
{
    int a;
    for (a = 0; a < 3; a++) {
        lo[a] = RTRI__REAL_INF;
        hi[a] = -RTRI__REAL_INF;
    }
}

RTRI__API void RTRI__FN(rtri__bvh_box_grow)(RTRI__REAL *lo, RTRI__REAL *hi,
                                        const RTRI__REAL *plo, const RTRI__REAL *phi)
{
    int a;
    for (a = 0; a < 3; a++) {
        lo[a] = plo[a] < lo[a] ? plo[a] : lo[a];
        hi[a] = phi[a] > hi[a] ? phi[a] : hi[a];
    }
}

/* A triangle the BVH keeps (1): finite vertices and a cross product of its
   edges that is not exactly zero: in double for float input, where the edges
   and products are exact; a double cross product that rounds to zero is
   confirmed by the exact orientation of the three projections, so no
   triangle of nonzero area is left out (the inside queries' parity needs
   every one).  The watertight test misses the rest anyway or hits them only
   within rounding of a segment.  -1: a non-finite coordinate, 0: zero area. */
RTRI__API int RTRI__FN(rtri__bvh_keep)(const RTRI__REAL *a, const RTRI__REAL *b,
                                   const RTRI__REAL *c)
{
    double e1x, e1y, e1z, e2x, e2y, e2z, nx, ny, nz;
    int k;
    for (k = 0; k < 3; k++)
        if (!(RTRI__FN(rtri__finite)(a[k]) && RTRI__FN(rtri__finite)(b[k]) && RTRI__FN(rtri__finite)(c[k])))
            return -1;
    e1x = RTRI__TO_DOUBLE(b[0]) - RTRI__TO_DOUBLE(a[0]); e1y = RTRI__TO_DOUBLE(b[1]) - RTRI__TO_DOUBLE(a[1]);
    e1z = RTRI__TO_DOUBLE(b[2]) - RTRI__TO_DOUBLE(a[2]); e2x = RTRI__TO_DOUBLE(c[0]) - RTRI__TO_DOUBLE(a[0]);
    e2y = RTRI__TO_DOUBLE(c[1]) - RTRI__TO_DOUBLE(a[1]); e2z = RTRI__TO_DOUBLE(c[2]) - RTRI__TO_DOUBLE(a[2]);
    nx = e1y * e2z - e1z * e2y;
    ny = e1z * e2x - e1x * e2z;
    nz = e1x * e2y - e1y * e2x;
#if RTRI__DOUBLE
    if (nx == 0 && ny == 0 && nz == 0) {
        /* products of tiny double edges underflow (a scene below about
           1e-154): again with the edges scaled exactly to [1/2, 1) */
        double m = fabs(e1x), ev[6];
        int i, ex;
        ev[0] = e1x; ev[1] = e1y; ev[2] = e1z; ev[3] = e2x; ev[4] = e2y; ev[5] = e2z;
        for (i = 1; i < 6; i++) m = fabs(ev[i]) > m ? fabs(ev[i]) : m;
        if (!(m > 0)) return 0;
        (void)frexp(m, &ex);
        for (i = 0; i < 6; i++) ev[i] = ldexp(ev[i], -ex);
        nx = ev[1] * ev[5] - ev[2] * ev[4];
        ny = ev[2] * ev[3] - ev[0] * ev[5];
        nz = ev[0] * ev[4] - ev[1] * ev[3];
    }
#endif
    if (nx != 0 || ny != 0 || nz != 0) return 1;
    {
        const double p[3] = {RTRI__TO_DOUBLE(a[0]), RTRI__TO_DOUBLE(a[1]), RTRI__TO_DOUBLE(a[2])};
        const double q[3] = {RTRI__TO_DOUBLE(b[0]), RTRI__TO_DOUBLE(b[1]), RTRI__TO_DOUBLE(b[2])};
        const double r[3] = {RTRI__TO_DOUBLE(c[0]), RTRI__TO_DOUBLE(c[1]), RTRI__TO_DOUBLE(c[2])};
        return rtri__orient2d(p[0], p[1], q[0], q[1], r[0], r[1]) != 0 ||
               rtri__orient2d(p[1], p[2], q[1], q[2], r[1], r[2]) != 0 ||
               rtri__orient2d(p[2], p[0], q[2], q[0], r[2], r[0]) != 0;
    }
}

/* the empty box (lane 3 zero) */
RTRI__API void RTRI__FN(rtri__bvh_box_clear)(RTRI__TYPE(rtri__bvh_box) *b)
{
    RTRI__FN(rtri__bvh_box_empty)(b->lo, b->hi);
    b->lo[3] = b->hi[3] = 0;
}

/* the centre of a prim's box on axis a (halves first: no sum overflows) */
RTRI__API RTRI__REAL RTRI__FN(rtri__bvh_centre)(const RTRI__TYPE(rtri__bvh_prim) *p, int a)
{
    return p->lo[a] * RTRI__TO_REAL(0.5) + p->hi[a] * RTRI__TO_REAL(0.5);
}

/* the bin of centre c on an axis binned from base, scale bins per unit:
   clamped, so a centre that rounds outside the range, and a NaN from
   0 * inf (an axis thinner than a bin's reciprocal overflows), still have
   one.  The SSE2 forms compute the same: max(x, 0) is x > 0 ? x : 0. */
RTRI__API int RTRI__FN(rtri__bvh_bin)(RTRI__REAL c, RTRI__REAL base, RTRI__REAL scale, RTRI__REAL top)
{
    RTRI__REAL x = (c - base) * scale;
    x = x > 0 ? x : 0;
    x = x < top ? x : top;
    return RTRI__CAST(int, x);
}

/* a prim's bin on axis a in the last binning */
RTRI__API int RTRI__FN(rtri__bvh_prim_bin)(const RTRI__TYPE(rtri__bvh_prim) *p, int a)
{
    return RTRI__BYTES(&p->bin)[a];
}

/* The operations the build spends its time in: the union of two boxes, a
   prim's box and centre (the SAH's sweeps, the partition, the fits), and
   the binning loop.  With SSE2 they take a box's lanes in one register
   (float) or two (double); every form performs the same IEEE operations
   (min(a, b) is a < b ? a : b, _mm_min_p[sd]'s rule), so every path builds
   the same tree. */
#if defined(RTRI__BVH_BUILD_SSE2) && !RTRI__DOUBLE
/* d = the union of boxes d and s */
RTRI__API void RTRI__FN(rtri__bvh_box_union)(RTRI__TYPE(rtri__bvh_box) *d, const RTRI__TYPE(rtri__bvh_box) *s)
{
    _mm_storeu_ps(d->lo, _mm_min_ps(_mm_loadu_ps(s->lo), _mm_loadu_ps(d->lo)));
    _mm_storeu_ps(d->hi, _mm_max_ps(_mm_loadu_ps(s->hi), _mm_loadu_ps(d->hi)));
}

/* Bins prims p[0, n): on axis a the bin of the centre, (c - base[a]) *
   scale[a] clamped to [0, nbins - 1] (rtri__bvh_bin), is kept in the prim, bins[a][k] grows
   by the prim's box and count[a][k] counts it. */
RTRI__API void RTRI__FN(rtri__bvh_bin_prims)(RTRI__TYPE(rtri__bvh_prim) *p, size_t n,
                                         const RTRI__REAL *base, const RTRI__REAL *scale, int nbins,
                                         RTRI__TYPE(rtri__bvh_box) (*bins)[RTRI__BVH_BINS],
                                         uint32_t (*count)[RTRI__BVH_BINS])
{
    /* lane 3 (the index and the bins) masked off: no arithmetic on them */
    const __m128 keep = _mm_castsi128_ps(_mm_set_epi32(0, -1, -1, -1));
    const __m128 half = _mm_set1_ps(0.5f), zero = _mm_setzero_ps();
    const __m128 top = _mm_set1_ps(RTRI__CAST(float, nbins - 1));
    const __m128 vb = _mm_and_ps(_mm_loadu_ps(base), keep), vs = _mm_and_ps(_mm_loadu_ps(scale), keep);
    size_t i;
    for (i = 0; i < n; i++) {
        __m128 lo = _mm_and_ps(_mm_loadu_ps(p[i].lo), keep);
        __m128 hi = _mm_and_ps(_mm_loadu_ps(p[i].hi), keep);
        __m128 c = _mm_add_ps(_mm_mul_ps(lo, half), _mm_mul_ps(hi, half));
        __m128 x = _mm_min_ps(_mm_max_ps(_mm_mul_ps(_mm_sub_ps(c, vb), vs), zero), top);
        __m128i k = _mm_cvttps_epi32(x);
        int k0 = _mm_cvtsi128_si32(k), k1 = _mm_cvtsi128_si32(_mm_shuffle_epi32(k, 0x55));
        int k2 = _mm_cvtsi128_si32(_mm_shuffle_epi32(k, 0xAA));
        int packed = _mm_cvtsi128_si32(_mm_packus_epi16(_mm_packs_epi32(k, k), k));
        RTRI__TYPE(rtri__bvh_box) *q;
        memcpy(&p[i].bin, &packed, 4);
        q = bins[0] + k0;
        _mm_storeu_ps(q->lo, _mm_min_ps(lo, _mm_loadu_ps(q->lo)));
        _mm_storeu_ps(q->hi, _mm_max_ps(hi, _mm_loadu_ps(q->hi)));
        q = bins[1] + k1;
        _mm_storeu_ps(q->lo, _mm_min_ps(lo, _mm_loadu_ps(q->lo)));
        _mm_storeu_ps(q->hi, _mm_max_ps(hi, _mm_loadu_ps(q->hi)));
        q = bins[2] + k2;
        _mm_storeu_ps(q->lo, _mm_min_ps(lo, _mm_loadu_ps(q->lo)));
        _mm_storeu_ps(q->hi, _mm_max_ps(hi, _mm_loadu_ps(q->hi)));
        count[0][k0]++;
        count[1][k1]++;
        count[2][k2]++;
    }
}

/* box b = prim p's box (lane 3 zero) */
RTRI__API void RTRI__FN(rtri__bvh_prim_box)(const RTRI__TYPE(rtri__bvh_prim) *p, RTRI__TYPE(rtri__bvh_box) *b)
{
    const __m128 keep = _mm_castsi128_ps(_mm_set_epi32(0, -1, -1, -1));
    _mm_storeu_ps(b->lo, _mm_and_ps(_mm_loadu_ps(p->lo), keep));
    _mm_storeu_ps(b->hi, _mm_and_ps(_mm_loadu_ps(p->hi), keep));
}

/* box c = the point at prim p's centre */
RTRI__API void RTRI__FN(rtri__bvh_prim_centre)(const RTRI__TYPE(rtri__bvh_prim) *p, RTRI__TYPE(rtri__bvh_box) *c)
{
    const __m128 keep = _mm_castsi128_ps(_mm_set_epi32(0, -1, -1, -1));
    const __m128 half = _mm_set1_ps(0.5f);
    __m128 x = _mm_add_ps(_mm_mul_ps(_mm_and_ps(_mm_loadu_ps(p->lo), keep), half),
                          _mm_mul_ps(_mm_and_ps(_mm_loadu_ps(p->hi), keep), half));
    _mm_storeu_ps(c->lo, x);
    _mm_storeu_ps(c->hi, x);
}
#elif defined(RTRI__BVH_BUILD_SSE2)
RTRI__API void RTRI__FN(rtri__bvh_box_union)(RTRI__TYPE(rtri__bvh_box) *d, const RTRI__TYPE(rtri__bvh_box) *s)
{
    _mm_storeu_pd(d->lo, _mm_min_pd(_mm_loadu_pd(s->lo), _mm_loadu_pd(d->lo)));
    _mm_storeu_pd(d->lo + 2, _mm_min_pd(_mm_loadu_pd(s->lo + 2), _mm_loadu_pd(d->lo + 2)));
    _mm_storeu_pd(d->hi, _mm_max_pd(_mm_loadu_pd(s->hi), _mm_loadu_pd(d->hi)));
    _mm_storeu_pd(d->hi + 2, _mm_max_pd(_mm_loadu_pd(s->hi + 2), _mm_loadu_pd(d->hi + 2)));
}

/* grows box q by the box (lo01, lo2_, hi01, hi2_) */
RTRI__API void RTRI__FN(rtri__bvh_box_grow2)(RTRI__TYPE(rtri__bvh_box) *q, __m128d lo01, __m128d lo23,
                                         __m128d hi01, __m128d hi23)
{
    _mm_storeu_pd(q->lo, _mm_min_pd(lo01, _mm_loadu_pd(q->lo)));
    _mm_storeu_pd(q->lo + 2, _mm_min_pd(lo23, _mm_loadu_pd(q->lo + 2)));
    _mm_storeu_pd(q->hi, _mm_max_pd(hi01, _mm_loadu_pd(q->hi)));
    _mm_storeu_pd(q->hi + 2, _mm_max_pd(hi23, _mm_loadu_pd(q->hi + 2)));
}

RTRI__API void RTRI__FN(rtri__bvh_bin_prims)(RTRI__TYPE(rtri__bvh_prim) *p, size_t n,
                                         const RTRI__REAL *base, const RTRI__REAL *scale, int nbins,
                                         RTRI__TYPE(rtri__bvh_box) (*bins)[RTRI__BVH_BINS],
                                         uint32_t (*count)[RTRI__BVH_BINS])
{
    const __m128d keep = _mm_castsi128_pd(_mm_set_epi32(0, 0, -1, -1));
    const __m128d half = _mm_set1_pd(0.5), zero = _mm_setzero_pd();
    const __m128d top = _mm_set1_pd(nbins - 1);
    const __m128d b01 = _mm_loadu_pd(base), b23 = _mm_and_pd(_mm_loadu_pd(base + 2), keep);
    const __m128d s01 = _mm_loadu_pd(scale), s23 = _mm_and_pd(_mm_loadu_pd(scale + 2), keep);
    size_t i;
    for (i = 0; i < n; i++) {
        __m128d lo01 = _mm_loadu_pd(p[i].lo), lo23 = _mm_and_pd(_mm_loadu_pd(p[i].lo + 2), keep);
        __m128d hi01 = _mm_loadu_pd(p[i].hi), hi23 = _mm_and_pd(_mm_loadu_pd(p[i].hi + 2), keep);
        __m128d c01 = _mm_add_pd(_mm_mul_pd(lo01, half), _mm_mul_pd(hi01, half));
        __m128d c23 = _mm_add_pd(_mm_mul_pd(lo23, half), _mm_mul_pd(hi23, half));
        __m128d x01 = _mm_min_pd(_mm_max_pd(_mm_mul_pd(_mm_sub_pd(c01, b01), s01), zero), top);
        __m128d x23 = _mm_min_pd(_mm_max_pd(_mm_mul_pd(_mm_sub_pd(c23, b23), s23), zero), top);
        __m128i k = _mm_unpacklo_epi64(_mm_cvttpd_epi32(x01), _mm_cvttpd_epi32(x23));
        int k0 = _mm_cvtsi128_si32(k), k1 = _mm_cvtsi128_si32(_mm_shuffle_epi32(k, 0x55));
        int k2 = _mm_cvtsi128_si32(_mm_shuffle_epi32(k, 0xAA));
        int packed = _mm_cvtsi128_si32(_mm_packus_epi16(_mm_packs_epi32(k, k), k));
        memcpy(&p[i].bin, &packed, 4);
        RTRI__FN(rtri__bvh_box_grow2)(bins[0] + k0, lo01, lo23, hi01, hi23);
        RTRI__FN(rtri__bvh_box_grow2)(bins[1] + k1, lo01, lo23, hi01, hi23);
        RTRI__FN(rtri__bvh_box_grow2)(bins[2] + k2, lo01, lo23, hi01, hi23);
        count[0][k0]++;
        count[1][k1]++;
        count[2][k2]++;
    }
}

RTRI__API void RTRI__FN(rtri__bvh_prim_box)(const RTRI__TYPE(rtri__bvh_prim) *p, RTRI__TYPE(rtri__bvh_box) *b)
{
    const __m128d keep = _mm_castsi128_pd(_mm_set_epi32(0, 0, -1, -1));
    _mm_storeu_pd(b->lo, _mm_loadu_pd(p->lo));
    _mm_storeu_pd(b->lo + 2, _mm_and_pd(_mm_loadu_pd(p->lo + 2), keep));
    _mm_storeu_pd(b->hi, _mm_loadu_pd(p->hi));
    _mm_storeu_pd(b->hi + 2, _mm_and_pd(_mm_loadu_pd(p->hi + 2), keep));
}

RTRI__API void RTRI__FN(rtri__bvh_prim_centre)(const RTRI__TYPE(rtri__bvh_prim) *p, RTRI__TYPE(rtri__bvh_box) *c)
{
    const __m128d keep = _mm_castsi128_pd(_mm_set_epi32(0, 0, -1, -1));
    const __m128d half = _mm_set1_pd(0.5);
    __m128d x01 = _mm_add_pd(_mm_mul_pd(_mm_loadu_pd(p->lo), half), _mm_mul_pd(_mm_loadu_pd(p->hi), half));
    __m128d x23 = _mm_add_pd(_mm_mul_pd(_mm_and_pd(_mm_loadu_pd(p->lo + 2), keep), half),
                             _mm_mul_pd(_mm_and_pd(_mm_loadu_pd(p->hi + 2), keep), half));
    _mm_storeu_pd(c->lo, x01);
    _mm_storeu_pd(c->lo + 2, x23);
    _mm_storeu_pd(c->hi, x01);
    _mm_storeu_pd(c->hi + 2, x23);
}
#else
RTRI__API void RTRI__FN(rtri__bvh_box_union)(RTRI__TYPE(rtri__bvh_box) *d, const RTRI__TYPE(rtri__bvh_box) *s)
{
    RTRI__FN(rtri__bvh_box_grow)(d->lo, d->hi, s->lo, s->hi);
}

RTRI__API void RTRI__FN(rtri__bvh_bin_prims)(RTRI__TYPE(rtri__bvh_prim) *p, size_t n,
                                         const RTRI__REAL *base, const RTRI__REAL *scale, int nbins,
                                         RTRI__TYPE(rtri__bvh_box) (*bins)[RTRI__BVH_BINS],
                                         uint32_t (*count)[RTRI__BVH_BINS])
{
    size_t i;
    int a;
    for (i = 0; i < n; i++) {
        unsigned char *keep = RTRI__CAST(unsigned char *, RTRI__CAST(void *, &p[i].bin));
        for (a = 0; a < 3; a++) {
            int k = RTRI__FN(rtri__bvh_bin)(RTRI__FN(rtri__bvh_centre)(p + i, a), base[a], scale[a],
                                            RTRI__TO_REAL(nbins - 1));
            keep[a] = RTRI__CAST(unsigned char, k);
            RTRI__FN(rtri__bvh_box_grow)(bins[a][k].lo, bins[a][k].hi, p[i].lo, p[i].hi);
            count[a][k]++;
        }
    }
}

RTRI__API void RTRI__FN(rtri__bvh_prim_box)(const RTRI__TYPE(rtri__bvh_prim) *p, RTRI__TYPE(rtri__bvh_box) *b)
{
    int a;
    for (a = 0; a < 3; a++) {
        b->lo[a] = p->lo[a];
        b->hi[a] = p->hi[a];
    }
    b->lo[3] = b->hi[3] = 0;
}

RTRI__API void RTRI__FN(rtri__bvh_prim_centre)(const RTRI__TYPE(rtri__bvh_prim) *p, RTRI__TYPE(rtri__bvh_box) *c)
{
    int a;
    for (a = 0; a < 3; a++) c->lo[a] = c->hi[a] = RTRI__FN(rtri__bvh_centre)(p, a);
    c->lo[3] = c->hi[3] = 0;
}
#endif

/* Partitions prims p[0, n) in place: those whose bin on axis a is below
   bin first; the boxes of the two sides' centres grown in lc and rc.
   Returns the number on the left. */
RTRI__API size_t RTRI__FN(rtri__bvh_partition)(RTRI__TYPE(rtri__bvh_prim) *p, size_t n, int a, int bin,
                                           RTRI__TYPE(rtri__bvh_box) *lc, RTRI__TYPE(rtri__bvh_box) *rc)
{
    RTRI__TYPE(rtri__bvh_box) c;
    size_t l = 0, r = n;
    for (;;) {
        RTRI__TYPE(rtri__bvh_prim) tmp;
        while (l < r && RTRI__FN(rtri__bvh_prim_bin)(p + l, a) < bin) {
            RTRI__FN(rtri__bvh_prim_centre)(p + l, &c);
            RTRI__FN(rtri__bvh_box_union)(lc, &c);
            l++;
        }
        while (l < r && RTRI__FN(rtri__bvh_prim_bin)(p + r - 1, a) >= bin) {
            RTRI__FN(rtri__bvh_prim_centre)(p + r - 1, &c);
            RTRI__FN(rtri__bvh_box_union)(rc, &c);
            r--;
        }
        if (l >= r) break;
        tmp = p[l]; p[l] = p[r - 1]; p[r - 1] = tmp;
    }
    return l;
}

/* box and cbox grown by the boxes and centres of prims p[0, n) */
RTRI__API void RTRI__FN(rtri__bvh_fit_prims)(const RTRI__TYPE(rtri__bvh_prim) *p, size_t n,
                                         RTRI__TYPE(rtri__bvh_box) *box, RTRI__TYPE(rtri__bvh_box) *cbox)
{
    RTRI__TYPE(rtri__bvh_box) b;
    size_t i;
    for (i = 0; i < n; i++) {
        RTRI__FN(rtri__bvh_prim_box)(p + i, &b);
        RTRI__FN(rtri__bvh_box_union)(box, &b);
        RTRI__FN(rtri__bvh_prim_centre)(p + i, &b);
        RTRI__FN(rtri__bvh_box_union)(cbox, &b);
    }
}

/* range r's boxes and area from its prims */
RTRI__API void RTRI__FN(rtri__bvh_range_fit)(const RTRI__TYPE(rtri__bvh_builder) *bld,
                                         RTRI__TYPE(rtri__bvh_range) *r)
{
    RTRI__FN(rtri__bvh_box_clear)(&r->box);
    RTRI__FN(rtri__bvh_box_clear)(&r->cbox);
    RTRI__FN(rtri__bvh_fit_prims)(bld->prims + r->first, r->count, &r->box, &r->cbox);
    r->area = RTRI__FN(rtri__bvh_area)(r->box.lo, r->box.hi);
}

/* the two sides of range r split after its first nl prims (boxes apart) */
RTRI__API void RTRI__FN(rtri__bvh_sides)(const RTRI__TYPE(rtri__bvh_range) *r, size_t nl,
                                     RTRI__TYPE(rtri__bvh_range) *lft, RTRI__TYPE(rtri__bvh_range) *rgt)
{
    lft->first = r->first;
    lft->count = nl;
    rgt->first = r->first + nl;
    rgt->count = r->count - nl;
    lft->depth = rgt->depth = r->depth + 1;
    lft->leaf = rgt->leaf = 0;
}

/* prim p before prim q in the median split's order on axis a: by centre,
   ties by input index, so the split does not depend on the order of equal
   keys */
RTRI__API int RTRI__FN(rtri__bvh_before)(const RTRI__TYPE(rtri__bvh_prim) *p,
                                     const RTRI__TYPE(rtri__bvh_prim) *q, int a)
{
    RTRI__REAL cp = RTRI__FN(rtri__bvh_centre)(p, a), cq = RTRI__FN(rtri__bvh_centre)(q, a);
    return cp < cq || (cp == cq && p->tri.u < q->tri.u);
}

/* The median split of range r (at least 2 prims) on its widest axis of
   centres: quickselect, the lower half on the left. */
RTRI__API void RTRI__FN(rtri__bvh_median)(RTRI__TYPE(rtri__bvh_builder) *bld,
                                      const RTRI__TYPE(rtri__bvh_range) *r,
                                      RTRI__TYPE(rtri__bvh_range) *lft,
                                      RTRI__TYPE(rtri__bvh_range) *rgt)
{
    RTRI__TYPE(rtri__bvh_prim) *p = bld->prims + r->first, tmp;
    size_t lo = 0, hi = r->count - 1, mid = r->count / 2;
    int a = 0, j;
    for (j = 1; j < 3; j++)
        if (RTRI__TO_DOUBLE(r->cbox.hi[j]) - RTRI__TO_DOUBLE(r->cbox.lo[j]) >
            RTRI__TO_DOUBLE(r->cbox.hi[a]) - RTRI__TO_DOUBLE(r->cbox.lo[a]))
            a = j;
    while (lo < hi) {
        RTRI__TYPE(rtri__bvh_prim) pivot = p[(lo + hi) / 2];
        size_t l = lo, h = hi;
        while (l <= h) {
            while (RTRI__FN(rtri__bvh_before)(p + l, &pivot, a)) l++;
            while (RTRI__FN(rtri__bvh_before)(&pivot, p + h, a)) h--;
            if (l <= h) {
                tmp = p[l]; p[l] = p[h]; p[h] = tmp;
                l++;
                if (h == 0) break;
                h--;
            }
        }
        if (mid <= h) hi = h;
        else if (mid >= l) lo = l;
        else break;
    }
    RTRI__FN(rtri__bvh_sides)(r, mid, lft, rgt);
    RTRI__FN(rtri__bvh_range_fit)(bld, lft);
    RTRI__FN(rtri__bvh_range_fit)(bld, rgt);
}

/* The SAH's cost of n triangles below a box, in triangle tests: n for a
   subtree, and for a leaf (n <= RTRI__BVH_LANES) a fixed part, the one
   vector filter of all its lanes, plus a part per triangle, the scalar
   confirmations the filter lets through, never more than n (a leaf of one
   or two is cheaper).  The float tree's 2 + n/4 with leaves of eight
   against n with leaves of four took its trace time to 0.84-0.93x on spot,
   the bunny, the dragon and the teapot, with fandisk's bounce rays at
   0.99x; the costs alone, on leaves of four, to 0.99-1.01x (docs/bvh.md).
   The double tree keeps n (leaves of four). */
RTRI__API double RTRI__FN(rtri__bvh_cost)(size_t n)
{
    double per_triangle = RTRI__CAST(double, n);
    double leaf = RTRI__BVH_LEAF_COST_FIXED + RTRI__BVH_LEAF_COST_LANE * per_triangle;
    return n <= RTRI__BVH_LANES && leaf < per_triangle ? leaf : per_triangle;
}

/* The SAH split of range r: the axis and bin boundary of least cost over
   bins of the centres on each axis (all three binned in one pass over the
   prims), then the prims partitioned in place by it.  RTRI__BVH_BINS bins
   from 64 prims, half as many below: the bins' setup and sweeps cost per
   node, and the trees change little (docs/bvh.md).  In
   units of one triangle test a leaf costs area * rtri__bvh_cost(count), a
   split area * RTRI__BVH_NODE_COST plus its sides' area * rtri__bvh_cost.
   Returns 1 with the two sides, 0 when no split beats a leaf. */
RTRI__API int RTRI__FN(rtri__bvh_sah)(RTRI__TYPE(rtri__bvh_builder) *bld,
                                  const RTRI__TYPE(rtri__bvh_range) *r,
                                  RTRI__TYPE(rtri__bvh_range) *lft,
                                  RTRI__TYPE(rtri__bvh_range) *rgt)
{
    RTRI__TYPE(rtri__bvh_box) bins[3][RTRI__BVH_BINS];
    uint32_t bn[3][RTRI__BVH_BINS];
    RTRI__REAL base[4] = {0, 0, 0, 0}, scale[4] = {0, 0, 0, 0};
    double best_cost = (r->count <= RTRI__BVH_LANES ? r->area * RTRI__FN(rtri__bvh_cost)(r->count) : HUGE_VAL) -
                       r->area * RTRI__BVH_NODE_COST;
    size_t nl;
    int nbins = r->count < 64 ? RTRI__BVH_BINS / 2 : RTRI__BVH_BINS;
    int best_axis = -1, best_bin = 0, a, b;
    for (a = 0; a < 3; a++) {
        base[a] = r->cbox.lo[a];
        /* all centres in one plane (or a span that overflows): every prim
           in bin 0, the axis skipped */
        scale[a] = r->cbox.hi[a] > r->cbox.lo[a] ? RTRI__TO_REAL(nbins) / (r->cbox.hi[a] - r->cbox.lo[a]) : 0;
        for (b = 0; b < nbins; b++) {
            RTRI__FN(rtri__bvh_box_clear)(&bins[a][b]);
            bn[a][b] = 0;
        }
    }
    RTRI__FN(rtri__bvh_bin_prims)(bld->prims + r->first, r->count, base, scale, nbins, bins, bn);
    for (a = 0; a < 3; a++) {
        RTRI__TYPE(rtri__bvh_box) s;
        double right_area[RTRI__BVH_BINS], area = 0;
        size_t right_n[RTRI__BVH_BINS], n;
        if (!(scale[a] > 0)) continue;
        /* sweep from the right: area and count right of each boundary */
        RTRI__FN(rtri__bvh_box_clear)(&s);
        n = 0;
        for (b = nbins - 1; b > 0; b--) {
            if (bn[a][b]) {
                RTRI__FN(rtri__bvh_box_union)(&s, &bins[a][b]);
                n += bn[a][b];
                area = RTRI__FN(rtri__bvh_area)(s.lo, s.hi);
            }
            right_area[b] = area;
            right_n[b] = n;
        }
        /* sweep from the left; boundary b splits bins < b from >= b */
        RTRI__FN(rtri__bvh_box_clear)(&s);
        n = 0;
        for (b = 1; b < nbins; b++) {
            double cost;
            if (bn[a][b - 1]) {
                RTRI__FN(rtri__bvh_box_union)(&s, &bins[a][b - 1]);
                n += bn[a][b - 1];
                area = RTRI__FN(rtri__bvh_area)(s.lo, s.hi);
            }
            if (!n || !right_n[b]) continue;
            cost = area * RTRI__FN(rtri__bvh_cost)(n) + right_area[b] * RTRI__FN(rtri__bvh_cost)(right_n[b]);
            if (cost < best_cost) {
                best_cost = cost;
                best_axis = a;
                best_bin = b;
            }
        }
    }
    if (best_axis < 0) return 0;
    RTRI__FN(rtri__bvh_box_clear)(&lft->cbox);
    RTRI__FN(rtri__bvh_box_clear)(&rgt->cbox);
    nl = RTRI__FN(rtri__bvh_partition)(bld->prims + r->first, r->count, best_axis, best_bin,
                                      &lft->cbox, &rgt->cbox);
    RTRI__FN(rtri__bvh_box_clear)(&lft->box);
    RTRI__FN(rtri__bvh_box_clear)(&rgt->box);
    for (b = 0; b < nbins; b++)
        RTRI__FN(rtri__bvh_box_union)(b < best_bin ? &lft->box : &rgt->box, &bins[best_axis][b]);
    lft->area = RTRI__FN(rtri__bvh_area)(lft->box.lo, lft->box.hi);
    rgt->area = RTRI__FN(rtri__bvh_area)(rgt->box.lo, rgt->box.hi);
    RTRI__FN(rtri__bvh_sides)(r, nl, lft, rgt);
    return 1;
}

/* The SAH split of a small range (at most RTRI__BVH_SMALL prims) over every
   boundary between its prims sorted by centre on each axis (ties by input
   index), instead of over bins: exact where binning costs most per prim
   (the bins' setup and sweeps outweigh a few prims).  Axes on which all
   centres are equal are skipped, as the binned split skips them.  Same
   cost model and result as rtri__bvh_sah. */
RTRI__API int RTRI__FN(rtri__bvh_sah_small)(RTRI__TYPE(rtri__bvh_builder) *bld,
                                        const RTRI__TYPE(rtri__bvh_range) *r,
                                        RTRI__TYPE(rtri__bvh_range) *lft,
                                        RTRI__TYPE(rtri__bvh_range) *rgt)
{
    RTRI__TYPE(rtri__bvh_prim) *p = bld->prims + r->first, tmp[RTRI__BVH_SMALL];
    RTRI__TYPE(rtri__bvh_box) box[RTRI__BVH_SMALL], s;
    RTRI__REAL key[RTRI__BVH_SMALL];
    unsigned char order[3][RTRI__BVH_SMALL];
    double right_area[RTRI__BVH_SMALL];
    double best_cost = (r->count <= RTRI__BVH_LANES ? r->area * RTRI__FN(rtri__bvh_cost)(r->count) : HUGE_VAL) -
                       r->area * RTRI__BVH_NODE_COST;
    int n = RTRI__CAST(int, r->count), best_axis = -1, best_k = 0, a, i, j;
    /* no split beats a leaf when a node costs as much as its triangles
       (the sides' costs are not negative) */
    if (RTRI__CAST(double, r->count) <= RTRI__BVH_NODE_COST) return 0;
    for (i = 0; i < n; i++) RTRI__FN(rtri__bvh_prim_box)(p + i, box + i);
    for (a = 0; a < 3; a++) {
        unsigned char *o = order[a];
        if (!(r->cbox.hi[a] > r->cbox.lo[a])) continue;
        /* insertion sort of the prims by (centre, input index) */
        for (i = 0; i < n; i++) {
            RTRI__REAL c = RTRI__FN(rtri__bvh_centre)(p + i, a);
            for (j = i; j > 0 && (key[j - 1] > c || (key[j - 1] == c && p[o[j - 1]].tri.u > p[i].tri.u)); j--) {
                key[j] = key[j - 1];
                o[j] = o[j - 1];
            }
            key[j] = c;
            o[j] = RTRI__CAST(unsigned char, i);
        }
        /* sweep from the right: area right of each boundary k (prims >= k) */
        s = box[o[n - 1]];
        for (i = n - 1; i > 0; i--) {
            if (i < n - 1) RTRI__FN(rtri__bvh_box_union)(&s, box + o[i]);
            right_area[i] = RTRI__FN(rtri__bvh_area)(s.lo, s.hi);
        }
        s = box[o[0]];
        for (i = 1; i < n; i++) {
            double cost;
            if (i > 1) RTRI__FN(rtri__bvh_box_union)(&s, box + o[i - 1]);
            cost = RTRI__FN(rtri__bvh_area)(s.lo, s.hi) * RTRI__FN(rtri__bvh_cost)(RTRI__CAST(size_t, i)) +
                   right_area[i] * RTRI__FN(rtri__bvh_cost)(RTRI__CAST(size_t, n - i));
            if (cost < best_cost) {
                best_cost = cost;
                best_axis = a;
                best_k = i;
            }
        }
    }
    if (best_axis < 0) return 0;
    for (i = 0; i < n; i++) tmp[i] = p[order[best_axis][i]];
    memcpy(p, tmp, RTRI__CAST(size_t, n) * sizeof *p);
    RTRI__FN(rtri__bvh_sides)(r, RTRI__CAST(size_t, best_k), lft, rgt);
    RTRI__FN(rtri__bvh_range_fit)(bld, lft);
    RTRI__FN(rtri__bvh_range_fit)(bld, rgt);
    return 1;
}

/* Splits range r in two (1) or keeps it a leaf (0): the SAH's choice; a
   median split where the SAH finds none for more prims than a leaf holds,
   and always past RTRI__BVH_SAH_DEPTH, so the tree's depth is bounded. */
RTRI__API int RTRI__FN(rtri__bvh_split)(RTRI__TYPE(rtri__bvh_builder) *bld,
                                    const RTRI__TYPE(rtri__bvh_range) *r,
                                    RTRI__TYPE(rtri__bvh_range) *lft,
                                    RTRI__TYPE(rtri__bvh_range) *rgt)
{
    if (r->count <= 1) return 0;
    if (r->depth < RTRI__BVH_SAH_DEPTH) {
        if (r->count <= RTRI__BVH_SMALL ? RTRI__FN(rtri__bvh_sah_small)(bld, r, lft, rgt)
                                        : RTRI__FN(rtri__bvh_sah)(bld, r, lft, rgt))
            return 1;
        if (r->count <= RTRI__BVH_LANES) return 0;
    }
    RTRI__FN(rtri__bvh_median)(bld, r, lft, rgt);
    return 1;
}

/* a new wide node's index, the array doubled when full; 0 when RTRI_MALLOC
   fails (never a new node's index: the root is 0) */
RTRI__API size_t RTRI__FN(rtri__bvh_new_node)(RTRI__TYPE(rtri__bvh_builder) *bld)
{
    if (bld->nwide == bld->wide_cap) {
        size_t cap = 2 * bld->wide_cap;
        RTRI__TYPE(rtri__bvh_node) *w;
        if (cap > ~RTRI__CAST(size_t, 0) / sizeof *w) return 0;
        w = RTRI__CAST(RTRI__TYPE(rtri__bvh_node) *, RTRI_MALLOC(cap * sizeof *w));
        if (!w) return 0;
        memcpy(w, bld->wide, bld->nwide * sizeof *w);
        RTRI_FREE(bld->wide);
        bld->wide = w;
        bld->wide_cap = cap;
    }
    return bld->nwide++;
}

/* slot k of a node gets the box [lo, hi] widened by the node's part of the
   box test's margin, 16u reach (an exact product: a power of two; reach
   set first), each end rounded outward (see rtri__bvh_boxes) */
RTRI__API void RTRI__FN(rtri__bvh_set_box)(RTRI__TYPE(rtri__bvh_node) *node, int k,
                                       const RTRI__REAL *lo, const RTRI__REAL *hi)
{
    RTRI__REAL widen = node->reach * RTRI__FN(rtri__bvh_widen)();
    int a;
    for (a = 0; a < 3; a++) {
        node->bounds[2 * a][k] = RTRI__MATH(nextafter)(lo[a] - widen, -RTRI__REAL_INF);
        node->bounds[2 * a + 1][k] = RTRI__MATH(nextafter)(hi[a] + widen, RTRI__REAL_INF);
    }
}

/* Makes wide node w over the n (1 or 2) ranges given: opens the child of
   largest area that is not a leaf until eight children or only leaves
   remain (the ranges split as they are opened), then numbers the children
   in slot order, recursing into each inner one: the leaves and nodes lie in
   depth-first order.  0 when RTRI_MALLOC fails. */
RTRI__API int RTRI__FN(rtri__bvh_build_wide)(RTRI__TYPE(rtri__bvh_builder) *bld,
                                         const RTRI__TYPE(rtri__bvh_range) *in, int n, size_t w)
{
    RTRI__TYPE(rtri__bvh_range) kids[RTRI__BVH_WIDTH], sides[2];
    RTRI__TYPE(rtri__bvh_node) *node;
    int nk = n, k, a;
    for (k = 0; k < n; k++) kids[k] = in[k];
    while (nk < RTRI__BVH_WIDTH) {
        int open = -1;
        double best = -1;
        for (k = 0; k < nk; k++)
            if (!kids[k].leaf && kids[k].area > best) {
                best = kids[k].area;
                open = k;
            }
        if (open < 0) break;
        if (!RTRI__FN(rtri__bvh_split)(bld, kids + open, sides, sides + 1)) {
            kids[open].leaf = 1;
            continue;
        }
        kids[open] = sides[0];
        kids[nk++] = sides[1];
    }
    node = bld->wide + w;
    for (k = 0; k < RTRI__BVH_WIDTH; k++) {
        for (a = 0; a < 3; a++) {
            node->bounds[2 * a][k] = RTRI__REAL_INF;
            node->bounds[2 * a + 1][k] = -RTRI__REAL_INF;
        }
        node->child[k] = 0;
    }
    memset(node->pad, 0, sizeof node->pad);
    node->used = (1u << nk) - 1u;
    node->reach = 0;
    for (k = 0; k < nk; k++)
        for (a = 0; a < 3; a++)
            node->reach = RTRI__FN(rtri__bvh_max)(node->reach, RTRI__FN(rtri__bvh_max)(RTRI__FN(rtri__bvh_abs)(kids[k].box.lo[a]), RTRI__FN(rtri__bvh_abs)(kids[k].box.hi[a])));
    for (k = 0; k < nk; k++) RTRI__FN(rtri__bvh_set_box)(node, k, kids[k].box.lo, kids[k].box.hi);
    for (k = 0; k < nk; k++) {
        const RTRI__TYPE(rtri__bvh_range) *c = kids + k;
        if (!c->leaf && RTRI__FN(rtri__bvh_split)(bld, c, sides, sides + 1)) {
            size_t child = RTRI__FN(rtri__bvh_new_node)(bld);
            if (!child) return 0;
            bld->wide[w].child[k] = child & 0xFFFFFFFFu; /* (the array may have moved) */
            if (!RTRI__FN(rtri__bvh_build_wide)(bld, sides, 2, child)) return 0;
        } else {
            size_t leaf = bld->nleaves++;
            bld->leaf[leaf].first = c->first & 0xFFFFFFFFu;
            bld->leaf[leaf].count = c->count & 0xFFFFFFFFu;
            /* (masked to 32 bits: the counts fit, see RTRI__BVH_MAX_TRIS; a cast
               would be "useless" to g++ where size_t is 32 bits) */
            bld->wide[w].child[k] = RTRI__BVH_LEAF | (((leaf << 3) | (c->count - 1)) & 0xFFFFFFFFu);
        }
    }
    return 1;
}

RTRI__API void RTRI__FN(rtri_bvh_free)(RTRI__TYPE(rtri_bvh) *bvh)
{
    if (!bvh) return;
    if (bvh->alloc) RTRI_FREE(bvh->alloc);
    bvh->alloc = 0;
    bvh->nodes = 0;
    bvh->leaves = 0;
    bvh->index = 0;
    bvh->nnodes = bvh->nleaves = bvh->ntris = bvh->bytes = bvh->nonfinite = 0;
}

/* the tree's box for the inside queries: the root's children's stored
   boxes joined (an empty slot's empty box changes nothing) */
RTRI__API void RTRI__FN(rtri__bvh_tree_box)(RTRI__TYPE(rtri_bvh) *bvh)
{
    int a, n;
    for (a = 0; a < 3; a++) {
        const RTRI__REAL *l = bvh->nodes[0].bounds[2 * a], *h = bvh->nodes[0].bounds[2 * a + 1];
        bvh->box[a] = l[0];
        bvh->box[3 + a] = h[0];
        for (n = 1; n < RTRI__BVH_WIDTH; n++) {
            bvh->box[a] = l[n] < bvh->box[a] ? l[n] : bvh->box[a];
            bvh->box[3 + a] = h[n] > bvh->box[3 + a] ? h[n] : bvh->box[3 + a];
        }
    }
}

RTRI__API int RTRI__FN(rtri_bvh_build)(RTRI__TYPE(rtri_bvh) *bvh, const RTRI__REAL *verts,
                                    size_t nverts, size_t vstride, const unsigned *idx,
                                    size_t istride, size_t ntris, unsigned options)
{
    size_t vs = vstride ? vstride : 3 * sizeof(RTRI__REAL);
    size_t is = istride ? istride : 3 * sizeof(unsigned);
    size_t i, kept = 0, off_verts, off_index, total;
    RTRI__TYPE(rtri__bvh_builder) bld;
    RTRI__TYPE(rtri__bvh_range) root;
    unsigned char *base;
    (void)options;
    if (!bvh) return RTRI_BVH_EARG;
    memset(bvh, 0, sizeof *bvh);
    bvh->ninput = ntris;
    if ((ntris && !verts) || vs < 3 * sizeof(RTRI__REAL) || vs % sizeof(RTRI__REAL) ||
        is < 3 * sizeof(unsigned) || is % sizeof(unsigned) || ntris >= RTRI__BVH_MAX_TRIS)
        return RTRI_BVH_EARG;
    if (!idx && ntris > nverts / 3) return RTRI_BVH_EARG; /* a soup needs 3 per triangle */
    /* every index checked before any vertex is read or memory taken */
    if (idx) {
        for (i = 0; i < ntris; i++) {
            const unsigned *t = RTRI__AT(unsigned, RTRI__BYTES(idx) + i * is);
            if (t[0] >= nverts || t[1] >= nverts || t[2] >= nverts) {
                bvh->bad = i;
                return RTRI_BVH_EINDEX;
            }
        }
    }
    if (!ntris) return RTRI_BVH_OK;
    /* build memory: the prims and the leaf records in one block (the sizes
       fit: ntris < 2^28), the wide nodes in an array that doubles, starting
       at about twice what meshes need */
    bld.prims = RTRI__CAST(RTRI__TYPE(rtri__bvh_prim) *,
                           RTRI_MALLOC(ntris * (sizeof *bld.prims + sizeof *bld.leaf)));
    if (!bld.prims) return RTRI_BVH_ENOMEM;
    bld.leaf = RTRI__CAST(RTRI__TYPE(rtri__bvh_leafrec) *, RTRI__CAST(void *, bld.prims + ntris));
    bld.wide_cap = ntris / 5 + 1;
    bld.wide = RTRI__CAST(RTRI__TYPE(rtri__bvh_node) *, RTRI_MALLOC(bld.wide_cap * sizeof *bld.wide));
    if (!bld.wide) {
        RTRI_FREE(bld.prims);
        return RTRI_BVH_ENOMEM;
    }
    bld.nwide = 1; /* the root */
    bld.nleaves = 0;
    RTRI__FN(rtri__bvh_box_clear)(&root.box);
    RTRI__FN(rtri__bvh_box_clear)(&root.cbox);
    for (i = 0; i < ntris; i++) {
        const RTRI__REAL *v[3];
        RTRI__TYPE(rtri__bvh_prim) *p = bld.prims + kept;
        RTRI__REAL c[3];
        int a, k;
        for (k = 0; k < 3; k++)
            v[k] = RTRI__FN(rtri__bvh_vertex)(verts, vs, RTRI__FN(rtri__bvh_corner)(idx, is, i, k));
        a = RTRI__FN(rtri__bvh_keep)(v[0], v[1], v[2]);
        if (a <= 0) {
            if (a < 0) bvh->nonfinite++;
            continue;
        }
        for (a = 0; a < 3; a++) {
            RTRI__REAL lo = v[0][a], hi = v[0][a];
            lo = v[1][a] < lo ? v[1][a] : lo; hi = v[1][a] > hi ? v[1][a] : hi;
            lo = v[2][a] < lo ? v[2][a] : lo; hi = v[2][a] > hi ? v[2][a] : hi;
            p->lo[a] = lo;
            p->hi[a] = hi;
        }
        p->tri.r = 0;
        p->tri.u = i & 0xFFFFFFFFu;
        p->bin.r = 0;
        for (a = 0; a < 3; a++) c[a] = RTRI__FN(rtri__bvh_centre)(p, a);
        RTRI__FN(rtri__bvh_box_grow)(root.box.lo, root.box.hi, p->lo, p->hi);
        RTRI__FN(rtri__bvh_box_grow)(root.cbox.lo, root.cbox.hi, c, c);
        kept++;
    }
    bvh->ntris = kept;
    if (kept) {
        root.area = RTRI__FN(rtri__bvh_area)(root.box.lo, root.box.hi);
        root.first = 0;
        root.count = kept;
        root.depth = 0;
        root.leaf = 0;
        if (!RTRI__FN(rtri__bvh_build_wide)(&bld, &root, 1, 0)) {
            RTRI_FREE(bld.wide);
            RTRI_FREE(bld.prims);
            memset(bvh, 0, sizeof *bvh);
            return RTRI_BVH_ENOMEM;
        }
        bvh->nnodes = bld.nwide;
        bvh->nleaves = bld.nleaves;
        off_verts = rtri__bvh_align64(bvh->nnodes * sizeof(RTRI__TYPE(rtri__bvh_node)));
        off_index = rtri__bvh_align64(off_verts + bvh->nleaves * sizeof(RTRI__TYPE(rtri__bvh_leaf)));
        total = off_index + bvh->nleaves * RTRI__BVH_LANES * sizeof(uint32_t) + 63;
        bvh->alloc = RTRI_MALLOC(total);
        if (!bvh->alloc) {
            RTRI_FREE(bld.wide);
            RTRI_FREE(bld.prims);
            memset(bvh, 0, sizeof *bvh);
            return RTRI_BVH_ENOMEM;
        }
        base = RTRI__CAST(unsigned char *, bvh->alloc);
        base += (64 - (RTRI__ADDRESS(base) & 63)) & 63;
        bvh->nodes = RTRI__CAST(RTRI__TYPE(rtri__bvh_node) *, RTRI__CAST(void *, base));
        bvh->leaves = RTRI__CAST(RTRI__TYPE(rtri__bvh_leaf) *, RTRI__CAST(void *, base + off_verts));
        bvh->index = RTRI__CAST(uint32_t *, RTRI__CAST(void *, base + off_index));
        memcpy(bvh->nodes, bld.wide, bvh->nnodes * sizeof *bvh->nodes);
        /* the leaves' own copies of the vertices, unused lanes zero */
        for (i = 0; i < bvh->nleaves; i++) {
            const RTRI__TYPE(rtri__bvh_leafrec) *b = bld.leaf + i;
            RTRI__TYPE(rtri__bvh_leaf) *leaf = bvh->leaves + i;
            size_t lane;
            int k, a;
            if (b->count < RTRI__BVH_LANES) memset(leaf, 0, sizeof *leaf);
            for (lane = 0; lane < RTRI__BVH_LANES; lane++) {
                uint32_t t = lane < b->count ? bld.prims[b->first + lane].tri.u : 0;
                bvh->index[i * RTRI__BVH_LANES + lane] = t;
                if (lane >= b->count) continue;
                for (k = 0; k < 3; k++) {
                    const RTRI__REAL *v = RTRI__FN(rtri__bvh_vertex)(verts, vs, RTRI__FN(rtri__bvh_corner)(idx, is, t, k));
                    for (a = 0; a < 3; a++) leaf->v[3 * k + a][lane] = v[a];
                }
            }
        }
        bvh->bytes = total;
    }
    RTRI_FREE(bld.wide);
    RTRI_FREE(bld.prims);
    if (bvh->nodes) RTRI__FN(rtri__bvh_tree_box)(bvh);
    return RTRI_BVH_OK;
}

/* the box of the triangles in lanes [0, count) of leaf l, re-read from verts
   into the leaf */
RTRI__API void RTRI__FN(rtri__bvh_refit_leaf)(RTRI__TYPE(rtri_bvh) *bvh, size_t l, size_t count,
                                          const RTRI__REAL *verts, size_t vs, const unsigned *idx,
                                          size_t is, RTRI__REAL *lo, RTRI__REAL *hi)
{
    RTRI__TYPE(rtri__bvh_leaf) *leaf = bvh->leaves + l;
    size_t lane;
    int k, a;
    RTRI__FN(rtri__bvh_box_empty)(lo, hi);
    for (lane = 0; lane < count; lane++) {
        size_t t = bvh->index[l * RTRI__BVH_LANES + lane];
        for (k = 0; k < 3; k++) {
            const RTRI__REAL *v = RTRI__FN(rtri__bvh_vertex)(verts, vs, RTRI__FN(rtri__bvh_corner)(idx, is, t, k));
            for (a = 0; a < 3; a++) leaf->v[3 * k + a][lane] = v[a];
            RTRI__FN(rtri__bvh_box_grow)(lo, hi, v, v);
        }
    }
}

/* Refits node j and everything below it from the leaves' new vertices,
   depth first (the stored boxes are widened by each node's own reach, so
   a parent needs its children's plain boxes); [lo, hi]: the plain box of
   everything below.  The depth is the tree's, bounded (RTRI__BVH_STACK). */
RTRI__API void RTRI__FN(rtri__bvh_refit_node)(RTRI__TYPE(rtri_bvh) *bvh, size_t j, const RTRI__REAL *verts,
                                          size_t vs, const unsigned *idx, size_t is,
                                          RTRI__REAL *lo, RTRI__REAL *hi)
{
    RTRI__TYPE(rtri__bvh_node) *node = bvh->nodes + j;
    RTRI__REAL clo[RTRI__BVH_WIDTH][3], chi[RTRI__BVH_WIDTH][3];
    int k, a;
    RTRI__FN(rtri__bvh_box_empty)(lo, hi);
    node->reach = 0;
    for (k = 0; k < RTRI__BVH_WIDTH; k++) {
        uint32_t c = node->child[k];
        if (!((node->used >> k) & 1u)) continue;
        if (c & RTRI__BVH_LEAF)
            RTRI__FN(rtri__bvh_refit_leaf)(bvh, (c & ~RTRI__BVH_LEAF) >> 3, (c & 7u) + 1, verts, vs, idx, is,
                                          clo[k], chi[k]);
        else
            RTRI__FN(rtri__bvh_refit_node)(bvh, c, verts, vs, idx, is, clo[k], chi[k]);
        RTRI__FN(rtri__bvh_box_grow)(lo, hi, clo[k], chi[k]);
        for (a = 0; a < 3; a++)
            node->reach = RTRI__FN(rtri__bvh_max)(node->reach, RTRI__FN(rtri__bvh_max)(RTRI__FN(rtri__bvh_abs)(clo[k][a]), RTRI__FN(rtri__bvh_abs)(chi[k][a])));
    }
    for (k = 0; k < RTRI__BVH_WIDTH; k++)
        if ((node->used >> k) & 1u) RTRI__FN(rtri__bvh_set_box)(node, k, clo[k], chi[k]);
}

RTRI__API int RTRI__FN(rtri_bvh_refit)(RTRI__TYPE(rtri_bvh) *bvh, const RTRI__REAL *verts,
                                    size_t nverts, size_t vstride, const unsigned *idx,
                                    size_t istride)
{
    size_t vs = vstride ? vstride : 3 * sizeof(RTRI__REAL);
    size_t is = istride ? istride : 3 * sizeof(unsigned);
    size_t i, j;
    int k;
    if (!bvh) return RTRI_BVH_EARG;
    if ((bvh->ntris && !verts) || vs < 3 * sizeof(RTRI__REAL) || vs % sizeof(RTRI__REAL) ||
        is < 3 * sizeof(unsigned) || is % sizeof(unsigned))
        return RTRI_BVH_EARG;
    if (!idx && bvh->ninput > nverts / 3) return RTRI_BVH_EARG;
    /* every index checked before any vertex is read, as the build does */
    if (idx) {
        for (i = 0; i < bvh->ninput; i++) {
            const unsigned *t = RTRI__AT(unsigned, RTRI__BYTES(idx) + i * is);
            if (t[0] >= nverts || t[1] >= nverts || t[2] >= nverts) {
                bvh->bad = i;
                return RTRI_BVH_EINDEX;
            }
        }
    }
    /* every kept triangle's new vertices finite, before anything is
       written (a non-finite box would open every node above it) */
    for (j = 0; j < bvh->nnodes; j++) {
        const RTRI__TYPE(rtri__bvh_node) *node = bvh->nodes + j;
        for (k = 0; k < RTRI__BVH_WIDTH; k++) {
            uint32_t c = node->child[k];
            size_t l, count, lane;
            if (!((node->used >> k) & 1u) || !(c & RTRI__BVH_LEAF)) continue;
            l = (c & ~RTRI__BVH_LEAF) >> 3;
            count = (c & 7u) + 1;
            for (lane = 0; lane < count; lane++) {
                size_t t = bvh->index[l * RTRI__BVH_LANES + lane];
                int m;
                for (m = 0; m < 3; m++) {
                    const RTRI__REAL *v = RTRI__FN(rtri__bvh_vertex)(verts, vs, RTRI__FN(rtri__bvh_corner)(idx, is, t, m));
                    if (!(RTRI__FN(rtri__finite)(v[0]) && RTRI__FN(rtri__finite)(v[1]) &&
                          RTRI__FN(rtri__finite)(v[2]))) {
                        bvh->bad = t;
                        return RTRI_BVH_EARG;
                    }
                }
            }
        }
    }
    if (bvh->nnodes) {
        RTRI__REAL lo[3], hi[3];
        RTRI__FN(rtri__bvh_refit_node)(bvh, 0, verts, vs, idx, is, lo, hi);
        RTRI__FN(rtri__bvh_tree_box)(bvh); /* the inside queries' outside test */
    }
    return RTRI_BVH_OK;
}

/* the box tests' three forms (rtri__bvh_boxes) */
#ifndef RTRI__BVH_RAISED
#define RTRI__BVH_RAISED 0 /* (plane - org) * inv, the exit raised by its error */
#define RTRI__BVH_SCALED 1 /* inverses scaled by 1 -+ 16u, no raise (tmin >= 0) */
#define RTRI__BVH_FUSED 2  /* the same in one FMA a plane (finite products) */
#endif

/* Per-ray state of the box tests. */
typedef struct RTRI__TYPE(rtri__bvh_ray) {
    RTRI__REAL org[3]; /* (and org_reach) the portable setup's, for rtri__bvh_axis */
    /* 1/dir for the planes entered (inv) and left (ifar); NaN where |dir|
       is below 1/RTRI__REAL_MAX (see below); in the SCALED and FUSED forms
       scaled by 1 - 16u and 1 + 16u.  inv, ifar, onear and ofar have a
       spare fourth lane: the SIMD setup stores its registers whole (a copy of three lanes
       each through a local array took 3-5% of a primary ray's time and 16%
       of fandisk's bounce rays', docs/bvh.md) */
    RTRI__REAL inv[4], ifar[4];
    /* org moved by the ray's part of the box widening (see rtri__bvh_boxes)
       against dir (onear, for the planes entered) and along it (ofar); in
       the FUSED form times inv and ifar */
    RTRI__REAL onear[4], ofar[4];
    int form; /* RTRI__BVH_RAISED, _SCALED or _FUSED */
    /* the rows of bounds[][] of the planes entered and left on each axis
       (the low row for a positive dir) */
    size_t near_row[3], far_row[3];
    RTRI__REAL tmin;
    RTRI__REAL org_reach; /* the largest |org| component */
    RTRI__REAL rcp[4]; /* 1/dir and a spare lane, unscaled (SIMD builds): the frame's, rtri__bvh_frame */
} RTRI__TYPE(rtri__bvh_ray);

/* nextafter(x, +inf) for a finite x, on its bits: the next admissible t
   after a hit (a libm call on the hit path otherwise) */
RTRI__API RTRI__REAL RTRI__FN(rtri__bvh_next_up)(RTRI__REAL x)
{
#if RTRI__DOUBLE
    uint64_t b;
#else
    uint32_t b;
#endif
    if (x == 0) return RTRI__REAL_TINY; /* +0 and -0 */
    memcpy(&b, &x, sizeof b);
    if (x > 0) b++; else b--; /* away from zero for x > 0, toward it for x < 0 */
    memcpy(&x, &b, sizeof b);
    return x;
}

/* x raised by its possible rounding error in the box tests (see below) */
/* 2 gamma(3) ~ 6u for the box test's roundings, plus the two roundings of
   the raise itself: 10u */
RTRI__API RTRI__REAL RTRI__FN(rtri__bvh_slack)(void) { return RTRI__TO_REAL(10.0 * RTRI__UNIT_ROUNDOFF); }
/* products that underflow err by up to a subnormal unit each */
RTRI__API RTRI__REAL RTRI__FN(rtri__bvh_pad)(void) { return 4 * RTRI__REAL_TINY; }
RTRI__API RTRI__REAL RTRI__FN(rtri__bvh_raise)(RTRI__REAL x)
{
    return (x + (x < 0 ? -x : x) * RTRI__FN(rtri__bvh_slack)()) + RTRI__FN(rtri__bvh_pad)();
}

/* Boxes entered beyond the best hit's t are skipped, but not those entered
   just beyond it: a triangle the ray grazes (nearly in its plane) within
   rounding of its edge can be a watertight hit whose t, that of its plane,
   lies before the ray's passage through the triangle's box.  A margin of
   2^-10 of t keeps such hits for angles above 16u * 2^10 radians (float
   1e-3, double 2e-12), and costs nothing measurable. */
RTRI__API RTRI__REAL RTRI__FN(rtri__bvh_cull_beyond)(RTRI__REAL t)
{
    return t + (t < 0 ? -t : t) / 1024;
}

#if defined(RTRI__BVH_SIMD)
/* one slab parameter of the box test for a register of boxes (the form a
   constant of each specialization): (plane - org) * inv, or in the FUSED
   form plane * inv - org in one FMA (org there is already org * inv) */
RTRI__KERNEL RTRI__BVH_V RTRI__FN(rtri__bvh_slab)(const RTRI__REAL *plane, RTRI__REAL inv,
                                               RTRI__REAL org, int form)
{
#if defined(RTRI__BVH_VFMSUB)
    if (form == RTRI__BVH_FUSED)
        return RTRI__BVH_VFMSUB(RTRI__BVH_VLOAD(plane), RTRI__BVH_VSET(inv), RTRI__BVH_VSET(org));
#endif
    (void)form;
    return RTRI__BVH_VMUL(RTRI__BVH_VSUB(RTRI__BVH_VLOAD(plane), RTRI__BVH_VSET(org)), RTRI__BVH_VSET(inv));
}
#endif

/* The box test, for the eight children of a node.  Two margins make it
   conservative for the watertight leaf test, not only for the exact ray:
   - Position: the watertight test decides in a sheared frame whose vertex
     coordinates carry rounding errors up to about 8u of the largest
     |vertex - org| component (two differences, the rounded shear), so it
     may report a hit for a ray passing that close beside a triangle (that
     is what makes it watertight).  Each box is widened by
     delta = 16u * M, M the largest |bound - org| over the box's six planes,
     which bounds that for every triangle inside (twice the 8u, for the
     roundings of the widened planes themselves).  M <= reach + |org|: the
     build widens the stored boxes by 16u reach (rounded outward), the ray
     moves its origin by 16u |org| (an exact product, a power of two) toward
     each plane it tests.
   - Parameter (Ize, "Robust BVH Ray Traversal", JCGT 2013): the entry and
     exit parameters (plane - org) * inv are each within gamma(3) of exact;
     raising the exit by rtri__bvh_raise keeps entry <= exit whenever the
     exact ones are so ordered.
   An axis with dir = 0 gives +-inf, or NaN when org lies exactly on a
   widened plane: the NaN-ignoring max/min (a > b ? a : b keeps b when a is
   NaN) then leave that slab open, as it is for a closed box.  A component
   so small that 1/dir overflows has inv = NaN, which skips that slab:
   conservative.
   The SCALED and FUSED forms (SIMD builds, rays with tmin >= 0; set up by
   rtri__bvh_ray_setup) drop the raise.  A hit at t > tmin >= 0 in a box
   has every exact entry parameter <= t and every exact exit >= t > 0, so
   only nonnegative exits matter, and those computed with 1/dir scaled by
   1 + 16u are never below the exact ones: 1/dir (within 4u, subnormal or
   not, as |dir| <= RTRI__REAL_MAX), the scaling and the product (or the
   FMA) lose less than 16u; entries with 1/dir scaled by 1 - 16u are never
   above the exact ones, or stay negative, below tmin.  FUSED computes
   plane * inv - fl(org' * inv) in one FMA: the rounded product moves org'
   by at most 1.01u of the largest |org| component, which the 8u of the
   widening kept for roundings covers.  Products that underflow err by
   half a subnormal unit (two of them a parameter in FUSED): the exit gains
   rtri__bvh_pad (the ray's products moved a step outward instead take the
   add off the node's path but lengthen the setup: 0.95x on fandisk's
   bounce rays, docs/bvh.md).  Per node that is 6 FMAs (or 6 subtractions
   and 6 products), 6 max/min and one add and compare per eight boxes, as
   Embree's; the raise's |x|, product and two sums cost up to 14% of the
   trace time (docs/bvh.md).  tests/bvh/test_boxes checks every form
   against exact rationals, down to parameters in the subnormal range.
   Returns the mask of children entered; tnear[k] their entry parameters. */
RTRI__KERNEL unsigned RTRI__FN(rtri__bvh_boxes_k)(const RTRI__TYPE(rtri__bvh_node) *node,
                                              const RTRI__TYPE(rtri__bvh_ray) *r,
                                              RTRI__REAL tfar, RTRI__REAL *tnear, int form)
{
    const RTRI__REAL *nx = node->bounds[r->near_row[0]], *fx = node->bounds[r->far_row[0]];
    const RTRI__REAL *ny = node->bounds[r->near_row[1]], *fy = node->bounds[r->far_row[1]];
    const RTRI__REAL *nz = node->bounds[r->near_row[2]], *fz = node->bounds[r->far_row[2]];
    const RTRI__REAL ix = r->inv[0], iy = r->inv[1], iz = r->inv[2];
    const RTRI__REAL jx = r->ifar[0], jy = r->ifar[1], jz = r->ifar[2];
    /* the widened planes relative to org: the stored boxes carry the
       node's part of the widening, 16u reach (rtri__bvh_collapse), the ray
       adds 16u |org|: together 16u (reach + |org|) >= 16u M */
    const RTRI__REAL onx = r->onear[0], ofx = r->ofar[0];
    const RTRI__REAL ony = r->onear[1], ofy = r->ofar[1];
    const RTRI__REAL onz = r->onear[2], ofz = r->ofar[2];
    unsigned mask = 0;
    int k;
#if defined(RTRI__BVH_SIMD)
    /* the loop below, eight lanes (float) or four (double; AVX-512: eight)
       per instruction, the mask by movemask or a mask compare */
    for (k = 0; k < RTRI__BVH_WIDTH; k += RTRI__BVH_VLANES) {
        RTRI__BVH_V a, b, c, n, x;
        /* max(p, q) returns q when either is NaN: a NaN slab parameter is
           ignored (as a > n ? a : n) or, as the first operand's partner,
           takes the other slab with it (max(b, c) with c NaN): both leave
           the box open, conservative.  Two levels, not a chain of three:
           the node's latency.  The entry n before the exit's planes are
           loaded: 12 ray registers and 3 slabs fit AVX2's 16 (six slabs
           at once spilled) */
        a = RTRI__FN(rtri__bvh_slab)(nx + k, ix, onx, form);
        b = RTRI__FN(rtri__bvh_slab)(ny + k, iy, ony, form);
        c = RTRI__FN(rtri__bvh_slab)(nz + k, iz, onz, form);
        n = RTRI__BVH_VMAX(RTRI__BVH_VMAX(b, c), RTRI__BVH_VMAX(a, RTRI__BVH_VSET(r->tmin)));
        a = RTRI__FN(rtri__bvh_slab)(fx + k, jx, ofx, form);
        b = RTRI__FN(rtri__bvh_slab)(fy + k, jy, ofy, form);
        c = RTRI__FN(rtri__bvh_slab)(fz + k, jz, ofz, form);
        x = RTRI__BVH_VMIN(RTRI__BVH_VMIN(b, c), RTRI__BVH_VMIN(a, RTRI__BVH_VSET(tfar)));
        if (form == RTRI__BVH_RAISED) /* rtri__bvh_raise */
            x = RTRI__BVH_VADD(RTRI__BVH_VADD(x, RTRI__BVH_VMUL(RTRI__BVH_VABS(x), RTRI__BVH_VSET(RTRI__FN(rtri__bvh_slack)()))),
                               RTRI__BVH_VSET(RTRI__FN(rtri__bvh_pad)()));
        else
            x = RTRI__BVH_VADD(x, RTRI__BVH_VSET(RTRI__FN(rtri__bvh_pad)()));
        RTRI__BVH_VSTORE(tnear + k, n);
        mask |= RTRI__CAST(unsigned, RTRI__BVH_VMASK(RTRI__BVH_VLE(n, x))) << k;
    }
#else
    /* the RAISED form only (rtri__bvh_ray_setup) */
    RTRI__REAL tn[RTRI__BVH_WIDTH], tf[RTRI__BVH_WIDTH];
    (void)form;
    for (k = 0; k < RTRI__BVH_WIDTH; k++) {
        RTRI__REAL a = (nx[k] - onx) * ix, b = (ny[k] - ony) * iy, c = (nz[k] - onz) * iz;
        RTRI__REAL d = (fx[k] - ofx) * jx, e = (fy[k] - ofy) * jy, f = (fz[k] - ofz) * jz;
        RTRI__REAL n = r->tmin, x = tfar;
        n = a > n ? a : n;
        n = b > n ? b : n;
        n = c > n ? c : n;
        x = d < x ? d : x;
        x = e < x ? e : x;
        x = f < x ? f : x;
        tn[k] = n;
        tf[k] = RTRI__FN(rtri__bvh_raise)(x);
    }
    for (k = 0; k < RTRI__BVH_WIDTH; k++) {
        tnear[k] = tn[k];
        mask |= RTRI__CAST(unsigned, tn[k] <= tf[k]) << k;
    }
#endif
    return mask & node->used;
}

/* one specialization of the box test per form: the form is the ray's, so
   the branch is predicted after the first node */
RTRI__KERNEL unsigned RTRI__FN(rtri__bvh_boxes)(const RTRI__TYPE(rtri__bvh_node) *node,
                                            const RTRI__TYPE(rtri__bvh_ray) *r,
                                            RTRI__REAL tfar, RTRI__REAL *tnear)
{
#if defined(RTRI__BVH_SIMD)
    if (r->form == RTRI__BVH_FUSED)
        return RTRI__FN(rtri__bvh_boxes_k)(node, r, tfar, tnear, RTRI__BVH_FUSED);
    if (r->form == RTRI__BVH_SCALED)
        return RTRI__FN(rtri__bvh_boxes_k)(node, r, tfar, tnear, RTRI__BVH_SCALED);
#endif
    return RTRI__FN(rtri__bvh_boxes_k)(node, r, tfar, tnear, RTRI__BVH_RAISED);
}

/* Which lanes of a leaf may hit: the watertight test's edge functions in
   the leaf's own precision with a bound on their rounding error; it never
   drops a triangle whose exact edge signs the scalar test can accept.  The
   bound is in terms of the sheared coordinates, which are small for the
   triangles near the ray.  a, b, c (vertex - origin) are the scalar's
   bits, and so is x = a - sx c unless one of the two fuses it into an FMA
   (the filter does where the target has FMA, RTRI__BVH_LFNMADD; the scalar
   may under contraction): the two then differ by d <= u |sx c| +
   1.01 u (|x_s| + |x_l|) <= 1.02 u C + 2.03 u s, C = max |c|, s = max
   |x|, |y| of the lane (|sx|, |sy| <= 1 + 2u, |x_s| <= s + d).  The
   scalar's exact edge and the lane's exact edge differ by <= 4 s d + 2 d^2
   <= 4.08 u C s + 8.12 u s^2 + 2.08 u^2 C^2 + (u^2 s^2, u^2 C s terms),
   and the lane's rounding adds <= 4.02 u s^2 (3.01 u s^2 with the FMA
   form, one product rounded): the constants 13, 5 and 5
   below cover that (with room for the u^2 terms) and the
   bound's own 5 roundings; 16 subnormal steps cover products that
   underflow (an overflow makes the bound inf, a NaN the edges uncertain:
   the lane passes).  For a camera 3 mesh radii away from triangles 1/150
   of a radius wide, the batch's 80 u m^2 (m = max |a|,|b|,|c|) was as
   large as the edge functions (docs/bvh.md). */
RTRI__KERNEL unsigned RTRI__FN(rtri__bvh_leaf_filter_k)(const RTRI__TYPE(rtri__bvh_leaf) *leaf,
                                                     const RTRI__TYPE(rtri__wtray) *r,
                                                     const RTRI__TYPE(rtri__bvh_ray) *br, int t_test,
                                                     int kx, int ky, int kz)
{
    const RTRI__REAL gam_ss = RTRI__TO_REAL(13.0 * RTRI__UNIT_ROUNDOFF);
    const RTRI__REAL gam_cs = RTRI__TO_REAL(5.0 * RTRI__UNIT_ROUNDOFF);
    const RTRI__REAL gam_cc = RTRI__TO_REAL(5.0 * RTRI__UNIT_ROUNDOFF * RTRI__UNIT_ROUNDOFF);
    const RTRI__REAL tiny = 16 * RTRI__REAL_TINY;
    const RTRI__REAL *X0 = leaf->v[kx], *Y0 = leaf->v[ky], *Z0 = leaf->v[kz];
    const RTRI__REAL *X1 = leaf->v[3 + kx], *Y1 = leaf->v[3 + ky], *Z1 = leaf->v[3 + kz];
    const RTRI__REAL *X2 = leaf->v[6 + kx], *Y2 = leaf->v[6 + ky], *Z2 = leaf->v[6 + kz];
    const RTRI__REAL ox = r->ox, oy = r->oy, oz = r->oz, sx = r->sx, sy = r->sy;
#if defined(RTRI__BVH_SIMD)
    /* the loop below, all of the leaf's lanes per instruction */
    RTRI__BVH_L vox = RTRI__BVH_LSET(ox), voy = RTRI__BVH_LSET(oy), voz = RTRI__BVH_LSET(oz);
    RTRI__BVH_L vsx = RTRI__BVH_LSET(sx), vsy = RTRI__BVH_LSET(sy);
    RTRI__BVH_L a0 = RTRI__BVH_LSUB(RTRI__BVH_LLOAD(X0), vox), b0 = RTRI__BVH_LSUB(RTRI__BVH_LLOAD(Y0), voy);
    RTRI__BVH_L c0 = RTRI__BVH_LSUB(RTRI__BVH_LLOAD(Z0), voz), a1 = RTRI__BVH_LSUB(RTRI__BVH_LLOAD(X1), vox);
    RTRI__BVH_L b1 = RTRI__BVH_LSUB(RTRI__BVH_LLOAD(Y1), voy), c1 = RTRI__BVH_LSUB(RTRI__BVH_LLOAD(Z1), voz);
    RTRI__BVH_L a2 = RTRI__BVH_LSUB(RTRI__BVH_LLOAD(X2), vox), b2 = RTRI__BVH_LSUB(RTRI__BVH_LLOAD(Y2), voy);
    RTRI__BVH_L c2 = RTRI__BVH_LSUB(RTRI__BVH_LLOAD(Z2), voz);
    RTRI__BVH_L x0 = RTRI__BVH_LFNMADD(vsx, c0, a0), y0 = RTRI__BVH_LFNMADD(vsy, c0, b0);
    RTRI__BVH_L x1 = RTRI__BVH_LFNMADD(vsx, c1, a1), y1 = RTRI__BVH_LFNMADD(vsy, c1, b1);
    RTRI__BVH_L x2 = RTRI__BVH_LFNMADD(vsx, c2, a2), y2 = RTRI__BVH_LFNMADD(vsy, c2, b2);
    RTRI__BVH_L e0 = RTRI__BVH_LFMSUB(x2, y1, RTRI__BVH_LMUL(y2, x1));
    RTRI__BVH_L e1 = RTRI__BVH_LFMSUB(x0, y2, RTRI__BVH_LMUL(y0, x2));
    RTRI__BVH_L e2 = RTRI__BVH_LFMSUB(x1, y0, RTRI__BVH_LMUL(y1, x0));
    RTRI__BVH_L cm = RTRI__BVH_LMAX(RTRI__BVH_LMAX(RTRI__BVH_LABS(c0), RTRI__BVH_LABS(c1)), RTRI__BVH_LABS(c2));
    RTRI__BVH_L sh = RTRI__BVH_LMAX(RTRI__BVH_LMAX(RTRI__BVH_LABS(x0), RTRI__BVH_LABS(y0)),
                                    RTRI__BVH_LMAX(RTRI__BVH_LABS(x1), RTRI__BVH_LABS(y1)));
    RTRI__BVH_L bound, emax, emin;
    RTRI__BVH_M fail;
    sh = RTRI__BVH_LMAX(sh, RTRI__BVH_LMAX(RTRI__BVH_LABS(x2), RTRI__BVH_LABS(y2)));
    /* s (gam_ss s + gam_cs C) + (gam_cc C C + tiny) */
    bound = RTRI__BVH_LFMADD(sh, RTRI__BVH_LFMADD(RTRI__BVH_LSET(gam_ss), sh, RTRI__BVH_LMUL(RTRI__BVH_LSET(gam_cs), cm)),
                             RTRI__BVH_LFMADD(RTRI__BVH_LMUL(RTRI__BVH_LSET(gam_cc), cm), cm, RTRI__BVH_LSET(tiny)));
    /* A lane fails when it surely has edge functions of both signs: its
       largest above the bound and its smallest below minus the bound
       (max and min drop a NaN edge or pass it on, making that comparison
       false: the lane is judged by its other edges or kept; the scalar
       rejects a NaN edge anyway) */
    emax = RTRI__BVH_LMAX(RTRI__BVH_LMAX(e0, e1), e2);
    emin = RTRI__BVH_LMIN(RTRI__BVH_LMIN(e0, e1), e2);
    fail = RTRI__BVH_LAND(RTRI__BVH_LGT(emax, bound), RTRI__BVH_LLT(emin, RTRI__BVH_LNEG(bound)));
#if !RTRI__DOUBLE
    if (t_test) {
        /* The float BVH's plane test, from these registers (the double
           BVH's is rtri__bvh_leaf_plane, which says what it is for; an
           earlier float form rebuilt the plane's normal from the
           vertices, slower: docs/bvh.md): a lane whose exact t is surely
           <= tmin is dropped.  In exact arithmetic the ray is
           the sheared z axis, which meets the triangle's plane at
           z = sum E_i C_i / sum E_i (barycentric weights E_i / sum E_i,
           C_i = Z_i - oz), so t - tmin = (T - K D) / (dz D) with T =
           sum E_i C_i, D = sum E_i, K = tmin dz: the lane goes when D's
           sign is sure and (T - K D) sign(dz D) < 0 surely.  Errors
           (u = 2^-24): a, c within 1.01u; |sx - dx/dz| <= 2.01u (|sx| <=
           1); so |x_i - X_i| <= 2.04u s + 5.06u C (exact shear X_i, fused
           or not), and |e_i - E_i| <= s(13u s + 21u C) + 104u^2 C^2 = be
           (4 s d + 2 d^2 + 4.01u s^2).  Then |t - T| <= C (3.01 be +
           24.2u s^2) <= C (64u s (s + C) + 320u^2 C^2) = dt (|e_i| <=
           2.01 s^2, 3 products and 2 sums rounded), |d - D| <= 3 be +
           12.1u s^2 <= s (52u s + 64u C) + 320u^2 C^2 = dd, and g =
           fl(t - fl(k d)), k = fl(tmin dz), is within dt + |k| (1.01 dd +
           2.02u |d|) + 1.01u |g| of T - K D; 1 + 8u for the bounds' own
           roundings, F = 2^-100 for products that underflow (a normal
           number: subnormal bound terms cost a microcode assist each,
           docs/bvh.md).  Where the target has FMA the products and
           sums are fused (RTRI__BVH_LFMADD): fewer roundings, each bound
           above still holds.  NaN or inf keeps a lane. */
        const float u = RTRI__TO_REAL(RTRI__UNIT_ROUNDOFF);
        const RTRI__BVH_L fl = RTRI__BVH_LSET(RTRI__TO_REAL(ldexp(1.0, -100)));
        const RTRI__BVH_L k = RTRI__BVH_LSET(br->tmin * RTRI__TO_REAL(r->dk[2]));
        const RTRI__BVH_L t = RTRI__BVH_LFMADD(e2, c2, RTRI__BVH_LFMADD(e1, c1, RTRI__BVH_LMUL(e0, c0)));
        const RTRI__BVH_L d = RTRI__BVH_LADD(RTRI__BVH_LADD(e0, e1), e2);
        const RTRI__BVH_L g = RTRI__BVH_LFNMADD(k, d, t);
        const RTRI__BVH_L cc = RTRI__BVH_LMUL(RTRI__BVH_LSET(320 * u * u), RTRI__BVH_LMUL(cm, cm));
        const RTRI__BVH_L dd = RTRI__BVH_LFMADD(
            sh, RTRI__BVH_LFMADD(RTRI__BVH_LSET(52 * u), sh, RTRI__BVH_LMUL(RTRI__BVH_LSET(64 * u), cm)),
            RTRI__BVH_LADD(cc, fl));
        const RTRI__BVH_L dt = RTRI__BVH_LMUL(
            cm, RTRI__BVH_LFMADD(RTRI__BVH_LMUL(RTRI__BVH_LSET(64 * u), sh), RTRI__BVH_LADD(sh, cm), cc));
        const RTRI__BVH_L dg = RTRI__BVH_LFMADD(
            RTRI__BVH_LFMADD(
                RTRI__BVH_LSET(1.01f * u), RTRI__BVH_LABS(g),
                RTRI__BVH_LFMADD(RTRI__BVH_LABS(k),
                                 RTRI__BVH_LFMADD(RTRI__BVH_LSET(1.01f), dd,
                                                  RTRI__BVH_LMUL(RTRI__BVH_LSET(2.02f * u), RTRI__BVH_LABS(d))),
                                 dt)),
            RTRI__BVH_LSET(1 + 8 * u), fl);
        /* g sign(dz D): d's sign bit, flipped where dz < 0 */
        const RTRI__BVH_L q = RTRI__BVH_LXOR(RTRI__BVH_LXOR(g, RTRI__BVH_LSIGNBIT(d)),
                                             RTRI__BVH_LSET(r->flip ? -0.0f : 0.0f));
        /* before tmin: fails like a lane of surely mixed edge signs */
        fail = RTRI__BVH_LOR(fail, RTRI__BVH_LAND(RTRI__BVH_LGT(RTRI__BVH_LABS(d), dd),
                                                  RTRI__BVH_LLT(q, RTRI__BVH_LNEG(dg))));
    }
#else
    (void)br;
    (void)t_test;
#endif
    return ~RTRI__CAST(unsigned, RTRI__BVH_LMASK(fail)) & ((1u << RTRI__BVH_LANES) - 1u);
#else
    int pass[RTRI__BVH_LANES];
    unsigned mask = 0;
    int k;
    (void)br;
    (void)t_test;
    for (k = 0; k < RTRI__BVH_LANES; k++) {
        RTRI__REAL a0 = X0[k] - ox, b0 = Y0[k] - oy, c0 = Z0[k] - oz;
        RTRI__REAL a1 = X1[k] - ox, b1 = Y1[k] - oy, c1 = Z1[k] - oz;
        RTRI__REAL a2 = X2[k] - ox, b2 = Y2[k] - oy, c2 = Z2[k] - oz;
        RTRI__REAL x0 = a0 - sx * c0, y0 = b0 - sy * c0;
        RTRI__REAL x1 = a1 - sx * c1, y1 = b1 - sy * c1;
        RTRI__REAL x2 = a2 - sx * c2, y2 = b2 - sy * c2;
        RTRI__REAL e0 = x2 * y1 - y2 * x1, e1 = x0 * y2 - y0 * x2, e2 = x1 * y0 - y1 * x0;
        RTRI__REAL cm = c0 < 0 ? -c0 : c0, g, bound, sh = x0 < 0 ? -x0 : x0;
        g = c1 < 0 ? -c1 : c1; cm = g > cm ? g : cm;
        g = c2 < 0 ? -c2 : c2; cm = g > cm ? g : cm;
        g = y0 < 0 ? -y0 : y0; sh = g > sh ? g : sh;
        g = x1 < 0 ? -x1 : x1; sh = g > sh ? g : sh;
        g = y1 < 0 ? -y1 : y1; sh = g > sh ? g : sh;
        g = x2 < 0 ? -x2 : x2; sh = g > sh ? g : sh;
        g = y2 < 0 ? -y2 : y2; sh = g > sh ? g : sh;
        bound = sh * (gam_ss * sh + gam_cs * cm) + gam_cc * cm * cm + tiny;
        pass[k] = !(((e0 > bound) | (e1 > bound) | (e2 > bound)) &
                    ((e0 < -bound) | (e1 < -bound) | (e2 < -bound)));
    }
    for (k = 0; k < RTRI__BVH_LANES; k++) mask |= RTRI__CAST(unsigned, pass[k]) << k;
    return mask;
#endif
}

#if defined(RTRI__BVH_SIMD) && RTRI__DOUBLE
/* Which of the filter's lanes can pass the watertight test's hit path, by
   the t it reports: rtri__plane_t for four lanes at once in AVX doubles
   (float vertices convert to double exactly), the same operations in the
   same order, so without contraction each lane's t and dt are the
   scalar's bits.  The scalar accepts only t_s - dt_s > tmin and t_s < tmax,
   where |t_s - t_exact| <= dt_s; these t_v, dt_v bound t_exact the same
   way whichever products gcc fuses into FMAs, in either code.  So a lane
   with t_v + dt_v <= tmin is surely rejected, under any contraction:
   t_exact <= tmin < t_s - dt_s is impossible.  NaN keeps a lane (the
   scalar decides), and so does |den_v| <= dden_v.  (Dropping lanes beyond
   tmax as well needs a bound on dt_s, and cost more than it saved.)
   What this saves: a diffuse or shadow ray's origin lies just off the
   triangle it leaves, whose 2D test passes at t < tmin; the scalar test
   went as far as t to reject it (docs/bvh.md).  This is the double BVH's
   form; the float BVH decides the same in its filter, on the filter's
   registers (rtri__bvh_leaf_filter_k). */
#define RTRI__BVH_PLOAD(p) _mm256_loadu_pd(p)
RTRI__KERNEL unsigned RTRI__FN(rtri__bvh_leaf_plane)(const RTRI__TYPE(rtri__bvh_leaf) *leaf,
                                                 const RTRI__TYPE(rtri__wtray) *r,
                                                 const RTRI__TYPE(rtri__bvh_ray) *br, int kx,
                                                 int ky, int kz)
{
    const __m256d absmask = _mm256_set1_pd(-0.0);
    const __m256d ox = _mm256_set1_pd(RTRI__TO_DOUBLE(r->ox));
    const __m256d oy = _mm256_set1_pd(RTRI__TO_DOUBLE(r->oy));
    const __m256d oz = _mm256_set1_pd(RTRI__TO_DOUBLE(r->oz));
    const __m256d dx = _mm256_set1_pd(r->dk[0]);
    const __m256d dy = _mm256_set1_pd(r->dk[1]);
    const __m256d dz = _mm256_set1_pd(r->dk[2]);
    __m256d p0x = RTRI__BVH_PLOAD(leaf->v[kx]), p0y = RTRI__BVH_PLOAD(leaf->v[ky]);
    __m256d p0z = RTRI__BVH_PLOAD(leaf->v[kz]);
    __m256d f1x = _mm256_sub_pd(RTRI__BVH_PLOAD(leaf->v[3 + kx]), p0x);
    __m256d f1y = _mm256_sub_pd(RTRI__BVH_PLOAD(leaf->v[3 + ky]), p0y);
    __m256d f1z = _mm256_sub_pd(RTRI__BVH_PLOAD(leaf->v[3 + kz]), p0z);
    __m256d f2x = _mm256_sub_pd(RTRI__BVH_PLOAD(leaf->v[6 + kx]), p0x);
    __m256d f2y = _mm256_sub_pd(RTRI__BVH_PLOAD(leaf->v[6 + ky]), p0y);
    __m256d f2z = _mm256_sub_pd(RTRI__BVH_PLOAD(leaf->v[6 + kz]), p0z);
    __m256d qx = _mm256_sub_pd(p0x, ox), qy = _mm256_sub_pd(p0y, oy), qz = _mm256_sub_pd(p0z, oz);
    /* rtri__plane_t, line by line */
    __m256d yz = _mm256_mul_pd(f1y, f2z), zy = _mm256_mul_pd(f1z, f2y);
    __m256d zx = _mm256_mul_pd(f1z, f2x), xz = _mm256_mul_pd(f1x, f2z);
    __m256d xy = _mm256_mul_pd(f1x, f2y), yx = _mm256_mul_pd(f1y, f2x);
    __m256d nx = _mm256_sub_pd(yz, zy), ny = _mm256_sub_pd(zx, xz), nz = _mm256_sub_pd(xy, yx);
    __m256d bx = _mm256_add_pd(_mm256_add_pd(_mm256_andnot_pd(absmask, yz), _mm256_andnot_pd(absmask, zy)),
                               _mm256_andnot_pd(absmask, nx));
    __m256d by = _mm256_add_pd(_mm256_add_pd(_mm256_andnot_pd(absmask, zx), _mm256_andnot_pd(absmask, xz)),
                               _mm256_andnot_pd(absmask, ny));
    __m256d bz = _mm256_add_pd(_mm256_add_pd(_mm256_andnot_pd(absmask, xy), _mm256_andnot_pd(absmask, yx)),
                               _mm256_andnot_pd(absmask, nz));
    __m256d num = _mm256_add_pd(_mm256_add_pd(_mm256_mul_pd(nx, qx), _mm256_mul_pd(ny, qy)), _mm256_mul_pd(nz, qz));
    __m256d den = _mm256_add_pd(_mm256_add_pd(_mm256_mul_pd(nx, dx), _mm256_mul_pd(ny, dy)), _mm256_mul_pd(nz, dz));
    __m256d dnum = _mm256_mul_pd(
        _mm256_set1_pd(RTRI__GAMMA(9)),
        _mm256_add_pd(_mm256_add_pd(_mm256_mul_pd(bx, _mm256_andnot_pd(absmask, qx)),
                                    _mm256_mul_pd(by, _mm256_andnot_pd(absmask, qy))),
                      _mm256_mul_pd(bz, _mm256_andnot_pd(absmask, qz))));
    __m256d dden = _mm256_mul_pd(
        _mm256_set1_pd(RTRI__GAMMA(8)),
        _mm256_add_pd(_mm256_add_pd(_mm256_mul_pd(bx, _mm256_andnot_pd(absmask, dx)),
                                    _mm256_mul_pd(by, _mm256_andnot_pd(absmask, dy))),
                      _mm256_mul_pd(bz, _mm256_andnot_pd(absmask, dz))));
    __m256d aden = _mm256_andnot_pd(absmask, den);
    __m256d t = _mm256_div_pd(num, den), at = _mm256_andnot_pd(absmask, t);
    __m256d dt = _mm256_add_pd(
        _mm256_mul_pd(_mm256_div_pd(_mm256_add_pd(dnum, _mm256_mul_pd(at, dden)), _mm256_sub_pd(aden, dden)),
                      _mm256_set1_pd(1.0 + RTRI__GAMMA(2))),
        _mm256_mul_pd(_mm256_set1_pd(RTRI__UNIT_ROUNDOFF_D), at));
    __m256d before = _mm256_cmp_pd(_mm256_add_pd(t, dt), _mm256_set1_pd(RTRI__TO_DOUBLE(br->tmin)), _CMP_LE_OQ);
    __m256d drop = _mm256_and_pd(_mm256_cmp_pd(aden, dden, _CMP_GT_OQ), before);
    unsigned mask = ~RTRI__CAST(unsigned, _mm256_movemask_pd(drop)) & 15u;
    {
        /* the scalar test's scale rescue (rtri__wt_wide) reruns a lane on the
           scene scaled by a power of two when the largest |coordinate| of
           its vertices and org has a binary exponent beyond
           +-RTRI__SCALE_EXP: such a lane is the scalar's to decide */
        __m256d m = _mm256_max_pd(_mm256_max_pd(_mm256_andnot_pd(absmask, ox), _mm256_andnot_pd(absmask, oy)),
                                  _mm256_andnot_pd(absmask, oz));
        int i;
        for (i = 0; i < 9; i++) m = _mm256_max_pd(m, _mm256_andnot_pd(absmask, _mm256_loadu_pd(leaf->v[i])));
        mask |= RTRI__CAST(unsigned, _mm256_movemask_pd(_mm256_or_pd(
            _mm256_cmp_pd(m, _mm256_set1_pd(ldexp(1.0, -RTRI__SCALE_EXP - 1)), _CMP_LT_OQ),
            _mm256_cmp_pd(m, _mm256_set1_pd(ldexp(1.0, RTRI__SCALE_EXP)), _CMP_GE_OQ))));
    }
    return mask;
}
#undef RTRI__BVH_PLOAD
#endif

/* The lanes of a leaf's first count that the filters keep, for the
   watertight frame's axes (kx, ky, kz); one specialization per dominant
   axis (the same for every leaf a ray meets), so the rows are constant
   offsets. */
RTRI__KERNEL unsigned RTRI__FN(rtri__bvh_lanes_k)(const RTRI__TYPE(rtri__bvh_leaf) *leaf,
                                              const RTRI__TYPE(rtri__wtray) *wt,
                                              const RTRI__TYPE(rtri__bvh_ray) *br, unsigned count,
                                              int plane, int kx, int ky, int kz)
{
#if defined(RTRI__BVH_SIMD) && !RTRI__DOUBLE
    /* float: the plane test inside the filter, on its registers */
    return RTRI__FN(rtri__bvh_leaf_filter_k)(leaf, wt, br, plane, kx, ky, kz) & ((1u << count) - 1u);
#else
    unsigned mask = RTRI__FN(rtri__bvh_leaf_filter_k)(leaf, wt, br, 0, kx, ky, kz) & ((1u << count) - 1u);
#if defined(RTRI__BVH_SIMD)
    if (mask && plane) mask &= RTRI__FN(rtri__bvh_leaf_plane)(leaf, wt, br, kx, ky, kz);
#else
    (void)br;
    (void)plane;
#endif
    return mask;
#endif
}

/* the filter alone (the mesh queries'), on the frame's axes */
RTRI__API unsigned RTRI__FN(rtri__bvh_leaf_filter)(const RTRI__TYPE(rtri__bvh_leaf) *leaf,
                                               const RTRI__TYPE(rtri__wtray) *r)
{
    return RTRI__FN(rtri__bvh_leaf_filter_k)(leaf, r, NULL, 0, r->kx, r->ky, r->kz);
}

RTRI__API unsigned RTRI__FN(rtri__bvh_lanes)(const RTRI__TYPE(rtri__bvh_leaf) *leaf,
                                         const RTRI__TYPE(rtri__wtray) *wt,
                                         const RTRI__TYPE(rtri__bvh_ray) *br, unsigned count,
                                         int plane)
{
    switch (wt->kz) {
    case 0: return RTRI__FN(rtri__bvh_lanes_k)(leaf, wt, br, count, plane, 1, 2, 0);
    case 1: return RTRI__FN(rtri__bvh_lanes_k)(leaf, wt, br, count, plane, 2, 0, 1);
    default: return RTRI__FN(rtri__bvh_lanes_k)(leaf, wt, br, count, plane, 0, 1, 2);
    }
}

/* one comparator of a sorting network on slots a < b: the nearer entry
   distance first, by selects (no swap on equal distances) */
RTRI__KERNEL void RTRI__FN(rtri__bvh_order2)(RTRI__REAL *t, int *slot, int a, int b)
{
    int swap = t[a] > t[b];
    RTRI__REAL ta = t[a], tb = t[b];
    int sa = slot[a], sb = slot[b];
    t[a] = swap ? tb : ta;
    t[b] = swap ? ta : tb;
    slot[a] = swap ? sb : sa;
    slot[b] = swap ? sa : sb;
}

/* The scalar watertight test on the lanes of mask; the closest hit, ties at
   equal t to the lowest input index (the brute-force loop's answer).
   Returns 1 when an any-hit query is done. */
RTRI__BVH_OUTLINE int RTRI__FN(rtri__bvh_confirm)(const RTRI__TYPE(rtri__bvh_leaf) *leaf,
                                              const uint32_t *index, unsigned mask,
                                              const RTRI__TYPE(rtri__wtray) *wt,
                                              RTRI__TYPE(rtri_ray) *test, unsigned flags,
                                              RTRI__TYPE(rtri_hit) *best, size_t *besti, int *found)
{
    while (mask) {
        /* lane by lane, lowest first: a test of each bit mispredicted on
           the filter's random masks */
        int k = rtri__lowest_bit(mask);
        RTRI__TYPE(rtri_hit) h;
        RTRI__TYPE(rtri_vec3) a, b, c;
        mask &= mask - 1;
        a.x = leaf->v[0][k]; a.y = leaf->v[1][k]; a.z = leaf->v[2][k];
        b.x = leaf->v[3][k]; b.y = leaf->v[4][k]; b.z = leaf->v[5][k];
        c.x = leaf->v[6][k]; c.y = leaf->v[7][k]; c.z = leaf->v[8][k];
        if (!RTRI__FN(rtri__wt_test)(wt, test, a, b, c, flags, &h)) continue;
        if (*found && !(h.t < best->t || index[k] < *besti)) continue;
        *best = h;
        *besti = index[k];
        *found = 1;
        if (flags & RTRI_ANY_HIT) return 1;
        /* the next test admits t equal to the best (for the index tie rule),
           nothing beyond it */
        test->tmax = RTRI__FN(rtri__bvh_next_up)(h.t);
    }
    return 0;
}

/* The leaf: the lanes the filters keep go to the scalar test.  Returns 1
   when an any-hit query is done. */
RTRI__KERNEL int RTRI__FN(rtri__bvh_leaf)(const RTRI__TYPE(rtri_bvh) *bvh, uint32_t ref,
                                      RTRI__REAL tn, const RTRI__TYPE(rtri__wtray) *wt,
                                      const RTRI__TYPE(rtri__bvh_ray) *br,
                                      RTRI__TYPE(rtri_ray) *test, unsigned flags,
                                      RTRI__TYPE(rtri_hit) *best, size_t *besti, int *found)
{
    size_t block = (ref & ~RTRI__BVH_LEAF) >> 3;
    const RTRI__TYPE(rtri__bvh_leaf) *leaf = bvh->leaves + block;
    /* The plane test only where the box was entered at tmin, so holds the
       origin's end of the ray (a bounce ray's leaving triangle); elsewhere
       the filter's lanes are nearly all hits, which it cannot drop.
       Skipping it never changes an answer: the scalar test decides. */
    unsigned mask = RTRI__FN(rtri__bvh_lanes)(leaf, wt, br, (ref & 7u) + 1, !(tn > br->tmin));
    if (!mask) return 0;
    return RTRI__FN(rtri__bvh_confirm)(leaf, bvh->index + block * RTRI__BVH_LANES, mask, wt, test,
                                       flags, best, besti, found);
}

/* the box tests' view of one axis of the ray direction d; delta: the
   ray's part of the widening.  Selects, no branches: a diffuse ray's signs
   are random. */
RTRI__API void RTRI__FN(rtri__bvh_axis)(RTRI__TYPE(rtri__bvh_ray) *br, int axis, RTRI__REAL d,
                                     RTRI__REAL delta)
{
    /* by the sign bit: -0 enters at the high end */
    size_t neg = RTRI__CAST(size_t, RTRI__MATH(copysign)(1, d) < 0);
    RTRI__REAL inv = 1 / d, lo = br->org[axis] - delta, hi = br->org[axis] + delta;
    /* 1/d overflowed for a nonzero d: NaN skips this slab (never, for
       |d| >= 1/RTRI__REAL_MAX) */
    if (!(RTRI__FN(rtri__bvh_abs)(inv) <= RTRI__REAL_MAX) && d != 0) inv = RTRI__MATH(nan)("");
    br->inv[axis] = inv;
    br->ifar[axis] = inv;
    br->onear[axis] = neg ? lo : hi;
    br->ofar[axis] = neg ? hi : lo;
    br->near_row[axis] = RTRI__CAST(size_t, 2 * axis) + neg;
    br->far_row[axis] = RTRI__CAST(size_t, 2 * axis + 1) - neg;
}

/* The watertight test's frame (rtri__wt_setup's bits) and dk, for a ray
   whose setup (rtri__bvh_ray_setup) accepted its direction.  Set up at the
   ray's first leaf, not with the box tests' ray: most primary rays of a
   camera framing a mesh, and bounce rays leaving a convex part, reach no
   leaf (primary rays 1.02-1.05x as fast, fandisk's bounce rays 1.15-1.22x,
   other bounce rays 0.98-1.02x; docs/bvh.md). */
RTRI__KERNEL void RTRI__FN(rtri__bvh_frame)(RTRI__TYPE(rtri__wtray) *wt, const RTRI__TYPE(rtri_ray) *ray,
                                            const RTRI__TYPE(rtri__bvh_ray) *br)
{
#if defined(RTRI__BVH_SIMD)
    const RTRI__BVH_R d = RTRI__BVH_RSETR(ray->dir.x, ray->dir.y, ray->dir.z, 1);
    const RTRI__BVH_R o = RTRI__BVH_RSETR(ray->org.x, ray->org.y, ray->org.z, 0);
    const RTRI__BVH_R q = RTRI__BVH_RLOAD(br->rcp);
    /* The watertight frame from these registers, without a branch on
       the direction: a bounce ray's dominant axis is random, and
       rtri__wt_setup's two branches on it mispredicted on most such
       rays (fandisk's bounce rays, most of which leave at the root
       box: 33 ns a ray, 19 ns with the rays sorted by dominant axis;
       docs/bvh.md).  kz for (x > y) + 2 (x > z) + 4 (y > z) of the
       magnitudes, as rtri__wt_setup picks it: x when it beats both, else
       y when it beats z, else z; the lanes permuted to (kx, ky, kz);
       1/dz is q's lane, the setup's division. */
    static const unsigned char kz_of[8] = {2, 2, 2, 0, 1, 1, 1, 0};
#if RTRI__DOUBLE
    static const int32_t order[3][8] = {{2, 3, 4, 5, 0, 1, 6, 7}, {4, 5, 0, 1, 2, 3, 6, 7},
                                        {0, 1, 2, 3, 4, 5, 6, 7}};
#else
    static const int32_t order[3][4] = {{1, 2, 0, 3}, {2, 0, 1, 3}, {0, 1, 2, 3}};
#endif
    const RTRI__BVH_R ad = RTRI__BVH_RABS(d);
    /* lanes x, y, z against y, z, x and against z, x, y */
    const unsigned beats_next = RTRI__CAST(unsigned, RTRI__BVH_RSIGNS(RTRI__BVH_RGT(ad, RTRI__BVH_RSHUF(ad, 0xC9))));
    const unsigned beats_prev = RTRI__CAST(unsigned, RTRI__BVH_RSIGNS(RTRI__BVH_RGT(ad, RTRI__BVH_RSHUF(ad, 0xD2))));
    const unsigned kz = kz_of[(beats_next & 1u) | (beats_prev & 1u) << 1 | (beats_next & 2u) << 1];
    RTRI__BVH_RCTL ctl;
    RTRI__BVH_R dirk;
    RTRI__REAL dk[4], orgk[4], shear[4];
    memcpy(&ctl, order[kz], sizeof ctl); /* one vector load */
    dirk = RTRI__BVH_RPERMV(d, ctl);     /* dir's (kx, ky, kz, 1) */
    RTRI__BVH_RSTORE(dk, dirk);
    RTRI__BVH_RSTORE(orgk, RTRI__BVH_RPERMV(o, ctl));
    /* (dx, dy) * (1 / dz) */
    RTRI__BVH_RSTORE(shear, RTRI__BVH_RMUL(dirk, RTRI__BVH_RSHUF(RTRI__BVH_RPERMV(q, ctl), 0xAA)));
    wt->kz = RTRI__CAST(int, kz);
    /* kx, ky for kz = 0, 1, 2: (1, 2), (2, 0), (0, 1), from 2-bit
       fields (a select compiled to a branch) */
    wt->kx = RTRI__CAST(int, (0x09u >> (2 * kz)) & 3u);
    wt->ky = RTRI__CAST(int, (0x12u >> (2 * kz)) & 3u);
    wt->flip = dk[2] < 0;
    wt->sx = shear[0];
    wt->sy = shear[1];
    wt->ox = orgk[0];
    wt->oy = orgk[1];
    wt->oz = orgk[2];
    wt->dk[0] = RTRI__TO_DOUBLE(dk[0]);
    wt->dk[1] = RTRI__TO_DOUBLE(dk[1]);
    wt->dk[2] = RTRI__TO_DOUBLE(dk[2]);
#else
    (void)br;
    (void)RTRI__FN(rtri__wt_setup)(wt, ray); /* 1: the direction was checked */
#endif
}

/* The box tests' ray.  Returns 0 for a NaN or infinite origin and, with
   check_dir, for a direction with a NaN or infinite component or none
   nonzero (a miss; without check_dir the caller has refused those; the
   watertight test refuses a zero, NaN or infinite dominant component, a
   NaN beside a finite one misses there) */
RTRI__API int RTRI__FN(rtri__bvh_ray_setup)(RTRI__TYPE(rtri__bvh_ray) *br, int check_dir,
                                         const RTRI__TYPE(rtri_ray) *ray)
{
#if defined(RTRI__BVH_SIMD)
    /* rtri__bvh_axis for the three axes in one register (a fourth, unused
       lane divides 1 by 1), and the origin's check and reach there too:
       the same operations on each lane, so the same bits, but for the sign
       of a zero reach (a zero delta: the same boxes) */
    const RTRI__REAL not_a_number = RTRI__MATH(nan)("");
    const RTRI__BVH_R d = RTRI__BVH_RSETR(ray->dir.x, ray->dir.y, ray->dir.z, 1);
    const RTRI__BVH_R o = RTRI__BVH_RSETR(ray->org.x, ray->org.y, ray->org.z, 0);
    const RTRI__BVH_R ao = RTRI__BVH_RABS(o);
    RTRI__BVH_R m = RTRI__BVH_RMAX(ao, RTRI__BVH_RSWAP2(ao)), w, q, jq, on, of, ok;
    unsigned neg;
    int a;
    /* o - o is 0 exactly when o is finite */
    if (RTRI__BVH_RSIGNS(RTRI__BVH_RNE(RTRI__BVH_RSUB(o, o), RTRI__BVH_RZERO()))) return 0;
    m = RTRI__BVH_RMAX(m, RTRI__BVH_RSWAP1(m));
    w = RTRI__BVH_RMUL(m, RTRI__BVH_RSET(RTRI__FN(rtri__bvh_widen)()));
    q = RTRI__BVH_RDIV(RTRI__BVH_RSET(1), d);
    RTRI__BVH_RSTORE(br->rcp, q);
    /* d - d is 0 in every lane when d is finite; some |d| > 0 in x, y, z
       (the spare lane holds 1) */
    if (check_dir && (RTRI__BVH_RSIGNS(RTRI__BVH_RNE(RTRI__BVH_RSUB(d, d), RTRI__BVH_RZERO())) ||
                      !(RTRI__CAST(unsigned, RTRI__BVH_RSIGNS(RTRI__BVH_RGT(RTRI__BVH_RABS(d), RTRI__BVH_RZERO()))) & 7u)))
        return 0;
    ok = RTRI__BVH_ROR(RTRI__BVH_RLE(RTRI__BVH_RABS(q), RTRI__BVH_RSET(RTRI__REAL_MAX)),
                       RTRI__BVH_REQ(d, RTRI__BVH_RZERO()));
    q = RTRI__BVH_RBLEND(RTRI__BVH_RSET(not_a_number), q, ok);
    /* blend selects by the sign bit of dir, as copysign does (-0 too) */
    on = RTRI__BVH_RBLEND(RTRI__BVH_RADD(o, w), RTRI__BVH_RSUB(o, w), d);
    of = RTRI__BVH_RBLEND(RTRI__BVH_RSUB(o, w), RTRI__BVH_RADD(o, w), d);
    neg = RTRI__CAST(unsigned, RTRI__BVH_RSIGNS(d));
    br->form = RTRI__BVH_RAISED;
    jq = q;
    if (ray->tmin >= 0) {
        /* the scaled forms (rtri__bvh_boxes); 1 -+ 16u are exact */
        const RTRI__REAL s = RTRI__TO_REAL(16.0 * RTRI__UNIT_ROUNDOFF);
        q = RTRI__BVH_RMUL(q, RTRI__BVH_RSET(1 - s));
        jq = RTRI__BVH_RMUL(jq, RTRI__BVH_RSET(1 + s));
        br->form = RTRI__BVH_SCALED;
#if defined(RTRI__BVH_VFMSUB)
        {
            /* FUSED where the products are finite: not for a zero
               component (inf * org') or one whose 1/dir is NaN */
            RTRI__BVH_R pn = RTRI__BVH_RMUL(on, q), pf = RTRI__BVH_RMUL(of, jq);
            RTRI__BVH_R z = RTRI__BVH_RADD(RTRI__BVH_RSUB(pn, pn), RTRI__BVH_RSUB(pf, pf));
            if (!RTRI__BVH_RSIGNS(RTRI__BVH_RNE(z, RTRI__BVH_RZERO()))) {
                on = pn;
                of = pf;
                br->form = RTRI__BVH_FUSED;
            }
        }
#endif
    }
    RTRI__BVH_RSTORE(br->inv, q);
    RTRI__BVH_RSTORE(br->ifar, jq);
    RTRI__BVH_RSTORE(br->onear, on);
    RTRI__BVH_RSTORE(br->ofar, of);
    for (a = 0; a < 3; a++) {
        size_t bit = (neg >> a) & 1u;
        br->near_row[a] = RTRI__CAST(size_t, 2 * a) + bit;
        br->far_row[a] = RTRI__CAST(size_t, 2 * a + 1) - bit;
    }
#else
    RTRI__REAL delta;
    if (check_dir) {
        const RTRI__REAL dx = ray->dir.x, dy = ray->dir.y, dz = ray->dir.z;
        if (!((dx - dx) + (dy - dy) + (dz - dz) == 0) || (dx == 0 && dy == 0 && dz == 0)) return 0;
    }
    br->org[0] = ray->org.x;
    br->org[1] = ray->org.y;
    br->org[2] = ray->org.z;
    if (!((br->org[0] - br->org[0]) + (br->org[1] - br->org[1]) + (br->org[2] - br->org[2]) == 0))
        return 0;
    br->org_reach = RTRI__FN(rtri__bvh_max)(
        RTRI__FN(rtri__bvh_max)(RTRI__FN(rtri__bvh_abs)(br->org[0]), RTRI__FN(rtri__bvh_abs)(br->org[1])),
        RTRI__FN(rtri__bvh_abs)(br->org[2]));
    delta = br->org_reach * RTRI__FN(rtri__bvh_widen)();
    RTRI__FN(rtri__bvh_axis)(br, 0, ray->dir.x, delta);
    RTRI__FN(rtri__bvh_axis)(br, 1, ray->dir.y, delta);
    RTRI__FN(rtri__bvh_axis)(br, 2, ray->dir.z, delta);
    br->form = RTRI__BVH_RAISED;
#endif
    br->tmin = ray->tmin;
    return 1;
}

RTRI__API int RTRI__FN(rtri_bvh_intersect)(const RTRI__TYPE(rtri_bvh) *bvh,
                                        const RTRI__TYPE(rtri_ray) *ray, unsigned flags,
                                        RTRI__TYPE(rtri_hit) *hit, size_t *index)
{
    RTRI__TYPE(rtri__wtray) wt;
    RTRI__TYPE(rtri__bvh_ray) br;
    RTRI__TYPE(rtri_ray) test;
    RTRI__TYPE(rtri_hit) best;
    uint32_t stack_ref[RTRI__BVH_STACK];
    RTRI__REAL stack_t[RTRI__BVH_STACK];
    size_t sp = 0, besti = 0;
    RTRI__REAL cull = ray->tmax; /* boxes entered beyond this are skipped */
    int found = 0, framed = 0;
    if (!bvh || !ray || !hit || !bvh->nodes) return 0;
    if (!(ray->tmin <= ray->tmax)) return 0; /* also NaN */
    /* NaN or infinite origin, zero, NaN or infinite direction: a miss */
    if (!RTRI__FN(rtri__bvh_ray_setup)(&br, 1, ray)) return 0;
    test = *ray;
    best.t = best.u = best.v = 0;
    best.front = 0;
    stack_ref[sp] = 0;
    stack_t[sp] = ray->tmin;
    sp++;
    while (sp) {
        uint32_t ref;
        RTRI__REAL tn;
        sp--;
        ref = stack_ref[sp];
        tn = stack_t[sp];
        /* the box was entered before a closer hit was found */
        if (found && !(tn <= cull)) continue;
        for (;;) {
            RTRI__REAL tnear[RTRI__BVH_WIDTH];
            unsigned mask;
            int k, nhit = 0, order[RTRI__BVH_WIDTH];
            const RTRI__TYPE(rtri__bvh_node) *node;
            if (ref & RTRI__BVH_LEAF) {
                if (!framed) { /* the watertight frame, at the first leaf */
                    RTRI__FN(rtri__bvh_frame)(&wt, ray, &br);
                    framed = 1;
                }
                if (RTRI__FN(rtri__bvh_leaf)(bvh, ref, tn, &wt, &br, &test, flags, &best,
                                             &besti, &found))
                    goto done;
                if (found) cull = RTRI__FN(rtri__bvh_cull_beyond)(best.t);
                break;
            }
            node = bvh->nodes + ref;
            /* cull is tmax until a hit is found */
            mask = RTRI__FN(rtri__bvh_boxes)(node, &br, cull, tnear);
            if (!mask) break;
            /* one child entered (the usual case): descend */
            k = rtri__lowest_bit(mask);
            mask &= mask - 1;
            if (!mask) {
                ref = node->child[k];
                tn = tnear[k];
                continue;
            }
            if (flags & RTRI_ANY_HIT) {
                /* An occlusion ray ends at its first hit, so the order of
                   the children does not matter: all but the last entered
                   onto the stack, descend into the last.  Sorting them as
                   below took 1.10-1.16x as long on the bench's shadow rays
                   (docs/bvh.md). */
                stack_ref[sp] = node->child[k];
                stack_t[sp] = tnear[k];
                sp++;
                for (;;) {
                    int j = rtri__lowest_bit(mask);
                    mask &= mask - 1;
                    if (!mask) {
                        ref = node->child[j];
                        tn = tnear[j];
                        break;
                    }
                    stack_ref[sp] = node->child[j];
                    stack_t[sp] = tnear[j];
                    sp++;
                }
                continue;
            }
            /* two: the farther onto the stack, descend into the nearer */
            {
                int j = rtri__lowest_bit(mask);
                mask &= mask - 1;
                if (!mask) {
                    /* by arithmetic: which is nearer depends on the ray's
                       direction, and a branch on it mispredicted on half
                       the bounce rays */
                    int j_nearer = tnear[j] < tnear[k];
                    int nearer = k ^ ((j ^ k) & -j_nearer), farther = j ^ k ^ nearer;
                    stack_ref[sp] = node->child[farther];
                    stack_t[sp] = tnear[farther];
                    sp++;
                    ref = node->child[nearer];
                    tn = tnear[nearer];
                    continue;
                }
                order[0] = k;
                order[1] = j;
                nhit = 2;
            }
            /* more: all onto the stack ordered by entry distance, nearest on
               top */
            while (mask) {
                order[nhit++] = rtri__lowest_bit(mask);
                mask &= mask - 1;
            }
            if (nhit <= 4) {
                /* three or four (most of the rest): a sorting network of
                   five comparators, selects, no branch on the distances;
                   three get a fourth slot at +inf, which no comparator
                   moves (entry distances are not NaN) */
                RTRI__REAL t4[4];
                if (nhit == 3) order[3] = order[2];
                t4[0] = tnear[order[0]];
                t4[1] = tnear[order[1]];
                t4[2] = tnear[order[2]];
                t4[3] = nhit == 4 ? tnear[order[3]] : RTRI__REAL_INF;
                RTRI__FN(rtri__bvh_order2)(t4, order, 0, 1);
                RTRI__FN(rtri__bvh_order2)(t4, order, 2, 3);
                RTRI__FN(rtri__bvh_order2)(t4, order, 0, 2);
                RTRI__FN(rtri__bvh_order2)(t4, order, 1, 3);
                RTRI__FN(rtri__bvh_order2)(t4, order, 1, 2);
            } else {
                /* insertion sort */
                for (k = 1; k < nhit; k++) {
                    int j = k;
                    while (j > 0 && tnear[order[j - 1]] > tnear[order[j]]) {
                        int t = order[j];
                        order[j] = order[j - 1];
                        order[j - 1] = t;
                        j--;
                    }
                }
            }
            for (k = nhit - 1; k > 0; k--) {
                stack_ref[sp] = node->child[order[k]];
                stack_t[sp] = tnear[order[k]];
                sp++;
            }
            ref = node->child[order[0]];
            tn = tnear[order[0]];
        }
    }
done:
    if (!found) return 0;
    if (flags & RTRI_NO_UV) {
        hit->t = best.t;
        hit->front = best.front;
    } else {
        *hit = best;
    }
    if (index) *index = besti;
    return 1;
}

/* ---- mesh queries on the BVH (issue 11) ---- */

/* Every surface crossing of the ray in (tmin, tmax), exactly
   (rtri__cross_ray_d: exact edge signs with the symbolic perturbation,
   float coordinates converted to double exactly) on every triangle of
   every leaf the boxes let through, no pruning by t.  The boxes are the
   watertight traversal's (rtri__bvh_boxes): widened for its rounding, and
   with the exit parameter raised by its own error bound, so they let
   through every triangle the exact ray meets in [tmin, tmax]; the leaf
   filter (rtri__bvh_leaf_filter) is not used: its bound is relative to
   the watertight test's rounded shear, not to the exact ray.  Triangles
   the build leaves out have exactly zero area (rtri__bvh_keep), which the
   perturbed ray never crosses.  Returns the count (winding: back-facing
   minus front-facing), or RTRI_BVH_EARG for a NULL bvh or ray, a zero, NaN
   or infinite direction, a non-finite origin or tmin > tmax (NaN too). */
RTRI__API int RTRI__FN(rtri_bvh_crossings)(const RTRI__TYPE(rtri_bvh) *bvh,
                                           const RTRI__TYPE(rtri_ray) *ray, int *winding)
{
    RTRI__TYPE(rtri__bvh_ray) br;
    rtri__xray xr;
    double o[3], d[3];
    uint32_t stack[RTRI__BVH_STACK];
    size_t sp = 0;
    int count = 0, w = 0;
    if (winding) *winding = 0;
    if (!bvh || !ray) return RTRI_BVH_EARG;
    o[0] = RTRI__TO_DOUBLE(ray->org.x); o[1] = RTRI__TO_DOUBLE(ray->org.y); o[2] = RTRI__TO_DOUBLE(ray->org.z);
    d[0] = RTRI__TO_DOUBLE(ray->dir.x); d[1] = RTRI__TO_DOUBLE(ray->dir.y); d[2] = RTRI__TO_DOUBLE(ray->dir.z);
    if (!rtri__xray_setup(&xr, o, d, RTRI__TO_DOUBLE(ray->tmin), RTRI__TO_DOUBLE(ray->tmax)))
        return RTRI_BVH_EARG;
    if (!(ray->tmin <= ray->tmax)) return RTRI_BVH_EARG;
    if (!bvh->nodes) return 0;
    if (!RTRI__FN(rtri__bvh_ray_setup)(&br, 0, ray)) return RTRI_BVH_EARG; /* (checked above) */
    stack[sp++] = 0;
    while (sp) {
        uint32_t ref = stack[--sp];
        for (;;) {
            RTRI__REAL tnear[RTRI__BVH_WIDTH];
            unsigned mask;
            int k;
            if (ref & RTRI__BVH_LEAF) {
                size_t block = (ref & ~RTRI__BVH_LEAF) >> 3, count1 = (ref & 7u) + 1, j;
                const RTRI__TYPE(rtri__bvh_leaf) *leaf = bvh->leaves + block;
                for (j = 0; j < count1; j++) {
                    double a[3], b[3], c[3];
                    int s, q;
                    for (q = 0; q < 3; q++) {
                        a[q] = RTRI__TO_DOUBLE(leaf->v[q][j]);
                        b[q] = RTRI__TO_DOUBLE(leaf->v[3 + q][j]);
                        c[q] = RTRI__TO_DOUBLE(leaf->v[6 + q][j]);
                    }
                    s = rtri__cross_ray_d(&xr, a, b, c);
                    if (!s) continue;
                    count++;
                    w += s;
                }
                break;
            }
            mask = RTRI__FN(rtri__bvh_boxes)(bvh->nodes + ref, &br, ray->tmax, tnear);
            if (!mask) break;
            k = rtri__lowest_bit(mask);
            mask &= mask - 1;
            while (mask) {
                int j = rtri__lowest_bit(mask);
                mask &= mask - 1;
                stack[sp++] = bvh->nodes[ref].child[j];
            }
            ref = bvh->nodes[ref].child[k];
        }
    }
    if (winding) *winding = w;
    return count;
}

/* The inside queries' box filters, four floats or two doubles a step:
   comparisons only, exact in any precision */
#if defined(RTRI__SSE2) && RTRI__DOUBLE
#define RTRI__IN_V __m128d
#define RTRI__IN_STEP 2
#define RTRI__IN_LOAD _mm_loadu_pd
#define RTRI__IN_SET _mm_set1_pd
#define RTRI__IN_LE _mm_cmple_pd
#define RTRI__IN_LT _mm_cmplt_pd
#define RTRI__IN_AND _mm_and_pd
#define RTRI__IN_XOR _mm_xor_pd
#define RTRI__IN_MIN _mm_min_pd
#define RTRI__IN_MAX _mm_max_pd
#define RTRI__IN_MASK _mm_movemask_pd
#define RTRI__IN_SUB _mm_sub_pd
#define RTRI__IN_MUL _mm_mul_pd
#define RTRI__IN_ADD _mm_add_pd
#define RTRI__IN_OR _mm_or_pd
#define RTRI__IN_ANDNOT _mm_andnot_pd
#define RTRI__IN_O2_BOUND RTRI__O2_BOUND
#define RTRI__IN_TINY RTRI__TINY
#elif defined(RTRI__SSE2)
#define RTRI__IN_V __m128
#define RTRI__IN_STEP 4
#define RTRI__IN_LOAD _mm_loadu_ps
#define RTRI__IN_SET _mm_set1_ps
#define RTRI__IN_LE _mm_cmple_ps
#define RTRI__IN_LT _mm_cmplt_ps
#define RTRI__IN_AND _mm_and_ps
#define RTRI__IN_XOR _mm_xor_ps
#define RTRI__IN_MIN _mm_min_ps
#define RTRI__IN_MAX _mm_max_ps
#define RTRI__IN_MASK _mm_movemask_ps
#define RTRI__IN_SUB _mm_sub_ps
#define RTRI__IN_MUL _mm_mul_ps
#define RTRI__IN_ADD _mm_add_ps
#define RTRI__IN_OR _mm_or_ps
#define RTRI__IN_ANDNOT _mm_andnot_ps
/* rtri__orient2d's fast-path bound (4 + 64u)u with float's u = 2^-24
   (its derivation holds for any precision; exact in float: 2^-22 + 2^-42),
   and the underflow term: a product of floats below FLT_MIN errs by at
   most 2^-150, differences and sums of subnormals are exact */
#define RTRI__IN_O2_BOUND ((4.0f + 64.0f * (FLT_EPSILON * 0.5f)) * (FLT_EPSILON * 0.5f))
#define RTRI__IN_TINY FLT_MIN
#endif

/* The ray from p along axis (0..5, as rtri__cross_bbox_d's), set up once
   per query: k its axis, i and j the other two, far the row of a node's
   bounds that holds the boxes' far ends (the high one along +e_k, the low
   one along -e_k) */
typedef struct RTRI__TYPE(rtri__axis_ray) {
    int k, i, j, neg, far;
    RTRI__REAL pi, pj, pk;
#if defined(RTRI__IN_V)
    /* vks, sk: p[k] and the sign mask that turn the far-end comparison of
       either direction into vks <= (far ^ sk): -p <= -lo along -e_k
       (negation is exact) */
    RTRI__IN_V vi, vj, vk, vks, sk;
#endif
} RTRI__TYPE(rtri__axis_ray);

RTRI__API void RTRI__FN(rtri__axis_ray_setup)(RTRI__TYPE(rtri__axis_ray) *r, const RTRI__REAL *p,
                                              int axis)
{
#if defined(RTRI__IN_V)
    const RTRI__REAL zero = 0;
#endif
    /* k, i, j from a table: the three remainders by 3 were a tenth of a
       query's setup */
    static const unsigned char next[5] = {0, 1, 2, 0, 1};
    r->neg = axis >= 3;
    r->k = axis - 3 * r->neg;
    r->i = next[r->k + 1];
    r->j = next[r->k + 2];
    r->far = 2 * r->k + !r->neg;
    r->pi = p[r->i];
    r->pj = p[r->j];
    r->pk = p[r->k];
#if defined(RTRI__IN_V)
    r->vi = RTRI__IN_SET(r->pi);
    r->vj = RTRI__IN_SET(r->pj);
    r->vk = RTRI__IN_SET(r->pk);
    r->vks = RTRI__IN_SET(r->neg ? -r->pk : r->pk);
    r->sk = RTRI__IN_SET(r->neg ? -zero : zero);
#endif
}

#if defined(RTRI__IN_V)
/* rtri__bvh_axis_boxes' test of children n .. n + RTRI__IN_STEP - 1 */
RTRI__KERNEL unsigned RTRI__FN(rtri__bvh_axis_boxes_at)(const RTRI__TYPE(rtri__bvh_node) *node,
                                                        const RTRI__TYPE(rtri__axis_ray) *r, int n)
{
    RTRI__IN_V f = RTRI__IN_XOR(RTRI__IN_LOAD(node->bounds[r->far] + n), r->sk);
    RTRI__IN_V in = RTRI__IN_AND(RTRI__IN_AND(RTRI__IN_LE(RTRI__IN_LOAD(node->bounds[2 * r->i] + n), r->vi),
                                              RTRI__IN_LE(r->vi, RTRI__IN_LOAD(node->bounds[2 * r->i + 1] + n))),
                                 RTRI__IN_AND(RTRI__IN_LE(RTRI__IN_LOAD(node->bounds[2 * r->j] + n), r->vj),
                                              RTRI__IN_LE(r->vj, RTRI__IN_LOAD(node->bounds[2 * r->j + 1] + n))));
    in = RTRI__IN_AND(in, RTRI__IN_LE(r->vks, f));
    return RTRI__CAST(unsigned, RTRI__IN_MASK(in)) << n;
}
#endif

/* The children of a node whose stored box the ray meets: p inside the
   box's slab on the two other axes, and not beyond its far end (exact
   comparisons; the stored box holds every triangle below it, so no
   crossing is missed, and a box that holds p on its face is kept).  An
   empty slot never is (its box is empty, and node->used drops it). */
RTRI__API unsigned RTRI__FN(rtri__bvh_axis_boxes)(const RTRI__TYPE(rtri__bvh_node) *node,
                                                  const RTRI__TYPE(rtri__axis_ray) *r)
{
    unsigned mask;
#if defined(RTRI__IN_V)
    /* unrolled: the loop's own counting was a tenth of a node test */
    mask = RTRI__FN(rtri__bvh_axis_boxes_at)(node, r, 0) |
           RTRI__FN(rtri__bvh_axis_boxes_at)(node, r, RTRI__IN_STEP);
#if RTRI__IN_STEP == 2
    mask |= RTRI__FN(rtri__bvh_axis_boxes_at)(node, r, 4) | RTRI__FN(rtri__bvh_axis_boxes_at)(node, r, 6);
#endif
#else
    const RTRI__REAL *ilo = node->bounds[2 * r->i], *ihi = node->bounds[2 * r->i + 1];
    const RTRI__REAL *jlo = node->bounds[2 * r->j], *jhi = node->bounds[2 * r->j + 1];
    const RTRI__REAL *far = node->bounds[r->far];
    int in[RTRI__BVH_WIDTH], n;
    mask = 0;
    for (n = 0; n < RTRI__BVH_WIDTH; n++)
        in[n] = (ilo[n] <= r->pi) + (r->pi <= ihi[n]) + (jlo[n] <= r->pj) + (r->pj <= jhi[n]) +
                (r->neg ? far[n] <= r->pk : r->pk <= far[n]) == 5;
    for (n = 0; n < RTRI__BVH_WIDTH; n++) mask |= RTRI__CAST(unsigned, in[n]) << n;
#endif
    return mask & node->used;
}

/* A leaf block against the ray, four bit fields of its L = RTRI__BVH_LANES
   lanes: bits 0..L-1 the lanes the exact test (rtri__cross_axis_tie_d, its
   box test included) must decide, bits L..2L-1 which of them are wholly
   ahead of p; the next two fields the lanes decided here to be crossed (p strictly
   inside the triangle's projection, the triangle wholly ahead:
   rtri__cross_core_d's first case, without orient3d), with positive and
   negative edge functions.  The SIMD path decides lanes with
   rtri__edges2d's fast path in the tree's precision, four floats or two
   doubles a step: a sign it decides is exact (the bound holds in any
   precision), so every lane it leaves (a sign within rounding of zero:
   every tie; the triangle not wholly ahead: orient3d) gets the exact
   test, and the answer is the exact test's.  The scalar build decides
   none: it leaves the lanes rtri__cross_bbox_d keeps. */
RTRI__API unsigned RTRI__FN(rtri__bvh_axis_lanes)(const RTRI__TYPE(rtri__bvh_leaf) *leaf,
                                                  const RTRI__TYPE(rtri__axis_ray) *r)
{
    const int i = r->i, j = r->j, k = r->k;
    unsigned mask = 0, ahead = 0;
    int n;
#if defined(RTRI__IN_V)
    unsigned allp = 0, alln = 0, opp = 0, behind = 0, done;
    const RTRI__IN_V sign = RTRI__IN_SET(-RTRI__CAST(RTRI__REAL, 0));
    const RTRI__IN_V bound = RTRI__IN_SET(RTRI__IN_O2_BOUND), tiny = RTRI__IN_SET(RTRI__IN_TINY);
    for (n = 0; n < RTRI__BVH_LANES; n += RTRI__IN_STEP) {
        RTRI__IN_V ai, aj, bi, bj, ci, cj, l0, r0, l1, r1, l2, r2, d0, d1, d2, g0, g1, g2;
        RTRI__IN_V p0, p1, p2, n0, n1, n2;
        /* wholly ahead: along -e_k the coordinates negated (exact), so both
           directions compare alike, without a branch on the direction */
        RTRI__IN_V k0 = RTRI__IN_XOR(RTRI__IN_LOAD(leaf->v[k] + n), r->sk);
        RTRI__IN_V k1 = RTRI__IN_XOR(RTRI__IN_LOAD(leaf->v[3 + k] + n), r->sk);
        RTRI__IN_V k2 = RTRI__IN_XOR(RTRI__IN_LOAD(leaf->v[6 + k] + n), r->sk);
        ahead |= RTRI__CAST(unsigned, RTRI__IN_MASK(RTRI__IN_LT(r->vks, RTRI__IN_MIN(RTRI__IN_MIN(k0, k1), k2))))
                 << n;
        behind |= RTRI__CAST(unsigned, RTRI__IN_MASK(RTRI__IN_LT(RTRI__IN_MAX(RTRI__IN_MAX(k0, k1), k2), r->vks)))
                  << n;
        /* rtri__edges2d's operations, in its order: edges b -> c, c -> a,
           a -> b; p0: d0 > g0, n0: -d0 > g0 (negation is exact).  No box
           test: p strictly inside the projection is inside its box, and a
           lane decided outside is missed wherever its box is */
        ai = RTRI__IN_SUB(RTRI__IN_LOAD(leaf->v[i] + n), r->vi);
        aj = RTRI__IN_SUB(RTRI__IN_LOAD(leaf->v[j] + n), r->vj);
        bi = RTRI__IN_SUB(RTRI__IN_LOAD(leaf->v[3 + i] + n), r->vi);
        bj = RTRI__IN_SUB(RTRI__IN_LOAD(leaf->v[3 + j] + n), r->vj);
        ci = RTRI__IN_SUB(RTRI__IN_LOAD(leaf->v[6 + i] + n), r->vi);
        cj = RTRI__IN_SUB(RTRI__IN_LOAD(leaf->v[6 + j] + n), r->vj);
        l0 = RTRI__IN_MUL(bi, cj);
        r0 = RTRI__IN_MUL(bj, ci);
        l1 = RTRI__IN_MUL(ci, aj);
        r1 = RTRI__IN_MUL(cj, ai);
        l2 = RTRI__IN_MUL(ai, bj);
        r2 = RTRI__IN_MUL(aj, bi);
        d0 = RTRI__IN_SUB(l0, r0);
        d1 = RTRI__IN_SUB(l1, r1);
        d2 = RTRI__IN_SUB(l2, r2);
        g0 = RTRI__IN_ADD(RTRI__IN_MUL(bound, RTRI__IN_ADD(RTRI__IN_ANDNOT(sign, l0), RTRI__IN_ANDNOT(sign, r0))),
                          tiny);
        g1 = RTRI__IN_ADD(RTRI__IN_MUL(bound, RTRI__IN_ADD(RTRI__IN_ANDNOT(sign, l1), RTRI__IN_ANDNOT(sign, r1))),
                          tiny);
        g2 = RTRI__IN_ADD(RTRI__IN_MUL(bound, RTRI__IN_ADD(RTRI__IN_ANDNOT(sign, l2), RTRI__IN_ANDNOT(sign, r2))),
                          tiny);
        p0 = RTRI__IN_LT(g0, d0);
        p1 = RTRI__IN_LT(g1, d1);
        p2 = RTRI__IN_LT(g2, d2);
        n0 = RTRI__IN_LT(d0, RTRI__IN_XOR(g0, sign));
        n1 = RTRI__IN_LT(d1, RTRI__IN_XOR(g1, sign));
        n2 = RTRI__IN_LT(d2, RTRI__IN_XOR(g2, sign));
        allp |= RTRI__CAST(unsigned, RTRI__IN_MASK(RTRI__IN_AND(RTRI__IN_AND(p0, p1), p2))) << n;
        alln |= RTRI__CAST(unsigned, RTRI__IN_MASK(RTRI__IN_AND(RTRI__IN_AND(n0, n1), n2))) << n;
        opp |= RTRI__CAST(unsigned, RTRI__IN_MASK(RTRI__IN_AND(RTRI__IN_OR(RTRI__IN_OR(p0, p1), p2),
                                                              RTRI__IN_OR(RTRI__IN_OR(n0, n1), n2))))
               << n;
    }
    /* decided: missed (wholly behind p: rtri__cross_bbox_d's test; two
       signs surely opposite, whatever the third: p outside the closed
       projection, rtri__cross_core_d's second case, also for a triangle
       seen edge on, whose projection repeats a vertex) or crossed (all
       three surely alike, wholly ahead); the rest to the exact test, box
       test included */
    done = behind | opp | ((allp | alln) & ahead);
    mask = ~done & ((1u << RTRI__BVH_LANES) - 1u);
    allp &= ahead;
    alln &= ahead;
    return mask | (ahead & mask) << RTRI__BVH_LANES | allp << (2 * RTRI__BVH_LANES) |
           alln << (3 * RTRI__BVH_LANES);
#else
    const RTRI__REAL pi = r->pi, pj = r->pj, pk = r->pk;
    for (n = 0; n < RTRI__BVH_LANES; n++) {
        RTRI__REAL i0 = leaf->v[i][n], i1 = leaf->v[3 + i][n], i2 = leaf->v[6 + i][n];
        RTRI__REAL j0 = leaf->v[j][n], j1 = leaf->v[3 + j][n], j2 = leaf->v[6 + j][n];
        RTRI__REAL k0 = leaf->v[k][n], k1 = leaf->v[3 + k][n], k2 = leaf->v[6 + k][n];
        RTRI__REAL klo = k0 < k1 ? k0 : k1, khi = k0 > k1 ? k0 : k1;
        klo = k2 < klo ? k2 : klo;
        khi = k2 > khi ? k2 : khi;
        if (((i0 >= pi) | (i1 >= pi) | (i2 >= pi)) & ((i0 <= pi) | (i1 <= pi) | (i2 <= pi)) &
            ((j0 >= pj) | (j1 >= pj) | (j2 >= pj)) & ((j0 <= pj) | (j1 <= pj) | (j2 <= pj)) &
            (r->neg ? klo <= pk : pk <= khi))
            mask |= 1u << n;
        if (r->neg ? khi < pk : pk < klo) ahead |= 1u << n;
    }
    return mask | (ahead & mask) << RTRI__BVH_LANES;
#endif
}


/* The exact crossings of the ray from p along axis (0..5) through the BVH:
   rtri__cross_core_d on every triangle of every leaf the exact box tests
   let through; p finite (pd: p in double), the tree not empty and
   finite.  Returns 1/0 (parity), RTRI_ON_SURFACE, or with retry -2 at the
   first tie (the caller tries another axis). */
RTRI__API int RTRI__FN(rtri__bvh_cross_axis)(const RTRI__TYPE(rtri_bvh) *bvh,
                                             const RTRI__REAL p[3], const double pd[3], int axis,
                                             int retry, int *winding)
{
    uint32_t stack[RTRI__BVH_STACK];
    size_t sp = 0;
    RTRI__TYPE(rtri__axis_ray) ray;
    int count = 0, w = 0, tie = 0;
    RTRI__FN(rtri__axis_ray_setup)(&ray, p, axis);
    stack[sp++] = 0;
    while (sp) {
        uint32_t ref = stack[--sp];
        for (;;) {
            unsigned mask;
            int n;
            if (ref & RTRI__BVH_LEAF) {
                size_t block = (ref & ~RTRI__BVH_LEAF) >> 3, count1 = (ref & 7u) + 1, j;
                const RTRI__TYPE(rtri__bvh_leaf) *leaf = bvh->leaves + block;
                /* the lane test's four fields of RTRI__BVH_LANES bits,
                   each cut to the leaf's count */
                const unsigned used = (1u << count1) - 1u;
                unsigned got = RTRI__FN(rtri__bvh_axis_lanes)(leaf, &ray);
                unsigned lanes = got & used, ahead = (got >> RTRI__BVH_LANES) & used;
                int up = rtri__bvh_count8((got >> (2 * RTRI__BVH_LANES)) & used);
                int down = rtri__bvh_count8((got >> (3 * RTRI__BVH_LANES)) & used);
                /* the crossings decided in the lane test, without branches
                   (facing flips along -e_k, as in rtri__cross_core_d) */
                count += up + down;
                w += ray.neg ? down - up : up - down;
                for (j = 0; lanes; j++, lanes >>= 1, ahead >>= 1) {
                    double a[3], b[3], c[3];
                    int r;
                    if (!(lanes & 1u)) continue;
                    a[0] = RTRI__TO_DOUBLE(leaf->v[0][j]); a[1] = RTRI__TO_DOUBLE(leaf->v[1][j]);
                    a[2] = RTRI__TO_DOUBLE(leaf->v[2][j]); b[0] = RTRI__TO_DOUBLE(leaf->v[3][j]);
                    b[1] = RTRI__TO_DOUBLE(leaf->v[4][j]); b[2] = RTRI__TO_DOUBLE(leaf->v[5][j]);
                    c[0] = RTRI__TO_DOUBLE(leaf->v[6][j]); c[1] = RTRI__TO_DOUBLE(leaf->v[7][j]);
                    c[2] = RTRI__TO_DOUBLE(leaf->v[8][j]);
                    r = rtri__cross_axis_tie_d(pd, ray.k + 3 * ray.neg, a, b, c, &tie);
                    if (r == RTRI_ON_SURFACE) return RTRI_ON_SURFACE;
                    /* the ray meets an edge or a vertex: correct by the tie
                       rule, but rays through vertices tend to meet many (a
                       fan, collinear features): another axis */
                    if (tie && retry) return -2;
                    if (r) {
                        count++;
                        w += r;
                    }
                }
                break;
            }
            mask = RTRI__FN(rtri__bvh_axis_boxes)(bvh->nodes + ref, &ray);
            if (!mask) break;
            n = rtri__lowest_bit(mask);
            mask &= mask - 1;
            while (mask) {
                int m = rtri__lowest_bit(mask);
                mask &= mask - 1;
                stack[sp++] = bvh->nodes[ref].child[m];
            }
            ref = bvh->nodes[ref].child[n];
        }
    }
    if (winding) *winding = w;
    return count & 1;
}

/* rtri__bvh_cross_axis after the checks: RTRI_INSIDE_EINPUT for a NULL,
   NaN or infinite point, or a mesh with a non-finite vertex (left out of
   the tree: the answer would not be the mesh's) */
RTRI__API int RTRI__FN(rtri__bvh_inside_axis)(const RTRI__TYPE(rtri_bvh) *bvh,
                                              const RTRI__REAL p[3], int axis, int retry,
                                              int *winding)
{
    double pd[3];
    if (winding) *winding = 0;
    if (!bvh || !p) return RTRI_INSIDE_EINPUT;
    pd[0] = RTRI__TO_DOUBLE(p[0]);
    pd[1] = RTRI__TO_DOUBLE(p[1]);
    pd[2] = RTRI__TO_DOUBLE(p[2]);
    if (!rtri__exact_finite3(pd) || bvh->nonfinite) return RTRI_INSIDE_EINPUT;
    if (!bvh->nodes) return 0;
    return RTRI__FN(rtri__bvh_cross_axis)(bvh, p, pd, axis, retry, winding);
}

/* The ray leaves the tree's box soonest along the axis direction to its
   nearest face, and meets the fewest boxes and triangles there; a point
   outside the box is outside the mesh.  At a tie (the ray meets an edge or
   a vertex) the nearest direction of another axis, then of the last one,
   which decides its ties by the rule: every direction gives the exact
   answer. */
RTRI__API int RTRI__FN(rtri_bvh_winding)(const RTRI__TYPE(rtri_bvh) *bvh, const RTRI__REAL p[3],
                                         int *winding)
{
    RTRI__REAL d[3], dh, dl;
    double pd[3];
    int dir[3], a, best, r;
    if (winding) *winding = 0;
    if (!bvh || !p || bvh->nonfinite) return RTRI_INSIDE_EINPUT;
    if (!bvh->nodes) return RTRI__FN(rtri__bvh_inside_axis)(bvh, p, 0, 0, winding);
    for (a = 0; a < 3; a++) {
        RTRI__REAL lo = bvh->box[a], hi = bvh->box[3 + a];
        /* exact: p outside the (finite) box on this axis, or NaN */
        if (!(p[a] >= lo && p[a] <= hi)) {
            pd[0] = RTRI__TO_DOUBLE(p[0]);
            pd[1] = RTRI__TO_DOUBLE(p[1]);
            pd[2] = RTRI__TO_DOUBLE(p[2]);
            return rtri__exact_finite3(pd) ? 0 : RTRI_INSIDE_EINPUT;
        }
        /* the nearer face of the axis (rounded distances: only a choice;
           written for conditional moves, the branches mispredict) */
        dh = hi - p[a];
        dl = p[a] - lo;
        dir[a] = a + 3 * (dl < dh);
        d[a] = dl < dh ? dl : dh;
    }
    best = d[1] < d[0];
    best = d[2] < d[best] ? 2 : best;
    /* p is in the box: finite */
    pd[0] = RTRI__TO_DOUBLE(p[0]);
    pd[1] = RTRI__TO_DOUBLE(p[1]);
    pd[2] = RTRI__TO_DOUBLE(p[2]);
    r = RTRI__FN(rtri__bvh_cross_axis)(bvh, p, pd, dir[best], 1, winding);
    if (r == -2) {
        /* a tie: the nearer of the other two axes, then the last */
        int u = (best + 1) % 3, v = (best + 2) % 3;
        if (d[v] < d[u]) {
            u = v;
            v = (best + 1) % 3;
        }
        r = RTRI__FN(rtri__bvh_cross_axis)(bvh, p, pd, dir[u], 1, winding);
        if (r == -2) r = RTRI__FN(rtri__bvh_cross_axis)(bvh, p, pd, dir[v], 0, winding);
    }
    return r;
}

RTRI__API int RTRI__FN(rtri_bvh_inside)(const RTRI__TYPE(rtri_bvh) *bvh, const RTRI__REAL p[3])
{
    return RTRI__FN(rtri_bvh_winding)(bvh, p, RTRI__CAST(int *, NULL));
}
#if defined(RTRI__IN_V)
#undef RTRI__IN_V
#undef RTRI__IN_STEP
#undef RTRI__IN_LOAD
#undef RTRI__IN_SET
#undef RTRI__IN_LE
#undef RTRI__IN_LT
#undef RTRI__IN_AND
#undef RTRI__IN_XOR
#undef RTRI__IN_MIN
#undef RTRI__IN_MAX
#undef RTRI__IN_MASK
#undef RTRI__IN_SUB
#undef RTRI__IN_MUL
#undef RTRI__IN_ADD
#undef RTRI__IN_OR
#undef RTRI__IN_ANDNOT
#undef RTRI__IN_O2_BOUND
#undef RTRI__IN_TINY
#endif

#if defined(RTRI__BVH_SIMD)
#undef RTRI__BVH_SIMD
#undef RTRI__BVH_VL
#undef RTRI__BVH_M
#undef RTRI__BVH_V
#undef RTRI__BVH_VLANES
#undef RTRI__BVH_VLOAD
#undef RTRI__BVH_VSTORE
#undef RTRI__BVH_VSET
#undef RTRI__BVH_VSUB
#undef RTRI__BVH_VMUL
#undef RTRI__BVH_VADD
#undef RTRI__BVH_VMAX
#undef RTRI__BVH_VMIN
#undef RTRI__BVH_VLE
#undef RTRI__BVH_VMASK
#undef RTRI__BVH_VABS
#undef RTRI__BVH_L
#undef RTRI__BVH_LLOAD
#undef RTRI__BVH_LSET
#undef RTRI__BVH_LSUB
#undef RTRI__BVH_LMUL
#undef RTRI__BVH_LADD
#undef RTRI__BVH_LFNMADD
#undef RTRI__BVH_LFMSUB
#undef RTRI__BVH_LFMADD
#undef RTRI__BVH_LMAX
#undef RTRI__BVH_LMIN
#undef RTRI__BVH_LOR
#undef RTRI__BVH_LAND
#undef RTRI__BVH_LGT
#undef RTRI__BVH_LLT
#undef RTRI__BVH_LMASK
#undef RTRI__BVH_LABS
#undef RTRI__BVH_LNEG
#undef RTRI__BVH_LXOR
#undef RTRI__BVH_LSIGNBIT
#undef RTRI__BVH_VFMSUB
#undef RTRI__BVH_RSETR
#undef RTRI__BVH_RLOAD
#undef RTRI__BVH_R
#undef RTRI__BVH_RMAX
#undef RTRI__BVH_RABS
#undef RTRI__BVH_RMUL
#undef RTRI__BVH_RSET
#undef RTRI__BVH_RSUB
#undef RTRI__BVH_RADD
#undef RTRI__BVH_RSTORE
#undef RTRI__BVH_RDIV
#undef RTRI__BVH_RSWAP2
#undef RTRI__BVH_RSWAP1
#undef RTRI__BVH_RLE
#undef RTRI__BVH_REQ
#undef RTRI__BVH_RNE
#undef RTRI__BVH_ROR
#undef RTRI__BVH_RBLEND
#undef RTRI__BVH_RSIGNS
#undef RTRI__BVH_RZERO
#undef RTRI__BVH_RGT
#undef RTRI__BVH_RSHUF
#undef RTRI__BVH_RCTL
#undef RTRI__BVH_RPERMV

#endif
#endif /* RTRI_NO_BVH */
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

#undef RTRI__REAL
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
#undef RTRI__DET_LO
#undef RTRI__DET_HI
#undef RTRI__SCALE_EXP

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
    const RTRI__VEC zero = RTRI__OP(set)(0);
    const RTRI__VEC tmin = RTRI__OP(set)(ray->tmin), tmax = RTRI__OP(set)(ray->tmax);
    const RTRI__VEC dlo = RTRI__OP(set)(RTRI__DET_LO), dhi = RTRI__OP(set)(RTRI__DET_HI);
    RTRI__ACC acc;
    size_t h;
    RTRI__OP(acc_start)(&acc);
    for (h = 0; h < w; h += RTRI__STEP) {
        const RTRI__REAL *c = b + h;
        RTRI__VMASK inr;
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
        /* the scalar's sign(det) * x: x with det's sign bit, the same
           value (and a NaN for a NaN) */
        RTRI__VEC adet = RTRI__OP(abs)(det);
        RTRI__VEC u = RTRI__OP(flip)(RTRI__OP(dot)(sx, sy, sz, px, py, pz), det);
        RTRI__VEC v = RTRI__OP(flip)(RTRI__OP(dot)(dx, dy, dz, qx, qy, qz), det);
        RTRI__VEC tn = RTRI__OP(flip)(RTRI__OP(dot)(e2x, e2y, e2z, qx, qy, qz), det);
        /* the scalar's 0 < |det| <= max follows from inr below (0 < DET_LO,
           DET_HI < max), and lanes out of inr pass anyway: not tested */
        RTRI__VMASK ok = RTRI__OP(and)(RTRI__OP(ge)(u, zero), RTRI__OP(ge)(v, zero));
        ok = RTRI__OP(and)(ok, RTRI__OP(le)(RTRI__OP(add)(u, v), adet));
        ok = RTRI__OP(and)(ok, RTRI__OP(gt)(tn, RTRI__OP(mul)(tmin, adet)));
        ok = RTRI__OP(and)(ok, RTRI__OP(lt)(tn, RTRI__OP(mul)(tmax, adet)));
        ok = RTRI__OP(cull)(ok, RTRI__OP(gt)(det, zero), cb, cf);
        /* every lane out of rtri_moller's scale guard passes (the scalar
           may rescale it): inside it lane and scalar agree to the bit, so
           the filter never drops a lane the scalar accepts */
        inr = RTRI__OP(and)(RTRI__OP(ge)(adet, dlo), RTRI__OP(le)(adet, dhi));
        RTRI__OP(acc_put)(&acc, h, RTRI__OP(orn)(ok, inr));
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
    *mm = first ? RTRI__OP(maxabs)(RTRI__OP(abs)(a), b) : RTRI__OP(maxabs)(RTRI__OP(maxabs)(*mm, a), b);
    *mm = RTRI__OP(maxabs)(*mm, c);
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
        RTRI__VEC x0, y0, x1, y1, x2, y2, e0, e1, e2, mm, bound, hi, lo;
        RTRI__VMASK pos, neg;
        RTRI__OP(wt_vertex)(c, ox, oy, oz, &r, 1, &x0, &y0, &mm);
        RTRI__OP(wt_vertex)(c + 3 * w, ox, oy, oz, &r, 0, &x1, &y1, &mm);
        RTRI__OP(wt_vertex)(c + 6 * w, ox, oy, oz, &r, 0, &x2, &y2, &mm);
        e0 = RTRI__OP(sub)(RTRI__OP(mul)(x2, y1), RTRI__OP(mul)(y2, x1));
        e1 = RTRI__OP(sub)(RTRI__OP(mul)(x0, y2), RTRI__OP(mul)(y0, x2));
        e2 = RTRI__OP(sub)(RTRI__OP(mul)(x1, y0), RTRI__OP(mul)(y1, x0));
        bound = RTRI__OP(add)(RTRI__OP(mul)(RTRI__OP(mul)(gam, mm), mm), tiny);
        /* the largest and smallest edge, each of two or three of them: a
           max or min drops a NaN in its first operand, returns one in its
           second (AVX) or either (NEON), and a NaN fails both comparisons:
           the test below then sees a subset of the edges, and two edges of
           surely opposite signs among any subset still reject soundly */
        hi = RTRI__OP(max)(RTRI__OP(max)(e0, e1), e2);
        lo = RTRI__OP(min)(RTRI__OP(min)(e0, e1), e2);
        pos = RTRI__OP(gt)(hi, bound);
        neg = RTRI__OP(lt)(lo, RTRI__OP(neg)(bound));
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
