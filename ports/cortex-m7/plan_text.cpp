#include "plan_text.hpp"

#include <cstdint>
#include <cstring>

#include "quadgrasp/plan_result_fields.hpp"
#include "quadgrasp/status.hpp"

namespace quadgrasp::cortex_m7 {

TextWriter::TextWriter(char* buffer, std::size_t capacity) : buffer_(buffer), capacity_(capacity) {
  if (capacity_ > 0) buffer_[0] = '\0';
}

void TextWriter::character(char c) {
  if (length_ + 1 >= capacity_) {
    overflowed_ = true;
    return;
  }
  buffer_[length_++] = c;
  buffer_[length_] = '\0';
}

void TextWriter::text(const char* s) {
  while (*s != '\0') character(*s++);
}

void TextWriter::unsigned_number(unsigned long value) {
  char digits[24];
  int count = 0;
  do {
    digits[count++] = static_cast<char>('0' + value % 10);
    value /= 10;
  } while (value != 0);
  while (count > 0) character(digits[--count]);
}

void TextWriter::signed_number(long value) {
  if (value < 0) {
    character('-');
    unsigned_number(0ul - static_cast<unsigned long>(value));
  } else {
    unsigned_number(static_cast<unsigned long>(value));
  }
}

// The float as the double it promotes to, normalised as 0x1.<hex>p<exp> with trailing zero
// digits dropped, as glibc's printf("%a") writes it. Float subnormals are normal doubles.
void TextWriter::hex_float(float value) {
  std::uint32_t bits;
  std::memcpy(&bits, &value, sizeof bits);
  if (bits >> 31) character('-');
  const std::uint32_t biased_exponent = (bits >> 23) & 0xFFu;
  std::uint32_t fraction = bits & 0x7FFFFFu;
  if (biased_exponent == 0xFFu) {
    text(fraction != 0 ? "nan" : "inf");
    return;
  }
  if (biased_exponent == 0 && fraction == 0) {
    text("0x0p+0");
    return;
  }
  long exponent = static_cast<long>(biased_exponent) - 127;
  if (biased_exponent == 0) {  // subnormal: shift the leading one up to bit 23
    exponent = -126;
    while ((fraction & 0x800000u) == 0) {
      fraction <<= 1;
      --exponent;
    }
    fraction &= 0x7FFFFFu;
  }
  // 23 fraction bits, left-aligned in 24 bits: six hex digits.
  std::uint32_t digits = fraction << 1;
  int digit_count = 6;
  while (digit_count > 0 && (digits & 0xFu) == 0) {
    digits >>= 4;
    --digit_count;
  }
  text("0x1");
  if (digit_count > 0) {
    character('.');
    for (int i = digit_count - 1; i >= 0; --i) character("0123456789abcdef"[(digits >> (4 * i)) & 0xFu]);
  }
  character('p');
  character(exponent < 0 ? '-' : '+');
  unsigned_number(static_cast<unsigned long>(exponent < 0 ? -exponent : exponent));
}

namespace {

void field(TextWriter& out, const char* name, unsigned long value) {
  out.character(' ');
  out.text(name);
  out.character('=');
  out.unsigned_number(value);
}

void signed_field(TextWriter& out, const char* name, long value) {
  out.character(' ');
  out.text(name);
  out.character('=');
  out.signed_number(value);
}

void float_field(TextWriter& out, const char* name, float value) {
  out.character(' ');
  out.text(name);
  out.character('=');
  out.hex_float(value);
}

void point_field(TextWriter& out, const char* name, Point2f p) {
  float_field(out, name, p.x);
  out.character(',');
  out.hex_float(p.y);
}

void write_grasp(TextWriter& out, const char* label, const Grasp& grasp) {
  out.text(label);
  point_field(out, "p1", grasp.p1);
  point_field(out, "p2", grasp.p2);
  point_field(out, "center", grasp.center);
  float_field(out, "angle_deg", grasp.angle_deg);
  float_field(out, "width_px", grasp.width_px);
  float_field(out, "cost", grasp.cost);
  float_field(out, "curvature", grasp.curvature);
  float_field(out, "parallelism", grasp.parallelism);
  float_field(out, "center_distance", grasp.center_distance);
  float_field(out, "finger_offset_px", grasp.finger_offset_px);
  signed_field(out, "level", grasp.level);
  out.character('\n');
}

void write_part(TextWriter& out, const PartSummary& part) {
  out.text("part");
  field(out, "threshold", part.threshold);
  field(out, "part_darker", part.part_darker ? 1 : 0);
  field(out, "binary_input", part.binary_input ? 1 : 0);
  signed_field(out, "parts_in_view", part.parts_in_view);
  field(out, "area_px", part.area_px);
  field(out, "boundary_px", part.boundary_px);
  point_field(out, "centroid", part.centroid);
  signed_field(out, "box", part.min_x);
  const int other_corners[] = {part.min_y, part.max_x, part.max_y};
  for (int corner : other_corners) {
    out.character(',');
    out.signed_number(corner);
  }
  out.character('\n');
}

void write_levels(TextWriter& out, const PlanResult& result) {
  for (int level = 1; level <= kMaxLevels; ++level) {
    const LevelStats& stats = result.levels[level];
    out.text("level ");
    out.signed_number(level);
    field(out, "windows", stats.windows);
    field(out, "candidates", stats.candidates);
    field(out, "acceptable", stats.acceptable);
    out.character('\n');
  }
}

void write_rejections(TextWriter& out, const Rejections& rejected) {
  out.text("rejected");
  for (const RejectionField& f : kRejectionFields) field(out, f.key, rejected.*f.count);
  out.character('\n');
}

}  // namespace

void write_plan_text(TextWriter& out, const char* image_name, const char* configuration_name,
                     const PlanResult& result) {
  out.text("plan ");
  out.text(image_name);
  out.character(' ');
  out.text(configuration_name);
  out.text("\nstatus ");
  out.text(status_name(result.status));
  out.text("\ndeepest_level ");
  out.signed_number(result.level);
  out.text(" candidates ");
  out.unsigned_number(result.candidates);
  out.text(" truncated ");
  out.unsigned_number(result.truncated ? 1 : 0);
  out.character('\n');
  write_part(out, result.part);
  write_levels(out, result);
  write_rejections(out, result.rejected);
  // Written whatever the status: a grasp left over where none is valid is a drift too.
  write_grasp(out, "grasp", result.grasp);
  out.text("alternatives ");
  out.signed_number(result.alternative_count);
  out.character('\n');
  for (int i = 0; i < result.alternative_count && i < kMaxAlternatives; ++i) {
    write_grasp(out, "alternative", result.alternatives[i]);
  }
  out.text("end\n");
}

}  // namespace quadgrasp::cortex_m7
