#include "drawn_part_camera.hpp"

#include <cstring>

#include "drawn_part.hpp"

namespace quadgrasp::cortex_m7 {

namespace {
constexpr DrawnFrame kDrawnPart = draw_part();
}  // namespace

hal::CaptureStatus DrawnPartCamera::capture(std::uint8_t* buffer, std::size_t capacity,
                                            ImageView& frame, std::uint32_t /*timeout_ms*/) {
  if (buffer == nullptr || capacity < sizeof kDrawnPart.pixels) {
    error_ = "drawn part camera: frame buffer smaller than 160x120";
    return hal::CaptureStatus::FrameTooLarge;
  }
  std::memcpy(buffer, kDrawnPart.pixels, sizeof kDrawnPart.pixels);
  frame = ImageView{buffer, kDrawnWidth, kDrawnHeight, kDrawnWidth};
  return hal::CaptureStatus::Ok;
}

}  // namespace quadgrasp::cortex_m7
