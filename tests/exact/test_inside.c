/* test_inside.c - rtri_inside_brute_d/_f and rtri_winding_brute_d/_f
   against an exact GMP reference, on closed meshes and families of query
   points; plus the per-triangle crossing's axis variants, and
   rtri_bvh_crossings_d/_f along rays aimed at face points and at vertices,
   against the exact count on that very ray.

   The reference is independent of the predicate under test: it counts
   crossings of the ray p + t*d, t > 0, along a random integer direction d,
   with every coordinate converted exactly to an integer (mpz, one power-of-two
   scale per mesh), using Pluecker-style signs d.((x-p) x (y-p)) per edge and
   the plane side (a-p).n.  A direction whose ray meets an edge or a vertex
   (a zero sign with the hit at t > 0), or lies in the plane of a triangle
   and meets one of its edges, is rejected and another drawn; two accepted
   directions must agree on parity and winding.  On-surface is decided
   separately and exactly (coplanar, and inside the closed triangle by the
   signs of n.((x-p) x (y-p)); for a zero-area triangle, on one of its
   segments).  A conservative double-precision ray-box test skips the
   triangles the ray cannot reach (an outward margin of 1e-9 relative).

   Meshes: icosphere (subdivision 2 and 3, float coordinates), icosphere on
   an integer grid, torus (genus 1, float and integer), the 12-triangle box
   (even integers), the box with an edge split by its midpoint and a
   zero-area triangle closing it, the icosphere with a zero-area triangle on
   two coincident vertices, spot, and fandisk from RTRI_MESH_DIR when the
   path is given.  Families: random points in the box, points whose ray
   (along the axis under test) passes exactly through a vertex, through an
   edge point (exact midpoints on integer meshes), points 1e-6 and 1e-8 of
   the diagonal off the surface (both sides), points exactly on the surface,
   a grid of integer points around the integer meshes.  Each query runs the
   public functions (ray along +x) and the internal loop along the axis the
   query aims at; the float functions run on the query rounded to float
   (the meshes have float coordinates), against its own reference.

   Usage: test_inside [meshdir] [scale]  (scale multiplies the query counts;
   RTRI_EXACT_SCALE overrides) */
#include <rtri.h>

#include <gmp.h>
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "../../tools/gen_mesh.h"

#include "exact_rng.h"
static long rint_in(long lo, long hi) { return lo + (long)(rnd() % (uint64_t)(hi - lo + 1)); }

/* ---- meshes ---- */

typedef struct mesh {
    const char *name;
    double *v;   /* float-representable coordinates */
    float *vf;
    size_t nv, nt;
    unsigned *t;
    int integer; /* all coordinates integers: exact midpoints, grid family */
} mesh;

static void mesh_alloc(mesh *m, size_t nv, size_t nt)
{
    m->v = (double *)calloc(3 * nv + 3, sizeof(double));
    m->t = (unsigned *)calloc(3 * nt + 3, sizeof(unsigned));
    m->vf = NULL;
    m->nv = 0;
    m->nt = 0;
}

static size_t add_v(mesh *m, double x, double y, double z)
{
    m->v[3 * m->nv] = x;
    m->v[3 * m->nv + 1] = y;
    m->v[3 * m->nv + 2] = z;
    return m->nv++;
}

static void add_t(mesh *m, size_t a, size_t b, size_t c)
{
    m->t[3 * m->nt] = (unsigned)a;
    m->t[3 * m->nt + 1] = (unsigned)b;
    m->t[3 * m->nt + 2] = (unsigned)c;
    m->nt++;
}

/* rounds to float (or to integers times `grid`), orients outwards by the
   sign of the volume, makes the float copy */
static void mesh_finish(mesh *m, double grid)
{
    size_t i;
    double vol = 0;
    for (i = 0; i < 3 * m->nv; i++)
        m->v[i] = grid > 0 ? floor(m->v[i] * grid + 0.5) : (double)(float)m->v[i];
    for (i = 0; i < m->nt; i++) {
        const double *a = m->v + 3 * m->t[3 * i], *b = m->v + 3 * m->t[3 * i + 1],
                     *c = m->v + 3 * m->t[3 * i + 2];
        vol += a[0] * (b[1] * c[2] - b[2] * c[1]) - a[1] * (b[0] * c[2] - b[2] * c[0]) +
               a[2] * (b[0] * c[1] - b[1] * c[0]);
    }
    if (vol < 0)
        for (i = 0; i < m->nt; i++) {
            unsigned s = m->t[3 * i + 1];
            m->t[3 * i + 1] = m->t[3 * i + 2];
            m->t[3 * i + 2] = s;
        }
    m->vf = (float *)malloc((3 * m->nv + 3) * sizeof(float));
    for (i = 0; i < 3 * m->nv; i++) m->vf[i] = (float)m->v[i];
    m->integer = grid > 0;
}

static void mesh_free(mesh *m)
{
    free(m->v);
    free(m->vf);
    free(m->t);
}

/* a tools/gen_mesh.h mesh, scaled, then rounded by mesh_finish */
static void from_gen(mesh *m, int ok, rtri_mesh *g, double scale, double grid)
{
    size_t i;
    if (!ok) {
        printf("FAIL: generator: %s\n", g->error);
        exit(1);
    }
    mesh_alloc(m, g->nverts, g->ntris + 4);
    for (i = 0; i < g->nverts; i++)
        add_v(m, g->pos[3 * i] * scale, g->pos[3 * i + 1] * scale, g->pos[3 * i + 2] * scale);
    for (i = 0; i < g->ntris; i++) add_t(m, g->tri[3 * i], g->tri[3 * i + 1], g->tri[3 * i + 2]);
    rtri_mesh_free(g);
    mesh_finish(m, grid);
}

static void make_icosphere(mesh *m, int subdiv, double grid)
{
    rtri_mesh g;
    from_gen(m, rtri_gen_icosphere(&g, subdiv), &g, grid > 0 ? grid : 1.0, grid > 0 ? 1.0 : 0);
}

static void make_torus(mesh *m, int nu, int nv, double R, double r, double grid)
{
    rtri_mesh g;
    from_gen(m, rtri_gen_torus(&g, nu, nv, R, r), &g, grid > 0 ? grid : 1.0, grid > 0 ? 1.0 : 0);
}

/* the box [0, 2s]^3 (rtri_gen_box scaled: even integers), 12 triangles; split:
   the face z = 0's triangle (1, 2, 3) is cut at the midpoint m of its
   diagonal 1-2 into (1, m, 3) and (m, 2, 3), and the zero-area triangle
   (2, m, 1) closes the crack (edges 2->m, m->1, 1->2) */
static void make_box(mesh *m, double s, int split)
{
    rtri_mesh g;
    size_t i, mid;
    from_gen(m, rtri_gen_box(&g), &g, 2 * s, 1.0);
    if (!split) return;
    for (i = 0; i < m->nt; i++)
        if (m->t[3 * i] == 1 && m->t[3 * i + 1] == 2 && m->t[3 * i + 2] == 3) break;
    if (i == m->nt) {
        printf("FAIL: box face (1, 2, 3) not found\n");
        exit(1);
    }
    mid = add_v(m, s, s, 0);
    m->t[3 * i + 1] = (unsigned)mid; /* (1, m, 3) */
    add_t(m, mid, 2, 3);
    add_t(m, 2, mid, 1);
    for (i = 0; i < 3 * m->nv; i++) m->vf[i] = (float)m->v[i];
    m->vf[3 * mid] = (float)s; m->vf[3 * mid + 1] = (float)s; m->vf[3 * mid + 2] = 0;
}

/* an icosphere where one edge (u, v) gets a vertex m at u's position: the
   triangle (u, v, w) becomes (u, m, w), (m, v, w), and the zero-area
   triangle (v, m, u) closes it (two of its vertices coincide) */
static void make_ico_coincident(mesh *m, double grid)
{
    mesh base;
    size_t i, u, v, w, mid;
    make_icosphere(&base, 2, grid);
    mesh_alloc(m, base.nv + 1, base.nt + 2);
    for (i = 0; i < base.nv; i++) add_v(m, base.v[3 * i], base.v[3 * i + 1], base.v[3 * i + 2]);
    u = base.t[0];
    v = base.t[1];
    w = base.t[2];
    mid = add_v(m, base.v[3 * u], base.v[3 * u + 1], base.v[3 * u + 2]);
    add_t(m, u, mid, w);
    add_t(m, mid, v, w);
    add_t(m, v, mid, u);
    for (i = 1; i < base.nt; i++) add_t(m, base.t[3 * i], base.t[3 * i + 1], base.t[3 * i + 2]);
    mesh_free(&base);
    /* coordinates are already rounded; keep the orientation */
    m->vf = (float *)malloc((3 * m->nv + 3) * sizeof(float));
    for (i = 0; i < 3 * m->nv; i++) m->vf[i] = (float)m->v[i];
    m->integer = grid > 0;
}

static int load_mesh(mesh *m, const char *dir, const char *file)
{
    char path[1024];
    rtri_mesh lm;
    size_t i;
    snprintf(path, sizeof path, "%s/%s", dir, file);
    if (!rtri_mesh_load(&lm, path)) {
        printf("  %s: %s\n", file, lm.error);
        return 0;
    }
    mesh_alloc(m, lm.nverts, lm.ntris);
    for (i = 0; i < lm.nverts; i++) add_v(m, lm.pos[3 * i], lm.pos[3 * i + 1], lm.pos[3 * i + 2]);
    for (i = 0; i < lm.ntris; i++) add_t(m, lm.tri[3 * i], lm.tri[3 * i + 1], lm.tri[3 * i + 2]);
    rtri_mesh_free(&lm);
    mesh_finish(m, 0);
    m->integer = 0;
    return 1;
}

/* ---- the exact reference ---- */

typedef struct ref {
    const mesh *m;
    int S;      /* every coordinate times 2^S is an integer */
    mpz_t *V;   /* 3 per vertex */
    double *lo, *hi; /* triangle boxes */
} ref;

static mpz_t P[3], D[3], A[3], B[3], C[3], N[3], X[3], Y[3], Tm[4];

static int shift_of(double x)
{
    int e;
    if (x == 0.0) return -100000;
    (void)frexp(x, &e);
    return 53 - e;
}

static void to_z(mpz_t r, double x, int S)
{
    int e;
    double m;
    if (x == 0.0) {
        mpz_set_ui(r, 0);
        return;
    }
    m = ldexp(frexp(x, &e), 53);
    mpz_set_d(r, m);
    if (e - 53 + S >= 0) mpz_mul_2exp(r, r, (mp_bitcnt_t)(e - 53 + S));
    else {
        /* the scale fits every value given to ref_init: exact division */
        mpz_tdiv_q_2exp(r, r, (mp_bitcnt_t)(53 - e - S));
    }
}

static void ref_init(ref *R, const mesh *m, int S)
{
    size_t i, k;
    R->m = m;
    R->S = S;
    R->V = (mpz_t *)malloc(3 * m->nv * sizeof(mpz_t));
    for (i = 0; i < 3 * m->nv; i++) {
        mpz_init(R->V[i]);
        to_z(R->V[i], m->v[i], S);
    }
    R->lo = (double *)malloc(3 * m->nt * sizeof(double));
    R->hi = (double *)malloc(3 * m->nt * sizeof(double));
    for (i = 0; i < m->nt; i++)
        for (k = 0; k < 3; k++) {
            double a = m->v[3 * m->t[3 * i] + k], b = m->v[3 * m->t[3 * i + 1] + k],
                   c = m->v[3 * m->t[3 * i + 2] + k];
            R->lo[3 * i + k] = fmin(a, fmin(b, c));
            R->hi[3 * i + k] = fmax(a, fmax(b, c));
        }
}

static void ref_free(ref *R)
{
    size_t i;
    for (i = 0; i < 3 * R->m->nv; i++) mpz_clear(R->V[i]);
    free(R->V);
    free(R->lo);
    free(R->hi);
}

static void zsub3(mpz_t *r, mpz_t *a, mpz_t *b)
{
    int k;
    for (k = 0; k < 3; k++) mpz_sub(r[k], a[k], b[k]);
}

/* r = a x b (r distinct from a and b) */
static void zcross(mpz_t *r, mpz_t *a, mpz_t *b)
{
    mpz_mul(r[0], a[1], b[2]);
    mpz_submul(r[0], a[2], b[1]);
    mpz_mul(r[1], a[2], b[0]);
    mpz_submul(r[1], a[0], b[2]);
    mpz_mul(r[2], a[0], b[1]);
    mpz_submul(r[2], a[1], b[0]);
}

static void zdot(mpz_t r, mpz_t *a, mpz_t *b)
{
    mpz_mul(r, a[0], b[0]);
    mpz_addmul(r, a[1], b[1]);
    mpz_addmul(r, a[2], b[2]);
}

static void load_tri(const ref *R, size_t t)
{
    size_t k;
    for (k = 0; k < 3; k++) {
        mpz_set(A[k], R->V[3 * R->m->t[3 * t] + k]);
        mpz_set(B[k], R->V[3 * R->m->t[3 * t + 1] + k]);
        mpz_set(C[k], R->V[3 * R->m->t[3 * t + 2] + k]);
    }
}

/* sign of w . ((x - P) x (y - P)) */
static int zplucker(mpz_t *w, mpz_t *x, mpz_t *y)
{
    mpz_t u[3], v[3], c[3];
    int k, s;
    for (k = 0; k < 3; k++) {
        mpz_init(u[k]);
        mpz_init(v[k]);
        mpz_init(c[k]);
    }
    zsub3(u, x, P);
    zsub3(v, y, P);
    zcross(c, u, v);
    zdot(Tm[0], w, c);
    s = mpz_sgn(Tm[0]);
    for (k = 0; k < 3; k++) {
        mpz_clear(u[k]);
        mpz_clear(v[k]);
        mpz_clear(c[k]);
    }
    return s;
}

/* P on the closed segment [x, y] */
static int zon_segment(mpz_t *x, mpz_t *y)
{
    mpz_t u[3], e[3], c[3];
    int k, on;
    for (k = 0; k < 3; k++) {
        mpz_init(u[k]);
        mpz_init(e[k]);
        mpz_init(c[k]);
    }
    zsub3(u, P, x);
    zsub3(e, y, x);
    zcross(c, u, e);
    on = mpz_sgn(c[0]) == 0 && mpz_sgn(c[1]) == 0 && mpz_sgn(c[2]) == 0;
    if (on) {
        zdot(Tm[1], u, e); /* 0 <= u.e <= e.e */
        zdot(Tm[2], e, e);
        on = mpz_sgn(Tm[1]) >= 0 && mpz_cmp(Tm[1], Tm[2]) <= 0;
        if (mpz_sgn(Tm[2]) == 0) on = mpz_sgn(u[0]) == 0 && mpz_sgn(u[1]) == 0 && mpz_sgn(u[2]) == 0;
    }
    for (k = 0; k < 3; k++) {
        mpz_clear(u[k]);
        mpz_clear(e[k]);
        mpz_clear(c[k]);
    }
    return on;
}

/* the ray P + t D, t > 0, meets the closed segment [x, y] */
static int zray_meets_segment(mpz_t *x, mpz_t *y)
{
    mpz_t w[3], e[3], de[3], we[3], wd[3];
    int k, meets = 0;
    for (k = 0; k < 3; k++) {
        mpz_init(w[k]); mpz_init(e[k]); mpz_init(de[k]); mpz_init(we[k]); mpz_init(wd[k]);
    }
    zsub3(w, x, P);
    zsub3(e, y, x);
    zcross(de, D, e);
    zcross(we, w, e);
    zdot(Tm[1], D, we); /* coplanar: D . (w x e) == 0 */
    if (mpz_sgn(Tm[1]) == 0) {
        if (mpz_sgn(de[0]) || mpz_sgn(de[1]) || mpz_sgn(de[2])) {
            /* t = (w x e).(d x e) / |d x e|^2, s = (w x d).(d x e) / |d x e|^2 */
            zcross(wd, w, D);
            zdot(Tm[1], we, de);
            zdot(Tm[2], wd, de);
            zdot(Tm[3], de, de);
            meets = mpz_sgn(Tm[1]) > 0 && mpz_sgn(Tm[2]) >= 0 && mpz_cmp(Tm[2], Tm[3]) <= 0;
        } else {
            /* parallel (or a point): collinear, and an endpoint ahead */
            zcross(wd, w, D);
            if (!mpz_sgn(wd[0]) && !mpz_sgn(wd[1]) && !mpz_sgn(wd[2])) {
                zdot(Tm[1], w, D);
                for (k = 0; k < 3; k++) mpz_add(wd[k], w[k], e[k]);
                zdot(Tm[2], wd, D);
                meets = mpz_sgn(Tm[1]) > 0 || mpz_sgn(Tm[2]) > 0;
            }
        }
    }
    for (k = 0; k < 3; k++) {
        mpz_clear(w[k]); mpz_clear(e[k]); mpz_clear(de[k]); mpz_clear(we[k]); mpz_clear(wd[k]);
    }
    return meets;
}

static int ref_on_surface(const ref *R, const double *p)
{
    size_t t, k;
    for (t = 0; t < R->m->nt; t++) {
        int in = 1;
        for (k = 0; k < 3; k++)
            if (p[k] < R->lo[3 * t + k] || p[k] > R->hi[3 * t + k]) in = 0;
        if (!in) continue;
        load_tri(R, t);
        zsub3(X, B, A);
        zsub3(Y, C, A);
        zcross(N, X, Y);
        zsub3(X, A, P);
        zdot(Tm[3], X, N);
        if (mpz_sgn(Tm[3]) != 0) continue;
        if (mpz_sgn(N[0]) || mpz_sgn(N[1]) || mpz_sgn(N[2])) {
            if (zplucker(N, A, B) >= 0 && zplucker(N, B, C) >= 0 && zplucker(N, C, A) >= 0)
                return 1;
        } else if (zon_segment(A, B) || zon_segment(B, C) || zon_segment(C, A)) {
            return 1;
        }
    }
    return 0;
}

/* conservative: 0 only when the ray surely misses the box */
static int ray_box(const double *p, const double *d, const double *lo, const double *hi)
{
    double tmin = 0, tmax = HUGE_VAL;
    int k;
    for (k = 0; k < 3; k++) {
        double t1 = (lo[k] - p[k]) / d[k], t2 = (hi[k] - p[k]) / d[k], s;
        if (t1 > t2) { s = t1; t1 = t2; t2 = s; }
        t1 -= fabs(t1) * 1e-9 + 1e-300;
        t2 += fabs(t2) * 1e-9 + 1e-300;
        if (t1 > tmin) tmin = t1;
        if (t2 < tmax) tmax = t2;
    }
    return tmin <= tmax;
}

/* crossings along one direction: 0 ok (count, winding), -1 not generic */
static int ref_dir(const ref *R, const double *p, const double *d, long *count, long *winding)
{
    size_t t;
    long cnt = 0, w = 0;
    for (t = 0; t < R->m->nt; t++) {
        int sd, s0, s1, s2, st;
        if (!ray_box(p, d, R->lo + 3 * t, R->hi + 3 * t)) continue;
        load_tri(R, t);
        zsub3(X, B, A);
        zsub3(Y, C, A);
        zcross(N, X, Y);
        zdot(Tm[3], D, N);
        sd = mpz_sgn(Tm[3]);
        if (sd == 0) {
            if (zray_meets_segment(A, B) || zray_meets_segment(B, C) || zray_meets_segment(C, A))
                return -1;
            continue;
        }
        s0 = zplucker(D, A, B);
        s1 = zplucker(D, B, C);
        s2 = zplucker(D, C, A);
        if ((s0 < 0 || s1 < 0 || s2 < 0) && (s0 > 0 || s1 > 0 || s2 > 0)) continue;
        zsub3(X, A, P);
        zdot(Tm[3], X, N);
        st = mpz_sgn(Tm[3]) * sd; /* sign of t */
        if (st <= 0) continue;    /* (st == 0: p on the plane, not on the triangle) */
        if (s0 == 0 || s1 == 0 || s2 == 0) return -1;
        cnt++;
        w += sd; /* d.n > 0: back-facing, +1 */
    }
    *count = cnt;
    *winding = w;
    return 0;
}

static long ref_retries = 0, ref_disagree = 0;

/* 2 on the surface, else parity, *winding set */
static int ref_query(const ref *R, const double *p, long *winding)
{
    long c[2], w[2];
    int got = 0, k, tries = 0;
    for (k = 0; k < 3; k++) to_z(P[k], p[k], R->S);
    if (ref_on_surface(R, p)) return 2;
    while (got < 2) {
        double d[3];
        for (k = 0; k < 3; k++) {
            long x = rint_in(1 << 19, 1 << 20);
            d[k] = (double)((rnd() & 1) ? x : -x);
            mpz_set_d(D[k], d[k]);
        }
        if (ref_dir(R, p, d, &c[got], &w[got]) == 0) got++;
        else ref_retries++;
        if (++tries > 50) {
            printf("  reference: no generic direction found\n");
            ref_disagree++;
            return -1;
        }
    }
    if ((c[0] & 1) != (c[1] & 1) || w[0] != w[1]) {
        ref_disagree++;
        printf("  reference: directions disagree (%ld/%ld crossings, winding %ld/%ld)\n", c[0],
               c[1], w[0], w[1]);
    }
    *winding = w[0];
    return (int)(c[0] & 1);
}

/* exact crossings of p + t d, t > 0 (d any double direction: 2^S d is an
   integer, d being a difference of values of the mesh's grid): 0, or -1
   when the ray meets an edge or a vertex */
static int ref_count(const ref *R, const double *p, const double *d, long *count, long *winding)
{
    int k;
    for (k = 0; k < 3; k++) {
        to_z(P[k], p[k], R->S);
        to_z(D[k], d[k], R->S);
    }
    if (ref_on_surface(R, p)) return -1;
    return ref_dir(R, p, d, count, winding);
}

/* the reference must reject a direction whose ray hits a vertex or an
   edge point: p = target - d, so the ray meets the target at t = 1 */
static long ref_selftest(const ref *R)
{
    long bad = 0, c, w, tested = 0;
    size_t t, k;
    for (t = 0; t < R->m->nt && t < 40; t++) {
        const double *a = R->m->v + 3 * R->m->t[3 * t], *b = R->m->v + 3 * R->m->t[3 * t + 1];
        double p[3], d[3];
        int e;
        for (e = 0; e < 2; e++) {
            if (e == 1 && !R->m->integer) break;
            int exact = 1;
            for (k = 0; k < 3; k++) {
                double err;
                d[k] = (double)rint_in(1, 1 << 10) * ((rnd() & 1) ? 1 : -1);
                rtri__two_sum(e == 0 ? a[k] : (a[k] + b[k]) / 2, -d[k], &p[k], &err);
                if (err != 0.0) exact = 0;
                mpz_set_d(D[k], d[k]);
            }
            if (!exact) continue; /* p + d is not the target exactly */
            for (k = 0; k < 3; k++) to_z(P[k], p[k], R->S);
            if (ref_on_surface(R, p)) continue; /* p itself on the surface: no claim */
            tested++;
            if (ref_dir(R, p, d, &c, &w) != -1) bad++;
        }
    }
    if (bad || !tested)
        printf("  FAIL: the reference accepted %ld of %ld rays through a vertex or an edge\n", bad, tested);
    if (!tested) bad++;
    return bad;
}

/* ---- families ---- */

/* (F_ULPS last: the families before it draw the random numbers they drew
   before it was added) */
enum { F_RANDOM, F_VERTEX, F_EDGE, F_NEAR6, F_NEAR8, F_ON, F_GRID, F_ULPS, F_COUNT };
static const char *fam_name[F_COUNT] = {"random in box",   "ray through a vertex",
                                        "ray through an edge point", "1e-6 diag off the surface",
                                        "1e-8 diag off the surface", "exactly on the surface",
                                        "integer grid", "axis ray ulps off an edge"};

typedef struct query {
    double p[3];
    int axis;
} query;

static size_t gen_queries(const mesh *m, int fam, size_t n, query *q)
{
    double lo[3] = {HUGE_VAL, HUGE_VAL, HUGE_VAL}, hi[3] = {-HUGE_VAL, -HUGE_VAL, -HUGE_VAL}, diag;
    size_t i, k, nq = 0;
    for (i = 0; i < m->nv; i++)
        for (k = 0; k < 3; k++) {
            lo[k] = fmin(lo[k], m->v[3 * i + k]);
            hi[k] = fmax(hi[k], m->v[3 * i + k]);
        }
    diag = sqrt((hi[0] - lo[0]) * (hi[0] - lo[0]) + (hi[1] - lo[1]) * (hi[1] - lo[1]) +
                (hi[2] - lo[2]) * (hi[2] - lo[2]));
    if (fam == F_GRID) {
        /* integer points over the box, 1 unit beyond it, step = the box
           size / 8 rounded (at least 1) */
        double st[3];
        long g[3], nn[3];
        if (!m->integer) return 0;
        for (k = 0; k < 3; k++) {
            st[k] = floor((hi[k] - lo[k]) / 8);
            if (st[k] < 1) st[k] = 1;
            nn[k] = (long)((hi[k] - lo[k] + 2) / st[k]) + 1;
        }
        for (g[0] = 0; g[0] < nn[0]; g[0]++)
            for (g[1] = 0; g[1] < nn[1]; g[1]++)
                for (g[2] = 0; g[2] < nn[2]; g[2]++)
                    if (nq < n) {
                        for (k = 0; k < 3; k++) q[nq].p[k] = lo[k] - 1 + (double)g[k] * st[k];
                        q[nq].axis = (int)(nq % 3);
                        nq++;
                    }
        return nq;
    }
    for (i = 0; i < n; i++) {
        query *Q = &q[nq];
        size_t t = (size_t)rint_in(0, (long)m->nt - 1);
        const double *a = m->v + 3 * m->t[3 * t], *b = m->v + 3 * m->t[3 * t + 1],
                     *c = m->v + 3 * m->t[3 * t + 2];
        int ax = (int)rint_in(0, 2);
        double r = (unif() - 0.3) * diag;
        Q->axis = ax;
        switch (fam) {
        case F_RANDOM:
            for (k = 0; k < 3; k++)
                Q->p[k] = lo[k] - 0.05 * (hi[k] - lo[k]) + 1.1 * (hi[k] - lo[k]) * unif();
            break;
        case F_VERTEX:
            for (k = 0; k < 3; k++) Q->p[k] = a[k];
            Q->p[ax] = a[ax] - r; /* the ray along ax passes exactly through a (r > 0) */
            if (i % 4 == 0) Q->p[ax] = a[ax]; /* the vertex itself */
            break;
        case F_EDGE: {
            double s = m->integer ? 0.5 : unif();
            for (k = 0; k < 3; k++) Q->p[k] = a[k] + s * (b[k] - a[k]);
            Q->p[ax] -= r;
            break;
        }
        case F_ULPS: {
            /* the ray along ax passes a few units in the last place (of
               float on even i: the query is rounded to float; of double on
               odd i) beside a point of the edge a-b: edge functions within
               rounding of zero but not zero, which every fast path (the
               scalar one, the BVH's SIMD lane test in the tree's precision)
               must leave to the exact test.  Rounding errs by about u |p - a|
               |p - b| and the edge function there is about |a - b| times the
               distance, a few ulps of |p|: comparable where p is near a
               vertex at the origin (the boxes' corner), so on half the
               queries s is 2^-1 ... 2^-40 */
            double s = (i & 2) ? unif() : ldexp(1.0, -(int)rint_in(1, 40));
            for (k = 0; k < 3; k++) Q->p[k] = a[k] + s * (b[k] - a[k]);
            Q->p[ax] -= r;
            for (k = 0; k < 3; k++) {
                /* (not from 0: a subnormal coordinate, which the general
                   ray tests may miss, see the manual's contract) */
                long steps = Q->p[k] == 0 ? 0 : rint_in(-3, 3);
                if (i & 1) {
                    for (; steps > 0; steps--) Q->p[k] = nextafter(Q->p[k], HUGE_VAL);
                    for (; steps < 0; steps++) Q->p[k] = nextafter(Q->p[k], -HUGE_VAL);
                } else {
                    float x = (float)Q->p[k];
                    for (; steps > 0; steps--) x = nextafterf(x, HUGE_VALF);
                    for (; steps < 0; steps++) x = nextafterf(x, -HUGE_VALF);
                    Q->p[k] = (double)x;
                }
                if ((int)k == ax) Q->p[k] = (i & 1) ? Q->p[k] : (double)(float)Q->p[k];
            }
            break;
        }
        case F_NEAR6:
        case F_NEAR8: {
            double u = unif(), v = unif(), nx, ny, nz, l, off;
            if (u + v > 1) { u = 1 - u; v = 1 - v; }
            nx = (b[1] - a[1]) * (c[2] - a[2]) - (b[2] - a[2]) * (c[1] - a[1]);
            ny = (b[2] - a[2]) * (c[0] - a[0]) - (b[0] - a[0]) * (c[2] - a[2]);
            nz = (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0]);
            l = sqrt(nx * nx + ny * ny + nz * nz);
            if (l == 0) { nx = 1; l = 1; }
            off = (fam == F_NEAR6 ? 1e-6 : 1e-8) * diag * ((i & 1) ? 1 : -1) / l;
            for (k = 0; k < 3; k++) Q->p[k] = a[k] + u * (b[k] - a[k]) + v * (c[k] - a[k]);
            Q->p[0] += off * nx;
            Q->p[1] += off * ny;
            Q->p[2] += off * nz;
            break;
        }
        default: /* F_ON */
            if (i % 3 == 0 || !m->integer) {
                const double *vv = (i % 3 == 1) ? b : (i % 3 == 2) ? c : a;
                for (k = 0; k < 3; k++) Q->p[k] = vv[k];
            } else if (i % 3 == 1) {
                for (k = 0; k < 3; k++) Q->p[k] = (a[k] + b[k]) / 2; /* exact */
            } else {
                for (k = 0; k < 3; k++) Q->p[k] = (a[k] + b[k] + 2 * c[k]) / 4; /* exact */
            }
            break;
        }
        nq++;
    }
    return nq;
}

/* pf = p rounded to float, pfd = pf in double.  Out of line and opaque to
   the optimizer: gcc 12 -O2 (Debian 12.2.0), with these conversions inline,
   forwarded p itself where later code read (double)pf[k] (seen: pf's bits
   0x41000000 = 8 in memory, (double)pf[0] printing p[0] = 8.0000001), so
   the float reference was computed on p */
#if defined(__GNUC__) && !defined(__clang__)
__attribute__((noipa))
#endif
static void round_to_float(const double *p, float *pf, double *pfd)
{
    volatile float v[3];
    int k;
    for (k = 0; k < 3; k++) {
        v[k] = (float)p[k];
        pf[k] = v[k];
        pfd[k] = (double)v[k];
    }
}

static long total_errors = 0;

/* A ray the watertight-based crossings of before the exact test got wrong
   on the float icosphere 2 (1 crossing, winding 1; exact 2, winding 0),
   found by a query family drawn in another order: kept as a fixed case on
   every mesh, checked against the GMP count on that very ray. */
static const double regress_ray[6] = {-1.5127602319000686, 0.66843431214844962,
                                      0.72445980834611168, 1.5235668809153757,
                                      -0.049131604445261101, 0.043446567146701809};

static void run_mesh(const mesh *m, size_t per_family)
{
    query *qs[F_COUNT];
    size_t nq[F_COUNT], i, k;
    int f, S = -100000;
    ref R;
    rtri_bvhd bvh_d;
    rtri_bvhf bvh_f;
    size_t zero_area = 0;
    rtri_mesh_report rep;
    int rc;
    memset(&rep, 0, sizeof rep);
    rc = rtri_mesh_check(m->t, 0, m->nt, m->nv, NULL, 0, &rep);
    printf("%s: %zu vertices, %zu triangles; mesh check: %s, %zu edges, %zu degenerate\n", m->name,
           m->nv, m->nt, rc == 0 && rep.closed ? "closed" : "NOT closed", rep.edges,
           rep.degenerate_tris);
    if (rc != 0 || !rep.parity_ok || !rep.winding_ok) {
        printf("  FAIL: generated mesh is not a closed oriented cycle\n");
        total_errors++;
    }
    for (f = 0; f < F_COUNT; f++) {
        qs[f] = (query *)malloc((per_family + 1500) * sizeof(query));
        nq[f] = gen_queries(m, f, f == F_GRID ? 1500 : per_family, qs[f]);
        for (i = 0; i < nq[f]; i++)
            for (k = 0; k < 3; k++) {
                int s = shift_of(qs[f][i].p[k]);
                if (s > S) S = s;
                s = shift_of((double)(float)qs[f][i].p[k]);
                if (s > S) S = s;
            }
    }
    for (i = 0; i < 3 * m->nv; i++)
        if (shift_of(m->v[i]) > S) S = shift_of(m->v[i]);
    for (k = 0; k < 6; k++)
        if (shift_of(regress_ray[k]) > S) S = shift_of(regress_ray[k]);
    ref_init(&R, m, S);
    total_errors += ref_selftest(&R);
    if (rtri_bvh_build_d(&bvh_d, m->v, m->nv, 0, m->t, 0, m->nt, 0) != 0 ||
        rtri_bvh_build_f(&bvh_f, m->vf, m->nv, 0, m->t, 0, m->nt, 0) != 0) {
        printf("  FAIL: BVH build\n");
        total_errors++;
    }
    {
        long xc, xw;
        int gw = 0, gc;
        rtri_rayd ray = rtri_ray_d(rtri_vec3_d(regress_ray[0], regress_ray[1], regress_ray[2]),
                                   rtri_vec3_d(regress_ray[3], regress_ray[4], regress_ray[5]));
        ray.tmin = 0;
        gc = rtri_bvh_crossings_d(&bvh_d, &ray, &gw);
        if (ref_count(&R, regress_ray, regress_ray + 3, &xc, &xw) == 0 && (gc != xc || gw != xw)) {
            printf("  FAIL: crossings_d on the fixed ray: %d (w %d), exact %ld (w %ld)\n", gc, gw, xc, xw);
            total_errors++;
        }
    }
    for (i = 0; i < m->nt; i++) {
        const double *ta = m->v + 3 * m->t[3 * i], *tb = m->v + 3 * m->t[3 * i + 1],
                     *tc = m->v + 3 * m->t[3 * i + 2];
        if (rtri__orient2d(ta[0], ta[1], tb[0], tb[1], tc[0], tc[1]) == 0 &&
            rtri__orient2d(ta[1], ta[2], tb[1], tb[2], tc[1], tc[2]) == 0 &&
            rtri__orient2d(ta[2], ta[0], tb[2], tb[0], tc[2], tc[0]) == 0)
            zero_area++;
    }
    if (zero_area)
        printf("  %zu zero-area triangles (the BVH leaves them out; the perturbed ray never crosses one)\n",
               zero_area);
    for (f = 0; f < F_COUNT; f++) {
        long cnt[3] = {0, 0, 0}, err_d = 0, err_f = 0, err_axis = 0, nf = 0;
        long err_bvh_d = 0, err_bvh_f = 0, ncross = 0, nthrough = 0, err_cross = 0;
        long nvcross = 0, nvcount = 0, nvparity[2] = {0, 0}, nnear = 0;
        if (nq[f] == 0) {
            free(qs[f]);
            continue;
        }
        for (i = 0; i < nq[f]; i++) {
            const double *p = qs[f][i].p;
            float pf[3];
            double pfd[3];
            long wref = 0, wref_f = 0;
            int want = ref_query(&R, p, &wref), want_f, got, w = 0, ax = qs[f][i].axis, dv;
            size_t c;
            if (want < 0) continue;
            cnt[want]++;
            got = rtri_winding_brute_d(m->v, m->nv, m->t, m->nt, p, &w);
            if (got != want || (want != 2 && w != wref)) {
                if (err_d < 3)
                    printf("  d %s: (%.17g, %.17g, %.17g): got %d (w %d), want %d (w %ld)\n",
                           fam_name[f], p[0], p[1], p[2], got, w, want, wref);
                err_d++;
            }
            got = rtri_bvh_winding_d(&bvh_d, p, &w);
            if (got != want || (want != 2 && w != wref)) {
                if (err_bvh_d < 3)
                    printf("  bvh d %s: (%.17g, %.17g, %.17g): got %d (w %d), want %d (w %ld)\n",
                           fam_name[f], p[0], p[1], p[2], got, w, want, wref);
                err_bvh_d++;
            }
            if (rtri_bvh_inside_d(&bvh_d, p) != want) err_bvh_d++;
            /* crossings along rays from p, direction fl(target - p), both
               precisions, against the exact count along that very ray (rays
               the reference finds meeting an edge or a vertex, or starting
               on the surface, are skipped): the count and the winding must
               be exact on every other ray, on every mesh (zero-area
               triangles too: the perturbed ray never crosses them).
               Target 0: an interior point of a random triangle
               (barycentrics 0.2 ... 0.4).  Target 1: a vertex (the ray
               passes within rounding of it).  Rays with a crossing within
               1e-9 (in t) of the origin (the counts with tmin = -1e-9 and
               1e-9 differ) are asserted too, and counted apart. */
            {
                size_t tt = (size_t)rint_in(0, (long)m->nt - 1);
                size_t tv = m->t[3 * tt + (size_t)rint_in(0, 2)];
                const double *ta = m->v + 3 * m->t[3 * tt], *tb = m->v + 3 * m->t[3 * tt + 1],
                             *tc = m->v + 3 * m->t[3 * tt + 2];
                double bu = 0.2 + 0.2 * unif(), bv = 0.2 + 0.2 * unif();
                int pr, tg;
                for (tg = 0; tg < 2; tg++)
                    for (pr = 0; pr < 2; pr++) {
                        double o[3], d[3], tgt[3];
                        long xc, xw;
                        int gc, gw;
                        for (k = 0; k < 3; k++) {
                            tgt[k] = tg ? m->v[3 * tv + k]
                                        : ta[k] + bu * (tb[k] - ta[k]) + bv * (tc[k] - ta[k]);
                            o[k] = pr ? (double)(float)p[k] : p[k];
                            d[k] = pr ? (double)((float)tgt[k] - (float)o[k]) : tgt[k] - o[k];
                        }
                        if (d[0] == 0 && d[1] == 0 && d[2] == 0) continue;
                        if (ref_count(&R, o, d, &xc, &xw) != 0) {
                            nthrough++;
                            continue;
                        }
                        if (pr) {
                            rtri_rayf ray = rtri_ray_f(rtri_vec3_f((float)o[0], (float)o[1], (float)o[2]),
                                                       rtri_vec3_f((float)d[0], (float)d[1], (float)d[2]));
                            ray.tmin = 0;
                            gc = rtri_bvh_crossings_f(&bvh_f, &ray, &gw);
                        } else {
                            rtri_rayd ray = rtri_ray_d(rtri_vec3_d(o[0], o[1], o[2]),
                                                       rtri_vec3_d(d[0], d[1], d[2]));
                            ray.tmin = 0;
                            gc = rtri_bvh_crossings_d(&bvh_d, &ray, &gw);
                        }
                        {
                            /* a crossing within 1e-9 (in t) of the origin */
                            int lo_c, hi_c, ww;
                            if (pr) {
                                rtri_rayf ray = rtri_ray_f(rtri_vec3_f((float)o[0], (float)o[1], (float)o[2]),
                                                           rtri_vec3_f((float)d[0], (float)d[1], (float)d[2]));
                                ray.tmin = -1e-9f;
                                lo_c = rtri_bvh_crossings_f(&bvh_f, &ray, &ww);
                                ray.tmin = 1e-9f;
                                hi_c = rtri_bvh_crossings_f(&bvh_f, &ray, &ww);
                            } else {
                                rtri_rayd ray = rtri_ray_d(rtri_vec3_d(o[0], o[1], o[2]),
                                                           rtri_vec3_d(d[0], d[1], d[2]));
                                ray.tmin = -1e-9;
                                lo_c = rtri_bvh_crossings_d(&bvh_d, &ray, &ww);
                                ray.tmin = 1e-9;
                                hi_c = rtri_bvh_crossings_d(&bvh_d, &ray, &ww);
                            }
                            if (lo_c != hi_c) nnear++;
                        }
                        if (tg == 0) ncross++;
                        else nvcross++;
                        if (gc == xc && gw == xw) continue;
                        if (tg == 1) {
                            if (gc != xc) nvcount++;
                            if (((gc ^ xc) & 1) != 0 || gw != xw) nvparity[pr]++;
                        }
                        err_cross++;
                        if (err_cross <= 3)
                            printf("  crossings %s to %s, %s: (%.17g, %.17g, %.17g) dir (%.17g, "
                                   "%.17g, %.17g): got %d (w %d), exact %ld (w %ld)\n",
                                   pr ? "f" : "d", tg ? "a vertex" : "a face", fam_name[f], o[0],
                                   o[1], o[2], d[0], d[1], d[2], gc, gw, xc, xw);
                    }
            }
            /* the aimed axis in both directions (3 + ax: -e_ax), and the BVH
               along each of the six directions without the retry, so every
               tie takes the rule */
            for (dv = 0; dv < 8; dv++) {
                int dir = dv < 2 ? ax + 3 * dv : dv - 2;
                got = dv < 2 ? rtri__brute_d(m->v, m->nv, m->t, m->nt, p, dir, &c, &w)
                            : rtri__bvh_inside_axis_d(&bvh_d, p, dir, 0, &w);
                if (got != want || (want != 2 && w != wref)) {
                    if (err_axis < 3)
                        printf("  d %s dir %d %s: (%.17g, %.17g, %.17g): got %d (w %d), want %d (w %ld)\n",
                               dv < 2 ? "brute" : "bvh", dir, fam_name[f], p[0], p[1], p[2], got, w,
                               want, wref);
                    err_axis++;
                }
            }
            round_to_float(p, pf, pfd);
            if (pfd[0] == p[0] && pfd[1] == p[1] && pfd[2] == p[2]) {
                want_f = want;
                wref_f = wref;
            } else {
                want_f = ref_query(&R, pfd, &wref_f);
                if (want_f < 0) continue;
            }
            nf++;
            got = rtri_winding_brute_f(m->vf, m->nv, m->t, m->nt, pf, &w);
            if (got != want_f || (want_f != 2 && w != wref_f)) {
                if (err_f < 3)
                    printf("  f %s: (%.9g, %.9g, %.9g): got %d (w %d), want %d (w %ld)\n",
                           fam_name[f], (double)pf[0], (double)pf[1], (double)pf[2], got, w,
                           want_f, wref_f);
                err_f++;
            }
            if (rtri_inside_brute_f(m->vf, m->nv, m->t, m->nt, pf) != want_f) err_f++;
            got = rtri_bvh_winding_f(&bvh_f, pf, &w);
            if (got != want_f || (want_f != 2 && w != wref_f)) {
                if (err_bvh_f < 3)
                    printf("  bvh f %s: (%.9g, %.9g, %.9g): got %d (w %d), want %d (w %ld)\n",
                           fam_name[f], (double)pf[0], (double)pf[1], (double)pf[2], got, w,
                           want_f, wref_f);
                err_bvh_f++;
            }
            if (rtri_bvh_inside_f(&bvh_f, pf) != want_f) err_bvh_f++;
            for (dv = 0; dv < 6; dv++) {
                got = rtri__bvh_inside_axis_f(&bvh_f, pf, dv, 0, &w);
                if (got != want_f || (want_f != 2 && w != wref_f)) {
                    if (err_bvh_f < 3)
                        printf("  bvh f dir %d %s: (%.9g, %.9g, %.9g): got %d (w %d), want %d (w %ld)\n",
                               dv, fam_name[f], (double)pf[0], (double)pf[1], (double)pf[2], got, w,
                               want_f, wref_f);
                    err_bvh_f++;
                }
            }
            if (rtri_inside_brute_d(m->v, m->nv, m->t, m->nt, p) != want) err_d++;
        }
        printf("  %-28s %5zu queries (in %ld, out %ld, on %ld; float %ld): errors brute d %ld, "
               "d along the aimed axis both ways and the BVH along all six %ld, f %ld; bvh d %ld, f %ld\n"
               "    crossings: errors %ld (rays to a face: %ld; to a vertex: %ld, count off on %ld, "
               "parity or winding off on %ld (d) %ld (f); %ld with a crossing within 1e-9 of the "
               "origin; skipped: %ld rays through an edge or from the surface)\n",
               fam_name[f], nq[f], cnt[1], cnt[0], cnt[2], nf, err_d, err_axis, err_f, err_bvh_d,
               err_bvh_f, err_cross, ncross, nvcross, nvcount, nvparity[0], nvparity[1], nnear,
               nthrough);
        total_errors += err_d + err_f + err_axis + err_bvh_d + err_bvh_f + err_cross;
        free(qs[f]);
    }
    ref_free(&R);
    rtri_bvh_free_d(&bvh_d);
    rtri_bvh_free_f(&bvh_f);
}

int main(int argc, char **argv)
{
    const char *data = argc > 1 && strcmp(argv[1], "-") != 0 ? argv[1] : NULL;
    const char *extra = argc > 2 && strcmp(argv[2], "-") != 0 ? argv[2] : NULL;
    long scale = argc > 3 ? atol(argv[3]) : 1;
    const char *env = getenv("RTRI_EXACT_SCALE");
    size_t per = 0;
    int k;
    mesh m;
    rng_state = 0x853c49e6748fea9bull;
    if (env) scale = atol(env);
    per = (size_t)(150 * scale);
    for (k = 0; k < 3; k++) {
        mpz_init(P[k]); mpz_init(D[k]); mpz_init(A[k]); mpz_init(B[k]); mpz_init(C[k]);
        mpz_init(N[k]); mpz_init(X[k]); mpz_init(Y[k]);
    }
    for (k = 0; k < 4; k++) mpz_init(Tm[k]);
    printf("rtri inside/outside (brute force and BVH) and BVH crossings against an exact GMP "
           "reference, %zu queries per family\n", per);

    make_box(&m, 4, 0); m.name = "box (12 triangles, [0,8]^3)"; run_mesh(&m, per); mesh_free(&m);
    make_box(&m, 4, 1); m.name = "box, split edge + zero-area triangle"; run_mesh(&m, per); mesh_free(&m);
    make_icosphere(&m, 2, 0); m.name = "icosphere 2 (float)"; run_mesh(&m, per); mesh_free(&m);
    make_icosphere(&m, 3, 0); m.name = "icosphere 3 (float)"; run_mesh(&m, per); mesh_free(&m);
    make_icosphere(&m, 2, 64); m.name = "icosphere 2 (integer, radius 64)"; run_mesh(&m, per); mesh_free(&m);
    make_ico_coincident(&m, 64); m.name = "icosphere 2 int + zero-area triangle"; run_mesh(&m, per); mesh_free(&m);
    make_torus(&m, 24, 12, 1.0, 0.35, 0); m.name = "torus 24x12 (float)"; run_mesh(&m, per); mesh_free(&m);
    make_torus(&m, 24, 12, 1.0, 0.35, 100); m.name = "torus 24x12 (integer, R 100)"; run_mesh(&m, per); mesh_free(&m);
    if (data && load_mesh(&m, data, "spot.obj")) {
        m.name = "spot";
        run_mesh(&m, per / 3 + 1);
        mesh_free(&m);
    } else {
        printf("FAIL: spot.obj not loaded from %s\n", data ? data : "(no data folder given)");
        total_errors++;
    }
    if (extra && load_mesh(&m, extra, "fandisk.obj")) {
        m.name = "fandisk";
        run_mesh(&m, per / 3 + 1);
        mesh_free(&m);
    } else {
        printf("fandisk: not present (no extra mesh folder), not checked\n");
    }
    printf("reference: %ld directions rejected as not generic, %ld disagreements\n", ref_retries,
           ref_disagree);
    total_errors += ref_disagree;
    for (k = 0; k < 3; k++) {
        mpz_clear(P[k]); mpz_clear(D[k]); mpz_clear(A[k]); mpz_clear(B[k]); mpz_clear(C[k]);
        mpz_clear(N[k]); mpz_clear(X[k]); mpz_clear(Y[k]);
    }
    for (k = 0; k < 4; k++) mpz_clear(Tm[k]);
    printf("%s: %ld errors\n", total_errors ? "FAIL" : "ok", total_errors);
    return total_errors ? 1 : 0;
}
