// Prints the capacities this program's view of the quadgrasp headers has, then asks the library
// itself where its frame capacity ends: a frame one pixel wider (or taller) than the headers'
// capacity must be refused as frame_too_large and one exactly at it accepted. A library
// compiled for other capacities than the package tells its consumers answers otherwise.
// Exit status 0 when the library agrees with the headers, 1 when not.
#include <cstdint>
#include <cstdio>
#include <memory>

#include "quadgrasp/planner.hpp"
#include "quadgrasp/version.hpp"

namespace {

quadgrasp::Workspace workspace;

// The planner's status on a blank (all-background) frame of width x height.
quadgrasp::Status plan_blank(int width, int height) {
  const std::unique_ptr<std::uint8_t[]> pixels(new std::uint8_t[std::size_t(width) * height]());
  const quadgrasp::ImageView frame{pixels.get(), width, height, width};
  quadgrasp::PlanResult result;
  return quadgrasp::plan(frame, quadgrasp::PlannerConfig{}, workspace, result);
}

bool expect(const char* what, quadgrasp::Status got, bool want_too_large) {
  const bool too_large = got == quadgrasp::Status::FrameTooLarge;
  std::printf("%s: %s\n", what, quadgrasp::status_name(got));
  return too_large == want_too_large;
}

}  // namespace

int main() {
  using namespace quadgrasp;
  std::printf("quadgrasp %s capacity %dx%d nodes %zu candidates %zu alternatives %d workspace %zu\n",
              kVersion, kMaxWidth, kMaxHeight, kMaxNodes, kMaxCandidatesPerLevel, kMaxAlternatives,
              sizeof(Workspace));
  bool agrees = true;
  agrees &= expect("frame at the capacity's width", plan_blank(kMaxWidth, 16), false);
  agrees &= expect("frame one pixel wider", plan_blank(kMaxWidth + 1, 16), true);
  agrees &= expect("frame at the capacity's height", plan_blank(16, kMaxHeight), false);
  agrees &= expect("frame one pixel taller", plan_blank(16, kMaxHeight + 1), true);
  std::puts(agrees ? "library and headers agree" : "library and headers DISAGREE");
  return agrees ? 0 : 1;
}
