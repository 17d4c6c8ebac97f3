# 32-bit ARM Linux controllers with a hardware FPU (ARMv7-A: Cortex-A7/A9/A15, i.MX6,
# Raspberry Pi 2/3 with a 32-bit OS) with Debian's cross compiler (package
# g++-arm-linux-gnueabihf; it targets ARMv7-A, Thumb-2, VFPv3-D16 by default).
#   cmake --preset armhf              or
#   cmake -S . -B build-armhf --toolchain cmake/toolchains/arm-linux-gnueabihf.cmake
set(QUADGRASP_CROSS_TRIPLE arm-linux-gnueabihf)
set(QUADGRASP_CROSS_QEMU qemu-arm)
set(CMAKE_SYSTEM_PROCESSOR arm)
include(${CMAKE_CURRENT_LIST_DIR}/linux-cross.cmake)
