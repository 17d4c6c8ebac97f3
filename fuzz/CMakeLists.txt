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

# The CLI's file parsers (config, calibration, point pairs) with what they need: the settings
# library's sources, the calibration room and the two core files validate() needs (the rest
# of the core is planner_fuzzer's), instrumented once.
file(GLOB calibration_sources ${product}/calibration/src/*.cpp)
set(cli_dir ${product}/apps/quadgrasp)
add_library(cli_files_fuzzed STATIC
  ${cli_dir}/arguments.cpp ${cli_dir}/config_file.cpp ${cli_dir}/plan_settings.cpp
  ${cli_dir}/downscale.cpp ${cli_dir}/calibration_file.cpp ${cli_dir}/pairs_file.cpp
  ${calibration_sources} ${product}/core/src/planner_config.cpp ${product}/core/src/status.cpp)
target_include_directories(cli_files_fuzzed PUBLIC ${cli_dir} ${product}/core/include
                           ${product}/calibration/include)
target_compile_options(cli_files_fuzzed PUBLIC ${sanitizers} -g -O1 -Wall -Wextra)
target_link_options(cli_files_fuzzed PUBLIC ${sanitizers})
foreach(name config_file_fuzzer calibration_file_fuzzer pairs_file_fuzzer)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE cli_files_fuzzed)
endforeach()
# The config file's pick keys resolve against the CANopen master's configuration checks.
target_sources(config_file_fuzzer PRIVATE ${cli_dir}/pick_settings.cpp
               ${product}/canopen/src/master_config.cpp ${product}/canopen/src/texts.cpp)
target_include_directories(config_file_fuzzer PRIVATE ${product}/canopen/include
                           ${product}/hal/include)

# The CANopen master and the simulated drive on canopen/sim's in-memory bus, built as the
# product builds them (no exceptions, no RTTI).
file(GLOB canopen_sources ${product}/canopen/src/*.cpp)
add_executable(canopen_master_fuzzer canopen_master_fuzzer.cpp ${canopen_sources}
  ${product}/canopen/sim/src/cia402_gripper_sim.cpp ${product}/canopen/sim/src/in_memory_bus.cpp
  ${product}/canopen/sim/src/sim_object_dictionary.cpp ${product}/hal/src/names.cpp)
target_include_directories(canopen_master_fuzzer PRIVATE ${product}/canopen/include
                           ${product}/canopen/sim/include ${product}/hal/include)
target_compile_options(canopen_master_fuzzer PRIVATE ${sanitizers} -g -O1 -Wall -Wextra
                       -fno-exceptions -fno-rtti)
target_link_options(canopen_master_fuzzer PRIVATE ${sanitizers})
