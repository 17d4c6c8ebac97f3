#pragma once
// Everything a caller can tune, with defaults that suit a 640x480 frame and the development
// gripper (160 px opening, 24 x 12 px fingers). validate() says whether a config is usable.
#include <cstdint>

#include "quadgrasp/config.hpp"
#include "quadgrasp/status.hpp"

namespace quadgrasp {

enum class Polarity : std::uint8_t {
  Auto,          // from the frame border: a border brighter than the threshold means a dark part
  PartBrighter,  // part above the threshold (back-lit silhouettes, bright parts on black)
  PartDarker,    // part below the threshold (dark parts on a light table)
};

enum class ThresholdMode : std::uint8_t {
  Otsu,   // Otsu's threshold of the frame's histogram; binary 0/x frames use "non-zero"
  Fixed,  // SegmentationConfig::fixed_threshold
};

// Which component is the part, when several are in view (docs/algorithm.md, "Which part").
enum class PartChoice : std::uint8_t {
  Largest,  // the largest part wholly in view (clipped parts only when no other exists)
  Nearest,  // the part whose nearest pixel is closest to PartSelection::point_x/_y
};

// Components that may be chosen: those with a pixel inside the rectangle. Width 0: the frame.
// Parts outside it are still obstacles for the fingers: they are there.
struct RegionOfInterest {
  int x = 0, y = 0, width = 0, height = 0;
};

struct PartSelection {
  PartChoice choice = PartChoice::Largest;
  int point_x = 0, point_y = 0;  // for PartChoice::Nearest, in pixels of the frame
  RegionOfInterest region;
  // Position in the order of parts: 0 is the first choice. The planner raises it itself when a
  // part has no grasp (PlannerConfig::part_fallbacks); a caller rarely sets it.
  int rank = 0;
};

// When segmentation cleans the frame with a median first (docs/algorithm.md, "Noisy photos").
enum class NoiseCleanup : std::uint8_t {
  Auto,    // only when the plain frame looks noisy (segmentation.hpp, kNoisySpeckMinimum): a
           // clean frame is segmented exactly as with Off
  Off,     // never
  Always,  // every frame
};

struct SegmentationConfig {
  ThresholdMode threshold_mode = ThresholdMode::Otsu;
  std::uint8_t fixed_threshold = 128;  // part pixels are those > threshold (after polarity)
  Polarity polarity = Polarity::Auto;
  // Components smaller than this are specks: neither the part nor an obstacle.
  std::uint32_t min_part_area_px = 10;
  // Median clean-up of a noisy photo before thresholding (median_filter.hpp).
  NoiseCleanup cleanup = NoiseCleanup::Auto;
  // Its radius r, a (2r+1)^2 window (2 = 5 x 5), 1..kMaxMedianRadius.
  int median_radius = 2;
  PartSelection part;
};

// Whether the first level that yields a grasp is checked against the next one before the search
// stops (docs/algorithm.md, "Early stopping and the result"): the paper's early stopping returns
// the best of that level, "even though a better grasp point would likely have been found on the
// next quadtree expansion" (its Fig. 6). When checked, the cheaper grasp of the two levels wins.
enum class NextLevelCheck : std::uint8_t {
  Photos,  // only when the part was thresholded from a grey photo (not a 0/x silhouette) that
           // needed no noise clean-up: the next level's smaller windows sample finer outline
           // detail, which on a cleaned frame is still partly noise
  Off,     // never: the paper's early stopping
  Always,  // every frame
};

// A parallel-jaw gripper seen from above, in pixels of the frame.
struct GripperModel {
  float max_opening_px = 160.0f;  // widest jaw opening
  float finger_width_px = 24.0f;  // finger extent across the grasp axis
  float finger_depth_px = 12.0f;  // finger extent along the grasp axis
  float clearance_px = 2.0f;      // extra opening beyond each contact while approaching
};

// The widest grasp the gripper can take: it opens `clearance` beyond each contact before it
// closes, so a grasp must fit with both clearances inside the maximum opening.
inline float grasp_opening_limit_px(const GripperModel& gripper) {
  return gripper.max_opening_px - 2.0f * gripper.clearance_px;
}

// Weights of the paper's cost c = a*sigma_theta + b*|theta1-theta2| + c*d_cm over features
// that are each normalised so that 1.0 is a marginally stable grasp (docs/algorithm.md).
// Tuned for the curvature around each contact on ../shared/data (docs/algorithm.md, section 5).
struct CostWeights {
  float curvature = 0.45f;
  float parallelism = 0.40f;
  float center_distance = 0.15f;
};

struct PlannerConfig {
  SegmentationConfig segmentation;
  GripperModel gripper;
  CostWeights weights;
  float acceptance_bound = 0.8f;      // upper bound on an acceptable cost (the paper's: 0.7)
  float friction_coefficient = 0.5f;  // mu: the axis must lie within atan(mu) of both normals
  float cone_margin_deg = 4.0f;       // kept inside the cone, for normal-estimation error
  float collision_tolerance = 0.008f; // share of a finger's area that part pixels may touch
  float contact_band_px = 1.5f;       // finger band at the contact not checked for collision
  int max_level = 10;                 // deepest quadtree level searched (1 = bounding box)
  bool early_stopping = true;         // stop at the first level with a grasp (the paper)
  NextLevelCheck next_level_check = NextLevelCheck::Photos;  // with early stopping only
  // When centred pads collide, slide both along the jaw (the paper's off-centre grasp,
  // section III), up to half the finger width less 1 px. False: centred pads only.
  bool off_centre_fingers = true;
  // The work budget: first contacts one plan may examine. It bounds the worst case (a comb or a
  // noise texture otherwise fills the node pool); 768 keeps a part without a grasp under 1 ms on
  // the bench's host, yet is 2.7 times what the hungriest real grasp of the development images
  // needs (287 contacts) and more than that part's whole ten-level search (313). A part without
  // a grasp mostly ends by spending it (docs/algorithm.md, section 9); a cell without a deadline
  // raises it (--max-contacts).
  std::uint32_t max_first_contacts = 768;
  int alternatives = kMaxAlternatives;// how many runner-up grasps to return, <= kMaxAlternatives
  // When the chosen part's search ends without a grasp (NoGrasp, or BudgetSpent, PoolFull,
  // CandidatesDropped), the next parts in order are planned, up to this many; the result's
  // part.rank says which one was. 0: the chosen part only.
  int part_fallbacks = kMaxPartFallbacks;
};

// Status::Ok, or Status::InvalidConfig when a value is out of range (negative sizes, weights,
// a bound <= 0, max_level outside 1..kMaxLevels, an opening not wider than both clearances...).
Status validate(const PlannerConfig& config);

}  // namespace quadgrasp
