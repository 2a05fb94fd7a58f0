/* test_rule.c - unit tests of the tie-break rule and of rtri_mesh_check
   (no GMP needed).  Every expected value follows from the construction:
   a ray through an edge shared by two consistently oriented triangles
   crosses exactly one; through a vertex, exactly one triangle of the fan;
   through a fold seen edge-on, both or neither (winding 0); the same with
   -0.0 in place of 0.0; mesh check counts on closed meshes, a removed
   triangle, a flipped one, a non-manifold fin and a repeated-index
   triangle. */
#include <rtri.h>

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "../rtri_test.h" /* CHECK, rtri_test_summary */

/* sum over the triangles of rtri__cross_axis_d: crossings and winding */
static void cross_all(const double *v, const unsigned *t, int nt, const double *p, int axis,
                      int *count, int *wind, int *on)
{
    int i;
    *count = *wind = *on = 0;
    for (i = 0; i < nt; i++) {
        int r = rtri__cross_axis_d(p, axis, v + 3 * t[3 * i], v + 3 * t[3 * i + 1],
                                   v + 3 * t[3 * i + 2]);
        if (r == RTRI_ON_SURFACE) (*on)++;
        else if (r) {
            (*count)++;
            *wind += r;
        }
    }
}

/* permutes coordinates so that the plane-z construction faces `axis` */
static void place(double *dst, const double *src, int n, int axis)
{
    int i;
    for (i = 0; i < n; i++) {
        double x = src[3 * i], y = src[3 * i + 1], z = src[3 * i + 2];
        dst[3 * i + axis] = z;
        dst[3 * i + (axis + 1) % 3] = x;
        dst[3 * i + (axis + 2) % 3] = y;
    }
}

static void test_shared_edge(double zero)
{
    /* unit square in the plane "z" = 0, split along its diagonal (0,0)-(1,1) */
    double sq[12] = {zero, zero, zero, 1, zero, zero, 1, 1, zero, zero, 1, zero};
    unsigned t[6] = {0, 1, 2, 0, 2, 3}, tf[6] = {0, 2, 1, 0, 3, 2};
    double pts[5][2] = {{0.5, 0.5}, {0.25, 0.25}, {0.75, 0.75}, {0.5, zero}, {1, 0.5}};
    int dir, k, flip;
    /* dir 0..2: the ray along +axis, the square ahead at "z" = 0 from -2;
       3..5: along -axis from +2, where the facing flips */
    for (dir = 0; dir < 6; dir++)
        for (flip = 0; flip < 2; flip++)
            for (k = 0; k < 5; k++) {
                int axis = dir % 3, sg = dir < 3 ? 1 : -1;
                double v[12], p[3], q[3] = {pts[k][0], pts[k][1], -2.0 * sg};
                int c, w, on;
                place(v, sq, 4, axis);
                place(p, q, 1, axis);
                cross_all(v, flip ? tf : t, 2, p, dir, &c, &w, &on);
                /* the interior diagonal: exactly one; an outer edge point:
                   one or none would both be fine for an open square, but a
                   lone square's boundary point (0.5, 0) and (1, 0.5) must
                   give the same answer as the perturbed point: either way
                   at most one, and the winding matches the facing */
                if (k < 3) CHECK(c == 1 && on == 0, "shared edge dir %d flip %d point %d: %d crossings", dir, flip, k, c);
                else CHECK(c <= 1 && on == 0, "outer edge dir %d point %d: %d crossings", dir, k, c);
                if (c == 1) CHECK(w == sg * (flip ? -1 : 1), "winding %d, dir %d", w, dir);
                /* behind the square: nothing; on it: on-surface */
                q[2] = 2.0 * sg;
                place(p, q, 1, axis);
                cross_all(v, flip ? tf : t, 2, p, dir, &c, &w, &on);
                CHECK(c == 0 && on == 0, "behind: %d crossings, dir %d", c, dir);
                q[2] = zero;
                place(p, q, 1, axis);
                cross_all(v, flip ? tf : t, 2, p, dir, &c, &w, &on);
                CHECK(on >= 1, "on the square: on = %d, dir %d", on, dir);
            }
}

static void test_fan(void)
{
    /* a cone of 7 triangles around the apex (0, 0, 1), base ring in z = 0,
       and a flat fan of 5 around (0, 0, 0); the ray along z through the
       centre meets exactly one triangle of each */
    double v[3 * 8];
    unsigned t[3 * 7];
    int n, i, axis, c, w, on, sheet;
    for (sheet = 0; sheet < 2; sheet++) {
        double src[3 * 8];
        n = sheet ? 5 : 7;
        src[0] = 0;
        src[1] = 0;
        src[2] = sheet ? 0 : 1;
        for (i = 0; i < n; i++) {
            double a = 6.283185307179586 * i / n + 0.1;
            src[3 + 3 * i] = (double)(float)cos(a);
            src[4 + 3 * i] = (double)(float)sin(a);
            src[5 + 3 * i] = 0;
            t[3 * i] = 0;
            t[3 * i + 1] = (unsigned)(1 + i);
            t[3 * i + 2] = (unsigned)(1 + (i + 1) % n);
        }
        for (axis = 0; axis < 3; axis++) {
            double p[3], q[3] = {0, 0, -3};
            place(v, src, n + 1, axis);
            place(p, q, 1, axis);
            cross_all(v, t, n, p, axis, &c, &w, &on);
            CHECK(c == 1 && w == 1 && on == 0, "fan %d axis %d: %d crossings, winding %d", sheet, axis, c, w);
            /* reversed orientation: one front-facing crossing */
            for (i = 0; i < n; i++) {
                unsigned s = t[3 * i + 1];
                t[3 * i + 1] = t[3 * i + 2];
                t[3 * i + 2] = s;
            }
            cross_all(v, t, n, p, axis, &c, &w, &on);
            CHECK(c == 1 && w == -1, "reversed fan %d axis %d: %d crossings, winding %d", sheet, axis, c, w);
            for (i = 0; i < n; i++) {
                unsigned s = t[3 * i + 1];
                t[3 * i + 1] = t[3 * i + 2];
                t[3 * i + 2] = s;
            }
            /* the apex itself is on the surface */
            q[2] = src[2];
            place(p, q, 1, axis);
            cross_all(v, t, n, p, axis, &c, &w, &on);
            CHECK(on == n, "apex: on = %d of %d", on, n);
        }
    }
}

static void test_fold(double zero)
{
    /* two triangles sharing the edge (0,0,0)-(0,1,0), both on the side
       x > 0 as seen along z (a ridge, consistently oriented): a ray along z
       through the edge crosses both or neither, winding 0 */
    double src[12] = {zero, zero, zero, zero, 1, zero, 1, 0.5, 1, 1, 0.5, -1};
    unsigned t[6] = {0, 1, 2, 1, 0, 3};
    double ys[3] = {0.5, 0.25, 0.9};
    int axis, k, c, w, on, mirror;
    for (mirror = 0; mirror < 2; mirror++)
        for (axis = 0; axis < 3; axis++)
            for (k = 0; k < 3; k++) {
                double v[12], p[3], q[3] = {zero, ys[k], -5}, s2[12];
                memcpy(s2, src, sizeof s2);
                if (mirror) s2[6] = s2[9] = -1; /* ridge on the side x < 0 */
                place(v, s2, 4, axis);
                place(p, q, 1, axis);
                cross_all(v, t, 2, p, axis, &c, &w, &on);
                CHECK((c == 0 || c == 2) && w == 0 && on == 0,
                      "fold mirror %d axis %d y %g: %d crossings, winding %d", mirror, axis, ys[k], c, w);
            }
}

static void test_degenerate(void)
{
    /* zero-area triangles are never crossed: collinear distinct vertices,
       a repeated vertex; but a point on them is on the surface */
    double v[12] = {0, 0, 0, 1, 1, 0, 2, 2, 0, 0, 0, 0};
    double p[3] = {1, 1, -1}, q[3] = {1, 1, 0}, r[3] = {0.5, 0.5, 0};
    int axis;
    for (axis = 0; axis < 6; axis++) {
        CHECK(rtri__cross_axis_d(p, axis, v, v + 3, v + 6) == 0, "collinear crossed, axis %d", axis);
        CHECK(rtri__cross_axis_d(q, axis, v, v + 3, v + 6) == RTRI_ON_SURFACE, "on collinear, axis %d", axis);
        CHECK(rtri__cross_axis_d(r, axis, v, v + 3, v + 9) == RTRI_ON_SURFACE, "on repeated, axis %d", axis);
        CHECK(rtri__cross_axis_d(p, axis, v, v + 6, v + 9) == 0, "repeated crossed, axis %d", axis);
    }
    CHECK(rtri__cross_axis_d(p, 2, v, v + 3, v + 6) == 0, "collinear crossed along z");
}

static void test_box_inside(void)
{
    /* box [0,2]^3: points exactly behind vertices, edges and faces along
       each axis; inside iff the strict interior */
    static const double bv[24] = {0, 0, 0, 2, 0, 0, 0, 2, 0, 2, 2, 0, 0, 0, 2, 2, 0, 2, 0, 2, 2, 2, 2, 2};
    static const unsigned bt[36] = {0, 2, 3, 0, 3, 1, 4, 5, 7, 4, 7, 6, 0, 1, 5, 0, 5, 4,
                                    2, 6, 7, 2, 7, 3, 0, 4, 6, 0, 6, 2, 1, 3, 7, 1, 7, 5};
    float bf[24];
    int x, y, z, i;
#ifndef RTRI_NO_BVH
    rtri_bvhd bd;
    rtri_bvhf bf_;
#endif
    for (i = 0; i < 24; i++) bf[i] = (float)bv[i];
#ifndef RTRI_NO_BVH
    CHECK(rtri_bvh_build_d(&bd, bv, 8, 0, bt, 0, 12, 0) == 0 && rtri_bvh_build_f(&bf_, bf, 8, 0, bt, 0, 12, 0) == 0,
          "box BVH build");
#endif
    for (x = -1; x <= 3; x++)
        for (y = -1; y <= 3; y++)
            for (z = -1; z <= 3; z++) {
                double p[3] = {x, y, z};
                float pf[3] = {(float)x, (float)y, (float)z};
                int out = x < 0 || x > 2 || y < 0 || y > 2 || z < 0 || z > 2;
                int on = !out && (x == 0 || x == 2 || y == 0 || y == 2 || z == 0 || z == 2);
                int want = out ? 0 : on ? RTRI_ON_SURFACE : 1, w = 0, a;
                CHECK(rtri_inside_brute_d(bv, 8, bt, 12, p) == want, "box (%d,%d,%d)", x, y, z);
                CHECK(rtri_winding_brute_f(bf, 8, bt, 12, pf, &w) == want && (want == 2 || w == want),
                      "box f (%d,%d,%d)", x, y, z);
                for (a = 0; a < 6; a++) {
                    size_t c;
                    int ww = 0;
                    CHECK(rtri__brute_d(bv, 8, bt, 12, p, a, &c, &ww) == want && (want == 2 || ww == want),
                          "box dir %d (%d,%d,%d)", a, x, y, z);
#ifndef RTRI_NO_BVH
                    /* the BVH along each direction, every tie by the rule */
                    CHECK(rtri__bvh_inside_axis_d(&bd, p, a, 0, &ww) == want && (want == 2 || ww == want),
                          "box bvh d dir %d (%d,%d,%d)", a, x, y, z);
                    CHECK(rtri__bvh_inside_axis_f(&bf_, pf, a, 0, &ww) == want && (want == 2 || ww == want),
                          "box bvh f dir %d (%d,%d,%d)", a, x, y, z);
#endif
                }
#ifndef RTRI_NO_BVH
                CHECK(rtri_bvh_winding_d(&bd, p, &w) == want && (want == 2 || w == want),
                      "box bvh d (%d,%d,%d)", x, y, z);
                CHECK(rtri_bvh_inside_f(&bf_, pf) == want, "box bvh f (%d,%d,%d)", x, y, z);
#endif
            }
#ifndef RTRI_NO_BVH
    rtri_bvh_free_d(&bd);
    rtri_bvh_free_f(&bf_);
#endif
    /* bad input */
    {
        double p[3] = {1, 1, 1}, pn[3] = {1, (double)NAN, 1};
        unsigned bad[3] = {0, 1, 8};
        CHECK(rtri_inside_brute_d(bv, 8, bad, 1, p) == RTRI_INSIDE_EINPUT, "bad index");
        CHECK(rtri_inside_brute_d(bv, 8, bt, 12, pn) == RTRI_INSIDE_EINPUT, "NaN point");
        CHECK(rtri_inside_brute_d(bv, 8, bt, 0, p) == 0, "empty mesh");
    }
}

static void test_mesh_check(void)
{
    static const unsigned bt[36] = {0, 2, 3, 0, 3, 1, 4, 5, 7, 4, 7, 6, 0, 1, 5, 0, 5, 4,
                                    2, 6, 7, 2, 7, 3, 0, 4, 6, 0, 6, 2, 1, 3, 7, 1, 7, 5};
    unsigned t[3 * 16], strided[4 * 12];
    rtri_mesh_report r;
    unsigned char buf[3 * 16 * 12 + 64];
    int rc, i;

    rc = rtri_mesh_check(bt, 0, 12, 8, NULL, 0, &r);
    CHECK(rc == RTRI_MESH_OK && r.closed && r.parity_ok && r.winding_ok && r.edges == 18 &&
              r.boundary_edges == 0 && r.nonmanifold_edges == 0 && r.inconsistent_edges == 0 &&
              r.degenerate_tris == 0,
          "closed box: rc %d closed %d edges %zu", rc, r.closed, r.edges);
    /* caller memory at an odd address, and a stride of 4 indices */
    for (i = 0; i < 12; i++) {
        memcpy(strided + 4 * i, bt + 3 * i, 3 * sizeof(unsigned));
        strided[4 * i + 3] = 12345;
    }
    CHECK(rtri_mesh_check_bytes(12) + 1 <= sizeof buf, "buffer size");
    rc = rtri_mesh_check(strided, 4 * sizeof(unsigned), 12, 8, buf + 1, rtri_mesh_check_bytes(12), &r);
    CHECK(rc == RTRI_MESH_OK && r.closed && r.edges == 18, "strided, caller memory: rc %d", rc);
    rc = rtri_mesh_check(bt, 0, 12, 8, buf, rtri_mesh_check_bytes(12) - 1, &r);
    CHECK(rc == RTRI_MESH_ESPACE, "small memory: rc %d", rc);
    rc = rtri_mesh_check(bt, 0, 12, 7, NULL, 0, &r);
    CHECK(rc == RTRI_MESH_EINDEX, "index range: rc %d", rc);
    rc = rtri_mesh_check(bt, 2, 12, 8, NULL, 0, &r);
    CHECK(rc == RTRI_MESH_EARG, "stride: rc %d", rc);
    CHECK(rtri_mesh_check(NULL, 0, 12, 8, NULL, 0, &r) == RTRI_MESH_EARG, "NULL idx");

    /* one triangle removed: its 3 edges become boundary edges */
    rc = rtri_mesh_check(bt + 3, 0, 11, 8, NULL, 0, &r);
    CHECK(rc == 0 && !r.closed && !r.parity_ok && !r.winding_ok && r.boundary_edges == 3 &&
              r.odd_edges == 3 && r.edges == 18,
          "removed: boundary %zu", r.boundary_edges);
    /* one flipped: its 3 edges are used twice in the same direction */
    memcpy(t, bt, sizeof bt);
    t[1] = 3;
    t[2] = 2;
    rc = rtri_mesh_check(t, 0, 12, 8, NULL, 0, &r);
    CHECK(rc == 0 && !r.closed && r.parity_ok && !r.winding_ok && r.inconsistent_edges == 3 &&
              r.boundary_edges == 0 && r.unbalanced_edges == 3,
          "flipped: inconsistent %zu", r.inconsistent_edges);
    /* a fin on edge 0-3: (0, 3, 8) adds one use to 0-3 and two boundary edges */
    memcpy(t, bt, sizeof bt);
    t[36] = 0;
    t[37] = 3;
    t[38] = 8;
    rc = rtri_mesh_check(t, 0, 13, 9, NULL, 0, &r);
    CHECK(rc == 0 && !r.closed && r.nonmanifold_edges == 1 && r.boundary_edges == 2 &&
              r.odd_edges == 3,
          "fin: nonmanifold %zu boundary %zu", r.nonmanifold_edges, r.boundary_edges);
    /* two fins on it, opposite ways, closed up: used 4 times, balanced */
    memcpy(t, bt, sizeof bt);
    t[36] = 0; t[37] = 3; t[38] = 8;
    t[39] = 3; t[40] = 0; t[41] = 8;
    rc = rtri_mesh_check(t, 0, 14, 9, NULL, 0, &r);
    CHECK(rc == 0 && !r.closed && r.nonmanifold_edges == 1 && r.parity_ok && r.winding_ok,
          "double fin: nonmanifold %zu parity %d winding %d", r.nonmanifold_edges, r.parity_ok, r.winding_ok);
    /* repeated index: skipped, reported */
    memcpy(t, bt, sizeof bt);
    t[36] = 5; t[37] = 5; t[38] = 1;
    rc = rtri_mesh_check(t, 0, 13, 8, NULL, 0, &r);
    CHECK(rc == 0 && r.closed && r.degenerate_tris == 1, "repeated index: degenerate %zu", r.degenerate_tris);
    rc = rtri_mesh_check(t, 0, 0, 8, NULL, 0, &r);
    CHECK(rc == 0 && r.closed && r.edges == 0, "empty mesh: rc %d", rc);
}

/* ---- rtri_bvh_crossings along general directions ----
   Every ray below passes exactly through an edge or a vertex: the target
   point X and the direction d are small dyadic numbers, and the origin
   o = X - 4 d (or o inside, d = X - o) is exact, so the line meets X at
   t = 4 (t = 1).  All values are floats, so the float BVH sees the same
   rays (and the same bounds, where they are floats). */

/* crossings of o + t d, tmin < t < tmax, three ways: the loop over
   rtri__cross_ray_d, the double BVH and the float BVH; they must agree
   (returns the count, -100 when they do not) */
static int cross_ray3(const double *v, int nv, const unsigned *t, int nt, const double *o,
                      const double *d, double tmin, double tmax, int *wind)
{
    rtri__xray xr;
    rtri_bvhd bd;
    rtri_bvhf bf;
    float vf[3 * 16];
    int i, c = 0, w = 0, cd, wd, cf, wf;
    if (!rtri__xray_setup(&xr, o, d, tmin, tmax)) return -101;
    for (i = 0; i < nt; i++) {
        int s = rtri__cross_ray_d(&xr, v + 3 * t[3 * i], v + 3 * t[3 * i + 1], v + 3 * t[3 * i + 2]);
        c += s != 0;
        w += s;
    }
    for (i = 0; i < 3 * nv; i++) vf[i] = (float)v[i];
    if (rtri_bvh_build_d(&bd, v, (size_t)nv, 0, t, 0, (size_t)nt, 0) != 0) return -102;
    if (rtri_bvh_build_f(&bf, vf, (size_t)nv, 0, t, 0, (size_t)nt, 0) != 0) return -103;
    {
        rtri_rayd rd = rtri_ray_d(rtri_vec3_d(o[0], o[1], o[2]), rtri_vec3_d(d[0], d[1], d[2]));
        rtri_rayf rf = rtri_ray_f(rtri_vec3_f((float)o[0], (float)o[1], (float)o[2]),
                                  rtri_vec3_f((float)d[0], (float)d[1], (float)d[2]));
        rd.tmin = tmin;
        rd.tmax = tmax;
        rf.tmin = (float)tmin;
        rf.tmax = (float)tmax;
        cd = rtri_bvh_crossings_d(&bd, &rd, &wd);
        cf = rtri_bvh_crossings_f(&bf, &rf, &wf);
    }
    rtri_bvh_free_d(&bd);
    rtri_bvh_free_f(&bf);
    *wind = w;
    /* bounds that are no floats (one double ulp from 4): the double BVH only */
    if ((double)(float)tmin != tmin || (double)(float)tmax != tmax) {
        cf = c;
        wf = w;
    }
    if (cd != c || wd != w || cf != c || wf != w) {
        printf("  loop %d (w %d), bvh d %d (w %d), bvh f %d (w %d)\n", c, w, cd, wd, cf, wf);
        return -100;
    }
    return c;
}

/* directions: dominant z, x and y, signs mixed (the perturbation's axes
   are the two other than the dominant one) */
static const double gdirs[8][3] = {{1, 2, 3},   {-3, 1, 2},   {2, -1, -5},  {5, 4, 1},
                                   {-4, 1, -3}, {0.5, -7, 2}, {1, 3, -0.25}, {-2, -2, 1}};

static void test_general_shared_edge(double zero)
{
    /* the unit square in z = 0 split along its diagonal (normal +z), and
       points on the diagonal, on an outer edge, and a corner shared by both */
    double v[12] = {zero, zero, zero, 1, zero, zero, 1, 1, zero, zero, 1, zero};
    unsigned t[6] = {0, 1, 2, 0, 2, 3};
    double X[4][3] = {{0.5, 0.5, zero}, {0.25, 0.25, zero}, {0.75, 0.75, zero}, {1, 1, zero}};
    int k, q, i, c, w;
    for (q = 0; q < 8; q++)
        for (k = 0; k < 4; k++) {
            double o[3], d[3];
            int want_w;
            for (i = 0; i < 3; i++) {
                d[i] = gdirs[q][i];
                o[i] = X[k][i] - 4 * d[i];
            }
            want_w = d[2] > 0 ? 1 : -1; /* back-facing (d.n > 0): +1 */
            c = cross_ray3(v, 4, t, 2, o, d, 0, HUGE_VAL, &w);
            /* the diagonal's points: exactly one of the two triangles */
            if (k < 3) CHECK(c == 1 && w == want_w, "shared edge dir %d point %d: %d crossings, w %d", q, k, c, w);
            /* the corner (1, 1) on the square's boundary: at most one */
            else CHECK(c == 0 || (c == 1 && w == want_w), "corner dir %d: %d crossings, w %d", q, c, w);
            /* t = 4: before it, not yet; an interval around it (its
               bounds decided by rtri__plane_t's error bound), yes */
            c = cross_ray3(v, 4, t, 2, o, d, 0, 3.5, &w);
            CHECK(c == 0, "tmax 3.5 dir %d point %d: %d", q, k, c);
            if (k < 3) {
                c = cross_ray3(v, 4, t, 2, o, d, 3.5, 4.5, &w);
                CHECK(c == 1, "(3.5, 4.5) dir %d point %d: %d", q, k, c);
                c = cross_ray3(v, 4, t, 2, o, d, 4.5, HUGE_VAL, &w);
                CHECK(c == 0, "tmin 4.5 dir %d point %d: %d", q, k, c);
                /* bounds at t = 4 itself and one ulp either side: t is within
                   rtri__plane_t's error bound, the exact comparison decides */
                c = cross_ray3(v, 4, t, 2, o, d, 4, HUGE_VAL, &w);
                CHECK(c == 0, "tmin 4 dir %d point %d: %d", q, k, c);
                c = cross_ray3(v, 4, t, 2, o, d, 0, 4, &w);
                CHECK(c == 0, "tmax 4 dir %d point %d: %d", q, k, c);
                c = cross_ray3(v, 4, t, 2, o, d, nextafter(4.0, 0.0), nextafter(4.0, 8.0), &w);
                CHECK(c == 1, "(4-, 4+) dir %d point %d: %d", q, k, c);
                /* negative bounds, the origin beyond the square: o' = X + 4 d
                   meets it at t = -4 */
                {
                    double o2[3];
                    for (i = 0; i < 3; i++) o2[i] = X[k][i] + 4 * d[i];
                    c = cross_ray3(v, 4, t, 2, o2, d, -4, 0, &w);
                    CHECK(c == 0, "(-4, 0) dir %d point %d: %d", q, k, c);
                    c = cross_ray3(v, 4, t, 2, o2, d, nextafter(-4.0, -8.0), -3, &w);
                    CHECK(c == 1 && w == want_w, "(-4-, -3) dir %d point %d: %d", q, k, c);
                    c = cross_ray3(v, 4, t, 2, o2, d, -HUGE_VAL, nextafter(-4.0, -8.0), &w);
                    CHECK(c == 0, "(-inf, -4-) dir %d point %d: %d", q, k, c);
                }
            }
            /* the origin on the diagonal itself: t = 0 is not in (0, inf),
               but is in (-1, inf); the count is then 1 */
            c = cross_ray3(v, 4, t, 2, X[k], d, 0, HUGE_VAL, &w);
            CHECK(c == 0, "origin on the edge, dir %d point %d: %d crossings", q, k, c);
            if (k < 3) {
                c = cross_ray3(v, 4, t, 2, X[k], d, -1, HUGE_VAL, &w);
                CHECK(c == 1 && w == want_w, "origin on the edge, tmin -1, dir %d point %d: %d crossings", q, k, c);
            }
        }
    /* a ray in the square's plane, through the diagonal: parallel, never
       crossed */
    {
        double o[3] = {-1, 0, zero}, d[3] = {2, 1, zero};
        c = cross_ray3(v, 4, t, 2, o, d, 0, HUGE_VAL, &w);
        CHECK(c == 0 && w == 0, "in the plane: %d crossings", c);
    }
}

static void test_general_vertex(void)
{
    /* two octahedra |x| + |y| + |z - z0| <= 1 (z0 = 0, 2, outward normals)
       touching at the vertex (0, 0, 1).  From inside the lower one through
       that vertex into the upper: the perturbed ray leaves the lower (+1),
       enters the upper (-1) and leaves it (+1): 3 crossings, winding 1,
       whichever side of the vertex it passes; with tmax = 1.5 (between the
       vertex and the upper octahedron's far side at t = 3.67) 2
       crossings, winding 0 */
    double v[3 * 12];
    unsigned t[3 * 16];
    int s, f, i, c, w, q;
    for (s = 0; s < 2; s++) {
        double z0 = 2.0 * s;
        double pts[6][3] = {{1, 0, 0}, {0, 1, 0}, {-1, 0, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
        for (i = 0; i < 6; i++) {
            v[18 * s + 3 * i] = pts[i][0];
            v[18 * s + 3 * i + 1] = pts[i][1];
            v[18 * s + 3 * i + 2] = pts[i][2] + z0;
        }
        for (f = 0; f < 4; f++) {
            unsigned a = (unsigned)(6 * s + f), b = (unsigned)(6 * s + (f + 1) % 4);
            /* (a, b, top) has normal outward-up, (b, a, bottom) outward-down */
            t[24 * s + 6 * f] = a; t[24 * s + 6 * f + 1] = b; t[24 * s + 6 * f + 2] = (unsigned)(6 * s + 4);
            t[24 * s + 6 * f + 3] = b; t[24 * s + 6 * f + 4] = a; t[24 * s + 6 * f + 5] = (unsigned)(6 * s + 5);
        }
    }
    {
        /* sanity of the construction: a point inside the lower one, ray
           along a generic direction through no vertex */
        double o[3] = {0.125, -0.0625, 0.25}, d[3] = {0.3, 0.1, -0.7};
        c = cross_ray3(v, 12, t, 16, o, d, 0, HUGE_VAL, &w);
        CHECK(c == 1 && w == 1, "octahedron, generic ray: %d crossings, winding %d", c, w);
    }
    for (q = 0; q < 4; q++) {
        /* origins inside the lower octahedron; d = vertex - o, |dx| + |dy| <
           dz, so d points into the upper one */
        double os[4][3] = {{0.125, -0.0625, 0.25}, {-0.25, 0.125, 0.5}, {0, 0, 0}, {0.0625, 0.0625, -0.5}};
        double d[3];
        for (i = 0; i < 3; i++) d[i] = (i == 2 ? 1.0 : 0.0) - os[q][i];
        c = cross_ray3(v, 12, t, 16, os[q], d, 0, HUGE_VAL, &w);
        CHECK(c == 3 && w == 1, "through the shared vertex, origin %d: %d crossings, winding %d", q, c, w);
        c = cross_ray3(v, 12, t, 16, os[q], d, 0, 1.5, &w);
        CHECK(c == 2 && w == 0, "through the shared vertex to t 1.5, origin %d: %d crossings, winding %d", q, c, w);
        /* through a vertex of the lower one only (its equator (1, 0, 0)) */
        for (i = 0; i < 3; i++) d[i] = (i == 0 ? 1.0 : 0.0) - os[q][i];
        c = cross_ray3(v, 12, t, 16, os[q], d, 0, HUGE_VAL, &w);
        CHECK(c == 1 && w == 1, "through an equator vertex, origin %d: %d crossings, winding %d", q, c, w);
    }
}

static void test_general_fold(double zero)
{
    /* a roof: ridge (0,0,1)-(2,0,1), feet (1,-1,0) and (1,1,0); the two
       triangles share the ridge in opposite directions.  A line through a
       ridge point with |dz| < |dy| stays above both slopes (z = 1 - |y|
       near the ridge): it touches the roof only there, so the perturbed
       line crosses both or neither: count 0 or 2, winding 0 */
    double v[12] = {zero, zero, 1, 2, zero, 1, 1, -1, zero, 1, 1, zero};
    unsigned t[6] = {0, 1, 2, 1, 0, 3};
    double ds[6][3] = {{1, 4, 1}, {0.5, -3, -1}, {-2, 1, 0.5}, {0, 5, -2}, {3, -1, zero}, {-1, 8, 7}};
    double xs[3] = {1, 0.5, 1.75};
    int q, k, i, c, w;
    for (q = 0; q < 6; q++)
        for (k = 0; k < 3; k++) {
            double o[3], X[3] = {xs[k], zero, 1};
            for (i = 0; i < 3; i++) o[i] = X[i] - 4 * ds[q][i];
            c = cross_ray3(v, 4, t, 2, o, ds[q], 0, HUGE_VAL, &w);
            CHECK((c == 0 || c == 2) && w == 0, "fold dir %d x %g: %d crossings, winding %d", q, xs[k], c, w);
        }
}

/* The BVH's leaf lane test (rtri__bvh_axis_lanes_*) decides some lanes
   itself, with rtri__edges2d's fast path in the tree's precision (SIMD):
   every lane it calls crossed must be crossed with that sign by the exact
   per-triangle test, every kept lane it neither calls crossed nor leaves
   to the exact test must be missed by it, without a tie.  Triangles wholly
   ahead (the only ones it decides) with p a few units in the last place
   beside an edge (where rounding decides the computed sign: a fast path
   without its bound gets about 0.5% of these wrong), near a vertex at the
   origin on a third of them (s = 2^-1 ... 2^-30), and random ones.  The
   scalar build leaves every lane its box test keeps to the exact test. */
static void lane_point(rtri_test_rng *g, const double *a, const double *b, int i, int j,
                       double *pi, double *pj, int prec)
{
    double s = (rtri_test_next(g) & 1) ? rtri_test_uniform(g)
                                       : ldexp(1.0, -(int)(1 + rtri_test_next(g) % 30));
    double q[2];
    int n;
    q[0] = a[i] + s * (b[i] - a[i]);
    q[1] = a[j] + s * (b[j] - a[j]);
    for (n = 0; n < 2; n++) {
        int steps = (int)(rtri_test_next(g) % 7) - 3;
        if (prec == 0) {
            float x = (float)q[n];
            for (; steps > 0; steps--) x = nextafterf(x, HUGE_VALF);
            for (; steps < 0; steps++) x = nextafterf(x, -HUGE_VALF);
            q[n] = (double)x;
        } else {
            for (; steps > 0; steps--) q[n] = nextafter(q[n], HUGE_VAL);
            for (; steps < 0; steps++) q[n] = nextafter(q[n], -HUGE_VAL);
        }
    }
    *pi = q[0];
    *pj = q[1];
}

static void test_lanes(void)
{
    rtri_test_rng g = {12345};
    long decided = 0, left = 0, iter;
    for (iter = 0; iter < 20000; iter++) {
        int prec = (int)(iter & 1), axis = (int)(rtri_test_next(&g) % 6), k = axis % 3;
        int i = (k + 1) % 3, j = (k + 2) % 3, n, c, sgn = axis >= 3 ? -1 : 1;
        rtri__bvh_leaff lf;
        rtri__bvh_leafd ld;
        /* a leaf's lanes: eight floats, four doubles */
        const int lanes = prec == 0 ? (int)(sizeof lf.v[0] / sizeof lf.v[0][0])
                                    : (int)(sizeof ld.v[0] / sizeof ld.v[0][0]);
        double tri[8][9], p[3];
        rtri__axis_rayf rf;
        rtri__axis_rayd rd;
        float pf[3];
        unsigned got;
        for (n = 0; n < lanes; n++) {
            for (c = 0; c < 9; c++) {
                double x = 2 * rtri_test_uniform(&g) - 1;
                if (n < 3 && iter % 3 == 0 && c < 3) x *= 1e-3; /* a vertex near the origin */
                if (c % 3 == k) x = sgn * (1 + rtri_test_uniform(&g)); /* wholly ahead of p */
                tri[n][c] = prec == 0 ? (double)(float)x : x;
            }
        }
        /* p beside an edge of lane iter % lanes (edge a -> b, b -> c or c -> a) */
        n = (int)(iter % lanes);
        c = (int)(rtri_test_next(&g) % 3);
        lane_point(&g, tri[n] + 3 * c, tri[n] + 3 * ((c + 1) % 3), i, j, &p[i], &p[j], prec);
        p[k] = 0;
        for (n = 0; n < lanes; n++)
            for (c = 0; c < 9; c++) {
                if (prec == 0) lf.v[c][n] = (float)tri[n][c];
                else ld.v[c][n] = tri[n][c];
            }
        pf[0] = (float)p[0];
        pf[1] = (float)p[1];
        pf[2] = (float)p[2];
        if (prec == 0) {
            rtri__axis_ray_setup_f(&rf, pf, axis);
            got = rtri__bvh_axis_lanes_f(&lf, &rf);
        } else {
            rtri__axis_ray_setup_d(&rd, p, axis);
            got = rtri__bvh_axis_lanes_d(&ld, &rd);
        }
        for (n = 0; n < lanes; n++) {
            int tie = 0, want = rtri__cross_axis_tie_d(p, axis, tri[n], tri[n] + 3, tri[n] + 6, &tie);
            int kept = rtri__cross_bbox_d(p, axis, tri[n], tri[n] + 3, tri[n] + 6);
            unsigned bit = 1u << n;
            /* the masks' fields: kept, ahead, all positive, all negative */
            int up = (got >> (2 * lanes)) & bit ? 1 : 0, down = (got >> (3 * lanes)) & bit ? 1 : 0;
            int rest = got & bit ? 1 : 0;
            if (up || down) {
                decided++;
                CHECK(!rest && !(up && down) && tie == 0 && want == (up ? sgn : -sgn),
                      "lane test %s axis %d lane %d: decided %s, exact %d (tie %d)", prec ? "d" : "f", axis,
                      n, up ? "up" : "down", want, tie);
            } else if (rest) {
                left++; /* the exact test's to decide */
            } else {
                CHECK(want == 0 && tie == 0, "lane test %s axis %d lane %d: dropped, exact %d (tie %d, kept %d)",
                      prec ? "d" : "f", axis, n, want, tie, kept);
            }
        }
    }
    printf("lane test: %ld lanes decided crossed, %ld left to the exact test\n", decided, left);
    /* the header's condition for its SIMD lane test: SSE2 on x86 (aarch64
       and RTRI_NO_SIMD builds take the scalar one) */
#if defined(RTRI_NO_SIMD) || !(defined(__SSE2__) || defined(_M_X64))
    CHECK(decided == 0 && left > 0, "the scalar build decided %ld lanes, left %ld", decided, left);
#else
    CHECK(decided > 1000, "only %ld lanes decided", decided);
#endif
}

int main(void)
{
    test_lanes();
    test_shared_edge(0.0);
    test_shared_edge(-0.0);
    test_fan();
    test_fold(0.0);
    test_fold(-0.0);
    test_degenerate();
    test_box_inside();
    test_mesh_check();
    test_general_shared_edge(0.0);
    test_general_shared_edge(-0.0);
    test_general_vertex();
    test_general_fold(0.0);
    test_general_fold(-0.0);
    return rtri_test_summary("test_rule");
}
