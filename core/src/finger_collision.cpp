#include "quadgrasp/finger_collision.hpp"

#include <cmath>
#include <cstring>

#include "byte_lanes.hpp"
#include "quadgrasp/floor_to_int.hpp"
#include "quadgrasp/search_limits.hpp"
#include "quadgrasp/segmentation.hpp"

namespace quadgrasp {
namespace {

// A rectangle as two slabs: |(p - centre) . axis| <= half_extent, for both axes.
struct Slab {
  Point2f axis;
  float centre;  // centre . axis
  float half_extent;
};

// A slab's ends on each row, (rest - h) / axis.x and (rest + h) / axis.x, low and high in an
// order the signs of axis.x and h settle once per pad instead of by a compare on every row
// (rest - h is rest + (-h) to the bit, and ties are the same float either way).
struct SlabRows {
  float axis_x, axis_y, centre, half_extent;
  float to_low, to_high;  // the low end is (rest + to_low) / axis_x
};

SlabRows rows_of(const Slab& slab) {
  const float h = slab.half_extent;
  const bool in_order = (slab.axis.x > 0.0f) == (h >= 0.0f);
  return {slab.axis.x, slab.axis.y, slab.centre, h, in_order ? -h : h, in_order ? h : -h};
}

// The x range (inclusive, empty when x_low > x_high) where a slab holds on row y, the whole row
// if the slab is along y.
void span_of_slab(const SlabRows& slab, float y, float& x_low, float& x_high) {
  const float rest = slab.centre - y * slab.axis_y;  // the slab for x * axis.x
  if (slab.axis_x == 0.0f) {
    const bool holds = std::fabs(rest) <= slab.half_extent;
    x_low = holds ? -3.0e38f : 1.0f, x_high = holds ? 3.0e38f : 0.0f;
    return;
  }
  x_low = (rest + slab.to_low) / slab.axis_x;
  x_high = (rest + slab.to_high) / slab.axis_x;
}

// That range narrowed to where a slab holds on row y as well (empty stays empty).
void narrow_to_slab(const SlabRows& slab, float y, float& x_low, float& x_high) {
  float low, high;
  span_of_slab(slab, y, low, high);
  // Not fmax/fmin: without -ffast-math they are library calls, and nothing here is NaN.
  if (low > x_low) x_low = low;
  if (high < x_high) x_high = high;
}

static_assert(kMaskBackground == 0, "a finger hits every mask byte that is not 0");

int hits_in_row(const ImageView& mask, int y, int x0, int x1) {
  if (y < 0 || y >= mask.height || x1 < 0 || x0 >= mask.width) return x1 - x0 + 1;
  int hits = 0;
  if (x0 < 0) hits += -x0, x0 = 0;
  if (x1 >= mask.width) hits += x1 - mask.width + 1, x1 = mask.width - 1;
  const std::uint8_t* row = mask.row(y);
  int x = x0;
  if (kEightByteWordsAreNative && x1 >= 7) {
    // Whole words while more than eight pixels are left, then the eight pixels ending at x1,
    // less those before x already counted: no loop for a row of eight pixels or fewer (most of
    // a pad's rows), and none the compiler unrolls or vectorises for pads' few words. Most of a
    // pad's words are background: those skip the lane count.
    for (; x1 - x >= 8; x += 8) {
      std::uint64_t eight;
      std::memcpy(&eight, row + x, sizeof eight);
      if (eight != 0) hits += lanes_set(nonzero_bytes(eight));
    }
    std::uint64_t eight;
    std::memcpy(&eight, row + x1 - 7, sizeof eight);
    if (eight == 0) return hits;
    return hits + lanes_set(nonzero_bytes(eight) & lanes_from(x, x1));
  }
  for (; x + 8 <= x1 + 1; x += 8) {
    std::uint64_t eight;
    std::memcpy(&eight, row + x, sizeof eight);
    if (eight != 0) hits += lanes_set(nonzero_bytes(eight));
  }
  for (; x <= x1; ++x) hits += row[x] != kMaskBackground;
  return hits;
}

}  // namespace

int finger_hits(const ImageView& mask, Point2f contact, Point2f outward, Point2f shift,
                const PlannerConfig& config, int stop_after) {
  const GripperModel& g = config.gripper;
  const float near = config.contact_band_px - kFingerMarginPx;
  const float far = g.finger_depth_px + g.clearance_px + kFingerMarginPx;
  const Point2f sideways{-outward.y, outward.x};
  const Point2f centre = contact + shift + (0.5f * (near + far)) * outward;
  const Slab along{outward, dot(centre, outward), 0.5f * (far - near)};
  const Slab across{sideways, dot(centre, sideways), 0.5f * g.finger_width_px + kFingerMarginPx};
  const float reach = 0.5f * (far - near) * std::fabs(outward.y) +
                      across.half_extent * std::fabs(sideways.y);
  // The rows from both ends inwards, alternately (top, bottom, top + 1, ...): a colliding pad
  // mostly meets a feature at its far end or its contact end, which lie at opposite ends of the
  // rows, so the count passes stop_after in fewer rows (measured on the 110 frames of 640x480:
  // top to bottom, or far end first, read more). The total, all the callers compare, is the
  // same in any order.
  const SlabRows along_rows = rows_of(along), across_rows = rows_of(across);
  int hits = 0;
  const int top = ceil_to_int(centre.y - reach), bottom = floor_to_int(centre.y + reach);
  // The hits of row y; true once they take the count past stop_after.
  const auto count_row = [&](int y) {
    // Started from the along slab's own ends, not from +-3e38: one of the two slabs has
    // |axis.x| >= 0.7 and so moderate ends, and the narrower ends win either way.
    float x_low, x_high;
    span_of_slab(along_rows, float(y), x_low, x_high);
    narrow_to_slab(across_rows, float(y), x_low, x_high);
    if (x_low > x_high) return false;
    // Rounded without std::ceil and std::floor's long sequences on baseline x86-64, nor the
    // range test: a row's ends lie within the slab whose axis is nearer x (|axis.x| >= 0.7),
    // a few pixels around the contact, far below 2^23.
    const int x0 = -floor_of_small(-x_low), x1 = floor_of_small(x_high);
    if (x0 > x1) return false;
    hits += hits_in_row(mask, y, x0, x1);
    return hits > stop_after;
  };
  bool from_top = true;
  for (int upper = top, lower = bottom; upper <= lower; from_top = !from_top)
    if (count_row(from_top ? upper++ : lower--)) return hits;
  return hits;
}

int allowed_finger_hits(const PlannerConfig& config) {
  const GripperModel& g = config.gripper;
  const float area = g.finger_width_px * (g.finger_depth_px - config.contact_band_px);
  return area > 0.0f ? static_cast<int>(config.collision_tolerance * area) : 0;
}

namespace {

// Whether either pad collides at `offset_px`, the pad at p2 checked first when `p2_first`,
// which is left saying which pad collided: a pad slid by a pixel mostly collides where it
// collided before, and checking it first skips the other pad's whole count when that one is
// free. Either order gives the same answer.
bool pads_collide(const ImageView& mask, const ContactPair& c, const PlannerConfig& config,
                  float offset_px, bool& p2_first) {
  const int allowed = allowed_finger_hits(config);
  const Point2f shift = offset_px * Point2f{-c.axis.y, c.axis.x};
  const auto collides = [&](bool p2) {
    return p2 ? finger_hits(mask, c.p2, c.axis, shift, config, allowed) > allowed
              : finger_hits(mask, c.p1, -1.0f * c.axis, shift, config, allowed) > allowed;
  };
  if (collides(p2_first)) return true;
  if (!collides(!p2_first)) return false;
  p2_first = !p2_first;
  return true;
}

}  // namespace

bool fingers_collide(const ImageView& mask, const ContactPair& c, const PlannerConfig& config,
                     float offset_px) {
  bool p2_first = false;
  return pads_collide(mask, c, config, offset_px, p2_first);
}

bool free_finger_offset(const ImageView& mask, const ContactPair& c, const PlannerConfig& config,
                        bool slide, float& offset_px) {
  const float reach =
      slide && config.off_centre_fingers ? max_finger_offset_px(config.gripper) : 0.0f;
  const int widest = static_cast<int>(std::fmax(std::floor(reach), 0.0f));
  bool p2_first = false;
  for (int step = 0; step <= 2 * widest; ++step) {
    const float offset = static_cast<float>(step % 2 ? (step + 1) / 2 : -(step / 2));
    if (!pads_collide(mask, c, config, offset, p2_first)) {
      offset_px = offset;
      return true;
    }
  }
  return false;
}

bool collides_at_every_offset(const ImageView& mask, const ContactPair& c,
                              const PlannerConfig& config) {
  if (!config.off_centre_fingers) return false;
  // Far above the rounding of a pad's corners (about 1e-4 px at a 4096 px frame).
  constexpr float kRoundingMarginPx = 0.05f;
  const float slide = std::floor(std::fmax(max_finger_offset_px(config.gripper), 0.0f));
  PlannerConfig shared = config;
  shared.gripper.finger_width_px = config.gripper.finger_width_px - 2.0f * slide -
                                   2.0f * kRoundingMarginPx;
  shared.gripper.finger_depth_px = config.gripper.finger_depth_px - 2.0f * kRoundingMarginPx;
  shared.contact_band_px = config.contact_band_px + kRoundingMarginPx;
  if (shared.gripper.finger_width_px + 2.0f * kFingerMarginPx <= 0.0f) return false;
  const int allowed = allowed_finger_hits(config);
  const Point2f centred{0.0f, 0.0f};
  return finger_hits(mask, c.p1, -1.0f * c.axis, centred, shared, allowed) > allowed ||
         finger_hits(mask, c.p2, c.axis, centred, shared, allowed) > allowed;
}

}  // namespace quadgrasp
