/* Two translation units including rtri.h, linked together: any definition
   in the header that is not inline/static would be a duplicate symbol. */
#include "rtri.h"
int rtri_compile_tu2(void);
int main(void)
{
    rtri_rayf ray = rtri_ray_f(rtri_vec3_f(1, 0, 0), rtri_vec3_f(-0.2f, 0, 1));
    rtri_hitf hit;
    int a = rtri_moller_f(&ray, rtri_vec3_f(-2, 2, 6), rtri_vec3_f(2, 2, 6), rtri_vec3_f(0, -4, 6), 0, &hit);
    return a + rtri_compile_tu2() == 2 ? 0 : 1;
}
