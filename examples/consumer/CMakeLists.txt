# A program of your own that plans with an installed quadgrasp (docs/library.md):
#   cmake -S examples/consumer -B build-consumer -DCMAKE_PREFIX_PATH=/where/quadgrasp/is/installed
#   cmake --build build-consumer && build-consumer/plan-part examples/pic1-c01.pgm
# With the Debian package quadgrasp-dev installed, no CMAKE_PREFIX_PATH is needed.
cmake_minimum_required(VERSION 3.20)
project(plan-part LANGUAGES CXX)

find_package(quadgrasp 0.1 REQUIRED COMPONENTS core host)

add_executable(plan-part plan_part.cpp)
target_compile_features(plan-part PRIVATE cxx_std_17)
# quadgrasp::host brings quadgrasp::core and quadgrasp::hal with it, and the capacities the
# installed core was compiled with.
target_link_libraries(plan-part PRIVATE quadgrasp::host)
