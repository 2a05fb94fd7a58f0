/* test_tiebreak.c - RTRI_TIE_BREAK in rtri_watertight_f/_d, the watertight
   batch and the BVH (no GMP needed).  Every expected value follows from the
   construction: the ray direction (1/4, 1/2, 1) (a shear exact in binary),
   the triangles in the plane z = 4, so the sheared vertex coordinates are
   exact and the ray meets the plane at (1, 2, 4):
   - a square split along its diagonal, the ray through a diagonal point:
     with the flag exactly 1 hit, without 2 (inclusive edges);
   - a fan of 6 triangles around the vertex (1, 2, 4): exactly 1 with the
     flag, without it every triangle (6);
   - a fold seen edge-on (the two triangles on the same side of their
     shared edge in the ray's view): 0 or 2 hits, winding 0;
   - the same with -0.0 in place of every +0.0;
   - rays aimed at the vertices of an icosphere (from inside and outside):
     the batch and the BVH give the scalar loop's closest hit with the flag,
     and rtri_bvh_crossings the count of a loop of the exact per-triangle
     crossing (rtri__cross_ray_d) over all triangles (the BVH's traversal
     loses none; test_inside checks the count itself against GMP); the flag
     only removes hits, and removes some on these rays. */
#include <rtri.h>

#include <stdio.h>
#include <stdlib.h>

#include "../../tools/gen_mesh.h"

#include "../rtri_test.h" /* CHECK, rtri_test_summary */

/* hits of the ray over triangles (float and double agree: checked) */
static int count_hits(const double *v, const unsigned *t, int nt, const double *o,
                      const double *d, unsigned flags, int *wind)
{
    int i, n = 0, nf = 0, wf = 0;
    rtri_rayd rd = rtri_ray_d(rtri_vec3_d(o[0], o[1], o[2]), rtri_vec3_d(d[0], d[1], d[2]));
    rtri_rayf rf = rtri_ray_f(rtri_vec3_f((float)o[0], (float)o[1], (float)o[2]),
                              rtri_vec3_f((float)d[0], (float)d[1], (float)d[2]));
    *wind = 0;
    for (i = 0; i < nt; i++) {
        const double *a = v + 3 * t[3 * i], *b = v + 3 * t[3 * i + 1], *c = v + 3 * t[3 * i + 2];
        rtri_hitd hd;
        rtri_hitf hf;
        if (rtri_watertight_d(&rd, rtri_vec3_d(a[0], a[1], a[2]), rtri_vec3_d(b[0], b[1], b[2]),
                              rtri_vec3_d(c[0], c[1], c[2]), flags, &hd)) {
            n++;
            *wind += hd.front ? -1 : 1;
        }
        if (rtri_watertight_f(&rf, rtri_vec3_f((float)a[0], (float)a[1], (float)a[2]),
                              rtri_vec3_f((float)b[0], (float)b[1], (float)b[2]),
                              rtri_vec3_f((float)c[0], (float)c[1], (float)c[2]), flags, &hf)) {
            nf++;
            wf += hf.front ? -1 : 1;
        }
    }
    CHECK(n == nf && *wind == wf, "float and double differ: %d/%d hits", n, nf);
    return n;
}

static const double dir[3] = {0.25, 0.5, 1};

static void test_shared_edge(double zero)
{
    /* square [1-s, 1+s] x [2-s, 2+s] at z = 4 around (1, 2) with the
       diagonal through it, both orientations; origin (zero, zero, zero) */
    double o[3] = {zero, zero, zero};
    int s, orient;
    for (s = 1; s <= 4; s *= 2)
        for (orient = 0; orient < 2; orient++) {
            double v[12] = {1.0 - s, 2.0 - s, 4, 1.0 + s, 2.0 - s, 4,
                            1.0 + s, 2.0 + s, 4, 1.0 - s, 2.0 + s, 4};
            unsigned t[2][6] = {{0, 1, 2, 0, 2, 3}, {0, 2, 1, 0, 3, 2}};
            int w, n = count_hits(v, t[orient], 2, o, dir, RTRI_TIE_BREAK, &w);
            CHECK(n == 1, "shared edge (s %d, orientation %d, zero %g): %d hits with the flag", s,
                  orient, zero, n);
            n = count_hits(v, t[orient], 2, o, dir, 0, &w);
            CHECK(n == 2, "shared edge without the flag: %d hits, want 2 (inclusive)", n);
        }
}

static void test_fan(double zero)
{
    /* 6 triangles around c = (1, 2, 4), ring vertices at exact offsets */
    static const double ring[6][2] = {{2, 0}, {1, 2}, {-1, 2}, {-2, 0}, {-1, -2}, {1, -2}};
    double v[21], o[3] = {zero, zero, zero};
    unsigned t[18];
    int i, w, n;
    v[0] = 1; v[1] = 2; v[2] = 4;
    for (i = 0; i < 6; i++) {
        v[3 + 3 * i] = 1 + ring[i][0];
        v[4 + 3 * i] = 2 + ring[i][1];
        v[5 + 3 * i] = 4;
        t[3 * i] = 0;
        t[3 * i + 1] = (unsigned)(1 + i);
        t[3 * i + 2] = (unsigned)(1 + (i + 1) % 6);
    }
    n = count_hits(v, t, 6, o, dir, RTRI_TIE_BREAK, &w);
    CHECK(n == 1, "fan (zero %g): %d hits with the flag, want 1", zero, n);
    n = count_hits(v, t, 6, o, dir, 0, &w);
    CHECK(n == 6, "fan without the flag: %d hits, want 6", n);
}

static void test_fold(double zero)
{
    /* two triangles sharing the edge (1,2,4)-(1,2+4,4+8) (along the ray's
       view: sheared, the edge is the segment x = 0, y = 0..4), both on the
       +x side in the ray's view: one at z = 4 plane, the other tilted */
    double v[12] = {1, 2, 4, 1.25 + 2, 2.5 + 2, 4 + 1, 3, 4, 4, 1 + 2, 2 + 1, 4};
    /* vertices: 0 = (1, 2, 4), 1 = (3.25, 4.5, 5) sheared (2, 2), 2 = (3, 4, 4)
       sheared (2, 2), 3 = (3, 3, 4) sheared (2, 1) */
    unsigned t[6] = {0, 1, 3, 0, 3, 2}; /* edge 0-3 shared: 0->3 and 3->0 */
    /* the ray through the point (2, 2.5, 4) of edge 0-3?  Exactly: the
       sheared edge runs from (0, 0) to (2, 1); the ray from o meets the
       sheared origin (0, 0), i.e. vertex 0, so aim at the edge's midpoint
       instead: origin moved by (-1, -0.5, 0) */
    double om[3] = {zero + 1, 0.5, zero};
    int w, n = count_hits(v, t, 2, om, dir, RTRI_TIE_BREAK, &w);
    CHECK((n == 0 || n == 2) && w == 0, "fold (zero %g): %d hits, winding %d: want 0 or 2, 0", zero,
          n, w);
}

/* rays aimed at the vertices of an icosphere: batch, BVH and scalar loop */
static void test_mesh(void)
{
    rtri_mesh g;
    float *vf;
    size_t i, k, r;
    rtri_batchf set;
    rtri_bvhf bvh;
    unsigned *idx;
    long compared = 0, ties = 0, watertight_off = 0;
    if (!rtri_gen_icosphere(&g, 3)) {
        CHECK(0, "icosphere: %s", g.error);
        return;
    }
    vf = (float *)malloc(3 * g.nverts * sizeof(float));
    idx = (unsigned *)malloc(3 * g.ntris * sizeof(unsigned));
    for (i = 0; i < 3 * g.nverts; i++) vf[i] = (float)g.pos[i];
    for (i = 0; i < 3 * g.ntris; i++) idx[i] = g.tri[i];
    CHECK(rtri_batch_build_f(&set, RTRI_BATCH_VERTS, vf, g.nverts, 0, idx, 0, g.ntris, NULL, 0) == 0,
          "batch build");
    CHECK(rtri_bvh_build_f(&bvh, vf, g.nverts, 0, idx, 0, g.ntris, 0) == 0, "bvh build");
    for (r = 0; r < 2000; r++) {
        size_t tv = (r * 7919u) % g.nverts;
        float o[3], d[3];
        rtri_rayf ray;
        rtri_hitf hs = {0, 0, 0, 0}, hb = {0, 0, 0, 0}, hv = {0, 0, 0, 0}, h;
        size_t is = 0, ib = 0, iv = 0;
        int fs = 0, fb, fv, nall = 0, wall = 0, nc, wc;
        for (k = 0; k < 3; k++) {
            o[k] = (float)((r % 2 ? 0.3 : 2.5) * (((r * 31 + k * 17) % 13) / 6.5 - 1));
            d[k] = vf[3 * tv + k] - o[k];
        }
        ray = rtri_ray_f(rtri_vec3_f(o[0], o[1], o[2]), rtri_vec3_f(d[0], d[1], d[2]));
        ray.tmin = 0;
        {
            rtri_rayf loop = ray;
            for (i = 0; i < g.ntris; i++) {
                rtri_vec3f a = rtri_vec3_f(vf[3 * idx[3 * i]], vf[3 * idx[3 * i] + 1], vf[3 * idx[3 * i] + 2]);
                rtri_vec3f b = rtri_vec3_f(vf[3 * idx[3 * i + 1]], vf[3 * idx[3 * i + 1] + 1], vf[3 * idx[3 * i + 1] + 2]);
                rtri_vec3f c = rtri_vec3_f(vf[3 * idx[3 * i + 2]], vf[3 * idx[3 * i + 2] + 1], vf[3 * idx[3 * i + 2] + 2]);
                int with = rtri_watertight_f(&ray, a, b, c, RTRI_TIE_BREAK, &h);
                int without = rtri_watertight_f(&ray, a, b, c, 0, &h);
                if (without && !with) ties++;
                CHECK(!with || without, "the flag added a hit (ray %zu, triangle %zu)", r, i);
                if (with) {
                    nall++;
                    wall += h.front ? -1 : 1;
                }
                if (rtri_watertight_f(&loop, a, b, c, RTRI_TIE_BREAK, &h)) {
                    hs = h;
                    is = i;
                    fs = 1;
                    loop.tmax = h.t;
                }
            }
        }
        fb = rtri_batch_watertight_f(&set, &ray, RTRI_TIE_BREAK, &hb, &ib);
        fv = rtri_bvh_intersect_f(&bvh, &ray, RTRI_TIE_BREAK, &hv, &iv);
        CHECK(fb == fs && (!fs || (ib == is && hb.t == hs.t && hb.front == hs.front)),
              "ray %zu: batch %d (%zu) vs loop %d (%zu)", r, fb, ib, fs, is);
        CHECK(fv == fs && (!fs || (iv == is && hv.t == hs.t && hv.front == hs.front)),
              "ray %zu: bvh %d (%zu) vs loop %d (%zu)", r, fv, iv, fs, is);
        nc = rtri_bvh_crossings_f(&bvh, &ray, &wc);
        {
            rtri__xray xr;
            double od[3], dd[3];
            int nex = 0, wex = 0;
            for (k = 0; k < 3; k++) {
                od[k] = (double)o[k];
                dd[k] = (double)d[k];
            }
            CHECK(rtri__xray_setup(&xr, od, dd, 0, HUGE_VAL), "xray setup");
            for (i = 0; i < g.ntris; i++) {
                double a[3], b[3], c[3];
                int s;
                for (k = 0; k < 3; k++) {
                    a[k] = (double)vf[3 * idx[3 * i] + k];
                    b[k] = (double)vf[3 * idx[3 * i + 1] + k];
                    c[k] = (double)vf[3 * idx[3 * i + 2] + k];
                }
                s = rtri__cross_ray_d(&xr, a, b, c);
                nex += s != 0;
                wex += s;
            }
            CHECK(nc == nex && wc == wex, "ray %zu: crossings %d (w %d) vs exact loop %d (w %d)", r,
                  nc, wc, nex, wex);
            if (nex != nall) watertight_off++;
        }
        compared++;
    }
    printf("icosphere 3: %ld rays aimed at vertices; %ld hits removed by the tie rule; the watertight "
           "loop's count differs from the exact one on %ld\n", compared, ties, watertight_off);
    CHECK(ties > 0, "no ray met a tie: the test exercises nothing");
    rtri_batch_free_f(&set);
    rtri_bvh_free_f(&bvh);
    free(vf);
    free(idx);
    rtri_mesh_free(&g);
}

static void test_bad_input(void)
{
    rtri_bvhd bvh;
    double v[9] = {0, 0, 0, 1, 0, 0, 0, 1, 0}, nanp[3] = {0, 0, 0};
    unsigned t[3] = {0, 1, 2};
    int w = 5;
    rtri_rayd ray = rtri_ray_d(rtri_vec3_d(0, 0, 0), rtri_vec3_d(0, 0, 0));
    nanp[1] = nan("");
    CHECK(rtri_bvh_build_d(&bvh, v, 3, 0, t, 0, 1, 0) == 0, "build");
    CHECK(rtri_bvh_inside_d(&bvh, nanp) == RTRI_INSIDE_EINPUT, "NaN point");
    CHECK(rtri_bvh_inside_d(NULL, v) == RTRI_INSIDE_EINPUT, "NULL bvh");
    CHECK(rtri_bvh_crossings_d(&bvh, &ray, &w) == RTRI_BVH_EARG && w == 0, "zero direction");
    CHECK(rtri_bvh_crossings_d(NULL, &ray, &w) == RTRI_BVH_EARG, "NULL bvh");
    rtri_bvh_free_d(&bvh);
    v[4] = HUGE_VAL;
    CHECK(rtri_bvh_build_d(&bvh, v, 3, 0, t, 0, 1, 0) == 0, "build");
    CHECK(rtri_bvh_inside_d(&bvh, v) == RTRI_INSIDE_EINPUT, "mesh with an infinite vertex");
    rtri_bvh_free_d(&bvh);
}

int main(void)
{
    test_shared_edge(0.0);
    test_shared_edge(-0.0);
    test_fan(0.0);
    test_fan(-0.0);
    test_fold(0.0);
    test_fold(-0.0);
    test_mesh();
    test_bad_input();
    return rtri_test_summary("test_tiebreak");
}
