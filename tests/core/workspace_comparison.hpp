#pragma once
// Whether two workspaces describe the same plan, as the readers of a workspace after a plan
// (overlays, --encoded) see it: the part mask, the boundary image, the boundary list in the
// quadtree's order and the quadtree windows. Which pixels were tried as first contacts
// (BoundaryPixel::sampled) is the search's own scratch and is not compared.
#include <cstring>
#include <string>

#include "quadgrasp/plan_result.hpp"
#include "quadgrasp/workspace.hpp"

namespace quadgrasp::test {

// The first difference found, or an empty string.
inline std::string workspace_difference(const Workspace& a, const Workspace& b) {
  if (a.width != b.width || a.height != b.height) return "frame size";
  const std::size_t pixels = std::size_t(a.width) * std::size_t(a.height);
  if (std::memcmp(a.part_mask_pixels, b.part_mask_pixels, pixels) != 0) return "part mask";
  if (std::memcmp(a.boundary_image_pixels, b.boundary_image_pixels, pixels) != 0)
    return "boundary image";
  if (a.boundary.count != b.boundary.count) return "boundary pixel count";
  for (std::uint32_t i = 0; i < a.boundary.count; ++i) {
    const BoundaryPixel& p = a.boundary.pixels[i];
    const BoundaryPixel& q = b.boundary.pixels[i];
    if (p.x != q.x || p.y != q.y || p.grey != q.grey)
      return "boundary pixel " + std::to_string(i);
  }
  if (a.windows.count != b.windows.count) return "window count";
  for (std::uint32_t i = 0; i < a.windows.count; ++i) {
    const QuadWindow& v = a.windows.nodes[i];
    const QuadWindow& w = b.windows.nodes[i];
    if (v.x0 != w.x0 || v.y0 != w.y0 || v.x1 != w.x1 || v.y1 != w.y1 || v.begin != w.begin ||
        v.end != w.end || v.level != w.level)
      return "window " + std::to_string(i);
  }
  return {};
}

// The first difference between two plan results, or an empty string; floats compared bit for
// bit (Grasp and the counters have no padding, PartSummary has, so it goes field by field).
inline std::string result_difference(const PlanResult& a, const PlanResult& b) {
  if (a.status != b.status) return "status";
  if (std::memcmp(&a.grasp, &b.grasp, sizeof a.grasp) != 0) return "grasp";
  if (a.alternative_count != b.alternative_count) return "alternative count";
  if (std::memcmp(a.alternatives, b.alternatives, sizeof a.alternatives) != 0)
    return "alternatives";
  if (a.level != b.level) return "level";
  if (std::memcmp(a.levels, b.levels, sizeof a.levels) != 0) return "level statistics";
  if (a.candidates != b.candidates) return "candidates";
  if (std::memcmp(&a.rejected, &b.rejected, sizeof a.rejected) != 0) return "rejections";
  const PartSummary& p = a.part;
  const PartSummary& q = b.part;
  if (p.threshold != q.threshold || p.part_darker != q.part_darker ||
      p.binary_input != q.binary_input || p.parts_in_view != q.parts_in_view ||
      p.parts_in_order != q.parts_in_order || p.rank != q.rank || p.area_px != q.area_px ||
      p.boundary_px != q.boundary_px ||
      std::memcmp(&p.centroid, &q.centroid, sizeof p.centroid) != 0 || p.min_x != q.min_x ||
      p.min_y != q.min_y || p.max_x != q.max_x || p.max_y != q.max_y)
    return "part summary";
  if (a.truncated != b.truncated) return "truncated";
  return {};
}

// A second workspace, for a plan to compare with one in shared_workspace().
inline Workspace& reference_workspace() {
  static Workspace workspace;
  return workspace;
}

}  // namespace quadgrasp::test
