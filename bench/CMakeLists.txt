# bench/: quadgrasp-bench, the worst-case timing and memory benches (docs/bench.md). A program,
# not core: it uses the standard library and POSIX (threads, CPU affinity) freely.
find_package(Threads REQUIRED)

# The footprint of the planner's data at each standard frame capacity: footprint.cpp compiled
# once per capacity. Each unit only takes sizeof of core types and exports one extern "C"
# function, so units of different capacities can share this program (footprint.h).
set(QUADGRASP_BENCH_CAPACITIES 256x256 640x480 1024x1024)
set(QUADGRASP_BENCH_FOOTPRINTS)
foreach(capacity ${QUADGRASP_BENCH_CAPACITIES})
  string(REGEX MATCH "^([0-9]+)x([0-9]+)$" _ ${capacity})
  add_library(quadgrasp_bench_footprint_${capacity} OBJECT footprint.cpp)
  target_include_directories(quadgrasp_bench_footprint_${capacity} PRIVATE
    ${PROJECT_SOURCE_DIR}/core/include ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_definitions(quadgrasp_bench_footprint_${capacity} PRIVATE
    QUADGRASP_MAX_WIDTH=${CMAKE_MATCH_1} QUADGRASP_MAX_HEIGHT=${CMAKE_MATCH_2}
    QUADGRASP_FOOTPRINT_FUNCTION=quadgrasp_footprint_${capacity})
  list(APPEND QUADGRASP_BENCH_FOOTPRINTS $<TARGET_OBJECTS:quadgrasp_bench_footprint_${capacity}>)
endforeach()
# ... and at the capacities of the core this program links (its PUBLIC definitions).
add_library(quadgrasp_bench_footprint_linked OBJECT footprint.cpp)
target_link_libraries(quadgrasp_bench_footprint_linked PRIVATE quadgrasp_core)
target_include_directories(quadgrasp_bench_footprint_linked PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(quadgrasp_bench_footprint_linked PRIVATE
  QUADGRASP_FOOTPRINT_FUNCTION=quadgrasp_footprint_linked)

# Everything but main(), so bench/tests can test the pieces.
add_library(quadgrasp_bench_parts STATIC
  allocation_counter.cpp
  command_line.cpp
  machine.cpp
  statistics.cpp
  phase_recorder.cpp
  plan_timing.cpp
  image_file.cpp
  frame_embedding.cpp
  worst_case_inputs.cpp
  work_bound.cpp
  text_table.cpp
  csv_report.cpp
  svg_plot.cpp
  stack_probe.cpp
  plan_command.cpp
  level_table.cpp
  phase_table.cpp
  worst_table.cpp
  memory_table.cpp
  frames_command.cpp
  ${QUADGRASP_BENCH_FOOTPRINTS}
  $<TARGET_OBJECTS:quadgrasp_bench_footprint_linked>)
target_include_directories(quadgrasp_bench_parts PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(quadgrasp_bench_parts PUBLIC quadgrasp_plan_settings quadgrasp_host quadgrasp_core Threads::Threads)
target_compile_definitions(quadgrasp_bench_parts PRIVATE
  QUADGRASP_BENCH_BUILD_TYPE="${CMAKE_BUILD_TYPE}"
  QUADGRASP_BENCH_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data")

add_executable(quadgrasp-bench main.cpp)
target_link_libraries(quadgrasp-bench PRIVATE quadgrasp_bench_parts)
quadgrasp_install_programs(quadgrasp-bench)
# The silhouettes travel with an installed bench, which finds them relative to itself.
install(FILES data/hammer-11.pgm data/horseshoe-11.pgm data/README.md
        DESTINATION ${CMAKE_INSTALL_DATADIR}/quadgrasp/bench COMPONENT programs)
file(RELATIVE_PATH installed_data_dir ${CMAKE_INSTALL_FULL_BINDIR} ${CMAKE_INSTALL_FULL_DATADIR}/quadgrasp/bench)
target_compile_definitions(quadgrasp_bench_parts PRIVATE QUADGRASP_BENCH_INSTALLED_DATA_DIR="${installed_data_dir}")

if(QUADGRASP_BUILD_TESTS)
  add_subdirectory(tests)
endif()
