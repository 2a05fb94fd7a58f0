/* gen_vectors.c - writes the checked-in exact test vectors of the accuracy
   suite (tests/accuracy/vectors.txt), so that the suite runs without GMP.
   Needs GMP and MPFR.  Build: the target rtri_gen_vectors (tests/accuracy).
     rtri_gen_vectors [--cases N] [--seed S] > tests/accuracy/vectors.txt
   N cases (default 32) of every family of tests/accuracy/families.h, float
   then double, each solved exactly by tests/accuracy/exact.h. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "exact.h"
#include "families.h"
#include "vectors.h"

int main(int argc, char **argv)
{
    long n = 32, i;
    unsigned long long seed = 1;
    int a, pf, fam;
    for (a = 1; a < argc; a++) {
        if (!strcmp(argv[a], "--cases") && a + 1 < argc) n = atol(argv[++a]);
        else if (!strcmp(argv[a], "--seed") && a + 1 < argc) seed = strtoull(argv[++a], NULL, 0);
        else {
            fprintf(stderr, "usage: %s [--cases N] [--seed S] > vectors.txt\n", argv[0]);
            return 2;
        }
    }
    printf("# rtri exact test vectors: written by tools/gen_vectors.c (rtri_gen_vectors --cases %ld --seed %llu)\n", n, seed);
    printf("# format: see tests/accuracy/vectors.h; exact answers from tests/accuracy/exact.h (GMP)\n");
    for (pf = 1; pf >= 0; pf--)
        for (fam = 0; fam < RTRI_FAM_COUNT; fam++)
            for (i = 0; i < n; i++) {
                rtri_acc_case c;
                rtri_exact e;
                rtri_acc_family_case(fam, pf, seed, (unsigned long long)i, &c);
                rtri_exact_solve(&c.ex, &e);
                rtri_acc_vectors_write(stdout, pf, &c, &e);
            }
    return ferror(stdout) ? 1 : 0;
}
