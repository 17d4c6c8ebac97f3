#include "quadgrasp/host/output_target.hpp"

#include <limits.h>
#include <stdlib.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <vector>

namespace quadgrasp::host {
namespace {

// As the kernel: more links than this in one path is a loop (ELOOP).
constexpr int kMaxLinks = 40;

std::string folder_of(const std::string& path) {
  const std::size_t slash = path.find_last_of('/');
  if (slash == std::string::npos) return ".";
  return slash == 0 ? "/" : path.substr(0, slash);
}

std::string name_of(const std::string& path) {
  const std::size_t slash = path.find_last_of('/');
  return slash == std::string::npos ? path : path.substr(slash + 1);
}

bool read_link(const std::string& path, std::string& contents) {
  std::vector<char> buffer(PATH_MAX + 1);
  const ssize_t n = ::readlink(path.c_str(), buffer.data(), buffer.size());
  if (n < 0 || std::size_t(n) >= buffer.size()) return false;
  contents.assign(buffer.data(), std::size_t(n));
  return true;
}

// Follows `path` while it is a symlink; a relative link is relative to the link's folder.
bool follow_links(std::string& path, struct stat& info, bool& exists, std::string& problem) {
  for (int hops = 0;; ++hops) {
    if (::lstat(path.c_str(), &info) != 0) {
      if (errno != ENOENT) {
        problem = std::strerror(errno);
        return false;
      }
      exists = false;
      return true;
    }
    if (!S_ISLNK(info.st_mode)) {
      exists = true;
      return true;
    }
    if (hops == kMaxLinks) {
      problem = std::strerror(ELOOP);
      return false;
    }
    std::string link;
    if (!read_link(path, link)) {
      problem = std::string("cannot read the symbolic link: ") + std::strerror(errno);
      return false;
    }
    path = link[0] == '/' ? link : folder_of(path) + "/" + link;
  }
}

}  // namespace

bool resolve_output(const std::string& path, OutputTarget& target, std::string& error) {
  target = OutputTarget{};
  if (path.empty()) {
    error = "an output file name is empty";
    return false;
  }
  if (path == "-") {
    target.kind = OutputKind::Stdout;
    target.path = path;
    return true;
  }
  target.path = path;
  struct stat info {};
  std::string problem;
  if (!follow_links(target.path, info, target.exists, problem)) {
    error = path + ": " + problem;
    return false;
  }
  if (target.exists) {
    if (S_ISDIR(info.st_mode)) {
      error = path + ": is a directory";
      return false;
    }
    target.kind = S_ISREG(info.st_mode) ? OutputKind::Replace : OutputKind::InPlace;
    target.mode = info.st_mode & 07777;
    target.character_device = S_ISCHR(info.st_mode);
    target.owner = info.st_uid;
    target.group = info.st_gid;
    target.device = info.st_dev;
    target.inode = info.st_ino;
  }
  target.folder = folder_of(target.path);
  target.name = name_of(target.path);
  return true;
}

bool same_output(const OutputTarget& a, const OutputTarget& b) {
  if (a.kind == OutputKind::Stdout || b.kind == OutputKind::Stdout) return a.kind == b.kind;
  if (a.exists || b.exists) return a.exists && b.exists && a.device == b.device && a.inode == b.inode;
  // Neither exists yet: the same name in the same folder, however the folder is spelled.
  struct stat fa {}, fb {};
  return a.name == b.name && ::stat(a.folder.c_str(), &fa) == 0 &&
         ::stat(b.folder.c_str(), &fb) == 0 && fa.st_dev == fb.st_dev && fa.st_ino == fb.st_ino;
}

}  // namespace quadgrasp::host
