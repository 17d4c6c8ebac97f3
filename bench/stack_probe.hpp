#pragma once
// Peak stack use of a call, measured by painting: the call runs on a thread whose stack is a
// buffer filled with a pattern, and afterwards the deepest overwritten byte tells how far the
// stack grew. The thread's own start-up use is measured the same way and subtracted.
#include <cstddef>
#include <functional>
#include <string>

namespace quadgrasp::bench {

struct StackMeasurement {
  bool ok = false;
  std::size_t peak_bytes = 0;  // of `call` alone
  std::string error;
};

// Runs `call` once on a painted stack of `stack_bytes`.
StackMeasurement measure_peak_stack(const std::function<void()>& call,
                                    std::size_t stack_bytes = 1u << 20);

}  // namespace quadgrasp::bench
