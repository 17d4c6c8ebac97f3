#pragma once
// The bench's command line parsed from a list of arguments, as if typed after the program name.
#include <string>
#include <vector>

#include "command_line.hpp"

namespace quadgrasp::bench {

inline bool parse(std::vector<const char*> args, BenchOptions& options, std::string& error) {
  args.insert(args.begin(), "quadgrasp-bench");
  return parse_command_line(static_cast<int>(args.size()), args.data(), options, error);
}

}  // namespace quadgrasp::bench
