#include "stack_probe.hpp"

#include <pthread.h>

#include <cstdlib>
#include <cstring>

namespace quadgrasp::bench {
namespace {

constexpr unsigned char kPaint = 0xA5;
constexpr std::size_t kPageBytes = 4096;

void* run_call(void* call) {
  (*static_cast<const std::function<void()>*>(call))();
  return nullptr;
}

// Bytes of the painted stack that a thread running `call` overwrote (the stack grows down, so
// the untouched paint is at the low end), or 0 with `error` set.
std::size_t painted_use(const std::function<void()>& call, std::size_t bytes, std::string& error) {
  void* stack = std::aligned_alloc(kPageBytes, bytes);
  if (stack == nullptr) {
    error = "cannot allocate the painted stack";
    return 0;
  }
  std::memset(stack, kPaint, bytes);
  pthread_attr_t attributes;
  pthread_attr_init(&attributes);
  pthread_t thread;
  int failure = pthread_attr_setstack(&attributes, stack, bytes);
  if (failure == 0)
    failure =
        pthread_create(&thread, &attributes, run_call, const_cast<std::function<void()>*>(&call));
  pthread_attr_destroy(&attributes);
  std::size_t used = 0;
  if (failure != 0) {
    error = std::string("cannot start the probe thread: ") + std::strerror(failure);
  } else {
    pthread_join(thread, nullptr);
    const unsigned char* low = static_cast<const unsigned char*>(stack);
    std::size_t untouched = 0;
    while (untouched < bytes && low[untouched] == kPaint) ++untouched;
    used = bytes - untouched;
  }
  std::free(stack);
  return used;
}

}  // namespace

StackMeasurement measure_peak_stack(const std::function<void()>& call, std::size_t stack_bytes) {
  StackMeasurement m;
  const std::function<void()> nothing = [] {};
  const std::size_t baseline = painted_use(nothing, stack_bytes, m.error);
  if (!m.error.empty()) return m;
  const std::size_t used = painted_use(call, stack_bytes, m.error);
  if (!m.error.empty()) return m;
  m.ok = true;
  m.peak_bytes = used > baseline ? used - baseline : 0;
  return m;
}

}  // namespace quadgrasp::bench
