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

// Why a *.pgm entry of a folder is not an image to serve, or "" when it is one.
std::string reason_to_skip(const std::string& path) {
  struct stat info {};
  if (::stat(path.c_str(), &info) != 0) {
    struct stat link {};
    if (errno == ENOENT && ::lstat(path.c_str(), &link) == 0 && S_ISLNK(link.st_mode))
      return "a dangling symbolic link";
    return std::strerror(errno);
  }
  if (S_ISREG(info.st_mode)) return "";
  if (S_ISDIR(info.st_mode)) return "a folder (folders are not searched recursively)";
  if (S_ISFIFO(info.st_mode)) return "a FIFO, not a regular file";
  return "not a regular file";
}

bool list_folder(const std::string& folder, std::vector<std::string>& paths,
                 std::vector<std::string>& skipped, std::string& error) {
  DIR* dir = ::opendir(folder.c_str());
  if (!dir) {
    error = folder + ": cannot list: " + std::strerror(errno);
    return false;
  }
  std::vector<std::string> found, passed_over;
  const std::string prefix = folder.empty() || folder.back() == '/' ? folder : folder + "/";
  while (const dirent* entry = ::readdir(dir)) {
    const std::string name = entry->d_name;
    if (!has_pgm_suffix(name)) continue;
    const std::string reason = reason_to_skip(prefix + name);
    if (reason.empty()) found.push_back(prefix + name);
    else passed_over.push_back(prefix + name + ": skipped: " + reason);
  }
  ::closedir(dir);
  std::sort(found.begin(), found.end());
  std::sort(passed_over.begin(), passed_over.end());
  paths.insert(paths.end(), found.begin(), found.end());
  skipped.insert(skipped.end(), passed_over.begin(), passed_over.end());
  return true;
}

}  // namespace

bool FileCamera::list_sources(const std::vector<std::string>& arguments,
                              std::vector<std::string>& paths, std::string& error) {
  std::vector<std::string> skipped;
  return list_sources(arguments, paths, skipped, error);
}

bool FileCamera::list_sources(const std::vector<std::string>& arguments,
                              std::vector<std::string>& paths, std::vector<std::string>& skipped,
                              std::string& error) {
  for (const std::string& argument : arguments) {
    struct stat info {};
    if (::stat(argument.c_str(), &info) != 0) {
      error = argument + ": " + std::strerror(errno);
      return false;
    }
    if (S_ISDIR(info.st_mode)) {
      if (!list_folder(argument, paths, skipped, error)) return false;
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
  fits.max_width = max_width_;
  fits.max_height = max_height_;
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
