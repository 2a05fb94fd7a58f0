/* bvh_instr.c - one ray set traced by rtri_bvh_intersect_f or by Embree on
   one mesh, for instruction counts under callgrind (docs/bvh.md, "Where the
   time goes").  Not part of the CMake build: valgrind cannot run AVX-512,
   so compile it for AVX2:
     gcc -std=c99 -O3 -g -mavx2 -mfma -ffp-contract=off -Iinclude -Itools \
         bench/bvh_instr.c -o bvh_instr -lm -lembree3
     valgrind --tool=callgrind --toggle-collect='trace_*' ./bvh_instr MESH SET WHO
   SET: primary, diffuse or shadow (128 x 128 rays: a pinhole camera 3 radii
   from the bounding box's centre; diffuse and shadow rays start 1e-5 radii
   off the primary hits); WHO: rtri or embree.  The instructions of the
   trace_* function over the rays it prints are the count per ray.  The rays
   are generated with rtri's BVH in both cases, outside the counted function. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <embree3/rtcore.h>
#include "rtri.h"
#include "mesh.h"

#define SIDE 128

static unsigned long long rng = 1;
static double uniform(void)
{
    rng = rng * 6364136223846793005ull + 1442695040888963407ull;
    return (double)(rng >> 11) * (1.0 / 9007199254740992.0);
}

static void set_ray(rtri_rayf *r, const double o[3], const double d[3], float tmax)
{
    r->org = rtri_vec3_f((float)o[0], (float)o[1], (float)o[2]);
    r->dir = rtri_vec3_f((float)d[0], (float)d[1], (float)d[2]);
    r->tmin = 0;
    r->tmax = tmax;
}

__attribute__((noinline)) static unsigned long trace_rtri(const rtri_bvhf *bvh, const rtri_rayf *rays,
                                                          size_t n, unsigned flags)
{
    unsigned long sum = 0;
    size_t i, index;
    for (i = 0; i < n; i++) {
        rtri_hitf hit;
        if (rtri_bvh_intersect_f(bvh, &rays[i], flags, &hit, &index)) sum += index + 1;
    }
    return sum;
}

__attribute__((noinline)) static unsigned long trace_embree(RTCScene scene, const rtri_rayf *rays,
                                                            size_t n, int occlusion)
{
    unsigned long sum = 0;
    size_t i;
    for (i = 0; i < n; i++) {
        struct RTCIntersectContext context;
        struct RTCRayHit rh;
        memset(&rh, 0, sizeof rh);
        rh.ray.org_x = rays[i].org.x; rh.ray.org_y = rays[i].org.y; rh.ray.org_z = rays[i].org.z;
        rh.ray.dir_x = rays[i].dir.x; rh.ray.dir_y = rays[i].dir.y; rh.ray.dir_z = rays[i].dir.z;
        rh.ray.tnear = rays[i].tmin;
        rh.ray.tfar = rays[i].tmax;
        rh.ray.mask = (unsigned)-1;
        rh.hit.geomID = rh.hit.primID = rh.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
        rtcInitIntersectContext(&context);
        if (occlusion) {
            rtcOccluded1(scene, &context, &rh.ray);
            sum += rh.ray.tfar < 0;
        } else {
            rtcIntersect1(scene, &context, &rh);
            if (rh.hit.geomID != RTC_INVALID_GEOMETRY_ID) sum += rh.hit.primID + 1;
        }
    }
    return sum;
}

int main(int argc, char **argv)
{
    rtri_mesh m;
    rtri_bvhf bvh;
    rtri_rayf *primary, *bounce;
    float *v;
    double lo[3] = {HUGE_VAL, HUGE_VAL, HUGE_VAL}, hi[3] = {-HUGE_VAL, -HUGE_VAL, -HUGE_VAL};
    double c[3], radius = 0, eye[3], light[3];
    size_t i, n = SIDE * SIDE, nb = 0;
    int k, set, who;
    if (argc != 4) {
        fprintf(stderr, "usage: bvh_instr MESH primary|diffuse|shadow rtri|embree\n");
        return 2;
    }
    set = !strcmp(argv[2], "primary") ? 0 : !strcmp(argv[2], "diffuse") ? 1 : !strcmp(argv[2], "shadow") ? 2 : -1;
    who = !strcmp(argv[3], "rtri") ? 0 : !strcmp(argv[3], "embree") ? 1 : -1;
    if (set < 0 || who < 0) {
        fprintf(stderr, "bvh_instr: unknown ray set or tracer\n");
        return 2;
    }
    if (!rtri_mesh_load(&m, argv[1])) {
        fprintf(stderr, "bvh_instr: %s\n", m.error);
        return 1;
    }
    v = (float *)malloc(m.nverts * 3 * sizeof *v);
    primary = (rtri_rayf *)malloc(n * sizeof *primary);
    bounce = (rtri_rayf *)malloc(n * sizeof *bounce);
    if (!v || !primary || !bounce) return 1;
    for (i = 0; i < m.nverts * 3; i++) {
        v[i] = (float)m.pos[i];
        lo[i % 3] = fmin(lo[i % 3], m.pos[i]);
        hi[i % 3] = fmax(hi[i % 3], m.pos[i]);
    }
    if (rtri_bvh_build_f(&bvh, v, m.nverts, 0, m.tri, 0, m.ntris, 0)) return 1;
    for (k = 0; k < 3; k++) {
        c[k] = 0.5 * (lo[k] + hi[k]);
        radius += 0.25 * (hi[k] - lo[k]) * (hi[k] - lo[k]);
    }
    radius = sqrt(radius);
    eye[0] = c[0] + 0.3 * radius; eye[1] = c[1] + 0.5 * radius; eye[2] = c[2] + 3 * radius;
    light[0] = c[0] - 2 * radius; light[1] = c[1] + 3 * radius; light[2] = c[2] + radius;
    for (i = 0; i < n; i++) {
        double d[3];
        for (k = 0; k < 3; k++) d[k] = c[k] - eye[k];
        d[0] += radius * (2.0 * ((double)(i % SIDE) + 0.5) / SIDE - 1);
        d[1] += radius * (1 - 2.0 * ((double)(i / SIDE) + 0.5) / SIDE);
        set_ray(&primary[i], eye, d, INFINITY);
    }
    /* the bounce rays, from the primary hits */
    for (i = 0; set && i < n; i++) {
        rtri_hitf h;
        size_t t;
        double p[3], e1[3], e2[3], nrm[3], d[3], len;
        const float *a, *b, *cc;
        if (!rtri_bvh_intersect_f(&bvh, &primary[i], 0, &h, &t)) continue;
        a = v + 3 * m.tri[3 * t];
        b = v + 3 * m.tri[3 * t + 1];
        cc = v + 3 * m.tri[3 * t + 2];
        for (k = 0; k < 3; k++) {
            e1[k] = b[k] - a[k];
            e2[k] = cc[k] - a[k];
        }
        nrm[0] = e1[1] * e2[2] - e1[2] * e2[1];
        nrm[1] = e1[2] * e2[0] - e1[0] * e2[2];
        nrm[2] = e1[0] * e2[1] - e1[1] * e2[0];
        len = sqrt(nrm[0] * nrm[0] + nrm[1] * nrm[1] + nrm[2] * nrm[2]);
        /* the normal on the side the ray came from */
        if (nrm[0] * primary[i].dir.x + nrm[1] * primary[i].dir.y + nrm[2] * primary[i].dir.z > 0) len = -len;
        p[0] = primary[i].org.x + h.t * primary[i].dir.x;
        p[1] = primary[i].org.y + h.t * primary[i].dir.y;
        p[2] = primary[i].org.z + h.t * primary[i].dir.z;
        for (k = 0; k < 3; k++) p[k] += 1e-5 * radius * nrm[k] / len;
        if (set == 1) {
            do
                for (k = 0; k < 3; k++) d[k] = 2 * uniform() - 1;
            while (d[0] * d[0] + d[1] * d[1] + d[2] * d[2] > 1);
            for (k = 0; k < 3; k++) d[k] += nrm[k] / len;
            set_ray(&bounce[nb++], p, d, INFINITY);
        } else {
            for (k = 0; k < 3; k++) d[k] = light[k] - p[k];
            set_ray(&bounce[nb++], p, d, 1);
        }
    }
    if (who == 0) {
        unsigned long sum = set ? trace_rtri(&bvh, bounce, nb, set == 2 ? RTRI_ANY_HIT : 0)
                                : trace_rtri(&bvh, primary, n, 0);
        printf("%zu rays, checksum %lu\n", set ? nb : n, sum);
    } else {
        RTCDevice device = rtcNewDevice("threads=1");
        RTCScene scene = rtcNewScene(device);
        RTCGeometry g = rtcNewGeometry(device, RTC_GEOMETRY_TYPE_TRIANGLE);
        float *ev = (float *)rtcSetNewGeometryBuffer(g, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3,
                                                     3 * sizeof(float), m.nverts);
        unsigned *ei = (unsigned *)rtcSetNewGeometryBuffer(g, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3,
                                                           3 * sizeof(unsigned), m.ntris);
        unsigned long sum;
        memcpy(ev, v, m.nverts * 3 * sizeof(float));
        memcpy(ei, m.tri, m.ntris * 3 * sizeof(unsigned));
        rtcCommitGeometry(g);
        rtcAttachGeometry(scene, g);
        rtcCommitScene(scene);
        sum = set ? trace_embree(scene, bounce, nb, set == 2) : trace_embree(scene, primary, n, 0);
        printf("%zu rays, checksum %lu\n", set ? nb : n, sum);
        rtcReleaseGeometry(g);
        rtcReleaseScene(scene);
        rtcReleaseDevice(device);
    }
    rtri_bvh_free_f(&bvh);
    free(v);
    free(primary);
    free(bounce);
    rtri_mesh_free(&m);
    return 0;
}
