# Cross-compiling for 64-bit Arm Linux with Debian's cross compiler, running
# the programs (CTest included) under QEMU user mode:
#   apt-get install gcc-aarch64-linux-gnu g++-aarch64-linux-gnu qemu-user libc6-dev-arm64-cross
#   cmake -S . -B build/aarch64 -G Ninja -DCMAKE_TOOLCHAIN_FILE=cmake/aarch64-linux-gnu.cmake \
#         -DRTRI_BUILD_BENCH=OFF
#   cmake --build build/aarch64 -j2 && ctest --test-dir build/aarch64
# For correctness only: timings under QEMU say nothing about Arm hardware.
set(CMAKE_SYSTEM_NAME Linux)
set(CMAKE_SYSTEM_PROCESSOR aarch64)

set(RTRI_CROSS_PREFIX aarch64-linux-gnu- CACHE STRING "prefix of the cross tools")
set(RTRI_CROSS_SYSROOT /usr/aarch64-linux-gnu CACHE PATH "the target's libraries (for QEMU and find_*)")
set(CMAKE_C_COMPILER ${RTRI_CROSS_PREFIX}gcc)
set(CMAKE_CXX_COMPILER ${RTRI_CROSS_PREFIX}g++)

# libraries, headers and CMake packages come from the target's tree only, so
# the host's x86-64 GMP, Embree, cglm or GLM config are never picked up (the
# parts that need them skip with a message); programs are the host's.
set(CMAKE_FIND_ROOT_PATH ${RTRI_CROSS_SYSROOT})
set(CMAKE_FIND_ROOT_PATH_MODE_PROGRAM NEVER)
set(CMAKE_FIND_ROOT_PATH_MODE_LIBRARY ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_INCLUDE ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_PACKAGE ONLY)

find_program(RTRI_QEMU_AARCH64 qemu-aarch64)
if(RTRI_QEMU_AARCH64)
  set(CMAKE_CROSSCOMPILING_EMULATOR ${RTRI_QEMU_AARCH64} -L ${RTRI_CROSS_SYSROOT})
else()
  message(WARNING "qemu-aarch64 not found (Debian: qemu-user): the tests will not run")
endif()

# tests/compile_check also compiles the header with clang for this target
set(RTRI_CLANG_TARGET aarch64-linux-gnu)
