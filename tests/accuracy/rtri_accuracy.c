/* rtri_accuracy.c - accuracy of every rtri routine (and of the peers that are
   installed) against the exact answer, on every stress family of families.h,
   in float and double.  Prints the table, optionally writes it as Markdown,
   and fails (exit 1) when an rtri routine breaks the acceptance rules:
     - no robust false miss and no robust false hit on any family in double,
       on every family but grazing and near in float;
     - no non-finite t, u or v in any hit;
     - t backward-stable: |t - t_exact| <= 100 eps cond(t) on every hit
       (cases whose values are near over- or underflow excluded).
   The exact answers come from GMP (exact.h) when it was found, or from a
   checked-in vector file (--vectors FILE, written by tools/gen_vectors).

   rtri_accuracy [--cases N] [--seed S] [--vectors FILE] [--markdown FILE]
                 [--no-peers] [--verbose] [--verify] [--no-families]
                 [--leaks] [--mesh FILE]...
   --leaks: also the watertightness test of leaks.h (icospheres, a torus,
   and every --mesh FILE); --no-families: only that.  With --markdown, a
   mesh that cannot be loaded stops the run before the file is written.
   --verify (with --vectors, needs GMP): also re-solve every checked-in case
   with exact.h and check that the stored answer is the exact one. */
#include <float.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "rtri.h"
#include "rtri_test.h"
#include "families.h"
#include "peers.h"
#include "vectors.h"
#ifdef RTRI_ACC_HAVE_GMP
#include "exact.h"
#endif

#include "routines.h"
#ifndef RTRI_ACC_BUILD
#define RTRI_ACC_BUILD "unknown flags"
#endif
#include "leaks.h"

/* ---- statistics of one routine on one family ---- */
typedef struct {
    long cases, exact_hits, robust, fm_robust, fm_edge, fh_robust, fh_edge, nonfinite;
    long t_checked, t_unstable, uv_bad;
    long vertex_miss; /* exact vertex hits of axis rays (family edge) missed */
    double max_ulps, max_cond_ratio;
    double *ulps; /* for the median */
    long nulps, capulps;
    char first_fail[1200];
} acc_stats;

static acc_stats stats[MAX_ROUTINES][RTRI_FAM_COUNT];

static void push_ulps(acc_stats *s, double x)
{
    if (s->nulps == s->capulps) {
        long nc = s->capulps ? 2 * s->capulps : 1024;
        double *p = (double *)realloc(s->ulps, (size_t)nc * sizeof *p);
        if (!p) { fprintf(stderr, "out of memory\n"); exit(2); }
        s->ulps = p;
        s->capulps = nc;
    }
    s->ulps[s->nulps++] = x;
}

static int cmp_double(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return x < y ? -1 : x > y;
}
static double median(acc_stats *s)
{
    if (!s->nulps) return 0;
    qsort(s->ulps, (size_t)s->nulps, sizeof(double), cmp_double);
    return s->ulps[s->nulps / 2];
}

static void describe_case(char *buf, size_t n, const rtri_acc_case *c, const rtri_exact *e,
                          int got, const double out[3])
{
    const rtri_exact_case *x = &c->ex;
    snprintf(buf, n,
             "%s/%s: org (%a, %a, %a) dir (%a, %a, %a) v0 (%a, %a, %a) v1 (%a, %a, %a) "
             "v2 (%a, %a, %a) tmin %a tmax %a | exact %s hit %d t %.17g u %.17g v %.17g "
             "margin_edge %.3g margin_t %.3g | got hit %d t %.17g u %.9g v %.9g",
             rtri_acc_family_name(c->family), rtri_acc_kind_name(c->family, c->kind), x->org[0],
             x->org[1], x->org[2], x->dir[0], x->dir[1], x->dir[2], x->v0[0], x->v0[1], x->v0[2],
             x->v1[0], x->v1[1], x->v1[2], x->v2[0], x->v2[1], x->v2[2], x->tmin, x->tmax,
             rtri_exact_verdict_name(e->verdict), e->hit, e->t, e->u, e->v, e->margin_edge,
             e->margin_t, got, got ? out[0] : 0.0, got ? out[1] : 0.0, got ? out[2] : 0.0);
}

/* bitwise-equal doubles, NaN equal to NaN */
static inline int same(double a, double b) { return a == b ? (a != 0 || signbit(a) == signbit(b)) : (a != a && b != b); }

/* is a float-or-double value finite (NaN-safe) */
static int finite_d(double x) { return fabs(x) <= DBL_MAX; }

static void score(int ri, const rtri_acc_case *c, const rtri_exact *e)
{
    const acc_routine *r = &routines[ri];
    acc_stats *s = &stats[ri][c->family];
    double out[3] = {0, 0, 0}, u = r->is_float ? FLT_EPSILON * 0.5 : DBL_EPSILON * 0.5;
    int got = r->fn(&c->ex, out);
    /* near over/underflow the inputs carry no relative precision (subnormals
       have a few bits, products flush to zero or overflow): never robust */
    int robust = !c->range_limited && rtri_exact_robust(e, u);
    const char *fail = NULL;
    s->cases++;
    s->exact_hits += e->hit;
    s->robust += robust;
    if (got) {
        if (!finite_d(out[0]) || (r->has_uv && (!finite_d(out[1]) || !finite_d(out[2])))) {
            s->nonfinite++;
            fail = "non-finite hit";
        } else if (r->has_uv) {
            /* the contract: u >= 0, v >= 0, u + v <= 1 to rounding; u and v are each
               rounded at most twice (float watertight: in double, then to float) and
               their sum once here: (1 + u)^3 < 1 + 4u */
            if (!(out[1] >= 0 && out[2] >= 0 && out[1] + out[2] <= 1 + 4 * u)) s->uv_bad++;
        }
    }
    if (got && !e->hit) {
        if (robust) { s->fh_robust++; if (!fail) fail = "robust false hit"; }
        else s->fh_edge++;
    }
    if (!got && e->hit && c->family == RTRI_FAM_EDGE && c->kind == 2) s->vertex_miss++;
    if (!got && e->hit) {
        if (robust) { s->fm_robust++; if (!fail) fail = "robust false miss"; }
        else s->fm_edge++;
    }
    if (got && finite_d(out[0]) && !c->range_limited &&
        (e->verdict == RTRI_EX_INSIDE || e->verdict == RTRI_EX_EDGE || e->verdict == RTRI_EX_OUTSIDE)) {
        /* t_exact = e->t + e->t_lo: the difference is exact when close (Sterbenz) */
        double err = fabs((out[0] - e->t) - e->t_lo);
        double ulp = e->t != 0 ? ldexp(1.0, ilogb(e->t) - (r->is_float ? 23 : 52))
                               : ldexp(1.0, r->is_float ? -149 : -1074) /* smallest subnormal */;
        double eps = 2 * u, ratio = e->cond_t > 0 ? err / (eps * e->cond_t) : (err > 0 ? HUGE_VAL : 0);
        s->t_checked++;
        if (err / ulp > s->max_ulps) s->max_ulps = err / ulp;
        if (ratio > s->max_cond_ratio) s->max_cond_ratio = ratio;
        push_ulps(s, err / ulp);
        if (ratio > 100) {
            s->t_unstable++;
            if (!fail) fail = "t not backward-stable";
        }
    }
    if (fail && !s->first_fail[0]) {
        char buf[1100];
        describe_case(buf, sizeof buf, c, e, got, out);
        snprintf(s->first_fail, sizeof s->first_fail, "%s: %s", fail, buf);
    }
}

static int excused(const acc_routine *r, int fam)
{
    /* float on grazing and near: reported, not required (issue 3) */
    return r->is_float && (fam == RTRI_FAM_GRAZING || fam == RTRI_FAM_NEAR);
}

static void write_table(FILE *f, int markdown, int is_float)
{
    int ri, fam;
    if (markdown) {
        fprintf(f, "\n### %s\n\n", is_float ? "float" : "double");
        fprintf(f, "| routine | family | cases | exact hits | robust | false miss robust | "
                   "false miss near edge | false hit robust | false hit near edge | non-finite | "
                   "u, v outside | t median ulp | t max ulp | max err/(eps cond) | axis-through-vertex misses |\n");
        fprintf(f, "|---|---|--:|--:|--:|--:|--:|--:|--:|--:|--:|--:|--:|--:|--:|\n");
    } else {
        fprintf(f, "\n%-18s %-10s %7s %6s %6s %6s %6s %6s %6s %6s %5s %9s %9s %9s\n",
                is_float ? "FLOAT" : "DOUBLE", "family", "cases", "hits", "robust", "FMrob", "FMedge",
                "FHrob", "FHedge", "nonfin", "uvbad", "t med ulp", "t max ulp", "err/cond");
    }
    for (ri = 0; ri < nroutines; ri++) {
        if (routines[ri].is_float != is_float) continue;
        for (fam = 0; fam < RTRI_FAM_COUNT; fam++) {
            acc_stats *s = &stats[ri][fam];
            double med = median(s);
            if (!s->cases) continue;
            if (markdown)
                fprintf(f, "| %s | %s%s | %ld | %ld | %ld | %s%ld%s | %ld | %s%ld%s | %ld | %ld | %ld | %.3g | %.3g | %.3g | %ld |\n",
                        routines[ri].name, rtri_acc_family_name(fam), excused(&routines[ri], fam) ? " (reported)" : "",
                        s->cases, s->exact_hits, s->robust, s->fm_robust ? "**" : "", s->fm_robust,
                        s->fm_robust ? "**" : "", s->fm_edge, s->fh_robust ? "**" : "", s->fh_robust,
                        s->fh_robust ? "**" : "", s->fh_edge, s->nonfinite, s->uv_bad, med, s->max_ulps,
                        s->max_cond_ratio, s->vertex_miss);
            else
                fprintf(f, "%-18s %-10s %7ld %6ld %6ld %6ld %6ld %6ld %6ld %6ld %5ld %9.3g %9.3g %9.3g\n",
                        routines[ri].name, rtri_acc_family_name(fam), s->cases, s->exact_hits, s->robust,
                        s->fm_robust, s->fm_edge, s->fh_robust, s->fh_edge, s->nonfinite, s->uv_bad,
                        med, s->max_ulps, s->max_cond_ratio);
        }
    }
}


/* Known failures of include/rtri.h, found by this suite and reported to the
   owner of the header (see the issue 3 report).  A listed check that fails
   prints "KNOWN FAILURE" with the first failing case and does not fail the
   run; every other failing check does.  Remove an entry once it is fixed. */
static const struct {
    const char *routine;
    int family; /* -1: every family */
    const char *check;
    const char *why;
} known_failures[] = {
    /* fixed in include/rtri.h c9d0ba9 (were: rtri_watertight_f sliver "robust false miss",
       the t error bound rejected hits on needles; rtri_watertight_d sliver "t stability",
       t lost up to 1e6 ulps on needles) */
    /* fixed in include/rtri.h (Moller-Trumbore reports t of the plane through v0 on the
       hit path): rtri_moller_f/_d "t stability", up to 312 (float) and 2210 (double)
       eps cond(t) in the long run */
    {NULL, 0, NULL, NULL} /* end */
};

static int is_known(const acc_routine *r, int fam, const char *check)
{
    size_t i;
    for (i = 0; known_failures[i].routine; i++)
        if (!strcmp(known_failures[i].routine, r->name) &&
            (known_failures[i].family == fam || known_failures[i].family < 0) &&
            !strcmp(known_failures[i].check, check))
            return (int)i + 1;
    return 0;
}

#define ACC_CHECK(r, fam, check, cond, ...)                                                     \
    do {                                                                                        \
        int kn_ = is_known(r, fam, check);                                                      \
        if (kn_ && !(cond)) {                                                                   \
            const char *why_ = known_failures[kn_ - 1].why;                                     \
            /* (the table may hold only its end marker: never NULL for %s) */                   \
            printf("KNOWN FAILURE %s %s %s (%s): ", (r)->name, rtri_acc_family_name(fam), check, \
                   why_ ? why_ : "");                                                           \
            printf(__VA_ARGS__);                                                                \
            printf("\n");                                                                       \
            n_known++;                                                                          \
            known_seen[kn_ - 1]++;                                                              \
        } else {                                                                                \
            CHECK(cond, "%s %s %s: ", (r)->name, rtri_acc_family_name(fam), check);             \
            if (!(cond)) { printf("    "); printf(__VA_ARGS__); printf("\n"); }                 \
        }                                                                                       \
    } while (0)

static long n_known, known_seen[16];

static void cpu_name(char *buf, size_t n)
{
    FILE *f = fopen("/proc/cpuinfo", "r");
    char line[512];
    snprintf(buf, n, "unknown CPU");
    if (!f) return;
    while (fgets(line, sizeof line, f))
        if (!strncmp(line, "model name", 10) && strchr(line, ':')) {
            char *p = strchr(line, ':') + 1, *q;
            while (*p == ' ') p++;
            if ((q = strchr(p, '\n'))) *q = 0;
            snprintf(buf, n, "%s", p);
            break;
        }
    fclose(f);
}

static void rtri_acc_markdown_header(FILE *f, int argc, char **argv, long ncases,
                                     unsigned long long seed, const char *vectors)
{
    char cpu[256];
    int a;
    cpu_name(cpu, sizeof cpu);
    fprintf(f, "# rtri accuracy table\n\n");
    fprintf(f, "Generated by `");
    for (a = 0; a < argc; a++) {
        const char *w = argv[a], *slash = a ? NULL : strrchr(w, '/');
        fprintf(f, "%s%s", a ? " " : "", slash ? slash + 1 : w); /* program name without its folder */
    }
    fprintf(f, "` (tests/accuracy/rtri_accuracy.c); do not edit by hand.\n\n");
    fprintf(f, "- machine: %s; compiler: %s\n", cpu,
#if defined(__clang__)
            "clang " __clang_version__
#elif defined(__GNUC__)
            "gcc " __VERSION__
#else
            "unknown"
#endif
    );
    fprintf(f, "- build: %s; rtri %d.%d.%d; peers:", RTRI_ACC_BUILD, RTRI_VERSION_MAJOR, RTRI_VERSION_MINOR,
            RTRI_VERSION_PATCH);
#ifdef RTRI_ACC_HAVE_GLM
    fprintf(f, " %s,", acc_glm_version());
#endif
#ifdef RTRI_ACC_HAVE_CGLM
    fprintf(f, " %s,", acc_cglm_version());
#endif
#ifdef RTRI_ACC_HAVE_EMBREE
    fprintf(f, " %s,", acc_embree_version());
#endif
    fprintf(f, " (those installed)\n");
    if (vectors)
        fprintf(f, "- exact answers: checked-in vectors `%s`\n", vectors);
    else
        fprintf(f, "- exact answers: GMP rationals (tests/accuracy/exact.h); %ld cases per family "
                   "and precision, seed %llu (tests/accuracy/families.h)\n", ncases, seed);
    fprintf(f, "- **robust** case: the exact verdict survives every perturbation of %g unit roundoffs "
               "u of the problem size S (the largest distance from the ray origin to a vertex).  "
               "Seen along the ray (everything projected on the plane perpendicular to dir), the ray "
               "is farther than %g u S from every edge line, and the interval ends org + tmin dir, "
               "org + tmax dir are farther than %g u S from the plane: moving the origin or a vertex "
               "by less cannot change the answer.  Invalid input and repeated vertices are robust "
               "misses; exactly-on-edge, parallel and collinear cases are never robust.  A false "
               "answer on a robust case is a bug; other false answers are *near edge* (within "
               "rounding: lower is better).  Cases near over/underflow (family degenerate, kinds "
               "subnormal, near max, extreme dir) are never robust: only finiteness is required "
               "there.\n",
            RTRI_EXACT_K, RTRI_EXACT_K, RTRI_EXACT_K);
    fprintf(f, "- axis-through-vertex misses: rays along a coordinate axis whose line passes exactly "
               "through a vertex (family edge); every step of the watertight test is exact there, so "
               "rtri_watertight must report them (edges and vertices are hits).\n");
    fprintf(f, "- u, v outside: hits with u < 0, v < 0 or u + v > 1 + 4u (the contract allows one "
               "rounding; cglm reports no u, v).\n");
    fprintf(f, "- t error: |t - t_exact| in ulps of t_exact (median and max over hits where the "
               "line meets the plane), and the largest |t - t_exact| / (eps cond(t)), cond(t) the "
               "condition number of t under componentwise relative perturbations of every input; "
               "rtri must stay <= 100.\n");
    fprintf(f, "- acceptance (rtri only, tests fail otherwise): no robust false miss or hit on any "
               "family in double and on every family but grazing and near in float (marked "
               "\"reported\"), no non-finite hit, t error <= 100 eps cond(t).\n");
    fprintf(f, "- peers are called as documented and not corrected: GLM's intersectRayTriangle "
               "has no ray interval (hits behind the origin are false hits), cglm's "
               "glm_ray_triangle has an absolute epsilon 1e-6 on the determinant and on t, "
               "Embree runs rtcIntersect1 on a one-triangle scene (float only).\n");
}

#ifdef RTRI_ACC_HAVE_GMP
/* exact.h checked on cases whose answers are known by hand: the unit right
   triangle (0,0,0) (1,0,0) (0,1,0), rays along +z (or tilted) */
static void exact_self_test(void)
{
    static const struct {
        double ox, oy, oz, dx, dy, dz, tmin, tmax;
        int verdict, hit, vertex;
        double t, u, v;
    } k[] = {
        /* inside: P = (0.25, 0.25, 0) at t = 1/2 */
        {0.25, 0.25, -1, 0, 0, 2, 0, HUGE_VAL, RTRI_EX_INSIDE, 1, 0, 0.5, 0.25, 0.25},
        /* t = 1/3 exactly: its correct rounding is the IEEE quotient 1.0 / 3.0 */
        {0.25, 0.25, -1, 0, 0, 3, 0, HUGE_VAL, RTRI_EX_INSIDE, 1, 0, 1.0 / 3.0, 0.25, 0.25},
        /* on the hypotenuse u + v = 1 */
        {0.5, 0.5, -1, 0, 0, 1, 0, HUGE_VAL, RTRI_EX_EDGE, 1, 0, 1, 0.5, 0.5},
        /* on the vertex v1 */
        {1, 0, -1, 0, 0, 1, 0, HUGE_VAL, RTRI_EX_EDGE, 1, 1, 1, 1, 0},
        /* outside, beyond the hypotenuse */
        {0.75, 0.5, -1, 0, 0, 1, 0, HUGE_VAL, RTRI_EX_OUTSIDE, 0, 0, 1, 0.75, 0.5},
        /* inside but behind the origin: t = -1 */
        {0.25, 0.25, 1, 0, 0, 1, 0, HUGE_VAL, RTRI_EX_INSIDE, 0, 0, -1, 0.25, 0.25},
        /* inside, t = 1 but the interval ends exactly at 1 (open) */
        {0.25, 0.25, -1, 0, 0, 1, 0, 1, RTRI_EX_INSIDE, 0, 0, 1, 0.25, 0.25},
        /* tilted: org (0, 0, -1), dir (0.25, 0.5, 1): P = (0.25, 0.5, 0) at t = 1 */
        {0, 0, -1, 0.25, 0.5, 1, 0, HUGE_VAL, RTRI_EX_INSIDE, 1, 0, 1, 0.25, 0.5},
        /* parallel to the plane, in it */
        {-1, 0.25, 0, 1, 0, 0, 0, HUGE_VAL, RTRI_EX_PARALLEL, 0, 0, 0, 0, 0},
        /* zero direction */
        {0.25, 0.25, -1, 0, 0, 0, 0, HUGE_VAL, RTRI_EX_INVALID, 0, 0, 0, 0, 0},
    };
    size_t i;
    for (i = 0; i < sizeof k / sizeof k[0]; i++) {
        rtri_exact_case c = {{0, 0, 0}, {0, 0, 0}, {0, 0, 0}, {1, 0, 0}, {0, 1, 0}, 0, 0};
        rtri_exact e;
        c.org[0] = k[i].ox; c.org[1] = k[i].oy; c.org[2] = k[i].oz;
        c.dir[0] = k[i].dx; c.dir[1] = k[i].dy; c.dir[2] = k[i].dz;
        c.tmin = k[i].tmin; c.tmax = k[i].tmax;
        rtri_exact_solve(&c, &e);
        CHECK(e.verdict == k[i].verdict && e.hit == k[i].hit && e.vertex == k[i].vertex,
              "exact.h self test %d: verdict %s hit %d vertex %d", (int)i,
              rtri_exact_verdict_name(e.verdict), e.hit, e.vertex);
        if (k[i].verdict >= RTRI_EX_INSIDE)
            CHECK(e.t == k[i].t && e.u == k[i].u && e.v == k[i].v,
                  "exact.h self test %d: t %a u %a v %a", (int)i, e.t, e.u, e.v);
    }
    {
        /* 1/3 - fl(1/3) = 1/(3 2^54) exactly (fl(1/3) = (2^54 - 1)/(3 2^54)), so t_lo is
           the double nearest 2^-54 / 3 */
        rtri_exact_case c = {{0.25, 0.25, -1}, {0, 0, 3}, {0, 0, 0}, {1, 0, 0}, {0, 1, 0}, 0, HUGE_VAL};
        rtri_exact e;
        rtri_exact_solve(&c, &e);
        CHECK(e.t_lo == ldexp(1.0 / 3.0, -54), "exact.h self test: t_lo %a", e.t_lo);
        /* the margins of the first case: seen along z the triangle is itself; the
           nearest edges are x = 0 and y = 0 at 0.25; S = |(0.75, -0.25, 1)| */
        c.dir[2] = 2;
        rtri_exact_solve(&c, &e);
        CHECK(fabs(e.margin_edge - 0.25 / sqrt(0.5625 + 0.0625 + 1)) < 1e-12 &&
                  fabs(e.margin_t - 1 / sqrt(0.5625 + 0.0625 + 1)) < 1e-12 && e.margin_bary == 0.25,
              "exact.h self test: margins %g %g %g", e.margin_edge, e.margin_t, e.margin_bary);
    }
}
#endif

int main(int argc, char **argv)
{
    long ncases = 5000;
    unsigned long long seed = 1;
    const char *vectors = NULL, *markdown = NULL;
    int peers = 1, verbose = 0, verify = 0, families = 1, leaks = 0, a, pf, fam, ri;
    const char *meshes[16];
    int nmeshes = 0, mesh_failures = 0;
    for (a = 1; a < argc; a++) {
        if (!strcmp(argv[a], "--cases") && a + 1 < argc) ncases = atol(argv[++a]);
        else if (!strcmp(argv[a], "--seed") && a + 1 < argc) seed = strtoull(argv[++a], NULL, 0);
        else if (!strcmp(argv[a], "--vectors") && a + 1 < argc) vectors = argv[++a];
        else if (!strcmp(argv[a], "--markdown") && a + 1 < argc) markdown = argv[++a];
        else if (!strcmp(argv[a], "--no-peers")) peers = 0;
        else if (!strcmp(argv[a], "--verbose")) verbose = 1;
        else if (!strcmp(argv[a], "--verify")) verify = 1;
        else if (!strcmp(argv[a], "--no-families")) families = 0;
        else if (!strcmp(argv[a], "--leaks")) leaks = 1;
        else if (!strcmp(argv[a], "--mesh") && a + 1 < argc && nmeshes < 16) meshes[nmeshes++] = argv[++a];
        else {
            fprintf(stderr, "usage: %s [--cases N] [--seed S] [--vectors FILE] [--markdown FILE] [--no-peers] [--verbose] [--verify] [--no-families] [--leaks] [--mesh FILE]...\n", argv[0]);
            return 2;
        }
    }
#ifndef RTRI_ACC_HAVE_GMP
    (void)verify;
    if (!vectors && families) {
        fprintf(stderr, "rtri_accuracy: built without GMP: pass --vectors FILE (tests/accuracy/vectors.txt)\n");
        return 2;
    }
#endif
    add_routine("rtri_moller_f", 1, 1, 1, acc_moller_f);
    add_routine("rtri_plane_f", 1, 1, 1, acc_plane_f);
    add_routine("rtri_watertight_f", 1, 1, 1, acc_watertight_f);
    add_routine("rtri_moller_d", 0, 1, 1, acc_moller_d);
    add_routine("rtri_plane_d", 0, 1, 1, acc_plane_d);
    add_routine("rtri_watertight_d", 0, 1, 1, acc_watertight_d);
    if (peers) {
#ifdef RTRI_ACC_HAVE_GLM
        add_routine("glm (float)", 1, 0, 1, acc_glm_f);
        add_routine("glm (double)", 0, 0, 1, acc_glm_d);
#endif
#ifdef RTRI_ACC_HAVE_CGLM
        add_routine("cglm", 1, 0, 0, acc_cglm);
#endif
#ifdef RTRI_ACC_HAVE_EMBREE
        add_routine("embree", 1, 0, 1, acc_embree_default);
        add_routine("embree robust", 1, 0, 1, acc_embree_robust);
#endif
    }

    if (!families) {
    } else if (vectors) {
        rtri_acc_vectors vf;
        rtri_acc_case c;
        rtri_exact e;
        if (!rtri_acc_vectors_open(&vf, vectors)) {
            fprintf(stderr, "rtri_accuracy: %s\n", vf.error);
            return 2;
        }
        while (rtri_acc_vectors_next(&vf, &c, &e)) {
#ifdef RTRI_ACC_HAVE_GMP
            if (verify) { /* the checked-in answer is the exact one */
                rtri_exact x;
                rtri_exact_solve(&c.ex, &x);
                CHECK(x.verdict == e.verdict && x.hit == e.hit && x.repeated == e.repeated &&
                          x.vertex == e.vertex && same(x.t, e.t) && same(x.t_lo, e.t_lo) &&
                          same(x.u, e.u) && same(x.v, e.v),
                      "%s:%ld: checked-in answer differs from exact.h (%s %d t %a / %s %d t %a)",
                      vectors, vf.line, rtri_exact_verdict_name(e.verdict), e.hit, e.t,
                      rtri_exact_verdict_name(x.verdict), x.hit, x.t);
            }
#endif
            for (ri = 0; ri < nroutines; ri++)
                if (routines[ri].is_float == vf.is_float) score(ri, &c, &e);
        }
        if (vf.error[0]) {
            fprintf(stderr, "rtri_accuracy: %s\n", vf.error);
            return 2;
        }
        rtri_acc_vectors_close(&vf);
    } else {
#ifdef RTRI_ACC_HAVE_GMP
        long i;
        exact_self_test();
        for (pf = 1; pf >= 0; pf--)
            for (fam = 0; fam < RTRI_FAM_COUNT; fam++)
                for (i = 0; i < ncases; i++) {
                    rtri_acc_case c;
                    rtri_exact e;
                    rtri_acc_family_case(fam, pf, seed, (unsigned long long)i, &c);
                    rtri_exact_solve(&c.ex, &e);
                    for (ri = 0; ri < nroutines; ri++)
                        if (routines[ri].is_float == pf) score(ri, &c, &e);
                }
#endif
    }

    if (families) for (pf = 1; pf >= 0; pf--) write_table(stdout, 0, pf);
    printf("\n");
    if (leaks) {
        int li;
        mesh_failures = acc_leaks_run(meshes, nmeshes, seed);
        CHECK(mesh_failures == 0, "%d meshes could not be loaded or generated", mesh_failures);
        acc_leaks_table(stdout, 0);
        for (li = 0; li < n_leak_rows; li++)
            for (ri = 0; ri < nroutines; ri++)
                if (routines[ri].is_float == leak_rows[li].is_float && !strncmp(routines[ri].name, "rtri_watertight", 15))
                    CHECK(leak_rows[li].leaks[ri] == 0, "%s leaks %ld rays on %s (%s)", routines[ri].name,
                          leak_rows[li].leaks[ri], leak_rows[li].mesh, leak_rows[li].is_float ? "float" : "double");
    }
    /* acceptance: rtri routines only */
    for (ri = 0; ri < nroutines; ri++) {
        const acc_routine *r = &routines[ri];
        for (fam = 0; fam < RTRI_FAM_COUNT; fam++) {
            acc_stats *s = &stats[ri][fam];
            if (!s->cases) continue;
            if (!r->is_rtri) {
                if (verbose && s->first_fail[0]) printf("peer %s: first %s\n", r->name, s->first_fail);
                continue;
            }
            ACC_CHECK(r, fam, "non-finite", s->nonfinite == 0, "%ld non-finite hits; %s", s->nonfinite, s->first_fail);
            ACC_CHECK(r, fam, "t stability", s->t_unstable == 0, "%ld hits with t error > 100 eps cond(t); %s", s->t_unstable, s->first_fail);
            ACC_CHECK(r, fam, "u v range", s->uv_bad == 0, "%ld hits with u < 0, v < 0 or u + v > 1 + 4u", s->uv_bad);
            if (!strncmp(r->name, "rtri_watertight", 15))
                ACC_CHECK(r, fam, "axis ray through vertex", s->vertex_miss == 0,
                          "%ld rays along an axis exactly through a vertex missed (every step of the "
                          "watertight test is exact there, and edges and vertices are hits)", s->vertex_miss);
            if (excused(r, fam)) {
                if (s->fm_robust || s->fh_robust)
                    printf("reported (not required): %s %s: %ld robust false misses, %ld robust false hits\n",
                           r->name, rtri_acc_family_name(fam), s->fm_robust, s->fh_robust);
                continue;
            }
            ACC_CHECK(r, fam, "robust false miss", s->fm_robust == 0, "%ld robust false misses; %s", s->fm_robust, s->first_fail);
            ACC_CHECK(r, fam, "robust false hit", s->fh_robust == 0, "%ld robust false hits; %s", s->fh_robust, s->first_fail);
        }
    }
    if (markdown && mesh_failures) {
        /* a table with rows missing would read as complete */
        fprintf(stderr, "rtri_accuracy: NOT writing %s: %d of its meshes could not be loaded (see above), "
                        "so rows would be missing\n", markdown, mesh_failures);
        return 2;
    }
    if (markdown) {
        FILE *f = fopen(markdown, "w");
        if (!f) { fprintf(stderr, "cannot write %s\n", markdown); return 2; }
        rtri_acc_markdown_header(f, argc, argv, ncases, seed, vectors);
        if (families) for (pf = 1; pf >= 0; pf--) write_table(f, 1, pf);
        if (leaks) acc_leaks_table(f, 1);
        fprintf(f, "\n### Known failures of include/rtri.h (listed in rtri_accuracy.c)\n\n");
        if (!known_failures[0].routine) fprintf(f, "None at the time of writing.\n");
        for (a = 0; known_failures[a].routine; a++)
            fprintf(f, "- %s, family %s, check \"%s\" (%s): %s\n", known_failures[a].routine,
                    known_failures[a].family < 0 ? "any" : rtri_acc_family_name(known_failures[a].family),
                    known_failures[a].check,
                    known_seen[a] ? "seen in this run" : "not seen in this run", known_failures[a].why);
        fclose(f);
        printf("wrote %s\n", markdown);
    }
    for (ri = 0; ri < nroutines; ri++)
        for (fam = 0; fam < RTRI_FAM_COUNT; fam++) free(stats[ri][fam].ulps);
#ifdef RTRI_ACC_HAVE_EMBREE
    acc_embree_shutdown();
#endif
    if (n_known) printf("%ld known failures of include/rtri.h (see above)\n", n_known);
    return rtri_test_summary("rtri_accuracy");
}
