/// @brief 3D rolling (bending) parts on the contact disc: none, plastic, simplified bonded and nonlinear bonded
/// (docs/laws/spatial.md).
#pragma once

#include <algorithm>
#include <cmath>

#include "microcontact/bond_strength.hpp"
#include "microcontact/parameters.hpp"
#include "microcontact/rolling.hpp"
#include "microcontact/spatial/absent_part.hpp"
#include "microcontact/spatial/coupling.hpp"
#include "microcontact/spatial/disc.hpp"
#include "microcontact/spatial/elastic_plastic.hpp"
#include "microcontact/spatial/frame.hpp"
#include "microcontact/spatial/increment.hpp"
#include "microcontact/spatial/vector.hpp"

namespace microcontact::spatial {

/// No rolling resistance.
template <class T>
using NoRolling = AbsentPart<T, Vector3<T>, Slot::rolling>;

/// The unbonded rolling law on a disc of radius R (the 3D Eqs. 3-4 and 8): incremental vector spring
/// M_b <- carried M_b + K_r dtheta_b with K_r = K_n R^2 / 4 = k_n I, K_n the normal part's stiffness of
/// this step, limited to |M_b| <= max(F_n, 0) R / 4 (the lift-off moment of a linear edge pressure).
template <class T>
class PlasticRolling {
 public:
  using Scalar = T;
  static constexpr bool present = true;
  static constexpr bool bonded = false;
  static constexpr const char* name = "plastic";
  static constexpr ParameterList reads{parameters::bond_radius};
  struct State {
    Stored3<T> m;  ///< rolling (bending) moment, N m
  };

  explicit PlasticRolling(const Parameters<T>& p) : disc_(p), quarter_radius_(disc_.radius / T(4)) {}

  Vector3<T> trial(State& s, const Increment<T>& in, const Coupling<T>& c, T& damage) const noexcept {
    damage = T(0);
    return carry_stored(s.m, c.frame) + stiffness(s, c) * in.d_bending;
  }
  /// M_r* = max(F_n, 0) R / 4, reached at the rotation F_n / (K_n R).
  T limit(const Coupling<T>& c) const noexcept { return quarter_radius_ * c.fn_compressive; }
  Vector3<T> return_map(const State& s, const Vector3<T>& trial, const Coupling<T>& c, T& dissipated) const noexcept {
    return elastic_plastic(s.m.vector(), trial, limit(c), compliance(c), dissipated);
  }
  static constexpr bool breaks(const State&, const Vector3<T>&, const Coupling<T>&) noexcept { return false; }
  static void store(State& s, const Vector3<T>& m) noexcept { s.m = Stored3<T>::of(m); }
  static Vector3<T> force(const State& s) noexcept { return s.m.vector(); }
  /// K_r = K_n R^2 / 4, N m / rad.
  T stiffness(const State&, const Coupling<T>& c) const noexcept { return c.kn * disc_.bending_factor; }
  T energy(const State& s, const Coupling<T>& c) const noexcept {
    return T(0.5) * s.m.vector().squaredNorm() * compliance(c);
  }
  /// Swapping i and j reverses the relative rotation, and so M_b.
  static void mirror(State& s) noexcept { s.m = Stored3<T>::of(-s.m.vector()); }

 protected:
  T compliance(const Coupling<T>& c) const noexcept { return c.kn_inverse * disc_.inverse_bending_factor; }
  Disc<T> disc_;
  T quarter_radius_;  ///< R / 4, m
};

/// The bonded rolling law on the disc, the 3D Eq. 11: elastic K_r theta_b until |M_b| strictly exceeds
/// (sqrt(2) R_nb + F_n) R / 4; then the bond breaks (rolling failure) and the law is PlasticRolling.
/// The sqrt(2) is Eq. 10's energy argument for a disc, whose softening branch falls as (theta_0/theta)^3
/// (docs/laws/spatial.md), where the strip's falls as (theta_0/theta)^2 and gives sqrt(3).
template <class T>
class SimplifiedRolling : public PlasticRolling<T> {
 public:
  static constexpr bool bonded = true;
  static constexpr const char* name = "simplified";
  static constexpr ParameterList reads{parameters::bond_radius, parameters::rnb};
  using PlasticRolling<T>::PlasticRolling;
  using State = typename PlasticRolling<T>::State;

  bool breaks(const State&, const Vector3<T>& m, const Coupling<T>& c) const noexcept {
    return m.norm() > this->quarter_radius_ * (sqrt2 * c.rnb + c.fn);
  }

 private:
  static constexpr T sqrt2 = T(1.4142135623730950488);
};

/// The 3D Eq. 9 on the disc. Loading follows
///   M = K_r theta                                  for |theta| <  theta_0,
///   M = (M_0 - M_0^r) (theta_0 / theta)^3 + M_0^r  for |theta| >= theta_0,
/// M_0 = (R_nb + F_n) R / 4, theta_0 = (R_nb + F_n) / (K_n R), M_0^r = max(F_n, 0) R / 4: the cube of a disc
/// whose bonded radius shrinks as theta_0 / theta (docs/laws/spatial.md). Unloading and reloading are
/// secant on the magnitude of the bending vector theta_b (stored and carried with M_b),
/// M_b = envelope(theta_max) theta_b / theta_max, as the planar detail::DamagedRolling. Softening dissipates
/// into the bond ledger (rolling), an envelope lifted by F_n, K_n or R_nb at fixed rotation into `exchange`.
/// The bond breaks (rolling failure) when its share (theta_0 / theta_max)^3 falls to `residual`; from then
/// on the law is PlasticRolling.
template <class T>
class NonlinearRolling : public PlasticRolling<T> {
  using Plastic = PlasticRolling<T>;

 public:
  static constexpr bool bonded = true;
  static constexpr const char* name = "nonlinear";
  static constexpr ParameterList reads{parameters::bond_radius, parameters::rnb, parameters::residual};
  struct State : Plastic::State {
    Stored3<T> theta;    ///< bending rotation since the bond was installed, rad (carried as M_b)
    T theta_max = T(0);  ///< largest |theta| reached (damage), rad
  };

  explicit NonlinearRolling(const Parameters<T>& p)
      : Plastic(p), inverse_radius_(T(1) / this->disc_.radius), cbrt_residual_(std::cbrt(p[parameters::residual])) {}

  /// theta_0 = (R_nb + F_n) / (K_n R), rad.
  T theta0(const Coupling<T>& c) const noexcept { return (c.rnb + c.fn) * c.kn_inverse * inverse_radius_; }

  /// The envelope at |theta| = a, N m.
  T envelope(T a, const Coupling<T>& c) const noexcept {
    const T t0 = theta0(c);
    if (a <= t0) return this->stiffness(State{}, c) * a;
    const T ratio = t0 / a;
    return (this->quarter_radius_ * (c.rnb + c.fn) - this->limit(c)) * ratio * ratio * ratio + this->limit(c);
  }

  /// Bonded: the envelope with secant unloading; `damage` is the discrete 1/2 (M_old . theta - M . theta_old),
  /// zero on the elastic and secant branches. Unbonded: PlasticRolling's spring.
  Vector3<T> trial(State& s, const Increment<T>& in, const Coupling<T>& c, T& damage) const noexcept {
    if (!c.bonded) return Plastic::trial(s, in, c, damage);
    const Vector3<T> m_old = carry_stored(s.m, c.frame);
    carry_stored(s.theta, c.frame);
    const Vector3<T> theta_old = rotation(s, c);
    const Vector3<T> theta = theta_old + in.d_bending;
    const T theta_max = std::max({s.theta_max, theta_old.norm(), theta.norm()});
    const T t0 = theta0(c);
    // t0 < 0: a tension beyond the bond's strength, which breaks the bond in this step; the elastic trial
    // rather than the envelope's 0/0 at theta_max = 0.
    const Vector3<T> m = theta_max <= t0 || t0 < T(0) ? Vector3<T>(this->stiffness(s, c) * theta)
                                                      : Vector3<T>(envelope(theta_max, c) / theta_max * theta);
    damage = T(0.5) * (m_old.dot(theta) - m.dot(theta_old));
    s.theta = Stored3<T>::of(theta);
    s.theta_max = theta_max;
    return m;
  }
  bool breaks(const State& s, const Vector3<T>&, const Coupling<T>& c) const noexcept {
    return s.theta_max * cbrt_residual_ > theta0(c);
  }
  /// Secant energy 1/2 M_b . theta_b while bonded (1/2 |M_b|^2 / K_r on the elastic branch).
  T energy(const State& s, const Coupling<T>& c) const noexcept {
    return c.bonded ? T(0.5) * s.m.vector().dot(rotation(s, c)) : Plastic::energy(s, c);
  }
  static void mirror(State& s) noexcept {
    s.m = Stored3<T>::of(-s.m.vector());
    s.theta = Stored3<T>::of(-s.theta.vector());
  }

 private:
  /// theta_b; on a bond installed where the contact already carries a moment (theta and theta_max still 0),
  /// the elastic rotation M_b / K_r (Eq. 4) that carries it, so that the bond keeps the moment and its energy.
  Vector3<T> rotation(const State& s, const Coupling<T>& c) const noexcept {
    const Vector3<T> m = s.m.vector();
    if (s.theta_max == T(0) && m.squaredNorm() != T(0)) return m / this->stiffness(s, c);  // theta_b is 0 too
    return s.theta.vector();
  }

  T inverse_radius_;  ///< 1 / R, 1/m
  T cbrt_residual_;   ///< residual^(1/3)
};

}  // namespace microcontact::spatial
