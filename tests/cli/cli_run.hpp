#pragma once
// Runs the built quadgrasp binary and captures its exit status, stdout and stderr.
#include <string>
#include <vector>

#include "json_value.hpp"
#include "scratch_dir.hpp"

namespace quadgrasp::test {

struct CliRun {
  int status = -1;
  std::string out;
  std::string err;

  std::vector<std::string> err_lines() const { return lines(err); }
  std::vector<std::string> out_lines() const { return lines(out); }
  static std::vector<std::string> lines(const std::string& text) {
    std::vector<std::string> result;
    std::size_t start = 0;
    while (start < text.size()) {
      const std::size_t end = text.find('\n', start);
      result.push_back(text.substr(start, end == std::string::npos ? end : end - start));
      if (end == std::string::npos) break;
      start = end + 1;
    }
    return result;
  }
};

inline std::string quote(const std::string& word) {
  std::string out = "'";
  for (char c : word) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

inline CliRun run_cli(const std::vector<std::string>& args, const ScratchDir& dir) {
  std::string command = QUADGRASP_CLI_LAUNCHER + quote(QUADGRASP_CLI);
  for (const std::string& a : args) command += " " + quote(a);
  const std::string out = dir.file(".stdout"), err = dir.file(".stderr");
  command += " > " + quote(out) + " 2> " + quote(err) + " < /dev/null";
  CliRun r;
  r.status = run(command);
  r.out = read_bytes(out);
  r.err = read_bytes(err);
  std::remove(out.c_str());
  std::remove(err.c_str());
  return r;
}

// Runs the program in the background and sends it `signals` ("INT", "TERM") one right after
// the other, `delay_s` seconds after its stdout shows a line starting with `ready` (so that
// the time planning takes, under an emulator too, does not count), as a user's Ctrl-C or a
// supervisor would.
inline CliRun run_cli_signalled(const std::vector<std::string>& args, const ScratchDir& dir, const std::string& ready,
                                const std::vector<std::string>& signals, double delay_s) {
  std::string program = QUADGRASP_CLI_LAUNCHER + quote(QUADGRASP_CLI);
  for (const std::string& a : args) program += " " + quote(a);
  const std::string out = dir.file(".stdout"), err = dir.file(".stderr");
  std::string script = program + " > " + quote(out) + " 2> " + quote(err) + " < /dev/null & pid=$!; i=0;" +
                       " until grep -q " + quote("^" + ready) + " " + quote(out) +
                       "; do i=$((i + 1)); [ $i -gt 3000 ] && break; sleep 0.01; done; sleep " +
                       std::to_string(delay_s) + ";";
  for (const std::string& signal : signals) script += " kill -" + signal + " $pid 2>/dev/null;";
  script += " wait $pid";
  CliRun r;
  r.status = run("sh -c " + quote(script));
  r.out = read_bytes(out);
  r.err = read_bytes(err);
  std::remove(out.c_str());
  std::remove(err.c_str());
  return r;
}

inline std::string data(const std::string& relative) {
  return std::string(QUADGRASP_TEST_DATA) + "/" + relative;
}

// The images bundled for these tests, with the gripper config of their folder.
struct BundledImage {
  std::string path;
  std::string config;
};

inline std::vector<BundledImage> bundled_images() {
  std::vector<BundledImage> images;
  for (const char* dataset : {"mpeg7", "kimia99", "cornell", "opencv", "skimage"}) {
    const std::string folder = data(std::string("images/") + dataset);
    for (const std::string& name : folder_entries(folder)) {
      if (name.size() > 4 && name.substr(name.size() - 4) == ".pgm")
        images.push_back({folder + "/" + name, folder + "/gripper.conf"});
    }
  }
  return images;
}

}  // namespace quadgrasp::test
