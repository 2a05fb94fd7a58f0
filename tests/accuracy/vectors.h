/* vectors.h - read and write checked-in exact test vectors (C99, no GMP).
   One case per line, every real in C99 hexadecimal floating point (%a), so
   nothing is lost:
     P FAMILY KIND RANGE_LIMITED  org(3) dir(3) v0(3) v1(3) v2(3) tmin tmax
       VERDICT HIT REPEATED VERTEX  t t_lo u v w margin_bary margin_edge
       margin_t cond_t
   P is f or d.  Lines starting with # are comments.  Written by
   tools/gen_vectors from exact.h; read by rtri_accuracy --vectors. */
#ifndef RTRI_ACC_VECTORS_H
#define RTRI_ACC_VECTORS_H
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "exact_case.h"
#include "families.h"

static inline void rtri_acc_vectors_write(FILE *f, int is_float, const rtri_acc_case *c, const rtri_exact *e)
{
    const double *v[5];
    int i, k;
    v[0] = c->ex.org; v[1] = c->ex.dir; v[2] = c->ex.v0; v[3] = c->ex.v1; v[4] = c->ex.v2;
    fprintf(f, "%c %d %d %d", is_float ? 'f' : 'd', c->family, c->kind, c->range_limited);
    for (i = 0; i < 5; i++)
        for (k = 0; k < 3; k++) fprintf(f, " %a", v[i][k]);
    fprintf(f, " %a %a %d %d %d %d %a %a %a %a %a %a %a %a %a\n", c->ex.tmin, c->ex.tmax, e->verdict,
            e->hit, e->repeated, e->vertex, e->t, e->t_lo, e->u, e->v, e->w, e->margin_bary,
            e->margin_edge, e->margin_t, e->cond_t);
}

typedef struct rtri_acc_vectors {
    FILE *f;
    const char *name;
    long line;
    int is_float;
    char error[256];
} rtri_acc_vectors;

static inline int rtri_acc_vectors_open(rtri_acc_vectors *v, const char *path)
{
    v->name = path;
    v->line = 0;
    v->is_float = 0;
    v->error[0] = 0;
    v->f = fopen(path, "r");
    if (!v->f) snprintf(v->error, sizeof v->error, "%s: cannot open", path);
    return v->f != NULL;
}

static inline void rtri_acc_vectors_close(rtri_acc_vectors *v)
{
    if (v->f) fclose(v->f);
    v->f = NULL;
}

/* parse one number: strtod reads hex floats, inf and nan */
static inline int rtri_acc__num(char **p, double *x)
{
    char *end;
    *x = strtod(*p, &end);
    if (end == *p) return 0;
    *p = end;
    return 1;
}
static inline int rtri_acc__int(char **p, int *x)
{
    char *end;
    long l = strtol(*p, &end, 10);
    if (end == *p || l < -1000 || l > 1000) return 0;
    *x = (int)l;
    *p = end;
    return 1;
}

/* next case: 1, or 0 at the end of the file (error[] set on a bad line) */
static inline int rtri_acc_vectors_next(rtri_acc_vectors *v, rtri_acc_case *c, rtri_exact *e)
{
    char buf[2048];
    while (fgets(buf, sizeof buf, v->f)) {
        char *p = buf;
        double *dst[5];
        int i, k, ok = 1;
        v->line++;
        while (*p == ' ' || *p == '\t') p++;
        if (*p == '#' || *p == '\n' || *p == 0) continue;
        if (!strchr(buf, '\n') && !feof(v->f)) {
            snprintf(v->error, sizeof v->error, "%s:%ld: line too long", v->name, v->line);
            return 0;
        }
        if (*p != 'f' && *p != 'd') ok = 0;
        v->is_float = *p == 'f';
        p++;
        dst[0] = c->ex.org; dst[1] = c->ex.dir; dst[2] = c->ex.v0; dst[3] = c->ex.v1; dst[4] = c->ex.v2;
        ok = ok && rtri_acc__int(&p, &c->family) && rtri_acc__int(&p, &c->kind) &&
             rtri_acc__int(&p, &c->range_limited);
        for (i = 0; i < 5 && ok; i++)
            for (k = 0; k < 3 && ok; k++) ok = rtri_acc__num(&p, &dst[i][k]);
        ok = ok && rtri_acc__num(&p, &c->ex.tmin) && rtri_acc__num(&p, &c->ex.tmax) &&
             rtri_acc__int(&p, &e->verdict) && rtri_acc__int(&p, &e->hit) &&
             rtri_acc__int(&p, &e->repeated) && rtri_acc__int(&p, &e->vertex) &&
             rtri_acc__num(&p, &e->t) && rtri_acc__num(&p, &e->t_lo) && rtri_acc__num(&p, &e->u) &&
             rtri_acc__num(&p, &e->v) && rtri_acc__num(&p, &e->w) &&
             rtri_acc__num(&p, &e->margin_bary) && rtri_acc__num(&p, &e->margin_edge) &&
             rtri_acc__num(&p, &e->margin_t) && rtri_acc__num(&p, &e->cond_t);
        if (!ok || c->family < 0 || c->family >= RTRI_FAM_COUNT || e->verdict < 0 ||
            e->verdict > RTRI_EX_OUTSIDE) {
            snprintf(v->error, sizeof v->error, "%s:%ld: malformed test vector", v->name, v->line);
            return 0;
        }
        return 1;
    }
    return 0;
}
#endif
