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

namespace microcontact::spatial {}  // namespace microcontact::spatial

/// The parts the library bundles for each 3D slot (the planar slots' are in microcontact/part_list.hpp).
template <>
struct microcontact::BundledParts<microcontact::spatial::Slot::tangential> {
  using list = PartList<spatial::NoTangential, spatial::CoulombTangential, spatial::BondedTangential>;
};
template <>
struct microcontact::BundledParts<microcontact::spatial::Slot::rolling> {
  using list =
      PartList<spatial::NoRolling, spatial::PlasticRolling, spatial::SimplifiedRolling, spatial::NonlinearRolling>;
};
template <>
struct microcontact::BundledParts<microcontact::spatial::Slot::twisting> {
  using list = PartList<spatial::NoTwisting, spatial::PlasticTwisting, spatial::BondedTwisting>;
};
template <>
struct microcontact::BundledParts<microcontact::spatial::Slot::damping> {
  using list = PartList<spatial::NoDamping, spatial::ViscousDamping, spatial::ViscousMomentDamping>;
};

namespace microcontact::spatial {

/// The parts of 3D slot S a host offers: the bundled ones, then the user's (a name bundled in its slot refused).
template <Slot S>
using Offered = typename microcontact::OfferedParts<S, typename UserParts<S>::list>::type;

/// The parts of each slot a 3D host offers; the normal slot is the planar one.
using NormalParts = microcontact::NormalParts;
using TangentialParts = Offered<Slot::tangential>;
using RollingParts = Offered<Slot::rolling>;
using TwistingParts = Offered<Slot::twisting>;
using DampingParts = Offered<Slot::damping>;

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
