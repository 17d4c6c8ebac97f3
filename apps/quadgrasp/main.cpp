// quadgrasp: the command line. Dispatches to a command; turns every failure into one line on
// stderr and a documented exit status (help_text.cpp).
#include <cstdio>
#include <exception>
#include <string>
#include <vector>

#include "cli_error.hpp"
#include "commands.hpp"
#include "help_text.hpp"
#include "quadgrasp/version.hpp"

using namespace quadgrasp::cli;

namespace {

int dispatch(const std::vector<std::string>& words) {
  if (words.empty()) {
    std::fputs(kMainHelp, stderr);
    return kExitBadInput;
  }
  const std::string& command = words[0];
  const std::vector<std::string> rest(words.begin() + 1, words.end());
  if (command == "--help" || command == "-h" || command == "help") {
    std::fputs(kMainHelp, stdout);
    return 0;
  }
  if (command == "--version") {
    std::printf("quadgrasp %s\n", quadgrasp::kVersion);
    return 0;
  }
  if (command == "plan") return run_plan(rest);
  if (command == "batch") return run_batch(rest);
  if (command == "pick") return run_pick(rest);
  if (command == "watch") return run_watch(rest);
  throw CliError("unknown command '" + command + "' (try: quadgrasp --help)");
}

}  // namespace

int main(int argc, char** argv) {
  try {
    return dispatch(std::vector<std::string>(argv + 1, argv + argc));
  } catch (const CliError& e) {
    std::fprintf(stderr, "quadgrasp: error: %s\n", e.what());
    return e.status;
  } catch (const std::bad_alloc&) {
    std::fputs("quadgrasp: error: out of memory\n", stderr);
    return kExitBadInput;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "quadgrasp: error: %s\n", e.what());
    return kExitBadInput;
  }
}
