/* trace_ab.c - rtri_bvh_intersect_f beside Embree 3 and, optionally, another
   copy of rtri.h, on the bench's three ray sets (bench/rays.h: primary,
   diffuse, shadow), in one process, interleaved and paired per repetition:
   what a change to the BVH's traversal is worth in time, measured the way
   the bench measures it.  Not part of the CMake build:
   The timed rtri is an object of its own, this file compiled with
   -DTA_OBJECT=cur; with -DTA_BASE, another copy of the header compiled the
   same way with -DTA_OBJECT=base (and -I its directory) is timed beside it:
     for s in cur:include base:/path/to/old; do
       gcc -std=c99 -O3 -march=native -ffp-contract=off -DTA_OBJECT=${s%%:*} -I${s#*:} -c bench/trace_ab.c -o ${s%%:*}.o
     done
     gcc ... -DTA_BASE -Iinclude -Itools -Ibench bench/trace_ab.c cur.o base.o -o trace_ab -lembree3 -lm
   Usage: trace_ab [--reps N] [--side R] [--split] MESH...   (R x R rays a
   set, 256; MESH: an OBJ/PLY file or gen:noisy[:N], the bench's generated
   sphere; --split: also each set's rays that hit and those that miss, by
   rtri's answer, timed apart: where the time goes)
   Prints per mesh and set the median ns per ray and the medians [min ..
   max] of the per-repetition ratios (speed: > 1 is faster than the other)
   of rtri against Embree and against the base copy, and how many answers
   of the two copies differ (closest hits: the triangle; any hit: the
   verdict), which is 0 while both copies are correct. */
#define _POSIX_C_SOURCE 199309L
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#define TA_CAT2(a, b) a##b
#define TA_CAT(a, b) TA_CAT2(a, b)
#ifdef TA_OBJECT
#define RTRI_DEF static
#include "rtri.h"
#define ta_base_build TA_CAT(TA_OBJECT, _build)
#define ta_base_trace TA_CAT(TA_OBJECT, _trace)
#define ta_base_free TA_CAT(TA_OBJECT, _free)
void *ta_base_build(const float *v, size_t nv, const unsigned *t, size_t nt);
size_t ta_base_trace(const void *b, const float *rf, const double *tmin, const double *tmax, size_t n, int any,
                     uint32_t *prim, float *t);
void ta_base_free(void *b);
void *ta_base_build(const float *v, size_t nv, const unsigned *t, size_t nt)
{
    rtri_bvhf *b = (rtri_bvhf *)malloc(sizeof *b);
    if (b && rtri_bvh_build_f(b, v, nv, 0, t, 0, nt, 0)) { free(b); b = NULL; }
    return b;
}
size_t ta_base_trace(const void *b, const float *rf, const double *tmin, const double *tmax, size_t n, int any,
                     uint32_t *prim, float *t)
{
    size_t r, nh = 0;
    for (r = 0; r < n; r++) {
        const float *q = rf + 6 * r;
        rtri_rayf ray = rtri_ray_f(rtri_vec3_f(q[0], q[1], q[2]), rtri_vec3_f(q[3], q[4], q[5]));
        rtri_hitf h;
        size_t idx;
        ray.tmin = (float)tmin[r];
        ray.tmax = tmax[r] < HUGE_VAL ? (float)tmax[r] : HUGE_VALF;
        prim[r] = UINT32_MAX;
        t[r] = HUGE_VALF;
        if (rtri_bvh_intersect_f((const rtri_bvhf *)b, &ray, any ? RTRI_ANY_HIT : 0u, &h, &idx)) {
            prim[r] = (uint32_t)idx;
            t[r] = h.t;
            nh++;
        }
    }
    return nh;
}
void ta_base_free(void *b) { rtri_bvh_free_f((rtri_bvhf *)b); free(b); }
#else
#include <embree3/rtcore.h>
#include "rtri.h"
#include "mesh.h"
#include "gen_mesh.h"
#include "bench.h"
#include "rays.h"

void *rb_alloc(size_t n, size_t size);
void *rb_alloc(size_t n, size_t size)
{
    void *p = calloc(n ? n : 1, size ? size : 1);
    if (!p) { fprintf(stderr, "out of memory\n"); exit(2); }
    return p;
}
/* the two copies, each an object of its own (the same compilation for
   both, so neither gains from inlining into this file) */
#define TA_DECLARE(side)                                                                                  \
    void *side##_build(const float *v, size_t nv, const unsigned *t, size_t nt);                          \
    size_t side##_trace(const void *b, const float *rf, const double *tmin, const double *tmax, size_t n, \
                        int any, uint32_t *prim, float *t);                                               \
    void side##_free(void *b);
TA_DECLARE(cur)
#ifdef TA_BASE
TA_DECLARE(base)
#endif

#define TA_NOINLINE __attribute__((noinline))
static TA_NOINLINE size_t ta_trace_embree(RTCScene scene, const rb_rayset *s)
{
    size_t r, nh = 0;
    for (r = 0; r < s->n; r++) {
        const float *q = s->rf + 6 * r;
        struct RTCIntersectContext context;
        struct RTCRayHit rh;
        memset(&rh, 0, sizeof rh);
        rh.ray.org_x = q[0]; rh.ray.org_y = q[1]; rh.ray.org_z = q[2];
        rh.ray.dir_x = q[3]; rh.ray.dir_y = q[4]; rh.ray.dir_z = q[5];
        rh.ray.tnear = (float)s->tmin[r];
        rh.ray.tfar = s->tmax[r] < HUGE_VAL ? (float)s->tmax[r] : HUGE_VALF;
        rh.ray.mask = 0xFFFFFFFFu;
        rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
        rtcInitIntersectContext(&context);
        if (s->any) {
            rtcOccluded1(scene, &context, &rh.ray);
            nh += rh.ray.tfar < 0;
        } else {
            rtcIntersect1(scene, &context, &rh);
            nh += rh.hit.geomID != RTC_INVALID_GEOMETRY_ID;
        }
    }
    return nh;
}
static double now(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}
static int cmpd(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return x < y ? -1 : x > y;
}
#define TA_MAXREPS 64
static double median(const double *v, int n)
{
    double s[TA_MAXREPS];
    memcpy(s, v, (size_t)n * sizeof *s);
    qsort(s, (size_t)n, sizeof *s, cmpd);
    return n % 2 ? s[n / 2] : 0.5 * (s[n / 2 - 1] + s[n / 2]);
}
static void print_ratio(const char *what, const double *q, int n)
{
    double lo = q[0], hi = q[0];
    int i;
    for (i = 1; i < n; i++) { lo = q[i] < lo ? q[i] : lo; hi = q[i] > hi ? q[i] : hi; }
    printf("  %s %.3f [%.3f .. %.3f]", what, median(q, n), lo, hi);
}

/* --split: the rays of s that hit (hit 1) or miss (0) by rtri's answers
   prim, timed apart: rtri and Embree alternately, reps times */
static void ta_split(const void *cur, RTCScene scene, const rb_rayset *s, const uint32_t *prim, int reps,
                     const char *mesh)
{
    int hit;
    for (hit = 1; hit >= 0; hit--) {
        rb_rayset part;
        size_t j, n = 0;
        double tr[TA_MAXREPS], te[TA_MAXREPS], q[TA_MAXREPS];
        uint32_t *pp;
        float *pt;
        int r;
        for (j = 0; j < s->n; j++) n += (prim[j] != RB_MISS) == hit;
        if (!n) continue;
        rb_rays_alloc(&part, s->name, n, s->any);
        for (j = 0, n = 0; j < s->n; j++) {
            if ((prim[j] != RB_MISS) != hit) continue;
            memcpy(part.rf + 6 * n, s->rf + 6 * j, 6 * sizeof *part.rf);
            part.tmin[n] = s->tmin[j];
            part.tmax[n] = s->tmax[j];
            n++;
        }
        pp = (uint32_t *)rb_alloc(n, sizeof *pp);
        pt = (float *)rb_alloc(n, sizeof *pt);
        for (r = 0; r < reps; r++) {
            double t0 = now();
            cur_trace(cur, part.rf, part.tmin, part.tmax, n, part.any, pp, pt);
            tr[r] = (now() - t0) * 1e9 / (double)n;
            t0 = now();
            ta_trace_embree(scene, &part);
            te[r] = (now() - t0) * 1e9 / (double)n;
            q[r] = te[r] / tr[r];
        }
        printf("%-28s %-8s %-4s %7zu rays  rtri %7.1f ns  embree %7.1f ns", mesh, s->name, hit ? "hit" : "miss", n,
               median(tr, reps), median(te, reps));
        print_ratio("x embree", q, reps);
        printf("\n");
        free(pp);
        free(pt);
        rb_rays_free(&part);
    }
}

int main(int argc, char **argv)
{
    int reps = 7, side = 256, split = 0, ai;
    RTCDevice dev = rtcNewDevice("threads=1");
    for (ai = 1; ai < argc; ai++) {
        rtri_mesh m;
        rb_mesh_view view;
        rb_rayset sets[3];
        rb_bvh_hit *hit;
        RTCScene scene;
        RTCGeometry g;
        float *vpad;
        double tr[3][TA_MAXREPS], te[3][TA_MAXREPS], qe[3][TA_MAXREPS];
        uint32_t *cprim;
        float *ct;
        void *cur;
#ifdef TA_BASE
        double tb[3][TA_MAXREPS], qb[3][TA_MAXREPS];
        uint32_t *bprim;
        void *base;
#endif
        size_t i, nv;
        int r, k;
        if (!strcmp(argv[ai], "--reps") && ai + 1 < argc) { reps = atoi(argv[++ai]); continue; }
        if (!strcmp(argv[ai], "--side") && ai + 1 < argc) { side = atoi(argv[++ai]); continue; }
        if (!strcmp(argv[ai], "--split")) { split = 1; continue; }
        if (reps < 1 || reps > TA_MAXREPS || side < 1) { fprintf(stderr, "bad --reps or --side\n"); return 2; }
        if (!strncmp(argv[ai], "gen:noisy", 9)) {
            /* the bench's generated mesh: gen:noisy[:N] */
            size_t nt = argv[ai][9] == ':' ? (size_t)atol(argv[ai] + 10) : 1500000;
            if (!rtri_gen_noisy_sphere(&m, nt, 1)) { fprintf(stderr, "%s: %s\n", argv[ai], m.error); return 2; }
        } else if (!rtri_mesh_load(&m, argv[ai])) {
            fprintf(stderr, "%s: %s\n", argv[ai], m.error);
            return 2;
        }
        nv = m.nverts;
        vpad = (float *)rb_alloc(3 * nv + 4, sizeof *vpad);
        for (i = 0; i < 3 * nv; i++) vpad[i] = (float)m.pos[i];
        memset(&view, 0, sizeof view);
        view.v = vpad; view.nverts = nv; view.tri = m.tri; view.ntris = m.ntris;
        cur = cur_build(vpad, nv, m.tri, m.ntris);
        if (!rb_rays_view(&view) || !cur) return 1;
        (void)rb_rays_leak;
        rb_rays_primary(&view, side, &sets[0]);
        hit = (rb_bvh_hit *)rb_alloc(sets[0].n, sizeof *hit);
        cprim = (uint32_t *)rb_alloc(sets[0].n, sizeof *cprim);
        ct = (float *)rb_alloc(sets[0].n, sizeof *ct);
        /* the bounce rays start at the primary hits (rtri's, with this header) */
        cur_trace(cur, sets[0].rf, sets[0].tmin, sets[0].tmax, sets[0].n, 0, cprim, ct);
        for (i = 0; i < sets[0].n; i++) {
            hit[i].prim = cprim[i];
            hit[i].t = ct[i];
        }
        rb_rays_bounce(&view, &sets[0], hit, side, 1, &sets[1], &sets[2]);
        scene = rtcNewScene(dev);
        g = rtcNewGeometry(dev, RTC_GEOMETRY_TYPE_TRIANGLE);
        rtcSetSharedGeometryBuffer(g, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3, vpad, 0, 3 * sizeof(float), nv);
        rtcSetSharedGeometryBuffer(g, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3, m.tri, 0, 3 * sizeof(unsigned),
                                   m.ntris);
        rtcCommitGeometry(g);
        rtcAttachGeometry(scene, g);
        rtcReleaseGeometry(g);
        rtcCommitScene(scene);
#ifdef TA_BASE
        base = base_build(vpad, nv, m.tri, m.ntris);
        if (!base) return 1;
        bprim = (uint32_t *)rb_alloc(sets[0].n, sizeof *bprim);
#endif
        /* the order alternates between repetitions: whichever runs first
           after another set meets colder caches */
        for (r = 0; r < reps; r++)
            for (k = 0; k < 3; k++) {
                int pass;
                for (pass = 0; pass < 2; pass++) {
                    double t0 = now();
                    if (pass == (r & 1)) {
                        cur_trace(cur, sets[k].rf, sets[k].tmin, sets[k].tmax, sets[k].n, sets[k].any, cprim, ct);
                        tr[k][r] = (now() - t0) * 1e9 / (double)sets[k].n;
                    } else {
#ifdef TA_BASE
                        base_trace(base, sets[k].rf, sets[k].tmin, sets[k].tmax, sets[k].n, sets[k].any, bprim, ct);
                        tb[k][r] = (now() - t0) * 1e9 / (double)sets[k].n;
                        t0 = now();
#endif
                        ta_trace_embree(scene, &sets[k]);
                        te[k][r] = (now() - t0) * 1e9 / (double)sets[k].n;
                    }
                }
                qe[k][r] = te[k][r] / tr[k][r];
#ifdef TA_BASE
                qb[k][r] = tb[k][r] / tr[k][r];
#endif
            }
        for (k = 0; k < 3; k++) {
            size_t nh = cur_trace(cur, sets[k].rf, sets[k].tmin, sets[k].tmax, sets[k].n, sets[k].any, cprim, ct);
            printf("%-28s %-8s rtri %7.1f ns  embree %7.1f ns", argv[ai], sets[k].name, median(tr[k], reps),
                   median(te[k], reps));
            print_ratio("x embree", qe[k], reps);
#ifdef TA_BASE
            {
                size_t j, differ = 0;
                base_trace(base, sets[k].rf, sets[k].tmin, sets[k].tmax, sets[k].n, sets[k].any, bprim, ct);
                /* any-hit answers may differ in the triangle, not in the verdict */
                for (j = 0; j < sets[k].n; j++)
                    differ += sets[k].any ? ((bprim[j] == RB_MISS) != (cprim[j] == RB_MISS)) : bprim[j] != cprim[j];
                print_ratio("x base", qb[k], reps);
                printf("  differ %zu", differ);
            }
#endif
            printf("  hits %zu\n", nh);
            if (split) ta_split(cur, scene, &sets[k], cprim, reps, argv[ai]);
        }
        fflush(stdout);
        for (k = 0; k < 3; k++) rb_rays_free(&sets[k]);
        free(hit);
#ifdef TA_BASE
        free(bprim);
        base_free(base);
#endif
        free(cprim);
        free(ct);
        cur_free(cur);
        rtcReleaseScene(scene);
        free(vpad);
        rtri_mesh_free(&m);
    }
    rtcReleaseDevice(dev);
    return 0;
}
#endif
