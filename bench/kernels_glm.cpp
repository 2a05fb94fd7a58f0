// GLM's glm::intersectRayTriangle (gtx/intersect), float and double, in the
// same closest-hit loop as rtri's kernels.  It reports hits behind the
// origin and knows no interval, so the loop accepts its distance only when
// tmin < distance < tmax, as a user has to.  Compiled when GLM is found.
#include <cmath>
#include <cstring>
#include "bench.h"
#ifdef RB_HAVE_GLM
#define GLM_ENABLE_EXPERIMENTAL
#include <glm/glm.hpp>
#include <glm/gtx/intersect.hpp>

template <typename T>
static void rb_glm_loop(const rb_scene *sc, const T *tv, const T *rv, size_t r0, size_t r1, rb_hit *out)
{
    typedef glm::vec<3, T, glm::defaultp> V;
    const size_t n = sc->ntris;
    for (size_t r = r0; r < r1; r++) {
        const T *q = rv + 6 * r;
        const V o(q[0], q[1], q[2]), d(q[3], q[4], q[5]);
        T tmin = 0, tmax = static_cast<T>(HUGE_VAL);
        uint32_t best = RB_MISS;
        if (sc->tint) {
            tmin = static_cast<T>(sc->tint[2 * r]);
            tmax = static_cast<T>(sc->tint[2 * r + 1]);
        }
        for (size_t i = 0; i < n; i++) {
            const T *p = tv + 9 * i;
            glm::vec<2, T, glm::defaultp> bary;
            T dist;
            if (glm::intersectRayTriangle(o, d, V(p[0], p[1], p[2]), V(p[3], p[4], p[5]), V(p[6], p[7], p[8]),
                                          bary, dist) &&
                dist > tmin && dist < tmax) {
                tmax = dist;
                best = static_cast<uint32_t>(i);
            }
        }
        out[r].prim = best;
        out[r].t = best == RB_MISS ? HUGE_VAL : static_cast<double>(tmax);
    }
}

static void rb_glm_f(const rb_scene *s, const void *, size_t r0, size_t r1, rb_hit *out)
{
    rb_glm_loop<float>(s, s->tf, s->rf, r0, r1, out);
}
static void rb_glm_d(const rb_scene *s, const void *, size_t r0, size_t r1, rb_hit *out)
{
    rb_glm_loop<double>(s, s->td, s->rd, r0, r1, out);
}
#endif

extern "C" void rb_register_glm(void)
{
#ifdef RB_HAVE_GLM
    rb_kernel k;
    std::memset(&k, 0, sizeof k);
    k.group = "peer";
    k.note = "GLM " RB_GLM_VERSION " glm::intersectRayTriangle (|det| > machine epsilon, absolute)";
    k.name = "glm_f"; k.precision = 32; k.run = rb_glm_f;
    rb_register(&k);
    k.name = "glm_d"; k.precision = 64; k.run = rb_glm_d;
    rb_register(&k);
#endif
}
