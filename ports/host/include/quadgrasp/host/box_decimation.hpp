#pragma once
// Integer box decimation: each NxN block of a frame becomes one pixel, its rounded mean. A
// camera frame larger than the planner's capacity is planned this way (quadgrasp
// --downscale N); the columns and rows past the last whole block are dropped. Pixel (x, y)
// of the result covers the source pixels N*x .. N*x+N-1: its centre is at N*x + (N-1)/2.
#include <cstddef>
#include <cstdint>

#include "quadgrasp/image_view.hpp"

namespace quadgrasp::host {

// False (and `out_view` empty) when n < 1, the source is empty, or the result needs more than
// `capacity` bytes. Allocates nothing; `out` must not overlap the source.
bool box_decimate(const ImageView& in, int n, std::uint8_t* out, std::size_t capacity,
                  ImageView& out_view);

}  // namespace quadgrasp::host
