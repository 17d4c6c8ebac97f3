#include "config_file.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>

#include "cli_error.hpp"

namespace quadgrasp::cli {
namespace {

// A cell's settings fit in a few hundred bytes; the bounds stop a wrong path (a device, a
// log file) from being read for ever or into memory whole.
constexpr std::size_t kMaxConfigBytes = 65536;
constexpr std::size_t kMaxLineBytes = 4096;

std::string trim(const std::string& text) {
  const char* space = " \t\r";
  const std::size_t first = text.find_first_not_of(space);
  if (first == std::string::npos) return "";
  return text.substr(first, text.find_last_not_of(space) - first + 1);
}

// Opened without blocking, so a FIFO nobody writes to reads as empty instead of hanging.
std::FILE* open_config(const std::string& path) {
  const int fd = ::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC | O_NOCTTY);
  if (fd < 0) throw CliError(path + ": " + std::strerror(errno));
  ::fcntl(fd, F_SETFL, ::fcntl(fd, F_GETFL) & ~O_NONBLOCK);
  std::FILE* file = ::fdopen(fd, "rb");
  if (!file) {
    const int e = errno;
    ::close(fd);
    throw CliError(path + ": " + std::strerror(e));
  }
  return file;
}

}  // namespace

std::string setting_name(const Setting& s) {
  return s.origin.rfind("--", 0) == 0 ? s.origin : s.origin + ": " + s.key;
}

std::string BoundedLines::take(char c) {
  if (++total_ > kMaxConfigBytes)
    return name_ + ": larger than " + std::to_string(kMaxConfigBytes) + " bytes";
  if (c != '\n' && line_.size() == kMaxLineBytes)
    return name_ + ":" + std::to_string(lines_.size() + 1) + ": line longer than " +
           std::to_string(kMaxLineBytes) + " bytes";
  ended_ = c == '\n';
  if (ended_) {
    lines_.push_back(line_);
    line_.clear();
  } else {
    line_ += c;
  }
  return "";
}

std::vector<std::string> BoundedLines::finish() {
  if (!ended_ && !line_.empty()) lines_.push_back(line_);
  line_.clear();
  ended_ = true;
  return std::move(lines_);
}

std::vector<std::string> read_bounded_lines(const std::string& path) {
  std::FILE* file = open_config(path);
  BoundedLines lines(path);
  for (int c; (c = std::fgetc(file)) != EOF;) {
    const std::string problem = lines.take(char(c));
    if (!problem.empty()) {
      std::fclose(file);
      throw CliError(problem);
    }
  }
  const bool failed = std::ferror(file);
  const int e = errno;
  std::fclose(file);
  if (failed) throw CliError(path + ": " + std::strerror(e));
  return lines.finish();
}

std::vector<std::string> split_bounded_lines(const std::string& name, const char* data,
                                             std::size_t size) {
  BoundedLines lines(name);
  for (std::size_t i = 0; i < size; ++i) {
    const std::string problem = lines.take(data[i]);
    if (!problem.empty()) throw CliError(problem);
  }
  return lines.finish();
}

std::vector<Setting> read_config_file(const std::string& path) {
  return parse_config_lines(read_bounded_lines(path), path);
}

std::vector<Setting> parse_config_lines(const std::vector<std::string>& lines,
                                        const std::string& path) {
  std::vector<Setting> settings;
  int number = 0;
  for (const std::string& line : lines) {
    ++number;
    const std::string origin = path + ":" + std::to_string(number);
    if (line.find('\0') != std::string::npos) throw CliError(origin + ": a NUL byte");
    const std::size_t hash = line.find('#');
    const std::string text = trim(hash == std::string::npos ? line : line.substr(0, hash));
    if (text.empty()) continue;
    const std::size_t equals = text.find('=');
    if (equals == std::string::npos)
      throw CliError(origin + ": expected 'key = value', got '" + text + "'");
    Setting s{trim(text.substr(0, equals)), trim(text.substr(equals + 1)), origin};
    for (char& c : s.key)
      if (c == '_') c = '-';
    if (s.key.empty()) throw CliError(origin + ": missing key before '='");
    if (s.value.empty()) throw CliError(origin + ": " + s.key + " has no value");
    settings.push_back(s);
  }
  return settings;
}

}  // namespace quadgrasp::cli
