/// @brief A two-body centred-difference (velocity-Verlet) stepper, disks in 2D and spheres in 3D, for the
/// stability tests and the run-time-against-error sweeps (docs/stability.md).
#pragma once

#include <cmath>
#include <type_traits>

#include "pair_dimension.hpp"

namespace stability {

/// Body a, body b (a disk or sphere, or a wall) and one contact law, advanced by kick-drift-kick velocity
/// Verlet: the scheme whose stability limit critical_time_step bounds (dt < 2 / omega_max). Positions and
/// velocities (and spins: a scalar in 2D, a vector in 3D) are synchronous after each step; the law sees
/// mid-step velocities, as the kinematics expects. A bonded contact is always updated (it carries tension);
/// an unbonded one only while the bodies overlap, and its springs reset when they part. A wall moves at its
/// constant velocity; gravity (zero unless set) pulls the bodies, not the wall.
template <class Law, class Ledger = typename dimension_of<Law>::Ledger,
          class Partner = typename dimension_of<Law>::Body>
class PairStepper {
 public:
  using T = typename Law::Scalar;
  using Dimension = dimension_of<Law>;
  using Body = typename Dimension::Body;
  using Vector = typename Dimension::Vector;
  static constexpr bool wall = std::is_same_v<Partner, typename Dimension::Wall>;
  static_assert(wall || std::is_same_v<Partner, Body>, "body b is a body or a wall of the law's dimension");

  /// `bonded`: install the bond in the configuration given (zero force at the current overlap
  /// only if it is zero: the normal force is K_n times the total overlap, Eq. 1).
  PairStepper(const Law& law, const Body& a, const Partner& b, T dt, T rnb, bool bonded,
              const Vector& gravity = Vector::Zero())
      : law_(law), a_(a), b_(b), step_{dt, rnb}, gravity_(gravity) {
    if (bonded) law_.install_bond(state_);
    evaluate(T(0));
  }

  /// One step of length dt.
  void step() {
    const T half = T(0.5) * step_.dt;
    kick(half);
    a_.position += step_.dt * a_.velocity;
    if constexpr (wall) {
      b_.point += step_.dt * b_.velocity;
    } else {
      b_.position += step_.dt * b_.velocity;
    }
    evaluate(step_.dt);
    kick(half);
    time_ += step_.dt;
  }

  /// Kinetic energy of the bodies (translation and spin), J.
  T kinetic_energy() const noexcept {
    if constexpr (wall) {
      return kinetic(a_);
    } else {
      return kinetic(a_) + kinetic(b_);
    }
  }
  /// Potential energy in the gravity field, -m g . x summed over the bodies, J.
  T potential_energy() const noexcept {
    if constexpr (wall) {
      return -a_.mass * gravity_.dot(a_.position);
    } else {
      return -a_.mass * gravity_.dot(a_.position) - b_.mass * gravity_.dot(b_.position);
    }
  }
  /// Kinetic + potential + stored + dissipated energy: constant up to the scheme's error (a wall at rest), J.
  T total_energy() const noexcept {
    return kinetic_energy() + law_.stored_energy(state_) + ledger_.total() + potential_energy();
  }

  /// The contact's overlap and relative normal velocity (positive when the bodies approach) at the step's end.
  T overlap() const noexcept { return geometry(T(0)).increment.overlap; }
  T approach_velocity() const noexcept { return geometry(T(0)).increment.normal_velocity; }
  T time() const noexcept { return time_; }
  T dt() const noexcept { return step_.dt; }
  const Body& a() const noexcept { return a_; }
  const Partner& b() const noexcept { return b_; }
  const typename Law::State& state() const noexcept { return state_; }
  const Ledger& ledger() const noexcept { return ledger_; }
  const typename Dimension::Response& response() const noexcept { return response_; }

  static T inertia(const Body& d) noexcept { return Dimension::inertia(d); }

 private:
  static T kinetic(const Body& d) noexcept {
    return T(0.5) * d.mass * d.velocity.squaredNorm() + Dimension::spin_energy(d);
  }

  void kick(T h) {
    a_.velocity += (h / a_.mass) * load_.force_i;
    a_.spin += h / inertia(a_) * load_.torque_i;
    a_.velocity += h * gravity_;
    if constexpr (!wall) {
      b_.velocity -= (h / b_.mass) * load_.force_i;
      b_.spin += h / inertia(b_) * load_.torque_j;
      b_.velocity += h * gravity_;
    }
  }

  typename Dimension::Geometry geometry(T dt) const noexcept { return Dimension::contact(a_, b_, dt); }

  /// Forces at the new positions from the increment over the last step (`dt` = 0: none).
  void evaluate(T dt) {
    const typename Dimension::Geometry g = geometry(dt);
    if (Law::bonded(state_) || g.increment.overlap > T(0)) {
      response_ = law_.update(state_, g.increment, step_, ledger_);
    } else {
      state_ = typename Law::State{};  // parted: the springs of an unbonded contact reset
      response_ = {};
    }
    load_ = Dimension::load(g, response_);
  }

  Law law_;
  Body a_;
  Partner b_;
  microcontact::StepContext<T> step_;
  Vector gravity_;
  typename Law::State state_{};
  Ledger ledger_{};
  typename Dimension::Response response_{};
  typename Dimension::Load load_{};
  T time_ = T(0);
};

}  // namespace stability
