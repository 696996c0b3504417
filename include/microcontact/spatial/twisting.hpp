/// @brief Twisting parts on the contact disc: none, plastic and bonded (docs/laws/spatial.md).
#pragma once

#include <cmath>

#include "microcontact/elastic_plastic.hpp"
#include "microcontact/parameters.hpp"
#include "microcontact/spatial/absent_part.hpp"
#include "microcontact/spatial/coupling.hpp"
#include "microcontact/spatial/disc.hpp"
#include "microcontact/spatial/increment.hpp"
#include "microcontact/spatial/tangential.hpp"
#include "microcontact/tangential.hpp"

namespace microcontact::spatial {

/// No twisting resistance.
template <class T>
using NoTwisting = AbsentPart<T, T, Slot::twisting>;

/// The unbonded twisting law on a disc of radius R: incremental spring M_t <- M_t + K_t dtheta_t about n,
/// K_t = K_s R^2 / 2 = k_s J with K_s the tangential part's stiffness, limited to
/// |M_t| <= (2/3) mu max(F_n, 0) R (full sliding of a uniform pressure over the disc). A signed scalar
/// about n: it needs no carrying into a new frame.
template <class T>
class PlasticTwisting {
 public:
  using Scalar = T;
  static constexpr bool present = true;
  static constexpr bool bonded = false;
  static constexpr const char* name = "plastic";
  static constexpr ParameterList reads{parameters::bond_radius, parameters::mu};
  struct State {
    T mt = T(0);  ///< twisting moment about n, N m
  };

  explicit PlasticTwisting(const Parameters<T>& p)
      : disc_(p), friction_arm_(T(2) / T(3) * p[parameters::mu] * disc_.radius) {}

  T trial(State& s, const Increment<T>& in, const Coupling<T>& c, T& damage) const noexcept {
    damage = T(0);
    return s.mt + stiffness(s, c) * in.d_twist;
  }
  /// M_t* = (2/3) mu max(F_n, 0) R.
  T limit(const Coupling<T>& c) const noexcept { return friction_arm_ * c.fn_compressive; }
  T return_map(const State& s, T trial, const Coupling<T>& c, T& dissipated) const noexcept {
    return microcontact::elastic_plastic(s.mt, trial, limit(c), compliance(c), dissipated);
  }
  static constexpr bool breaks(const State&, T, const Coupling<T>&) noexcept { return false; }
  static void store(State& s, T mt) noexcept { s.mt = mt; }
  static T force(const State& s) noexcept { return s.mt; }
  /// K_t = K_s R^2 / 2, N m / rad.
  T stiffness(const State&, const Coupling<T>& c) const noexcept { return c.ks * disc_.twisting_factor; }
  T energy(const State& s, const Coupling<T>& c) const noexcept { return T(0.5) * s.mt * s.mt * compliance(c); }
  /// The unbonded twisting moment is friction: it takes no share of the bond's edge shear.
  static constexpr T bond_shear(T) noexcept { return T(0); }
  /// Swapping i and j reverses both omega_i - omega_j and n: the twist about n, and M_t, are unchanged.
  static void mirror(State&) noexcept {}

 protected:
  T compliance(const Coupling<T>& c) const noexcept { return c.ks_inverse * disc_.inverse_twisting_factor; }
  Disc<T> disc_;
  T friction_arm_;  ///< (2/3) mu R, m
};

/// Twisting with a bond: elastic K_t theta_t while the bond disc's edge shear criterion
/// |F_s| + sqrt(2) |M_t| / R <= R_tb holds (the shear share from a bonded tangential part, 0 without
/// one); strictly beyond it the bond breaks (twisting failure when the twisting share is the larger)
/// and the law is PlasticTwisting. Alone, it breaks at |M_t| = sqrt(2) R_tb R / 2: the edge stress's
/// peak R_tb R / 2 times Eq. 10's sqrt(2) of a shrinking disc (docs/laws/spatial.md).
template <class T>
class BondedTwisting : public PlasticTwisting<T> {
 public:
  static constexpr bool bonded = true;
  static constexpr const char* name = "bonded";
  static constexpr ParameterList reads = PlasticTwisting<T>::reads | ParameterList{parameters::rtb};
  using State = typename PlasticTwisting<T>::State;
  explicit BondedTwisting(const Parameters<T>& p)
      : PlasticTwisting<T>(p), rtb_(p[parameters::rtb]), sqrt2_over_radius_(sqrt2 / this->disc_.radius) {}

  /// The twisting share of the edge shear stress as a force, sqrt(2) |M_t| / R, N.
  T bond_shear(T mt) const noexcept { return sqrt2_over_radius_ * std::abs(mt); }
  bool breaks(const State&, T mt, const Coupling<T>& c) const noexcept {
    return detail::edge_shear_breaks(bond_shear(mt), c.shear_bond, rtb_, false);
  }

 private:
  static constexpr T sqrt2 = T(1.4142135623730950488);
  T rtb_;
  T sqrt2_over_radius_;  ///< sqrt(2) / R, 1/m
};

}  // namespace microcontact::spatial
