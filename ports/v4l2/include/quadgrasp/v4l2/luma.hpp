#pragma once
// The pixel layouts the camera accepts and how the planner's 8-bit grey frame is taken from
// them: GREY as it is, YUYV by its Y samples (every other byte; the chroma is dropped).
#include <cstddef>
#include <cstdint>

namespace quadgrasp::v4l2 {

enum class PixelLayout : unsigned char { Grey, Yuyv };

int bytes_per_pixel(PixelLayout layout);

// Copies the luma of a width x height frame whose rows start every `bytes_per_line` bytes of
// `source` (`source_bytes` long) into `target` (stride = width). False, and nothing written,
// when the source is too short for the frame.
bool copy_luma(PixelLayout layout, const std::uint8_t* source, std::size_t source_bytes,
               std::uint32_t bytes_per_line, int width, int height, std::uint8_t* target);

}  // namespace quadgrasp::v4l2
