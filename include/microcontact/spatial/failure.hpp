/// @brief Bond failure modes of the 3D laws, twisting among them, and the per-contact bond flag
/// (docs/laws/spatial.md).
#pragma once

#include <cstdint>

namespace microcontact::spatial {

/// Why a bond broke. The first three values are those of the planar microcontact::Failure; the planar
/// enum stays as it is (its hosts switch over it and serialise its count).
enum class Failure : std::uint8_t { none = 0, tension = 1, shear = 2, rolling = 3, twisting = 4 };

/// Number of Failure values, for arrays indexed by mode.
inline constexpr int failure_mode_count = 5;

constexpr const char* to_string(Failure f) noexcept {
  switch (f) {
    case Failure::tension:
      return "tension";
    case Failure::shear:
      return "shear";
    case Failure::rolling:
      return "rolling";
    case Failure::twisting:
      return "twisting";
    case Failure::none:
      break;
  }
  return "none";
}

/// One bond per contact: any failure breaks the whole bond and it never re-forms.
struct BondState {
  bool bonded = false;
  Failure failure = Failure::none;  ///< the mode of the break, kept after it
};

}  // namespace microcontact::spatial
