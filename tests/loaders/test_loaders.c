/* Unit tests of tools/mesh.h: good OBJ and PLY files (every corner form,
   polygons, negative indices, ASCII / binary little and big endian, extra
   properties), malformed ones (missing, out-of-range and non-numeric
   indices, truncated binary PLY, ...) and, when a folder is given
   (RTRI_MESH_DIR), the real meshes in it.  Files are written by this program into the
   folder given as argv[1].
   usage: test_loaders TMPDIR [MESHDIR...] */
#include "../../tools/mesh.h"
#include "../rtri_test.h"

static const char *g_dir = ".";

static void path_of(char *out, size_t n, const char *name)
{
    snprintf(out, n, "%s/%s", g_dir, name);
}

static int write_file(const char *name, const void *data, size_t size)
{
    char p[1024];
    FILE *f;
    path_of(p, sizeof p, name);
    f = fopen(p, "wb");
    if (!f) return 0;
    if (size && fwrite(data, 1, size, f) != size) { fclose(f); return 0; }
    return fclose(f) == 0;
}

static int load_text(rtri_mesh *m, const char *name, const char *text)
{
    char p[1024];
    int ok;
    CHECK(write_file(name, text, strlen(text)), "cannot write %s", name);
    path_of(p, sizeof p, name);
    ok = rtri_mesh_load(m, p);
    return ok;
}

/* a failed load must leave an empty mesh and a message naming the file and
   (for text formats) the line; want is a substring the message must hold */
static void expect_error(const char *name, const char *text, size_t size, const char *want)
{
    rtri_mesh m;
    char p[1024];
    int ok;
    CHECK(write_file(name, text, size), "cannot write %s", name);
    path_of(p, sizeof p, name);
    ok = rtri_mesh_load(&m, p);
    CHECK(!ok, "%s: loaded a malformed file", name);
    CHECK(m.pos == NULL && m.tri == NULL && m.nverts == 0 && m.ntris == 0, "%s: mesh not empty on error", name);
    CHECK(strstr(m.error, p) != NULL, "%s: message lacks the path: \"%s\"", name, m.error);
    CHECK(strstr(m.error, want) != NULL, "%s: message \"%s\" lacks \"%s\"", name, m.error, want);
    if (ok) rtri_mesh_free(&m);
}
#define EXPECT_ERROR(name, text, want) expect_error(name, text, strlen(text), want)

static int tri_is(const rtri_mesh *m, size_t t, uint32_t a, uint32_t b, uint32_t c)
{
    return t < m->ntris && m->tri[3 * t] == a && m->tri[3 * t + 1] == b && m->tri[3 * t + 2] == c;
}

static void test_obj_good(void)
{
    rtri_mesh m;
    /* 5 vertices; faces in all four corner forms, a quad and a pentagon
       (fanned), negative indices, comments, CRLF, vertex colours, w */
    const char *text =
        "# a comment\r\n"
        "mtllib x.mtl\n"
        "o thing\n"
        "v 0 0 0\n"
        "v 1 0 0 1.0\n"
        "v 1 1 0 0.5 0.5 0.5\r\n"
        "  v   0 1 0\n"
        "v -2.5e-3 1e2 +3\n"
        "vt 0 0\nvt 1 0\nvt 1 1\n"
        "vn 0 0 1\n"
        "g group\ns 1\nusemtl m\n"
        "f 1 2 3\n"
        "f 1/1 2/2 3/3\n"
        "f 1//1 2//1 3//1\n"
        "f 1/1/1 2/2/1 3/3/1\r\n"
        "f -5 -4 -3\n"
        "f 1 2 3 4\n"
        "f 1/1/1 2/2/1 3/3/1 4/1/1 5/2/1 # a trailing comment\n"
        "l 1 2\n";
    int ok = load_text(&m, "good.obj", text);
    CHECK(ok, "good.obj: %s", m.error);
    if (!ok) return;
    CHECK(m.nverts == 5, "nverts %zu", m.nverts);
    /* 5 single triangles + quad (2) + pentagon (3) */
    CHECK(m.ntris == 10, "ntris %zu", m.ntris);
    CHECK(tri_is(&m, 0, 0, 1, 2) && tri_is(&m, 1, 0, 1, 2) && tri_is(&m, 2, 0, 1, 2) && tri_is(&m, 3, 0, 1, 2),
          "corner forms");
    CHECK(tri_is(&m, 4, 0, 1, 2), "negative indices");
    CHECK(tri_is(&m, 5, 0, 1, 2) && tri_is(&m, 6, 0, 2, 3), "quad fan");
    CHECK(tri_is(&m, 7, 0, 1, 2) && tri_is(&m, 8, 0, 2, 3) && tri_is(&m, 9, 0, 3, 4), "pentagon fan");
    CHECK(m.pos[12] == -2.5e-3 && m.pos[13] == 1e2 && m.pos[14] == 3.0, "v 5 = %g %g %g", m.pos[12], m.pos[13],
          m.pos[14]);
    CHECK(m.pos[3] == 1 && m.pos[4] == 0 && m.pos[5] == 0, "w ignored");
    CHECK(m.pos[6] == 1 && m.pos[7] == 1 && m.pos[8] == 0, "colours ignored");
    CHECK(m.error[0] == '\0', "error set on success");
    rtri_mesh_free(&m);

    /* negative indices relative to the vertices read so far */
    ok = load_text(&m, "neg.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf -3 -2 -1\nv 5 5 5\nf -1 -2 -3\n");
    CHECK(ok, "neg.obj: %s", m.error);
    if (ok) {
        CHECK(m.ntris == 2 && tri_is(&m, 0, 0, 1, 2) && tri_is(&m, 1, 3, 2, 1), "relative indices");
        rtri_mesh_free(&m);
    }
}

static void test_obj_bad(void)
{
    const char *v3 = "v 0 0 0\nv 1 0 0\nv 0 1 0\n";
    char buf[512];
#define BAD(file, extra, want)                                \
    do {                                                      \
        snprintf(buf, sizeof buf, "%s%s", v3, extra);         \
        EXPECT_ERROR(file, buf, want);                        \
    } while (0)
    BAD("missing.obj", "f 1 2\n", ":4: face has 2 corners");
    BAD("empty_face.obj", "f\n", ":4: face has 0 corners");
    BAD("range.obj", "f 1 2 4\n", ":4: vertex index 4 out of range");
    BAD("zero.obj", "f 0 1 2\n", ":4: vertex index 0 out of range");
    BAD("negrange.obj", "f -4 1 2\n", ":4: vertex index -4 out of range");
    BAD("forward.obj", "f 1 2 4\nv 1 1 1\n", ":4: vertex index 4 out of range");
    BAD("nonnum.obj", "f 1 2 x\n", ":4: face corner 3: expected an index");
    BAD("nonnum2.obj", "f 1 2 3a\n", ":4: face corner 3: unexpected");
    BAD("nonnum3.obj", "f 1 2 1.5\n", ":4: face corner 3: unexpected");
    BAD("noslashindex.obj", "f 1 2 /1\n", ":4: face corner 3: expected an index");
    BAD("vtrange.obj", "vt 0 0\nf 1/1 2/2 3/1\n", ":5: texture index 2 out of range");
    BAD("vnrange.obj", "f 1//1 2//1 3//1\n", ":4: normal index 1 out of range");
    BAD("hugeindex.obj", "f 1 2 99999999999999999999999\n", ":4: face corner 3: expected an index");
    BAD("shortv.obj", "v 1 2\nf 1 2 3\n", ":4: vertex needs 3 finite numbers (coordinate 3");
    BAD("badv.obj", "v 1 abc 2\n", ":4: vertex needs 3 finite numbers (coordinate 2");
    BAD("nanv.obj", "v nan 0 0\n", ":4: vertex needs 3 finite numbers (coordinate 1");
    BAD("infv.obj", "v 0 0 1e999\n", ":4: vertex needs 3 finite numbers (coordinate 3");
    BAD("notri.obj", "", "no triangles");
    expect_error("nul2.obj", "v 0 0 0\nv 1\0 0 0\n", 17, ":2: NUL byte");
#undef BAD
    {
        rtri_mesh m;
        char p[1024];
        path_of(p, sizeof p, "does-not-exist.obj");
        CHECK(!rtri_mesh_load(&m, p) && strstr(m.error, "cannot open") && strstr(m.error, p),
              "missing file: %s", m.error);
    }
}

/* ---- PLY writer for the tests (independent of the loader) ---- */

static void put_bytes(unsigned char **w, const void *x, size_t n, int big)
{
    size_t i;
    for (i = 0; i < n; i++) (*w)[i] = ((const unsigned char *)x)[big ? n - 1 - i : i];
    *w += n;
}

/* a random mesh written as binary PLY: x y z as float or double plus an
   extra uchar property and an extra double before them, faces as
   list <ctype> <itype>, plus an extra element at the end */
typedef struct {
    size_t nv, nt;
    double *pos;
    uint32_t *tri;
} ref_mesh;

static size_t make_binary_ply(unsigned char *out, const ref_mesh *r, int dbl, int big, int uchar_count,
                              const char *listname)
{
    unsigned char *w = out;
    size_t i;
    w += sprintf((char *)w,
                 "ply\nformat %s 1.0\ncomment made by test_loaders\nelement vertex %zu\n"
                 "property double quality\nproperty %s x\nproperty %s y\nproperty %s z\n"
                 "property uchar red\nelement face %zu\nproperty list %s %s %s\n"
                 "element extra 2\nproperty short s\nend_header\n",
                 big ? "binary_big_endian" : "binary_little_endian", r->nv, dbl ? "double" : "float",
                 dbl ? "float64" : "float32", dbl ? "double" : "float", r->nt, uchar_count ? "uchar" : "int",
                 uchar_count ? "int" : "uint", listname);
    for (i = 0; i < r->nv; i++) {
        double q = 0.25 * (double)i;
        unsigned char red = (unsigned char)i;
        int k;
        put_bytes(&w, &q, 8, big);
        for (k = 0; k < 3; k++) {
            if (dbl) put_bytes(&w, &r->pos[3 * i + k], 8, big);
            else {
                float f = (float)r->pos[3 * i + k];
                put_bytes(&w, &f, 4, big);
            }
        }
        put_bytes(&w, &red, 1, big);
    }
    for (i = 0; i < r->nt; i++) {
        int k;
        if (uchar_count) {
            unsigned char c = 3;
            put_bytes(&w, &c, 1, big);
            for (k = 0; k < 3; k++) {
                int32_t v = (int32_t)r->tri[3 * i + k];
                put_bytes(&w, &v, 4, big);
            }
        } else {
            int32_t c = 3;
            put_bytes(&w, &c, 4, big);
            for (k = 0; k < 3; k++) put_bytes(&w, &r->tri[3 * i + k], 4, big);
        }
    }
    for (i = 0; i < 2; i++) {
        int16_t s = (int16_t)(-7 * (int)i);
        put_bytes(&w, &s, 2, big);
    }
    return (size_t)(w - out);
}

static void test_ply_binary(void)
{
    rtri_test_rng rng = {12345};
    ref_mesh r;
    unsigned char *buf;
    size_t i, cap;
    int variant;
    r.nv = 50;
    r.nt = 80;
    r.pos = (double *)malloc(3 * r.nv * sizeof(double));
    r.tri = (uint32_t *)malloc(3 * r.nt * sizeof(uint32_t));
    cap = 2048 + r.nv * 64 + r.nt * 32;
    buf = (unsigned char *)malloc(cap);
    if (!r.pos || !r.tri || !buf) { CHECK(0, "out of memory"); return; }
    /* float-representable values so the float variant round-trips exactly */
    for (i = 0; i < 3 * r.nv; i++) r.pos[i] = (double)(float)(rtri_test_uniform(&rng) * 200.0 - 100.0);
    for (i = 0; i < 3 * r.nt; i++) r.tri[i] = (uint32_t)(rtri_test_next(&rng) % r.nv);
    for (variant = 0; variant < 8; variant++) {
        int dbl = variant & 1, big = (variant >> 1) & 1, uc = (variant >> 2) & 1;
        size_t n = make_binary_ply(buf, &r, dbl, big, uc, uc ? "vertex_indices" : "vertex_index");
        char name[64], p[1024];
        rtri_mesh m;
        int ok, same = 1;
        snprintf(name, sizeof name, "bin%d.ply", variant);
        CHECK(write_file(name, buf, n), "write %s", name);
        path_of(p, sizeof p, name);
        ok = rtri_mesh_load(&m, p);
        CHECK(ok, "%s: %s", name, m.error);
        if (!ok) continue;
        CHECK(m.nverts == r.nv && m.ntris == r.nt, "%s: counts %zu %zu", name, m.nverts, m.ntris);
        for (i = 0; i < 3 * r.nv && i < 3 * m.nverts; i++) same &= m.pos[i] == r.pos[i];
        for (i = 0; i < 3 * r.nt && i < 3 * m.ntris; i++) same &= m.tri[i] == r.tri[i];
        CHECK(same, "%s: content differs", name);
        rtri_mesh_free(&m);

        if (variant == 0) {
            /* every truncation of the body is detected, at every length */
            size_t hdr = (size_t)(strstr((char *)buf, "end_header\n") - (char *)buf) + 11, cut;
            int all = 1, msgs = 1;
            for (cut = hdr; cut < n; cut++) {
                rtri_mesh t;
                int tok = rtri_mesh_load_memory(&t, buf, cut, "cut.ply");
                if (tok) { all = 0; rtri_mesh_free(&t); }
                else if (!strstr(t.error, "truncated") || !strstr(t.error, "cut.ply")) msgs = 0;
            }
            CHECK(all, "a truncated binary PLY loaded");
            CHECK(msgs, "a truncated binary PLY gave a message without \"truncated\"");
            expect_error("trunc.ply", (const char *)buf, n - 1, "truncated");
            /* an index out of range in binary: set the first face's first index */
            {
                unsigned char *b2 = (unsigned char *)malloc(n);
                size_t at = hdr + r.nv * (8 + 12 + 1) + 4; /* after count (int) */
                uint32_t bad = (uint32_t)r.nv;
                if (b2) {
                    memcpy(b2, buf, n);
                    memcpy(b2 + at, &bad, 4); /* little endian host assumed by this check */
                    {
                        uint16_t one = 1;
                        unsigned char c1;
                        memcpy(&c1, &one, 1);
                        if (c1 == 1) expect_error("binrange.ply", (const char *)b2, n, "out of range");
                    }
                    free(b2);
                }
            }
        }
    }
    free(r.pos);
    free(r.tri);
    free(buf);
}

static void test_ply_ascii(void)
{
    rtri_mesh m;
    const char *text =
        "ply\r\nformat ascii 1.0\r\ncomment crlf header\r\nobj_info x\r\n"
        "element vertex 5\r\nproperty float x\r\nproperty float y\r\nproperty double z\r\n"
        "property float nx\r\nproperty uchar red\r\n"
        "element face 3\r\nproperty uchar flags\r\nproperty list uchar int vertex_indices\r\n"
        "property float quality\r\n"
        "element edge 1\r\nproperty int vertex1\r\nproperty int vertex2\r\n"
        "end_header\r\n"
        "0 0 0 1.5 255\r\n1 0 0 0 0\r\n1 1 0 0 0\r\n0 1 0 0 0\r\n"
        "-1e-3 2.5 3 0 0\r\n"
        "0 3 0 1 2 0.5\r\n7 4 0 1 2 3 1.5\r\n1 5 0 1 2 3 4 2.5\r\n"
        "0 1\r\n";
    int ok = load_text(&m, "good.ply", text);
    CHECK(ok, "good.ply: %s", m.error);
    if (ok) {
        CHECK(m.nverts == 5 && m.ntris == 1 + 2 + 3, "counts %zu %zu", m.nverts, m.ntris);
        CHECK(tri_is(&m, 0, 0, 1, 2) && tri_is(&m, 1, 0, 1, 2) && tri_is(&m, 2, 0, 2, 3) &&
                  tri_is(&m, 3, 0, 1, 2) && tri_is(&m, 4, 0, 2, 3) && tri_is(&m, 5, 0, 3, 4),
              "fans");
        CHECK(m.pos[12] == (double)-1e-3f && m.pos[13] == 2.5 && m.pos[14] == 3, "v4 = %.9g %g %g", m.pos[12],
              m.pos[13], m.pos[14]);
        rtri_mesh_free(&m);
    }
    /* an element without properties and a huge count holds no bytes: it must
       not cost a loop over its count (found by fuzzing: a timeout) */
    ok = load_text(&m, "emptyelem.ply",
                   "ply\nformat binary_little_endian 1.0\nelement nothing 100000000000000000\n"
                   "element vertex 0\nproperty float x\nproperty float y\nproperty float z\nend_header\n");
    CHECK(!ok && strstr(m.error, "no triangles"), "emptyelem.ply: %s", m.error);
    /* property order other than x y z, vertex_index, float stored as text */
    ok = load_text(&m, "order.ply",
                   "ply\nformat ascii 1.0\nelement vertex 3\nproperty float z\nproperty float y\n"
                   "property float x\nelement face 1\nproperty list int int vertex_index\nend_header\n"
                   "1 2 3\n4 5 6\n7 8 9\n3 2 1 0\n");
    CHECK(ok, "order.ply: %s", m.error);
    if (ok) {
        CHECK(m.pos[0] == 3 && m.pos[1] == 2 && m.pos[2] == 1 && tri_is(&m, 0, 2, 1, 0), "order");
        rtri_mesh_free(&m);
    }
}

static void test_ply_bad(void)
{
    const char *h = "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
                    "property float z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n";
    char buf[1024];
#define BAD(file, body, want)                                 \
    do {                                                      \
        snprintf(buf, sizeof buf, "%s%s", h, body);           \
        EXPECT_ERROR(file, buf, want);                        \
    } while (0)
    /* the body starts on line 10 */
    BAD("range.ply", "0 0 0\n1 0 0\n0 1 0\n3 0 1 3\n", ":13: face 0: vertex index 3 out of range");
    BAD("negidx.ply", "0 0 0\n1 0 0\n0 1 0\n3 0 -1 2\n", ":13: face 0: vertex index -1 out of range");
    BAD("nonnum.ply", "0 0 0\n1 zero 0\n0 1 0\n3 0 1 2\n", ":11: item 1 of element 0: not a number");
    BAD("nonnumidx.ply", "0 0 0\n1 0 0\n0 1 0\n3 0 1 b\n", ":13: item 0 of element 1: not a number");
    BAD("floatidx.ply", "0 0 0\n1 0 0\n0 1 0\n3 0 1 2.5\n", ":13: item 0 of element 1: not a number");
    BAD("missing.ply", "0 0 0\n1 0 0\n0 1 0\n3 0 1\n", "truncated");
    BAD("twocorners.ply", "0 0 0\n1 0 0\n0 1 0\n2 0 1\n", "face 0 has 2 corners");
    BAD("shortv.ply", "0 0 0\n1 0 0\n0 1\n", "truncated");
    BAD("nanv.ply", "0 0 0\nnan 0 0\n0 1 0\n3 0 1 2\n", ":11: item 1 of element 0: not a number");
#undef BAD
    EXPECT_ERROR("noend.ply", "ply\nformat ascii 1.0\nelement vertex 3\n", "no end_header");
    /* a damaged first line is a bad PLY file, not an OBJ file without triangles */
    EXPECT_ERROR("firstline.ply", "ply format ascii 1.0\nelement vertex 0\nend_header\n", ":1: not a PLY file");
    EXPECT_ERROR("upper.ply", "PLY\nformat ascii 1.0\nelement vertex 0\nend_header\n", ":1: not a PLY file");
    EXPECT_ERROR("named.PLY", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n", ":1: not a PLY file");
    EXPECT_ERROR("magic.obj", "ply \nformat ascii 1.0\nend_header\n", ":1: not a PLY file");
    EXPECT_ERROR("fmt.ply", "ply\nformat binary_middle_endian 1.0\nend_header\n", ":2: unknown format");
    EXPECT_ERROR("nofmt.ply", "ply\nelement vertex 0\nend_header\n", "no format line");
    EXPECT_ERROR("noxyz.ply",
                 "ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nproperty float y\nend_header\n0 0\n",
                 "lacks x, y or z");
    EXPECT_ERROR("type.ply", "ply\nformat ascii 1.0\nelement vertex 1\nproperty float128 x\nend_header\n",
                 ":4: unknown property type");
    EXPECT_ERROR("count.ply", "ply\nformat ascii 1.0\nelement vertex abc\nend_header\n", ":3: element needs");
    EXPECT_ERROR("huge.ply",
                 "ply\nformat binary_little_endian 1.0\nelement vertex 1000000000000\nproperty float x\n"
                 "property float y\nproperty float z\nend_header\n",
                 "truncated");
    EXPECT_ERROR("noface.ply",
                 "ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nproperty float y\nproperty float "
                 "z\nelement face 1\nproperty list uchar int other\nend_header\n0 0 0\n3 0 0 0\n",
                 "no vertex_indices list");
    EXPECT_ERROR("header.ply", "ply\nformat ascii 1.0\nbogus line\nend_header\n", ":3: unknown header line");
}

/* random byte damage to good files: every load either succeeds with indices
   in range or fails with a message; run under ASan this is the crash test */
static void test_damage(void)
{
    const char *obj = "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nvt 0 0\nf 1/1 2/1 3/1 4/1\nf -1 -2 -3\n";
    const char *ply = "ply\nformat ascii 1.0\nelement vertex 4\nproperty float x\nproperty float y\n"
                      "property float z\nelement face 2\nproperty list uchar int vertex_indices\nend_header\n"
                      "0 0 0\n1 0 0\n1 1 0\n0 1 0\n3 0 1 2\n4 0 1 2 3\n";
    const char *src[2];
    rtri_test_rng rng = {777};
    int s, it, bad = 0, silent = 0;
    src[0] = obj;
    src[1] = ply;
    for (s = 0; s < 2; s++) {
        size_t n = strlen(src[s]);
        for (it = 0; it < 3000; it++) {
            char b[512];
            rtri_mesh m;
            int k, nd = 1 + (int)(rtri_test_next(&rng) % 4);
            size_t len = n, i;
            memcpy(b, src[s], n);
            for (k = 0; k < nd; k++) {
                unsigned long long x = rtri_test_next(&rng);
                b[x % n] = "0123456789 -/\n.ex\0"[(x >> 32) % 18];
            }
            if (rtri_test_next(&rng) % 4 == 0) len = (size_t)(rtri_test_next(&rng) % n);
            if (rtri_mesh_load_memory(&m, b, len, "damaged")) {
                for (i = 0; i < 3 * m.ntris; i++) bad += m.tri[i] >= m.nverts;
                for (i = 0; i < 3 * m.nverts; i++) bad += !(fabs(m.pos[i]) <= DBL_MAX);
                rtri_mesh_free(&m);
            } else {
                silent += m.error[0] == '\0' || strstr(m.error, "damaged") == NULL;
            }
        }
    }
    CHECK(bad == 0, "%d out-of-range indices or non-finite coordinates after damage", bad);
    CHECK(silent == 0, "%d failures without a message", silent);
}

/* counts from ../shared/meshes/SOURCES.md (computed by its authors); each
   file is looked for in the folders in order; spot.obj travels with the
   repository (data/meshes) and must be found, the others are extras */
static void test_real(char **dirs, int ndirs)
{
    static const struct { const char *file; size_t ntris, nverts; } real[] = {
        {"spot.obj", 5856, 2930},
        {"fandisk.obj", 12946, 6475},
        {"stanford-bunny.obj", 69451, 35947},
        {"dragon_vrip_res3.ply", 47794, 22998},
        {"teapot.obj", 6320, 3644},
    };
    size_t k;
    for (k = 0; k < sizeof real / sizeof real[0]; k++) {
        char p[1024];
        rtri_mesh m;
        FILE *f = NULL;
        int d;
        for (d = 0; d < ndirs && !f; d++) {
            snprintf(p, sizeof p, "%s/%s", dirs[d], real[k].file);
            f = fopen(p, "rb");
        }
        if (!f) {
            CHECK(k != 0, "%s not found in the %d folders given (it is in data/meshes)", real[k].file, ndirs);
            if (k != 0) printf("skip %s: not in the folders given (an extra mesh)\n", real[k].file);
            continue;
        }
        fclose(f);
        if (!rtri_mesh_load(&m, p)) {
            CHECK(0, "%s", m.error);
            continue;
        }
        CHECK(m.ntris == real[k].ntris && m.nverts == real[k].nverts, "%s: %zu triangles, %zu vertices",
              real[k].file, m.ntris, m.nverts);
        rtri_mesh_free(&m);
    }
}

int main(int argc, char **argv)
{
    if (argc > 1) g_dir = argv[1];
    test_obj_good();
    test_obj_bad();
    test_ply_ascii();
    test_ply_bad();
    test_ply_binary();
    test_damage();
    if (argc > 2) test_real(argv + 2, argc - 2);
    else printf("skip real meshes: no mesh folder given\n");
    return rtri_test_summary("loaders");
}
