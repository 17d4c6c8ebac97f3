#pragma once
// The paper's own measurements (Stanley, Wu & Gruver 2000, Table I: average execution time per
// level of expansion), the yardstick the level table and the plot set ours beside.

namespace quadgrasp::bench {

struct PaperLevel {
  int level;
  int points;      // candidate points examined in that level
  double seconds;  // average execution time
};

constexpr PaperLevel kPaperTableI[] = {
    {1, 32, 0.093233}, {2, 128, 0.453123}, {3, 512, 1.20644}, {4, 2048, 2.4762}, {5, 8192, 7.79045},
};
constexpr int kPaperLevels = 5;

// The paper's Fig. 12 "ideal exponential growth": level 1's time, times four per level (each
// level has four times the windows of the one before).
inline double paper_exponential_seconds(int level) {
  double t = kPaperTableI[0].seconds;
  for (int l = 1; l < level; ++l) t *= 4.0;
  return t;
}

}  // namespace quadgrasp::bench
