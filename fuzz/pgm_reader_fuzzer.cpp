// libFuzzer target: any bytes through the PGM reader. Besides the sanitizers' own findings it
// traps when the reader breaks a promise: a frame beyond the capacity, a view outside the
// buffer, or an error that is not one line naming the source.
#include <cstddef>
#include <cstdint>
#include <string>

#include "quadgrasp/host/pgm_reader.hpp"

namespace {

// Small on purpose: the capacity checks get exercised, and each run stays fast.
constexpr int kWidth = 300;
constexpr int kHeight = 200;
std::uint8_t pixels[kWidth * kHeight];

void require(bool promise) {
  if (!promise) __builtin_trap();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace quadgrasp::host;
  const FrameCapacity capacity{kWidth, kHeight, sizeof pixels};
  quadgrasp::ImageView frame;
  const PgmReadResult r = read_pgm_memory(data, size, "fuzz.pgm", pixels, capacity, frame);
  if (r.ok()) {
    require(frame.data == pixels);
    require(frame.width >= 1 && frame.width <= kWidth);
    require(frame.height >= 1 && frame.height <= kHeight);
    require(frame.stride == frame.width);
    require(r.info.maxval >= 1 && r.info.maxval <= 65535);
    require(r.message.empty());
    // Touch every pixel so the sanitizers see any read past what was written.
    unsigned sum = 0;
    for (int y = 0; y < frame.height; ++y)
      for (int x = 0; x < frame.width; ++x) sum += frame.at(x, y);
    (void)sum;
  } else {
    require(frame.data == nullptr);
    require(r.message.rfind("fuzz.pgm: ", 0) == 0);
    require(r.message.size() > 10 && r.message.size() < 300);
    require(r.message.find('\n') == std::string::npos);
  }
  return 0;
}
