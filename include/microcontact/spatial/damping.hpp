/// @brief 3D dashpots: normal and tangential, given as damping ratios (docs/laws/spatial.md).
#pragma once

#include <algorithm>
#include <cmath>

#include "microcontact/damping.hpp"
#include "microcontact/parameters.hpp"
#include "microcontact/spatial/coupling.hpp"
#include "microcontact/spatial/increment.hpp"

namespace microcontact::spatial {

/// No dashpots: the planar part (it has no member that depends on the dimension).
using microcontact::NoDamping;

/// Linear dashpots in parallel with the springs, as the planar ViscousDamping: F_d = 2 zeta sqrt(m* K) v,
/// normal and tangential (a vector along the shear velocity), K the stiffnesses of this step. An
/// unbonded total normal force is clamped at zero if `damping_no_tension`; the tangential total is
/// scaled back within the tangential part's limit. The dashpots' work is tallied as damping.
template <class T>
class ViscousDamping {
 public:
  using Scalar = T;
  static constexpr bool present = true;
  static constexpr bool bonded = false;
  static constexpr const char* name = "viscous";
  static constexpr ParameterList reads = microcontact::ViscousDamping<T>::reads;

  explicit ViscousDamping(const Parameters<T>& p)
      : two_zeta_normal_(T(2) * p[parameters::zeta_n]),
        two_zeta_shear_(T(2) * p[parameters::zeta_s]),
        no_tension_(p.damping_no_tension) {
    [[maybe_unused]] const microcontact::ViscousDamping<T> checked(p);  // the planar part's checks of the ratios
  }

  /// Adds the dashpot forces to `r` (spring forces in); returns their work this step, J.
  T apply(Response<T>& r, const Increment<T>& in, const StepContext<T>& step, const Coupling<T>& c, T kn_root,
          T ks_root, T shear_limit) const noexcept {
    const T root_mass = std::sqrt(in.effective_mass);
    T fn = r.fn + two_zeta_normal_ * root_mass * kn_root * in.normal_velocity;
    if (!c.tension && no_tension_) fn = std::max(fn, T(0));
    Vector3<T> fs = r.fs + two_zeta_shear_ * root_mass * ks_root * in.shear_velocity;
    const T length = fs.norm();
    if (length > shear_limit) fs *= shear_limit / length;
    const T power = (fn - r.fn) * in.normal_velocity + (fs - r.fs).dot(in.shear_velocity);
    r.fn = fn;
    r.fs = fs;
    return power * step.dt;
  }

 private:
  T two_zeta_normal_;
  T two_zeta_shear_;
  bool no_tension_;
};

}  // namespace microcontact::spatial
