// The bench's inputs do what docs/bench.md says they do to the planner.
#include <algorithm>
#include <catch2/catch.hpp>

#include "frame_embedding.hpp"
#include "image_file.hpp"
#include "plan_timing.hpp"
#include "worst_case_inputs.hpp"

using namespace quadgrasp;
using namespace quadgrasp::bench;

namespace {

const WorstCaseInput& find_input(const std::vector<WorstCaseInput>& inputs,
                                 const std::string& name) {
  const auto it = std::find_if(inputs.begin(), inputs.end(),
                               [&](const WorstCaseInput& w) { return w.frame.name == name; });
  REQUIRE(it != inputs.end());
  return *it;
}

PlanResult plan_once(const GreyFrame& frame) {
  PlanResult result;
  plan(frame.view(), PlannerConfig{}, bench_workspace(), result);
  return result;
}

GreyFrame hammer() {
  GreyFrame frame;
  std::string error;
  REQUIRE(read_pgm_file(QUADGRASP_BENCH_DATA_DIR "/hammer-11.pgm", frame, error));
  return frame;
}

long part_pixels(const GreyFrame& f) {
  return std::count_if(f.pixels.begin(), f.pixels.end(), [](std::uint8_t p) { return p > 127; });
}

// Maximal runs of part (`part` true) or background pixels, summed over the rows.
long runs_of(const GreyFrame& f, bool part) {
  long runs = 0;
  for (int y = 0; y < f.height; ++y)
    for (int x = 0; x < f.width; ++x) {
      const bool here = f.at(x, y) > 127;
      if (here == part && (x == 0 || (f.at(x - 1, y) > 127) != part)) ++runs;
    }
  return runs;
}

}  // namespace

TEST_CASE("worst-case inputs have the asked size and the same pixels every time") {
  const auto first = generated_worst_cases(320, 240);
  const auto second = generated_worst_cases(320, 240);
  REQUIRE(first.size() == 10);
  for (std::size_t i = 0; i < first.size(); ++i) {
    CHECK(first[i].frame.width == 320);
    CHECK(first[i].frame.height == 240);
    CHECK(first[i].frame.pixels == second[i].frame.pixels);
    CHECK_FALSE(first[i].stress.empty());
  }
}

TEST_CASE("the empty frame has no part and the border part is clipped") {
  const auto inputs = generated_worst_cases(640, 480);
  CHECK(plan_once(find_input(inputs, "empty").frame).status == Status::NoPart);
  CHECK(plan_once(find_input(inputs, "touching-border").frame).status == Status::PartClipped);
}

TEST_CASE("the part wider than the opening is searched to the last level and fails") {
  const auto inputs = generated_worst_cases(640, 480);
  const PlanResult r = plan_once(find_input(inputs, "wider-than-opening").frame);
  CHECK(r.status != Status::Ok);
  CHECK(r.candidates > 0);
  CHECK(r.rejected.too_wide == r.candidates);
  CHECK((r.level == PlannerConfig{}.max_level || r.status == Status::PoolFull ||
         r.status == Status::BudgetSpent));
}

TEST_CASE("the checkerboard has more runs than the run capacity: refused, never overrun") {
  // 316 runs a row, twelve times what the default capacity allows a real scene (config.hpp).
  const auto inputs = generated_worst_cases(640, 480);
  const PlanResult r = plan_once(find_input(inputs, "checkerboard").frame);
  CHECK(r.status == Status::RunsFull);
  CHECK(bench_workspace().segmentation.background.count <= kMaxRuns);
  CHECK(r.part.area_px == 0);
}

TEST_CASE("the blobs are thousands of components, the dense comb is refused, the gear gives no "
          "grasp") {
  const auto inputs = generated_worst_cases(640, 480);
  CHECK(plan_once(find_input(inputs, "many-blobs").frame).part.parts_in_view > 1000);
  // A tooth every 6 px over most of the frame is 160 runs a row and 39,000 boundary pixels:
  // beyond the capacities of a real scene (which one is met first depends on the frame
  // capacity, config.hpp).
  const Status dense = plan_once(find_input(inputs, "dense-comb").frame).status;
  CHECK((dense == Status::RunsFull || dense == Status::BoundaryFull));
  const PlanResult gear = plan_once(find_input(inputs, "gear").frame);
  CHECK(gear.status != Status::Ok);
  CHECK(gear.rejected.outside_cone > 0);
}

TEST_CASE("the comb fits the default capacities at 640x480 and spends the whole search budget") {
  const auto inputs = generated_worst_cases(640, 480);
  const GreyFrame& comb = find_input(inputs, "comb").frame;
  // The defaults of a 640x480 capacity (config.hpp), whatever this build's capacity is.
  const long runs_640x480 = 640L * 480 / 24, boundary_640x480 = 14L * (640 + 480);
  CHECK(runs_of(comb, true) <= runs_640x480);
  CHECK(runs_of(comb, false) <= runs_640x480);
  const PlanResult r = plan_once(comb);
  CHECK(r.part.boundary_px <= boundary_640x480);
  CHECK(r.part.boundary_px > boundary_640x480 * 3 / 4);
  CHECK(r.status == Status::BudgetSpent);
  CHECK(r.candidates == PlannerConfig{}.max_first_contacts);
  CHECK(r.rejected.collision > 0);  // the cheap candidates reach the fingers, which collide
  CHECK(r.level >= 3);
}

TEST_CASE("a silhouette embedded in a larger frame keeps every pixel, centred") {
  const GreyFrame part = hammer();
  const GreyFrame frame = embed_centred(part, 640, 480);
  CHECK(frame.name == "hammer-11@640x480");
  CHECK(part_pixels(frame) == part_pixels(part));
  const PlanResult r = plan_once(frame);
  REQUIRE(r.status == Status::Ok);
  CHECK(std::abs((r.part.min_x + r.part.max_x) / 2.0 - 320.0) < 20.0);
  CHECK(std::abs((r.part.min_y + r.part.max_y) / 2.0 - 240.0) < 20.0);
}

TEST_CASE("a silhouette too large for the frame is scaled down to fit its margin") {
  const GreyFrame frame = embed_centred(hammer(), 128, 128);
  const PlanResult r = plan_once(frame);
  CHECK(r.part.min_x >= 16);
  CHECK(r.part.min_y >= 16);
  CHECK(r.part.max_x < 128 - 16);
  CHECK(r.part.max_y < 128 - 16);
  CHECK(part_pixels(frame) > 0);
}
