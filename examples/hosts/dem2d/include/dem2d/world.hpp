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

#include "dem2d/contact_list.hpp"
#include "dem2d/energy.hpp"
#include "dem2d/leapfrog.hpp"
#include "dem2d/local_damping.hpp"
#include "dem2d/microcrack.hpp"
#include "dem2d/neighbours.hpp"
#include "dem2d/particles.hpp"
#include "dem2d/walls.hpp"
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
  void refresh_neighbours() noexcept { neighbours_.refresh(); }
  /// Adds a disk at rest (mass from `density` and Settings::thickness, read now); returns its index.
  std::size_t add_disk(T x, T y, T radius, T density) {
    neighbours_.refresh();
    return particles_.add(x, y, radius, density, settings_.thickness);
  }
  /// Sets a radius (mass and inertia follow), e.g. for radius expansion during generation.
  void set_radius(std::size_t i, T radius) {
    neighbours_.refresh();
    particles_.set_radius(i, radius, settings_.thickness);
  }
  /// Adds a wall through `point` with `normal` (normalised here) pointing into the domain; returns its index.
  std::size_t add_wall(const Vector2<T>& point, const Vector2<T>& normal) {
    neighbours_.refresh();
    return walls_.add(point, normal);
  }
  std::vector<RigidWall<T>>& walls() noexcept { return walls_.all(); }
  const std::vector<RigidWall<T>>& walls() const noexcept { return walls_.all(); }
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
    cracks_.renumber(index);
    neighbours_.refresh();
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
  std::uint64_t rebuilds() const noexcept { return neighbours_.rebuilds(); }

  /// Bond breaks so far, by microcontact::Failure, and each one's place and step.
  const std::array<std::uint64_t, microcontact::failure_mode_count>& failures() const noexcept {
    return cracks_.failures();
  }
  const std::vector<Microcrack<T>>& microcracks() const noexcept { return cracks_.cracks(); }

  // --- walls ---------------------------------------------------------------------------------------------

  /// The length over which wall w's stress is measured, m (RigidWall::length_between or length).
  T wall_length(std::size_t w) const { return walls_.length(w); }
  /// Compressive stress on wall w from the last step, Pa.
  T wall_stress(std::size_t w) const { return walls_.all().at(w).stress(wall_length(w), settings_.thickness); }

  // --- energy --------------------------------------------------------------------------------------------

  const Ledger& ledger() const noexcept { return ledger_; }
  /// The energy budget now (docs/integrator.md); O(N + contacts).
  Energy energy() const;
  /// Restarts the tallies here: boundary, gravity and damping work and the ledger to zero, and
  /// Energy::initial to the present stored + kinetic energy. Done automatically before the first step.
  void reset_energy();

  // --- checkpoints (dem2d/checkpoint.hpp) -------------------------------------------------------------------

  /// Hands every member that step() reads to `a`, in a fixed order. The neighbours' cell list and candidates
  /// and the dashpot and leapfrog buffers are scratch, refilled before they are read.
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
    a(s.settings_)(s.context_)(s.particles_);
    Walls<T>::members(s.walls_, a);
    a(s.pairs_)(s.wall_contacts_);
    Neighbours<T>::members(s.neighbours_, a);
    a(s.ledger_);
    Tallies::members(s.tallies_, a);
    CrackLog<T>::members(s.cracks_, a);
    a(s.steps_)(s.time_);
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
  void rebuild() {
    neighbours_.rebuild(
        particles_, walls_.all(), settings_.skin, pairs_, wall_contacts_,
        [](const PairState& s) { return PairLaw::bonded(s); }, [](const WallState& s) { return WallLaw::bonded(s); });
  }
  void pair_forces();
  void wall_forces();
  void move_particles(T dt);

  PairLaw pair_law_;
  WallLaw wall_law_;
  Settings<T> settings_;
  microcontact::StepContext<T> context_{};
  Particles<T> particles_;
  Walls<T> walls_;
  ContactList<PairState> pairs_;
  ContactList<WallState> wall_contacts_;
  Neighbours<T> neighbours_;

  Ledger ledger_{};
  Tallies tallies_;
  DashpotLoads<T> dashpots_;   ///< per disk: the dashpots' share of the loads
  std::vector<double> terms_;  ///< the leapfrog's scratch: per disk, its shift and its terms of the sums
  CrackLog<T> cracks_;
  std::uint64_t steps_ = 0;
  double time_ = 0;
};

// ---------------------------------------------------------------------------------------------------------------

template <class P, class W, class L>
template <class Law>
typename World<P, W, L>::Loads World<P, W, L>::apply(const Law& law, typename Law::State& s,
                                                     const microcontact::ContactGeometry<T>& g, std::size_t i,
                                                     std::size_t j, bool wall) {
  Particles<T>& p = particles_;
  const microcontact::Response<T> r = law.update(s, g.increment, context_, ledger_);
  if (r.broke != microcontact::Failure::none) {
    const Vector2<T> at = Vector2<T>(p.x[i], p.y[i]) + g.normal * g.arm_i;  // the contact point
    cracks_.record(r.broke, at.x(), at.y(), steps_, i, j, wall);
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
      dashpots_.fx[i] += loads.dashpot.force_i.x();
      dashpots_.fy[i] += loads.dashpot.force_i.y();
      dashpots_.torque[i] += loads.dashpot.torque_i;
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
      dashpots_.fx[j] -= loads.dashpot.force_i.x();
      dashpots_.fy[j] -= loads.dashpot.force_i.y();
      dashpots_.torque[j] += loads.dashpot.torque_j;
    }
  }
}

template <class P, class W, class L>
void World<P, W, L>::wall_forces() {
  Particles<T>& p = particles_;
  const T dt = context_.dt;
  for (auto& c : wall_contacts_.contacts()) {
    const std::size_t i = c.i, w = c.j;
    RigidWall<T>& wall = walls_.all()[w];
    const Vector2<T> centre(p.x[i], p.y[i]);
    const T gap = (centre - wall.point).dot(wall.normal);
    if (gap >= p.radius[i] && idle(wall_law_, c.state)) continue;
    const microcontact::Wall<T> at = walls_.surface(centre, w);
    const microcontact::ContactGeometry<T> g = microcontact::disk_wall(disk(i), at, dt);
    const Loads loads = apply(wall_law_, c.state, g, i, w, true);
    wall.force -= loads.total.force_i;
    // E_w of a segment's end where it moves otherwise than the wall (move_walls books the wall's velocity).
    if (wall.segment) wall.work += double(loads.total.force_i.dot(at.velocity - walls_.moved_velocity(w)) * dt);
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
void World<P, W, L>::move_particles(T dt) {
  const LeapfrogSums s =
      leapfrog<L::enabled, tally_dashpots>(particles_, dt, settings_.local_damping, settings_.gravity, neighbours_.x0(),
                                           neighbours_.y0(), dashpots_, terms_);
  neighbours_.moved(std::sqrt(T(s.shift2)));
  if constexpr (L::enabled) {
    tallies_.local += s.local;
    tallies_.dashpot += s.dashpot;
    tallies_.gravity += s.gravity;
    tallies_.kinetic_correction = s.correction;
  }
}

template <class P, class W, class L>
void World<P, W, L>::step() {
  if (settings_.time_step <= T(0)) settings_.time_step = settings_.safety * critical_time_step();
  const T dt = settings_.time_step;
  context_.dt = dt;
  if (!tallies_.started) reset_energy();
  if (neighbours_.due(walls_.all())) rebuild();
  std::fill(particles_.fx.begin(), particles_.fx.end(), T(0));
  std::fill(particles_.fy.begin(), particles_.fy.end(), T(0));
  std::fill(particles_.torque.begin(), particles_.torque.end(), T(0));
  if constexpr (tally_dashpots) dashpots_.clear(particles_.size());
  walls_.start_step();
  pair_forces();
  wall_forces();
  walls_.move(dt, wall_law_.normal_stiffness(), settings_.thickness);
  move_particles(dt);
  ++steps_;
  time_ += double(dt);
}

template <class P, class W, class L>
std::size_t World<P, W, L>::install_bonds(T gap) {
  if (neighbours_.refreshed()) rebuild();
  const Particles<T>& p = particles_;
  std::size_t bonded = 0;
  for (auto& c : pairs_.contacts()) {
    const T dx = p.x[c.j] - p.x[c.i], dy = p.y[c.j] - p.y[c.i];
    if (p.radius[c.i] + p.radius[c.j] - std::sqrt(dx * dx + dy * dy) > -gap) P::install_bond(c.state);
    bonded += P::bonded(c.state);
  }
  cracks_.reserve(bonded);
  return bonded;
}

template <class P, class W, class L>
std::string World<P, W, L>::inconsistency() const {
  const Particles<T>& p = particles_;
  const std::size_t n = p.size(), walls = walls_.size();
  for (const auto* v :
       {&p.y, &p.vx, &p.vy, &p.spin, &p.radius, &p.density, &p.mass, &p.inertia, &p.fx, &p.fy, &p.torque})
    if (v->size() != n) return "a disk array is not of the disks' size";
  for (const std::string& why : {neighbours_.inconsistency(n, walls), walls_.inconsistency()})
    if (!why.empty()) return why;
  for (const auto& c : pairs_.contacts())
    if (c.i >= c.j || c.j >= n) return "a disk-disk contact names no disk";
  for (const auto& c : wall_contacts_.contacts())
    if (c.i >= n || c.j >= walls) return "a disk-wall contact names no disk or wall";
  return cracks_.inconsistency(n, walls);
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
  for (const RigidWall<T>& w : walls_.all()) e.boundary += w.work;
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
  e.kinetic += tallies_.kinetic_correction;
  e.initial = tallies_.initial;
  e.gravity = tallies_.gravity;
  e.local = tallies_.local;
  if constexpr (L::enabled) {
    e.slip = double(ledger_.slip);
    e.rolling = double(ledger_.rolling);
    e.exchange = double(ledger_.exchange);
    e.viscous = double(ledger_.damping) + tallies_.dashpot;
    for (int k = 0; k < microcontact::failure_mode_count; ++k)
      e.bond[std::size_t(k)] = double(ledger_.bond[std::size_t(k)]);
  }
  return e;
}

template <class P, class W, class L>
void World<P, W, L>::reset_energy() {
  ledger_ = L{};
  tallies_.gravity = tallies_.local = tallies_.dashpot = 0;
  for (RigidWall<T>& w : walls_.all()) w.work = 0;
  tallies_.initial = 0;
  const Energy e = energy();
  tallies_.initial = e.strain + e.kinetic;
  tallies_.started = true;
}

}  // namespace dem2d
