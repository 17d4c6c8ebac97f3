// Netpbm's header grammar (libnetpbm's pm_getc / pm_getuint), re-stated:
//   - the magic number is the first two bytes, nothing need follow them;
//   - before each number any run of space, TAB, CR, LF and comments is skipped; a comment runs
//     from '#' to the next CR or LF and counts as that line end;
//   - a number is decimal digits only (no sign); the byte after it is consumed;
//   - in P5, that byte after maxval is the single whitespace before the raster (a comment there
//     ends in that whitespace). Netpbm swallows any byte there; we insist on whitespace, as the
//     format's definition does, because anything else means a damaged file.
#include "quadgrasp/host/pgm_reader.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>

namespace quadgrasp::host {
namespace {

constexpr int kEnd = -1;

// A few kilobytes of look-ahead over a ByteSource.
class Scanner {
 public:
  explicit Scanner(ByteSource& source) : source_(source) {}

  int get() {
    if (next_ == end_ && !refill()) return kEnd;
    return buffer_[next_++];
  }

  // Copies up to `count` raw bytes; returns how many there were.
  std::size_t read(std::uint8_t* out, std::size_t count) {
    std::size_t done = 0;
    while (done < count) {
      if (next_ == end_ && !refill()) break;
      std::size_t chunk = end_ - next_;
      if (chunk > count - done) chunk = count - done;
      std::memcpy(out + done, buffer_ + next_, chunk);
      next_ += chunk;
      done += chunk;
    }
    return done;
  }

  // Netpbm's pm_getc: a comment reads as the line end that closes it.
  int get_skipping_comment() {
    int c = get();
    if (c != '#') return c;
    do {
      c = get();
    } while (c != '\n' && c != '\r' && c != kEnd);
    return c;
  }

  bool failed() const { return source_.failed(); }

 private:
  bool refill() {
    next_ = 0;
    end_ = source_.read_some(buffer_, sizeof buffer_);
    return end_ != 0;
  }

  ByteSource& source_;
  std::uint8_t buffer_[16384];
  std::size_t next_ = 0;
  std::size_t end_ = 0;
};

bool is_pnm_space(int c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r'; }
bool is_digit(int c) { return c >= '0' && c <= '9'; }

enum class NumberRead : unsigned char { Ok, End, Junk, Overflow };

struct Number {
  NumberRead outcome = NumberRead::End;
  std::uint32_t value = 0;
  int junk = 0;        // the offending byte when outcome == Junk
  int terminator = 0;  // the byte consumed after the digits (kEnd at the end of the file)
  char digits[24] = {};  // as written, shortened, for messages about huge numbers
};

// Netpbm's pm_getuint. Values beyond 2^31 - 1 overflow, as they do there.
Number read_number(Scanner& in) {
  Number n;
  int c;
  do {
    c = in.get_skipping_comment();
  } while (is_pnm_space(c));
  if (c == kEnd) return n;
  if (!is_digit(c)) {
    n.outcome = NumberRead::Junk;
    n.junk = c;
    return n;
  }
  std::uint64_t value = 0;
  std::size_t shown = 0;
  bool overflow = false;
  while (is_digit(c)) {
    value = value * 10 + static_cast<unsigned>(c - '0');
    if (value > 0x7fffffffu) {
      overflow = true;
      value = 0x7fffffffu;
    }
    if (shown + 1 < sizeof n.digits) n.digits[shown++] = static_cast<char>(c);
    c = in.get_skipping_comment();
  }
  n.terminator = c;
  n.value = static_cast<std::uint32_t>(value);
  n.outcome = overflow ? NumberRead::Overflow : NumberRead::Ok;
  return n;
}

std::string byte_text(int c) {
  char text[16];
  if (c >= 0x21 && c <= 0x7e) {
    std::snprintf(text, sizeof text, "'%c'", c);
  } else {
    std::snprintf(text, sizeof text, "byte 0x%02x", c & 0xff);
  }
  return text;
}

PgmReadResult failure(const std::string& name, PgmStatus status, const std::string& problem) {
  PgmReadResult result;
  result.status = status;
  result.message = name + ": " + problem;
  return result;
}

PgmReadResult read_error(Scanner& in, const std::string& name, const std::string& problem) {
  if (in.failed()) return failure(name, PgmStatus::CannotOpen, "read error: " + problem);
  return failure(name, PgmStatus::Truncated, problem);
}

// Reads one header field; on failure fills `error` with the message for it.
bool read_field(Scanner& in, const std::string& name, const char* field, std::uint32_t& value,
                PgmReadResult& error) {
  Number n = read_number(in);
  switch (n.outcome) {
    case NumberRead::Ok:
      value = n.value;
      return true;
    case NumberRead::End:
      error = read_error(in, name, std::string("truncated header: the file ends before the ") +
                                       field);
      return false;
    case NumberRead::Junk:
      error = failure(name, PgmStatus::BadHeader,
                      std::string("bad header: ") + byte_text(n.junk) + " where the " + field +
                          " should be (an unsigned decimal number)");
      return false;
    case NumberRead::Overflow:
      error = failure(name, PgmStatus::BadHeader,
                      std::string(field) + " " + n.digits + " is too large");
      return false;
  }
  return false;
}

// Photos come as PNG or JPEG: say how to make a PGM of one rather than only "not a PGM".
const char* conversion_hint(int first, int second) {
  if (first == 0x89 && second == 'P')
    return "not a PGM file (a PNG image; convert it: pngtopnm IN.png | ppmtopgm > OUT.pgm, "
           "or ImageMagick: convert IN.png -colorspace Gray OUT.pgm)";
  if (first == 0xff && second == 0xd8)
    return "not a PGM file (a JPEG image; convert it: jpegtopnm IN.jpg | ppmtopgm > OUT.pgm, "
           "or ImageMagick: convert IN.jpg -colorspace Gray OUT.pgm)";
  return nullptr;
}

PgmReadResult check_magic(Scanner& in, const std::string& name, bool& plain) {
  const int p = in.get();
  const int kind = p == kEnd ? kEnd : in.get();
  if (p == kEnd) {
    if (in.failed()) return failure(name, PgmStatus::CannotOpen, "read error");
    return failure(name, PgmStatus::NotPgm, "empty file, not a PGM file");
  }
  if (p == 'P' && (kind == '5' || kind == '2')) {
    plain = kind == '2';
    PgmReadResult ok;
    ok.status = PgmStatus::Ok;
    return ok;
  }
  if (p == 'P' && kind >= 0x21 && kind <= 0x7e) {
    const char* what = "";
    switch (kind) {
      case '1': case '4': what = ", a PBM bitmap"; break;
      case '3': case '6': what = ", a PPM colour image"; break;
      case '7': what = ", a PAM image"; break;
      default: break;
    }
    return failure(name, PgmStatus::NotPgm,
                   std::string("not a PGM file (magic P") + static_cast<char>(kind) + what + ")");
  }
  if (kind == kEnd) return failure(name, PgmStatus::NotPgm, "not a PGM file (one byte long)");
  if (const char* hint = conversion_hint(p, kind)) return failure(name, PgmStatus::NotPgm, hint);
  char text[64];
  std::snprintf(text, sizeof text, "not a PGM file (starts with bytes 0x%02x 0x%02x)", p & 0xff,
                kind & 0xff);
  return failure(name, PgmStatus::NotPgm, text);
}

PgmReadResult read_raw_raster(Scanner& in, const std::string& name, const PgmInfo& info,
                              std::uint8_t* pixels) {
  const std::size_t count = std::size_t(info.width) * std::size_t(info.height);
  const bool wide = info.maxval > 255;
  const std::size_t expected = count * (wide ? 2 : 1);
  std::size_t got = 0;
  std::uint8_t chunk[8192];
  std::size_t pixel = 0;
  while (got < expected) {
    std::size_t want = expected - got;
    if (want > sizeof chunk) want = sizeof chunk;
    if (wide && want % 2) --want;  // keep samples whole within a chunk
    const std::size_t n = in.read(chunk, want);
    for (std::size_t i = 0; i + (wide ? 1 : 0) < n; i += wide ? 2 : 1) {
      const std::uint32_t sample = wide ? (std::uint32_t(chunk[i]) << 8) | chunk[i + 1] : chunk[i];
      if (sample > std::uint32_t(info.maxval)) {
        char text[128];
        std::snprintf(text, sizeof text, "sample %u at x=%zu y=%zu exceeds maxval %d", sample,
                      pixel % std::size_t(info.width), pixel / std::size_t(info.width),
                      info.maxval);
        return failure(name, PgmStatus::BadSample, text);
      }
      pixels[pixel++] = scale_to_8bit(sample, std::uint32_t(info.maxval));
    }
    got += n;
    if (n < want) break;
  }
  if (got < expected) {
    char text[128];
    std::snprintf(text, sizeof text, "truncated pixel data: expected %zu bytes, got %zu", expected,
                  got);
    return read_error(in, name, text);
  }
  PgmReadResult ok;
  ok.status = PgmStatus::Ok;
  return ok;
}

PgmReadResult read_plain_raster(Scanner& in, const std::string& name, const PgmInfo& info,
                                std::uint8_t* pixels) {
  const std::size_t count = std::size_t(info.width) * std::size_t(info.height);
  for (std::size_t i = 0; i < count; ++i) {
    const Number n = read_number(in);
    char text[160];
    if (n.outcome == NumberRead::End) {
      std::snprintf(text, sizeof text, "truncated pixel data: expected %zu samples, got %zu",
                    count, i);
      return read_error(in, name, text);
    }
    if (n.outcome == NumberRead::Junk) {
      std::snprintf(text, sizeof text, "bad plain sample: %s where sample %zu (x=%zu y=%zu) should be",
                    byte_text(n.junk).c_str(), i, i % std::size_t(info.width),
                    i / std::size_t(info.width));
      return failure(name, PgmStatus::BadSample, text);
    }
    if (n.outcome == NumberRead::Overflow || n.value > std::uint32_t(info.maxval)) {
      std::snprintf(text, sizeof text, "sample %s at x=%zu y=%zu exceeds maxval %d", n.digits,
                    i % std::size_t(info.width), i / std::size_t(info.width), info.maxval);
      return failure(name, PgmStatus::BadSample, text);
    }
    pixels[i] = scale_to_8bit(n.value, std::uint32_t(info.maxval));
  }
  PgmReadResult ok;
  ok.status = PgmStatus::Ok;
  return ok;
}

PgmReadResult read_header(Scanner& in, const std::string& name, const FrameCapacity& capacity,
                          PgmInfo& info) {
  PgmReadResult result = check_magic(in, name, info.plain);
  if (!result.ok()) return result;
  std::uint32_t width = 0, height = 0;
  if (!read_field(in, name, "width", width, result)) return result;
  if (!read_field(in, name, "height", height, result)) return result;
  // maxval by hand: its terminator is the separator before a binary raster.
  Number maxval = read_number(in);
  if (maxval.outcome == NumberRead::End)
    return read_error(in, name, "truncated header: the file ends before the maxval");
  if (maxval.outcome == NumberRead::Junk)
    return failure(name, PgmStatus::BadHeader,
                   "bad header: " + byte_text(maxval.junk) +
                       " where the maxval should be (an unsigned decimal number)");
  char text[192];
  if (width == 0) return failure(name, PgmStatus::BadHeader, "width 0 is invalid");
  if (height == 0) return failure(name, PgmStatus::BadHeader, "height 0 is invalid");
  if (maxval.value == 0) return failure(name, PgmStatus::BadMaxval, "maxval 0 is invalid");
  if (maxval.outcome == NumberRead::Overflow || maxval.value > 65535) {
    std::snprintf(text, sizeof text, "maxval %s is invalid (PGM allows 1..65535)", maxval.digits);
    return failure(name, PgmStatus::BadMaxval, text);
  }
  if (width > std::uint32_t(capacity.max_width) || height > std::uint32_t(capacity.max_height) ||
      std::size_t(width) * height > capacity.bytes) {
    const bool wide = width > std::uint32_t(capacity.max_width);
    std::snprintf(text, sizeof text,
                  "%s %u exceeds the frame capacity %dx%d (build with "
                  "-DQUADGRASP_MAX_FRAME=WxH for larger frames)",
                  wide ? "width" : "height", wide ? width : height, capacity.max_width,
                  capacity.max_height);
    if (!wide && height <= std::uint32_t(capacity.max_height))
      std::snprintf(text, sizeof text, "%ux%u exceeds the buffer of %zu bytes", width, height,
                    capacity.bytes);
    return failure(name, PgmStatus::TooLarge, text);
  }
  if (!info.plain && !is_pnm_space(maxval.terminator)) {
    if (maxval.terminator == kEnd)
      return read_error(in, name, "truncated header: the file ends after the maxval");
    return failure(name, PgmStatus::BadHeader,
                   "bad header: maxval is followed by " + byte_text(maxval.terminator) +
                       ", not the one whitespace byte before the pixels");
  }
  info.width = int(width);
  info.height = int(height);
  info.maxval = int(maxval.value);
  result.status = PgmStatus::Ok;
  return result;
}

class FileSource final : public ByteSource {
 public:
  explicit FileSource(std::FILE* file) : file_(file) {}
  std::size_t read_some(std::uint8_t* out, std::size_t capacity) override {
    return std::fread(out, 1, capacity, file_);
  }
  bool failed() const override { return std::ferror(file_) != 0; }

 private:
  std::FILE* file_;
};

class MemorySource final : public ByteSource {
 public:
  MemorySource(const std::uint8_t* bytes, std::size_t size) : bytes_(bytes), left_(size) {}
  std::size_t read_some(std::uint8_t* out, std::size_t capacity) override {
    const std::size_t n = capacity < left_ ? capacity : left_;
    if (n) std::memcpy(out, bytes_, n);
    bytes_ += n;
    left_ -= n;
    return n;
  }

 private:
  const std::uint8_t* bytes_;
  std::size_t left_;
};

// A FIFO nobody writes to reads as empty (a truncated file) instead of blocking for ever.
std::FILE* open_for_reading(const std::string& path) {
  const int fd = ::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_NOCTTY | O_CLOEXEC);
  if (fd < 0) return nullptr;
  ::fcntl(fd, F_SETFL, ::fcntl(fd, F_GETFL) & ~O_NONBLOCK);
  std::FILE* file = ::fdopen(fd, "rb");
  if (!file) {
    const int e = errno;
    ::close(fd);
    errno = e;
  }
  return file;
}

}  // namespace

PgmReadResult read_pgm(ByteSource& source, const std::string& name, std::uint8_t* pixels,
                       const FrameCapacity& capacity, ImageView& frame) {
  Scanner in(source);
  PgmInfo info;
  PgmReadResult result = read_header(in, name, capacity, info);
  if (!result.ok()) return result;
  result = info.plain ? read_plain_raster(in, name, info, pixels)
                      : read_raw_raster(in, name, info, pixels);
  result.info = info;
  if (result.ok()) frame = ImageView{pixels, info.width, info.height, info.width};
  return result;
}

PgmReadResult read_pgm_file(const std::string& path, std::uint8_t* pixels,
                            const FrameCapacity& capacity, ImageView& frame) {
  std::FILE* file = open_for_reading(path);
  if (!file) return failure(path, PgmStatus::CannotOpen, std::strerror(errno));
  FileSource source(file);
  PgmReadResult result = read_pgm(source, path, pixels, capacity, frame);
  if (result.status == PgmStatus::CannotOpen && std::ferror(file)) {
    // Reading a directory, for instance: say what the OS said.
    result.message = path + ": " + std::strerror(errno ? errno : EIO);
  }
  std::fclose(file);
  return result;
}

PgmReadResult read_pgm_memory(const std::uint8_t* bytes, std::size_t size,
                              const std::string& name, std::uint8_t* pixels,
                              const FrameCapacity& capacity, ImageView& frame) {
  MemorySource source(bytes, size);
  return read_pgm(source, name, pixels, capacity, frame);
}

}  // namespace quadgrasp::host
