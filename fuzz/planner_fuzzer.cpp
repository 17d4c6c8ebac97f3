// Fuzzes the planner on arbitrary small frames and settings: no crash, no sanitizer report, and
// every result keeps the planner's promises (a grasp inside the frame and the opening, within
// the bound, counts within the capacities). The core is built here for 96x96 frames and a
// small node pool, so that limits are reached within a fuzzing run.
#include <cstddef>
#include <cstdint>

#include "quadgrasp/planner.hpp"

namespace {

quadgrasp::Workspace workspace;

void require(bool promise) {
  if (!promise) __builtin_trap();
}

bool inside_frame(quadgrasp::Point2f p, int width, int height) {
  return p.x >= -0.5f && p.y >= -0.5f && p.x <= width - 0.5f && p.y <= height - 0.5f;
}

void check_grasp(const quadgrasp::Grasp& g, const quadgrasp::PlannerConfig& config, int width,
                 int height) {
  require(inside_frame(g.p1, width, height) && inside_frame(g.p2, width, height));
  require(g.width_px > 0.0f && g.width_px <= config.gripper.max_opening_px);
  require(g.cost >= 0.0f && g.cost <= config.acceptance_bound);
  require(g.angle_deg >= 0.0f && g.angle_deg < 180.0f);
  require(g.level >= 1 && g.level <= config.max_level);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace quadgrasp;
  if (size < 8) return 0;
  const int width = 1 + data[0] % kMaxWidth, height = 1 + data[1] % kMaxHeight;
  PlannerConfig config;
  config.segmentation.polarity = static_cast<Polarity>(data[2] % 3);
  config.segmentation.threshold_mode = data[2] & 4 ? ThresholdMode::Fixed : ThresholdMode::Otsu;
  config.segmentation.fixed_threshold = data[3];
  config.early_stopping = !(data[2] & 8);
  config.gripper.max_opening_px = 4.0f + data[4] % 96;
  config.gripper.finger_width_px = 1.0f + data[5] % 24;
  config.gripper.finger_depth_px = 2.0f + data[6] % 12;
  config.max_level = 1 + data[7] % kMaxLevels;
  static std::uint8_t frame[kMaxWidth * kMaxHeight];
  const std::size_t pixels = std::size_t(width) * std::size_t(height);
  const std::size_t given = size - 8;  // pixel bytes, repeated to fill the frame
  for (std::size_t i = 0; i < pixels; ++i) frame[i] = given ? data[8 + i % given] : 0;
  const ImageView image{frame, width, height, width};

  for (int exhaustive = 0; exhaustive < 2; ++exhaustive) {
    PlanResult result;
    const Status status = exhaustive ? plan_exhaustive(image, config, workspace, result)
                                     : plan(image, config, workspace, result);
    require(status == result.status);
    require(workspace.windows.count <= kMaxNodes);
    require(result.alternative_count >= 0 && result.alternative_count <= config.alternatives);
    if (!exhaustive) require(result.candidates <= config.max_first_contacts);
    if (status == Status::Ok) {
      check_grasp(result.grasp, config, width, height);
      for (int i = 0; i < result.alternative_count; ++i)
        check_grasp(result.alternatives[i], config, width, height);
    }
  }
  return 0;
}
