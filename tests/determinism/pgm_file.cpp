#include "pgm_file.hpp"

#include <cctype>
#include <fstream>
#include <iterator>

namespace quadgrasp::determinism {

namespace {

// Skips whitespace and '#' comments, then reads one decimal number; -1 when there is none.
long next_header_number(const std::string& bytes, std::size_t& at) {
  for (;;) {
    while (at < bytes.size() && std::isspace(static_cast<unsigned char>(bytes[at]))) ++at;
    if (at < bytes.size() && bytes[at] == '#') {
      while (at < bytes.size() && bytes[at] != '\n') ++at;
      continue;
    }
    break;
  }
  long value = -1;
  while (at < bytes.size() && std::isdigit(static_cast<unsigned char>(bytes[at]))) {
    value = (value < 0 ? 0 : value * 10) + (bytes[at] - '0');
    if (value > 1000000) return -1;
    ++at;
  }
  return value;
}

}  // namespace

std::string read_pgm(const std::string& path, GreyImage& image) {
  std::ifstream file(path, std::ios::binary);
  if (!file) return path + ": cannot open";
  const std::string bytes((std::istreambuf_iterator<char>(file)), std::istreambuf_iterator<char>());
  if (bytes.size() < 2 || bytes[0] != 'P' || bytes[1] != '5') return path + ": not a binary PGM (P5)";
  std::size_t at = 2;
  const long width = next_header_number(bytes, at);
  const long height = next_header_number(bytes, at);
  const long maxval = next_header_number(bytes, at);
  if (width <= 0 || height <= 0) return path + ": bad width or height in the header";
  if (maxval != 255) return path + ": maxval is not 255";
  if (at >= bytes.size() || !std::isspace(static_cast<unsigned char>(bytes[at]))) {
    return path + ": header does not end in one whitespace byte";
  }
  ++at;
  const std::size_t count = static_cast<std::size_t>(width) * static_cast<std::size_t>(height);
  if (bytes.size() - at < count) return path + ": fewer pixels than the header says";
  image.width = static_cast<int>(width);
  image.height = static_cast<int>(height);
  image.pixels.assign(bytes.begin() + static_cast<long>(at), bytes.begin() + static_cast<long>(at + count));
  return "";
}

}  // namespace quadgrasp::determinism
