/* A program for tools_check.sh: one watertight test, one batch query. */
#include "rtri.h"
int main(void)
{
    static const float xyz[9] = {-2, 2, 6, 2, 2, 6, 0, -4, 6};
    rtri_rayf ray = rtri_ray_f(rtri_vec3_f(1, 0, 0), rtri_vec3_f(-0.2f, 0, 1));
    rtri_hitf hit;
    rtri_batchf set;
    int a = rtri_watertight_f(&ray, rtri_vec3_f(-2, 2, 6), rtri_vec3_f(2, 2, 6), rtri_vec3_f(0, -4, 6), 0, &hit), b;
    if (rtri_batch_build_f(&set, RTRI_BATCH_VERTS, xyz, 3, 0, 0, 0, 1, 0, 0) != RTRI_BATCH_OK) return 1;
    b = rtri_batch_watertight_f(&set, &ray, 0, &hit, 0);
    rtri_batch_free_f(&set);
    return a && b ? 0 : 1;
}
