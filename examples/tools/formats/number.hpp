/// @brief A number given as text (an option's value, a CSV field): all of the text, or it is not one.
#pragma once

#include <cstdlib>
#include <string>

namespace formats {

/// True when all of `text` is one number (strtod syntax, so "nan" and "inf" parse too: callers that need a
/// finite value check it); a NUL byte inside `text` ends no number early. Overflow parses as +-inf.
inline bool parse_number(const std::string& text, double& value) {
  if (text.empty()) return false;
  char* end = nullptr;
  value = std::strtod(text.c_str(), &end);
  return end == text.c_str() + text.size();
}

}  // namespace formats
