/// @brief The bonds --bond offers: every bonded normal part of microcontact::NormalParts (the paper's, the softening
/// one, a user's own), each with its tangential part, and the parameters they read (docs/biaxial.md, --bond).
#pragma once

#include <string>
#include <string_view>
#include <type_traits>

#include "microcontact/parameters.hpp"
#include "microcontact/part_list.hpp"
#include "microcontact/part_names.hpp"

namespace biaxial {

namespace detail {
/// The parts of a list that can hold a bond (`bonded`), in its order.
template <class List>
struct BondedOf;
template <>
struct BondedOf<microcontact::PartList<>> {
  using type = microcontact::PartList<>;
};
template <template <class> class First, template <class> class... Rest>
struct BondedOf<microcontact::PartList<First, Rest...>> {
  using rest = typename BondedOf<microcontact::PartList<Rest...>>::type;
  using type = std::conditional_t<First<double>::bonded,
                                  typename microcontact::JoinedParts<microcontact::PartList<First>, rest>::type, rest>;
};

template <template <class> class... Parts>
struct EachPart {
  template <class F>
  static void call(F&& f) {
    (f(microcontact::PartTag<Parts>{}), ...);
  }
};
}  // namespace detail

/// What --bond offers, by name: the bonded normal parts of the library's list and the user's.
using BondParts = detail::BondedOf<microcontact::NormalParts>::type;

/// The tangential part of the bond whose normal part is N, as a PartTag: the bonded tangential part of N's name
/// (softening with softening), else the paper's (Eq. 2, BondedTangential).
template <template <class> class N>
constexpr auto bond_tangential(microcontact::PartList<>) {
  return microcontact::PartTag<microcontact::BondedTangential>{};
}
template <template <class> class N, template <class> class First, template <class> class... Rest>
constexpr auto bond_tangential(microcontact::PartList<First, Rest...>) {
  if constexpr (First<double>::bonded && std::string_view(N<double>::name) == First<double>::name)
    return microcontact::PartTag<First>{};
  else
    return bond_tangential<N>(microcontact::PartList<Rest...>{});
}
/// The tangential part of the bond whose normal part is N.
template <template <class> class N>
using BondTangential = decltype(bond_tangential<N>(microcontact::TangentialParts{}));

/// The law's parts for --bond `bond` (a name of BondParts) and --rolling `rolling`, as the library names them.
inline microcontact::PartNames bond_law(const std::string& bond, const std::string& rolling) {
  return BondParts::visit(bond, [&](auto normal) {
    using Normal = decltype(normal);
    return microcontact::PartNames{bond, BondTangential<Normal::template part>::template part<double>::name, rolling,
                                   "none"};
  });
}

/// The names of the bonds that read `d` (normal or tangential part), joined by '|'; "" if none.
inline std::string bond_readers(const microcontact::ParameterDeclaration& d) {
  std::string joined;
  BondParts::apply<detail::EachPart>::call([&](auto normal) {
    using Normal = decltype(normal);
    const auto& tangential_reads = BondTangential<Normal::template part>::template part<double>::reads;
    if (Normal::template part<double>::reads.contains(d) || tangential_reads.contains(d))
      joined += (joined.empty() ? "" : "|") + std::string(Normal::template part<double>::name);
  });
  return joined;
}

}  // namespace biaxial
