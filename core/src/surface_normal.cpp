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
constexpr int kPadBits = PartBits::kPadBits;  // x - kRadius is never negative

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

static_assert(__BYTE_ORDER__ == __ORDER_LITTLE_ENDIAN__, "row bit k is bit k % 8 of byte k / 8");
static_assert(kSpan + 7 <= 32, "one 32-bit load holds a window row at any bit offset");

// Where the 13 bits from column x - kRadius on sit in every row: the same byte and shift for
// all 13 rows of a window, so they are found once per pixel, and each row is then one
// unaligned 32-bit load (cheap on x86-64 and the Cortex-M7 alike) instead of a word pair.
struct WindowColumn {
  int byte;
  int shift;
  explicit WindowColumn(int x)
      : byte((x - kRadius + kPadBits) >> 3), shift((x - kRadius + kPadBits) & 7) {}
};

// The 13 bits of row y at `column`, bit 0 first. The padding words keep the load in the row.
unsigned row_pattern(const PartBits& bits, WindowColumn column, int y) {
  std::uint32_t value;
  std::memcpy(&value, reinterpret_cast<const unsigned char*>(bits.words[y]) + column.byte,
              sizeof value);
  return (value >> column.shift) & (kPatterns - 1);
}

// The part bit (bit 0: kMaskPart is odd, kMaskObstacle and kMaskBackground even) of eight
// mask bytes, gathered into one byte by a multiply.
std::uint64_t part_bits_of_eight(const std::uint8_t* bytes) {
  std::uint64_t word;
  std::memcpy(&word, bytes, 8);
  return ((word & 0x0101010101010101ull) * 0x0102040810204080ull) >> 56;
}

static_assert((kMaskPart & 1) == 1 && (kMaskObstacle & 1) == 0 && (kMaskBackground & 1) == 0,
              "part_bits_of_eight reads the part from bit 0 of the mask");

// Word w of a row's bits. A word wholly in the frame, all but the edge ones, takes eight
// multiplies and no test; only in a word the frame's edge cuts is each chunk tested.
std::uint64_t packed_word(const std::uint8_t* row, int w, int width) {
  const int x0 = (w << 6) - kPadBits;
  std::uint64_t value = 0;
  if (x0 >= 0 && x0 + 64 <= width) {
    for (int chunk = 0; chunk < 8; ++chunk)
      value |= part_bits_of_eight(row + x0 + chunk * 8) << (chunk * 8);
    return value;
  }
  for (int chunk = 0; chunk < 8; ++chunk) {
    const int x = x0 + chunk * 8;
    std::uint64_t eight = 0;
    if (x >= 0 && x + 8 <= width) {
      eight = part_bits_of_eight(row + x);
    } else {
      for (int i = 0; i < 8; ++i)
        if (x + i >= 0 && x + i < width && row[x + i] == kMaskPart) eight |= 1u << i;
    }
    value |= eight << (chunk * 8);
  }
  return value;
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
    const std::uint8_t* row = mask.row(y);
    row_words[first_word - 1] = 0;
    row_words[last_word + 1] = 0;
    for (int w = first_word; w <= last_word; ++w) row_words[w] = packed_word(row, w, mask.width);
  }
}

// The window's sums over rows [first, last] of it, in row order: the floats of one loop over
// the window, whatever rows it skips.
void window_gradient(const PartBits& bits, WindowColumn column, int top, int first, int last,
                     float& gx, float& gy) {
  for (int k = first; k <= last; ++k) {
    const unsigned pattern = row_pattern(bits, column, top + k);
    gx += kKernel.row_derivative[pattern] * kKernel.gauss[k];
    gy += kKernel.row_gauss[pattern] * kKernel.derivative[k];
  }
}

bool inward_normal(const PartBits& bits, int x, int y, Point2f& normal) {
  const WindowColumn column(x);
  const int top = y - kRadius;
  float gx = 0, gy = 0;
  // Rows off the frame add nothing. Most windows have none: a loop of constant length then,
  // which the compiler lays out without a test per row.
  if (top >= 0 && top + kSpan <= bits.height)
    window_gradient(bits, column, top, 0, kSpan - 1, gx, gy);
  else
    window_gradient(bits, column, top, top < 0 ? -top : 0,
                    top + kSpan > bits.height ? bits.height - 1 - top : kSpan - 1, gx, gy);
  const float magnitude_sq = gx * gx + gy * gy;
  const float floor = 0.05f * kKernel.straight_edge;
  if (magnitude_sq < floor * floor) return false;
  const float inverse = 1.0f / std::sqrt(magnitude_sq);
  normal = {gx * inverse, gy * inverse};
  return true;
}

}  // namespace quadgrasp
