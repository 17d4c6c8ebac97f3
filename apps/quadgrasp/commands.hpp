#pragma once
// The commands of `quadgrasp`; each takes the words after its name and returns the exit status
// (cli_error.hpp), or throws CliError.
#include <string>
#include <vector>

namespace quadgrasp::cli {

int run_plan(const std::vector<std::string>& words);
int run_batch(const std::vector<std::string>& words);
int run_pick(const std::vector<std::string>& words);
int run_calibrate(const std::vector<std::string>& words);
int run_watch(const std::vector<std::string>& words);

}  // namespace quadgrasp::cli
