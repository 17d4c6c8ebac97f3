#include "arguments.hpp"

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>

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

namespace {

bool is_digit(char c) { return c >= '0' && c <= '9'; }

// [+-] digits [. digits] [e|E [+-] digits], at least one digit before or after the point:
// what a person writes; strtod's extras (hex, blanks, inf, nan) are not numbers here.
bool plain_decimal(const std::string& text) {
  std::size_t i = 0;
  const std::size_t n = text.size();
  if (i < n && (text[i] == '+' || text[i] == '-')) ++i;
  std::size_t digits = 0;
  for (; i < n && is_digit(text[i]); ++i) ++digits;
  if (i < n && text[i] == '.')
    for (++i; i < n && is_digit(text[i]); ++i) ++digits;
  if (digits == 0) return false;
  if (i < n && (text[i] == 'e' || text[i] == 'E')) {
    ++i;
    if (i < n && (text[i] == '+' || text[i] == '-')) ++i;
    std::size_t exponent_digits = 0;
    for (; i < n && is_digit(text[i]); ++i) ++exponent_digits;
    if (exponent_digits == 0) return false;
  }
  return i == n;
}

bool plain_integer(const std::string& text) {
  const std::size_t start = !text.empty() && (text[0] == '+' || text[0] == '-') ? 1 : 0;
  if (start == text.size()) return false;
  for (std::size_t i = start; i < text.size(); ++i)
    if (!is_digit(text[i])) return false;
  return true;
}

}  // namespace

NumberProblem read_decimal(const std::string& text, double& value) {
  if (!plain_decimal(text)) return NumberProblem::NotANumber;
  errno = 0;
  const double v = std::strtod(text.c_str(), nullptr);
  // Settings become floats: a value a float holds only as a denormal (or zero) is no setting.
  if (v != 0.0 && std::fabs(v) < double(std::numeric_limits<float>::min()))
    return NumberProblem::TooSmall;
  if (errno == ERANGE || !std::isfinite(v) || std::fabs(v) > kLargestSetting)
    return NumberProblem::TooLarge;
  value = v;
  return NumberProblem::None;
}

NumberProblem read_double(const std::string& text, double& value) {
  if (!plain_decimal(text)) return NumberProblem::NotANumber;
  errno = 0;
  const double v = std::strtod(text.c_str(), nullptr);
  if (!std::isfinite(v)) return NumberProblem::TooLarge;
  // Underflow to a denormal keeps the value; underflow to zero loses it.
  if (errno == ERANGE && v == 0.0) return NumberProblem::TooSmall;
  value = v;
  return NumberProblem::None;
}

std::string number_problem(const std::string& what, const std::string& text,
                           NumberProblem problem, const char* unit) {
  char limit[32];
  std::snprintf(limit, sizeof limit, "%g", kLargestSetting);
  switch (problem) {
    case NumberProblem::None: break;
    case NumberProblem::NotANumber: return what + ": '" + text + "' is not a number";
    case NumberProblem::TooSmall: return what + ": " + text + " is too small to be told from zero";
    case NumberProblem::TooLarge:
      return what + ": " + text + " is out of range (at most " + limit + unit + ")";
  }
  return what + ": " + text;
}

double parse_number(const std::string& what, const std::string& text) {
  double v = 0.0;
  const NumberProblem problem = read_decimal(text, v);
  if (problem != NumberProblem::None) throw CliError(number_problem(what, text, problem));
  return v;
}

long parse_integer(const std::string& what, const std::string& text, long min, long max) {
  errno = 0;
  const long v = plain_integer(text) ? std::strtol(text.c_str(), nullptr, 10) : 0;
  if (!plain_integer(text) || errno == ERANGE)
    throw CliError(what + ": '" + text + "' is not a whole number");
  if (v < min || v > max)
    throw CliError(what + ": " + text + " is out of range (" + std::to_string(min) + ".." +
                   std::to_string(max) + ")");
  return v;
}

}  // namespace quadgrasp::cli
