// inside_bench.cpp - point in mesh: rtri_bvh_inside_f/_d beside CGAL's
// Side_of_triangle_mesh (Epick: exact predicates, inexact constructions;
// its AABB tree) and rtri's brute-force loop, on closed meshes.  Prints,
// per mesh and family, errors (against rtri_inside_brute_d / _f, exact for
// every input: tests/exact checks it against GMP) beside queries per
// second on one thread (median of the repetitions; the ratio to CGAL is
// taken per repetition in this process, then its median), and the build
// times (rtri BVH, CGAL tree: construction plus the first query, which
// builds it).
//
// Usage: rtri_inside_bench [--queries N] [--reps R] [--data DIR] [--extra DIR]
//   --data: folder with spot.obj (data/meshes), --extra: fandisk.obj (optional)
// Exit status 1 when any rtri query disagrees with the exact reference.
#include <rtri.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include "../tools/gen_mesh.h"

#ifdef RTRI_HAVE_CGAL
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Side_of_triangle_mesh.h>
#include <CGAL/Surface_mesh.h>
typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef CGAL::Surface_mesh<K::Point_3> CgMesh;
typedef CGAL::Side_of_triangle_mesh<CgMesh, K> CgSide;
#endif

namespace {

double now()
{
    return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

struct Mesh {
    std::string name;
    std::vector<double> v;
    std::vector<float> vf;
    std::vector<unsigned> t;
};

bool from_gen(Mesh &m, int ok, rtri_mesh &g, const char *name)
{
    if (!ok) {
        std::printf("%s: %s\n", name, g.error);
        return false;
    }
    m.name = name;
    m.v.assign(g.pos, g.pos + 3 * g.nverts);
    for (double &x : m.v) x = static_cast<double>(static_cast<float>(x)); // float-exact
    m.vf.assign(m.v.begin(), m.v.end());
    m.t.assign(g.tri, g.tri + 3 * g.ntris);
    rtri_mesh_free(&g);
    return true;
}

uint64_t rng = 0x9e3779b97f4a7c15ull;
double unif()
{
    rng ^= rng << 13;
    rng ^= rng >> 7;
    rng ^= rng << 17;
    return static_cast<double>(rng >> 11) * (1.0 / 9007199254740992.0);
}

enum { F_RANDOM, F_VERTEX, F_NEAR, F_COUNT };
const char *fam_name[F_COUNT] = {"random in box", "+x ray through a vertex", "1e-6 off surface"};

std::vector<double> queries(const Mesh &m, int fam, size_t n)
{
    double lo[3] = {HUGE_VAL, HUGE_VAL, HUGE_VAL}, hi[3] = {-HUGE_VAL, -HUGE_VAL, -HUGE_VAL};
    size_t nv = m.v.size() / 3, nt = m.t.size() / 3;
    for (size_t i = 0; i < nv; i++)
        for (int k = 0; k < 3; k++) {
            lo[k] = std::min(lo[k], m.v[3 * i + k]);
            hi[k] = std::max(hi[k], m.v[3 * i + k]);
        }
    double diag = std::sqrt((hi[0] - lo[0]) * (hi[0] - lo[0]) + (hi[1] - lo[1]) * (hi[1] - lo[1]) +
                            (hi[2] - lo[2]) * (hi[2] - lo[2]));
    std::vector<double> q(3 * n);
    for (size_t i = 0; i < n; i++) {
        double *p = &q[3 * i];
        size_t t = static_cast<size_t>(unif() * static_cast<double>(nt)) % nt;
        const double *a = &m.v[3 * m.t[3 * t]], *b = &m.v[3 * m.t[3 * t + 1]], *c = &m.v[3 * m.t[3 * t + 2]];
        if (fam == F_RANDOM) {
            for (int k = 0; k < 3; k++) p[k] = lo[k] - 0.05 * (hi[k] - lo[k]) + 1.1 * (hi[k] - lo[k]) * unif();
        } else if (fam == F_VERTEX) {
            for (int k = 0; k < 3; k++) p[k] = a[k];
            p[0] = static_cast<double>(static_cast<float>(a[0] - (unif() - 0.3) * diag));
        } else {
            double u = unif(), w = unif();
            if (u + w > 1) { u = 1 - u; w = 1 - w; }
            double nx = (b[1] - a[1]) * (c[2] - a[2]) - (b[2] - a[2]) * (c[1] - a[1]);
            double ny = (b[2] - a[2]) * (c[0] - a[0]) - (b[0] - a[0]) * (c[2] - a[2]);
            double nz = (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0]);
            double l = std::sqrt(nx * nx + ny * ny + nz * nz);
            double off = 1e-6 * diag * ((i & 1) ? 1 : -1) / (l > 0 ? l : 1);
            for (int k = 0; k < 3; k++) p[k] = a[k] + u * (b[k] - a[k]) + w * (c[k] - a[k]);
            p[0] += off * nx;
            p[1] += off * ny;
            p[2] += off * nz;
        }
    }
    return q;
}

double median(std::vector<double> x)
{
    std::sort(x.begin(), x.end());
    return x.empty() ? 0 : x[x.size() / 2];
}

long total_errors = 0;

void run(const Mesh &m, size_t nq, int reps)
{
    size_t nv = m.v.size() / 3, nt = m.t.size() / 3;
    rtri_bvhf bf;
    rtri_bvhd bd;
    double t0 = now();
    int rc = rtri_bvh_build_f(&bf, m.vf.data(), nv, 0, m.t.data(), 0, nt, 0);
    double build_f = now() - t0;
    t0 = now();
    rc |= rtri_bvh_build_d(&bd, m.v.data(), nv, 0, m.t.data(), 0, nt, 0);
    double build_d = now() - t0;
    if (rc) {
        std::printf("%s: BVH build failed\n", m.name.c_str());
        total_errors++;
        return;
    }
    double build_cgal = 0;
#ifdef RTRI_HAVE_CGAL
    CgMesh cm;
    std::vector<CgMesh::Vertex_index> vi(nv);
    for (size_t i = 0; i < nv; i++) vi[i] = cm.add_vertex(K::Point_3(m.v[3 * i], m.v[3 * i + 1], m.v[3 * i + 2]));
    for (size_t i = 0; i < nt; i++) cm.add_face(vi[m.t[3 * i]], vi[m.t[3 * i + 1]], vi[m.t[3 * i + 2]]);
    t0 = now();
    CgSide side(cm);
    {
        // the first query inside the bounding box builds the tree (one
        // outside the box returns before building it)
        double c[3] = {0, 0, 0};
        for (size_t i = 0; i < nv; i++)
            for (int k = 0; k < 3; k++) c[k] += m.v[3 * i + k] / static_cast<double>(nv);
        (void)side(K::Point_3(c[0], c[1], c[2]));
    }
    build_cgal = now() - t0;
#endif
    std::printf("\n%s: %zu triangles; build: rtri BVH float %.3f ms, double %.3f ms", m.name.c_str(), nt,
                1e3 * build_f, 1e3 * build_d);
#ifdef RTRI_HAVE_CGAL
    std::printf(", CGAL AABB tree %.3f ms", 1e3 * build_cgal);
#endif
    std::printf("\n  %-24s %8s | %-22s | %-22s | %-14s | %-16s\n", "family", "queries", "rtri_bvh_inside_f",
                "rtri_bvh_inside_d", "CGAL", "brute force d");
    std::printf("  %-24s %8s | %10s %5s %5s | %10s %5s %5s | %8s %5s | %9s %6s\n", "", "", "q/s", "xCGAL",
                "err", "q/s", "xCGAL", "err", "q/s", "err", "q/s", "");
    for (int f = 0; f < F_COUNT; f++) {
        std::vector<double> q = queries(m, f, nq);
        std::vector<float> qf(q.begin(), q.end());
        std::vector<int> want(nq), want_f(nq);
        for (size_t i = 0; i < nq; i++) {
            want[i] = rtri_inside_brute_d(m.v.data(), nv, m.t.data(), nt, &q[3 * i]);
            want_f[i] = rtri_inside_brute_f(m.vf.data(), nv, m.t.data(), nt, &qf[3 * i]);
        }
        long err_f = 0, err_d = 0, err_c = 0;
        std::vector<double> qs_f, qs_d, qs_c, r_f, r_d;
        volatile int sink = 0;
        for (int r = 0; r < reps; r++) {
            t0 = now();
            for (size_t i = 0; i < nq; i++) {
                int g = rtri_bvh_inside_f(&bf, &qf[3 * i]);
                if (r == 0 && g != want_f[i]) err_f++;
                sink = sink + g;
            }
            double tf = now() - t0;
            t0 = now();
            for (size_t i = 0; i < nq; i++) {
                int g = rtri_bvh_inside_d(&bd, &q[3 * i]);
                if (r == 0 && g != want[i]) err_d++;
                sink = sink + g;
            }
            double td = now() - t0;
            qs_f.push_back(static_cast<double>(nq) / tf);
            qs_d.push_back(static_cast<double>(nq) / td);
#ifdef RTRI_HAVE_CGAL
            t0 = now();
            for (size_t i = 0; i < nq; i++) {
                CGAL::Bounded_side s = side(K::Point_3(q[3 * i], q[3 * i + 1], q[3 * i + 2]));
                int g = s == CGAL::ON_BOUNDED_SIDE ? 1 : s == CGAL::ON_BOUNDARY ? RTRI_ON_SURFACE : 0;
                if (r == 0 && g != want[i]) err_c++;
                sink = sink + g;
            }
            double tc = now() - t0;
            qs_c.push_back(static_cast<double>(nq) / tc);
            r_f.push_back(tc / tf);
            r_d.push_back(tc / td);
#endif
        }
        // the brute force on a tenth of the queries (it is O(triangles))
        size_t nb = std::max<size_t>(1, nq / 10);
        t0 = now();
        for (size_t i = 0; i < nb; i++) sink = sink + rtri_inside_brute_d(m.v.data(), nv, m.t.data(), nt, &q[3 * i]);
        double qs_b = static_cast<double>(nb) / (now() - t0);
        (void)sink;
        std::printf("  %-24s %8zu | %10.0f %5.2f %5ld | %10.0f %5.2f %5ld | %8.0f %5ld | %9.0f\n", fam_name[f], nq,
                    median(qs_f), median(r_f), err_f, median(qs_d), median(r_d), err_d, median(qs_c), err_c, qs_b);
        total_errors += err_f + err_d;
    }
    rtri_bvh_free_f(&bf);
    rtri_bvh_free_d(&bd);
}

bool load(Mesh &m, const char *dir, const char *file)
{
    std::string path = std::string(dir) + "/" + file;
    rtri_mesh g;
    if (!rtri_mesh_load(&g, path.c_str())) {
        std::printf("%s: %s\n", path.c_str(), g.error);
        return false;
    }
    return from_gen(m, 1, g, file);
}

} // namespace

int main(int argc, char **argv)
{
    size_t nq = 20000;
    int reps = 5;
    const char *data = nullptr, *extra = nullptr;
    for (int i = 1; i < argc; i++) {
        if (!std::strcmp(argv[i], "--queries") && i + 1 < argc) nq = static_cast<size_t>(std::atol(argv[++i]));
        else if (!std::strcmp(argv[i], "--reps") && i + 1 < argc) reps = std::atoi(argv[++i]);
        else if (!std::strcmp(argv[i], "--data") && i + 1 < argc) data = argv[++i];
        else if (!std::strcmp(argv[i], "--extra") && i + 1 < argc) extra = argv[++i];
        else {
            std::fprintf(stderr, "usage: %s [--queries N] [--reps R] [--data DIR] [--extra DIR]\n", argv[0]);
            return 2;
        }
    }
    if (nq < 1 || reps < 1) return 2;
#ifdef RTRI_HAVE_CGAL
    std::printf("rtri_inside_bench: %zu queries per family, %d repetitions, one thread; CGAL %s\n", nq, reps,
                CGAL_VERSION_STR);
#else
    std::printf("rtri_inside_bench: %zu queries per family, %d repetitions, one thread; no CGAL\n", nq, reps);
#endif
    std::printf("errors: against rtri_inside_brute_d/_f (exact); q/s: median; xCGAL: median of per-repetition "
                "ratios; rtri batch path %s\n", RTRI_BATCH_PATH);
    Mesh m;
    rtri_mesh g;
    if (data && load(m, data, "spot.obj")) run(m, nq, reps);
    if (from_gen(m, rtri_gen_icosphere(&g, 3), g, "icosphere 3")) run(m, nq, reps);
    if (from_gen(m, rtri_gen_icosphere(&g, 6), g, "icosphere 6")) run(m, nq, reps);
    if (from_gen(m, rtri_gen_torus(&g, 64, 32, 1.0, 0.35), g, "torus 64x32")) run(m, nq, reps);
    if (from_gen(m, rtri_gen_box(&g), g, "box (12 triangles)")) run(m, nq, reps);
    if (extra && load(m, extra, "fandisk.obj")) run(m, nq, reps);
    std::printf("\n%s: %ld rtri errors\n", total_errors ? "FAIL" : "ok", total_errors);
    return total_errors ? 1 : 0;
}
