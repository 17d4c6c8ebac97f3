#include "plan_settings.hpp"

#include <algorithm>
#include <cstdio>
#include <limits>

#include "cli_error.hpp"
#include "calibration_file.hpp"
#include "downscale.hpp"
#include "pick_setting_keys.hpp"

namespace quadgrasp::cli {
namespace {

// --max-contacts: a plan never examines more contacts than its part has boundary pixels (at most
// 28,672 at 1024x1024), so this is no limit in practice, and it keeps the number in 32 bits.
constexpr long kMostContacts = 1000000;

struct Length {
  double value = 0.0;
  bool millimetres = false;
  std::string written;  // "--max-opening 40mm" or "cell.conf:3: max-opening", for errors
  std::string name;     // "--max-opening" or "cell.conf:3: max-opening"
  std::string text;     // "40mm", as written
};

struct Lengths {
  std::optional<Length> max_opening, finger_width, finger_depth, clearance;
};

std::string name_of(const Setting& s) { return setting_name(s); }

Length parse_length(const Setting& s, bool zero_allowed) {
  std::string text = s.value;
  Length length;
  length.written = name_of(s) + " " + s.value;
  length.name = name_of(s);
  length.text = s.value;
  auto ends_with = [&](const char* suffix) {
    const std::size_t n = std::char_traits<char>::length(suffix);
    return text.size() > n && text.compare(text.size() - n, n, suffix) == 0;
  };
  if (ends_with("mm")) {
    length.millimetres = true;
    text.resize(text.size() - 2);
  } else if (ends_with("px")) {
    text.resize(text.size() - 2);
  }
  const NumberProblem problem = read_decimal(text, length.value);
  if (problem == NumberProblem::NotANumber)
    throw CliError(name_of(s) + ": '" + s.value +
                   "' is not a length (pixels, e.g. 24 or 24px, or millimetres, e.g. 6mm)");
  if (problem != NumberProblem::None)
    throw CliError(number_problem(name_of(s), s.value, problem, " px"));
  if (length.value < 0.0 || (!zero_allowed && length.value == 0.0))
    throw CliError(name_of(s) + ": " + s.value + " must be " +
                   (zero_allowed ? "zero or more" : "more than zero"));
  return length;
}

Polarity parse_polarity(const Setting& s) {
  if (s.value == "auto") return Polarity::Auto;
  if (s.value == "brighter") return Polarity::PartBrighter;
  if (s.value == "darker") return Polarity::PartDarker;
  throw CliError(name_of(s) + ": '" + s.value + "' is not one of auto, brighter, darker");
}

NextLevelCheck parse_next_level_check(const Setting& s) {
  if (s.value == "photos") return NextLevelCheck::Photos;
  if (s.value == "off") return NextLevelCheck::Off;
  if (s.value == "always") return NextLevelCheck::Always;
  throw CliError(name_of(s) + ": '" + s.value + "' is not one of photos, off, always");
}

void parse_threshold(const Setting& s, SegmentationConfig& segmentation) {
  if (s.value == "otsu") {
    segmentation.threshold_mode = ThresholdMode::Otsu;
    return;
  }
  try {
    segmentation.fixed_threshold =
        static_cast<std::uint8_t>(parse_integer(name_of(s), s.value, 0, 254));
  } catch (const CliError&) {
    throw CliError(name_of(s) + ": '" + s.value + "' is not otsu or a grey level 0..254");
  }
  segmentation.threshold_mode = ThresholdMode::Fixed;
}

// "X,Y,..." as `count` whole numbers in [min, max]; false when the text is not that.
bool parse_integers(const std::string& text, int count, long min, long max, long* out) {
  std::size_t start = 0;
  for (int i = 0; i < count; ++i) {
    const std::size_t comma = text.find(',', start);
    if ((i + 1 < count) != (comma != std::string::npos)) return false;
    try {
      out[i] = parse_integer("", text.substr(start, i + 1 < count ? comma - start
                                                                   : std::string::npos),
                             min, max);
    } catch (const CliError&) {
      return false;
    }
    start = comma + 1;
  }
  return true;
}

void parse_part(const Setting& s, PartSelection& part, bool& every_part) {
  every_part = s.value == "all";
  if (s.value == "largest" || every_part) {
    part.choice = PartChoice::Largest;
    return;
  }
  const std::string nearest = "nearest ";
  long point[2];
  if (s.value.rfind(nearest, 0) != 0 ||
      !parse_integers(s.value.substr(nearest.size()), 2, -65535, 65535, point))
    throw CliError(name_of(s) + ": '" + s.value +
                   "' is not largest, all or nearest X,Y (whole pixels, e.g. nearest 320,240)");
  part.choice = PartChoice::Nearest;
  part.point_x = int(point[0]);
  part.point_y = int(point[1]);
}

RegionOfInterest parse_region(const Setting& s) {
  long v[4];
  if (!parse_integers(s.value, 4, 0, 65535, v) || v[2] == 0 || v[3] == 0)
    throw CliError(name_of(s) + ": '" + s.value +
                   "' is not X,Y,W,H (whole pixels, width and height at least 1)");
  return {int(v[0]), int(v[1]), int(v[2]), int(v[3])};
}

CostWeights parse_weights(const Setting& s) {
  double w[3];
  std::size_t start = 0;
  for (int i = 0; i < 3; ++i) {
    const std::size_t comma = s.value.find(',', start);
    if ((i < 2) != (comma != std::string::npos))
      throw CliError(name_of(s) + ": '" + s.value + "' is not three weights a,b,c");
    const std::string part = s.value.substr(start, i < 2 ? comma - start : std::string::npos);
    const NumberProblem problem = read_decimal(part, w[i]);
    if (problem == NumberProblem::NotANumber)
      throw CliError(name_of(s) + ": '" + s.value + "' is not three weights a,b,c");
    if (problem != NumberProblem::None)
      throw CliError(number_problem(name_of(s), s.value, problem, " each"));
    if (w[i] < 0.0) throw CliError(name_of(s) + ": weights must be zero or more");
    start = comma + 1;
  }
  if (w[0] + w[1] + w[2] <= 0.0) throw CliError(name_of(s) + ": the weights are all zero");
  CostWeights weights;
  weights.curvature = float(w[0]);
  weights.parallelism = float(w[1]);
  weights.center_distance = float(w[2]);
  return weights;
}

// auto | off | R: R = 0 is off, 1..3 the median of every frame with that radius.
void parse_median(const Setting& s, SegmentationConfig& segmentation) {
  if (s.value == "auto") {
    segmentation.cleanup = NoiseCleanup::Auto;
  } else if (s.value == "off") {
    segmentation.cleanup = NoiseCleanup::Off;
  } else {
    long radius = 0;
    if (!parse_integers(s.value, 1, 0, kMaxMedianRadius, &radius))
      throw CliError(name_of(s) + ": '" + s.value + "' is not auto, off or a radius 0.." +
                     std::to_string(kMaxMedianRadius));
    segmentation.cleanup = radius == 0 ? NoiseCleanup::Off : NoiseCleanup::Always;
    if (radius > 0) segmentation.median_radius = int(radius);
  }
}

void apply(const Setting& s, PlanSettings& settings, Lengths& lengths) {
  PlannerConfig& c = settings.config;
  const std::string& k = s.key;
  if (k == "max-opening") lengths.max_opening = parse_length(s, false);
  else if (k == "finger-width") lengths.finger_width = parse_length(s, false);
  else if (k == "finger-depth") lengths.finger_depth = parse_length(s, false);
  else if (k == "clearance") lengths.clearance = parse_length(s, true);
  else if (k == "threshold") parse_threshold(s, c.segmentation);
  else if (k == "polarity") c.segmentation.polarity = parse_polarity(s);
  else if (k == "weights") c.weights = parse_weights(s);
  else if (k == "bound") {
    const double bound = parse_number(name_of(s), s.value);
    if (bound <= 0.0) throw CliError(name_of(s) + ": " + s.value + " must be more than zero");
    c.acceptance_bound = float(bound);
  } else if (k == "next-level-check") {
    c.next_level_check = parse_next_level_check(s);
  } else if (k == "max-level") {
    c.max_level = int(parse_integer(name_of(s), s.value, 1, kMaxLevels));
  } else if (k == "max-contacts") {
    c.max_first_contacts = std::uint32_t(parse_integer(name_of(s), s.value, 1, kMostContacts));
  } else if (k == "min-area") {
    c.segmentation.min_part_area_px =
        std::uint32_t(parse_integer(name_of(s), s.value, 1, long(kMaxPixels)));
  } else if (k == "median") {
    parse_median(s, c.segmentation);
  } else if (k == "part") {
    parse_part(s, c.segmentation.part, settings.every_part);
  } else if (k == "roi") {
    c.segmentation.part.region = parse_region(s);
  } else if (k == "part-fallbacks") {
    c.part_fallbacks = int(parse_integer(name_of(s), s.value, 0, kMaxPartFallbacks));
  } else if (k == "alternatives") {
    c.alternatives = int(parse_integer(name_of(s), s.value, 0, kMaxAlternatives));
  } else if (k == "calibration") {
    settings.calibration = read_calibration_file(s.value);
  } else if (k == "downscale") {
    settings.downscale = int(parse_integer(name_of(s), s.value, 1, kMaxDownscale));
  } else if (k == "mm-per-px") {
    settings.mm_per_px = parse_number(name_of(s), s.value);
    if (settings.mm_per_px <= 0.0)
      throw CliError(name_of(s) + ": " + s.value + " must be more than zero");
  } else {
    throw CliError(s.origin + ": unknown setting '" + k + "'");
  }
}

float to_pixels(const std::optional<Length>& length, float fallback, double mm_per_px) {
  if (!length) return fallback;
  if (!length->millimetres) return float(length->value);
  if (mm_per_px <= 0.0)
    throw CliError(length->written + ": millimetres need the scale, --mm-per-px S");
  const double pixels = length->value / mm_per_px;
  if (pixels > kLargestSetting)
    throw CliError(number_problem(length->name, length->text, NumberProblem::TooLarge, " px"));
  if (pixels != 0.0 && pixels < double(std::numeric_limits<float>::min()))
    throw CliError(number_problem(length->name, length->text, NumberProblem::TooSmall));
  return float(pixels);
}

// Every value was checked on its own as it was read; what is left is how they combine.
std::string combination_problem(const PlannerConfig& c) {
  const GripperModel& g = c.gripper;
  if (!(c.contact_band_px < g.finger_depth_px + g.clearance_px)) {
    char text[160];
    std::snprintf(text, sizeof text,
                  "--finger-depth and --clearance: together %g px, must be more than the "
                  "contact band of %g px",
                  double(g.finger_depth_px + g.clearance_px), double(c.contact_band_px));
    return text;
  }
  return std::string("the planner settings are invalid: ") +
         status_message(validate(c));
}

}  // namespace

const std::vector<std::string>& planner_setting_keys() {
  static const std::vector<std::string> keys = {
      "max-opening", "finger-width", "finger-depth", "clearance",    "threshold",
      "polarity",    "bound",        "weights",      "max-level",    "max-contacts",
      "alternatives",
      "mm-per-px",   "downscale",    "calibration",
      "min-area",    "median",       "part",         "roi",          "part-fallbacks",
      "next-level-check"};
  return keys;
}

bool PlanSettingsBuilder::take(const std::string& option, Arguments& arguments) {
  if (option == "--config") {
    config_path_ = arguments.value(option);
    return true;
  }
  if (option == "--exhaustive") {
    exhaustive_ = true;
    return true;
  }
  const std::string key = option.rfind("--", 0) == 0 ? option.substr(2) : "";
  const auto& keys = planner_setting_keys();
  if (std::find(keys.begin(), keys.end(), key) == keys.end()) return false;
  std::string value = arguments.value(option);
  // "--part nearest X,Y" spells its point as the next word.
  if (key == "part" && value == "nearest" && !arguments.done())
    value += " " + arguments.value(option);
  command_line_.push_back(Setting{key, value, option});
  return true;
}

PlanSettings PlanSettingsBuilder::resolve() const {
  PlanSettings settings;
  settings.exhaustive = exhaustive_;
  Lengths lengths;
  // One cell file serves plan and pick: the pick's gripper keys are pick_settings.cpp's.
  if (!config_path_.empty())
    for (const Setting& s : read_config_file(config_path_))
      if (!is_pick_setting_key(s.key)) apply(s, settings, lengths);
  for (const Setting& s : command_line_) apply(s, settings, lengths);
  GripperModel& g = settings.config.gripper;
  const double scale = settings.mm_per_px;
  g.max_opening_px = to_pixels(lengths.max_opening, g.max_opening_px, scale);
  g.finger_width_px = to_pixels(lengths.finger_width, g.finger_width_px, scale);
  g.finger_depth_px = to_pixels(lengths.finger_depth, g.finger_depth_px, scale);
  g.clearance_px = to_pixels(lengths.clearance, g.clearance_px, scale);
  if (grasp_opening_limit_px(g) <= 0.0f)
    throw CliError("--max-opening: " + std::to_string(g.max_opening_px) +
                   " px leaves no opening beyond twice the clearance (" +
                   std::to_string(g.clearance_px) + " px each side)");
  if (settings.every_part && settings.exhaustive)
    throw CliError("--part all: plans with the quadtree planner, not with --exhaustive");
  if (validate(settings.config) != Status::Ok)
    throw CliError(combination_problem(settings.config));
  return settings;
}

}  // namespace quadgrasp::cli
