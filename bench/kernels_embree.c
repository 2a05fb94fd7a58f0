/* Embree's rtcIntersect1 on a BVH of the scene's triangles, default scene
   flags and RTC_SCENE_FLAG_ROBUST: the reference users would pick instead.
   prepare() builds the BVH (its time is reported as prepare time); run()
   casts one ray at a time.  Embree 3 (Debian's 3.13) and Embree 4 are both
   supported; compiled when CMake finds either (RB_HAVE_EMBREE; cmake/
   rtri_embree.cmake; tools/embree_ray.h picks the header and the
   rtcIntersect1 signature by RTRI_EMBREE_MAJOR). */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "bench.h"

#ifdef RB_HAVE_EMBREE
#include "embree_ray.h" /* tools/: the Embree header, device, scene and ray helpers */

typedef struct rb_embree {
    RTCDevice dev;
    RTCScene scene;
} rb_embree;

static void rb_embree_release(void *p)
{
    rb_embree *e = (rb_embree *)p;
    if (!e) return;
    if (e->scene) rtcReleaseScene(e->scene);
    if (e->dev) rtcReleaseDevice(e->dev);
    free(e);
}

/* Embree asserts (and aborts) on rays whose coordinates are not finite or
   not below its limit (1.844e18), and on a zero direction */
static int rb_embree_ok(float x) { return fabsf(x) < 1e18f; }
static int rb_embree_ray_ok(const float *q)
{
    int k, ok = 1;
    for (k = 0; k < 6; k++) ok &= rb_embree_ok(q[k]);
    return ok && (q[3] != 0 || q[4] != 0 || q[5] != 0);
}

static void *rb_embree_build(const rb_scene *s, int robust)
{
    rb_embree *e = (rb_embree *)calloc(1, sizeof *e);
    RTCGeometry g;
    float *vb;
    unsigned *ib;
    size_t i, k;
    if (!e) return NULL;
    if (s->ntris > 0xFFFFFFFFu / 3) { free(e); return NULL; }
    e->dev = rtri_embree_device(NULL);
    if (!e->dev) {
        free(e);
        return NULL;
    }
    g = rtcNewGeometry(e->dev, RTC_GEOMETRY_TYPE_TRIANGLE);
    /* a 16-byte vertex stride: Embree may load 16 bytes of the last vertex */
    vb = (float *)rtcSetNewGeometryBuffer(g, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3, 4 * sizeof(float),
                                          3 * s->ntris);
    ib = (unsigned *)rtcSetNewGeometryBuffer(g, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3, 3 * sizeof(unsigned),
                                             s->ntris);
    if (!vb || !ib) {
        rtcReleaseGeometry(g);
        rb_embree_release(e);
        return NULL;
    }
    /* a triangle soup: bit-identical shared vertices stay bit-identical.  A
       triangle Embree cannot take (a coordinate non-finite or past its
       limit) becomes a zero-area one at the origin, which never hits, as
       rtri's routines treat it */
    for (i = 0; i < s->ntris; i++) {
        int ok = 1;
        for (k = 0; k < 9; k++) ok &= rb_embree_ok(s->tf[9 * i + k]);
        for (k = 0; k < 12; k++) vb[12 * i + k] = ok && k % 4 != 3 ? s->tf[9 * i + k / 4 * 3 + k % 4] : 0.0f;
        for (k = 0; k < 3; k++) ib[3 * i + k] = (unsigned)(3 * i + k);
    }
    e->scene = rtri_embree_scene(e->dev, g, robust);
    if (!e->scene) {
        fprintf(stderr, "embree: scene build failed\n");
        rb_embree_release(e);
        return NULL;
    }
    return e;
}
static void *rb_embree_prepare_default(const rb_scene *s) { return rb_embree_build(s, 0); }
static void *rb_embree_prepare_robust(const rb_scene *s) { return rb_embree_build(s, 1); }

static void rb_embree_run(const rb_scene *s, const void *prep, size_t r0, size_t r1, rb_hit *out)
{
    const rb_embree *e = (const rb_embree *)prep;
    size_t r;
    rtri_embree_args args;
    rtri_embree_args_init(&args);
    for (r = r0; r < r1; r++) {
        const float *q = s->rf + 6 * r;
        float t0 = s->tint ? (float)s->tint[2 * r] : 0.0f, t1 = s->tint ? (float)s->tint[2 * r + 1] : (float)HUGE_VAL;
        float t, u, v;
        unsigned prim;
        /* a ray Embree cannot take is a miss, as for rtri */
        if (rb_embree_ray_ok(q) && t0 >= 0 && t0 <= t1 &&
            rtri_embree_closest(e->scene, &args, q, q + 3, t0, t1, &t, &u, &v, &prim)) {
            out[r].prim = prim;
            out[r].t = (double)t;
        } else {
            out[r].prim = RB_MISS;
            out[r].t = HUGE_VAL;
        }
    }
}

#endif

/* 1 with the version when Embree was built in, else 0 and why not.  The
   version is the loaded library's (rtcGetDeviceProperty), not the header's,
   so the output shows which Embree ran; a header of another version is
   named too. */
int rb_embree_info(const char **what)
{
#ifdef RB_HAVE_EMBREE
    static char buf[96];
    if (!buf[0]) {
        RTCDevice d = rtcNewDevice("threads=1");
        long v = d ? (long)rtcGetDeviceProperty(d, RTC_DEVICE_PROPERTY_VERSION) : -1;
        if (d) rtcReleaseDevice(d);
        if (v < 0)
            snprintf(buf, sizeof buf, "Embree %s (rtcNewDevice failed)", RB_EMBREE_VERSION);
        else if (v == RTC_VERSION)
            snprintf(buf, sizeof buf, "Embree %ld.%ld.%ld", v / 10000, v / 100 % 100, v % 100);
        else
            snprintf(buf, sizeof buf, "Embree %ld.%ld.%ld (header %s)", v / 10000, v / 100 % 100, v % 100,
                     RTC_VERSION_STRING);
    }
    *what = buf;
    return 1;
#else
    *what = RB_EMBREE_WHY;
    return 0;
#endif
}

void rb_register_embree(void)
{
#ifdef RB_HAVE_EMBREE
    rb_kernel k;
    memset(&k, 0, sizeof k);
    k.group = "bvh";
    k.precision = 32;
    k.run = rb_embree_run;
    k.release = rb_embree_release;
    k.name = "embree_default"; k.prepare = rb_embree_prepare_default;
    k.note = "Embree rtcIntersect1, BVH (prepare = build), default scene flags";
    rb_register(&k);
    k.name = "embree_robust"; k.prepare = rb_embree_prepare_robust;
    k.note = "Embree rtcIntersect1, BVH, RTC_SCENE_FLAG_ROBUST (watertight)";
    rb_register(&k);
#endif
}
