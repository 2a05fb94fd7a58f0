/* test_batch.c - the batch routines (one ray, many triangles) against the
   scalar routines run in a plain loop on the same triangles.  Compiled twice:
   RTRI_TEST_PRECISION_f (float) and _d (double), and again per code path
   (CMake adds -march=native and RTRI_NO_SIMD variants).

   The contract checked: for every ray and flag combination, the batch query
   returns exactly what the loop
       for (i = 0; i < n; i++) if (scalar(&ray, tri i, flags, &h)) { best = i; ray.tmax = h.t; }
   returns (with RTRI_ANY_HIT: the first i that hits): the same hit/miss, the
   same index and bitwise the same t, u, v, front.  On closed icospheres the
   watertight batch must not leak.  With RTRI_TEST_CONTRACTED (built with
   -ffp-contract=fast on an FMA target) only the watertight batch is held to
   that; differences of the other two are counted and printed.  Each build
   checks that rtri.h took the path CMake expects of its flags
   (RTRI_TEST_EXPECT_PATH against RTRI_BATCH_PATH), and on an explicit path
   (AVX2, NEON) compares its per-block lane masks with the portable ones. */
#include <float.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "rtri.h"
#include "rtri_test.h"
#if defined(RTRI_TEST_DATA_MESHES) && !defined(RTRI_TEST_MESH_DIR)
#define RTRI_TEST_MESH_DIR "" /* data/meshes only */
#endif
#ifdef RTRI_TEST_MESH_DIR
#include "tools/mesh.h" /* the project's OBJ/PLY loader; CMake defines the dirs */
#endif

#if defined(RTRI_TEST_PRECISION_f)
typedef float real;
#define R(name) rtri_##name##_f
#define RT(name) rtri_##name##f
#define PREC "float"
#else
typedef double real;
#define R(name) rtri_##name##_d
#define RT(name) rtri_##name##d
#define PREC "double"
#endif

/* rtri.h's explicit paths (rtri__simd_mask_*): AVX2 on x86-64, NEON on aarch64;
   written out here rather than read from the header, so that a header that
   fell back to the portable loops fails to compile this test */
#if (defined(__AVX512F__) || defined(__AVX2__) || (defined(__ARM_NEON) && defined(__aarch64__))) && !defined(RTRI_NO_SIMD)
#define HAVE_VMASK 1
#else
#define HAVE_VMASK 0
#endif

typedef RT(vec3) vec3;
typedef RT(ray) ray_t;
typedef RT(hit) hit_t;
typedef RT(batch) batch_t;

static rtri_test_rng rng = {20261214ull};
static double urand(void) { return rtri_test_uniform(&rng); }
static double srand1(void) { return 2.0 * urand() - 1.0; }
static vec3 V(double x, double y, double z) { return R(vec3)((real)x, (real)y, (real)z); }
static vec3 rand_dir(void)
{
    double x, y, z, n;
    do {
        x = srand1(); y = srand1(); z = srand1();
        n = x * x + y * y + z * z;
    } while (n > 1 || n < 1e-6);
    return V(x, y, z);
}

/* ---- a mesh: vertex array + index triples ---- */
typedef struct {
    real *v;     /* 3 per vertex */
    unsigned *f; /* 3 per triangle */
    size_t nv, nf;
} mesh_t;

static vec3 mesh_vert(const mesh_t *m, size_t i)
{
    return R(vec3)(m->v[3 * i], m->v[3 * i + 1], m->v[3 * i + 2]);
}

/* ---- the reference: the scalar routine in a loop ---- */
enum { M_MOLLER, M_PLANE, M_WATERTIGHT, NMETHODS };
static const char *method_name[NMETHODS] = {"moller", "plane", "watertight"};

typedef struct {
    int hit;
    size_t index;
    hit_t h;
} result_t;

static result_t scalar_loop(int method, const mesh_t *m, const ray_t *ray0, unsigned flags)
{
    result_t r;
    ray_t ray = *ray0;
    unsigned cull = flags & (RTRI_CULL_BACK | RTRI_CULL_FRONT);
    size_t i;
    memset(&r, 0, sizeof r);
    for (i = 0; i < m->nf; i++) {
        vec3 a = mesh_vert(m, m->f[3 * i]), b = mesh_vert(m, m->f[3 * i + 1]),
             c = mesh_vert(m, m->f[3 * i + 2]);
        hit_t h;
        int got;
        if (method == M_MOLLER) {
            got = R(moller)(&ray, a, b, c, cull, &h);
        } else if (method == M_PLANE) {
            RT(plane) p;
            R(plane_prepare)(&p, a, b, c);
            got = R(plane)(&ray, &p, cull, &h);
        } else {
            got = R(watertight)(&ray, a, b, c, cull, &h);
        }
        if (got) {
            r.hit = 1; r.index = i; r.h = h;
            if (flags & RTRI_ANY_HIT) break;
            ray.tmax = h.t;
        }
    }
    return r;
}

static int batch_query(int method, const batch_t *vs, const batch_t *ps, const ray_t *ray,
                       unsigned flags, hit_t *h, size_t *idx)
{
    if (method == M_MOLLER) return R(batch_moller)(vs, ray, flags, h, idx);
    if (method == M_PLANE) return R(batch_plane)(ps, ray, flags, h, idx);
    return R(batch_watertight)(vs, ray, flags, h, idx);
}

static const unsigned flag_sets[] = {0,
                                     RTRI_CULL_BACK,
                                     RTRI_CULL_FRONT,
                                     RTRI_ANY_HIT,
                                     RTRI_NO_UV,
                                     RTRI_ANY_HIT | RTRI_CULL_BACK,
                                     RTRI_NO_UV | RTRI_CULL_FRONT | RTRI_ANY_HIT};
#define NFLAGS (sizeof flag_sets / sizeof flag_sets[0])

static long n_compared, n_hits;
/* RTRI_TEST_SCALE (the RTRI_LONG_TESTS build: 20) multiplies the ray counts */
#ifndef RTRI_TEST_SCALE
#define RTRI_TEST_SCALE 1
#endif

#ifdef RTRI_TEST_CONTRACTED
static const int contracted = 1;
#else
static const int contracted = 0;
#endif
/* per method: answers differing from the scalar loop in hit/miss or index
   (verdict), or only in the bits of t, u, v (bits) */
static long n_verdict[NMETHODS], n_bits[NMETHODS];

/* the batch against the scalar loop, for every method and flag set */
static void compare_ray(const mesh_t *m, const batch_t *vs, const batch_t *ps, const ray_t *ray,
                        const char *what)
{
    int method;
    size_t fi;
    for (method = 0; method < NMETHODS; method++) {
        for (fi = 0; fi < NFLAGS; fi++) {
            unsigned flags = flag_sets[fi];
            result_t ref = scalar_loop(method, m, ray, flags);
            hit_t h;
            size_t idx = (size_t)-1;
            int got;
            memset(&h, 0xA5, sizeof h);
            got = batch_query(method, vs, ps, ray, flags, &h, &idx);
            n_compared++;
            n_hits += ref.hit;
            if (got != ref.hit || (got && idx != ref.index)) n_verdict[method]++;
            else if (got && (memcmp(&h.t, &ref.h.t, sizeof h.t) != 0 ||
                             (!(flags & RTRI_NO_UV) && (memcmp(&h.u, &ref.h.u, sizeof h.u) != 0 ||
                                                         memcmp(&h.v, &ref.h.v, sizeof h.v) != 0))))
                n_bits[method]++;
            /* built with contraction (RTRI_TEST_CONTRACTED), gcc and clang fuse
               the same Moller/plane source differently at different inlining
               sites, so only the watertight answers are required to match */
            if (contracted && method != M_WATERTIGHT) continue;
            CHECK(got == ref.hit, "%s %s flags %u: batch %d, scalar %d", what, method_name[method],
                  flags, got, ref.hit);
            if (got && ref.hit) {
                hit_t sentinel;
                memset(&sentinel, 0xA5, sizeof sentinel);
                CHECK(idx == ref.index, "%s %s flags %u: index %zu, scalar %zu", what,
                      method_name[method], flags, idx, ref.index);
                CHECK(memcmp(&h.t, &ref.h.t, sizeof h.t) == 0 && h.front == ref.h.front,
                      "%s %s flags %u: t %.9g front %d, scalar %.9g %d", what,
                      method_name[method], flags, (double)h.t, h.front, (double)ref.h.t,
                      ref.h.front);
                if (flags & RTRI_NO_UV)
                    CHECK(memcmp(&h.u, &sentinel.u, sizeof h.u) == 0 &&
                              memcmp(&h.v, &sentinel.v, sizeof h.v) == 0,
                          "%s %s: RTRI_NO_UV wrote u or v", what, method_name[method]);
                else
                    CHECK(memcmp(&h.u, &ref.h.u, sizeof h.u) == 0 &&
                              memcmp(&h.v, &ref.h.v, sizeof h.v) == 0,
                          "%s %s flags %u: u,v %.9g %.9g, scalar %.9g %.9g", what,
                          method_name[method], flags, (double)h.u, (double)h.v,
                          (double)ref.h.u, (double)ref.h.v);
            }
            if (!got) {
                hit_t sentinel;
                memset(&sentinel, 0xA5, sizeof sentinel);
                CHECK(memcmp(&h, &sentinel, sizeof h) == 0 && idx == (size_t)-1,
                      "%s %s: a miss wrote the hit or the index", what, method_name[method]);
            }
        }
    }
}

static int build_both(const mesh_t *m, batch_t *vs, batch_t *ps)
{
    int e1 = R(batch_build)(vs, RTRI_BATCH_VERTS, m->v, m->nv, 0, m->f, 0, m->nf, NULL, 0);
    int e2 = R(batch_build)(ps, RTRI_BATCH_PLANE, m->v, m->nv, 0, m->f, 0, m->nf, NULL, 0);
    CHECK(e1 == RTRI_BATCH_OK && e2 == RTRI_BATCH_OK, "build: %s / %s", rtri_batch_error(e1),
          rtri_batch_error(e2));
    return e1 == RTRI_BATCH_OK && e2 == RTRI_BATCH_OK;
}

static void mesh_free(mesh_t *m)
{
    free(m->v);
    free(m->f);
    m->v = NULL; m->f = NULL;
}

/* ---- random soups, including degenerate and non-finite triangles ---- */
static void random_soup(mesh_t *m, size_t nf, double scale, double offset)
{
    size_t i;
    m->nf = nf; m->nv = 3 * nf;
    m->v = (real *)malloc((3 * m->nv + 1) * sizeof(real));
    m->f = (unsigned *)malloc((3 * nf + 1) * sizeof(unsigned));
    for (i = 0; i < m->nv; i++) {
        size_t tri = i / 3;
        /* triangles of size ~scale/4 scattered over a box of size scale */
        double cx = offset + scale * srand1(), cy = offset + scale * srand1(), cz = offset + scale * srand1();
        (void)cx; (void)cy; (void)cz;
        if (i % 3 == 0) {
            m->v[3 * i] = (real)(offset + scale * srand1());
            m->v[3 * i + 1] = (real)(offset + scale * srand1());
            m->v[3 * i + 2] = (real)(offset + scale * srand1());
        } else {
            size_t a = i - i % 3;
            m->v[3 * i] = (real)(m->v[3 * a] + 0.5 * scale * srand1());
            m->v[3 * i + 1] = (real)(m->v[3 * a + 1] + 0.5 * scale * srand1());
            m->v[3 * i + 2] = (real)(m->v[3 * a + 2] + 0.5 * scale * srand1());
        }
        (void)tri;
    }
    for (i = 0; i < 3 * nf; i++) m->f[i] = (unsigned)i;
    /* a few bad triangles: repeated vertex, collinear, NaN, infinity */
    if (nf > 10) {
        memcpy(&m->v[9 * 3 + 3], &m->v[9 * 3], 3 * sizeof(real));                /* v1 = v0 */
        for (i = 0; i < 3; i++)                                                    /* collinear */
            m->v[9 * 5 + 6 + i] = (real)(2.0 * m->v[9 * 5 + 3 + i] - m->v[9 * 5 + i]);
        m->v[9 * 7 + 4] = (real)NAN;
        m->v[9 * 8 + 2] = (real)INFINITY;
    }
}

/* a point on triangle i: at a vertex, on an edge, or inside */
static vec3 aim_point(const mesh_t *m, size_t i, int kind)
{
    vec3 a = mesh_vert(m, m->f[3 * i]), b = mesh_vert(m, m->f[3 * i + 1]),
         c = mesh_vert(m, m->f[3 * i + 2]);
    double s = urand(), w0, w1, w2;
    if (kind == 0) { w0 = 1; w1 = 0; w2 = 0; }                  /* vertex */
    else if (kind == 1) { w0 = s; w1 = 1 - s; w2 = 0; }         /* edge v0 v1 */
    else if (kind == 2) { w0 = 0; w1 = s; w2 = 1 - s; }         /* edge v1 v2 */
    else { w0 = urand(); w1 = (1 - w0) * urand(); w2 = 1 - w0 - w1; }
    return V(w0 * a.x + w1 * b.x + w2 * c.x, w0 * a.y + w1 * b.y + w2 * c.y,
             w0 * a.z + w1 * b.z + w2 * c.z);
}

static ray_t ray_towards(vec3 o, vec3 p)
{
    return R(ray)(o, V((double)p.x - o.x, (double)p.y - o.y, (double)p.z - o.z));
}

static void test_random_soups(void)
{
    static const size_t counts[] = {0, 1, 7, 8, 9, 15, 16, 17, 31, 200, 1000};
    static const double scales[][2] = {{1, 0}, {1e-3, 0}, {1e4, 3e4}, {1, 100}};
    size_t ci, si, j;
    char what[96];
    for (ci = 0; ci < sizeof counts / sizeof counts[0]; ci++) {
        for (si = 0; si < sizeof scales / sizeof scales[0]; si++) {
            mesh_t m;
            batch_t vs, ps;
            size_t nrays = (counts[ci] >= 1000 ? 36 : 24) * RTRI_TEST_SCALE;
            random_soup(&m, counts[ci], scales[si][0], scales[si][1]);
            if (build_both(&m, &vs, &ps)) {
                for (j = 0; j < nrays; j++) {
                    double sc = scales[si][0], of = scales[si][1];
                    vec3 o = V(of + 1.5 * sc * srand1(), of + 1.5 * sc * srand1(), of + 1.5 * sc * srand1());
                    ray_t ray;
                    if (m.nf && j % 2) ray = ray_towards(o, aim_point(&m, (size_t)(urand() * (double)m.nf), (int)(j / 2 % 4)));
                    else ray = R(ray)(o, rand_dir());
                    if (j % 5 == 3) { /* a random interval */
                        ray.tmin = (real)(0.3 * urand());
                        ray.tmax = (real)(0.5 + urand());
                    }
                    snprintf(what, sizeof what, "soup n=%zu scale %g ray %zu", counts[ci], sc, j);
                    compare_ray(&m, &vs, &ps, &ray, what);
                }
            }
            R(batch_free)(&vs);
            R(batch_free)(&ps);
            mesh_free(&m);
        }
    }
}

/* ---- icospheres: closed, indexed ---- */
typedef struct { unsigned a, b, mid; } edge_mid_t;

static unsigned midpoint(mesh_t *m, edge_mid_t *cache, size_t *ncache, unsigned a, unsigned b,
                         double *pos, double radius)
{
    size_t i;
    unsigned lo = a < b ? a : b, hi = a < b ? b : a, id;
    double x, y, z, n;
    for (i = 0; i < *ncache; i++)
        if (cache[i].a == lo && cache[i].b == hi) return cache[i].mid;
    id = (unsigned)m->nv++;
    x = pos[3 * a] + pos[3 * b]; y = pos[3 * a + 1] + pos[3 * b + 1]; z = pos[3 * a + 2] + pos[3 * b + 2];
    n = sqrt(x * x + y * y + z * z);
    pos[3 * id] = x / n * radius; pos[3 * id + 1] = y / n * radius; pos[3 * id + 2] = z / n * radius;
    cache[*ncache].a = lo; cache[*ncache].b = hi; cache[*ncache].mid = id;
    (*ncache)++;
    return id;
}

/* icosphere of radius r around c, subdivided 'level' times */
static void icosphere(mesh_t *m, int level, double r, vec3 c)
{
    static const unsigned ico_f[60] = {0, 11, 5, 0, 5, 1, 0, 1, 7, 0, 7, 10, 0, 10, 11,
                                       1, 5, 9, 5, 11, 4, 11, 10, 2, 10, 7, 6, 7, 1, 8,
                                       3, 9, 4, 3, 4, 2, 3, 2, 6, 3, 6, 8, 3, 8, 9,
                                       4, 9, 5, 2, 4, 11, 6, 2, 10, 8, 6, 7, 9, 8, 1};
    double g = (1 + sqrt(5.0)) / 2;
    double base[36] = {-1, g, 0, 1, g, 0, -1, -g, 0, 1, -g, 0, 0, -1, g, 0, 1, g,
                       0, -1, -g, 0, 1, -g, g, 0, -1, g, 0, 1, -g, 0, -1, -g, 0, 1};
    size_t maxf = 20, maxv, i;
    int l;
    double *pos;
    unsigned *f;
    for (l = 0; l < level; l++) maxf *= 4;
    maxv = maxf / 2 + 2;
    pos = (double *)malloc(3 * maxv * sizeof(double));
    f = (unsigned *)malloc(3 * maxf * sizeof(unsigned));
    for (i = 0; i < 12; i++) {
        double n = sqrt(base[3 * i] * base[3 * i] + base[3 * i + 1] * base[3 * i + 1] + base[3 * i + 2] * base[3 * i + 2]);
        pos[3 * i] = base[3 * i] / n * r; pos[3 * i + 1] = base[3 * i + 1] / n * r; pos[3 * i + 2] = base[3 * i + 2] / n * r;
    }
    memcpy(f, ico_f, sizeof ico_f);
    m->nv = 12; m->nf = 20;
    for (l = 0; l < level; l++) {
        size_t nf2 = 0, ncache = 0;
        unsigned *f2 = (unsigned *)malloc(3 * m->nf * 4 * sizeof(unsigned));
        edge_mid_t *cache = (edge_mid_t *)malloc(3 * m->nf * sizeof(edge_mid_t));
        for (i = 0; i < m->nf; i++) {
            unsigned a = f[3 * i], b = f[3 * i + 1], cc = f[3 * i + 2];
            unsigned ab = midpoint(m, cache, &ncache, a, b, pos, r);
            unsigned bc = midpoint(m, cache, &ncache, b, cc, pos, r);
            unsigned ca = midpoint(m, cache, &ncache, cc, a, pos, r);
            unsigned t[12];
            t[0] = a; t[1] = ab; t[2] = ca; t[3] = b; t[4] = bc; t[5] = ab;
            t[6] = cc; t[7] = ca; t[8] = bc; t[9] = ab; t[10] = bc; t[11] = ca;
            memcpy(f2 + 3 * nf2, t, sizeof t);
            nf2 += 4;
        }
        free(cache);
        memcpy(f, f2, 3 * nf2 * sizeof(unsigned));
        free(f2);
        m->nf = nf2;
    }
    m->v = (real *)malloc(3 * m->nv * sizeof(real));
    for (i = 0; i < m->nv; i++) {
        m->v[3 * i] = (real)(pos[3 * i] + c.x);
        m->v[3 * i + 1] = (real)(pos[3 * i + 1] + c.y);
        m->v[3 * i + 2] = (real)(pos[3 * i + 2] + c.z);
    }
    m->f = f;
    free(pos);
}

static void test_icospheres(void)
{
    static const struct { int level; double r, cx, cy, cz; } cases[] = {
        {1, 1, 0, 0, 0}, {2, 1e-3, 0.25, -0.5, 1}, {3, 1e3, 1e4, 2e4, -3e4}, {2, 7, -100, 50, 3}};
    size_t ci, j;
    char what[96];
    for (ci = 0; ci < sizeof cases / sizeof cases[0]; ci++) {
        mesh_t m;
        batch_t vs, ps;
        long leaks_wt = 0, leaks_moller = 0, rays = 0;
        double r = cases[ci].r;
        icosphere(&m, cases[ci].level, r, V(cases[ci].cx, cases[ci].cy, cases[ci].cz));
        if (!build_both(&m, &vs, &ps)) { mesh_free(&m); continue; }
        for (j = 0; j < 300 * RTRI_TEST_SCALE; j++) {
            /* an origin well inside (the inradius is > 0.79 r), aimed at a
               vertex, an edge or the interior of a random face */
            vec3 o = V(cases[ci].cx + 0.4 * r * srand1(), cases[ci].cy + 0.4 * r * srand1(),
                       cases[ci].cz + 0.4 * r * srand1());
            ray_t ray = ray_towards(o, aim_point(&m, (size_t)(urand() * (double)m.nf), (int)(j % 4)));
            hit_t h;
            size_t idx;
            rays++;
            if (!R(batch_watertight)(&vs, &ray, 0, &h, &idx)) leaks_wt++;
            if (!R(batch_moller)(&vs, &ray, 0, &h, &idx)) leaks_moller++;
            if (j % 8 == 0) {
                snprintf(what, sizeof what, "icosphere %zu ray %zu", ci, j);
                compare_ray(&m, &vs, &ps, &ray, what);
            }
        }
        CHECK(leaks_wt == 0, "icosphere %zu (%zu triangles): watertight batch leaked %ld of %ld rays",
              ci, m.nf, leaks_wt, rays);
        printf("icosphere level %d r %g (%zu triangles): %ld rays at vertices/edges/faces, "
               "leaks: watertight %ld, moller %ld\n",
               cases[ci].level, r, m.nf, rays, leaks_wt, leaks_moller);
        R(batch_free)(&vs);
        R(batch_free)(&ps);
        mesh_free(&m);
    }
}

/* ---- bad rays: a clean miss, output untouched ---- */
static void test_bad_rays(void)
{
    mesh_t m;
    batch_t vs, ps;
    size_t j;
    const real nan_ = (real)NAN, inf_ = (real)INFINITY;
    icosphere(&m, 1, 1, V(0, 0, 0));
    if (!build_both(&m, &vs, &ps)) { mesh_free(&m); return; }
    for (j = 0; j < 7; j++) {
        ray_t ray = R(ray)(V(0.1, 0.2, 0.3), V(0.3, -0.2, 1));
        int method;
        if (j == 0) ray.dir = V(0, 0, 0);
        if (j == 1) ray.dir.y = nan_;
        if (j == 2) ray.org.x = nan_;
        if (j == 3) ray.dir.z = inf_;
        if (j == 4) ray.org.z = -inf_;
        if (j == 5) ray.tmin = nan_;
        if (j == 6) ray.tmax = nan_;
        for (method = 0; method < NMETHODS; method++) {
            hit_t h, s;
            size_t idx = 12345;
            memset(&h, 0x5A, sizeof h);
            s = h;
            CHECK(batch_query(method, &vs, &ps, &ray, 0, &h, &idx) == 0 && idx == 12345 &&
                      memcmp(&h, &s, sizeof h) == 0,
                  "bad ray %zu, %s: not a clean miss", j, method_name[method]);
        }
        compare_ray(&m, &vs, &ps, &ray, "bad ray");
    }
    /* wrong layout for the query, NULL set: a miss */
    {
        ray_t ray = R(ray)(V(0, 0, 0), V(0, 0, 1));
        hit_t h;
        CHECK(R(batch_plane)(&vs, &ray, 0, &h, NULL) == 0, "plane query on a VERTS set hit");
        CHECK(R(batch_moller)(&ps, &ray, 0, &h, NULL) == 0, "moller query on a PLANE set hit");
        CHECK(R(batch_watertight)(&ps, &ray, 0, &h, NULL) == 0, "watertight query on a PLANE set hit");
        CHECK(R(batch_moller)(NULL, &ray, 0, &h, NULL) == 0, "NULL set hit");
        CHECK(R(batch_moller)(&vs, &ray, 0, &h, NULL) == 1, "the sanity ray missed the sphere");
    }
    R(batch_free)(&vs);
    R(batch_free)(&ps);
    mesh_free(&m);
}

/* ---- building: strides, caller memory, errors ---- */
static void test_build(void)
{
    mesh_t m;
    batch_t a, b, c;
    real *inter;
    unsigned *idx4;
    size_t i, need;
    unsigned char *mem;
    int e;
    icosphere(&m, 2, 2, V(1, 2, 3));
    /* interleaved vertices (position + 3 more values) and 4-wide index records */
    inter = (real *)malloc(6 * m.nv * sizeof(real));
    idx4 = (unsigned *)malloc(4 * m.nf * sizeof(unsigned));
    for (i = 0; i < m.nv; i++) {
        memcpy(inter + 6 * i, m.v + 3 * i, 3 * sizeof(real));
        inter[6 * i + 3] = inter[6 * i + 4] = inter[6 * i + 5] = (real)NAN;
    }
    for (i = 0; i < m.nf; i++) {
        memcpy(idx4 + 4 * i, m.f + 3 * i, 3 * sizeof(unsigned));
        idx4[4 * i + 3] = 0xFFFFFFFFu; /* must never be read as an index */
    }
    e = R(batch_build)(&a, RTRI_BATCH_VERTS, m.v, m.nv, 0, m.f, 0, m.nf, NULL, 0);
    CHECK(e == RTRI_BATCH_OK, "plain build: %s", rtri_batch_error(e));
    e = R(batch_build)(&b, RTRI_BATCH_VERTS, inter, m.nv, 6 * sizeof(real), idx4,
                       4 * sizeof(unsigned), m.nf, NULL, 0);
    CHECK(e == RTRI_BATCH_OK, "strided build: %s", rtri_batch_error(e));
    CHECK(a.nblocks == b.nblocks && a.count == m.nf, "block counts");
    CHECK(e == RTRI_BATCH_OK && memcmp(a.blocks, b.blocks, R(batch_bytes)(RTRI_BATCH_VERTS, m.nf) - 63) == 0,
          "strided and packed builds differ");
    CHECK(((size_t)a.blocks & 63) == 0, "blocks not 64-byte aligned");
    R(batch_free)(&b);

    /* caller memory: too small, exact, and misaligned start */
    need = R(batch_bytes)(RTRI_BATCH_VERTS, m.nf);
    printf("%s VERTS: %zu triangles need %zu bytes (%.1f per triangle); PLANE: %zu bytes\n", PREC,
           m.nf, need, (double)need / (double)m.nf, R(batch_bytes)(RTRI_BATCH_PLANE, m.nf));
    mem = (unsigned char *)malloc(need + 1);
    e = R(batch_build)(&b, RTRI_BATCH_VERTS, m.v, m.nv, 0, m.f, 0, m.nf, mem + 1, need - 1);
    CHECK(e == RTRI_BATCH_ESPACE && b.blocks == NULL, "too little memory accepted (%d)", e);
    e = R(batch_build)(&b, RTRI_BATCH_VERTS, m.v, m.nv, 0, m.f, 0, m.nf, mem + 1, need);
    CHECK(e == RTRI_BATCH_OK && b.alloc == NULL && ((size_t)b.blocks & 63) == 0,
          "caller memory build: %s", rtri_batch_error(e));
    CHECK(e == RTRI_BATCH_OK && memcmp(a.blocks, b.blocks, R(batch_bytes)(RTRI_BATCH_VERTS, m.nf) - 63) == 0,
          "caller-memory build differs");
    {
        ray_t ray = R(ray)(V(1.1, 2.2, 2.9), V(-0.3, 0.5, 0.7));
        hit_t h1, h2;
        size_t i1 = 0, i2 = 1;
        CHECK(R(batch_watertight)(&a, &ray, 0, &h1, &i1) == 1 &&
                  R(batch_watertight)(&b, &ray, 0, &h2, &i2) == 1 && i1 == i2 && h1.t == h2.t,
              "caller-memory set answers differently");
    }
    R(batch_free)(&b); /* owns nothing: must not free mem */
    free(mem);

    /* bad indices: reported with the triangle, nothing allocated */
    m.f[3 * 17 + 1] = (unsigned)m.nv;
    e = R(batch_build)(&c, RTRI_BATCH_PLANE, m.v, m.nv, 0, m.f, 0, m.nf, NULL, 0);
    CHECK(e == RTRI_BATCH_EINDEX && c.bad == 17 && c.blocks == NULL && c.alloc == NULL,
          "index = nverts: %d, bad %zu", e, c.bad);
    printf("expected error message: %s (triangle %zu)\n", rtri_batch_error(e), c.bad);
    m.f[3 * 17 + 1] = 0xFFFFFFFFu;
    e = R(batch_build)(&c, RTRI_BATCH_VERTS, m.v, m.nv, 0, m.f, 0, m.nf, NULL, 0);
    CHECK(e == RTRI_BATCH_EINDEX && c.bad == 17, "index 2^32-1: %d", e);
    m.f[3 * 17 + 1] = 0;
    /* soup with too few vertices */
    e = R(batch_build)(&c, RTRI_BATCH_VERTS, m.v, 3 * 5 - 1, 0, NULL, 0, 5, NULL, 0);
    CHECK(e == RTRI_BATCH_EINDEX && c.bad == 4, "soup too short: %d bad %zu", e, c.bad);
    /* bad arguments */
    CHECK(R(batch_build)(NULL, RTRI_BATCH_VERTS, m.v, m.nv, 0, m.f, 0, m.nf, NULL, 0) == RTRI_BATCH_EARG, "NULL set");
    CHECK(R(batch_build)(&c, 7u, m.v, m.nv, 0, m.f, 0, m.nf, NULL, 0) == RTRI_BATCH_EARG, "bad kind");
    CHECK(R(batch_build)(&c, RTRI_BATCH_VERTS, NULL, m.nv, 0, m.f, 0, m.nf, NULL, 0) == RTRI_BATCH_EARG, "NULL verts");
    CHECK(R(batch_build)(&c, RTRI_BATCH_VERTS, m.v, m.nv, 2 * sizeof(real), m.f, 0, m.nf, NULL, 0) == RTRI_BATCH_EARG, "short stride");
    CHECK(R(batch_build)(&c, RTRI_BATCH_VERTS, m.v, m.nv, 3 * sizeof(real) + 1, m.f, 0, m.nf, NULL, 0) == RTRI_BATCH_EARG, "odd stride");
    CHECK(R(batch_build)(&c, RTRI_BATCH_VERTS, m.v, m.nv, 0, m.f, 5, m.nf, NULL, 0) == RTRI_BATCH_EARG, "short index stride");
    CHECK(R(batch_build)(&c, RTRI_BATCH_VERTS, m.v, m.nv, 0, m.f, 0, (size_t)-1 / 2, NULL, 0) != RTRI_BATCH_OK, "size overflow");
    CHECK(R(batch_bytes)(RTRI_BATCH_VERTS, (size_t)-1) == 0, "bytes overflow not reported");
    CHECK(strlen(rtri_batch_error(RTRI_BATCH_ENOMEM)) > 0 && strlen(rtri_batch_error(99)) > 0, "messages");
    /* empty set: every query misses */
    e = R(batch_build)(&c, RTRI_BATCH_VERTS, NULL, 0, 0, NULL, 0, 0, NULL, 0);
    CHECK(e == RTRI_BATCH_OK && c.count == 0, "empty build: %d", e);
    {
        ray_t ray = R(ray)(V(0, 0, 0), V(0, 0, 1));
        hit_t h;
        CHECK(R(batch_watertight)(&c, &ray, 0, &h, NULL) == 0, "empty set hit");
    }
    R(batch_free)(&c);
    R(batch_free)(&a);
    free(inter);
    free(idx4);
    mesh_free(&m);
}

/* ---- the watertight lane filter itself: never drops a scalar hit ----
   Rays aimed at an edge make its edge function tiny, where the lanes' T
   arithmetic can get the sign wrong; the derived bound must keep every
   triangle the scalar test accepts.  Both forms are checked (portable and,
   when compiled in, AVX2 or NEON), and the test counts how often the bound was
   what saved the hit, to show the data reaches that case (it does in the
   FMA-contracted build; see below). */
/* does this build fuse a*b - c into an FMA?  With a = 1 + 2^-h (h = 12 for
   float, 27 for double), a*a - (1 + 2^(1-h)) is 2^-2h fused and 0 rounded.
   gcc fuses only when optimizing. */
static volatile double fuse_e = sizeof(real) == 4 ? 1.0 / 4096 : 1.0 / 134217728;
static int fuses(void)
{
    real a = (real)(1 + fuse_e), c = (real)(1 + 2 * fuse_e);
    return a * a - c != 0;
}

static void test_wt_filter(void)
{
    enum { N = 20000 * RTRI_TEST_SCALE };
    long scalar_hits = 0, saved = 0, i;
    RT(batch) set;
    unsigned char mem[4096];
    for (i = 0; i < N; i++) {
        double sp = urand(), sc = i % 3 == 0 ? 1e-3 : (i % 3 == 1 ? 1.0 : 1e4);
        real xyz[9];
        vec3 v0, v1, p, o;
        ray_t ray;
        RT(_wtray) r;
        hit_t h;
        int k, hit_s;
        unsigned mp;
        for (k = 0; k < 9; k++) xyz[k] = (real)(sc * urand());
        v0 = R(vec3)(xyz[0], xyz[1], xyz[2]);
        v1 = R(vec3)(xyz[3], xyz[4], xyz[5]);
        p = V(sp * v0.x + (1 - sp) * v1.x, sp * v0.y + (1 - sp) * v1.y, sp * v0.z + (1 - sp) * v1.z);
        o = V(sc * (urand() - 2), sc * (urand() - 2), sc * (urand() - 2));
        ray = ray_towards(o, p);
        if (R(batch_build)(&set, RTRI_BATCH_VERTS, xyz, 3, 0, NULL, 0, 1, mem, sizeof mem) != RTRI_BATCH_OK ||
            !R(_wt_setup)(&r, &ray))
            continue;
        ray.tmin = -ray.tmax; /* the filter ignores t: look at the edges only */
        hit_s = R(_wt_test)(&r, &ray, v0, v1, R(vec3)(xyz[6], xyz[7], xyz[8]), 0, &h);
        {
            size_t w = 64 / sizeof(real); /* lanes per block: one 64-byte line per coordinate */
            size_t ox = (size_t)r.kx * w, oy = (size_t)r.ky * w, oz = (size_t)r.kz * w;
            mp = R(_portable_mask_wt)(set.blocks, &r, ox, oy, oz);
#if HAVE_VMASK
            /* both filters are conservative; they need not agree elsewhere */
            if (hit_s)
                CHECK(R(_simd_mask_wt)(set.blocks, &r, ox, oy, oz) & 1u,
                      "the %s watertight filter dropped a scalar hit (ray %ld)", RTRI_BATCH_PATH, i);
#endif
        }
        if (hit_s) {
            /* the same edges in plain T arithmetic, without the bound */
            real a[3], b[3], c[3], x[3], y[3], e[3];
            const real *q[3] = {xyz, xyz + 3, xyz + 6};
            for (k = 0; k < 3; k++) {
                a[k] = q[k][r.kx] - r.ox; b[k] = q[k][r.ky] - r.oy; c[k] = q[k][r.kz] - r.oz;
                x[k] = a[k] - r.sx * c[k]; y[k] = b[k] - r.sy * c[k];
            }
            e[0] = x[2] * y[1] - y[2] * x[1];
            e[1] = x[0] * y[2] - y[0] * x[2];
            e[2] = x[1] * y[0] - y[1] * x[0];
            scalar_hits++;
            if ((e[0] > 0 || e[1] > 0 || e[2] > 0) && (e[0] < 0 || e[1] < 0 || e[2] < 0)) saved++;
            CHECK(mp & 1u, "the portable watertight filter dropped a scalar hit (ray %ld)", i);
        }
    }
    printf("watertight filter: %ld edge-aimed scalar hits, %ld of them kept only by the bound\n",
           scalar_hits, saved);
    /* Without FMA contraction the plain edge never has the wrong strict sign
       (rounding is monotonic and the difference of two close products is
       exact), so the bound matters only where a*b - c*d is fused; the
       contracted build must reach that case. */
    if (contracted && fuses()) CHECK(saved > 0, "no test ray reached the case the bound exists for");
}

/* ---- the explicit path's lane masks against the portable ones ----
   Moller and plane: rtri__simd_mask_* and rtri__portable_mask_* evaluate the scalar
   routine's combined test with the same operations in the same order, so
   without contraction the two masks agree on every lane, whatever the data:
   NaN, infinities, products that overflow or underflow into subnormals, flat
   and zero triangles, rays aimed at vertices and edges (where u, v or u + v
   sit on their bounds), random intervals, all four cull modes.  (Contracted,
   the compiler may fuse each form differently: not compared then.)
   Watertight: the explicit filter keeps every lane of a block whose triangle
   the exact scalar test accepts (the filter ignores t, so the interval is
   (-inf, inf)).  Unlike the single-triangle test above, every lane of the
   block is used. */
#if HAVE_VMASK
static void test_lane_masks(void)
{
    enum { WMAX = 16 };
    const size_t w = 64 / sizeof(real); /* lanes per block: one 64-byte line per coordinate */
    /* scales: ordinary, tiny (products of differences underflow), huge (the
       triple products overflow); far from the origin */
    static const double scales[][2] = {{1, 0}, {1e-3, 0}, {1e4, 3e4}, {1, 100},
                                       {sizeof(real) == 4 ? 1e-19 : 1e-150, 0},
                                       {sizeof(real) == 4 ? 1e17 : 1e140, 0}};
    const long nblocks = 4000 * RTRI_TEST_SCALE;
    long bi, kept_moller = 0, kept_plane = 0, wt_hits = 0, special = 0, ndiff = 0;
    real xyz[9 * WMAX];
    /* one block of each kind, bytes as rtri_batch_bytes_* gives them */
    static unsigned char mv[9 * WMAX * sizeof(real) + 64], mp[12 * WMAX * sizeof(real) + 64];
    for (bi = 0; bi < nblocks; bi++) {
        const double sc = scales[bi % 6][0], of = scales[bi % 6][1];
        RT(batch) vs, ps;
        ray_t ray;
        RT(_wtray) r;
        size_t k, j, aim = (size_t)(urand() * (double)w);
        int cull, ev, ep;
        for (k = 0; k < w; k++) {
            double kind = urand();
            for (j = 0; j < 3; j++) {
                xyz[9 * k + 3 * j] = (real)(of + sc * srand1());
                xyz[9 * k + 3 * j + 1] = (real)(of + sc * srand1());
                xyz[9 * k + 3 * j + 2] = (real)(of + sc * srand1());
            }
            if (k == aim) continue; /* the aimed-at lane stays ordinary */
            if (kind < 0.04) xyz[9 * k + (size_t)(urand() * 9)] = (real)NAN;
            else if (kind < 0.08) xyz[9 * k + (size_t)(urand() * 9)] = (real)(urand() < 0.5 ? INFINITY : -INFINITY);
            else if (kind < 0.12) memcpy(&xyz[9 * k + 3], &xyz[9 * k], 3 * sizeof(real)); /* v1 = v0 */
            else if (kind < 0.15) memset(&xyz[9 * k], 0, 9 * sizeof(real)); /* a zero triangle */
            else if (kind < 0.20 && k > 0) /* a lane repeating the one before */
                memcpy(&xyz[9 * k], &xyz[9 * (k - 1)], 9 * sizeof(real));
            special += kind < 0.15;
        }
        ev = R(batch_build)(&vs, RTRI_BATCH_VERTS, xyz, 3 * w, 0, NULL, 0, w, mv, sizeof mv);
        ep = R(batch_build)(&ps, RTRI_BATCH_PLANE, xyz, 3 * w, 0, NULL, 0, w, mp, sizeof mp);
        CHECK(ev == RTRI_BATCH_OK && ep == RTRI_BATCH_OK, "block %ld: %s / %s", bi, rtri_batch_error(ev),
              rtri_batch_error(ep));
        if (ev != RTRI_BATCH_OK || ep != RTRI_BATCH_OK) continue;
        {
            /* from a box around the block, at a vertex, an edge point or an
               inside point of lane aim, or a random direction */
            const real *t = xyz + 9 * aim;
            double a = urand(), b = (1 - a) * urand(), wv[3];
            int kind = (int)(bi / 6 % 5);
            vec3 o = V(of + 2 * sc * srand1(), of + 2 * sc * srand1(), of + 2 * sc * srand1());
            if (kind == 0) { wv[0] = 1; wv[1] = 0; wv[2] = 0; }
            else if (kind == 1) { wv[0] = a; wv[1] = 1 - a; wv[2] = 0; }
            else if (kind == 2) { wv[0] = 0; wv[1] = a; wv[2] = 1 - a; }
            else { wv[0] = a; wv[1] = b; wv[2] = 1 - a - b; }
            if (kind == 4) ray = R(ray)(o, rand_dir());
            else ray = ray_towards(o, V(wv[0] * t[0] + wv[1] * t[3] + wv[2] * t[6],
                                        wv[0] * t[1] + wv[1] * t[4] + wv[2] * t[7],
                                        wv[0] * t[2] + wv[1] * t[5] + wv[2] * t[8]));
            if (bi % 7 == 3) { /* a random interval, which may cut the hits */
                ray.tmin = (real)(0.5 * urand());
                ray.tmax = (real)(0.5 + urand());
            }
            if (bi % 11 == 5) ray.dir.x = 0; /* an axis-parallel component */
        }
        for (cull = 0; cull < 4; cull++) {
            int cb = cull & 1, cf = cull >> 1;
            unsigned vm = R(_simd_mask_moller)(vs.blocks, &ray, cb, cf), pm = R(_portable_mask_moller)(vs.blocks, &ray, cb, cf);
            unsigned vp = R(_simd_mask_plane)(ps.blocks, &ray, cb, cf), pp = R(_portable_mask_plane)(ps.blocks, &ray, cb, cf);
            for (k = 0; k < w; k++) {
                kept_moller += (pm >> k) & 1u;
                kept_plane += (pp >> k) & 1u;
            }
            ndiff += (vm != pm) + (vp != pp);
            if (contracted) continue;
            CHECK(vm == pm, "block %ld cull %d: %s Moller mask %#x, portable %#x", bi, cull,
                  RTRI_BATCH_PATH, vm, pm);
            CHECK(vp == pp, "block %ld cull %d: %s plane mask %#x, portable %#x", bi, cull,
                  RTRI_BATCH_PATH, vp, pp);
        }
        if (R(_wt_setup)(&r, &ray)) {
            ray_t open = ray;
            size_t ox = (size_t)r.kx * w, oy = (size_t)r.ky * w, oz = (size_t)r.kz * w;
            unsigned vw = R(_simd_mask_wt)(vs.blocks, &r, ox, oy, oz);
            open.tmin = (real)-INFINITY;
            open.tmax = (real)INFINITY;
            for (k = 0; k < w; k++) {
                hit_t h;
                const real *t = xyz + 9 * k;
                if (!R(_wt_test)(&r, &open, V(t[0], t[1], t[2]), V(t[3], t[4], t[5]), V(t[6], t[7], t[8]), 0, &h))
                    continue;
                wt_hits++;
                CHECK((vw >> k) & 1u, "block %ld lane %zu: the %s watertight filter dropped a scalar hit", bi,
                      k, RTRI_BATCH_PATH);
            }
        }
    }
    printf("lane masks (%s vs portable): %ld blocks of %zu (%ld special lanes) x 4 cull modes; lanes kept: "
           "moller %ld, plane %ld; masks differing: %ld%s; watertight: %ld scalar hits\n",
           RTRI_BATCH_PATH, nblocks, w, special, kept_moller, kept_plane, ndiff,
           contracted ? " (contracted build: allowed)" : "", wt_hits);
    CHECK(kept_moller > 0 && kept_plane > 0 && wt_hits > 0, "the lane-mask test reached no hit");
}
#endif

/* ---- the closed real meshes: data/meshes (spot), then RTRI_MESH_DIR (skipped when absent) ---- */
#ifdef RTRI_TEST_MESH_DIR
static void test_real_meshes(void)
{
    static const char *names[] = {"spot.obj", "fandisk.obj"};
    size_t ni, i, j;
    char path[512], what[96]; /* < 600: tools/mesh.h formats the name into its messages */
    for (ni = 0; ni < sizeof names / sizeof names[0]; ni++) {
        rtri_mesh rm;
        mesh_t m;
        batch_t vs, ps;
        FILE *f;
        double lo[3] = {HUGE_VAL, HUGE_VAL, HUGE_VAL}, hi[3] = {-HUGE_VAL, -HUGE_VAL, -HUGE_VAL}, diag;
        long leaks_wt = 0, leaks_moller = 0, rays = 0;
        f = NULL;
#ifdef RTRI_TEST_DATA_MESHES
        snprintf(path, sizeof path, "%s/%s", RTRI_TEST_DATA_MESHES, names[ni]);
        f = fopen(path, "rb");
#endif
        if (!f && RTRI_TEST_MESH_DIR[0]) {
            snprintf(path, sizeof path, "%s/%s", RTRI_TEST_MESH_DIR, names[ni]);
            f = fopen(path, "rb");
        }
        if (!f) {
            printf("skipped: %s not found in data/meshes or RTRI_MESH_DIR\n", names[ni]);
            continue;
        }
        fclose(f);
        if (!rtri_mesh_load(&rm, path)) {
            CHECK(0, "loading %s: %s", path, rm.error);
            continue;
        }
        m.nv = rm.nverts; m.nf = rm.ntris;
        m.v = (real *)malloc(3 * m.nv * sizeof(real));
        m.f = (unsigned *)malloc(3 * m.nf * sizeof(unsigned));
        for (i = 0; i < 3 * m.nv; i++) {
            m.v[i] = (real)rm.pos[i];
            if (rm.pos[i] < lo[i % 3]) lo[i % 3] = rm.pos[i];
            if (rm.pos[i] > hi[i % 3]) hi[i % 3] = rm.pos[i];
        }
        for (i = 0; i < 3 * m.nf; i++) m.f[i] = (unsigned)rm.tri[i];
        rtri_mesh_free(&rm);
        diag = sqrt((hi[0] - lo[0]) * (hi[0] - lo[0]) + (hi[1] - lo[1]) * (hi[1] - lo[1]) +
                    (hi[2] - lo[2]) * (hi[2] - lo[2]));
        if (!build_both(&m, &vs, &ps)) { mesh_free(&m); continue; }
        /* A ray crossing the closed surface transversally must hit it.  It
           aims at a vertex, an edge point or an inside point of a random face,
           along minus the mean unit normal of the faces around that point
           (one face, the two faces of the edge, or the vertex's star), from a
           bounding-box diagonal away, and is used only when every one of
           those faces is front-facing to it: then the faces around the point
           cover it as seen along the ray, and a miss is a leak.  (Along a
           single face normal, a ray at a vertex of a 90-degree crease of
           fandisk skims the other wall and rightly misses.)  Any hit counts. */
        {
            size_t *start = (size_t *)calloc(m.nv + 1, sizeof(size_t)), *vf;
            double *fn = (double *)malloc(3 * m.nf * sizeof(double));
            for (i = 0; i < 3 * m.nf; i++) start[m.f[i] + 1]++;
            for (i = 0; i < m.nv; i++) start[i + 1] += start[i];
            vf = (size_t *)malloc(3 * m.nf * sizeof(size_t));
            {
                size_t *fill = (size_t *)malloc(m.nv * sizeof(size_t));
                memcpy(fill, start, m.nv * sizeof(size_t));
                for (i = 0; i < 3 * m.nf; i++) vf[fill[m.f[i]]++] = i / 3;
                free(fill);
            }
            for (i = 0; i < m.nf; i++) { /* unit normals, 0 for a zero-area face */
                vec3 a = mesh_vert(&m, m.f[3 * i]), b = mesh_vert(&m, m.f[3 * i + 1]),
                     c = mesh_vert(&m, m.f[3 * i + 2]);
                double e1[3] = {(double)b.x - a.x, (double)b.y - a.y, (double)b.z - a.z};
                double e2[3] = {(double)c.x - a.x, (double)c.y - a.y, (double)c.z - a.z};
                double n[3] = {e1[1] * e2[2] - e1[2] * e2[1], e1[2] * e2[0] - e1[0] * e2[2],
                               e1[0] * e2[1] - e1[1] * e2[0]};
                double nl = sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
                size_t k;
                for (k = 0; k < 3; k++) fn[3 * i + k] = nl > 0 ? n[k] / nl : 0;
            }
            for (j = 0; j < 600 * RTRI_TEST_SCALE; j++) {
                size_t fi = (size_t)(urand() * (double)m.nf), star[64], ns = 0, k, q;
                int kind = (int)(j % 4), ok = 1;
                vec3 p = aim_point(&m, fi, kind);
                double d[3] = {0, 0, 0}, dl;
                ray_t ray;
                hit_t h;
                size_t idx;
                if (kind == 3) {
                    star[ns++] = fi;
                } else {
                    /* faces holding the vertex (kind 0: v0) or both edge ends */
                    unsigned va = m.f[3 * fi + (kind == 2 ? 1 : 0)];
                    unsigned vb = kind == 0 ? va : m.f[3 * fi + (kind == 2 ? 2 : 1)];
                    for (q = start[va]; q < start[va + 1] && ns < 64; q++) {
                        size_t g = vf[q];
                        if (m.f[3 * g] == vb || m.f[3 * g + 1] == vb || m.f[3 * g + 2] == vb) star[ns++] = g;
                    }
                }
                for (q = 0; q < ns; q++)
                    for (k = 0; k < 3; k++) d[k] -= fn[3 * star[q] + k];
                dl = sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
                if (!(dl > 0)) continue;
                for (q = 0; q < ns; q++) /* every face of the star front-facing */
                    if (!(d[0] * fn[3 * star[q]] + d[1] * fn[3 * star[q] + 1] + d[2] * fn[3 * star[q] + 2] < 0))
                        ok = 0;
                if (!ok) continue;
                ray = R(ray)(V(p.x - diag * d[0] / dl, p.y - diag * d[1] / dl, p.z - diag * d[2] / dl),
                             V(d[0] / dl, d[1] / dl, d[2] / dl));
                rays++;
                if (!R(batch_watertight)(&vs, &ray, 0, &h, &idx)) leaks_wt++;
                if (!R(batch_moller)(&vs, &ray, 0, &h, &idx)) leaks_moller++;
                if (j % 60 == 0) {
                    snprintf(what, sizeof what, "%s ray %zu", names[ni], j);
                    compare_ray(&m, &vs, &ps, &ray, what);
                }
            }
            free(start); free(vf); free(fn);
        }
        CHECK(leaks_wt == 0 && rays > 400, "%s: the watertight batch leaked %ld of %ld rays",
              names[ni], leaks_wt, rays);
        printf("%s (%zu triangles, %s): %ld transversal rays through vertices/edges/faces, leaks: "
               "watertight %ld, moller %ld\n",
               names[ni], m.nf, PREC, rays, leaks_wt, leaks_moller);
        R(batch_free)(&vs);
        R(batch_free)(&ps);
        mesh_free(&m);
    }
}
#endif

int main(void)
{
    char name[64];
    test_build();
    test_bad_rays();
    test_random_soups();
    test_icospheres();
    test_wt_filter();
#if HAVE_VMASK
    test_lane_masks();
#endif
#ifdef RTRI_TEST_MESH_DIR
    test_real_meshes();
#else
    printf("skipped: real meshes (tools/mesh.h absent at configure time)\n");
#endif
    printf("%ld ray/method/flag comparisons with the scalar loop, %ld of them hits\n", n_compared, n_hits);
    {
        int mth;
        for (mth = 0; mth < NMETHODS; mth++)
            printf("  %-10s differing verdicts %ld, differing bits only %ld\n", method_name[mth],
                   n_verdict[mth], n_bits[mth]);
    }
#ifdef RTRI_TEST_EXPECT_PATH
    /* CMake's expectation from the target and flags (tests/batch/CMakeLists.txt) */
    CHECK(strcmp(RTRI_BATCH_PATH, RTRI_TEST_EXPECT_PATH) == 0,
          "rtri.h compiled the %s batch path, this build expects %s", RTRI_BATCH_PATH,
          RTRI_TEST_EXPECT_PATH);
#endif
    snprintf(name, sizeof name, "test_batch (%s, %s path)", PREC, RTRI_BATCH_PATH);
    return rtri_test_summary(name);
}
