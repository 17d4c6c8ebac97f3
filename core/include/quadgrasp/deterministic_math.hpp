#pragma once
// Maths that gives the same bits on every target. libm's transcendental functions may differ
// in the last bit between C libraries and architectures, which would let one frame give two
// grasps on two controllers. So tables are computed at compile time by constexpr series, and
// the only run-time operations are + - * / and sqrt, which IEEE 754 rounds exactly everywhere
// (docs/determinism.md).

namespace quadgrasp {

constexpr double kPi = 3.14159265358979323846;

// atan2(y, x) in (-pi, pi], from a 1024-entry table with linear interpolation
// (error below 1e-6 rad). atan2(0, 0) is 0.
float deterministic_atan2(float y, float x);

namespace constexpr_math {

// e^x for |x| <= 40 by range halving and a Taylor series.
constexpr double exp(double x) {
  int halvings = 0;
  while (x > 0.5 || x < -0.5) {
    x *= 0.5;
    ++halvings;
  }
  double term = 1.0, sum = 1.0;
  for (int k = 1; k < 30; ++k) {
    term *= x / k;
    sum += term;
  }
  for (int i = 0; i < halvings; ++i) sum *= sum;
  return sum;
}

// atan(t) for 0 <= t <= 1, reduced to |u| <= tan(pi/8) around pi/4 for a fast series.
constexpr double atan_unit(double t) {
  double base = 0.0, u = t;
  if (t > 0.41421356237309503) {
    base = kPi / 4.0;
    u = (t - 1.0) / (t + 1.0);
  }
  double sum = 0.0, power = u;
  for (int k = 0; k < 60; ++k) {
    sum += (k % 2 == 0 ? 1.0 : -1.0) * power / (2 * k + 1);
    power *= u * u;
  }
  return base + sum;
}

// sin and cos for |x| <= 2 pi by a Taylor series.
constexpr double sin(double x) {
  double term = x, sum = x;
  for (int k = 1; k < 40; ++k) {
    term *= -x * x / ((2 * k) * (2 * k + 1));
    sum += term;
  }
  return sum;
}
constexpr double cos(double x) {
  double term = 1.0, sum = 1.0;
  for (int k = 1; k < 40; ++k) {
    term *= -x * x / ((2 * k - 1) * (2 * k));
    sum += term;
  }
  return sum;
}

}  // namespace constexpr_math
}  // namespace quadgrasp
