// microcontact::Compositions (compositions.hpp): the numbering of a host's compositions and their visit by unit,
// the mechanism that lets a host compile its laws in parallel translation units.
#include <catch2/catch.hpp>
#include <set>
#include <stdexcept>
#include <string>

#include "microcontact/compositions.hpp"
#include "microcontact/contact_law.hpp"
#include "microcontact/part_list.hpp"

namespace mc = microcontact;

namespace {
using Offered = mc::Compositions<mc::NormalParts, mc::TangentialParts, mc::RollingParts, mc::DampingParts>;

/// The law the unit `Unit` of `Units` builds for composition `number`, by its name.
template <std::size_t Units, std::size_t Unit>
std::string law_in_unit(std::size_t number) {
  return Offered::visit<Units, Unit>(number, [](auto n, auto t, auto r, auto d) {
    return mc::ContactLaw<double, decltype(n)::template part, decltype(t)::template part, decltype(r)::template part,
                          decltype(d)::template part>::name();
  });
}
}  // namespace

TEST_CASE("Compositions: every composition has one number, row by row, the last slot fastest") {
  CHECK(Offered::count ==
        mc::NormalParts::size * mc::TangentialParts::size * mc::RollingParts::size * mc::DampingParts::size);
  CHECK(Offered::index({"linear", "none", "none", "none"}) == 0);
  CHECK(Offered::index({"linear", "none", "none", "viscous"}) == 1);
  CHECK(Offered::index({"linear", "none", "plastic", "none"}) == mc::DampingParts::size);
  std::set<std::size_t> numbers;
  for (const char* n : {"linear", "bonded", "softening"})
    for (const char* t : {"none", "coulomb", "bonded", "softening"})
      for (const char* r : {"none", "plastic", "simplified", "nonlinear", "softening"})
        for (const char* d : {"none", "viscous"}) numbers.insert(Offered::index({n, t, r, d}));
  CHECK(numbers.size() == Offered::count);
  CHECK(*numbers.rbegin() == Offered::count - 1);
}

TEST_CASE("Compositions: the unit of a composition builds the law of its names, and no other unit does") {
  const mc::PartNames paper{"bonded", "bonded", "simplified", "none"};
  const std::size_t number = Offered::index({paper.normal, paper.tangential, paper.rolling, paper.damping});
  std::string built;
  switch (number % 3) {
    case 0:
      built = law_in_unit<3, 0>(number);
      CHECK_THROWS_AS((law_in_unit<3, 1>(number)), std::out_of_range);
      break;
    case 1:
      built = law_in_unit<3, 1>(number);
      CHECK_THROWS_AS((law_in_unit<3, 2>(number)), std::out_of_range);
      break;
    default:
      built = law_in_unit<3, 2>(number);
      CHECK_THROWS_AS((law_in_unit<3, 0>(number)), std::out_of_range);
  }
  CHECK(built == paper.law());
  CHECK(law_in_unit<1, 0>(Offered::count - 1) ==
        "normal=softening tangential=softening rolling=softening damping=viscous");
  CHECK_THROWS_AS((law_in_unit<1, 0>(Offered::count)), std::out_of_range);
}

TEST_CASE("Compositions: an unknown name is refused naming its slot's parts") {
  CHECK_THROWS_WITH(Offered::index({"bonded", "bonded", "elastic", "none"}),
                    "'elastic' is not one of none|plastic|simplified|nonlinear|softening");
}
