/// @brief 3D rolling (bending) parts on the contact disc: none, plastic and simplified bonded (docs/laws/spatial.md).
#pragma once

#include <cmath>

#include "microcontact/bond_strength.hpp"
#include "microcontact/parameters.hpp"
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
    return detail::elastic_plastic(s.m.vector(), trial, limit(c), compliance(c), dissipated);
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

}  // namespace microcontact::spatial
