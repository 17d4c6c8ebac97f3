# The calibration room: fits on synthetic maps with known answers, and degenerate pairs.
add_executable(quadgrasp_calibration_tests plane_map_fit_test.cpp)
target_link_libraries(quadgrasp_calibration_tests PRIVATE quadgrasp_calibration quadgrasp_test_main)
catch_discover_tests(quadgrasp_calibration_tests TEST_PREFIX "calibration: ")
