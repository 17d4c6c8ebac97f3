#pragma once
// An output that never harms what it replaces (output_target.hpp). A regular file, or a new
// one, appears whole or not at all: the bytes go to a temporary file in the same folder, which
// keeps the old file's mode and is renamed over it only when every byte was written and
// flushed. A symlink is followed, so the link stays and its target is replaced. A device, a
// FIFO or "-" (stdout) is written directly, and a write error there is reported all the same.
// A failure, or a signal (temporary_files.hpp), leaves the old file (or none), never a part.
#include <cstddef>
#include <cstdio>
#include <string>

#include "quadgrasp/host/output_target.hpp"

namespace quadgrasp::host {

class AtomicFile {
 public:
  AtomicFile() = default;
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;
  ~AtomicFile();  // removes the temporary file unless commit() succeeded

  // Opens the output for `path`. False (see error()) when it cannot.
  bool open(const std::string& path);
  bool write(const void* bytes, std::size_t size);
  bool write(const std::string& text) { return write(text.data(), text.size()); }
  // Flushes and closes; a replaced file is renamed into place. False (see error()) on failure.
  bool commit();
  // Drops the temporary file; the target is left as it was.
  void discard();

  bool is_open() const { return file_ != nullptr; }
  // One line: the output's name and what went wrong.
  const std::string& error() const { return error_; }

 private:
  bool fail(const std::string& what);
  bool fail_errno(const char* what, int error_number);
  bool open_in_place();
  bool open_temporary();
  void close_folder();

  std::FILE* file_ = nullptr;
  OutputTarget target_;
  std::string path_;  // as given, for messages
  std::string temp_name_;
  int folder_fd_ = -1;
  int temp_slot_ = -1;
  std::string error_;
  bool failed_ = false;
};

}  // namespace quadgrasp::host
