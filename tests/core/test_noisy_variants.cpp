// Noisy variants of real silhouettes (tests/data/noisy, written by make_noisy.py): Gaussian
// noise of sigma 20 and 40 and 10% salt and pepper on six parts centred in 640 x 480. With the
// default clean-up each must plan the part itself, and its grasp must be valid on the clean
// silhouette where the generator put it: the noise may move the grasp, never make it wrong.
#include <catch2/catch.hpp>
#include <cmath>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "planning_fixture.hpp"
#include "test_pgm.hpp"

using namespace quadgrasp;
using namespace quadgrasp::test;

namespace {

const std::string kData = QUADGRASP_TEST_DATA;

struct NoisyFrame {
  std::string file, source, noise;
  int x0 = 0, y0 = 0, part_grey = 0, table_grey = 0;
  GripperModel gripper;
};

std::vector<NoisyFrame> manifest() {
  std::ifstream in(kData + "/noisy/MANIFEST.tsv");
  REQUIRE(in);
  std::string line;
  std::getline(in, line);  // header
  std::vector<NoisyFrame> frames;
  while (std::getline(in, line)) {
    std::istringstream row(line);
    NoisyFrame f;
    long long seed = 0;
    row >> f.file >> f.source >> f.x0 >> f.y0 >> f.part_grey >> f.table_grey >> f.noise >> seed >>
        f.gripper.max_opening_px >> f.gripper.finger_width_px >> f.gripper.finger_depth_px;
    REQUIRE(row);
    frames.push_back(f);
  }
  return frames;
}

// The silhouette where the generator drew it: 255 on 0 (the judge's truth), or the clean
// frame itself in the generator's greys.
Canvas placed(const NoisyFrame& f, std::uint8_t part, std::uint8_t table) {
  const Canvas silhouette = read_test_pgm(kData + "/" + f.source);
  Canvas frame(640, 480, table);
  for (int y = 0; y < silhouette.height; ++y)
    for (int x = 0; x < silhouette.width; ++x)
      if (silhouette.pixels[std::size_t(y) * silhouette.width + x])
        frame.at(f.x0 + x, f.y0 + y) = part;
  return frame;
}

std::uint32_t area_of(const Canvas& truth) {
  std::uint32_t area = 0;
  for (std::uint8_t v : truth.pixels) area += v != 0;
  return area;
}

}  // namespace

TEST_CASE("noisy variants: the default clean-up plans the part, and the grasp is valid on the "
          "clean silhouette") {
  const std::vector<NoisyFrame> frames = manifest();
  REQUIRE(frames.size() == 18);
  int planned = 0;
  for (const NoisyFrame& f : frames) {
    CAPTURE(f.file);
    const Canvas noisy = read_test_pgm(kData + "/noisy/" + f.file);
    REQUIRE(noisy.width == 640);
    const Canvas truth = placed(f, 255, 0);
    PlannerConfig config;
    config.gripper = f.gripper;
    const PlanResult r = plan_on(noisy, config);
    CHECK(r.part.median_radius == 2);
    CHECK(r.part.rank == 0);
    const double area = area_of(truth);
    CHECK(std::abs(double(r.part.area_px) - area) < 0.05 * area);
    if (r.status != Status::Ok) continue;
    ++planned;
    const Verdict verdict = judge_grasp(truth.view(), r.grasp, f.gripper);
    INFO(verdict.failures);
    CHECK(verdict.valid);
    for (int k = 0; k < r.alternative_count; ++k) {
      const Verdict alternative = judge_grasp(truth.view(), r.alternatives[k], f.gripper);
      INFO("alternative " << k << ": " << alternative.failures);
      CHECK(alternative.valid);
    }
  }
  CHECK(planned == 18);
}

TEST_CASE("noisy variants: without the clean-up most do not plan") {
  int planned = 0;
  for (const NoisyFrame& f : manifest()) {
    PlannerConfig config;
    config.gripper = f.gripper;
    config.segmentation.cleanup = NoiseCleanup::Off;
    planned += plan_on(read_test_pgm(kData + "/noisy/" + f.file), config).status == Status::Ok;
  }
  CHECK(planned <= 9);  // 9 of 18 under the plain threshold: the runs do not fit the frame
}

TEST_CASE("noisy variants: the clean frame is not cleaned and plans exactly as without it") {
  for (const NoisyFrame& f : manifest()) {
    if (f.noise != "gauss20") continue;  // one clean frame a silhouette
    CAPTURE(f.source);
    const Canvas clean = placed(f, std::uint8_t(f.part_grey), std::uint8_t(f.table_grey));
    PlannerConfig automatic, off;
    automatic.gripper = off.gripper = f.gripper;
    off.segmentation.cleanup = NoiseCleanup::Off;
    const PlanResult a = plan_on(clean, automatic);
    const PlanResult b = plan_on(clean, off);
    CHECK(a.part.median_radius == 0);
    CHECK(a.part.specks == 0);
    REQUIRE(a.status == b.status);
    CHECK(a.part.area_px == b.part.area_px);
    CHECK(a.grasp.p1.x == b.grasp.p1.x);
    CHECK(a.grasp.p1.y == b.grasp.p1.y);
    CHECK(a.grasp.p2.x == b.grasp.p2.x);
    CHECK(a.grasp.p2.y == b.grasp.p2.y);
    CHECK(a.grasp.cost == b.grasp.cost);
  }
}

TEST_CASE("a small part in a large noisy frame: Otsu narrowed to the part's side finds it") {
  // human-10 (1550 px, 0.5% of the frame) under sigma 40: after the median Otsu alone splits
  // the table's peak (threshold 187) and the largest noise blob is taken for the part.
  for (const NoisyFrame& f : manifest()) {
    if (f.file != "human-10-gauss40.pgm") continue;
    PlannerConfig config;
    config.gripper = f.gripper;
    const PlanResult r = plan_on(read_test_pgm(kData + "/noisy/" + f.file), config);
    CHECK(r.part.threshold > f.part_grey);
    CHECK(r.part.threshold < f.table_grey - 40);
    CHECK(r.part.parts_in_view == 1);
    const Canvas truth = placed(f, 255, 0);
    CHECK(std::abs(double(r.part.area_px) - area_of(truth)) < 0.05 * area_of(truth));
  }
}
