#pragma once
// quadgrasp's planner: one uint8 frame of a planar part in, one parallel-jaw grasp out.
//
// Deterministic, allocation-free and exception-free; time and memory are bounded by the
// capacities in config.hpp. The data flows one way: frame -> part mask -> boundary image ->
// quadtree windows -> candidate contacts -> grasp. See docs/algorithm.md.
#include "quadgrasp/image_view.hpp"
#include "quadgrasp/plan_result.hpp"
#include "quadgrasp/planner_config.hpp"
#include "quadgrasp/status.hpp"
#include "quadgrasp/workspace.hpp"

namespace quadgrasp {

enum class PlanPhase : unsigned char {
  Segmentation,   // threshold, components, holes, choice of part
  BoundaryImage,  // boundary pixels and their orientations
  Level,          // one quadtree level: expansion, contacts, costs, collisions
};

// Optional hook called as each phase ends, so a bench can time phases with its own clock
// (core has none). `level` is the quadtree level for PlanPhase::Level, else 0.
class PlanObserver {
 public:
  virtual void phase_done(PlanPhase phase, int level) = 0;

 protected:
  ~PlanObserver() = default;
};

// The paper's planner: quadtree expansion with early stopping. Fills `result` and returns
// result.status. "No grasp" is a normal outcome (Status::NoGrasp), not an error.
Status plan(const ImageView& image, const PlannerConfig& config, Workspace& workspace,
            PlanResult& result, PlanObserver* observer = nullptr);

// The reference: every boundary pixel tried as a first contact with the same checks and the
// same cost, the global minimum returned. Slow by design; the tests' oracle and the benches'
// yardstick.
Status plan_exhaustive(const ImageView& image, const PlannerConfig& config,
                       Workspace& workspace, PlanResult& result);

}  // namespace quadgrasp
