/* embree_ray.h - Embree 3 or 4 for the bench and the accuracy peers: the
   header of the version CMake found (RTRI_EMBREE_MAJOR, from the rtri_embree
   target of cmake/rtri_embree.cmake, which also puts this folder on the
   include path), and what every user of it does alike:
     rtri_embree_device    rtcNewDevice, with a message when it fails
     rtri_embree_scene     a scene of one triangle geometry, committed
     rtri_embree_args      the per-call arguments (Embree 4) or the context
                           (Embree 3) of rtcIntersect1 / rtcOccluded1
     rtri_embree_closest   rtcIntersect1 on one ray, and
     rtri_embree_occluded  rtcOccluded1, each on a ray-hit record set up as
                           Embree documents it (rtri_embree_rayhit): mask = -1
                           (Embree 4 needs every bit), time, id and flags 0,
                           geomID, primID, instID (and Embree 4.3's
                           instPrimID) invalid. */
#ifndef RTRI_EMBREE_RAY_H
#define RTRI_EMBREE_RAY_H
#include <stdio.h>
#if RTRI_EMBREE_MAJOR >= 4
#include <embree4/rtcore.h>
#else
#include <embree3/rtcore.h>
#endif

/* rtcNewDevice(config); NULL, and the error on stderr, when it fails */
static inline RTCDevice rtri_embree_device(const char *config)
{
    RTCDevice dev = rtcNewDevice(config);
    if (!dev) fprintf(stderr, "embree: rtcNewDevice failed (error %d)\n", (int)rtcGetDeviceError(NULL));
    return dev;
}

/* a scene of the triangle geometry g (its buffers set; the scene takes the
   reference to g), committed, RTC_SCENE_FLAG_ROBUST (watertight) when
   robust; NULL when Embree reports an error on dev */
static inline RTCScene rtri_embree_scene(RTCDevice dev, RTCGeometry g, int robust)
{
    RTCScene scene = rtcNewScene(dev);
    if (robust) rtcSetSceneFlags(scene, RTC_SCENE_FLAG_ROBUST);
    rtcCommitGeometry(g);
    rtcAttachGeometry(scene, g);
    rtcReleaseGeometry(g);
    rtcCommitScene(scene);
    if (rtcGetDeviceError(dev) != RTC_ERROR_NONE) {
        rtcReleaseScene(scene);
        return NULL;
    }
    return scene;
}

/* Embree 4: per-call arguments replace the context; their defaults (all
   features, as its manual advises on the CPU, incoherent rays, no filter)
   are what Embree 3's rtcInitIntersectContext gives */
typedef struct rtri_embree_args {
#if RTRI_EMBREE_MAJOR >= 4
    struct RTCIntersectArguments intersect;
    struct RTCOccludedArguments occluded;
#else
    struct RTCIntersectContext ctx;
#endif
} rtri_embree_args;

static inline void rtri_embree_args_init(rtri_embree_args *a)
{
#if RTRI_EMBREE_MAJOR >= 4
    rtcInitIntersectArguments(&a->intersect);
    rtcInitOccludedArguments(&a->occluded);
#else
    rtcInitIntersectContext(&a->ctx);
#endif
}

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

/* the closest hit of the ray org + t dir, tnear <= t <= tfar: 1 and its t,
   u, v and triangle (primID), or 0 for a miss */
static inline int rtri_embree_closest(RTCScene scene, rtri_embree_args *a, const float org[3], const float dir[3],
                                      float tnear, float tfar, float *t, float *u, float *v, unsigned *prim)
{
    struct RTCRayHit rh;
    rtri_embree_rayhit(&rh, org, dir, tnear, tfar);
#if RTRI_EMBREE_MAJOR >= 4
    rtcIntersect1(scene, &rh, &a->intersect);
#else
    rtcIntersect1(scene, &a->ctx, &rh);
#endif
    if (rh.hit.geomID == RTC_INVALID_GEOMETRY_ID) return 0;
    *t = rh.ray.tfar;
    *u = rh.hit.u;
    *v = rh.hit.v;
    *prim = rh.hit.primID;
    return 1;
}

/* 1 when a triangle occludes the ray (rtcOccluded1 sets tfar to -inf; it
   does not say which) */
static inline int rtri_embree_occluded(RTCScene scene, rtri_embree_args *a, const float org[3], const float dir[3],
                                       float tnear, float tfar)
{
    struct RTCRayHit rh;
    rtri_embree_rayhit(&rh, org, dir, tnear, tfar);
#if RTRI_EMBREE_MAJOR >= 4
    rtcOccluded1(scene, &rh.ray, &a->occluded);
#else
    rtcOccluded1(scene, &a->ctx, &rh.ray);
#endif
    return rh.ray.tfar < 0;
}
#endif
