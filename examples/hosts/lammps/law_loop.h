/// @brief The force loop of pair_style microcontact for one composition of the laws: the library's kinematics,
/// update and loads for every pair of LAMMPS's neighbour list (docs/lammps.md).
#pragma once

#include <cstdint>
#include <cstring>
#include <memory>
#include <string>
#include <utility>

#include "account.h"
#include "fix_microcontact_history.h"
#include "microcontact/microcontact.hpp"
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

/// Called for each pair that carries a load: atoms a, b (a has the lower ID), the force on a, a - b.
struct Tally {
  virtual ~Tally() = default;
  virtual void pair(int a, int b, const Vector2<double>& force_a, const Vector2<double>& a_minus_b) = 0;
};

/// The force loop of one composition, chosen at run time by make_loop.
class Loop : public StateLaw {
 public:
  virtual int state_words() const noexcept = 0;
  virtual bool has_bond() const noexcept = 0;  ///< a composition with a bonded part
  virtual std::string name() const = 0;
  virtual void compute(const Frame& frame, Tally* tally) const = 0;
  virtual Census census(const Frame& frame) const = 0;
};

template <class Law>
class LawLoop final : public Loop {
 public:
  using State = typename Law::State;
  explicit LawLoop(const Parameters<double>& p) : law_(p) {}
  /// With dashpots a pair also keeps the dashpot forces of its last step (normal, tangential), after the law's
  /// state: the energy they dissipate is booked by the trapezoid rule, half the last step's force and half this
  /// step's over this step's displacement, as velocity Verlet applies each force for half a step on either side.
  static constexpr bool damped = Law::DampingPart::present;
  static constexpr std::size_t law_words = (sizeof(State) + sizeof(double) - 1) / sizeof(double);
  static constexpr std::size_t words = law_words + (damped ? 2 : 0);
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
      run<EnergyLedger<double>>(fr, tally);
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
    if constexpr (Ledger::enabled) ledger = fr.account->ledger;
    double* stored = fr.history->states();
    for (int ii = 0; ii < inum; ++ii) {
      const int i = ilist[ii];  // owned
      const int* neighbours = firstneigh[i];
      // Atom i is read once and its sums kept in registers: the stores to the partners' sums could alias them.
      const Disk<double> di = at.disk(i);
      const LAMMPS_NS::tagint tag_i = at.tag[i];
      Vector2<double> force_i(0.0, 0.0);
      double torque_i = 0.0;
      for (int jj = 0, n = numneigh[i]; jj < n; ++jj, stored += words) {
        const int j = neighbours[jj] & NEIGHMASK;
        if (at.apart(di, j) && !Law::bonded(load(stored))) {  // no force, no history
          if constexpr (damped && Ledger::enabled) {
            if (!setup && (stored[law_words] != 0.0 || stored[law_words + 1] != 0.0)) {
              const int a = at.tag[i] < at.tag[j] ? i : j, b = a == i ? j : i;
              if (a < nlocal)
                ledger.damping += dashpot_work(stored, disk_disk(at.disk(a), at.disk(b), step.dt).increment, step);
            }
          }
          reset(stored);
          continue;
        }
        const bool i_first = tag_i < at.tag[j];
        const int a = i_first ? i : j, b = i_first ? j : i;
        const Disk<double> dj = at.disk(j);
        // Two calls, not one on disks selected by reference: that would pass both disks through memory.
        ContactGeometry<double> g;
        if (i_first)
          g = disk_disk<damped>(di, dj, step.dt);
        else
          g = disk_disk<damped>(dj, di, step.dt);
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
          g.increment.d_shear = 0.0;
          g.increment.d_rotation = 0.0;
        } else if (lammps_slip) {  // LAMMPS's slip velocity takes the radii as lever arms
          g.increment.shear_velocity += 0.5 * g.increment.overlap * (di.spin + dj.spin);
          g.increment.d_shear = g.increment.shear_velocity * step.dt;
        }
        Response<double> r;
        if (a < nlocal && !setup) {  // a contact is booked once: where its atom a is owned, not in setup
          r = law_.update(s, g.increment, step, ledger);
          if (r.broke != Failure::none) fr.account->broken[std::size_t(r.broke)] += 1.0;
        } else {
          r = law_.update(s, g.increment, step);
        }
        if constexpr (damped) {  // the dashpot forces: the response less the springs'
          const double fn = r.fn - law_.normal_force(s), fs = r.fs - law_.shear_force(s);
          if constexpr (Ledger::enabled) {
            if (a < nlocal && !setup)  // the law booked fn, fs over the step: half of it goes to the last forces
              ledger.damping += dashpot_work(stored, g.increment, step) -
                                0.5 * (fn * g.increment.normal_velocity + fs * g.increment.shear_velocity) * step.dt;
          }
          stored[law_words] = fn;  // in a setup too: its forces make the first half-kick
          stored[law_words + 1] = fs;
        }
        if (!setup) save(s, stored);
        const PairLoad<double> load = pair_load(g, r);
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
          const Vector2<double> i_minus_j = di.position - dj.position;
          tally->pair(a, b, load.force_i, i_first ? i_minus_j : Vector2<double>(-i_minus_j));
        }
      }
      at.add(i, force_i, torque_i);
    }
    if constexpr (Ledger::enabled) fr.account->ledger = ledger;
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
    Disk<double> disk(int k) const noexcept {
      Disk<double> d;
      d.position = Vector2<double>(x[3 * k], x[3 * k + 1]);
      d.velocity = Vector2<double>(v[3 * k], v[3 * k + 1]);
      d.spin = omega[3 * k + 2];
      d.radius = radius[k];
      d.mass = damped ? rmass[k] : 0.0;  // only the dashpots read it
      return d;
    }
    /// Apart by more than rounding: the centre distance exceeds the radii's sum by a relative 5e-13, so that
    /// disk_disk's overlap would be negative too. The test needs no square root and no state.
    bool apart(const Disk<double>& i, int j) const noexcept {
      const double dx = x[3 * j] - i.position.x(), dy = x[3 * j + 1] - i.position.y();
      const double reach = i.radius + radius[j];
      return dx * dx + dy * dy > reach * reach * (1.0 + 1e-12);
    }
    void add(int k, const Vector2<double>& force, double moment) const noexcept {
      f[3 * k] += force.x();
      f[3 * k + 1] += force.y();
      torque[3 * k + 2] += moment;
    }
    const LAMMPS_NS::tagint* tag;
    const double *x, *v, *omega, *radius, *rmass;
    double *f, *torque;
  };
  static constexpr State fresh{};
  static void reset(double* stored) noexcept {
    std::memcpy(stored, &fresh, sizeof fresh);
    if constexpr (damped) stored[law_words] = stored[law_words + 1] = 0.0;
  }
  /// Half the work of the last step's dashpot forces (stored) over this step's displacement, J.
  static double dashpot_work(const double* stored, const Increment<double>& in, const StepContext<double>& step) {
    return 0.5 * (stored[law_words] * in.normal_velocity + stored[law_words + 1] * in.shear_velocity) * step.dt;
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

/// The compositions the pair style offers: every part of each slot, the user's included (part_list.hpp).
using OfferedLaws = Compositions<NormalParts, TangentialParts, RollingParts, DampingParts>;

#ifndef MICROCONTACT_LAW_UNITS
#error "MICROCONTACT_LAW_UNITS: the number of translation units law_unit.cpp is compiled in (CMakeLists.txt)"
#endif
/// The loops are compiled in MICROCONTACT_LAW_UNITS translation units (law_unit.cpp), in parallel: one unit holding
/// all of them took minutes.
inline constexpr std::size_t law_units = MICROCONTACT_LAW_UNITS;

/// The loop of composition `number`, one of unit `Unit`'s (law_unit.cpp instantiates it).
template <std::size_t Unit>
std::unique_ptr<Loop> make_unit_loop(std::size_t number, const Parameters<double>& p);

namespace detail {
template <std::size_t... Unit>
std::unique_ptr<Loop> make_loop_in_unit(std::size_t number, const Parameters<double>& p, std::index_sequence<Unit...>) {
  using Make = std::unique_ptr<Loop> (*)(std::size_t, const Parameters<double>&);
  constexpr Make units[] = {&make_unit_loop<Unit>...};
  return units[number % law_units](number, p);
}
}  // namespace detail

/// The loop of the composition named slot by slot; throws std::invalid_argument for an unknown name.
inline std::unique_ptr<Loop> make_loop(const std::string& normal, const std::string& tangential,
                                       const std::string& rolling, const std::string& damping,
                                       const Parameters<double>& p) {
  return detail::make_loop_in_unit(OfferedLaws::index({normal, tangential, rolling, damping}), p,
                                   std::make_index_sequence<law_units>{});
}

}  // namespace microcontact::lammps
