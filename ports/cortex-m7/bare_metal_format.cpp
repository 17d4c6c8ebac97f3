// snprintf and vsnprintf for the pick image, without the heap. The CANopen master writes its
// one-line errors with them; newlib-nano's versions reach _malloc_r and _sbrk, which this
// firmware refuses to link (check_no_heap.cmake). Defined here, they take the place of the C
// library's. They cover what the master's messages use: %d %i %u %x %X %s %c %f %%, the flags
// '0' and '-', a width, a precision, and the length modifiers h, hh, l, ll, z. A %f is printed
// from an integer scaling of the value (six digits at most): enough for the "30.40 mm" of an
// error text; the transcripts CI compares never contain one.
#include <cstdarg>
#include <cstddef>
#include <cstdint>
#include <cstdio>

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

void emit_fixed(Output& out, const Spec& spec, double value) {
  int precision = spec.precision < 0 ? 6 : spec.precision;
  if (precision > 6) precision = 6;
  const bool negative = value < 0;
  const double magnitude = negative ? -value : value;
  unsigned long long scale = 1;
  for (int i = 0; i < precision; ++i) scale *= 10;
  if (!(magnitude < 1e12)) {  // also NaN: no integer holds it; say so rather than guess
    const char big[] = {'o', 'v', 'e', 'r'};
    emit(out, spec, negative, big, 4);
    return;
  }
  const unsigned long long scaled = static_cast<unsigned long long>(magnitude * static_cast<double>(scale) + 0.5);
  char digits[40];
  int count = to_digits(scaled / scale, 10, false, digits);
  if (precision > 0) {
    digits[count++] = '.';
    char fraction[24];
    const int fraction_count = to_digits(scaled % scale, 10, false, fraction);
    for (int i = fraction_count; i < precision; ++i) digits[count++] = '0';
    for (int i = 0; i < fraction_count; ++i) digits[count++] = fraction[i];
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

int format(char* buffer, std::size_t size, const char* f, std::va_list args) {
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

extern "C" int vsnprintf(char* buffer, std::size_t size, const char* pattern, std::va_list args) {
  std::va_list copy;
  va_copy(copy, args);
  const int length = format(buffer, size, pattern, copy);
  va_end(copy);
  return length;
}

extern "C" int snprintf(char* buffer, std::size_t size, const char* pattern, ...) {
  std::va_list args;
  va_start(args, pattern);
  const int length = format(buffer, size, pattern, args);
  va_end(args);
  return length;
}
