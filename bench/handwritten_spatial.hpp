/// @brief The bonded 3D law on spheres written by hand: the floor of the per-contact benchmark's spatial rows
/// (docs/performance.md).
#pragma once

#include <algorithm>
#include <cmath>
#include <type_traits>

#include "microcontact/microcontact.hpp"
#include "microcontact/spatial.hpp"

namespace microcontact::bench {

/// What a host would write without the library for spatial::BondedContact, or (Twisting false) for the same
/// law without twisting, as docs/laws/spatial.md states it: linear normal with a bond, vector shear and
/// bending springs carried into the step's frame, the twisting spring, and while bonded the criteria in the
/// order tension, edge shear |F_s| + sqrt(2) |M_t| / R > R_tb (named by the larger share), bending
/// |M_b| > (sqrt(2) R_nb + F_n) R / 4; unbonded, or at the break, the Coulomb, rolling and twisting limits.
/// The same state, inputs and outputs as the library law, no ledger, and the few members of its interface
/// that the benchmark calls.
template <class T, bool Twisting>
class HandwrittenSpatial {
 public:
  using Scalar = T;
  using DampingPart = NoDamping<T>;  // reads no velocities
  using Vector = spatial::Vector3<T>;
  struct Twist {
    T mt = T(0);
  };
  struct NoTwist {};
  struct State : std::conditional_t<Twisting, Twist, NoTwist> {
    T fn = T(0);
    Vector fs = Vector::Zero();
    Vector m = Vector::Zero();
    bool bonded = false;
    spatial::Failure failure = spatial::Failure::none;
  };

  explicit HandwrittenSpatial(const Parameters<T>& p)
      : kn_(p[parameters::kn]),
        ks_(p[parameters::ks]),
        mu_(p[parameters::mu]),
        rtb_(p[parameters::rtb]),
        kr_(kn_ * (p[parameters::bond_radius] * p[parameters::bond_radius] / T(4))),
        kt_(ks_ * (p[parameters::bond_radius] * p[parameters::bond_radius] / T(2))),
        rolling_arm_(p[parameters::bond_radius] / T(4)),
        twisting_arm_(T(2) / T(3) * mu_ * p[parameters::bond_radius]),
        twist_share_(sqrt2 / p[parameters::bond_radius]) {}

  static void install_bond(State& s) noexcept {
    if (s.failure == spatial::Failure::none) s.bonded = true;
  }
  static bool bonded(const State& s) noexcept { return s.bonded; }
  static T normal_force(const State& s) noexcept { return s.fn; }
  static Vector shear_force(const State& s) noexcept { return s.fs; }

  template <class Ledger>
  spatial::Response<T> update(State& s, const spatial::Increment<T>& in, const StepContext<T>& step,
                              Ledger&) const noexcept {
    const T cos_spin = std::cos(in.frame_spin), sin_spin = std::sin(in.frame_spin);
    const T fn = kn_ * in.overlap;
    Vector fs = carry(s.fs, in.normal, cos_spin, sin_spin) + ks_ * in.d_shear;
    Vector m = carry(s.m, in.normal, cos_spin, sin_spin) + kr_ * in.d_bending;
    T mt = T(0);
    if constexpr (Twisting) mt = s.mt + kt_ * in.d_twist;
    spatial::Failure broke = spatial::Failure::none;
    if (s.bonded) {
      const T shear = fs.norm(), twist = twist_share_ * std::abs(mt);
      if (fn < -step.rnb) {
        broke = spatial::Failure::tension;
      } else if (shear + twist > rtb_) {
        broke = shear >= twist ? spatial::Failure::shear : spatial::Failure::twisting;
      } else if (m.norm() > rolling_arm_ * (sqrt2 * step.rnb + fn)) {
        broke = spatial::Failure::rolling;
      }
      if (broke == spatial::Failure::none) return store(s, fn, fs, m, mt, broke);
      s.bonded = false;
      s.failure = broke;
    }
    const T compressive = T(0.5) * (fn + std::abs(fn));  // max(F_n, 0): the divider
    clamp(fs, mu_ * compressive);
    clamp(m, rolling_arm_ * compressive);
    const T twist_limit = twisting_arm_ * compressive;
    return store(s, compressive, fs, m, std::clamp(mt, -twist_limit, twist_limit), broke);
  }
  spatial::Response<T> update(State& s, const spatial::Increment<T>& in, const StepContext<T>& step) const noexcept {
    NullLedger none;
    return update(s, in, step, none);
  }

 private:
  static constexpr T sqrt2 = T(1.4142135623730950488);

  /// A stored vector projected onto the plane normal to n, turned by the frame spin, rescaled to its length.
  static Vector carry(const Vector& v, const Vector& n, T cos_spin, T sin_spin) noexcept {
    const Vector p = v - v.dot(n) * n;
    const Vector q = cos_spin * p + sin_spin * n.cross(p);
    const T turned2 = q.squaredNorm();
    return turned2 > T(0) ? Vector(q * std::sqrt(v.squaredNorm() / turned2)) : Vector(Vector::Zero());
  }
  static void clamp(Vector& v, T limit) noexcept {
    const T length = v.norm();
    if (length > limit) v *= limit / length;
  }
  static spatial::Response<T> store(State& s, T fn, const Vector& fs, const Vector& m, T mt,
                                    spatial::Failure broke) noexcept {
    s.fn = fn;
    s.fs = fs;
    s.m = m;
    if constexpr (Twisting) s.mt = mt;
    return {fn, fs, m, mt, broke};
  }

  T kn_, ks_, mu_, rtb_;
  T kr_;            ///< K_r = K_n R^2 / 4
  T kt_;            ///< K_t = K_s R^2 / 2
  T rolling_arm_;   ///< R / 4
  T twisting_arm_;  ///< (2/3) mu R
  T twist_share_;   ///< sqrt(2) / R
};

}  // namespace microcontact::bench
