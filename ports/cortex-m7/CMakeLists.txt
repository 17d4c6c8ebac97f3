# Example bare-metal firmware for a Cortex-M7 (cmake --preset cortex-m7): core and hal only,
# no heap, no OS. The planner's capacities come from the preset (QUADGRASP_MAX_* for the whole
# build, see docs/porting.md); this folder only draws a frame, places memory and links.
#
#   quadgrasp-cortex-m7-example.elf   for an STM32H743-class board: plans forever, keeps the
#                                      result and its cost in cycles for a debugger
#   quadgrasp-cortex-m7-emulator.elf  for QEMU's mps2-an500: plans once, prints the plan's
#                                      determinism record over semihosting, exits
#   quadgrasp-cortex-m7-icount.elf    for QEMU's mps2-an500 under -icount: plans the bench's
#                                      frames, prints the instructions of each plan
#
# QUADGRASP_FIRMWARE_MEMORY names the example board's memory file (the presets choose it with
# the frame capacity); the link fails when the image does not fit it.
set(QUADGRASP_FIRMWARE_MEMORY "cortex_m7_example.ld" CACHE STRING
    "Memory file of the example image (ports/cortex-m7/*.ld)")
get_filename_component(toolchain_dir ${CMAKE_CXX_COMPILER} DIRECTORY)
find_program(QUADGRASP_ARM_NM arm-none-eabi-nm HINTS ${toolchain_dir} REQUIRED)
find_program(QUADGRASP_ARM_SIZE arm-none-eabi-size HINTS ${toolchain_dir} REQUIRED)

add_library(quadgrasp_cortex_m7_firmware STATIC
  startup.cpp
  firmware_memory.cpp
  drawn_part_camera.cpp
  cycle_counter_clock.cpp
  plan_text.cpp
  semihosting.cpp
  systick_counter.cpp
)
target_link_libraries(quadgrasp_cortex_m7_firmware PUBLIC quadgrasp_core quadgrasp_hal)
target_compile_options(quadgrasp_cortex_m7_firmware PRIVATE -Werror)

# One image: its main, its memory layout, a map file; after each link, fail if the heap crept
# in, then print text/data/bss.
function(add_cortex_m7_image name main_source linker_script)
  add_executable(${name} ${main_source})
  set_target_properties(${name} PROPERTIES SUFFIX .elf)
  target_compile_options(${name} PRIVATE -Werror)
  # The startup code and vector table are only referenced by the linker script's ENTRY and
  # KEEP, so the whole archive is linked in, not picked by symbol.
  target_link_libraries(${name} PRIVATE
    -Wl,--whole-archive quadgrasp_cortex_m7_firmware -Wl,--no-whole-archive quadgrasp_core)
  target_link_options(${name} PRIVATE
    -L${CMAKE_CURRENT_SOURCE_DIR}
    -T${CMAKE_CURRENT_SOURCE_DIR}/${linker_script}
    -Wl,-Map=$<TARGET_FILE_DIR:${name}>/${name}.map
    -Wl,--print-memory-usage)
  set_target_properties(${name} PROPERTIES LINK_DEPENDS
    "${CMAKE_CURRENT_SOURCE_DIR}/${linker_script};${CMAKE_CURRENT_SOURCE_DIR}/cortex_m7_sections.ld")
  add_custom_command(TARGET ${name} POST_BUILD
    COMMAND ${CMAKE_COMMAND} -DNM=${QUADGRASP_ARM_NM} -DELF=$<TARGET_FILE:${name}>
            -P ${CMAKE_CURRENT_SOURCE_DIR}/check_no_heap.cmake
    COMMAND ${QUADGRASP_ARM_SIZE} $<TARGET_FILE:${name}>
    VERBATIM)
endfunction()

add_cortex_m7_image(quadgrasp-cortex-m7-example main.cpp ${QUADGRASP_FIRMWARE_MEMORY})
add_cortex_m7_image(quadgrasp-cortex-m7-emulator emulator_main.cpp qemu_mps2_an500.ld)
add_cortex_m7_image(quadgrasp-cortex-m7-icount icount_main.cpp qemu_mps2_an500.ld)

# quadgrasp-cortex-m7-pick.elf, for QEMU's mps2-an500: plans its frame, then rehearses the
# pick on the CANopen master (canopen/) against the simulated drive over an in-memory bus,
# printing the transcript over semihosting; CI compares it with the host's (50-cross.sh).
# The master formats its texts itself (canopen/src/message_format.cpp): no C library printf,
# whose newlib version reaches the heap.
add_cortex_m7_image(quadgrasp-cortex-m7-pick pick_main.cpp qemu_mps2_an500.ld)
target_sources(quadgrasp-cortex-m7-pick PRIVATE firmware_pick.cpp)
target_link_libraries(quadgrasp-cortex-m7-pick PRIVATE quadgrasp_pick_rehearsal)
