// The windows are replayed, not stored: expanding the quadtree partitions the boundary list in
// place and costs time in proportion to the boundary, a small part of a plan's search.
#include "workspace_restore.hpp"

#include "plan_preparation.hpp"
#include "quadgrasp/quadtree.hpp"

namespace quadgrasp {

void restore_workspace(const ImageView& image, const PlannerConfig& config,
                       const PlanResult& planned, Workspace& workspace, PlanResult& scratch,
                       PlanObserver* observer) {
  if (prepare_part(image, config, workspace, scratch, observer) != Status::Ok) return;
  quadtree_start(workspace.windows, workspace.boundary, scratch.part);
  std::uint32_t begin = 0, end = workspace.windows.count;
  for (int level = 2; level <= planned.level && begin < end; ++level) {
    quadtree_expand(workspace.windows, workspace.boundary, begin, end);
    begin = end;
    end = workspace.windows.count;
  }
}

}  // namespace quadgrasp
