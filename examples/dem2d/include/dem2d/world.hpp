/// @brief The reference 2D integrator: disks and rigid walls under a microcontact law, with its energy budget
/// (docs/integrator.md).
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <string>
#include <type_traits>
#include <vector>

#include "dem2d/cell_list.hpp"
#include "dem2d/contact_list.hpp"
#include "dem2d/energy.hpp"
#include "dem2d/local_damping.hpp"
#include "dem2d/microcrack.hpp"
#include "dem2d/particles.hpp"
#include "dem2d/wall.hpp"
#include "microcontact/contact_law.hpp"
#include "microcontact/error.hpp"
#include "microcontact/kinematics.hpp"
#include "microcontact/ledger.hpp"
#include "microcontact/time_step.hpp"

#if defined(__GNUC__) || defined(__clang__)
#define DEM2D_FLATTEN __attribute__((flatten))
#else
#define DEM2D_FLATTEN
#endif
// Before a loop whose iterations touch disjoint elements of distinct arrays: vectorise it without alias checks.
// GCC only: Clang's `loop vectorize(assume_safety)` is an order that warns where it cannot be kept (under the
// sanitizers' checks, an error with -Werror), and without it Clang's cost model leaves the loop scalar.
#if defined(__GNUC__) && !defined(__clang__)
#define DEM2D_INDEPENDENT_ITERATIONS _Pragma("GCC ivdep")
#else
#define DEM2D_INDEPENDENT_ITERATIONS
#endif

namespace dem2d {

/// Scene settings. Changing them between steps is allowed.
template <class T>
struct Settings {
  T thickness = T(1);  ///< disk thickness, m (PFC2D's unit thickness)
  T time_step = T(0);  ///< s; 0: `safety` x critical_time_step(), fixed at the first step
  T safety = T(0.2);   ///< fraction of the critical step of the stiffest contact
  /// Cundall's alpha, declared in local_damping.hpp (PFC's default 0.7; 0 for energy tests)
  T local_damping = T(parameters::local_damping.default_value);
  Vector2<T> gravity = Vector2<T>::Zero();  ///< body force per unit mass, m/s^2
  T skin = T(0);                            ///< neighbour-list skin, m; 0: half the smallest radius
};

/// Disks and walls advanced by centred differences (PFC's scheme, docs/integrator.md):
///   v(t + dt/2) = v(t - dt/2) + dt F(t) / m,   x(t + dt) = x(t) + dt v(t + dt/2),
/// with the contact increments of step t taken as v(t - dt/2) dt (microcontact::disk_disk, disk_wall).
/// PairLaw and WallLaw are microcontact::ContactLaw compositions of one scalar; Ledger is
/// microcontact::NullLedger (no energy tallies at all) or microcontact::EnergyLedger<double>.
template <class PairLaw, class WallLaw = microcontact::FrictionlessContact<typename PairLaw::Scalar>,
          class Ledger = microcontact::NullLedger>
class World {
 public:
  using Scalar = typename PairLaw::Scalar;
  using T = Scalar;
  using PairState = typename PairLaw::State;
  using WallState = typename WallLaw::State;
  using LedgerType = Ledger;
  static_assert(std::is_same_v<T, typename WallLaw::Scalar>, "pair and wall laws must share the scalar");

  explicit World(PairLaw pair_law = PairLaw{}, WallLaw wall_law = WallLaw{}, Settings<T> settings = {})
      : pair_law_(pair_law), wall_law_(wall_law), settings_(settings) {}

  // --- scene -----------------------------------------------------------------------------------------------

  /// The disks. Velocities and spins may be set freely between steps; after moving disks by hand
  /// (positions), call refresh_neighbours().
  Particles<T>& particles() noexcept { return particles_; }
  const Particles<T>& particles() const noexcept { return particles_; }
  /// Rebuilds the neighbour lists at the next step.
  void refresh_neighbours() noexcept { dirty_ = true; }
  /// Adds a disk at rest (mass from `density` and Settings::thickness, read now); returns its index.
  std::size_t add_disk(T x, T y, T radius, T density) {
    dirty_ = true;
    return particles_.add(x, y, radius, density, settings_.thickness);
  }
  /// Sets a radius (mass and inertia follow), e.g. for radius expansion during generation.
  void set_radius(std::size_t i, T radius) {
    dirty_ = true;
    particles_.set_radius(i, radius, settings_.thickness);
  }
  /// Adds a wall through `point` with `normal` (normalised here) pointing into the domain; returns its index.
  std::size_t add_wall(const Vector2<T>& point, const Vector2<T>& normal) {
    microcontact::detail::require_positive("wall normal length", normal.norm());
    RigidWall<T> w;
    w.point = point;
    w.normal = normal.normalized();
    walls_.push_back(w);
    moved_velocity_.push_back(Vector2<T>::Zero());
    previous_force_.push_back(Vector2<T>::Zero());
    wall_exact_.push_back(w.point.template cast<double>());
    dirty_ = true;
    return walls_.size() - 1;
  }
  std::vector<RigidWall<T>>& walls() noexcept { return walls_; }
  const std::vector<RigidWall<T>>& walls() const noexcept { return walls_; }
  /// Removes the disks with `remove[i]` true (e.g. floating ones) and their contacts; indices shift down.
  void remove_particles(const std::vector<bool>& remove) {
    if (remove.size() != particles_.size())
      throw microcontact::invalid_parameter("remove mask size", double(remove.size()), "the number of disks");
    std::vector<bool> keep(remove.size());
    for (std::size_t i = 0; i < remove.size(); ++i) keep[i] = !remove[i];
    const std::vector<long> index = particles_.compact(keep);
    std::vector<long> same(walls_.size());
    for (std::size_t w = 0; w < same.size(); ++w) same[w] = long(w);
    pairs_.renumber(index, index);
    wall_contacts_.renumber(index, same);
    for (Microcrack<T>& c : cracks_) {
      const long i = index[c.i], j = c.wall ? long(c.j) : index[c.j];
      c.tracked = c.tracked && i >= 0 && j >= 0;
      if (c.tracked) c.i = std::uint32_t(i), c.j = std::uint32_t(j);
    }
    dirty_ = true;
  }

  Settings<T>& settings() noexcept { return settings_; }
  const Settings<T>& settings() const noexcept { return settings_; }
  const PairLaw& pair_law() const noexcept { return pair_law_; }
  const WallLaw& wall_law() const noexcept { return wall_law_; }

  /// R_nb for the coming steps, N (the host evaluates Eq. 12 at the current strain once per step).
  void set_rnb(T value) {
    microcontact::require(microcontact::parameters::rnb, value);
    context_.rnb = value;
  }
  const microcontact::StepContext<T>& context() const noexcept { return context_; }

  // --- time --------------------------------------------------------------------------------------------------

  /// The critical step of the stiffest contact: the smallest disk against another like it and against
  /// a wall (microcontact::critical_time_step). A packing needs `safety` on top (docs/integrator.md).
  T critical_time_step() const {
    if (particles_.size() == 0) throw microcontact::invalid_parameter("disk count", 0.0, "> 0");
    const std::size_t k =
        std::size_t(std::min_element(particles_.mass.begin(), particles_.mass.end()) - particles_.mass.begin());
    const auto disk = microcontact::Body<T>::disk(particles_.mass[k], particles_.radius[k]);
    return std::min(microcontact::critical_time_step(disk, disk, pair_law_),
                    microcontact::critical_time_step(disk, microcontact::Body<T>::wall(), wall_law_));
  }
  /// The step in use, s (fixed at the first step when Settings::time_step is 0).
  T time_step() const {
    return settings_.time_step > T(0) ? settings_.time_step : settings_.safety * critical_time_step();
  }
  std::uint64_t steps() const noexcept { return steps_; }
  double time() const noexcept { return time_; }

  /// Advances one step: forces at x(t), velocities to t + dt/2, positions to t + dt.
  void step();
  void run(std::uint64_t n) {
    for (std::uint64_t k = 0; k < n; ++k) step();
  }

  // --- contacts and bonds --------------------------------------------------------------------------------

  const std::vector<Contact<PairState>>& pair_contacts() const noexcept { return pairs_.contacts(); }
  const std::vector<Contact<WallState>>& wall_contacts() const noexcept { return wall_contacts_.contacts(); }
  /// Installs a bond on every disk-disk contact with overlap > -gap (a broken bond never re-forms);
  /// returns the number of bonded contacts. Call after a step (the contact list must be current).
  std::size_t install_bonds(T gap = T(0));
  /// Contacts per disk that carry force or a bond (disk-disk and disk-wall), from the last step.
  std::vector<int> coordination() const;
  /// Number of rebuilds of the neighbour lists so far.
  std::uint64_t rebuilds() const noexcept { return rebuilds_; }

  /// Bond breaks so far, by microcontact::Failure, and each one's place and step.
  const std::array<std::uint64_t, microcontact::failure_mode_count>& failures() const noexcept { return failures_; }
  const std::vector<Microcrack<T>>& microcracks() const noexcept { return cracks_; }

  // --- walls ---------------------------------------------------------------------------------------------

  /// The length over which wall w's stress is measured, m (RigidWall::length_between or length).
  T wall_length(std::size_t w) const {
    const RigidWall<T>& wall = walls_.at(w);
    const int a = wall.length_between[0], b = wall.length_between[1];
    if (a < 0 || b < 0) return wall.length;
    const T gap = std::abs(
        (walls_.at(std::size_t(b)).point - walls_.at(std::size_t(a)).point).dot(walls_[std::size_t(a)].normal));
    return wall.segment ? (wall.share[1] - wall.share[0]) * gap : gap;
  }
  /// Compressive stress on wall w from the last step, Pa.
  T wall_stress(std::size_t w) const { return walls_.at(w).stress(wall_length(w), settings_.thickness); }

  // --- energy --------------------------------------------------------------------------------------------

  const Ledger& ledger() const noexcept { return ledger_; }
  /// The energy budget now (docs/integrator.md); O(N + contacts).
  Energy energy() const;
  /// Restarts the tallies here: boundary, gravity and damping work and the ledger to zero, and
  /// Energy::initial to the present stored + kinetic energy. Done automatically before the first step.
  void reset_energy();

  // --- checkpoints (dem2d/checkpoint.hpp) -------------------------------------------------------------------

  /// Hands every member that step() reads to `a`, in a fixed order. The cell list and the candidate
  /// and dashpot buffers are scratch, refilled before they are read.
  template <class Archive>
  void checkpoint(Archive& a) {
    members(*this, a);
  }
  template <class Archive>
  void checkpoint(Archive& a) const {
    members(*this, a);
  }
  /// What is wrong with the state (array sizes, contact indices), or "" when it can be stepped.
  std::string inconsistency() const;

 private:
  template <class Self, class Archive>
  static void members(Self& s, Archive& a) {
    a(s.settings_)(s.context_)(s.particles_)(s.walls_)(s.moved_velocity_)(s.previous_force_)(s.wall_exact_);
    a(s.pairs_)(s.wall_contacts_)(s.x0_)(s.y0_)(s.max_shift_)(s.wall_point0_)(s.skin_)(s.dirty_)(s.rebuilds_);
    a(s.ledger_)(s.gravity_work_)(s.local_work_)(s.dashpot_work_)(s.initial_)(s.kinetic_correction_);
    a(s.tallies_started_)(s.failures_)(s.cracks_)(s.steps_)(s.time_);
  }
  template <class Law>
  static bool idle(const Law& law, const typename Law::State& s) noexcept {
    return !law.bonded(s) && law.normal_force(s) == 0 && law.shear_force(s) == 0 && law.moment(s) == 0;
  }
  microcontact::Disk<T> disk(std::size_t i) const noexcept {
    microcontact::Disk<T> d;
    d.position = {particles_.x[i], particles_.y[i]};
    d.velocity = {particles_.vx[i], particles_.vy[i]};
    d.spin = particles_.spin[i];
    d.radius = particles_.radius[i];
    d.mass = particles_.mass[i];
    return d;
  }
  /// True when the dashpots' work must be corrected to the full-step velocity (docs/integrator.md).
  static constexpr bool tally_dashpots =
      Ledger::enabled && (PairLaw::DampingPart::present || WallLaw::DampingPart::present);
  struct Loads {
    microcontact::PairLoad<T> total, dashpot;
  };
  /// Updates one contact, records a break, and applies its loads to disk i (the caller does body j).
  template <class Law>
  Loads apply(const Law& law, typename Law::State& s, const microcontact::ContactGeometry<T>& g, std::size_t i,
              std::size_t j, bool wall);
  void rebuild();
  /// What disk i meets of wall w, moving with the last move: the face, or for a segment (RigidWall::segment)
  /// the nearer end point where the disk's centre does not project onto it, with the normal from it to the
  /// centre, and its back where the centre is behind it.
  microcontact::Wall<T> surface(std::size_t i, std::size_t w) const;
  void pair_forces();
  void wall_forces();
  void move_walls(T dt);
  void move_particles(T dt);

  PairLaw pair_law_;
  WallLaw wall_law_;
  Settings<T> settings_;
  microcontact::StepContext<T> context_{};
  Particles<T> particles_;
  std::vector<RigidWall<T>> walls_;
  std::vector<Vector2<T>> moved_velocity_;  ///< per wall: the velocity of the move that brought it here
  std::vector<Vector2<T>> previous_force_;  ///< per wall: the force of the step before (trapezoid for E_w)
  /// per wall: its position in double, moved by velocity x dt; `point` is it rounded to T. In float a
  /// platen's move per step can be below half an ulp of its position: stepped in T it would not move.
  std::vector<Vector2<double>> wall_exact_;

  CellList<T> cells_;
  std::vector<Pair> candidates_, wall_candidates_;
  ContactList<PairState> pairs_;
  ContactList<WallState> wall_contacts_;
  std::vector<T> x0_, y0_;               ///< positions at the last rebuild
  T max_shift_ = T(0);                   ///< largest displacement of a disk since then, m
  std::vector<Vector2<T>> wall_point0_;  ///< wall positions at the last rebuild
  T skin_ = T(0);
  bool dirty_ = true;
  std::uint64_t rebuilds_ = 0;

  Ledger ledger_{};
  double gravity_work_ = 0, local_work_ = 0, dashpot_work_ = 0, initial_ = 0, kinetic_correction_ = 0;
  std::vector<T> dashpot_fx_, dashpot_fy_, dashpot_torque_;  ///< per disk: the dashpots' share of the loads
  std::vector<double> terms_;  ///< move_particles' scratch: per disk, its shift and its terms of the sums
  bool tallies_started_ = false;
  std::array<std::uint64_t, microcontact::failure_mode_count> failures_{};
  std::vector<Microcrack<T>> cracks_;
  std::uint64_t steps_ = 0;
  double time_ = 0;
};

// ---------------------------------------------------------------------------------------------------------------

template <class P, class W, class L>
void World<P, W, L>::rebuild() {
  const std::size_t n = particles_.size();
  if (n > 0)
    skin_ = settings_.skin > T(0) ? settings_.skin
                                  : T(0.5) * *std::min_element(particles_.radius.begin(), particles_.radius.end());
  cells_.build(particles_, skin_, candidates_);
  pairs_.merge(candidates_, [](const PairState& s) { return P::bonded(s); });
  wall_candidates_.clear();
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t w = 0; w < walls_.size(); ++w) {
      const T gap = (Vector2<T>(particles_.x[i], particles_.y[i]) - walls_[w].point).dot(walls_[w].normal);
      if (gap < particles_.radius[i] + skin_) wall_candidates_.push_back({std::uint32_t(i), std::uint32_t(w)});
    }
  wall_contacts_.merge(wall_candidates_, [](const WallState& s) { return W::bonded(s); });
  x0_ = particles_.x;
  y0_ = particles_.y;
  max_shift_ = T(0);
  wall_point0_.resize(walls_.size());
  for (std::size_t w = 0; w < walls_.size(); ++w) wall_point0_[w] = walls_[w].point;
  dirty_ = false;
  ++rebuilds_;
}

template <class P, class W, class L>
microcontact::Wall<typename World<P, W, L>::T> World<P, W, L>::surface(std::size_t i, std::size_t w) const {
  const RigidWall<T>& wall = walls_[w];
  microcontact::Wall<T> face = wall.kinematic(moved_velocity_[w]);
  if (!wall.segment) return face;
  const std::size_t a = std::size_t(wall.length_between[0]), b = std::size_t(wall.length_between[1]);
  const Vector2<T>& along = walls_[a].normal;  // the segment's tangent, from wall a towards wall b
  const Vector2<T> centre(particles_.x[i], particles_.y[i]);
  const T gap = (walls_[b].point - walls_[a].point).dot(along), at = (centre - walls_[a].point).dot(along);
  const int end = at < wall.share[0] * gap ? 0 : at > wall.share[1] * gap ? 1 : -1;
  if (end < 0) {
    // A line touched from either side: a disk that came behind it through the opening between two segments
    // meets its back, as it met the end on the way.
    if ((centre - wall.point).dot(wall.normal) < T(0)) face.normal = -face.normal;
    return face;
  }
  const T offset = (walls_[a].point - wall.point).dot(along) + wall.share[end] * gap;
  microcontact::Wall<T> tip = face;
  tip.point = wall.point + along * offset;
  const Vector2<T> d = centre - tip.point;
  if (d.norm() > T(0)) tip.normal = d.normalized();
  // The end moves with the wall across and with its share of the gap along.
  const T gap_rate = (moved_velocity_[b] - moved_velocity_[a]).dot(along);
  tip.velocity += along * (moved_velocity_[a].dot(along) + wall.share[end] * gap_rate - face.velocity.dot(along));
  return tip;
}

template <class P, class W, class L>
template <class Law>
typename World<P, W, L>::Loads World<P, W, L>::apply(const Law& law, typename Law::State& s,
                                                     const microcontact::ContactGeometry<T>& g, std::size_t i,
                                                     std::size_t j, bool wall) {
  Particles<T>& p = particles_;
  const microcontact::Response<T> r = law.update(s, g.increment, context_, ledger_);
  if (r.broke != microcontact::Failure::none) {
    ++failures_[int(r.broke)];
    const Vector2<T> at = Vector2<T>(p.x[i], p.y[i]) + g.normal * g.arm_i;  // the contact point
    cracks_.push_back({at.x(), at.y(), r.broke, steps_, std::uint32_t(i), std::uint32_t(j), wall, true});
  }
  Loads loads;
  loads.total = microcontact::pair_load(g, r);
  p.fx[i] += loads.total.force_i.x();
  p.fy[i] += loads.total.force_i.y();
  p.torque[i] += loads.total.torque_i;
  if constexpr (tally_dashpots) {
    if constexpr (Law::DampingPart::present) {
      const microcontact::Response<T> dashpot{r.fn - law.normal_force(s), r.fs - law.shear_force(s), T(0),
                                              microcontact::Failure::none};
      loads.dashpot = microcontact::pair_load(g, dashpot);
      dashpot_fx_[i] += loads.dashpot.force_i.x();
      dashpot_fy_[i] += loads.dashpot.force_i.y();
      dashpot_torque_[i] += loads.dashpot.torque_i;
    }
  }
  return loads;
}

// The hot loop: `flatten` inlines the kinematics and the law into it (GCC and Clang).
template <class P, class W, class L>
DEM2D_FLATTEN void World<P, W, L>::pair_forces() {
  Particles<T>& p = particles_;
  const T dt = context_.dt;
  for (auto& c : pairs_.contacts()) {
    const std::size_t i = c.i, j = c.j;
    const T dx = p.x[j] - p.x[i], dy = p.y[j] - p.y[i], reach = p.radius[i] + p.radius[j];
    if (dx * dx + dy * dy >= reach * reach && idle(pair_law_, c.state)) continue;
    const Loads loads = apply(pair_law_, c.state, microcontact::disk_disk(disk(i), disk(j), dt), i, j, false);
    p.fx[j] -= loads.total.force_i.x();
    p.fy[j] -= loads.total.force_i.y();
    p.torque[j] += loads.total.torque_j;
    if constexpr (tally_dashpots && P::DampingPart::present) {
      dashpot_fx_[j] -= loads.dashpot.force_i.x();
      dashpot_fy_[j] -= loads.dashpot.force_i.y();
      dashpot_torque_[j] += loads.dashpot.torque_j;
    }
  }
}

template <class P, class W, class L>
void World<P, W, L>::wall_forces() {
  Particles<T>& p = particles_;
  const T dt = context_.dt;
  for (auto& c : wall_contacts_.contacts()) {
    const std::size_t i = c.i, w = c.j;
    RigidWall<T>& wall = walls_[w];
    const T gap = (Vector2<T>(p.x[i], p.y[i]) - wall.point).dot(wall.normal);
    if (gap >= p.radius[i] && idle(wall_law_, c.state)) continue;
    const microcontact::Wall<T> at = surface(i, w);
    const microcontact::ContactGeometry<T> g = microcontact::disk_wall(disk(i), at, dt);
    const Loads loads = apply(wall_law_, c.state, g, i, w, true);
    wall.force -= loads.total.force_i;
    // E_w of a segment's end where it moves otherwise than the wall (move_walls books the wall's velocity).
    if (wall.segment) wall.work += double(loads.total.force_i.dot(at.velocity - moved_velocity_[w]) * dt);
    if constexpr (W::DampingPart::present) {
      const microcontact::Response<T> spring{wall_law_.normal_force(c.state), wall_law_.shear_force(c.state),
                                             wall_law_.moment(c.state), microcontact::Failure::none};
      wall.spring_force -= microcontact::pair_load(g, spring).force_i;
    } else {
      wall.spring_force -= loads.total.force_i;
    }
    if (loads.total.force_i.dot(wall.normal) > T(0)) ++wall.contacts;
  }
}

template <class P, class W, class L>
void World<P, W, L>::move_walls(T dt) {
  for (std::size_t w = 0; w < walls_.size(); ++w) {
    RigidWall<T>& wall = walls_[w];
    // E_w: work of the wall on the particles over the last move, trapezoid rule like the laws.
    wall.work -= double(T(0.5) * (previous_force_[w] + wall.force).dot(moved_velocity_[w]) * dt);
    previous_force_[w] = wall.force;
    if (wall.servo.active) {
      const Servo<T>& s = wall.servo;
      const T area = wall_length(w) * settings_.thickness;
      const T gain = s.relaxation * area / (wall_law_.normal_stiffness() * T(std::max(wall.contacts, 1)) * dt);
      const T speed = std::clamp(gain * (wall.spring_stress(wall_length(w), settings_.thickness) - s.target_stress),
                                 -s.max_speed, s.max_speed);
      wall.velocity += -wall.normal * (speed + wall.velocity.dot(wall.normal));
    }
    moved_velocity_[w] = wall.velocity;
    Vector2<double>& exact = wall_exact_[w];
    if (exact.template cast<T>() != wall.point) exact = wall.point.template cast<double>();  // set by the host
    exact += wall.velocity.template cast<double>() * double(dt);
    wall.point = exact.template cast<T>();
  }
}

// Two passes. The first treats each disk on its own and writes what the sums across disks need into `terms_`, so
// that the compiler vectorises it; the second adds those terms up in the disks' order. Every disk's motion and every
// sum are those of one pass over the disks, bit for bit.
template <class P, class W, class L>
void World<P, W, L>::move_particles(T dt) {
  Particles<T>& p = particles_;
  const std::size_t n = p.size();
  constexpr std::size_t sums = L::enabled ? (tally_dashpots ? 5 : 3) : 0;  // local, gravity, correction, [dashpot x 2]
  if (terms_.size() != (1 + sums) * n) terms_.assign((1 + sums) * n, 0.0);
  const auto row = [&](std::size_t k) { return k <= sums ? terms_.data() + k * n : nullptr; };
  double* shift = row(0);  // squared displacement since the last rebuild
  double* local = row(1);
  double* gravity = row(2);
  double* correction = row(3);
  double* dashpot_correction = row(4);
  double* dashpot = row(5);
  const T* mass = p.mass.data();
  const T* inertia = p.inertia.data();
  const T* torque = p.torque.data();
  const T* x0 = x0_.data();
  const T* y0 = y0_.data();
  const T* ex = dashpot_fx_.data();
  const T* ey = dashpot_fy_.data();
  const T* et = dashpot_torque_.data();
  T* fx = p.fx.data();
  T* fy = p.fy.data();
  T* vx = p.vx.data();
  T* vy = p.vy.data();
  T* spin = p.spin.data();
  T* x = p.x.data();
  T* y = p.y.data();
  const T alpha = settings_.local_damping;
  const T gx = settings_.gravity.x(), gy = settings_.gravity.y();
  // Cundall's local damping: F -= alpha |F| sign(v) per component, with v the known half-step velocity.
  const auto damping = [alpha](T f, T v) { return alpha * std::abs(f) * (T(v > T(0)) - T(v < T(0))); };
  DEM2D_INDEPENDENT_ITERATIONS
  for (std::size_t i = 0; i < n; ++i) {
    const T m = mass[i], dt_m = dt / m, dt_i = dt / inertia[i];
    const T cx = fx[i], cy = fy[i], ct = torque[i];  // contact force and torque
    const T bx = cx + m * gx, by = cy + m * gy;      // with the body force
    const T ux = vx[i], uy = vy[i], u = spin[i];     // v(t - dt/2)
    const T lx = damping(bx, ux), ly = damping(by, uy), lt = damping(ct, u);
    const T wx = ux + (bx - lx) * dt_m, wy = uy + (by - ly) * dt_m, w = u + (ct - lt) * dt_i;
    if constexpr (L::enabled) {
      // Tallies at the full-step velocity (v(t - dt/2) + v(t + dt/2)) / 2: the one that makes
      // the kinetic-energy change of a step exact (docs/integrator.md).
      const T ax = T(0.5) * (ux + wx), ay = T(0.5) * (uy + wy), aw = T(0.5) * (u + w);
      local[i] = double(lx * ax + ly * ay + lt * aw) * double(dt);
      gravity[i] = double(m * (gx * ax + gy * ay)) * double(dt);
      // Leapfrog-consistent kinetic energy: 1/2 m v(t + dt/2)^2 - dt/2 F_spring(t) . v(t + dt/2).
      correction[i] = 0.5 * double(dt) * double(cx * wx + cy * wy + ct * w);
      if constexpr (tally_dashpots) {
        // The laws tally the dashpots at v(t - dt/2); the disks feel them at the full-step velocity.
        dashpot_correction[i] = 0.5 * double(dt) * double(ex[i] * wx + ey[i] * wy + et[i] * w);
        dashpot[i] = 0.5 * double(dt) * double(ex[i] * (wx - ux) + ey[i] * (wy - uy) + et[i] * (w - u));
      }
    }
    fx[i] = bx;
    fy[i] = by;
    vx[i] = wx;
    vy[i] = wy;
    spin[i] = w;
    x[i] += wx * dt;
    y[i] += wy * dt;
    const T sx = x[i] - x0[i], sy = y[i] - y0[i];
    shift[i] = double(sx * sx + sy * sy);
  }
  double shift2 = 0, local_sum = 0, gravity_sum = 0, correction_sum = 0, dashpot_sum = 0;
  for (std::size_t i = 0; i < n; ++i) {
    shift2 = std::max(shift2, shift[i]);
    if constexpr (L::enabled) {
      local_sum += local[i];
      gravity_sum += gravity[i];
      correction_sum -= correction[i];
      if constexpr (tally_dashpots) {
        correction_sum += dashpot_correction[i];
        dashpot_sum -= dashpot[i];
      }
    }
  }
  max_shift_ = std::sqrt(T(shift2));
  if constexpr (L::enabled) {
    local_work_ += local_sum;
    dashpot_work_ += dashpot_sum;
    gravity_work_ += gravity_sum;
    kinetic_correction_ = correction_sum;
  }
}

template <class P, class W, class L>
void World<P, W, L>::step() {
  if (settings_.time_step <= T(0)) settings_.time_step = settings_.safety * critical_time_step();
  const T dt = settings_.time_step;
  context_.dt = dt;
  if (!tallies_started_) reset_energy();
  if (!dirty_) {
    T wall_shift = T(0);
    for (std::size_t w = 0; w < walls_.size(); ++w)
      wall_shift = std::max(wall_shift, std::abs((walls_[w].point - wall_point0_[w]).dot(walls_[w].normal)));
    dirty_ = T(2) * max_shift_ > skin_ || max_shift_ + wall_shift > skin_;
  }
  if (dirty_) rebuild();
  std::fill(particles_.fx.begin(), particles_.fx.end(), T(0));
  std::fill(particles_.fy.begin(), particles_.fy.end(), T(0));
  std::fill(particles_.torque.begin(), particles_.torque.end(), T(0));
  if constexpr (tally_dashpots) {
    dashpot_fx_.assign(particles_.size(), T(0));
    dashpot_fy_.assign(particles_.size(), T(0));
    dashpot_torque_.assign(particles_.size(), T(0));
  }
  for (RigidWall<T>& w : walls_) {
    w.force.setZero();
    w.spring_force.setZero();
    w.contacts = 0;
  }
  pair_forces();
  wall_forces();
  move_walls(dt);
  move_particles(dt);
  ++steps_;
  time_ += double(dt);
}

template <class P, class W, class L>
std::size_t World<P, W, L>::install_bonds(T gap) {
  if (dirty_) rebuild();
  const Particles<T>& p = particles_;
  std::size_t bonded = 0;
  for (auto& c : pairs_.contacts()) {
    const T dx = p.x[c.j] - p.x[c.i], dy = p.y[c.j] - p.y[c.i];
    if (p.radius[c.i] + p.radius[c.j] - std::sqrt(dx * dx + dy * dy) > -gap) P::install_bond(c.state);
    bonded += P::bonded(c.state);
  }
  cracks_.reserve(cracks_.size() + bonded);
  return bonded;
}

template <class P, class W, class L>
std::string World<P, W, L>::inconsistency() const {
  const Particles<T>& p = particles_;
  const std::size_t n = p.size(), walls = walls_.size();
  for (const auto* v :
       {&p.y, &p.vx, &p.vy, &p.spin, &p.radius, &p.density, &p.mass, &p.inertia, &p.fx, &p.fy, &p.torque, &x0_, &y0_})
    if (v->size() != n && !(dirty_ && (v == &x0_ || v == &y0_))) return "a disk array is not of the disks' size";
  if (moved_velocity_.size() != walls || previous_force_.size() != walls || wall_exact_.size() != walls ||
      (!dirty_ && wall_point0_.size() != walls))
    return "a wall array is not of the walls' size";
  for (const RigidWall<T>& w : walls_)
    for (const int k : w.length_between)
      if (k < -1 || k >= long(walls)) return "a wall's length_between names no wall";
  for (const RigidWall<T>& w : walls_)
    if (w.segment && (w.length_between[0] < 0 || w.length_between[1] < 0 || !(w.share[0] < w.share[1])))
      return "a segment's length_between names no two walls or its share is empty";
  for (const auto& c : pairs_.contacts())
    if (c.i >= c.j || c.j >= n) return "a disk-disk contact names no disk";
  for (const auto& c : wall_contacts_.contacts())
    if (c.i >= n || c.j >= walls) return "a disk-wall contact names no disk or wall";
  for (const Microcrack<T>& c : cracks_)
    if (c.tracked && (c.i >= n || c.j >= (c.wall ? walls : n))) return "a microcrack names no disk or wall";
  return "";
}

template <class P, class W, class L>
std::vector<int> World<P, W, L>::coordination() const {
  std::vector<int> count(particles_.size(), 0);
  for (const auto& c : pairs_.contacts())
    if (P::bonded(c.state) || pair_law_.normal_force(c.state) != T(0)) ++count[c.i], ++count[c.j];
  for (const auto& c : wall_contacts_.contacts())
    if (W::bonded(c.state) || wall_law_.normal_force(c.state) != T(0)) ++count[c.i];
  return count;
}

template <class P, class W, class L>
Energy World<P, W, L>::energy() const {
  Energy e;
  for (const RigidWall<T>& w : walls_) e.boundary += w.work;
  for (const auto& c : pairs_.contacts()) {
    e.strain += double(pair_law_.stored_energy(c.state));
    e.strain_rolling += double(pair_law_.rolling_energy(c.state));
  }
  for (const auto& c : wall_contacts_.contacts()) {
    e.strain += double(wall_law_.stored_energy(c.state));
    e.strain_rolling += double(wall_law_.rolling_energy(c.state));
  }
  const Particles<T>& p = particles_;
  for (std::size_t i = 0; i < p.size(); ++i)
    e.kinetic += 0.5 * (double(p.mass[i]) * (double(p.vx[i]) * p.vx[i] + double(p.vy[i]) * p.vy[i]) +
                        double(p.inertia[i]) * double(p.spin[i]) * p.spin[i]);
  e.kinetic += kinetic_correction_;
  e.initial = initial_;
  e.gravity = gravity_work_;
  e.local = local_work_;
  if constexpr (L::enabled) {
    e.slip = double(ledger_.slip);
    e.rolling = double(ledger_.rolling);
    e.exchange = double(ledger_.exchange);
    e.viscous = double(ledger_.damping) + dashpot_work_;
    for (int k = 0; k < microcontact::failure_mode_count; ++k)
      e.bond[std::size_t(k)] = double(ledger_.bond[std::size_t(k)]);
  }
  return e;
}

template <class P, class W, class L>
void World<P, W, L>::reset_energy() {
  ledger_ = L{};
  gravity_work_ = local_work_ = dashpot_work_ = 0;
  for (RigidWall<T>& w : walls_) w.work = 0;
  initial_ = 0;
  const Energy e = energy();
  initial_ = e.strain + e.kinetic;
  tallies_started_ = true;
}

}  // namespace dem2d
