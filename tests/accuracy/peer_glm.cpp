// peer_glm.cpp - GLM 0.9.9 glm::intersectRayTriangle for the accuracy table,
// in float and double from one template.
#define GLM_ENABLE_EXPERIMENTAL
#include <glm/glm.hpp>
#include <glm/gtx/intersect.hpp>
#include "peers.h"

template <typename T>
static int glm_case(const rtri_exact_case *c, double out[3])
{
    typedef glm::vec<3, T, glm::defaultp> V;
    V o(T(c->org[0]), T(c->org[1]), T(c->org[2]));
    V d(T(c->dir[0]), T(c->dir[1]), T(c->dir[2]));
    V a(T(c->v0[0]), T(c->v0[1]), T(c->v0[2]));
    V b(T(c->v1[0]), T(c->v1[1]), T(c->v1[2]));
    V e(T(c->v2[0]), T(c->v2[1]), T(c->v2[2]));
    glm::vec<2, T, glm::defaultp> bary;
    T dist;
    if (!glm::intersectRayTriangle(o, d, a, b, e, bary, dist)) return 0;
    out[0] = double(dist);
    out[1] = double(bary.x);
    out[2] = double(bary.y);
    return 1;
}

extern "C" int acc_glm_f(const rtri_exact_case *c, double out[3]) { return glm_case<float>(c, out); }
extern "C" int acc_glm_d(const rtri_exact_case *c, double out[3]) { return glm_case<double>(c, out); }

#define ACC_STR2(x) #x
#define ACC_STR(x) ACC_STR2(x)
extern "C" const char *acc_glm_version(void)
{
    return "GLM " ACC_STR(GLM_VERSION_MAJOR) "." ACC_STR(GLM_VERSION_MINOR) "." ACC_STR(GLM_VERSION_PATCH) "." ACC_STR(GLM_VERSION_REVISION);
}
