/// @brief A batch of 3D contacts on spheres in the steady state of a quasi-static step, for the per-contact
/// benchmark's spatial rows (docs/performance.md): the mix, magnitudes and steps of contact_batch.hpp.
#pragma once

#include <array>
#include <cmath>
#include <cstddef>
#include <vector>

#include "contact_batch.hpp"
#include "microcontact/spatial.hpp"

namespace microcontact::bench {

/// The 3D increments of one step, as a host would hold them: one array per field.
template <class T>
struct SpatialStepIncrements {
  std::vector<spatial::Vector3<T>> normal, d_shear, d_bending;
  std::vector<T> overlap, d_twist, frame_spin;

  template <bool Dashpots>
  spatial::Increment<T> at(std::size_t i) const noexcept {
    static_assert(!Dashpots, "the 3D batch has no velocities: no 3D composition with dashpots is benchmarked");
    spatial::Increment<T> in;
    in.normal = normal[i];
    in.overlap = overlap[i];
    in.d_shear = d_shear[i];
    in.d_bending = d_bending[i];
    in.d_twist = d_twist[i];
    in.frame_spin = frame_spin[i];
    return in;
  }
  template <class F>
  void for_each_array(F f) {
    f(normal);
    f(d_shear);
    f(d_bending);
    f(overlap);
    f(d_twist);
    f(frame_spin);
  }
};

/// As ContactBatch: a preload from zero to the working loads, then two steps that alternate for ever.
template <class T>
struct SpatialBatch {
  using Response = spatial::Response<T>;
  std::vector<Regime> regime;
  std::vector<spatial::Increment<T>> preload;
  std::array<SpatialStepIncrements<T>, 2> steps;
  StepContext<T> context;

  std::size_t size() const noexcept { return regime.size(); }
  template <class F>
  void for_each_array(F f) {
    f(regime);
    f(preload);
    for (auto& step : steps) step.for_each_array(f);
  }
};

/// Each contact has its own fixed normal, drawn on the sphere, and the pair turns about it by a frame spin
/// of the size of a rotation step, +phi then -phi. The second step of a bonded or sticking contact is
/// -R(-phi) times the first's shear and bending, so that it undoes the first through the frame carrying;
/// a sliding contact repeats its shear, bending and twist along its loads and stays at all three limits.
/// Loads as in make_batch, on the disc of radius R: bonded |F_s| + sqrt(2) |M_t| / R within 60 % of R_tb,
/// |M_b| up to half of (R_nb + F_n) R / 4; unbonded |M_b| and |M_t| shares of F_n R / 4 and (2/3) mu F_n R.
template <class T>
SpatialBatch<T> make_spatial_batch(const Parameters<double>& p, const BatchSpec& spec = {}) {
  using V = spatial::Vector3<double>;
  Draws draw{std::mt19937_64(spec.seed)};
  const double kn = p[parameters::kn], ks = p[parameters::ks], mu = p[parameters::mu], rtb = p[parameters::rtb];
  const double radius = p[parameters::bond_radius];
  const double kr = kn * radius * radius / 4, kt = ks * radius * radius / 2;
  const double pi = std::acos(-1.0);
  const auto to = [](const V& v) { return spatial::Vector3<T>(v.template cast<T>()); };

  SpatialBatch<T> b;
  b.context.dt = T(spec.dt);
  b.context.rnb = T(spec.rnb);
  b.regime.resize(spec.size);
  b.preload.resize(spec.size);
  for (auto& step : b.steps) step.for_each_array([&spec](auto& v) { v.resize(spec.size); });
  for (std::size_t i = 0; i < spec.size; ++i) {
    const double u = draw.uniform(0, 1);
    const Regime regime = u < spec.bonded                  ? Regime::bonded
                          : u < spec.bonded + spec.sliding ? Regime::sliding
                                                           : Regime::sticking;
    const double z = draw.uniform(-1, 1), azimuth = draw.uniform(0, 2 * pi);
    const V n(std::sqrt(1 - z * z) * std::cos(azimuth), std::sqrt(1 - z * z) * std::sin(azimuth), z);
    const V e1 = n.cross(std::abs(n.x()) < 0.9 ? V::UnitX() : V::UnitY()).normalized(), e2 = n.cross(e1);
    const auto tangent = [&]() {
      const double angle = draw.uniform(0, 2 * pi);
      return V(std::cos(angle) * e1 + std::sin(angle) * e2);
    };
    const double du_n = spec.normal_step * draw.uniform(-1, 1);
    V du_s = spec.shear_step * draw.uniform(0.5, 2) * tangent();
    V dtheta_b = spec.rotation_step * draw.uniform(0.5, 2) * tangent();
    double dtheta_t = draw.sign() * spec.rotation_step * draw.uniform(0.5, 2);
    const double spin = draw.sign() * spec.rotation_step * draw.uniform(0.5, 2);
    double fn, mt;
    V fs, m;
    if (regime == Regime::bonded) {
      fn = draw.uniform(-3e3, 5e3);
      mt = draw.uniform(-0.3, 0.3) * rtb * radius / std::sqrt(2.0);  // twisting share up to 30 % of R_tb
      fs = draw.uniform(0, 0.3) * rtb * tangent();
      if (draw.uniform(0, 1) < spec.near_break) {  // untwisted, one step short of the edge shear criterion
        mt = 0;
        fs = (rtb - 0.5 * ks * du_s.norm()) * du_s.normalized();
      }
      m = draw.uniform(0, 0.5) * radius / 4 * (spec.rnb + fn) * tangent();
    } else {
      fn = draw.uniform(200, 5e3);
      const double share = regime == Regime::sliding ? 2.0 : 0.8;  // beyond the limits: the law clamps
      fs = draw.uniform(0, share) * mu * fn * tangent();
      m = draw.uniform(0, share) * radius / 4 * fn * tangent();
      mt = draw.uniform(-share, share) * 2 / 3 * mu * fn * radius;
      if (regime == Regime::sliding) {  // at the three limits and driven on, along the loads
        fs = share * mu * fn * tangent();
        m = share * radius / 4 * fn * tangent();
        mt = (mt > 0 ? share : -share) * 2 / 3 * mu * fn * radius;
        du_s = du_s.norm() * fs.normalized();
        dtheta_b = dtheta_b.norm() * m.normalized();
        dtheta_t = (mt > 0 ? 1 : -1) * std::abs(dtheta_t);
      }
    }
    const double overlap = fn / kn;
    b.regime[i] = regime;
    spatial::Increment<T>& pre = b.preload[i];
    pre.normal = to(n);
    pre.overlap = T(overlap);
    pre.d_shear = to(fs / ks);
    pre.d_bending = to(m / kr);
    pre.d_twist = T(mt / kt);
    // The second step: the first's turned back by the frame (v cos(phi) - n x v sin(phi)), negated, or repeated.
    const auto back = [&](const V& v) {
      return regime == Regime::sliding ? v : V(-std::cos(spin) * v + std::sin(spin) * n.cross(v));
    };
    const std::array<double, 2> step_overlap{overlap + du_n, overlap}, step_spin{spin, -spin};
    const std::array<V, 2> step_du_s{du_s, back(du_s)}, step_dtheta_b{dtheta_b, back(dtheta_b)};
    const std::array<double, 2> step_dtheta_t{dtheta_t, regime == Regime::sliding ? dtheta_t : -dtheta_t};
    for (int k = 0; k < 2; ++k) {
      auto& step = b.steps[k];
      step.normal[i] = to(n);
      step.overlap[i] = T(step_overlap[k]);
      step.d_shear[i] = to(step_du_s[k]);
      step.d_bending[i] = to(step_dtheta_b[k]);
      step.d_twist[i] = T(step_dtheta_t[k]);
      step.frame_spin[i] = T(step_spin[k]);
    }
  }
  return b;
}

}  // namespace microcontact::bench
