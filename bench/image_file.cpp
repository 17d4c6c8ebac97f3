// The bench reads images with the host port's PGM reader: every format quadgrasp plan takes
// (P5/P2, 16-bit, comments), with the same one-line errors.
#include "image_file.hpp"

#include "quadgrasp/host/pgm_reader.hpp"

namespace quadgrasp::bench {

bool read_pgm_file(const std::string& path, GreyFrame& frame, std::string& error) {
  std::vector<std::uint8_t> pixels(kMaxPixels);
  ImageView view;
  const host::PgmReadResult read = host::read_pgm_file(path, pixels.data(), {}, view);
  if (!read.ok()) {
    error = read.message;
    return false;
  }
  frame = GreyFrame(path.substr(path.find_last_of('/') + 1), view.width, view.height);
  for (int y = 0; y < view.height; ++y)
    std::copy(view.row(y), view.row(y) + view.width, &frame.at(0, y));
  return true;
}

}  // namespace quadgrasp::bench
