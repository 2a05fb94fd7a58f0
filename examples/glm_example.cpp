// glm_example.cpp - rtri from C++ with GLM types: include GLM first and the
// rtri::moller / rtri::plane / rtri::watertight overloads take glm::vec3.
#include <glm/glm.hpp>
#include "rtri.h"
#include <cstdio>

int main()
{
    // The seed document's third example, in double.
    glm::dvec3 v0(-10, -2.3, 0), v1(4.4, 20.3, 9.5), v2(9.8, -10, 0);
    rtri_rayd ray = rtri::make_ray(glm::dvec3(0, 0, 0), glm::dvec3(0.68, -1.14, 1.82));
    rtri_hitd hit;
    if (!rtri::watertight(ray, v0, v1, v2, hit)) {
        std::printf("no hit\n");
        return 1;
    }
    glm::dvec3 p = rtri::hit_point(ray, hit);
    std::printf("hit (%.2f, %.2f, %.2f) at distance %.2f\n", p.x, p.y, p.z,
                rtri::hit_distance(ray, hit));
    return 0;
}
