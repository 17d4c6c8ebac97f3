// Taking the planner's grey frame from GREY and YUYV layouts.
#include <catch2/catch.hpp>

#include <vector>

#include "quadgrasp/v4l2/luma.hpp"

using quadgrasp::v4l2::copy_luma;
using quadgrasp::v4l2::PixelLayout;

TEST_CASE("luma: YUYV gives every Y sample and none of the chroma") {
  // 3x2, 2 bytes a pixel, rows padded to 8 bytes.
  const std::vector<std::uint8_t> yuyv = {10, 200, 11, 201, 12, 202, 99, 99,
                                          20, 210, 21, 211, 22, 212, 99};
  std::vector<std::uint8_t> grey(6, 0);
  REQUIRE(copy_luma(PixelLayout::Yuyv, yuyv.data(), yuyv.size(), 8, 3, 2, grey.data()));
  CHECK(grey == std::vector<std::uint8_t>{10, 11, 12, 20, 21, 22});
}

TEST_CASE("luma: a source too short for its frame is refused and nothing is written") {
  const std::vector<std::uint8_t> source(4 * 3 - 1, 7);
  std::vector<std::uint8_t> grey(12, 0);
  CHECK_FALSE(copy_luma(PixelLayout::Grey, source.data(), source.size(), 4, 4, 3, grey.data()));
  CHECK(grey == std::vector<std::uint8_t>(12, 0));
  CHECK_FALSE(copy_luma(PixelLayout::Grey, source.data(), source.size(), 3, 4, 2, grey.data()));
}
