/* leaks.h - the watertightness test of rtri_accuracy (private to it).

   Meshes whose vertices are shared exactly: icospheres of 1,280 and 20,480
   triangles and a torus of 8,192 (tools/gen_mesh.h), randomly rotated,
   stretched and moved so that no coordinate is round, and the mesh files
   given with --mesh (data/meshes/spot.obj in every build; fandisk and the
   Stanford bunny from RTRI_MESH_DIR when there; open meshes such as the
   bunny: targets on their boundary are skipped).  Positions are rounded to the working precision once; every
   triangle refers to them by index, so neighbours share vertices bit for bit.

   The rays: tools/leak_rays.h (which also says why each must hit): every
   vertex, and one point on every edge (every 2nd on a large mesh), each
   tested against the triangles around its target with tmax = 1.001; a ray
   that misses all of them is a leak.
   The icospheres are convex: every target is also shot at from the centre
   (inside), where the same triangles all face away from the origin.
   rtri_watertight_f/_d must have zero leaks. */
#ifndef RTRI_ACC_LEAKS_H
#define RTRI_ACC_LEAKS_H
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "families.h"
#include "routines.h"
#include "mesh.h"
#include "gen_mesh.h"
#include "leak_rays.h"

typedef struct {
    char name[64];
    double *pos; /* 3 per vertex, in the working precision */
    unsigned nv, nt;
    unsigned *tri;
    int closed;
    int convex;        /* center[] is strictly inside a convex mesh */
    double center[3];
} acc_mesh;

static void *acc__alloc(size_t n, size_t size)
{
    void *p = calloc(n ? n : 1, size);
    if (!p) { fprintf(stderr, "rtri_accuracy: out of memory\n"); exit(2); }
    return p;
}

/* ---- generated meshes (tools/gen_mesh.h): icospheres and a torus ---- */
static int acc_from_gen(acc_mesh *m, rtri_mesh *g, int ok, const char *name, int convex)
{
    size_t i;
    if (!ok) {
        fprintf(stderr, "rtri_accuracy: %s: %s\n", name, g->error);
        return 0;
    }
    m->nv = (unsigned)g->nverts;
    m->nt = (unsigned)g->ntris;
    m->pos = (double *)acc__alloc(g->nverts * 3, sizeof(double));
    m->tri = (unsigned *)acc__alloc(g->ntris * 3, sizeof(unsigned));
    memcpy(m->pos, g->pos, g->nverts * 3 * sizeof(double));
    for (i = 0; i < g->ntris * 3; i++) m->tri[i] = g->tri[i];
    m->closed = 1;
    m->convex = convex; /* the icospheres: their centre (the origin) is inside */
    for (i = 0; i < 3; i++) m->center[i] = 0;
    snprintf(m->name, sizeof m->name, "%s", name);
    rtri_mesh_free(g);
    return 1;
}

/* random rotation (unit quaternion), stretch 0.3 ... 3 per axis, offset:
   coordinates stop being round numbers; then round to the precision */
static void acc_transform(acc_mesh *m, unsigned long long seed, int is_float)
{
    rtri_acc__rng r;
    double q[4], len = 0, R[3][3], s[3], off[3];
    unsigned i;
    int k;
    r.s = seed * 0x9E3779B97F4A7C15ull + 12345;
    for (k = 0; k < 4; k++) { q[k] = rtri_acc__range(&r, -1, 1); len += q[k] * q[k]; }
    len = sqrt(len);
    for (k = 0; k < 4; k++) q[k] /= len;
    R[0][0] = 1 - 2 * (q[2] * q[2] + q[3] * q[3]); R[0][1] = 2 * (q[1] * q[2] - q[0] * q[3]); R[0][2] = 2 * (q[1] * q[3] + q[0] * q[2]);
    R[1][0] = 2 * (q[1] * q[2] + q[0] * q[3]); R[1][1] = 1 - 2 * (q[1] * q[1] + q[3] * q[3]); R[1][2] = 2 * (q[2] * q[3] - q[0] * q[1]);
    R[2][0] = 2 * (q[1] * q[3] - q[0] * q[2]); R[2][1] = 2 * (q[2] * q[3] + q[0] * q[1]); R[2][2] = 1 - 2 * (q[1] * q[1] + q[2] * q[2]);
    for (k = 0; k < 3; k++) { s[k] = rtri_acc__logu(&r, -0.5, 0.5); off[k] = rtri_acc__range(&r, -3, 3); }
    for (k = 0; k < 3; k++) m->center[k] = rtri_acc__R(is_float, off[k]); /* the image of the centre */
    for (i = 0; i < m->nv; i++) {
        double p[3], o[3];
        for (k = 0; k < 3; k++) p[k] = m->pos[3 * i + k] * s[k];
        for (k = 0; k < 3; k++) o[k] = R[k][0] * p[0] + R[k][1] * p[1] + R[k][2] * p[2] + off[k];
        for (k = 0; k < 3; k++) m->pos[3 * i + k] = rtri_acc__R(is_float, o[k]);
    }
}


/* leak counts of one mesh, per routine */
typedef struct {
    char mesh[64];
    int is_float;
    long vrays, erays, crays, skipped; /* crays: from the centre of a convex mesh */
    long leaks[MAX_ROUTINES];
    long embree_leaks[2];
    int embree_done;
} acc_leak_row;

/* test one ray against the local triangles with every routine of the precision */
static void acc__local_ray(const acc_mesh *m, const double org[3], const double dir[3],
                           const unsigned *tris, unsigned ntris, int is_float, acc_leak_row *row)
{
    rtri_exact_case c;
    int ri, k;
    unsigned j;
    for (k = 0; k < 3; k++) { c.org[k] = org[k]; c.dir[k] = dir[k]; }
    c.tmin = 0;
    c.tmax = 1.001; /* the hit is within a few roundings of t = 1 */
    for (ri = 0; ri < nroutines; ri++) {
        int hit = 0;
        double out[3];
        if (routines[ri].is_float != is_float) continue;
        for (j = 0; j < ntris && !hit; j++) {
            unsigned t = tris[j];
            for (k = 0; k < 3; k++) {
                c.v0[k] = m->pos[3 * m->tri[3 * t] + k];
                c.v1[k] = m->pos[3 * m->tri[3 * t + 1] + k];
                c.v2[k] = m->pos[3 * m->tri[3 * t + 2] + k];
            }
            hit = routines[ri].fn(&c, out);
        }
        if (!hit) row->leaks[ri]++;
    }
}

#ifdef RTRI_ACC_HAVE_EMBREE
static void acc__embree_ray(acc_embree_mesh *em[2], const double org[3], const double dir[3],
                            acc_leak_row *row)
{
    float o[3], d[3], t;
    int k, rb;
    for (k = 0; k < 3; k++) { o[k] = (float)org[k]; d[k] = (float)dir[k]; }
    for (rb = 0; rb < 2; rb++)
        if (!acc_embree_mesh_hit(em[rb], o, d, 0, 1.001f, &t)) row->embree_leaks[rb]++;
}
#endif

/* the same target seen from the centre of a convex mesh: every triangle
   around it faces away from the centre (back faces), so the same covering
   argument holds from the inside */
static void acc__center_ray(const acc_mesh *m, const double target[3], const unsigned *tris,
                            unsigned ntris, int is_float, acc_leak_row *row, void *em)
{
    double dir[3];
    int k;
    if (!m->convex) return;
    for (k = 0; k < 3; k++) dir[k] = rtri_acc__R(is_float, target[k] - m->center[k]);
    row->crays++;
    acc__local_ray(m, m->center, dir, tris, ntris, is_float, row);
#ifdef RTRI_ACC_HAVE_EMBREE
    if (is_float) acc__embree_ray((acc_embree_mesh **)em, m->center, dir, row);
#else
    (void)em;
#endif
}

#ifdef RTRI_ACC_HAVE_EMBREE
#define EMB ((void *)em)
#else
#define EMB NULL
#endif
static void acc_leaks_mesh(acc_mesh *m, int is_float, unsigned long long seed, int edge_stride,
                           acc_leak_row *row)
{
    rtri_leak_mesh lm;
    unsigned *ring = (unsigned *)acc__alloc((size_t)m->nt * 3, sizeof(unsigned));
    size_t i, j;
    rtri_acc__rng r;
#ifdef RTRI_ACC_HAVE_EMBREE
    acc_embree_mesh *em[2] = {NULL, NULL};
    if (is_float) {
        float *fp = (float *)acc__alloc((size_t)m->nv * 3, sizeof(float));
        for (i = 0; i < m->nv * 3; i++) fp[i] = (float)m->pos[i];
        em[0] = acc_embree_mesh_new(fp, m->nv, m->tri, m->nt, 0);
        em[1] = acc_embree_mesh_new(fp, m->nv, m->tri, m->nt, 1);
        free(fp);
        row->embree_done = 1;
    }
#endif
    if (!rtri_leak_init(&lm, m->pos, m->nv, m->tri, m->nt, is_float)) {
        fprintf(stderr, "rtri_accuracy: out of memory\n");
        exit(2);
    }
    r.s = seed ^ 0x5851F42D4C957F2Dull;
    memset(row->leaks, 0, sizeof row->leaks);
    snprintf(row->mesh, sizeof row->mesh, "%s", m->name);
    row->is_float = is_float;
    row->skipped += (long)lm.nbad_edges; /* boundary, non-manifold */
    /* vertex targets */
    for (i = 0; i < m->nv; i++) {
        double v[3], org[3], dir[3];
        size_t r0 = lm.ring_start[i], nr = lm.ring_start[i + 1] - r0;
        int ok = rtri_leak_vertex(&lm, i, v, org, dir);
        if (ok == 0) continue; /* unused vertex */
        if (ok < 0) { row->skipped++; continue; }
        for (j = 0; j < nr; j++) ring[j] = (unsigned)RTRI_LEAK_TRI(lm.ring[r0 + j]);
        row->vrays++;
        acc__local_ray(m, org, dir, ring, (unsigned)nr, is_float, row);
        acc__center_ray(m, v, ring, (unsigned)nr, is_float, row, EMB);
#ifdef RTRI_ACC_HAVE_EMBREE
        if (is_float) acc__embree_ray(em, org, dir, row);
#endif
    }
    /* edge targets: one point on every edge_stride-th edge */
    for (i = 0; i < lm.nedges; i++) {
        unsigned pair[2];
        double n[3], p[3], org[3], dir[3];
        if (i % (unsigned)edge_stride) continue;
        if (!rtri_leak_edge_normal(&lm, i, n)) { row->skipped++; continue; }
        rtri_leak_edge_ray(&lm, i, n, rtri_acc__range(&r, 0.05, 0.95), p, org, dir);
        pair[0] = (unsigned)lm.edges[i].t[0];
        pair[1] = (unsigned)lm.edges[i].t[1];
        row->erays++;
        acc__local_ray(m, org, dir, pair, 2, is_float, row);
        acc__center_ray(m, p, pair, 2, is_float, row, EMB);
#ifdef RTRI_ACC_HAVE_EMBREE
        if (is_float) acc__embree_ray(em, org, dir, row);
#endif
    }
#ifdef RTRI_ACC_HAVE_EMBREE
    acc_embree_mesh_free(em[0]);
    acc_embree_mesh_free(em[1]);
#endif
    rtri_leak_free(&lm);
    free(ring);
}

static void acc_mesh_free(acc_mesh *m)
{
    free(m->pos);
    free(m->tri);
    m->pos = NULL;
    m->tri = NULL;
}

/* 1 on success, 0 (with a message) when the file cannot be read */
static int acc_load_mesh(acc_mesh *m, const char *path, int is_float)
{
    rtri_mesh rm;
    size_t i;
    const char *base = strrchr(path, '/');
    char why[200];
    if (!rtri_mesh_load(&rm, path)) {
        fprintf(stderr, "rtri_accuracy: %s\n", rm.error);
        return 0;
    }
    m->nv = (unsigned)rm.nverts;
    m->nt = (unsigned)rm.ntris;
    m->pos = (double *)acc__alloc(rm.nverts * 3, sizeof(double));
    m->tri = (unsigned *)acc__alloc(rm.ntris * 3, sizeof(unsigned));
    for (i = 0; i < rm.nverts * 3; i++) m->pos[i] = rtri_acc__R(is_float, rm.pos[i]);
    for (i = 0; i < rm.ntris * 3; i++) m->tri[i] = rm.tri[i];
    m->closed = rtri_mesh_closed(&rm, why, sizeof why); /* open: boundary targets are skipped */
    m->convex = 0;
    snprintf(m->name, sizeof m->name, "%s", base ? base + 1 : path);
    rtri_mesh_free(&rm);
    return 1;
}

#define ACC_MAX_LEAK_ROWS 32
static acc_leak_row leak_rows[ACC_MAX_LEAK_ROWS];
static int n_leak_rows;

/* runs the generated meshes and the mesh files in both precisions;
   returns the number of files that could not be loaded */
static int acc_leaks_run(const char *const *files, int nfiles, unsigned long long seed)
{
    int pf, failed = 0;
    for (pf = 1; pf >= 0; pf--) {
        int lv, fi;
        acc_mesh m;
        rtri_mesh g;
        for (lv = 3; lv <= 5; lv += 2) { /* 1,280 and 20,480 triangles */
            char name[64];
            snprintf(name, sizeof name, "icosphere %u", 20u << (2 * lv));
            if (!acc_from_gen(&m, &g, rtri_gen_icosphere(&g, lv), name, 1)) { failed++; continue; }
            acc_transform(&m, seed + (unsigned long long)lv, pf);
            acc_leaks_mesh(&m, pf, seed, 1, &leak_rows[n_leak_rows++]);
            acc_mesh_free(&m);
        }
        /* genus 1, not convex, 8,192 triangles */
        if (acc_from_gen(&m, &g, rtri_gen_torus(&g, 128, 32, 1.0, 0.3), "torus 8,192", 0)) {
            acc_transform(&m, seed + 7, pf);
            acc_leaks_mesh(&m, pf, seed, 1, &leak_rows[n_leak_rows++]);
            acc_mesh_free(&m);
        } else {
            failed++;
        }
        for (fi = 0; fi < nfiles; fi++) {
            if (n_leak_rows == ACC_MAX_LEAK_ROWS) {
                fprintf(stderr, "rtri_accuracy: too many meshes (at most %d rows)\n", ACC_MAX_LEAK_ROWS);
                failed++;
                break;
            }
            if (!acc_load_mesh(&m, files[fi], pf)) { failed++; continue; }
            /* a large mesh (the bunny: 104k edges): every 2nd edge keeps the test short */
            acc_leaks_mesh(&m, pf, seed, m.nt > 50000 ? 2 : 1, &leak_rows[n_leak_rows++]);
            acc_mesh_free(&m);
        }
    }
    return failed;
}

static void acc_leaks_table(FILE *f, int markdown)
{
    int i, ri;
    if (markdown) {
        fprintf(f, "\n## Leaks on closed and open meshes\n\n");
        fprintf(f, "Rays aimed exactly at vertices and at points on edges, from the side all "
                   "triangles around the target face (tools/leak_rays.h explains why each "
                   "must hit); a leak is a ray that hits none of them at or before the target. "
                   "Embree is tested on the whole mesh (one scene, tfar = 1.001).  "
                   "rtri_watertight must have 0.\n\n");
        fprintf(f, "| mesh | precision | vertex rays | edge rays | rays from the centre | skipped targets |");
        for (ri = 0; ri < nroutines; ri++) fprintf(f, " %s |", routines[ri].name);
#ifdef RTRI_ACC_HAVE_EMBREE
        fprintf(f, " embree (mesh) | embree robust (mesh) |");
#endif
        fprintf(f, "\n|---|---|--:|--:|--:|--:|");
        for (ri = 0; ri < nroutines; ri++) fprintf(f, "--:|");
#ifdef RTRI_ACC_HAVE_EMBREE
        fprintf(f, "--:|--:|");
#endif
        fprintf(f, "\n");
    } else
        fprintf(f, "\nLEAKS (rays that hit nothing at or before the target)\n");
    for (i = 0; i < n_leak_rows; i++) {
        acc_leak_row *row = &leak_rows[i];
        if (markdown) {
            fprintf(f, "| %s | %s | %ld | %ld | %ld | %ld |", row->mesh, row->is_float ? "float" : "double",
                    row->vrays, row->erays, row->crays, row->skipped);
            for (ri = 0; ri < nroutines; ri++)
                if (routines[ri].is_float == row->is_float) fprintf(f, " %ld |", row->leaks[ri]);
                else fprintf(f, " |");
#ifdef RTRI_ACC_HAVE_EMBREE
            if (row->embree_done) fprintf(f, " %ld | %ld |", row->embree_leaks[0], row->embree_leaks[1]);
            else fprintf(f, " | |");
#endif
            fprintf(f, "\n");
        } else {
            fprintf(f, "%-20s %-6s vertex rays %6ld edge rays %6ld centre rays %6ld skipped %5ld:", row->mesh,
                    row->is_float ? "float" : "double", row->vrays, row->erays, row->crays, row->skipped);
            for (ri = 0; ri < nroutines; ri++)
                if (routines[ri].is_float == row->is_float) fprintf(f, " %s %ld", routines[ri].name, row->leaks[ri]);
#ifdef RTRI_ACC_HAVE_EMBREE
            if (row->embree_done) fprintf(f, " embree(mesh) %ld embree robust(mesh) %ld", row->embree_leaks[0], row->embree_leaks[1]);
#endif
            fprintf(f, "\n");
        }
    }
}
#endif
