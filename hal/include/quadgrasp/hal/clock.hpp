#pragma once
// A monotonic clock. Protocol state machines never read it themselves: the caller passes the
// time in, so tests step them with a fake clock.
#include <cstdint>

namespace quadgrasp::hal {

class Clock {
 public:
  // Microseconds since an arbitrary fixed origin; never goes backwards. Non-blocking.
  virtual std::uint64_t now_us() = 0;

 protected:
  ~Clock() = default;
};

}  // namespace quadgrasp::hal
