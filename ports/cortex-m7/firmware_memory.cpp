#include "firmware_memory.hpp"

namespace quadgrasp::cortex_m7 {

__attribute__((section(".axisram"))) Workspace firmware_workspace;
__attribute__((section(".axisram"))) std::uint8_t frame_buffer[kMaxPixels];

}  // namespace quadgrasp::cortex_m7
