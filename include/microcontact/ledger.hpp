/// @brief Dissipation ledgers: the null ledger and the energy ledger (docs/laws/energy.md).
#pragma once

#include <array>

#include "microcontact/failure.hpp"

namespace microcontact {

/// The default ledger: records nothing. Every tally in a law is guarded by
/// `if constexpr (Ledger::enabled)`, so with this ledger no bookkeeping code exists.
struct NullLedger {
  static constexpr bool enabled = false;
};

/// Cumulative dissipation, J. Stored energy is not here: it is a query on the
/// contact state (ContactLaw::stored_energy). Closure on any path:
///   work on the contact + exchange = stored energy + slip + rolling + bond_total() + damping.
template <class T>
struct EnergyLedger {
  static constexpr bool enabled = true;
  T slip = T(0);     ///< Coulomb sliding, Eq. 15 (<F_s> times slip increment)
  T rolling = T(0);  ///< plastic rolling, Eq. 16 (<M> times plastic rotation)
  T damping = T(0);  ///< viscous dashpots
  /// Energy the springs gained without work, >= 0: only NonlinearRolling, whose Eq. 9 envelope
  /// follows F_n and R_nb, so that their rise at fixed rotation lifts the moment. Zero otherwise.
  T exchange = T(0);
  /// Bond breakage and damage by failure mode (index = Failure): stored energy
  /// released when a bond breaks, plus Eq. 9 softening before the break.
  std::array<T, failure_mode_count> bond{};

  T bond_total() const noexcept { return bond[1] + bond[2] + bond[3]; }
  T total() const noexcept { return slip + rolling + damping + bond_total(); }
  EnergyLedger& operator+=(const EnergyLedger& o) noexcept {
    slip += o.slip;
    rolling += o.rolling;
    damping += o.damping;
    exchange += o.exchange;
    for (std::size_t i = 0; i < bond.size(); ++i) bond[i] += o.bond[i];
    return *this;
  }
};

}  // namespace microcontact
