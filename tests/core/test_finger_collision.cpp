// The shortcut that rejects a colliding candidate before its pads are slid must never reject
// one that a slide would free: it is a speed-up only (docs/algorithm.md, finger check).
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdint>
#include <vector>

#include "drawn_parts.hpp"
#include "quadgrasp/finger_collision.hpp"
#include "quadgrasp/search_limits.hpp"

using namespace quadgrasp;
using namespace quadgrasp::test;

namespace {

ContactPair horizontal_pair(float x1, float x2, float y) {
  ContactPair c;
  c.p1 = {x1, y};
  c.p2 = {x2, y};
  c.axis = {1.0f, 0.0f};
  c.normal1 = {1.0f, 0.0f};
  c.normal2 = {-1.0f, 0.0f};
  c.width = x2 - x1;
  return c;
}

// The rectangle finger_hits counts, from the contact outwards: its near and far edges along
// the axis and its half width across, each grown by the margin that takes partly covered
// pixels in.
struct PadReach {
  float near, far, half_width;
};
PadReach pad_reach(const PlannerConfig& config) {
  return {config.contact_band_px - kFingerMarginPx,
          config.gripper.finger_depth_px + config.gripper.clearance_px + kFingerMarginPx,
          0.5f * config.gripper.finger_width_px + kFingerMarginPx};
}

// A mask whose non-background pixels (value 2, an obstacle's) follow no byte pattern: pixel
// (x, y) is set where (x * step_x + y * step_y) % period < set.
Canvas scattered_mask(int width, int height, int step_x, int step_y, int period, int set) {
  Canvas mask(width, height);
  for (int y = 0; y < mask.height; ++y)
    for (int x = 0; x < mask.width; ++x)
      mask.at(x, y) = ((x * step_x + y * step_y) % period < set) ? 2 : 0;
  return mask;
}

// Whether a pad counts pixel (px, py): off the frame (unseen space is not free), or not
// background.
bool counted(const Canvas& mask, int px, int py) {
  return px < 0 || py < 0 || px >= mask.width || py >= mask.height || mask.view().at(px, py) != 0;
}

// Teeth, blobs and bars at every angle: pads meet obstacles at every position and rotation.
Canvas teeth_and_blobs() {
  Canvas canvas(400, 300);
  canvas.fill_circle(200.0f, 150.0f, 60.0f);
  for (int tooth = 0; tooth < 24; ++tooth) {
    const float a = static_cast<float>(tooth) * 0.2618f;
    canvas.fill_rectangle(200.0f + 75.0f * std::cos(a), 150.0f + 75.0f * std::sin(a), 30.0f,
                          5.0f, a * 57.29578f);
  }
  for (int i = 0; i < 40; ++i)
    canvas.fill_circle(20.0f + 9.3f * i, 20.0f + 6.1f * (i % 7), 2.5f + float(i % 3));
  return canvas;
}

// Contact pairs of random direction, place and width over teeth_and_blobs(), the same for a
// seed on every run.
class RandomRays {
 public:
  explicit RandomRays(std::uint32_t seed) : state_(seed) {}
  ContactPair next() {
    const float angle = 6.2831853f * uniform();
    ContactPair c = horizontal_pair(0.0f, 1.0f, 0.0f);
    c.axis = {std::cos(angle), std::sin(angle)};
    c.p1 = {30.0f + 340.0f * uniform(), 30.0f + 240.0f * uniform()};
    c.width = 10.0f + 90.0f * uniform();
    c.p2 = c.p1 + c.width * c.axis;
    return c;
  }

 private:
  float uniform() {  // xorshift32
    state_ ^= state_ << 13, state_ ^= state_ >> 17, state_ ^= state_ << 5;
    return static_cast<float>(state_ % 100000u) / 100000.0f;
  }
  std::uint32_t state_;
};

// A part between x = 100 and 140 and an obstacle just outside its left face.
Canvas part_with_obstacle(float obstacle_y, float obstacle_height) {
  Canvas canvas(300, 200);
  canvas.fill_rectangle(120.0f, 100.0f, 40.0f, 120.0f, 0.0f);
  canvas.fill_rectangle(92.0f, obstacle_y, 6.0f, obstacle_height, 0.0f);
  return canvas;
}

}  // namespace

TEST_CASE("an obstacle behind the middle of the pad blocks every offset, and is found at once") {
  const PlannerConfig config;
  const Canvas canvas = part_with_obstacle(100.0f, 4.0f);
  const ContactPair c = horizontal_pair(99.5f, 139.5f, 100.0f);
  float offset = 99.0f;
  CHECK(collides_at_every_offset(canvas.view(), c, config));
  CHECK_FALSE(free_finger_offset(canvas.view(), c, config, true, offset));
}

TEST_CASE("an obstacle beside the contact line leaves a slide free, and is not taken as blocking") {
  const PlannerConfig config;
  const Canvas canvas = part_with_obstacle(92.0f, 4.0f);  // 8 px above the contact line
  const ContactPair c = horizontal_pair(99.5f, 139.5f, 100.0f);
  float offset = 0.0f;
  CHECK(fingers_collide(canvas.view(), c, config, 0.0f));
  CHECK_FALSE(collides_at_every_offset(canvas.view(), c, config));
  CHECK(free_finger_offset(canvas.view(), c, config, true, offset));
  CHECK(offset != 0.0f);
}

TEST_CASE("without off-centre fingers there is no slide to skip") {
  PlannerConfig config;
  config.off_centre_fingers = false;
  const Canvas canvas = part_with_obstacle(100.0f, 4.0f);
  CHECK_FALSE(collides_at_every_offset(canvas.view(), horizontal_pair(99.5f, 139.5f, 100.0f),
                                       config));
}

TEST_CASE("the shortcut never rejects a candidate that sliding frees, on thousands of rays") {
  const Canvas canvas = teeth_and_blobs();
  PlannerConfig config;
  RandomRays rays(12345u);
  int blocked = 0, freed_by_slide = 0;
  for (int trial = 0; trial < 20000; ++trial) {
    const ContactPair c = rays.next();
    float offset = 0.0f;
    const bool free = free_finger_offset(canvas.view(), c, config, true, offset);
    const bool shortcut = collides_at_every_offset(canvas.view(), c, config);
    if (shortcut) {
      ++blocked;
      INFO("trial " << trial << " offset " << offset);
      REQUIRE_FALSE(free);
    }
    freed_by_slide += free && offset != 0.0f;
  }
  // Both sides of the rule were exercised, so the check above can fail.
  CHECK(blocked > 1000);
  CHECK(freed_by_slide > 100);
}

TEST_CASE("a pad counts every mask pixel in its rectangle, in every byte position and length") {
  // Pads along +x and -x, their edges between pixel centres, on a mask whose non-background
  // pixels follow no byte pattern: the count must be the pixels whose centres the rectangle
  // holds, off-frame ones included (also of pads wholly beside the frame), whatever the row's
  // length and alignment in eight bytes.
  const Canvas mask = scattered_mask(40, 30, 5, 3, 7, 3);
  const ImageView view = mask.view();
  const PlannerConfig config;
  const auto [near, far, half_width] = pad_reach(config);
  long compared = 0;
  for (float x = -6.13f; x < 46.0f; x += 0.37f)
    for (const float y : {3.21f, 14.61f, 27.4f})
      for (const float sense : {1.0f, -1.0f}) {
        const float from = sense > 0 ? x + near : x - far, to = sense > 0 ? x + far : x - near;
        const auto near_a_centre = [](float v) { return std::fabs(v - std::round(v)) < 1e-3f; };
        if (near_a_centre(from) || near_a_centre(to)) continue;  // rounding decides there
        int expected = 0;
        for (int py = int(std::ceil(y - half_width)); py <= int(std::floor(y + half_width)); ++py)
          for (int px = int(std::ceil(from)); px <= int(std::floor(to)); ++px)
            expected += counted(mask, px, py);
        INFO("contact " << x << "," << y << " outward " << sense);
        REQUIRE(finger_hits(view, {x, y}, {sense, 0.0f}, {0.0f, 0.0f}, config, 1 << 30) ==
                expected);
        ++compared;
      }
  CHECK(compared > 600);
}

TEST_CASE("a pad's hits are all counted, and pass any stop_after exactly when their total does") {
  // The rows are counted from both ends inwards: every direction, up and down the frame, with
  // an odd or even number of rows, must still count each row once.
  const Canvas mask = scattered_mask(60, 50, 3, 7, 11, 2);
  const ImageView view = mask.view();
  const PlannerConfig config;
  const auto [near, far, half_width] = pad_reach(config);
  // Every 15 degrees, and along the axes exactly and all but exactly (one slab then bounds a
  // row's ends alone: the other's are vast or absent).
  std::vector<Point2f> directions;
  for (int k = 0; k < 24; ++k) {
    const float angle = 0.2618f * float(k) + 0.01f;
    directions.push_back({std::cos(angle), std::sin(angle)});
  }
  for (const float tiny : {0.0f, 1e-30f, -1e-30f, 1e-7f})
    for (const float sense : {1.0f, -1.0f}) {
      directions.push_back({sense, tiny});
      directions.push_back({tiny, sense});
    }
  long compared = 0;
  for (const Point2f outward : directions) {
    const float angle = std::atan2(outward.y, outward.x);
    const Point2f sideways{-outward.y, outward.x};
    for (const Point2f contact : {Point2f{30.3f, 24.7f}, Point2f{4.2f, 45.9f}}) {
      const Point2f centre = contact + (0.5f * (near + far)) * outward;
      int expected = 0;
      bool undecided = false;
      for (int py = -30; py < 80; ++py)
        for (int px = -30; px < 90; ++px) {
          const Point2f d = Point2f{float(px), float(py)} - centre;
          const float along = std::fabs(dot(d, outward)) - 0.5f * (far - near);
          const float across = std::fabs(dot(d, sideways)) - half_width;
          if (std::fabs(along) < 1e-3f || std::fabs(across) < 1e-3f) undecided = true;
          if (along <= 0.0f && across <= 0.0f) expected += counted(mask, px, py);
        }
      if (undecided) continue;  // rounding decides there
      INFO("contact " << contact.x << "," << contact.y << " angle " << angle);
      REQUIRE(finger_hits(view, contact, outward, {0.0f, 0.0f}, config, 1 << 30) == expected);
      for (int stop_after = 0; stop_after <= expected; ++stop_after)
        REQUIRE((finger_hits(view, contact, outward, {0.0f, 0.0f}, config, stop_after) >
                 stop_after) == (expected > stop_after));
      ++compared;
    }
  }
  CHECK(compared > 25);
}

TEST_CASE("a pad's rows of every length count each pixel once, whole words and the last eight") {
  // Pads along +y and -y, so a row spans the finger's width: widths from 1 to 40 px give rows
  // shorter than, exactly as long as and longer than whole eight-byte words, at every alignment,
  // ending at x = 7 (the first row end whose last eight pixels lie in the frame) and beyond it;
  // on a dense mask, and on a sparse one whose rows hold whole words of background between hits.
  long compared = 0;
  for (const int period : {7, 23}) {
    const Canvas mask = scattered_mask(64, 40, 5, 3, period, 3);
    const ImageView view = mask.view();
    for (int width = 1; width <= 40; ++width) {
      PlannerConfig config;
      config.gripper.finger_width_px = float(width) - 0.7f;  // row ends between pixel centres
      const auto [near, far, half_width] = pad_reach(config);
      for (float x = -3.0f; x < 67.0f; x += 0.5f)
        for (const float sense : {1.0f, -1.0f}) {
          const float y = 20.13f;
          const float from = sense > 0 ? y + near : y - far, to = sense > 0 ? y + far : y - near;
          int expected = 0;
          for (int py = int(std::ceil(from)); py <= int(std::floor(to)); ++py)
            for (int px = int(std::ceil(x - half_width)); px <= int(std::floor(x + half_width));
                 ++px)
              expected += counted(mask, px, py);
          INFO("period " << period << " width " << width << " contact x " << x << " outward y "
                         << sense);
          REQUIRE(finger_hits(view, {x, y}, {0.0f, sense}, {0.0f, 0.0f}, config, 1 << 30) ==
                  expected);
          ++compared;
        }
    }
  }
  CHECK(compared > 10000);
}

TEST_CASE("sliding finds the first free offset whichever pad it checks first") {
  // free_finger_offset checks first the pad that collided at the previous offset: its answer
  // must stay the first offset, nearest first, at which fingers_collide finds both pads free.
  const Canvas canvas = teeth_and_blobs();
  const PlannerConfig config;
  const int allowed = allowed_finger_hits(config);
  const int widest = int(std::floor(max_finger_offset_px(config.gripper)));
  RandomRays rays(777u);
  int freed_after_p2_collided = 0;
  for (int trial = 0; trial < 10000; ++trial) {
    const ContactPair c = rays.next();
    bool expected_free = false, p2_collided = false;
    float expected = 0.0f;
    for (int step = 0; step <= 2 * widest && !expected_free; ++step) {
      const float offset = float(step % 2 ? (step + 1) / 2 : -(step / 2));
      if (!fingers_collide(canvas.view(), c, config, offset)) {
        expected_free = true;
        expected = offset;
      } else {
        const Point2f shift = offset * Point2f{-c.axis.y, c.axis.x};
        p2_collided |=
            finger_hits(canvas.view(), c.p2, c.axis, shift, config, allowed) > allowed;
      }
    }
    float offset = 99.0f;
    INFO("trial " << trial);
    REQUIRE(free_finger_offset(canvas.view(), c, config, true, offset) == expected_free);
    if (expected_free) REQUIRE(offset == expected);
    freed_after_p2_collided += expected_free && p2_collided;
  }
  // Pads freed after p2 had collided, so the order with p2 first was taken.
  CHECK(freed_after_p2_collided > 20);
}
