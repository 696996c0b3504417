/// @brief The compositions a host offers, one part per slot, numbered so that a host can compile them in several
/// translation units and still choose one by name at run time (docs/laws/parts.md).
#pragma once

#include <array>
#include <cstddef>
#include <stdexcept>
#include <string>
#include <tuple>
#include <utility>

#include "microcontact/part_list_base.hpp"

namespace microcontact {

namespace detail {
template <template <class> class... Parts>
using PartTags = std::tuple<PartTag<Parts>...>;
template <template <class> class... Parts>
struct PartNameArray {
  static constexpr std::array<const char*, sizeof...(Parts)> value{Parts<double>::name...};
};
}  // namespace detail

/// Every composition of one part from each list (PartList), numbered row by row: the last list's part varies
/// fastest. A host that would compile all of them in one translation unit (one loop per composition: minutes)
/// splits them into `Units` units: unit k compiles the compositions whose number is k modulo Units
/// (`visit<Units, k>`), and the host calls the unit `index(names) % Units`.
template <class... Lists>
struct Compositions {
  static constexpr std::size_t slots = sizeof...(Lists);
  static constexpr std::size_t count = (std::size_t(1) * ... * Lists::size);
  using Names = std::array<std::string, slots>;

  /// The number of the composition of the parts named `names`, one per list; throws std::invalid_argument
  /// naming the first unknown name and the list's names.
  static std::size_t index(const Names& names) {
    std::size_t number = 0, slot = 0;
    ((number = number * Lists::size + position<Lists>(names[slot++])), ...);
    return number;
  }

  /// Calls f(PartTag<P>{}...) with the parts of composition `number`, which must be one of unit `Unit` of
  /// `Units` (number % Units == Unit); only that unit's compositions are instantiated here. Returns f's result.
  template <std::size_t Units, std::size_t Unit, class F>
  static auto visit(std::size_t number, F&& f) {
    static_assert(Units > 0 && Unit < Units, "a unit of Units");
    if (number >= count || number % Units != Unit) throw std::out_of_range("composition not in this unit");
    return dispatch<Units, Unit>(number, f, std::make_index_sequence<(count + Units - 1 - Unit) / Units>{});
  }

 private:
  template <class List>
  static std::size_t position(const std::string& name) {
    const auto& names = List::template apply<detail::PartNameArray>::value;
    for (std::size_t k = 0; k < names.size(); ++k)
      if (name == names[k]) return k;
    throw std::invalid_argument("'" + name + "' is not one of " + List::names());
  }

  /// The stride of list `slot` in the numbering: the product of the sizes of the lists after it.
  static constexpr std::size_t stride(std::size_t slot) {
    constexpr std::array<std::size_t, slots> sizes{Lists::size...};
    std::size_t s = 1;
    for (std::size_t k = slot + 1; k < slots; ++k) s *= sizes[k];
    return s;
  }

  template <std::size_t Number, class F, std::size_t... Slot>
  static auto call(F& f, std::index_sequence<Slot...>) {
    return f(std::tuple_element_t<Number / stride(Slot) % Lists::size,
                                  typename Lists::template apply<detail::PartTags>>{}...);
  }

  template <std::size_t Units, std::size_t Unit, class F, std::size_t... K>
  static auto dispatch(std::size_t number, F& f, std::index_sequence<K...>) {
    using Result = decltype(call<Unit>(f, std::make_index_sequence<slots>{}));
    Result result{};
    (void)((number == Unit + K * Units ? (result = call<Unit + K * Units>(f, std::make_index_sequence<slots>{}), true)
                                       : false) ||
           ...);
    return result;
  }
};

}  // namespace microcontact
