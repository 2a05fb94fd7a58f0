/* bench_crossings.c - ns per rtri_bvh_crossings_f/_d ray on a mesh (not a
   test: timings vary with the machine).
   Build: cc -O2 -isystem include tests/exact/bench_crossings.c -lm
   Usage: bench_crossings mesh.obj [random|vertex]  (one set only: for
   an instruction count under valgrind --tool=callgrind, steadier than time
   on a shared machine)
   Rays: origins uniform in the mesh's box grown by half its size, random
   directions (ordinary rays), and rays aimed at a random vertex (the
   perturbation's ties and the exact fallbacks, where they occur).  The
   median of 5 runs over 20000 rays each; the sums of the counts are
   printed so nothing is optimized away (and so two builds can be compared
   for equal answers on the ordinary rays). */
#include <rtri.h>

#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "bench_util.h"

#include "../../tools/mesh.h"

#define NR 20000
static int cmp(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return x < y ? -1 : x > y;
}

int main(int argc, char **argv)
{
    rtri_mesh m;
    rtri_bvhf bf;
    rtri_bvhd bd;
    float *vf, (*of)[3], (*df)[3];
    double lo[3] = {1e300, 1e300, 1e300}, hi[3] = {-1e300, -1e300, -1e300};
    size_t i;
    int k, set, pr, run;
    if (argc < 2 || !rtri_mesh_load(&m, argv[1])) {
        fprintf(stderr, "usage: bench_crossings mesh.obj\n");
        return 1;
    }
    vf = (float *)malloc(3 * m.nverts * sizeof(float));
    for (i = 0; i < 3 * m.nverts; i++) {
        vf[i] = (float)m.pos[i];
        m.pos[i] = (double)vf[i];
        if (m.pos[i] < lo[i % 3]) lo[i % 3] = m.pos[i];
        if (m.pos[i] > hi[i % 3]) hi[i % 3] = m.pos[i];
    }
    if (rtri_bvh_build_f(&bf, vf, m.nverts, 0, m.tri, 0, m.ntris, 0) != 0 ||
        rtri_bvh_build_d(&bd, m.pos, m.nverts, 0, m.tri, 0, m.ntris, 0) != 0) {
        fprintf(stderr, "build failed\n");
        return 1;
    }
    of = (float(*)[3])malloc(NR * sizeof *of);
    df = (float(*)[3])malloc(NR * sizeof *df);
    printf("%s: %zu triangles, %d rays per set\n", argv[1], m.ntris, NR);
    for (set = 0; set < 2; set++) {
        if (argc > 2 && strcmp(argv[2], set ? "vertex" : "random") != 0) continue;
        for (i = 0; i < NR; i++) {
            size_t v = (size_t)(unif() * (double)m.nverts) % m.nverts;
            for (k = 0; k < 3; k++) {
                double ext = hi[k] - lo[k];
                of[i][k] = (float)(lo[k] - 0.5 * ext + 2.0 * ext * unif());
                df[i][k] = set == 0 ? (float)(2.0 * unif() - 1.0) : vf[3 * v + k] - of[i][k];
            }
        }
        for (pr = 0; pr < 2; pr++) {
            double t[5];
            long sum = 0;
            for (run = 0; run < 5; run++) {
                double t0 = now();
                sum = 0;
                for (i = 0; i < NR; i++) {
                    int w = 0, c;
                    if (pr == 0) {
                        rtri_rayf r = rtri_ray_f(rtri_vec3_f(of[i][0], of[i][1], of[i][2]),
                                                 rtri_vec3_f(df[i][0], df[i][1], df[i][2]));
                        c = rtri_bvh_crossings_f(&bf, &r, &w);
                    } else {
                        rtri_rayd r = rtri_ray_d(rtri_vec3_d(of[i][0], of[i][1], of[i][2]),
                                                 rtri_vec3_d(df[i][0], df[i][1], df[i][2]));
                        c = rtri_bvh_crossings_d(&bd, &r, &w);
                    }
                    sum += 1000 * c + w;
                }
                t[run] = (now() - t0) / NR * 1e9;
            }
            qsort(t, 5, sizeof t[0], cmp);
            printf("  %-14s %s: %7.1f ns/ray (sum %ld)\n", set ? "vertex-aimed" : "random rays",
                   pr ? "d" : "f", t[2], sum);
        }
    }
    rtri_bvh_free_f(&bf);
    rtri_bvh_free_d(&bd);
    rtri_mesh_free(&m);
    free(vf);
    free(of);
    free(df);
    return 0;
}
