#pragma once
// What one plan returns. Plain data, filled in place by plan(); no pointers into the workspace.
#include <cstdint>

#include "quadgrasp/config.hpp"
#include "quadgrasp/geometry.hpp"
#include "quadgrasp/status.hpp"

namespace quadgrasp {

struct Grasp {
  Point2f p1;              // first contact (on the part's outline, sub-pixel)
  Point2f p2;              // opposite contact
  Point2f center;          // midpoint of p1-p2
  float angle_deg = 0;     // axis direction in [0, 180), from +x towards +y (y down)
  float width_px = 0;      // |p2 - p1|: the jaw opening at contact
  float cost = 0;          // weighted sum of the three features below
  float curvature = 0;     // the larger orientation spread around the two contacts / marginal
  // Both pads shifted by this along e = (-a.y, a.x), a the unit axis p1 -> p2 (0 = centred):
  // the gripper's centre line runs through center + offset * e.
  float finger_offset_px = 0;
  float parallelism = 0;   // worst axis-to-normal angle of the two contacts / atan(mu)
  float center_distance = 0;  // centroid-to-axis distance / (sqrt(area) / 2)
  int level = 0;           // quadtree level the first contact was sampled at
};

// Where the pads sit across the axis: offset * e, e = (-a.y, a.x), a the unit axis p1 -> p2.
// The gripper's centre line runs through center + finger_shift(g).
inline Point2f finger_shift(const Grasp& g) {
  const Point2f d = g.p2 - g.p1;
  const float norm = length(d);
  if (!(norm > 1e-6f)) return {};
  return (g.finger_offset_px / norm) * Point2f{-d.y, d.x};
}

// Why candidate first contacts did not become grasps. Collision is only checked for the
// candidates that would otherwise have won, cheapest first (the paper, section III).
struct Rejections {
  std::uint32_t no_normal = 0;     // the outline has no defined normal there (a sliver)
  std::uint32_t no_opposite = 0;   // the ray leaves the frame before it leaves the part
  std::uint32_t too_wide = 0;      // the part does not end within the maximum opening
  std::uint32_t leaves_part = 0;   // the segment p1-p2 crosses background (concave parts)
  std::uint32_t outside_cone = 0;  // axis outside the friction cone of a contact normal
  std::uint32_t over_bound = 0;    // cost above the acceptance bound
  std::uint32_t collision = 0;     // a finger would land on part pixels
};

struct LevelStats {
  std::uint32_t windows = 0;     // quadtree windows kept (those holding boundary)
  std::uint32_t candidates = 0;  // first contacts examined
  std::uint32_t acceptable = 0;  // candidates within the bound, before collision checks
};

struct PartSummary {
  std::uint8_t threshold = 0;    // the grey level that separated part from background
  bool part_darker = false;      // polarity used
  bool binary_input = false;     // the frame held only 0 and one other value
  int median_radius = 0;         // the median clean-up applied before the threshold, 0: none
  std::uint32_t specks = 0;      // components under min_part_area_px in the segmented frame
  int parts_in_view = 0;         // components at least min_part_area_px large
  int parts_in_order = 0;        // of those, the ones wholly in view and in the region
  int rank = 0;                  // the planned part's place in that order: 0 the first choice,
                                 // more when the parts before it had no grasp
  std::uint32_t area_px = 0;     // the chosen part's area, holes filled
  std::uint32_t boundary_px = 0; // its boundary pixels
  Point2f centroid;
  int min_x = 0, min_y = 0, max_x = -1, max_y = -1;  // its bounding box, inclusive
};

struct PlanResult {
  Status status = Status::NoPart;
  Grasp grasp;                          // valid when status == Status::Ok
  Grasp alternatives[kMaxAlternatives]; // next-best distinct grasps of the winning level
  int alternative_count = 0;
  int level = 0;                        // deepest level expanded
  LevelStats levels[kMaxLevels + 1];    // indexed by level, [0] unused
  std::uint32_t candidates = 0;         // first contacts examined, all levels
  Rejections rejected;
  PartSummary part;
  bool truncated = false;  // a level had more candidates or windows than the capacities hold
};

}  // namespace quadgrasp
