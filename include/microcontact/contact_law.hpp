/// @brief A contact law composed at compile time from its parts, and its per-contact state (docs/laws/README.md).
#pragma once

#include <algorithm>
#include <type_traits>

#include "microcontact/damping.hpp"
#include "microcontact/elastic_plastic.hpp"
#include "microcontact/failure.hpp"
#include "microcontact/increment.hpp"
#include "microcontact/ledger.hpp"
#include "microcontact/normal.hpp"
#include "microcontact/parameters.hpp"
#include "microcontact/rolling.hpp"
#include "microcontact/tangential.hpp"

namespace microcontact {

namespace detail {
struct NoBondState {};
}  // namespace detail

/// The contact law of An et al. (2018) and its relatives, one part per slot:
/// Normal (Eq. 1), Tangential (Eq. 2), Rolling (Eqs. 3-11) and Damping.
/// A part left out adds no byte to State and no instruction to update().
template <class T, template <class> class Normal = LinearNormal, template <class> class Tangential = CoulombTangential,
          template <class> class Rolling = NoRolling, template <class> class Damping = NoDamping>
class ContactLaw {
 public:
  using Scalar = T;
  using NormalPart = Normal<T>;
  using TangentialPart = Tangential<T>;
  using RollingPart = Rolling<T>;
  using DampingPart = Damping<T>;
  static_assert(std::is_floating_point_v<T>, "the scalar must be float, double or long double");

  /// True when some part has a bond: only then does State carry the bond flag.
  static constexpr bool has_bond = NormalPart::bonded || TangentialPart::bonded || RollingPart::bonded;

  /// The per-contact state: trivially copyable, for the host's own history arrays.
  struct State : NormalPart::State,
                 TangentialPart::State,
                 RollingPart::State,
                 std::conditional_t<has_bond, BondState, detail::NoBondState> {};
  static_assert(std::is_trivially_copyable_v<State>);

  /// Validates the parameters that the parts use; throws invalid_parameter.
  explicit ContactLaw(const Parameters<T>& p = {}) : normal_(p), tangential_(p), rolling_(p), damping_(p) {}

  /// Installs the bond on a contact (a no-op without bonded parts). A broken bond never re-forms.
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

  /// Advances one contact by one step. noexcept, allocation-free, no globals. Preconditions
  /// (not re-checked): finite increments, step.bond_strength finite and >= 0.
  template <class Ledger = NullLedger>
  Response<T> update(State& s, const Increment<T>& in, const StepContext<T>& step, Ledger& ledger) const noexcept {
    Response<T> r;
    if constexpr (has_bond) {
      if (s.bonded) {
        r = bonded_update(s, in, step, ledger);
        return damp(r, s, in, step, ledger);
      }
    }
    r = unbonded_update(s, in, ledger);
    return damp(r, s, in, step, ledger);
  }

  Response<T> update(State& s, const Increment<T>& in, const StepContext<T>& step) const noexcept {
    NullLedger none;
    return update(s, in, step, none);
  }

  /// Stored energy of each spring, J: a query on the state (Eq. 14 plus the rolling spring).
  T normal_energy(const State& s) const noexcept { return normal_.energy(s); }
  T shear_energy(const State& s) const noexcept { return tangential_.energy(s); }
  T rolling_energy(const State& s) const noexcept { return rolling_.energy(s, bonded(s)); }
  T stored_energy(const State& s) const noexcept { return normal_energy(s) + shear_energy(s) + rolling_energy(s); }

  static T normal_force(const State& s) noexcept { return s.fn; }
  static T shear_force(const State& s) noexcept { return TangentialPart::force(s); }
  static T moment(const State& s) noexcept { return RollingPart::moment(s); }

  const NormalPart& normal() const noexcept { return normal_; }
  const TangentialPart& tangential() const noexcept { return tangential_; }
  const RollingPart& rolling() const noexcept { return rolling_; }

 private:
  /// The bonded path: trial forces with the bond intact, then the three criteria in the
  /// order tension, shear, rolling; the first one met breaks the whole bond.
  template <class Ledger>
  Response<T> bonded_update(State& s, const Increment<T>& in, const StepContext<T>& step,
                            Ledger& ledger) const noexcept {
    const T strength = step.bond_strength;
    const T fn = normal_.force(in.overlap, NormalPart::bonded);
    const T fn_positive = detail::positive_part(fn);
    T fs;
    T slip = T(0);
    if constexpr (TangentialPart::bonded) {
      fs = tangential_.trial(s, in.d_shear);
    } else {
      fs = tangential_.slide(s, tangential_.trial(s, in.d_shear), fn_positive, slip);
    }
    T m;
    T roll = T(0);
    if constexpr (RollingPart::bonded) {
      m = rolling_.bonded_trial(s, in.d_rotation, fn, strength, roll);
    } else {
      m = rolling_.roll(s, rolling_.trial(s, in.d_rotation), fn_positive, roll);
    }
    Failure broke = Failure::none;
    if (normal_.breaks(fn, strength)) {
      broke = Failure::tension;
    } else if (tangential_.breaks(fs)) {
      broke = Failure::shear;
    } else if constexpr (RollingPart::bonded) {
      if (rolling_.breaks(s, m, fn, strength)) broke = Failure::rolling;
    }
    // Tally only what can be non-zero: an intact bonded spring does not slip, and Eq. 11 does not
    // soften. Adding a known zero is not free: the sum stays a serial chain through every contact.
    if constexpr (Ledger::enabled) {
      if constexpr (!TangentialPart::bonded) ledger.slip += slip;
      if constexpr (RollingPart::bonded) {
        if (roll > T(0)) {
          ledger.bond[int(Failure::rolling)] += roll;  // Eq. 9 softening is bond damage
        } else if (roll < T(0)) {
          ledger.exchange -= roll;  // Eq. 9's envelope lifted by F_n or R_nb at fixed rotation
        }
      } else {
        ledger.rolling += roll;
      }
    }
    s.fn = fn;
    tangential_.store(s, fs);
    rolling_.store(s, m);
    if (broke != Failure::none) break_bond(s, broke, ledger);
    return {s.fn, shear_force(s), moment(s), broke};
  }

  /// At the break: the divider, the slider and the roller take over at once; the stored
  /// energy this releases is the bond energy of the failure mode.
  template <class Ledger>
  void break_bond(State& s, Failure broke, Ledger& ledger) const noexcept {
    [[maybe_unused]] const T before = stored_energy(s);
    s.bonded = false;
    s.failure = broke;
    s.fn = std::max(s.fn, T(0));
    T unused;
    tangential_.store(s, tangential_.slide(s, shear_force(s), s.fn, unused));
    rolling_.store(s, rolling_.roll(s, moment(s), s.fn, unused));
    if constexpr (Ledger::enabled) ledger.bond[int(broke)] += before - stored_energy(s);
  }

  template <class Ledger>
  Response<T> unbonded_update(State& s, const Increment<T>& in, Ledger& ledger) const noexcept {
    const T fn = normal_.force(in.overlap, false);
    T slip;
    const T fs = tangential_.slide(s, tangential_.trial(s, in.d_shear), fn, slip);
    T roll;
    const T m = rolling_.roll(s, rolling_.trial(s, in.d_rotation), fn, roll);
    if constexpr (Ledger::enabled) {
      ledger.slip += slip;
      ledger.rolling += roll;
    }
    s.fn = fn;
    tangential_.store(s, fs);
    rolling_.store(s, m);
    return {fn, fs, m, Failure::none};
  }

  template <class Ledger>
  Response<T> damp(Response<T>& r, const State& s, const Increment<T>& in, const StepContext<T>& step,
                   Ledger& ledger) const noexcept {
    if constexpr (DampingPart::present) {
      const bool intact = bonded(s);
      const T work =
          damping_.template apply<TangentialPart::present>(r, intact, intact && NormalPart::bonded, in, step);
      if constexpr (Ledger::enabled) ledger.damping += work;
    } else {
      (void)s, (void)in, (void)step, (void)ledger;
    }
    return r;
  }

  NormalPart normal_;
  TangentialPart tangential_;
  RollingPart rolling_;
  DampingPart damping_;
};

/// The paper's model: bonded normal and tangential parts, simplified rolling (Eq. 11).
template <class T>
using BondedContact = ContactLaw<T, BondedNormal, BondedTangential, SimplifiedRolling>;
/// The same with the full nonlinear rolling law (Eq. 9).
template <class T>
using BondedNonlinearContact = ContactLaw<T, BondedNormal, BondedTangential, NonlinearRolling>;
/// Unbonded granular contact: linear normal, Coulomb, plastic rolling.
template <class T>
using RollingFrictionContact = ContactLaw<T, LinearNormal, CoulombTangential, PlasticRolling>;
/// The minimal law: linear normal and Coulomb.
template <class T>
using FrictionalContact = ContactLaw<T, LinearNormal, CoulombTangential>;

using BondedContactd = BondedContact<double>;
using BondedContactf = BondedContact<float>;
using BondedNonlinearContactd = BondedNonlinearContact<double>;
using BondedNonlinearContactf = BondedNonlinearContact<float>;
using RollingFrictionContactd = RollingFrictionContact<double>;
using RollingFrictionContactf = RollingFrictionContact<float>;
using FrictionalContactd = FrictionalContact<double>;
using FrictionalContactf = FrictionalContact<float>;

}  // namespace microcontact
