/* peer_cglm.c - cglm 0.8 glm_ray_triangle (float only) for the accuracy table */
#include <math.h>
#include <cglm/cglm.h>
#include <cglm/version.h>
#include "peers.h"

int acc_cglm(const rtri_exact_case *c, double out[3])
{
    vec3 o, d, a, b, e;
    float dist = 0;
    int k;
    for (k = 0; k < 3; k++) {
        o[k] = (float)c->org[k];
        d[k] = (float)c->dir[k];
        a[k] = (float)c->v0[k];
        b[k] = (float)c->v1[k];
        e[k] = (float)c->v2[k];
    }
    if (!glm_ray_triangle(o, d, a, b, e, &dist)) return 0;
    out[0] = dist;
    out[1] = out[2] = NAN; /* not reported by cglm */
    return 1;
}

#define ACC_STR2(x) #x
#define ACC_STR(x) ACC_STR2(x)
const char *acc_cglm_version(void)
{
    return "cglm " ACC_STR(CGLM_VERSION_MAJOR) "." ACC_STR(CGLM_VERSION_MINOR) "." ACC_STR(CGLM_VERSION_PATCH);
}
