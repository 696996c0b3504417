// Parameters owned by parts (parameters.hpp): one declaration per parameter, listed by the parts that
// read it in `reads`, checked by the law against its range, and refused by a host when no chosen part
// reads it.
#include <catch2/catch.hpp>
#include <cmath>
#include <fstream>
#include <iterator>
#include <limits>
#include <set>
#include <string>
#include <tuple>
#include <vector>

#include "law_test_support.hpp"

using namespace microcontact;

TEST_CASE("Parameters: the offered parts declare each parameter once, and a set holds what is given", "[parameters]") {
  std::set<std::string> names;
  for (const ParameterDeclaration* d : offered_parameters()) {
    CAPTURE(d->name);
    CHECK(names.insert(d->name).second);  // one declaration per name across every slot
    CHECK(offered_parameters().find(d->name) == d);
  }
  CHECK(offered_parameters().names_unique());
  CHECK(offered_parameters().find("shear_strength") == nullptr);
  CHECK(parameters::rnb.kind == Kind::scene);
  CHECK(parameters::rnb.default_value == Eq12Strength<double>{}(0.0));  // Eq. 12 at zero strain
  Parameters<double> p;
  CHECK(p.given().empty());
  for (const ParameterDeclaration* d : offered_parameters()) CHECK(p[*d] == d->default_value);
  p.set(parameters::kn, 123.0);  // a value given changes only its own parameter
  for (const ParameterDeclaration* d : offered_parameters()) CHECK((p[*d] == 123.0) == (d == &parameters::kn));
  CHECK(p.given().size() == 1);
  const Parameters<float> f(p);
  CHECK(f[parameters::kn] == 123.0f);
  CHECK(f[parameters::ks] == float(parameters::ks.default_value));
}

TEST_CASE("Parameters: require() checks each range at its bounds", "[parameters][validation]") {
  const double inf = std::numeric_limits<double>::infinity(), nan = std::nan("");
  CHECK_NOTHROW(require(parameters::kn, 1e-300));
  for (const double bad : {0.0, -1.0, inf, nan}) CHECK_THROWS_AS(require(parameters::kn, bad), invalid_parameter);
  CHECK_NOTHROW(require(parameters::mu, 0.0));
  for (const double bad : {-1e-300, inf, nan}) CHECK_THROWS_AS(require(parameters::mu, bad), invalid_parameter);
  CHECK_NOTHROW(require(parameters::residual, 0.5));
  for (const double bad : {0.0, 1.0, nan}) CHECK_THROWS_AS(require(parameters::residual, bad), invalid_parameter);
  CHECK_THROWS_WITH(require(parameters::zeta_s, -0.5), "invalid parameter 'zeta_s' = -0.5: must be finite and >= 0");
}

TEST_CASE("Parameters: R_nb has one syntax, a number, a form of Eq. 12 or a host's variable", "[parameters][rnb]") {
  const RnbSource number = RnbSource::parse("10410");
  CHECK(number.kind == RnbSource::Kind::constant);
  CHECK(number.value == 10410.0);
  CHECK(number.text() == "10410");
  const RnbSource eq12 = RnbSource::parse("eq12/cancelled");
  CHECK(eq12.kind == RnbSource::Kind::eq12);
  CHECK(eq12.form == Eq12Form::cancelled);
  CHECK(eq12.text() == "eq12/cancelled");
  const RnbSource variable = RnbSource::parse("v_strength");
  CHECK(variable.kind == RnbSource::Kind::variable);
  CHECK(variable.variable == "strength");
  CHECK(RnbSource{}.text() == "eq12/held");  // the hosts' default
  CHECK_THROWS_WITH(RnbSource::parse("-1"), "invalid parameter 'rnb' = -1: must be finite and >= 0");
  CHECK_THROWS_WITH(RnbSource::parse("10kN"), "'10kN' is none of a number (N), eq12/printed|cancelled|held, v_NAME");
  CHECK_THROWS_WITH(RnbSource::parse("eq12/smooth"), "'smooth' is not a form of Eq. 12: printed|cancelled|held");
  CHECK_THROWS_AS(RnbSource::parse("inf"), invalid_parameter);
  CHECK_THROWS_AS(RnbSource::parse(""), std::invalid_argument);
}

TEST_CASE("Parameters: a law checks what its parts read, and only that", "[parameters][validation]") {
  Parameters<double> p;
  p.set(parameters::width, -1);   // not read without a rolling part
  p.set(parameters::rtb, -1);     // not read without a bonded tangential part
  p.set(parameters::zeta_n, -1);  // not read without dashpots
  CHECK_NOTHROW(FrictionalContact<double>(p));
  CHECK_THROWS_WITH(BondedContact<double>(p), Catch::Contains("'rtb' = -1"));
  p.set(parameters::rtb, 1e4);
  CHECK_THROWS_WITH(BondedContact<double>(p), Catch::Contains("'width' = -1"));
}

TEST_CASE("Parameters: a law's reads are its parts' and agree with the run-time names", "[parameters][parts]") {
  std::apply(
      [](auto... laws) {
        const auto check = [](auto law) {
          using Law = decltype(law);
          const PartNames names{Law::NormalPart::name, Law::TangentialPart::name, Law::RollingPart::name,
                                Law::DampingPart::name};
          CAPTURE(names.law());
          CHECK(names.law() == Law::name());
          const ParameterList at_run_time = reads(names);
          CHECK(std::equal(at_run_time.begin(), at_run_time.end(), Law::reads.begin(), Law::reads.end()));
          CHECK(Law::reads.contains(parameters::rnb) == (Law::NormalPart::bonded || Law::RollingPart::bonded));
          for (const ParameterDeclaration* d : offered_parameters()) {
            if (Law::reads.contains(*d))
              CHECK_NOTHROW(require_read(*d, names));
            else
              CHECK_THROWS_AS(require_read(*d, names), std::invalid_argument);
          }
        };
        (check(laws), ...);
      },
      law_test::AllCompositions<double>{});
}

TEST_CASE("Parameters: a parameter no chosen part reads is refused, naming those that read it", "[parameters]") {
  PartNames coulomb;
  coulomb.tangential = "coulomb";
  CHECK_THROWS_WITH(require_read(parameters::rtb, coulomb),
                    "parameter 'rtb' is not read by the law normal=bonded tangential=coulomb rolling=simplified "
                    "damping=none (it is read by tangential=bonded|softening)");
  CHECK_THROWS_WITH(require_read(parameters::zeta_n, PartNames{}), Catch::Contains("(it is read by damping=viscous)"));
  CHECK_THROWS_WITH(require_read(parameters::residual, PartNames{}),
                    Catch::Contains("(it is read by rolling=nonlinear)"));
  PartNames bogus;
  bogus.rolling = "sideways";
  CHECK_THROWS_WITH(require_read(parameters::kn, bogus),
                    "'sideways' is not one of none|plastic|simplified|nonlinear|softening");
}

TEST_CASE("Parameters: Eq. 12's forms are named once, and each names its own law", "[parameters][rnb]") {
  for (const auto& [form, name] : eq12_forms) {
    CHECK(parse_eq12_form(name) == form);
    CHECK(std::string(to_string(form)) == name);
  }
  CHECK(eq12_form_names() == "printed|cancelled|held");
  CHECK_THROWS_WITH(parse_eq12_form("eq12"), "'eq12' is not a form of Eq. 12: printed|cancelled|held");
  const Eq12Strength<double> printed, cancelled = Eq12Strength<double>::cancelled();
  const HeldEq12Strength<double> held;
  for (const double strain : {0.0, 0.03, 0.065, 0.1, 0.1241, 0.15}) {
    CAPTURE(strain);
    CHECK(Eq12InForm<double>(Eq12Form::printed)(strain) == printed(strain));
    CHECK(Eq12InForm<double>(Eq12Form::cancelled)(strain) == cancelled(strain));
    CHECK(Eq12InForm<double>(Eq12Form::held)(strain) == held(strain));
  }
}

TEST_CASE("Parameters: the pair style's page names the parts and the parameters of the lists", "[parameters][docs]") {
  std::ifstream page(MICROCONTACT_DOCS_DIR "/lammps/pair_microcontact.md");
  REQUIRE(page);
  std::string text((std::istreambuf_iterator<char>(page)), std::istreambuf_iterator<char>());
  const auto listed = [](const std::string& names) {  // "a|b" -> "`a`, `b`"
    std::string out = "`";
    for (const char c : names) out += c == '|' ? std::string("`, `") : std::string(1, c);
    return out + "`";
  };
  // The page lists the planar parts first ("2D: ..."), then the 3D ones the pair style compiles.
  CHECK_THAT(text, Catch::Contains("| `normal` | 2D: " + listed(NormalParts::names()) + "; 3D: "));
  CHECK_THAT(text, Catch::Contains("| `tangential` | 2D: " + listed(TangentialParts::names()) + "; 3D: "));
  CHECK_THAT(text, Catch::Contains("| `rolling` | 2D: " + listed(RollingParts::names()) + "; 3D: "));
  CHECK_THAT(text, Catch::Contains("| `damping` | " + listed(DampingParts::names()) + " |"));
  std::string constants;
  for (const ParameterDeclaration* d : offered_parameters())
    if (d->kind == Kind::constant) constants += (constants.empty() ? "" : "|") + std::string(d->name);
  CHECK_THAT(text, Catch::Contains("| a parameter's name (2D: " + listed(constants) + "; 3D: "));
}
