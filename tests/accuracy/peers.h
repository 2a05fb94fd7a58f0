/* peers.h - the libraries people would pick instead of rtri, behind one C
   signature, for the accuracy table and the leak test.  Each is compiled
   only when CMake found it (RTRI_ACC_HAVE_GLM / _CGLM / _EMBREE).
   A peer gets the case exactly as given (float cases hold floats) and
   returns 1 for a hit with out[0..2] = t, u, v (u, v: weights of v1, v2).
   Peers are called as their documentation says and are not corrected:
   GLM's intersectRayTriangle has no interval (hits behind the origin are
   reported), cglm's glm_ray_triangle returns no u, v (out[1], out[2] = NaN,
   not checked) and has no interval (we pass nothing, it accepts t > 1e-6).
   Embree asserts that |org|, |dir| <= 1.844e18 and that tnear, tfar are not
   NaN, tnear >= 0, tfar >= 0: rays outside that precondition are not passed
   and count as misses, except a negative tnear, passed as 0. */
#ifndef RTRI_ACC_PEERS_H
#define RTRI_ACC_PEERS_H
#include "exact_case.h"
#ifdef __cplusplus
extern "C" {
#endif
#ifdef RTRI_ACC_HAVE_GLM
const char *acc_glm_version(void);
int acc_glm_f(const rtri_exact_case *c, double out[3]);
int acc_glm_d(const rtri_exact_case *c, double out[3]);
#endif
#ifdef RTRI_ACC_HAVE_CGLM
const char *acc_cglm_version(void);
int acc_cglm(const rtri_exact_case *c, double out[3]);
#endif
#ifdef RTRI_ACC_HAVE_EMBREE
const char *acc_embree_version(void);
/* one triangle, rtcIntersect1 on a one-triangle scene (rebuilt per case) */
int acc_embree_default(const rtri_exact_case *c, double out[3]);
int acc_embree_robust(const rtri_exact_case *c, double out[3]);
/* a whole mesh (float positions, 3 per vertex; 3 indices per triangle) */
typedef struct acc_embree_mesh acc_embree_mesh;
acc_embree_mesh *acc_embree_mesh_new(const float *pos, unsigned nverts, const unsigned *tri,
                                     unsigned ntris, int robust);
int acc_embree_mesh_hit(acc_embree_mesh *m, const float org[3], const float dir[3], float tmin,
                        float tmax, float *t);
void acc_embree_mesh_free(acc_embree_mesh *m);
void acc_embree_shutdown(void);
#endif
#ifdef __cplusplus
}
#endif
#endif
