/* batch_example.c - one ray against a whole indexed mesh with the batch API:
   a unit square made of two triangles, tessellated into an n x n grid, hit
   by a ray through (0.3, 0.6); prints the closest triangle and the hit. */
#include <stdio.h>
#include <stdlib.h>
#include "rtri.h"

int main(void)
{
    enum { N = 8 };
    float xyz[(N + 1) * (N + 1) * 3];
    unsigned idx[N * N * 6];
    size_t nverts = (N + 1) * (N + 1), ntris = 2 * N * N, i, k = 0;
    int x, y, err;
    rtri_batchf set;
    rtri_hitf hit;
    rtri_rayf ray = rtri_ray_f(rtri_vec3_f(0.3f, 0.6f, 1), rtri_vec3_f(0, 0, -1));
    for (y = 0; y <= N; y++)
        for (x = 0; x <= N; x++) {
            float *p = xyz + 3 * (y * (N + 1) + x);
            p[0] = (float)x / N; p[1] = (float)y / N; p[2] = 0;
        }
    for (y = 0; y < N; y++)
        for (x = 0; x < N; x++) {
            unsigned a = (unsigned)(y * (N + 1) + x), b = a + 1, c = a + N + 1, d = c + 1;
            idx[k++] = a; idx[k++] = b; idx[k++] = d;
            idx[k++] = a; idx[k++] = d; idx[k++] = c;
        }
    err = rtri_batch_build_f(&set, RTRI_BATCH_VERTS, xyz, nverts, 0, idx, 0, ntris, NULL, 0);
    if (err < 0) {
        fprintf(stderr, "batch_example: %s\n", rtri_batch_error(err));
        return 1;
    }
    if (!rtri_batch_watertight_f(&set, &ray, 0, &hit, &i)) {
        printf("no hit\n");
        rtri_batch_free_f(&set);
        return 1;
    }
    {
        rtri_vec3f p = rtri_hit_point_f(&ray, &hit);
        printf("closest hit: triangle %zu of %zu at (%.2f, %.2f, %.2f), t = %.2f, %s face\n", i, ntris,
               (double)p.x, (double)p.y, (double)p.z, (double)hit.t, hit.front ? "front" : "back");
    }
    rtri_batch_free_f(&set);
    /* a bad index is an error, not a read out of bounds */
    idx[5] = 1000;
    err = rtri_batch_build_f(&set, RTRI_BATCH_VERTS, xyz, nverts, 0, idx, 0, ntris, NULL, 0);
    printf("with a bad index: %s\n", err < 0 ? rtri_batch_error(err) : "accepted (wrong!)");
    return err < 0 ? 0 : 1;
}
