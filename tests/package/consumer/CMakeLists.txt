# The package's own consumer (scripts/stages/70-package.sh): built with find_package against an
# installed prefix, for the host and for aarch64 with the same toolchain file, and run.
#   capacity-probe   the capacities the headers show a consumer agree with the library's
#   gripper-probe    every CAN target links: a grasp on the simulated drive over a socket pair
cmake_minimum_required(VERSION 3.20)
project(quadgrasp-package-consumer LANGUAGES CXX)

find_package(quadgrasp 0.1 REQUIRED COMPONENTS core hal)
message(STATUS "quadgrasp ${quadgrasp_VERSION} from ${quadgrasp_DIR}, frame capacity ${quadgrasp_MAX_FRAME}")

add_executable(capacity-probe capacity_probe.cpp)
target_compile_features(capacity-probe PRIVATE cxx_std_17)
target_link_libraries(capacity-probe PRIVATE quadgrasp::core)

# A core-only install (QUADGRASP_BUILD_PORTS=OFF) has no ports: the probe is built where they are.
if(TARGET quadgrasp::socketcan AND TARGET quadgrasp::gripper_sim)
  add_executable(gripper-probe gripper_probe.cpp)
  target_compile_features(gripper-probe PRIVATE cxx_std_17)
  target_link_libraries(gripper-probe PRIVATE quadgrasp::socketcan quadgrasp::gripper_sim)
endif()
