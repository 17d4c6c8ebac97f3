#pragma once
// A PlanResult written out in full as text, one fact per line, every float as a C99 hex float
// (the text printf's %a gives for the float promoted to double): two texts are equal exactly
// when the plans are equal bit for bit. Written without the C library and without the heap, so
// that the bare-metal firmware prints the very record the determinism test compares on Linux
// (tests/determinism, docs/determinism.md).
#include <cstddef>

#include "quadgrasp/plan_result.hpp"

namespace quadgrasp::cortex_m7 {

// Appends to a caller-owned buffer, always NUL-terminated; text that does not fit is cut and
// marks the writer as overflowed.
class TextWriter {
 public:
  TextWriter(char* buffer, std::size_t capacity);
  void text(const char* s);
  void character(char c);
  void unsigned_number(unsigned long value);
  void signed_number(long value);
  void hex_float(float value);
  const char* c_str() const { return buffer_; }
  std::size_t size() const { return length_; }
  bool overflowed() const { return overflowed_; }

 private:
  char* buffer_;
  std::size_t capacity_;
  std::size_t length_ = 0;
  bool overflowed_ = false;
};

// Room for one record at any capacity: about 1.5 KiB with four alternatives.
constexpr std::size_t kPlanTextCapacity = 4096;

// Writes "plan <image> <configuration>\n", the result, and "end\n".
void write_plan_text(TextWriter& out, const char* image_name, const char* configuration_name,
                     const PlanResult& result);

}  // namespace quadgrasp::cortex_m7
