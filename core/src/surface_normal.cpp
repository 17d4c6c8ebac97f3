// The gradient of the part mask smoothed by a Gaussian (sigma 2 px), evaluated at one pixel as
// a derivative-of-Gaussian sum over a 13 x 13 window. Weights are compile-time constants.
#include "quadgrasp/surface_normal.hpp"

#include <cmath>

#include "quadgrasp/deterministic_math.hpp"
#include "quadgrasp/segmentation.hpp"

namespace quadgrasp {
namespace {

constexpr int kRadius = 6;  // 3 sigma
constexpr double kSigma = 2.0;

struct Kernel {
  float gauss[2 * kRadius + 1];       // G(i)
  float derivative[2 * kRadius + 1];  // i * G(i): d/dx of the smoothed mask, up to scale
  float straight_edge;                // |gradient| at a straight edge, for the "no normal" floor
  constexpr Kernel() : gauss(), derivative(), straight_edge(0) {
    for (int i = -kRadius; i <= kRadius; ++i) {
      const double g = constexpr_math::exp(-double(i * i) / (2.0 * kSigma * kSigma));
      gauss[i + kRadius] = static_cast<float>(g);
      derivative[i + kRadius] = static_cast<float>(i * g);
    }
    double across = 0, along = 0;
    for (int i = 1; i <= kRadius; ++i) across += derivative[i + kRadius];
    for (int i = -kRadius; i <= kRadius; ++i) along += gauss[i + kRadius];
    straight_edge = static_cast<float>(across * along);
  }
};

constexpr Kernel kKernel{};

}  // namespace

bool inward_normal(const ImageView& part_mask, float x, float y, Point2f& normal) {
  const int cx = nearest_pixel(x);
  const int cy = nearest_pixel(y);
  float gx = 0, gy = 0;
  for (int j = -kRadius; j <= kRadius; ++j) {
    const int py = cy + j;
    if (py < 0 || py >= part_mask.height) continue;
    const std::uint8_t* row = part_mask.row(py);
    float row_sum = 0, row_derivative = 0;
    for (int i = -kRadius; i <= kRadius; ++i) {
      const int px = cx + i;
      if (px < 0 || px >= part_mask.width || row[px] != kMaskPart) continue;
      row_sum += kKernel.gauss[i + kRadius];
      row_derivative += kKernel.derivative[i + kRadius];
    }
    gx += row_derivative * kKernel.gauss[j + kRadius];
    gy += row_sum * kKernel.derivative[j + kRadius];
  }
  const float magnitude_sq = gx * gx + gy * gy;
  const float floor = 0.05f * kKernel.straight_edge;
  if (magnitude_sq < floor * floor) return false;
  const float inverse = 1.0f / std::sqrt(magnitude_sq);
  normal = {gx * inverse, gy * inverse};
  return true;
}

}  // namespace quadgrasp
