#include "config_file.hpp"

#include <cerrno>
#include <cstring>
#include <fstream>

#include "cli_error.hpp"

namespace quadgrasp::cli {
namespace {

std::string trim(const std::string& text) {
  const char* space = " \t\r";
  const std::size_t first = text.find_first_not_of(space);
  if (first == std::string::npos) return "";
  return text.substr(first, text.find_last_not_of(space) - first + 1);
}

}  // namespace

std::string setting_name(const Setting& s) {
  return s.origin.rfind("--", 0) == 0 ? s.origin : s.origin + ": " + s.key;
}

std::vector<Setting> read_config_file(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw CliError(path + ": " + std::strerror(errno));
  std::vector<Setting> settings;
  int number = 0;
  for (std::string line; std::getline(in, line);) {
    ++number;
    const std::string origin = path + ":" + std::to_string(number);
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
  if (in.bad()) throw CliError(path + ": read error");
  return settings;
}

}  // namespace quadgrasp::cli
