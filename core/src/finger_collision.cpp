#include "quadgrasp/finger_collision.hpp"

#include "quadgrasp/segmentation.hpp"

namespace quadgrasp {
namespace {

constexpr float kSamplePitch = 0.5f;  // px

bool occupied(const ImageView& mask, float x, float y) {
  const int px = nearest_pixel(x), py = nearest_pixel(y);
  return !mask.contains(px, py) || mask.at(px, py) != kMaskBackground;
}

}  // namespace

float finger_overlap(const ImageView& mask, Point2f contact, Point2f outward,
                     const PlannerConfig& config) {
  const GripperModel& g = config.gripper;
  const Point2f across{-outward.y, outward.x};
  // The finger sweeps from its open position (clearance beyond the contact) to the contact.
  const float near = config.contact_band_px;
  const float far = g.finger_depth_px + g.clearance_px;
  const int along_samples = static_cast<int>((far - near) / kSamplePitch) + 1;
  const int across_samples = static_cast<int>(g.finger_width_px / kSamplePitch) + 1;
  const float half_width = 0.5f * g.finger_width_px;
  int hits = 0;
  for (int i = 0; i < along_samples; ++i) {
    const float t = near + (far - near) * (i + 0.5f) / static_cast<float>(along_samples);
    const Point2f row = contact + t * outward;
    for (int j = 0; j < across_samples; ++j) {
      const float s = -half_width + g.finger_width_px * (j + 0.5f) / float(across_samples);
      hits += occupied(mask, row.x + s * across.x, row.y + s * across.y);
    }
  }
  return static_cast<float>(hits) / static_cast<float>(along_samples * across_samples);
}

bool fingers_collide(const ImageView& mask, const ContactPair& c, const PlannerConfig& config) {
  return finger_overlap(mask, c.p1, -1.0f * c.axis, config) > config.collision_tolerance ||
         finger_overlap(mask, c.p2, c.axis, config) > config.collision_tolerance;
}

}  // namespace quadgrasp
