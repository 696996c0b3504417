/// @brief The energy budget of a run: boundary work against stored, dissipated and kinetic energy (docs/integrator.md).
#pragma once

#include <array>

#include "microcontact/failure.hpp"

namespace dem2d {

/// Energies since the start of the tallies (World::reset_energy), J, all in double.
/// Stored and kinetic energy are queries on the current state; the rest are accumulated.
/// With microcontact::NullLedger the dissipation, gravity and local-damping tallies stay zero.
struct Energy {
  double boundary = 0;        ///< E_w, work of all walls on the particles
  double gravity = 0;         ///< work of the body force
  double initial = 0;         ///< stored + kinetic energy when the tallies started
  double strain = 0;          ///< E_s, stored in all contact springs (normal, shear and rolling)
  double strain_rolling = 0;  ///< the rolling springs' share of `strain` (Eq. 14 leaves it out)
  double slip = 0;            ///< E_f, Coulomb sliding, Eq. 15
  double rolling = 0;         ///< E_r, plastic rolling, Eq. 16
  std::array<double, microcontact::failure_mode_count> bond{};  ///< E_b released by bond breaks, by Failure
  double viscous = 0;                                           ///< the contact dashpots
  double local = 0;                                             ///< Cundall's local non-viscous damping
  double kinetic = 0;   ///< E_k, translation + rotation, at the full step (leapfrog-consistent form)
  double exchange = 0;  ///< energy the Eq. 9 rolling springs gained from F_n and R_nb (EnergyLedger::exchange)

  double input() const noexcept { return boundary + gravity + initial + exchange; }
  double bond_total() const noexcept { return bond[1] + bond[2] + bond[3]; }
  double damping() const noexcept { return viscous + local; }
  /// E_w - (E_s + E_f + E_r + E_k + E_b + E_damping): a measured error, zero for an exact scheme.
  double residual() const noexcept { return input() - (strain + slip + rolling + kinetic + bond_total() + damping()); }
  /// The paper's E_b, Eq. 18, a residual: E_w - E_f - E_r - E_s - E_k (folds in damping and error).
  double paper_bond() const noexcept { return input() - slip - rolling - strain - kinetic; }
};

/// What the integrator tallies beside the laws' ledger, J, in double (World::energy reads them).
struct Tallies {
  double gravity = 0;             ///< work of the body force
  double local = 0;               ///< work of the local damping
  double dashpot = 0;             ///< the dashpots' work to the full-step velocity
  double initial = 0;             ///< stored + kinetic energy when the tallies started
  double kinetic_correction = 0;  ///< the leapfrog's term of the kinetic energy, of the last step
  bool started = false;           ///< reset_energy has run

  /// Hands the members to a checkpoint's archive, in a fixed order (World::checkpoint).
  template <class Self, class Archive>
  static void members(Self& s, Archive& a) {
    a(s.gravity)(s.local)(s.dashpot)(s.initial)(s.kinetic_correction)(s.started);
  }
};

}  // namespace dem2d
