# 32-bit ARM Linux controllers with a hardware FPU (ARMv7-A: Cortex-A7/A9/A15, i.MX6,
# Raspberry Pi 2/3 with a 32-bit OS) with Debian's cross compiler (package
# g++-arm-linux-gnueabihf; it targets ARMv7-A, Thumb-2, VFPv3-D16 by default).
#   cmake --preset armhf              or
#   cmake -S . -B build-armhf --toolchain cmake/toolchains/arm-linux-gnueabihf.cmake
set(QUADGRASP_CROSS_TRIPLE arm-linux-gnueabihf)
set(QUADGRASP_CROSS_QEMU qemu-arm)
set(CMAKE_SYSTEM_PROCESSOR arm)
# 64-bit file offsets and inode numbers in every file: otherwise readdir() and stat() fail with
# EOVERFLOW on file systems with 64-bit inodes or directory offsets (XFS, btrfs, NFS, overlay
# file systems of containers), which on a 32-bit board reads as an empty folder. qemu-arm on a
# 64-bit host hits it on every file system, so the test suite catches a port that forgets it.
# -Wno-psabi: GCC notes on every std::vector iterator that GCC 7.1 changed how armhf passes
# such arguments; it concerns linking with objects built by GCC older than 7.1, not this build.
set(CMAKE_C_FLAGS_INIT "-D_FILE_OFFSET_BITS=64 -Wno-psabi")
set(CMAKE_CXX_FLAGS_INIT "-D_FILE_OFFSET_BITS=64 -Wno-psabi")
include(${CMAKE_CURRENT_LIST_DIR}/linux-cross.cmake)
