/// @brief Critical time step of a 3D contact, counting the rolling and twisting springs (docs/laws/spatial.md).
#pragma once

#include <algorithm>
#include <cmath>

#include "microcontact/error.hpp"
#include "microcontact/spatial/contact_law.hpp"
#include "microcontact/time_step.hpp"

namespace microcontact::spatial {

/// The planar body: mass, inertia and lever arm; a wall is `Body<T>::wall()`.
using microcontact::Body;

/// A solid sphere of mass m and radius r: I = 2/5 m r^2, the lever arm r.
template <class T>
Body<T> sphere_body(T mass, T radius) noexcept {
  return {mass, T(0.4) * mass * radius * radius, radius};
}

/// The largest stable step of the centred-difference scheme for one 3D contact, 2 / omega_max, with
///   omega_max^2 <= max( K_n / mu_n,  K_s / mu_t + K_r / mu_r,  K_t / mu_r ),
/// the planar bound (microcontact::critical_time_step) for the normal and the coupled slip-spin-rolling
/// modes (each tangent direction is a planar system) and the twisting mode, which nothing couples to
/// (a spin about n gives no shear): 1/mu_r = 1/I_i + 1/I_j. On a sphere on a wall the modes are K_n/m,
/// 3.5 K_s/m + K_r/I and K_t/I.
template <class T>
T critical_time_step(const Body<T>& i, const Body<T>& j, T kn, T ks, T kr, T kt) {
  microcontact::detail::require_non_negative("kt", kt);
  const T planar = microcontact::critical_time_step(i, j, kn, ks, kr);
  const T twisting2 = kt * (T(1) / i.inertia + T(1) / j.inertia);
  return twisting2 > T(0) ? std::min(planar, T(2) / std::sqrt(twisting2)) : planar;
}

/// The same for a composed 3D law, with K_n, K_s, K_r and K_t of its parts in the state `s` (more
/// specialised than the planar law overload, so that an unqualified call picks it).
template <class T, template <class> class N, template <class> class S, template <class> class R,
          template <class> class W, template <class> class D>
T critical_time_step(const Body<T>& i, const Body<T>& j, const ContactLaw<T, N, S, R, W, D>& law,
                     const typename ContactLaw<T, N, S, R, W, D>::State& s = {}) {
  return critical_time_step<T>(i, j, law.normal_stiffness(s), law.shear_stiffness(s), law.rolling_stiffness(s),
                               law.twisting_stiffness(s));
}

}  // namespace microcontact::spatial
