#include "worst_case_inputs.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>

namespace quadgrasp::bench {
namespace {

constexpr std::uint8_t kPart = 255;
constexpr double kPi = 3.14159265358979323846;

void fill_rect(GreyFrame& f, int x0, int y0, int x1, int y1) {
  for (int y = std::max(0, y0); y < std::min(f.height, y1); ++y)
    for (int x = std::max(0, x0); x < std::min(f.width, x1); ++x) f.at(x, y) = kPart;
}

GreyFrame empty(int w, int h) { return GreyFrame("empty", w, h, 0); }

// Everything but a 2 px rim: one part far wider than any opening, with a frame-sized boundary.
GreyFrame filling(int w, int h) {
  GreyFrame f("filling-frame", w, h, 0);
  fill_rect(f, 2, 2, w - 2, h - 2);
  return f;
}

// A graspable bar that runs off the left edge: its extent is unknown.
GreyFrame touching_border(int w, int h) {
  GreyFrame f("touching-border", w, h, 0);
  fill_rect(f, 0, h / 2 - 30, w / 3, h / 2 + 30);
  return f;
}

// One-pixel squares inside a 4 px rim: the most runs a row can hold (segmentation's limit);
// the background squares meet only at corners, so hole filling turns it into a solid block.
GreyFrame checkerboard(int w, int h) {
  GreyFrame f("checkerboard", w, h, 0);
  for (int y = 4; y < h - 4; ++y)
    for (int x = 4; x < w - 4; ++x)
      if ((x + y) % 2 == 0) f.at(x, y) = kPart;
  return f;
}

// Uniform random grey (a fixed xorshift sequence) inside an 8 px rim: Otsu splits it near 128,
// leaving a ragged part whose boundary is as long as a part's can be.
GreyFrame noise(int w, int h) {
  GreyFrame f("noise", w, h, 0);
  std::uint32_t state = 2463534242u;
  for (int y = 8; y < h - 8; ++y)
    for (int x = 8; x < w - 8; ++x) {
      state ^= state << 13;
      state ^= state >> 17;
      state ^= state << 5;
      f.at(x, y) = static_cast<std::uint8_t>(state >> 24);
    }
  return f;
}

// Teeth 3 px wide and 3 px apart on a spine: every midline crosses dozens of them, each crossing
// a first contact whose ray across its tooth is parallel and cheap enough, and whose fingers
// land on the neighbouring teeth, so every level stores and collision-checks a full level of
// candidates. Tooth and spine together are longer than the opening and the comb is wider, so
// no grasp is left. 48 teeth of 140 px: about 14,000 boundary pixels and 50 runs a row, within
// the default capacities at 640x480 (15,680 boundary pixels, 12,800 runs), so the search, not a
// capacity, ends the plan; smaller frames get fewer, shorter teeth.
GreyFrame comb(int w, int h) {
  GreyFrame f("comb", w, h, 0);
  constexpr int kPitch = 6, kTooth = 3, kSpine = 20;
  const int teeth = std::min(48, (w - w / 4) / kPitch);
  const int tooth_length = std::min(140, h / 2);
  const int x0 = (w - (teeth * kPitch - (kPitch - kTooth))) / 2;
  const int tips = (h - tooth_length - kSpine) / 2, spine_top = tips + tooth_length;
  fill_rect(f, x0, spine_top, x0 + teeth * kPitch - (kPitch - kTooth), spine_top + kSpine);
  for (int t = 0; t < teeth; ++t)
    fill_rect(f, x0 + t * kPitch, tips, x0 + t * kPitch + kTooth, spine_top);
  return f;
}

// The same teeth across three quarters of the frame and two thirds of its height: more runs
// than a 640x480 capacity holds (about 160 a row) and more boundary than a 1024x1024 one
// (about 39,000 pixels), so it checks that a capacity stops the plan early and cheaply, in
// segmentation or in the boundary image, not that the search is bounded.
GreyFrame dense_comb(int w, int h) {
  GreyFrame f("dense-comb", w, h, 0);
  const int x0 = w / 8, x1 = w - w / 8, spine_top = h / 2 + h / 6;
  fill_rect(f, x0, spine_top, x1, spine_top + 20);
  for (int x = x0; x + 3 <= x1; x += 6) fill_rect(f, x, h / 6, x + 3, spine_top);
  return f;
}

// A disc of 60 px radius with 48 teeth to 75 px: flanks whose normals leave the friction cone
// of any opposite flank, and narrow gaps for the fingers.
GreyFrame gear(int w, int h) {
  GreyFrame f("gear", w, h, 0);
  const double cx = w / 2.0, cy = h / 2.0;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const double dx = x - cx, dy = y - cy, r = std::sqrt(dx * dx + dy * dy);
      const double phase = std::fmod((std::atan2(dy, dx) + kPi) * 48.0 / (2 * kPi), 1.0);
      if (r <= 60.0 || (r <= 75.0 && phase < 0.5)) f.at(x, y) = kPart;
    }
  return f;
}

// A grid of 5 x 5 px blobs 12 px apart: thousands of components to label, one chosen, every
// other an obstacle within a finger's reach.
GreyFrame blobs(int w, int h) {
  GreyFrame f("many-blobs", w, h, 0);
  for (int y = 8; y + 5 < h - 8; y += 12)
    for (int x = 8; x + 5 < w - 8; x += 12) fill_rect(f, x, y, x + 5, y + 5);
  return f;
}

// A disc twice as wide as the 160 px opening: every ray is too wide, so the planner searches
// every level and fails (or fills its node pool first).
GreyFrame too_wide(int w, int h) {
  GreyFrame f("wider-than-opening", w, h, 0);
  const double cx = w / 2.0, cy = h / 2.0;
  const double r = std::min(170.0, std::min(w, h) / 2.0 - 8.0);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x)
      if ((x - cx) * (x - cx) + (y - cy) * (y - cy) <= r * r) f.at(x, y) = kPart;
  return f;
}

}  // namespace

std::vector<WorstCaseInput> generated_worst_cases(int w, int h) {
  return {
      {empty(w, h), "nothing to find: the fastest exit"},
      {filling(w, h), "a part the size of the frame, wider than the opening"},
      {touching_border(w, h), "the only part is clipped by the frame"},
      {checkerboard(w, h), "most runs per row (segmentation), holes filled"},
      {noise(w, h), "random texture: longest ragged boundary"},
      {comb(w, h), "thin teeth: many candidates, fingers collide"},
      {dense_comb(w, h), "teeth past the run and boundary capacities"},
      {gear(w, h), "teeth: flanks outside the friction cone"},
      {blobs(w, h), "thousands of components, obstacles all round"},
      {too_wide(w, h), "wider than the opening everywhere: every level, no grasp"},
  };
}

}  // namespace quadgrasp::bench
