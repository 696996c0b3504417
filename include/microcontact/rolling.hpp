/// @brief Rolling parts: none, plastic (unbonded), Eq. 11 simplified and Eq. 9 nonlinear (docs/laws/rolling.md).
#pragma once

#include <algorithm>
#include <cmath>

#include "microcontact/absent_spring.hpp"
#include "microcontact/bond_strength.hpp"
#include "microcontact/coupling.hpp"
#include "microcontact/elastic_plastic.hpp"
#include "microcontact/error.hpp"
#include "microcontact/increment.hpp"
#include "microcontact/parameters.hpp"

namespace microcontact {

namespace parameters {
inline constexpr ParameterDeclaration width{
    "width", "B", "m", 4e-4, Range::positive, "contact (bond) width (Eqs. 3-11)"};
inline constexpr ParameterDeclaration residual{
    "residual",
    "r",
    "1",
    1e-4,
    Range::open_unit,
    "share of M_0 at which Eq. 9's softening bond breaks (Eq. 10 reaches 0.7 %)"};
}  // namespace parameters

/// No rolling resistance: no moment, no state (absent_spring.hpp).
template <class T>
using NoRolling = AbsentSpring<T, Slot::rolling>;

/// The unbonded rolling law (Eqs. 3-4 and 8): incremental spring M += K_r dtheta with
/// K_r = K_n B^2 / 12, K_n the normal part's stiffness of this step, limited to
/// |M| <= max(F_n, 0) B / 6; unloading elastic.
template <class T>
class PlasticRolling {
 public:
  using Scalar = T;
  static constexpr bool present = true;
  static constexpr bool bonded = false;
  static constexpr const char* name = "plastic";
  static constexpr ParameterList reads{parameters::width};
  struct State {
    T m = T(0);  ///< rolling moment, N m (the sign of theta under elastic loading)
  };

  explicit PlasticRolling(const Parameters<T>& p)
      : width_squared_over_12_(p[parameters::width] * p[parameters::width] / T(12)),
        twelve_over_width_squared_(T(12) / (p[parameters::width] * p[parameters::width])),
        sixth_width_(p[parameters::width] / T(6)) {
    require_derived("width", p[parameters::width], width_squared_over_12_, "B^2 / 12");
    require_derived("width", p[parameters::width], twelve_over_width_squared_, "12 / B^2");
  }

  T trial(State& s, const Increment<T>& in, const Coupling<T>& c, T& damage) const noexcept {
    damage = T(0);
    return s.m + stiffness(s, c) * in.d_rotation;
  }
  /// Eq. 8 limit M_0^r = max(F_n, 0) B / 6.
  T limit(const Coupling<T>& c) const noexcept { return sixth_width_ * c.fn_compressive; }
  /// The roller's return map.
  T return_map(const State& s, T trial, const Coupling<T>& c, T& dissipated) const noexcept {
    return elastic_plastic(s.m, trial, limit(c), compliance(c), dissipated);
  }
  static constexpr bool breaks(const State&, T, const Coupling<T>&) noexcept { return false; }
  static void store(State& s, T m) noexcept { s.m = m; }
  static T force(const State& s) noexcept { return s.m; }
  /// K_r = K_n B^2 / 12 (Eq. 4), N m / rad.
  T stiffness(const State&, const Coupling<T>& c) const noexcept { return c.kn * width_squared_over_12_; }
  T energy(const State& s, const Coupling<T>& c) const noexcept { return T(0.5) * s.m * s.m * compliance(c); }
  /// Swapping i and j reverses theta = theta_i - theta_j, and so the moment.
  static void mirror(State& s) noexcept { s.m = -s.m; }

 protected:
  T compliance(const Coupling<T>& c) const noexcept { return c.kn_inverse * twelve_over_width_squared_; }
  T width_squared_over_12_;      ///< B^2 / 12, m^2
  T twelve_over_width_squared_;  ///< 12 / B^2, 1/m^2
  T sixth_width_;                ///< B / 6, m
};

/// Jiang's bonded law as simplified by An et al. (2018), Eq. 11: elastic K_r theta
/// until |M| strictly exceeds (sqrt(3) R_nb + F_n) B / 6 (Eq. 10 gives the sqrt(3));
/// then the bond breaks (rolling failure) and the law is PlasticRolling.
template <class T>
class SimplifiedRolling : public PlasticRolling<T> {
 public:
  static constexpr bool bonded = true;
  static constexpr const char* name = "simplified";
  static constexpr ParameterList reads{parameters::width, parameters::rnb};
  using PlasticRolling<T>::PlasticRolling;
  using State = typename PlasticRolling<T>::State;

  /// Eq. 11: theta >= theta_0' = 2 (sqrt(3) R_nb + F_n) / (K_n B), as a moment.
  bool breaks(const State&, T m, const Coupling<T>& c) const noexcept {
    return std::abs(m) > this->sixth_width_ * (sqrt3 * c.rnb + c.fn);
  }

 private:
  static constexpr T sqrt3 = T(1.7320508075688772935);
};

namespace detail {
/// A bonded rolling spring that damages, the common form of Eq. 9's law and the softening rolling
/// bond: M = K_r theta while theta_max = max |theta| <= `Law::peak_rotation`, then the law's envelope
/// with secant unloading and reloading, M = envelope(theta_max) theta / theta_max (the paper gives no
/// unloading rule; damage, as a cohesive law's). Unbonded: PlasticRolling's spring.
template <class T, class Law>
class DamagedRolling : public PlasticRolling<T> {
  using Plastic = PlasticRolling<T>;

 public:
  static constexpr bool bonded = true;
  struct State : Plastic::State {
    T theta = T(0);      ///< relative rotation since the bond was installed, rad
    T theta_max = T(0);  ///< largest |theta| reached (damage), rad
  };
  explicit DamagedRolling(const Parameters<T>& p) : Plastic(p), two_over_width_(T(2) / p[parameters::width]) {}

  /// Bonded: the envelope with secant unloading; `damage` is the discrete 1/2 (M dtheta - theta dM):
  /// zero on the elastic and secant branches, positive on softening, negative when a rise of F_n, K_n
  /// or R_nb lifts the envelope at fixed rotation.
  T trial(State& s, const Increment<T>& in, const Coupling<T>& c, T& damage) const noexcept {
    if (!c.bonded) return Plastic::trial(s, in, c, damage);
    const T theta_old = rotation(s, c);
    const T theta = theta_old + in.d_rotation;
    const T a = std::abs(theta);
    const T theta_max = std::max({s.theta_max, std::abs(theta_old), a});
    const T t0 = law().peak_rotation(c);
    T m;
    // t0 < 0 means a tension beyond the bond's strength: the tension criterion breaks the bond in
    // this step; take the elastic trial rather than the secant 0/0 of the envelope at theta_max = 0.
    if (theta_max <= t0 || t0 < T(0)) {
      m = this->stiffness(s, c) * theta;
    } else {
      m = std::copysign(law().envelope(theta_max, c) * (a / theta_max), theta);
    }
    damage = T(0.5) * (s.m * theta - m * theta_old);
    s.theta = theta;
    s.theta_max = theta_max;
    return m;
  }
  /// Secant energy 1/2 M theta while bonded (equal to 1/2 M^2 / K_r on the elastic branch).
  T energy(const State& s, const Coupling<T>& c) const noexcept {
    return c.bonded ? T(0.5) * s.m * rotation(s, c) : Plastic::energy(s, c);
  }
  static void mirror(State& s) noexcept {
    s.m = -s.m;
    s.theta = -s.theta;
  }

 protected:
  T two_over_width_;  ///< 2 / B, 1/m: the peak rotations of Eqs. 9 and 11 are 2 (...) / (K_n B)

 private:
  const Law& law() const noexcept { return static_cast<const Law&>(*this); }
  /// theta; on a bond installed where the contact already carries a moment M (the consolidation
  /// before bonding: theta and theta_max are still 0), the rotation of the elastic branch that carries
  /// it, M / K_r (Eq. 4), so that the bond keeps the moment and its stored energy.
  T rotation(const State& s, const Coupling<T>& c) const noexcept {
    if (s.theta == T(0) && s.theta_max == T(0) && s.m != T(0)) return s.m / this->stiffness(s, c);
    return s.theta;
  }
};
}  // namespace detail

/// The full nonlinear law of Eq. 9. Loading follows Eq. 9 exactly:
///   M = K_r theta                                  for |theta| <  theta_0,
///   M = (M_0 - M_0^r) (theta_0 / theta)^2 + M_0^r  for |theta| >= theta_0,
/// M_0 = B (R_nb + F_n) / 6, theta_0 = 2 (R_nb + F_n) / (K_n B), M_0^r = max(F_n, 0) B / 6.
/// Unloading (the paper gives none): secant, as detail::DamagedRolling. Softening dissipates into the
/// bond ledger. The bond breaks (rolling failure) when its share (theta_0 / theta_max)^2 falls to
/// `residual`; from then on the law is PlasticRolling. The envelope follows F_n, K_n and R_nb: when
/// they rise at fixed rotation the spring gains energy no rolling work paid for (EnergyLedger::exchange).
template <class T>
class NonlinearRolling : public detail::DamagedRolling<T, NonlinearRolling<T>> {
  using Damaged = detail::DamagedRolling<T, NonlinearRolling<T>>;

 public:
  static constexpr const char* name = "nonlinear";
  static constexpr ParameterList reads{parameters::width, parameters::rnb, parameters::residual};
  using State = typename Damaged::State;

  explicit NonlinearRolling(const Parameters<T>& p) : Damaged(p), sqrt_residual_(std::sqrt(p[parameters::residual])) {}

  /// theta_0 of Eq. 9, rad.
  T theta0(const Coupling<T>& c) const noexcept { return this->two_over_width_ * (c.rnb + c.fn) * c.kn_inverse; }
  T peak_rotation(const Coupling<T>& c) const noexcept { return theta0(c); }

  /// Eq. 9 envelope at |theta| = a.
  T envelope(T a, const Coupling<T>& c) const noexcept {
    const T t0 = theta0(c);
    if (a <= t0) return c.kn * this->width_squared_over_12_ * a;
    const T m0 = this->sixth_width_ * (c.rnb + c.fn);
    const T ratio = t0 / a;
    return (m0 - this->limit(c)) * ratio * ratio + this->limit(c);
  }
  bool breaks(const State& s, T, const Coupling<T>& c) const noexcept {
    return s.theta_max * sqrt_residual_ > theta0(c);
  }

 private:
  T sqrt_residual_;
};

}  // namespace microcontact
