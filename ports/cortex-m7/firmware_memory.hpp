#pragma once
// The memory the planner works in, placed at link time (docs/porting.md, "Placing the
// workspace"). Both images of this port use these objects; the linker script puts the
// `.axisram` section in the large RAM, because the workspace does not fit the fast DTCM.
#include <cstdint>

#include "drawn_part.hpp"
#include "quadgrasp/workspace.hpp"

namespace quadgrasp::cortex_m7 {

static_assert(kDrawnWidth <= kMaxWidth && kDrawnHeight <= kMaxHeight,
              "build with QUADGRASP_MAX_FRAME of at least 160x120 (the presets do)");

extern Workspace firmware_workspace;
// A whole frame of the capacity, as a camera's DMA transfer would fill it.
extern std::uint8_t frame_buffer[kMaxPixels];

}  // namespace quadgrasp::cortex_m7
