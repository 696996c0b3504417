/// @brief Choosing a part by its name at run time, for command lines and input files (docs/laws/parts.md).
#pragma once

#include <stdexcept>
#include <string>

#include "microcontact/damping.hpp"
#include "microcontact/normal.hpp"
#include "microcontact/rolling.hpp"
#include "microcontact/tangential.hpp"

namespace microcontact {

/// Carries one part template through a generic lambda: `decltype(tag)::template part<T>`.
template <template <class> class P>
struct PartTag {
  template <class T>
  using part = P<T>;
};

/// A list of parts for one slot, known by their `name`s. A host that offers a choice on its command
/// line validates the text with `contains` (naming `names()` in its message) and compiles one loop
/// per part with `visit`; the names come from the parts, so no table of names repeats them.
template <template <class> class First, template <class> class... Rest>
struct PartList {
  static bool contains(const std::string& name) {
    return name == First<double>::name || ((name == Rest<double>::name) || ...);
  }
  /// The names joined by `separator`, in the list's order: "none|plastic|simplified|nonlinear".
  static std::string names(const char* separator = "|") {
    std::string joined = First<double>::name;
    ((joined += separator, joined += Rest<double>::name), ...);
    return joined;
  }
  /// Calls f(PartTag<P>{}) for the part P named `name` and returns its result; throws
  /// std::invalid_argument for a name not in the list.
  template <class F>
  static auto visit(const std::string& name, F&& f) {
    using Result = decltype(f(PartTag<First>{}));
    Result result{};
    const auto call = [&](auto tag, const char* part_name) {
      if (name != part_name) return false;
      result = f(tag);
      return true;
    };
    const bool found =
        call(PartTag<First>{}, First<double>::name) || (call(PartTag<Rest>{}, Rest<double>::name) || ...);
    if (!found) throw std::invalid_argument("'" + name + "' is not one of " + names());
    return result;
  }
};

/// The bundled parts of each slot, for a choice on a command line or in an input file.
using NormalParts = PartList<LinearNormal, BondedNormal>;                                       // Eq. 1
using TangentialParts = PartList<NoTangential, CoulombTangential, BondedTangential>;            // Eq. 2
using RollingParts = PartList<NoRolling, PlasticRolling, SimplifiedRolling, NonlinearRolling>;  // Eqs. 3-11
using DampingParts = PartList<NoDamping, ViscousDamping>;

}  // namespace microcontact
