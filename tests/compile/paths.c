/* The header included twice in one translation unit, by two paths: "rtri.h"
   (found through -I) and relative to this file.  It includes itself once
   per precision; this checks that it finds itself whichever path the
   compiler used, and that the second inclusion adds nothing. */
#include "rtri.h"
#include "../../include/rtri.h"
int main(void)
{
    rtri_rayd ray = rtri_ray_d(rtri_vec3_d(1, 0, 0), rtri_vec3_d(-0.2, 0, 1));
    rtri_hitd hit;
    return rtri_watertight_d(&ray, rtri_vec3_d(-2, 2, 6), rtri_vec3_d(2, 2, 6), rtri_vec3_d(0, -4, 6), 0, &hit) ? 0 : 1;
}
