/// @brief A batch of contacts in the steady state of a quasi-static DEM step, for the per-contact benchmark
/// (docs/performance.md).
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <numeric>
#include <random>
#include <type_traits>
#include <utility>
#include <vector>

#include "microcontact/increment.hpp"
#include "microcontact/microcontact.hpp"

namespace microcontact::bench {

/// What a contact of the batch does from step to step.
enum class Regime : std::uint8_t {
  bonded,    ///< bond intact, elastic, loaded well inside its strengths
  sticking,  ///< unbonded, elastic, inside the Coulomb and rolling limits
  sliding,   ///< unbonded, at the Coulomb and rolling limits and driven on: slides and rolls
};

/// The mix and the magnitudes, with the parameters of Table 3 (K_n = K_s = 6.2e8 N/m,
/// R_tb = 1e4 N, B = 4e-4 m) and R_nb = 1e4 N. The per-step increments are those of a
/// quasi-static step on sand-sized disks (radius ~0.25 mm, dt = 2e-7 s, relative
/// velocities ~5 mm/s): about 0.6 N of force and 5e-5 N m of moment per step, against
/// preloaded forces of a few kN.
struct BatchSpec {
  std::size_t size = 100000;
  double bonded = 0.70;            ///< fraction of contacts bonded
  double sliding = 0.12;           ///< fraction of contacts sliding (the rest of the unbonded ones stick)
  double near_break = 1e-3;        ///< fraction of the bonded ones one step from shear failure
  double rnb = 1e4;                ///< R_nb, N
  double dt = 2e-7;                ///< time step, s (dashpots only)
  double shear_step = 1e-9;        ///< typical |du_s| per step, m
  double normal_step = 1e-9;       ///< largest |du_n| per step, m
  double rotation_step = 5e-6;     ///< typical |dtheta| per step, rad
  double effective_mass = 2.6e-4;  ///< m*, kg (dashpots only)
  std::uint64_t seed = 20180417;
};

/// The increments of one step, as a host would hold them (structure of arrays).
template <class T>
struct StepIncrements {
  std::vector<T> overlap, d_shear, d_rotation, normal_velocity, shear_velocity, effective_mass;

  template <bool Dashpots>
  Increment<T> at(std::size_t i) const noexcept {
    Increment<T> in;
    in.overlap = overlap[i];
    in.d_shear = d_shear[i];
    in.d_rotation = d_rotation[i];
    if constexpr (Dashpots) {
      in.normal_velocity = normal_velocity[i];
      in.shear_velocity = shear_velocity[i];
      in.effective_mass = effective_mass[i];
    }
    return in;
  }
  template <class F>
  void for_each_array(F f) {
    for (auto* v : {&overlap, &d_shear, &d_rotation, &normal_velocity, &shear_velocity, &effective_mass}) f(*v);
  }
};

/// The batch: a preload that takes each contact from zero to its working forces in one step,
/// then two steps that alternate for ever. The second step undoes the first for the bonded and
/// sticking contacts (so their states cycle and never drift towards failure) and repeats its
/// shear and rotation for the sliding ones (so they keep sliding at the limit, which does not
/// drift either). Regimes are assigned at random: the order of the contacts is shuffled.
template <class T>
struct ContactBatch {
  using Response = microcontact::Response<T>;
  std::vector<Regime> regime;
  std::vector<Increment<T>> preload;
  std::array<StepIncrements<T>, 2> steps;
  StepContext<T> context;

  std::size_t size() const noexcept { return regime.size(); }
  /// Calls f on each per-contact array (grouped_by_bond reorders them all).
  template <class F>
  void for_each_array(F f) {
    f(regime);
    f(preload);
    for (auto& step : steps) step.for_each_array(f);
  }
};

/// The draws of a batch: uniform in [lo, hi), and a random sign.
struct Draws {
  std::mt19937_64 rng;
  double uniform(double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(rng); }
  double sign() { return std::bernoulli_distribution(0.5)(rng) ? 1.0 : -1.0; }
};

template <class T>
ContactBatch<T> make_batch(const Parameters<double>& p, const BatchSpec& spec = {}) {
  Draws draw{std::mt19937_64(spec.seed)};
  const auto uniform = [&draw](double lo, double hi) { return draw.uniform(lo, hi); };
  const auto sign = [&draw]() { return draw.sign(); };
  const double kr = p[microcontact::parameters::kn] * p[microcontact::parameters::width] *
                    p[microcontact::parameters::width] / 12;  // Eq. 4
  const double sixth_width = p[microcontact::parameters::width] / 6;

  ContactBatch<T> b;
  b.context.dt = T(spec.dt);
  b.context.rnb = T(spec.rnb);
  b.regime.resize(spec.size);
  b.preload.resize(spec.size);
  for (auto& step : b.steps) step.for_each_array([&spec](auto& v) { v.resize(spec.size); });
  for (std::size_t i = 0; i < spec.size; ++i) {
    const double draw = uniform(0, 1);
    const Regime regime = draw < spec.bonded                  ? Regime::bonded
                          : draw < spec.bonded + spec.sliding ? Regime::sliding
                                                              : Regime::sticking;
    const double du_n = spec.normal_step * uniform(-1, 1);
    double du_s = sign() * spec.shear_step * uniform(0.5, 2);
    double dtheta = sign() * spec.rotation_step * uniform(0.5, 2);
    double fn, fs, m;  // the working forces after the preload (the law clamps the sliding ones)
    if (regime == Regime::bonded) {
      fn = uniform(-3e3, 5e3);  // tension down to 30 % of R_nb
      fs = uniform(-0.3, 0.3) * p[microcontact::parameters::rtb];
      if (uniform(0, 1) < spec.near_break)
        fs = (du_s > 0 ? 1 : -1) *
             (p[microcontact::parameters::rtb] - 0.5 * p[microcontact::parameters::ks] * std::abs(du_s));
      m = uniform(-0.5, 0.5) * sixth_width * (spec.rnb + fn);  // half of M_0 of Eq. 9
    } else {
      fn = uniform(200, 5e3);
      const double share = regime == Regime::sliding ? 2.0 : 0.8;  // beyond the limits: the law clamps
      fs = uniform(-share, share) * p[microcontact::parameters::mu] * fn;
      m = uniform(-share, share) * sixth_width * fn;
      if (regime == Regime::sliding) {  // at both limits and driven on, in the direction of the force
        fs = (fs > 0 ? share : -share) * p[microcontact::parameters::mu] * fn;
        m = (m > 0 ? share : -share) * sixth_width * fn;
        du_s = (fs > 0 ? 1 : -1) * std::abs(du_s);
        dtheta = (m > 0 ? 1 : -1) * std::abs(dtheta);
      }
    }
    const double overlap = fn / p[microcontact::parameters::kn];
    b.regime[i] = regime;
    b.preload[i].overlap = T(overlap);
    b.preload[i].d_shear = T(fs / p[microcontact::parameters::ks]);
    b.preload[i].d_rotation = T(m / kr);
    const double repeat = regime == Regime::sliding ? 1 : -1;
    const std::array<double, 2> step_du_n{du_n, -du_n};
    const std::array<double, 2> step_du_s{du_s, repeat * du_s};
    const std::array<double, 2> step_dtheta{dtheta, repeat * dtheta};
    const std::array<double, 2> step_overlap{overlap + du_n, overlap};
    for (int k = 0; k < 2; ++k) {
      auto& step = b.steps[k];
      step.overlap[i] = T(step_overlap[k]);
      step.d_shear[i] = T(step_du_s[k]);
      step.d_rotation[i] = T(step_dtheta[k]);
      step.normal_velocity[i] = T(step_du_n[k] / spec.dt);
      step.shear_velocity[i] = T(step_du_s[k] / spec.dt);
      step.effective_mass[i] = T(spec.effective_mass);
    }
  }
  return b;
}

/// The first `n` contacts of `b`, the bonded ones first (in their order), then the others: the order
/// of a host that keeps its bonded contacts apart, so that the bonded/unbonded branch is predictable.
template <class Batch>
Batch grouped_by_bond(const Batch& b, std::size_t n) {
  std::vector<std::size_t> order(n);
  std::iota(order.begin(), order.end(), std::size_t(0));
  std::stable_partition(order.begin(), order.end(), [&b](std::size_t i) { return b.regime[i] == Regime::bonded; });
  Batch g = b;
  g.for_each_array([&order](auto& v) {
    std::remove_reference_t<decltype(v)> picked(order.size());
    for (std::size_t k = 0; k < order.size(); ++k) picked[k] = v[order[k]];
    v = std::move(picked);
  });
  return g;
}

}  // namespace microcontact::bench
