#pragma once
// Writes P5 greymaps and P6 colour pictures, whole or not at all (atomic_file.hpp).
#include <string>

#include "quadgrasp/host/rgb_image.hpp"
#include "quadgrasp/image_view.hpp"

namespace quadgrasp::host {

struct WriteResult {
  bool ok = false;
  std::string message;  // "<path>: <problem>" when !ok
};

// Header "P5\n<w> <h>\n255\n" and the rows, stride removed.
WriteResult write_pgm(const std::string& path, const ImageView& image);
// Header "P6\n<w> <h>\n255\n" and the rows.
WriteResult write_ppm(const std::string& path, const RgbImage& image);

}  // namespace quadgrasp::host
