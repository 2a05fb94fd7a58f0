/* tools/gen_mesh.h - closed triangle meshes generated from code, for rtri's
   tests, bench and docs (not part of the library; C99 and C++).  They need
   no file, so every program that uses them runs on a fresh clone.

   Every generator fills an rtri_mesh (tools/mesh.h: pos = 3 doubles per
   vertex, tri = 3 indices per triangle), returns 1, or returns 0 with
   m->error set and every pointer NULL.  Free with rtri_mesh_free.  All are
   deterministic (the same arguments give the same bytes on every platform:
   only +, -, *, /, sqrt and a fixed table are used for positions, no sin or
   cos from the C library), every triangle is wound so that
   (v1 - v0) x (v2 - v0) points out of the enclosed volume, and every edge
   is shared by exactly two triangles, in opposite directions.

     int rtri_gen_icosphere(rtri_mesh *m, int subdivisions);
       The icosahedron, each triangle split into 4 per subdivision, vertices
       on the unit sphere: 20 * 4^s triangles (s = 0 ... 10), genus 0.
     int rtri_gen_torus(rtri_mesh *m, int major_segments, int minor_segments,
                        double R, double r);
       A torus around the z axis: tube radius r, centre circle radius R
       (0 < r < R), major_segments x minor_segments quads (each >= 3), two
       triangles each: genus 1.
     int rtri_gen_box(rtri_mesh *m);
       The axis-aligned unit box [0,1]^3: 8 vertices with integer
       coordinates, 12 triangles.
     int rtri_gen_noisy_sphere(rtri_mesh *m, size_t target_triangles,
                               unsigned seed);
       A latitude-longitude sphere with 2 M (N - 1) triangles (N stacks,
       M = 2 N slices, chosen so the count is the closest to
       target_triangles; at least 48), each vertex moved along its radius by
       a smooth seeded bump field (radius 0.8 ... 1.2): star-shaped, so
       closed and never self-intersecting; genus 0.  For scale tests of
       1-2 million triangles.

     int rtri_mesh_closed(const rtri_mesh *m, char *why, size_t why_size);
       1 when every edge is shared by exactly two triangles in opposite
       directions (closed and consistently oriented), no triangle repeats a
       vertex and every index is in range; otherwise 0 and a sentence in why.
*/
#ifndef RTRI_TOOLS_GEN_MESH_H
#define RTRI_TOOLS_GEN_MESH_H

#include "mesh.h"

/* ---- internals ---- */

/* frees what was allocated and reports; returns 0 */
static inline int rtri_gen__oom(rtri_mesh *m, const char *what)
{
    rtri_mesh_free(m);
    rtri_mesh__err(m, "%s: out of memory", what);
    return 0;
}


static inline int rtri_gen__alloc(rtri_mesh *m, size_t nverts, size_t ntris, const char *what)
{
    m->pos = NULL;
    m->tri = NULL;
    m->nverts = m->ntris = 0;
    m->error[0] = '\0';
    if (nverts > (size_t)UINT32_MAX || nverts > SIZE_MAX / (3 * sizeof(double)) ||
        ntris > SIZE_MAX / (3 * sizeof(uint32_t))) {
        rtri_mesh__err(m, "%s: too many vertices or triangles", what);
        return 0;
    }
    m->pos = (double *)malloc((nverts ? nverts : 1) * 3 * sizeof(double));
    m->tri = (uint32_t *)malloc((ntris ? ntris : 1) * 3 * sizeof(uint32_t));
    if (!m->pos || !m->tri) return rtri_gen__oom(m, what);
    m->nverts = nverts;
    m->ntris = ntris;
    return 1;
}

static inline void rtri_gen__tri(uint32_t *t, size_t i, size_t a, size_t b, size_t c)
{
    t[3 * i] = (uint32_t)a;
    t[3 * i + 1] = (uint32_t)b;
    t[3 * i + 2] = (uint32_t)c;
}

/* cos and sin of 2 pi k / n for k = 0 ... n-1, by doubling and rotation from
   exact starting values (a recurrence, so the bits do not depend on the C
   library's sin and cos): c[k], s[k] */
static inline void rtri_gen__circle(double *c, double *s, size_t n)
{
    size_t k;
    double ca = 1, sa = 0; /* cos, sin of 2 pi / n */
    {
        /* 2 pi / n as a sum of 2 pi / 2^j over the set bits j of 1/n in
           binary; each 2 pi / 2^(j+1) from 2 pi / 2^j by the half-angle
           formulas (sqrt only) */
        double cj = -1, sj = 0; /* angle pi = 2 pi / 2 */
        double f = 1.0 / (double)n;
        int j;
        for (j = 1; j <= 60; j++) {
            if (f >= 0.5) {
                double nc = ca * cj - sa * sj, ns = sa * cj + ca * sj;
                ca = nc;
                sa = ns;
                f -= 0.5;
            }
            f *= 2;
            /* halve the angle (2 pi / 2^j -> 2 pi / 2^(j+1)); sin > 0 */
            sj = sqrt((1 - cj) * 0.5);
            cj = sqrt((1 + cj) * 0.5);
        }
    }
    c[0] = 1;
    s[0] = 0;
    for (k = 1; k < n; k++) {
        /* direct products from the nearest power-of-two step keep the error
           growing like log n, not n: k = 2 h or 2 h + 1 */
        size_t h = k / 2;
        double c2 = c[h] * c[h] - s[h] * s[h], s2 = 2 * s[h] * c[h];
        if (k % 2) {
            c[k] = c2 * ca - s2 * sa;
            s[k] = s2 * ca + c2 * sa;
        } else {
            c[k] = c2;
            s[k] = s2;
        }
    }
}

/* ---- generators ---- */

static inline int rtri_gen_box(rtri_mesh *m)
{
    /* vertex k = (k & 1, (k >> 1) & 1, (k >> 2) & 1) */
    static const unsigned char f[12][3] = {
        {0, 2, 1}, {1, 2, 3}, /* z = 0, normal -z */
        {4, 5, 6}, {5, 7, 6}, /* z = 1, +z */
        {0, 1, 4}, {1, 5, 4}, /* y = 0, -y */
        {2, 6, 3}, {3, 6, 7}, /* y = 1, +y */
        {0, 4, 2}, {2, 4, 6}, /* x = 0, -x */
        {1, 3, 5}, {3, 7, 5}, /* x = 1, +x */
    };
    size_t k;
    if (!rtri_gen__alloc(m, 8, 12, "box")) return 0;
    for (k = 0; k < 8; k++) {
        m->pos[3 * k] = (double)(k & 1);
        m->pos[3 * k + 1] = (double)((k >> 1) & 1);
        m->pos[3 * k + 2] = (double)((k >> 2) & 1);
    }
    for (k = 0; k < 12; k++) rtri_gen__tri(m->tri, k, f[k][0], f[k][1], f[k][2]);
    return 1;
}

static inline int rtri_gen_icosphere(rtri_mesh *m, int subdivisions)
{
    static const unsigned char f0[20][3] = {
        {0, 11, 5}, {0, 5, 1}, {0, 1, 7}, {0, 7, 10}, {0, 10, 11}, {1, 5, 9}, {5, 11, 4},
        {11, 10, 2}, {10, 7, 6}, {7, 1, 8}, {3, 9, 4}, {3, 4, 2}, {3, 2, 6}, {3, 6, 8},
        {3, 8, 9}, {4, 9, 5}, {2, 4, 11}, {6, 2, 10}, {8, 6, 7}, {9, 8, 1}};
    double g = (1 + sqrt(5.0)) / 2; /* the golden rectangles (+-1, +-g, 0), cyclically */
    double v0[12][3] = {{-1, g, 0}, {1, g, 0}, {-1, -g, 0}, {1, -g, 0}, {0, -1, g}, {0, 1, g},
                        {0, -1, -g}, {0, 1, -g}, {g, 0, -1}, {g, 0, 1}, {-g, 0, -1}, {-g, 0, 1}};
    size_t nv, nt, maxv, maxt, l, i, cap = 1;
    uint64_t *hkey = NULL;
    uint32_t *hval = NULL, *tmp;
    if (subdivisions < 0 || subdivisions > 10) {
        m->pos = NULL; m->tri = NULL; m->nverts = m->ntris = 0;
        rtri_mesh__err(m, "icosphere: subdivisions %d outside 0 ... 10", subdivisions);
        return 0;
    }
    maxt = (size_t)20 << (2 * subdivisions);
    maxv = maxt / 2 + 2; /* Euler: V = F/2 + 2 */
    if (!rtri_gen__alloc(m, maxv, maxt, "icosphere")) return 0;
    for (i = 0; i < 12; i++) {
        double len = sqrt(v0[i][0] * v0[i][0] + v0[i][1] * v0[i][1] + v0[i][2] * v0[i][2]);
        int k;
        for (k = 0; k < 3; k++) m->pos[3 * i + (size_t)k] = v0[i][k] / len;
    }
    for (i = 0; i < 20; i++) rtri_gen__tri(m->tri, i, f0[i][0], f0[i][1], f0[i][2]);
    nv = 12;
    nt = 20;
    tmp = (uint32_t *)malloc(maxt * 3 * sizeof(uint32_t));
    while (cap < 2 * maxt) cap *= 2; /* edges of the last level: 3/2 F < cap */
    hkey = (uint64_t *)malloc(cap * sizeof(uint64_t));
    hval = (uint32_t *)malloc(cap * sizeof(uint32_t));
    if (!tmp || !hkey || !hval) {
        free(tmp); free(hkey); free(hval);
        return rtri_gen__oom(m, "icosphere");
    }
    for (l = 0; l < (size_t)subdivisions; l++) {
        size_t nt2 = 0;
        for (i = 0; i < cap; i++) hkey[i] = UINT64_MAX;
        for (i = 0; i < nt; i++) {
            uint32_t c[3], mid[3];
            int k;
            for (k = 0; k < 3; k++) c[k] = m->tri[3 * i + (size_t)k];
            for (k = 0; k < 3; k++) {
                uint32_t a = c[k], b = c[(k + 1) % 3], lo = a < b ? a : b, hi = a < b ? b : a;
                uint64_t key = ((uint64_t)lo << 32) | hi;
                size_t h = (size_t)((key * 0x9E3779B97F4A7C15ull) >> 20) & (cap - 1);
                while (hkey[h] != UINT64_MAX && hkey[h] != key) h = (h + 1) & (cap - 1);
                if (hkey[h] == UINT64_MAX) {
                    const double *pa = m->pos + 3 * (size_t)a, *pb = m->pos + 3 * (size_t)b;
                    double q[3], len;
                    int j;
                    for (j = 0; j < 3; j++) q[j] = pa[j] + pb[j];
                    len = sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2]);
                    for (j = 0; j < 3; j++) m->pos[3 * nv + (size_t)j] = q[j] / len;
                    hkey[h] = key;
                    hval[h] = (uint32_t)nv++;
                }
                mid[k] = hval[h];
            }
            /* corners keep their winding; the middle triangle too */
            rtri_gen__tri(tmp, nt2++, c[0], mid[0], mid[2]);
            rtri_gen__tri(tmp, nt2++, c[1], mid[1], mid[0]);
            rtri_gen__tri(tmp, nt2++, c[2], mid[2], mid[1]);
            rtri_gen__tri(tmp, nt2++, mid[0], mid[1], mid[2]);
        }
        memcpy(m->tri, tmp, nt2 * 3 * sizeof(uint32_t));
        nt = nt2;
    }
    free(tmp); free(hkey); free(hval);
    m->nverts = nv;
    m->ntris = nt;
    return 1;
}

static inline int rtri_gen_torus(rtri_mesh *m, int major_segments, int minor_segments, double R, double r)
{
    size_t M = (size_t)major_segments, N = (size_t)minor_segments, i, j, t = 0;
    double *cu, *su, *cv, *sv;
    if (major_segments < 3 || minor_segments < 3 || major_segments > 65536 || minor_segments > 65536 ||
        !(r > 0) || !(R > r) || !(R < 1e300)) {
        m->pos = NULL; m->tri = NULL; m->nverts = m->ntris = 0;
        rtri_mesh__err(m, "torus: needs segments 3 ... 65536 and 0 < r < R (got %d, %d, R %g, r %g)",
                       major_segments, minor_segments, R, r);
        return 0;
    }
    if (!rtri_gen__alloc(m, M * N, 2 * M * N, "torus")) return 0;
    cu = (double *)malloc((M + N) * 2 * sizeof(double));
    if (!cu) return rtri_gen__oom(m, "torus");
    su = cu + M;
    cv = su + M;
    sv = cv + N;
    rtri_gen__circle(cu, su, M);
    rtri_gen__circle(cv, sv, N);
    for (i = 0; i < M; i++)
        for (j = 0; j < N; j++) {
            double *p = m->pos + 3 * (i * N + j), w = R + r * cv[j];
            p[0] = w * cu[i];
            p[1] = w * su[i];
            p[2] = r * sv[j];
        }
    for (i = 0; i < M; i++)
        for (j = 0; j < N; j++) {
            size_t i1 = (i + 1) % M, j1 = (j + 1) % N;
            size_t a = i * N + j, b = i1 * N + j, c = i1 * N + j1, d = i * N + j1;
            /* u grows around z, v around the tube: (du x dv) points out */
            rtri_gen__tri(m->tri, t++, a, b, c);
            rtri_gen__tri(m->tri, t++, a, c, d);
        }
    free(cu);
    return 1;
}

/* splitmix64: the seeded bump field's directions */
static inline uint64_t rtri_gen__mix(uint64_t *s)
{
    uint64_t z = (*s += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
}

static inline int rtri_gen_noisy_sphere(rtri_mesh *m, size_t target_triangles, unsigned seed)
{
    /* 2 M (N - 1) = 4 N (N - 1) triangles for M = 2 N */
    size_t N = 4, M, nv, i, j, t = 0, k;
    double *cs, *ss, *cm, *sm, bump[16][4], asum = 0;
    uint64_t st = 0x6E6F697379ull ^ ((uint64_t)seed << 17);
    while (4 * (N + 1) * N <= target_triangles && N < 30000) N++;
    if (N > 4 && target_triangles - 4 * N * (N - 1) > 4 * (N + 1) * N - target_triangles) N++;
    M = 2 * N;
    nv = 2 + M * (N - 1);
    if (!rtri_gen__alloc(m, nv, 2 * M * (N - 1), "noisy sphere")) return 0;
    cs = (double *)malloc((2 * N + 2 * M) * sizeof(double));
    if (!cs) return rtri_gen__oom(m, "noisy sphere");
    ss = cs + N;
    cm = ss + N;
    sm = cm + M;
    /* polar angle pi j / N = 2 pi j / (2 N): the first half of a 2N circle */
    {
        double *c2 = (double *)malloc(4 * N * sizeof(double));
        if (!c2) {
            free(cs);
            return rtri_gen__oom(m, "noisy sphere");
        }
        rtri_gen__circle(c2, c2 + 2 * N, 2 * N);
        for (j = 0; j < N; j++) { cs[j] = c2[j]; ss[j] = c2[2 * N + j]; }
        free(c2);
    }
    rtri_gen__circle(cm, sm, M);
    /* 16 bumps: unit direction, amplitude; radius 1 + sum a exp-like falloff */
    for (k = 0; k < 16; k++) {
        double d[3], l;
        do {
            for (j = 0; j < 3; j++) d[j] = (double)(rtri_gen__mix(&st) >> 11) * (2.0 / 9007199254740992.0) - 1;
            l = sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
        } while (l > 1 || l < 0.1);
        for (j = 0; j < 3; j++) bump[k][j] = d[j] / l;
        bump[k][3] = (double)(rtri_gen__mix(&st) >> 11) * (2.0 / 9007199254740992.0) - 1;
        asum += fabs(bump[k][3]);
    }
    for (k = 0; k < 16; k++) bump[k][3] *= 0.2 / asum; /* |sum of bumps| <= 0.2 */
    for (i = 0; i < nv; i++) {
        double d[3], rad = 1;
        double *p = m->pos + 3 * i;
        if (i == 0) { d[0] = 0; d[1] = 0; d[2] = 1; }
        else if (i == nv - 1) { d[0] = 0; d[1] = 0; d[2] = -1; }
        else {
            size_t ring = (i - 1) / M + 1, s = (i - 1) % M; /* ring 1 ... N-1 */
            d[0] = ss[ring] * cm[s];
            d[1] = ss[ring] * sm[s];
            d[2] = cs[ring];
        }
        for (k = 0; k < 16; k++) {
            /* a smooth bump in [0, 1]: ((1 + cos angle) / 2)^4 */
            double c = d[0] * bump[k][0] + d[1] * bump[k][1] + d[2] * bump[k][2], w = (1 + c) * 0.5;
            w = w * w;
            rad += bump[k][3] * w * w;
        }
        for (j = 0; j < 3; j++) p[j] = rad * d[j];
    }
    /* north cap, bands, south cap; rings are counter-clockwise seen from +z */
    for (i = 0; i < M; i++) rtri_gen__tri(m->tri, t++, 0, 1 + i, 1 + (i + 1) % M);
    for (j = 1; j + 1 < N; j++)
        for (i = 0; i < M; i++) {
            size_t i1 = (i + 1) % M;
            size_t a = 1 + (j - 1) * M + i, b = 1 + (j - 1) * M + i1;
            size_t c = 1 + j * M + i, d = 1 + j * M + i1;
            rtri_gen__tri(m->tri, t++, a, c, d);
            rtri_gen__tri(m->tri, t++, a, d, b);
        }
    for (i = 0; i < M; i++) {
        size_t base = 1 + (N - 2) * M;
        rtri_gen__tri(m->tri, t++, nv - 1, base + (i + 1) % M, base + i);
    }
    free(cs);
    return 1;
}

/* ---- the closedness check ---- */

static inline int rtri_gen__cmp_u64(const void *a, const void *b)
{
    uint64_t x = *(const uint64_t *)a, y = *(const uint64_t *)b;
    return x < y ? -1 : x > y;
}

static inline int rtri_mesh_closed(const rtri_mesh *m, char *why, size_t why_size)
{
    size_t n = 3 * m->ntris, i;
    uint64_t *e;
    int ok = 1;
    if (why_size) why[0] = '\0';
    if (!m->ntris) {
        if (why_size) snprintf(why, why_size, "no triangles");
        return 0;
    }
    e = (uint64_t *)malloc(n * sizeof(uint64_t));
    if (!e) {
        if (why_size) snprintf(why, why_size, "out of memory");
        return 0;
    }
    for (i = 0; i < m->ntris && ok; i++) {
        int k;
        for (k = 0; k < 3; k++) {
            uint32_t a = m->tri[3 * i + (size_t)k], b = m->tri[3 * i + (size_t)(k + 1) % 3];
            if (a >= m->nverts || b >= m->nverts || a == b) {
                if (why_size)
                    snprintf(why, why_size, "triangle %zu: %s", i, a == b ? "repeats a vertex" : "index out of range");
                ok = 0;
                break;
            }
            e[3 * i + (size_t)k] = ((uint64_t)a << 32) | b;
        }
    }
    if (ok) {
        qsort(e, n, sizeof *e, rtri_gen__cmp_u64);
        for (i = 0; i < n && ok; i++) {
            uint64_t rev = (e[i] << 32) | (e[i] >> 32);
            if (i + 1 < n && e[i + 1] == e[i]) {
                if (why_size)
                    snprintf(why, why_size, "edge %u-%u is used twice in the same direction (inconsistent winding "
                             "or more than two triangles)", (unsigned)(e[i] >> 32), (unsigned)e[i]);
                ok = 0;
            } else if (!bsearch(&rev, e, n, sizeof *e, rtri_gen__cmp_u64)) {
                if (why_size)
                    snprintf(why, why_size, "edge %u-%u has no opposite half (a boundary or flipped triangle)",
                             (unsigned)(e[i] >> 32), (unsigned)e[i]);
                ok = 0;
            }
        }
    }
    free(e);
    return ok;
}

#endif /* RTRI_TOOLS_GEN_MESH_H */
