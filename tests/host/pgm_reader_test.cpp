// The reader against the Netpbm header grammar, case by case, from bytes in memory.
#include <catch2/catch.hpp>

#include <string>
#include <vector>

#include "quadgrasp/host/pgm_reader.hpp"

using quadgrasp::ImageView;
using namespace quadgrasp::host;

namespace {

struct Decoded {
  PgmReadResult result;
  std::vector<std::uint8_t> pixels;
};

Decoded decode(const std::string& bytes, FrameCapacity capacity = {}) {
  Decoded d;
  std::vector<std::uint8_t> buffer(capacity.bytes, 0xAB);
  ImageView frame;
  d.result = read_pgm_memory(reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size(),
                             "mem.pgm", buffer.data(), capacity, frame);
  if (d.result.ok()) {
    CHECK(frame.data == buffer.data());
    CHECK(frame.stride == frame.width);
    d.pixels.assign(buffer.begin(), buffer.begin() + std::size_t(frame.width) * frame.height);
  }
  return d;
}

std::vector<std::uint8_t> bytes(std::initializer_list<int> values) {
  std::vector<std::uint8_t> out;
  for (int v : values) out.push_back(static_cast<std::uint8_t>(v));
  return out;
}

}  // namespace

TEST_CASE("a plain binary PGM is read pixel for pixel", "[pgm]") {
  const Decoded d = decode(std::string("P5\n3 2\n255\n\x00\x01\x7f\x80\xfe\xff", 17));
  REQUIRE(d.result.ok());
  CHECK(d.result.info.width == 3);
  CHECK(d.result.info.height == 2);
  CHECK(d.result.info.maxval == 255);
  CHECK_FALSE(d.result.info.plain);
  CHECK(d.pixels == bytes({0, 1, 127, 128, 254, 255}));
}

TEST_CASE("P2 plain samples are read as numbers", "[pgm]") {
  const Decoded d = decode("P2\n3 1\n255\n0 17\n255\n");
  REQUIRE(d.result.ok());
  CHECK(d.result.info.plain);
  CHECK(d.pixels == bytes({0, 17, 255}));
}

TEST_CASE("comments may stand anywhere in the header", "[pgm]") {
  // After the magic, between fields, inside a field's whitespace run, and closing the maxval.
  const std::string raster = "\x05\x06";
  for (const std::string header :
       {"P5#c\n2 1 255\n", "P5\n# one\n# two\n2 1 255\n", "P5 2#after width\n1 255\n",
        "P5 2 1\n#before maxval\n255\n", "P5 2 1 255#ends in the separator\n",
        "P5 2 1 #cr ends a comment\r255\n", "P5 #\n2 1 255\n"}) {
    INFO(header);
    const Decoded d = decode(header + raster);
    REQUIRE(d.result.ok());
    CHECK(d.pixels == bytes({5, 6}));
  }
}

TEST_CASE("a comment between plain samples is skipped", "[pgm]") {
  const Decoded d = decode("P2 2 1 9 1 # a note\n 2\n");
  REQUIRE(d.result.ok());
  CHECK(d.pixels == bytes({28, 57}));  // 1*255/9 = 28.3, 2*255/9 = 56.7
}

TEST_CASE("any run of space, TAB, CR and LF separates fields", "[pgm]") {
  for (const std::string header :
       {"P5 2 1 255\n", "P5\t2\t1\t255\t", "P5\r\n2\r\n1\r\n255\r", "P5   \n\n 2 \t 1 \r\n\n255 ",
        "P52 1 255\n"}) {
    INFO(header);
    const Decoded d = decode(header + "\x09\x0a");
    REQUIRE(d.result.ok());
    CHECK(d.pixels == bytes({9, 10}));
  }
}

TEST_CASE("exactly one whitespace byte follows maxval in P5; the next is a pixel", "[pgm]") {
  // Pixel values 10 and 32 (a space) right after the separator must not be taken as whitespace.
  const Decoded d = decode(std::string("P5 2 1 255\n\n ", 13));
  REQUIRE(d.result.ok());
  CHECK(d.pixels == bytes({10, 32}));
}

TEST_CASE("maxval below 255 is scaled to 8 bit with Netpbm's rounding", "[pgm]") {
  const Decoded d = decode(std::string("P5 4 1 3\n") + std::string("\x00\x01\x02\x03", 4));
  REQUIRE(d.result.ok());
  CHECK(d.pixels == bytes({0, 85, 170, 255}));
  const Decoded one = decode(std::string("P5 2 1 1\n") + std::string("\x00\x01", 2));
  REQUIRE(one.result.ok());
  CHECK(one.pixels == bytes({0, 255}));
}

TEST_CASE("16-bit samples are big-endian and scaled with rounding", "[pgm]") {
  const Decoded d =
      decode(std::string("P5 4 1 65535\n") + std::string("\x00\x00\x00\x80\x80\x00\xff\xff", 8));
  REQUIRE(d.result.ok());
  // 128*255/65535 = 0.498 -> 0; 32768*255/65535 = 127.5 -> 128.
  CHECK(d.pixels == bytes({0, 0, 128, 255}));
  const Decoded odd = decode(std::string("P5 2 1 1000\n") + std::string("\x01\xf4\x03\xe8", 4));
  REQUIRE(odd.result.ok());
  CHECK(odd.pixels == bytes({128, 255}));  // 500*255/1000 = 127.5 -> 128
}

TEST_CASE("every sample value scales as (v*255 + maxval/2) / maxval", "[pgm]") {
  for (std::uint32_t maxval : {1u, 2u, 7u, 100u, 254u, 255u, 256u, 1023u, 4095u, 65535u}) {
    for (std::uint32_t v = 0; v <= maxval; v += 1 + maxval / 97) {
      const double exact = double(v) * 255.0 / double(maxval);
      const int expected = int(exact + 0.5);
      INFO("maxval " << maxval << " v " << v);
      CHECK(int(scale_to_8bit(v, maxval)) == expected);
    }
  }
}

TEST_CASE("a plain 16-bit greymap reads like its binary twin", "[pgm]") {
  const Decoded plain = decode("P2 3 1 65535 0 32768 65535");
  const Decoded binary = decode(std::string("P5 3 1 65535\n") + std::string("\x00\x00\x80\x00\xff\xff", 6));
  REQUIRE(plain.result.ok());
  REQUIRE(binary.result.ok());
  CHECK(plain.pixels == binary.pixels);
}

TEST_CASE("only the first image of a multi-image file is read", "[pgm]") {
  const Decoded d = decode(std::string("P5 2 1 255\n\x01\x02P5 3 1 255\n\x03\x04\x05") +
                           "trailing garbage");
  REQUIRE(d.result.ok());
  CHECK(d.result.info.width == 2);
  CHECK(d.pixels == bytes({1, 2}));
}

TEST_CASE("a frame at exactly the capacity is read, one pixel more is refused", "[pgm]") {
  FrameCapacity capacity;
  capacity.max_width = 4;
  capacity.max_height = 3;
  capacity.bytes = 12;
  const Decoded fits = decode("P5 4 3 255\n" + std::string(12, '\x07'), capacity);
  REQUIRE(fits.result.ok());
  CHECK(fits.pixels == std::vector<std::uint8_t>(12, 7));
  const Decoded wide = decode("P5 5 3 255\n" + std::string(15, '\x07'), capacity);
  CHECK(wide.result.status == PgmStatus::TooLarge);
  CHECK(wide.result.message == "mem.pgm: width 5 exceeds the frame capacity 4x3 (build with "
                                "-DQUADGRASP_MAX_FRAME=WxH for larger frames)");
  const Decoded tall = decode("P5 4 4 255\n" + std::string(16, '\x07'), capacity);
  CHECK(tall.result.message == "mem.pgm: height 4 exceeds the frame capacity 4x3 (build with "
                                "-DQUADGRASP_MAX_FRAME=WxH for larger frames)");
  capacity.bytes = 11;
  const Decoded small = decode("P5 4 3 255\n" + std::string(12, '\x07'), capacity);
  CHECK(small.result.status == PgmStatus::TooLarge);
  CHECK(small.result.message == "mem.pgm: 4x3 exceeds the buffer of 11 bytes");
}

TEST_CASE("a refused frame leaves the caller's buffer untouched", "[pgm]") {
  std::vector<std::uint8_t> buffer(16, 0xAB);
  FrameCapacity capacity{4, 4, 16};
  ImageView frame;
  const std::string data = "P5 2 1 100\n\x01\xc8";
  const PgmReadResult r = read_pgm_memory(reinterpret_cast<const std::uint8_t*>(data.data()),
                                          data.size(), "x", buffer.data(), capacity, frame);
  CHECK(r.status == PgmStatus::BadSample);
  CHECK(frame.data == nullptr);
  const Decoded tall = decode("P5 2 9 255\n", capacity);
  CHECK(tall.result.status == PgmStatus::TooLarge);
}

TEST_CASE("errors are one line naming the source", "[pgm]") {
  for (const std::string bad : {"", "P6 1 1 255\n...", "P5 0 1 255\n", "P5 2 1 0\n",
                                "P5 2 1 255\n\x01", "P2 2 1 255\n1 x"}) {
    const Decoded d = decode(bad);
    INFO(d.result.message);
    CHECK_FALSE(d.result.ok());
    CHECK(d.result.message.rfind("mem.pgm: ", 0) == 0);
    CHECK(d.result.message.find('\n') == std::string::npos);
  }
}

TEST_CASE("a missing file says what the OS said", "[pgm]") {
  std::vector<std::uint8_t> buffer(16);
  ImageView frame;
  const PgmReadResult r =
      read_pgm_file("/nonexistent/frame.pgm", buffer.data(), FrameCapacity{4, 4, 16}, frame);
  CHECK(r.status == PgmStatus::CannotOpen);
  CHECK(r.message == "/nonexistent/frame.pgm: No such file or directory");
}

TEST_CASE("a folder given as a file is a read error, not a crash", "[pgm]") {
  std::vector<std::uint8_t> buffer(16);
  ImageView frame;
  const PgmReadResult r = read_pgm_file("/tmp", buffer.data(), FrameCapacity{4, 4, 16}, frame);
  CHECK(r.status == PgmStatus::CannotOpen);
  CHECK(r.message == "/tmp: Is a directory");
}

TEST_CASE("like Netpbm, the one byte after width and height ends the number, whatever it is",
          "[pgm]") {
  // pamfile reads "P5 2\f1 255" as 2 by 1; a form feed *before* a number is junk.
  const Decoded d = decode("P5 2\f1 255\n\x03\x04");
  REQUIRE(d.result.ok());
  CHECK(d.pixels == bytes({3, 4}));
  CHECK(decode("P5 2 \f1 255\n\x03\x04").result.status == PgmStatus::BadHeader);
}
