// batch_glm.cpp - GLM 0.9.9.8's glm::intersectRayTriangle in the plain
// closest-hit loop, the baseline batch_bench.c compares against in the same
// process.  GLM reports hits behind the origin and has no interval, so the
// loop keeps a distance only when tmin < d < tmax, as a user must.
#define GLM_ENABLE_EXPERIMENTAL
#include <glm/glm.hpp>
#include <glm/gtx/intersect.hpp>
#include <cmath>
#include <cstddef>

template <typename T>
static long glm_closest(const T *tri, size_t n, const T *o, const T *d, T *t_out)
{
    typedef glm::vec<3, T, glm::defaultp> V;
    const V org(o[0], o[1], o[2]), dir(d[0], d[1], d[2]);
    T tmax = static_cast<T>(HUGE_VAL);
    long best = -1;
    for (size_t i = 0; i < n; i++) {
        const T *p = tri + 9 * i;
        glm::vec<2, T, glm::defaultp> bary;
        T dist;
        if (glm::intersectRayTriangle(org, dir, V(p[0], p[1], p[2]), V(p[3], p[4], p[5]),
                                      V(p[6], p[7], p[8]), bary, dist) &&
            dist > 0 && dist < tmax) {
            tmax = dist;
            best = static_cast<long>(i);
        }
    }
    *t_out = tmax;
    return best;
}

extern "C" long rtri_bb_glm_f(const float *tri, size_t n, const float *o, const float *d, float *t)
{
    return glm_closest<float>(tri, n, o, d, t);
}
extern "C" long rtri_bb_glm_d(const double *tri, size_t n, const double *o, const double *d, double *t)
{
    return glm_closest<double>(tri, n, o, d, t);
}
