/* bench_exact.c - ns per call of the exact predicates and the axis
   crossing, by path (not a test: timings vary with the machine).
   Build: cc -O2 -isystem include tests/exact/bench_exact.c -lm
   Each case set is precomputed; the loop sums the signs so nothing is
   optimized away.  Which path a set exercises is by construction: random
   points (fast path), exactly degenerate lattice points (exact, the
   differences exact), nearly degenerate rounded points off a lattice
   (exact, the full monomial expansion), 1e-300 beside 1e300 (wide). */
#include <rtri.h>

#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <time.h>

#include "bench_util.h"

#define N 4096

static double v[N][12], w[N][6];

static void fill(int kind)
{
    int i, k;
    for (i = 0; i < N; i++) {
        double *p = v[i];
        if (kind == 0) {
            for (k = 0; k < 12; k++) p[k] = 2 * unif() - 1;
        } else if (kind == 1) { /* lattice: d = a + 3 (b - a) - 2 (c - a), c on line ab in 2D */
            for (k = 0; k < 9; k++) p[k] = (double)(int)(unif() * 2000 - 1000);
            for (k = 0; k < 3; k++) p[9 + k] = p[k] + 3 * (p[3 + k] - p[k]) - 2 * (p[6 + k] - p[k]);
        } else if (kind == 2) { /* the same at a non-integer scale, then 0.1 offset: inexact differences */
            for (k = 0; k < 9; k++) p[k] = (double)(int)(unif() * 2000 - 1000) + 0.1;
            for (k = 0; k < 3; k++) p[9 + k] = p[k] + 3 * (p[3 + k] - p[k]) - 2 * (p[6 + k] - p[k]);
        } else { /* wide: a coordinate 1e-300, the rest lattice * 1e300 */
            for (k = 0; k < 9; k++) p[k] = (double)(int)(unif() * 2000 - 1000) * 1e300 / 1024;
            for (k = 0; k < 3; k++) p[9 + k] = 0;
            for (k = 0; k < 3; k++) p[k] = 0;
            p[0] = 1e-300;
        }
    }
}

int main(void)
{
    const char *name[4] = {"random (fast path)", "degenerate lattice (exact, exact differences)",
                           "lattice + 0.1 (exact, monomials)", "1e-300 beside 1e300 (wide)"};
    int kind, rep, i;
    long sum = 0;
    for (kind = 0; kind < 4; kind++) {
        double t0, t2, t3;
        int reps = kind == 3 ? 5 : 200;
        fill(kind);
        for (i = 0; i < N; i++) {
            int k;
            for (k = 0; k < 6; k++) w[i][k] = v[i][k];
            if (kind == 1 || kind == 2) { /* c = a + 2 (b - a): collinear */
                w[i][4] = w[i][0] + 2 * (w[i][2] - w[i][0]);
                w[i][5] = w[i][1] + 2 * (w[i][3] - w[i][1]);
            } else if (kind == 3) { /* (1e-300, 0), (1e300, 1e-300 k), (0, 1e300)... */
                w[i][0] = 1e-300; w[i][1] = 0;
                w[i][2] = 1e300; w[i][3] = 1e-300 * (i % 3);
                w[i][4] = 1e300; w[i][5] = 0;
            }
        }
        t0 = now();
        for (rep = 0; rep < reps; rep++)
            for (i = 0; i < N; i++) sum += rtri__orient2d(w[i][0], w[i][1], w[i][2], w[i][3], w[i][4], w[i][5]);
        t2 = now();
        for (rep = 0; rep < reps; rep++)
            for (i = 0; i < N; i++) sum += rtri__orient3d(v[i], v[i] + 3, v[i] + 6, v[i] + 9);
        t3 = now();
        printf("%-48s orient2d %8.1f ns   orient3d %8.1f ns\n", name[kind],
               (t2 - t0) / (reps * (double)N) * 1e9, (t3 - t2) / (reps * (double)N) * 1e9);
    }
    /* the axis crossing on random triangles and points near them */
    {
        double t0, t1;
        int reps = 200;
        fill(0);
        t0 = now();
        for (rep = 0; rep < reps; rep++)
            for (i = 0; i < N; i++) sum += rtri__cross_axis_d(v[i] + 9, rep % 3, v[i], v[i] + 3, v[i] + 6);
        t1 = now();
        printf("%-48s %8.1f ns\n", "rtri__cross_axis_d, random (bbox + fast paths)",
               (t1 - t0) / (reps * (double)N) * 1e9);
        fill(1);
        for (i = 0; i < N; i++) { /* p exactly below vertex a: a tie on two edges */
            v[i][9] = v[i][0];
            v[i][10] = v[i][1];
            v[i][11] = -5000;
        }
        t0 = now();
        for (rep = 0; rep < reps; rep++)
            for (i = 0; i < N; i++) sum += rtri__cross_axis_d(v[i] + 9, 2, v[i], v[i] + 3, v[i] + 6);
        t1 = now();
        printf("%-48s %8.1f ns\n", "rtri__cross_axis_d, ray through a vertex (ties)",
               (t1 - t0) / (reps * (double)N) * 1e9);
    }
    printf("(checksum %ld)\n", sum);
    return 0;
}
