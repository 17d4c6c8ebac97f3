#pragma once
// hal::Clock from CLOCK_MONOTONIC: never jumps with wall-clock changes.
#include "quadgrasp/hal/clock.hpp"

namespace quadgrasp::socketcan {

class MonotonicClock final : public hal::Clock {
 public:
  std::uint64_t now_us() override;
};

}  // namespace quadgrasp::socketcan
