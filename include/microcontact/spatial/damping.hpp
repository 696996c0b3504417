/// @brief 3D dashpots: normal and tangential, and with them rolling and twisting, given as damping ratios
/// (docs/laws/spatial.md).
#pragma once

#include <algorithm>
#include <cmath>

#include "microcontact/damping.hpp"
#include "microcontact/parameters.hpp"
#include "microcontact/spatial/coupling.hpp"
#include "microcontact/spatial/disc.hpp"
#include "microcontact/spatial/increment.hpp"

namespace microcontact::spatial {

/// No dashpots: the planar part (it has no member that depends on the dimension).
using microcontact::NoDamping;

/// What the law hands the dashpots of one step: sqrt(K_n) and sqrt(K_s) of the springs, and the limits
/// each total is held within (infinite where a bond holds the slot, the slot's part's limit otherwise).
template <class T>
struct DashpotInput {
  T kn_root = T(0);         ///< sqrt(K_n), sqrt(N/m)
  T ks_root = T(0);         ///< sqrt(K_s), sqrt(N/m) (0 without a tangential part)
  T shear_limit = T(0);     ///< N
  T rolling_limit = T(0);   ///< N m (filled for a part with moment dashpots only)
  T twisting_limit = T(0);  ///< N m (likewise)
};

namespace detail {
/// A vector total scaled back within `limit`, its direction kept.
template <class T>
Vector3<T> held_within(Vector3<T> v, T limit) noexcept {
  const T length = v.norm();
  if (length > limit) v *= limit / length;
  return v;
}

/// Linear dashpots in parallel with the springs, as the planar ViscousDamping: F_d = c v with
/// c_n = 2 zeta_n sqrt(m* K_n), c_s = 2 zeta_s sqrt(m* K_s) (a vector along the shear velocity), K the
/// stiffnesses of this step. With `Moments`, also M_d = c_r dtheta_b / dt and c_t dtheta_t / dt with
/// c_r = c_n R^2 / 4 and c_t = c_s R^2 / 2: dashpots c / A per unit area over the disc, integrated as the
/// springs are (I / A, J / A). An unbonded total normal force is clamped at zero if `damping_no_tension`;
/// the tangential, rolling and twisting totals are held within their parts' limits. The dashpots' work is
/// tallied as damping.
template <class T, bool Moments>
class Dashpots {
 public:
  using Scalar = T;
  static constexpr bool present = true;
  static constexpr bool bonded = false;
  static constexpr bool moments = Moments;
  static constexpr const char* name = Moments ? "viscous_moments" : "viscous";
  static constexpr ParameterList reads =
      Moments ? microcontact::ViscousDamping<T>::reads | ParameterList{parameters::bond_radius}
              : microcontact::ViscousDamping<T>::reads;

  explicit Dashpots(const Parameters<T>& p)
      : two_zeta_normal_(T(2) * p[parameters::zeta_n]),
        two_zeta_shear_(T(2) * p[parameters::zeta_s]),
        no_tension_(p.damping_no_tension) {
    [[maybe_unused]] const microcontact::ViscousDamping<T> checked(p);  // the planar part's checks of the ratios
    if constexpr (Moments) {
      const Disc<T> disc(p);
      bending_factor_ = disc.bending_factor;
      twisting_factor_ = disc.twisting_factor;
    }
  }

  /// Adds the dashpot loads to `r` (spring loads in); returns their work this step, J. The moment
  /// dashpots take their rates from the increment, dtheta / dt (dt > 0).
  T apply(Response<T>& r, const Increment<T>& in, const StepContext<T>& step, const Coupling<T>& c,
          const DashpotInput<T>& d) const noexcept {
    const T root_mass = std::sqrt(in.effective_mass);
    const T cn = two_zeta_normal_ * root_mass * d.kn_root, cs = two_zeta_shear_ * root_mass * d.ks_root;
    T fn = r.fn + cn * in.normal_velocity;
    if (!c.tension && no_tension_) fn = std::max(fn, T(0));
    const Vector3<T> fs = held_within<T>(r.fs + cs * in.shear_velocity, d.shear_limit);
    T work = ((fn - r.fn) * in.normal_velocity + (fs - r.fs).dot(in.shear_velocity)) * step.dt;
    r.fn = fn;
    r.fs = fs;
    if constexpr (Moments) {
      const T inverse_dt = T(1) / step.dt;
      const Vector3<T> m =
          held_within<T>(r.m_bending + (cn * bending_factor_ * inverse_dt) * in.d_bending, d.rolling_limit);
      const T mt =
          std::clamp(r.m_twist + cs * twisting_factor_ * inverse_dt * in.d_twist, -d.twisting_limit, d.twisting_limit);
      work += (m - r.m_bending).dot(in.d_bending) + (mt - r.m_twist) * in.d_twist;
      r.m_bending = m;
      r.m_twist = mt;
    }
    return work;
  }

 private:
  T two_zeta_normal_;
  T two_zeta_shear_;
  bool no_tension_;
  T bending_factor_ = T(0);   ///< R^2 / 4, m^2 (with moment dashpots)
  T twisting_factor_ = T(0);  ///< R^2 / 2, m^2 (with moment dashpots)
};
}  // namespace detail

/// Normal and tangential dashpots (no rolling or twisting one), as the planar ViscousDamping.
template <class T>
using ViscousDamping = detail::Dashpots<T, false>;

/// Normal, tangential, rolling and twisting dashpots: c_r = c_n R^2 / 4 and c_t = c_s R^2 / 2 (Jiang et
/// al. 2015), the moments held within the rolling and twisting parts' limits (a part left out: none).
template <class T>
using ViscousMomentDamping = detail::Dashpots<T, true>;

}  // namespace microcontact::spatial
