/// @brief What the contacts of one process have done since pair_style microcontact was defined: the energy
/// ledger's dissipation, J, and the bonds broken, by mode (docs/lammps.md, compute microcontact).
#pragma once

#include <array>
#include <cstddef>

#include "microcontact/ledger.hpp"

namespace microcontact::lammps {

/// What the history fix needs to know of a state it drops: a pair that left the neighbour list.
struct StateLaw {
  virtual ~StateLaw() = default;
  virtual bool bonded(const double* state) const = 0;
  virtual double stored_energy(const double* state) const = 0;  ///< J
  /// The state as seen from the other body: for a pair whose atom of lower ID has become the other one.
  virtual void mirror(double* state) const = 0;
};

/// Each contact is booked on the process that owns its atom of lower ID.
struct Account {
  EnergyLedger<double> ledger;
  std::array<double, failure_mode_count> broken{};

  /// As a flat list for MPI sums and restart files: slip, rolling, damping, exchange, bond[], broken[].
  static constexpr std::size_t size = 4 + 2 * failure_mode_count;
  std::array<double, size> values() const noexcept {
    std::array<double, size> v{ledger.slip, ledger.rolling, ledger.damping, ledger.exchange};
    for (std::size_t m = 0; m < failure_mode_count; ++m) {
      v[4 + m] = ledger.bond[m];
      v[4 + failure_mode_count + m] = broken[m];
    }
    return v;
  }
  static Account from(const double* v) noexcept {
    Account a;
    a.ledger.slip = v[0];
    a.ledger.rolling = v[1];
    a.ledger.damping = v[2];
    a.ledger.exchange = v[3];
    for (std::size_t m = 0; m < failure_mode_count; ++m) {
      a.ledger.bond[m] = v[4 + m];
      a.broken[m] = v[4 + failure_mode_count + m];
    }
    return a;
  }
};

}  // namespace microcontact::lammps
