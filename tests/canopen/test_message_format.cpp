// The master's own formatter against the C library's snprintf, which the host has: every
// conversion the master's texts use, with widths, flags, truncation, and doubles at the
// precisions it prints. glibc rounds the exact binary value; ours rounds the fraction after
// scaling, so the two are compared on values that are not within a rounding error of a half.
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <string>

#include "message_format.hpp"

using quadgrasp::canopen::format_message;

namespace {

std::string ours(const char* format, double value) {
  char text[96];
  format_message(text, sizeof text, format, value);
  return text;
}

std::string glibc(const char* format, double value) {
  char text[96];
  std::snprintf(text, sizeof text, format, value);
  return text;
}

}  // namespace

TEST_CASE("message format: integers, strings and characters as printf writes them", "[format]") {
  char text[128], expected[128];
  const unsigned values[] = {0u, 7u, 12u, 0x605Au, 0x8130u, 0xFFFFFFFFu};
  for (unsigned v : values) {
    INFO(v);
    format_message(text, sizeof text, "node %u %04X %02x %08X %5u|%-5u| %d %i", v, v, v, v, v, v, int(v), -int(v & 0xFFFF));
    std::snprintf(expected, sizeof expected, "node %u %04X %02x %08X %5u|%-5u| %d %i", v, v, v, v, v, v, int(v), -int(v & 0xFFFF));
    CHECK(std::string(text) == expected);
  }
  format_message(text, sizeof text, "%s, %.3s, %6s|%-6s|%c %% %lu %lld %zu %hu", "quick stop", "abcdef", "ab",
                 "ab", 'x', 123456789ul, -9876543210ll, std::size_t(42), static_cast<unsigned short>(65535));
  std::snprintf(expected, sizeof expected, "%s, %.3s, %6s|%-6s|%c %% %lu %lld %zu %hu", "quick stop", "abcdef", "ab",
                "ab", 'x', 123456789ul, -9876543210ll, std::size_t(42), static_cast<unsigned short>(65535));
  CHECK(std::string(text) == expected);
}

TEST_CASE("message format: a short buffer keeps what fits, NUL-terminated, and the length is the whole text's",
          "[format]") {
  char text[8] = "xxxxxxx";
  CHECK(format_message(text, sizeof text, "node %u: %s", 12u, "no heartbeat") == 21);
  CHECK(std::string(text) == "node 12");
  char untouched[2] = {'a', 'b'};
  CHECK(format_message(untouched, 0, "%s", "anything") == 8);
  CHECK(untouched[0] == 'a');
}

TEST_CASE("message format: doubles at the master's precisions match glibc's digits", "[format]") {
  std::uint64_t state = 1;
  int compared = 0, mismatches = 0;
  std::string first_mismatch;
  for (int i = 0; i < 20000; ++i) {
    state = state * 6364136223846793005ull + 1442695040888963407ull;
    const double magnitude = std::ldexp(double(state >> 11), -53) * std::pow(10.0, double(i % 9) - 2.0);
    const double value = (i & 1) ? -magnitude : magnitude;
    const struct {
      const char* format;
      int digits;
    } kFormats[] = {{"%.2f", 2}, {"%.3f", 3}, {"%.0f", 0}, {"%f", 6}, {"%8.2f", 2}, {"%-8.1f|", 1}};
    for (const auto& [format, digits] : kFormats) {
      // Skip values whose next digit is within 1e-6 of a rounding half: there the two may differ.
      const double scaled = std::fabs(value) * std::pow(10.0, digits);
      if (std::fabs(scaled - std::floor(scaled) - 0.5) < 1e-6) continue;
      if (ours(format, value) != glibc(format, value) && first_mismatch.empty())
        first_mismatch = std::string(format) + " of " + std::to_string(value) + ": " + ours(format, value);
      mismatches += ours(format, value) != glibc(format, value);
      ++compared;
    }
  }
  INFO(first_mismatch);
  CHECK(mismatches == 0);
  CHECK(compared > 100000);
}

TEST_CASE("message format: an exact half rounds to even, as glibc does", "[format]") {
  for (double value : {0.125, 0.375, 2.5, 3.5, 30.125, -0.625, 1e6 + 0.5})
    for (const char* format : {"%.2f", "%.0f", "%.1f"}) {
      INFO(format << " of " << value);
      CHECK(ours(format, value) == glibc(format, value));
    }
  CHECK(ours("%.2f", 1e300) == "huge");
  CHECK(ours("%.2f", -HUGE_VAL) == "-inf");
  CHECK(ours("%.2f", std::nan("")) == "nan");
}
