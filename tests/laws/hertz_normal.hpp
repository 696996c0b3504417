// A Hertz normal part written from docs/laws/parts.md alone: F_n = K_h u_n^(3/2), no tension,
// its stiffness dF_n/du_n = 3/2 K_h sqrt(u_n) grows with the overlap. It proves the contract:
// the rolling spring, Eq. 9's theta_0 and the dashpot must follow this stiffness.
#pragma once

#include <cmath>

#include "microcontact/coupling.hpp"
#include "microcontact/increment.hpp"
#include "microcontact/parameters.hpp"

namespace law_test {

/// K_h, a parameter of this part's own: declared here, outside the library, as parts.md says.
inline constexpr microcontact::ParameterDeclaration kh{
    "kh", "K_h", "N/m^1.5", 1e12, microcontact::Range::positive, "Hertz stiffness (F_n = K_h u_n^1.5)"};

template <class T>
class HertzNormal {
 public:
  using Scalar = T;
  static constexpr bool present = true;
  static constexpr bool bonded = false;
  static constexpr const char* name = "hertz";
  static constexpr microcontact::ParameterList reads{kh};  // checked by the law: > 0
  struct State {
    T fn = T(0);       ///< normal force, N
    T overlap = T(0);  ///< u_n of the last step, m
  };

  explicit HertzNormal(const microcontact::Parameters<T>& p) : kh_(p[kh]) {}

  T trial(State& s, const microcontact::Increment<T>& in, const microcontact::Coupling<T>&, T& damage) const noexcept {
    damage = T(0);
    s.overlap = in.overlap;
    return in.overlap > T(0) ? kh_ * in.overlap * std::sqrt(in.overlap) : T(0);
  }
  static T return_map(const State&, T trial, const microcontact::Coupling<T>&, T& dissipated) noexcept {
    dissipated = T(0);
    return trial;  // never negative
  }
  static bool breaks(const State&, T, const microcontact::Coupling<T>&) noexcept { return false; }
  static void store(State& s, T fn) noexcept { s.fn = fn; }
  static T force(const State& s) noexcept { return s.fn; }
  T stiffness(const State& s, const microcontact::Coupling<T>&) const noexcept {
    return s.overlap > T(0) ? T(1.5) * kh_ * std::sqrt(s.overlap) : T(0);
  }
  T compliance(const State& s, const microcontact::Coupling<T>& c) const noexcept {
    const T k = stiffness(s, c);
    return k > T(0) ? T(1) / k : T(0);
  }
  /// The work of a total spring: 2/5 K_h u_n^(5/2) = 2/5 F_n u_n.
  static T energy(const State& s, const microcontact::Coupling<T>&) noexcept {
    return s.overlap > T(0) ? T(0.4) * s.fn * s.overlap : T(0);
  }
  static void mirror(State&) noexcept {}

 private:
  T kh_;
};

}  // namespace law_test
