/// @brief The 3D parts a host offers, by name, and the parameters they read: the bundled ones and a user's own
/// (MICROCONTACT_USER_PARTS), for command lines and input files (docs/laws/spatial.md).
#pragma once

#include <string>
#include <type_traits>

#include "microcontact/part_list.hpp"
#include "microcontact/spatial/damping.hpp"
#include "microcontact/spatial/part_list_base.hpp"
#include "microcontact/spatial/rolling.hpp"
#include "microcontact/spatial/tangential.hpp"
#include "microcontact/spatial/twisting.hpp"

#ifdef MICROCONTACT_USER_PARTS
#include MICROCONTACT_USER_PARTS
#endif

namespace microcontact::spatial {

/// The parts the library bundles for each 3D slot.
template <Slot S>
struct BundledParts;
template <>
struct BundledParts<Slot::tangential> {
  using list = PartList<NoTangential, CoulombTangential, BondedTangential>;
};
template <>
struct BundledParts<Slot::rolling> {
  using list = PartList<NoRolling, PlasticRolling, SimplifiedRolling, NonlinearRolling>;
};
template <>
struct BundledParts<Slot::twisting> {
  using list = PartList<NoTwisting, PlasticTwisting, BondedTwisting>;
};
template <>
struct BundledParts<Slot::damping> {
  using list = PartList<NoDamping, ViscousDamping, ViscousMomentDamping>;
};

/// Refuses a user's part P of 3D slot S that is named like a bundled part of S, which a host could never choose.
template <Slot S, template <class> class P>
struct UserPartName {
  static constexpr bool is_new = !BundledParts<S>::list::names_a_part(P<double>::name);
  static_assert(is_new,
                "microcontact::spatial::UserParts (MICROCONTACT_USER_PARTS): a user's part has the name of a bundled "
                "part of its 3D slot, so no host could choose it: rename the part");
};

/// The parts of 3D slot S a host offers: the bundled ones, then the user's (the bundled ones alone while a user's
/// part is refused).
template <Slot S, class User = typename UserParts<S>::list>
struct OfferedParts;
template <Slot S, template <class> class... User>
struct OfferedParts<S, PartList<User...>> {
  using type = std::conditional_t<(UserPartName<S, User>::is_new && ...),
                                  typename JoinedParts<typename BundledParts<S>::list, PartList<User...>>::type,
                                  typename BundledParts<S>::list>;
};

/// The parts of each slot a 3D host offers; the normal slot is the planar one.
using NormalParts = microcontact::NormalParts;
using TangentialParts = OfferedParts<Slot::tangential>::type;
using RollingParts = OfferedParts<Slot::rolling>::type;
using TwistingParts = OfferedParts<Slot::twisting>::type;
using DampingParts = OfferedParts<Slot::damping>::type;

/// A 3D law chosen by its parts' names, as a host's input gives them.
struct PartNames {
  std::string normal = "bonded", tangential = "bonded", rolling = "simplified", twisting = "bonded", damping = "none";
  /// "normal=bonded tangential=bonded rolling=simplified twisting=bonded damping=none", as ContactLaw::name().
  std::string law() const {
    return "normal=" + normal + " tangential=" + tangential + " rolling=" + rolling + " twisting=" + twisting +
           " damping=" + damping;
  }
};

/// Every parameter some offered 3D part reads: what a 3D host's input may name.
constexpr ParameterList offered_parameters() {
  return NormalParts::all_reads() | TangentialParts::all_reads() | RollingParts::all_reads() |
         TwistingParts::all_reads() | DampingParts::all_reads();
}

/// The parameters the 3D law of these parts reads (ContactLaw::reads); throws for an unknown name.
inline ParameterList reads(const PartNames& parts) {
  return NormalParts::reads(parts.normal) | TangentialParts::reads(parts.tangential) |
         RollingParts::reads(parts.rolling) | TwistingParts::reads(parts.twisting) | DampingParts::reads(parts.damping);
}

/// The policy of every 3D host for a parameter the chosen parts do not read, as microcontact::require_read:
/// throws std::invalid_argument naming the parameter, the law, and the parts that would read it.
inline void require_read(const ParameterDeclaration& d, const PartNames& parts) {
  if (reads(parts).contains(d)) return;
  microcontact::detail::refuse_unread(d, parts.law(),
                                      {{"normal", NormalParts::readers(d)},
                                       {"tangential", TangentialParts::readers(d)},
                                       {"rolling", RollingParts::readers(d)},
                                       {"twisting", TwistingParts::readers(d)},
                                       {"damping", DampingParts::readers(d)}});
}

}  // namespace microcontact::spatial
