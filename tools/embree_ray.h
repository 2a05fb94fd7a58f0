/* embree_ray.h - Embree 3 or 4 for the bench and the accuracy peers: the
   header of the version CMake found (RTRI_EMBREE_MAJOR, from the rtri_embree
   target of cmake/rtri_embree.cmake, which also puts this folder on the
   include path) and one ray-hit record set up as Embree documents it for
   rtcIntersect1: mask = -1 (Embree 4 needs every bit), time, id and flags 0,
   geomID, primID, instID (and Embree 4.3's instPrimID) invalid. */
#ifndef RTRI_EMBREE_RAY_H
#define RTRI_EMBREE_RAY_H
#if RTRI_EMBREE_MAJOR >= 4
#include <embree4/rtcore.h>
#else
#include <embree3/rtcore.h>
#endif

static inline void rtri_embree_rayhit(struct RTCRayHit *rh, const float org[3],
                                      const float dir[3], float tnear, float tfar)
{
    rh->ray.org_x = org[0]; rh->ray.org_y = org[1]; rh->ray.org_z = org[2];
    rh->ray.dir_x = dir[0]; rh->ray.dir_y = dir[1]; rh->ray.dir_z = dir[2];
    rh->ray.tnear = tnear;
    rh->ray.tfar = tfar;
    rh->ray.time = 0;
    rh->ray.mask = (unsigned)-1;
    rh->ray.id = 0;
    rh->ray.flags = 0;
    rh->hit.geomID = RTC_INVALID_GEOMETRY_ID;
    rh->hit.primID = RTC_INVALID_GEOMETRY_ID;
    rh->hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
#ifdef RTC_GEOMETRY_INSTANCE_ARRAY
    rh->hit.instPrimID[0] = RTC_INVALID_GEOMETRY_ID;
#endif
}
#endif
