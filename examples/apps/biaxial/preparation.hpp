/// @brief Stages 1-4 of the paper's section 2.4: generation, equilibrium, isotropic confinement,
/// removal of floating disks, bonds on all contacts (docs/biaxial.md).
#pragma once

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <random>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

#include "behaviour.hpp"
#include "conventions.hpp"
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
  Grading grading;                         ///< the curve, scaled to the disks as generated
  GradingCoefficients coefficients;        ///< measured on the generated disks
  GradingCoefficients final_coefficients;  ///< measured on the disks kept, as grown
  double d10 = 0, d30 = 0, d60 = 0;        ///< m, of the generated disks (before expansion)
  int generated = 0, removed = 0;
  std::size_t bonded = 0;
  double expansion = 0;     ///< final radius / radius at placement
  double porosity = 0;      ///< after confinement, 2D (1 - disk area / box area)
  double mean_radius = 0;   ///< m, of the disks kept
  double dt = 0;            ///< s
  std::uint64_t steps = 0;  ///< all preparation stages
  double seconds = 0;
  double unbalanced_ratio = 1;          ///< at the end of confinement: mean resultant / mean contact force
  double stress_error = 1;              ///< at the end of confinement: max |sigma_wall / sigma_c - 1|
  std::uint64_t confinement_steps = 0;  ///< steps of the servo stages (2 and after 3)
  int floating_compacted = 0;           ///< floating disks (--floater-contacts) after the generation (stage 2a)
  double porosity_compacted = 0;        ///< after the compaction (stage 2a)
  int floating = 0;                     ///< floating disks after the confinement with the run's laws (stage 2b)
  int grown = 0;                        ///< floating disks grown until they carried --floater-contacts
  double growth_max = 1;                ///< the largest radius growth of a floating disk
  double coordination = 0;              ///< mean contacts per disk (walls included) when bonds are installed
  int floating_left = 0;                ///< floating disks when bonds are installed
  bool confined = false;                ///< the confinement met its tolerance
  double occupied_area = 0;             ///< m^2, when bonds are installed (behaviour.hpp, cells of 2 mean diameters)
};

/// A preparation that did not reach its target: main() exits with status 5 and shears nothing.
struct preparation_error : std::runtime_error {
  using std::runtime_error::runtime_error;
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
double mean_radius(const World& w) {
  double sum = 0;
  for (const auto r : w.particles().radius) sum += double(r);
  return sum / double(w.particles().size());
}

/// The confinement's test: over a window of steps, the mean stress of every wall within 1 % of
/// `target` and the mean unbalanced-force ratio below 1 %. Runs windows until it holds or
/// `max_steps` have run; returns whether it held. Records the last window's figures in `prep`.
template <class World, class Tick>
bool confine(World& world, double target, std::uint64_t max_steps, Preparation& prep, Tick tick) {
  constexpr std::uint64_t window = 2000, sample = 20;  // a window: about one wave transit of the sample
  for (std::uint64_t k = 0; k < max_steps; k += window) {
    std::array<double, 4> stress{};
    double ratio = 0;
    for (std::uint64_t s = 0; s < window; s += sample) {
      world.run(sample);
      for (std::size_t w = 0; w < 4; ++w) stress[w] += double(world.wall_stress(w)) / double(window / sample);
      ratio += unbalanced_ratio(world) / double(window / sample);
      tick(k + s);
    }
    prep.confinement_steps += window;
    prep.unbalanced_ratio = ratio;
    prep.stress_error = 0;
    for (const double s : stress) prep.stress_error = std::max(prep.stress_error, std::abs(s / target - 1));
    if (prep.stress_error < 0.01 && prep.unbalanced_ratio < 0.01) return prep.confined = true;
  }
  return prep.confined = false;
}

inline std::string not_confined(const Preparation& prep, std::uint64_t max_steps) {
  char text[320];
  std::snprintf(text, sizeof text,
                "the confinement did not converge in %llu steps: a wall's mean stress is %.3g off the target "
                "(tolerance 0.01) and the unbalanced-force ratio %.3g (tolerance 0.01); raise "
                "--confinement-steps or check the parameters",
                (unsigned long long)max_steps, prep.stress_error, prep.unbalanced_ratio);
  return text;
}

/// A disk with fewer than `least` contacts (disks or walls) floats. PFC's floater (Potyondy and Cundall
/// 2004, the floater-elimination step of the material genesis) has fewer than 3: in 2D a disk needs 3
/// contacts to be held by forces that are not all in line (docs/biaxial.md, floaters).
inline bool floating(int contacts, int least) { return contacts < least; }

template <class World>
int count_floating(const World& w, int least) {
  int n = 0;
  for (const int c : w.coordination()) n += floating(c, least);
  return n;
}

/// 1 - disk area / box area (2D).
template <class World>
double porosity(const World& w) {
  double area = 0;
  for (const auto r : w.particles().radius) area += 3.14159265358979323846 * double(r) * double(r);
  const BoxState box = measure_box(w);
  return 1 - area / (box.width * box.height);
}

/// Stage 3, `--floaters delete`: every floating disk removed (the paper's "eliminated"); counts go to `prep`.
template <class World>
void remove_floaters(World& world, Preparation& prep, int least) {
  const std::vector<int> n = world.coordination();
  std::vector<bool> remove(n.size());
  for (std::size_t i = 0; i < n.size(); ++i)
    if (floating(n[i], least)) remove[i] = true, ++prep.removed;
  if (prep.removed > 0) world.remove_particles(remove);
}

/// The radius at which disk i touches its `n`-th nearest neighbour (disk or wall) with `overlap`, m.
template <class World>
double touching(const World& w, std::size_t i, int n, double overlap) {
  const auto& p = w.particles();
  const double xi = double(p.x[i]), yi = double(p.y[i]);
  std::vector<double> reach;
  for (std::size_t j = 0; j < p.size(); ++j)
    if (j != i) reach.push_back(std::hypot(double(p.x[j]) - xi, double(p.y[j]) - yi) - double(p.radius[j]));
  for (const auto& wall : w.walls())
    reach.push_back((xi - double(wall.point.x())) * double(wall.normal.x()) +
                    (yi - double(wall.point.y())) * double(wall.normal.y()));
  std::nth_element(reach.begin(), reach.begin() + (n - 1), reach.end());
  return reach[std::size_t(n - 1)] + overlap;
}

/// Stage 3, `--floaters grow`: floating disks (fewer than `least` contacts) grown until they carry
/// contacts, as PFC's floater elimination does: each grown to touch its `least` nearest neighbours with `overlap`, then
/// 2000 steps with the walls' servo on, and again for the disks left floating, for 10 passes; a disk that would need
/// more than 1.5 times its radius, or floats after the passes, is removed. Counts go to `prep`.
template <class World>
void grow_floaters(World& world, Preparation& prep, double overlap, int least) {
  using T = typename World::Scalar;
  constexpr double limit = 1.5;
  constexpr int passes = 10;
  const auto& radius = world.particles().radius;
  const std::vector<double> r0(radius.begin(), radius.end());
  std::vector<bool> remove(r0.size());
  for (int pass = 0;; ++pass) {
    const std::vector<int> n = world.coordination();
    int left = 0;
    for (std::size_t i = 0; i < n.size(); ++i) {
      if (!floating(n[i], least) || remove[i]) continue;
      ++left;
      const double r = touching(world, i, least, overlap);
      if (pass == passes || r > limit * r0[i])
        remove[i] = true;
      else if (r > double(radius[i]))
        world.set_radius(i, T(r));
    }
    if (left == 0 || pass == passes) break;
    world.run(2000);
  }
  for (std::size_t i = 0; i < r0.size(); ++i) {
    const double growth = double(radius[i]) / r0[i];
    if (remove[i])
      ++prep.removed;
    else if (growth > 1)
      ++prep.grown, prep.growth_max = std::max(prep.growth_max, growth);
  }
  if (prep.removed > 0) world.remove_particles(remove);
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
  const int n = o.particles > 0
                    ? o.particles
                    : particles_from_grading(Sand::width * Sand::height, o.porosity, Sand::uniformity, Sand::curvature);
  std::vector<double> d = Grading::fit(Sand::uniformity, Sand::curvature).sample(n, rng);
  scale_to_area(d, Sand::width * Sand::height, 1 - o.porosity);
  return d;
}

/// Runs stages 1-4 into `world` (empty on entry, its laws and settings chosen by the caller):
/// (1) disks drawn from the grading, scaled to fill the box at `o.porosity`, placed at random with
/// radii shrunk to an area fraction of 0.45, then grown back (radius expansion in the frictionless box, at
/// `o.compaction_friction`, by default Table 3's: the paper's grains generated with their own friction)
/// until the walls feel the confining pressure; (2a) servo walls hold
/// `o.confining` on all four sides at the compaction friction until equilibrium: every wall's
/// stress, averaged over a window, within 1 % and the unbalanced-force ratio below 1 %
/// (detail::confine); (2b) the same with the run's laws (Table 3 friction); (3) the floating disks
/// (fewer than `o.floater_contacts`) deleted, the paper's "eliminated", grown until they carry contacts
/// (detail::grow_floaters) or kept (`o.floaters`), and the
/// servo to equilibrium again, else preparation_error; (4) a bond on every disk-disk contact.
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
  progress.note("placing " + std::to_string(d.size()) + " disks");
  const std::vector<Point> at = place_disks(r, Sand::width, Sand::height, rng);

  // The time step: a fraction of the critical step of the smallest disk at its nominal size, with the
  // run's own laws (the rolling spring K_n B^2 / 12 counts); taken again after the expansion.
  const double r_min = 0.5 * d_low;
  const T mass = T(Sand::density * 3.14159265358979323846 * r_min * r_min * double(world.settings().thickness));
  const auto small = microcontact::Body<T>::disk(mass, T(r_min));
  prep.dt = o.preparation_dt_fraction() *
            double(std::min(microcontact::critical_time_step(small, small, world.pair_law()),
                            microcontact::critical_time_step(small, microcontact::Body<T>::wall(), world.wall_law())));

  // Stage 1b: radius expansion in the fixed box at the compaction friction, until the walls feel the
  // confining pressure.
  using Compaction = microcontact::ContactLaw<T, microcontact::LinearNormal, microcontact::CoulombTangential>;
  microcontact::Parameters<T> compaction;
  compaction.set(microcontact::parameters::kn, world.pair_law().normal_stiffness());
  compaction.set(microcontact::parameters::ks, compaction[microcontact::parameters::kn]);
  compaction.set(microcontact::parameters::mu, T(o.compaction_friction));
  dem2d::Settings<T> settings = world.settings();
  settings.time_step = T(prep.dt);
  dem2d::World<Compaction, Compaction> gen{Compaction{compaction}, Compaction{compaction}, settings};
  for (std::size_t i = 0; i < r.size(); ++i) gen.add_disk(T(at[i].x), T(at[i].y), T(r[i]), T(Sand::density));
  add_box(gen, Sand::width, Sand::height);
  const double target = o.confining * 1e6;
  const int chunk = 20;                                             // steps between radius updates
  const double fast = std::pow(1 / shrink, double(chunk) / 15000);  // full size in about 15,000 steps
  const double slow =
      1 + 0.2 * target * double(world.settings().thickness) / double(compaction[microcontact::parameters::kn]);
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

  // The servo's speed limit: a tenth of a typical contact overlap (sigma_c d_mean t / K_n) per step,
  // a guard against a wall with few contacts, well above what the gain asks once the walls are loaded.
  const double overlap = target * 2 * detail::mean_radius(gen) * double(world.settings().thickness) /
                         double(world.wall_law().normal_stiffness());
  const auto confine = [&](auto& w, std::uint64_t max_steps) {
    progress.stage("confinement");
    for (std::size_t k = 0; k < 4; ++k) detail::set_servo(w, k, target, 0.1 * overlap / prep.dt);
    return detail::confine(w, target, max_steps, prep,
                           [&](std::uint64_t k) { progress.update(double(k) / double(max_steps), k, 0); });
  };
  // Stage 2a: isotropic compaction by the servo walls at the compaction friction, to equilibrium: the
  // packing settles as dense as that friction lets it (frictionless: random close packing).
  confine(gen, o.confinement_steps);
  prep.floating_compacted = detail::count_floating(gen, o.floater_contacts);
  prep.porosity_compacted = detail::porosity(gen);
  prep.steps += gen.steps();

  // Stage 2b: the run's laws (Table 3 friction, no bonds yet), servo walls to equilibrium again.
  const auto& gp = gen.particles();
  for (std::size_t i = 0; i < gp.size(); ++i) world.add_disk(gp.x[i], gp.y[i], gp.radius[i], T(Sand::density));
  add_box(world, Sand::width, Sand::height);
  for (std::size_t k = 0; k < 4; ++k) world.walls()[k].point = gen.walls()[k].point;
  prep.dt = o.preparation_dt_fraction() * double(world.critical_time_step());
  world.settings().time_step = T(prep.dt);
  confine(world, o.confinement_steps);

  // Stage 3: the floating disks (fewer than --floater-contacts) deleted, grown until they carry contacts, or kept.
  progress.stage("floaters");
  prep.floating = detail::count_floating(world, o.floater_contacts);
  if (o.floaters == FloaterRule::grow) {
    detail::grow_floaters(world, prep, overlap, o.floater_contacts);
  } else if (o.floaters == FloaterRule::remove) {
    detail::remove_floaters(world, prep, o.floater_contacts);
  }
  if (!confine(world, o.confinement_steps)) throw preparation_error(detail::not_confined(prep, o.confinement_steps));

  // Stage 4: bonds on all contacts.
  prep.bonded = world.install_bonds(T(0));
  const auto& p = world.particles();
  double radius = 0;
  std::vector<double> kept(p.size());
  for (std::size_t i = 0; i < p.size(); ++i) {
    kept[i] = 2 * double(p.radius[i]);
    radius += double(p.radius[i]);
  }
  prep.porosity = detail::porosity(world);
  prep.final_coefficients = grading_coefficients(kept);
  double contacts = 0;
  for (const int n : world.coordination()) contacts += n, prep.floating_left += detail::floating(n, o.floater_contacts);
  prep.coordination = contacts / double(p.size());
  prep.mean_radius = radius / double(p.size());
  prep.occupied_area = occupied_area(disk_centres(world), 4 * prep.mean_radius);
  prep.steps += world.steps();
  prep.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return prep;
}

}  // namespace biaxial
