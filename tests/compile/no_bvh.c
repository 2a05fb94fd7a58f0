/* RTRI_NO_BVH: the BVH section is left out, so its names are free for the
   user's own definitions, and the batch queries remain. */
#define RTRI_NO_BVH
#include "rtri.h"
#if defined(RTRI_BVH_OK) || defined(RTRI_BVH_EINDEX)
#error "RTRI_NO_BVH left BVH macros defined"
#endif
int rtri_bvh_build_f(void);
int rtri_bvh_build_f(void) { return 0; }
typedef int rtri_bvhf;
int main(void)
{
    static const float tri[9] = {-2, 2, 6, 2, 2, 6, 0, -4, 6};
    rtri_rayf ray = rtri_ray_f(rtri_vec3_f(1, 0, 0), rtri_vec3_f(-0.2f, 0, 1));
    rtri_hitf hit;
    rtri_batchf set;
    rtri_bvhf unused = 0;
    size_t i = 1;
    int ok = rtri_batch_build_f(&set, RTRI_BATCH_VERTS, tri, 3, 0, NULL, 0, 1, NULL, 0) == 0 &&
             rtri_batch_watertight_f(&set, &ray, 0, &hit, &i) && i == 0 && rtri_bvh_build_f() == unused;
    rtri_batch_free_f(&set);
    return ok ? 0 : 1;
}
