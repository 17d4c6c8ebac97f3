#pragma once
// A comb: a bar with `teeth` teeth hanging from it, each `tooth` px wide with `gap` px between
// them, long enough that the part's horizontal midline crosses every tooth twice.
#include "drawn_parts.hpp"

namespace quadgrasp::test {

inline Canvas drawn_comb(int teeth, float tooth = 4.0f, float gap = 4.0f) {
  const float pitch = tooth + gap;
  const float span = teeth * pitch - gap;
  Canvas canvas(int(span) + 80, 200);
  const float left = 40.0f;
  canvas.fill_rectangle(left + 0.5f * span, 50.0f, span, 20.0f, 0.0f);
  for (int t = 0; t < teeth; ++t)
    canvas.fill_rectangle(left + t * pitch + 0.5f * tooth, 100.0f, tooth, 100.0f, 0.0f);
  return canvas;
}

}  // namespace quadgrasp::test
