/// @brief The force loop of pair_style microcontact for one composition of the laws, 2D (disks) or 3D (spheres): the
/// library's kinematics, update and loads for every pair of LAMMPS's neighbour list (docs/lammps.md).
#pragma once

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <memory>
#include <string>
#include <type_traits>
#include <utility>

#include "account.h"
#include "fix_microcontact_history.h"
#include "microcontact/microcontact.hpp"
#include "microcontact/spatial.hpp"
#include "neigh_list.h"

namespace microcontact::lammps {

/// The contacts as they are now, counted likewise: stored energy, J, and intact bonds.
struct Census {
  double stored = 0.0;
  double bonds = 0.0;
};

/// What one force computation sees of LAMMPS.
struct Frame {
  int nlocal = 0;
  const LAMMPS_NS::tagint* tag = nullptr;
  double* const* x = nullptr;
  double* const* v = nullptr;
  double* const* omega = nullptr;
  const double* radius = nullptr;
  const double* rmass = nullptr;
  double* const* f = nullptr;
  double* const* torque = nullptr;
  LAMMPS_NS::NeighList* list = nullptr;
  LAMMPS_NS::FixMicrocontactHistory* history = nullptr;
  Account* account = nullptr;
  StepContext<double> step{};
  bool lammps_slip = false;    ///< LAMMPS's slip velocity (arms r): the comparison with pair granular
  bool install_bonds = false;  ///< install the bond on every contact that touches now
  bool setup = false;          ///< LAMMPS's setup: forces of the current state, no increments, no history kept
  bool ledger = true;          ///< book the energies in the account (else only the bonds broken)
};

/// Called for each pair that carries a load: atoms a, b (a has the lower ID), the force on a, a - b (x, y, z; z is 0
/// in 2D).
struct Tally {
  virtual ~Tally() = default;
  virtual void pair(int a, int b, const double (&force_a)[3], const double (&a_minus_b)[3]) = 0;
};

/// What the loop needs of a dimension: its bodies read from LAMMPS's arrays, their kinematics and loads, the ledger.
struct Planar {
  static constexpr int dimension = 2;
  using Body = Disk<double>;
  using Vector = Vector2<double>;
  using Torque = double;
  static Torque no_torque() noexcept { return 0.0; }
  using Ledger = EnergyLedger<double>;
  /// A disk from LAMMPS's flat arrays (x[k] is x[0] + 3 k); the mass only where the dashpots read it.
  static Body body(const double* x, const double* v, const double* omega, double radius, double mass) noexcept {
    Body d;
    d.position = Vector(x[0], x[1]);
    d.velocity = Vector(v[0], v[1]);
    d.spin = omega[2];
    d.radius = radius;
    d.mass = mass;
    return d;
  }
  static double distance_squared(const double* a, const double* b) noexcept {
    const double dx = a[0] - b[0], dy = a[1] - b[1];
    return dx * dx + dy * dy;
  }
  template <bool with_mass>
  static ContactGeometry<double> geometry(const Body& i, const Body& j, double dt) noexcept {
    return disk_disk<with_mass>(i, j, dt);
  }
  /// LAMMPS's setup: the forces of the configuration, no increment.
  static void freeze(Increment<double>& in) noexcept { in.d_shear = in.d_rotation = 0.0; }
  /// LAMMPS's slip velocity takes the radii as lever arms.
  static void lammps_slip(ContactGeometry<double>& g, const Body& i, const Body& j, double dt) noexcept {
    g.increment.shear_velocity += 0.5 * g.increment.overlap * (i.spin + j.spin);
    g.increment.d_shear = g.increment.shear_velocity * dt;
  }
  static void add(double* f, double* torque, const Vector& force, double moment) noexcept {
    f[0] += force.x();
    f[1] += force.y();
    torque[2] += moment;
  }
  static void put(double (&to)[3], const Vector& v) noexcept { to[0] = v.x(), to[1] = v.y(), to[2] = 0.0; }
  static Ledger ledger(const Account& a) noexcept {
    Ledger l;
    l.slip = a.ledger.slip, l.rolling = a.ledger.rolling, l.damping = a.ledger.damping, l.exchange = a.ledger.exchange;
    std::copy_n(a.ledger.bond.begin(), l.bond.size(), l.bond.begin());
    return l;
  }
  static void book(Account& a, const Ledger& l) noexcept {
    a.ledger.slip = l.slip, a.ledger.rolling = l.rolling, a.ledger.damping = l.damping, a.ledger.exchange = l.exchange;
    std::copy(l.bond.begin(), l.bond.end(), a.ledger.bond.begin());
  }
};

struct Spatial {
  static constexpr int dimension = 3;
  using Body = spatial::Sphere<double>;
  using Vector = spatial::Vector3<double>;
  using Torque = Vector;
  static Torque no_torque() noexcept { return Vector::Zero(); }
  using Ledger = spatial::EnergyLedger<double>;
  static Body body(const double* x, const double* v, const double* omega, double radius, double mass) noexcept {
    Body s;
    s.position = Vector(x[0], x[1], x[2]);
    s.velocity = Vector(v[0], v[1], v[2]);
    s.spin = Vector(omega[0], omega[1], omega[2]);
    s.radius = radius;
    s.mass = mass;
    return s;
  }
  static double distance_squared(const double* a, const double* b) noexcept {
    const double dx = a[0] - b[0], dy = a[1] - b[1], dz = a[2] - b[2];
    return dx * dx + dy * dy + dz * dz;
  }
  template <bool with_mass>
  static spatial::ContactGeometry<double> geometry(const Body& i, const Body& j, double dt) noexcept {
    return spatial::sphere_sphere<with_mass>(i, j, dt);
  }
  static void freeze(spatial::Increment<double>& in) noexcept {
    in.d_shear = in.d_bending = Vector::Zero();
    in.d_twist = in.frame_spin = 0.0;
  }
  static void lammps_slip(spatial::ContactGeometry<double>& g, const Body& i, const Body& j, double dt) noexcept {
    g.increment.shear_velocity += 0.5 * g.increment.overlap * (i.spin + j.spin).cross(g.normal);
    g.increment.d_shear = g.increment.shear_velocity * dt;
  }
  static void add(double* f, double* torque, const Vector& force, const Vector& moment) noexcept {
    for (int k = 0; k < 3; ++k) f[k] += force[k], torque[k] += moment[k];
  }
  static void put(double (&to)[3], const Vector& v) noexcept { to[0] = v.x(), to[1] = v.y(), to[2] = v.z(); }
  static Ledger ledger(const Account& a) noexcept { return a.ledger; }
  static void book(Account& a, const Ledger& l) noexcept { a.ledger = l; }
};

/// The force loop of one composition, chosen at run time by make_loop.
class Loop : public StateLaw {
 public:
  virtual int dimension() const noexcept = 0;
  virtual int state_words() const noexcept = 0;
  virtual bool has_bond() const noexcept = 0;  ///< a composition with a bonded part
  virtual std::string name() const = 0;
  virtual void compute(const Frame& frame, Tally* tally) const = 0;
  virtual Census census(const Frame& frame) const = 0;
};

namespace detail {
inline double dot(double a, double b) noexcept { return a * b; }
inline double dot(const spatial::Vector3<double>& a, const spatial::Vector3<double>& b) noexcept { return a.dot(b); }
inline void store(double* to, double v) noexcept { to[0] = v; }
inline void store(double* to, const spatial::Vector3<double>& v) noexcept {
  to[0] = v.x(), to[1] = v.y(), to[2] = v.z();
}
template <class Shear>
Shear load_shear(const double* from) noexcept {
  if constexpr (std::is_same_v<Shear, double>)
    return from[0];
  else
    return Shear(from[0], from[1], from[2]);
}
}  // namespace detail

template <class Law, class Dim>
class LawLoop final : public Loop {
 public:
  using State = typename Law::State;
  using Body = typename Dim::Body;
  using Vector = typename Dim::Vector;
  /// The tangential force: a scalar along the tangent in 2D, a vector in 3D.
  using Shear = std::conditional_t<Dim::dimension == 2, double, Vector>;
  explicit LawLoop(const Parameters<double>& p) : law_(p) {}
  /// With dashpots a pair also keeps the dashpot forces of its last step (normal, tangential: 1 + 1 words in 2D,
  /// 1 + 3 in 3D), after the law's state: the energy they dissipate is booked by the trapezoid rule, half the last
  /// step's force and half this step's over this step's displacement, as velocity Verlet applies each force for half
  /// a step on either side.
  static constexpr bool damped = Law::DampingPart::present;
  static constexpr std::size_t law_words = (sizeof(State) + sizeof(double) - 1) / sizeof(double);
  static constexpr std::size_t shear_words = Dim::dimension == 2 ? 1 : 3;
  static constexpr std::size_t words = law_words + (damped ? 1 + shear_words : 0);
  int dimension() const noexcept override { return Dim::dimension; }
  int state_words() const noexcept override { return int(words); }
  std::string name() const override { return Law::name(); }
  bool has_bond() const noexcept override { return Law::has_bond; }
  bool bonded(const double* state) const override { return Law::bonded(load(state)); }
  double stored_energy(const double* state) const override { return law_.stored_energy(load(state)); }
  void mirror(double* state) const override {
    State s = load(state);
    Law::mirror(s);
    std::memcpy(state, static_cast<const void*>(&s), sizeof s);
  }

  /// Every pair is evaluated with the atom of lower ID as body i, so that its state does not depend on which
  /// process sees it or in which order.
  void compute(const Frame& fr, Tally* tally) const override {
    if (fr.list->inum == 0) return;
    if (fr.ledger)
      run<typename Dim::Ledger>(fr, tally);
    else
      run<NullLedger>(fr, tally);
  }

  Census census(const Frame& fr) const override {
    Census c;
    const double* stored = fr.history->states();
    for (int ii = 0; ii < fr.list->inum; ++ii) {
      const int i = fr.list->ilist[ii];
      for (int jj = 0; jj < fr.list->numneigh[i]; ++jj, stored += words) {
        const int j = fr.list->firstneigh[i][jj] & NEIGHMASK;
        if ((fr.tag[i] < fr.tag[j] ? i : j) >= fr.nlocal) continue;
        State s;
        std::memcpy(static_cast<void*>(&s), stored, sizeof s);
        c.stored += law_.stored_energy(s);
        c.bonds += Law::bonded(s) ? 1.0 : 0.0;
      }
    }
    return c;
  }

 private:
  /// The loop for one kind of ledger. Flattened, and all it reads of the frame taken into locals: an out-of-line
  /// call or a store through memcpy in the loop would make the compiler reload them for every pair.
  template <class Ledger>
  [[gnu::flatten]] void run(const Frame& fr, Tally* tally) const {
    const Arrays at(fr);
    const int nlocal = fr.nlocal, inum = fr.list->inum;
    const int *ilist = fr.list->ilist, *numneigh = fr.list->numneigh;
    int* const* firstneigh = fr.list->firstneigh;
    const StepContext<double> step = fr.step;
    const bool setup = fr.setup, lammps_slip = fr.lammps_slip, install_bonds = fr.install_bonds;
    Ledger ledger;  // summed in the same order as through the account, but not through memory
    if constexpr (Ledger::enabled) ledger = Dim::ledger(*fr.account);
    double* stored = fr.history->states();
    for (int ii = 0; ii < inum; ++ii) {
      const int i = ilist[ii];  // owned
      const int* neighbours = firstneigh[i];
      // Atom i is read once and its sums kept in registers: the stores to the partners' sums could alias them.
      const Body di = at.body(i);
      const LAMMPS_NS::tagint tag_i = at.tag[i];
      Vector force_i = Vector::Zero();
      typename Dim::Torque torque_i = Dim::no_torque();
      for (int jj = 0, n = numneigh[i]; jj < n; ++jj, stored += words) {
        const int j = neighbours[jj] & NEIGHMASK;
        if (at.apart(di, j) && !Law::bonded(load(stored))) {  // no force, no history
          if constexpr (damped && Ledger::enabled) {
            if (!setup && std::any_of(stored + law_words, stored + words, [](double w) { return w != 0.0; })) {
              const int a = at.tag[i] < at.tag[j] ? i : j, b = a == i ? j : i;
              if (a < nlocal)
                ledger.damping +=
                    dashpot_work(stored, Dim::template geometry<true>(at.body(a), at.body(b), step.dt).increment, step);
            }
          }
          reset(stored);
          continue;
        }
        const bool i_first = tag_i < at.tag[j];
        const int a = i_first ? i : j, b = i_first ? j : i;
        const Body dj = at.body(j);
        // Two calls, not one on bodies selected by reference: that would pass both bodies through memory.
        decltype(Dim::template geometry<damped>(di, dj, step.dt)) g;
        if (i_first)
          g = Dim::template geometry<damped>(di, dj, step.dt);
        else
          g = Dim::template geometry<damped>(dj, di, step.dt);
        State s = load(stored);
        if (g.increment.overlap <= 0.0 && !Law::bonded(s)) {
          if constexpr (damped && Ledger::enabled) {
            if (a < nlocal && !setup) ledger.damping += dashpot_work(stored, g.increment, step);
          }
          reset(stored);
          continue;
        }
        if (install_bonds && g.increment.overlap > 0.0) {
          Law::install_bond(s);
          std::memcpy(stored, &s, sizeof s);
        }
        if (setup) {  // as pair granular: the forces of the configuration, the history left as it is
          Dim::freeze(g.increment);
        } else if (lammps_slip) {  // LAMMPS's slip velocity takes the radii as lever arms
          Dim::lammps_slip(g, di, dj, step.dt);
        }
        decltype(law_.update(s, g.increment, step)) r;
        if (a < nlocal && !setup) {  // a contact is booked once: where its atom a is owned, not in setup
          r = law_.update(s, g.increment, step, ledger);
          if (r.broke != decltype(r.broke)::none) fr.account->broken[std::size_t(r.broke)] += 1.0;
        } else {
          r = law_.update(s, g.increment, step);
        }
        if constexpr (damped) {  // the dashpot forces: the response less the springs'
          const double fn = r.fn - law_.normal_force(s);
          const Shear fs = r.fs - law_.shear_force(s);
          if constexpr (Ledger::enabled) {
            if (a < nlocal && !setup)  // the law booked fn, fs over the step: half of it goes to the last forces
              ledger.damping +=
                  dashpot_work(stored, g.increment, step) -
                  0.5 * (fn * g.increment.normal_velocity + detail::dot(fs, g.increment.shear_velocity)) * step.dt;
          }
          stored[law_words] = fn;  // in a setup too: its forces make the first half-kick
          detail::store(stored + law_words + 1, fs);
        }
        if (!setup) save(s, stored);
        const auto load = pair_load(g, r);
        if (i_first) {
          force_i = force_i + load.force_i;
          torque_i += load.torque_i;
          if (j < nlocal) at.add(j, -load.force_i, load.torque_j);
        } else {
          force_i = force_i - load.force_i;
          torque_i += load.torque_j;
          if (j < nlocal) at.add(j, load.force_i, load.torque_i);
        }
        if (tally) {
          const Vector i_minus_j = di.position - dj.position;
          double force[3], arm[3];
          Dim::put(force, load.force_i);
          Dim::put(arm, i_first ? i_minus_j : Vector(-i_minus_j));
          tally->pair(a, b, force, arm);
        }
      }
      at.add(i, force_i, torque_i);
    }
    if constexpr (Ledger::enabled) Dim::book(*fr.account, ledger);
  }

  /// LAMMPS's per-atom arrays as the flat blocks they are (x[k] is x[0] + 3 k), one load less per access.
  struct Arrays {
    explicit Arrays(const Frame& fr)
        : tag(fr.tag),
          x(fr.x[0]),
          v(fr.v[0]),
          omega(fr.omega[0]),
          radius(fr.radius),
          rmass(fr.rmass),
          f(fr.f[0]),
          torque(fr.torque[0]) {}
    Body body(int k) const noexcept {  // the mass only where the dashpots read it
      return Dim::body(x + 3 * k, v + 3 * k, omega + 3 * k, radius[k], damped ? rmass[k] : 0.0);
    }
    /// Apart by more than rounding: the centre distance exceeds the radii's sum by a relative 5e-13, so that the
    /// kinematics' overlap would be negative too. The test needs no square root and no state.
    bool apart(const Body& i, int j) const noexcept {
      const double reach = i.radius + radius[j];
      return Dim::distance_squared(x + 3 * j, i.position.data()) > reach * reach * (1.0 + 1e-12);
    }
    void add(int k, const Vector& force, const typename Dim::Torque& moment) const noexcept {
      Dim::add(f + 3 * k, torque + 3 * k, force, moment);
    }
    const LAMMPS_NS::tagint* tag;
    const double *x, *v, *omega, *radius, *rmass;
    double *f, *torque;
  };
  static constexpr State fresh{};
  static void reset(double* stored) noexcept {
    std::memcpy(stored, &fresh, sizeof fresh);
    if constexpr (damped) std::fill(stored + law_words, stored + words, 0.0);
  }
  /// Half the work of the last step's dashpot forces (stored) over this step's displacement, J.
  template <class In>
  static double dashpot_work(const double* stored, const In& in, const StepContext<double>& step) {
    return 0.5 *
           (stored[law_words] * in.normal_velocity +
            detail::dot(detail::load_shear<Shear>(stored + law_words + 1), in.shear_velocity)) *
           step.dt;
  }
  static State load(const double* from) noexcept {
    State s;
    std::memcpy(static_cast<void*>(&s), from, sizeof s);
    return s;
  }
  /// Word by word: the law has just written the fields one by one, and a wider load of them would wait.
  static void save(const State& s, double* to) noexcept {
    const char* from = reinterpret_cast<const char*>(&s);
    constexpr std::size_t whole = sizeof(State) / sizeof(double), rest = sizeof(State) % sizeof(double);
    for (std::size_t k = 0; k < whole; ++k) {
      std::uint64_t word;
      std::memcpy(&word, from + k * sizeof word, sizeof word);
      asm("" : "+r"(word));  // one register each: merged into a wider load, the copy would wait for the stores
      std::memcpy(to + k, &word, sizeof word);
    }
    if constexpr (rest > 0) std::memcpy(to + whole, from + whole * sizeof(double), rest);
  }
  Law law_;
};

/// The compositions the pair style offers in 2D: every part of each slot, the user's included (part_list.hpp).
using OfferedLaws = Compositions<NormalParts, TangentialParts, RollingParts, DampingParts>;

/// The 3D parts the pair style offers (a few of spatial/part_list.hpp's: every composition is a loop to compile).
namespace offered3d {
using Normal = PartList<LinearNormal, BondedNormal>;
using Tangential = PartList<spatial::CoulombTangential, spatial::BondedTangential>;
using Rolling = PartList<spatial::NoRolling, spatial::PlasticRolling, spatial::SimplifiedRolling>;
using Twisting = PartList<spatial::NoTwisting, spatial::PlasticTwisting, spatial::BondedTwisting>;
using Damping = PartList<spatial::NoDamping, spatial::ViscousDamping>;
}  // namespace offered3d
using OfferedLaws3d =
    Compositions<offered3d::Normal, offered3d::Tangential, offered3d::Rolling, offered3d::Twisting, offered3d::Damping>;

#ifndef MICROCONTACT_LAW_UNITS
#error "MICROCONTACT_LAW_UNITS: the number of translation units law_unit.cpp is compiled in (CMakeLists.txt)"
#endif
/// The loops are compiled in MICROCONTACT_LAW_UNITS translation units (law_unit.cpp), in parallel: one unit holding
/// all of them took minutes.
inline constexpr std::size_t law_units = MICROCONTACT_LAW_UNITS;

/// The loop of composition `number` of dimension `Dimension` (OfferedLaws, OfferedLaws3d), one of unit `Unit`'s
/// (law_unit.cpp instantiates it).
template <int Dimension, std::size_t Unit>
std::unique_ptr<Loop> make_unit_loop(std::size_t number, const Parameters<double>& p);

namespace detail {
template <int Dimension, std::size_t... Unit>
std::unique_ptr<Loop> make_loop_in_unit(std::size_t number, const Parameters<double>& p, std::index_sequence<Unit...>) {
  using Make = std::unique_ptr<Loop> (*)(std::size_t, const Parameters<double>&);
  constexpr Make units[] = {&make_unit_loop<Dimension, Unit>...};
  return units[number % law_units](number, p);
}
}  // namespace detail

/// The 2D loop of the composition named slot by slot; throws std::invalid_argument for an unknown name.
inline std::unique_ptr<Loop> make_loop(const std::string& normal, const std::string& tangential,
                                       const std::string& rolling, const std::string& damping,
                                       const Parameters<double>& p) {
  return detail::make_loop_in_unit<2>(OfferedLaws::index({normal, tangential, rolling, damping}), p,
                                      std::make_index_sequence<law_units>{});
}

/// The 3D loop of the composition named; throws std::invalid_argument for a name not offered in 3D.
inline std::unique_ptr<Loop> make_loop(const spatial::PartNames& n, const Parameters<double>& p) {
  return detail::make_loop_in_unit<3>(OfferedLaws3d::index({n.normal, n.tangential, n.rolling, n.twisting, n.damping}),
                                      p, std::make_index_sequence<law_units>{});
}

}  // namespace microcontact::lammps
