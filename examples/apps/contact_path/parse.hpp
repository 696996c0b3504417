/// @brief Text helpers and the input error shared by the option parser and the CSV reader of contact_path
/// (docs/contact_path.md).
#pragma once

#include <cstdio>
#include <stdexcept>
#include <string>

#include "number.hpp"

namespace contact_path {

/// `text` without leading and trailing blanks (spaces, tabs, and the '\r' of CRLF files).
inline std::string trim(const std::string& text) {
  const char* blanks = " \t\r";
  const auto first = text.find_first_not_of(blanks);
  if (first == std::string::npos) return {};
  return text.substr(first, text.find_last_not_of(blanks) - first + 1);
}

/// `text` in single quotes, fit for a one-line message: control bytes (NUL, CR, LF, tab, ESC...) and
/// DEL are written as \xNN, so that a message is neither cut at a NUL nor broken by a raw CR; beyond
/// `limit` bytes (0: none) the rest is left out and its size said, so a huge field gives a short message.
inline std::string quote(const std::string& text, std::size_t limit = 80) {
  const bool cut = limit > 0 && text.size() > limit;
  std::string q = "'";
  for (const char ch : cut ? text.substr(0, limit) : text) {
    const auto byte = static_cast<unsigned char>(ch);
    if (byte < 0x20 || byte == 0x7f) {
      char escape[8];
      std::snprintf(escape, sizeof escape, "\\x%02x", unsigned(byte));
      q += escape;
    } else {
      q += ch;
    }
  }
  if (cut) return q + "...' (the first " + std::to_string(limit) + " of " + std::to_string(text.size()) + " bytes)";
  return q + "'";
}

/// A bad command line or a bad input file; main prints "contact_path: " + what() and exits 2.
struct input_error : std::runtime_error {
  using std::runtime_error::runtime_error;
};

using formats::parse_number;  // the numbers of options and CSV fields (examples/tools/formats/number.hpp)

}  // namespace contact_path
