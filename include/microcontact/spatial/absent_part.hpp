/// @brief The empty 3D tangential, rolling or twisting slot: no load, no state, no parameter (docs/laws/spatial.md).
#pragma once

#include <type_traits>

#include "microcontact/parameters.hpp"
#include "microcontact/spatial/coupling.hpp"
#include "microcontact/spatial/increment.hpp"

namespace microcontact::spatial {

/// The 3D slots besides the normal one (which takes the planar normal parts). An AbsentPart names the one it
/// fills, so that NoTangential, NoRolling and NoTwisting are distinct types and a law's State may derive from all
/// of their empty States.
enum class Slot { tangential, rolling, twisting, damping };

/// A part that is not there; `Value` is Vector3<T> (tangential, rolling) or T (twisting).
template <class T, class Value, Slot S>
class AbsentPart {
 public:
  using Scalar = T;
  static constexpr bool present = false;
  static constexpr bool bonded = false;
  static constexpr bool constant_stiffness = true;
  static constexpr const char* name = "none";
  static constexpr ParameterList reads{};
  struct State {};

  explicit AbsentPart(const Parameters<T>&) noexcept {}
  static Value trial(State&, const Increment<T>&, const Coupling<T>&, T& damage) noexcept {
    damage = T(0);
    return zero();
  }
  static Value return_map(const State&, const Value&, const Coupling<T>&, T& dissipated) noexcept {
    dissipated = T(0);
    return zero();
  }
  static constexpr bool breaks(const State&, const Value&, const Coupling<T>&) noexcept { return false; }
  static void store(State&, const Value&) noexcept {}
  static Value force(const State&) noexcept { return zero(); }
  static constexpr T limit(const Coupling<T>&) noexcept { return T(0); }
  static constexpr T stiffness(const State&, const Coupling<T>&) noexcept { return T(0); }
  static constexpr T compliance(const State&, const Coupling<T>&) noexcept { return T(0); }
  static constexpr T energy(const State&, const Coupling<T>&) noexcept { return T(0); }
  static constexpr T bond_shear(T) noexcept { return T(0); }
  static void mirror(State&) noexcept {}

 private:
  static Value zero() noexcept {
    if constexpr (std::is_same_v<Value, T>) {
      return T(0);
    } else {
      return Value::Zero();
    }
  }
};

}  // namespace microcontact::spatial
