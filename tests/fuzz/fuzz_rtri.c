/* fuzz_rtri.c - libFuzzer target for every rtri routine (float and double).
   Built with clang -fsanitize=fuzzer,address,undefined by run_fuzz.sh (or
   the rtri_fuzz target when CMake's C compiler is clang); the same file,
   compiled with RTRI_FUZZ_REPLAY by any compiler, is fuzz_replay, which runs
   the seed corpus (and any saved crash input) as a CTest test.

   Input bytes -> one case:
     byte 0  mode: bits 0-1 how the 15 coordinates are encoded
                   (0 raw float32 bits, 1 raw float64 bits, 2 int8 / 8,
                    3 int8 * 2^(int8 exponent byte / 4)),
                   bits 2-3 flags (RTRI_CULL_BACK, RTRI_CULL_FRONT),
                   bits 4-5 interval (0 [0, inf), 1 two more encoded values,
                    2 (-inf, inf), 3 [encoded value, inf))
     then org, dir, v0, v1, v2 (15 values) and the interval values; missing
     bytes read as zero.
   Checks, for every routine in both precisions (a failure aborts):
     - no undefined behaviour, no out-of-bounds access (the sanitizers);
     - a miss leaves *hit untouched (byte for byte);
     - a hit has finite t with tmin < t < tmax, u >= 0, v >= 0,
       u + v <= 1 + 2 eps (u and v are each rounded once), and respects the
       culling flags;
     - float agrees with double where the case is well-conditioned: the
       values are floats of moderate size, the triangle is not a sliver
       (twice its area >= 0.1 of its longest edge squared) nor small seen
       from the origin (longest edge >= 0.1 of the distance to every vertex,
       S the largest), the ray is not grazing (|cos| >= 0.1), barycentrics
       of the hit point of the line are >= 1e-2 away from 0, and the hit is
       >= 1e-2 S along the ray from the origin, tmin and tmax.  Then the ray
       is >= 1e-2 * 0.1 * 0.1 * 0.1 S = 1e-5 S (170 float unit roundoffs)
       from every edge seen along the ray and >= 1e-3 S from the plane at the
       interval ends: robust in the sense of exact.h in float.  Every float
       and double routine must give the verdict of a plain double
       Moller-Trumbore evaluation (its own error is ~1e-15 S there), and t
       within 64 u S / (|dir| |cos|) + 2 eps |t| of it;
     - every batch query (closest and any hit, Moller, plane, watertight, both
       precisions) on a set built from the case's triangle returns what the
       scalar routine returns in a closest-hit loop, bit for bit (see
       FZ_DEFINE_BATCH). */
#include <float.h>
#include <math.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "rtri.h"

typedef struct {
    double org[3], dir[3], v[3][3], tmin, tmax;
    unsigned flags;
    int floats; /* every value is a float */
} fz_case;

static void fz_fail(const fz_case *c, const char *routine, const char *what)
{
    int i;
    fprintf(stderr, "fuzz_rtri: %s: %s\n  org %a %a %a dir %a %a %a\n", routine, what, c->org[0],
            c->org[1], c->org[2], c->dir[0], c->dir[1], c->dir[2]);
    for (i = 0; i < 3; i++) fprintf(stderr, "  v%d %a %a %a\n", i, c->v[i][0], c->v[i][1], c->v[i][2]);
    fprintf(stderr, "  tmin %a tmax %a flags %u\n", c->tmin, c->tmax, c->flags);
    abort();
}

/* ---- decoding ---- */
typedef struct { const uint8_t *p; size_t n, at; } fz_in;
static uint8_t fz_byte(fz_in *in) { return in->at < in->n ? in->p[in->at++] : 0; }
static double fz_value(fz_in *in, int enc)
{
    uint8_t b[8];
    size_t i;
    switch (enc) {
    case 0: {
        float f;
        uint32_t u = 0;
        for (i = 0; i < 4; i++) u |= (uint32_t)fz_byte(in) << (8 * i);
        memcpy(&f, &u, sizeof f);
        return (double)f;
    }
    case 1: {
        double d;
        uint64_t u = 0;
        for (i = 0; i < 8; i++) b[i] = fz_byte(in);
        for (i = 0; i < 8; i++) u |= (uint64_t)b[i] << (8 * i);
        memcpy(&d, &u, sizeof d);
        return d;
    }
    case 2: return (double)(int8_t)fz_byte(in) / 8.0;
    default: {
        int m = (int8_t)fz_byte(in), e = (int8_t)fz_byte(in);
        return ldexp((double)m, e / 4);
    }
    }
}

/* ---- checks of one precision, one body for float and double ---- */
#define FZ_DEFINE(T, S, EPS, MAXV)                                                              \
    static int fz_run_##S(const fz_case *c, int which, rtri_hit##S *out)                  \
    {                                                                                     \
        rtri_ray##S ray;                                                                  \
        rtri_vec3##S a, b, e;                                                             \
        rtri_hit##S hit, before;                                                          \
        rtri_plane##S pl;                                                                 \
        int r;                                                                            \
        static const char *names[3] = {"moller_" #S, "plane_" #S, "watertight_" #S};     \
        ray.org = rtri_vec3_##S((T)c->org[0], (T)c->org[1], (T)c->org[2]);               \
        ray.dir = rtri_vec3_##S((T)c->dir[0], (T)c->dir[1], (T)c->dir[2]);               \
        ray.tmin = (T)c->tmin;                                                            \
        ray.tmax = (T)c->tmax;                                                            \
        a = rtri_vec3_##S((T)c->v[0][0], (T)c->v[0][1], (T)c->v[0][2]);                   \
        b = rtri_vec3_##S((T)c->v[1][0], (T)c->v[1][1], (T)c->v[1][2]);                   \
        e = rtri_vec3_##S((T)c->v[2][0], (T)c->v[2][1], (T)c->v[2][2]);                   \
        memset(&hit, 0x5A, sizeof hit);                                                   \
        before = hit;                                                                     \
        if (which == 0) r = rtri_moller_##S(&ray, a, b, e, c->flags, &hit);               \
        else if (which == 1) {                                                            \
            rtri_plane_prepare_##S(&pl, a, b, e);                                         \
            r = rtri_plane_##S(&ray, &pl, c->flags, &hit);                                \
        } else r = rtri_watertight_##S(&ray, a, b, e, c->flags, &hit);                    \
        if (r != 0 && r != 1) fz_fail(c, names[which], "return value not 0 or 1");        \
        if (!r) {                                                                         \
            if (memcmp(&hit, &before, sizeof hit)) fz_fail(c, names[which], "miss wrote *hit"); \
            return 0;                                                                     \
        }                                                                                 \
        if (!(fabs((double)hit.t) <= (double)(MAXV)) || !(hit.t > ray.tmin && hit.t < ray.tmax)) \
            fz_fail(c, names[which], "t not finite or not inside (tmin, tmax)");          \
        if (!(hit.u >= 0 && hit.v >= 0 && (double)hit.u + (double)hit.v <= 1 + 2 * (double)(EPS))) \
            fz_fail(c, names[which], "u, v outside the triangle");                        \
        if ((c->flags & RTRI_CULL_BACK) && !hit.front) fz_fail(c, names[which], "back face with RTRI_CULL_BACK"); \
        if ((c->flags & RTRI_CULL_FRONT) && hit.front) fz_fail(c, names[which], "front face with RTRI_CULL_FRONT"); \
        *out = hit;                                                                       \
        return 1;                                                                         \
    }
FZ_DEFINE(float, f, FLT_EPSILON, FLT_MAX)
FZ_DEFINE(double, d, DBL_EPSILON, DBL_MAX)

/* ---- the batch queries against the scalar loop, one body for both ----
   The case's triangle fills a set of FZ_NTRI triangles: triangle i has its
   vertices rotated by i % 3, mirrored (v0, v2, v1) when (i / 3) is odd, and
   scaled by 2^(i / 6 - 1) (exact unless it overflows or underflows, which
   the lanes must handle as the scalar routine does); every seventh is all
   zeros.  19 triangles: one full float block of 16 and a partial one, two
   full double blocks of 8 and a partial one.  Each query, closest hit and
   any hit, must return what the scalar routine returns in the loop
   "if (hit) ray.tmax = h.t" -- the same index and the same bits. */
#define FZ_NTRI 19
#define FZ_DEFINE_BATCH(T, S)                                                                   \
    static void fz_batch_tri_##S(const fz_case *c, size_t i, rtri_vec3##S v[3])           \
    {                                                                                     \
        size_t j, r = i % 3, m = (i / 3) % 2;                                             \
        T sc = (T)ldexp(1.0, (int)(i / 6) - 1);                                           \
        for (j = 0; j < 3; j++) {                                                         \
            size_t src = m ? (r + 3 - j) % 3 : (r + j) % 3;                               \
            v[j] = rtri_vec3_##S((T)c->v[src][0] * sc, (T)c->v[src][1] * sc,              \
                                 (T)c->v[src][2] * sc);                                   \
            if (i % 7 == 6) v[j] = rtri_vec3_##S(0, 0, 0);                                \
        }                                                                                 \
    }                                                                                     \
    static int fz_scalar_##S(int which, const rtri_ray##S *ray, const rtri_vec3##S *v,    \
                             unsigned cull, rtri_hit##S *h)                               \
    {                                                                                     \
        rtri_plane##S pl;                                                                 \
        if (which == 0) return rtri_moller_##S(ray, v[0], v[1], v[2], cull, h);           \
        if (which == 1) {                                                                 \
            rtri_plane_prepare_##S(&pl, v[0], v[1], v[2]);                                \
            return rtri_plane_##S(ray, &pl, cull, h);                                     \
        }                                                                                 \
        return rtri_watertight_##S(ray, v[0], v[1], v[2], cull, h);                       \
    }                                                                                     \
    static void fz_batch_##S(const fz_case *c)                                            \
    {                                                                                     \
        static const char *names[3] = {"batch_moller_" #S, "batch_plane_" #S,             \
                                       "batch_watertight_" #S};                           \
        T xyz[FZ_NTRI * 9];                                                               \
        rtri_vec3##S v[FZ_NTRI][3];                                                       \
        rtri_batch##S verts, planes;                                                      \
        rtri_ray##S ray0;                                                                 \
        size_t i, j;                                                                      \
        int which, any;                                                                   \
        ray0.org = rtri_vec3_##S((T)c->org[0], (T)c->org[1], (T)c->org[2]);              \
        ray0.dir = rtri_vec3_##S((T)c->dir[0], (T)c->dir[1], (T)c->dir[2]);              \
        ray0.tmin = (T)c->tmin;                                                           \
        ray0.tmax = (T)c->tmax;                                                           \
        for (i = 0; i < FZ_NTRI; i++) {                                                   \
            fz_batch_tri_##S(c, i, v[i]);                                                 \
            for (j = 0; j < 3; j++) {                                                     \
                xyz[9 * i + 3 * j] = v[i][j].x;                                           \
                xyz[9 * i + 3 * j + 1] = v[i][j].y;                                       \
                xyz[9 * i + 3 * j + 2] = v[i][j].z;                                       \
            }                                                                             \
        }                                                                                 \
        if (rtri_batch_build_##S(&verts, RTRI_BATCH_VERTS, xyz, 3 * FZ_NTRI, 0, NULL, 0,  \
                                 FZ_NTRI, NULL, 0) != RTRI_BATCH_OK ||                    \
            rtri_batch_build_##S(&planes, RTRI_BATCH_PLANE, xyz, 3 * FZ_NTRI, 0, NULL, 0, \
                                 FZ_NTRI, NULL, 0) != RTRI_BATCH_OK)                      \
            fz_fail(c, "batch_build_" #S, "building a set of 19 triangles failed");      \
        for (which = 0; which < 3; which++)                                               \
            for (any = 0; any < 2; any++) {                                               \
                unsigned flags = c->flags | (any ? RTRI_ANY_HIT : 0u);                    \
                rtri_ray##S ray = ray0;                                                   \
                rtri_hit##S hb, hs, h;                                                    \
                size_t ib = (size_t)-1, is = (size_t)-1;                                  \
                int rb, rs = 0;                                                           \
                memset(&hb, 0x5A, sizeof hb);                                             \
                memset(&hs, 0x5A, sizeof hs);                                             \
                rb = which == 0 ? rtri_batch_moller_##S(&verts, &ray0, flags, &hb, &ib)   \
                   : which == 1 ? rtri_batch_plane_##S(&planes, &ray0, flags, &hb, &ib)   \
                                : rtri_batch_watertight_##S(&verts, &ray0, flags, &hb, &ib); \
                for (i = 0; i < FZ_NTRI; i++)                                             \
                    if (fz_scalar_##S(which, &ray, v[i], c->flags, &h)) {                 \
                        rs = 1; hs = h; is = i; ray.tmax = h.t;                           \
                        if (any) break;                                                   \
                    }                                                                     \
                if (rb != rs) fz_fail(c, names[which], rs ? "the scalar loop hits, the batch misses" \
                                                          : "the batch hits, the scalar loop misses"); \
                if (rb && (ib != is || memcmp(&hb.t, &hs.t, sizeof hb.t) ||               \
                           memcmp(&hb.u, &hs.u, sizeof hb.u) ||                           \
                           memcmp(&hb.v, &hs.v, sizeof hb.v) || hb.front != hs.front))    \
                    fz_fail(c, names[which], "index or bits of the hit differ from the scalar loop"); \
                if (!rb && memcmp(&hb, &hs, sizeof hb))                                   \
                    fz_fail(c, names[which], "a batch miss wrote *hit");                  \
            }                                                                             \
        rtri_batch_free_##S(&verts);                                                      \
        rtri_batch_free_##S(&planes);                                                     \
    }
FZ_DEFINE_BATCH(float, f)
FZ_DEFINE_BATCH(double, d)

/* the double reference of a float case, or 0 when it is not well-conditioned */
static int fz_reference(const fz_case *c, int *hit, double *t, double *ttol)
{
    const double *vals[5];
    double e1[3], e2[3], n[3], s[3], p[3], q[3], det, u, v, tt, nn, dd, lmax = 0, cs, smax = 0;
    int i, k, front;
    vals[0] = c->org; vals[1] = c->dir; vals[2] = c->v[0]; vals[3] = c->v[1]; vals[4] = c->v[2];
    if (!c->floats) return 0;
    for (i = 0; i < 5; i++)
        for (k = 0; k < 3; k++) {
            double x = fabs(vals[i][k]);
            if (!(x <= 0x1p40) || (x != 0 && x < 0x1p-40)) return 0;
        }
    if (c->tmin != c->tmin || c->tmax != c->tmax) return 0;
    for (k = 0; k < 3; k++) {
        e1[k] = c->v[1][k] - c->v[0][k];
        e2[k] = c->v[2][k] - c->v[0][k];
        s[k] = c->org[k] - c->v[0][k];
    }
    n[0] = e1[1] * e2[2] - e1[2] * e2[1];
    n[1] = e1[2] * e2[0] - e1[0] * e2[2];
    n[2] = e1[0] * e2[1] - e1[1] * e2[0];
    for (i = 0; i < 3; i++) {
        double l = 0;
        for (k = 0; k < 3; k++) {
            double d = c->v[(i + 1) % 3][k] - c->v[i][k];
            l += d * d;
        }
        if (l > lmax) lmax = l;
    }
    nn = sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
    dd = sqrt(c->dir[0] * c->dir[0] + c->dir[1] * c->dir[1] + c->dir[2] * c->dir[2]);
    if (!(nn >= 0.1 * lmax) || !(dd > 0)) return 0; /* sliver, degenerate, zero dir */
    /* seen from the origin the triangle must not be tiny: its longest edge
       at least 0.1 of the distance to every vertex */
    for (i = 0; i < 3; i++) {
        double l = 0;
        for (k = 0; k < 3; k++) l += (c->v[i][k] - c->org[k]) * (c->v[i][k] - c->org[k]);
        if (!(lmax >= 1e-2 * l)) return 0;
        if (l > smax) smax = l;
    }
    smax = sqrt(smax);
    cs = (n[0] * c->dir[0] + n[1] * c->dir[1] + n[2] * c->dir[2]) / (nn * dd);
    if (!(fabs(cs) >= 0.1)) return 0; /* grazing or parallel */
    front = cs < 0;
    /* Moller-Trumbore in double without any test */
    p[0] = c->dir[1] * e2[2] - c->dir[2] * e2[1];
    p[1] = c->dir[2] * e2[0] - c->dir[0] * e2[2];
    p[2] = c->dir[0] * e2[1] - c->dir[1] * e2[0];
    det = e1[0] * p[0] + e1[1] * p[1] + e1[2] * p[2];
    q[0] = s[1] * e1[2] - s[2] * e1[1];
    q[1] = s[2] * e1[0] - s[0] * e1[2];
    q[2] = s[0] * e1[1] - s[1] * e1[0];
    u = (s[0] * p[0] + s[1] * p[1] + s[2] * p[2]) / det;
    v = (c->dir[0] * q[0] + c->dir[1] * q[1] + c->dir[2] * q[2]) / det;
    tt = (e2[0] * q[0] + e2[1] * q[1] + e2[2] * q[2]) / det;
    if (!(fabs(u) >= 1e-2 && fabs(v) >= 1e-2 && fabs(1 - u - v) >= 1e-2)) return 0;
    if (!(fabs(tt) <= 1e30)) return 0;
    /* the hit point 1e-2 of the problem size away from the origin and from
       both ends of the interval (in distance along the ray) */
    if (!(fabs(tt) * dd >= 1e-2 * smax)) return 0;
    if (fabs(c->tmin) <= DBL_MAX && !(fabs(tt - c->tmin) * dd >= 1e-2 * smax)) return 0;
    if (fabs(c->tmax) <= DBL_MAX && !(fabs(tt - c->tmax) * dd >= 1e-2 * smax)) return 0;
    *hit = u > 0 && v > 0 && u + v < 1 && tt > c->tmin && tt < c->tmax;
    if ((c->flags & RTRI_CULL_BACK) && !front) *hit = 0;
    if ((c->flags & RTRI_CULL_FRONT) && front) *hit = 0;
    *t = tt;
    /* a float routine with backward error 64 u S (u = 2^-24) moves t by at
       most 64 u S / (|dir| |cos|), plus the final rounding of t */
    *ttol = 64 * (FLT_EPSILON / 2) * smax / (dd * fabs(cs)) + 2 * FLT_EPSILON * fabs(tt);
    return 1;
}

/* the ray, the triangle and the interval (kind im) from the bytes */
static void fz_read_case(fz_in *in, int enc, int im, fz_case *c)
{
    int i, k;
    for (k = 0; k < 3; k++) c->org[k] = fz_value(in, enc);
    for (k = 0; k < 3; k++) c->dir[k] = fz_value(in, enc);
    for (i = 0; i < 3; i++)
        for (k = 0; k < 3; k++) c->v[i][k] = fz_value(in, enc);
    c->tmin = 0;
    c->tmax = HUGE_VAL;
    if (im == 1) { c->tmin = fz_value(in, enc); c->tmax = fz_value(in, enc); }
    else if (im == 2) { c->tmin = -HUGE_VAL; }
    else if (im == 3) { c->tmin = fz_value(in, enc); }
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);
int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    fz_in in;
    fz_case c;
    uint8_t mode;
    int enc, im, i, k, which, ref_hit = 0;
    double ref_t = 0, ref_tol = 0;
    in.p = data; in.n = size; in.at = 0;
    mode = fz_byte(&in);
    enc = mode & 3;
    c.flags = (mode >> 2) & 3u;
    im = (mode >> 4) & 3;
    fz_read_case(&in, enc, im, &c);
    /* float cases: every value a float (enc 1 values are rounded to float, so
       the float and double routines see the same numbers) */
    c.floats = 1;
    for (k = 0; k < 3; k++) {
        c.org[k] = (double)(float)c.org[k];
        c.dir[k] = (double)(float)c.dir[k];
        for (i = 0; i < 3; i++) c.v[i][k] = (double)(float)c.v[i][k];
    }
    c.tmin = (double)(float)c.tmin;
    c.tmax = (double)(float)c.tmax;
    {
        int have_ref = fz_reference(&c, &ref_hit, &ref_t, &ref_tol);
        for (which = 0; which < 3; which++) {
            rtri_hitf hf;
            rtri_hitd hd;
            int rf = fz_run_f(&c, which, &hf), rd = fz_run_d(&c, which, &hd);
            (void)rd;
            if (have_ref) {
                if (rf != ref_hit) fz_fail(&c, which == 0 ? "moller_f" : which == 1 ? "plane_f" : "watertight_f",
                                           ref_hit ? "well-conditioned hit missed in float" : "well-conditioned miss hit in float");
                if (rd != ref_hit) fz_fail(&c, which == 0 ? "moller_d" : which == 1 ? "plane_d" : "watertight_d",
                                           ref_hit ? "well-conditioned hit missed in double" : "well-conditioned miss hit in double");
                if (rf && !(fabs((double)hf.t - ref_t) <= ref_tol))
                    fz_fail(&c, "float", "t differs from the double reference by more than its error bound");
                if (rd && !(fabs(hd.t - ref_t) <= ref_tol))
                    fz_fail(&c, "double", "t differs from the double reference by more than the float bound");
            }
        }
    }
    fz_batch_f(&c);
    fz_batch_d(&c);
    /* enc 1: the same bytes as doubles, unrounded, for the double routines */
    if (enc == 1) {
        in.at = 1;
        fz_read_case(&in, enc, im, &c);
        c.floats = 0;
        for (which = 0; which < 3; which++) {
            rtri_hitd hd;
            (void)fz_run_d(&c, which, &hd);
        }
        fz_batch_d(&c);
    }
    return 0;
}

#ifdef RTRI_FUZZ_REPLAY
/* replay: run every file named on the command line */
int main(int argc, char **argv)
{
    int a, files = 0, bad = 0;
    for (a = 1; a < argc; a++) {
        FILE *f = fopen(argv[a], "rb");
        uint8_t buf[4096];
        size_t n;
        if (!f) {
            fprintf(stderr, "fuzz_replay: cannot open %s\n", argv[a]);
            bad++;
            continue;
        }
        n = fread(buf, 1, sizeof buf, f);
        fclose(f);
        LLVMFuzzerTestOneInput(buf, n);
        files++;
    }
    printf("fuzz_replay: %d inputs ran clean\n", files);
    return files > 0 && !bad ? 0 : 1;
}
#endif
