// test_glm.cpp - the GLM overloads give exactly the answers of the C routines.
#include <glm/glm.hpp>
#include "rtri.h"
extern "C" {
#include "rtri_test.h"
}
#include <cstring>

// One body for both precisions: random rays at random triangles, every overload
// against its C routine, bit for bit (they are thin wrappers, so any difference is a bug).
template <typename T, typename Vec, typename Ray, typename Hit, typename Plane,
          int (*Moller)(const Ray *, decltype(rtri::vec(Vec())), decltype(rtri::vec(Vec())), decltype(rtri::vec(Vec())), unsigned, Hit *),
          int (*Water)(const Ray *, decltype(rtri::vec(Vec())), decltype(rtri::vec(Vec())), decltype(rtri::vec(Vec())), unsigned, Hit *),
          int (*Prep)(Plane *, decltype(rtri::vec(Vec())), decltype(rtri::vec(Vec())), decltype(rtri::vec(Vec()))),
          int (*Plan)(const Ray *, const Plane *, unsigned, Hit *)>
static void run(const char *prec)
{
    rtri_test_rng rng = {99};
    int hits = 0;
    for (int n = 0; n < 3000; n++) {
        Vec p[5];
        for (auto &q : p)
            q = Vec(T(rtri_test_uniform(&rng) * 2 - 1), T(rtri_test_uniform(&rng) * 2 - 1),
                    T(rtri_test_uniform(&rng) * 2 - 1));
        unsigned flags = unsigned(n % 3); // 0, RTRI_CULL_BACK, RTRI_CULL_FRONT
        Ray ray = rtri::make_ray(p[3], (p[0] + p[1] + p[2]) / T(3) - p[3] + p[4] / T(4));
        Ray cray = ray;
        Hit a, b;
        std::memset(&a, 0, sizeof a);
        std::memset(&b, 0, sizeof b);
        bool ok = rtri::moller(ray, p[0], p[1], p[2], a, flags);
        int cok = Moller(&cray, rtri::vec(p[0]), rtri::vec(p[1]), rtri::vec(p[2]), flags, &b);
        CHECK(ok == (cok != 0) && std::memcmp(&a, &b, sizeof a) == 0, "%s moller case %d", prec, n);
        hits += ok;
        ok = rtri::watertight(ray, p[0], p[1], p[2], a, flags);
        cok = Water(&cray, rtri::vec(p[0]), rtri::vec(p[1]), rtri::vec(p[2]), flags, &b);
        CHECK(ok == (cok != 0) && std::memcmp(&a, &b, sizeof a) == 0, "%s watertight case %d", prec, n);
        if (ok) {
            // hit_point: org + t*dir, computed here independently in the same precision
            Vec hp = rtri::hit_point(ray, a), want = p[3] + a.t * ((p[0] + p[1] + p[2]) / T(3) - p[3] + p[4] / T(4));
            CHECK(hp == want, "%s hit_point case %d", prec, n);
        }
        Plane t1, t2;
        bool pok = rtri::plane_prepare(t1, p[0], p[1], p[2]);
        int cpok = Prep(&t2, rtri::vec(p[0]), rtri::vec(p[1]), rtri::vec(p[2]));
        CHECK(pok == (cpok != 0) && std::memcmp(&t1, &t2, sizeof t1) == 0, "%s prepare case %d", prec, n);
        ok = rtri::plane(ray, t1, a, flags);
        cok = Plan(&cray, &t2, flags, &b);
        CHECK(ok == (cok != 0) && std::memcmp(&a, &b, sizeof a) == 0, "%s plane case %d", prec, n);
        glm::vec<3, T, glm::defaultp> back = rtri::to_glm(rtri::vec(p[0]));
        CHECK(back == p[0], "to_glm round trip");
    }
    CHECK(hits > 300, "%s: enough hits (%d)", prec, hits);
}

int main()
{
    run<float, glm::vec3, rtri_rayf, rtri_hitf, rtri_planef, rtri_moller_f, rtri_watertight_f,
        rtri_plane_prepare_f, rtri_plane_f>("float");
    run<double, glm::dvec3, rtri_rayd, rtri_hitd, rtri_planed, rtri_moller_d, rtri_watertight_d,
        rtri_plane_prepare_d, rtri_plane_d>("double");
    return rtri_test_summary("test_glm");
}
