/// @brief The laws --bond and --rolling offer, numbered, and the run of the one chosen: the runs are compiled in
/// MICROCONTACT_LAW_UNITS translation units (law_unit.cpp), in parallel, since one unit holding all of them took
/// minutes (docs/biaxial.md).
#pragma once

#include <cstddef>
#include <utility>

#include "bond.hpp"
#include "microcontact/compositions.hpp"
#include "options.hpp"

namespace biaxial {

/// Every rolling part with every bond (bond.hpp), the user's included.
using OfferedLaws = microcontact::Compositions<microcontact::RollingParts, BondParts>;

#ifndef MICROCONTACT_LAW_UNITS
#error "MICROCONTACT_LAW_UNITS: the number of translation units law_unit.cpp is compiled in (CMakeLists.txt)"
#endif
inline constexpr std::size_t law_units = MICROCONTACT_LAW_UNITS;

/// The run of composition `number`, one of unit `Unit`'s (law_unit.cpp instantiates it), in both scalars.
template <std::size_t Unit>
int run_in_unit(std::size_t number, const Options& o);

namespace detail {
template <std::size_t... Unit>
int run_law(std::size_t number, const Options& o, std::index_sequence<Unit...>) {
  using Run = int (*)(std::size_t, const Options&);
  constexpr Run units[] = {&run_in_unit<Unit>...};
  return units[number % law_units](number, o);
}
}  // namespace detail

/// Runs the test with the law of --rolling and --bond; throws std::invalid_argument for an unknown name.
inline int run_law(const Options& o) {
  return detail::run_law(OfferedLaws::index({o.rolling, o.bond}), o, std::make_index_sequence<law_units>{});
}

}  // namespace biaxial
