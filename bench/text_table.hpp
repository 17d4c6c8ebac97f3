#pragma once
// A column-aligned text table for stdout: the first column left-aligned, the others right.
#include <ostream>
#include <string>
#include <vector>

namespace quadgrasp::bench {

class TextTable {
 public:
  explicit TextTable(std::vector<std::string> header) : header_(std::move(header)) {}
  void add_row(std::vector<std::string> cells) { rows_.push_back(std::move(cells)); }
  void print(std::ostream& out) const;

 private:
  std::vector<std::string> header_;
  std::vector<std::vector<std::string>> rows_;
};

// Fixed-point text of a number, e.g. format_number(12.345, 1) == "12.3".
std::string format_number(double value, int decimals);

}  // namespace quadgrasp::bench
