/// @brief Critical time step of a contact, counting the rolling spring (docs/laws/time_step.md).
#pragma once

#include <algorithm>
#include <cmath>
#include <limits>

#include "microcontact/error.hpp"

namespace microcontact {

/// Inertia of one body of a contact. A wall is `Body<T>::wall()`.
template <class T>
struct Body {
  T mass = T(0);     ///< kg
  T inertia = T(0);  ///< kg m^2 (a disk: m r^2 / 2)
  T arm = T(0);      ///< lever arm of the contact, m (the radius: an upper bound of r - u_n/2; 0 for a wall)

  static Body disk(T mass, T radius) noexcept { return {mass, T(0.5) * mass * radius * radius, radius}; }
  static Body wall() noexcept {
    const T inf = std::numeric_limits<T>::infinity();
    return {inf, inf, T(0)};
  }
};

/// The largest stable step of the centred-difference (velocity-Verlet) scheme for one
/// contact, 2 / omega_max, with omega_max^2 bounded by
///   max( K_n / mu_n,  K_s / mu_t + K_r / mu_r ),
/// 1/mu_n = 1/m_i + 1/m_j, 1/mu_t = 1/mu_n + a_i^2/I_i + a_j^2/I_j, 1/mu_r = 1/I_i + 1/I_j.
/// The tangential and rolling springs share the rotations; the sum bounds their coupled
/// mode from above, so the result is never above the true limit and at most sqrt(2) below it.
/// With K_r = K_n B^2 / 12 on disks the rolling term is of the order of the normal one.
/// A packing, where a disk has several contacts, needs a safety factor on top (docs).
template <class T>
T critical_time_step(const Body<T>& i, const Body<T>& j, T kn, T ks, T kr) {
  detail::require_positive("kn", kn);
  detail::require_non_negative("ks", ks);
  detail::require_non_negative("kr", kr);
  const T inverse_mass = T(1) / i.mass + T(1) / j.mass;
  const T inverse_tangential = inverse_mass + i.arm * i.arm / i.inertia + j.arm * j.arm / j.inertia;
  const T inverse_rolling = T(1) / i.inertia + T(1) / j.inertia;
  if (!(inverse_mass > T(0) && std::isfinite(inverse_tangential) && std::isfinite(inverse_rolling)))
    throw invalid_parameter("body mass or inertia", double(inverse_mass), "finite and > 0 for at least one body");
  const T omega2 = std::max(kn * inverse_mass, ks * inverse_tangential + kr * inverse_rolling);
  return T(2) / std::sqrt(omega2);
}

/// The same for a composed law, with K_n, K_s and K_r of its parts in the state `s` (a fresh
/// State{} by default; give the stiffest state a scene reaches when the normal stiffness grows
/// with the overlap).
template <class Law>
typename Law::Scalar critical_time_step(const Body<typename Law::Scalar>& i, const Body<typename Law::Scalar>& j,
                                        const Law& law, const typename Law::State& s = {}) {
  return critical_time_step<typename Law::Scalar>(i, j, law.normal_stiffness(s), law.shear_stiffness(s),
                                                  law.rolling_stiffness(s));
}

}  // namespace microcontact
