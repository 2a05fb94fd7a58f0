/* render.c - ray-cast a mesh to an image with rtri: one primary ray per
   pixel, shaded by the normal of the closest triangle.  The whole
   "put rtri in a renderer" story; brute force, O(pixels x triangles).

   usage: render MESH.obj|MESH.ply OUT.ppm|OUT.png [moller|plane|watertight] [WIDTH [HEIGHT]]
   Default: watertight, 160 x 160.  The camera looks at the centre of the
   mesh's bounding box from above and to the side (towards +z), framing the
   box's bounding sphere. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "rtri.h"
#include "../tools/mesh.h"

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

int main(int argc, char **argv)
{
    rtri_mesh m;
    int w = argc > 4 ? atoi(argv[4]) : 160, h = argc > 5 ? atoi(argv[5]) : w, x, y, routine = 2, ok;
    const char *rname = argc > 3 ? argv[3] : "watertight";
    float lo[3] = {HUGE_VALF, HUGE_VALF, HUGE_VALF}, hi[3] = {-HUGE_VALF, -HUGE_VALF, -HUGE_VALF}, c[3], eye[3], r = 0;
    rtri_vec3f *v, fw, right, up;
    rtri_planef *pl = NULL;
    unsigned char *img;
    size_t i, hits = 0, len;
    FILE *f;
    if (argc < 3 || w < 1 || h < 1 || w > 8192 || h > 8192) {
        fprintf(stderr, "usage: render MESH OUT.ppm|OUT.png [moller|plane|watertight] [WIDTH [HEIGHT]]\n");
        return 2;
    }
    len = strlen(argv[2]);
    if (!(len > 4 && (!strcmp(argv[2] + len - 4, ".png") || !strcmp(argv[2] + len - 4, ".ppm")))) {
        fprintf(stderr, "render: %s: the output must end in .ppm or .png (the only formats written)\n", argv[2]);
        return 2;
    }
    if (!strcmp(rname, "moller")) routine = 0;
    else if (!strcmp(rname, "plane")) routine = 1;
    else if (strcmp(rname, "watertight")) { fprintf(stderr, "render: unknown routine %s\n", rname); return 2; }
    if (!rtri_mesh_load(&m, argv[1])) { fprintf(stderr, "render: %s\n", m.error); return 2; }
    v = (rtri_vec3f *)malloc(3 * m.ntris * sizeof *v);
    img = (unsigned char *)malloc(3 * (size_t)w * (size_t)h);
    if (routine == 1) pl = (rtri_planef *)malloc(m.ntris * sizeof *pl);
    if (!v || !img || (routine == 1 && !pl)) { fprintf(stderr, "render: out of memory\n"); return 2; }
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
    eye[0] = c[0] + 1.2f * r; eye[1] = c[1] + 0.9f * r; eye[2] = c[2] - 2.6f * r;
    fw = rtri_vec3_f(c[0] - eye[0], c[1] - eye[1], c[2] - eye[2]);
    right = rtri_vec3_f(-fw.z, 0, fw.x); /* fw x (0,1,0) */
    up = rtri_vec3_f(right.y * fw.z - right.z * fw.y, right.z * fw.x - right.x * fw.z, right.x * fw.y - right.y * fw.x);
    {   /* scale right and up so the image spans the sphere: half-width = r */
        float lr = sqrtf(right.x * right.x + right.z * right.z), lu = sqrtf(up.x * up.x + up.y * up.y + up.z * up.z);
        right = rtri_vec3_f(right.x * r / lr, 0, right.z * r / lr);
        up = rtri_vec3_f(up.x * r / lu, up.y * r / lu, up.z * r / lu);
    }
    for (i = 0; i < m.ntris && pl; i++) rtri_plane_prepare_f(&pl[i], v[3 * i], v[3 * i + 1], v[3 * i + 2]);
    for (y = 0; y < h; y++)
        for (x = 0; x < w; x++) {
            float sx = (2.0f * ((float)x + 0.5f) / (float)w - 1.0f) * (float)w / (float)h;
            float sy = 1.0f - 2.0f * ((float)y + 0.5f) / (float)h;
            rtri_rayf ray = rtri_ray_f(rtri_vec3_f(eye[0], eye[1], eye[2]),
                                       rtri_vec3_f(fw.x + sx * right.x + sy * up.x, fw.y + sx * right.y + sy * up.y,
                                                   fw.z + sx * right.z + sy * up.z));
            rtri_hitf hit;
            size_t best = (size_t)-1;
            unsigned char *px = img + 3 * ((size_t)y * (size_t)w + (size_t)x);
            for (i = 0; i < m.ntris; i++) {
                ok = routine == 0   ? rtri_moller_f(&ray, v[3 * i], v[3 * i + 1], v[3 * i + 2], 0, &hit)
                     : routine == 1 ? rtri_plane_f(&ray, &pl[i], 0, &hit)
                                    : rtri_watertight_f(&ray, v[3 * i], v[3 * i + 1], v[3 * i + 2], 0, &hit);
                if (ok) { ray.tmax = hit.t; best = i; } /* closest hit so far */
            }
            if (best == (size_t)-1) { px[0] = px[1] = px[2] = 40; continue; }
            {   /* shade by the unit normal, turned towards the camera */
                rtri_vec3f a = v[3 * best], e1 = v[3 * best + 1], e2 = v[3 * best + 2], n;
                float l, s;
                e1 = rtri_vec3_f(e1.x - a.x, e1.y - a.y, e1.z - a.z);
                e2 = rtri_vec3_f(e2.x - a.x, e2.y - a.y, e2.z - a.z);
                n = rtri_vec3_f(e1.y * e2.z - e1.z * e2.y, e1.z * e2.x - e1.x * e2.z, e1.x * e2.y - e1.y * e2.x);
                l = sqrtf(n.x * n.x + n.y * n.y + n.z * n.z);
                s = (n.x * ray.dir.x + n.y * ray.dir.y + n.z * ray.dir.z > 0 ? -1.0f : 1.0f) / (l > 0 ? l : 1.0f);
                px[0] = (unsigned char)(127.5f + 127.0f * s * n.x);
                px[1] = (unsigned char)(127.5f + 127.0f * s * n.y);
                px[2] = (unsigned char)(127.5f + 127.0f * s * n.z);
                hits++;
            }
        }
    f = fopen(argv[2], "wb");
    if (!f) { fprintf(stderr, "render: cannot write %s\n", argv[2]); return 2; }
    if (len > 4 && !strcmp(argv[2] + len - 4, ".png")) ok = write_png(f, img, w, h);
    else ok = fprintf(f, "P6\n%d %d\n255\n", w, h) > 0 && fwrite(img, 3, (size_t)w * (size_t)h, f) == (size_t)w * (size_t)h;
    if (fclose(f) != 0 || !ok) { fprintf(stderr, "render: error writing %s\n", argv[2]); return 2; }
    printf("%s: %dx%d, %zu triangles, rtri_%s_f, %zu pixels hit\n", argv[2], w, h, m.ntris, rname, hits);
    rtri_mesh_free(&m);
    free(v); free(pl); free(img);
    return 0;
}
