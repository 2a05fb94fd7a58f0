/* build_time.c - rtri_bvh_build_{f,d} against Embree 3's single-thread build
   (a device with threads=1, default scene flags), timed by process CPU time
   in the same process, interleaved and paired per repetition.  Not part of
   the CMake build:
     gcc -std=c99 -O3 -march=native -ffp-contract=off -Iinclude -Itools -Ibench \
         bench/build_time.c -o build_time -lembree3 -lm
   (add -DBT_NO_EMBREE to leave Embree out, e.g. for callgrind:
   valgrind --tool=callgrind --toggle-collect='bt_build_*' counts the builds
   alone; -DBT_BASE and an object defining base_build_{f,d} /
   base_free_{f,d} over another copy of rtri.h (RTRI_DEF static) to time
   that build beside this one).
   Usage: build_time [--reps N] [--only f|d|fd] [--trace R] MESH...
   MESH: an OBJ/PLY file or gen:noisy[:N] (1.5 million triangles by default).
   Prints per mesh the median ms of each build and the medians of the
   per-repetition ratios rtri / Embree (min .. max), and the tree's node and
   leaf counts and bytes.  --trace R instead builds the float tree and traces
   the bench's three ray sets of R x R rays (bench/rays.h) in bt_trace_f
   (for --toggle-collect='bt_trace_f'): ns per ray and a checksum of the
   hits (primary and diffuse: the same for every correct tree). */
#define _POSIX_C_SOURCE 199309L
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include "rtri.h"
#include "mesh.h"
#include "gen_mesh.h"
#ifndef BT_NO_EMBREE
#include <embree3/rtcore.h>
#endif
#include "bench.h"
#include "rays.h"

void *rb_alloc(size_t n, size_t size);
void *rb_alloc(size_t n, size_t size)
{
    void *p = calloc(n ? n : 1, size ? size : 1);
    if (!p) { fprintf(stderr, "out of memory\n"); exit(2); }
    return p;
}

#ifdef BT_BASE
void *base_build_f(const float *v, size_t nv, const unsigned *t, size_t nt);
void *base_build_d(const double *v, size_t nv, const unsigned *t, size_t nt);
void base_free_f(void *b);
void base_free_d(void *b);
#endif
/* the builds as functions of their own, so callgrind can count them alone
   (--toggle-collect=bt_build_*) */
#if defined(__GNUC__)
#define BT_NOINLINE __attribute__((noinline))
#else
#define BT_NOINLINE
#endif
static BT_NOINLINE int bt_build_f(rtri_bvhf *b, const float *v, size_t nv, const unsigned *t, size_t nt)
{
    return rtri_bvh_build_f(b, v, nv, 0, t, 0, nt, 0);
}
static BT_NOINLINE int bt_build_d(rtri_bvhd *b, const double *v, size_t nv, const unsigned *t, size_t nt)
{
    return rtri_bvh_build_d(b, v, nv, 0, t, 0, nt, 0);
}
/* traces rays [0, n) of a set with the float BVH; returns the number of hits */
static BT_NOINLINE size_t bt_trace_f(const rtri_bvhf *b, const rb_rayset *s, rb_bvh_hit *out)
{
    size_t r, nh = 0;
    for (r = 0; r < s->n; r++) {
        const float *q = s->rf + 6 * r;
        rtri_rayf ray = rtri_ray_f(rtri_vec3_f(q[0], q[1], q[2]), rtri_vec3_f(q[3], q[4], q[5]));
        rtri_hitf h;
        size_t idx;
        ray.tmin = (float)s->tmin[r];
        ray.tmax = s->tmax[r] < HUGE_VAL ? (float)s->tmax[r] : HUGE_VALF;
        out[r].prim = RB_MISS;
        if (rtri_bvh_intersect_f(b, &ray, s->any ? RTRI_ANY_HIT : 0u, &h, &idx)) {
            out[r].prim = (uint32_t)idx;
            out[r].t = h.t;
            nh++;
        }
    }
    return nh;
}
static double now(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts); /* CPU time: the machine is shared */
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}
static int cmpd(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return x < y ? -1 : x > y;
}
static double median(const double *v, int n)
{
    double s[256];
    memcpy(s, v, (size_t)n * sizeof *s);
    qsort(s, (size_t)n, sizeof *s, cmpd);
    return n % 2 ? s[n / 2] : 0.5 * (s[n / 2 - 1] + s[n / 2]);
}
static double vmin(const double *v, int n) { double m = v[0]; int i; for (i = 1; i < n; i++) m = v[i] < m ? v[i] : m; return m; }
static double vmax(const double *v, int n) { double m = v[0]; int i; for (i = 1; i < n; i++) m = v[i] > m ? v[i] : m; return m; }

int main(int argc, char **argv)
{
    int reps = 7, dof = 1, dod = 1, ai, trace = 0;
#ifndef BT_NO_EMBREE
    RTCDevice dev = rtcNewDevice("threads=1");
#endif
    for (ai = 1; ai < argc; ai++) {
        rtri_mesh m;
        float *vf, *vpad;
        double *vd, tf[256], td[256], te[256], rf[256], rd[256], bf_[256], bd_[256], qf[256], qd[256];
        size_t i, nv;
        int r, ok;
        if (!strcmp(argv[ai], "--reps") && ai + 1 < argc) { reps = atoi(argv[++ai]); if (reps < 1 || reps > 256) reps = 7; continue; }
        if (!strcmp(argv[ai], "--trace") && ai + 1 < argc) { trace = atoi(argv[++ai]); continue; }
        if (!strcmp(argv[ai], "--only") && ai + 1 < argc) { ai++; dof = strchr(argv[ai], 'f') != NULL; dod = strchr(argv[ai], 'd') != NULL; continue; }
        memset(&m, 0, sizeof m);
        if (!strncmp(argv[ai], "gen:noisy", 9))
            ok = rtri_gen_noisy_sphere(&m, argv[ai][9] == ':' ? (size_t)atol(argv[ai] + 10) : 1500000, 1);
        else
            ok = rtri_mesh_load(&m, argv[ai]);
        if (!ok) { fprintf(stderr, "%s: %s\n", argv[ai], m.error); return 2; }
        nv = m.nverts;
        vf = (float *)malloc(3 * nv * sizeof *vf);
        vpad = (float *)malloc((3 * nv + 4) * sizeof *vpad);
        vd = (double *)malloc(3 * nv * sizeof *vd);
        for (i = 0; i < 3 * nv; i++) { vf[i] = vpad[i] = (float)m.pos[i]; vd[i] = (double)vf[i]; }
        if (trace > 0) {
            /* the bench's three ray sets, R x R each, traced by the float BVH */
            rb_mesh_view view;
            rb_rayset sets[3];
            rb_bvh_hit *hit;
            rtri_bvhf bf;
            double ts[3][256];
            int k;
            (void)rb_rays_leak;
            memset(&view, 0, sizeof view);
            view.v = vf; view.nverts = nv; view.tri = m.tri; view.ntris = m.ntris;
            if (!rb_rays_view(&view) || bt_build_f(&bf, vf, nv, m.tri, m.ntris)) return 1;
            rb_rays_primary(&view, trace, &sets[0]);
            hit = (rb_bvh_hit *)rb_alloc(sets[0].n, sizeof *hit);
            bt_trace_f(&bf, &sets[0], hit);
            rb_rays_bounce(&view, &sets[0], hit, trace, 1, &sets[1], &sets[2]);
            for (r = 0; r < reps; r++)
                for (k = 0; k < 3; k++) {
                    double t0 = now();
                    bt_trace_f(&bf, &sets[k], hit);
                    ts[k][r] = (now() - t0) * 1e9 / (double)sets[k].n;
                }
            for (k = 0; k < 3; k++) {
                unsigned long long sum = 0;
                size_t j, nh = bt_trace_f(&bf, &sets[k], hit);
                for (j = 0; j < sets[k].n; j++) sum = sum * 31 + hit[j].prim;
                printf("%-40s trace %-8s %8.1f ns/ray  %zu hits  checksum %016llx\n", argv[ai], sets[k].name,
                       median(ts[k], reps), nh, sum);
                rb_rays_free(&sets[k]);
            }
            free(hit);
            rtri_bvh_free_f(&bf);
            free(vf); free(vpad); free(vd);
            rtri_mesh_free(&m);
            continue;
        }
        for (r = 0; r < reps; r++) {
            rtri_bvhf bf;
            rtri_bvhd bd;
            double t0;
            tf[r] = td[r] = te[r] = bf_[r] = bd_[r] = 0;
#ifdef BT_BASE
            if (dof) { void *b; t0 = now(); b = base_build_f(vf, nv, m.tri, m.ntris); bf_[r] = (now() - t0) * 1e3; base_free_f(b); }
            if (dod) { void *b; t0 = now(); b = base_build_d(vd, nv, m.tri, m.ntris); bd_[r] = (now() - t0) * 1e3; base_free_d(b); }
#endif
            if (dof) {
                t0 = now();
                if (bt_build_f(&bf, vf, nv, m.tri, m.ntris)) return 1;
                tf[r] = (now() - t0) * 1e3;
                if (r == reps - 1)
                    printf("%s: f: %zu nodes %zu leaves %zu kept %zu bytes\n", argv[ai], bf.nnodes, bf.nleaves, bf.ntris, bf.bytes);
                rtri_bvh_free_f(&bf);
            }
            if (dod) {
                t0 = now();
                if (bt_build_d(&bd, vd, nv, m.tri, m.ntris)) return 1;
                td[r] = (now() - t0) * 1e3;
                if (r == reps - 1)
                    printf("%s: d: %zu nodes %zu leaves %zu kept %zu bytes\n", argv[ai], bd.nnodes, bd.nleaves, bd.ntris, bd.bytes);
                rtri_bvh_free_d(&bd);
            }
#ifndef BT_NO_EMBREE
            {
                RTCScene s;
                RTCGeometry g;
                t0 = now();
                s = rtcNewScene(dev);
                g = rtcNewGeometry(dev, RTC_GEOMETRY_TYPE_TRIANGLE);
                rtcSetSharedGeometryBuffer(g, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3, vpad, 0, 3 * sizeof(float), nv);
                rtcSetSharedGeometryBuffer(g, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3, m.tri, 0, 3 * sizeof(unsigned), m.ntris);
                rtcCommitGeometry(g);
                rtcAttachGeometry(s, g);
                rtcReleaseGeometry(g);
                rtcCommitScene(s);
                te[r] = (now() - t0) * 1e3;
                rtcReleaseScene(s);
            }
#endif
            rf[r] = te[r] > 0 ? tf[r] / te[r] : 0;
            rd[r] = te[r] > 0 ? td[r] / te[r] : 0;
            qf[r] = bf_[r] > 0 ? tf[r] / bf_[r] : 0;
            qd[r] = bd_[r] > 0 ? td[r] / bd_[r] : 0;
        }
        (void)qf;
        (void)qd;
#ifdef BT_BASE
        printf("%-40s base f %8.2f ms  d %8.2f ms  new/base f %.3f [%.3f .. %.3f]  d %.3f [%.3f .. %.3f]\n", argv[ai],
               median(bf_, reps), median(bd_, reps), median(qf, reps), vmin(qf, reps), vmax(qf, reps),
               median(qd, reps), vmin(qd, reps), vmax(qd, reps));
#endif
        printf("%-40s %8zu tris  f %8.2f ms  d %8.2f ms  embree %8.2f ms  f/E %.2f [%.2f .. %.2f]  d/E %.2f [%.2f .. %.2f]\n",
               argv[ai], m.ntris, median(tf, reps), median(td, reps), median(te, reps), median(rf, reps),
               vmin(rf, reps), vmax(rf, reps), median(rd, reps), vmin(rd, reps), vmax(rd, reps));
        fflush(stdout);
        free(vf); free(vpad); free(vd);
        rtri_mesh_free(&m);
    }
#ifndef BT_NO_EMBREE
    rtcReleaseDevice(dev);
#endif
    return 0;
}
