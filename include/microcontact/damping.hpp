/// @brief Damping parts: none, and viscous dashpots given as damping ratios (docs/laws/damping.md).
#pragma once

#include <algorithm>
#include <cmath>

#include "microcontact/error.hpp"
#include "microcontact/increment.hpp"
#include "microcontact/parameters.hpp"

namespace microcontact {

/// No dashpots.
template <class T>
class NoDamping {
 public:
  static constexpr bool present = false;
  explicit NoDamping(const Parameters<T>&) noexcept {}
};

/// Linear dashpots in parallel with the springs: F_d = 2 zeta sqrt(m* K) v, normal and
/// tangential. Unbonded (or with a normal part that carries no tension) the total normal
/// force is clamped at zero when `damping_no_tension` (the default), and the tangential
/// total at the Coulomb limit. The dashpots' work, F_d v dt >= 0, is tallied as damping.
template <class T>
class ViscousDamping {
 public:
  static constexpr bool present = true;

  explicit ViscousDamping(const Parameters<T>& p)
      : normal_(T(2) * p.damping_normal * std::sqrt(p.kn)),
        shear_(T(2) * p.damping_shear * std::sqrt(p.ks)),
        mu_(p.mu),
        no_tension_(p.damping_no_tension) {
    detail::require_non_negative("damping_normal", p.damping_normal);
    detail::require_non_negative("damping_shear", p.damping_shear);
  }

  /// Adds the dashpot forces to `r` (spring forces in); returns their dissipation this step, J.
  template <bool Shear>
  T apply(Response<T>& r, bool bond_intact, bool tension_allowed, const Increment<T>& in,
          const StepContext<T>& step) const noexcept {
    const T sqrt_mass = std::sqrt(in.effective_mass);
    const T spring_fn = r.fn;
    T fn = spring_fn + normal_ * sqrt_mass * in.normal_velocity;
    if (!tension_allowed && no_tension_) fn = std::max(fn, T(0));
    T power = (fn - spring_fn) * in.normal_velocity;
    r.fn = fn;
    if constexpr (Shear) {
      T fs = r.fs + shear_ * sqrt_mass * in.shear_velocity;
      if (!bond_intact) {
        const T limit = mu_ * std::max(spring_fn, T(0));
        fs = std::clamp(fs, -limit, limit);
      }
      power += (fs - r.fs) * in.shear_velocity;
      r.fs = fs;
    }
    return power * step.dt;
  }

 private:
  T normal_;  ///< 2 zeta_n sqrt(K_n)
  T shear_;   ///< 2 zeta_s sqrt(K_s)
  T mu_;
  bool no_tension_;
};

}  // namespace microcontact
