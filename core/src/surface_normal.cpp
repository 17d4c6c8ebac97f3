// The gradient of the part mask smoothed by a Gaussian (sigma 2 px) at one pixel, as a
// derivative-of-Gaussian sum over a 13 x 13 window: for each of its 13 rows, the 13 mask bits
// index two tables holding that row's Gaussian-weighted and derivative-weighted sums.
#include "quadgrasp/surface_normal.hpp"

#include <cmath>
#include <cstring>

#include "quadgrasp/deterministic_math.hpp"
#include "quadgrasp/segmentation.hpp"

namespace quadgrasp {
namespace {

constexpr int kRadius = 6;  // 3 sigma
constexpr int kSpan = 2 * kRadius + 1;
constexpr double kSigma = 2.0;
constexpr int kPatterns = 1 << kSpan;
constexpr int kPadBits = 64;  // one spare word left of each row: x - kRadius is never negative

struct Kernel {
  float gauss[kSpan];       // G(i)
  float derivative[kSpan];  // i * G(i): d/dx of the smoothed mask, up to scale
  float row_gauss[kPatterns];       // sum of G(i) over the set bits of a 13-bit row pattern
  float row_derivative[kPatterns];  // sum of i * G(i) over them
  float straight_edge;              // |gradient| at a straight edge, for the "no normal" floor
  constexpr Kernel() : gauss(), derivative(), row_gauss(), row_derivative(), straight_edge(0) {
    for (int i = -kRadius; i <= kRadius; ++i) {
      const double g = constexpr_math::exp(-double(i * i) / (2.0 * kSigma * kSigma));
      gauss[i + kRadius] = static_cast<float>(g);
      derivative[i + kRadius] = static_cast<float>(i * g);
    }
    for (int pattern = 0; pattern < kPatterns; ++pattern) {
      float sum = 0, weighted = 0;  // accumulated in float, in bit order: as a loop would
      for (int bit = 0; bit < kSpan; ++bit) {
        if (!(pattern & (1 << bit))) continue;
        sum += gauss[bit];
        weighted += derivative[bit];
      }
      row_gauss[pattern] = sum;
      row_derivative[pattern] = weighted;
    }
    float across = 0, along = 0;
    for (int i = 1; i <= kRadius; ++i) across += derivative[i + kRadius];
    for (int i = 0; i < kSpan; ++i) along += gauss[i];
    straight_edge = across * along;
  }
};

constexpr Kernel kKernel{};

// The 13 bits of row y from column x - kRadius on, bit 0 first.
unsigned row_pattern(const PartBits& bits, int x, int y) {
  const int position = x - kRadius + kPadBits;
  const int word = position >> 6, offset = position & 63;
  std::uint64_t value = bits.words[y][word] >> offset;
  if (offset > 64 - kSpan) value |= bits.words[y][word + 1] << (64 - offset);
  return static_cast<unsigned>(value) & (kPatterns - 1);
}

}  // namespace

void pack_part_bits(const ImageView& mask, const PartSummary& part, PartBits& bits) {
  bits.width = mask.width;
  bits.height = mask.height;
  const int x0 = part.min_x - kRadius < 0 ? 0 : part.min_x - kRadius;
  const int x1 = part.max_x + kRadius >= mask.width ? mask.width - 1 : part.max_x + kRadius;
  const int first_word = (x0 + kPadBits) >> 6, last_word = (x1 + kPadBits) >> 6;
  for (int y = part.min_y - kRadius; y <= part.max_y + kRadius; ++y) {
    if (y < 0 || y >= mask.height) continue;
    std::uint64_t* row_words = bits.words[y];
    std::memset(row_words + first_word, 0,
                sizeof(std::uint64_t) * static_cast<std::size_t>(last_word - first_word + 2));
    const std::uint8_t* row = mask.row(y);
    for (int x = x0; x <= x1; ++x) {
      const int position = x + kPadBits;
      row_words[position >> 6] |= std::uint64_t(row[x] == kMaskPart) << (position & 63);
    }
  }
}

bool inward_normal(const PartBits& bits, int x, int y, Point2f& normal) {
  float gx = 0, gy = 0;
  for (int j = -kRadius; j <= kRadius; ++j) {
    const int row = y + j;
    if (row < 0 || row >= bits.height) continue;
    const unsigned pattern = row_pattern(bits, x, row);
    gx += kKernel.row_derivative[pattern] * kKernel.gauss[j + kRadius];
    gy += kKernel.row_gauss[pattern] * kKernel.derivative[j + kRadius];
  }
  const float magnitude_sq = gx * gx + gy * gy;
  const float floor = 0.05f * kKernel.straight_edge;
  if (magnitude_sq < floor * floor) return false;
  const float inverse = 1.0f / std::sqrt(magnitude_sq);
  normal = {gx * inverse, gy * inverse};
  return true;
}

}  // namespace quadgrasp
