#pragma once
// Order statistics of a set of timings. Real-time users read the tail (p99, p99.9, max), so the
// summary keeps the exact sorted samples' ranks, never an average of the tail away.
#include <cstddef>
#include <vector>

namespace quadgrasp::bench {

struct Summary {
  std::size_t count = 0;
  double min = 0, median = 0, p99 = 0, p999 = 0, max = 0, mean = 0;
};

// The value at quantile q (0..1) of sorted samples: the nearest rank ceil(q*n), so p99 of 100
// samples is the 99th smallest and p99.9 of fewer than 1000 samples is the maximum.
double quantile_of_sorted(const std::vector<double>& sorted, double q);

// Summary of `samples` (any order; the vector is sorted in place). Empty input gives zeros.
Summary summarize(std::vector<double>& samples);

}  // namespace quadgrasp::bench
