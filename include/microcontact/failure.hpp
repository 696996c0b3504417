/// @brief Bond failure modes and the per-contact bond flag (docs/laws/bond.md).
#pragma once

#include <cstdint>

namespace microcontact {

/// Why a bond broke. A broken bond is a microcrack (An et al. 2018, Sec. 3.1.2).
enum class Failure : std::uint8_t { none = 0, tension = 1, shear = 2, rolling = 3 };

/// Number of Failure values, for arrays indexed by mode.
inline constexpr int failure_mode_count = 4;

constexpr const char* to_string(Failure f) noexcept {
  switch (f) {
    case Failure::tension:
      return "tension";
    case Failure::shear:
      return "shear";
    case Failure::rolling:
      return "rolling";
    case Failure::none:
      break;
  }
  return "none";
}

/// One bond per contact: any failure breaks the whole bond and it never re-forms.
/// Present in a contact's state only when one of its parts is bonded.
struct BondState {
  bool bonded = false;
  Failure failure = Failure::none;  ///< the mode of the break, kept after it
};

}  // namespace microcontact
