/// @brief A broken bond, where and when, for plots (docs/integrator.md).
#pragma once

#include <cstdint>

#include "microcontact/failure.hpp"

namespace dem2d {

/// One microcrack: the contact point of the bond at its break, the failure mode and the step, and
/// the bond's two bodies, so that a picture can place the crack where they are now.
template <class T>
struct Microcrack {
  T x = T(0), y = T(0);  ///< m, at the break
  microcontact::Failure mode = microcontact::Failure::none;
  std::uint64_t step = 0;
  std::uint32_t i = 0;  ///< the disk of the bond
  std::uint32_t j = 0;  ///< the other disk, or the wall's index when `wall`
  bool wall = false;
  bool tracked = true;  ///< false once remove_particles removed one of its disks: only x, y remain
};

}  // namespace dem2d
