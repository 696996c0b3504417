/// @brief A 3D contact law on spheres composed at compile time from its parts, and its per-contact state
/// (docs/laws/spatial.md).
#pragma once

#include <cmath>
#include <cstddef>
#include <limits>
#include <string>
#include <type_traits>

#include "microcontact/check.hpp"
#include "microcontact/elastic_plastic.hpp"
#include "microcontact/increment.hpp"
#include "microcontact/normal.hpp"
#include "microcontact/parameters.hpp"
#include "microcontact/part_contract.hpp"
#include "microcontact/spatial/coupling.hpp"
#include "microcontact/spatial/damping.hpp"
#include "microcontact/spatial/failure.hpp"
#include "microcontact/spatial/frame.hpp"
#include "microcontact/spatial/increment.hpp"
#include "microcontact/spatial/ledger.hpp"
#include "microcontact/spatial/part_contract.hpp"
#include "microcontact/spatial/rolling.hpp"
#include "microcontact/spatial/tangential.hpp"
#include "microcontact/spatial/twisting.hpp"

namespace microcontact::spatial {

namespace detail {
struct NoBondState {};
}  // namespace detail

/// A contact law on spheres, one part per slot: Normal (the planar normal parts, unchanged: they see the
/// overlap and the planar Coupling), Tangential (vector Eq. 2), Rolling (bending, vector), Twisting
/// (scalar about n) and Damping. A part left out adds no byte to State and no instruction to update().
template <class T, template <class> class Normal = LinearNormal, template <class> class Tangential = CoulombTangential,
          template <class> class Rolling = NoRolling, template <class> class Twisting = NoTwisting,
          template <class> class Damping = NoDamping>
class ContactLaw {
 public:
  using Scalar = T;
  using NormalPart = Normal<T>;
  using TangentialPart = Tangential<T>;
  using RollingPart = Rolling<T>;
  using TwistingPart = Twisting<T>;
  using DampingPart = Damping<T>;
  static_assert(std::is_floating_point_v<T>, "the scalar must be float, double or long double");
  static_assert(microcontact::contract::normal_part<NormalPart>() && contract::tangential_part<TangentialPart>() &&
                contract::rolling_part<RollingPart>() && contract::twisting_part<TwistingPart>() &&
                contract::damping_part<DampingPart>());
  static_assert(!TwistingPart::present || TangentialPart::present,
                "a twisting part takes K_t = K_s R^2 / 2 from the tangential part: compose it with one");

  static constexpr bool has_bond =
      NormalPart::bonded || TangentialPart::bonded || RollingPart::bonded || TwistingPart::bonded;
  static constexpr bool has_vectors = TangentialPart::present || RollingPart::present;

  /// The per-contact state, one base per part, trivially copyable (copy with `=` or memcpy, reset with State{}).
  struct State : NormalPart::State,
                 TangentialPart::State,
                 RollingPart::State,
                 TwistingPart::State,
                 std::conditional_t<has_bond, BondState, detail::NoBondState> {};
  static_assert(std::is_trivially_copyable_v<State>);

  static constexpr ParameterList reads =
      NormalPart::reads | TangentialPart::reads | RollingPart::reads | TwistingPart::reads | DampingPart::reads;
  static_assert(reads.names_unique(), "two parts of this law declare different parameters of the same name");

  /// Checks the parameters the parts read against their declarations; throws invalid_parameter.
  explicit ContactLaw(const Parameters<T>& p = {})
      : normal_(checked_parameters(p)), tangential_(p), rolling_(p), twisting_(p), damping_(p) {
    if constexpr (microcontact::contract::constant_stiffness<NormalPart>()) {
      kn_root_ = std::sqrt(normal_stiffness());
      if constexpr (RollingPart::present) {
        require_derived("kn", normal_stiffness(), rolling_stiffness(), "K_r = K_n R^2 / 4");
        require_derived("kn", normal_stiffness(), T(1) / rolling_stiffness(), "1 / K_r = 4 / (K_n R^2)");
      }
    }
    if constexpr (microcontact::contract::constant_stiffness<TangentialPart>()) {
      ks_root_ = std::sqrt(shear_stiffness());
      if constexpr (TwistingPart::present) {
        require_derived("ks", shear_stiffness(), twisting_stiffness(), "K_t = K_s R^2 / 2");
        require_derived("ks", shear_stiffness(), T(1) / twisting_stiffness(), "1 / K_t = 2 / (K_s R^2)");
      }
    }
  }

  /// "normal=bonded tangential=bonded rolling=simplified twisting=bonded damping=none".
  static std::string name() {
    return std::string("normal=") + NormalPart::name + " tangential=" + TangentialPart::name +
           " rolling=" + RollingPart::name + " twisting=" + TwistingPart::name + " damping=" + DampingPart::name;
  }

  /// Installs the bond (a no-op without bonded parts). A broken bond never re-forms.
  static void install_bond(State& s) noexcept {
    if constexpr (has_bond) {
      if (s.failure == Failure::none) s.bonded = true;
    }
  }
  static bool bonded(const State& s) noexcept {
    if constexpr (has_bond) return s.bonded;
    return false;
  }
  static Failure failure(const State& s) noexcept {
    if constexpr (has_bond) return s.failure;
    return Failure::none;
  }

  /// For a host that swaps bodies i and j of a contact: the state as seen from the other side.
  static void mirror(State& s) noexcept {
    NormalPart::mirror(s);
    TangentialPart::mirror(s);
    RollingPart::mirror(s);
    TwistingPart::mirror(s);
  }

  /// Advances one contact by one step: noexcept, allocation-free, no globals. Preconditions (not
  /// re-checked): finite increments, a unit `normal` with d_shear and d_bending normal to it, step.rnb
  /// finite and >= 0, and for dashpots a finite dt (> 0 for the moment dashpots), velocities and
  /// effective_mass >= 0. With MICROCONTACT_CHECK the scalar inputs and the loads returned are checked.
  template <class Ledger = NullLedger>
  Response<T> update(State& s, const Increment<T>& in, const StepContext<T>& step, Ledger& ledger) const noexcept {
    if constexpr (checked) check_increment(s, in, step);
    Coupling<T> c = bond_coupling(s, step.rnb);
    if constexpr (has_vectors) c.frame = Frame<T>::of(in.normal, in.frame_spin);
    Response<T> r;
    if constexpr (has_bond) {
      if (c.bonded) {
        r = step_springs<true>(s, in, c, ledger);
        return damp(r, s, in, step, c, ledger);
      }
    }
    r = step_springs<false>(s, in, c, ledger);
    return damp(r, s, in, step, c, ledger);
  }

  Response<T> update(State& s, const Increment<T>& in, const StepContext<T>& step) const noexcept {
    NullLedger none;
    return update(s, in, step, none);
  }

  /// What the parts see of each other in the state `s`.
  Coupling<T> coupling(const State& s, T rnb = T(0)) const noexcept {
    Coupling<T> c = bond_coupling(s, rnb);
    fill_stiffness(s, c, normal_.force(s));
    return c;
  }

  /// Stored energy of each spring, J: a query on the state.
  T normal_energy(const State& s) const noexcept { return normal_.energy(s, coupling(s)); }
  T shear_energy(const State& s) const noexcept { return tangential_.energy(s, coupling(s)); }
  T rolling_energy(const State& s) const noexcept { return rolling_.energy(s, coupling(s)); }
  T twisting_energy(const State& s) const noexcept { return twisting_.energy(s, coupling(s)); }
  T stored_energy(const State& s) const noexcept {
    const Coupling<T> c = coupling(s);
    return normal_.energy(s, c) + tangential_.energy(s, c) + rolling_.energy(s, c) + twisting_.energy(s, c);
  }

  T normal_force(const State& s) const noexcept { return normal_.force(s); }
  Vector3<T> shear_force(const State& s) const noexcept { return tangential_.force(s); }
  Vector3<T> bending_moment(const State& s) const noexcept { return rolling_.force(s); }
  T twisting_moment(const State& s) const noexcept { return twisting_.force(s); }

  /// The springs' stiffnesses in the state `s` (a fresh State{} for a linear law): K_n, K_s, K_r, K_t.
  T normal_stiffness(const State& s = {}) const noexcept { return coupling(s).kn; }
  T shear_stiffness(const State& s = {}) const noexcept { return coupling(s).ks; }
  T rolling_stiffness(const State& s = {}) const noexcept { return rolling_.stiffness(s, coupling(s)); }
  T twisting_stiffness(const State& s = {}) const noexcept { return twisting_.stiffness(s, coupling(s)); }

 private:
  static const Parameters<T>& checked_parameters(const Parameters<T>& p) {
    require(p, reads);
    return p;
  }

  static Coupling<T> bond_coupling(const State& s, T rnb) noexcept {
    Coupling<T> c;
    c.rnb = rnb;
    c.bonded = bonded(s);
    c.tension = NormalPart::bonded && c.bonded;
    return c;
  }

  /// The normal force `fn` and the stiffnesses the tangential, rolling and twisting parts read.
  void fill_stiffness(const State& s, Coupling<T>& c, T fn) const noexcept {
    c.fn = fn;
    c.fn_compressive = microcontact::detail::positive_part(fn);
    c.kn = normal_.stiffness(s, c);
    c.kn_inverse = normal_.compliance(s, c);
    c.ks = tangential_.stiffness(s, c);
    c.ks_inverse = tangential_.compliance(s, c);
  }

  static void check_increment(const State& s, const Increment<T>& in, const StepContext<T>& step) noexcept {
    using microcontact::detail::check;
    check<T, ContactLaw>("overlap", in.overlap, &s);
    check<T, ContactLaw>("normal", in.normal.squaredNorm(), &s);
    check<T, ContactLaw>("d_shear", in.d_shear.squaredNorm(), &s);
    check<T, ContactLaw>("d_bending", in.d_bending.squaredNorm(), &s);
    check<T, ContactLaw>("d_twist", in.d_twist, &s);
    check<T, ContactLaw>("frame_spin", in.frame_spin, &s);
    check<T, ContactLaw>("rnb", step.rnb, &s, true);
    if constexpr (DampingPart::present) {
      check<T, ContactLaw>("dt", step.dt, &s, true);
      check<T, ContactLaw>("normal_velocity", in.normal_velocity, &s);
      check<T, ContactLaw>("shear_velocity", in.shear_velocity.squaredNorm(), &s);
      check<T, ContactLaw>("effective_mass", in.effective_mass, &s, true);
    }
  }

  /// One spring of a slot: its trial, then, unless its own bond holds it, its limit.
  template <bool Intact, class Part, class In, class C>
  static auto spring(const Part& part, State& s, const In& in, const C& c, T& damage, T& dissipated) noexcept {
    const auto trial = part.trial(s, in, c, damage);
    if constexpr (Intact && Part::bonded) {
      dissipated = T(0);
      return trial;
    } else {
      return part.return_map(s, trial, c, dissipated);
    }
  }

  /// The springs in the order normal, tangential, rolling, twisting (each sees the normal force and the
  /// stiffnesses of this step); with the bond intact, the criteria in the order tension, edge shear
  /// (named shear or twisting by its larger share), rolling: the first one met breaks the whole bond.
  template <bool Intact, class Ledger>
  Response<T> step_springs(State& s, const Increment<T>& in, Coupling<T>& c, Ledger& ledger) const noexcept {
    microcontact::Increment<T> planar;  // what a planar normal part reads: the overlap
    planar.overlap = in.overlap;
    T normal_damage, unused;
    const T fn = spring<Intact>(normal_, s, planar, c, normal_damage, unused);
    normal_.store(s, fn);
    fill_stiffness(s, c, fn);
    // Without a tension-carrying bond the divider has already made fn >= 0.
    if constexpr (!(Intact && NormalPart::bonded)) c.fn_compressive = fn;
    T shear_damage, slip, rolling_damage, roll, twisting_damage, twist;
    const Vector3<T> fs = spring<Intact>(tangential_, s, in, c, shear_damage, slip);
    const Vector3<T> m = spring<Intact>(rolling_, s, in, c, rolling_damage, roll);
    const T mt = spring<Intact>(twisting_, s, in, c, twisting_damage, twist);
    Failure broke = Failure::none;
    if constexpr (Intact) {
      if constexpr (TangentialPart::bonded) c.shear_bond = fs.norm();
      c.twist_bond = twisting_.bond_shear(mt);
      if (normal_.breaks(s, fn, c)) {
        broke = Failure::tension;
      } else if (tangential_.breaks(s, fs, c)) {
        broke = Failure::shear;
      } else if (twisting_.breaks(s, mt, c)) {
        broke = Failure::twisting;
      } else if (rolling_.breaks(s, m, c)) {
        broke = Failure::rolling;
      }
    }
    if constexpr (Ledger::enabled) {
      if constexpr (!(Intact && TangentialPart::bonded)) microcontact::detail::tally(ledger.slip, slip);
      if constexpr (!(Intact && RollingPart::bonded)) microcontact::detail::tally(ledger.rolling, roll);
      if constexpr (!(Intact && TwistingPart::bonded)) microcontact::detail::tally(ledger.twisting, twist);
      book_damage(ledger, Failure::tension, normal_damage);
      book_damage(ledger, Failure::shear, shear_damage);
      book_damage(ledger, Failure::rolling, rolling_damage);
      book_damage(ledger, Failure::twisting, twisting_damage);
    }
    tangential_.store(s, fs);
    rolling_.store(s, m);
    twisting_.store(s, mt);
    if constexpr (Intact) {
      if (broke != Failure::none) break_bond(s, broke, ledger);
    }
    return {normal_force(s), shear_force(s), bending_moment(s), twisting_moment(s), broke};
  }

  /// A trial's damage is bond damage of the slot's mode; a negative one is energy gained without work.
  template <class Ledger>
  static void book_damage(Ledger& ledger, Failure mode, T damage) noexcept {
    if (damage > T(0)) {
      microcontact::detail::tally(ledger.bond[std::size_t(mode)], damage);
    } else if (damage < T(0)) {
      microcontact::detail::tally(ledger.exchange, -damage);
    }
  }

  /// At the break the divider, slider, roller and twisting slider take over at once; the stored energy
  /// this releases is the bond energy of the failure mode.
  template <class Ledger>
  [[gnu::cold, gnu::noinline]] void break_bond(State& s, Failure broke, Ledger& ledger) const noexcept {
    [[maybe_unused]] const T before = stored_energy(s);
    s.bonded = false;
    s.failure = broke;
    T unused;
    Coupling<T> c = coupling(s);
    normal_.store(s, normal_.return_map(s, normal_force(s), c, unused));
    c = coupling(s);
    tangential_.store(s, tangential_.return_map(s, shear_force(s), c, unused));
    rolling_.store(s, rolling_.return_map(s, bending_moment(s), c, unused));
    twisting_.store(s, twisting_.return_map(s, twisting_moment(s), c, unused));
    if constexpr (Ledger::enabled)
      microcontact::detail::tally(ledger.bond[std::size_t(broke)], before - stored_energy(s));
  }

  template <class Ledger>
  Response<T> damp(Response<T>& r, const State& s, const Increment<T>& in, const StepContext<T>& step, Coupling<T>& c,
                   Ledger& ledger) const noexcept {
    if constexpr (DampingPart::present) {
      if constexpr (has_bond) {
        if (r.broke != Failure::none) c = coupling(s, c.rnb);
      }
      const bool shear_held = c.bonded && TangentialPart::bonded;
      DashpotInput<T> d;
      d.kn_root = kn_root_;
      d.ks_root = ks_root_;
      if constexpr (!microcontact::contract::constant_stiffness<NormalPart>()) d.kn_root = std::sqrt(c.kn);
      if constexpr (!microcontact::contract::constant_stiffness<TangentialPart>()) d.ks_root = std::sqrt(c.ks);
      d.shear_limit = shear_held ? infinity : tangential_.limit(c);
      if constexpr (DampingPart::moments) {
        d.rolling_limit = c.bonded && RollingPart::bonded ? infinity : rolling_.limit(c);
        d.twisting_limit = c.bonded && TwistingPart::bonded ? infinity : twisting_.limit(c);
      }
      const T work = damping_.apply(r, in, step, c, d);
      if constexpr (Ledger::enabled) microcontact::detail::tally(ledger.damping, work);
    } else {
      (void)s, (void)in, (void)step, (void)c, (void)ledger;
    }
    return r;
  }

  static constexpr T infinity = std::numeric_limits<T>::infinity();

  NormalPart normal_;
  TangentialPart tangential_;
  RollingPart rolling_;
  TwistingPart twisting_;
  DampingPart damping_;
  T kn_root_ = T(0);  ///< sqrt(K_n) when the normal part's stiffness is constant
  T ks_root_ = T(0);  ///< sqrt(K_s), likewise for the tangential part
};

/// The bonded 3D model: bonded normal, tangential and twisting, simplified rolling (the 3D Eq. 11).
template <class T>
using BondedContact = ContactLaw<T, BondedNormal, BondedTangential, SimplifiedRolling, BondedTwisting>;
/// Unbonded granular contact with rolling and twisting resistance.
template <class T>
using RollingFrictionContact = ContactLaw<T, LinearNormal, CoulombTangential, PlasticRolling, PlasticTwisting>;
/// The minimal law: linear normal and Coulomb.
template <class T>
using FrictionalContact = ContactLaw<T, LinearNormal, CoulombTangential>;
/// A frictionless linear contact.
template <class T>
using FrictionlessContact = ContactLaw<T, LinearNormal, NoTangential>;

using BondedContactd = BondedContact<double>;
using BondedContactf = BondedContact<float>;
using RollingFrictionContactd = RollingFrictionContact<double>;
using RollingFrictionContactf = RollingFrictionContact<float>;
using FrictionalContactd = FrictionalContact<double>;
using FrictionalContactf = FrictionalContact<float>;

}  // namespace microcontact::spatial
