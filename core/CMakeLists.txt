# core/: the planner. Pure computation on caller-owned memory: no heap, no exceptions,
# no RTTI, no iostreams, no OS. Nothing here includes from hal/ or ports/.
set(QUADGRASP_CORE_SOURCES
  src/status.cpp
  src/planner_config.cpp
  src/deterministic_math.cpp
  src/segmentation.cpp
  src/surface_normal.cpp
  src/boundary_image.cpp
  src/quadtree.cpp
  src/orientation_spread.cpp
  src/opposite_contact_search.cpp
  src/finger_collision.cpp
  src/grasp_cost.cpp
  src/plan_preparation.cpp
  src/candidate_evaluation.cpp
  src/planner.cpp
  src/exhaustive_planner.cpp
)
list(TRANSFORM QUADGRASP_CORE_SOURCES PREPEND ${CMAKE_CURRENT_SOURCE_DIR}/)
# Visible to every directory that builds a core of its own capacities.
set(QUADGRASP_CORE_SOURCES ${QUADGRASP_CORE_SOURCES} CACHE INTERNAL "core sources")

# quadgrasp_add_core(TARGET [capacity definitions...]): the core built for other capacities
# (config.hpp), e.g. QUADGRASP_MAX_WIDTH=160 QUADGRASP_MAX_HEIGHT=120 for a microcontroller.
# The definitions are PUBLIC: every user of that library sees the same capacities.
function(quadgrasp_add_core target)
  add_library(${target} STATIC ${QUADGRASP_CORE_SOURCES})
  target_include_directories(${target} PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/core/include>
                                              $<BUILD_INTERFACE:${QUADGRASP_GENERATED_INCLUDE_DIR}>)
  target_compile_options(${target} PRIVATE -fno-exceptions -fno-rtti -Werror)
  target_compile_definitions(${target} PUBLIC ${ARGN})
endfunction()

set(QUADGRASP_MAX_FRAME "" CACHE STRING "Frame capacity WIDTHxHEIGHT of quadgrasp_core (default 1024x1024)")
if(QUADGRASP_MAX_FRAME MATCHES "^([0-9]+)x([0-9]+)$")
  quadgrasp_add_core(quadgrasp_core QUADGRASP_MAX_WIDTH=${CMAKE_MATCH_1} QUADGRASP_MAX_HEIGHT=${CMAKE_MATCH_2})
elseif(QUADGRASP_MAX_FRAME STREQUAL "")
  quadgrasp_add_core(quadgrasp_core)
else()
  message(FATAL_ERROR "QUADGRASP_MAX_FRAME must look like 640x480, not '${QUADGRASP_MAX_FRAME}'")
endif()

quadgrasp_install_library(quadgrasp_core core HEADERS ${CMAKE_CURRENT_SOURCE_DIR}/include)
