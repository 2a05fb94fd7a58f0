#include "rtri.h"
int rtri_compile_tu2(void);
int rtri_compile_tu2(void)
{
    rtri_rayd ray = rtri_ray_d(rtri_vec3_d(0, 0, 0), rtri_vec3_d(0, 0, 1));
    rtri_hitd hit;
    rtri_planed tri;
    return rtri_plane_prepare_d(&tri, rtri_vec3_d(-2, 2, 1), rtri_vec3_d(2, 2, 1), rtri_vec3_d(0, -4, 1)) &&
           rtri_plane_d(&ray, &tri, 0, &hit) && rtri_watertight_d(&ray, rtri_vec3_d(-2, 2, 1),
           rtri_vec3_d(2, 2, 1), rtri_vec3_d(0, -4, 1), 0, &hit);
}
