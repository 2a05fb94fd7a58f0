/* rtri_bvh_draft.h - the BVH section of rtri.h while the header is being
   restructured; include after rtri.h.  Written against the pass macros of
   the restructured header (RTRI__REAL, RTRI__FN, RTRI__TYPE) so its body
   moves into rtri.h unchanged. */
#ifndef RTRI_BVH_DRAFT_H
#define RTRI_BVH_DRAFT_H
#include <stddef.h>
#include <stdint.h>
#include <string.h>

#define RTRI_BVH_OK 0
#define RTRI_BVH_EARG RTRI_BATCH_EARG
#define RTRI_BVH_EINDEX RTRI_BATCH_EINDEX
#define RTRI_BVH_ENOMEM RTRI_BATCH_ENOMEM

/* Children per node: one AVX2 register of floats tests all eight boxes. */
#define RTRI__BVH_WIDTH 8
/* Most triangles in one leaf: one block of lanes tested together (the
   child reference keeps count - 1 in 3 bits) */
#ifndef RTRI__BVH_LANES
#define RTRI__BVH_LANES 4
#endif
/* A child reference: 0 is an empty slot (the root is nobody's child), an
   inner node's index, or RTRI__BVH_LEAF | first << 3 | (count - 1). */
#define RTRI__BVH_LEAF 0x80000000u
/* first triangle of a leaf fits in 28 bits */
#define RTRI__BVH_MAX_TRIS ((size_t)1 << 28)
/* the SAH's cost of a node visit in triangle tests */
#ifndef RTRI__BVH_NODE_COST
#define RTRI__BVH_NODE_COST 1.0
#endif
/* SAH bins per axis */
#define RTRI__BVH_BINS 16
/* binary build depth past which splits are median splits (keeps the
   traversal stack bounded whatever the input) */
#define RTRI__BVH_SAH_DEPTH 48
/* traversal stack: at most WIDTH - 1 entries pushed per level of a tree at
   most SAH_DEPTH + 28 levels deep */
#define RTRI__BVH_STACK ((RTRI__BVH_WIDTH - 1) * (RTRI__BVH_SAH_DEPTH + 30) + 1)

#ifdef RTRI_BVH_STATS
static long rtri_bvh_stat_nodes, rtri_bvh_stat_tris;
#endif
/* max and |x| where both arguments are numbers (no NaN rule needed) */
#define rtri__bvh_max(a, b) ((a) > (b) ? (a) : (b))
#define rtri__bvh_abs(a) ((a) < 0 ? -(a) : (a))

/* index of the lowest set bit of a nonzero mask */
static inline int rtri__bvh_lowest_bit(unsigned mask)
{
#if defined(__GNUC__)
    return __builtin_ctz(mask);
#else
    int k = 0;
    while (!((mask >> k) & 1u)) k++;
    return k;
#endif
}

/* offset of x rounded up to a multiple of 64 (cache lines; the AVX loads) */
static inline size_t rtri__bvh_align64(size_t x) { return (x + 63) & ~(size_t)63; }

/* the smallest value above x (x finite) */
static inline float rtri__next_up_f(float x) { return nextafterf(x, HUGE_VALF); }
static inline double rtri__next_up_d(double x) { return nextafter(x, HUGE_VAL); }

/* the first pass of the body: float, then double */
#define RTRI__BVH_PASS 1
#define RTRI__REAL float
#define RTRI__FN(name) name##_f
#define RTRI__TYPE(name) name##f
#define RTRI__REAL_MAX FLT_MAX
#define RTRI__REAL_INF HUGE_VALF
#define RTRI__UNIT_ROUNDOFF ((double)FLT_EPSILON * 0.5)
#define RTRI__REAL_TINY (FLT_MIN * FLT_EPSILON)
#define RTRI__BVH_V __m256
#define RTRI__BVH_VLANES 8
#define RTRI__BVH_VLOAD _mm256_loadu_ps
#define RTRI__BVH_VSTORE _mm256_storeu_ps
#define RTRI__BVH_VSET _mm256_set1_ps
#define RTRI__BVH_VSUB _mm256_sub_ps
#define RTRI__BVH_VMUL _mm256_mul_ps
#define RTRI__BVH_VADD _mm256_add_ps
#define RTRI__BVH_VMAX _mm256_max_ps
#define RTRI__BVH_VMIN _mm256_min_ps
#define RTRI__BVH_VLE(a, b) _mm256_cmp_ps(a, b, _CMP_LE_OQ)
#define RTRI__BVH_VMASK _mm256_movemask_ps
#define RTRI__BVH_VABS(a) _mm256_andnot_ps(_mm256_set1_ps(-0.0f), a)
#define RTRI__BVH_L __m128
#define RTRI__BVH_LLOAD _mm_loadu_ps
#define RTRI__BVH_LSET _mm_set1_ps
#define RTRI__BVH_LSUB _mm_sub_ps
#define RTRI__BVH_LMUL _mm_mul_ps
#define RTRI__BVH_LADD _mm_add_ps
#define RTRI__BVH_LMAX _mm_max_ps
#define RTRI__BVH_LOR _mm_or_ps
#define RTRI__BVH_LAND _mm_and_ps
#define RTRI__BVH_LGT(a, b) _mm_cmp_ps(a, b, _CMP_GT_OQ)
#define RTRI__BVH_LLT(a, b) _mm_cmp_ps(a, b, _CMP_LT_OQ)
#define RTRI__BVH_LMASK _mm_movemask_ps
#define RTRI__BVH_LABS(a) _mm_andnot_ps(_mm_set1_ps(-0.0f), a)
#define RTRI__BVH_LNEG(a) _mm_xor_ps(_mm_set1_ps(-0.0f), a)
#include "rtri_bvh_draft.h" /* itself, found beside itself whatever the -I paths */
#undef RTRI__BVH_V
#undef RTRI__BVH_VLANES
#undef RTRI__BVH_VLOAD
#undef RTRI__BVH_VSTORE
#undef RTRI__BVH_VSET
#undef RTRI__BVH_VSUB
#undef RTRI__BVH_VMUL
#undef RTRI__BVH_VADD
#undef RTRI__BVH_VMAX
#undef RTRI__BVH_VMIN
#undef RTRI__BVH_VLE
#undef RTRI__BVH_VMASK
#undef RTRI__BVH_VABS
#undef RTRI__BVH_L
#undef RTRI__BVH_LLOAD
#undef RTRI__BVH_LSET
#undef RTRI__BVH_LSUB
#undef RTRI__BVH_LMUL
#undef RTRI__BVH_LADD
#undef RTRI__BVH_LMAX
#undef RTRI__BVH_LOR
#undef RTRI__BVH_LAND
#undef RTRI__BVH_LGT
#undef RTRI__BVH_LLT
#undef RTRI__BVH_LMASK
#undef RTRI__BVH_LABS
#undef RTRI__BVH_LNEG

#undef RTRI__REAL
#undef RTRI__FN
#undef RTRI__TYPE
#undef RTRI__REAL_MAX
#undef RTRI__REAL_INF
#undef RTRI__UNIT_ROUNDOFF
#undef RTRI__REAL_TINY
#define RTRI__REAL double
#define RTRI__FN(name) name##_d
#define RTRI__TYPE(name) name##d
#define RTRI__REAL_MAX DBL_MAX
#define RTRI__REAL_INF HUGE_VAL
#define RTRI__UNIT_ROUNDOFF (DBL_EPSILON * 0.5)
#define RTRI__REAL_TINY (DBL_MIN * DBL_EPSILON)
#define RTRI__BVH_V __m256d
#define RTRI__BVH_VLANES 4
#define RTRI__BVH_VLOAD _mm256_loadu_pd
#define RTRI__BVH_VSTORE _mm256_storeu_pd
#define RTRI__BVH_VSET _mm256_set1_pd
#define RTRI__BVH_VSUB _mm256_sub_pd
#define RTRI__BVH_VMUL _mm256_mul_pd
#define RTRI__BVH_VADD _mm256_add_pd
#define RTRI__BVH_VMAX _mm256_max_pd
#define RTRI__BVH_VMIN _mm256_min_pd
#define RTRI__BVH_VLE(a, b) _mm256_cmp_pd(a, b, _CMP_LE_OQ)
#define RTRI__BVH_VMASK _mm256_movemask_pd
#define RTRI__BVH_VABS(a) _mm256_andnot_pd(_mm256_set1_pd(-0.0), a)
#define RTRI__BVH_L __m256d
#define RTRI__BVH_LLOAD _mm256_loadu_pd
#define RTRI__BVH_LSET _mm256_set1_pd
#define RTRI__BVH_LSUB _mm256_sub_pd
#define RTRI__BVH_LMUL _mm256_mul_pd
#define RTRI__BVH_LADD _mm256_add_pd
#define RTRI__BVH_LMAX _mm256_max_pd
#define RTRI__BVH_LOR _mm256_or_pd
#define RTRI__BVH_LAND _mm256_and_pd
#define RTRI__BVH_LGT(a, b) _mm256_cmp_pd(a, b, _CMP_GT_OQ)
#define RTRI__BVH_LLT(a, b) _mm256_cmp_pd(a, b, _CMP_LT_OQ)
#define RTRI__BVH_LMASK _mm256_movemask_pd
#define RTRI__BVH_LABS(a) _mm256_andnot_pd(_mm256_set1_pd(-0.0), a)
#define RTRI__BVH_LNEG(a) _mm256_xor_pd(_mm256_set1_pd(-0.0), a)
#include "rtri_bvh_draft.h" /* itself, found beside itself whatever the -I paths */
#undef RTRI__BVH_V
#undef RTRI__BVH_VLANES
#undef RTRI__BVH_VLOAD
#undef RTRI__BVH_VSTORE
#undef RTRI__BVH_VSET
#undef RTRI__BVH_VSUB
#undef RTRI__BVH_VMUL
#undef RTRI__BVH_VADD
#undef RTRI__BVH_VMAX
#undef RTRI__BVH_VMIN
#undef RTRI__BVH_VLE
#undef RTRI__BVH_VMASK
#undef RTRI__BVH_VABS
#undef RTRI__BVH_L
#undef RTRI__BVH_LLOAD
#undef RTRI__BVH_LSET
#undef RTRI__BVH_LSUB
#undef RTRI__BVH_LMUL
#undef RTRI__BVH_LADD
#undef RTRI__BVH_LMAX
#undef RTRI__BVH_LOR
#undef RTRI__BVH_LAND
#undef RTRI__BVH_LGT
#undef RTRI__BVH_LLT
#undef RTRI__BVH_LMASK
#undef RTRI__BVH_LABS
#undef RTRI__BVH_LNEG

#undef RTRI__REAL
#undef RTRI__FN
#undef RTRI__TYPE
#undef RTRI__REAL_MAX
#undef RTRI__REAL_INF
#undef RTRI__UNIT_ROUNDOFF
#undef RTRI__REAL_TINY
#undef RTRI__BVH_PASS

#else /* RTRI_BVH_DRAFT_H */
#if defined(RTRI__BVH_PASS)

/* ------------------------------------------------------------------------
   BVH: one ray against a whole mesh
   ------------------------------------------------------------------------ */

/* A node of the tree: the boxes of its up to eight children, structure of
   arrays so one pass of vector operations tests them all.  bounds[2a][k] is
   the low end of child k's box on axis a, bounds[2a + 1][k] the high end;
   an empty slot has the box [+inf, -inf], which no ray enters. */
typedef struct RTRI__TYPE(rtri__bvh_node) {
    RTRI__REAL bounds[6][RTRI__BVH_WIDTH];
    uint32_t child[RTRI__BVH_WIDTH];
    RTRI__REAL reach; /* the largest |coordinate| of the children's boxes */
    /* the slots in use (bit k: child k), which the widened box test cannot
       tell from an empty box */
    uint32_t used;
    /* to a multiple of 64 bytes: 256 (float), 448 (double) */
    uint32_t pad[(64 - (48 * sizeof(RTRI__REAL) + 32 + sizeof(RTRI__REAL) + 4) % 64) % 64 / 4];
} RTRI__TYPE(rtri__bvh_node);

/* A leaf: up to RTRI__BVH_LANES triangles as structure of arrays, v[3i + a][k]
   the coordinate a of vertex i of lane k; unused lanes hold zeros and are
   masked off by the count in the child reference. */
typedef struct RTRI__TYPE(rtri__bvh_leaf) {
    RTRI__REAL v[9][RTRI__BVH_LANES];
} RTRI__TYPE(rtri__bvh_leaf);

typedef struct RTRI__TYPE(rtri_bvh) {
    RTRI__TYPE(rtri__bvh_node) *nodes; /* root first; NULL: no triangle kept */
    size_t nnodes;
    RTRI__TYPE(rtri__bvh_leaf) *leaves; /* leaf blocks, in the order traversal meets them */
    size_t nleaves;
    size_t *index;     /* input index of lane k of leaf j at j * RTRI__BVH_LANES + k */
    size_t ntris;      /* triangles kept (finite, nonzero area) */
    size_t ninput;     /* triangles given */
    size_t bytes;      /* memory held, from RTRI_MALLOC */
    size_t bad;        /* after RTRI_BVH_EINDEX: the first bad triangle */
    void *alloc;
} RTRI__TYPE(rtri_bvh);

/* per-triangle record of the build: its box, the box's centre, its index */
typedef struct RTRI__TYPE(rtri__bvh_prim) {
    RTRI__REAL lo[3], hi[3];
    RTRI__REAL centre[3];
    size_t tri; /* input index */
} RTRI__TYPE(rtri__bvh_prim);

/* a node of the binary tree the build makes first */
typedef struct RTRI__TYPE(rtri__bvh_bnode) {
    RTRI__REAL lo[3], hi[3];
    size_t first, count; /* leaf: prims [first, first + count); inner: count 0 */
    size_t left, right;  /* inner: the children's indices */
} RTRI__TYPE(rtri__bvh_bnode);

typedef struct RTRI__TYPE(rtri__bvh_builder) {
    RTRI__TYPE(rtri__bvh_prim) *prims;
    RTRI__TYPE(rtri__bvh_prim) *scratch; /* the right side of a partition */
    RTRI__TYPE(rtri__bvh_bnode) *bnodes;
    size_t nbnodes;
    size_t nleaves;     /* binary leaves */
    size_t *leaf_of;    /* per leaf block: the binary leaf it holds */
    RTRI__TYPE(rtri__bvh_node) *wide; /* the wide nodes, before the copy */
} RTRI__TYPE(rtri__bvh_builder);

/* vertex k (0, 1, 2) of triangle t: from the index array, or 3t + k in a soup */
RTRI_DEF size_t RTRI__FN(rtri__bvh_corner)(const unsigned *idx, size_t istride, size_t t, int k)
{
    if (!idx) return 3 * t + (size_t)k;
    return ((const unsigned *)(const void *)((const unsigned char *)idx + t * istride))[k];
}

RTRI_DEF const RTRI__REAL *RTRI__FN(rtri__bvh_vertex)(const RTRI__REAL *verts,
                                                   size_t vstride, size_t k)
{
    return (const RTRI__REAL *)(const void *)((const unsigned char *)verts + k * vstride);
}

/* half the surface area of a box (the SAH needs only ratios) */
RTRI_DEF double RTRI__FN(rtri__bvh_area)(const RTRI__REAL *lo, const RTRI__REAL *hi)
{
    double dx = (double)hi[0] - (double)lo[0], dy = (double)hi[1] - (double)lo[1];
    double dz = (double)hi[2] - (double)lo[2];
    if (!(dx >= 0)) return 0; /* an empty box */
    return dx * dy + dy * dz + dz * dx;
}

RTRI_DEF void RTRI__FN(rtri__bvh_box_empty)(RTRI__REAL *lo, RTRI__REAL *hi)
{
    int a;
    for (a = 0; a < 3; a++) {
        lo[a] = RTRI__REAL_INF;
        hi[a] = -RTRI__REAL_INF;
    }
}

RTRI_DEF void RTRI__FN(rtri__bvh_box_grow)(RTRI__REAL *lo, RTRI__REAL *hi,
                                        const RTRI__REAL *plo, const RTRI__REAL *phi)
{
    int a;
    for (a = 0; a < 3; a++) {
        lo[a] = plo[a] < lo[a] ? plo[a] : lo[a];
        hi[a] = phi[a] > hi[a] ? phi[a] : hi[a];
    }
}

/* A triangle the BVH keeps: finite vertices and a cross product of its edges
   that is not zero (in double: for float input the edges and products are
   exact, so this is exactly "nonzero area"; the watertight test misses the
   rest anyway or hits them only within rounding of a segment). */
RTRI_DEF int RTRI__FN(rtri__bvh_keep)(const RTRI__REAL *a, const RTRI__REAL *b,
                                   const RTRI__REAL *c)
{
    double e1x, e1y, e1z, e2x, e2y, e2z, nx, ny, nz;
    int k;
    for (k = 0; k < 3; k++)
        if (!(fabs((double)a[k]) <= RTRI__REAL_MAX && fabs((double)b[k]) <= RTRI__REAL_MAX &&
              fabs((double)c[k]) <= RTRI__REAL_MAX))
            return 0;
    e1x = (double)b[0] - (double)a[0]; e1y = (double)b[1] - (double)a[1];
    e1z = (double)b[2] - (double)a[2]; e2x = (double)c[0] - (double)a[0];
    e2y = (double)c[1] - (double)a[1]; e2z = (double)c[2] - (double)a[2];
    nx = e1y * e2z - e1z * e2y;
    ny = e1z * e2x - e1x * e2z;
    nz = e1x * e2y - e1y * e2x;
    return nx != 0 || ny != 0 || nz != 0;
}

/* The SAH split of prims [first, first + count): the axis and bin boundary
   of least cost over RTRI__BVH_BINS bins of the centres on each axis.
   Returns the number of prims on the left after partitioning them, or 0
   when no split beats a leaf (the caller then makes a leaf if it may). */
RTRI_DEF size_t RTRI__FN(rtri__bvh_split)(RTRI__TYPE(rtri__bvh_builder) *bld,
                                       size_t first, size_t count,
                                       double leaf_cost, double node_cost, int median)
{
    RTRI__TYPE(rtri__bvh_prim) *p = bld->prims + first;
    RTRI__REAL clo[3], chi[3];
    double best_cost = leaf_cost - node_cost;
    int best_axis = -1, best_bin = 0, a;
    size_t i, j;
    RTRI__FN(rtri__bvh_box_empty)(clo, chi);
    for (i = 0; i < count; i++)
        RTRI__FN(rtri__bvh_box_grow)(clo, chi, p[i].centre, p[i].centre);
    if (!median) {
        for (a = 0; a < 3; a++) {
            RTRI__REAL blo[RTRI__BVH_BINS][3], bhi[RTRI__BVH_BINS][3];
            RTRI__REAL rlo[3], rhi[3];
            size_t bn[RTRI__BVH_BINS], nleft;
            double right_area[RTRI__BVH_BINS], scale;
            size_t right_n[RTRI__BVH_BINS];
            int b;
            if (!(chi[a] > clo[a])) continue; /* all centres in one plane */
            scale = RTRI__BVH_BINS / ((double)chi[a] - (double)clo[a]);
            for (b = 0; b < RTRI__BVH_BINS; b++) {
                RTRI__FN(rtri__bvh_box_empty)(blo[b], bhi[b]);
                bn[b] = 0;
            }
            for (i = 0; i < count; i++) {
                b = (int)(((double)p[i].centre[a] - (double)clo[a]) * scale);
                b = b < RTRI__BVH_BINS - 1 ? b : RTRI__BVH_BINS - 1;
                bn[b]++;
                RTRI__FN(rtri__bvh_box_grow)(blo[b], bhi[b], p[i].lo, p[i].hi);
            }
            /* sweep from the right: area and count right of each boundary */
            RTRI__FN(rtri__bvh_box_empty)(rlo, rhi);
            nleft = 0;
            for (b = RTRI__BVH_BINS - 1; b > 0; b--) {
                RTRI__FN(rtri__bvh_box_grow)(rlo, rhi, blo[b], bhi[b]);
                nleft += bn[b];
                right_area[b] = RTRI__FN(rtri__bvh_area)(rlo, rhi);
                right_n[b] = nleft;
            }
            /* sweep from the left; boundary b splits bins < b from >= b */
            RTRI__FN(rtri__bvh_box_empty)(rlo, rhi);
            nleft = 0;
            for (b = 1; b < RTRI__BVH_BINS; b++) {
                double cost;
                RTRI__FN(rtri__bvh_box_grow)(rlo, rhi, blo[b - 1], bhi[b - 1]);
                nleft += bn[b - 1];
                if (!nleft || !right_n[b]) continue;
                cost = RTRI__FN(rtri__bvh_area)(rlo, rhi) * (double)nleft +
                       right_area[b] * (double)right_n[b];
                if (cost < best_cost) {
                    best_cost = cost;
                    best_axis = a;
                    best_bin = b;
                }
            }
        }
    }
    if (best_axis < 0) {
        RTRI__TYPE(rtri__bvh_prim) tmp;
        size_t lo = 0, hi = count - 1, mid = count / 2;
        if (!median) return 0;
        /* median split on the widest centre axis: quickselect by centre,
           ties by input index, so the tree does not depend on the order of
           equal keys */
        a = 0;
        for (j = 1; j < 3; j++)
            if ((double)chi[j] - (double)clo[j] > (double)chi[a] - (double)clo[a]) a = (int)j;
        while (lo < hi) {
            RTRI__TYPE(rtri__bvh_prim) pivot = p[(lo + hi) / 2];
            size_t l = lo, r = hi;
            while (l <= r) {
                while (p[l].centre[a] < pivot.centre[a] ||
                       (p[l].centre[a] == pivot.centre[a] && p[l].tri < pivot.tri))
                    l++;
                while (p[r].centre[a] > pivot.centre[a] ||
                       (p[r].centre[a] == pivot.centre[a] && p[r].tri > pivot.tri))
                    r--;
                if (l <= r) {
                    tmp = p[l]; p[l] = p[r]; p[r] = tmp;
                    l++;
                    if (r == 0) break;
                    r--;
                }
            }
            if (mid <= r) hi = r;
            else if (mid >= l) lo = l;
            else break;
        }
        return mid;
    }
    /* partition by the chosen bin boundary, stably (input order kept on
       each side, so the result does not depend on anything but the input) */
    {
        double scale = RTRI__BVH_BINS / ((double)chi[best_axis] - (double)clo[best_axis]);
        size_t nl = 0, nr = 0;
        RTRI__TYPE(rtri__bvh_prim) *right = bld->scratch;
        for (i = 0; i < count; i++) {
            int b = (int)(((double)p[i].centre[best_axis] - (double)clo[best_axis]) * scale);
            b = b < RTRI__BVH_BINS - 1 ? b : RTRI__BVH_BINS - 1;
            if (b < best_bin) p[nl++] = p[i];
            else right[nr++] = p[i];
        }
        memcpy(p + nl, right, nr * sizeof *p);
        return nl;
    }
}

/* Builds the binary tree over prims [first, first + count) into bnodes,
   returns the node's index. */
RTRI_DEF size_t RTRI__FN(rtri__bvh_build_binary)(RTRI__TYPE(rtri__bvh_builder) *bld,
                                              size_t first, size_t count, int depth)
{
    size_t id = bld->nbnodes++, i, nl;
    RTRI__TYPE(rtri__bvh_bnode) *n = bld->bnodes + id;
    double area;
    RTRI__FN(rtri__bvh_box_empty)(n->lo, n->hi);
    for (i = 0; i < count; i++)
        RTRI__FN(rtri__bvh_box_grow)(n->lo, n->hi, bld->prims[first + i].lo,
                                    bld->prims[first + i].hi);
    n->first = first;
    n->count = count;
    n->left = n->right = 0;
    if (count <= 1) {
        bld->nleaves++;
        return id;
    }
    area = RTRI__FN(rtri__bvh_area)(n->lo, n->hi);
    /* SAH in units of one triangle test: a leaf costs area * count, a
       split area * RTRI__BVH_NODE_COST plus its children's area * count */
    nl = RTRI__FN(rtri__bvh_split)(bld, first, count,
                                   count <= RTRI__BVH_LANES ? area * (double)count : HUGE_VAL,
                                   area * RTRI__BVH_NODE_COST, depth >= RTRI__BVH_SAH_DEPTH);
    if (!nl) {
        if (count <= RTRI__BVH_LANES) {
            bld->nleaves++;
            return id;
        }
        nl = RTRI__FN(rtri__bvh_split)(bld, first, count, HUGE_VAL, 0, 1);
    }
    n->count = 0;
    {
        size_t l = RTRI__FN(rtri__bvh_build_binary)(bld, first, nl, depth + 1);
        size_t r = RTRI__FN(rtri__bvh_build_binary)(bld, first + nl, count - nl, depth + 1);
        n = bld->bnodes + id;
        n->left = l;
        n->right = r;
    }
    return id;
}

/* Turns binary node b into the wide node at index w of bvh->nodes: opens the
   inner child of largest area until eight children or only leaves remain. */
RTRI_DEF void RTRI__FN(rtri__bvh_collapse)(RTRI__TYPE(rtri__bvh_builder) *bld,
                                        RTRI__TYPE(rtri_bvh) *bvh, size_t b, size_t w)
{
    size_t kids[RTRI__BVH_WIDTH];
    int nk = 0, k, a;
    RTRI__TYPE(rtri__bvh_node) *node;
    const RTRI__TYPE(rtri__bvh_bnode) *bn = bld->bnodes;
    if (bn[b].count) {
        kids[nk++] = b; /* a leaf as the root */
    } else {
        kids[nk++] = bn[b].left;
        kids[nk++] = bn[b].right;
    }
    while (nk < RTRI__BVH_WIDTH) {
        int open = -1;
        double best = -1;
        for (k = 0; k < nk; k++) {
            const RTRI__TYPE(rtri__bvh_bnode) *c = bn + kids[k];
            double area = RTRI__FN(rtri__bvh_area)(c->lo, c->hi);
            if (!c->count && area > best) {
                best = area;
                open = k;
            }
        }
        if (open < 0) break;
        {
            size_t o = kids[open];
            kids[open] = bn[o].left;
            kids[nk++] = bn[o].right;
        }
    }
    node = bld->wide + w;
    for (k = 0; k < RTRI__BVH_WIDTH; k++) {
        for (a = 0; a < 3; a++) {
            node->bounds[2 * a][k] = RTRI__REAL_INF;
            node->bounds[2 * a + 1][k] = -RTRI__REAL_INF;
        }
        node->child[k] = 0;
    }
    memset(node->pad, 0, sizeof node->pad);
    node->used = (1u << nk) - 1u;
    node->reach = 0;
    for (k = 0; k < nk; k++) {
        const RTRI__TYPE(rtri__bvh_bnode) *c = bn + kids[k];
        for (a = 0; a < 3; a++) {
            node->bounds[2 * a][k] = c->lo[a];
            node->bounds[2 * a + 1][k] = c->hi[a];
            node->reach = rtri__bvh_max(node->reach, rtri__bvh_max(rtri__bvh_abs(c->lo[a]), rtri__bvh_abs(c->hi[a])));
        }
        if (c->count) {
            size_t leaf = bvh->nleaves++;
            bld->leaf_of[leaf] = kids[k];
            node->child[k] = RTRI__BVH_LEAF | (uint32_t)(leaf << 3) | (uint32_t)(c->count - 1);
        } else {
            size_t child = bvh->nnodes++;
            node->child[k] = (uint32_t)child;
            RTRI__FN(rtri__bvh_collapse)(bld, bvh, kids[k], child);
        }
    }
}

RTRI_DEF void RTRI__FN(rtri_bvh_free)(RTRI__TYPE(rtri_bvh) *bvh)
{
    if (!bvh) return;
    if (bvh->alloc) RTRI_FREE(bvh->alloc);
    bvh->alloc = 0;
    bvh->nodes = 0;
    bvh->leaves = 0;
    bvh->index = 0;
    bvh->nnodes = bvh->nleaves = bvh->ntris = bvh->bytes = 0;
}

RTRI_DEF int RTRI__FN(rtri_bvh_build)(RTRI__TYPE(rtri_bvh) *bvh, const RTRI__REAL *verts,
                                    size_t nverts, size_t vstride, const unsigned *idx,
                                    size_t istride, size_t ntris, unsigned options)
{
    size_t vs = vstride ? vstride : 3 * sizeof(RTRI__REAL);
    size_t is = istride ? istride : 3 * sizeof(unsigned);
    size_t i, kept = 0, off_verts, off_index, total;
    RTRI__TYPE(rtri__bvh_builder) bld;
    unsigned char *base;
    (void)options;
    if (!bvh) return RTRI_BVH_EARG;
    memset(bvh, 0, sizeof *bvh);
    bvh->ninput = ntris;
    if ((ntris && !verts) || vs < 3 * sizeof(RTRI__REAL) || vs % sizeof(RTRI__REAL) ||
        is < 3 * sizeof(unsigned) || is % sizeof(unsigned) || ntris >= RTRI__BVH_MAX_TRIS)
        return RTRI_BVH_EARG;
    if (!idx && ntris > nverts / 3) return RTRI_BVH_EARG; /* a soup needs 3 per triangle */
    /* every index checked before any vertex is read or memory taken */
    if (idx) {
        for (i = 0; i < ntris; i++) {
            const unsigned *t = (const unsigned *)(const void *)((const unsigned char *)idx + i * is);
            if (t[0] >= nverts || t[1] >= nverts || t[2] >= nverts) {
                bvh->bad = i;
                return RTRI_BVH_EINDEX;
            }
        }
    }
    if (!ntris) return RTRI_BVH_OK;
    /* build memory: prims and the partition scratch, binary nodes, the wide
       nodes (at most one per binary inner node, and the root) and the leaf
       map, in one block */
    {
        size_t per = 2 * sizeof(RTRI__TYPE(rtri__bvh_prim)) +
                     2 * sizeof(RTRI__TYPE(rtri__bvh_bnode)) +
                     sizeof(RTRI__TYPE(rtri__bvh_node)) + sizeof(size_t);
        unsigned char *tmp;
        if (ntris > ((size_t)-1 - 64) / per) return RTRI_BVH_EARG;
        tmp = (unsigned char *)RTRI_MALLOC(ntris * per + 64);
        if (!tmp) return RTRI_BVH_ENOMEM;
        bld.wide = (RTRI__TYPE(rtri__bvh_node) *)(void *)tmp;
        bld.prims = (RTRI__TYPE(rtri__bvh_prim) *)(void *)(bld.wide + ntris);
        bld.scratch = bld.prims + ntris;
        bld.bnodes = (RTRI__TYPE(rtri__bvh_bnode) *)(void *)(bld.scratch + ntris);
        bld.leaf_of = (size_t *)(void *)(bld.bnodes + 2 * ntris);
    }
    bld.nbnodes = 0;
    bld.nleaves = 0;
    for (i = 0; i < ntris; i++) {
        const RTRI__REAL *v[3];
        RTRI__TYPE(rtri__bvh_prim) *p = bld.prims + kept;
        int a, k;
        for (k = 0; k < 3; k++)
            v[k] = RTRI__FN(rtri__bvh_vertex)(verts, vs, RTRI__FN(rtri__bvh_corner)(idx, is, i, k));
        if (!RTRI__FN(rtri__bvh_keep)(v[0], v[1], v[2])) continue;
        for (a = 0; a < 3; a++) {
            RTRI__REAL lo = v[0][a], hi = v[0][a];
            lo = v[1][a] < lo ? v[1][a] : lo; hi = v[1][a] > hi ? v[1][a] : hi;
            lo = v[2][a] < lo ? v[2][a] : lo; hi = v[2][a] > hi ? v[2][a] : hi;
            p->lo[a] = lo;
            p->hi[a] = hi;
            p->centre[a] = (RTRI__REAL)(0.5 * ((double)lo + (double)hi));
        }
        p->tri = i;
        kept++;
    }
    bvh->ntris = kept;
    if (kept) {
        RTRI__FN(rtri__bvh_build_binary)(&bld, 0, kept, 0);
        bvh->nnodes = 1;
        RTRI__FN(rtri__bvh_collapse)(&bld, bvh, 0, 0);
        off_verts = rtri__bvh_align64(bvh->nnodes * sizeof(RTRI__TYPE(rtri__bvh_node)));
        off_index = rtri__bvh_align64(off_verts + bvh->nleaves * sizeof(RTRI__TYPE(rtri__bvh_leaf)));
        total = off_index + bvh->nleaves * RTRI__BVH_LANES * sizeof(size_t) + 63;
        bvh->alloc = RTRI_MALLOC(total);
        if (!bvh->alloc) {
            RTRI_FREE(bld.wide);
            memset(bvh, 0, sizeof *bvh);
            return RTRI_BVH_ENOMEM;
        }
        base = (unsigned char *)bvh->alloc;
        base += (64 - (size_t)((uintptr_t)base & 63)) & 63;
        bvh->nodes = (RTRI__TYPE(rtri__bvh_node) *)(void *)base;
        bvh->leaves = (RTRI__TYPE(rtri__bvh_leaf) *)(void *)(base + off_verts);
        bvh->index = (size_t *)(void *)(base + off_index);
        memcpy(bvh->nodes, bld.wide, bvh->nnodes * sizeof *bvh->nodes);
        memset(bvh->leaves, 0, bvh->nleaves * sizeof *bvh->leaves);
        for (i = 0; i < bvh->nleaves; i++) {
            const RTRI__TYPE(rtri__bvh_bnode) *b = bld.bnodes + bld.leaf_of[i];
            size_t lane;
            for (lane = 0; lane < RTRI__BVH_LANES; lane++) {
                size_t t = lane < b->count ? bld.prims[b->first + lane].tri : 0;
                int k, a;
                bvh->index[i * RTRI__BVH_LANES + lane] = t;
                if (lane >= b->count) continue;
                for (k = 0; k < 3; k++) {
                    const RTRI__REAL *v = RTRI__FN(rtri__bvh_vertex)(
                        verts, vs, RTRI__FN(rtri__bvh_corner)(idx, is, t, k));
                    for (a = 0; a < 3; a++) bvh->leaves[i].v[3 * k + a][lane] = v[a];
                }
            }
        }
        bvh->bytes = total;
    }
    RTRI_FREE(bld.wide);
    return RTRI_BVH_OK;
}

/* Per-ray state of the box tests. */
typedef struct RTRI__TYPE(rtri__bvh_ray) {
    RTRI__REAL org[3];
    RTRI__REAL inv[3]; /* 1/dir; NaN where |dir| is below 1/RTRI__REAL_MAX (see below) */
    RTRI__REAL step[3]; /* +1 or -1: the sign of dir (of -0 too) */
    int near_row[3], far_row[3]; /* rows of bounds[] met first and last per axis */
    RTRI__REAL tmin;
    RTRI__REAL org_reach; /* the largest |org| component */
} RTRI__TYPE(rtri__bvh_ray);

#if defined(__AVX2__) && !defined(RTRI_NO_SIMD)
#include <immintrin.h>
#define RTRI__BVH_AVX2 1
#endif
/* x raised by its possible rounding error in the box tests (see below) */
/* 2 gamma(3) ~ 6u for the box test's roundings, plus the two roundings of
   the raise itself: 10u */
RTRI_DEF RTRI__REAL RTRI__FN(rtri__bvh_slack)(void) { return (RTRI__REAL)(10.0 * RTRI__UNIT_ROUNDOFF); }
/* products that underflow err by up to a subnormal unit each */
RTRI_DEF RTRI__REAL RTRI__FN(rtri__bvh_pad)(void) { return (RTRI__REAL)(4 * RTRI__REAL_TINY); }
RTRI_DEF RTRI__REAL RTRI__FN(rtri__bvh_raise)(RTRI__REAL x)
{
    return (x + (x < 0 ? -x : x) * RTRI__FN(rtri__bvh_slack)()) + RTRI__FN(rtri__bvh_pad)();
}

/* Boxes entered beyond the best hit's t are skipped, but not those entered
   just beyond it: a triangle the ray grazes (nearly in its plane) within
   rounding of its edge can be a watertight hit whose t, that of its plane,
   lies before the ray's passage through the triangle's box.  A margin of
   2^-10 of t keeps such hits for angles above 16u * 2^10 radians (float
   1e-3, double 2e-12), and costs nothing measurable. */
RTRI_DEF RTRI__REAL RTRI__FN(rtri__bvh_cull_beyond)(RTRI__REAL t)
{
    return t + (t < 0 ? -t : t) * (RTRI__REAL)(1.0 / 1024);
}

/* The box test, for the eight children of a node.  Two margins make it
   conservative for the watertight leaf test, not only for the exact ray:
   - Position: the watertight test decides in a sheared frame whose vertex
     coordinates carry rounding errors up to about 8u of the largest
     |vertex - org| component (two differences, the rounded shear), so it
     may report a hit for a ray passing that close beside a triangle (that
     is what makes it watertight).  Each box is widened by
     delta = 16u * M, M the largest |bound - org| over the box's six planes,
     which bounds that for every triangle inside (twice the 8u, for the
     roundings of delta and of the widened planes themselves).
   - Parameter (Ize, "Robust BVH Ray Traversal", JCGT 2013): the entry and
     exit parameters (plane - org) * inv are each within gamma(3) of exact;
     raising the exit by rtri__bvh_raise keeps entry <= exit whenever the
     exact ones are so ordered.
   An axis with dir = 0 gives +-inf, or NaN when org lies exactly on a
   widened plane: the NaN-ignoring max/min (a > b ? a : b keeps b when a is
   NaN) then leave that slab open, as it is for a closed box.  A component
   so small that 1/dir overflows has inv = NaN, which skips that slab:
   conservative.  Returns the mask of children entered; tnear[k] their
   entry parameters. */
RTRI_DEF RTRI__REAL RTRI__FN(rtri__bvh_widen)(void) { return (RTRI__REAL)(16.0 * RTRI__UNIT_ROUNDOFF); }

RTRI_DEF unsigned RTRI__FN(rtri__bvh_boxes)(const RTRI__TYPE(rtri__bvh_node) *node,
                                         const RTRI__TYPE(rtri__bvh_ray) *r,
                                         RTRI__REAL tfar, RTRI__REAL *tnear)
{
    const RTRI__REAL *nx = node->bounds[r->near_row[0]], *fx = node->bounds[r->far_row[0]];
    const RTRI__REAL *ny = node->bounds[r->near_row[1]], *fy = node->bounds[r->far_row[1]];
    const RTRI__REAL *nz = node->bounds[r->near_row[2]], *fz = node->bounds[r->far_row[2]];
    const RTRI__REAL ix = r->inv[0], iy = r->inv[1], iz = r->inv[2];
    /* the widening: M <= reach + |org|, for all eight boxes at once */
    const RTRI__REAL delta = (node->reach + r->org_reach) * RTRI__FN(rtri__bvh_widen)();
    /* the widened planes, relative to org: near - (org + delta s) and
       far - (org - delta s), s the sign of dir */
    const RTRI__REAL onx = r->org[0] + delta * r->step[0], ofx = r->org[0] - delta * r->step[0];
    const RTRI__REAL ony = r->org[1] + delta * r->step[1], ofy = r->org[1] - delta * r->step[1];
    const RTRI__REAL onz = r->org[2] + delta * r->step[2], ofz = r->org[2] - delta * r->step[2];
    unsigned mask = 0;
    int k;
#if defined(RTRI__BVH_AVX2)
    /* the loop below, eight lanes (float) or four (double) per instruction,
       the mask by movemask */
    for (k = 0; k < RTRI__BVH_WIDTH; k += RTRI__BVH_VLANES) {
        RTRI__BVH_V a = RTRI__BVH_VMUL(RTRI__BVH_VSUB(RTRI__BVH_VLOAD(nx + k), RTRI__BVH_VSET(onx)), RTRI__BVH_VSET(ix));
        RTRI__BVH_V b = RTRI__BVH_VMUL(RTRI__BVH_VSUB(RTRI__BVH_VLOAD(ny + k), RTRI__BVH_VSET(ony)), RTRI__BVH_VSET(iy));
        RTRI__BVH_V c = RTRI__BVH_VMUL(RTRI__BVH_VSUB(RTRI__BVH_VLOAD(nz + k), RTRI__BVH_VSET(onz)), RTRI__BVH_VSET(iz));
        RTRI__BVH_V d = RTRI__BVH_VMUL(RTRI__BVH_VSUB(RTRI__BVH_VLOAD(fx + k), RTRI__BVH_VSET(ofx)), RTRI__BVH_VSET(ix));
        RTRI__BVH_V e = RTRI__BVH_VMUL(RTRI__BVH_VSUB(RTRI__BVH_VLOAD(fy + k), RTRI__BVH_VSET(ofy)), RTRI__BVH_VSET(iy));
        RTRI__BVH_V f = RTRI__BVH_VMUL(RTRI__BVH_VSUB(RTRI__BVH_VLOAD(fz + k), RTRI__BVH_VSET(ofz)), RTRI__BVH_VSET(iz));
        /* max(a, n) keeps n when a is NaN, min likewise: as a > n ? a : n */
        RTRI__BVH_V n = RTRI__BVH_VMAX(a, RTRI__BVH_VSET(r->tmin));
        RTRI__BVH_V x = RTRI__BVH_VMIN(d, RTRI__BVH_VSET(tfar));
        n = RTRI__BVH_VMAX(b, n);
        n = RTRI__BVH_VMAX(c, n);
        x = RTRI__BVH_VMIN(e, x);
        x = RTRI__BVH_VMIN(f, x);
        /* rtri__bvh_raise */
        x = RTRI__BVH_VADD(RTRI__BVH_VADD(x, RTRI__BVH_VMUL(RTRI__BVH_VABS(x), RTRI__BVH_VSET(RTRI__FN(rtri__bvh_slack)()))),
                           RTRI__BVH_VSET(RTRI__FN(rtri__bvh_pad)()));
        RTRI__BVH_VSTORE(tnear + k, n);
        mask |= (unsigned)RTRI__BVH_VMASK(RTRI__BVH_VLE(n, x)) << k;
    }
#else
    RTRI__REAL tn[RTRI__BVH_WIDTH], tf[RTRI__BVH_WIDTH];
    for (k = 0; k < RTRI__BVH_WIDTH; k++) {
        RTRI__REAL a = (nx[k] - onx) * ix, b = (ny[k] - ony) * iy, c = (nz[k] - onz) * iz;
        RTRI__REAL d = (fx[k] - ofx) * ix, e = (fy[k] - ofy) * iy, f = (fz[k] - ofz) * iz;
        RTRI__REAL n = r->tmin, x = tfar;
        n = a > n ? a : n;
        n = b > n ? b : n;
        n = c > n ? c : n;
        x = d < x ? d : x;
        x = e < x ? e : x;
        x = f < x ? f : x;
        tn[k] = n;
        tf[k] = RTRI__FN(rtri__bvh_raise)(x);
    }
    for (k = 0; k < RTRI__BVH_WIDTH; k++) {
        tnear[k] = tn[k];
        mask |= (unsigned)(tn[k] <= tf[k]) << k;
    }
#endif
    return mask & node->used;
}

/* Which lanes of a leaf may hit: the watertight test's edge functions in
   the leaf's own precision with a bound on their rounding error, as the
   batch's filter; it never drops a triangle whose exact edge signs the
   scalar test can accept (the bound: see rtri__pmask_wt). */
RTRI_DEF unsigned RTRI__FN(rtri__bvh_leaf_filter)(const RTRI__TYPE(rtri__bvh_leaf) *leaf,
                                               const RTRI__TYPE(rtri__wtray) *r)
{
    const RTRI__REAL gam = (RTRI__REAL)(80.0 * RTRI__UNIT_ROUNDOFF);
    const RTRI__REAL tiny = (RTRI__REAL)(16 * RTRI__REAL_TINY);
    const RTRI__REAL *X0 = leaf->v[r->kx], *Y0 = leaf->v[r->ky], *Z0 = leaf->v[r->kz];
    const RTRI__REAL *X1 = leaf->v[3 + r->kx], *Y1 = leaf->v[3 + r->ky], *Z1 = leaf->v[3 + r->kz];
    const RTRI__REAL *X2 = leaf->v[6 + r->kx], *Y2 = leaf->v[6 + r->ky], *Z2 = leaf->v[6 + r->kz];
    const RTRI__REAL ox = r->ox, oy = r->oy, oz = r->oz, sx = r->sx, sy = r->sy;
#if defined(RTRI__BVH_AVX2)
    /* the loop below, all four lanes per instruction */
    RTRI__BVH_L vox = RTRI__BVH_LSET(ox), voy = RTRI__BVH_LSET(oy), voz = RTRI__BVH_LSET(oz);
    RTRI__BVH_L vsx = RTRI__BVH_LSET(sx), vsy = RTRI__BVH_LSET(sy);
    RTRI__BVH_L a0 = RTRI__BVH_LSUB(RTRI__BVH_LLOAD(X0), vox), b0 = RTRI__BVH_LSUB(RTRI__BVH_LLOAD(Y0), voy);
    RTRI__BVH_L c0 = RTRI__BVH_LSUB(RTRI__BVH_LLOAD(Z0), voz), a1 = RTRI__BVH_LSUB(RTRI__BVH_LLOAD(X1), vox);
    RTRI__BVH_L b1 = RTRI__BVH_LSUB(RTRI__BVH_LLOAD(Y1), voy), c1 = RTRI__BVH_LSUB(RTRI__BVH_LLOAD(Z1), voz);
    RTRI__BVH_L a2 = RTRI__BVH_LSUB(RTRI__BVH_LLOAD(X2), vox), b2 = RTRI__BVH_LSUB(RTRI__BVH_LLOAD(Y2), voy);
    RTRI__BVH_L c2 = RTRI__BVH_LSUB(RTRI__BVH_LLOAD(Z2), voz);
    RTRI__BVH_L x0 = RTRI__BVH_LSUB(a0, RTRI__BVH_LMUL(vsx, c0)), y0 = RTRI__BVH_LSUB(b0, RTRI__BVH_LMUL(vsy, c0));
    RTRI__BVH_L x1 = RTRI__BVH_LSUB(a1, RTRI__BVH_LMUL(vsx, c1)), y1 = RTRI__BVH_LSUB(b1, RTRI__BVH_LMUL(vsy, c1));
    RTRI__BVH_L x2 = RTRI__BVH_LSUB(a2, RTRI__BVH_LMUL(vsx, c2)), y2 = RTRI__BVH_LSUB(b2, RTRI__BVH_LMUL(vsy, c2));
    RTRI__BVH_L e0 = RTRI__BVH_LSUB(RTRI__BVH_LMUL(x2, y1), RTRI__BVH_LMUL(y2, x1));
    RTRI__BVH_L e1 = RTRI__BVH_LSUB(RTRI__BVH_LMUL(x0, y2), RTRI__BVH_LMUL(y0, x2));
    RTRI__BVH_L e2 = RTRI__BVH_LSUB(RTRI__BVH_LMUL(x1, y0), RTRI__BVH_LMUL(y1, x0));
    RTRI__BVH_L m = RTRI__BVH_LMAX(RTRI__BVH_LMAX(RTRI__BVH_LABS(a0), RTRI__BVH_LABS(b0)),
                                   RTRI__BVH_LMAX(RTRI__BVH_LABS(c0), RTRI__BVH_LABS(a1)));
    RTRI__BVH_L bound, nbound, pos, neg;
    m = RTRI__BVH_LMAX(m, RTRI__BVH_LMAX(RTRI__BVH_LMAX(RTRI__BVH_LABS(b1), RTRI__BVH_LABS(c1)),
                                         RTRI__BVH_LMAX(RTRI__BVH_LABS(a2), RTRI__BVH_LABS(b2))));
    m = RTRI__BVH_LMAX(m, RTRI__BVH_LABS(c2));
    bound = RTRI__BVH_LADD(RTRI__BVH_LMUL(RTRI__BVH_LMUL(RTRI__BVH_LSET(gam), m), m), RTRI__BVH_LSET(tiny));
    nbound = RTRI__BVH_LNEG(bound);
    pos = RTRI__BVH_LOR(RTRI__BVH_LOR(RTRI__BVH_LGT(e0, bound), RTRI__BVH_LGT(e1, bound)), RTRI__BVH_LGT(e2, bound));
    neg = RTRI__BVH_LOR(RTRI__BVH_LOR(RTRI__BVH_LLT(e0, nbound), RTRI__BVH_LLT(e1, nbound)), RTRI__BVH_LLT(e2, nbound));
    /* a lane fails when it surely has edge functions of both signs */
    return ~(unsigned)RTRI__BVH_LMASK(RTRI__BVH_LAND(pos, neg)) & ((1u << RTRI__BVH_LANES) - 1u);
#else
    int pass[RTRI__BVH_LANES];
    unsigned mask = 0;
    int k;
    for (k = 0; k < RTRI__BVH_LANES; k++) {
        RTRI__REAL a0 = X0[k] - ox, b0 = Y0[k] - oy, c0 = Z0[k] - oz;
        RTRI__REAL a1 = X1[k] - ox, b1 = Y1[k] - oy, c1 = Z1[k] - oz;
        RTRI__REAL a2 = X2[k] - ox, b2 = Y2[k] - oy, c2 = Z2[k] - oz;
        RTRI__REAL x0 = a0 - sx * c0, y0 = b0 - sy * c0;
        RTRI__REAL x1 = a1 - sx * c1, y1 = b1 - sy * c1;
        RTRI__REAL x2 = a2 - sx * c2, y2 = b2 - sy * c2;
        RTRI__REAL e0 = x2 * y1 - y2 * x1, e1 = x0 * y2 - y0 * x2, e2 = x1 * y0 - y1 * x0;
        RTRI__REAL m = a0 < 0 ? -a0 : a0, g, bound;
        g = b0 < 0 ? -b0 : b0; m = g > m ? g : m;
        g = c0 < 0 ? -c0 : c0; m = g > m ? g : m;
        g = a1 < 0 ? -a1 : a1; m = g > m ? g : m;
        g = b1 < 0 ? -b1 : b1; m = g > m ? g : m;
        g = c1 < 0 ? -c1 : c1; m = g > m ? g : m;
        g = a2 < 0 ? -a2 : a2; m = g > m ? g : m;
        g = b2 < 0 ? -b2 : b2; m = g > m ? g : m;
        g = c2 < 0 ? -c2 : c2; m = g > m ? g : m;
        bound = gam * m * m + tiny;
        pass[k] = !(((e0 > bound) | (e1 > bound) | (e2 > bound)) &
                    ((e0 < -bound) | (e1 < -bound) | (e2 < -bound)));
    }
    for (k = 0; k < RTRI__BVH_LANES; k++) mask |= (unsigned)pass[k] << k;
    return mask;
#endif
}

/* The leaf: the lanes the filter keeps, each by the scalar watertight
   test; the closest hit, ties at equal t to the lowest input index (the
   brute-force loop's answer).  Returns 1 when an any-hit query is done. */
RTRI_DEF int RTRI__FN(rtri__bvh_leaf)(const RTRI__TYPE(rtri_bvh) *bvh, uint32_t ref,
                                   const RTRI__TYPE(rtri__wtray) *wt,
                                   RTRI__TYPE(rtri_ray) *test, unsigned flags,
                                   RTRI__TYPE(rtri_hit) *best, size_t *besti, int *found)
{
    size_t block = (ref & ~RTRI__BVH_LEAF) >> 3, count = (ref & 7u) + 1;
    const RTRI__TYPE(rtri__bvh_leaf) *leaf = bvh->leaves + block;
    const size_t *index = bvh->index + block * RTRI__BVH_LANES;
    unsigned mask = RTRI__FN(rtri__bvh_leaf_filter)(leaf, wt) & ((1u << count) - 1u);
    size_t k;
    for (k = 0; mask; k++, mask >>= 1) {
        RTRI__TYPE(rtri_hit) h;
        RTRI__TYPE(rtri_vec3) a, b, c;
        if (!(mask & 1u)) continue;
#ifdef RTRI_BVH_STATS
        rtri_bvh_stat_tris++;
#endif
        a.x = leaf->v[0][k]; a.y = leaf->v[1][k]; a.z = leaf->v[2][k];
        b.x = leaf->v[3][k]; b.y = leaf->v[4][k]; b.z = leaf->v[5][k];
        c.x = leaf->v[6][k]; c.y = leaf->v[7][k]; c.z = leaf->v[8][k];
        if (!RTRI__FN(rtri__wt_test)(wt, test, a, b, c, flags, &h)) continue;
        if (*found && !(h.t < best->t || index[k] < *besti)) continue;
        *best = h;
        *besti = index[k];
        *found = 1;
        if (flags & RTRI_ANY_HIT) return 1;
        /* the next test admits t equal to the best (for the index tie rule),
           nothing beyond it */
        test->tmax = RTRI__FN(rtri__next_up)(h.t);
    }
    return 0;
}

/* the box tests' view of one axis of the ray direction d */
RTRI_DEF void RTRI__FN(rtri__bvh_axis)(RTRI__TYPE(rtri__bvh_ray) *br, int axis, RTRI__REAL d)
{
    int neg = signbit(d) != 0; /* by the sign bit: -0 enters at the high end */
    RTRI__REAL inv = (RTRI__REAL)1 / d;
    /* 1/d overflowed for a nonzero d: NaN skips this slab */
    inv = (rtri__bvh_abs(inv) <= RTRI__REAL_MAX) | (d == 0) ? inv : (RTRI__REAL)NAN;
    br->inv[axis] = inv;
    br->step[axis] = neg ? -1 : 1;
    br->near_row[axis] = 2 * axis + neg;
    br->far_row[axis] = 2 * axis + 1 - neg;
}

RTRI_DEF int RTRI__FN(rtri_bvh_intersect)(const RTRI__TYPE(rtri_bvh) *bvh,
                                        const RTRI__TYPE(rtri_ray) *ray, unsigned flags,
                                        RTRI__TYPE(rtri_hit) *hit, size_t *index)
{
    RTRI__TYPE(rtri__wtray) wt;
    RTRI__TYPE(rtri__bvh_ray) br;
    RTRI__TYPE(rtri_ray) test;
    RTRI__TYPE(rtri_hit) best;
    uint32_t stack_ref[RTRI__BVH_STACK];
    RTRI__REAL stack_t[RTRI__BVH_STACK];
    size_t sp = 0, besti = 0;
    RTRI__REAL cull = ray->tmax; /* boxes entered beyond this are skipped */
    int found = 0;
    if (!bvh || !ray || !hit || !bvh->nodes) return 0;
    if (!RTRI__FN(rtri__wt_setup)(&wt, ray)) return 0;
    if (!(ray->tmin <= ray->tmax)) return 0; /* also NaN */
    br.org[0] = ray->org.x;
    br.org[1] = ray->org.y;
    br.org[2] = ray->org.z;
    /* NaN or infinite origin: a miss (the direction was checked above) */
    if (!((br.org[0] - br.org[0]) + (br.org[1] - br.org[1]) + (br.org[2] - br.org[2]) == 0)) return 0;
    br.org_reach = rtri__bvh_max(rtri__bvh_max(rtri__bvh_abs(br.org[0]), rtri__bvh_abs(br.org[1])),
                                 rtri__bvh_abs(br.org[2]));
    RTRI__FN(rtri__bvh_axis)(&br, 0, ray->dir.x);
    RTRI__FN(rtri__bvh_axis)(&br, 1, ray->dir.y);
    RTRI__FN(rtri__bvh_axis)(&br, 2, ray->dir.z);
    br.tmin = ray->tmin;
    test = *ray;
    best.t = best.u = best.v = 0;
    best.front = 0;
    stack_ref[sp] = 0;
    stack_t[sp] = ray->tmin;
    sp++;
    while (sp) {
        uint32_t ref;
        RTRI__REAL tn;
        sp--;
        ref = stack_ref[sp];
        tn = stack_t[sp];
        /* the box was entered before a closer hit was found */
        if (found && !(tn <= cull)) continue;
        for (;;) {
            RTRI__REAL tnear[RTRI__BVH_WIDTH];
            unsigned mask;
            int k, nhit = 0, order[RTRI__BVH_WIDTH];
            const RTRI__TYPE(rtri__bvh_node) *node;
            if (ref & RTRI__BVH_LEAF) {
                if (RTRI__FN(rtri__bvh_leaf)(bvh, ref, &wt, &test, flags, &best,
                                             &besti, &found))
                    goto done;
                if (found) cull = RTRI__FN(rtri__bvh_cull_beyond)(best.t);
                break;
            }
            node = bvh->nodes + ref;
#ifdef RTRI_BVH_STATS
            rtri_bvh_stat_nodes++;
#endif
            mask = RTRI__FN(rtri__bvh_boxes)(node, &br, found ? cull : ray->tmax, tnear);
            if (!mask) break;
            /* one child entered (the usual case): descend */
            k = rtri__bvh_lowest_bit(mask);
            mask &= mask - 1;
            if (!mask) {
                ref = node->child[k];
                continue;
            }
            /* two: the farther onto the stack, descend into the nearer */
            {
                int j = rtri__bvh_lowest_bit(mask);
                mask &= mask - 1;
                if (!mask) {
                    int nearer = tnear[j] < tnear[k] ? j : k, farther = j + k - nearer;
                    stack_ref[sp] = node->child[farther];
                    stack_t[sp] = tnear[farther];
                    sp++;
                    ref = node->child[nearer];
                    continue;
                }
                order[0] = k;
                order[1] = j;
                nhit = 2;
            }
            /* more: all onto the stack ordered by entry distance, nearest on
               top (insertion sort, most first) */
            while (mask) {
                int j = nhit++, c = rtri__bvh_lowest_bit(mask);
                mask &= mask - 1;
                order[j] = c;
                while (j > 0 && tnear[order[j - 1]] > tnear[order[j]]) {
                    int t = order[j];
                    order[j] = order[j - 1];
                    order[j - 1] = t;
                    j--;
                }
            }
            for (k = nhit - 1; k > 0; k--) {
                stack_ref[sp] = node->child[order[k]];
                stack_t[sp] = tnear[order[k]];
                sp++;
            }
            ref = node->child[order[0]];
        }
    }
done:
    if (!found) return 0;
    if (flags & RTRI_NO_UV) {
        hit->t = best.t;
        hit->front = best.front;
    } else {
        *hit = best;
    }
    if (index) *index = besti;
    return 1;
}

#endif /* RTRI__BVH_PASS */
#endif /* RTRI_BVH_DRAFT_H */
