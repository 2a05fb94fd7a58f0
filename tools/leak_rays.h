/* leak_rays.h - rays aimed at the vertices and edge points of a closed mesh,
   which a watertight intersector must not let through.  The one definition
   of those rays for rtri_accuracy's leak test (tests/accuracy/leaks.h), the
   BVH tests (tests/bvh/test_bvh.c) and rtri_bench's BVH section
   (bench/rays.h); each picks its targets and draws its edge points.  C99,
   libm only; not part of the library.

   The mesh: positions in the working precision (3 per vertex, as doubles;
   is_float: float values), 3 indices per triangle; triangles refer to
   shared vertices, so neighbours share them bit for bit.

   Targets: a vertex, or the point A + s (B - A) of an edge AB (A the lower
   vertex index; s in [0.05, 0.95], the point computed in the working
   precision, so within rounding of the edge).  n is the mean unit normal of
   the triangles around the target (the vertex's ring, the edge's two), L
   the mean length of the edges from the vertex (the edge's length); the
   ray comes from O = target + 2 L n, rounded, and has dir = target - O,
   rounded.  A target qualifies when every triangle around it faces O
   (dot(n_i, n) >= 0.25) and its neighbourhood is a disc (every edge at it
   used by exactly two triangles, in opposite directions).

   Why a hit is certain: seen from O, the triangles around a vertex (or the
   two triangles of an edge) all face O, so their projections from O cover a
   neighbourhood of the target's direction whose angular size is about the
   size of the triangles over 2 L; the ray's direction differs from the
   target's by a few roundings, far less.  So the exact ray crosses one of
   those triangles at t within a few roundings of 1: a ray that misses them
   all with tmax = 1.001 (hits "at or before the target") is a leak.

   API
     rtri_leak_mesh m;
     rtri_leak_init(&m, pos, nverts, tri, ntris, is_float)  0: out of memory
     rtri_leak_vertex(&m, v, target, org, dir)  1: the ray at vertex v;
         0: v is used by no triangle; -1: v does not qualify
     m.ring + m.ring_start[v] .. m.ring_start[v + 1]: the corners (3 t + c)
         at vertex v, by triangle; RTRI_LEAK_TRI(corner) is the triangle
     m.edges[e], e < m.nedges: the edges used by exactly two triangles in
         opposite directions (a < b, t[0] < t[1]), sorted by (a, b);
         m.nbad_edges: the other edges (boundary, non-manifold)
     rtri_leak_edge_normal(&m, e, n)  1 and n when edge e qualifies
     rtri_leak_edge_ray(&m, e, n, s, target, org, dir)  the ray at s on e
     rtri_leak_free(&m) */
#ifndef RTRI_LEAK_RAYS_H
#define RTRI_LEAK_RAYS_H
#include <math.h>
#include <stdlib.h>

typedef struct rtri_leak_edge {
    unsigned a, b;    /* vertices, a < b */
    size_t t[2];      /* its two triangles, t[0] < t[1] */
} rtri_leak_edge;

typedef struct rtri_leak_mesh {
    const double *pos;
    size_t nverts, ntris;
    const unsigned *tri;
    int is_float;
    size_t *ring_start, *ring; /* CSR: the corners at each vertex */
    unsigned char *bad;        /* a vertex on a boundary or non-manifold edge */
    rtri_leak_edge *edges;
    size_t nedges, nbad_edges;
} rtri_leak_mesh;

#define RTRI_LEAK_TRI(corner) ((corner) / 3)

/* round to the working precision (through a volatile: gcc 12.2 at -O2 was
   seen to drop a (double)(float)x round trip, tests/accuracy/families.h) */
static inline double rtri_leak__R(int is_float, double x)
{
    volatile float f;
    if (!is_float) return x;
    f = (float)x;
    return (double)f;
}

static inline double rtri_leak__dot(const double *a, const double *b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }

/* a /= |a| unless it is zero */
static inline void rtri_leak__unit(double *a)
{
    double l = sqrt(rtri_leak__dot(a, a));
    int k;
    if (l > 0)
        for (k = 0; k < 3; k++) a[k] /= l;
}

static inline double rtri_leak__dist(const double *a, const double *b)
{
    double d[3];
    int k;
    for (k = 0; k < 3; k++) d[k] = b[k] - a[k];
    return sqrt(rtri_leak__dot(d, d));
}

/* unit normal of triangle t (zero for a degenerate one) */
static inline void rtri_leak__normal(const rtri_leak_mesh *m, size_t t, double n[3])
{
    const double *a = m->pos + 3 * (size_t)m->tri[3 * t], *b = m->pos + 3 * (size_t)m->tri[3 * t + 1],
                 *c = m->pos + 3 * (size_t)m->tri[3 * t + 2];
    double e1[3], e2[3];
    int k;
    for (k = 0; k < 3; k++) { e1[k] = b[k] - a[k]; e2[k] = c[k] - a[k]; }
    n[0] = e1[1] * e2[2] - e1[2] * e2[1];
    n[1] = e1[2] * e2[0] - e1[0] * e2[2];
    n[2] = e1[0] * e2[1] - e1[1] * e2[0];
    rtri_leak__unit(n);
}

/* O = target + 2 L n and dir = target - O, each rounded */
static inline void rtri_leak__aim(const rtri_leak_mesh *m, const double target[3], double L, const double n[3],
                                  double org[3], double dir[3])
{
    int k;
    for (k = 0; k < 3; k++) org[k] = rtri_leak__R(m->is_float, target[k] + 2 * L * n[k]);
    for (k = 0; k < 3; k++) dir[k] = rtri_leak__R(m->is_float, target[k] - org[k]);
}

/* half-edges sorted by (lower vertex, higher vertex, triangle) */
typedef struct { unsigned a, b; size_t t; } rtri_leak__he;
static inline int rtri_leak__he_cmp(const void *x, const void *y)
{
    const rtri_leak__he *p = (const rtri_leak__he *)x, *q = (const rtri_leak__he *)y;
    unsigned pa = p->a < p->b ? p->a : p->b, pb = p->a < p->b ? p->b : p->a;
    unsigned qa = q->a < q->b ? q->a : q->b, qb = q->a < q->b ? q->b : q->a;
    if (pa != qa) return pa < qa ? -1 : 1;
    if (pb != qb) return pb < qb ? -1 : 1;
    return p->t < q->t ? -1 : p->t > q->t;
}
static inline int rtri_leak__same_edge(const rtri_leak__he *p, const rtri_leak__he *q)
{
    return (p->a == q->a && p->b == q->b) || (p->a == q->b && p->b == q->a);
}

static inline void rtri_leak_free(rtri_leak_mesh *m)
{
    free(m->ring_start);
    free(m->ring);
    free(m->bad);
    free(m->edges);
    m->ring_start = m->ring = NULL;
    m->bad = NULL;
    m->edges = NULL;
}

static inline int rtri_leak_init(rtri_leak_mesh *m, const double *pos, size_t nverts, const unsigned *tri,
                                 size_t ntris, int is_float)
{
    size_t nhe = 3 * ntris, i, ngroup, *fill;
    rtri_leak__he *he = (rtri_leak__he *)malloc((nhe ? nhe : 1) * sizeof *he);
    m->pos = pos;
    m->nverts = nverts;
    m->tri = tri;
    m->ntris = ntris;
    m->is_float = is_float;
    m->nedges = m->nbad_edges = 0;
    m->ring_start = (size_t *)calloc(nverts + 1, sizeof(size_t));
    m->ring = (size_t *)malloc((nhe ? nhe : 1) * sizeof(size_t));
    m->bad = (unsigned char *)calloc(nverts ? nverts : 1, 1);
    m->edges = (rtri_leak_edge *)malloc((nhe / 2 + 1) * sizeof *m->edges);
    fill = (size_t *)calloc(nverts ? nverts : 1, sizeof(size_t));
    if (!he || !m->ring_start || !m->ring || !m->bad || !m->edges || !fill) {
        free(he);
        free(fill);
        rtri_leak_free(m);
        return 0;
    }
    /* the corners at each vertex, in triangle order */
    for (i = 0; i < nhe; i++) m->ring_start[tri[i] + 1]++;
    for (i = 0; i < nverts; i++) m->ring_start[i + 1] += m->ring_start[i];
    for (i = 0; i < nhe; i++) m->ring[m->ring_start[tri[i]] + fill[tri[i]]++] = i;
    free(fill);
    /* the edges: exactly two half-edges, in opposite directions */
    for (i = 0; i < nhe; i++) {
        he[i].a = tri[i];
        he[i].b = tri[i - i % 3 + (i + 1) % 3];
        he[i].t = i / 3;
    }
    qsort(he, nhe, sizeof *he, rtri_leak__he_cmp);
    for (i = 0; i < nhe; i += ngroup) {
        ngroup = 1;
        while (i + ngroup < nhe && rtri_leak__same_edge(&he[i], &he[i + ngroup])) ngroup++;
        if (ngroup != 2 || he[i].a != he[i + 1].b) {
            m->bad[he[i].a] = 1;
            m->bad[he[i].b] = 1;
            m->nbad_edges++;
            continue;
        }
        m->edges[m->nedges].a = he[i].a < he[i].b ? he[i].a : he[i].b;
        m->edges[m->nedges].b = he[i].a < he[i].b ? he[i].b : he[i].a;
        m->edges[m->nedges].t[0] = he[i].t;
        m->edges[m->nedges].t[1] = he[i + 1].t;
        m->nedges++;
    }
    free(he);
    return 1;
}

static inline int rtri_leak_vertex(const rtri_leak_mesh *m, size_t v, double target[3], double org[3], double dir[3])
{
    size_t r0 = m->ring_start[v], r1 = m->ring_start[v + 1], j;
    double n[3] = {0, 0, 0}, ni[3], L = 0, minc = 1;
    int k;
    if (r1 == r0) return 0;
    if (m->bad[v] || r1 - r0 < 3) return -1;
    for (j = r0; j < r1; j++) {
        size_t c = m->ring[j], t = RTRI_LEAK_TRI(c);
        rtri_leak__normal(m, t, ni);
        for (k = 0; k < 3; k++) n[k] += ni[k];
        /* the edge from v to the next corner: each edge at v once, by the
           triangle in which it leaves v */
        L += rtri_leak__dist(m->pos + 3 * v, m->pos + 3 * (size_t)m->tri[3 * t + (c + 1) % 3]);
    }
    L /= (double)(r1 - r0);
    rtri_leak__unit(n);
    for (j = r0; j < r1; j++) {
        double cs;
        rtri_leak__normal(m, RTRI_LEAK_TRI(m->ring[j]), ni);
        cs = rtri_leak__dot(ni, n);
        if (cs < minc) minc = cs;
    }
    if (!(minc >= 0.25)) return -1;
    for (k = 0; k < 3; k++) target[k] = m->pos[3 * v + (size_t)k];
    rtri_leak__aim(m, target, L, n, org, dir);
    return 1;
}

static inline int rtri_leak_edge_normal(const rtri_leak_mesh *m, size_t e, double n[3])
{
    const rtri_leak_edge *ed = &m->edges[e];
    double n1[3], n2[3];
    int k;
    if (m->bad[ed->a] || m->bad[ed->b]) return 0; /* next to a boundary */
    rtri_leak__normal(m, ed->t[0], n1);
    rtri_leak__normal(m, ed->t[1], n2);
    for (k = 0; k < 3; k++) n[k] = n1[k] + n2[k];
    rtri_leak__unit(n);
    return rtri_leak__dot(n1, n) >= 0.25 && rtri_leak__dot(n2, n) >= 0.25;
}

/* n from rtri_leak_edge_normal */
static inline void rtri_leak_edge_ray(const rtri_leak_mesh *m, size_t e, const double n[3], double s,
                                      double target[3], double org[3], double dir[3])
{
    const double *A = m->pos + 3 * (size_t)m->edges[e].a, *B = m->pos + 3 * (size_t)m->edges[e].b;
    int f = m->is_float, k;
    s = rtri_leak__R(f, s);
    for (k = 0; k < 3; k++) target[k] = rtri_leak__R(f, A[k] + rtri_leak__R(f, s * rtri_leak__R(f, B[k] - A[k])));
    rtri_leak__aim(m, target, rtri_leak__dist(A, B), n, org, dir);
}
#endif
