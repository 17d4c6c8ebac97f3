# The calibration room: fits on synthetic maps with known answers, and degenerate pairs.
add_executable(quadgrasp_calibration_tests plane_map_fit_test.cpp)
target_link_libraries(quadgrasp_calibration_tests PRIVATE quadgrasp_calibration quadgrasp_test_main)
catch_discover_tests(quadgrasp_calibration_tests TEST_PREFIX "calibration: ")
# The calibration room allocates nothing and throws nothing, like the core: the core's own
# symbol check holds it to that.
add_test(NAME "calibration: no heap or exception symbols in the calibration library"
         COMMAND ${CMAKE_COMMAND} -DNM=${CMAKE_NM} -DLIBRARY=$<TARGET_FILE:quadgrasp_calibration>
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/../core/check_core_symbols.cmake)
