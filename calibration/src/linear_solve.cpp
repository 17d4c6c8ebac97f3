#include "linear_solve.hpp"

#include <cmath>

namespace quadgrasp::calibration {

bool solve_linear(double a[kMaxUnknowns][kMaxUnknowns], double b[kMaxUnknowns], int n,
                  double relative_tolerance) {
  double largest = 0.0;
  for (int r = 0; r < n; ++r)
    for (int c = 0; c < n; ++c) largest = std::fmax(largest, std::fabs(a[r][c]));
  if (!(largest > 0.0)) return false;
  const double tiny = largest * relative_tolerance;
  for (int col = 0; col < n; ++col) {
    int pivot = col;
    for (int r = col + 1; r < n; ++r)
      if (std::fabs(a[r][col]) > std::fabs(a[pivot][col])) pivot = r;
    if (!(std::fabs(a[pivot][col]) > tiny)) return false;
    if (pivot != col) {
      for (int c = 0; c < n; ++c) {
        const double t = a[col][c];
        a[col][c] = a[pivot][c];
        a[pivot][c] = t;
      }
      const double t = b[col];
      b[col] = b[pivot];
      b[pivot] = t;
    }
    for (int r = col + 1; r < n; ++r) {
      const double f = a[r][col] / a[col][col];
      for (int c = col; c < n; ++c) a[r][c] -= f * a[col][c];
      b[r] -= f * b[col];
    }
  }
  for (int r = n - 1; r >= 0; --r) {
    double s = b[r];
    for (int c = r + 1; c < n; ++c) s -= a[r][c] * b[c];
    b[r] = s / a[r][r];
  }
  return true;
}

}  // namespace quadgrasp::calibration
