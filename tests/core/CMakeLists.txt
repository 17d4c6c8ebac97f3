add_library(quadgrasp_test_parts STATIC drawn_parts.cpp grasp_validity.cpp)
target_link_libraries(quadgrasp_test_parts PUBLIC quadgrasp_core)

add_executable(quadgrasp_core_tests
  test_planner_shapes.cpp test_statuses.cpp test_data_path.cpp test_real_silhouettes.cpp)
target_link_libraries(quadgrasp_core_tests PRIVATE quadgrasp_test_parts quadgrasp_test_main)
target_compile_definitions(quadgrasp_core_tests PRIVATE QUADGRASP_TEST_DATA="${QUADGRASP_TEST_DATA}")
catch_discover_tests(quadgrasp_core_tests TEST_PREFIX "core/")

# It replaces malloc and operator new, which the sanitizers need for themselves.
if(NOT QUADGRASP_SANITIZE)
  add_executable(quadgrasp_no_allocation_tests test_no_allocation.cpp drawn_parts.cpp)
  target_link_libraries(quadgrasp_no_allocation_tests PRIVATE quadgrasp_core quadgrasp_test_main)
  catch_discover_tests(quadgrasp_no_allocation_tests TEST_PREFIX "core/")
endif()

quadgrasp_add_core(quadgrasp_core_small QUADGRASP_MAX_WIDTH=128 QUADGRASP_MAX_HEIGHT=128
                   QUADGRASP_MAX_NODES=8 QUADGRASP_MAX_RUNS=600 QUADGRASP_MAX_BOUNDARY=1000)
add_executable(quadgrasp_small_capacity_tests test_small_capacity.cpp drawn_parts.cpp)
target_link_libraries(quadgrasp_small_capacity_tests PRIVATE quadgrasp_core_small quadgrasp_test_main)
catch_discover_tests(quadgrasp_small_capacity_tests TEST_PREFIX "core-small/")

add_test(NAME "core/no heap or exception symbols in the core library"
         COMMAND ${CMAKE_COMMAND} -DNM=${CMAKE_NM} -DLIBRARY=$<TARGET_FILE:quadgrasp_core>
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/check_core_symbols.cmake)
