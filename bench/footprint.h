#pragma once
// The static footprint of the planner's data at one set of capacities, reported through a
// plain C function so that translation units built with different QUADGRASP_MAX_* settings can
// share one program: this header names no quadgrasp type, and each size-reporting unit keeps its
// own view of the capacities to itself (see bench/CMakeLists.txt).
#include <stddef.h>

#ifdef __cplusplus
extern "C" {
#endif

#define QUADGRASP_FOOTPRINT_MEMBERS 16

struct QuadgraspFootprint {
  int max_width;
  int max_height;
  size_t run_capacity;
  size_t boundary_capacity;
  size_t node_capacity;
  size_t candidate_capacity;
  size_t workspace_bytes;    // sizeof(Workspace)
  size_t plan_result_bytes;  // sizeof(PlanResult)
  const char* member_names[QUADGRASP_FOOTPRINT_MEMBERS];
  size_t member_bytes[QUADGRASP_FOOTPRINT_MEMBERS];
  // For a buffer that shares its memory with another (a union in the Workspace): 1 with the
  // boundary image, 2 with the part bits; 0 for one of its own.
  int member_shared[QUADGRASP_FOOTPRINT_MEMBERS];
  int member_count;
};

// One per capacity built into the bench; their names come from QUADGRASP_FOOTPRINT_FUNCTION.
const struct QuadgraspFootprint* quadgrasp_footprint_256x256(void);
const struct QuadgraspFootprint* quadgrasp_footprint_640x480(void);
const struct QuadgraspFootprint* quadgrasp_footprint_1024x1024(void);
// The capacities of the core this bench program links.
const struct QuadgraspFootprint* quadgrasp_footprint_linked(void);

#ifdef __cplusplus
}
#endif
