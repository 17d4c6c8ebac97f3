# core/: the planner. Pure computation on caller-owned memory: no heap, no exceptions,
# no RTTI, no iostreams, no OS. Nothing here includes from hal/ or ports/.
set(QUADGRASP_CORE_SOURCES
  src/status.cpp
  src/planner_config.cpp
  src/deterministic_math.cpp
  src/segmentation.cpp
  src/part_selection.cpp
  src/median_filter.cpp
  src/median_sliding_histogram.cpp
  src/median_sorting_network.cpp
  src/surface_normal.cpp
  src/boundary_image.cpp
  src/interior_blocks.cpp
  src/quadtree.cpp
  src/orientation_spread.cpp
  src/spread_cache.cpp
  src/opposite_contact_search.cpp
  src/finger_collision.cpp
  src/grasp_cost.cpp
  src/plan_preparation.cpp
  src/candidate_store.cpp
  src/candidate_evaluation.cpp
  src/planner.cpp
  src/workspace_restore.cpp
  src/scene_plan.cpp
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

# The capacities of quadgrasp_core (config.hpp), for the whole build. Empty: config.hpp's
# default. A preset or `-D` sets them; never CXXFLAGS (every user of the core must see the same).
set(QUADGRASP_MAX_FRAME "" CACHE STRING "Frame capacity WIDTHxHEIGHT (default 1024x1024)")
set(QUADGRASP_MAX_RUNS "" CACHE STRING "Runs per segmentation run table (default: one per 24 pixels)")
set(QUADGRASP_MAX_BOUNDARY "" CACHE STRING "Boundary pixels of the part (default: 14 x (width + height))")
set(QUADGRASP_MAX_NODES "" CACHE STRING "Quadtree windows of one plan (default 6144)")
set(QUADGRASP_MAX_CANDIDATES "" CACHE STRING "Acceptable candidates stored per level (default 1024)")

set(quadgrasp_capacities)
if(QUADGRASP_MAX_FRAME MATCHES "^([0-9]+)x([0-9]+)$")
  list(APPEND quadgrasp_capacities QUADGRASP_MAX_WIDTH=${CMAKE_MATCH_1} QUADGRASP_MAX_HEIGHT=${CMAKE_MATCH_2})
elseif(NOT QUADGRASP_MAX_FRAME STREQUAL "")
  message(FATAL_ERROR "QUADGRASP_MAX_FRAME must look like 640x480, not '${QUADGRASP_MAX_FRAME}'")
endif()
foreach(capacity RUNS BOUNDARY NODES CANDIDATES)
  set(value "${QUADGRASP_MAX_${capacity}}")
  if(value MATCHES "^[1-9][0-9]*$")
    list(APPEND quadgrasp_capacities QUADGRASP_MAX_${capacity}=${value})
  elseif(NOT value STREQUAL "")
    message(FATAL_ERROR "QUADGRASP_MAX_${capacity} must be a positive whole number, not '${value}'")
  endif()
endforeach()
# Visible to directories that report or check the capacities of this build (bench/, ports/).
set(QUADGRASP_CAPACITY_DEFINITIONS ${quadgrasp_capacities} CACHE INTERNAL "capacities of quadgrasp_core")
quadgrasp_add_core(quadgrasp_core ${quadgrasp_capacities})

quadgrasp_install_library(quadgrasp_core core HEADERS ${CMAKE_CURRENT_SOURCE_DIR}/include)
