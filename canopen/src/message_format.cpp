// printf's grammar for the master's texts, written without the C library (message_format.hpp).
#include "message_format.hpp"

#include <cstdint>

namespace quadgrasp::canopen {
namespace {

class Output {
 public:
  Output(char* buffer, std::size_t size) : buffer_(buffer), size_(size) {}
  void put(char c) {
    if (size_ != 0 && length_ + 1 < size_) buffer_[length_] = c;
    ++length_;
  }
  void pad(int count, char with) {
    for (; count > 0; --count) put(with);
  }
  int finish() {
    if (size_ != 0) buffer_[length_ < size_ ? length_ : size_ - 1] = '\0';
    return static_cast<int>(length_);
  }

 private:
  char* buffer_;
  std::size_t size_;
  std::size_t length_ = 0;
};

struct Spec {
  bool left = false;
  bool zero = false;
  int width = 0;
  int precision = -1;
};

// Digits of `value` in `base`, most significant first, into `digits`; returns their count.
int to_digits(unsigned long long value, unsigned base, bool upper, char* digits) {
  const char* symbols = upper ? "0123456789ABCDEF" : "0123456789abcdef";
  char reversed[24];
  int count = 0;
  do {
    reversed[count++] = symbols[value % base];
    value /= base;
  } while (value != 0);
  for (int i = 0; i < count; ++i) digits[i] = reversed[count - 1 - i];
  return count;
}

// A sign, then digits, padded to the width as the flags say.
void emit(Output& out, const Spec& spec, bool negative, const char* digits, int count) {
  const int length = count + (negative ? 1 : 0);
  const int padding = spec.width > length ? spec.width - length : 0;
  if (!spec.left && !spec.zero) out.pad(padding, ' ');
  if (negative) out.put('-');
  if (!spec.left && spec.zero) out.pad(padding, '0');
  for (int i = 0; i < count; ++i) out.put(digits[i]);
  if (spec.left) out.pad(padding, ' ');
}

void emit_integer(Output& out, const Spec& spec, bool negative, unsigned long long magnitude, unsigned base,
                  bool upper) {
  char digits[24];
  const int count = to_digits(magnitude, base, upper, digits);
  emit(out, spec, negative, digits, count);
}

// Rounds to nearest, a half to even as glibc does when the half is exact.
unsigned long long rounded(double value) {
  const unsigned long long whole = static_cast<unsigned long long>(value);
  const double rest = value - static_cast<double>(whole);
  return whole + (rest > 0.5 || (rest == 0.5 && (whole & 1)) ? 1 : 0);
}

void emit_fixed(Output& out, const Spec& spec, double value) {
  int precision = spec.precision < 0 ? 6 : spec.precision;
  if (precision > 6) precision = 6;
  const bool negative = value < 0;
  const double magnitude = negative ? -value : value;
  if (!(magnitude < 1.8e19)) {  // no 64-bit integer holds the digits: say what it is
    const bool not_a_number = magnitude != magnitude;
    const bool infinite = !not_a_number && magnitude - magnitude != 0.0;
    const char* word = not_a_number ? "nan" : infinite ? "inf" : "huge";
    int n = 0;
    while (word[n] != '\0') ++n;
    emit(out, spec, negative && word[0] != 'n', word, n);
    return;
  }
  unsigned long long scale = 1;
  for (int i = 0; i < precision; ++i) scale *= 10;
  // The whole part exactly, the fraction scaled and rounded: no digit is lost to the scaling.
  unsigned long long whole = static_cast<unsigned long long>(magnitude);
  unsigned long long fraction = rounded((magnitude - static_cast<double>(whole)) * static_cast<double>(scale));
  if (precision == 0) fraction = 0, whole = rounded(magnitude);
  if (fraction >= scale) fraction -= scale, ++whole;
  char digits[48];
  int count = to_digits(whole, 10, false, digits);
  if (precision > 0) {
    digits[count++] = '.';
    char fraction_digits[24];
    const int fraction_count = to_digits(fraction, 10, false, fraction_digits);
    for (int i = fraction_count; i < precision; ++i) digits[count++] = '0';
    for (int i = 0; i < fraction_count; ++i) digits[count++] = fraction_digits[i];
  }
  emit(out, spec, negative, digits, count);
}

const char* parse_spec(const char* f, Spec& spec, std::va_list& args) {
  for (;; ++f) {
    if (*f == '-') spec.left = true;
    else if (*f == '0') spec.zero = true;
    else break;
  }
  if (*f == '*') {
    spec.width = va_arg(args, int);
    ++f;
  }
  for (; *f >= '0' && *f <= '9'; ++f) spec.width = spec.width * 10 + (*f - '0');
  if (*f == '.') {
    spec.precision = 0;
    for (++f; *f >= '0' && *f <= '9'; ++f) spec.precision = spec.precision * 10 + (*f - '0');
  }
  return f;
}

int format(char* buffer, std::size_t size, const char* f, std::va_list& args) {
  Output out(buffer, size);
  for (; *f != '\0'; ++f) {
    if (*f != '%') {
      out.put(*f);
      continue;
    }
    Spec spec;
    f = parse_spec(f + 1, spec, args);
    int longs = 0;
    for (; *f == 'l' || *f == 'h' || *f == 'z'; ++f) longs += *f == 'l' || *f == 'z' ? 1 : 0;
    const char conversion = *f;
    if (conversion == '\0') break;
    switch (conversion) {
      case 'd':
      case 'i': {
        const long long v = longs >= 2 ? va_arg(args, long long) : longs == 1 ? va_arg(args, long) : va_arg(args, int);
        emit_integer(out, spec, v < 0, v < 0 ? 0ull - static_cast<unsigned long long>(v) : static_cast<unsigned long long>(v),
                     10, false);
        break;
      }
      case 'u':
      case 'x':
      case 'X': {
        const unsigned long long v = longs >= 2   ? va_arg(args, unsigned long long)
                                     : longs == 1 ? va_arg(args, unsigned long)
                                                  : va_arg(args, unsigned);
        emit_integer(out, spec, false, v, conversion == 'u' ? 10 : 16, conversion == 'X');
        break;
      }
      case 'f': emit_fixed(out, spec, va_arg(args, double)); break;
      case 'c': out.put(static_cast<char>(va_arg(args, int))); break;
      case 's': {
        const char* s = va_arg(args, const char*);
        if (s == nullptr) s = "(null)";
        int n = 0;
        while (s[n] != '\0' && (spec.precision < 0 || n < spec.precision)) ++n;
        spec.zero = false;
        emit(out, spec, false, s, n);
        break;
      }
      default: out.put(conversion); break;  // %% and anything not covered, as written
    }
  }
  return out.finish();
}

}  // namespace

int format_message_v(char* buffer, std::size_t size, const char* pattern, std::va_list args) {
  std::va_list copy;
  va_copy(copy, args);
  const int length = format(buffer, size, pattern, copy);
  va_end(copy);
  return length;
}

int format_message(char* buffer, std::size_t size, const char* pattern, ...) {
  std::va_list args;
  va_start(args, pattern);
  const int length = format(buffer, size, pattern, args);
  va_end(args);
  return length;
}

}  // namespace quadgrasp::canopen
