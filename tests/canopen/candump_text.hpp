#pragma once
// Frames as candump/cansend text ("60C#2B17100064000000"), so tests read like the docs' layouts.
#include <cstdio>
#include <string>

#include "quadgrasp/hal/can_transport.hpp"

namespace quadgrasp::test {

inline std::string candump_text(const hal::CanFrame& frame) {
  char text[40];
  int n = std::snprintf(text, sizeof text, frame.extended ? "%08X#" : "%03X#", frame.id);
  for (int i = 0; i < frame.dlc && i < 8; ++i) n += std::snprintf(text + n, sizeof text - n, "%02X", frame.data[i]);
  return text;
}

// Parses "ID#HEX" (standard ids only); a test helper, so malformed text is a test bug.
inline hal::CanFrame frame_from_text(const std::string& text) {
  hal::CanFrame frame;
  const std::size_t hash = text.find('#');
  frame.id = static_cast<std::uint32_t>(std::stoul(text.substr(0, hash), nullptr, 16));
  const std::string hex = text.substr(hash + 1);
  frame.dlc = static_cast<std::uint8_t>(hex.size() / 2);
  for (std::size_t i = 0; i < frame.dlc; ++i)
    frame.data[i] = static_cast<std::uint8_t>(std::stoul(hex.substr(2 * i, 2), nullptr, 16));
  return frame;
}

}  // namespace quadgrasp::test
