#include "quadgrasp/finger_collision.hpp"

#include "quadgrasp/segmentation.hpp"

namespace quadgrasp {
namespace {

constexpr float kSamplePitch = 0.5f;  // px

bool occupied(const ImageView& mask, float x, float y) {
  const int px = nearest_pixel(x), py = nearest_pixel(y);
  return !mask.contains(px, py) || mask.at(px, py) != kMaskBackground;
}

// The sample grid of one finger: `along` rows from the contact band to the far face of the
// swept region (the finger starts clearance beyond the contact), `across` columns.
struct FingerGrid {
  Point2f origin, outward, sideways;
  float near, far, half_width, width;
  int along, across;

  FingerGrid(Point2f contact, Point2f out, const PlannerConfig& config)
      : origin(contact), outward(out), sideways{-out.y, out.x},
        near(config.contact_band_px),
        far(config.gripper.finger_depth_px + config.gripper.clearance_px),
        half_width(0.5f * config.gripper.finger_width_px),
        width(config.gripper.finger_width_px),
        along(static_cast<int>((far - near) / kSamplePitch) + 1),
        across(static_cast<int>(width / kSamplePitch) + 1) {}

  int samples() const { return along * across; }
  Point2f at(int i, int j) const {
    const float t = near + (far - near) * (static_cast<float>(i) + 0.5f) / float(along);
    const float s = -half_width + width * (static_cast<float>(j) + 0.5f) / float(across);
    return origin + t * outward + s * sideways;
  }
};

// Hits on occupied pixels, visiting the grid coarse-first (four interleaved half-grids) so that a
// finger deep in the part is found after a few samples; stops once `allowed` is exceeded.
int count_hits(const ImageView& mask, const FingerGrid& grid, int allowed) {
  static constexpr int kPhase[4][2] = {{0, 0}, {1, 1}, {0, 1}, {1, 0}};
  int hits = 0;
  for (const auto& phase : kPhase) {
    for (int i = phase[0]; i < grid.along; i += 2) {
      for (int j = phase[1]; j < grid.across; j += 2) {
        const Point2f p = grid.at(i, j);
        hits += occupied(mask, p.x, p.y);
        if (hits > allowed) return hits;
      }
    }
  }
  return hits;
}

}  // namespace

float finger_overlap(const ImageView& mask, Point2f contact, Point2f outward,
                     const PlannerConfig& config) {
  const FingerGrid grid(contact, outward, config);
  return static_cast<float>(count_hits(mask, grid, grid.samples())) /
         static_cast<float>(grid.samples());
}

bool fingers_collide(const ImageView& mask, const ContactPair& c, const PlannerConfig& config) {
  const FingerGrid first(c.p1, -1.0f * c.axis, config);
  const FingerGrid second(c.p2, c.axis, config);
  const int allowed = static_cast<int>(config.collision_tolerance * float(first.samples()));
  return count_hits(mask, first, allowed) > allowed || count_hits(mask, second, allowed) > allowed;
}

}  // namespace quadgrasp
