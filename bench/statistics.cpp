#include "statistics.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace quadgrasp::bench {

double quantile_of_sorted(const std::vector<double>& sorted, double q) {
  if (sorted.empty()) return 0.0;
  const double n = static_cast<double>(sorted.size());
  // A hair below the product keeps 0.99 * 100 at rank 99 despite binary rounding.
  std::size_t rank = static_cast<std::size_t>(std::ceil(q * n - 1e-9));
  rank = std::clamp<std::size_t>(rank, 1, sorted.size());
  return sorted[rank - 1];
}

Summary summarize(std::vector<double>& samples) {
  Summary s;
  if (samples.empty()) return s;
  std::sort(samples.begin(), samples.end());
  s.count = samples.size();
  s.min = samples.front();
  s.max = samples.back();
  s.median = quantile_of_sorted(samples, 0.5);
  s.p99 = quantile_of_sorted(samples, 0.99);
  s.p999 = quantile_of_sorted(samples, 0.999);
  s.mean = std::accumulate(samples.begin(), samples.end(), 0.0) / static_cast<double>(s.count);
  return s;
}

}  // namespace quadgrasp::bench
