# What `cmake --install` puts under the prefix, and the CMake package find_package(quadgrasp)
# reads there (docs/library.md). The rooms' CMakeLists.txt call these functions; the top
# CMakeLists.txt calls quadgrasp_install_package() once every room has been added.
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

set(QUADGRASP_PACKAGE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/quadgrasp)
# Headers generated at configure time (quadgrasp/version.hpp), installed beside the others.
set(QUADGRASP_GENERATED_INCLUDE_DIR ${PROJECT_BINARY_DIR}/generated/include)
configure_file(${CMAKE_CURRENT_LIST_DIR}/version.hpp.in
               ${QUADGRASP_GENERATED_INCLUDE_DIR}/quadgrasp/version.hpp @ONLY)
install(FILES ${QUADGRASP_GENERATED_INCLUDE_DIR}/quadgrasp/version.hpp
        DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/quadgrasp COMPONENT dev)

# quadgrasp_install_library(TARGET NAME [HEADERS DIR]): installs the static library TARGET as
# the package's target quadgrasp::NAME (also an alias in this build, so in-tree code can use
# the same name), and the headers under DIR (a folder holding quadgrasp/...).
function(quadgrasp_install_library target name)
  cmake_parse_arguments(PARSE_ARGV 2 arg "" "HEADERS" "")
  set_target_properties(${target} PROPERTIES EXPORT_NAME ${name})
  add_library(quadgrasp::${name} ALIAS ${target})
  install(TARGETS ${target} EXPORT quadgrasp-targets
          ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} COMPONENT dev
          INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
  if(arg_HEADERS)
    install(DIRECTORY ${arg_HEADERS}/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR} COMPONENT dev)
  endif()
  set_property(GLOBAL APPEND PROPERTY QUADGRASP_INSTALLED_LIBRARIES ${name})
endfunction()

# quadgrasp_install_programs(TARGET...): programs for the `programs` component (package quadgrasp).
function(quadgrasp_install_programs)
  install(TARGETS ${ARGN} RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR} COMPONENT programs)
endfunction()

# The planner's capacities (config.hpp) as NAME=VALUE, as quadgrasp_core was compiled: its own
# PUBLIC definitions (QUADGRASP_MAX_FRAME), else -D flags in CMAKE_CXX_FLAGS (the cortex-m7
# preset's way), else config.hpp's defaults. A consumer must see the same values: a Workspace
# laid out for other capacities than the library's is a silent memory overwrite.
function(quadgrasp_core_capacities out)
  file(STRINGS ${PROJECT_SOURCE_DIR}/core/include/quadgrasp/config.hpp defaults
       REGEX "^#define QUADGRASP_MAX_[A-Z]+ [0-9]+$")
  get_target_property(own quadgrasp_core INTERFACE_COMPILE_DEFINITIONS)
  set(capacities)
  foreach(line IN LISTS defaults)
    string(REGEX MATCH "^#define (QUADGRASP_MAX_[A-Z]+) ([0-9]+)$" _ "${line}")
    set(name ${CMAKE_MATCH_1})
    set(value ${CMAKE_MATCH_2})
    if(" ${CMAKE_CXX_FLAGS} " MATCHES "[ \t]-D${name}=([0-9]+)[ \t]")
      set(value ${CMAKE_MATCH_1})
    endif()
    if(own AND "${own}" MATCHES "(^|;)${name}=([0-9]+)(;|$)")
      set(value ${CMAKE_MATCH_2})
    endif()
    list(APPEND capacities ${name}=${value})
  endforeach()
  set(${out} ${capacities} PARENT_SCOPE)
endfunction()

# The export set, the config and version files, and the capacities pinned in the installed
# quadgrasp::core, so a consumer compiles the headers with the library's values.
function(quadgrasp_install_package)
  quadgrasp_core_capacities(capacities)
  get_target_property(own quadgrasp_core INTERFACE_COMPILE_DEFINITIONS)
  foreach(definition IN LISTS capacities)
    string(REGEX MATCH "^[A-Z_]+=" name "${definition}")
    if(NOT "${own}" MATCHES "(^|;)${name}")
      target_compile_definitions(quadgrasp_core INTERFACE $<INSTALL_INTERFACE:${definition}>)
    endif()
  endforeach()
  get_property(QUADGRASP_PACKAGE_COMPONENTS GLOBAL PROPERTY QUADGRASP_INSTALLED_LIBRARIES)
  set(QUADGRASP_PACKAGE_CAPACITIES ${capacities})

  install(EXPORT quadgrasp-targets NAMESPACE quadgrasp:: FILE quadgrasp-targets.cmake
          DESTINATION ${QUADGRASP_PACKAGE_DIR} COMPONENT dev)
  configure_package_config_file(${CMAKE_CURRENT_FUNCTION_LIST_DIR}/quadgrasp-config.cmake.in
    ${PROJECT_BINARY_DIR}/package/quadgrasp-config.cmake
    INSTALL_DESTINATION ${QUADGRASP_PACKAGE_DIR})
  # Same major version, this minor or later: the API changes only at a major version (0.x: the
  # minor counts as major, see docs/library.md).
  if(PROJECT_VERSION_MAJOR EQUAL 0)
    set(compatibility SameMinorVersion)
  else()
    set(compatibility SameMajorVersion)
  endif()
  write_basic_package_version_file(${PROJECT_BINARY_DIR}/package/quadgrasp-config-version.cmake
    VERSION ${PROJECT_VERSION} COMPATIBILITY ${compatibility})
  install(FILES ${PROJECT_BINARY_DIR}/package/quadgrasp-config.cmake
                ${PROJECT_BINARY_DIR}/package/quadgrasp-config-version.cmake
          DESTINATION ${QUADGRASP_PACKAGE_DIR} COMPONENT dev)
endfunction()
