#pragma once
// The machine-readable twin of the text tables: one CSV file per bench run, every table's rows
// in one schema so two runs can be compared with a spreadsheet or a script.
#include <fstream>
#include <string>

#include "statistics.hpp"

namespace quadgrasp::bench {

struct CsvRow {
  std::string table;  // plan, levels, phases, exhaustive, worst, bound, memory, machine
  std::string input;  // frame name, or what the row is about
  std::string frame;  // WxH
  std::string phase;  // total, segmentation, boundary, level, exhaustive, a member name...
  int level = 0;
  std::string status;
  Summary time_us;  // empty for rows that are not timings
  long long candidates = -1;
  long long windows = -1;
  double value = 0;  // a non-timing figure (bytes, ratio, bound), with its unit
  std::string unit;
};

class CsvReport {
 public:
  // Opens `path` (no file when empty). False with `error` set when it cannot be written.
  bool open(const std::string& path, std::string& error);
  bool is_open() const { return file_.is_open(); }
  void add(const CsvRow& row);

 private:
  std::ofstream file_;
};

// One field quoted if it holds a comma, a quote or a line break.
std::string csv_field(const std::string& text);

}  // namespace quadgrasp::bench
