# 64-bit ARM Linux controllers (Cortex-A53/A72 boards, Jetson, Raspberry Pi 4/5 with a 64-bit OS)
# with Debian's cross compiler (package g++-aarch64-linux-gnu).
#   cmake --preset aarch64            or
#   cmake -S . -B build-aarch64 --toolchain cmake/toolchains/aarch64-linux-gnu.cmake
set(QUADGRASP_CROSS_TRIPLE aarch64-linux-gnu)
set(QUADGRASP_CROSS_QEMU qemu-aarch64)
set(CMAKE_SYSTEM_PROCESSOR aarch64)
include(${CMAKE_CURRENT_LIST_DIR}/linux-cross.cmake)
