/// @brief The 3D energy ledger: slip, rolling, twisting, damping and bond energy by mode (docs/laws/spatial.md).
#pragma once

#include <array>
#include <cstddef>

#include "microcontact/ledger.hpp"
#include "microcontact/spatial/failure.hpp"

namespace microcontact::spatial {

using microcontact::NullLedger;

/// Cumulative dissipation, J, summed in tally_t<T>; stored energy is a query on the state
/// (ContactLaw::stored_energy). Closure on any path:
///   work on the contact + exchange = stored energy + total().
/// The planar EnergyLedger is unchanged: this one adds `twisting` and a fifth bond mode.
template <class T>
struct EnergyLedger {
  static constexpr bool enabled = true;
  using Tally = tally_t<T>;
  Tally slip = Tally(0);      ///< Coulomb sliding: <F_s> . plastic slip
  Tally rolling = Tally(0);   ///< plastic rolling: <M_b> . plastic bending rotation
  Tally twisting = Tally(0);  ///< plastic twisting: <M_t> plastic twist
  Tally damping = Tally(0);   ///< viscous dashpots
  Tally exchange = Tally(0);  ///< energy the springs gained without work (a softening normal part's), >= 0
  /// Stored energy released when a bond breaks, plus a softening part's damage, by mode (index = Failure).
  std::array<Tally, failure_mode_count> bond{};

  Tally bond_total() const noexcept { return bond[1] + bond[2] + bond[3] + bond[4]; }
  Tally total() const noexcept { return slip + rolling + twisting + damping + bond_total(); }
  EnergyLedger& operator+=(const EnergyLedger& o) noexcept {
    slip += o.slip;
    rolling += o.rolling;
    twisting += o.twisting;
    damping += o.damping;
    exchange += o.exchange;
    for (std::size_t i = 0; i < bond.size(); ++i) bond[i] += o.bond[i];
    return *this;
  }
};

}  // namespace microcontact::spatial
