/* seed_examples.c - the three worked examples of the question that started
   rtri ("does this ray hit this triangle, where, and how far?"), answered by
   every routine in float and double.  The first program to run. */
#include <stdio.h>
#include "rtri.h"

struct example { double v[3][3], org[3], dir[3]; };

static const struct example examples[3] = {
    {{{-2, 2, 6}, {2, 2, 6}, {0, -4, 6}}, {1, 0, 0}, {-0.2, 0, 1}},
    {{{-2, 2, 1}, {2, 2, 1}, {0, -4, 1}}, {0, 0, 0}, {0, 0, 1}},
    {{{-10, -2.3, 0}, {4.4, 20.3, 9.5}, {9.8, -10, 0}}, {0, 0, 0}, {0.68, -1.14, 1.82}},
};

/* One body for both precisions: prints each routine's answer, returns the
   number of routines that missed. */
#define SEED_EXAMPLE(T, S)                                                     \
static int example_##S(const struct example *e)                               \
{                                                                              \
    rtri_vec3##S v0 = rtri_vec3_##S((T)e->v[0][0], (T)e->v[0][1], (T)e->v[0][2]); \
    rtri_vec3##S v1 = rtri_vec3_##S((T)e->v[1][0], (T)e->v[1][1], (T)e->v[1][2]); \
    rtri_vec3##S v2 = rtri_vec3_##S((T)e->v[2][0], (T)e->v[2][1], (T)e->v[2][2]); \
    rtri_ray##S ray = rtri_ray_##S(                                            \
        rtri_vec3_##S((T)e->org[0], (T)e->org[1], (T)e->org[2]),               \
        rtri_vec3_##S((T)e->dir[0], (T)e->dir[1], (T)e->dir[2]));              \
    rtri_plane##S pre;                                                         \
    rtri_hit##S hit[3];                                                        \
    int ok[3], i, missed = 0;                                                  \
    static const char *names[3] = {"moller", "plane", "watertight"};          \
    ok[0] = rtri_moller_##S(&ray, v0, v1, v2, 0, &hit[0]);                     \
    ok[1] = rtri_plane_prepare_##S(&pre, v0, v1, v2) &&                        \
            rtri_plane_##S(&ray, &pre, 0, &hit[1]);                            \
    ok[2] = rtri_watertight_##S(&ray, v0, v1, v2, 0, &hit[2]);                 \
    for (i = 0; i < 3; i++) {                                                  \
        if (ok[i]) {                                                           \
            rtri_vec3##S p = rtri_hit_point_##S(&ray, &hit[i]);                \
            printf("  %-10s %-6s point (%.2f, %.2f, %.2f)  distance %.2f  (%s face)\n", \
                   names[i], #T, (double)p.x, (double)p.y, (double)p.z,        \
                   (double)rtri_hit_distance_##S(&ray, &hit[i]),               \
                   hit[i].front ? "front" : "back");                           \
        } else {                                                               \
            printf("  %-10s %-6s no hit\n", names[i], #T);                     \
            missed++;                                                          \
        }                                                                      \
    }                                                                          \
    return missed;                                                             \
}
SEED_EXAMPLE(float, f)
SEED_EXAMPLE(double, d)

int main(void)
{
    int i, missed = 0;
    for (i = 0; i < 3; i++) {
        const struct example *e = &examples[i];
        printf("Example %d: triangle (%g,%g,%g) (%g,%g,%g) (%g,%g,%g), "
               "origin (%g,%g,%g), direction (%g,%g,%g)\n", i + 1,
               e->v[0][0], e->v[0][1], e->v[0][2], e->v[1][0], e->v[1][1], e->v[1][2],
               e->v[2][0], e->v[2][1], e->v[2][2], e->org[0], e->org[1], e->org[2],
               e->dir[0], e->dir[1], e->dir[2]);
        missed += example_f(e);
        missed += example_d(e);
    }
    return missed == 0 ? 0 : 1;
}
