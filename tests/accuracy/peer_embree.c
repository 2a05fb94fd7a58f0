/* peer_embree.c - Embree 3 or 4 rtcIntersect1 (float), default scene flags
   and RTC_SCENE_FLAG_ROBUST, for the accuracy table and the leak test.  Usage
   as documented: rtcInitIntersectContext (Embree 3) or
   rtcInitIntersectArguments (Embree 4, where the arguments replace the
   context), mask = -1, tnear/tfar = the interval, flags = 0, geomID, instID
   (and Embree 4.3's instPrimID) = RTC_INVALID_GEOMETRY_ID before the call.
   RTRI_EMBREE_MAJOR (cmake/rtri_embree.cmake) says which Embree. */
#include "embree_ray.h" /* tools/: the Embree header, device, scene and ray helpers */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include "peers.h"

const char *acc_embree_version(void) { return "Embree " RTC_VERSION_STRING; }

static RTCDevice acc__dev;
static struct {
    RTCScene scene;
    RTCGeometry geom;
    float *vb;
} acc__one[2];

static RTCDevice acc__device(void)
{
    if (!acc__dev) {
        acc__dev = rtri_embree_device("threads=1");
        if (!acc__dev) exit(2);
    }
    return acc__dev;
}

static int acc__cast(RTCScene scene, const float org[3], const float dir[3], float tmin, float tmax,
                     float *t, float *u, float *v)
{
    rtri_embree_args args;
    float tu, tv;
    unsigned prim;
    int k;
    /* Embree's precondition (asserted in its kernels): |org|, |dir| <= 1.844e18
       (FLT_LARGE) and tnear, tfar not NaN.  Rays outside it are not passed:
       the caller would have to reject them, so they count as misses. */
    for (k = 0; k < 3; k++)
        if (!(fabsf(org[k]) <= 1.844e18f && fabsf(dir[k]) <= 1.844e18f)) return 0;
    if (tmin != tmin || tmax != tmax) return 0;
    /* and tnear >= 0, tfar >= 0: a negative tnear is passed as 0 (so hits
       behind the origin are missed), a negative tfar is not passed */
    if (tmin < 0) tmin = 0;
    if (tmax < 0) return 0;
    rtri_embree_args_init(&args);
    if (!rtri_embree_closest(scene, &args, org, dir, tmin, tmax, t, &tu, &tv, &prim)) return 0;
    if (u) *u = tu;
    if (v) *v = tv;
    return 1;
}

static int acc__embree_one(const rtri_exact_case *c, double out[3], int robust)
{
    float org[3], dir[3], t, u, v;
    int k;
    if (!acc__one[robust].scene) {
        unsigned *ib;
        RTCDevice dev = acc__device();
        acc__one[robust].scene = rtcNewScene(dev);
        if (robust) rtcSetSceneFlags(acc__one[robust].scene, RTC_SCENE_FLAG_ROBUST);
        acc__one[robust].geom = rtcNewGeometry(dev, RTC_GEOMETRY_TYPE_TRIANGLE);
        /* 16-byte stride: Embree may read 16 bytes of the last vertex */
        acc__one[robust].vb = (float *)rtcSetNewGeometryBuffer(acc__one[robust].geom, RTC_BUFFER_TYPE_VERTEX, 0,
                                                               RTC_FORMAT_FLOAT3, 4 * sizeof(float), 3);
        ib = (unsigned *)rtcSetNewGeometryBuffer(acc__one[robust].geom, RTC_BUFFER_TYPE_INDEX, 0,
                                                 RTC_FORMAT_UINT3, 3 * sizeof(unsigned), 1);
        ib[0] = 0; ib[1] = 1; ib[2] = 2;
        rtcAttachGeometry(acc__one[robust].scene, acc__one[robust].geom);
    }
    for (k = 0; k < 3; k++) {
        acc__one[robust].vb[0 + k] = (float)c->v0[k];
        acc__one[robust].vb[4 + k] = (float)c->v1[k];
        acc__one[robust].vb[8 + k] = (float)c->v2[k];
        acc__one[robust].vb[3 + 4 * k] = 0;
        org[k] = (float)c->org[k];
        dir[k] = (float)c->dir[k];
    }
    rtcUpdateGeometryBuffer(acc__one[robust].geom, RTC_BUFFER_TYPE_VERTEX, 0);
    rtcCommitGeometry(acc__one[robust].geom);
    rtcCommitScene(acc__one[robust].scene);
    if (!acc__cast(acc__one[robust].scene, org, dir, (float)c->tmin, (float)c->tmax, &t, &u, &v)) return 0;
    out[0] = t;
    out[1] = u;
    out[2] = v;
    return 1;
}

int acc_embree_default(const rtri_exact_case *c, double out[3]) { return acc__embree_one(c, out, 0); }
int acc_embree_robust(const rtri_exact_case *c, double out[3]) { return acc__embree_one(c, out, 1); }

struct acc_embree_mesh {
    RTCScene scene;
};

acc_embree_mesh *acc_embree_mesh_new(const float *pos, unsigned nverts, const unsigned *tri,
                                     unsigned ntris, int robust)
{
    RTCDevice dev = acc__device();
    acc_embree_mesh *m = (acc_embree_mesh *)malloc(sizeof *m);
    RTCGeometry g;
    float *vb;
    unsigned *ib, i;
    if (!m) return NULL;
    g = rtcNewGeometry(dev, RTC_GEOMETRY_TYPE_TRIANGLE);
    vb = (float *)rtcSetNewGeometryBuffer(g, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3,
                                          4 * sizeof(float), nverts);
    ib = (unsigned *)rtcSetNewGeometryBuffer(g, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3,
                                             3 * sizeof(unsigned), ntris);
    for (i = 0; i < nverts; i++) {
        vb[4 * i] = pos[3 * i];
        vb[4 * i + 1] = pos[3 * i + 1];
        vb[4 * i + 2] = pos[3 * i + 2];
        vb[4 * i + 3] = 0;
    }
    for (i = 0; i < 3 * ntris; i++) ib[i] = tri[i];
    m->scene = rtri_embree_scene(dev, g, robust);
    if (!m->scene) {
        fprintf(stderr, "embree: scene build failed\n");
        exit(2);
    }
    return m;
}

int acc_embree_mesh_hit(acc_embree_mesh *m, const float org[3], const float dir[3], float tmin,
                        float tmax, float *t)
{
    return acc__cast(m->scene, org, dir, tmin, tmax, t, NULL, NULL);
}

void acc_embree_mesh_free(acc_embree_mesh *m)
{
    if (!m) return;
    rtcReleaseScene(m->scene);
    free(m);
}

void acc_embree_shutdown(void)
{
    int r;
    for (r = 0; r < 2; r++) {
        if (acc__one[r].scene) {
            rtcReleaseGeometry(acc__one[r].geom);
            rtcReleaseScene(acc__one[r].scene);
            acc__one[r].scene = NULL;
        }
    }
    if (acc__dev) rtcReleaseDevice(acc__dev);
    acc__dev = NULL;
}
