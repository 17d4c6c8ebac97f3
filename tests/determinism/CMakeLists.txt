# Determinism: the same image gives the same plan, bit for bit, on x86-64, aarch64 and armhf
# (docs/determinism.md). The record is plain text; regenerate it on x86-64 with
#   cmake --build build --target quadgrasp-determinism-regenerate
# The record's text writer, the firmware's frame and its configuration come from the
# Cortex-M7 port, so that Linux and the bare-metal image write and plan the very same thing.
set(cortex_m7_port ${PROJECT_SOURCE_DIR}/ports/cortex-m7)
add_library(quadgrasp_determinism_cases STATIC
  pgm_file.cpp
  plan_record.cpp
  determinism_cases.cpp
  ${cortex_m7_port}/plan_text.cpp
)
target_include_directories(quadgrasp_determinism_cases PRIVATE ${cortex_m7_port})
target_link_libraries(quadgrasp_determinism_cases PUBLIC quadgrasp_core)

set(determinism_images ${QUADGRASP_TEST_DATA}/determinism)
set(determinism_expected ${CMAKE_CURRENT_SOURCE_DIR}/expected_plans.txt)

add_executable(quadgrasp-determinism-test determinism_test.cpp)
target_link_libraries(quadgrasp-determinism-test PRIVATE quadgrasp_determinism_cases quadgrasp_test_main)
target_compile_definitions(quadgrasp-determinism-test PRIVATE
  QUADGRASP_DETERMINISM_IMAGES="${determinism_images}"
  QUADGRASP_DETERMINISM_EXPECTED="${determinism_expected}")
catch_discover_tests(quadgrasp-determinism-test)

add_executable(quadgrasp-determinism-record record_determinism.cpp)
target_link_libraries(quadgrasp-determinism-record PRIVATE quadgrasp_determinism_cases)

# Only on the machine the record is defined on: an ARM build must match it, not rewrite it.
if(NOT CMAKE_CROSSCOMPILING)
  add_custom_target(quadgrasp-determinism-regenerate
    COMMAND quadgrasp-determinism-record ${determinism_images} > ${determinism_expected}.new
    COMMAND ${CMAKE_COMMAND} -E rename ${determinism_expected}.new ${determinism_expected}
    COMMENT "Recording plans of ${determinism_images} into ${determinism_expected}"
    VERBATIM)
endif()
