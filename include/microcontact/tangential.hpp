/// @brief Tangential parts: none, Coulomb, and bonded, Eq. 2 (docs/laws/tangential.md).
#pragma once

#include <cmath>

#include "microcontact/elastic_plastic.hpp"
#include "microcontact/error.hpp"
#include "microcontact/parameters.hpp"

namespace microcontact {

/// Frictionless: no tangential force, no state.
template <class T>
class NoTangential {
 public:
  static constexpr bool present = false;
  static constexpr bool bonded = false;
  struct State {};

  explicit NoTangential(const Parameters<T>&) noexcept {}
  static constexpr T trial(const State&, T) noexcept { return T(0); }
  static constexpr bool breaks(T) noexcept { return false; }
  static constexpr T slide(const State&, T, T, T& dissipated) noexcept {
    dissipated = T(0);
    return T(0);
  }
  static void store(State&, T) noexcept {}
  static constexpr T force(const State&) noexcept { return T(0); }
  static constexpr T energy(const State&) noexcept { return T(0); }
};

/// Incremental spring F_s += K_s du_s (Eq. 2) with the Coulomb slider
/// |F_s| <= mu max(F_n, 0): elastic-perfectly-plastic.
template <class T>
class CoulombTangential {
 public:
  static constexpr bool present = true;
  static constexpr bool bonded = false;
  struct State {
    T fs = T(0);  ///< tangential spring force, N (the sign of u_s under elastic loading)
  };

  explicit CoulombTangential(const Parameters<T>& p) : ks_(p.ks), inverse_ks_(T(1) / p.ks), mu_(p.mu) {
    detail::require_positive("ks", p.ks);
    detail::require_non_negative("mu", p.mu);
  }

  T stiffness() const noexcept { return ks_; }
  T friction() const noexcept { return mu_; }
  T trial(const State& s, T d_shear) const noexcept { return s.fs + ks_ * d_shear; }
  static constexpr bool breaks(T) noexcept { return false; }
  /// Coulomb return map; `fn` is the (non-negative) normal spring force.
  T slide(const State& s, T trial, T fn, T& dissipated) const noexcept {
    return detail::elastic_plastic(s.fs, trial, mu_ * fn, inverse_ks_, dissipated);
  }
  static void store(State& s, T fs) noexcept { s.fs = fs; }
  static T force(const State& s) noexcept { return s.fs; }
  T energy(const State& s) const noexcept { return T(0.5) * s.fs * s.fs * inverse_ks_; }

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
  explicit BondedTangential(const Parameters<T>& p) : CoulombTangential<T>(p), strength_(p.shear_strength) {
    detail::require_non_negative("shear_strength", p.shear_strength);
  }
  T strength() const noexcept { return strength_; }
  bool breaks(T fs) const noexcept { return std::abs(fs) > strength_; }

 private:
  T strength_;
};

}  // namespace microcontact
