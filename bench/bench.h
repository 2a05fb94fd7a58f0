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

#ifdef __cplusplus
}
#endif

#endif
