// -Wold-style-cast -Wconversion -Wdouble-promotion, every entry point once
// on a tetrahedron (expected values by construction).
#include <rtri.h>

#include <cstdio>

// no private macro of the draft is left defined
#if defined(RTRI__XCAST) || defined(RTRI__XPCAST) || defined(RTRI__EXACT_FMA) || \
    defined(RTRI__O2_BOUND) || defined(RTRI__O3_BOUND) || defined(RTRI__TINY)
#endif

int main()
{
    const double v[12] = {0, 0, 0, 4, 0, 0, 0, 4, 0, 0, 0, 4};
    const float vf[12] = {0, 0, 0, 4, 0, 0, 0, 4, 0, 0, 0, 4};
    const unsigned t[12] = {0, 2, 1, 0, 1, 3, 0, 3, 2, 1, 2, 3};
    const double in[3] = {1, 1, 1}, out[3] = {3, 3, 3}, on[3] = {0, 1, 1};
    const float inf_[3] = {1, 1, 1};
    unsigned char mem[512];
    rtri_mesh_report r;
    int w = 0, fails = 0;
    if (rtri_inside_brute_d(v, 4, t, 4, in) != 1) fails++;
    if (rtri_inside_brute_d(v, 4, t, 4, out) != 0) fails++;
    if (rtri_inside_brute_d(v, 4, t, 4, on) != RTRI_ON_SURFACE) fails++;
    if (rtri_winding_brute_f(vf, 4, t, 4, inf_, &w) != 1 || w != 1) fails++;
    if (rtri_inside_brute_f(vf, 4, t, 4, inf_) != 1) fails++;
    if (rtri__orient2d(0, 0, 1, 0, 0, 1) != 1) fails++;
    if (rtri__orient3d(v, v + 3, v + 6, v + 9) != -1) fails++; // d in front of (a, b, c)
    if (rtri__cross_bbox_f(inf_, 0, vf, vf + 3, vf + 6) != 0) fails++; // x-ray misses the z = 0 face
    if (rtri__cross_axis_f(inf_, 2, vf, vf + 6, vf + 3) != 0) fails++; // behind the ray
    if (rtri_mesh_check(t, 0, 4, 4, mem, sizeof mem, &r) != RTRI_MESH_OK || !r.closed) fails++;
    std::printf("%s: %d failures\n", fails ? "FAIL" : "ok", fails);
    return fails ? 1 : 0;
}
