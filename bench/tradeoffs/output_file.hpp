/// @brief Output files of the sweeps (docs/performance.md, "Run time against error").
#pragma once

#include <cstdio>
#include <stdexcept>
#include <string>

namespace tradeoffs {

/// fopen for writing that throws with the path in the message.
inline std::FILE* open_for_writing(const std::string& path) {
  std::FILE* f = std::fopen(path.c_str(), "w");
  if (!f) throw std::runtime_error("cannot write " + path);
  return f;
}

}  // namespace tradeoffs
