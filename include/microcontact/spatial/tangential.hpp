/// @brief 3D tangential parts: none, Coulomb and bonded, the vector form of Eq. 2 (docs/laws/spatial.md).
#pragma once

#include <cmath>

#include "microcontact/parameters.hpp"
#include "microcontact/spatial/absent_part.hpp"
#include "microcontact/spatial/coupling.hpp"
#include "microcontact/spatial/elastic_plastic.hpp"
#include "microcontact/spatial/frame.hpp"
#include "microcontact/spatial/increment.hpp"
#include "microcontact/spatial/vector.hpp"
#include "microcontact/tangential.hpp"

namespace microcontact::spatial {

/// Frictionless: no tangential force, no state.
template <class T>
using NoTangential = AbsentPart<T, Vector3<T>, Slot::tangential>;

/// Incremental vector spring F_s <- carried F_s + K_s du_s (Eq. 2) with the Coulomb slider
/// |F_s| <= mu max(F_n, 0), the trial scaled back onto the limit: elastic-perfectly-plastic.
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
    Stored3<T> fs;  ///< tangential spring force, N
  };

  explicit CoulombTangential(const Parameters<T>& p)
      : ks_(p[parameters::ks]), inverse_ks_(T(1) / ks_), mu_(p[parameters::mu]) {
    require_derived("ks", ks_, inverse_ks_, "1 / K_s");
  }

  Vector3<T> trial(State& s, const Increment<T>& in, const Coupling<T>& c, T& damage) const noexcept {
    damage = T(0);
    return carry_stored(s.fs, c.frame) + ks_ * in.d_shear;
  }
  /// The Coulomb limit mu max(F_n, 0) of the normal spring force of this step.
  T limit(const Coupling<T>& c) const noexcept { return mu_ * c.fn_compressive; }
  Vector3<T> return_map(const State& s, const Vector3<T>& trial, const Coupling<T>& c, T& dissipated) const noexcept {
    return elastic_plastic(s.fs.vector(), trial, limit(c), inverse_ks_, dissipated);
  }
  static constexpr bool breaks(const State&, const Vector3<T>&, const Coupling<T>&) noexcept { return false; }
  static void store(State& s, const Vector3<T>& fs) noexcept { s.fs = Stored3<T>::of(fs); }
  static Vector3<T> force(const State& s) noexcept { return s.fs.vector(); }
  T stiffness(const State&, const Coupling<T>&) const noexcept { return ks_; }
  T compliance(const State&, const Coupling<T>&) const noexcept { return inverse_ks_; }
  T energy(const State& s, const Coupling<T>&) const noexcept {
    return T(0.5) * s.fs.vector().squaredNorm() * inverse_ks_;
  }
  /// Swapping i and j reverses the relative displacement of i against j, and so F_s.
  static void mirror(State& s) noexcept { s.fs = Stored3<T>::of(-s.fs.vector()); }

 private:
  T ks_;
  T inverse_ks_;
  T mu_;
};

namespace detail {
/// The bond disc's edge shear criterion, |F_s| + sqrt(2) |M_t| / R > R_tb, in the two shares `own` and
/// `other` of it (N): a part breaks the bond when the sum exceeds R_tb and its own share is the larger
/// (the shear part on a tie), so that the combined criterion is met once and named by its main cause.
template <class T>
bool edge_shear_breaks(T own, T other, T rtb, bool wins_tie) noexcept {
  return own + other > rtb && (own > other || (wins_tie && own == other));
}
}  // namespace detail

/// Eq. 2 with a bond, read at the edge of the bond disc: elastic F_s = K_s u_s while
/// |F_s| + sqrt(2) |M_t| / R <= R_tb (the twisting share from a bonded twisting part, 0 without one);
/// strictly beyond it the bond breaks (shear failure when |F_s| is the larger share) and F_s drops onto
/// the Coulomb limit. Without twisting it is Eq. 2, |F_s| > R_tb.
template <class T>
class BondedTangential : public CoulombTangential<T> {
 public:
  static constexpr bool bonded = true;
  static constexpr const char* name = "bonded";
  static constexpr ParameterList reads = CoulombTangential<T>::reads | ParameterList{parameters::rtb};
  explicit BondedTangential(const Parameters<T>& p) : CoulombTangential<T>(p), rtb_(p[parameters::rtb]) {}
  bool breaks(const typename CoulombTangential<T>::State&, const Vector3<T>& fs, const Coupling<T>& c) const noexcept {
    return detail::edge_shear_breaks(fs.norm(), c.twist_bond, rtb_, true);
  }

 private:
  T rtb_;
};

}  // namespace microcontact::spatial
