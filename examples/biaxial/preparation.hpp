/// @brief Stages 1-4 of the paper's section 2.4: generation, equilibrium, isotropic confinement,
/// removal of floating disks, bonds on all contacts (docs/biaxial.md).
#pragma once

#include <chrono>
#include <cmath>
#include <cstdint>
#include <random>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

#include "dem2d/world.hpp"
#include "grading.hpp"
#include "microcontact/contact_law.hpp"
#include "microcontact/time_step.hpp"
#include "options.hpp"
#include "placement.hpp"
#include "progress.hpp"
#include "sample_box.hpp"

namespace biaxial {

/// Fujian standard sand (An et al. 2018, Table 1) and the sample of section 2.4.
struct Sand {
  static constexpr double uniformity = 1.543;  ///< C_u
  static constexpr double curvature = 1.014;   ///< C_c
  static constexpr double density = 2650;      ///< quartz grains, kg/m^3 (assumed: the paper gives only dry densities)
  static constexpr double width = 0.0391;      ///< m
  static constexpr double height = 0.080;      ///< m
};

struct Preparation {
  Grading grading;                   ///< the curve, scaled to the disks as generated
  GradingCoefficients coefficients;  ///< measured on the generated disks
  double d10 = 0, d30 = 0, d60 = 0;  ///< m, of the generated disks (before expansion)
  int generated = 0, removed = 0;
  std::size_t bonded = 0;
  double expansion = 0;     ///< final radius / radius at placement
  double porosity = 0;      ///< after confinement, 2D (1 - disk area / box area)
  double mean_radius = 0;   ///< m, of the disks kept
  double dt = 0;            ///< s
  std::uint64_t steps = 0;  ///< all preparation stages
  double seconds = 0;
  double unbalanced_ratio = 1;  ///< at the end of confinement: mean resultant / mean contact force
  double stress_error = 1;      ///< at the end of confinement: max |sigma_wall / sigma_c - 1|
  bool confined = false;        ///< the confinement met its tolerance (else it stopped at its step limit)
};

namespace detail {

/// Unbalanced-force ratio: mean |resultant on a disk| / mean compressive contact force (PFC's "ratio").
template <class World>
double unbalanced_ratio(const World& w) {
  const auto& p = w.particles();
  double resultant = 0;
  for (std::size_t i = 0; i < p.size(); ++i) resultant += std::hypot(double(p.fx[i]), double(p.fy[i]));
  double contact = 0;
  std::size_t n = 0;
  for (const auto& c : w.pair_contacts()) {
    const double fn = double(w.pair_law().normal_force(c.state));
    if (fn > 0) contact += fn, ++n;
  }
  if (n == 0 || contact == 0) return 1;
  return (resultant / double(p.size())) / (contact / double(n));
}

template <class World>
void set_servo(World& w, std::size_t wall, double stress, double max_speed) {
  using T = typename World::Scalar;
  auto& s = w.walls()[wall].servo;
  s.active = true;
  s.target_stress = T(stress);
  s.relaxation = T(0.5);
  s.max_speed = T(max_speed);
}

}  // namespace detail

/// Stage 1a: the diameters of `o.particles` disks drawn from the grading fitted to Fujian sand and
/// scaled so that they fill the sample at `o.porosity` (m). Uses its own random stream of `o.seed`.
inline std::vector<double> sample_diameters(const Options& o) {
  std::mt19937_64 rng(o.seed);
  std::vector<double> d = Grading::fit(Sand::uniformity, Sand::curvature).sample(o.particles, rng);
  scale_to_area(d, Sand::width * Sand::height, 1 - o.porosity);
  return d;
}

/// Runs stages 1-4 into `world` (empty on entry, its laws and settings chosen by the caller):
/// (1) disks drawn from the grading, scaled to fill the box at `o.porosity`, placed at random with
/// radii shrunk to an area fraction of 0.45, then grown back (radius expansion, frictionless, in the
/// fixed box) until the walls feel the confining pressure; (2) servo walls hold `o.confining_mpa`
/// on all four sides with friction on until the stresses are within 1 % and the unbalanced-force
/// ratio is below 1 %; (3) disks with fewer than 2 contacts are removed (one pass); (4) a bond on
/// every disk-disk contact.
template <class World>
Preparation prepare(World& world, const Options& o, const std::vector<double>& d, Progress& progress) {
  using T = typename World::Scalar;
  const auto start = std::chrono::steady_clock::now();
  Preparation prep;
  std::mt19937_64 rng(o.seed ^ 0x9e3779b97f4a7c15ull);  // the placement's stream

  // Stage 1: random placement of the disks `d` (diameters, m).
  prep.coefficients = grading_coefficients(d);
  prep.d10 = passing_diameter(d, 0.1), prep.d30 = passing_diameter(d, 0.3), prep.d60 = passing_diameter(d, 0.6);
  prep.grading = Grading::fit(Sand::uniformity, Sand::curvature);
  const double scale = prep.d60 / prep.grading.diameter_at(0.6);  // the curve at the sample's size
  prep.grading.d_min *= scale;
  prep.grading.d_max *= scale;
  const double d_low = *std::min_element(d.begin(), d.end());
  prep.generated = int(d.size());
  const double placed_fraction = 0.45;
  const double shrink = std::sqrt(placed_fraction / (1 - o.porosity));
  std::vector<double> r(d.size());
  for (std::size_t i = 0; i < d.size(); ++i) r[i] = 0.5 * shrink * d[i];
  progress.note("placing " + std::to_string(o.particles) + " disks");
  const std::vector<Point> at = place_disks(r, Sand::width, Sand::height, rng);

  // The time step: a fraction of the critical step of the smallest disk at its nominal size, with the
  // run's own laws (the rolling spring K_n B^2 / 12 counts); taken again after the expansion.
  const double r_min = 0.5 * d_low;
  const T mass = T(Sand::density * 3.14159265358979323846 * r_min * r_min * double(world.settings().thickness));
  const auto small = microcontact::Body<T>::disk(mass, T(r_min));
  prep.dt = o.preparation_dt_fraction() *
            double(std::min(microcontact::critical_time_step(small, small, world.pair_law()),
                            microcontact::critical_time_step(small, microcontact::Body<T>::wall(), world.wall_law())));

  // Stage 1b: equilibrium by radius expansion in the fixed box, frictionless (dense and isotropic).
  using Frictionless = microcontact::ContactLaw<T, microcontact::LinearNormal, microcontact::NoTangential>;
  microcontact::Parameters<T> frictionless;
  frictionless.kn = world.pair_law().normal_stiffness();
  dem2d::Settings<T> settings = world.settings();
  settings.time_step = T(prep.dt);
  dem2d::World<Frictionless, Frictionless> gen{Frictionless{frictionless}, Frictionless{frictionless}, settings};
  for (std::size_t i = 0; i < r.size(); ++i) gen.add_disk(T(at[i].x), T(at[i].y), T(r[i]), T(Sand::density));
  add_box(gen, Sand::width, Sand::height);
  const double target = o.confining_mpa * 1e6;
  const int chunk = 20;                                             // steps between radius updates
  const double fast = std::pow(1 / shrink, double(chunk) / 15000);  // full size in about 15,000 steps
  const double slow = 1 + 0.2 * target * double(world.settings().thickness) / double(frictionless.kn);
  double grown = 1;
  progress.stage("expansion");
  for (std::uint64_t k = 0;; k += chunk) {
    gen.run(chunk);
    const double p = measure_box(gen).mean_stress();
    progress.update(std::min(1.0, std::log(grown) / std::log(1 / shrink)), k, 0);
    // Growth slows as the walls feel the pressure (the packing must have time to rearrange), down to
    // a tenth of the confining overlap per update (u_n / r = 2 sigma_c t / K_n); it stops when the
    // walls feel the confining pressure: the sizes are then set by jamming, not by the nominal porosity.
    if (p >= target) break;
    const double free = std::pow(std::max(0.0, 1 - p / target), 2);
    grown *= std::max(slow, 1 + (fast - 1) * free);
    for (std::size_t i = 0; i < r.size(); ++i) gen.set_radius(i, T(r[i] * grown));
    if (k > 1000000) throw std::runtime_error("radius expansion did not reach the confining pressure");
  }
  prep.expansion = grown * shrink;
  prep.steps += gen.steps();

  // Stage 2: isotropic confinement by servo walls, with the run's laws (friction on, no bonds yet).
  const auto& gp = gen.particles();
  for (std::size_t i = 0; i < gp.size(); ++i) world.add_disk(gp.x[i], gp.y[i], gp.radius[i], T(Sand::density));
  add_box(world, Sand::width, Sand::height);
  prep.dt = o.preparation_dt_fraction() * double(world.critical_time_step());
  world.settings().time_step = T(prep.dt);
  for (std::size_t w = 0; w < 4; ++w) detail::set_servo(world, w, target, 0.02);
  const auto confine = [&](std::uint64_t min_steps, std::uint64_t max_steps) {
    progress.stage("confinement");
    for (std::uint64_t k = 0; k < max_steps; k += 200) {
      world.run(200);
      progress.update(double(k) / double(max_steps), k, 0);
      if (k < min_steps) continue;
      prep.unbalanced_ratio = detail::unbalanced_ratio(world);
      prep.stress_error = 0;
      for (std::size_t w = 0; w < 4; ++w)
        prep.stress_error = std::max(prep.stress_error, std::abs(double(world.wall_stress(w)) / target - 1));
      if (prep.unbalanced_ratio < 0.01 && prep.stress_error < 0.01) return true;
    }
    return false;
  };
  prep.confined = confine(2000, 40000);

  // Stage 3: floating disks (fewer than 2 contacts), removed in one pass as in PFC.
  {
    const std::vector<int> n = world.coordination();
    std::vector<bool> remove(n.size());
    for (std::size_t i = 0; i < n.size(); ++i) prep.removed += (remove[i] = n[i] < 2);
    if (prep.removed > 0) world.remove_particles(remove);
  }
  if (prep.removed > 0) prep.confined = confine(1000, 20000) && prep.confined;

  // Stage 4: bonds on all contacts.
  prep.bonded = world.install_bonds(T(0));
  const BoxState box = measure_box(world);
  const auto& p = world.particles();
  double area = 0, radius = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    area += 3.14159265358979323846 * double(p.radius[i]) * double(p.radius[i]);
    radius += double(p.radius[i]);
  }
  prep.porosity = 1 - area / (box.width * box.height);
  prep.mean_radius = radius / double(p.size());
  prep.steps += world.steps();
  prep.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return prep;
}

}  // namespace biaxial
