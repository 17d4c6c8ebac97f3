#pragma once
// A camera that serves PGM files: one file, the .pgm files of a folder (sorted by name), or a
// list, in order, then EndOfStream. The planner's side cannot tell it from a real camera.
#include <string>
#include <vector>

#include "quadgrasp/hal/camera.hpp"
#include "quadgrasp/host/pgm_reader.hpp"

namespace quadgrasp::host {

class FileCamera final : public hal::Camera {
 public:
  explicit FileCamera(std::vector<std::string> paths) : paths_(std::move(paths)) {}

  // A file stands for itself, a folder for its *.pgm files (not recursive), sorted by name.
  // False (see error()) when a path is neither, or a folder cannot be listed.
  static bool list_sources(const std::vector<std::string>& arguments,
                           std::vector<std::string>& paths, std::string& error);
  // The same, and one line per *.pgm entry of a folder that is not served, saying why
  // ("dir/x.pgm: skipped: a dangling symbolic link"), in name order.
  static bool list_sources(const std::vector<std::string>& arguments,
                           std::vector<std::string>& paths, std::vector<std::string>& skipped,
                           std::string& error);

  hal::CaptureStatus capture(std::uint8_t* buffer, std::size_t capacity, ImageView& frame,
                             std::uint32_t timeout_ms) override;
  const char* error() const override { return error_.c_str(); }
  // The largest frame served (default the planner's kMaxWidth x kMaxHeight); the buffer given
  // to capture() bounds it too.
  void set_max_frame(int width, int height) {
    max_width_ = width;
    max_height_ = height;
  }

  // The file the last capture read (or tried to).
  const std::string& current_path() const { return current_; }
  const PgmReadResult& last_read() const { return last_read_; }
  std::size_t served() const { return next_; }
  std::size_t size() const { return paths_.size(); }

 private:
  std::vector<std::string> paths_;
  std::size_t next_ = 0;
  int max_width_ = kMaxWidth;
  int max_height_ = kMaxHeight;
  std::string current_;
  std::string error_;
  PgmReadResult last_read_;
};

}  // namespace quadgrasp::host
