// `quadgrasp-bench frames FILE`: the inputs of the bench's tables as one file the emulated
// Cortex-M7 reads over semihosting (ports/cortex-m7/icount_main.cpp), so that the firmware's
// instruction counts are of the very frames the host times. Each frame is a 36-byte header (its
// name, NUL-padded to 32 bytes; width and height as little-endian 16-bit numbers) and its
// pixels, row after row.
#include <fstream>
#include <iostream>

#include "bench_context.hpp"
#include "frame_embedding.hpp"
#include "worst_case_inputs.hpp"

namespace quadgrasp::bench {
namespace {

constexpr std::size_t kNameBytes = 32;

void write_frame(std::ostream& file, const GreyFrame& frame) {
  char header[kNameBytes + 4] = {};
  frame.name.copy(header, kNameBytes - 1);
  header[kNameBytes] = static_cast<char>(frame.width & 0xff);
  header[kNameBytes + 1] = static_cast<char>(frame.width >> 8);
  header[kNameBytes + 2] = static_cast<char>(frame.height & 0xff);
  header[kNameBytes + 3] = static_cast<char>(frame.height >> 8);
  file.write(header, sizeof header);
  file.write(reinterpret_cast<const char*>(frame.pixels.data()),
             static_cast<std::streamsize>(frame.pixels.size()));
}

}  // namespace

int run_frames_command(BenchContext& context) {
  const int width = context.options.worst_width, height = context.options.worst_height;
  std::ofstream file(context.options.frames_path, std::ios::binary);
  int written = 0;
  for (const GreyFrame& part : context.silhouettes) {
    write_frame(file, embed_centred(part, width, height));
    ++written;
  }
  for (const WorstCaseInput& input : generated_worst_cases(width, height)) {
    write_frame(file, input.frame);
    ++written;
  }
  file.close();
  if (!file) {
    std::cerr << "quadgrasp-bench: cannot write " << context.options.frames_path << '\n';
    return kExitInputError;
  }
  context.out << written << " frames of " << width << "x" << height << " written to "
              << context.options.frames_path << '\n';
  return kExitOk;
}

}  // namespace quadgrasp::bench
