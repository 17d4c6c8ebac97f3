// Segmentation on runs: one pass over the pixels turns each row into background runs; hole
// elimination and component labelling then work on runs with union-find, never on pixels.
#include "quadgrasp/segmentation.hpp"

#include <cstring>

namespace quadgrasp {
namespace {

// Union-find over RunTable::runs[].link. The root of a set is its smallest index, so a
// virtual run 0 that every border-touching background run joins stays the root of "outside".
std::uint32_t find_root(Run* runs, std::uint32_t r) {
  while (runs[r].link != r) {
    runs[r].link = runs[runs[r].link].link;  // path halving
    r = runs[r].link;
  }
  return r;
}

void unite(Run* runs, std::uint32_t a, std::uint32_t b) {
  a = find_root(runs, a);
  b = find_root(runs, b);
  if (a < b) runs[b].link = a;
  else if (b < a) runs[a].link = b;
}

void push_run(RunTable& table, int x0, int x1) {
  Run& run = table.runs[table.count];
  run.x0 = static_cast<std::uint16_t>(x0);
  run.x1 = static_cast<std::uint16_t>(x1);
  run.link = table.count;
  ++table.count;
}

// Joins the runs of two consecutive rows that touch. `reach` is 0 for 4-connectivity (runs must
// share a column) and 1 for 8-connectivity (diagonal neighbours count).
void join_rows(RunTable& table, int y, int reach) {
  std::uint32_t a = table.row_begin[y - 1], a_end = table.row_begin[y];
  std::uint32_t b = table.row_begin[y], b_end = table.row_begin[y + 1];
  while (a < a_end && b < b_end) {
    const Run& above = table.runs[a];
    const Run& below = table.runs[b];
    if (above.x0 < below.x1 + reach && below.x0 < above.x1 + reach) unite(table.runs, a, b);
    if (above.x1 < below.x1) ++a;
    else ++b;
  }
}

struct Classifier {
  std::uint8_t threshold;
  bool part_darker;
};

// One row classified into 0 (background) / 1 (part) bytes: a branch-free loop the compiler
// vectorises.
void classify_row(const std::uint8_t* row, int width, Classifier c, std::uint8_t* out) {
  const std::uint8_t t = c.threshold;
  if (c.part_darker)
    for (int x = 0; x < width; ++x) out[x] = row[x] <= t;
  else
    for (int x = 0; x < width; ++x) out[x] = row[x] > t;
}

// Eight class bytes (0/1) as eight bits, first byte lowest, by one multiply.
std::uint64_t eight_bits(const std::uint8_t* classes) {
  std::uint64_t word;
  std::memcpy(&word, classes, 8);
  return (word * 0x0102040810204080ull) >> 56;
}

// Calls emit(x0, x1) for each background run [x0, x1) of a classified row. The row is read 64
// pixels a word and only the places where the class changes are visited, so a ragged row
// costs per change, not per pixel, and no branch depends on a pixel.
template <typename Emit>
void background_runs(std::uint8_t* classes, int width, Emit emit) {
  const int padded = (width + 64) & ~63;  // at least one pixel past the row
  for (int x = width; x < padded; ++x) classes[x] = 1;  // past the row: part, ends a run
  std::uint64_t previous = 1;  // left of the row: part, so a run may start at x = 0
  int run_start = -1;
  for (int base = 0; base < padded; base += 64) {
    std::uint64_t bits = 0;
    for (int k = 0; k < 8; ++k) bits |= eight_bits(classes + base + 8 * k) << (8 * k);
    std::uint64_t changes = bits ^ ((bits << 1) | previous);
    previous = bits >> 63;
    while (changes) {
      const int x = base + __builtin_ctzll(changes);
      changes &= changes - 1;
      if (run_start < 0) {
        run_start = x;  // part -> background
      } else {
        emit(run_start, x);  // background -> part
        run_start = -1;
      }
    }
  }
}

// Four interleaved histograms, summed at the end, so consecutive equal pixels do not wait on
// each other's increment.
void histogram_of(const ImageView& image, std::uint32_t histogram[256]) {
  std::uint32_t partial[4][256] = {};
  for (int y = 0; y < image.height; ++y) {
    const std::uint8_t* row = image.row(y);
    int x = 0;
    for (; x + 4 <= image.width; x += 4) {
      ++partial[0][row[x]];
      ++partial[1][row[x + 1]];
      ++partial[2][row[x + 2]];
      ++partial[3][row[x + 3]];
    }
    for (; x < image.width; ++x) ++partial[0][row[x]];
  }
  for (int v = 0; v < 256; ++v)
    histogram[v] = partial[0][v] + partial[1][v] + partial[2][v] + partial[3][v];
}

double border_mean(const ImageView& image) {
  std::uint64_t sum = 0, count = 0;
  for (int x = 0; x < image.width; ++x) {
    sum += image.at(x, 0) + image.at(x, image.height - 1);
    count += 2;
  }
  for (int y = 1; y + 1 < image.height; ++y) {
    sum += image.at(0, y) + image.at(image.width - 1, y);
    count += 2;
  }
  return double(sum) / double(count);
}

// Threshold and polarity. A frame holding only 0 and one other value is a silhouette: its part
// is the non-zero pixels, whatever the border says.
Classifier choose_classifier(const ImageView& image, const SegmentationConfig& config,
                             PartSummary& part) {
  std::uint32_t histogram[256];
  histogram_of(image, histogram);
  int levels_used = 0;
  for (int v = 0; v < 256; ++v) levels_used += histogram[v] != 0;
  part.binary_input = levels_used <= 2 && histogram[0] != 0;
  Classifier c{0, false};
  if (config.threshold_mode == ThresholdMode::Fixed) c.threshold = config.fixed_threshold;
  else if (!part.binary_input) c.threshold = otsu_threshold(histogram);
  if (config.polarity == Polarity::PartDarker) c.part_darker = true;
  else if (config.polarity == Polarity::Auto && !part.binary_input)
    c.part_darker = border_mean(image) > double(c.threshold);
  part.threshold = c.threshold;
  part.part_darker = c.part_darker;
  return c;
}

// Background runs of every row, 4-connected, with those reachable from the frame border joined
// to the virtual run 0.
void label_background(const ImageView& image, Classifier c, RunTable& bg) {
  bg.count = 0;
  push_run(bg, 0, 0);  // the virtual "outside" run
  const int w = image.width, h = image.height;
  std::uint8_t classes[kMaxWidth + 64];
  for (int y = 0; y < h; ++y) {
    bg.row_begin[y] = bg.count;
    classify_row(image.row(y), w, c, classes);
    background_runs(classes, w, [&bg](int x0, int x1) { push_run(bg, x0, x1); });
    bg.row_begin[y + 1] = bg.count;
    for (std::uint32_t r = bg.row_begin[y]; r < bg.row_begin[y + 1]; ++r) {
      const Run& run = bg.runs[r];
      if (y == 0 || y == h - 1 || run.x0 == 0 || run.x1 == w) unite(bg.runs, 0, r);
    }
    if (y > 0) join_rows(bg, y, 0);
  }
}

// Filled part runs: the complement of the outside background, so holes become part.
void label_filled(const ImageView& image, RunTable& bg, RunTable& filled) {
  filled.count = 0;
  const int w = image.width;
  for (int y = 0; y < image.height; ++y) {
    filled.row_begin[y] = filled.count;
    int x = 0;
    for (std::uint32_t r = bg.row_begin[y]; r < bg.row_begin[y + 1]; ++r) {
      if (find_root(bg.runs, r) != 0) continue;  // a hole: stays part
      if (bg.runs[r].x0 > x) push_run(filled, x, bg.runs[r].x0);
      x = bg.runs[r].x1;
    }
    if (x < w) push_run(filled, x, w);
    filled.row_begin[y + 1] = filled.count;
    if (y > 0) join_rows(filled, y, 1);
  }
}

constexpr std::uint32_t kTouchesBorder = 0x80000000u;

void measure_components(const ImageView& image, RunTable& filled, std::uint32_t* area) {
  for (std::uint32_t r = 0; r < filled.count; ++r) area[r] = 0;
  for (int y = 0; y < image.height; ++y) {
    for (std::uint32_t r = filled.row_begin[y]; r < filled.row_begin[y + 1]; ++r) {
      const Run& run = filled.runs[r];
      const std::uint32_t root = find_root(filled.runs, r);
      area[root] += run.x1 - run.x0;
      if (y == 0 || y == image.height - 1 || run.x0 == 0 || run.x1 == image.width)
        area[root] |= kTouchesBorder;
    }
  }
}

struct Choice {
  std::uint32_t root = 0;
  bool found = false;
  bool clipped = false;
};

// The largest part that lies wholly in view; only when every part touches the border, the
// largest of those (reported as clipped).
Choice choose_part(const RunTable& filled, const std::uint32_t* area, std::uint32_t min_area,
                   int& parts_in_view) {
  Choice inside, clipped;
  std::uint32_t best_inside = 0, best_clipped = 0;
  parts_in_view = 0;
  for (std::uint32_t r = 0; r < filled.count; ++r) {
    if (filled.runs[r].link != r) continue;
    const std::uint32_t size = area[r] & ~kTouchesBorder;
    if (size < min_area) continue;
    ++parts_in_view;
    if (!(area[r] & kTouchesBorder) && size > best_inside) {
      best_inside = size;
      inside = {r, true, false};
    } else if ((area[r] & kTouchesBorder) && size > best_clipped) {
      best_clipped = size;
      clipped = {r, true, true};
    }
  }
  return inside.found ? inside : clipped;
}

void rasterise(const ImageView& image, RunTable& filled, const std::uint32_t* area,
               std::uint32_t min_area, std::uint32_t chosen, const MutableImageView& mask,
               PartSummary& part) {
  std::int64_t sum_x2 = 0, sum_y = 0;  // sum of 2x keeps run sums integral
  std::uint32_t total = 0;
  for (int y = 0; y < image.height; ++y) {
    std::uint8_t* out = mask.row(y);
    std::memset(out, kMaskBackground, static_cast<std::size_t>(image.width));
    for (std::uint32_t r = filled.row_begin[y]; r < filled.row_begin[y + 1]; ++r) {
      const Run& run = filled.runs[r];
      const std::uint32_t root = find_root(filled.runs, r);
      if ((area[root] & ~kTouchesBorder) < min_area) continue;
      const bool is_chosen = root == chosen;
      std::memset(out + run.x0, is_chosen ? kMaskPart : kMaskObstacle, run.x1 - run.x0);
      if (!is_chosen) continue;
      const std::int64_t length = run.x1 - run.x0;
      total += static_cast<std::uint32_t>(length);
      sum_x2 += length * (run.x0 + run.x1 - 1);
      sum_y += length * y;
      if (run.x0 < part.min_x) part.min_x = run.x0;
      if (run.x1 - 1 > part.max_x) part.max_x = run.x1 - 1;
      if (y < part.min_y) part.min_y = y;
      part.max_y = y;
    }
  }
  part.area_px = total;
  if (total == 0) return;  // no part: the centroid stays (0, 0), never 0/0
  part.centroid = {static_cast<float>(double(sum_x2) / (2.0 * double(total))),
                   static_cast<float>(double(sum_y) / double(total))};
}

}  // namespace

std::uint8_t otsu_threshold(const std::uint32_t histogram[256]) {
  double total = 0, weighted_total = 0;
  for (int v = 0; v < 256; ++v) {
    total += histogram[v];
    weighted_total += double(v) * histogram[v];
  }
  if (total == 0) return 0;
  double below = 0, weighted_below = 0, best = -1.0;
  int best_t = 0;
  for (int t = 0; t < 256; ++t) {
    below += histogram[t];
    weighted_below += double(t) * histogram[t];
    const double omega = below / total;
    if (omega <= 0.0 || omega >= 1.0) continue;
    const double mu = weighted_below / total;
    const double mu_t = weighted_total / total;
    const double numerator = mu_t * omega - mu;
    const double between = numerator * numerator / (omega * (1.0 - omega));
    if (between > best) {
      best = between;
      best_t = t;
    }
  }
  return static_cast<std::uint8_t>(best_t);
}

Status segment(const ImageView& image, const SegmentationConfig& config,
               SegmentationBuffers& buffers, const MutableImageView& part_mask,
               PartSummary& part) {
  part = PartSummary{};
  part.min_x = image.width;
  part.min_y = image.height;
  const Classifier classifier = choose_classifier(image, config, part);
  label_background(image, classifier, buffers.background);
  label_filled(image, buffers.background, buffers.filled);
  measure_components(image, buffers.filled, buffers.component_area);
  const Choice choice = choose_part(buffers.filled, buffers.component_area,
                                    config.min_part_area_px, part.parts_in_view);
  rasterise(image, buffers.filled, buffers.component_area, config.min_part_area_px,
            choice.found ? choice.root : 0xffffffffu, part_mask, part);
  if (!choice.found) {
    part.min_x = part.min_y = 0;
    part.max_x = part.max_y = -1;
    return Status::NoPart;
  }
  return choice.clipped ? Status::PartClipped : Status::Ok;
}

}  // namespace quadgrasp
