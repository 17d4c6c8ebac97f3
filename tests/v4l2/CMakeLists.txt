# Tests of the V4L2 camera over a stand-in driver, and of the camera options of the command
# line on the host's real (V4L2-less) devices; the real driver (vivid) runs in
# scripts/stages/45-vivid-qemu.sh.
if(TARGET quadgrasp_v4l2)
  add_library(quadgrasp_fake_v4l2_driver STATIC fake_driver.cpp)
  target_link_libraries(quadgrasp_fake_v4l2_driver PUBLIC quadgrasp_v4l2)

  add_executable(v4l2_tests test_luma.cpp test_v4l2_camera.cpp test_random_drivers.cpp)
  target_link_libraries(v4l2_tests PRIVATE quadgrasp_fake_v4l2_driver quadgrasp_test_main)
  catch_discover_tests(v4l2_tests)

  # Replaces the allocation functions, which the sanitizers own.
  if(NOT QUADGRASP_SANITIZE)
    add_executable(v4l2_no_allocation_tests test_no_allocation_streaming.cpp)
    target_link_libraries(v4l2_no_allocation_tests PRIVATE quadgrasp_fake_v4l2_driver quadgrasp_test_main)
    catch_discover_tests(v4l2_no_allocation_tests)
  endif()
endif()

if(TARGET quadgrasp_v4l2 AND TARGET quadgrasp_cli_tests)
  add_executable(v4l2_cli_tests test_cli_camera.cpp)
  target_link_libraries(v4l2_cli_tests PRIVATE quadgrasp_host quadgrasp_test_main)
  target_include_directories(v4l2_cli_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../cli
                                                    ${CMAKE_CURRENT_SOURCE_DIR}/../host)
  get_target_property(cli_definitions quadgrasp_cli_tests COMPILE_DEFINITIONS)
  target_compile_definitions(v4l2_cli_tests PRIVATE ${cli_definitions})
  add_dependencies(v4l2_cli_tests quadgrasp)
  catch_discover_tests(v4l2_cli_tests)
endif()
