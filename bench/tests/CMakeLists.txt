# Tests of the bench's own pieces (statistics, files, inputs, plot, probes) and of the program's
# command line. Timing figures are never asserted: speed targets are reported, not tested.
find_package(Catch2 2 REQUIRED)
include(Catch)

add_executable(quadgrasp_bench_tests
  test_statistics.cpp
  test_report_files.cpp
  test_inputs.cpp
  test_probes.cpp
  test_command_line.cpp
  test_frame_capacity.cpp
  test_plan_settings.cpp)
target_link_libraries(quadgrasp_bench_tests PRIVATE quadgrasp_bench_parts quadgrasp_test_main)
target_compile_definitions(quadgrasp_bench_tests PRIVATE
  QUADGRASP_BENCH_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/../data")
catch_discover_tests(quadgrasp_bench_tests TEST_PREFIX "bench: ")

# The program itself: its parseable plan line, and its documented exit statuses.
set(bench_data ${CMAKE_CURRENT_SOURCE_DIR}/../data)
# Cross builds run the bench under the emulator, passed to the script as one string.
list(JOIN CMAKE_CROSSCOMPILING_EMULATOR " " bench_emulator)
add_test(NAME "bench: plan prints one parseable line per image"
  COMMAND quadgrasp-bench plan ${bench_data}/hammer-11.pgm ${bench_data}/horseshoe-11.pgm --runs 20 --warmup 2)
set_tests_properties("bench: plan prints one parseable line per image" PROPERTIES
  PASS_REGULAR_EXPRESSION "hammer-11.pgm median_us=[0-9.]+ p99_us=[0-9.]+ max_us=[0-9.]+ .*status=ok\nhorseshoe-11.pgm median_us=[0-9.]+ p99_us=[0-9.]+ max_us=[0-9.]+ ")
add_test(NAME "bench: an unreadable image exits 1 naming the file"
  COMMAND ${CMAKE_COMMAND} -DPROGRAM=$<TARGET_FILE:quadgrasp-bench> "-DEMULATOR=${bench_emulator}" -DEXPECTED_STATUS=1
          -DEXPECTED_ERROR=no-such-file.pgm -P ${CMAKE_CURRENT_SOURCE_DIR}/expect_status.cmake
          -- plan no-such-file.pgm --runs 1)
add_test(NAME "bench: an unknown option exits 2"
  COMMAND ${CMAKE_COMMAND} -DPROGRAM=$<TARGET_FILE:quadgrasp-bench> "-DEMULATOR=${bench_emulator}" -DEXPECTED_STATUS=2
          -DEXPECTED_ERROR=--frobnicate -P ${CMAKE_CURRENT_SOURCE_DIR}/expect_status.cmake
          -- memory --frobnicate 3)

add_test(NAME "bench: footprint units of different capacities define no core symbol"
  COMMAND ${CMAKE_COMMAND} -DNM=${CMAKE_NM}
          "-DOBJECTS=$<JOIN:$<TARGET_OBJECTS:quadgrasp_bench_footprint_256x256>;$<TARGET_OBJECTS:quadgrasp_bench_footprint_640x480>;$<TARGET_OBJECTS:quadgrasp_bench_footprint_1024x1024>;$<TARGET_OBJECTS:quadgrasp_bench_footprint_linked>,\\;>"
          -P ${CMAKE_CURRENT_SOURCE_DIR}/check_footprint_symbols.cmake)
