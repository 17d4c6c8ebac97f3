# Catch2 2.x from Debian (package catch2), one CTest test per Catch2 test case.
find_package(Catch2 2 REQUIRED)
include(Catch)

add_library(quadgrasp_test_main STATIC catch_main.cpp)
target_link_libraries(quadgrasp_test_main PUBLIC Catch2::Catch2)

# Test data copied from real sources lives in tests/data (see tests/data/README.md).
set(QUADGRASP_TEST_DATA ${CMAKE_CURRENT_SOURCE_DIR}/data)

add_test(NAME "test case names never start with a dash"
         COMMAND ${CMAKE_COMMAND} -DROOT=${PROJECT_SOURCE_DIR} -P ${CMAKE_CURRENT_SOURCE_DIR}/test_names_check.cmake)

# One folder per room of the product.
foreach(room core host canopen socketcan calibration cli pick v4l2 determinism package)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${room}/CMakeLists.txt)
    add_subdirectory(${room})
  endif()
endforeach()
