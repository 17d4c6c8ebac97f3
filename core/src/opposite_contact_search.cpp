#include "quadgrasp/opposite_contact_search.hpp"

#include <cmath>
#include <cstdint>
#include <cstring>

#include "normal_probes.hpp"
#include "quadgrasp/floor_to_int.hpp"
#include "quadgrasp/deterministic_math.hpp"
#include "quadgrasp/search_limits.hpp"

namespace quadgrasp {
namespace {

constexpr float kSegmentSampleStep = 0.5f;  // px, as the independent checker samples

// Whether a crossing's bisection reads three points a round instead of one: 50% more reads, but
// a chain of three rounds, not six, of dependent reads. It pays where the core runs independent
// reads side by side (x86-64 and AArch64 cores); the 32-bit ARM targets, the Cortex-M7 among
// them, count instructions more than latency, and keep one read a halving.
#if defined(__x86_64__) || defined(__aarch64__)
constexpr bool kSpeculativeBisection = true;
#else
constexpr bool kSpeculativeBisection = false;
#endif
constexpr float kNotWithinReach = -1.0f;
constexpr float kLeftTheFrame = -2.0f;

bool inside(const ImageView& image, int x, int y) {
  return image.contains(x, y) && image.at(x, y) != 0;
}

// The nearest pixel of coordinate c + probe.along (c a pixel's), and of c - probe.along, as
// Point2f's sums round them: by the offset where it holds for every pixel. Else nearest_pixel()
// without its range test: the points are within 3 px of the frame.
int ahead_pixel(int c, const ProbeAxis& probe) {
  return probe.fixed ? c + probe.ahead : floor_of_small((float(c) + probe.along) + 0.5f);
}
int behind_pixel(int c, const ProbeAxis& probe) {
  return probe.fixed ? c + probe.behind : floor_of_small((float(c) - probe.along) + 0.5f);
}

bool is_boundary(const ImageView& image, int x, int y) {
  if (!image.contains(x, y)) return false;
  const std::uint8_t grey = image.at(x, y);
  return grey != 0 && grey != 255;
}

// part_indicator(), inlined into the march and its bisection, their hottest call.
// `cell_in_frame`: the caller knows all four corners are pixels of the frame.
inline float indicator(const ImageView& image, float x, float y, bool cell_in_frame = false) {
  // The points read here are within a few pixels of the frame.
  const int x0 = floor_of_small(x), y0 = floor_of_small(y);
  const float ax = x - static_cast<float>(x0), ay = y - static_cast<float>(y0);
  float corner[4];  // (x0, y0), (x0 + 1, y0), (x0, y0 + 1), (x0 + 1, y0 + 1)
  if (cell_in_frame || (x0 >= 0 && y0 >= 0 && x0 + 1 < image.width && y0 + 1 < image.height)) {
    const std::uint8_t* top_row = image.row(y0) + x0;
    const std::uint8_t* bottom_row = top_row + image.stride;
    corner[0] = top_row[0] != 0;
    corner[1] = top_row[1] != 0;
    corner[2] = bottom_row[0] != 0;
    corner[3] = bottom_row[1] != 0;
  } else {
    corner[0] = inside(image, x0, y0);
    corner[1] = inside(image, x0 + 1, y0);
    corner[2] = inside(image, x0, y0 + 1);
    corner[3] = inside(image, x0 + 1, y0 + 1);
  }
  const float top = (1 - ax) * corner[0] + ax * corner[1];
  const float bottom = (1 - ax) * corner[2] + ax * corner[3];
  return (1 - ay) * top + ay * bottom;
}

// Where the bilinear indicator crosses 0.5 between a (inside) and b (outside) along a ray, to
// 1/64 of the step: 0.008 px for the march, far below the outline's own quantisation.
float crossing_between(const ImageView& image, Point2f origin, Point2f direction, float a,
                       float b) {
  // Every point between two whose cells are in the frame has its cell there too; the margin
  // exceeds the rounding of the points computed between.
  const auto cell_in_frame = [&](float t) {
    const Point2f p = origin + t * direction;
    return p.x >= 0.01f && p.y >= 0.01f && p.x < float(image.width) - 1.01f &&
           p.y < float(image.height) - 1.01f;
  };
  const bool in_frame = cell_in_frame(a) && cell_in_frame(b);
  const auto inside_at = [&](float t) {
    const Point2f p = origin + t * direction;
    return indicator(image, p.x, p.y, in_frame) >= 0.5f;
  };
  int steps = kBisectionSteps;
  if (kSpeculativeBisection) {
    // Two halvings a round: the middle and both quarter points are read at once, then the
    // quarter on the kept side decides. The same points as one halving at a time (a quarter
    // point is the middle of the half kept), so the same crossing to the bit, but the three
    // reads overlap instead of each waiting for the last.
    for (; steps >= 2; steps -= 2) {
      const float middle = 0.5f * (a + b);
      const float low_quarter = 0.5f * (a + middle), high_quarter = 0.5f * (middle + b);
      const bool middle_inside = inside_at(middle);
      const bool low_inside = inside_at(low_quarter), high_inside = inside_at(high_quarter);
      if (middle_inside) {
        a = middle;
        if (high_inside) a = high_quarter;
        else b = high_quarter;
      } else {
        b = middle;
        if (low_inside) a = low_quarter;
        else b = low_quarter;
      }
    }
  }
  for (; steps > 0; --steps) {
    const float middle = 0.5f * (a + b);
    if (inside_at(middle)) a = middle;
    else b = middle;
  }
  return 0.5f * (a + b);
}

// How far the ray may go before its nearest pixel leaves the frame.
float reach_in_frame(const ImageView& image, Point2f origin, Point2f direction) {
  float reach = 3.0e38f;
  const auto limit = [&reach](float position, float velocity, float low, float high) {
    if (velocity > 0.0f) reach = std::fmin(reach, (high - position) / velocity);
    else if (velocity < 0.0f) reach = std::fmin(reach, (low - position) / velocity);
  };
  limit(origin.x, direction.x, -0.5f, float(image.width) - 0.5f);
  limit(origin.y, direction.y, -0.5f, float(image.height) - 0.5f);
  return reach;
}

// True when every point of the ray (a unit direction) up to `distance` along it has its nearest
// pixel in the frame, by a full pixel more than the rounding of the steps' points: then no step
// that far reaches the frame's edge.
bool frame_out_of_reach(const ImageView& image, Point2f origin, Point2f direction,
                        float distance) {
  const float reach_x = distance * std::fabs(direction.x) + 1.0f;
  const float reach_y = distance * std::fabs(direction.y) + 1.0f;
  return origin.x - reach_x >= -0.5f && origin.y - reach_y >= -0.5f &&
         origin.x + reach_x <= float(image.width) - 0.5f &&
         origin.y + reach_y <= float(image.height) - 0.5f;
}

// Where a ray leaves a square of interior blocks, with the divisions done once per ray.
class InteriorCrossing {
 public:
  InteriorCrossing(Point2f origin, Point2f direction, float step)
      : origin_(origin),
        inverse_(Point2f{direction.x != 0.0f ? 1.0f / direction.x : 0.0f,
                         direction.y != 0.0f ? 1.0f / direction.y : 0.0f}),
        forward_(Point2f{direction.x > 0.0f ? 1.0f : 0.0f, direction.y > 0.0f ? 1.0f : 0.0f}),
        moves_x_(direction.x != 0.0f),
        moves_y_(direction.y != 0.0f),
        inverse_step_(1.0f / step) {}

  // The last step whose point is still in the square of blocks within depth - 1 of the block
  // of pixel (x, y), where step `current`'s point is: all of them wholly interior.
  int last_step_inside(int x, int y, int depth, int current) const {
    const int reach = (depth - 1) * kSide;
    return last_step_in_square(corner_of(x) - reach, corner_of(y) - reach, 2 * reach + kSide,
                               current);
  }

  // The last step whose nearest pixel is still in the square of `side` pixels from (x0, y0),
  // where step `current`'s is. The 0.01 px margin exceeds the rounding here and in the march's
  // own points, so the step returned is never outside the square.
  int last_step_in_square(int x0, int y0, int side, int current) const {
    constexpr float kFar = 3.0e38f;
    // Points whose nearest pixel is in the square: [x0 - 0.5, x0 + side - 0.5).
    const float low_x = float(x0) - 0.5f, low_y = float(y0) - 0.5f, across = float(side);
    const float leave_x = moves_x_ ? (low_x + forward_.x * across - origin_.x) * inverse_.x : kFar;
    const float leave_y = moves_y_ ? (low_y + forward_.y * across - origin_.y) * inverse_.y : kFar;
    const float leave = leave_x < leave_y ? leave_x : leave_y;
    const int last = static_cast<int>((leave - 0.01f) * inverse_step_);
    return last > current ? last : current;
  }

 private:
  static constexpr int kSide = InteriorBlocks::kSide;
  static int corner_of(int pixel) { return pixel & ~(kSide - 1); }  // of its block; a power of 2
  Point2f origin_, inverse_, forward_;
  bool moves_x_, moves_y_;
  float inverse_step_;
};

// A quarter of an interior block: the square of pixels the march checks for itself where its
// block is not wholly interior.
constexpr int kQuarter = InteriorBlocks::kSide / 2;
static_assert(kQuarter == 4, "a quarter's row is read as one 32-bit word");

// Whether the quarter from (x0, y0) lies in the frame and all its pixels are 255.
bool wholly_interior(const ImageView& image, int x0, int y0) {
  if (x0 + kQuarter > image.width || y0 + kQuarter > image.height) return false;
  for (int y = y0; y < y0 + kQuarter; ++y) {
    std::uint32_t four;
    std::memcpy(&four, image.row(y) + x0, sizeof four);
    if (four != 0xFFFFFFFFu) return false;
  }
  return true;
}

// The first step k, at most `cap`, whose distance k * step passes `limit` (strictly when
// `strictly`), by the very comparison a step-by-step loop would make.
int first_step_past(float limit, float step, bool strictly, int cap) {
  const auto past = [&](int k) {
    const float t = static_cast<float>(k) * step;
    return strictly ? t > limit : t >= limit;
  };
  const float estimate = limit / step;
  int k = !(estimate > 1.0f) ? 1 : estimate >= static_cast<float>(cap) ? cap : int(estimate);
  while (k > 1 && past(k - 1)) --k;
  while (k < cap && !past(k)) ++k;
  return k;
}

// Distance from `origin` (inside) along the ray to the first point where the part ends. The
// march reads one pixel per step; only the crossing itself is refined bilinearly. Step k is at
// origin + (k * step) * direction, computed afresh, so that skipping the steps through the
// interior changes nothing but the time. This loop is the planner's hot path.
float first_exit(const ImageView& image, const InteriorBlocks* interior, Point2f origin,
                 Point2f direction, float step, float reach) {
  constexpr int kNoCap = 1 << 30;  // the frame is crossed in far fewer steps
  int out_of_frame, beyond_reach;
  if (frame_out_of_reach(image, origin, direction, reach + 2.0f * step)) {
    // Most rays: the frame's edge is no step's concern, and finding it would cost two divisions
    // and a search, per ray. The step found is the capped search's, as the cap cannot bind.
    beyond_reach = first_step_past(reach + step, step, true, kNoCap);
    out_of_frame = beyond_reach;  // or later: the same steps, the same answer
  } else {
    out_of_frame =
        first_step_past(reach_in_frame(image, origin, direction) - 0.01f, step, false, kNoCap);
    // Capped just past the frame: an opening wider than the frame leaves the frame first.
    beyond_reach = first_step_past(reach + step, step, true, out_of_frame + 1);
  }
  const int last = (beyond_reach < out_of_frame ? beyond_reach : out_of_frame) - 1;
  const InteriorCrossing crossing(origin, direction, step);
  // Steps up to this one are in a block already found not wholly interior (depth 0), so they
  // need not look its depth up again: most steps beside the outline are in such blocks.
  int shallow_until = interior ? 0 : last;
  for (int k = 1; k <= last; ++k) {
    const float t = static_cast<float>(k) * step;
    const Point2f p = origin + t * direction;
    // p lies in [-0.5, size - 0.5), so truncation after +0.5 is the nearest pixel.
    const int x = static_cast<int>(p.x + 0.5f), y = static_cast<int>(p.y + 0.5f);
    if (image.row(y)[x] == 255) {
      if (k <= shallow_until) continue;
      const int depth = interior->depth(x, y);
      if (depth > 0) {
        k = crossing.last_step_inside(x, y, depth, k);
      } else {
        // Beside the outline a block is rarely all 255, but its quarters away from it are.
        const int qx = x & ~(kQuarter - 1), qy = y & ~(kQuarter - 1);
        const int last_in_quarter = crossing.last_step_in_square(qx, qy, kQuarter, k);
        if (wholly_interior(image, qx, qy)) k = last_in_quarter;
        else shallow_until = last_in_quarter;
      }
      continue;
    }
    if (indicator(image, p.x, p.y) < 0.5f)  // outside, or at the outline
      return crossing_between(image, origin, direction, static_cast<float>(k - 1) * step, t);
  }
  return beyond_reach <= out_of_frame ? kNotWithinReach : kLeftTheFrame;
}

// The boundary pixel that carries the normal of an outline point reached along `towards`
// (pointing from inside the part to the point): the pixel just inside it, or a neighbour.
bool normal_near(const ImageView& image, Point2f point, Point2f towards, Point2f& normal) {
  const Point2f inner = point - 0.5f * towards;
  const int cx = nearest_pixel(inner.x), cy = nearest_pixel(inner.y);
  if (is_boundary(image, cx, cy)) return inward_normal_at(image, cx, cy, normal);
  for (int dy = -1; dy <= 1; ++dy)
    for (int dx = -1; dx <= 1; ++dx)
      if (is_boundary(image, cx + dx, cy + dy))
        return inward_normal_at(image, cx + dx, cy + dy, normal);
  return false;
}

}  // namespace

float part_indicator(const ImageView& image, float x, float y) {
  return indicator(image, x, y);
}

float segment_inside_fraction(const ImageView& image, Point2f p1, Point2f p2) {
  const Point2f span = p2 - p1;
  const float width = length(span);
  if (width <= 0.0f) return 0.0f;
  const Point2f axis = (1.0f / width) * span;
  const float trim = width * 0.25f < 2.0f ? width * 0.25f : 2.0f;
  const int samples = static_cast<int>(std::ceil((width - 2 * trim) / kSegmentSampleStep)) + 1;
  const int n = samples < 2 ? 2 : samples;
  int count = 0;
  for (int i = 0; i < n; ++i) {
    const float t = trim + (width - 2 * trim) * static_cast<float>(i) / static_cast<float>(n - 1);
    const Point2f p{p1.x + t * axis.x, p1.y + t * axis.y};
    // Within an interior pixel's square at most the diagonal neighbour of the four bilinear
    // corners can be outside, with weight <= 1/4: inside without the bilinear read.
    const int px = nearest_pixel(p.x), py = nearest_pixel(p.y);
    if (image.contains(px, py) && image.at(px, py) == 255) ++count;
    else count += part_indicator(image, p.x, p.y) >= 0.5f;
  }
  return static_cast<float>(count) / static_cast<float>(n);
}

bool inward_normal_at(const ImageView& image, int x, int y, Point2f& normal) {
  const std::uint8_t grey = image.at(x, y);
  const NormalProbes& probes = kNormalProbes.of[grey];
  for (int k = 0; k < 2; ++k) {
    const ProbeAxis& along_x = probes.x[k];
    const ProbeAxis& along_y = probes.y[k];
    bool ahead, behind;
    if (probes.fixed) {  // most codes: no test per coordinate
      ahead = inside(image, x + along_x.ahead, y + along_y.ahead);
      behind = inside(image, x + along_x.behind, y + along_y.behind);
    } else {
      ahead = inside(image, ahead_pixel(x, along_x), ahead_pixel(y, along_y));
      behind = inside(image, behind_pixel(x, along_x), behind_pixel(y, along_y));
    }
    if (ahead != behind) {
      const Point2f line = grey_direction(grey);
      normal = ahead ? line : -1.0f * line;
      return true;
    }
  }
  return false;
}

ContactSearch march_to_opposite(const ImageView& image, Point2f p1, Point2f direction,
                                float max_opening_px, ContactPair& out,
                                const InteriorBlocks* interior) {
  const Point2f origin = p1 + 0.01f * direction;
  const float width =
      first_exit(image, interior, origin, direction, kMarchStepPx, max_opening_px);
  if (width == kLeftTheFrame) return ContactSearch::NoOpposite;
  if (width < 0.0f) return ContactSearch::TooWide;
  out.p1 = p1;
  out.axis = direction;
  out.width = width + 0.01f;
  out.p2 = p1 + out.width * direction;
  if (out.width > max_opening_px) return ContactSearch::TooWide;
  if (out.width < kMinimumWidthPx) return ContactSearch::LeavesPart;
  if (!normal_near(image, out.p2, direction, out.normal2)) return ContactSearch::NoNormal;
  return ContactSearch::Found;
}

ContactSearch find_opposite_contact(const ImageView& image, const BoundaryPixel& start,
                                    float max_opening_px, ContactPair& out,
                                    const InteriorBlocks* interior) {
  Point2f inward;
  if (!inward_normal_at(image, start.x, start.y, inward)) return ContactSearch::NoNormal;
  const Point2f centre{float(start.x), float(start.y)};
  // The contact is where the outline is, not at the pixel centre half a pixel inside it.
  const float back =
      first_exit(image, nullptr, centre, -1.0f * inward, kOutlineStepPx, kOutlineReachPx);
  if (back < 0.0f) return ContactSearch::NoNormal;
  out.normal1 = inward;
  return march_to_opposite(image, centre - back * inward, inward, max_opening_px, out, interior);
}

}  // namespace quadgrasp
