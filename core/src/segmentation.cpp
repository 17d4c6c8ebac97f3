// Segmentation on runs: one pass over the pixels turns each row into background runs; hole
// elimination and component labelling then work on runs with union-find, never on pixels.
#include "quadgrasp/segmentation.hpp"

#include <cstring>

#include "part_selection.hpp"
#include "quadgrasp/median_filter.hpp"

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

// False, and nothing written, when the table is full.
bool push_run(RunTable& table, int x0, int x1) {
  if (table.count == kMaxRuns) return false;
  Run& run = table.runs[table.count];
  run.x0 = static_cast<std::uint16_t>(x0);
  run.x1 = static_cast<std::uint16_t>(x1);
  run.link = table.count;
  ++table.count;
  return true;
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

// Rows whose pixels all equal their first: the frame above and below a part. Segmentation
// gives each one run or none without classifying its pixels.
struct UniformRows {
  std::uint64_t words[(kMaxHeight + 63) / 64];
  void mark(int y, bool uniform) {
    const std::uint64_t bit = std::uint64_t(1) << (y & 63);
    words[y >> 6] = uniform ? words[y >> 6] | bit : words[y >> 6] & ~bit;
  }
  bool has(int y) const { return (words[y >> 6] >> (y & 63)) & 1; }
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
// each other's increment. Equal pixels (the background around a part, the inside of a
// silhouette) are counted 32 or 8 at a time: a frame of large uniform areas costs a few
// compares per 32 pixels, a textured one barely more than one increment per pixel.
struct Histogram {
  std::uint32_t partial[4][256] = {};
  static constexpr std::uint64_t kEveryByte = 0x0101010101010101ull;

  // Eight pixels at row + x; false when they are not all `first`.
  bool count_eight(const std::uint8_t* row, int x, std::uint64_t first) {
    std::uint64_t word;
    std::memcpy(&word, row + x, 8);
    if (word == row[x] * kEveryByte) {
      partial[0][row[x]] += 8;
      return word == first;
    }
    for (int k = 0; k < 8; ++k) ++partial[k & 3][row[x + k]];
    return false;
  }

  // One row; true when all its pixels equal the first.
  bool count_row(const std::uint8_t* row, int width) {
    const std::uint64_t first = row[0] * kEveryByte;
    bool uniform = true;
    int x = 0;
    for (; x + 32 <= width; x += 32) {
      std::uint64_t words[4];
      std::memcpy(words, row + x, 32);
      const std::uint64_t same = row[x] * kEveryByte;
      if (((words[0] ^ same) | (words[1] ^ same) | (words[2] ^ same) | (words[3] ^ same)) == 0) {
        partial[0][row[x]] += 32;
        uniform &= same == first;
        continue;
      }
      for (int k = 0; k < 32; k += 8) uniform &= count_eight(row, x + k, first);
    }
    for (; x + 8 <= width; x += 8) uniform &= count_eight(row, x, first);
    for (; x < width; ++x) {
      ++partial[0][row[x]];
      uniform &= row[x] == row[0];
    }
    return uniform;
  }
};

void histogram_of(const ImageView& image, std::uint32_t histogram[256], UniformRows& uniform) {
  Histogram h;
  for (int y = 0; y < image.height; ++y) uniform.mark(y, h.count_row(image.row(y), image.width));
  for (int v = 0; v < 256; ++v)
    histogram[v] = h.partial[0][v] + h.partial[1][v] + h.partial[2][v] + h.partial[3][v];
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

// A frame's histogram and its uniform rows: what thresholding reads, kept for a second look.
struct FrameStatistics {
  std::uint32_t histogram[256];
  UniformRows uniform;
};

// Threshold and polarity. A frame holding only 0 and one other value is a silhouette: its part
// is the non-zero pixels, whatever the border says.
Classifier choose_classifier(const ImageView& image, const SegmentationConfig& config,
                             PartSummary& part, FrameStatistics& statistics) {
  const std::uint32_t* histogram = statistics.histogram;
  histogram_of(image, statistics.histogram, statistics.uniform);
  int levels_used = 0;
  for (int v = 0; v < 256; ++v) levels_used += histogram[v] != 0;
  part.binary_input = levels_used <= 2 && histogram[0] != 0;
  Classifier c{0, false};
  if (config.threshold_mode == ThresholdMode::Fixed) c.threshold = config.fixed_threshold;
  else if (!part.binary_input) c.threshold = otsu_threshold(histogram);
  if (config.polarity == Polarity::PartDarker) c.part_darker = true;
  else if (config.polarity == Polarity::Auto && !part.binary_input)
    c.part_darker = border_mean(image) > double(c.threshold);
  return c;
}

// Otsu's threshold again, over the part's side of `c`'s threshold only. A part of a few
// hundredths of a noisy frame is too small a class for Otsu, which then splits the table's
// wide peak in two; the part and the table's near half are then the two classes.
Classifier narrowed_to_part_side(const std::uint32_t histogram[256], Classifier c) {
  std::uint32_t side[256] = {};
  for (int v = 0; v < 256; ++v)
    if (c.part_darker ? v <= c.threshold : v > c.threshold) side[v] = histogram[v];
  c.threshold = otsu_threshold(side);
  return c;
}

// The background runs of every row, unjoined. False when they do not fit the table: a noisy
// frame is then refused before any union-find work is spent on it.
bool collect_background_runs(const ImageView& image, Classifier c, const UniformRows& uniform,
                             RunTable& bg) {
  bg.count = 0;
  push_run(bg, 0, 0);  // the virtual "outside" run
  const int w = image.width;
  std::uint8_t classes[kMaxWidth + 64];
  bool fits = true;
  for (int y = 0; y < image.height; ++y) {
    bg.row_begin[y] = bg.count;
    if (uniform.has(y)) {
      const std::uint8_t v = image.row(y)[0];
      const bool part_pixel = c.part_darker ? v <= c.threshold : v > c.threshold;
      if (!part_pixel) fits &= push_run(bg, 0, w);
    } else {
      classify_row(image.row(y), w, c, classes);
      background_runs(classes, w, [&](int x0, int x1) { fits &= push_run(bg, x0, x1); });
    }
    if (!fits) return false;
  }
  bg.row_begin[image.height] = bg.count;
  return true;
}

// Background runs of every row, 4-connected, with those reachable from the frame border joined
// to the virtual run 0. Every set's root is its smallest run, so joining after all rows are
// collected gives the sets that joining row by row would. False when the runs do not fit.
bool label_background(const ImageView& image, Classifier c, const UniformRows& uniform,
                      RunTable& bg) {
  if (!collect_background_runs(image, c, uniform, bg)) return false;
  const int w = image.width, h = image.height;
  for (int y = 0; y < h; ++y) {
    for (std::uint32_t r = bg.row_begin[y]; r < bg.row_begin[y + 1]; ++r) {
      const Run& run = bg.runs[r];
      if (y == 0 || y == h - 1 || run.x0 == 0 || run.x1 == w) unite(bg.runs, 0, r);
    }
    if (y > 0) join_rows(bg, y, 0);
  }
  return true;
}

// Filled part runs: the complement of the outside background, so holes become part. False
// when they do not fit the table.
bool label_filled(const ImageView& image, RunTable& bg, RunTable& filled) {
  filled.count = 0;
  const int w = image.width;
  for (int y = 0; y < image.height; ++y) {
    filled.row_begin[y] = filled.count;
    int x = 0;
    bool fits = true;
    for (std::uint32_t r = bg.row_begin[y]; r < bg.row_begin[y + 1]; ++r) {
      if (find_root(bg.runs, r) != 0) continue;  // a hole: stays part
      if (bg.runs[r].x0 > x) fits &= push_run(filled, x, bg.runs[r].x0);
      x = bg.runs[r].x1;
    }
    if (x < w) fits &= push_run(filled, x, w);
    if (!fits) return false;
    filled.row_begin[y + 1] = filled.count;
    if (y > 0) join_rows(filled, y, 1);
  }
  return true;
}

Status without_part(Status status, PartSummary& part) {
  part.min_x = part.min_y = 0;
  part.max_x = part.max_y = -1;
  return status;
}

void clear_mask(const ImageView& image, const MutableImageView& mask) {
  for (int y = 0; y < image.height; ++y)
    std::memset(mask.row(y), kMaskBackground, static_cast<std::size_t>(image.width));
}

void measure_components(const ImageView& image, const RegionOfInterest& region,
                        RunTable& filled, std::uint32_t* area) {
  for (std::uint32_t r = 0; r < filled.count; ++r) area[r] = 0;
  for (int y = 0; y < image.height; ++y) {
    for (std::uint32_t r = filled.row_begin[y]; r < filled.row_begin[y + 1]; ++r) {
      const Run& run = filled.runs[r];
      const std::uint32_t root = find_root(filled.runs, r);
      area[root] += run.x1 - run.x0;
      if (y == 0 || y == image.height - 1 || run.x0 == 0 || run.x1 == image.width)
        area[root] |= kTouchesBorder;
      if (run_in_region(region, y, run)) area[root] |= kInRegion;
    }
  }
}

struct ComponentCount {
  std::uint32_t all = 0;
  std::uint32_t specks = 0;  // below the minimum area: a clean frame has few, noise thousands
};

ComponentCount count_components(const RunTable& filled, const std::uint32_t* area,
                                std::uint32_t min_area) {
  ComponentCount count;
  for (std::uint32_t r = 0; r < filled.count; ++r) {
    if (filled.runs[r].link != r) continue;
    ++count.all;
    count.specks += (area[r] & kAreaBits) < min_area;
  }
  return count;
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
      if ((area[root] & kAreaBits) < min_area) continue;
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

namespace {

// The frame's components, from the threshold to their areas.
struct Labelling {
  bool fits = false;  // false: the runs did not fit the tables
  std::uint32_t components = 0;
  std::uint32_t parts = 0;  // components of at least the minimum area
};

Labelling label_components(const ImageView& image, Classifier classifier,
                           const UniformRows& uniform, const SegmentationConfig& config,
                           SegmentationBuffers& buffers, PartSummary& part) {
  const bool binary_input = part.binary_input;
  part = PartSummary{};
  part.binary_input = binary_input;
  part.threshold = classifier.threshold;
  part.part_darker = classifier.part_darker;
  part.min_x = image.width;
  part.min_y = image.height;
  Labelling labelling;
  if (!label_background(image, classifier, uniform, buffers.background) ||
      !label_filled(image, buffers.background, buffers.filled))
    return labelling;
  measure_components(image, config.part.region, buffers.filled, buffers.component_area);
  const ComponentCount count =
      count_components(buffers.filled, buffers.component_area, config.min_part_area_px);
  part.specks = count.specks;
  labelling.fits = true;
  labelling.components = count.all;
  labelling.parts = count.all - count.specks;
  return labelling;
}

bool looks_noisy(const Labelling& labelling, const PartSummary& part, const RunTable& filled) {
  return !labelling.fits ||
         (part.specks >= kNoisySpeckMinimum && part.specks * kNoisySpeckShare > filled.count);
}

// `a` is the better segmentation: it fits, keeps a part and is less fragmented than `b`.
bool fewer_components(const Labelling& a, const Labelling& b) {
  return a.fits && a.parts > 0 && (!b.fits || a.components < b.components);
}

// Thresholds and labels `image`, the frame or its median. On a median, Otsu is tried once more
// over the part's side of its threshold, and kept when it leaves fewer components: a part of a
// few thousandths of a noisy frame is then found although Otsu split the table instead.
// A fixed threshold is the user's and is kept.
Labelling label_frame(const ImageView& image, bool cleaned, const SegmentationConfig& config,
                      SegmentationBuffers& buffers, PartSummary& part) {
  FrameStatistics statistics;
  const Classifier first = choose_classifier(image, config, part, statistics);
  const Labelling labelling =
      label_components(image, first, statistics.uniform, config, buffers, part);
  if (!cleaned || config.threshold_mode != ThresholdMode::Otsu || part.binary_input)
    return labelling;
  // The narrowed threshold is kept only with fewer components and a part, so a single part
  // cannot be beaten: the cleaned noise texture is one such frame, and its narrowed labelling
  // the costliest of all.
  if (labelling.fits && labelling.parts > 0 && labelling.components <= 1) return labelling;
  const Classifier narrowed = narrowed_to_part_side(statistics.histogram, first);
  const Labelling second =
      label_components(image, narrowed, statistics.uniform, config, buffers, part);
  if (fewer_components(second, labelling)) return second;
  return label_components(image, first, statistics.uniform, config, buffers, part);
}

}  // namespace

Status segment(const ImageView& frame, const SegmentationConfig& config,
               SegmentationBuffers& buffers, const MutableImageView& part_mask,
               PartSummary& part) {
  // The cleaned frame lives in the mask's memory: it is read until the runs are labelled, and
  // the mask is written only after that.
  const ImageView cleaned = part_mask.view();
  bool use_median = config.cleanup == NoiseCleanup::Always;
  if (use_median) median_filter(frame, config.median_radius, part_mask);
  Labelling labelling =
      label_frame(use_median ? cleaned : frame, use_median, config, buffers, part);
  if (config.cleanup == NoiseCleanup::Auto && looks_noisy(labelling, part, buffers.filled)) {
    use_median = true;
    median_filter(frame, config.median_radius, part_mask);
    labelling = label_frame(cleaned, true, config, buffers, part);
  }
  const ImageView image = use_median ? cleaned : frame;
  if (use_median) part.median_radius = config.median_radius;
  if (!labelling.fits) {
    clear_mask(image, part_mask);
    return without_part(Status::RunsFull, part);
  }
  const PartChoiceMade choice =
      choose_part(buffers.filled, image.height, buffers.component_area, config.min_part_area_px,
                  config.part, buffers.background.runs);
  part.parts_in_view = choice.parts_in_view;
  part.parts_in_order = choice.parts_in_order;
  part.rank = choice.rank;
  rasterise(image, buffers.filled, buffers.component_area, config.min_part_area_px,
            choice.found ? choice.root : 0xffffffffu, part_mask, part);
  if (!choice.found) return without_part(Status::NoPart, part);
  return choice.clipped ? Status::PartClipped : Status::Ok;
}

}  // namespace quadgrasp
