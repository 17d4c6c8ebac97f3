// plan-part IMAGE.pgm: plans a parallel-jaw grasp on one PGM image with the quadgrasp library
// and prints it, in the units and precision of `quadgrasp plan --json` (docs/library.md).
// Exit status: 0 a grasp, 1 no grasp (the planner's status says why), 2 the image is unusable.
#include <cstdint>
#include <cstdio>

#include "quadgrasp/host/pgm_reader.hpp"
#include "quadgrasp/planner.hpp"

namespace {

// Both are large (about 20 MiB at the default 1024x1024 capacity) and serve one plan at a
// time: static storage, never the stack.
quadgrasp::Workspace workspace;
std::uint8_t pixels[quadgrasp::kMaxPixels];

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fputs("usage: plan-part IMAGE.pgm\n", stderr);
    return 2;
  }
  quadgrasp::ImageView frame;
  const quadgrasp::host::PgmReadResult read =
      quadgrasp::host::read_pgm_file(argv[1], pixels, quadgrasp::host::FrameCapacity{}, frame);
  if (!read.ok()) {
    std::fprintf(stderr, "plan-part: %s\n", read.message.c_str());
    return 2;
  }

  quadgrasp::PlannerConfig config;  // the defaults: a 160 px jaw opening, 24 x 12 px fingers
  quadgrasp::PlanResult result;
  const quadgrasp::Status status = quadgrasp::plan(frame, config, workspace, result);
  if (status != quadgrasp::Status::Ok) {
    std::printf("status %s: %s\n", quadgrasp::status_name(status), quadgrasp::status_message(status));
    return 1;
  }
  const quadgrasp::Grasp& grasp = result.grasp;
  std::printf("status ok p1 %.3f %.3f p2 %.3f %.3f angle_deg %.3f width_px %.3f cost %.4f level %d\n",
              grasp.p1.x, grasp.p1.y, grasp.p2.x, grasp.p2.y, grasp.angle_deg, grasp.width_px,
              grasp.cost, grasp.level);
  return 0;
}
