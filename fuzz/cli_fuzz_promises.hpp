#pragma once
// What every CLI file parser promises its caller, checked by the fuzz targets: a refusal is one
// line naming the file first; a broken promise traps, so libFuzzer keeps the input.
#include <string>

namespace quadgrasp::fuzz {

inline void require(bool promise) {
  if (!promise) __builtin_trap();
}

inline void require_error_line(const std::string& message, const std::string& file) {
  require(message.rfind(file + ":", 0) == 0);
  require(message.size() > file.size() + 2);
  require(message.find('\n') == std::string::npos);
}

}  // namespace quadgrasp::fuzz
