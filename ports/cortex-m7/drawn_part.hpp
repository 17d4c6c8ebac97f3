#pragma once
// The example firmware has no camera, so its frame is drawn by the compiler: a spanner-like
// part (a ring head and a handle with a rounded end) on a table, with a shading gradient on
// the table and a fine texture on the part so that segmentation sees a real grey frame, not a
// 0/255 mask. Integer arithmetic only, evaluated at compile time into read-only memory.
#include <cstdint>

namespace quadgrasp::cortex_m7 {

constexpr int kDrawnWidth = 160;
constexpr int kDrawnHeight = 120;

struct DrawnFrame {
  std::uint8_t pixels[kDrawnWidth * kDrawnHeight];
};

constexpr bool inside_disc(int x, int y, int cx, int cy, int r) {
  return (x - cx) * (x - cx) + (y - cy) * (y - cy) <= r * r;
}

constexpr bool on_drawn_part(int x, int y) {
  const bool head = inside_disc(x, y, 50, 58, 25) && !inside_disc(x, y, 50, 58, 9);
  const bool handle = x >= 60 && x <= 132 && y >= 50 && y <= 66;
  const bool handle_end = inside_disc(x, y, 132, 58, 8);
  return head || handle || handle_end;
}

constexpr DrawnFrame draw_part() {
  DrawnFrame frame{};
  for (int y = 0; y < kDrawnHeight; ++y) {
    for (int x = 0; x < kDrawnWidth; ++x) {
      const int table = 34 + y / 8 + x / 16;          // light falls off across the table
      const int part = 186 + (x * 7 + y * 3) % 9;     // machined surface
      frame.pixels[y * kDrawnWidth + x] =
          static_cast<std::uint8_t>(on_drawn_part(x, y) ? part : table);
    }
  }
  return frame;
}

}  // namespace quadgrasp::cortex_m7
