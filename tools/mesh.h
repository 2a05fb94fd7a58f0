/* tools/mesh.h - triangle mesh loader for rtri's tests, bench and examples.
   Not part of the library (include/rtri.h does not use it).  C99 and C++.

   Reads
     OBJ: "v x y z [w]" records (extra numbers such as vertex colours are
          ignored), "f" records whose corners are a, a/b, a//c or a/b/c with
          1-based or negative (relative) indices; polygons are fanned into
          triangles (0,1,2), (0,2,3), ...  vt and vn indices are checked for
          range but not kept.  Every other record (vt, vn, g, o, s, usemtl,
          mtllib, l, p, comments) is skipped, and so is a trailing "# ..." on
          an f line.  Indices must refer to records that appear earlier in
          the file.
     PLY: "format ascii 1.0", "binary_little_endian 1.0" and
          "binary_big_endian 1.0"; element "vertex" with x, y, z of any
          scalar type plus any other properties; element "face" with a list
          property named vertex_indices or vertex_index (count type any
          integer type, index type any integer type); other elements and
          properties are skipped.  Polygons are fanned.

   Result: pos holds 3 doubles (x, y, z) per vertex, tri holds 3 vertex
   indices per triangle.  Every index is checked against nverts.  Non-finite
   coordinates, missing or non-numeric fields, faces with fewer than three
   corners, out-of-range indices and truncated files are errors.

   API
     rtri_mesh m;
     if (!rtri_mesh_load(&m, "spot.obj")) { fprintf(stderr, "%s\n", m.error); }
     ... m.pos, m.nverts, m.tri, m.ntris ...
     rtri_mesh_free(&m);
   rtri_mesh_load_memory(&m, data, size, name) parses a buffer (name is used
   in messages).  The format: PLY when name ends in ".ply" (any case) or the
   data starts with the letters "ply" (any case), so a PLY file with a
   damaged first line is reported as such, not read as OBJ; otherwise OBJ.
   On failure every pointer is NULL, counts are 0 and m.error reads
   "FILE:LINE: what is wrong" (binary PLY: "FILE: byte OFFSET: ...").
   The loader never exits and never reads outside its buffer. */
#ifndef RTRI_TOOLS_MESH_H
#define RTRI_TOOLS_MESH_H

#include <errno.h>
#include <float.h>
#include <limits.h>
#include <math.h>
#include <stdarg.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

typedef struct rtri_mesh {
    double *pos;     /* 3 per vertex */
    size_t nverts;
    uint32_t *tri;   /* 3 per triangle, each < nverts */
    size_t ntris;
    char error[512]; /* "" on success */
} rtri_mesh;

/* ---- internals ---- */

typedef struct rtri_mesh__buf {
    void *p;
    size_t n, cap, elem;
} rtri_mesh__buf;

static inline int rtri_mesh__push(rtri_mesh__buf *b, const void *x)
{
    if (b->n == b->cap) {
        size_t nc = b->cap ? b->cap * 2 : 256;
        void *np;
        if (nc > SIZE_MAX / b->elem) return 0;
        np = realloc(b->p, nc * b->elem);
        if (!np) return 0;
        b->p = np;
        b->cap = nc;
    }
    memcpy((char *)b->p + b->n * b->elem, x, b->elem);
    b->n++;
    return 1;
}

static inline void rtri_mesh__err(rtri_mesh *m, const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(m->error, sizeof m->error, fmt, ap);
    va_end(ap);
}

static inline void rtri_mesh_free(rtri_mesh *m)
{
    free(m->pos);
    free(m->tri);
    m->pos = NULL;
    m->tri = NULL;
    m->nverts = m->ntris = 0;
}

static inline int rtri_mesh__space(char c)
{
    return c == ' ' || c == '\t' || c == '\r' || c == '\f' || c == '\v';
}

/* parses a finite double at *s (leading blanks skipped); 0 if none */
static inline int rtri_mesh__num(const char **s, double *out)
{
    const char *p = *s;
    char *end;
    double x;
    while (rtri_mesh__space(*p)) p++;
    if (*p == '\0') return 0;
    errno = 0;
    x = strtod(p, &end);
    if (end == p) return 0;
    if (!(fabs(x) <= DBL_MAX)) return 0; /* nan, inf, overflow */
    if (*end != '\0' && !rtri_mesh__space(*end)) return 0; /* "1.5x" */
    *out = x;
    *s = end;
    return 1;
}

/* parses a decimal integer at *s (no blanks skipped); 0 if none */
static inline int rtri_mesh__long(const char **s, long *out)
{
    const char *p = *s;
    char *end;
    long x;
    if (!((*p >= '0' && *p <= '9') || *p == '-' || *p == '+')) return 0;
    errno = 0;
    x = strtol(p, &end, 10);
    if (end == p || errno == ERANGE) return 0;
    *out = x;
    *s = end;
    return 1;
}

/* resolves a 1-based or negative OBJ index against count records so far */
static inline int rtri_mesh__objindex(long i, size_t count, size_t *out)
{
    if (i > 0 && (unsigned long)i <= count) { *out = (size_t)i - 1; return 1; }
    if (i < 0 && (unsigned long)(-(i + 1)) < count) {
        *out = count - (size_t)(-(i + 1)) - 1;
        return 1;
    }
    return 0;
}

static inline int rtri_mesh__finish(rtri_mesh *m, rtri_mesh__buf *pos,
                                    rtri_mesh__buf *tri, const char *name)
{
    size_t i;
    if (pos->n / 3 > (size_t)UINT32_MAX) {
        rtri_mesh__err(m, "%s: more than 2^32 vertices", name);
        return 0;
    }
    for (i = 0; i < tri->n; i++) {
        if (((uint32_t *)tri->p)[i] >= pos->n / 3) { /* cannot happen: checked on input */
            rtri_mesh__err(m, "%s: internal error, index out of range", name);
            return 0;
        }
    }
    if (tri->n == 0) {
        rtri_mesh__err(m, "%s: no triangles", name);
        return 0;
    }
    m->pos = (double *)pos->p;
    m->nverts = pos->n / 3;
    m->tri = (uint32_t *)tri->p;
    m->ntris = tri->n / 3;
    pos->p = tri->p = NULL;
    return 1;
}

/* ---- OBJ ---- */

/* gcc 12 draws a false -Wmaybe-uninitialized from this parser (idx[], set
   before use) when it is inlined at -O3 into some callers: silenced here,
   for every file that includes this header */
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#endif
static inline int rtri_mesh__obj(rtri_mesh *m, char *text, size_t size,
                                 const char *name)
{
    rtri_mesh__buf pos = {NULL, 0, 0, sizeof(double)};
    rtri_mesh__buf tri = {NULL, 0, 0, sizeof(uint32_t)};
    size_t nvt = 0, nvn = 0, line = 0, off = 0;
    int ok = 0;
    while (off < size) {
        char *ln = text + off, *nl = (char *)memchr(ln, '\n', size - off);
        const char *p = ln;
        size_t len = nl ? (size_t)(nl - ln) : size - off;
        ln[len] = '\0'; /* the buffer has one spare byte at text[size] */
        off += len + 1;
        line++;
        if (memchr(ln, '\0', len)) {
            rtri_mesh__err(m, "%s:%zu: NUL byte in a text file", name, line);
            goto done;
        }
        while (rtri_mesh__space(*p)) p++;
        if (p[0] == 'v' && (rtri_mesh__space(p[1]) || p[1] == '\0')) {
            double x[3];
            int k;
            p++;
            for (k = 0; k < 3; k++) {
                if (!rtri_mesh__num(&p, &x[k])) {
                    rtri_mesh__err(m, "%s:%zu: vertex needs 3 finite numbers (coordinate %d is missing or not a number)",
                                   name, line, k + 1);
                    goto done;
                }
            }
            for (k = 0; k < 3; k++)
                if (!rtri_mesh__push(&pos, &x[k])) goto oom;
        } else if (p[0] == 'v' && (p[1] == 't' || p[1] == 'n') && rtri_mesh__space(p[2])) {
            if (p[1] == 't') nvt++; else nvn++;
        } else if (p[0] == 'f' && (rtri_mesh__space(p[1]) || p[1] == '\0')) {
            size_t corner = 0, first = 0, prev = 0, nv = pos.n / 3;
            p++;
            for (;;) {
                long idx[3] = {0, 0, 0};
                int have[3] = {0, 0, 0}, k;
                size_t vi, scratch;
                while (rtri_mesh__space(*p)) p++;
                if (*p == '\0' || *p == '#') break; /* end, or a trailing comment */
                for (k = 0; k < 3; k++) {
                    if (k > 0) {
                        if (*p != '/') break;
                        p++;
                        if (*p == '/' || rtri_mesh__space(*p) || *p == '\0') continue; /* empty */
                    }
                    if (!rtri_mesh__long(&p, &idx[k])) {
                        rtri_mesh__err(m, "%s:%zu: face corner %zu: expected an index, found \"%.20s\"",
                                       name, line, corner + 1, p);
                        goto done;
                    }
                    have[k] = 1;
                }
                if (*p != '\0' && !rtri_mesh__space(*p)) {
                    rtri_mesh__err(m, "%s:%zu: face corner %zu: unexpected \"%.20s\"", name, line,
                                   corner + 1, p);
                    goto done;
                }
                if (!have[0]) {
                    rtri_mesh__err(m, "%s:%zu: face corner %zu has no vertex index", name, line, corner + 1);
                    goto done;
                }
                if (!rtri_mesh__objindex(idx[0], nv, &vi)) {
                    rtri_mesh__err(m, "%s:%zu: vertex index %ld out of range (%zu vertices so far)",
                                   name, line, idx[0], nv);
                    goto done;
                }
                if (have[1] && !rtri_mesh__objindex(idx[1], nvt, &scratch)) {
                    rtri_mesh__err(m, "%s:%zu: texture index %ld out of range (%zu so far)", name,
                                   line, idx[1], nvt);
                    goto done;
                }
                if (have[2] && !rtri_mesh__objindex(idx[2], nvn, &scratch)) {
                    rtri_mesh__err(m, "%s:%zu: normal index %ld out of range (%zu so far)", name,
                                   line, idx[2], nvn);
                    goto done;
                }
                if (corner == 0) {
                    first = vi;
                } else if (corner >= 2) { /* fan: (first, previous, this) */
                    uint32_t t3[3];
                    t3[0] = (uint32_t)first; t3[1] = (uint32_t)prev; t3[2] = (uint32_t)vi;
                    for (k = 0; k < 3; k++)
                        if (!rtri_mesh__push(&tri, &t3[k])) goto oom;
                }
                prev = vi;
                corner++;
            }
            if (corner < 3) {
                rtri_mesh__err(m, "%s:%zu: face has %zu corners, needs at least 3", name, line, corner);
                goto done;
            }
        }
        /* anything else: skipped */
    }
    ok = rtri_mesh__finish(m, &pos, &tri, name);
    goto done;
oom:
    rtri_mesh__err(m, "%s:%zu: out of memory", name, line);
done:
    free(pos.p);
    free(tri.p);
    return ok;
}
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic pop
#endif

/* ---- PLY ---- */

enum { RTRI_MESH__PLY_MAXPROP = 64, RTRI_MESH__PLY_MAXELEM = 16 };

typedef struct rtri_mesh__plyprop {
    int type;       /* scalar type, or list item type */
    int count_type; /* 0 for a scalar property */
    int role;       /* 0 skip, 1 x, 2 y, 3 z, 4 face indices */
} rtri_mesh__plyprop;

typedef struct rtri_mesh__plyelem {
    int kind; /* 0 other, 1 vertex, 2 face */
    unsigned long long count; /* as announced: may exceed size_t on 32-bit targets */
    int nprop;
    rtri_mesh__plyprop prop[RTRI_MESH__PLY_MAXPROP];
} rtri_mesh__plyelem;

/* type codes 1..8: sizes 1 1 2 2 4 4 4 8 */
static inline int rtri_mesh__plytype(const char *s)
{
    static const char *names[] = {"char", "uchar", "short", "ushort", "int", "uint", "float", "double",
                                  "int8", "uint8", "int16", "uint16", "int32", "uint32", "float32", "float64"};
    int i;
    for (i = 0; i < 16; i++)
        if (strcmp(s, names[i]) == 0) return i % 8 + 1;
    return 0;
}
static inline size_t rtri_mesh__plysize(int t)
{
    static const size_t sz[9] = {0, 1, 1, 2, 2, 4, 4, 4, 8};
    return sz[t];
}

typedef struct rtri_mesh__plyin {
    const unsigned char *p;
    size_t off, size, line;
    int format; /* 0 ascii, 1 little, 2 big endian */
} rtri_mesh__plyin;

/* reads one value as double; ASCII: one token, binary: one typed value */
static inline int rtri_mesh__plyread(rtri_mesh__plyin *in, int type, double *out)
{
    if (in->format == 0) {
        char tok[64];
        size_t n = 0;
        const char *q;
        while (in->off < in->size && (in->p[in->off] == '\n' || rtri_mesh__space((char)in->p[in->off]))) {
            if (in->p[in->off] == '\n') in->line++;
            in->off++;
        }
        while (in->off < in->size && !(in->p[in->off] == '\n' || rtri_mesh__space((char)in->p[in->off]))) {
            if (n + 1 < sizeof tok) tok[n++] = (char)in->p[in->off];
            else return 0; /* token too long to be a number */
            in->off++;
        }
        tok[n] = '\0';
        if (n == 0) return -1; /* end of file */
        q = tok;
        if (type >= 7) {
            if (!rtri_mesh__num(&q, out) || *q != '\0') return 0;
            /* a float property holds a float, as in binary files */
            if (type == 7) {
                if (!(fabs(*out) <= FLT_MAX)) return 0;
                *out = (double)(float)*out;
            }
            return 1;
        }
        {
            long v;
            if (!rtri_mesh__long(&q, &v) || *q != '\0') return 0;
            *out = (double)v;
            return 1;
        }
    } else {
        size_t sz = rtri_mesh__plysize(type), i;
        unsigned char b[8];
        if (in->size - in->off < sz) return -1;
        for (i = 0; i < sz; i++)
            b[i] = in->p[in->off + (in->format == 1 ? i : sz - 1 - i)];
        in->off += sz;
        switch (type) {
        case 1: *out = (double)(signed char)b[0]; break;
        case 2: *out = (double)b[0]; break;
        case 3: *out = (double)(int16_t)(uint16_t)(b[0] | (b[1] << 8)); break;
        case 4: *out = (double)(uint16_t)(b[0] | (b[1] << 8)); break;
        case 5: case 6: case 7: {
            uint32_t u = (uint32_t)b[0] | ((uint32_t)b[1] << 8) | ((uint32_t)b[2] << 16) | ((uint32_t)b[3] << 24);
            if (type == 5) { int32_t s; memcpy(&s, &u, 4); *out = (double)s; }
            else if (type == 6) *out = (double)u;
            else { float f; memcpy(&f, &u, 4); *out = (double)f; }
            break;
        }
        default: {
            uint64_t u = 0;
            double d;
            for (i = 0; i < 8; i++) u |= (uint64_t)b[i] << (8 * i);
            memcpy(&d, &u, 8);
            *out = d;
        }
        }
        return 1;
    }
}

static inline void rtri_mesh__plywhere(const rtri_mesh__plyin *in, char *w, size_t n, const char *name)
{
    /* the name is bounded so gcc -O3 can prove no truncation (-Wformat-truncation) */
    if (in->format == 0) snprintf(w, n, "%.400s:%zu", name, in->line);
    else snprintf(w, n, "%.400s: byte %zu", name, in->off);
}

static inline int rtri_mesh__ply(rtri_mesh *m, const char *data, size_t size, const char *name)
{
    rtri_mesh__buf pos = {NULL, 0, 0, sizeof(double)};
    rtri_mesh__buf tri = {NULL, 0, 0, sizeof(uint32_t)};
    rtri_mesh__plyelem elem[RTRI_MESH__PLY_MAXELEM];
    rtri_mesh__plyin in;
    int nelem = 0, ok = 0, e, have_format = 0, seen_vertex = 0;
    size_t line = 0, off = 0, nverts = 0;
    char where[600];
    in.format = 0;
    /* header: lines up to "end_header" */
    for (;;) {
        char ln[256], w[4][64];
        const char *nl;
        size_t len;
        int nw;
        if (off >= size) {
            rtri_mesh__err(m, "%s:%zu: header has no end_header line", name, line);
            goto done;
        }
        nl = (const char *)memchr(data + off, '\n', size - off);
        len = nl ? (size_t)(nl - (data + off)) : size - off;
        line++;
        if (len >= sizeof ln) {
            rtri_mesh__err(m, "%s:%zu: header line too long", name, line);
            goto done;
        }
        memcpy(ln, data + off, len);
        ln[len] = '\0';
        off += len + (nl ? 1 : 0);
        if (len && ln[len - 1] == '\r') ln[len - 1] = '\0';
        w[0][0] = w[1][0] = w[2][0] = w[3][0] = '\0';
        nw = sscanf(ln, "%63s %63s %63s %63s", w[0], w[1], w[2], w[3]);
        if (line == 1) {
            if (strcmp(ln, "ply") != 0) {
                rtri_mesh__err(m, "%s:1: not a PLY file (first line is not \"ply\")", name);
                goto done;
            }
            continue;
        }
        if (nw <= 0 || strcmp(w[0], "comment") == 0 || strcmp(w[0], "obj_info") == 0) continue;
        if (strcmp(w[0], "end_header") == 0) break;
        if (strcmp(w[0], "format") == 0) {
            if (strcmp(w[1], "ascii") == 0) in.format = 0;
            else if (strcmp(w[1], "binary_little_endian") == 0) in.format = 1;
            else if (strcmp(w[1], "binary_big_endian") == 0) in.format = 2;
            else {
                rtri_mesh__err(m, "%s:%zu: unknown format \"%s\"", name, line, w[1]);
                goto done;
            }
            have_format = 1;
        } else if (strcmp(w[0], "element") == 0) {
            char *end;
            unsigned long long c;
            if (nelem == RTRI_MESH__PLY_MAXELEM) {
                rtri_mesh__err(m, "%s:%zu: too many elements", name, line);
                goto done;
            }
            errno = 0;
            c = strtoull(w[2], &end, 10);
            if (nw < 3 || end == w[2] || *end != '\0' || errno == ERANGE || w[2][0] == '-') {
                rtri_mesh__err(m, "%s:%zu: element needs a name and a count", name, line);
                goto done;
            }
            elem[nelem].kind = strcmp(w[1], "vertex") == 0 ? 1 : strcmp(w[1], "face") == 0 ? 2 : 0;
            elem[nelem].count = c;
            elem[nelem].nprop = 0;
            nelem++;
        } else if (strcmp(w[0], "property") == 0) {
            rtri_mesh__plyelem *el = nelem ? &elem[nelem - 1] : NULL;
            rtri_mesh__plyprop pr;
            const char *pname;
            if (!el) {
                rtri_mesh__err(m, "%s:%zu: property before any element", name, line);
                goto done;
            }
            if (el->nprop == RTRI_MESH__PLY_MAXPROP) {
                rtri_mesh__err(m, "%s:%zu: too many properties", name, line);
                goto done;
            }
            if (strcmp(w[1], "list") == 0) {
                pr.count_type = rtri_mesh__plytype(w[2]);
                pr.type = rtri_mesh__plytype(w[3]);
                { /* the name is the fifth word */
                    char w5[64] = "";
                    if (sscanf(ln, "%*s %*s %*s %*s %63s", w5) != 1 || !pr.count_type || !pr.type ||
                        pr.count_type >= 7) {
                        rtri_mesh__err(m, "%s:%zu: bad list property", name, line);
                        goto done;
                    }
                    pr.role = (el->kind == 2 && pr.type < 7 &&
                               (strcmp(w5, "vertex_indices") == 0 || strcmp(w5, "vertex_index") == 0)) ? 4 : 0;
                }
            } else {
                pr.count_type = 0;
                pr.type = rtri_mesh__plytype(w[1]);
                pname = w[2];
                if (!pr.type || nw < 3) {
                    rtri_mesh__err(m, "%s:%zu: unknown property type \"%s\"", name, line, w[1]);
                    goto done;
                }
                pr.role = 0;
                if (el->kind == 1 && pname[0] && pname[1] == '\0' && pname[0] >= 'x' && pname[0] <= 'z')
                    pr.role = pname[0] - 'x' + 1;
            }
            el->prop[el->nprop++] = pr;
        } else {
            rtri_mesh__err(m, "%s:%zu: unknown header line \"%.40s\"", name, line, ln);
            goto done;
        }
    }
    if (!have_format) {
        rtri_mesh__err(m, "%s: no format line in the header", name);
        goto done;
    }
    in.p = (const unsigned char *)data;
    in.off = off;
    in.size = size;
    in.line = line + 1;
    for (e = 0; e < nelem; e++) {
        rtri_mesh__plyelem *el = &elem[e];
        size_t i, minbytes = 0;
        int k, roles = 0;
        for (k = 0; k < el->nprop; k++) {
            minbytes += in.format ? rtri_mesh__plysize(el->prop[k].count_type ? el->prop[k].count_type
                                                                               : el->prop[k].type)
                                  : 2; /* ASCII: a digit and a separator */
            if (el->prop[k].role >= 1 && el->prop[k].role <= 4) roles |= 1 << el->prop[k].role;
        }
        if (el->kind == 1) {
            if ((roles & 14) != 14) {
                rtri_mesh__err(m, "%s: vertex element lacks x, y or z", name);
                goto done;
            }
            if (seen_vertex) {
                rtri_mesh__err(m, "%s: two vertex elements", name);
                goto done;
            }
            seen_vertex = 1;
            nverts = (size_t)el->count; /* checked against the file's size below */
        }
        if (el->kind == 2 && !(roles & 16)) {
            rtri_mesh__err(m, "%s: face element has no vertex_indices list", name);
            goto done;
        }
        if (el->kind == 2 && !seen_vertex) {
            rtri_mesh__err(m, "%s: face element before the vertex element", name);
            goto done;
        }
        if (el->nprop == 0) continue; /* items without properties hold no bytes */
        /* a count the file cannot hold is truncation, caught before allocating */
        if (el->count && minbytes && (unsigned long long)((size - in.off + 1) / minbytes) < el->count) {
            rtri_mesh__plywhere(&in, where, sizeof where, name);
            rtri_mesh__err(m, "%s: file truncated: %llu items of element %d announced, room for at most %zu",
                           where, el->count, e, (size - in.off + 1) / minbytes);
            goto done;
        }
        for (i = 0; i < el->count; i++) {
            double xyz[3] = {0, 0, 0};
            size_t first = 0, prev = 0;
            for (k = 0; k < el->nprop; k++) {
                rtri_mesh__plyprop *pr = &el->prop[k];
                double x;
                int r = 0;
                if (!pr->count_type) {
                    r = rtri_mesh__plyread(&in, pr->type, &x);
                    if (r <= 0) goto bad_value;
                    if (pr->role >= 1 && pr->role <= 3) {
                        if (!(fabs(x) <= DBL_MAX)) {
                            rtri_mesh__plywhere(&in, where, sizeof where, name);
                            rtri_mesh__err(m, "%s: vertex %zu has a non-finite coordinate", where, i);
                            goto done;
                        }
                        xyz[pr->role - 1] = x;
                    }
                } else {
                    double cnt;
                    size_t c, j;
                    r = rtri_mesh__plyread(&in, pr->count_type, &cnt);
                    if (r <= 0) goto bad_value;
                    if (cnt < 0) {
                        rtri_mesh__plywhere(&in, where, sizeof where, name);
                        rtri_mesh__err(m, "%s: negative list length", where);
                        goto done;
                    }
                    c = (size_t)cnt;
                    if (pr->role == 4 && c < 3) {
                        rtri_mesh__plywhere(&in, where, sizeof where, name);
                        rtri_mesh__err(m, "%s: face %zu has %zu corners, needs at least 3", where, i, c);
                        goto done;
                    }
                    for (j = 0; j < c; j++) {
                        r = rtri_mesh__plyread(&in, pr->type, &x);
                        if (r <= 0) goto bad_value;
                        if (pr->role != 4) continue;
                        if (!(x >= 0 && x < (double)nverts)) {
                            rtri_mesh__plywhere(&in, where, sizeof where, name);
                            rtri_mesh__err(m, "%s: face %zu: vertex index %.0f out of range (%zu vertices)",
                                           where, i, x, nverts);
                            goto done;
                        }
                        if (j == 0) first = (size_t)x;
                        else if (j >= 2) {
                            uint32_t t3[3];
                            int q;
                            t3[0] = (uint32_t)first; t3[1] = (uint32_t)prev; t3[2] = (uint32_t)x;
                            for (q = 0; q < 3; q++)
                                if (!rtri_mesh__push(&tri, &t3[q])) goto oom;
                        }
                        prev = (size_t)x;
                    }
                }
                continue;
            bad_value:
                rtri_mesh__plywhere(&in, where, sizeof where, name);
                if (r < 0)
                    rtri_mesh__err(m, "%s: file truncated in item %zu of element %d (%llu announced)",
                                   where, i, e, el->count);
                else
                    rtri_mesh__err(m, "%s: item %zu of element %d: not a number of the declared type",
                                   where, i, e);
                goto done;
            }
            if (el->kind == 1)
                for (k = 0; k < 3; k++)
                    if (!rtri_mesh__push(&pos, &xyz[k])) goto oom;
        }
    }
    if (!seen_vertex) {
        rtri_mesh__err(m, "%s: no vertex element", name);
        goto done;
    }
    ok = rtri_mesh__finish(m, &pos, &tri, name);
    goto done;
oom:
    rtri_mesh__err(m, "%s: out of memory", name);
done:
    free(pos.p);
    free(tri.p);
    return ok;
}

/* ---- entry points ---- */

static inline int rtri_mesh_load_memory(rtri_mesh *m, const void *data, size_t size, const char *name)
{
    const char *d = (const char *)data;
    m->pos = NULL;
    m->tri = NULL;
    m->nverts = m->ntris = 0;
    m->error[0] = '\0';
    {
        size_t n = strlen(name);
        int ext = n >= 4 && name[n - 4] == '.' && (name[n - 3] | 32) == 'p' && (name[n - 2] | 32) == 'l' &&
                  (name[n - 1] | 32) == 'y';
        int magic = size >= 3 && (d[0] | 32) == 'p' && (d[1] | 32) == 'l' && (d[2] | 32) == 'y';
        if (ext || magic) return rtri_mesh__ply(m, d, size, name);
    }
    {
        /* OBJ is parsed in place, line by line: work on a copy with room for a NUL */
        char *text = (char *)malloc(size + 1);
        int ok;
        if (!text) {
            rtri_mesh__err(m, "%s: out of memory", name);
            return 0;
        }
        if (size) memcpy(text, d, size);
        text[size] = '\0';
        ok = rtri_mesh__obj(m, text, size, name);
        free(text);
        return ok;
    }
}

static inline int rtri_mesh_load(rtri_mesh *m, const char *path)
{
    FILE *f = fopen(path, "rb");
    char *data = NULL;
    size_t size = 0, cap = 0;
    int ok;
    m->pos = NULL;
    m->tri = NULL;
    m->nverts = m->ntris = 0;
    m->error[0] = '\0';
    if (!f) {
        rtri_mesh__err(m, "%s: cannot open: %s", path, strerror(errno));
        return 0;
    }
    for (;;) {
        size_t got;
        if (size == cap) {
            size_t nc = cap ? cap * 2 : 1 << 16;
            char *nd = (char *)realloc(data, nc);
            if (!nd) {
                free(data);
                fclose(f);
                rtri_mesh__err(m, "%s: out of memory", path);
                return 0;
            }
            data = nd;
            cap = nc;
        }
        got = fread(data + size, 1, cap - size, f);
        size += got;
        if (got == 0) break;
    }
    if (ferror(f)) {
        free(data);
        fclose(f);
        rtri_mesh__err(m, "%s: read error", path);
        return 0;
    }
    fclose(f);
    ok = rtri_mesh_load_memory(m, data, size, path);
    free(data);
    return ok;
}

#endif /* RTRI_TOOLS_MESH_H */
