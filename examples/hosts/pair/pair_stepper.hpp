/// @brief A two-disk centred-difference (velocity-Verlet) stepper for the stability tests and the
/// run-time-against-error sweeps (docs/stability.md).
#pragma once

#include <cmath>

#include "microcontact/microcontact.hpp"

namespace stability {

/// Two disks and one contact law, advanced by kick-drift-kick velocity Verlet: the scheme whose
/// stability limit microcontact::critical_time_step bounds (dt < 2 / omega_max). Positions and
/// velocities are synchronous after each step; the law sees mid-step velocities, as
/// microcontact::disk_disk expects. A bonded contact is always updated (it carries tension);
/// an unbonded one only while the disks overlap, and its springs reset when they part.
template <class Law, class Ledger = microcontact::EnergyLedger<typename Law::Scalar>>
class PairStepper {
 public:
  using T = typename Law::Scalar;
  using Disk = microcontact::Disk<T>;

  /// `bonded`: install the bond in the configuration given (zero force at the current overlap
  /// only if it is zero: the normal force is K_n times the total overlap, Eq. 1).
  PairStepper(const Law& law, const Disk& a, const Disk& b, T dt, T rnb, bool bonded)
      : law_(law), a_(a), b_(b), step_{dt, rnb} {
    if (bonded) law_.install_bond(state_);
    evaluate(T(0));
  }

  /// One step of length dt.
  void step() {
    const T half = T(0.5) * step_.dt;
    kick(half);
    a_.position += step_.dt * a_.velocity;
    b_.position += step_.dt * b_.velocity;
    evaluate(step_.dt);
    kick(half);
    time_ += step_.dt;
  }

  /// Kinetic energy of both disks (translation and spin), J.
  T kinetic_energy() const noexcept { return kinetic(a_) + kinetic(b_); }
  /// Kinetic + stored + dissipated energy: constant up to the scheme's error, J.
  T total_energy() const noexcept { return kinetic_energy() + law_.stored_energy(state_) + ledger_.total(); }

  T overlap() const noexcept { return a_.radius + b_.radius - (b_.position - a_.position).norm(); }
  /// Relative normal velocity, positive when the disks approach, m/s.
  T approach_velocity() const noexcept {
    const microcontact::Vector2<T> n = (b_.position - a_.position).normalized();
    return (a_.velocity - b_.velocity).dot(n);
  }
  T time() const noexcept { return time_; }
  T dt() const noexcept { return step_.dt; }
  const Disk& a() const noexcept { return a_; }
  const Disk& b() const noexcept { return b_; }
  const typename Law::State& state() const noexcept { return state_; }
  const Ledger& ledger() const noexcept { return ledger_; }
  const microcontact::Response<T>& response() const noexcept { return response_; }

  static T inertia(const Disk& d) noexcept { return T(0.5) * d.mass * d.radius * d.radius; }

 private:
  static T kinetic(const Disk& d) noexcept {
    return T(0.5) * d.mass * d.velocity.squaredNorm() + T(0.5) * inertia(d) * d.spin * d.spin;
  }

  void kick(T h) {
    a_.velocity += (h / a_.mass) * load_.force_i;
    b_.velocity -= (h / b_.mass) * load_.force_i;
    a_.spin += h / inertia(a_) * load_.torque_i;
    b_.spin += h / inertia(b_) * load_.torque_j;
  }

  /// Forces at the new positions from the increment over the last step (`dt` = 0: none).
  void evaluate(T dt) {
    const microcontact::ContactGeometry<T> g = microcontact::disk_disk(a_, b_, dt);
    if (Law::bonded(state_) || g.increment.overlap > T(0)) {
      response_ = law_.update(state_, g.increment, step_, ledger_);
    } else {
      state_ = typename Law::State{};  // parted: the springs of an unbonded contact reset
      response_ = {};
    }
    load_ = microcontact::pair_load(g, response_);
  }

  Law law_;
  Disk a_;
  Disk b_;
  microcontact::StepContext<T> step_;
  typename Law::State state_{};
  Ledger ledger_{};
  microcontact::Response<T> response_{};
  microcontact::PairLoad<T> load_{};
  T time_ = T(0);
};

}  // namespace stability
