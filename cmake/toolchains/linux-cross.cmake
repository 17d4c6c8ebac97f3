# Shared part of the ARM Linux toolchain files; include it after setting
# QUADGRASP_CROSS_TRIPLE (the GNU triple of Debian's cross compiler) and QUADGRASP_CROSS_QEMU
# (the qemu-user binary that runs that target's programs).
set(CMAKE_SYSTEM_NAME Linux)
set(CMAKE_C_COMPILER ${QUADGRASP_CROSS_TRIPLE}-gcc)
set(CMAKE_CXX_COMPILER ${QUADGRASP_CROSS_TRIPLE}-g++)

# Debian installs the target's libc and libstdc++ under /usr/<triple>: look for libraries and
# headers there only, never in the build machine's /usr/lib, but run the build machine's tools.
set(QUADGRASP_CROSS_SYSROOT /usr/${QUADGRASP_CROSS_TRIPLE})
set(CMAKE_FIND_ROOT_PATH ${QUADGRASP_CROSS_SYSROOT})
set(CMAKE_FIND_ROOT_PATH_MODE_PROGRAM NEVER)
set(CMAKE_FIND_ROOT_PATH_MODE_LIBRARY ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_INCLUDE ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_PACKAGE ONLY)

# Catch2 2.x is header-only and the same for every target, so the tests use the build machine's
# copy (package catch2), found outside the sysroot. Its headers are in /usr/include, which
# Debian's cross compilers search last, after the target's own headers, and which CMake never
# passes as -isystem (an implicit directory): no host header can shadow a target one.
if(NOT DEFINED Catch2_DIR AND EXISTS /usr/lib/cmake/Catch2/Catch2Config.cmake)
  set(Catch2_DIR /usr/lib/cmake/Catch2 CACHE PATH "Catch2's CMake package (header-only, host copy)")
endif()

# Test programs (and Catch2's test discovery at build time) run through qemu-user, with -L
# pointing the emulated program at the target's dynamic loader and libraries. A real board can
# take over: -DCMAKE_CROSSCOMPILING_EMULATOR="ssh;board;..." or any runner of your own.
if(NOT DEFINED CMAKE_CROSSCOMPILING_EMULATOR)
  find_program(QUADGRASP_QEMU_PROGRAM ${QUADGRASP_CROSS_QEMU})
  if(QUADGRASP_QEMU_PROGRAM)
    set(CMAKE_CROSSCOMPILING_EMULATOR ${QUADGRASP_QEMU_PROGRAM} -L ${QUADGRASP_CROSS_SYSROOT}
        CACHE STRING "Runs target programs on the build machine")
  endif()
endif()
