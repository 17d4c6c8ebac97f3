#pragma once
// Stands in for a camera driver (DCMI + DMA on an STM32H7): each capture writes the drawn part
// into the caller's frame buffer, exactly as a DMA transfer would fill it.
#include "quadgrasp/hal/camera.hpp"

namespace quadgrasp::cortex_m7 {

class DrawnPartCamera final : public hal::Camera {
 public:
  hal::CaptureStatus capture(std::uint8_t* buffer, std::size_t capacity, ImageView& frame,
                             std::uint32_t timeout_ms) override;
  const char* error() const override { return error_; }

 private:
  const char* error_ = "";
};

}  // namespace quadgrasp::cortex_m7
