/// @brief Choosing a part by its name at run time, for command lines and input files (docs/laws/parts.md).
#pragma once

#include <cstddef>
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
  /// The parts themselves, for code that instantiates each: `Sink<First, Rest...>`.
  template <template <template <class> class...> class Sink>
  using apply = Sink<First, Rest...>;
  static constexpr std::size_t size = 1 + sizeof...(Rest);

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
  /// The parameters the part named `name` reads; throws as visit does.
  static ParameterSet reads(const std::string& name) {
    return visit(name, [](auto tag) { return decltype(tag)::template part<double>::reads; });
  }
  /// The names of the parts that read `p`, joined by `separator`; "" if none.
  static std::string readers(Parameter p, const char* separator = "|") {
    std::string joined;
    const auto add = [&](ParameterSet reads, const char* name) {
      if (reads.contains(p)) joined += (joined.empty() ? "" : separator) + std::string(name);
    };
    add(First<double>::reads, First<double>::name);
    (add(Rest<double>::reads, Rest<double>::name), ...);
    return joined;
  }
};

/// The bundled parts of each slot, for a choice on a command line or in an input file.
using NormalParts = PartList<LinearNormal, BondedNormal>;                                       // Eq. 1
using TangentialParts = PartList<NoTangential, CoulombTangential, BondedTangential>;            // Eq. 2
using RollingParts = PartList<NoRolling, PlasticRolling, SimplifiedRolling, NonlinearRolling>;  // Eqs. 3-11
using DampingParts = PartList<NoDamping, ViscousDamping>;

/// A law chosen by its parts' names at run time, as a host's input gives them.
struct PartNames {
  std::string normal = "bonded", tangential = "bonded", rolling = "simplified", damping = "none";

  /// "normal=bonded tangential=bonded rolling=simplified damping=none", as ContactLaw::name() gives it.
  std::string law() const {
    return "normal=" + normal + " tangential=" + tangential + " rolling=" + rolling + " damping=" + damping;
  }
  /// The parameters the law of these parts reads (ContactLaw::reads); throws for an unknown name.
  ParameterSet reads() const {
    return NormalParts::reads(normal) | TangentialParts::reads(tangential) | RollingParts::reads(rolling) |
           DampingParts::reads(damping);
  }
};

/// The one policy of every host for a parameter the chosen parts do not read: it is refused, not ignored.
/// Throws std::invalid_argument naming the parameter, the law, and the parts that would read it.
inline void require_read(Parameter p, const PartNames& parts) {
  if (parts.reads().contains(p)) return;
  std::string readers;
  const auto add = [&](const char* slot, const std::string& names) {
    if (!names.empty()) readers += (readers.empty() ? "" : ", ") + std::string(slot) + "=" + names;
  };
  add("normal", NormalParts::readers(p));
  add("tangential", TangentialParts::readers(p));
  add("rolling", RollingParts::readers(p));
  add("damping", DampingParts::readers(p));
  throw std::invalid_argument(std::string("parameter '") + declaration(p).name + "' is not read by the law " +
                              parts.law() + " (it is read by " + readers + ")");
}

}  // namespace microcontact
