#pragma once
// The memory the planner works in, placed at link time (docs/porting.md, "Placing the
// workspace"). Both images of this port use these objects; the linker script puts the
// `.axisram` section in the large RAM, because the workspace does not fit the fast DTCM.
#include <cstdint>

#include "drawn_part.hpp"
#include "quadgrasp/workspace.hpp"

namespace quadgrasp::cortex_m7 {

static_assert(kDrawnWidth <= kMaxWidth && kDrawnHeight <= kMaxHeight,
              "build with -DQUADGRASP_MAX_WIDTH/HEIGHT of at least 160x120 (the preset does)");

extern Workspace firmware_workspace;
extern std::uint8_t frame_buffer[kDrawnWidth * kDrawnHeight];

}  // namespace quadgrasp::cortex_m7
