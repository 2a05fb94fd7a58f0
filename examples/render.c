/* render.c - ray-cast a mesh to an image with rtri: one primary ray per
   pixel, shaded by the normal of the closest triangle.  The whole
   "put rtri in a renderer" story.

   usage: render [-t THREADS] MESH.obj|MESH.ply OUT.ppm|OUT.png [watertight|bvh|moller|plane] [WIDTH [HEIGHT]]
   Default: watertight, 160 x 160.  watertight (or bvh) builds rtri's BVH
   once (rtri_bvh_build_f) and asks it per pixel (rtri_bvh_intersect_f, the
   watertight test in its leaves): O(log triangles) per ray.  moller and
   plane scan every triangle per pixel (brute force, O(pixels x triangles)),
   for comparison.  -t N: N threads share the rows (POSIX threads, where the
   build found them).  The camera looks at the centre of the mesh's bounding
   box from above and to the side (towards +z), framing the box's bounding
   sphere.  Prints the time spent tracing. */
#if defined(RTRI_RENDER_THREADS) && !defined(_POSIX_C_SOURCE)
#define _POSIX_C_SOURCE 200112L
#endif
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include "rtri.h"
#include "../tools/mesh.h"
#ifdef RTRI_RENDER_THREADS
#include <pthread.h>
#endif

static unsigned long crc_update(unsigned long c, const unsigned char *p, size_t n)
{
    size_t i;
    int k;
    for (i = 0; i < n; i++) {
        c ^= p[i];
        for (k = 0; k < 8; k++) c = c & 1 ? 0xEDB88320ul ^ (c >> 1) : c >> 1;
    }
    return c;
}
static void put32(FILE *f, unsigned long v)
{
    unsigned char b[4];
    b[0] = (unsigned char)(v >> 24); b[1] = (unsigned char)(v >> 16);
    b[2] = (unsigned char)(v >> 8); b[3] = (unsigned char)v;
    fwrite(b, 1, 4, f);
}
static void chunk(FILE *f, const char *type, const unsigned char *d, size_t n)
{
    put32(f, (unsigned long)n);
    fwrite(type, 1, 4, f);
    if (n) fwrite(d, 1, n, f);
    put32(f, crc_update(crc_update(0xFFFFFFFFul, (const unsigned char *)type, 4), d, n) ^ 0xFFFFFFFFul);
}
/* PNG without a compressor: zlib "stored" blocks, one image row each */
static int write_png(FILE *f, const unsigned char *rgb, int w, int h)
{
    size_t row = 3 * (size_t)w + 1, n = 2 + (size_t)h * (row + 5) + 4, o = 0;
    unsigned char hdr[13], *z = (unsigned char *)malloc(n);
    unsigned long a = 1, b = 0;
    int y;
    size_t i;
    if (!z || row > 65535) { free(z); return 0; }
    memcpy(hdr, "\0\0\0\0\0\0\0\0\x08\x02\0\0\0", 13);
    hdr[0] = (unsigned char)(w >> 24); hdr[1] = (unsigned char)(w >> 16); hdr[2] = (unsigned char)(w >> 8);
    hdr[3] = (unsigned char)w; hdr[4] = (unsigned char)(h >> 24); hdr[5] = (unsigned char)(h >> 16);
    hdr[6] = (unsigned char)(h >> 8); hdr[7] = (unsigned char)h;
    z[o++] = 0x78; z[o++] = 0x01;
    for (y = 0; y < h; y++) {
        z[o++] = y == h - 1; /* final block? */
        z[o++] = (unsigned char)row; z[o++] = (unsigned char)(row >> 8);
        z[o++] = (unsigned char)~row; z[o++] = (unsigned char)(~row >> 8);
        z[o] = 0; /* filter: none */
        memcpy(z + o + 1, rgb + 3 * (size_t)w * (size_t)y, row - 1);
        for (i = 0; i < row; i++) { a = (a + z[o + i]) % 65521; b = (b + a) % 65521; }
        o += row;
    }
    z[o++] = (unsigned char)(b >> 8); z[o++] = (unsigned char)b; z[o++] = (unsigned char)(a >> 8); z[o++] = (unsigned char)a;
    fwrite("\x89PNG\r\n\x1a\n", 1, 8, f);
    chunk(f, "IHDR", hdr, 13);
    chunk(f, "IDAT", z, o);
    chunk(f, "IEND", NULL, 0);
    free(z);
    return 1;
}

/* what every thread reads, and the rows it writes */
typedef struct job {
    int w, h, routine, y0, y1;
    const rtri_vec3f *v; /* triangle soup */
    const rtri_planef *pl;
    size_t ntris;
    const rtri_bvhf *bvh;
    float eye[3];
    rtri_vec3f fw, right, up;
    unsigned char *img;
    size_t hits;
} job;

static void render_rows(job *j)
{
    int x, y, ok;
    size_t i;
    for (y = j->y0; y < j->y1; y++)
        for (x = 0; x < j->w; x++) {
            float sx = (2.0f * ((float)x + 0.5f) / (float)j->w - 1.0f) * (float)j->w / (float)j->h;
            float sy = 1.0f - 2.0f * ((float)y + 0.5f) / (float)j->h;
            rtri_rayf ray = rtri_ray_f(rtri_vec3_f(j->eye[0], j->eye[1], j->eye[2]),
                                       rtri_vec3_f(j->fw.x + sx * j->right.x + sy * j->up.x,
                                                   j->fw.y + sx * j->right.y + sy * j->up.y,
                                                   j->fw.z + sx * j->right.z + sy * j->up.z));
            rtri_hitf hit;
            size_t best = (size_t)-1;
            unsigned char *px = j->img + 3 * ((size_t)y * (size_t)j->w + (size_t)x);
            if (j->routine == 2) {
                if (!rtri_bvh_intersect_f(j->bvh, &ray, RTRI_NO_UV, &hit, &best)) best = (size_t)-1;
            } else {
                for (i = 0; i < j->ntris; i++) {
                    ok = j->routine == 0 ? rtri_moller_f(&ray, j->v[3 * i], j->v[3 * i + 1], j->v[3 * i + 2], 0, &hit)
                                         : rtri_plane_f(&ray, &j->pl[i], 0, &hit);
                    if (ok) { ray.tmax = hit.t; best = i; } /* closest hit so far */
                }
            }
            if (best == (size_t)-1) { px[0] = px[1] = px[2] = 40; continue; }
            {   /* shade by the unit normal, turned towards the camera */
                rtri_vec3f a = j->v[3 * best], e1 = j->v[3 * best + 1], e2 = j->v[3 * best + 2], n;
                float l, s;
                e1 = rtri_vec3_f(e1.x - a.x, e1.y - a.y, e1.z - a.z);
                e2 = rtri_vec3_f(e2.x - a.x, e2.y - a.y, e2.z - a.z);
                n = rtri_vec3_f(e1.y * e2.z - e1.z * e2.y, e1.z * e2.x - e1.x * e2.z, e1.x * e2.y - e1.y * e2.x);
                l = sqrtf(n.x * n.x + n.y * n.y + n.z * n.z);
                s = (n.x * ray.dir.x + n.y * ray.dir.y + n.z * ray.dir.z > 0 ? -1.0f : 1.0f) / (l > 0 ? l : 1.0f);
                px[0] = (unsigned char)(127.5f + 127.0f * s * n.x);
                px[1] = (unsigned char)(127.5f + 127.0f * s * n.y);
                px[2] = (unsigned char)(127.5f + 127.0f * s * n.z);
                j->hits++;
            }
        }
}

#ifdef RTRI_RENDER_THREADS
static void *render_thread(void *p)
{
    render_rows((job *)p);
    return NULL;
}
#endif

static double seconds(void)
{
#if defined(_POSIX_C_SOURCE) && _POSIX_C_SOURCE >= 199309L
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
#else
    return (double)clock() / CLOCKS_PER_SEC;
#endif
}

#define MAX_THREADS 256

int main(int argc, char **argv)
{
    rtri_mesh m;
    int nthreads = 1, a0 = 1, w, h, x, routine = 2, ok, k;
    const char *rname;
    float lo[3] = {HUGE_VALF, HUGE_VALF, HUGE_VALF}, hi[3] = {-HUGE_VALF, -HUGE_VALF, -HUGE_VALF}, c[3], r = 0;
    rtri_vec3f *v;
    rtri_planef *pl = NULL;
    rtri_bvhf bvh;
    float *verts = NULL;
    unsigned *idx = NULL;
    unsigned char *img;
    size_t i, hits = 0, len;
    double t0, t_build = 0, t_trace;
    job base, jobs[MAX_THREADS];
    FILE *f;
    if (argc > 2 && !strcmp(argv[1], "-t")) {
        nthreads = atoi(argv[2]);
        a0 = 3;
        if (nthreads < 1 || nthreads > MAX_THREADS) {
            fprintf(stderr, "render: -t takes 1 ... %d threads, not %s\n", MAX_THREADS, argv[2]);
            return 2;
        }
#ifndef RTRI_RENDER_THREADS
        if (nthreads > 1) {
            fprintf(stderr, "render: built without threads: -t %d is not available\n", nthreads);
            return 2;
        }
#endif
    }
    argc -= a0 - 1;
    argv += a0 - 1;
    w = argc > 4 ? atoi(argv[4]) : 160;
    h = argc > 5 ? atoi(argv[5]) : w;
    rname = argc > 3 ? argv[3] : "watertight";
    if (argc < 3 || w < 1 || h < 1 || w > 8192 || h > 8192) {
        fprintf(stderr, "usage: render [-t THREADS] MESH OUT.ppm|OUT.png [watertight|bvh|moller|plane] [WIDTH [HEIGHT]]\n");
        return 2;
    }
    len = strlen(argv[2]);
    if (!(len > 4 && (!strcmp(argv[2] + len - 4, ".png") || !strcmp(argv[2] + len - 4, ".ppm")))) {
        fprintf(stderr, "render: %s: the output must end in .ppm or .png (the only formats written)\n", argv[2]);
        return 2;
    }
    if (!strcmp(rname, "moller")) routine = 0;
    else if (!strcmp(rname, "plane")) routine = 1;
    else if (strcmp(rname, "watertight") && strcmp(rname, "bvh")) { fprintf(stderr, "render: unknown routine %s\n", rname); return 2; }
    if (!rtri_mesh_load(&m, argv[1])) { fprintf(stderr, "render: %s\n", m.error); return 2; }
    if (m.nverts > 0xFFFFFFFFu) { fprintf(stderr, "render: %s: too many vertices\n", argv[1]); return 2; }
    v = (rtri_vec3f *)malloc(3 * m.ntris * sizeof *v + 1);
    img = (unsigned char *)malloc(3 * (size_t)w * (size_t)h);
    if (routine == 1) pl = (rtri_planef *)malloc(m.ntris * sizeof *pl + 1);
    if (routine == 2) {
        verts = (float *)malloc(3 * m.nverts * sizeof *verts + 1);
        idx = (unsigned *)malloc(3 * m.ntris * sizeof *idx + 1);
    }
    if (!v || !img || (routine == 1 && !pl) || (routine == 2 && (!verts || !idx))) {
        fprintf(stderr, "render: out of memory\n");
        return 2;
    }
    for (i = 0; i < 3 * m.ntris; i++) { /* triangle soup in float; bounding box */
        const double *p = m.pos + 3 * (size_t)m.tri[i];
        v[i] = rtri_vec3_f((float)p[0], (float)p[1], (float)p[2]);
        for (x = 0; x < 3; x++) {
            float q = x == 0 ? v[i].x : x == 1 ? v[i].y : v[i].z;
            if (q < lo[x]) lo[x] = q;
            if (q > hi[x]) hi[x] = q;
        }
    }
    for (x = 0; x < 3; x++) { c[x] = 0.5f * (lo[x] + hi[x]); r += 0.25f * (hi[x] - lo[x]) * (hi[x] - lo[x]); }
    r = sqrtf(r); /* radius of the box's sphere */
    memset(&base, 0, sizeof base);
    base.w = w;
    base.h = h;
    base.routine = routine;
    base.v = v;
    base.ntris = m.ntris;
    base.img = img;
    base.eye[0] = c[0] + 1.2f * r; base.eye[1] = c[1] + 0.9f * r; base.eye[2] = c[2] - 2.6f * r;
    base.fw = rtri_vec3_f(c[0] - base.eye[0], c[1] - base.eye[1], c[2] - base.eye[2]);
    base.right = rtri_vec3_f(-base.fw.z, 0, base.fw.x); /* fw x (0,1,0) */
    base.up = rtri_vec3_f(base.right.y * base.fw.z - base.right.z * base.fw.y,
                          base.right.z * base.fw.x - base.right.x * base.fw.z,
                          base.right.x * base.fw.y - base.right.y * base.fw.x);
    {   /* scale right and up so the image spans the sphere: half-width = r */
        float lr = sqrtf(base.right.x * base.right.x + base.right.z * base.right.z);
        float lu = sqrtf(base.up.x * base.up.x + base.up.y * base.up.y + base.up.z * base.up.z);
        base.right = rtri_vec3_f(base.right.x * r / lr, 0, base.right.z * r / lr);
        base.up = rtri_vec3_f(base.up.x * r / lu, base.up.y * r / lu, base.up.z * r / lu);
    }
    for (i = 0; i < m.ntris && pl; i++) rtri_plane_prepare_f(&pl[i], v[3 * i], v[3 * i + 1], v[3 * i + 2]);
    base.pl = pl;
    if (routine == 2) { /* the indexed mesh in float: shared vertices stay shared */
        int err;
        for (i = 0; i < 3 * m.nverts; i++) verts[i] = (float)m.pos[i];
        for (i = 0; i < 3 * m.ntris; i++) idx[i] = m.tri[i];
        t0 = seconds();
        err = rtri_bvh_build_f(&bvh, verts, m.nverts, 0, idx, 0, m.ntris, 0);
        t_build = seconds() - t0;
        if (err != RTRI_BVH_OK) { fprintf(stderr, "render: %s: %s\n", argv[1], rtri_batch_error(err)); return 2; }
        base.bvh = &bvh;
    }
    t0 = seconds();
    for (k = 0; k < nthreads; k++) {
        jobs[k] = base;
        jobs[k].y0 = (int)((long)h * k / nthreads);
        jobs[k].y1 = (int)((long)h * (k + 1) / nthreads);
    }
#ifdef RTRI_RENDER_THREADS
    if (nthreads > 1) {
        pthread_t tid[MAX_THREADS];
        int started = 0;
        for (k = 1; k < nthreads; k++, started++)
            if (pthread_create(&tid[k], NULL, render_thread, &jobs[k]) != 0) break;
        render_rows(&jobs[0]);
        for (k = 1; k <= started; k++) pthread_join(tid[k], NULL);
        for (k = started + 1; k < nthreads; k++) render_rows(&jobs[k]); /* threads that did not start */
    } else
#endif
        render_rows(&jobs[0]);
    t_trace = seconds() - t0;
    for (k = 0; k < nthreads; k++) hits += jobs[k].hits;
    f = fopen(argv[2], "wb");
    if (!f) { fprintf(stderr, "render: cannot write %s\n", argv[2]); return 2; }
    if (len > 4 && !strcmp(argv[2] + len - 4, ".png")) ok = write_png(f, img, w, h);
    else ok = fprintf(f, "P6\n%d %d\n255\n", w, h) > 0 && fwrite(img, 3, (size_t)w * (size_t)h, f) == (size_t)w * (size_t)h;
    if (fclose(f) != 0 || !ok) { fprintf(stderr, "render: error writing %s\n", argv[2]); return 2; }
    if (routine == 2)
        printf("%s: %dx%d, %zu triangles, rtri_bvh_intersect_f (build %.1f ms), %zu pixels hit, traced in %.3f s on "
               "%d thread%s\n", argv[2], w, h, m.ntris, 1e3 * t_build, hits, t_trace, nthreads, nthreads > 1 ? "s" : "");
    else
        printf("%s: %dx%d, %zu triangles, rtri_%s_f over every triangle, %zu pixels hit, traced in %.3f s on %d "
               "thread%s\n", argv[2], w, h, m.ntris, rname, hits, t_trace, nthreads, nthreads > 1 ? "s" : "");
    if (routine == 2) rtri_bvh_free_f(&bvh);
    rtri_mesh_free(&m);
    free(v); free(pl); free(img); free(verts); free(idx);
    return 0;
}
