#include "overlay_names.hpp"

#include <sys/stat.h>

#include <cerrno>
#include <cstring>
#include <map>

#include "cli_error.hpp"

namespace quadgrasp::cli {
namespace {

std::string stem(const std::string& path) {
  const std::size_t slash = path.find_last_of('/');
  std::string name = slash == std::string::npos ? path : path.substr(slash + 1);
  const std::size_t dot = name.find_last_of('.');
  if (dot != std::string::npos && dot > 0) name.resize(dot);
  return name;
}

void make_folder(const std::string& folder) {
  if (::mkdir(folder.c_str(), 0777) == 0 || errno == EEXIST) {
    struct stat info {};
    if (::stat(folder.c_str(), &info) == 0 && S_ISDIR(info.st_mode)) return;
    throw CliError("--overlay-dir: " + folder + ": not a folder");
  }
  throw CliError("--overlay-dir: " + folder + ": " + std::strerror(errno));
}

}  // namespace

std::string overlay_folder(const std::string& option, const std::string& value) {
  if (value.empty()) throw CliError(option + ": the folder name is empty");
  return value;
}

OverlayNames::OverlayNames(const std::string& folder, const std::vector<std::string>& images) {
  if (folder.empty()) return;
  const std::string prefix = folder.back() == '/' ? folder : folder + "/";
  std::map<std::string, const std::string*> owner;
  for (const std::string& image : images) {
    const std::string name = prefix + stem(image) + ".ppm";
    const auto taken = owner.emplace(name, &image);
    if (!taken.second)
      throw CliError("--overlay-dir: " + *taken.first->second + " and " + image +
                     " would both write " + name);
    names_.push_back(name);
  }
  make_folder(folder);
}

}  // namespace quadgrasp::cli
