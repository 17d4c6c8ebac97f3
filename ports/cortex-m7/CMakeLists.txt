# Example bare-metal firmware for a Cortex-M7 (cmake --preset cortex-m7): core and hal only,
# no heap, no OS. The planner's capacities come from the preset (QUADGRASP_MAX_* for the whole
# build, see docs/porting.md); this folder only draws a frame, places memory and links.
add_executable(quadgrasp-cortex-m7-example
  main.cpp
  startup.cpp
  drawn_part_camera.cpp
  cycle_counter_clock.cpp
)
set_target_properties(quadgrasp-cortex-m7-example PROPERTIES SUFFIX .elf)
target_link_libraries(quadgrasp-cortex-m7-example PRIVATE quadgrasp_core quadgrasp_hal)
target_compile_options(quadgrasp-cortex-m7-example PRIVATE -Werror)
set(linker_script ${CMAKE_CURRENT_SOURCE_DIR}/cortex_m7_example.ld)
target_link_options(quadgrasp-cortex-m7-example PRIVATE
  -T${linker_script}
  -Wl,-Map=$<TARGET_FILE_DIR:quadgrasp-cortex-m7-example>/quadgrasp-cortex-m7-example.map
  -Wl,--print-memory-usage)
set_target_properties(quadgrasp-cortex-m7-example PROPERTIES LINK_DEPENDS ${linker_script})

# After each link: fail if the heap crept in, then print text/data/bss.
get_filename_component(toolchain_dir ${CMAKE_CXX_COMPILER} DIRECTORY)
find_program(QUADGRASP_ARM_NM arm-none-eabi-nm HINTS ${toolchain_dir} REQUIRED)
find_program(QUADGRASP_ARM_SIZE arm-none-eabi-size HINTS ${toolchain_dir} REQUIRED)
add_custom_command(TARGET quadgrasp-cortex-m7-example POST_BUILD
  COMMAND ${CMAKE_COMMAND} -DNM=${QUADGRASP_ARM_NM} -DELF=$<TARGET_FILE:quadgrasp-cortex-m7-example>
          -P ${CMAKE_CURRENT_SOURCE_DIR}/check_no_heap.cmake
  COMMAND ${QUADGRASP_ARM_SIZE} $<TARGET_FILE:quadgrasp-cortex-m7-example>
  VERBATIM)
