// The march's jumps through interior blocks must change its time and nothing else: every
// contact found with the blocks is bit for bit the one found by reading every step.
#include <catch2/catch.hpp>
#include <algorithm>
#include <cmath>
#include <cstring>
#include <string>
#include <vector>

#include "planning_fixture.hpp"
#include "quadgrasp/interior_blocks.hpp"
#include "quadgrasp/opposite_contact_search.hpp"
#include "quadgrasp/search_limits.hpp"
#include "test_pgm.hpp"

using namespace quadgrasp;
using namespace quadgrasp::test;

namespace {

const char* const kImages[] = {"hammer-11", "horseshoe-11", "airplane-01", "car-01",
                               "human-10",  "coin-07",      "pcd0118"};

// The workspace left by a plan of the image, with its interior marked.
Workspace& prepared(const Canvas& image) {
  const PlanResult planned = plan_on(image);
  Workspace& ws = shared_workspace();
  mark_interior_blocks(ws.boundary_image(), planned.part, ws.interior_blocks);
  return ws;
}

bool same_bits(const ContactPair& a, const ContactPair& b) {
  return std::memcmp(&a, &b, sizeof a) == 0;
}

// Depth by its definition: the chessboard distance, in blocks, to the nearest block that is not
// wholly 255 (blocks past the frame count as such), capped at kMaxDepth.
int depth_by_definition(const ImageView& image, int bx, int by) {
  constexpr int kSide = InteriorBlocks::kSide;
  const auto interior = [&](int x0, int y0) {
    if (x0 < 0 || y0 < 0 || x0 + kSide > image.width || y0 + kSide > image.height) return false;
    for (int y = y0; y < y0 + kSide; ++y)
      for (int x = x0; x < x0 + kSide; ++x)
        if (image.at(x, y) != 255) return false;
    return true;
  };
  for (int d = 0; d < InteriorBlocks::kMaxDepth; ++d)
    for (int dy = -d; dy <= d; ++dy)
      for (int dx = -d; dx <= d; ++dx)
        if (!interior((bx + dx) * kSide, (by + dy) * kSide)) return d;
  return InteriorBlocks::kMaxDepth;
}

}  // namespace

TEST_CASE("interior block depths are the chessboard distance to the nearest block with a non-255 pixel") {
  int deep = 0;
  for (const char* name : kImages) {
    const Canvas image = read_silhouette(name);
    const Workspace& ws = prepared(image);
    const ImageView encoded = ws.boundary_image();
    for (int by = 0; by * InteriorBlocks::kSide < encoded.height; ++by)
      for (int bx = 0; bx * InteriorBlocks::kSide < encoded.width; ++bx) {
        const int depth = ws.interior_blocks.depth(bx * InteriorBlocks::kSide,
                                                   by * InteriorBlocks::kSide);
        INFO(name << " block " << bx << "," << by);
        REQUIRE(depth == depth_by_definition(encoded, bx, by));
        deep += depth > 1;
      }
  }
  CHECK(deep > 100);  // the images have interiors worth jumping through
}

TEST_CASE("the march with interior blocks finds bit for bit the contacts of the march without") {
  // A wide opening so that the marches cross whole parts, and tilted directions besides the
  // normals, as the bisector tilt marches.
  const float opening = 600.0f;
  long compared = 0;
  for (const char* name : kImages) {
    const Canvas image = read_silhouette(name);
    const Workspace& ws = prepared(image);
    const ImageView encoded = ws.boundary_image();
    for (std::uint32_t i = 0; i < ws.boundary.count; ++i) {
      const BoundaryPixel& pixel = ws.boundary.pixels[i];
      ContactPair plain{}, jumping{};
      const ContactSearch a = find_opposite_contact(encoded, pixel, opening, plain);
      const ContactSearch b =
          find_opposite_contact(encoded, pixel, opening, jumping, &ws.interior_blocks);
      INFO(name << " boundary pixel " << pixel.x << "," << pixel.y);
      REQUIRE(a == b);
      REQUIRE(same_bits(plain, jumping));
      if (a != ContactSearch::Found && a != ContactSearch::TooWide) continue;
      for (int turn = -3; turn <= 3; ++turn) {
        const float angle = std::atan2(plain.normal1.y, plain.normal1.x) + 0.21f * float(turn);
        const Point2f direction{std::cos(angle), std::sin(angle)};
        ContactPair plain_tilt = plain, jumping_tilt = plain;
        const ContactSearch c = march_to_opposite(encoded, plain.p1, direction, opening, plain_tilt);
        const ContactSearch d = march_to_opposite(encoded, plain.p1, direction, opening,
                                                  jumping_tilt, &ws.interior_blocks);
        REQUIRE(c == d);
        REQUIRE(same_bits(plain_tilt, jumping_tilt));
        ++compared;
      }
    }
  }
  CHECK(compared > 10000);
}

namespace {

// Marches from three points in sixteen directions through `frame`, all part, at openings
// around the frame's edge: each must end as the step rule says, TooWide while the last step
// within the opening is still in the frame, NoOpposite after.
long check_marches_leave_the_frame(const ImageView& frame, const InteriorBlocks* interior) {
  const float w = float(frame.width), h = float(frame.height);
  long compared = 0;
  for (const Point2f start : {Point2f{20.3f, 24.0f}, Point2f{2.2f, 3.7f},
                              Point2f{w - 3.1f, h - 2.9f}})
    for (int turn = 0; turn < 16; ++turn) {
      const float angle = 0.3927f * float(turn) + 0.05f;
      const Point2f direction{std::cos(angle), std::sin(angle)};
      // Where the ray's nearest pixel leaves the frame: x or y at -0.5 or at size - 0.5.
      float edge = 1.0e9f;
      if (direction.x > 0) edge = std::min(edge, (w - 0.5f - start.x) / direction.x);
      if (direction.x < 0) edge = std::min(edge, (-0.5f - start.x) / direction.x);
      if (direction.y > 0) edge = std::min(edge, (h - 0.5f - start.y) / direction.y);
      if (direction.y < 0) edge = std::min(edge, (-0.5f - start.y) / direction.y);
      // The march's steps are 0.5 px apart from 0.01 px past the start: its last step in the
      // frame is the last 0.01 px short of the edge, its last step within the opening the last
      // at most a step past it. Cases within rounding of a step are skipped.
      const double to_edge = double(edge) - 0.02, step = kMarchStepPx;
      const auto near_a_step = [&](double d) {
        return std::fabs(d / step - std::round(d / step)) < 0.004;
      };
      if (near_a_step(to_edge)) continue;
      const long last_in_frame = long(std::ceil(to_edge / step)) - 1;
      for (float opening = 2.0f; opening < 100.0f; opening += 0.0625f) {
        if (near_a_step(double(opening) + step)) continue;
        const long last_in_opening = long(std::floor((double(opening) + step) / step));
        ContactPair contacts{};
        INFO("from " << start.x << "," << start.y << " at " << angle << " rad, opening "
                     << opening << ", edge at " << edge);
        REQUIRE(march_to_opposite(frame, start, direction, opening, contacts, interior) ==
                (last_in_opening <= last_in_frame ? ContactSearch::TooWide
                                                  : ContactSearch::NoOpposite));
        ++compared;
      }
    }
  return compared;
}

}  // namespace

TEST_CASE("a march through a part that fills the frame leaves the frame, never reads past it") {
  SECTION("in a larger buffer") {
    // The frame is a window of a buffer whose pixels around it are background: a march that
    // read past the frame's edge would find the part ending there, not the frame.
    constexpr int kWidth = 64, kHeight = 48, kPad = 16, kStride = kWidth + 2 * kPad;
    std::vector<std::uint8_t> buffer(std::size_t(kStride) * (kHeight + 2 * kPad), 0);
    for (int y = 0; y < kHeight; ++y)
      std::memset(&buffer[std::size_t(y + kPad) * kStride + kPad], 255, kWidth);
    const ImageView frame{&buffer[std::size_t(kPad) * kStride + kPad], kWidth, kHeight, kStride};
    CHECK(check_marches_leave_the_frame(frame, nullptr) > 30000);
  }
  SECTION("with interior blocks, in a frame of odd size that ends its memory") {
    // Blocks and their quarters overhang the frame's right and bottom edges; the sanitizers
    // stage sees any read past the last pixel. Scattered pixels of the part's outline code
    // (neither 0 nor 255: still part) leave most blocks not wholly interior, so the march
    // checks their quarters, at the edges too.
    constexpr int kWidth = 63, kHeight = 45;
    std::vector<std::uint8_t> pixels(std::size_t(kWidth) * kHeight, 255);
    for (int y = 0; y < kHeight; ++y)
      for (int x = 0; x < kWidth; ++x)
        if ((7 * x + 3 * y) % 23 == 0 || (x == kWidth - 1 && y % 5 == 0))
          pixels[std::size_t(y) * kWidth + x] = 128;
    const ImageView frame{pixels.data(), kWidth, kHeight, kWidth};
    PartSummary whole;
    whole.min_x = 0, whole.min_y = 0, whole.max_x = kWidth - 1, whole.max_y = kHeight - 1;
    InteriorBlocks& blocks = shared_workspace().interior_blocks;
    mark_interior_blocks(frame, whole, blocks);
    CHECK(check_marches_leave_the_frame(frame, &blocks) > 30000);
  }
}
