/* bench/bench.h - the kernel registry of rtri_bench (not part of the library).

   A kernel is one closest-hit loop: for each ray in [r0, r1) it tests every
   triangle of the scene and writes the nearest hit (t and triangle index).
   The bench times it, checks every answer against the reference in the same
   run, and measures its error on the accuracy families.

   ADDING KERNELS (e.g. the batch / SIMD forms)
     Write a file bench/kernels_NAME.c (or .cpp) that defines
         void rb_register_NAME(void)
     and calls rb_register() once per kernel from it.  bench/CMakeLists.txt
     finds every bench/kernels_*.c / *.cpp and calls each rb_register_NAME()
     at start-up; nothing else needs editing.  A kernel whose routine is not
     available (missing dependency, unsupported CPU) simply does not
     register, or registers with available() returning a reason. */
#ifndef RTRI_BENCH_H
#define RTRI_BENCH_H

#include <stddef.h>
#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

#define RB_MISS UINT32_MAX

/* the bench's one random number generator (splitmix64): every scene, ray
   set and sample of every section draws from it */
typedef struct { unsigned long long s; } rb_rng;
static inline unsigned long long rb_next(rb_rng *r)
{
    unsigned long long z = (r->s += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
}
static inline double rb_uni(rb_rng *r) { return (double)(rb_next(r) >> 11) * (1.0 / 9007199254740992.0); }
static inline double rb_sym(rb_rng *r) { return 2.0 * rb_uni(r) - 1.0; }

/* the scene: the same triangles and rays for every kernel.  The float
   arrays hold the data; the double arrays hold exactly the same values. */
typedef struct rb_scene {
    size_t ntris;
    const float *tf;  /* 9 per triangle: v0.xyz v1.xyz v2.xyz */
    const double *td; /* tf converted exactly */
    size_t nrays;
    const float *rf;  /* 6 per ray: org.xyz dir.xyz */
    const double *rd;
    const double *tint; /* NULL (every ray: tmin 0, tmax inf), or 2 per ray:
                           tmin, tmax (float kernels convert them to float) */
} rb_scene;

typedef struct rb_hit {
    double t;      /* the kernel's t converted to double; inf for a miss */
    uint32_t prim; /* triangle index, RB_MISS for a miss */
} rb_hit;

typedef struct rb_kernel {
    const char *name;  /* e.g. "rtri_moller_f"; unique; used by --routines */
    const char *group; /* "rtri", "peer", "batch", ... */
    int precision;     /* 32 or 64: which arrays of the scene it reads */
    /* optional per-scene precomputation (not timed in ns/test; timed once
       and reported as prepare ns/triangle); returns NULL on failure */
    void *(*prepare)(const rb_scene *s);
    void (*release)(void *prep);
    /* the timed loop */
    void (*run)(const rb_scene *s, const void *prep, size_t r0, size_t r1, rb_hit *out);
    /* optional: NULL if usable here, otherwise why not (e.g. "no AVX2") */
    const char *(*unavailable)(void);
    const char *note; /* one line for the table's legend */
} rb_kernel;

/* copies *k into the registry; returns 0 if the registry is full or the
   name is taken */
int rb_register(const rb_kernel *k);

/* ---- the BVH section (bench/section_bvh.c, bench/rays.h, bench/bvh_kernels.c) ---- */

/* n rays that every kernel traces: float rays and their exact double copy,
   tmin/tmax per ray (float values), any = occlusion (any-hit) rays */
typedef struct rb_rayset {
    const char *name; /* "primary", "diffuse", "shadow", "leak" */
    size_t n;
    float *rf;   /* 6 per ray: org.xyz dir.xyz */
    double *rd;  /* rf converted exactly */
    double *tmin, *tmax;
    int any;
} rb_rayset;

typedef struct rb_bvh_hit {
    double t, u, v; /* the kernel's values converted exactly; t inf for a miss */
    uint32_t prim;  /* input triangle index, RB_MISS for a miss */
} rb_bvh_hit;

/* rtri_bvh and rtri_batch_watertight in one instruction set's build */
typedef struct rb_bvh_ops {
    const char *isa;  /* portable, avx2, avx512, neon */
    const char *path; /* RTRI_BATCH_PATH of that build */
    void *(*build_f)(const float *verts, size_t nverts, const unsigned *idx, size_t ntris, size_t *bytes,
                     size_t *kept, int *err);
    void (*free_f)(void *bvh);
    void (*trace_f)(const void *bvh, const rb_rayset *set, size_t r0, size_t r1, unsigned flags, rb_bvh_hit *out);
    int (*brute_f)(const float *verts, size_t nverts, const unsigned *tri, size_t ntris, const rb_rayset *set,
                   const size_t *which, size_t n, unsigned flags, rb_bvh_hit *out);
    void *(*build_d)(const double *verts, size_t nverts, const unsigned *idx, size_t ntris, size_t *bytes,
                     size_t *kept, int *err);
    void (*free_d)(void *bvh);
    void (*trace_d)(const void *bvh, const rb_rayset *set, size_t r0, size_t r1, unsigned flags, rb_bvh_hit *out);
    int (*brute_d)(const double *verts, size_t nverts, const unsigned *tri, size_t ntris, const rb_rayset *set,
                   const size_t *which, size_t n, unsigned flags, rb_bvh_hit *out);
} rb_bvh_ops;

/* the builds this CPU can run (generated by bench/CMakeLists.txt), portable first */
int rb_bvh_ops_all(const rb_bvh_ops **out, int max);

/* ---- shared by main.c and the sections ---- */

typedef struct rb_check {
    size_t n, agree, edge, dup, real, ref_hits, hits;
    double terr50, terr99, terrmax; /* relative t difference on agreeing hits */
} rb_check;

typedef struct rb_row {
    char section[12], scene[80], kernel[40], group[12];
    int precision;
    size_t ntris, nrays;
    double hitrate;
    double ns_med, ns_min, ns_max, mrays, prep_ns, vs_glm;
    rb_check chk;
    /* accuracy */
    size_t cases, false_miss, false_hit, wrong_robust;
    int exact;
    /* bvh: build ms (median), bytes per input triangle, speed over Embree
       default's in the same repetition (median, min, max), leak rays, leaks */
    double build_ms, bytes_per_tri, x_embree, x_embree_min, x_embree_max;
    size_t leak_rays, leaks;
    int bits_differ; /* bvh: answers differing from the brute force in index or bits of t, u, v */
} rb_row;

rb_row *rb_new_row(void);
/* compares B with the reference A ray by ray (main.c; classification in
   its comment): u is the unit roundoff of the less precise of the two */
void rb_compare(const rb_scene *s, const rb_hit *A, const rb_hit *B, double u, rb_check *c, const char *name,
                int verbose);
/* 0 real, 1 within rounding of an edge, 2 equal t on a duplicated triangle */
int rb_classify(const rb_scene *s, size_t r, rb_hit A, rb_hit B, double u);
void rb_set_failed(void); /* a real disagreement of an rtri routine: exit 1 */
double rb_now(void);
void *rb_alloc(size_t n, size_t size); /* exits with status 2 when out of memory */
void rb_progress(const char *fmt, ...);
void rb_progress_end(void);
int rb_embree_info(const char **what);

/* the BVH section: per mesh, build, speed on the three ray sets, cross-checks
   and leak counts; returns 0, or 2 / 3 as main's exit status */
typedef struct rb_bvh_opts {
    const char *const *mesh;
    int nmesh;
    int res;       /* R: R x R rays per set */
    size_t sample; /* rays per set checked against the brute force */
    int reps;
    unsigned long long seed;
    int prec_mask; /* 1 float, 2 double */
} rb_bvh_opts;
int rb_section_bvh(const rb_bvh_opts *o);

#ifdef __cplusplus
}
#endif

#endif
