/// @brief printf into the end of a std::string, for the text files the examples write whole.
#pragma once

#include <cstdarg>
#include <cstdio>
#include <string>

namespace formats {

/// Appends `format` with its arguments to `to` (at most 511 bytes a call: a line of numbers).
[[gnu::format(printf, 2, 3)]] inline void appendf(std::string& to, const char* format, ...) {
  char b[512];
  va_list args;
  va_start(args, format);
  std::vsnprintf(b, sizeof b, format, args);
  va_end(args);
  to += b;
}

}  // namespace formats
