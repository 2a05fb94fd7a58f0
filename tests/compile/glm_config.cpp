// RTRI_GLM and RTRI_NO_GLM: the overloads exist (RTRI_HAS_GLM) exactly when
// GLM is visible and not turned off.  -DGLM_FIRST includes GLM before rtri.h;
// -DEXPECT_GLM says the overloads must be there.
#ifdef GLM_FIRST
#include <glm/glm.hpp>
#endif
#include "rtri.h"
#if defined(EXPECT_GLM) && !defined(RTRI_HAS_GLM)
#error "GLM overloads expected"
#endif
#if !defined(EXPECT_GLM) && defined(RTRI_HAS_GLM)
#error "GLM overloads not expected"
#endif
int main()
{
#ifdef EXPECT_GLM
    rtri_rayf r = rtri::make_ray(glm::vec3(1, 0, 0), glm::vec3(-0.2f, 0, 1));
    rtri_hitf h;
    return rtri::watertight(r, glm::vec3(-2, 2, 6), glm::vec3(2, 2, 6), glm::vec3(0, -4, 6), h) ? 0 : 1;
#else
    return 0;
#endif
}
