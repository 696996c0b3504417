// --bond offers every bonded normal part of the library's list and the user's (examples/biaxial/bond.hpp), each with
// its tangential part, and refuses a normal part that holds no bond: built with user_parts.hpp.
#include <catch2/catch.hpp>
#include <string>
#include <vector>

#include "options.hpp"

namespace {

biaxial::Options parse(std::vector<std::string> args) {
  args.insert(args.begin(), "biaxial");
  std::vector<const char*> argv;
  for (const auto& a : args) argv.push_back(a.c_str());
  return biaxial::parse_options(int(argv.size()), argv.data());
}

}  // namespace

TEST_CASE("biaxial bond: --bond offers a user's bonded normal part after the bundled ones", "[biaxial][bond]") {
  CHECK(biaxial::BondParts::names() == "bonded|softening|user_bond");
  CHECK_THAT(biaxial::usage_text(), Catch::Contains("--bond bonded|softening|user_bond "));
  CHECK(parse({"--bond", "user_bond"}).bond == "user_bond");
  // Its tangential part: none of its name, so the paper's; the bundled bonds keep theirs.
  CHECK(biaxial::bond_law("user_bond", "simplified").law() ==
        "normal=user_bond tangential=bonded rolling=simplified damping=none");
  CHECK(biaxial::bond_law("softening", "nonlinear").law() ==
        "normal=softening tangential=softening rolling=nonlinear damping=none");
  CHECK(biaxial::bond_law("bonded", "none").law() == "normal=bonded tangential=bonded rolling=none damping=none");
}

TEST_CASE(
    "biaxial bond: --bond refuses a user's normal part that holds no bond and a bond's parameter its bond does not "
    "read",
    "[biaxial][bond]") {
  CHECK_THROWS_WITH(parse({"--bond", "hertz"}), "option --bond: 'hertz' must be one of bonded|softening|user_bond");
  CHECK_THROWS_WITH(parse({"--bond", "user_bond", "--gf_s", "2"}),
                    "option --gf_s: G_f^s is read by --bond softening only");
  CHECK_NOTHROW(parse({"--bond", "softening", "--gf_s", "2"}));
}
