/* RTRI_NO_BATCH: the batch section is left out, so its names are free for
   the user's own definitions, and the scalar routines remain. */
#define RTRI_NO_BATCH
#include "rtri.h"
#if defined(RTRI_BATCH_PATH) || defined(RTRI_BATCH_OK) || defined(RTRI_ANY_HIT)
#error "RTRI_NO_BATCH left batch macros defined"
#endif
int rtri_batch_moller_f(void);
int rtri_batch_moller_f(void) { return 0; }
typedef int rtri_batchf;
int main(void)
{
    rtri_rayf ray = rtri_ray_f(rtri_vec3_f(1, 0, 0), rtri_vec3_f(-0.2f, 0, 1));
    rtri_hitf hit;
    rtri_batchf unused = 0;
    return rtri_watertight_f(&ray, rtri_vec3_f(-2, 2, 6), rtri_vec3_f(2, 2, 6), rtri_vec3_f(0, -4, 6), 0, &hit) &&
                   rtri_batch_moller_f() == unused
               ? 0
               : 1;
}
