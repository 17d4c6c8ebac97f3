// STOPGAP: a minimal reader for binary PGM (P5, maxval 255, one image per file), so the bench
// can run before the host port lands. It is to be replaced by the host port's PGM reader
// (ports/host), which handles the whole format; this file is the only place the bench reads
// image files, so the switch touches nothing else.
#include "image_file.hpp"

#include <cctype>
#include <fstream>
#include <iterator>

namespace quadgrasp::bench {
namespace {

// Skips whitespace and '#' comments between header fields.
void skip_separators(std::istream& in) {
  while (in) {
    const int c = in.peek();
    if (c == '#') {
      std::string comment;
      std::getline(in, comment);
    } else if (c != EOF && std::isspace(c)) {
      in.get();
    } else {
      return;
    }
  }
}

bool read_field(std::istream& in, long& value) {
  skip_separators(in);
  if (!std::isdigit(in.peek())) return false;
  in >> value;
  return static_cast<bool>(in);
}

}  // namespace

bool read_pgm_file(const std::string& path, GreyFrame& frame, std::string& error) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    error = path + ": cannot open the file";
    return false;
  }
  char magic[2] = {};
  in.read(magic, 2);
  if (!in || magic[0] != 'P' || magic[1] != '5') {
    error = path + ": not a binary PGM file (P5)";
    return false;
  }
  long width = 0, height = 0, maxval = 0;
  if (!read_field(in, width) || !read_field(in, height) || !read_field(in, maxval)) {
    error = path + ": damaged PGM header";
    return false;
  }
  if (width <= 0 || height <= 0 || width > 65535 || height > 65535) {
    error = path + ": image size " + std::to_string(width) + "x" + std::to_string(height) +
            " out of range";
    return false;
  }
  // Larger than any frame the core can take: refused before allocating gigabytes.
  if (width * height > (1L << 26)) {
    error = path + ": image " + std::to_string(width) + "x" + std::to_string(height) +
            " too large to read (over 64 Mpx)";
    return false;
  }
  if (maxval != 255) {
    error = path + ": maxval " + std::to_string(maxval) + " not supported (only 255)";
    return false;
  }
  if (!std::isspace(in.get())) {
    error = path + ": damaged PGM header";
    return false;
  }
  frame = GreyFrame(path.substr(path.find_last_of('/') + 1), static_cast<int>(width),
                    static_cast<int>(height));
  in.read(reinterpret_cast<char*>(frame.pixels.data()),
          static_cast<std::streamsize>(frame.pixels.size()));
  if (in.gcount() != static_cast<std::streamsize>(frame.pixels.size())) {
    error = path + ": truncated: fewer pixels than the header's " + std::to_string(width) + "x" +
            std::to_string(height);
    return false;
  }
  return true;
}

}  // namespace quadgrasp::bench
