#include "quadgrasp/host/pnm_writer.hpp"

#include <cstdio>

#include "quadgrasp/host/atomic_file.hpp"

namespace quadgrasp::host {
namespace {

std::string header(const char* magic, int width, int height) {
  char text[64];
  std::snprintf(text, sizeof text, "%s\n%d %d\n255\n", magic, width, height);
  return text;
}

WriteResult invalid(const std::string& path, const char* problem) {
  return {false, path + ": " + problem};
}

}  // namespace

WriteResult write_pgm(const std::string& path, const ImageView& image) {
  if (!image.data || image.width <= 0 || image.height <= 0 || image.stride < image.width)
    return invalid(path, "nothing to write (empty image)");
  AtomicFile file;
  bool ok = file.open(path) && file.write(header("P5", image.width, image.height));
  for (int y = 0; ok && y < image.height; ++y) ok = file.write(image.row(y), image.width);
  ok = ok && file.commit();
  return {ok, ok ? std::string() : file.error()};
}

WriteResult write_ppm(const std::string& path, const RgbImage& image) {
  if (image.width <= 0 || image.height <= 0 ||
      image.pixels.size() != std::size_t(image.width) * image.height * 3)
    return invalid(path, "nothing to write (empty picture)");
  AtomicFile file;
  const bool ok = file.open(path) && file.write(header("P6", image.width, image.height)) &&
                  file.write(image.pixels.data(), image.pixels.size()) && file.commit();
  return {ok, ok ? std::string() : file.error()};
}

}  // namespace quadgrasp::host
