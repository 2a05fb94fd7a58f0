// A C++ consumer of rtri: seed example 1 must hit at distance 6.12.
#include <cstdio>
#include "rtri.h"
int main()
{
    rtri_rayf ray = rtri_ray_f(rtri_vec3_f(1, 0, 0), rtri_vec3_f(-0.2f, 0, 1));
    rtri_hitf hit;
    if (!rtri_watertight_f(&ray, rtri_vec3_f(-2, 2, 6), rtri_vec3_f(2, 2, 6), rtri_vec3_f(0, -4, 6), 0, &hit))
        return 1;
    const double d = static_cast<double>(rtri_hit_distance_f(&ray, &hit));
    std::printf("consumer (C++): distance %.2f\n", d);
    return d > 6.11 && d < 6.13 ? 0 : 1;
}
