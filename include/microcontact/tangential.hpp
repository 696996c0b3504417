/// @brief Tangential parts: none, Coulomb, and bonded, Eq. 2 (docs/laws/tangential.md).
#pragma once

#include <cmath>

#include "microcontact/absent_spring.hpp"
#include "microcontact/coupling.hpp"
#include "microcontact/elastic_plastic.hpp"
#include "microcontact/error.hpp"
#include "microcontact/increment.hpp"
#include "microcontact/parameters.hpp"

namespace microcontact {

namespace parameters {
inline constexpr ParameterDeclaration ks{"ks", "K_s", "N/m", 6.2e8, Range::positive, "tangential stiffness (Eq. 2)"};
inline constexpr ParameterDeclaration mu{
    "mu", "mu", "1", 0.3, Range::non_negative, "friction coefficient (Eq. 2's slider)"};
inline constexpr ParameterDeclaration rtb{
    "rtb", "R_tb", "N", 1e4, Range::non_negative, "tangential bond strength (Eq. 2)"};
}  // namespace parameters

/// Frictionless: no tangential force, no state (absent_spring.hpp).
template <class T>
using NoTangential = AbsentSpring<T, Slot::tangential>;

/// Incremental spring F_s += K_s du_s (Eq. 2) with the Coulomb slider
/// |F_s| <= mu max(F_n, 0): elastic-perfectly-plastic.
template <class T>
class CoulombTangential {
 public:
  using Scalar = T;
  static constexpr bool present = true;
  static constexpr bool bonded = false;
  static constexpr bool constant_stiffness = true;
  static constexpr const char* name = "coulomb";
  static constexpr ParameterList reads{parameters::ks, parameters::mu};
  struct State {
    T fs = T(0);  ///< tangential spring force, N (the sign of u_s under elastic loading)
  };

  explicit CoulombTangential(const Parameters<T>& p)
      : ks_(p[parameters::ks]), inverse_ks_(T(1) / ks_), mu_(p[parameters::mu]) {
    require_derived("ks", ks_, inverse_ks_, "1 / K_s");
  }

  T trial(State& s, const Increment<T>& in, const Coupling<T>&, T& damage) const noexcept {
    damage = T(0);
    return s.fs + ks_ * in.d_shear;
  }
  /// The Coulomb limit mu max(F_n, 0) of the normal spring force of this step.
  T limit(const Coupling<T>& c) const noexcept { return mu_ * c.fn_compressive; }
  /// The slider's return map.
  T return_map(const State& s, T trial, const Coupling<T>& c, T& dissipated) const noexcept {
    return elastic_plastic(s.fs, trial, limit(c), inverse_ks_, dissipated);
  }
  static constexpr bool breaks(const State&, T, const Coupling<T>&) noexcept { return false; }
  static void store(State& s, T fs) noexcept { s.fs = fs; }
  static T force(const State& s) noexcept { return s.fs; }
  T stiffness(const State&, const Coupling<T>&) const noexcept { return ks_; }
  T energy(const State& s, const Coupling<T>&) const noexcept { return T(0.5) * s.fs * s.fs * inverse_ks_; }
  /// Swapping i and j turns both n and t by 180 degrees: F_s in the contact frame is unchanged.
  static void mirror(State&) noexcept {}

 private:
  T ks_;
  T inverse_ks_;
  T mu_;
};

/// Eq. 2 with a bond: F_s = K_s u_s while |F_s| <= R_tb; strictly beyond it the
/// bond breaks (shear failure) and F_s drops to the Coulomb limit.
template <class T>
class BondedTangential : public CoulombTangential<T> {
 public:
  static constexpr bool bonded = true;
  static constexpr const char* name = "bonded";
  static constexpr ParameterList reads = CoulombTangential<T>::reads | ParameterList{parameters::rtb};
  explicit BondedTangential(const Parameters<T>& p) : CoulombTangential<T>(p), rtb_(p[parameters::rtb]) {}
  bool breaks(const typename CoulombTangential<T>::State&, T fs, const Coupling<T>&) const noexcept {
    return std::abs(fs) > rtb_;
  }

 private:
  T rtb_;
};

}  // namespace microcontact
