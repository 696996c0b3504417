/// @brief The 3D part contract, checked at compile time: what each slot of spatial::ContactLaw requires
/// (docs/laws/spatial.md).
#pragma once

#include <type_traits>
#include <utility>

#include "microcontact/part_contract.hpp"
#include "microcontact/spatial/coupling.hpp"
#include "microcontact/spatial/damping.hpp"
#include "microcontact/spatial/increment.hpp"
#include "microcontact/spatial/vector.hpp"

namespace microcontact::spatial::contract {

namespace detail {
template <class P>
using S = typename P::Scalar;
template <class P>
using StateOf = typename P::State;
template <class P>
P& part();
template <class P>
StateOf<P>& state();
template <class P>
S<P>& scalar();
template <class P>
const Coupling<S<P>>& coupling();
template <class P>
const Increment<S<P>>& increment();

/// The value a slot's spring carries: a vector (tangential, rolling) or a scalar (twisting).
template <class P, bool vector>
using Value = std::conditional_t<vector, Vector3<S<P>>, S<P>>;

#define MICROCONTACT_DETECT(trait, ...)    \
  template <class P, bool V, class = void> \
  struct trait : std::false_type {};       \
  template <class P, bool V>               \
  struct trait<P, V, std::void_t<decltype(__VA_ARGS__)>> : std::true_type {};

MICROCONTACT_DETECT(has_trial,
                    Value<P, V>(std::as_const(part<P>()).trial(state<P>(), increment<P>(), coupling<P>(), scalar<P>())))
MICROCONTACT_DETECT(has_return_map,
                    Value<P, V>(std::as_const(part<P>()).return_map(std::as_const(state<P>()), Value<P, V>(),
                                                                    coupling<P>(), scalar<P>())))
MICROCONTACT_DETECT(has_breaks,
                    bool(std::as_const(part<P>()).breaks(std::as_const(state<P>()), Value<P, V>(), coupling<P>())))
MICROCONTACT_DETECT(has_store, std::as_const(part<P>()).store(state<P>(), Value<P, V>()))
MICROCONTACT_DETECT(has_force, Value<P, V>(std::as_const(part<P>()).force(std::as_const(state<P>()))))
MICROCONTACT_DETECT(has_energy, S<P>(std::as_const(part<P>()).energy(std::as_const(state<P>()), coupling<P>())))
MICROCONTACT_DETECT(has_stiffness, S<P>(std::as_const(part<P>()).stiffness(std::as_const(state<P>()), coupling<P>())))
MICROCONTACT_DETECT(has_compliance, S<P>(std::as_const(part<P>()).compliance(std::as_const(state<P>()), coupling<P>())))
MICROCONTACT_DETECT(has_limit, S<P>(std::as_const(part<P>()).limit(coupling<P>())))
MICROCONTACT_DETECT(has_bond_shear, S<P>(std::as_const(part<P>()).bond_shear(S<P>())))
MICROCONTACT_DETECT(has_mirror, P::mirror(state<P>()))
MICROCONTACT_DETECT(has_apply,
                    S<P>(std::as_const(part<P>()).apply(std::declval<Response<S<P>>&>(), increment<P>(),
                                                        std::declval<const StepContext<S<P>>&>(), coupling<P>(),
                                                        std::declval<const DashpotInput<S<P>>&>())))
MICROCONTACT_DETECT(has_moments, std::integral_constant<bool, P::moments>())
#undef MICROCONTACT_DETECT

/// A spring of a 3D slot, its load a Vector3<T> (`vector`) or a T; the messages name the member missing.
template <class P, bool vector>
constexpr bool spring() {
  microcontact::contract::detail::common<P>();
  static_assert(microcontact::contract::detail::has_state<P>::value,
                "spatial part contract: missing 'struct State' (empty when the part keeps none)");
  static_assert(std::is_trivially_copyable_v<StateOf<P>>, "spatial part contract: State must be trivially copyable");
  static_assert(has_trial<P, vector>::value,
                "spatial part contract: missing 'V trial(State&, const spatial::Increment<T>&, const "
                "spatial::Coupling<T>&, T& damage) const' (V = Vector3<T>, or T for twisting)");
  static_assert(has_return_map<P, vector>::value,
                "spatial part contract: missing 'V return_map(const State&, const V& trial, const "
                "spatial::Coupling<T>&, T& dissipated) const'");
  static_assert(has_breaks<P, vector>::value,
                "spatial part contract: missing 'bool breaks(const State&, const V& trial, const "
                "spatial::Coupling<T>&) const'");
  static_assert(has_store<P, vector>::value, "spatial part contract: missing 'void store(State&, const V&) const'");
  static_assert(has_force<P, vector>::value, "spatial part contract: missing 'V force(const State&) const'");
  static_assert(has_energy<P, vector>::value,
                "spatial part contract: missing 'T energy(const State&, const spatial::Coupling<T>&) const'");
  static_assert(has_stiffness<P, vector>::value,
                "spatial part contract: missing 'T stiffness(const State&, const spatial::Coupling<T>&) const'");
  static_assert(has_limit<P, vector>::value,
                "spatial part contract: missing 'T limit(const spatial::Coupling<T>&) const'");
  static_assert(has_mirror<P, vector>::value, "spatial part contract: missing 'static void mirror(State&)'");
  return true;
}
}  // namespace detail

/// The tangential slot: a vector spring that also gives its compliance 1 / K_s (the twisting spring's).
template <class P>
constexpr bool tangential_part() {
  detail::spring<P, true>();
  static_assert(detail::has_compliance<P, true>::value,
                "spatial tangential part contract: missing 'T compliance(const State&, const spatial::Coupling<T>&) "
                "const'");
  return true;
}

/// The rolling (bending) slot: a vector spring.
template <class P>
constexpr bool rolling_part() {
  return detail::spring<P, true>();
}

/// The twisting slot: a scalar spring about n that gives its share of the bond's edge shear stress.
template <class P>
constexpr bool twisting_part() {
  detail::spring<P, false>();
  static_assert(detail::has_bond_shear<P, false>::value,
                "spatial twisting part contract: missing 'T bond_shear(T m_twist) const' (0 for an unbonded part)");
  return true;
}

/// The damping slot: nothing but `present` when absent; otherwise `apply`.
template <class P>
constexpr bool damping_part() {
  microcontact::contract::detail::common<P>();
  if constexpr (P::present) {
    static_assert(
        detail::has_apply<P, false>::value,
        "spatial damping part contract: missing 'T apply(spatial::Response<T>&, const spatial::Increment<T>&, "
        "const StepContext<T>&, const spatial::Coupling<T>&, const spatial::DashpotInput<T>&) const'");
    static_assert(detail::has_moments<P, false>::value,
                  "spatial damping part contract: missing 'static constexpr bool moments' (whether it has rolling "
                  "and twisting dashpots)");
  }
  return true;
}

}  // namespace microcontact::spatial::contract
