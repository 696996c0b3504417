// --bond offers every bonded normal part of the library's list and the user's (examples/apps/biaxial/bond.hpp), each
// with its tangential part, and refuses a normal part that holds no bond: built with user_parts.hpp.
#include <catch2/catch.hpp>
#include <string>
#include <vector>

#include "fingerprint.hpp"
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
                    "option --gf_s: G_f^s is not read by --bond user_bond --rolling simplified (it is read by --bond "
                    "softening)");
  CHECK_NOTHROW(parse({"--bond", "softening", "--gf_s", "2"}));
  CHECK_THROWS_WITH(parse({"--tension_share", "0.5"}),
                    "option --tension_share: s_t is not read by --bond bonded --rolling simplified (it is read by "
                    "--bond user_bond)");
  CHECK_THROWS_WITH(parse({"--bond", "user_bond", "--tension_share", "0"}),
                    "option --tension_share: invalid parameter 'tension_share' = 0: must be finite and > 0");
}

TEST_CASE("biaxial bond: a user's bond brings its own parameter: an option, its help line, the run's parameters",
          "[biaxial][bond]") {
  const biaxial::Options o = parse({"--bond", "user_bond", "--tension_share", "0.5"});
  CHECK(o.parts[user_bond::tension_share] == 0.5);
  // --help: the declaration's symbol, meaning, range and default, and the bond that reads it.
  CHECK_THAT(biaxial::usage_text(),
             Catch::Contains("  --tension_share X               s_t, tensile strength / R_nb of the user's bond, "
                             "finite and > 0; with --bond user_bond; default 1\n"));
  // The fingerprint (and summary.json's "parameters", from the same declarations) carry it.
  CHECK_THAT(biaxial::fingerprint(o), Catch::Contains("\ntension_share = 0.5\n"));
  CHECK_THAT(biaxial::fingerprint(biaxial::Options{}), Catch::Contains("\ntension_share = 1\n"));
  // The law of the run reads it: half the paper's tension strength.
  microcontact::Parameters<double> p;
  p.set(user_bond::tension_share, o.parts[user_bond::tension_share]);
  const user_bond::UserBond<double> bond(p);
  microcontact::Coupling<double> c;
  c.rnb = 1e4;
  CHECK(bond.breaks({}, -5001.0, c));
  CHECK_FALSE(bond.breaks({}, -4999.0, c));
}
