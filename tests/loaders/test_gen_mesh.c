/* test_gen_mesh.c - the generated meshes of tools/gen_mesh.h: closed (every
   edge shared by exactly two triangles, in opposite directions), outward
   (positive signed volume close to the analytic one, and every triangle's
   normal pointing away from the surface's inside), the genus by Euler's
   formula, deterministic, and the closedness check itself able to fail.
   usage: test_gen_mesh [--large]  (--large: also the 1.5 M triangle sphere) */
#include <math.h>
#include <string.h>
#include "../rtri_test.h"
#include "../../tools/gen_mesh.h"

static const double PI = 3.14159265358979323846;

/* signed volume (divergence theorem) and the number of triangles whose
   normal has a negative dot product with outward(centroid) */
static double volume(const rtri_mesh *m, void (*outward)(const double *c, double *o), size_t *inward,
                     size_t *degenerate)
{
    double vol = 0;
    size_t i;
    *inward = *degenerate = 0;
    for (i = 0; i < m->ntris; i++) {
        const double *a = m->pos + 3 * m->tri[3 * i], *b = m->pos + 3 * m->tri[3 * i + 1];
        const double *c = m->pos + 3 * m->tri[3 * i + 2];
        double e1[3], e2[3], n[3], ctr[3], o[3];
        int k;
        for (k = 0; k < 3; k++) {
            e1[k] = b[k] - a[k];
            e2[k] = c[k] - a[k];
            ctr[k] = (a[k] + b[k] + c[k]) / 3;
        }
        n[0] = e1[1] * e2[2] - e1[2] * e2[1];
        n[1] = e1[2] * e2[0] - e1[0] * e2[2];
        n[2] = e1[0] * e2[1] - e1[1] * e2[0];
        if (!(n[0] * n[0] + n[1] * n[1] + n[2] * n[2] > 0)) (*degenerate)++;
        vol += a[0] * (b[1] * c[2] - b[2] * c[1]) + a[1] * (b[2] * c[0] - b[0] * c[2]) +
               a[2] * (b[0] * c[1] - b[1] * c[0]); /* 6 times the tetrahedron's */
        if (!outward) continue;
        outward(ctr, o);
        if (n[0] * o[0] + n[1] * o[1] + n[2] * o[2] <= 0) (*inward)++;
    }
    return vol / 6;
}

static void from_origin(const double *c, double *o) { memcpy(o, c, 3 * sizeof(double)); }
static void from_box_centre(const double *c, double *o)
{
    int k;
    for (k = 0; k < 3; k++) o[k] = c[k] - 0.5;
}
static double g_R; /* the torus' centre circle */
static void from_circle(const double *c, double *o)
{
    double l = sqrt(c[0] * c[0] + c[1] * c[1]);
    o[0] = c[0] - g_R * c[0] / l;
    o[1] = c[1] - g_R * c[1] / l;
    o[2] = c[2];
}

/* closed, Euler characteristic, every vertex used, outward, volume */
static void check_mesh(const char *name, const rtri_mesh *m, int euler, void (*outward)(const double *, double *),
                       double vol_lo, double vol_hi)
{
    char why[200];
    size_t i, inward, degenerate, unused = 0;
    unsigned char *used = (unsigned char *)calloc(m->nverts ? m->nverts : 1, 1);
    double vol;
    CHECK(rtri_mesh_closed(m, why, sizeof why), "%s: not closed: %s", name, why);
    /* closed: E = 3F/2, so V - E + F = V - F/2 */
    CHECK(m->ntris % 2 == 0 && (long)m->nverts - (long)(m->ntris / 2) == euler, "%s: V %zu, F %zu: V - E + F = %ld, want %d",
          name, m->nverts, m->ntris, (long)m->nverts - (long)(m->ntris / 2), euler);
    for (i = 0; i < 3 * m->ntris; i++)
        if (m->tri[i] < m->nverts) used[m->tri[i]] = 1;
    for (i = 0; i < m->nverts; i++) unused += !used[i];
    free(used);
    CHECK(unused == 0, "%s: %zu unused vertices", name, unused);
    for (i = 0; i < 3 * m->nverts; i++)
        if (!(fabs(m->pos[i]) < 1e30)) break;
    CHECK(i == 3 * m->nverts, "%s: a non-finite coordinate", name);
    vol = volume(m, outward, &inward, &degenerate);
    CHECK(inward == 0, "%s: %zu triangles face inwards", name, inward);
    CHECK(degenerate == 0, "%s: %zu zero-area triangles", name, degenerate);
    CHECK(vol >= vol_lo && vol <= vol_hi, "%s: volume %.9g outside [%.9g, %.9g]", name, vol, vol_lo, vol_hi);
    printf("%-28s %9zu triangles %9zu vertices, volume %.6f, closed, outward\n", name, m->ntris, m->nverts, vol);
}

static int same_mesh(const rtri_mesh *a, const rtri_mesh *b)
{
    return a->nverts == b->nverts && a->ntris == b->ntris &&
           memcmp(a->pos, b->pos, 3 * a->nverts * sizeof(double)) == 0 &&
           memcmp(a->tri, b->tri, 3 * a->ntris * sizeof(uint32_t)) == 0;
}

static void test_icospheres(void)
{
    int s;
    for (s = 0; s <= 5; s++) {
        rtri_mesh m, m2;
        char name[64];
        double h;
        size_t i, off = 0;
        CHECK(rtri_gen_icosphere(&m, s), "icosphere %d: %s", s, m.error);
        if (!m.ntris) continue;
        snprintf(name, sizeof name, "icosphere %d", s);
        CHECK(m.ntris == (size_t)20 << (2 * s), "%s: %zu triangles", name, m.ntris);
        /* an inscribed polyhedron: inside the unit ball; its volume is at
           least that of the ball of the inradius 1 - h, h the largest
           distance of a triangle's plane from the sphere (edge^2 / 2 bound) */
        h = 0;
        for (i = 0; i < m.ntris; i++) {
            const double *a = m.pos + 3 * m.tri[3 * i], *b = m.pos + 3 * m.tri[3 * i + 1];
            double d2 = (a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) + (a[2] - b[2]) * (a[2] - b[2]);
            if (d2 / 2 > h) h = d2 / 2;
        }
        for (i = 0; i < m.nverts; i++)
            off += fabs(sqrt(m.pos[3 * i] * m.pos[3 * i] + m.pos[3 * i + 1] * m.pos[3 * i + 1] +
                             m.pos[3 * i + 2] * m.pos[3 * i + 2]) - 1) > 1e-15;
        CHECK(off == 0, "%s: %zu vertices off the unit sphere", name, off);
        check_mesh(name, &m, 2, from_origin, 4 * PI / 3 * pow(1 - h, 3), 4 * PI / 3);
        CHECK(rtri_gen_icosphere(&m2, s) && same_mesh(&m, &m2), "%s: not deterministic", name);
        rtri_mesh_free(&m2);
        rtri_mesh_free(&m);
    }
    {
        rtri_mesh m;
        CHECK(!rtri_gen_icosphere(&m, -1) && m.pos == NULL && strstr(m.error, "subdivisions"), "icosphere -1 accepted");
        CHECK(!rtri_gen_icosphere(&m, 11) && m.tri == NULL && m.error[0], "icosphere 11 accepted");
    }
}

static void test_tori(void)
{
    static const struct { int M, N; double R, r; } t[] = {{3, 3, 2, 1}, {16, 8, 1, 0.25}, {64, 32, 3, 1.25}, {97, 13, 1.5, 0.5}};
    size_t k;
    for (k = 0; k < sizeof t / sizeof t[0]; k++) {
        rtri_mesh m, m2;
        char name[64];
        double exact = 2 * PI * PI * t[k].R * t[k].r * t[k].r;
        snprintf(name, sizeof name, "torus %dx%d R %g r %g", t[k].M, t[k].N, t[k].R, t[k].r);
        CHECK(rtri_gen_torus(&m, t[k].M, t[k].N, t[k].R, t[k].r), "%s: %s", name, m.error);
        if (!m.ntris) continue;
        CHECK(m.ntris == 2 * (size_t)t[k].M * (size_t)t[k].N, "%s: %zu triangles", name, m.ntris);
        g_R = t[k].R;
        /* (the centre-circle direction is outward only on finer tori) */
        /* the polygonal torus: between the volumes of its inscribed
           polygons (cos of half the step angles) and the smooth torus */
        {
            double cm = cos(PI / t[k].M), cn = cos(PI / t[k].N);
            check_mesh(name, &m, 0, t[k].M >= 6 && t[k].N >= 6 ? from_circle : NULL, exact * cm * cm * cm * cn * cn * 0.9, exact * 1.0000001);
        }
        CHECK(rtri_gen_torus(&m2, t[k].M, t[k].N, t[k].R, t[k].r) && same_mesh(&m, &m2), "%s: not deterministic", name);
        rtri_mesh_free(&m2);
        rtri_mesh_free(&m);
    }
    {
        rtri_mesh m;
        CHECK(!rtri_gen_torus(&m, 2, 8, 1, 0.5) && m.error[0], "torus with 2 segments accepted");
        CHECK(!rtri_gen_torus(&m, 8, 8, 1, 1) && m.error[0], "torus with r = R accepted");
        CHECK(!rtri_gen_torus(&m, 8, 8, 1, NAN) && m.error[0], "torus with r NaN accepted");
    }
}

static void test_box(void)
{
    rtri_mesh m;
    size_t i, nonint = 0;
    CHECK(rtri_gen_box(&m), "box: %s", m.error);
    CHECK(m.ntris == 12 && m.nverts == 8, "box: %zu triangles, %zu vertices", m.ntris, m.nverts);
    for (i = 0; i < 3 * m.nverts; i++) nonint += m.pos[i] != 0 && m.pos[i] != 1;
    CHECK(nonint == 0, "box: %zu coordinates not 0 or 1", nonint);
    check_mesh("box", &m, 2, from_box_centre, 1, 1); /* exactly 1: integer arithmetic */
    rtri_mesh_free(&m);
}

static void test_noisy(size_t target)
{
    rtri_mesh m, m2;
    char name[64];
    size_t i, out = 0;
    snprintf(name, sizeof name, "noisy sphere %zu", target);
    CHECK(rtri_gen_noisy_sphere(&m, target, 7), "%s: %s", name, m.error);
    if (!m.ntris) return;
    CHECK(m.ntris >= 48 && (target < 100 || fabs((double)m.ntris - (double)target) <= 0.02 * (double)target),
          "%s: %zu triangles", name, m.ntris);
    for (i = 0; i < m.nverts; i++) {
        double r = sqrt(m.pos[3 * i] * m.pos[3 * i] + m.pos[3 * i + 1] * m.pos[3 * i + 1] + m.pos[3 * i + 2] * m.pos[3 * i + 2]);
        out += !(r >= 0.8 && r <= 1.2);
    }
    CHECK(out == 0, "%s: %zu vertices outside radius 0.8 ... 1.2", name, out);
    /* star-shaped around the origin: every triangle faces away from it */
    check_mesh(name, &m, 2, from_origin, 4 * PI / 3 * 0.5, 4 * PI / 3 * 1.73);
    CHECK(rtri_gen_noisy_sphere(&m2, target, 7) && same_mesh(&m, &m2), "%s: not deterministic", name);
    rtri_mesh_free(&m2);
    CHECK(rtri_gen_noisy_sphere(&m2, target, 8) && !same_mesh(&m, &m2), "%s: seed 8 gives the same mesh as seed 7", name);
    rtri_mesh_free(&m2);
    rtri_mesh_free(&m);
}

/* the check must catch a flipped, a missing and a duplicated triangle */
static void test_check_fails(void)
{
    rtri_mesh m;
    char why[200];
    uint32_t t;
    if (!rtri_gen_icosphere(&m, 2)) { CHECK(0, "%s", m.error); return; }
    t = m.tri[30]; m.tri[30] = m.tri[31]; m.tri[31] = t; /* flip triangle 10 */
    CHECK(!rtri_mesh_closed(&m, why, sizeof why) && why[0], "a flipped triangle passed");
    t = m.tri[30]; m.tri[30] = m.tri[31]; m.tri[31] = t;
    CHECK(rtri_mesh_closed(&m, why, sizeof why), "restored mesh: %s", why);
    m.ntris--; /* drop the last triangle: a hole */
    CHECK(!rtri_mesh_closed(&m, why, sizeof why) && strstr(why, "opposite"), "a hole passed (%s)", why);
    m.ntris++;
    memcpy(m.tri + 3, m.tri, 3 * sizeof(uint32_t)); /* triangle 1 = triangle 0 */
    CHECK(!rtri_mesh_closed(&m, why, sizeof why) && why[0], "a duplicated triangle passed");
    m.tri[3] = m.tri[4];
    CHECK(!rtri_mesh_closed(&m, why, sizeof why) && strstr(why, "repeats"), "a repeated vertex passed (%s)", why);
    rtri_mesh_free(&m);
}

int main(int argc, char **argv)
{
    int large = argc > 1 && strcmp(argv[1], "--large") == 0;
    test_box();
    test_icospheres();
    test_tori();
    test_noisy(10);
    test_noisy(5000);
    test_noisy(200000);
    if (large) test_noisy(1500000);
    else printf("the 1.5 M triangle noisy sphere: run with --large\n");
    test_check_fails();
    return rtri_test_summary("gen_mesh");
}
