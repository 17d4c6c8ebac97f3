#include "stderr_line.hpp"

#include <cstdio>

namespace quadgrasp::cli {

std::string printable(const std::string& text) {
  std::string out;
  out.reserve(text.size());
  for (const char c : text) {
    const unsigned char byte = static_cast<unsigned char>(c);
    if (byte >= 0x20 && byte != 0x7f) {
      out += c;
    } else if (c == '\n') {
      out += "\\n";
    } else if (c == '\r') {
      out += "\\r";
    } else if (c == '\t') {
      out += "\\t";
    } else {
      char escaped[5];
      std::snprintf(escaped, sizeof escaped, "\\x%02x", byte);
      out += escaped;
    }
  }
  return out;
}

void print_error(const std::string& message) {
  std::fprintf(stderr, "quadgrasp: error: %s\n", printable(message).c_str());
}

void print_warning(const std::string& message) {
  std::fprintf(stderr, "quadgrasp: warning: %s\n", printable(message).c_str());
}

}  // namespace quadgrasp::cli
