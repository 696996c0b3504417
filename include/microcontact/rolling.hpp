/// @brief Rolling parts: none, plastic (unbonded), Eq. 11 simplified and Eq. 9 nonlinear (docs/laws/rolling.md).
#pragma once

#include <algorithm>
#include <cmath>

#include "microcontact/elastic_plastic.hpp"
#include "microcontact/error.hpp"
#include "microcontact/parameters.hpp"

namespace microcontact {

/// No rolling resistance: no moment, no state.
template <class T>
class NoRolling {
 public:
  static constexpr bool present = false;
  static constexpr bool bonded = false;
  struct State {};

  explicit NoRolling(const Parameters<T>&) noexcept {}
  static constexpr T stiffness() noexcept { return T(0); }
  static constexpr T trial(const State&, T) noexcept { return T(0); }
  static constexpr T roll(const State&, T, T, T& dissipated) noexcept {
    dissipated = T(0);
    return T(0);
  }
  static void store(State&, T) noexcept {}
  static constexpr T moment(const State&) noexcept { return T(0); }
  static constexpr T energy(const State&, bool) noexcept { return T(0); }
};

/// The unbonded rolling law (Eqs. 3-4 and 8): incremental spring M += K_r dtheta with
/// K_r = K_n B^2 / 12, limited to |M| <= max(F_n, 0) B / 6; unloading elastic.
template <class T>
class PlasticRolling {
 public:
  static constexpr bool present = true;
  static constexpr bool bonded = false;
  struct State {
    T m = T(0);  ///< rolling moment, N m (the sign of theta under elastic loading)
  };

  explicit PlasticRolling(const Parameters<T>& p)
      : kr_(p.kn * p.width * p.width / T(12)), inverse_kr_(T(1) / kr_), sixth_width_(p.width / T(6)) {
    detail::require_positive("kn", p.kn);
    detail::require_positive("width", p.width);
  }

  /// K_r = K_n B^2 / 12 (Eq. 4), N m / rad.
  T stiffness() const noexcept { return kr_; }
  // The spring and its roller, for any state that holds the moment `m` (NonlinearRolling's too).
  template <class S>
  T trial(const S& s, T d_rotation) const noexcept {
    return s.m + kr_ * d_rotation;
  }
  /// Eq. 8 limit M_0^r = F_n B / 6; `fn` is the (non-negative) normal spring force.
  template <class S>
  T roll(const S& s, T trial, T fn, T& dissipated) const noexcept {
    return detail::elastic_plastic(s.m, trial, sixth_width_ * fn, inverse_kr_, dissipated);
  }
  template <class S>
  static void store(S& s, T m) noexcept {
    s.m = m;
  }
  template <class S>
  static T moment(const S& s) noexcept {
    return s.m;
  }
  T energy(const State& s, bool) const noexcept { return T(0.5) * s.m * s.m * inverse_kr_; }

 protected:
  T kr_;
  T inverse_kr_;
  T sixth_width_;  ///< B / 6, m
};

/// Jiang's bonded law as simplified by An et al. (2018), Eq. 11: elastic K_r theta
/// until |M| strictly exceeds (sqrt(3) R_nb + F_n) B / 6 (Eq. 10 gives the sqrt(3));
/// then the bond breaks (rolling failure) and the law is PlasticRolling.
template <class T>
class SimplifiedRolling : public PlasticRolling<T> {
 public:
  static constexpr bool bonded = true;
  using PlasticRolling<T>::PlasticRolling;
  using State = typename PlasticRolling<T>::State;

  T bonded_trial(State& s, T d_rotation, T, T, T& damage) const noexcept {
    damage = T(0);
    return this->trial(s, d_rotation);
  }
  /// Eq. 11: theta >= theta_0' = 2 (sqrt(3) R_nb + F_n) / (K_n B), as a moment.
  bool breaks(const State&, T m, T fn, T bond_strength) const noexcept {
    return std::abs(m) > this->sixth_width_ * (sqrt3 * bond_strength + fn);
  }

 private:
  static constexpr T sqrt3 = T(1.7320508075688772935);
};

/// The full nonlinear law of Eq. 9. Loading follows Eq. 9 exactly:
///   M = K_r theta                                  for |theta| <  theta_0,
///   M = (M_0 - M_0^r) (theta_0 / theta)^2 + M_0^r  for |theta| >= theta_0,
/// M_0 = B (R_nb + F_n) / 6, theta_0 = 2 (R_nb + F_n) / (K_n B), M_0^r = max(F_n, 0) B / 6.
/// Unloading (the paper gives none): damage with secant unloading, M = M(theta_max) theta / theta_max
/// once theta_max = max |theta| has passed theta_0. Softening dissipates into the bond ledger.
/// The bond breaks (rolling failure) when its share (theta_0 / theta_max)^2 falls to `residual`;
/// from then on the law is PlasticRolling. The envelope follows F_n and R_nb: when they rise at
/// fixed rotation the spring gains energy no rolling work paid for (EnergyLedger::exchange).
template <class T>
class NonlinearRolling : public PlasticRolling<T> {
 public:
  static constexpr bool bonded = true;
  struct State {
    T m = T(0);          ///< rolling moment, N m
    T theta = T(0);      ///< relative rotation since the bond was installed, rad
    T theta_max = T(0);  ///< largest |theta| reached (damage), rad
  };

  explicit NonlinearRolling(const Parameters<T>& p)
      : PlasticRolling<T>(p), two_over_kn_width_(T(2) / (p.kn * p.width)), sqrt_residual_(std::sqrt(p.residual)) {
    detail::require_open_unit("residual", p.residual);
  }

  /// theta_0 of Eq. 9, rad.
  T theta0(T fn, T bond_strength) const noexcept { return two_over_kn_width_ * (bond_strength + fn); }

  /// Eq. 9 envelope at |theta| = a (a >= theta_0 assumed on the softening branch).
  T envelope(T a, T fn, T bond_strength) const noexcept {
    const T t0 = theta0(fn, bond_strength);
    if (a <= t0) return this->kr_ * a;
    const T m0 = this->sixth_width_ * (bond_strength + fn);
    const T m0r = this->sixth_width_ * std::max(fn, T(0));
    const T ratio = t0 / a;
    return (m0 - m0r) * ratio * ratio + m0r;
  }

  T bonded_trial(State& s, T d_rotation, T fn, T bond_strength, T& damage) const noexcept {
    const T theta_old = s.theta;
    const T theta = theta_old + d_rotation;
    const T a = std::abs(theta);
    const T theta_max = std::max(s.theta_max, a);
    const T t0 = theta0(fn, bond_strength);
    T m;
    // t0 < 0 means F_n < -R_nb: the tension criterion breaks the bond in this step; take the
    // elastic trial rather than the secant 0/0 of the envelope at theta_max = 0.
    if (theta_max <= t0 || t0 < T(0)) {
      m = this->kr_ * theta;
    } else {
      m = std::copysign(envelope(theta_max, fn, bond_strength) * (a / theta_max), theta);
    }
    // Discrete 1/2 (M dtheta - theta dM): zero on the elastic and secant branches, positive on
    // softening; negative when a rise of F_n or R_nb lifts the envelope at fixed rotation.
    damage = T(0.5) * (s.m * theta - m * theta_old);
    s.theta = theta;
    s.theta_max = theta_max;
    return m;
  }
  bool breaks(const State& s, T, T fn, T bond_strength) const noexcept {
    return s.theta_max * sqrt_residual_ > theta0(fn, bond_strength);
  }

  /// Secant energy 1/2 M theta while bonded (equal to 1/2 M^2 / K_r on the elastic branch).
  T energy(const State& s, bool bond_intact) const noexcept {
    return bond_intact ? T(0.5) * s.m * s.theta : T(0.5) * s.m * s.m * this->inverse_kr_;
  }

 private:
  T two_over_kn_width_;
  T sqrt_residual_;
};

}  // namespace microcontact
