/* A consumer of rtri: seed example 1 must hit at distance 6.12. */
#include <stdio.h>
#include "rtri.h"
int main(void)
{
    rtri_rayf ray = rtri_ray_f(rtri_vec3_f(1, 0, 0), rtri_vec3_f(-0.2f, 0, 1));
    rtri_hitf hit;
    if (!rtri_watertight_f(&ray, rtri_vec3_f(-2, 2, 6), rtri_vec3_f(2, 2, 6), rtri_vec3_f(0, -4, 6), 0, &hit))
        return 1;
    printf("consumer: distance %.2f\n", (double)rtri_hit_distance_f(&ray, &hit));
    return rtri_hit_distance_f(&ray, &hit) > 6.11f && rtri_hit_distance_f(&ray, &hit) < 6.13f ? 0 : 1;
}
