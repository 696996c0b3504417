/// @brief What the contacts of one process have done since pair_style microcontact was defined: the energy
/// ledger's dissipation, J, and the bonds broken, by mode (docs/lammps.md, compute microcontact).
#pragma once

#include <array>
#include <cstddef>
#include <vector>

#include "microcontact/ledger.hpp"
#include "microcontact/spatial/ledger.hpp"

namespace microcontact::lammps {

/// What the history fix needs to know of a state it drops: a pair that left the neighbour list.
struct StateLaw {
  virtual ~StateLaw() = default;
  virtual bool bonded(const double* state) const = 0;
  virtual double stored_energy(const double* state) const = 0;  ///< J
  /// The state as seen from the other body: for a pair whose atom of lower ID has become the other one.
  virtual void mirror(double* state) const = 0;
};

/// Each contact is booked on the process that owns its atom of lower ID. The 3D ledger holds the planar one's
/// tallies and modes (same indices) and adds twisting and its mode; a 2D law leaves those zero.
struct Account {
  spatial::EnergyLedger<double> ledger;
  std::array<double, spatial::failure_mode_count> broken{};

  /// As a flat list for MPI sums and restart files: slip, rolling, damping, exchange, bond[], broken[] of the
  /// planar modes, then in 3D twisting, bond[twisting], broken[twisting].
  static constexpr std::size_t size(int dimension) noexcept {
    return 4 + 2 * failure_mode_count + (dimension == 3 ? 3 : 0);
  }
  std::vector<double> values(int dimension) const {
    std::vector<double> v{ledger.slip, ledger.rolling, ledger.damping, ledger.exchange};
    for (std::size_t m = 0; m < failure_mode_count; ++m) v.push_back(ledger.bond[m]);
    for (std::size_t m = 0; m < failure_mode_count; ++m) v.push_back(broken[m]);
    if (dimension == 3) v.insert(v.end(), {ledger.twisting, ledger.bond[twisting], broken[twisting]});
    return v;
  }
  static Account from(const double* v, int dimension) noexcept {
    Account a;
    a.ledger.slip = v[0];
    a.ledger.rolling = v[1];
    a.ledger.damping = v[2];
    a.ledger.exchange = v[3];
    for (std::size_t m = 0; m < failure_mode_count; ++m) {
      a.ledger.bond[m] = v[4 + m];
      a.broken[m] = v[4 + failure_mode_count + m];
    }
    if (dimension == 3) {
      a.ledger.twisting = v[4 + 2 * failure_mode_count];
      a.ledger.bond[twisting] = v[5 + 2 * failure_mode_count];
      a.broken[twisting] = v[6 + 2 * failure_mode_count];
    }
    return a;
  }

 private:
  static constexpr std::size_t twisting = std::size_t(spatial::Failure::twisting);
};

}  // namespace microcontact::lammps
