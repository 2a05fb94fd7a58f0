# Embree, for the bench (bench/kernels_embree.c) and the accuracy peers
# (tests/accuracy/peer_embree.c): one search for both, included by the top
# level CMakeLists.txt.
#
#   RTRI_EMBREE          auto: Embree 4, else Embree 3 (whichever CMake finds
#                        first); 4 or 3: that major version or a configure
#                        error; OFF: no Embree.
#   RTRI_EMBREE_RUNTIME  a folder holding a newer C library's program loader
#                        (ld-linux*.so.*) and libc, libstdc++, libgcc_s, for an
#                        Embree built against a newer C library than this
#                        system's (Debian trixie's Embree 4 on Debian 12):
#                        tools/fetch_embree4.sh prints it.
#
# Sets RTRI_EMBREE_FOUND, RTRI_EMBREE_VERSION, RTRI_EMBREE_MAJOR, or
# RTRI_EMBREE_WHY (why not), and the interface target rtri_embree: link it to
# use Embree; it defines RTRI_EMBREE_MAJOR (3 or 4, which header to include).
#
# A found Embree is used only after a small program linked with it has run:
# it builds a one-triangle scene, must hit it, and checks that the library's
# version is the header's.  An Embree that cannot run is a configure warning
# (auto) or error (4 or 3), never a test suite that fails to start.

set(RTRI_EMBREE "auto" CACHE STRING "Embree for the bench and accuracy peers: auto (4, else 3), 4, 3 or OFF")
set_property(CACHE RTRI_EMBREE PROPERTY STRINGS auto 4 3 OFF)
set(RTRI_EMBREE_RUNTIME "" CACHE PATH
    "folder with a newer C library's loader and libraries, to run an Embree built for it (tools/fetch_embree4.sh)")

set(RTRI_EMBREE_FOUND OFF)
set(RTRI_EMBREE_WHY "")
string(TOUPPER "${RTRI_EMBREE}" _re_mode)

if(_re_mode STREQUAL "OFF")
  set(RTRI_EMBREE_WHY "RTRI_EMBREE=OFF at configure time")
elseif(NOT _re_mode MATCHES "^(AUTO|3|4)$")
  message(FATAL_ERROR "RTRI_EMBREE=${RTRI_EMBREE}: expected auto, 4, 3 or OFF")
else()
  # Embree 3 and 4 both export a target named embree: only one can be looked
  # for in this scope, so "auto" takes the first found, runnable or not.
  if(_re_mode STREQUAL "AUTO")
    find_package(embree 4 CONFIG QUIET)
    if(NOT embree_FOUND)
      find_package(embree 3 CONFIG QUIET)
    endif()
  else()
    find_package(embree ${_re_mode} CONFIG QUIET)
  endif()
  if(NOT embree_FOUND)
    if(_re_mode STREQUAL "AUTO")
      set(RTRI_EMBREE_WHY "find_package(embree 4) and find_package(embree 3) failed at configure time")
    else()
      message(FATAL_ERROR "RTRI_EMBREE=${RTRI_EMBREE}: find_package(embree ${RTRI_EMBREE}) failed; "
                          "for Embree 4 on Debian 12 run tools/fetch_embree4.sh PREFIX and pass the arguments it prints")
    endif()
  endif()
endif()

if(embree_FOUND)
  string(REGEX MATCH "^[0-9]+" RTRI_EMBREE_MAJOR "${embree_VERSION}")
  set(RTRI_EMBREE_VERSION "${embree_VERSION}")
  get_target_property(_re_lib embree LOCATION)
  get_filename_component(_re_libdir "${_re_lib}" DIRECTORY)

  set(_re_link_options "")
  if(RTRI_EMBREE_RUNTIME)
    file(GLOB _re_loader "${RTRI_EMBREE_RUNTIME}/ld-linux*.so.*")
    if(NOT _re_loader OR NOT EXISTS "${RTRI_EMBREE_RUNTIME}/libc.so.6")
      message(FATAL_ERROR "RTRI_EMBREE_RUNTIME=${RTRI_EMBREE_RUNTIME} lacks ld-linux*.so.* or libc.so.6")
    endif()
    list(GET _re_loader 0 _re_loader)
    set(_re_link_options
      # that C library's loader runs the program (a loader and its libc must match) ...
      "LINKER:--dynamic-linker=${_re_loader}"
      # ... and its folder is on the RPATH: DT_RPATH, not DT_RUNPATH, because
      # only DT_RPATH is searched for the libraries' own dependencies too
      # (libembree4 needs libstdc++ and libc from there)
      "LINKER:--disable-new-dtags" "LINKER:-rpath,${RTRI_EMBREE_RUNTIME}"
      # the linker resolves Embree's symbols against this system's older libc
      # and libstdc++, which lack some; the loader checks them when it runs
      "LINKER:--allow-shlib-undefined")
  endif()

  # does a program linked with it run, with the right library?
  set(_re_key "${_re_lib}|${RTRI_EMBREE_RUNTIME}|${RTRI_EMBREE_MAJOR}")
  if(NOT _re_key STREQUAL "${RTRI__EMBREE_CHECKED_KEY}")
    unset(RTRI__EMBREE_RUNS CACHE)
  endif()
  set(RTRI__EMBREE_CHECKED_KEY "${_re_key}" CACHE INTERNAL "")
  set(_re_probe ${PROJECT_BINARY_DIR}/CMakeFiles/rtri_embree_probe.c)
  file(WRITE ${_re_probe} "/* written by cmake/rtri_embree.cmake */
#include <embree${RTRI_EMBREE_MAJOR}/rtcore.h>
#include <math.h>
int main(void)
{
    RTCDevice dev = rtcNewDevice(\"threads=1\");
    RTCScene scene;
    RTCGeometry g;
    float *vb;
    unsigned *ib;
    struct RTCRayHit rh;
    int i, ok;
    if (!dev) return 2;
    if (rtcGetDeviceProperty(dev, RTC_DEVICE_PROPERTY_VERSION) != RTC_VERSION) return 3;
    scene = rtcNewScene(dev);
    g = rtcNewGeometry(dev, RTC_GEOMETRY_TYPE_TRIANGLE);
    vb = (float *)rtcSetNewGeometryBuffer(g, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3, 4 * sizeof(float), 3);
    ib = (unsigned *)rtcSetNewGeometryBuffer(g, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3, 3 * sizeof(unsigned), 1);
    if (!vb || !ib) return 4;
    for (i = 0; i < 12; i++) vb[i] = 0;
    vb[4] = 1; vb[9] = 1; /* (0,0,0) (1,0,0) (0,1,0) */
    ib[0] = 0; ib[1] = 1; ib[2] = 2;
    rtcCommitGeometry(g);
    rtcAttachGeometry(scene, g);
    rtcReleaseGeometry(g);
    rtcCommitScene(scene);
    rh.ray.org_x = 0.25f; rh.ray.org_y = 0.25f; rh.ray.org_z = 1;
    rh.ray.dir_x = 0; rh.ray.dir_y = 0; rh.ray.dir_z = -1;
    rh.ray.tnear = 0; rh.ray.tfar = (float)HUGE_VAL; rh.ray.time = 0;
    rh.ray.mask = (unsigned)-1; rh.ray.id = 0; rh.ray.flags = 0;
    rh.hit.geomID = RTC_INVALID_GEOMETRY_ID; rh.hit.primID = RTC_INVALID_GEOMETRY_ID;
    rh.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
#if RTC_VERSION_MAJOR >= 4
    rtcIntersect1(scene, &rh, NULL);
#else
    {
        struct RTCIntersectContext ctx;
        rtcInitIntersectContext(&ctx);
        rtcIntersect1(scene, &ctx, &rh);
    }
#endif
    /* the ray starts 1 above the plane z = 0 of the triangle: t = 1, up to
       Embree's reciprocal-based division (a few float ulps of 2^-23 each) */
    ok = rh.hit.geomID == 0 && rh.hit.primID == 0 && fabsf(rh.ray.tfar - 1.0f) <= 1e-6f;
    rtcReleaseScene(scene);
    rtcReleaseDevice(dev);
    return ok ? 0 : 5;
}
")
  if(NOT DEFINED RTRI__EMBREE_RUNS)
    try_run(_re_run _re_compiled ${PROJECT_BINARY_DIR}/CMakeFiles/rtri_embree_probe ${_re_probe}
            LINK_LIBRARIES embree
            LINK_OPTIONS ${_re_link_options} "LINKER:-rpath,${_re_libdir}"
            COMPILE_OUTPUT_VARIABLE _re_cout RUN_OUTPUT_VARIABLE _re_rout)
    if(_re_compiled AND _re_run STREQUAL "0")
      set(RTRI__EMBREE_RUNS ON CACHE INTERNAL "")
    else()
      set(RTRI__EMBREE_RUNS OFF CACHE INTERNAL "")
      if(NOT _re_compiled)
        string(REGEX MATCHALL "[^\n]*(undefined reference|error)[^\n]*" _re_err "${_re_cout}")
        list(SUBLIST _re_err 0 4 _re_err)
        string(REPLACE ";" "\n  " _re_err "${_re_err}")
        set(_re_what "a program linked with it does not link:\n  ${_re_err}")
      else()
        set(_re_what "a program linked with it exits with ${_re_run}: ${_re_rout}")
      endif()
      if(NOT RTRI_EMBREE_RUNTIME)
        string(APPEND _re_what "\nIf it was built for a newer C library, set RTRI_EMBREE_RUNTIME "
                               "(tools/fetch_embree4.sh fetches one and prints the arguments); "
                               "RTRI_EMBREE=3 takes Embree 3 instead.")
      endif()
      set(RTRI__EMBREE_WHAT "${_re_what}" CACHE INTERNAL "")
    endif()
  endif()

  if(RTRI__EMBREE_RUNS)
    set(RTRI_EMBREE_FOUND ON)
    add_library(rtri_embree INTERFACE)
    target_link_libraries(rtri_embree INTERFACE embree)
    target_link_options(rtri_embree INTERFACE ${_re_link_options})
    target_compile_definitions(rtri_embree INTERFACE RTRI_EMBREE_MAJOR=${RTRI_EMBREE_MAJOR})
    target_include_directories(rtri_embree INTERFACE ${PROJECT_SOURCE_DIR}/tools) # embree_ray.h
    if(RTRI_EMBREE_RUNTIME)
      message(STATUS "rtri: Embree ${RTRI_EMBREE_VERSION} (${_re_lib}), run with the C library in ${RTRI_EMBREE_RUNTIME}")
    else()
      message(STATUS "rtri: Embree ${RTRI_EMBREE_VERSION} (${_re_lib})")
    endif()
  else()
    set(RTRI_EMBREE_WHY "Embree ${RTRI_EMBREE_VERSION} found in ${_re_libdir} but unusable (see the configure log)")
    if(_re_mode STREQUAL "AUTO")
      message(WARNING "rtri: Embree ${RTRI_EMBREE_VERSION} (${_re_lib}) is left out: ${RTRI__EMBREE_WHAT}")
    else()
      message(FATAL_ERROR "rtri: Embree ${RTRI_EMBREE_VERSION} (${_re_lib}) cannot be used: ${RTRI__EMBREE_WHAT}")
    endif()
  endif()
endif()
if(NOT RTRI_EMBREE_FOUND)
  message(STATUS "rtri: no Embree: ${RTRI_EMBREE_WHY}")
endif()
