#pragma once
// Solves a small dense system A x = b (n <= 8) in place by Gaussian elimination with partial
// pivoting. False when a pivot falls below `relative_tolerance` times the largest entry of A:
// the system is singular for the purpose at hand (degenerate point pairs).
namespace quadgrasp::calibration {

constexpr int kMaxUnknowns = 8;

bool solve_linear(double a[kMaxUnknowns][kMaxUnknowns], double b[kMaxUnknowns], int n,
                  double relative_tolerance);

}  // namespace quadgrasp::calibration
