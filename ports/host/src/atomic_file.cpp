#include "quadgrasp/host/atomic_file.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <time.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include "quadgrasp/host/temporary_files.hpp"

namespace quadgrasp::host {
namespace {

// A short name of our own, whatever the length of the target's: a target name at the
// system's limit still gets a temporary beside it.
std::string temporary_name(unsigned attempt) {
  timespec now {};
  ::clock_gettime(CLOCK_MONOTONIC, &now);
  char name[48];
  std::snprintf(name, sizeof name, ".quadgrasp-%ld-%lx%x", long(::getpid()),
                static_cast<unsigned long>(now.tv_nsec), attempt);
  return name;
}

}  // namespace

AtomicFile::~AtomicFile() { discard(); }

bool AtomicFile::fail(const std::string& what) {
  if (!failed_) error_ = path_.empty() ? what : path_ + ": " + what;
  failed_ = true;
  return false;
}

bool AtomicFile::fail_errno(const char* what, int error_number) {
  return fail(std::string(what) + std::strerror(error_number));
}

bool AtomicFile::open(const std::string& path) {
  discard();
  path_ = path;
  error_.clear();
  failed_ = false;
  std::string problem;
  if (!resolve_output(path, target_, problem)) {
    failed_ = true;
    error_ = problem;
    return false;
  }
  if (target_.kind == OutputKind::Replace) return open_temporary();
  return open_in_place();
}

bool AtomicFile::open_in_place() {
  int fd = -1;
  if (target_.kind == OutputKind::Stdout) {
    fd = ::dup(STDOUT_FILENO);
  } else {
    // Non-blocking only for the open: a FIFO nobody reads is an error, not a hang.
    fd = ::open(target_.path.c_str(), O_WRONLY | O_NOCTTY | O_NONBLOCK | O_CLOEXEC);
    if (fd < 0 && errno == ENXIO) return fail("no process is reading the FIFO");
    if (fd >= 0) ::fcntl(fd, F_SETFL, ::fcntl(fd, F_GETFL) & ~O_NONBLOCK);
  }
  if (fd < 0) return fail_errno("cannot open: ", errno);
  file_ = ::fdopen(fd, "wb");
  if (!file_) {
    const int e = errno;
    ::close(fd);
    return fail_errno("cannot write: ", e);
  }
  return true;
}

bool AtomicFile::open_temporary() {
  folder_fd_ = ::open(target_.folder.c_str(), O_PATH | O_DIRECTORY | O_CLOEXEC);
  if (folder_fd_ < 0) return fail_errno("cannot create: ", errno);
  // A name at the limit cannot be renamed into place: say so before writing a byte.
  const long name_max = ::fpathconf(folder_fd_, _PC_NAME_MAX);
  if (name_max > 0 && target_.name.size() > std::size_t(name_max)) {
    close_folder();
    return fail_errno("cannot create: ", ENAMETOOLONG);
  }
  // A new file gets the usual mode (0666 less the umask), an existing one keeps its own.
  const mode_t mode = target_.exists ? target_.mode : 0666;
  int fd = -1;
  for (unsigned attempt = 0; fd < 0 && attempt < 100; ++attempt) {
    temp_name_ = temporary_name(attempt);
    fd = ::openat(folder_fd_, temp_name_.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, mode);
    if (fd < 0 && errno != EEXIST) break;
  }
  if (fd < 0) {
    const int e = errno;
    temp_name_.clear();
    close_folder();
    return fail_errno("cannot create: ", e);
  }
  if (target_.exists) {
    // Best effort: only a privileged process may give a file away; the mode is always kept.
    if (::fchown(fd, target_.owner, target_.group) != 0) errno = 0;
    ::fchmod(fd, target_.mode);  // exactly, whatever the umask
  }
  if (!register_temporary(folder_fd_, temp_name_.c_str(), temp_slot_)) temp_slot_ = -1;
  file_ = ::fdopen(fd, "wb");
  if (!file_) {
    const int e = errno;
    ::close(fd);
    discard();
    return fail_errno("cannot write: ", e);
  }
  return true;
}

bool AtomicFile::write(const void* bytes, std::size_t size) {
  if (failed_ || !file_) return fail("not open for writing");
  if (size && std::fwrite(bytes, 1, size, file_) != size) {
    const int e = errno;
    discard();
    return fail_errno("write failed: ", e);
  }
  return true;
}

bool AtomicFile::commit() {
  if (failed_ || !file_) {
    discard();
    return fail("not open for writing");
  }
  const bool replacing = target_.kind == OutputKind::Replace;
  bool flushed = std::fflush(file_) == 0;
  int e = errno;
  // fsync only where there is a file to make durable; a pipe or terminal cannot be synced.
  if (flushed && replacing && ::fsync(::fileno(file_)) != 0) {
    flushed = false;
    e = errno;
  }
  const bool closed = std::fclose(file_) == 0;
  if (flushed && !closed) e = errno;
  file_ = nullptr;
  if (!flushed || !closed) {
    discard();
    return fail_errno("write failed: ", e);
  }
  if (replacing) {
    if (::renameat(folder_fd_, temp_name_.c_str(), folder_fd_, target_.name.c_str()) != 0) {
      const int rename_errno = errno;
      discard();
      return fail_errno("cannot rename into place: ", rename_errno);
    }
    forget_temporary(temp_slot_);
    temp_slot_ = -1;
    temp_name_.clear();
    close_folder();
  }
  return true;
}

void AtomicFile::discard() {
  if (file_) {
    std::fclose(file_);
    file_ = nullptr;
  }
  if (!temp_name_.empty()) {
    ::unlinkat(folder_fd_, temp_name_.c_str(), 0);
    temp_name_.clear();
  }
  forget_temporary(temp_slot_);
  temp_slot_ = -1;
  close_folder();
}

void AtomicFile::close_folder() {
  if (folder_fd_ >= 0) ::close(folder_fd_);
  folder_fd_ = -1;
}

}  // namespace quadgrasp::host
