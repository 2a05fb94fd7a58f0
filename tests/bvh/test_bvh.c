/* test_bvh.c - the BVH against the brute-force watertight batch query, built
   once per precision (RTRI_TEST_PRECISION_f or _d).
   Every answer of rtri_bvh_intersect_* must equal rtri_batch_watertight_*
   over the same triangles: the same verdict, index and bits of t, u, v,
   front, for every flag combination; any-hit answers must name a triangle
   the scalar test hits.  Closed meshes must not leak rays aimed at their
   vertices and edges.  Many threads query one tree. */
#if !defined(_WIN32)
#define _POSIX_C_SOURCE 200809L
#endif
#include <float.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include "rtri.h"
#include "rtri_test.h"
#include "../../tools/mesh.h"
#include "../../tools/gen_mesh.h"
#include "../../tools/leak_rays.h"
#if defined(RTRI_TEST_THREADS)
#include <pthread.h>
#endif

#if defined(RTRI_TEST_PRECISION_f)
typedef float real;
typedef rtri_vec3f vec3;
typedef rtri_rayf ray_t;
typedef rtri_hitf hit_t;
typedef rtri_bvhf bvh_t;
typedef rtri_batchf batch_t;
typedef rtri__wtrayf wtray_t;
typedef rtri__bvh_rayf bvh_ray_t;
#define UNIT_ROUNDOFF (0.5 * (double)FLT_EPSILON)
#define P(name) name##_f
#define PRECISION "float"
#else
typedef double real;
typedef rtri_vec3d vec3;
typedef rtri_rayd ray_t;
typedef rtri_hitd hit_t;
typedef rtri_bvhd bvh_t;
typedef rtri_batchd batch_t;
typedef rtri__wtrayd wtray_t;
typedef rtri__bvh_rayd bvh_ray_t;
#define UNIT_ROUNDOFF (0.5 * DBL_EPSILON)
#define P(name) name##_d
#define PRECISION "double"
#endif

/* a mesh in this precision: positions (3 per vertex) and indices */
typedef struct mesh {
    real *pos;
    size_t nverts;
    unsigned *idx;
    size_t ntris;
    const char *name;
} mesh;

static mesh mesh_from(const rtri_mesh *m, const char *name)
{
    mesh r;
    size_t i;
    r.nverts = m->nverts;
    r.ntris = m->ntris;
    r.name = name;
    r.pos = (real *)malloc((3 * r.nverts + 1) * sizeof(real));
    r.idx = (unsigned *)malloc((3 * r.ntris + 1) * sizeof(unsigned));
    for (i = 0; i < 3 * r.nverts; i++) r.pos[i] = (real)m->pos[i];
    for (i = 0; i < 3 * r.ntris; i++) r.idx[i] = (unsigned)m->tri[i];
    return r;
}

static void mesh_free(mesh *m)
{
    free(m->pos);
    free(m->idx);
    m->pos = 0;
    m->idx = 0;
}

static vec3 vertex(const mesh *m, size_t v)
{
    return P(rtri_vec3)(m->pos[3 * v], m->pos[3 * v + 1], m->pos[3 * v + 2]);
}

/* the centre and radius of the mesh's bounding box */
static void mesh_sphere(const mesh *m, double c[3], double *radius)
{
    double lo[3] = {HUGE_VAL, HUGE_VAL, HUGE_VAL}, hi[3] = {-HUGE_VAL, -HUGE_VAL, -HUGE_VAL};
    double r2 = 0;
    size_t i;
    int a;
    for (i = 0; i < m->nverts; i++)
        for (a = 0; a < 3; a++) {
            double x = (double)m->pos[3 * i + (size_t)a];
            lo[a] = x < lo[a] ? x : lo[a];
            hi[a] = x > hi[a] ? x : hi[a];
        }
    for (a = 0; a < 3; a++) {
        c[a] = 0.5 * (lo[a] + hi[a]);
        r2 += (hi[a] - lo[a]) * (hi[a] - lo[a]);
    }
    *radius = 0.5 * sqrt(r2);
    if (!(*radius > 0)) *radius = 1;
}

static double uniform(rtri_test_rng *g, double lo, double hi)
{
    return lo + (hi - lo) * rtri_test_uniform(g);
}

/* a point uniformly on the sphere of this centre and radius */
static void on_sphere(rtri_test_rng *g, const double c[3], double radius, double p[3])
{
    double z = uniform(g, -1, 1), phi = uniform(g, 0, 6.283185307179586), s = sqrt(1 - z * z);
    p[0] = c[0] + radius * s * cos(phi);
    p[1] = c[1] + radius * s * sin(phi);
    p[2] = c[2] + radius * z;
}

static ray_t make_ray(const double o[3], const double target[3])
{
    return P(rtri_ray)(P(rtri_vec3)((real)o[0], (real)o[1], (real)o[2]),
                       P(rtri_vec3)((real)(target[0] - o[0]), (real)(target[1] - o[1]),
                                    (real)(target[2] - o[2])));
}

/* ray families: which kinds of rays a mesh is tested with */
enum family { RANDOM, CAMERA, AT_VERTEX, AT_EDGE, AXIS, INSIDE, ON_SURFACE, NFAMILIES };
static const char *family_name[NFAMILIES] = {"random", "camera", "vertex-aimed", "edge-aimed",
                                              "axis-aligned", "origin inside", "from the surface"};

static ray_t family_ray(const mesh *m, enum family f, size_t i, rtri_test_rng *g)
{
    double c[3], radius, o[3], t[3];
    int a;
    mesh_sphere(m, c, &radius);
    switch (f) {
    case RANDOM:
        on_sphere(g, c, 2 * radius, o);
        on_sphere(g, c, uniform(g, 0, 1.2) * radius, t);
        break;
    case CAMERA: {
        /* a 64 x 64 pinhole grid framing the bounding sphere, from +z */
        size_t pixel = (i * 997) % 4096; /* spread over the image */
        double px = ((double)(pixel % 64) + 0.5) / 64 * 2 - 1, py = ((double)(pixel / 64) + 0.5) / 64 * 2 - 1;
        o[0] = c[0]; o[1] = c[1]; o[2] = c[2] + 3 * radius;
        t[0] = c[0] + px * radius; t[1] = c[1] + py * radius; t[2] = c[2];
        break;
    }
    case AT_VERTEX: {
        size_t v = (size_t)(rtri_test_next(g) % m->nverts);
        on_sphere(g, c, 2 * radius, o);
        for (a = 0; a < 3; a++) t[a] = (double)m->pos[3 * v + (size_t)a];
        break;
    }
    case AT_EDGE: {
        size_t tri = (size_t)(rtri_test_next(g) % m->ntris);
        int e = (int)(rtri_test_next(g) % 3);
        double s = uniform(g, 0, 1);
        vec3 p = vertex(m, m->idx[3 * tri + (size_t)e]), q = vertex(m, m->idx[3 * tri + (size_t)(e + 1) % 3]);
        on_sphere(g, c, 2 * radius, o);
        t[0] = (double)p.x + s * ((double)q.x - (double)p.x);
        t[1] = (double)p.y + s * ((double)q.y - (double)p.y);
        t[2] = (double)p.z + s * ((double)q.z - (double)p.z);
        break;
    }
    case AXIS: {
        /* along +-x, +-y or +-z, with the other components +0, -0 or tiny */
        static const double other[4] = {0.0, -0.0, 1e-30, -1e-41};
        ray_t r;
        int axis = (int)(rtri_test_next(g) % 3), sign = (int)(rtri_test_next(g) % 2);
        real d[3];
        for (a = 0; a < 3; a++) {
            o[a] = uniform(g, c[a] - radius, c[a] + radius);
            d[a] = (real)other[rtri_test_next(g) % 4];
        }
        o[axis] = c[axis] + (sign ? 2 : -2) * radius;
        d[axis] = (real)(sign ? -1 : 1);
        r = P(rtri_ray)(P(rtri_vec3)((real)o[0], (real)o[1], (real)o[2]), P(rtri_vec3)(d[0], d[1], d[2]));
        return r;
    }
    case ON_SURFACE: {
        /* a bounce ray: its origin a point of a triangle rounded to the
           mesh's precision (within rounding of its plane, on either side),
           any direction, tmin 0 or a small positive or negative one: the
           leaving triangle's t lies within rounding of tmin, where the
           leaf's plane test must drop only what the scalar test rejects */
        size_t tri = (size_t)(rtri_test_next(g) % (m->ntris ? m->ntris : 1));
        double b0 = uniform(g, 0, 1), b1 = uniform(g, 0, 1 - b0), b2 = 1 - b0 - b1, len = 0;
        ray_t r;
        vec3 p, q, w;
        if (!m->ntris) {
            on_sphere(g, c, 2 * radius, o);
            on_sphere(g, c, radius, t);
            break;
        }
        p = vertex(m, m->idx[3 * tri]);
        q = vertex(m, m->idx[3 * tri + 1]);
        w = vertex(m, m->idx[3 * tri + 2]);
        o[0] = b0 * (double)p.x + b1 * (double)q.x + b2 * (double)w.x;
        o[1] = b0 * (double)p.y + b1 * (double)q.y + b2 * (double)w.y;
        o[2] = b0 * (double)p.z + b1 * (double)q.z + b2 * (double)w.z;
        on_sphere(g, o, radius, t);
        r = make_ray(o, t);
        for (a = 0; a < 3; a++) len += (t[a] - o[a]) * (t[a] - o[a]);
        /* tmin: 0, or +-2^-20 of a mesh radius along the ray */
        if (i % 3 == 1) r.tmin = (real)(ldexp(radius, -20) / sqrt(len));
        if (i % 3 == 2) r.tmin = (real)(-ldexp(radius, -20) / sqrt(len));
        return r;
    }
    default: /* INSIDE: origin in the bounding box, any direction */
        for (a = 0; a < 3; a++) o[a] = uniform(g, c[a] - 0.6 * radius, c[a] + 0.6 * radius);
        on_sphere(g, o, radius, t);
        break;
    }
    return make_ray(o, t);
}

static const unsigned flag_sets[] = {0,
                                     RTRI_CULL_BACK,
                                     RTRI_CULL_FRONT,
                                     RTRI_NO_UV,
                                     RTRI_CULL_BACK | RTRI_NO_UV,
                                     RTRI_ANY_HIT,
                                     RTRI_ANY_HIT | RTRI_CULL_FRONT};
#define NFLAGS (sizeof flag_sets / sizeof flag_sets[0])

static int same_bits(real a, real b) { return memcmp(&a, &b, sizeof a) == 0; }

/* the BVH answer against the batch's for one ray and flag set; returns 1
   when they agree */
static int compare_one(const mesh *m, const bvh_t *bvh, const batch_t *set, ray_t ray,
                       unsigned flags, long *hits)
{
    hit_t hb, hs;
    size_t ib = (size_t)-1, is = (size_t)-1;
    int rb, rs;
    /* sentinels: a miss must leave the record untouched, NO_UV must leave
       u and v */
    hb.t = hs.t = (real)-7; hb.u = hs.u = (real)-5; hb.v = hs.v = (real)-3; hb.front = hs.front = 9;
    rb = P(rtri_bvh_intersect)(bvh, &ray, flags, &hb, &ib);
    rs = P(rtri_batch_watertight)(set, &ray, flags, &hs, &is);
#ifdef RTRI_TEST_DEBUG
    if (!(flags & RTRI_ANY_HIT) && (rb != rs || (rb && (ib != is || hb.t != hs.t))))
        printf("    bvh %d %zu t %.17g   batch %d %zu t %.17g\n", rb, ib, (double)hb.t, rs, is, (double)hs.t);
#endif
    if (rb != rs) return 0;
    if (!rb) return hb.t == (real)-7 && hb.u == (real)-5 && hb.front == 9 && ib == (size_t)-1;
    (*hits)++;
    if (flags & RTRI_NO_UV) {
        if (!(hb.u == (real)-5 && hb.v == (real)-3)) return 0;
    }
    if (flags & RTRI_ANY_HIT) {
        /* any hitting triangle may be returned: the scalar test must agree */
        hit_t h;
        ray_t r = ray;
        if (ib >= m->ntris) return 0;
        if (!P(rtri_watertight)(&r, vertex(m, m->idx[3 * ib]), vertex(m, m->idx[3 * ib + 1]),
                                vertex(m, m->idx[3 * ib + 2]), flags & (RTRI_CULL_BACK | RTRI_CULL_FRONT), &h))
            return 0;
        return same_bits(h.t, hb.t) && h.front == hb.front;
    }
    return ib == is && same_bits(hb.t, hs.t) && hb.front == hs.front &&
           ((flags & RTRI_NO_UV) || (same_bits(hb.u, hs.u) && same_bits(hb.v, hs.v)));
}

/* Builds under a sanitizer or an emulator (CMake defines
   RTRI_TEST_FEWER_RAYS) check a quarter of the rays against the brute
   force: the same paths, for memory errors, UB and the emulated ISA;
   every ray is checked in the native builds.  Instrumented, the AVX2
   double batch took test_bvh_avx2_d to 130 s of CI's ASan suite, and
   QEMU took test_bvh_{f,d} to 186 and 223 s. */
#if defined(RTRI_TEST_FEWER_RAYS)
#define RAYS(n) (((n) + 3) / 4)
#else
#define RAYS(n) (n)
#endif

/* every family and flag set on one mesh against a BVH of it; RAYS(n_all)
   rays per family */
static void check_against(const mesh *m, const bvh_t *tree, size_t n_all, unsigned long long seed)
{
    const bvh_t bvh = *tree;
    const size_t n = RAYS(n_all);
    batch_t set;
    int berr = P(rtri_batch_build)(&set, RTRI_BATCH_VERTS, m->pos, m->nverts, 0, m->idx, 0,
                                   m->ntris, NULL, 0);
    int f;
    CHECK(berr == 0, "%s: batch build %d", m->name, berr);
    if (berr) return;
    for (f = 0; f < NFAMILIES; f++) {
        rtri_test_rng g;
        long bad = 0, hits = 0, total = 0;
        size_t i, k;
        g.s = seed + (unsigned long long)f;
        for (i = 0; i < n; i++) {
            ray_t ray = family_ray(m, (enum family)f, i, &g);
            for (k = 0; k < NFLAGS; k++) {
                total++;
                if (!compare_one(m, &bvh, &set, ray, flag_sets[k], &hits)) {
                    if (bad < 3)
                        printf("  %s %s ray %zu flags %u: BVH and batch differ\n", m->name,
                               family_name[f], i, flag_sets[k]);
                    bad++;
                }
            }
        }
        CHECK(bad == 0, "%s, %s rays: %ld of %ld answers differ from the batch (%ld hits)",
              m->name, family_name[f], bad, total, hits);
        /* a family that never hits would test nothing of the hit path */
        CHECK(hits > 0 || m->ntris == 0 || f == AXIS, "%s, %s rays: no hit at all", m->name,
              family_name[f]);
    }
    P(rtri_batch_free)(&set);
}

/* every family and flag set on one mesh; n rays per family */
static void check_mesh(const mesh *m, size_t n, unsigned long long seed)
{
    bvh_t bvh;
    int err = P(rtri_bvh_build)(&bvh, m->pos, m->nverts, 0, m->idx, 0, m->ntris, 0);
    CHECK(err == 0, "%s: build %d", m->name, err);
    if (err) return;
    check_against(m, &bvh, n, seed);
    P(rtri_bvh_free)(&bvh);
}

/* rtri_bvh_refit: the tree of m refit to its vertices bent (same indices)
   answers as the batch over the bent mesh; bad indices, a NULL pointer and
   a vertex moved to infinity are refused and leave the tree as it was;
   closed: m is closed (the inside queries are checked) */
static void check_refit(const mesh *m, int closed, size_t n, unsigned long long seed)
{
    mesh bent = *m;
    bvh_t bvh;
    size_t v;
    int err = P(rtri_bvh_build)(&bvh, m->pos, m->nverts, 0, m->idx, 0, m->ntris, 0), e;
    char name[96];
    CHECK(err == 0, "%s: build %d", m->name, err);
    if (err) return;
    bent.pos = (real *)malloc((3 * m->nverts + 1) * sizeof(real));
    bent.idx = (unsigned *)malloc((3 * m->ntris + 1) * sizeof(unsigned));
    memcpy(bent.idx, m->idx, 3 * m->ntris * sizeof(unsigned));
    snprintf(name, sizeof name, "%s bent, refit", m->name);
    bent.name = name;
    for (v = 0; v < m->nverts; v++) {
        double x = (double)m->pos[3 * v], y = (double)m->pos[3 * v + 1], z = (double)m->pos[3 * v + 2];
        bent.pos[3 * v] = (real)(x + 0.4 * sin(2.0 * y) + 3.0);
        bent.pos[3 * v + 1] = (real)(1.5 * y - 0.2 * z);
        bent.pos[3 * v + 2] = (real)(z + 0.3 * cos(3.0 * x));
    }
    e = P(rtri_bvh_refit)(&bvh, bent.pos, bent.nverts, 0, bent.idx, 0);
    CHECK(e == 0, "%s: refit %d", bent.name, e);
    check_against(&bent, &bvh, n, seed);
    {
        /* the inside queries on the refit tree (their outside test uses the
           tree's box, which moved by +3 in x): each as the brute force over
           the bent mesh (exact both; a flat grid gives both the same parity
           along their rays only when closed, so closed meshes only) */
        int agree = 0, tried = 0, k;
        rtri_test_rng g;
        g.s = seed + 7;
        for (k = 0; k < 200 && closed; k++) {
            real p[3];
            int a;
            for (a = 0; a < 3; a++) p[a] = (real)(4.0 * rtri_test_uniform(&g) - 2.0);
            p[0] = (real)(p[0] + 3.0);
            tried++;
            agree += P(rtri_bvh_inside)(&bvh, p) ==
                     P(rtri_inside_brute)(bent.pos, bent.nverts, bent.idx, bent.ntris, p);
        }
        CHECK(agree == tried, "%s: %d of %d inside queries after the refit agree with the brute force",
              bent.name, agree, tried);
    }
    /* refused: the tree still answers for the bent mesh */
    bent.idx[3 * (m->ntris / 2) + 1] = (unsigned)m->nverts;
    e = P(rtri_bvh_refit)(&bvh, m->pos, m->nverts, 0, bent.idx, 0);
    CHECK(e == RTRI_BVH_EINDEX && bvh.bad == m->ntris / 2, "%s: a bad index: %d, bad %zu", bent.name, e, bvh.bad);
    bent.idx[3 * (m->ntris / 2) + 1] = m->idx[3 * (m->ntris / 2) + 1];
    CHECK(P(rtri_bvh_refit)(NULL, m->pos, m->nverts, 0, m->idx, 0) == RTRI_BVH_EARG &&
              P(rtri_bvh_refit)(&bvh, NULL, m->nverts, 0, m->idx, 0) == RTRI_BVH_EARG &&
              P(rtri_bvh_refit)(&bvh, m->pos, m->nverts, 2, m->idx, 0) == RTRI_BVH_EARG,
          "%s: NULL pointers and a bad stride are refused", bent.name);
    {
        real keep = m->pos[3 * m->idx[0]];
        m->pos[3 * m->idx[0]] = (real)HUGE_VAL;
        e = P(rtri_bvh_refit)(&bvh, m->pos, m->nverts, 0, m->idx, 0);
        m->pos[3 * m->idx[0]] = keep;
        CHECK(e == RTRI_BVH_EARG, "%s: an infinite vertex is refused: %d", bent.name, e);
    }
    check_against(&bent, &bvh, n / 4 + 1, seed + 100);
    /* and back: refit to the original vertices answers as a fresh build */
    e = P(rtri_bvh_refit)(&bvh, m->pos, m->nverts, 0, m->idx, 0);
    CHECK(e == 0, "%s: refit back %d", m->name, e);
    check_against(m, &bvh, n / 4 + 1, seed + 200);
    P(rtri_bvh_free)(&bvh);
    mesh_free(&bent);
}

/* the unit normal of triangle t, in double */
/* Leak rays (tools/leak_rays.h, as the accuracy suite's leak test makes
   them): at a random vertex, or at a random point of a random edge.
   Returns 0 when the target does not qualify. */
static int leak_ray(const rtri_leak_mesh *lm, int on_edge, rtri_test_rng *g, ray_t *ray)
{
    double target[3], o[3], d[3], n[3];
    if (!on_edge) {
        if (rtri_leak_vertex(lm, (size_t)(rtri_test_next(g) % lm->nverts), target, o, d) != 1) return 0;
    } else {
        size_t e;
        if (!lm->nedges) return 0;
        e = (size_t)(rtri_test_next(g) % lm->nedges);
        if (!rtri_leak_edge_normal(lm, e, n)) return 0;
        rtri_leak_edge_ray(lm, e, n, uniform(g, 0.05, 0.95), target, o, d);
    }
    *ray = P(rtri_ray)(P(rtri_vec3)((real)o[0], (real)o[1], (real)o[2]),
                       P(rtri_vec3)((real)d[0], (real)d[1], (real)d[2]));
    return 1;
}

/* Closed meshes: rays aimed at vertices and edge points (leak_ray) must
   hit. */
static void check_leaks(const mesh *m, size_t n, unsigned long long seed)
{
    bvh_t bvh;
    long leaks[2] = {0, 0}, shot[2] = {0, 0};
    double *pos = (double *)malloc((3 * m->nverts + 1) * sizeof *pos);
    rtri_leak_mesh lm;
    size_t i;
    int f;
    for (i = 0; i < 3 * m->nverts; i++) pos[i] = (double)m->pos[i];
    if (!rtri_leak_init(&lm, pos, m->nverts, m->idx, m->ntris, sizeof(real) == sizeof(float))) {
        CHECK(0, "%s: out of memory", m->name);
        free(pos);
        return;
    }
    if (P(rtri_bvh_build)(&bvh, m->pos, m->nverts, 0, m->idx, 0, m->ntris, 0)) {
        CHECK(0, "%s: build failed", m->name);
        rtri_leak_free(&lm);
        free(pos);
        return;
    }
    for (f = 0; f < 2; f++) {
        rtri_test_rng g;
        g.s = seed + 100 + (unsigned long long)f;
        for (i = 0; i < 4 * n && (size_t)shot[f] < n; i++) {
            ray_t ray;
            hit_t h;
            size_t idx;
            if (!leak_ray(&lm, f, &g, &ray)) continue;
            shot[f]++;
            if (!P(rtri_bvh_intersect)(&bvh, &ray, 0, &h, &idx)) leaks[f]++;
        }
    }
    CHECK(shot[0] > (long)n / 2 && shot[1] > (long)n / 2, "%s: too few leak targets (%ld, %ld)",
          m->name, shot[0], shot[1]);
    CHECK(leaks[0] == 0 && leaks[1] == 0, "%s: %ld of %ld vertex-aimed and %ld of %ld edge-aimed rays leak",
          m->name, leaks[0], shot[0], leaks[1], shot[1]);
    printf("  leaks, %s (%s): %ld of %ld vertex-aimed, %ld of %ld edge-aimed\n", m->name, PRECISION,
           leaks[0], shot[0], leaks[1], shot[1]);
    P(rtri_bvh_free)(&bvh);
    rtri_leak_free(&lm);
    free(pos);
}

/* a flat square grid of 2 n^2 triangles in the plane z = 0 */
static mesh flat_grid(int n)
{
    mesh r;
    int i, j;
    size_t t = 0;
    r.nverts = (size_t)(n + 1) * (size_t)(n + 1);
    r.ntris = 2 * (size_t)n * (size_t)n;
    r.name = "flat grid";
    r.pos = (real *)malloc(3 * r.nverts * sizeof(real));
    r.idx = (unsigned *)malloc(3 * r.ntris * sizeof(unsigned));
    for (j = 0; j <= n; j++)
        for (i = 0; i <= n; i++) {
            size_t v = (size_t)j * (size_t)(n + 1) + (size_t)i;
            r.pos[3 * v] = (real)i;
            r.pos[3 * v + 1] = (real)j;
            r.pos[3 * v + 2] = 0;
        }
    for (j = 0; j < n; j++)
        for (i = 0; i < n; i++) {
            unsigned a = (unsigned)(j * (n + 1) + i), b = a + 1, c = a + (unsigned)(n + 1), d = c + 1;
            unsigned q[6] = {a, b, d, a, d, c};
            memcpy(r.idx + 6 * t / 2 * 1, q, sizeof q);
            t += 2;
        }
    return r;
}

/* the same triangle copied n times, and a mesh followed by its own copy:
   hits at exactly equal t must go to the lowest index */
static mesh repeated(const mesh *m, size_t copies, const char *name)
{
    mesh r;
    size_t c, i;
    r.nverts = m->nverts;
    r.ntris = m->ntris * copies;
    r.name = name;
    r.pos = (real *)malloc(3 * r.nverts * sizeof(real));
    r.idx = (unsigned *)malloc(3 * r.ntris * sizeof(unsigned));
    memcpy(r.pos, m->pos, 3 * r.nverts * sizeof(real));
    for (c = 0; c < copies; c++)
        for (i = 0; i < 3 * m->ntris; i++) r.idx[c * 3 * m->ntris + i] = m->idx[i];
    return r;
}

static mesh scaled(const mesh *m, double s, const char *name)
{
    mesh r = repeated(m, 1, name);
    size_t i;
    for (i = 0; i < 3 * r.nverts; i++) r.pos[i] = (real)((double)m->pos[i] * s);
    return r;
}

static void check_small_and_bad_input(void)
{
    real v[12] = {0, 0, 0, 1, 0, 0, 0, 1, 0, 1, 1, 0};
    unsigned idx[6] = {0, 1, 2, 1, 3, 2}, bad_idx[6] = {0, 1, 2, 1, 4, 2};
    bvh_t bvh;
    ray_t ray = P(rtri_ray)(P(rtri_vec3)((real)0.25, (real)0.25, 1), P(rtri_vec3)(0, 0, -1));
    hit_t h;
    size_t i = 99;
    int n;
    /* 0 triangles: built, every query a miss */
    CHECK(P(rtri_bvh_build)(&bvh, v, 4, 0, idx, 0, 0, 0) == 0, "0 triangles: build");
    CHECK(!P(rtri_bvh_intersect)(&bvh, &ray, 0, &h, &i) && i == 99, "0 triangles: a miss");
    P(rtri_bvh_free)(&bvh);
    /* 1 and 2 triangles */
    for (n = 1; n <= 2; n++) {
        CHECK(P(rtri_bvh_build)(&bvh, v, 4, 0, idx, 0, (size_t)n, 0) == 0, "%d triangles: build", n);
        CHECK(P(rtri_bvh_intersect)(&bvh, &ray, 0, &h, &i) && i == 0 && h.t == 1,
              "%d triangles: hit triangle 0 at t 1 (got index %zu, t %g)", n, i, (double)h.t);
        P(rtri_bvh_free)(&bvh);
    }
    /* bad index: reported with the triangle, nothing allocated */
    CHECK(P(rtri_bvh_build)(&bvh, v, 4, 0, bad_idx, 0, 2, 0) == RTRI_BVH_EINDEX && bvh.bad == 1,
          "an index >= nverts gives RTRI_BVH_EINDEX naming triangle 1 (bad %zu)", bvh.bad);
    CHECK(bvh.alloc == 0 && !P(rtri_bvh_intersect)(&bvh, &ray, 0, &h, &i), "failed build: empty, a miss");
    P(rtri_bvh_free)(&bvh);
    /* bad arguments */
    CHECK(P(rtri_bvh_build)(&bvh, NULL, 4, 0, idx, 0, 2, 0) == RTRI_BVH_EARG, "NULL vertices");
    CHECK(P(rtri_bvh_build)(&bvh, v, 4, sizeof(real) + 1, idx, 0, 2, 0) == RTRI_BVH_EARG,
          "vertex stride not a multiple of the element size");
    CHECK(P(rtri_bvh_build)(&bvh, v, 4, 2 * sizeof(real), idx, 0, 2, 0) == RTRI_BVH_EARG,
          "vertex stride too small");
    CHECK(P(rtri_bvh_build)(&bvh, v, 4, 0, NULL, 0, 2, 0) == RTRI_BVH_EARG,
          "a soup of 2 triangles needs 6 vertices");
    CHECK(P(rtri_bvh_build)(NULL, v, 4, 0, idx, 0, 2, 0) == RTRI_BVH_EARG, "NULL bvh");
    CHECK(strcmp(rtri_batch_error(RTRI_BVH_EINDEX), rtri_batch_error(RTRI_BATCH_EINDEX)) == 0,
          "one error-message function");
    /* strided input: vertices 4 reals apart, triangles 4 indices apart */
    {
        real sv[16];
        unsigned si[8] = {0, 1, 2, 77, 1, 3, 2, 77};
        int k;
        for (k = 0; k < 4; k++) {
            sv[4 * k] = v[3 * k]; sv[4 * k + 1] = v[3 * k + 1]; sv[4 * k + 2] = v[3 * k + 2];
            sv[4 * k + 3] = (real)NAN; /* never read */
        }
        CHECK(P(rtri_bvh_build)(&bvh, sv, 4, 4 * sizeof(real), si, 4 * sizeof(unsigned), 2, 0) == 0,
              "strided build");
        ray.org = P(rtri_vec3)((real)0.75, (real)0.75, 1);
        CHECK(P(rtri_bvh_intersect)(&bvh, &ray, 0, &h, &i) && i == 1, "strided: triangle 1 hit (%zu)", i);
        P(rtri_bvh_free)(&bvh);
    }
    /* degenerate and non-finite triangles are kept out and never hit */
    {
        real dv[27] = {0, 0, 0, 1, 0, 0, 0, 1, 0,                  /* a good one */
                       0, 0, 0, 0, 0, 0, 1, 1, 0,                  /* repeated vertex */
                       0, 0, 0, (real)NAN, 0, 0, 0, 1, 0};         /* NaN vertex */
        CHECK(P(rtri_bvh_build)(&bvh, dv, 9, 0, NULL, 0, 3, 0) == 0 && bvh.ntris == 1 && bvh.ninput == 3,
              "degenerate triangles left out: kept %zu of %zu", bvh.ntris, bvh.ninput);
        ray.org = P(rtri_vec3)((real)0.1, (real)0.1, 1);
        CHECK(P(rtri_bvh_intersect)(&bvh, &ray, 0, &h, &i) && i == 0, "the good triangle is hit");
        P(rtri_bvh_free)(&bvh);
    }
    /* non-finite and zero rays are misses that leave the record alone */
    CHECK(P(rtri_bvh_build)(&bvh, v, 4, 0, idx, 0, 2, 0) == 0, "build");
    {
        static const double bad[][6] = {{NAN, 0, 1, 0, 0, -1}, {0.25, 0.25, 1, 0, 0, NAN},
                                        {INFINITY, 0, 1, 0, 0, -1}, {0.25, 0.25, 1, 0, 0, -INFINITY},
                                        {0.25, 0.25, 1, 0, 0, 0}};
        size_t k;
        for (k = 0; k < sizeof bad / sizeof bad[0]; k++) {
            ray_t r = P(rtri_ray)(P(rtri_vec3)((real)bad[k][0], (real)bad[k][1], (real)bad[k][2]),
                                  P(rtri_vec3)((real)bad[k][3], (real)bad[k][4], (real)bad[k][5]));
            h.t = -1;
            i = 99;
            CHECK(!P(rtri_bvh_intersect)(&bvh, &r, 0, &h, &i) && h.t == -1 && i == 99,
                  "bad ray %zu: a miss, record untouched", k);
        }
        ray = P(rtri_ray)(P(rtri_vec3)((real)0.25, (real)0.25, 1), P(rtri_vec3)(0, 0, -1));
        ray.tmin = (real)NAN;
        CHECK(!P(rtri_bvh_intersect)(&bvh, &ray, 0, &h, &i), "NaN tmin: a miss");
    }
    P(rtri_bvh_free)(&bvh);
}

/* Found by fuzz_bvh: a sliver almost in the plane x = 0 and a ray almost
   parallel to it.  The watertight test's rounded shear is a slightly other
   direction, along which the line does cross the triangle, but the exact
   ray meets the plane at t = 4.4e6, 1e34 away from the triangle: that is
   no hit (rtri__wt_near), for the scalar test, the batch and the BVH. */
static void check_grazing_sliver(void)
{
    real v[9];
    static const double tri[9] = {-0x1.38d20ap-64, 0x1.840e48p-75, -0x1.b8a638p-122,
                                  0x1.8720f8p-40, -0x1.2fd6bcp-83, 0x1.13c802p+34,
                                  -0x1.75514ap-114, 0x1.233cdep+123, -0x1.ba0156p-19};
    bvh_t bvh;
    ray_t ray = P(rtri_ray)(P(rtri_vec3)((real)-0x1.36880cp-122, (real)-0x1.3ff112p+109, (real)0x1.de27f4p-27),
                            P(rtri_vec3)((real)-0x1.25a3dap-86, (real)-0x1p+93, 0));
    hit_t h;
    size_t i;
    int k;
    for (k = 0; k < 9; k++) v[k] = (real)tri[k];
    CHECK(!P(rtri_watertight)(&ray, P(rtri_vec3)(v[0], v[1], v[2]), P(rtri_vec3)(v[3], v[4], v[5]),
                              P(rtri_vec3)(v[6], v[7], v[8]), 0, &h),
          "grazing sliver: the scalar test misses");
    CHECK(P(rtri_bvh_build)(&bvh, v, 3, 0, NULL, 0, 1, 0) == 0 && !P(rtri_bvh_intersect)(&bvh, &ray, 0, &h, &i),
          "grazing sliver: the BVH misses");
    P(rtri_bvh_free)(&bvh);
}

/* The hit path's lanes form (rtri__plane_t_avx, rtri__wt_near_avx, where
   the AVX2 or AVX-512 batch path is compiled) against the scalar forms,
   bit for bit: t and dt, the plane's refusal, and the point check's verdict
   on t moved to either side of its margin, so that both verdicts occur.
   Triangles and rays over 2^-40..2^40 in this precision, a sixth of the
   directions along an edge (in the plane, rounded) and a sixth almost. */
static void check_hit_avx(void)
{
#if defined(RTRI_TEST_CONTRACTED)
    /* gcc fuses the two forms' products differently: their bits differ
       (the BVH and the batch still agree, one finish serves both) */
    printf("  hit path on lanes: contracted build, no bitwise comparison: skipped\n");
#elif !defined(RTRI_NO_SIMD) && (defined(__AVX512F__) || defined(__AVX2__))
    /* (the header's condition for RTRI__HIT_AVX, which it undefines) */
    rtri_test_rng g = {77};
    long same_t = 0, refused = 0, near_in = 0, near_out = 0, differ = 0;
    int n;
    for (n = 0; n < 200000; n++) {
        real c[15];
        double dc[15], t = 0, dt = 0, ta = 0, dta = 0, tt;
        int k, ok, oka, j;
        wtray_t r;
        __m256d lane[5]; /* v0, v1, v2, org, dir */
        double scale = ldexp(1.0, (int)(rtri_test_next(&g) % 81) - 40);
        for (k = 0; k < 15; k++) c[k] = (real)(scale * (2 * rtri_test_uniform(&g) - 1));
        if (n % 3 == 0) {
            /* dir along the edge v0 -> v1 (rounded; every sixth), or almost:
               in or almost in the plane */
            double wobble = n % 6 ? scale * 1e-7 : 0;
            for (k = 0; k < 3; k++)
                c[12 + k] = (real)((double)c[3 + k] - (double)c[k] + wobble * (2 * rtri_test_uniform(&g) - 1));
        }
        for (k = 0; k < 15; k++) dc[k] = (double)c[k];
        r.ox = c[9];
        r.oy = c[10];
        r.oz = c[11];
        r.dk[0] = dc[12];
        r.dk[1] = dc[13];
        r.dk[2] = dc[14];
        for (k = 0; k < 5; k++) lane[k] = rtri__lanes3(dc[3 * k], dc[3 * k + 1], dc[3 * k + 2]);
        ok = rtri__plane_t(dc[0], dc[1], dc[2], dc[3], dc[4], dc[5], dc[6], dc[7], dc[8], dc[9], dc[10],
                           dc[11], dc[12], dc[13], dc[14], &t, &dt);
        oka = rtri__plane_t_avx(lane[0], lane[1], lane[2], lane[3], lane[4], &ta, &dta);
        if (ok != oka || (ok && (memcmp(&t, &ta, sizeof t) != 0 || memcmp(&dt, &dta, sizeof dt) != 0))) {
            differ++;
            continue;
        }
        if (!ok) {
            refused++;
            continue;
        }
        same_t++;
        /* t, and t moved so that org + t dir leaves the triangle's box by
           about 2^-j of the box's size, on both sides */
        for (j = -1; j < 12; j++) {
            int vs, vv;
            tt = j < 0 ? t : t * (1 + ldexp(j % 2 ? 1.0 : -1.0, -j));
            vs = P(rtri__wt_near)(&r, c[0], c[1], c[2], c[3], c[4], c[5], c[6], c[7], c[8], tt, dt);
            vv = rtri__wt_near_avx(lane[0], lane[1], lane[2], lane[3], lane[4], tt, dt, 16.0 * UNIT_ROUNDOFF);
            if (vs != vv) differ++;
            if (vs) near_in++;
            else near_out++;
        }
    }
    CHECK(differ == 0, "hit path on lanes: %ld results differ from the scalar forms", differ);
    CHECK(same_t > 100000 && refused > 0 && near_in > 100000 && near_out > 100000,
          "hit path on lanes: every case occurs (t %ld, refused %ld, near %ld in, %ld out)", same_t,
          refused, near_in, near_out);
    printf("  hit path on lanes: %ld planes, %ld refused, point check %ld in / %ld out, %ld differ\n",
           same_t, refused, near_in, near_out, differ);
#else
    printf("  hit path on lanes: not compiled here (no AVX2 batch path): skipped\n");
#endif
}

/* the same input gives the same tree, bit for bit */
static void check_deterministic(const mesh *m)
{
    bvh_t a, b;
    int ea = P(rtri_bvh_build)(&a, m->pos, m->nverts, 0, m->idx, 0, m->ntris, 0);
    int eb = P(rtri_bvh_build)(&b, m->pos, m->nverts, 0, m->idx, 0, m->ntris, 0);
    CHECK(ea == 0 && eb == 0 && a.nnodes == b.nnodes && a.nleaves == b.nleaves &&
              memcmp(a.nodes, b.nodes, a.nnodes * sizeof *a.nodes) == 0 &&
              memcmp(a.leaves, b.leaves, a.nleaves * sizeof *a.leaves) == 0 &&
              memcmp(a.index, b.index, a.nleaves * sizeof a.leaves->v[0] / sizeof a.leaves->v[0][0] *
                                           sizeof *a.index) == 0,
          "%s: two builds give the same tree", m->name);
    printf("  %s: %zu triangles, %zu nodes, %zu leaves, %zu bytes (%.1f per triangle)\n", m->name,
           m->ntris, a.nnodes, a.nleaves, a.bytes, (double)a.bytes / (double)(m->ntris ? m->ntris : 1));
    P(rtri_bvh_free)(&a);
    P(rtri_bvh_free)(&b);
}

#if defined(RTRI_TEST_THREADS)
typedef struct job {
    const bvh_t *bvh;
    const ray_t *rays;
    size_t n;
    size_t *index; /* answers: triangle index, or (size_t)-1 for a miss */
    real *t;
} job;

static void *run_job(void *arg)
{
    job *j = (job *)arg;
    size_t i;
    for (i = 0; i < j->n; i++) {
        hit_t h;
        size_t idx = (size_t)-1;
        j->t[i] = P(rtri_bvh_intersect)(j->bvh, j->rays + i, 0, &h, &idx) ? h.t : (real)-1;
        j->index[i] = idx;
    }
    return 0;
}

/* four threads trace the same rays on one tree: the same answers as one */
static void check_threads(const mesh *m)
{
    enum { NT = 4, NR = 4000 };
    bvh_t bvh;
    ray_t *rays = (ray_t *)malloc(NR * sizeof *rays);
    size_t *idx = (size_t *)malloc((NT + 1) * NR * sizeof *idx);
    real *t = (real *)malloc((NT + 1) * NR * sizeof *t);
    pthread_t th[NT];
    job jobs[NT + 1];
    rtri_test_rng g;
    size_t i;
    int k, started = 0, same = 1;
    g.s = 4242;
    P(rtri_bvh_build)(&bvh, m->pos, m->nverts, 0, m->idx, 0, m->ntris, 0);
    for (i = 0; i < NR; i++) rays[i] = family_ray(m, RANDOM, i, &g);
    for (k = 0; k <= NT; k++) {
        jobs[k].bvh = &bvh;
        jobs[k].rays = rays;
        jobs[k].n = NR;
        jobs[k].index = idx + (size_t)k * NR;
        jobs[k].t = t + (size_t)k * NR;
    }
    run_job(&jobs[NT]); /* the reference, on this thread */
    for (k = 0; k < NT; k++) started += pthread_create(&th[k], NULL, run_job, &jobs[k]) == 0;
    CHECK(started == NT, "%d of %d threads started", started, NT);
    for (k = 0; k < started; k++) pthread_join(th[k], NULL);
    for (k = 0; k < started; k++)
        for (i = 0; i < NR; i++)
            same &= jobs[k].index[i] == jobs[NT].index[i] && same_bits(jobs[k].t[i], jobs[NT].t[i]);
    CHECK(same, "%s: %d threads on one tree give the single-thread answers", m->name, started);
    P(rtri_bvh_free)(&bvh);
    free(rays);
    free(idx);
    free(t);
}
#endif

/* the closest-hit traversal's next admissible t after a hit
   (rtri__bvh_next_up, on the bits) is nextafter(t, +inf) for every finite
   t: zeros, subnormals, negatives, the largest finite value */
static void check_next_up(void)
{
    const real big = sizeof(real) == 4 ? (real)FLT_MAX : (real)DBL_MAX;
    const real sub = sizeof(real) == 4 ? (real)(FLT_MIN / 8) : (real)(DBL_MIN / 8);
    real v[16];
    int n = 0, k, bad = 0;
    rtri_test_rng g;
    v[n++] = (real)0.0; v[n++] = (real)-0.0; v[n++] = sub; v[n++] = -sub;
    v[n++] = (real)1.0; v[n++] = (real)-1.0; v[n++] = big; v[n++] = -big;
    v[n++] = (real)(sizeof(real) == 4 ? FLT_MIN : DBL_MIN);
    v[n++] = -(real)(sizeof(real) == 4 ? FLT_MIN : DBL_MIN);
    for (k = 0; k < n; k++) {
        real a = P(rtri__bvh_next_up)(v[k]), b = (real)nextafter((double)v[k], HUGE_VAL);
        if (sizeof(real) == 4) b = (real)nextafterf((float)v[k], HUGE_VALF);
        bad += !same_bits(a, b);
    }
    g.s = 99;
    for (k = 0; k < 10000; k++) {
        real x = (real)((rtri_test_uniform(&g) - 0.5) * pow(2.0, (double)(int)(rtri_test_next(&g) % 200) - 100));
        real a = P(rtri__bvh_next_up)(x), b;
        if (sizeof(real) == 4) b = (real)nextafterf((float)x, HUGE_VALF);
        else b = (real)nextafter((double)x, HUGE_VAL);
        bad += !same_bits(a, b);
    }
    CHECK(bad == 0, "rtri__bvh_next_up differs from nextafter on %d values", bad);
}

/* The traversal's watertight frame (rtri__bvh_frame, built at a ray's first
   leaf from the box setup's division) has rtri__wt_setup's bits, field by
   field, and the box setup refuses a direction exactly when it has a NaN
   or infinite component or none nonzero (where rtri__wt_setup refuses a
   zero, NaN or infinite dominant one).  Directions with components of
   equal magnitude (the dominant axis's ties), zeros of both signs, NaN,
   infinities, subnormals and scales 2^-100 .. 2^100. */
static void check_frame(void)
{
    const real big = sizeof(real) == 4 ? (real)FLT_MAX : (real)DBL_MAX;
    const real sub = sizeof(real) == 4 ? (real)(FLT_MIN / 8) : (real)(DBL_MIN / 8);
    rtri_test_rng g = {4242};
    long accepted = 0, bad = 0, bad_verdict = 0;
    int n;
    for (n = 0; n < 200000; n++) {
        real c[6];
        ray_t ray;
        wtray_t want, got;
        bvh_ray_t br;
        int k, ok, finite = 1, nonzero = 0;
        double scale = ldexp(1.0, (int)(rtri_test_next(&g) % 201) - 100);
        for (k = 0; k < 6; k++) c[k] = (real)(scale * (2 * rtri_test_uniform(&g) - 1));
        for (k = 3; k < 6; k++) {
            switch (rtri_test_next(&g) % 12) {
            case 0: c[k] = (real)0.0; break;
            case 1: c[k] = (real)-0.0; break;
            case 2: c[k] = c[3 + (k - 2) % 3]; break;  /* a tie in magnitude */
            case 3: c[k] = -c[3 + (k - 2) % 3]; break; /* (before or after it) */
            case 4: c[k] = sub; break;
            case 5: if (n % 50 == 0) c[k] = (real)NAN; break;
            case 6: if (n % 50 == 1) c[k] = (rtri_test_next(&g) & 1) ? big * 2 : -big * 2; break;
            default: break;
            }
        }
        ray.org = P(rtri_vec3)(c[0], c[1], c[2]);
        ray.dir = P(rtri_vec3)(c[3], c[4], c[5]);
        ray.tmin = 0;
        ray.tmax = (real)HUGE_VAL;
        for (k = 3; k < 6; k++) {
            finite &= c[k] - c[k] == 0;
            nonzero |= c[k] != 0;
        }
        ok = P(rtri__bvh_ray_setup)(&br, 1, &ray);
        bad_verdict += ok != (finite && nonzero);
        if (!ok) continue;
        accepted++;
        memset(&want, 0, sizeof want);
        memset(&got, 0, sizeof got);
        bad_verdict += !P(rtri__wt_setup)(&want, &ray);
        P(rtri__bvh_frame)(&got, &ray, &br);
        bad += memcmp(&want, &got, sizeof want) != 0;
    }
    CHECK(bad_verdict == 0 && bad == 0 && accepted > 100000,
          "frame: %ld verdicts differ, %ld of %ld frames differ from rtri__wt_setup", bad_verdict, bad, accepted);
}

int main(void)
{
    rtri_mesh gm;
    mesh sphere, torus, box, grid, copies, twice, huge, tiny, spot;
#if !defined(RTRI_TEST_PRECISION_f)
    mesh vast, minute;
#endif
    int have_spot = 0;
    printf("test_bvh (%s)\n", PRECISION);
    check_small_and_bad_input();
    check_grazing_sliver();
    check_hit_avx();
    check_next_up();
    check_frame();

    rtri_gen_icosphere(&gm, 3);
    sphere = mesh_from(&gm, "icosphere(3)");
    rtri_mesh_free(&gm);
    rtri_gen_torus(&gm, 48, 24, 1.0, 0.35);
    torus = mesh_from(&gm, "torus");
    rtri_mesh_free(&gm);
    rtri_gen_box(&gm);
    box = mesh_from(&gm, "box");
    rtri_mesh_free(&gm);
    grid = flat_grid(24);
    copies = repeated(&box, 40, "box x40 (equal t)");
    twice = repeated(&sphere, 2, "icosphere twice (duplicates)");
    huge = scaled(&sphere, 1e30, "icosphere x1e30");
    tiny = scaled(&sphere, 1e-30, "icosphere x1e-30");
#if !defined(RTRI_TEST_PRECISION_f)
    /* beyond the scale rescue's exponent range (+-128): the scalar test
       reruns such a triangle on the scene scaled by a power of two, and the
       leaf's plane test must leave those lanes to it */
    vast = scaled(&sphere, 1e150, "icosphere x1e150");
    minute = scaled(&sphere, 1e-150, "icosphere x1e-150");
#endif
#if defined(RTRI_TEST_SPOT)
    if (rtri_mesh_load(&gm, RTRI_TEST_SPOT)) {
        spot = mesh_from(&gm, "spot");
        have_spot = 1;
    }
    rtri_mesh_free(&gm);
    CHECK(have_spot, "spot (%s) loads", RTRI_TEST_SPOT);
#endif

    check_mesh(&sphere, 500, 1);
    check_mesh(&torus, 500, 2);
    check_mesh(&box, 500, 3);
    check_mesh(&grid, 500, 4);
    check_mesh(&copies, 200, 5);
    check_mesh(&twice, 300, 6);
    check_mesh(&huge, 300, 7);
    check_mesh(&tiny, 300, 8);
#if !defined(RTRI_TEST_PRECISION_f)
    check_mesh(&vast, 300, 15);
    check_mesh(&minute, 300, 16);
#endif
    if (have_spot) check_mesh(&spot, 500, 9);

    check_leaks(&sphere, 20000, 11);
    check_leaks(&torus, 20000, 12);
    check_leaks(&box, 20000, 13);
    if (have_spot) check_leaks(&spot, 20000, 14);

    check_deterministic(&torus);
    if (have_spot) check_deterministic(&spot);
    check_refit(&sphere, 1, 150, 21);
    check_refit(&torus, 1, 150, 22);
    check_refit(&grid, 0, 100, 23);
    if (have_spot) check_refit(&spot, 1, 150, 24);
#if defined(RTRI_TEST_THREADS)
    check_threads(&torus);
#endif
    mesh_free(&sphere);
    mesh_free(&torus);
    mesh_free(&box);
    mesh_free(&grid);
    mesh_free(&copies);
    mesh_free(&twice);
    mesh_free(&huge);
    mesh_free(&tiny);
#if !defined(RTRI_TEST_PRECISION_f)
    mesh_free(&vast);
    mesh_free(&minute);
#endif
    if (have_spot) mesh_free(&spot);
    return rtri_test_summary("test_bvh");
}
