/* section_bvh.c - rtri_bench's BVH section (--only bvh): one ray against a
   whole mesh, rtri_bvh (float and double, each instruction set the CPU has)
   beside Embree's default and robust BVHs on one thread.

   Per mesh: build time (median CPU time, the kernels in turn, and its ratio
   to Embree default's per repetition) and memory per triangle; Mrays/s on the three
   ray sets of bench/rays.h (primary, diffuse, shadow), the kernels run
   interleaved in every repetition so the machine's noise hits all alike, and
   the speed over Embree default's taken per repetition (median, min, max).
   Checks, on the same rays:
     - every ray against Embree robust; disagreements classified by main.c's
       rb_classify: within rounding of an edge or of equal t, equal t on a
       duplicated triangle, REAL (shadow rays: where the occlusion answers
       differ, both closest hits in [tmin, tmax] are classified)
     - a sample against the brute force rtri_batch_watertight_* over every
       triangle: index and bits of t, u, v must be equal (shadow rays: the
       hit/miss answer; any hitting triangle may be returned)
     - leaks: rays aimed at vertices and edge points of a closed mesh that
       hit nothing (rb_rays_leak)
   A REAL disagreement of rtri_bvh, any brute-force difference and any
   rtri_bvh leak make the run fail (exit 1). */
#define _POSIX_C_SOURCE 200112L /* clock_gettime */
#include <float.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include "rtri.h"
#include "bench.h"
#include "rays.h"
#include "../tools/mesh.h"
#include "../tools/gen_mesh.h"

int rb_mesh_get(rtri_mesh *m, const char *path); /* main.c: a file or gen:KIND */

#define RB_BVH_MAXK 16
#define RB_BVH_U32 (FLT_EPSILON * 0.5)
/* brute-force tests per ray set and precision: caps the sample on big meshes */
#define RB_BVH_BRUTE_TESTS 4e8
/* leak targets per mesh: vertices, and as many edge points */
#define RB_BVH_LEAK_CAP 50000

enum { RB_K_RTRI_F, RB_K_RTRI_D, RB_K_EMB_DEFAULT, RB_K_EMB_ROBUST };

typedef struct rb_bk {
    char name[40];
    int kind, precision;
    const rb_bvh_ops *ops;
    void *bvh;
    double build_ms;
    double build_x, build_x_min, build_x_max; /* ms over Embree default's in the same repetition */
    size_t bytes, kept;
} rb_bk;

/* ---------------- Embree, one thread ---------------- */
#ifdef RB_HAVE_EMBREE
#include "embree_ray.h"
static long long rb_emb_live; /* bytes Embree holds, from its memory monitor */
static bool rb_emb_monitor(void *ptr, ssize_t bytes, bool post)
{
    (void)ptr;
    (void)post;
    rb_emb_live += (long long)bytes; /* negative on a free */
    return true;
}
static RTCDevice rb_emb_dev;
typedef struct { RTCScene scene; } rb_emb;

static int rb_emb_device(void)
{
    if (rb_emb_dev) return 1;
    rb_emb_dev = rtri_embree_device("threads=1");
    if (!rb_emb_dev) return 0;
    rtcSetDeviceMemoryMonitorFunction(rb_emb_dev, rb_emb_monitor, NULL);
    return 1;
}

/* the mesh as Embree's indexed triangle geometry on the bench's own buffers
   (shared: the monitor then counts only what Embree builds) */
static void *rb_emb_build(const float *vpad, size_t nverts, const unsigned *tri, size_t ntris, int robust,
                          size_t *bytes)
{
    rb_emb *e = (rb_emb *)calloc(1, sizeof *e);
    RTCGeometry g;
    long long before = rb_emb_live;
    if (!e || !rb_emb_device()) { free(e); return NULL; }
    g = rtcNewGeometry(rb_emb_dev, RTC_GEOMETRY_TYPE_TRIANGLE);
    rtcSetSharedGeometryBuffer(g, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3, vpad, 0, 3 * sizeof(float), nverts);
    rtcSetSharedGeometryBuffer(g, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3, tri, 0, 3 * sizeof(unsigned), ntris);
    e->scene = rtri_embree_scene(rb_emb_dev, g, robust);
    if (!e->scene) {
        free(e);
        return NULL;
    }
    *bytes = rb_emb_live > before ? (size_t)(rb_emb_live - before) : 0;
    return e;
}
static void rb_emb_free(void *p)
{
    rb_emb *e = (rb_emb *)p;
    if (!e) return;
    rtcReleaseScene(e->scene);
    free(e);
}
static void rb_emb_trace(const void *p, const rb_rayset *set, size_t r0, size_t r1, int any, rb_bvh_hit *out)
{
    const rb_emb *e = (const rb_emb *)p;
    size_t r;
    rtri_embree_args args;
    rtri_embree_args_init(&args);
    for (r = r0; r < r1; r++) {
        const float *q = set->rf + 6 * r, t0 = (float)set->tmin[r], t1 = (float)set->tmax[r];
        float t, u, v;
        unsigned prim;
        out[r].u = out[r].v = 0;
        if (any) { /* which triangle occludes is not reported */
            int hit = rtri_embree_occluded(e->scene, &args, q, q + 3, t0, t1);
            out[r].prim = hit ? 0 : RB_MISS;
            out[r].t = hit ? NAN : HUGE_VAL;
        } else if (rtri_embree_closest(e->scene, &args, q, q + 3, t0, t1, &t, &u, &v, &prim)) {
            out[r].prim = prim;
            out[r].t = (double)t;
            out[r].u = (double)u;
            out[r].v = (double)v;
        } else {
            out[r].prim = RB_MISS;
            out[r].t = HUGE_VAL;
        }
    }
}
#endif

/* ---------------- the kernels' common face ---------------- */

typedef struct rb_bmesh {
    rb_mesh_view view;
    float *vf, *vpad; /* vertices; vpad: the same with 16 bytes of slack (Embree reads past the last) */
    double *vd;       /* vf converted exactly */
    unsigned *tri;
    double *soup;     /* 9 doubles per triangle, for rb_classify */
    int closed;
} rb_bmesh;

static void *rb_bk_build(rb_bk *k, const rb_bmesh *m, size_t *bytes, size_t *kept, int *err)
{
    *err = 0;
    *kept = m->view.ntris;
    switch (k->kind) {
    case RB_K_RTRI_F: return k->ops->build_f(m->vf, m->view.nverts, m->tri, m->view.ntris, bytes, kept, err);
    case RB_K_RTRI_D: return k->ops->build_d(m->vd, m->view.nverts, m->tri, m->view.ntris, bytes, kept, err);
#ifdef RB_HAVE_EMBREE
    default: return rb_emb_build(m->vpad, m->view.nverts, m->tri, m->view.ntris, k->kind == RB_K_EMB_ROBUST, bytes);
#else
    default: return NULL;
#endif
    }
}
static void rb_bk_free(rb_bk *k)
{
    if (!k->bvh) return;
    if (k->kind == RB_K_RTRI_F) k->ops->free_f(k->bvh);
    else if (k->kind == RB_K_RTRI_D) k->ops->free_d(k->bvh);
#ifdef RB_HAVE_EMBREE
    else rb_emb_free(k->bvh);
#endif
    k->bvh = NULL;
}
/* any: RTRI_ANY_HIT / rtcOccluded1 */
static void rb_bk_trace(const rb_bk *k, const rb_rayset *s, size_t r0, size_t r1, int any, rb_bvh_hit *out)
{
    if (k->kind == RB_K_RTRI_F) k->ops->trace_f(k->bvh, s, r0, r1, any ? RTRI_ANY_HIT : 0, out);
    else if (k->kind == RB_K_RTRI_D) k->ops->trace_d(k->bvh, s, r0, r1, any ? RTRI_ANY_HIT : 0, out);
#ifdef RB_HAVE_EMBREE
    else rb_emb_trace(k->bvh, s, r0, r1, any, out);
#endif
}

/* ---------------- statistics ---------------- */

static int rb_bcmp(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return x < y ? -1 : x > y;
}
/* the process's CPU time in seconds (user and system, every thread): the
   builds are timed by it, as on a shared machine the wall clock also counts
   other jobs' time slices; on an idle one the two agree (one thread) */
static double rb_cpu_now(void)
{
#if defined(CLOCK_PROCESS_CPUTIME_ID)
    struct timespec ts;
    if (clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts) == 0) return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
#endif
    return rb_now();
}

static double rb_bmedian(const double *v, int n)
{
    double *w = (double *)rb_alloc((size_t)n, sizeof(double)), m;
    memcpy(w, v, (size_t)n * sizeof *w);
    qsort(w, (size_t)n, sizeof *w, rb_bcmp);
    m = n % 2 ? w[n / 2] : 0.5 * (w[n / 2 - 1] + w[n / 2]);
    free(w);
    return m;
}
static void rb_bminmax(const double *v, int n, double *lo, double *hi)
{
    int i;
    *lo = HUGE_VAL;
    *hi = -HUGE_VAL;
    for (i = 0; i < n; i++) {
        if (v[i] < *lo) *lo = v[i];
        if (v[i] > *hi) *hi = v[i];
    }
}

static rb_hit rb_as_hit(rb_bvh_hit h)
{
    rb_hit r;
    r.prim = h.prim;
    r.t = h.t;
    return r;
}
static int rb_same_bits(double a, double b) { return memcmp(&a, &b, sizeof a) == 0; }

/* ---------------- one mesh ---------------- */

static void rb_bmesh_free(rb_bmesh *bm)
{
    free(bm->vf); free(bm->vpad); free(bm->vd); free(bm->tri); free(bm->soup);
    memset(bm, 0, sizeof *bm);
}

static int rb_bmesh_load(const char *path, rb_bmesh *bm)
{
    rtri_mesh m;
    size_t i;
    char why[256];
    memset(bm, 0, sizeof *bm);
    if (!rb_mesh_get(&m, path)) {
        fprintf(stderr, "rtri_bench: %s\n", m.error);
        return 2;
    }
    if (m.ntris == 0 || m.ntris > 0xFFFFFFFFu / 3 || m.nverts > 0xFFFFFFFFu) {
        fprintf(stderr, "rtri_bench: %s: %zu triangles: the BVH section needs 1 ... %u\n", path, m.ntris,
                0xFFFFFFFFu / 3);
        rtri_mesh_free(&m);
        return 2;
    }
    bm->vf = (float *)rb_alloc(3 * m.nverts, sizeof(float));
    bm->vpad = (float *)rb_alloc(3 * m.nverts + 4, sizeof(float));
    bm->vd = (double *)rb_alloc(3 * m.nverts, sizeof(double));
    bm->tri = (unsigned *)rb_alloc(3 * m.ntris, sizeof(unsigned));
    bm->soup = (double *)rb_alloc(9 * m.ntris, sizeof(double));
    for (i = 0; i < 3 * m.nverts; i++) {
        bm->vf[i] = (float)m.pos[i];
        if (!(fabsf(bm->vf[i]) < 1e16f)) { /* Embree's limit is 1.8e18; the rays go 2.5 radii out */
            fprintf(stderr, "rtri_bench: %s: a vertex coordinate is not finite or too large (%g): the BVH section "
                            "needs coordinates below 1e16\n", path, m.pos[i]);
            rtri_mesh_free(&m);
            rb_bmesh_free(bm);
            return 2;
        }
        bm->vpad[i] = bm->vf[i];
        bm->vd[i] = (double)bm->vf[i];
    }
    memset(bm->vpad + 3 * m.nverts, 0, 4 * sizeof(float));
    for (i = 0; i < 3 * m.ntris; i++) bm->tri[i] = m.tri[i];
    for (i = 0; i < 9 * m.ntris; i++) bm->soup[i] = bm->vd[3 * (size_t)m.tri[i / 3] + i % 3];
    bm->closed = rtri_mesh_closed(&m, why, sizeof why);
    bm->view.v = bm->vf;
    bm->view.nverts = m.nverts;
    bm->view.tri = bm->tri;
    bm->view.ntris = m.ntris;
    rtri_mesh_free(&m);
    if (!rb_rays_view(&bm->view)) {
        fprintf(stderr, "rtri_bench: %s: every vertex is at the same point: no view of it\n", path);
        rb_bmesh_free(bm);
        return 2;
    }
    return 0;
}

/* the rb_scene that rb_compare / rb_classify read: the soup and the rays */
static rb_scene rb_bscene(const rb_bmesh *bm, const rb_rayset *s)
{
    rb_scene sc;
    memset(&sc, 0, sizeof sc);
    sc.ntris = bm->view.ntris;
    sc.td = bm->soup;
    sc.nrays = s->n;
    sc.rf = s->rf;
    sc.rd = s->rd;
    return sc;
}

/* ray set s: time every kernel (interleaved), check them; rows added */
static void rb_bvh_set(const rb_bvh_opts *o, const char *base, const rb_bmesh *bm, const rb_rayset *s, rb_bk *ks,
                       int nk, int iref_default, int iref_robust, int ibest_f, int ibest_d)
{
    rb_bvh_hit **out = (rb_bvh_hit **)rb_alloc((size_t)nk, sizeof *out);
    double **ts = (double **)rb_alloc((size_t)nk, sizeof *ts);
    rb_scene sc = rb_bscene(bm, s);
    size_t nsample = o->sample, j, *which;
    rb_bvh_hit *brute[2] = {NULL, NULL};
    int reps = o->reps, i, rep;
    /* the sample: evenly strided, at most RB_BVH_BRUTE_TESTS tests */
    if ((double)nsample * (double)bm->view.ntris > RB_BVH_BRUTE_TESTS)
        nsample = (size_t)(RB_BVH_BRUTE_TESTS / (double)bm->view.ntris);
    if (nsample < 16 && o->sample >= 16) nsample = 16;
    if (nsample > s->n) nsample = s->n;
    which = (size_t *)rb_alloc(nsample ? nsample : 1, sizeof(size_t));
    for (j = 0; j < nsample; j++) which[j] = j * s->n / nsample;
    for (i = 0; i < nk; i++) {
        out[i] = (rb_bvh_hit *)rb_alloc(s->n, sizeof(rb_bvh_hit));
        ts[i] = (double *)rb_alloc((size_t)reps, sizeof(double));
    }
    /* the first pass: its answers are the ones checked */
    for (i = 0; i < nk; i++) {
        rb_progress("bvh %s %s: %s", base, s->name, ks[i].name);
        rb_bk_trace(&ks[i], s, 0, s->n, s->any, out[i]);
    }
    for (rep = 0; rep < reps; rep++) {
        rb_progress("bvh %s %s: repetition %d/%d", base, s->name, rep + 1, reps);
        for (i = 0; i < nk; i++) {
            double t0 = rb_now();
            rb_bk_trace(&ks[i], s, 0, s->n, s->any, out[i]);
            ts[i][rep] = rb_now() - t0;
        }
    }
    /* the brute force on the sample, with the most capable build's batch */
    for (i = 0; i < 2; i++) {
        int ib = i == 0 ? ibest_f : ibest_d;
        unsigned fl = s->any ? RTRI_ANY_HIT : 0;
        int ok;
        if (ib < 0 || !nsample) continue;
        rb_progress("bvh %s %s: brute force on %zu rays", base, s->name, nsample);
        brute[i] = (rb_bvh_hit *)rb_alloc(nsample, sizeof(rb_bvh_hit));
        ok = i == 0 ? ks[ib].ops->brute_f(bm->vf, bm->view.nverts, bm->tri, bm->view.ntris, s, which, nsample, fl, brute[i])
                    : ks[ib].ops->brute_d(bm->vd, bm->view.nverts, bm->tri, bm->view.ntris, s, which, nsample, fl, brute[i]);
        if (!ok) {
            fprintf(stderr, "rtri_bench: %s: rtri_batch_build failed: no brute-force check\n", base);
            free(brute[i]);
            brute[i] = NULL;
        }
    }
    rb_progress_end();
    for (i = 0; i < nk; i++) {
        rb_row *row = rb_new_row();
        double *ratio = (double *)rb_alloc((size_t)reps, sizeof(double));
        int is_rtri = ks[i].kind == RB_K_RTRI_F || ks[i].kind == RB_K_RTRI_D;
        snprintf(row->section, sizeof row->section, "bvh");
        snprintf(row->scene, sizeof row->scene, "%s %s", base, s->name);
        snprintf(row->kernel, sizeof row->kernel, "%.39s", ks[i].name);
        snprintf(row->group, sizeof row->group, "%s", is_rtri ? "rtri" : "peer");
        row->precision = ks[i].precision;
        row->ntris = bm->view.ntris;
        row->nrays = s->n;
        row->mrays = (double)s->n / rb_bmedian(ts[i], reps) * 1e-6;
        row->build_ms = ks[i].build_ms;
        row->bytes_per_tri = (double)ks[i].bytes / (double)bm->view.ntris;
        if (iref_default >= 0) {
            for (rep = 0; rep < reps; rep++) ratio[rep] = ts[iref_default][rep] / ts[i][rep];
            row->x_embree = rb_bmedian(ratio, reps);
            rb_bminmax(ratio, reps, &row->x_embree_min, &row->x_embree_max);
        }
        free(ratio);
        {
            size_t r, hits = 0;
            for (r = 0; r < s->n; r++) hits += out[i][r].prim != RB_MISS;
            row->hitrate = (double)hits / (double)s->n;
        }
        /* against Embree robust, every ray */
        if (iref_robust >= 0 && i != iref_robust) {
            rb_check *c = &row->chk;
            size_t r, shown = 0;
            if (!s->any) {
                rb_hit *A = (rb_hit *)rb_alloc(s->n, sizeof(rb_hit)), *B = (rb_hit *)rb_alloc(s->n, sizeof(rb_hit));
                for (r = 0; r < s->n; r++) { A[r] = rb_as_hit(out[iref_robust][r]); B[r] = rb_as_hit(out[i][r]); }
                rb_compare(&sc, A, B, RB_BVH_U32, c, ks[i].name, is_rtri);
                free(A);
                free(B);
            } else {
                memset(c, 0, sizeof *c);
                c->n = s->n;
                c->terr50 = c->terr99 = c->terrmax = NAN;
                for (r = 0; r < s->n; r++) {
                    int ha = out[iref_robust][r].prim != RB_MISS, hb = out[i][r].prim != RB_MISS;
                    rb_bvh_hit a1, b1;
                    c->ref_hits += ha;
                    c->hits += hb;
                    if (ha == hb) { c->agree++; continue; }
                    /* the closest hits in [tmin, tmax] of both, classified */
                    rb_bk_trace(&ks[iref_robust], s, r, r + 1, 0, out[iref_robust]);
                    a1 = out[iref_robust][r];
                    rb_bk_trace(&ks[i], s, r, r + 1, 0, out[i]);
                    b1 = out[i][r];
                    switch (a1.prim != b1.prim ? rb_classify(&sc, r, rb_as_hit(a1), rb_as_hit(b1), RB_BVH_U32) : 0) {
                    case 2: c->dup++; break;
                    case 1: c->edge++; break;
                    default:
                        c->real++;
                        if (is_rtri && shown++ < 3)
                            fprintf(stderr, "  %s %s ray %zu: embree_robust %s (closest prim %ld t %.9g), %s %s "
                                            "(closest prim %ld t %.9g)\n", base, s->name, r, ha ? "occluded" : "clear",
                                    a1.prim == RB_MISS ? -1L : (long)a1.prim, a1.t, ks[i].name,
                                    hb ? "occluded" : "clear", b1.prim == RB_MISS ? -1L : (long)b1.prim, b1.t);
                    }
                    out[iref_robust][r].prim = ha ? 0 : RB_MISS; /* restore the any-hit answers */
                    out[i][r].prim = hb ? 0 : RB_MISS;
                }
            }
            if (c->real && is_rtri) {
                fprintf(stderr, "rtri_bench: %s: %s: %zu REAL disagreements with embree_robust on %s rays\n", base,
                        ks[i].name, c->real, s->name);
                rb_set_failed();
            }
        } else if (i == iref_robust) {
            row->chk.n = s->n;
            row->chk.agree = s->n;
            row->chk.terr50 = row->chk.terr99 = row->chk.terrmax = NAN;
        }
        /* against the brute force, bit for bit, on the sample */
        if (is_rtri && brute[ks[i].kind == RB_K_RTRI_F ? 0 : 1]) {
            const rb_bvh_hit *bf = brute[ks[i].kind == RB_K_RTRI_F ? 0 : 1];
            int shown = 0;
            for (j = 0; j < nsample; j++) {
                const rb_bvh_hit *a = &bf[j], *b = &out[i][which[j]];
                int same = s->any ? (a->prim == RB_MISS) == (b->prim == RB_MISS)
                                  : a->prim == b->prim && (a->prim == RB_MISS || (rb_same_bits(a->t, b->t) &&
                                                           rb_same_bits(a->u, b->u) && rb_same_bits(a->v, b->v)));
                if (same) continue;
                row->bits_differ++;
                if (shown++ < 3)
                    fprintf(stderr, "  %s %s ray %zu: brute force prim %ld t %a u %a v %a, %s prim %ld t %a u %a v %a\n",
                            base, s->name, which[j], a->prim == RB_MISS ? -1L : (long)a->prim, a->t, a->u, a->v,
                            ks[i].name, b->prim == RB_MISS ? -1L : (long)b->prim, b->t, b->u, b->v);
            }
            if (row->bits_differ) {
                fprintf(stderr, "rtri_bench: %s: %s differs from rtri_batch_watertight on %d of %zu %s rays (REAL)\n",
                        base, ks[i].name, row->bits_differ, nsample, s->name);
                rb_set_failed();
            }
        }
        row->cases = is_rtri && brute[ks[i].kind == RB_K_RTRI_F ? 0 : 1] ? nsample : 0;
        {
            char xe[48], ch[48], bits[16];
            if (row->x_embree == row->x_embree)
                snprintf(xe, sizeof xe, "%.2f [%.2f .. %.2f]", row->x_embree, row->x_embree_min, row->x_embree_max);
            else
                snprintf(xe, sizeof xe, "-");
            if (iref_robust >= 0 && i != iref_robust)
                snprintf(ch, sizeof ch, "%7zu %5zu %4zu %4zu", row->chk.agree, row->chk.edge, row->chk.dup,
                         row->chk.real);
            else
                snprintf(ch, sizeof ch, "%7s %5s %4s %4s", i == iref_robust ? "(ref)" : "-", "", "", "");
            if (row->cases) snprintf(bits, sizeof bits, "%d", row->bits_differ);
            else snprintf(bits, sizeof bits, "-");
            printf("  %-8s %-22s %8.2f %21s | %s | %6zu %4s\n", s->name, ks[i].name, row->mrays, xe, ch,
                   row->cases, bits);
        }
    }
    for (i = 0; i < nk; i++) { free(out[i]); free(ts[i]); }
    free(out); free(ts); free(which); free(brute[0]); free(brute[1]);
}

int rb_section_bvh(const rb_bvh_opts *o)
{
    const rb_bvh_ops *ops[8];
    int nops = rb_bvh_ops_all(ops, 8), mi, ret = 0, have_embree;
    const char *why;
    have_embree = rb_embree_info(&why);
    printf("\n== bvh: one ray against a whole mesh, one thread; rtri_bvh beside Embree ==\n");
    printf("   %dx%d rays per set: primary (pinhole camera framing the bounding sphere), diffuse (cosine-\n"
           "   weighted bounce from the primary hits), shadow (any hit toward a point light, tmax = its distance);\n"
           "   Mrays/s: median of %d repetitions, kernels interleaved; x Embree: Embree default's time over the\n"
           "   kernel's in the same repetition (median [min .. max]); build: median ms of process CPU time, kernels\n"
           "   in turn in each repetition, / Embree: that time over Embree default's in the same repetition\n"
           "   (median [min .. max]); B/tri: bytes held per\n"
           "   triangle (Embree: its memory monitor, shared vertex and index buffers not counted).\n"
           "   check: every ray against embree_robust (agree / edge / dup / REAL, as in the mesh section),\n"
           "   a sample against rtri_batch_watertight (bits: answers differing in index or bits of t, u, v)\n",
           o->res, o->res, o->reps);
    if (!have_embree) printf("   Embree SKIPPED: %s; rtri_bvh is checked against the brute force only\n", why);
    else printf("   %s, rtcNewDevice(\"threads=1\")\n", why);
    if (o->reps < 7) printf("   note: fewer than 7 repetitions (--reps %d)\n", o->reps);
    for (mi = 0; mi < o->nmesh; mi++) {
        rb_bmesh bm;
        rb_bk ks[RB_BVH_MAXK];
        int nk = 0, i, iref_default = -1, iref_robust = -1, ibest_f = -1, ibest_d = -1, st, s;
        rb_rayset sets[3], leak;
        rb_bvh_hit *ph;
        size_t nhit, r;
        const char *base = strrchr(o->mesh[mi], '/');
        base = base ? base + 1 : o->mesh[mi];
        rb_progress("bvh %s: loading", base);
        st = rb_bmesh_load(o->mesh[mi], &bm);
        if (st) { if (!ret) ret = st; continue; }
        memset(ks, 0, sizeof ks);
        for (i = 0; i < nops; i++) {
            if (o->prec_mask & 1) {
                snprintf(ks[nk].name, sizeof ks[nk].name, "rtri_bvh_%s_f", ops[i]->isa);
                ks[nk].kind = RB_K_RTRI_F; ks[nk].precision = 32; ks[nk].ops = ops[i];
                ibest_f = nk++;
            }
            if (o->prec_mask & 2) {
                snprintf(ks[nk].name, sizeof ks[nk].name, "rtri_bvh_%s_d", ops[i]->isa);
                ks[nk].kind = RB_K_RTRI_D; ks[nk].precision = 64; ks[nk].ops = ops[i];
                ibest_d = nk++;
            }
        }
        if (have_embree) {
            snprintf(ks[nk].name, sizeof ks[nk].name, "embree_default");
            ks[nk].kind = RB_K_EMB_DEFAULT; ks[nk].precision = 32;
            iref_default = nk++;
            snprintf(ks[nk].name, sizeof ks[nk].name, "embree_robust");
            ks[nk].kind = RB_K_EMB_ROBUST; ks[nk].precision = 32;
            iref_robust = nk++;
        }
        /* builds: up to 5 repetitions (one on big meshes), the kernels in turn
           in each, so a slow phase of a shared machine slows them alike; the
           median ms, the median [min .. max] of the time over Embree default's
           in the same repetition, the last build kept */
        {
            int nb = bm.view.ntris < 200000 ? (o->reps < 5 ? o->reps : 5) : 1, b, failed = -1, err = 0;
            double tb[RB_BVH_MAXK][5];
            for (b = 0; b < nb && failed < 0; b++)
                for (i = 0; i < nk; i++) {
                    double t0;
                    rb_progress("bvh %s: building %s (%d of %d)", base, ks[i].name, b + 1, nb);
                    rb_bk_free(&ks[i]);
                    t0 = rb_cpu_now();
                    ks[i].bvh = rb_bk_build(&ks[i], &bm, &ks[i].bytes, &ks[i].kept, &err);
                    tb[i][b] = (rb_cpu_now() - t0) * 1e3;
                    if (!ks[i].bvh) {
                        failed = i;
                        break;
                    }
                }
            if (failed >= 0) {
                fprintf(stderr, "rtri_bench: %s: %s build failed (%s)\n", base, ks[failed].name,
                        err ? rtri_batch_error(err) : "Embree error");
                for (b = 0; b < nk; b++) rb_bk_free(&ks[b]);
                rb_bmesh_free(&bm);
                ret = 2;
                nk = 0;
            }
            for (i = 0; i < nk; i++) {
                double q[5];
                ks[i].build_ms = rb_bmedian(tb[i], nb);
                ks[i].build_x = ks[i].build_x_min = ks[i].build_x_max = NAN;
                if (iref_default < 0) continue;
                for (b = 0; b < nb; b++) q[b] = tb[i][b] / tb[iref_default][b];
                ks[i].build_x = rb_bmedian(q, nb);
                ks[i].build_x_min = ks[i].build_x_max = q[0];
                for (b = 1; b < nb; b++) {
                    ks[i].build_x_min = q[b] < ks[i].build_x_min ? q[b] : ks[i].build_x_min;
                    ks[i].build_x_max = q[b] > ks[i].build_x_max ? q[b] : ks[i].build_x_max;
                }
            }
        }
        if (!nk) continue;
        /* the ray sets, traced by the most capable float BVH */
        rb_rays_primary(&bm.view, o->res, &sets[0]);
        ph = (rb_bvh_hit *)rb_alloc(sets[0].n, sizeof(rb_bvh_hit));
        rb_bk_trace(&ks[ibest_f >= 0 ? ibest_f : 0], &sets[0], 0, sets[0].n, 0, ph);
        nhit = rb_rays_bounce(&bm.view, &sets[0], ph, o->res, o->seed, &sets[1], &sets[2]);
        free(ph);
        rb_progress_end();
        printf("\n%s: %zu triangles, %zu vertices, %s; %zu of %zu primary rays hit\n", o->mesh[mi], bm.view.ntris,
               bm.view.nverts, bm.closed ? "closed" : "not closed (no leak count)", nhit, sets[0].n);
        if (!nhit) {
            fprintf(stderr, "rtri_bench: %s: no primary ray hits the mesh: nothing would be checked\n", o->mesh[mi]);
            if (!ret) ret = 3;
            rb_rays_free(&sets[0]);
            for (i = 0; i < nk; i++) rb_bk_free(&ks[i]);
            rb_bmesh_free(&bm);
            continue;
        }
        printf("  %-22s %9s %8s %7s  %s\n", "build", "ms", "B/tri", "kept", "/ Embree [min .. max]");
        for (i = 0; i < nk; i++) {
            printf("  %-22s %9.2f %8.1f %7zu", ks[i].name, ks[i].build_ms,
                   (double)ks[i].bytes / (double)bm.view.ntris, ks[i].kept);
            if (ks[i].build_x == ks[i].build_x)
                printf("  %5.2f [%.2f .. %.2f]", ks[i].build_x, ks[i].build_x_min, ks[i].build_x_max);
            printf("\n");
        }
        printf("  %-8s %-22s %8s %21s | %7s %5s %4s %4s | %6s %4s\n", "rays", "kernel", "Mrays/s",
               "x Embree [min .. max]", "agree", "edge", "dup", "REAL", "sample", "bits");
        for (s = 0; s < 3; s++)
            rb_bvh_set(o, base, &bm, &sets[s], ks, nk, iref_default, iref_robust, ibest_f, ibest_d);
        /* leaks */
        if (bm.closed) {
            rb_bvh_hit *lh;
            rb_progress("bvh %s: leak rays", base);
            rb_rays_leak(&bm.view, RB_BVH_LEAK_CAP, o->seed, &leak);
            lh = (rb_bvh_hit *)rb_alloc(leak.n ? leak.n : 1, sizeof(rb_bvh_hit));
            printf("  leaks: %zu rays aimed at vertices and edge points, missing (tmax 1.001), per 100k:", leak.n);
            for (i = 0; i < nk; i++) {
                rb_row *row = rb_new_row();
                size_t leaks = 0;
                int is_rtri = ks[i].kind == RB_K_RTRI_F || ks[i].kind == RB_K_RTRI_D;
                rb_bk_trace(&ks[i], &leak, 0, leak.n, 0, lh);
                for (r = 0; r < leak.n; r++) leaks += lh[r].prim == RB_MISS;
                snprintf(row->section, sizeof row->section, "bvh");
                snprintf(row->scene, sizeof row->scene, "%s leak", base);
                snprintf(row->kernel, sizeof row->kernel, "%.39s", ks[i].name);
                snprintf(row->group, sizeof row->group, "%s", is_rtri ? "rtri" : "peer");
                row->precision = ks[i].precision;
                row->ntris = bm.view.ntris;
                row->nrays = leak.n;
                row->leak_rays = leak.n;
                row->leaks = leaks;
                row->chk.n = leak.n; /* each answer judged: hit or leak */
                row->chk.agree = leak.n - leaks;
                row->chk.real = is_rtri ? leaks : 0;
                printf(" %s %.1f", ks[i].name, leak.n ? 1e5 * (double)leaks / (double)leak.n : 0.0);
                if (leaks && is_rtri) {
                    fprintf(stderr, "rtri_bench: %s: %s leaks %zu of %zu vertex/edge rays\n", base, ks[i].name, leaks,
                            leak.n);
                    rb_set_failed();
                }
            }
            printf("\n");
            free(lh);
            rb_rays_free(&leak);
        }
        fflush(stdout);
        for (s = 0; s < 3; s++) rb_rays_free(&sets[s]);
        for (i = 0; i < nk; i++) rb_bk_free(&ks[i]);
        rb_bmesh_free(&bm);
    }
#ifdef RB_HAVE_EMBREE
    if (rb_emb_dev) {
        rtcReleaseDevice(rb_emb_dev);
        rb_emb_dev = NULL;
    }
#endif
    return ret;
}
