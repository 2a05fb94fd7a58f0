/* RTRI_MALLOC / RTRI_FREE: every set built without caller memory takes one
   block from the user's allocator and rtri_batch_free_* gives it back; a
   set built in caller memory takes none; a failing allocator gives
   RTRI_BATCH_ENOMEM and nothing to free. */
#include <stdio.h>
#include <stdlib.h>

static long allocs, frees, fail_next;
static void *count_malloc(size_t n)
{
    if (fail_next) {
        fail_next = 0;
        return NULL;
    }
    allocs++;
    return malloc(n);
}
static void count_free(void *p)
{
    frees++;
    free(p);
}
#define RTRI_MALLOC(n) count_malloc(n)
#define RTRI_FREE(p) count_free(p)
#include "rtri.h"

int main(void)
{
    static const float vf[9] = {-2, 2, 6, 2, 2, 6, 0, -4, 6};
    static const double vd[9] = {-2, 2, 6, 2, 2, 6, 0, -4, 6};
    static unsigned char mem[4096];
    rtri_batchf sf[3];
    rtri_batchd sd;
    rtri_rayf ray = rtri_ray_f(rtri_vec3_f(1, 0, 0), rtri_vec3_f(-0.2f, 0, 1));
    rtri_hitf hit;
    int bad = 0, k;
    bad |= rtri_batch_build_f(&sf[0], RTRI_BATCH_VERTS, vf, 3, 0, NULL, 0, 1, NULL, 0) != RTRI_BATCH_OK;
    bad |= rtri_batch_build_f(&sf[1], RTRI_BATCH_PLANE, vf, 3, 0, NULL, 0, 1, NULL, 0) != RTRI_BATCH_OK;
    bad |= rtri_batch_build_f(&sf[2], RTRI_BATCH_VERTS, vf, 3, 0, NULL, 0, 1, mem, sizeof mem) != RTRI_BATCH_OK;
    bad |= rtri_batch_build_d(&sd, RTRI_BATCH_VERTS, vd, 3, 0, NULL, 0, 1, NULL, 0) != RTRI_BATCH_OK;
    if (allocs != 3) {
        printf("FAIL: %ld allocations for 3 sets in allocated memory\n", allocs);
        bad = 1;
    }
    if (!rtri_batch_watertight_f(&sf[0], &ray, 0, &hit, NULL) || !rtri_batch_moller_f(&sf[2], &ray, 0, &hit, NULL) ||
        !rtri_batch_plane_f(&sf[1], &ray, 0, &hit, NULL)) {
        printf("FAIL: the sets do not answer the example ray\n");
        bad = 1;
    }
    for (k = 0; k < 3; k++) rtri_batch_free_f(&sf[k]);
    rtri_batch_free_d(&sd);
    rtri_batch_free_d(&sd); /* twice: the second frees nothing */
    fail_next = 1;
    bad |= rtri_batch_build_f(&sf[0], RTRI_BATCH_VERTS, vf, 3, 0, NULL, 0, 1, NULL, 0) != RTRI_BATCH_ENOMEM;
    rtri_batch_free_f(&sf[0]);
    if (allocs != 3 || frees != 3) {
        printf("FAIL: %ld allocations, %ld frees (want 3 and 3)\n", allocs, frees);
        bad = 1;
    }
    if (!bad) printf("ok: %ld allocations, %ld frees, ENOMEM reported\n", allocs, frees);
    return bad;
}
