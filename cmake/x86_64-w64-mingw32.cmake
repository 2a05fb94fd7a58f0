# Cross-compiling for 64-bit Windows with MinGW-w64, the programs (CTest
# included) run under Wine:
#   apt-get install gcc-mingw-w64-x86-64-posix g++-mingw-w64-x86-64-posix wine64
#   cmake --workflow --preset test-mingw
# Headless: Wine needs no display for console programs.  Its first start
# creates the prefix (RTRI_WINEPREFIX, in the build tree), about 15 s.
set(CMAKE_SYSTEM_NAME Windows)
set(CMAKE_SYSTEM_PROCESSOR AMD64)

set(RTRI_CROSS_PREFIX x86_64-w64-mingw32- CACHE STRING "prefix of the cross tools")
set(RTRI_CROSS_SYSROOT /usr/x86_64-w64-mingw32 CACHE PATH "the target's libraries")
set(CMAKE_C_COMPILER ${RTRI_CROSS_PREFIX}gcc-posix)
set(CMAKE_CXX_COMPILER ${RTRI_CROSS_PREFIX}g++-posix)
set(CMAKE_RC_COMPILER ${RTRI_CROSS_PREFIX}windres)
# one self-contained .exe each: no libgcc/libstdc++/winpthread DLLs to find under Wine
set(CMAKE_EXE_LINKER_FLAGS_INIT "-static")

set(CMAKE_FIND_ROOT_PATH ${RTRI_CROSS_SYSROOT})
set(CMAKE_FIND_ROOT_PATH_MODE_PROGRAM NEVER)
set(CMAKE_FIND_ROOT_PATH_MODE_LIBRARY ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_INCLUDE ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_PACKAGE ONLY)

find_program(RTRI_WINE64 NAMES wine64 PATHS /usr/lib/wine NO_DEFAULT_PATH)
find_program(RTRI_WINE64 NAMES wine64 wine)
if(RTRI_WINE64)
  set(RTRI_WINEPREFIX ${CMAKE_BINARY_DIR}/wineprefix CACHE PATH "the Wine prefix of the tests")
  set(CMAKE_CROSSCOMPILING_EMULATOR env WINEDEBUG=-all WINEPREFIX=${RTRI_WINEPREFIX} ${RTRI_WINE64})
else()
  message(WARNING "wine64 not found (Debian: wine64): the tests will not run")
endif()
