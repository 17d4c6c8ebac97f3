#pragma once
// The bench's one clock: monotonic, never adjusted, read as microseconds.
#include <chrono>

namespace quadgrasp::bench {

using BenchClock = std::chrono::steady_clock;

inline double microseconds_between(BenchClock::time_point from, BenchClock::time_point to) {
  return std::chrono::duration<double, std::micro>(to - from).count();
}

}  // namespace quadgrasp::bench
