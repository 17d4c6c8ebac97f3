#include "quadgrasp/host/file_camera.hpp"

#include <dirent.h>
#include <sys/stat.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cstring>

namespace quadgrasp::host {
namespace {

bool has_pgm_suffix(const std::string& name) {
  if (name.size() < 4) return false;
  std::string suffix = name.substr(name.size() - 4);
  std::transform(suffix.begin(), suffix.end(), suffix.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return suffix == ".pgm";
}

bool list_folder(const std::string& folder, std::vector<std::string>& paths,
                 std::string& error) {
  DIR* dir = ::opendir(folder.c_str());
  if (!dir) {
    error = folder + ": cannot list: " + std::strerror(errno);
    return false;
  }
  std::vector<std::string> found;
  const std::string prefix = folder.empty() || folder.back() == '/' ? folder : folder + "/";
  while (const dirent* entry = ::readdir(dir)) {
    const std::string name = entry->d_name;
    if (!has_pgm_suffix(name)) continue;
    struct stat info {};
    if (::stat((prefix + name).c_str(), &info) == 0 && S_ISREG(info.st_mode))
      found.push_back(prefix + name);
  }
  ::closedir(dir);
  std::sort(found.begin(), found.end());
  paths.insert(paths.end(), found.begin(), found.end());
  return true;
}

}  // namespace

bool FileCamera::list_sources(const std::vector<std::string>& arguments,
                              std::vector<std::string>& paths, std::string& error) {
  for (const std::string& argument : arguments) {
    struct stat info {};
    if (::stat(argument.c_str(), &info) != 0) {
      error = argument + ": " + std::strerror(errno);
      return false;
    }
    if (S_ISDIR(info.st_mode)) {
      if (!list_folder(argument, paths, error)) return false;
    } else {
      paths.push_back(argument);
    }
  }
  return true;
}

hal::CaptureStatus FileCamera::capture(std::uint8_t* buffer, std::size_t capacity,
                                       ImageView& frame, std::uint32_t /*timeout_ms*/) {
  if (next_ >= paths_.size()) {
    error_ = "end of the file list";
    return hal::CaptureStatus::EndOfStream;
  }
  current_ = paths_[next_++];
  FrameCapacity fits;
  fits.bytes = capacity;
  last_read_ = read_pgm_file(current_, buffer, fits, frame);
  error_ = last_read_.message;
  switch (last_read_.status) {
    case PgmStatus::Ok: return hal::CaptureStatus::Ok;
    case PgmStatus::TooLarge: return hal::CaptureStatus::FrameTooLarge;
    case PgmStatus::CannotOpen: return hal::CaptureStatus::DeviceError;
    default: return hal::CaptureStatus::BadFrame;
  }
}

}  // namespace quadgrasp::host
