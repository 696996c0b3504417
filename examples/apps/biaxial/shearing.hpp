/// @brief Stage 5 of the paper's section 2.4: platens at a constant strain rate, side walls holding the
/// confining pressure, with the table rows and the snapshots for the pictures (docs/biaxial.md).
#pragma once

#include <sys/resource.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <type_traits>
#include <utility>
#include <vector>

#include "dem2d/world.hpp"
#include "options.hpp"
#include "pictures.hpp"
#include "progress.hpp"
#include "report.hpp"
#include "sample_box.hpp"

namespace biaxial {

struct Shearing {
  std::vector<Row> rows;
  std::vector<std::array<std::uint64_t, microcontact::failure_mode_count>> cracks_by_mode;  ///< per row
  std::vector<Snapshot> snapshots;  ///< at `snapshot_strains` that the run reached
  double strain_rate = 0;           ///< 1/s
  double platen_speed = 0;          ///< m/s, each platen
  double inertial_number_max = 0;   ///< I = eps_dot d_mean sqrt(rho / p), over the output rows
  std::uint64_t steps = 0;
  double seconds = 0;
  double cpu_seconds = 0;           ///< user + system time of the process over the stage (the machine may be shared)
  double rnb_min = 0, rnb_max = 0;  ///< R_nb handed to the laws, N
  dem2d::Energy energy;             ///< at the end
  // The loop's own bookkeeping, for a continuation from a checkpoint (checkpoint.hpp).
  bool started = false;   ///< the platens and servos are set and the tallies restarted
  double h0 = 0, a0 = 0;  ///< box height and area when shearing began, m, m^2
  double next_row = 0;    ///< axial strain of the next table row
};

/// shear()'s default for what runs after each step: nothing.
struct NoHook {
  void operator()(Shearing&) const noexcept {}
};

/// User + system CPU time of this process so far, s.
inline double cpu_seconds() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return double(u.ru_utime.tv_sec + u.ru_stime.tv_sec) + 1e-6 * double(u.ru_utime.tv_usec + u.ru_stime.tv_usec);
}

inline const std::vector<double>& snapshot_strains() {
  static const std::vector<double> s{0.01, 0.04, 0.09, 0.15};  // the paper's Figs. 14-15
  return s;
}

/// The side walls' speed limit, as a fraction of the smallest radius per step.
inline constexpr double side_wall_step = 0.01;

template <class World>
double smallest_radius(const World& world) {
  const auto& r = world.particles().radius;
  return double(*std::min_element(r.begin(), r.end()));
}

/// Whether the last row is `strain` (> 0) of axial strain past the row of the largest deviatoric stress.
inline bool past_peak(const std::vector<Row>& rows, double strain) {
  if (!(strain > 0) || rows.empty()) return false;
  const auto peak = std::max_element(rows.begin(), rows.end(), [](const Row& a, const Row& b) {
    return a.deviatoric_stress_mpa < b.deviatoric_stress_mpa;
  });
  return rows.back().axial_strain - peak->axial_strain >= strain - 1e-12;
}

namespace detail {
/// A microcrack where its bond's disks are now: the contact point x_i + (r_i - u_n / 2) n of the pair
/// (the point where it broke, recorded by dem2d, once its disks have moved with the sample), or the
/// disk's point on the wall. After the side walls detach, disks move far from the box's affine strain.
template <class World>
std::pair<double, double> crack_place(const World& world, const dem2d::Microcrack<typename World::T>& c) {
  if (!c.tracked) return {double(c.x), double(c.y)};
  const auto& p = world.particles();
  const double xi = double(p.x[c.i]), yi = double(p.y[c.i]), ri = double(p.radius[c.i]);
  if (c.wall) {
    const auto& n = world.walls()[c.j].normal;
    return {xi - double(n.x()) * ri, yi - double(n.y()) * ri};
  }
  const double dx = double(p.x[c.j]) - xi, dy = double(p.y[c.j]) - yi, d = std::hypot(dx, dy);
  if (!(d > 0)) return {xi, yi};
  const double arm = ri - 0.5 * (ri + double(p.radius[c.j]) - d);
  return {xi + arm * dx / d, yi + arm * dy / d};
}

template <class World>
Snapshot snapshot(const World& world, double strain) {
  Snapshot s;
  s.strain = strain;
  const auto& w = world.walls();
  s.left = side_place(world, left), s.right = side_place(world, right);  // the segments' mean places
  s.bottom = double(w[bottom].point.y()), s.top = double(w[top].point.y());
  for (WallIndex side_wall : {left, right})
    for (std::size_t k : side(world, side_wall))
      if (w[k].segment)
        s.segments.push_back({double(w[k].point.x()), s.bottom + double(w[k].share[0]) * (s.top - s.bottom),
                              s.bottom + double(w[k].share[1]) * (s.top - s.bottom)});
  const auto& p = world.particles();
  s.disks.reserve(p.size());
  for (std::size_t i = 0; i < p.size(); ++i) s.disks.push_back({double(p.x[i]), double(p.y[i]), double(p.radius[i])});
  for (const auto& c : world.pair_contacts()) {
    const double fn = double(world.pair_law().normal_force(c.state));
    if (fn != 0) s.forces.push_back({double(p.x[c.i]), double(p.y[c.i]), double(p.x[c.j]), double(p.y[c.j]), fn});
  }
  for (const auto& c : world.microcracks()) {
    const auto [x, y] = crack_place(world, c);
    s.cracks.push_back({x, y, c.mode});
  }
  return s;
}
}  // namespace detail

/// Shears the prepared sample to `o.strain_end` (or `o.stop_past_peak` past the peak). The strain rate is chosen so
/// that the inertial number would reach `o.inertial_number` only if the mean stress fell to half the confining
/// pressure: eps_dot = I / (d_mean sqrt(2 rho / sigma_c)) (under compression the mean stress stays
/// near or above sigma_c, but dips below it for a moment when many bonds break at once). `strength(eps)`
/// gives R_nb at the axial strain eps, evaluated once per step. Energies count from here.
/// `resumed`: a shearing continued from a checkpoint (with its World); `after_step(out)` runs after each
/// step (out.seconds and out.cpu_seconds are its to set, e.g. before a checkpoint).
template <class World, class Strength, class AfterStep = NoHook>
Shearing shear(World& world, const Options& o, double d_mean, double density, Strength strength, Progress& progress,
               Shearing resumed = {}, AfterStep after_step = {}) {
  using T = typename World::Scalar;
  const auto start = std::chrono::steady_clock::now();
  const double cpu_start = cpu_seconds();
  Shearing out = std::move(resumed);
  const double seconds_before = out.seconds, cpu_before = out.cpu_seconds;
  auto& w = world.walls();
  if (!out.started) {
    const double sigma_c = o.confining * 1e6;
    out.strain_rate = o.inertial_number / (d_mean * std::sqrt(2 * density / sigma_c));
    const BoxState box0 = measure_box(world);
    out.h0 = box0.height, out.a0 = box0.width * box0.height;
    out.platen_speed = 0.5 * out.strain_rate * out.h0;
    w[bottom].servo.active = w[top].servo.active = false;
    w[bottom].velocity = dem2d::Vector2<T>(T(0), T(out.platen_speed));
    w[top].velocity = dem2d::Vector2<T>(T(0), T(-out.platen_speed));
    // The side walls' servo (PFC's gain, dem2d::Servo) capped only by what keeps the step stable: a
    // wall moves at most `side_wall_step` of the smallest radius per step, so that it can follow the
    // sample's bulge after the peak and hold sigma_3 (a cap tied to the strain rate made it a ram).
    // Segmented side walls (--side-walls segmented) replace the rigid ones here, at the place and servo the
    // preparation left them: each segment is servo-held on its own, under the same gain and cap.
    for (std::size_t s : {std::size_t(left), std::size_t(right)}) {
      w[s].servo.target_stress = T(sigma_c);
      w[s].servo.max_speed = T(side_wall_step * smallest_radius(world) / double(world.settings().time_step));
    }
    if (o.side_walls == SideWalls::segmented) segment_side_walls(world, o.side_segments);
    world.reset_energy();
    out.rnb_min = 1e300, out.rnb_max = 0;
    out.started = true;
  }
  const double h0 = out.h0, a0 = out.a0;

  const double row_every = std::min(0.001, o.strain_end / 10);  // the same rows for any run of 1 % or more
  const double dt = double(world.settings().time_step);
  const std::uint64_t expected = std::uint64_t(o.strain_end / out.strain_rate / dt) + 1;
  out.rows.reserve(std::size_t(o.strain_end / row_every) + 8);
  out.cracks_by_mode.reserve(out.rows.capacity());
  std::size_t next_snapshot = out.snapshots.size();
  double& next_row = out.next_row;
  progress.stage("shearing");
  const auto row = [&](double strain) {
    const BoxState b = measure_box(world);
    const dem2d::Energy e = world.energy();
    Row r;
    r.axial_strain = strain;
    r.deviatoric_stress_mpa = b.deviatoric() * 1e-6;
    r.volumetric_strain = 1 - b.width * b.height / a0;
    long cracks = 0;
    for (auto n : world.failures()) cracks += long(n);
    r.microcracks = cracks;
    r.e_boundary = e.boundary;
    r.e_strain = e.strain;
    r.e_friction = e.slip;
    r.e_rolling = e.rolling;
    r.e_kinetic = e.kinetic;
    r.e_bond = e.bond_total();
    r.e_damping = e.damping();
    r.e_residual = e.residual();
    r.rnb = double(strength(T(strain)));
    r.sigma_3_mpa = b.sigma_lateral * 1e-6;
    for (WallIndex s : {left, right})
      for (std::size_t k : side(world, s))
        r.side_wall_speed_share =
            std::max(r.side_wall_speed_share, std::abs(double(w[k].velocity.x())) / double(w[k].servo.max_speed));
    out.rows.push_back(r);
    out.cracks_by_mode.push_back(world.failures());
    if (b.mean_stress() > 0)
      out.inertial_number_max =
          std::max(out.inertial_number_max, out.strain_rate * d_mean * std::sqrt(density / b.mean_stress()));
    out.energy = e;
  };
  double strain = 0;
  for (;;) {
    strain = 1 - double(w[top].point.y() - w[bottom].point.y()) / h0;
    if (strain >= next_row - 1e-12) {
      row(strain);
      next_row += row_every;
    }
    const auto& targets = snapshot_strains();
    if (next_snapshot < targets.size() && targets[next_snapshot] <= o.strain_end + 1e-12 &&
        strain >= targets[next_snapshot] - 1e-9) {
      out.snapshots.push_back(detail::snapshot(world, strain));
      ++next_snapshot;
    }
    if (strain >= o.strain_end - 1e-12 || past_peak(out.rows, o.stop_past_peak)) break;
    const T rnb = strength(T(strain));
    out.rnb_min = std::min(out.rnb_min, double(rnb));
    out.rnb_max = std::max(out.rnb_max, double(rnb));
    world.set_rnb(rnb);
    world.step();
    ++out.steps;
    progress.update(double(out.steps) / double(expected), out.steps, strain);
    after_step(out);
  }
  if (out.rows.back().axial_strain < strain) row(strain);
  out.seconds = seconds_before + std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  out.cpu_seconds = cpu_before + cpu_seconds() - cpu_start;
  return out;
}

}  // namespace biaxial
