#pragma once
// A file that appears whole or not at all: bytes go to a temporary file in the same folder,
// which is renamed over the target only when every byte was written and flushed. A crash, a
// full disk or an error leaves the old file (or none), never a partial one.
#include <cstddef>
#include <cstdio>
#include <string>

namespace quadgrasp::host {

class AtomicFile {
 public:
  AtomicFile() = default;
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;
  ~AtomicFile();  // removes the temporary file unless commit() succeeded

  // Creates the temporary file beside `path`. False (see error()) when it cannot.
  bool open(const std::string& path);
  bool write(const void* bytes, std::size_t size);
  bool write(const std::string& text) { return write(text.data(), text.size()); }
  // Flushes, closes and renames over the target. False (see error()) on any failure.
  bool commit();
  // Drops the temporary file; the target is left as it was.
  void discard();

  bool is_open() const { return file_ != nullptr; }
  // One line: the target's path and what went wrong.
  const std::string& error() const { return error_; }

 private:
  bool fail(const std::string& what);

  std::FILE* file_ = nullptr;
  std::string path_;
  std::string temp_path_;
  std::string error_;
  bool failed_ = false;
};

}  // namespace quadgrasp::host
