# Cross-compiling for 32-bit x86 Linux with Debian's cross compiler:
#   apt-get install gcc-i686-linux-gnu g++-i686-linux-gnu libc6-dev-i386-cross
#   cmake --workflow --preset test-i686
# -msse2 -mfpmath=sse: float and double arithmetic in SSE registers, rounded
# to their own precision (FLT_EVAL_METHOD 0).  The x87 default (FLT_EVAL_METHOD
# 2) keeps excess precision that breaks the header's error bounds, so rtri.h
# refuses to compile there.  The programs run natively on an x86-64 kernel
# with 32-bit support, or under qemu-i386 where there is none.
set(CMAKE_SYSTEM_NAME Linux)
set(CMAKE_SYSTEM_PROCESSOR i686)

set(RTRI_CROSS_PREFIX i686-linux-gnu- CACHE STRING "prefix of the cross tools")
set(RTRI_CROSS_SYSROOT /usr/i686-linux-gnu CACHE PATH "the target's libraries (for find_* and QEMU)")
set(CMAKE_C_COMPILER ${RTRI_CROSS_PREFIX}gcc)
set(CMAKE_CXX_COMPILER ${RTRI_CROSS_PREFIX}g++)
set(CMAKE_C_FLAGS_INIT "-msse2 -mfpmath=sse")
set(CMAKE_CXX_FLAGS_INIT "-msse2 -mfpmath=sse")

# the target's tree only: the host's 64-bit GMP, Embree, cglm or GLM are never used
set(CMAKE_FIND_ROOT_PATH ${RTRI_CROSS_SYSROOT})
set(CMAKE_FIND_ROOT_PATH_MODE_PROGRAM NEVER)
set(CMAKE_FIND_ROOT_PATH_MODE_LIBRARY ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_INCLUDE ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_PACKAGE ONLY)

# the native variants of the tests (tests/CMakeLists.txt): SSE2 is the target baseline here
set(RTRI_TARGET_FLAGS "-msse2 -mfpmath=sse" CACHE STRING "flags of the native test variants")

# run natively when the kernel can (a test program of the build host is not
# available at this point, so ask for an emulator only when told)
option(RTRI_I686_QEMU "run the 32-bit programs under qemu-i386" OFF)
if(RTRI_I686_QEMU)
  find_program(RTRI_QEMU_I386 qemu-i386 REQUIRED)
  set(CMAKE_CROSSCOMPILING_EMULATOR ${RTRI_QEMU_I386} -L ${RTRI_CROSS_SYSROOT})
endif()
