/// @brief The parts a host offers, by name, and the parameters they declare: the bundled parts and a
/// user's own (MICROCONTACT_USER_PARTS), for command lines and input files (docs/laws/parts.md).
#pragma once

#include <cstddef>
#include <stdexcept>
#include <string>

#include "microcontact/damping.hpp"
#include "microcontact/normal.hpp"
#include "microcontact/parameters.hpp"
#include "microcontact/part_names.hpp"
#include "microcontact/rolling.hpp"
#include "microcontact/softening.hpp"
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
/// per part with `visit`; the names and the parameters come from the parts, so no table repeats them.
template <template <class> class... Parts>
struct PartList {
  /// The parts themselves, for code that instantiates each: `Sink<Parts...>`.
  template <template <template <class> class...> class Sink>
  using apply = Sink<Parts...>;
  static constexpr std::size_t size = sizeof...(Parts);

  static bool contains(const std::string& name) { return ((name == Parts<double>::name) || ...); }
  /// The names joined by `separator`, in the list's order: "none|plastic|simplified|nonlinear".
  static std::string names(const char* separator = "|") {
    std::string joined;
    ((joined += (joined.empty() ? "" : separator), joined += Parts<double>::name), ...);
    return joined;
  }
  /// Calls f(PartTag<P>{}) for the part P named `name` and returns its result; throws
  /// std::invalid_argument for a name not in the list.
  template <class F>
  static auto visit(const std::string& name, F&& f) {
    using Result = decltype(f(PartTag<FirstOf<Parts...>::template part>{}));
    Result result{};
    const auto call = [&](auto tag, const char* part_name) {
      if (name != part_name) return false;
      result = f(tag);
      return true;
    };
    if (!(call(PartTag<Parts>{}, Parts<double>::name) || ...))
      throw std::invalid_argument("'" + name + "' is not one of " + names());
    return result;
  }
  /// The parameters the part named `name` reads; throws as visit does.
  static ParameterList reads(const std::string& name) {
    return visit(name, [](auto tag) { return decltype(tag)::template part<double>::reads; });
  }
  /// Every parameter some part of the list reads, in the list's order.
  static constexpr ParameterList all_reads() { return (ParameterList{} | ... | Parts<double>::reads); }
  /// The names of the parts that read `d`, joined by `separator`; "" if none.
  static std::string readers(const ParameterDeclaration& d, const char* separator = "|") {
    std::string joined;
    ((Parts<double>::reads.contains(d) ? joined += (joined.empty() ? "" : separator) + std::string(Parts<double>::name)
                                       : joined),
     ...);
    return joined;
  }

 private:
  template <template <class> class First, template <class> class...>
  struct FirstOf {
    template <class T>
    using part = First<T>;
  };
};

/// The parts of two lists, one after the other.
template <class A, class B>
struct JoinedParts;
template <template <class> class... A, template <class> class... B>
struct JoinedParts<PartList<A...>, PartList<B...>> {
  using type = PartList<A..., B...>;
};

/// A user's own parts of slot S, offered by every host after the bundled ones: a header named by the
/// macro MICROCONTACT_USER_PARTS (the CMake option of the same name, for the bundled hosts) specialises
/// it, e.g. `template <> struct microcontact::UserParts<microcontact::Slot::normal> { using list =
/// microcontact::PartList<my::HertzNormal>; };` (docs/laws/parts.md).
template <Slot S>
struct UserParts {
  using list = PartList<>;
};

}  // namespace microcontact

#ifdef MICROCONTACT_USER_PARTS
#include MICROCONTACT_USER_PARTS
#endif

namespace microcontact {

/// The parts of each slot a host offers: the bundled ones, then the user's.
using NormalParts = JoinedParts<PartList<LinearNormal, BondedNormal, SofteningNormal>,  // Eq. 1, softening.md
                                UserParts<Slot::normal>::list>::type;
using TangentialParts =
    JoinedParts<PartList<NoTangential, CoulombTangential, BondedTangential, SofteningTangential>,  // Eq. 2
                UserParts<Slot::tangential>::list>::type;
using RollingParts =
    JoinedParts<PartList<NoRolling, PlasticRolling, SimplifiedRolling, NonlinearRolling, SofteningRolling>,  // 3-11
                UserParts<Slot::rolling>::list>::type;
using DampingParts = JoinedParts<PartList<NoDamping, ViscousDamping>, UserParts<Slot::damping>::list>::type;

/// Every parameter some offered part reads: what a host's input may name.
constexpr ParameterList offered_parameters() {
  return NormalParts::all_reads() | TangentialParts::all_reads() | RollingParts::all_reads() |
         DampingParts::all_reads();
}

/// The parameters the law of these parts reads (ContactLaw::reads); throws for an unknown name.
inline ParameterList reads(const PartNames& parts) {
  return NormalParts::reads(parts.normal) | TangentialParts::reads(parts.tangential) |
         RollingParts::reads(parts.rolling) | DampingParts::reads(parts.damping);
}

/// The one policy of every host for a parameter the chosen parts do not read: it is refused, not ignored.
/// Throws std::invalid_argument naming the parameter, the law, and the parts that would read it.
inline void require_read(const ParameterDeclaration& d, const PartNames& parts) {
  if (reads(parts).contains(d)) return;
  std::string readers;
  const auto add = [&](const char* slot, const std::string& names) {
    if (!names.empty()) readers += (readers.empty() ? "" : ", ") + std::string(slot) + "=" + names;
  };
  add("normal", NormalParts::readers(d));
  add("tangential", TangentialParts::readers(d));
  add("rolling", RollingParts::readers(d));
  add("damping", DampingParts::readers(d));
  throw std::invalid_argument(std::string("parameter '") + d.name + "' is not read by the law " + parts.law() +
                              " (it is read by " + readers + ")");
}

}  // namespace microcontact
