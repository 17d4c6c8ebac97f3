// quadgrasp: the command line. Dispatches to a command; turns every failure into one line on
// stderr and a documented exit status (help_text.cpp).
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <exception>
#include <string>
#include <vector>

#include "cli_error.hpp"
#include "commands.hpp"
#include "help_text.hpp"
#include "quadgrasp/host/temporary_files.hpp"
#include "quadgrasp/version.hpp"
#include "stderr_line.hpp"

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
  if (command == "calibrate") return run_calibrate(rest);
  if (command == "watch") return run_watch(rest);
  throw CliError("unknown command '" + command + "' (try: quadgrasp --help)");
}

int run(const std::vector<std::string>& words) {
  try {
    return dispatch(words);
  } catch (const CliError& e) {
    print_error(e.what());
    return e.status;
  } catch (const std::bad_alloc&) {
    print_error("out of memory");
    return kExitBadInput;
  } catch (const std::exception& e) {
    print_error(e.what());
    return kExitBadInput;
  }
}

// What stdout did not take is lost: a full disk or a closed pipe is an error, not a success.
int finish_stdout(int status) {
  errno = 0;
  const bool flushed = std::fflush(stdout) == 0;
  if (flushed && !std::ferror(stdout)) return status;
  const int e = errno ? errno : EIO;
  print_error(std::string("stdout: write failed: ") + std::strerror(e));
  return kExitBadInput;
}

}  // namespace

int main(int argc, char** argv) {
  quadgrasp::host::remove_temporaries_on_signal();
  return finish_stdout(run(std::vector<std::string>(argv + 1, argv + argc)));
}
