#include "quadgrasp/host/atomic_file.hpp"

#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <vector>

namespace quadgrasp::host {

AtomicFile::~AtomicFile() { discard(); }

bool AtomicFile::fail(const std::string& what) {
  if (!failed_) error_ = path_ + ": " + what;
  failed_ = true;
  return false;
}

bool AtomicFile::open(const std::string& path) {
  discard();
  path_ = path;
  error_.clear();
  failed_ = false;
  if (path.empty()) return fail("empty output path");
  struct stat info {};
  if (::stat(path.c_str(), &info) == 0 && S_ISDIR(info.st_mode)) return fail("is a directory");
  // mkstemp wants a writable template; the temporary lives in the target's folder so the final
  // rename never crosses file systems.
  std::string pattern = path + ".tmp-XXXXXX";
  std::vector<char> name(pattern.begin(), pattern.end());
  name.push_back('\0');
  const int fd = ::mkstemp(name.data());
  if (fd < 0) return fail(std::string("cannot create: ") + std::strerror(errno));
  temp_path_ = name.data();
  // mkstemp makes the file private (0600); an output picture should get the usual mode.
  const mode_t mask = ::umask(0);
  ::umask(mask);
  ::fchmod(fd, 0666 & ~mask);
  file_ = ::fdopen(fd, "wb");
  if (!file_) {
    ::close(fd);
    ::unlink(temp_path_.c_str());
    temp_path_.clear();
    return fail(std::string("cannot write: ") + std::strerror(errno));
  }
  return true;
}

bool AtomicFile::write(const void* bytes, std::size_t size) {
  if (failed_ || !file_) return fail("not open for writing");
  if (size && std::fwrite(bytes, 1, size, file_) != size)
    return fail(std::string("write failed: ") + std::strerror(errno));
  return true;
}

bool AtomicFile::commit() {
  if (failed_ || !file_) {
    discard();
    return fail("not open for writing");
  }
  const bool flushed = std::fflush(file_) == 0 && ::fsync(::fileno(file_)) == 0;
  const int flush_errno = errno;
  const bool closed = std::fclose(file_) == 0;
  file_ = nullptr;
  if (!flushed || !closed) {
    ::unlink(temp_path_.c_str());
    temp_path_.clear();
    return fail(std::string("write failed: ") + std::strerror(flushed ? errno : flush_errno));
  }
  if (::rename(temp_path_.c_str(), path_.c_str()) != 0) {
    const int rename_errno = errno;
    ::unlink(temp_path_.c_str());
    temp_path_.clear();
    return fail(std::string("cannot rename into place: ") + std::strerror(rename_errno));
  }
  temp_path_.clear();
  return true;
}

void AtomicFile::discard() {
  if (file_) {
    std::fclose(file_);
    file_ = nullptr;
  }
  if (!temp_path_.empty()) {
    ::unlink(temp_path_.c_str());
    temp_path_.clear();
  }
}

}  // namespace quadgrasp::host
