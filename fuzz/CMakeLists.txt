# Fuzz targets, a CMake project of their own (built with clang by scripts/stages/30-fuzz.sh):
#   CC=clang CXX=clang++ cmake -S fuzz -B build-fuzz -DQUADGRASP_FUZZ=ON
# The reader's sources are taken from the product tree, so what is fuzzed is what ships.
cmake_minimum_required(VERSION 3.20)
project(quadgrasp_fuzz LANGUAGES CXX)

option(QUADGRASP_FUZZ "Build the libFuzzer targets (needs clang and its runtime)" OFF)
if(NOT QUADGRASP_FUZZ)
  message(STATUS "quadgrasp fuzz targets off (configure with -DQUADGRASP_FUZZ=ON and clang)")
  return()
endif()
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "the fuzz targets need clang (CXX=clang++), not ${CMAKE_CXX_COMPILER_ID}")
endif()

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(product ${CMAKE_CURRENT_SOURCE_DIR}/..)
set(sanitizers -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=all)

add_executable(pgm_reader_fuzzer
  pgm_reader_fuzzer.cpp
  ${product}/ports/host/src/pgm_reader.cpp
)
target_include_directories(pgm_reader_fuzzer PRIVATE
  ${product}/ports/host/include ${product}/core/include ${product}/hal/include)
target_compile_options(pgm_reader_fuzzer PRIVATE ${sanitizers} -g -O1 -Wall -Wextra)
target_link_options(pgm_reader_fuzzer PRIVATE ${sanitizers})

# The planner on arbitrary frames, with a core of its own capacities (small, to reach limits).
file(GLOB core_sources ${product}/core/src/*.cpp)
add_executable(planner_fuzzer planner_fuzzer.cpp ${core_sources})
target_include_directories(planner_fuzzer PRIVATE ${product}/core/include)
target_compile_definitions(planner_fuzzer PRIVATE QUADGRASP_MAX_WIDTH=96 QUADGRASP_MAX_HEIGHT=96
                           QUADGRASP_MAX_NODES=512 QUADGRASP_MAX_CANDIDATES=256)
target_compile_options(planner_fuzzer PRIVATE ${sanitizers} -g -O1 -Wall -Wextra
                       -fno-exceptions -fno-rtti -ffp-contract=off)
target_link_options(planner_fuzzer PRIVATE ${sanitizers})
