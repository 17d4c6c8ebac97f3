#include <catch2/catch.hpp>

#include "statistics.hpp"

using namespace quadgrasp::bench;

TEST_CASE("summary ranks are the nearest-rank order statistics") {
  std::vector<double> samples;
  for (int i = 100; i >= 1; --i) samples.push_back(i);  // reversed: summarize must sort
  const Summary s = summarize(samples);
  CHECK(s.count == 100);
  CHECK(s.min == 1);
  CHECK(s.median == 50);
  CHECK(s.p99 == 99);
  CHECK(s.p999 == 100);  // fewer than 1000 samples: p99.9 is the maximum
  CHECK(s.max == 100);
  CHECK(s.mean == Approx(50.5));
}

TEST_CASE("p99.9 of 2000 samples is the 1998th, not the maximum") {
  std::vector<double> samples;
  for (int i = 1; i <= 2000; ++i) samples.push_back(i);
  const Summary s = summarize(samples);
  CHECK(s.p999 == 1998);
  CHECK(s.p99 == 1980);
}

TEST_CASE("a single outlier shows in max and not in the median") {
  std::vector<double> samples(999, 10.0);
  samples.push_back(5000.0);
  const Summary s = summarize(samples);
  CHECK(s.median == 10.0);
  CHECK(s.p99 == 10.0);
  CHECK(s.max == 5000.0);
}

TEST_CASE("an empty sample set summarises to zeros") {
  std::vector<double> none;
  const Summary s = summarize(none);
  CHECK(s.count == 0);
  CHECK(s.max == 0);
}
