#pragma once
// Reads Netpbm greymaps (PGM) the way Netpbm itself does, into a buffer the caller owns.
//
// Accepted: P5 (binary) and P2 (plain); `#` comments anywhere in the header (and, like Netpbm,
// between plain samples); any whitespace between fields; maxval 1..65535, 16-bit samples
// big-endian; the first image of a multi-image file (the rest is not read). Samples are scaled
// to 8 bit as Netpbm does, v*255/maxval rounded to nearest. Nothing is allocated from the
// header's numbers: a frame that does not fit the caller's capacity is refused before any pixel
// is read. Every failure is a value with one line for a person; no input makes it crash.
#include <cstddef>
#include <cstdint>
#include <string>

#include "quadgrasp/config.hpp"
#include "quadgrasp/image_view.hpp"

namespace quadgrasp::host {

enum class PgmStatus : unsigned char {
  Ok,
  CannotOpen,     // the file could not be opened or read (the OS said why)
  NotPgm,         // the magic number is not P2 or P5
  BadHeader,      // a header field is missing, not a number, zero or too large
  BadMaxval,      // maxval 0 or above 65535
  TooLarge,       // width or height beyond the caller's capacity
  Truncated,      // the file ends inside the header or the raster
  BadSample,      // a sample above maxval, or a plain sample that is not a number
};

struct FrameCapacity {
  int max_width = kMaxWidth;
  int max_height = kMaxHeight;
  std::size_t bytes = kMaxPixels;  // size of the caller's buffer
};

struct PgmInfo {
  int width = 0;
  int height = 0;
  int maxval = 0;
  bool plain = false;  // P2
};

struct PgmReadResult {
  PgmStatus status = PgmStatus::CannotOpen;
  PgmInfo info;
  std::string message;  // "<source>: <problem>", empty on Ok
  bool ok() const { return status == PgmStatus::Ok; }
};

// Where the bytes come from; the reader pulls them one buffer at a time.
class ByteSource {
 public:
  // Copies up to `capacity` bytes into `out`; returns how many (0 at the end).
  virtual std::size_t read_some(std::uint8_t* out, std::size_t capacity) = 0;
  // Set after read_some returned 0 because of an I/O error rather than the end.
  virtual bool failed() const { return false; }

 protected:
  ~ByteSource() = default;
};

// Decodes the first image of `source` into `pixels` (row-major, stride = width). On Ok, `frame`
// views `pixels`. `name` is how messages refer to the source (usually the path).
PgmReadResult read_pgm(ByteSource& source, const std::string& name, std::uint8_t* pixels,
                       const FrameCapacity& capacity, ImageView& frame);

// The same from a file on disk.
PgmReadResult read_pgm_file(const std::string& path, std::uint8_t* pixels,
                            const FrameCapacity& capacity, ImageView& frame);

// The same from bytes in memory (the fuzzer's entry point).
PgmReadResult read_pgm_memory(const std::uint8_t* bytes, std::size_t size,
                              const std::string& name, std::uint8_t* pixels,
                              const FrameCapacity& capacity, ImageView& frame);

// Netpbm's rounding from maxval to 8 bit.
inline std::uint8_t scale_to_8bit(std::uint32_t sample, std::uint32_t maxval) {
  return static_cast<std::uint8_t>((sample * 255u + maxval / 2u) / maxval);
}

}  // namespace quadgrasp::host
