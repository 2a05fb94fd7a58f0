/* fuzz_bvh.c - libFuzzer target for the BVH: build and query, float and
   double.  Built with clang -fsanitize=fuzzer,address,undefined by
   tests/bvh/run_fuzz_bvh.sh; compiled with RTRI_FUZZ_REPLAY by any compiler
   it is fuzz_bvh_replay, which runs the seed corpus as a CTest test.

   Input bytes -> one case:
     byte 0    number of triangles n (0-40, byte % 41)
     byte 1    mode: bit 0 indexed (else a soup), bits 1-2 how values are
               encoded (0 int8 / 4, 1 int8 * 2^(next byte / 8 - 16), 2 raw
               float32 bits, 3 a table of special values: 0, -0, 1, -1,
               NaN, inf, -inf, tiny, huge, 0.5), bits 3-4 culling flags
     then 3n vertices (soup) or a vertex count byte (1-64) with its
     vertices and 3n index bytes (index byte % (count + 1): count itself
     is out of range, so EINDEX is exercised), then rays: origin and
     direction, 6 values each, until the bytes run out (at most 16); missing
     bytes read as zero.
   Checks (a failure aborts):
     - the sanitizers: no undefined behaviour, no out-of-bounds access, no
       leak;
     - the build returns what the batch build returns for the same input
       (OK, EINDEX with the same triangle, EARG);
     - each ray and flag set: the closest hit equals the batch's watertight
       query bit for bit (verdict, index, t, u, v, front); an any-hit answer
       is a triangle the scalar watertight test hits; a miss writes nothing. */
#include <float.h>
#include <math.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "rtri.h"

typedef struct fz_reader {
    const uint8_t *data;
    size_t size, pos;
} fz_reader;

static uint8_t fz_byte(fz_reader *r) { return r->pos < r->size ? r->data[r->pos++] : 0; }

static double fz_value(fz_reader *r, int encoding)
{
    static const double special[10] = {0.0, -0.0, 1.0, -1.0, NAN, INFINITY, -INFINITY,
                                       1e-40, 1e38, 0.5};
    int8_t b = (int8_t)fz_byte(r);
    switch (encoding) {
    case 0: return b / 4.0;
    case 1: return ldexp((double)b, fz_byte(r) / 8 - 16);
    case 2: {
        uint32_t bits = (uint32_t)fz_byte(r) | (uint32_t)b << 8;
        float f;
        bits = bits << 16 | (uint32_t)fz_byte(r) << 8 | fz_byte(r);
        memcpy(&f, &bits, sizeof f);
        return (double)f;
    }
    default: return special[(uint8_t)b % 10];
    }
}

static const struct fz_case *fz_current; /* for the report of a failure */
static void fz_print(const struct fz_case *c);

static void fz_fail(const char *what)
{
    fprintf(stderr, "fuzz_bvh: %s\n", what);
    if (fz_current) fz_print(fz_current);
    abort();
}

typedef struct fz_case {
    size_t ntris, nverts;
    int indexed, encoding;
    unsigned flags;
    double verts[3 * 3 * 40];
    unsigned idx[3 * 40];
    double rays[16][6];
    size_t nrays;
} fz_case;

static void fz_print(const fz_case *c)
{
    size_t i;
    fprintf(stderr, "  %zu triangles, %zu vertices, %s, flags %u\n", c->ntris, c->nverts,
            c->indexed ? "indexed" : "soup", c->flags);
    for (i = 0; i < c->nverts; i++)
        fprintf(stderr, "  v%zu %a %a %a\n", i, c->verts[3 * i], c->verts[3 * i + 1], c->verts[3 * i + 2]);
    for (i = 0; c->indexed && i < c->ntris; i++)
        fprintf(stderr, "  t%zu %u %u %u\n", i, c->idx[3 * i], c->idx[3 * i + 1], c->idx[3 * i + 2]);
    for (i = 0; i < c->nrays; i++)
        fprintf(stderr, "  ray %zu: %a %a %a  %a %a %a\n", i, c->rays[i][0], c->rays[i][1], c->rays[i][2],
                c->rays[i][3], c->rays[i][4], c->rays[i][5]);
}

static void fz_decode(const uint8_t *data, size_t size, fz_case *c)
{
    fz_reader r;
    uint8_t mode;
    size_t i;
    r.data = data;
    r.size = size;
    r.pos = 0;
    c->ntris = fz_byte(&r) % 41;
    mode = fz_byte(&r);
    c->indexed = mode & 1;
    c->encoding = (mode >> 1) & 3;
    c->flags = (mode >> 3) & 3u;
    c->nverts = c->indexed ? (size_t)(fz_byte(&r) % 64) + 1 : 3 * c->ntris;
    for (i = 0; i < 3 * c->nverts; i++) c->verts[i] = fz_value(&r, c->encoding);
    if (c->indexed)
        for (i = 0; i < 3 * c->ntris; i++) c->idx[i] = fz_byte(&r) % (unsigned)(c->nverts + 1);
    c->nrays = 0;
    while (r.pos < r.size && c->nrays < 16) {
        int k;
        for (k = 0; k < 6; k++) c->rays[c->nrays][k] = fz_value(&r, c->encoding);
        c->nrays++;
    }
}

/* one precision's checks, generated twice from one body */
#define FZ_DEFINE_CHECK(T, S)                                                          \
static void fz_check_##S(const fz_case *c)                                             \
{                                                                                      \
    static const unsigned extra[4] = {0, RTRI_NO_UV, RTRI_ANY_HIT, RTRI_ANY_HIT | RTRI_NO_UV}; \
    T v[3 * 3 * 40];                                                                   \
    rtri_bvh##S bvh;                                                                   \
    rtri_batch##S set;                                                                 \
    const unsigned *idx = c->indexed ? c->idx : NULL;                                  \
    size_t i, k;                                                                       \
    int eb, es;                                                                        \
    for (i = 0; i < 3 * c->nverts; i++) v[i] = (T)c->verts[i];                         \
    eb = rtri_bvh_build_##S(&bvh, v, c->nverts, 0, idx, 0, c->ntris, 0);               \
    es = rtri_batch_build_##S(&set, RTRI_BATCH_VERTS, v, c->nverts, 0, idx, 0, c->ntris, NULL, 0); \
    if (eb != es) fz_fail(#S ": the BVH and batch builds disagree");                   \
    if (eb == RTRI_BVH_EINDEX && bvh.bad != set.bad) fz_fail(#S ": EINDEX names another triangle"); \
    if (eb) {                                                                          \
        rtri_bvh_free_##S(&bvh);                                                       \
        rtri_batch_free_##S(&set);                                                     \
        return;                                                                        \
    }                                                                                  \
    for (i = 0; i < c->nrays; i++)                                                     \
        for (k = 0; k < 4; k++) {                                                      \
            unsigned flags = c->flags | extra[k];                                      \
            rtri_ray##S ray = rtri_ray_##S(                                            \
                rtri_vec3_##S((T)c->rays[i][0], (T)c->rays[i][1], (T)c->rays[i][2]),   \
                rtri_vec3_##S((T)c->rays[i][3], (T)c->rays[i][4], (T)c->rays[i][5]));  \
            rtri_hit##S hb, hs, before;                                                \
            size_t ib = 12345, is = 12345;                                             \
            int rb, rs;                                                                \
            memset(&hb, 0x5a, sizeof hb);                                              \
            memcpy(&before, &hb, sizeof hb);                                           \
            memset(&hs, 0x5a, sizeof hs);                                              \
            rb = rtri_bvh_intersect_##S(&bvh, &ray, flags, &hb, &ib);                  \
            rs = rtri_batch_watertight_##S(&set, &ray, flags, &hs, &is);               \
            if (rb != rs) {                                                            \
                fprintf(stderr, "ray %zu flags %u: bvh %d batch %d (index %zu t %a)\n", i, flags, rb, rs, rs ? is : ib, rs ? (double)hs.t : (double)hb.t); \
                fz_fail(#S ": the BVH and the batch disagree on hit or miss");         \
            }                                                                          \
            if (!rb) {                                                                 \
                if (memcmp(&hb, &before, sizeof hb) || ib != 12345) fz_fail(#S ": a miss wrote"); \
                continue;                                                              \
            }                                                                          \
            if (flags & RTRI_ANY_HIT) {                                                \
                rtri_hit##S h;                                                         \
                size_t a = idx ? idx[3 * ib] : 3 * ib, b = idx ? idx[3 * ib + 1] : 3 * ib + 1; \
                size_t d = idx ? idx[3 * ib + 2] : 3 * ib + 2;                         \
                if (ib >= c->ntris) fz_fail(#S ": any hit: index out of range");      \
                if (!rtri_watertight_##S(&ray, rtri_vec3_##S(v[3 * a], v[3 * a + 1], v[3 * a + 2]), \
                                         rtri_vec3_##S(v[3 * b], v[3 * b + 1], v[3 * b + 2]), \
                                         rtri_vec3_##S(v[3 * d], v[3 * d + 1], v[3 * d + 2]), \
                                         c->flags, &h) ||                              \
                    memcmp(&h.t, &hb.t, sizeof h.t))                                   \
                    fz_fail(#S ": any hit: not a hit of the scalar test");             \
                continue;                                                              \
            }                                                                          \
            if (ib != is || memcmp(&hb.t, &hs.t, sizeof hb.t) || hb.front != hs.front)  \
                fz_fail(#S ": the closest hit differs from the batch's");              \
            if (!(flags & RTRI_NO_UV) &&                                               \
                (memcmp(&hb.u, &hs.u, sizeof hb.u) || memcmp(&hb.v, &hs.v, sizeof hb.v))) \
                fz_fail(#S ": u, v differ from the batch's");                          \
        }                                                                              \
    rtri_bvh_free_##S(&bvh);                                                           \
    rtri_batch_free_##S(&set);                                                         \
}
FZ_DEFINE_CHECK(float, f)
FZ_DEFINE_CHECK(double, d)

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);
int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    fz_case c;
    fz_decode(data, size, &c);
    fz_current = &c;
    fz_check_f(&c);
    fz_check_d(&c);
    return 0;
}

#if defined(RTRI_FUZZ_REPLAY)
/* fuzz_bvh_replay FILE...: every file through the checks */
int main(int argc, char **argv)
{
    int i, n = 0;
    for (i = 1; i < argc; i++) {
        static uint8_t buf[1 << 16];
        size_t len;
        FILE *f = fopen(argv[i], "rb");
        if (!f) {
            fprintf(stderr, "fuzz_bvh_replay: cannot open %s\n", argv[i]);
            return 1;
        }
        len = fread(buf, 1, sizeof buf, f);
        fclose(f);
        LLVMFuzzerTestOneInput(buf, len);
        n++;
    }
    printf("fuzz_bvh_replay: %d passed, 0 failed\n", n);
    return n > 0 ? 0 : 1;
}
#endif
