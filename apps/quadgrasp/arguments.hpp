#pragma once
// A cursor over the words of a command line: "--name value", "--name=value" and plain words.
#include <string>
#include <vector>

namespace quadgrasp::cli {

class Arguments {
 public:
  Arguments(std::vector<std::string> words) : words_(std::move(words)) {}

  // A dangling "--flag=value" is not done: take() then reports it.
  bool done() const { return next_ >= words_.size() && !has_pending_value_; }
  // The next word; "--name=value" is split so that value() returns the part after '='.
  std::string take();
  // The value of the option just taken: its "=value" part or the next word.
  std::string value(const std::string& option);
  bool is_option(const std::string& word) const { return word.size() > 1 && word[0] == '-'; }

 private:
  std::vector<std::string> words_;
  std::size_t next_ = 0;
  std::string last_option_;
  std::string pending_value_;
  bool has_pending_value_ = false;
};

// The largest value any planner or gripper setting may take (the core's own limit).
constexpr double kLargestSetting = 1.0e9;

enum class NumberProblem { None, NotANumber, TooSmall, TooLarge };

// Strict: a plain decimal ("0.7", "7e-1", "+5"), no hex, blanks, inf or nan; and a number
// within +-kLargestSetting that a float holds as a normal number (or zero).
NumberProblem read_decimal(const std::string& text, double& value);
// The same plain decimal as any finite double, for values that stay doubles (a calibration's
// coefficients, written with %.17g): only what no double holds is refused.
NumberProblem read_double(const std::string& text, double& value);
// The one-line message for `problem` ("--bound: 1e39 is out of range (at most 1e+09)");
// `unit` follows the limit (" px").
std::string number_problem(const std::string& what, const std::string& text,
                           NumberProblem problem, const char* unit = "");

// Strict number parsing for option values; each throws CliError naming `what`.
double parse_number(const std::string& what, const std::string& text);
long parse_integer(const std::string& what, const std::string& text, long min, long max);

}  // namespace quadgrasp::cli
