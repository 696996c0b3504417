/// @brief Softening bonds, beyond the paper: past its strength a bond softens linearly over a
/// displacement or rotation set by its fracture energy, unloading to the origin (docs/laws/softening.md).
#pragma once

#include <algorithm>
#include <cmath>

#include "microcontact/coupling.hpp"
#include "microcontact/increment.hpp"
#include "microcontact/normal.hpp"
#include "microcontact/parameters.hpp"
#include "microcontact/rolling.hpp"
#include "microcontact/tangential.hpp"

namespace microcontact {

namespace parameters {
inline constexpr ParameterDeclaration gf_n{
    "gf_n", "G_f^n", "J", 1.0, Range::positive, "fracture energy of a softening bond in tension (softening.md)"};
inline constexpr ParameterDeclaration gf_s{
    "gf_s", "G_f^s", "J", 1.0, Range::positive, "fracture energy of a softening bond in shear (softening.md)"};
inline constexpr ParameterDeclaration gf_r{
    "gf_r", "G_f^r", "J", 1.0, Range::positive, "fracture energy of a softening bond in rolling (softening.md)"};
}  // namespace parameters

namespace detail {
/// The bilinear cohesive envelope: the force that a bond of strength `strength`, elastic to the
/// displacement `peak` = strength / K, carries at the largest displacement `a` reached beyond it,
/// falling linearly to zero at `end` = 2 G_f / strength (so that the area under it is G_f). With
/// `end` <= `peak` (G_f at or below the elastic energy at the peak) there is no softening branch.
template <class T>
T softened(T a, T strength, T peak, T end) noexcept {
  return end > peak ? strength * std::max(end - a, T(0)) / (end - peak) : T(0);
}
}  // namespace detail

/// Eq. 1 with a softening bond. In compression F_n = K_n u_n as LinearNormal. In tension, opening
/// w = -u_n: elastic while w <= w_0 = R_nb / K_n; beyond it the envelope falls linearly from R_nb to 0
/// at w_f = 2 G_f^n / R_nb; unloading and reloading follow the secant to the origin through the
/// largest opening w_max: F_n = -envelope(w_max) w / w_max. The bond breaks (tensile failure) when
/// w_max reaches w_f, having dissipated G_f^n; then the divider holds F_n >= 0. The stiffness the other
/// parts see (Eq. 4's K_r, the dashpots) stays K_n: the damage is the bond's, in tension only.
template <class T>
class SofteningNormal : public LinearNormal<T> {
  using Linear = LinearNormal<T>;

 public:
  static constexpr bool bonded = true;
  static constexpr const char* name = "softening";
  static constexpr ParameterList reads{parameters::kn, parameters::rnb, parameters::gf_n};
  struct State : Linear::State {
    T overlap = T(0);      ///< u_n of the last step, m
    T opening_max = T(0);  ///< largest opening -u_n since the bond was installed, m
  };

  explicit SofteningNormal(const Parameters<T>& p) : Linear(p), two_gf_(T(2) * p[parameters::gf_n]) {
    require_derived("gf_n", p[parameters::gf_n], two_gf_, "2 G_f^n");
  }

  /// `damage` is the discrete 1/2 (F_old u - F u_old): the trapezoid's work less the change of the
  /// secant energy, zero on the elastic and secant branches, positive while the bond softens.
  T trial(State& s, const Increment<T>& in, const Coupling<T>& c, T& damage) const noexcept {
    const T u = in.overlap;

    T fn = Linear::trial(s, in, c, damage);  // K_n u_n
    if (c.bonded && u < T(0)) s.opening_max = std::max(s.opening_max, -u);
    const T w0 = peak(c);
    if (c.bonded && s.opening_max > w0) {  // a damaged bond: the secant in tension, K_n in compression
      if (u < T(0)) fn = detail::softened(s.opening_max, c.rnb, w0, end(c)) * (u / s.opening_max);
      damage = T(0.5) * (s.fn * u - fn * s.overlap);
    }
    s.overlap = u;
    return fn;
  }
  /// Softened through: at w_f, or past w_0 when there is no softening branch. An intact bond that has
  /// not passed w_0 (every step of most bonds) costs no division.
  bool breaks(const State& s, T, const Coupling<T>& c) const noexcept {
    return s.opening_max > peak(c) && s.opening_max >= end(c);
  }
  /// The secant energy 1/2 F_n u_n (1/2 F_n^2 / K_n on the elastic branch).
  static T energy(const State& s, const Coupling<T>&) noexcept { return T(0.5) * s.fn * s.overlap; }

 private:
  T peak(const Coupling<T>& c) const noexcept { return c.rnb * this->compliance({}, c); }       // w_0, m
  T end(const Coupling<T>& c) const noexcept { return c.rnb > T(0) ? two_gf_ / c.rnb : T(0); }  // w_f, m
  T two_gf_;
};

/// Eq. 2 with a softening bond: F_s = K_s u_s while |u_s| <= s_0 = R_tb / K_s (u_s: the shear
/// displacement the bond carries, F_s / K_s at its installation); beyond it the envelope falls
/// linearly from R_tb to 0 at s_f = 2 G_f^s / R_tb, with secant unloading through the largest |u_s|
/// reached, either sign. The bond breaks (shear failure) when that reaches s_f, having dissipated
/// G_f^s; then the Coulomb slider holds |F_s| <= mu max(F_n, 0). While bonded there is no slider, as
/// in BondedTangential.
template <class T>
class SofteningTangential : public CoulombTangential<T> {
  using Coulomb = CoulombTangential<T>;

 public:
  static constexpr bool bonded = true;
  static constexpr bool constant_stiffness = true;
  static constexpr const char* name = "softening";
  static constexpr ParameterList reads = Coulomb::reads | ParameterList{parameters::rtb, parameters::gf_s};
  struct State : Coulomb::State {
    T shear = T(0);      ///< u_s the bond carries, m (meaningful once it softens)
    T shear_max = T(0);  ///< largest |u_s| since the bond was installed, m
  };

  explicit SofteningTangential(const Parameters<T>& p)
      : Coulomb(p),
        rtb_(p[parameters::rtb]),
        peak_(rtb_ / p[parameters::ks]),
        end_(rtb_ > T(0) ? T(2) * p[parameters::gf_s] / rtb_ : T(0)) {
    require_derived("gf_s", p[parameters::gf_s], T(2) * p[parameters::gf_s], "2 G_f^s");
  }

  /// `damage` as SofteningNormal's, from the displacement `shear` the bond carries.
  T trial(State& s, const Increment<T>& in, const Coupling<T>& c, T& damage) const noexcept {
    T fs = Coulomb::trial(s, in, c, damage);  // F_s + K_s du_s
    if (!c.bonded) return fs;
    const bool elastic = s.shear_max <= peak_;
    const T shear = elastic ? fs / this->stiffness(s, c) : s.shear + in.d_shear;
    const T shear_max = std::max(s.shear_max, std::abs(shear));
    if (shear_max > peak_) {  // the old displacement only where the damage needs it
      const T shear_old = elastic ? s.fs / this->stiffness(s, c) : s.shear;
      fs = detail::softened(shear_max, rtb_, peak_, end_) * (shear / shear_max);
      damage = T(0.5) * (s.fs * shear - fs * shear_old);
    }
    s.shear = shear;
    s.shear_max = shear_max;
    return fs;
  }
  bool breaks(const State& s, T, const Coupling<T>&) const noexcept {
    return s.shear_max > peak_ && s.shear_max >= end_;  // as SofteningNormal's
  }
  /// The secant energy 1/2 F_s u_s once the bond softens, 1/2 F_s^2 / K_s before and after.
  T energy(const State& s, const Coupling<T>& c) const noexcept {
    return c.bonded && s.shear_max > peak_ ? T(0.5) * s.fs * s.shear : Coulomb::energy(s, c);
  }

 private:
  T rtb_;
  T peak_;  ///< s_0 = R_tb / K_s, m
  T end_;   ///< s_f = 2 G_f^s / R_tb, m (0 at R_tb = 0: no softening branch)
};

/// Eq. 11 with a softening bond. M = K_r theta (Eq. 4) to Eq. 11's strength M_p = (sqrt(3) R_nb +
/// F_n) B / 6, at theta_p = M_p / K_r = theta_0'; beyond it the envelope falls linearly to the
/// roller's limit M_r = max(F_n, 0) B / 6 (Eq. 8) at theta_f = M_r / K_r + 2 G_f^r / (M_p - M_r), so
/// that the bond takes G_f^r beyond what the unbonded roller takes over the same rotation. Unloading
/// and reloading secant through theta_max (detail::DamagedRolling, as Eq. 9's law). The bond breaks
/// (rolling failure) when theta_max reaches theta_f; then the law is PlasticRolling.
template <class T>
class SofteningRolling : public detail::DamagedRolling<T, SofteningRolling<T>> {
  using Damaged = detail::DamagedRolling<T, SofteningRolling<T>>;

 public:
  static constexpr const char* name = "softening";
  static constexpr ParameterList reads{parameters::width, parameters::rnb, parameters::gf_r};
  using State = typename Damaged::State;

  explicit SofteningRolling(const Parameters<T>& p) : Damaged(p), two_gf_(T(2) * p[parameters::gf_r]) {
    require_derived("gf_r", p[parameters::gf_r], two_gf_, "2 G_f^r");
  }

  /// theta_p = theta_0' of Eq. 11, rad.
  T peak_rotation(const Coupling<T>& c) const noexcept {
    return this->two_over_width_ * (sqrt3 * c.rnb + c.fn) * c.kn_inverse;
  }
  /// The envelope at |theta| = a: K_r a to theta_p, then linear from M_p to M_r at theta_f, M_r beyond.
  T envelope(T a, const Coupling<T>& c) const noexcept {
    const T tp = peak_rotation(c);
    if (a <= tp) return this->stiffness({}, c) * a;
    const T mr = this->limit(c);
    const T tf = end(c);
    return tf > tp ? mr + (peak(c) - mr) * std::max(tf - a, T(0)) / (tf - tp) : mr;
  }
  /// Softened through: theta_max at theta_f, or past theta_p when there is no softening branch.
  bool breaks(const State& s, T, const Coupling<T>& c) const noexcept {
    return s.theta_max > peak_rotation(c) && s.theta_max >= end(c);
  }

 private:
  /// theta_f, rad (0 where the bond holds no moment beyond the roller's, M_p <= M_r).
  T end(const Coupling<T>& c) const noexcept {
    const T bond = peak(c) - this->limit(c);
    return bond > T(0) ? this->limit(c) * this->compliance(c) + two_gf_ / bond : T(0);
  }
  T peak(const Coupling<T>& c) const noexcept { return this->sixth_width_ * (sqrt3 * c.rnb + c.fn); }  // M_p, N m
  static constexpr T sqrt3 = T(1.7320508075688772935);
  T two_gf_;
};

}  // namespace microcontact
