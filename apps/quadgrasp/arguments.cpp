#include "arguments.hpp"

#include <cerrno>
#include <cmath>
#include <cstdlib>

#include "cli_error.hpp"

namespace quadgrasp::cli {

std::string Arguments::take() {
  if (has_pending_value_) {
    // "--flag=value" for an option that takes no value.
    throw CliError(last_option_ + " does not take a value (got '" + pending_value_ + "')");
  }
  std::string word = words_[next_++];
  const std::size_t equals = word.find('=');
  if (word.rfind("--", 0) == 0 && equals != std::string::npos) {
    pending_value_ = word.substr(equals + 1);
    has_pending_value_ = true;
    word.resize(equals);
  }
  last_option_ = word;
  return word;
}

std::string Arguments::value(const std::string& option) {
  if (has_pending_value_) {
    has_pending_value_ = false;
    return pending_value_;
  }
  if (done()) throw CliError(option + " needs a value");
  return words_[next_++];
}

double parse_number(const std::string& what, const std::string& text) {
  const char* begin = text.c_str();
  char* end = nullptr;
  errno = 0;
  const double v = std::strtod(begin, &end);
  if (text.empty() || end != begin + text.size() || errno == ERANGE || !std::isfinite(v))
    throw CliError(what + ": '" + text + "' is not a number");
  return v;
}

long parse_integer(const std::string& what, const std::string& text, long min, long max) {
  const char* begin = text.c_str();
  char* end = nullptr;
  errno = 0;
  const long v = std::strtol(begin, &end, 10);
  if (text.empty() || end != begin + text.size() || errno == ERANGE)
    throw CliError(what + ": '" + text + "' is not a whole number");
  if (v < min || v > max)
    throw CliError(what + ": " + text + " is out of range (" + std::to_string(min) + ".." +
                   std::to_string(max) + ")");
  return v;
}

}  // namespace quadgrasp::cli
