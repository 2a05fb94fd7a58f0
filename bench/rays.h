/* rays.h - the per-mesh ray sets of rtri_bench's BVH section, stored so every
   kernel traces the same rays (float rays, their exact double copies, tmin
   and tmax per ray).

     rb_rays_primary   R x R rays of a pinhole camera framing the mesh's
                       bounding sphere (the sphere just fills the square image)
     rb_rays_bounce    from the primary hits: R x R diffuse rays (cosine-
                       weighted about the normal on the incoming side) and R x R
                       shadow rays (any hit, toward a point light outside the
                       sphere, tmax = the light's distance); the hit points are
                       used in pixel order, cycling when fewer than R x R hit
     rb_rays_leak      rays aimed at vertices and edge points of a closed mesh
                       (tools/leak_rays.h): a miss is a leak

   The mesh: float vertices (3 per vertex, shared exactly by the triangles
   that use them) and 3 unsigned indices per triangle.  Private to the bench. */
#ifndef RTRI_BENCH_RAYS_H
#define RTRI_BENCH_RAYS_H
#include <float.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "bench.h"
#include "../tools/leak_rays.h"

typedef struct rb_mesh_view {
    const float *v;      /* 3 per vertex */
    size_t nverts;
    const unsigned *tri; /* 3 per triangle */
    size_t ntris;
    double c[3], radius; /* centre and radius of the bounding box's sphere */
    double size;         /* S: the largest |coordinate| of the mesh and the camera */
    double eye[3];
} rb_mesh_view;

static void rb_rays_alloc(rb_rayset *s, const char *name, size_t n, int any)
{
    s->name = name;
    s->n = n;
    s->any = any;
    s->rf = (float *)rb_alloc(6 * (n ? n : 1), sizeof(float));
    s->rd = (double *)rb_alloc(6 * (n ? n : 1), sizeof(double));
    s->tmin = (double *)rb_alloc(n ? n : 1, sizeof(double));
    s->tmax = (double *)rb_alloc(n ? n : 1, sizeof(double));
}

static void rb_rays_free(rb_rayset *s)
{
    free(s->rf); free(s->rd); free(s->tmin); free(s->tmax);
    memset(s, 0, sizeof *s);
}

/* ray r from org along dir (both rounded to float once), [tmin, tmax] */
static void rb_rays_set(rb_rayset *s, size_t r, const double org[3], const double dir[3], double tmin, double tmax)
{
    int k;
    for (k = 0; k < 3; k++) {
        s->rf[6 * r + k] = (float)org[k];
        s->rf[6 * r + 3 + k] = (float)dir[k];
    }
    for (k = 0; k < 6; k++) s->rd[6 * r + k] = (double)s->rf[6 * r + k];
    s->tmin[r] = (double)(float)tmin;
    s->tmax[r] = tmax < HUGE_VAL ? (double)(float)tmax : HUGE_VAL;
}

static double rb_rays_dot(const double *a, const double *b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
static void rb_rays_cross(const double *a, const double *b, double *c)
{
    c[0] = a[1] * b[2] - a[2] * b[1];
    c[1] = a[2] * b[0] - a[0] * b[2];
    c[2] = a[0] * b[1] - a[1] * b[0];
}
static double rb_rays_unit(double *a)
{
    double l = sqrt(rb_rays_dot(a, a));
    int k;
    if (l > 0)
        for (k = 0; k < 3; k++) a[k] /= l;
    return l;
}

/* unit normal of triangle t (zero for a degenerate one) */
static void rb_rays_normal(const rb_mesh_view *m, size_t t, double n[3])
{
    const float *a = m->v + 3 * (size_t)m->tri[3 * t], *b = m->v + 3 * (size_t)m->tri[3 * t + 1],
                *c = m->v + 3 * (size_t)m->tri[3 * t + 2];
    double e1[3], e2[3];
    int k;
    for (k = 0; k < 3; k++) { e1[k] = (double)b[k] - a[k]; e2[k] = (double)c[k] - a[k]; }
    rb_rays_cross(e1, e2, n);
    rb_rays_unit(n);
}

/* the bounding sphere, the camera and the scene size; 0 for an empty or
   non-finite mesh */
static int rb_rays_view(rb_mesh_view *m)
{
    double lo[3] = {HUGE_VAL, HUGE_VAL, HUGE_VAL}, hi[3] = {-HUGE_VAL, -HUGE_VAL, -HUGE_VAL}, view[3] = {0.6, 0.45, 1.3};
    size_t i;
    int k;
    for (i = 0; i < 3 * m->ntris; i++) {
        const float *p = m->v + 3 * (size_t)m->tri[i];
        for (k = 0; k < 3; k++) {
            if (p[k] < lo[k]) lo[k] = p[k];
            if (p[k] > hi[k]) hi[k] = p[k];
        }
    }
    m->radius = 0;
    for (k = 0; k < 3; k++) {
        m->c[k] = 0.5 * (lo[k] + hi[k]);
        m->radius += 0.25 * (hi[k] - lo[k]) * (hi[k] - lo[k]);
    }
    m->radius = sqrt(m->radius);
    if (!(m->radius > 0 && m->radius < 1e30)) return 0;
    rb_rays_unit(view);
    m->size = 0;
    for (k = 0; k < 3; k++) {
        m->eye[k] = m->c[k] + 2.5 * m->radius * view[k];
        if (fabs(lo[k]) > m->size) m->size = fabs(lo[k]);
        if (fabs(hi[k]) > m->size) m->size = fabs(hi[k]);
        if (fabs(m->eye[k]) > m->size) m->size = fabs(m->eye[k]);
    }
    return 1;
}

/* R x R camera rays from m->eye at the centre; the image square's half-size
   at unit distance is tan(asin(radius / D)), D the eye's distance, so the
   bounding sphere touches the image's edges */
static void rb_rays_primary(const rb_mesh_view *m, int R, rb_rayset *s)
{
    double fw[3], up[3] = {0, 1, 0}, x[3], y[3], D, h;
    int i, j, k;
    rb_rays_alloc(s, "primary", (size_t)R * (size_t)R, 0);
    for (k = 0; k < 3; k++) fw[k] = m->c[k] - m->eye[k];
    D = rb_rays_unit(fw);
    h = m->radius / sqrt(D * D - m->radius * m->radius);
    rb_rays_cross(fw, up, x);
    rb_rays_unit(x);
    rb_rays_cross(x, fw, y);
    for (j = 0; j < R; j++)
        for (i = 0; i < R; i++) {
            double px = h * (2.0 * (i + 0.5) / R - 1.0), py = h * (1.0 - 2.0 * (j + 0.5) / R), d[3];
            for (k = 0; k < 3; k++) d[k] = fw[k] + px * x[k] + py * y[k];
            rb_rays_set(s, (size_t)j * (size_t)R + (size_t)i, m->eye, d, 0, HUGE_VAL);
        }
}

/* the point of primary ray r at its hit, moved off the surface to the side
   the ray came from; n: the unit normal on that side */
static void rb_rays_offset_point(const rb_mesh_view *m, const rb_rayset *prim, size_t r, const rb_bvh_hit *hit,
                                 double p[3], double n[3])
{
    const double *q = prim->rd + 6 * r;
    /* p = o + t d with t within 2u relative: p is within 2u|t d| + u|p| <= 5u S of the surface (S = m->size,
       u = float's unit roundoff); 32 u S clears that 6x and is far below the size of any triangle the rays see */
    double eps = 32.0 * (FLT_EPSILON * 0.5) * m->size;
    int k;
    rb_rays_normal(m, hit->prim, n);
    if (rb_rays_dot(n, q + 3) > 0)
        for (k = 0; k < 3; k++) n[k] = -n[k];
    for (k = 0; k < 3; k++) p[k] = q[k] + hit->t * q[3 + k] + eps * n[k];
}

/* the diffuse and shadow sets from the primary hits (closest, hit[r] for
   primary ray r); returns the number of primary hits (0: no set made) */
static size_t rb_rays_bounce(const rb_mesh_view *m, const rb_rayset *prim, const rb_bvh_hit *hit, int R,
                             unsigned long long seed, rb_rayset *diffuse, rb_rayset *shadow)
{
    size_t n = (size_t)R * (size_t)R, nh = 0, nlit = 0, r, i;
    size_t *hits = (size_t *)rb_alloc(prim->n, sizeof(size_t)), *lit = (size_t *)rb_alloc(prim->n, sizeof(size_t));
    double light[3], dl[3] = {-0.4, 1.0, 0.3};
    rb_rng g;
    int k;
    g.s = seed * 0x9E3779B97F4A7C15ull + 0xB0B0;
    rb_rays_unit(dl);
    for (k = 0; k < 3; k++) light[k] = m->c[k] + 3.0 * m->radius * dl[k];
    for (r = 0; r < prim->n; r++) {
        double p[3], nn[3], l[3];
        if (hit[r].prim == RB_MISS) continue;
        hits[nh++] = r;
        rb_rays_offset_point(m, prim, r, &hit[r], p, nn);
        for (k = 0; k < 3; k++) l[k] = light[k] - p[k];
        if (rb_rays_dot(l, nn) > 0) lit[nlit++] = r; /* a renderer asks only points that face the light */
    }
    if (!nh) {
        free(hits);
        free(lit);
        return 0;
    }
    if (!nlit) {
        memcpy(lit, hits, nh * sizeof *hits);
        nlit = nh;
    }
    rb_rays_alloc(diffuse, "diffuse", n, 0);
    rb_rays_alloc(shadow, "shadow", n, 1);
    for (i = 0; i < n; i++) {
        double p[3], nn[3], t1[3], t2[3], d[3], a[3] = {1, 0, 0}, u1 = rb_uni(&g), u2 = rb_uni(&g), rr, phi, dist;
        r = hits[i % nh];
        rb_rays_offset_point(m, prim, r, &hit[r], p, nn);
        /* cosine-weighted about nn: a uniform point of the unit disc lifted to the hemisphere */
        if (fabs(nn[0]) > 0.6) { a[0] = 0; a[1] = 1; }
        rb_rays_cross(nn, a, t1);
        rb_rays_unit(t1);
        rb_rays_cross(nn, t1, t2);
        rr = sqrt(u1);
        phi = 2.0 * 3.14159265358979323846 * u2;
        for (k = 0; k < 3; k++) d[k] = rr * cos(phi) * t1[k] + rr * sin(phi) * t2[k] + sqrt(1.0 - u1) * nn[k];
        rb_rays_set(diffuse, i, p, d, 0, HUGE_VAL);
        r = lit[i % nlit];
        rb_rays_offset_point(m, prim, r, &hit[r], p, nn);
        for (k = 0; k < 3; k++) d[k] = light[k] - p[k];
        dist = rb_rays_unit(d);
        rb_rays_set(shadow, i, p, d, 0, dist);
    }
    free(hits);
    free(lit);
    return nh;
}

/* leak rays (the mesh must be closed; tools/leak_rays.h makes each ray and
   says why a miss is a leak): every vertex that qualifies (every k-th past
   cap) and one point of every edge shared by two triangles (likewise, if it
   qualifies), tmax 1.001 */
static void rb_rays_leak(const rb_mesh_view *m, size_t cap, unsigned long long seed, rb_rayset *s)
{
    size_t nv = m->nverts, i, n = 0, nvt = 0, stride;
    double *pos = (double *)rb_alloc(3 * (nv ? nv : 1), sizeof(double)), t[3], o[3], d[3], nn[3];
    rtri_leak_mesh lm;
    rb_rng g;
    for (i = 0; i < 3 * nv; i++) pos[i] = (double)m->v[i];
    if (!rtri_leak_init(&lm, pos, nv, m->tri, m->ntris, 1)) { fprintf(stderr, "rtri_bench: out of memory\n"); exit(2); }
    g.s = seed * 0x9E3779B97F4A7C15ull + 0x1EA6;
    for (i = 0; i < nv; i++) nvt += rtri_leak_vertex(&lm, i, t, o, d) == 1;
    rb_rays_alloc(s, "leak", (nvt < cap ? nvt : cap) + (lm.nedges < cap ? lm.nedges : cap), 0);
    stride = nvt > cap ? (nvt + cap - 1) / cap : 1;
    for (i = 0, nvt = 0; i < nv && n < s->n; i++) {
        if (rtri_leak_vertex(&lm, i, t, o, d) != 1 || nvt++ % stride) continue;
        rb_rays_set(s, n++, o, d, 0, 1.001);
    }
    stride = lm.nedges > cap ? (lm.nedges + cap - 1) / cap : 1;
    for (i = 0; i < lm.nedges && n < s->n; i++) {
        if (i % stride || !rtri_leak_edge_normal(&lm, i, nn)) continue;
        rtri_leak_edge_ray(&lm, i, nn, (double)(float)(0.05 + 0.9 * rb_uni(&g)), t, o, d);
        rb_rays_set(s, n++, o, d, 0, 1.001);
    }
    s->n = n;
    rtri_leak_free(&lm);
    free(pos);
}
#endif
