/// @brief What a header of a user's own parts (MICROCONTACT_USER_PARTS) needs: PartList and the UserParts it
/// specialises (docs/laws/parts.md). It offers no host's list, so a user's code may include that header before
/// or after the library; part_list.hpp includes this one, then the user's header, then makes the offered lists.
#pragma once

#include <cstddef>
#include <stdexcept>
#include <string>

#include "microcontact/absent_spring.hpp"
#include "microcontact/parameters.hpp"

namespace microcontact {

/// Carries one part template through a generic lambda: `decltype(tag)::template part<T>`.
template <template <class> class P>
struct PartTag {
  template <class T>
  using part = P<T>;
};

namespace detail {
/// How many of Parts are named `name`.
template <template <class> class... Parts>
constexpr std::size_t count_named(const char* name) {
  return (std::size_t{0} + ... + (same_name(name, Parts<double>::name) ? 1u : 0u));
}
}  // namespace detail

/// A list of parts for one slot, known by their `name`s. A host that offers a choice on its command
/// line validates the text with `contains` (naming `names()` in its message) and compiles one loop
/// per part with `visit`; the names and the parameters come from the parts, so no table repeats them.
template <template <class> class... Parts>
struct PartList {
  static_assert(((detail::count_named<Parts...>(Parts<double>::name) == 1) && ...),
                "microcontact::PartList: two parts of one list share a name, and a host could choose only the "
                "first: rename one");
  /// The parts themselves, for code that instantiates each: `Sink<Parts...>`.
  template <template <template <class> class...> class Sink>
  using apply = Sink<Parts...>;
  static constexpr std::size_t size = sizeof...(Parts);

  static bool contains(const std::string& name) { return ((name == Parts<double>::name) || ...); }
  /// Whether a part is named `name`, at compile time.
  static constexpr bool names_a_part(const char* name) { return detail::count_named<Parts...>(name) != 0; }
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
/// macro MICROCONTACT_USER_PARTS (the CMake option of the same name, for the bundled hosts) includes this one and
/// specialises it, e.g. `template <> struct microcontact::UserParts<microcontact::Slot::normal> { using list =
/// microcontact::PartList<my::HertzNormal>; };` (docs/laws/parts.md). Each name must be new to its slot.
template <Slot S>
struct UserParts {
  using list = PartList<>;
};

}  // namespace microcontact
