# Fuzz targets, a CMake project of their own (built with clang by scripts/stages/30-fuzz-pgm.sh):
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
