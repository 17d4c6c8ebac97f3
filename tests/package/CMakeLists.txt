# The installable product: every program names the project's version, from project() through
# the generated quadgrasp/version.hpp. The install tree, the consumer builds and the Debian
# packages are checked by scripts/stages/70-package.sh.
set(programs)
foreach(program quadgrasp quadgrasp-can-gripper quadgrasp-gripper-sim)
  if(TARGET ${program})
    list(APPEND programs ${program})
  endif()
endforeach()
if(QUADGRASP_BUILD_BENCH AND QUADGRASP_BUILD_PORTS)
  list(APPEND programs quadgrasp-bench)  # bench/ comes after tests/; add_test resolves it later
endif()
string(JOIN " " emulator ${CMAKE_CROSSCOMPILING_EMULATOR})
foreach(program IN LISTS programs)
  add_test(NAME "package: ${program} --version prints the project's version"
    COMMAND ${CMAKE_COMMAND} -DPROGRAM=$<TARGET_FILE:${program}> "-DEMULATOR=${emulator}"
            -DNAME=${program} -DVERSION=${PROJECT_VERSION}
            -P ${CMAKE_CURRENT_SOURCE_DIR}/check_version.cmake)
endforeach()
