/// @brief A broken bond, where and when, for plots (docs/integrator.md).
#pragma once

#include <cstdint>

#include "microcontact/failure.hpp"

namespace dem2d {

/// One microcrack: the contact point of the bond at its break, the failure mode and the step.
template <class T>
struct Microcrack {
  T x = T(0), y = T(0);  ///< m
  microcontact::Failure mode = microcontact::Failure::none;
  std::uint64_t step = 0;
};

}  // namespace dem2d
