/// @brief The parts a host offers, by name, and the parameters they declare: the bundled parts and a
/// user's own (MICROCONTACT_USER_PARTS), for command lines and input files (docs/laws/parts.md). A user's parts
/// header includes part_list_base.hpp, never this one, so a program may include it and the library in either order.
#pragma once

#include <initializer_list>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <utility>

#include "microcontact/damping.hpp"
#include "microcontact/normal.hpp"
#include "microcontact/parameters.hpp"
#include "microcontact/part_list_base.hpp"
#include "microcontact/part_names.hpp"
#include "microcontact/rolling.hpp"
#include "microcontact/softening.hpp"
#include "microcontact/tangential.hpp"

#ifdef MICROCONTACT_USER_PARTS
#include MICROCONTACT_USER_PARTS
#endif

namespace microcontact {

/// The bundled parts of slot S, in the order the hosts offer them.
/// The parts the library bundles for slot S (a Slot, or a spatial::Slot: spatial/part_list.hpp).
template <auto S>
struct BundledParts;
template <>
struct BundledParts<Slot::normal> {
  using list = PartList<LinearNormal, BondedNormal, SofteningNormal>;  // Eq. 1, softening.md
};
template <>
struct BundledParts<Slot::tangential> {
  using list = PartList<NoTangential, CoulombTangential, BondedTangential, SofteningTangential>;  // Eq. 2
};
template <>
struct BundledParts<Slot::rolling> {
  using list = PartList<NoRolling, PlasticRolling, SimplifiedRolling, NonlinearRolling, SofteningRolling>;  // 3-11
};
template <>
struct BundledParts<Slot::damping> {
  using list = PartList<NoDamping, ViscousDamping>;
};

/// Refuses a user's part P of slot S that is named like a bundled part of S, which a host could never choose.
template <auto S, template <class> class P>
struct UserPartName {
  static constexpr bool is_new = !BundledParts<S>::list::names_a_part(P<double>::name);
  static_assert(is_new,
                "microcontact::UserParts (MICROCONTACT_USER_PARTS): a user's part has the name of a bundled part of "
                "its slot, so no host could choose it: rename the part");
};

/// The parts of slot S a host offers: the bundled ones, then the user's `User`; the bundled ones alone while a
/// user's part is refused, so that no error of a list that repeats a name follows the refusal.
template <auto S, class User>
struct OfferedParts;
template <auto S, template <class> class... User>
struct OfferedParts<S, PartList<User...>> {
  using type = std::conditional_t<(UserPartName<S, User>::is_new && ...),
                                  typename JoinedParts<typename BundledParts<S>::list, PartList<User...>>::type,
                                  typename BundledParts<S>::list>;
};
/// The parts of planar slot S a host offers.
template <Slot S>
using Offered = typename OfferedParts<S, typename UserParts<S>::list>::type;

/// The parts of each slot a host offers: the bundled ones, then the user's.
using NormalParts = Offered<Slot::normal>;
using TangentialParts = Offered<Slot::tangential>;
using RollingParts = Offered<Slot::rolling>;
using DampingParts = Offered<Slot::damping>;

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

namespace detail {
/// Throws the refusal of a parameter `d` the law `law` does not read, naming the parts of each slot that read it:
/// `readers` holds, slot by slot, the slot's name and its readers' names ("" for none).
inline void refuse_unread(const ParameterDeclaration& d, const std::string& law,
                          std::initializer_list<std::pair<const char*, std::string>> readers) {
  std::string text;
  for (const auto& [slot, names] : readers)
    if (!names.empty()) text += (text.empty() ? "" : ", ") + std::string(slot) + "=" + names;
  throw std::invalid_argument(
      std::string("parameter '") + d.name + "' is not read by the law " + law +
      (text.empty() ? " (no offered part of its slots reads it)" : " (it is read by " + text + ")"));
}
}  // namespace detail

/// The one policy of every host for a parameter the chosen parts do not read: it is refused, not ignored.
/// Throws std::invalid_argument naming the parameter, the law, and the parts that would read it.
inline void require_read(const ParameterDeclaration& d, const PartNames& parts) {
  if (reads(parts).contains(d)) return;
  detail::refuse_unread(d, parts.law(),
                        {{"normal", NormalParts::readers(d)},
                         {"tangential", TangentialParts::readers(d)},
                         {"rolling", RollingParts::readers(d)},
                         {"damping", DampingParts::readers(d)}});
}

}  // namespace microcontact
