add_library(quadgrasp_test_parts STATIC drawn_parts.cpp grasp_validity.cpp)
target_link_libraries(quadgrasp_test_parts PUBLIC quadgrasp_core)

add_executable(quadgrasp_core_tests
  test_planner_shapes.cpp test_statuses.cpp test_data_path.cpp test_real_silhouettes.cpp
  test_limits.cpp test_finger_collision.cpp test_part_selection.cpp test_scene_plan.cpp
  test_noisy_parts.cpp test_noisy_variants.cpp test_interior_march.cpp test_local_spread.cpp
  test_median_filter.cpp test_next_level_check.cpp test_surface_normal.cpp
  test_interior_blocks.cpp test_bits_set.cpp test_midline_contacts.cpp
  test_round_half_away.cpp test_spread_cache.cpp test_normal_probes.cpp
  test_larger_angle.cpp test_boundary_interior.cpp)
target_link_libraries(quadgrasp_core_tests PRIVATE quadgrasp_test_parts quadgrasp_test_main)
# The limits tests drive the candidate store and its selection directly.
target_include_directories(quadgrasp_core_tests PRIVATE ${PROJECT_SOURCE_DIR}/core/src)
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

# A store of four candidates per level: what a full store keeps, and what a plan says then.
quadgrasp_add_core(quadgrasp_core_few_candidates QUADGRASP_MAX_WIDTH=512 QUADGRASP_MAX_HEIGHT=256
                   QUADGRASP_MAX_CANDIDATES=4)
add_executable(quadgrasp_few_candidates_tests test_few_candidates.cpp drawn_parts.cpp)
target_link_libraries(quadgrasp_few_candidates_tests PRIVATE quadgrasp_core_few_candidates quadgrasp_test_main)
target_include_directories(quadgrasp_few_candidates_tests PRIVATE ${PROJECT_SOURCE_DIR}/core/src)
catch_discover_tests(quadgrasp_few_candidates_tests TEST_PREFIX "core-few-candidates/")

add_test(NAME "core/no heap or exception symbols in the core library"
         COMMAND ${CMAKE_COMMAND} -DNM=${CMAKE_NM} -DLIBRARY=$<TARGET_FILE:quadgrasp_core>
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/check_core_symbols.cmake)
