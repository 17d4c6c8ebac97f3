#pragma once
// What every CLI file parser promises its caller, checked by the fuzz targets: a refusal is one
// line naming the file first; a broken promise traps, so libFuzzer keeps the input.
#include <cstddef>
#include <string>
#include <utility>

#include "cli_error.hpp"

namespace quadgrasp::fuzz {

inline void require(bool promise) {
  if (!promise) __builtin_trap();
}

inline void require_error_line(const std::string& message, const std::string& file) {
  require(message.rfind(file + ":", 0) == 0);
  require(message.size() > file.size() + 2);
  require(message.find('\n') == std::string::npos);
}

// A parser's answer to some bytes: its value, or the refusal it threw.
template <typename Value>
struct Parsed {
  bool ok = false;
  Value value{};
  std::string error;
};

// `read(text, size)` as the command line calls it: a refusal must be a bad-input error.
template <typename Read>
auto parse_with(Read read, const char* text, std::size_t size) {
  Parsed<decltype(read(text, size))> parsed;
  try {
    parsed.value = read(text, size);
    parsed.ok = true;
  } catch (const cli::CliError& e) {
    require(e.status == cli::kExitBadInput);
    parsed.error = e.what();
  }
  return parsed;
}

// The bytes parsed twice: the same verdict both times, and a refusal one line naming `file`.
// The caller compares the two values, which only it knows how to.
template <typename Parse>
auto parse_twice(Parse parse, const char* text, std::size_t size, const std::string& file) {
  auto first = parse(text, size);
  auto second = parse(text, size);
  require(first.ok == second.ok && first.error == second.error);
  if (!first.ok) require_error_line(first.error, file);
  return std::make_pair(std::move(first), std::move(second));
}

}  // namespace quadgrasp::fuzz
