/* routines.h - every routine of the accuracy suite behind one signature:
   fn(case, out) returns 1 for a hit with out = t, u, v.  rtri's three
   routines come from one macro body for float and double; peers from
   peers.h.  Private to rtri_accuracy.c (static state). */
#ifndef RTRI_ACC_ROUTINES_H
#define RTRI_ACC_ROUTINES_H
#include "rtri.h"
#include "exact_case.h"
#include "peers.h"

#define MAX_ROUTINES 16

typedef int (*acc_fn)(const rtri_exact_case *c, double out[3]);

typedef struct {
    const char *name;
    int is_float; /* precision of the cases it gets */
    int is_rtri;  /* acceptance rules apply */
    int has_uv;
    acc_fn fn;
} acc_routine;

/* ---- rtri's routines, one body for float and double ---- */
#define ACC_DEFINE_RTRI(T, S)                                                          \
    static void acc_load_##S(const rtri_exact_case *c, rtri_ray##S *ray, rtri_vec3##S *a, \
                             rtri_vec3##S *b, rtri_vec3##S *e)                        \
    {                                                                                  \
        ray->org = rtri_vec3_##S((T)c->org[0], (T)c->org[1], (T)c->org[2]);            \
        ray->dir = rtri_vec3_##S((T)c->dir[0], (T)c->dir[1], (T)c->dir[2]);            \
        ray->tmin = (T)c->tmin;                                                        \
        ray->tmax = (T)c->tmax;                                                        \
        *a = rtri_vec3_##S((T)c->v0[0], (T)c->v0[1], (T)c->v0[2]);                     \
        *b = rtri_vec3_##S((T)c->v1[0], (T)c->v1[1], (T)c->v1[2]);                     \
        *e = rtri_vec3_##S((T)c->v2[0], (T)c->v2[1], (T)c->v2[2]);                     \
    }                                                                                  \
    static int acc_out_##S(int r, const rtri_hit##S *h, double out[3])                 \
    {                                                                                  \
        if (r) { out[0] = h->t; out[1] = h->u; out[2] = h->v; }                        \
        return r;                                                                      \
    }                                                                                  \
    static int acc_moller_##S(const rtri_exact_case *c, double out[3])                 \
    {                                                                                  \
        rtri_ray##S ray; rtri_vec3##S a, b, e; rtri_hit##S h;                          \
        acc_load_##S(c, &ray, &a, &b, &e);                                             \
        return acc_out_##S(rtri_moller_##S(&ray, a, b, e, 0, &h), &h, out);            \
    }                                                                                  \
    static int acc_plane_##S(const rtri_exact_case *c, double out[3])                  \
    {                                                                                  \
        rtri_ray##S ray; rtri_vec3##S a, b, e; rtri_hit##S h; rtri_plane##S p;         \
        acc_load_##S(c, &ray, &a, &b, &e);                                             \
        rtri_plane_prepare_##S(&p, a, b, e); /* 0: "never hits", tested as such */     \
        return acc_out_##S(rtri_plane_##S(&ray, &p, 0, &h), &h, out);                  \
    }                                                                                  \
    static int acc_watertight_##S(const rtri_exact_case *c, double out[3])             \
    {                                                                                  \
        rtri_ray##S ray; rtri_vec3##S a, b, e; rtri_hit##S h;                          \
        acc_load_##S(c, &ray, &a, &b, &e);                                             \
        return acc_out_##S(rtri_watertight_##S(&ray, a, b, e, 0, &h), &h, out);        \
    }
ACC_DEFINE_RTRI(float, f)
ACC_DEFINE_RTRI(double, d)

static acc_routine routines[MAX_ROUTINES];
static int nroutines;

static void add_routine(const char *name, int is_float, int is_rtri, int has_uv, acc_fn fn)
{
    acc_routine r;
    r.name = name; r.is_float = is_float; r.is_rtri = is_rtri; r.has_uv = has_uv; r.fn = fn;
    routines[nroutines++] = r;
}

#endif
