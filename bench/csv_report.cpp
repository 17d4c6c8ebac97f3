#include "csv_report.hpp"

#include <iomanip>

namespace quadgrasp::bench {

std::string csv_field(const std::string& text) {
  if (text.find_first_of(",\"\n\r") == std::string::npos) return text;
  std::string quoted = "\"";
  for (char c : text) quoted += c == '"' ? std::string("\"\"") : std::string(1, c);
  return quoted + "\"";
}

bool CsvReport::open(const std::string& path, std::string& error) {
  if (path.empty()) return true;
  file_.open(path, std::ios::trunc);
  if (!file_) {
    error = path + ": cannot write the CSV file";
    return false;
  }
  file_ << "table,input,frame,phase,level,status,runs,min_us,median_us,p99_us,p99_9_us,max_us,"
           "candidates,windows,value,unit\n";
  return true;
}

void CsvReport::add(const CsvRow& row) {
  if (!file_.is_open()) return;
  file_ << csv_field(row.table) << ',' << csv_field(row.input) << ',' << csv_field(row.frame) << ','
        << csv_field(row.phase) << ',' << row.level << ',' << csv_field(row.status) << ',';
  file_ << std::setprecision(9);
  if (row.time_us.count > 0)
    file_ << row.time_us.count << ',' << row.time_us.min << ',' << row.time_us.median << ','
          << row.time_us.p99 << ',' << row.time_us.p999 << ',' << row.time_us.max << ',';
  else
    file_ << ",,,,,,";
  if (row.candidates >= 0) file_ << row.candidates;
  file_ << ',';
  if (row.windows >= 0) file_ << row.windows;
  file_ << ',' << row.value << ',' << csv_field(row.unit) << '\n';
}

}  // namespace quadgrasp::bench
