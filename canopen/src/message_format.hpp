#pragma once
// The master's one-line texts (errors, warnings), formatted without the C library: newlib's
// snprintf reaches the heap (_malloc_r, _sbrk), which the bare-metal firmware refuses to link,
// and a protocol room should not need a C library's locale and stdio to say what went wrong.
// printf's grammar for what the master writes: %d %i %u %x %X %s %c %f %%, the flags '0' and
// '-', a width (or *), a precision, and the length modifiers h, hh, l, ll, z. A %f is rounded
// from the value scaled to its precision (at most six digits), which gives glibc's digits
// except where the value lies within a rounding error of a half (tests/canopen/test_message_format.cpp).
#include <cstdarg>
#include <cstddef>

namespace quadgrasp::canopen {

// Like vsnprintf: writes at most size - 1 characters and a terminating NUL (none when size is
// 0), returns the length the whole text has.
int format_message_v(char* buffer, std::size_t size, const char* format, std::va_list args);

#if defined(__GNUC__)
__attribute__((format(printf, 3, 4)))
#endif
int format_message(char* buffer, std::size_t size, const char* format, ...);

}  // namespace quadgrasp::canopen
