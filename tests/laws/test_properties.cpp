// Properties of every composition on random paths with fixed seeds (docs/robustness.md): on every step no tension
// without a bond, the Coulomb and rolling limits of the unbonded parts, the paper's Eq. 11 limit while
// bonded, no tally of the ledger ever decreasing, and a broken bond never re-forming, even when asked to.
// The energy identity is tests/laws/test_energy.cpp, float against double tests/laws/test_precision.cpp.
#include <array>
#include <catch2/catch.hpp>
#include <cmath>
#include <random>
#include <type_traits>

#include "law_test_support.hpp"

using namespace microcontact;
using law_test::DrivenContact;

namespace {
constexpr double mu = 0.3, width = 4e-4, rnb = 1e4, rtb = 1e4;
constexpr int paths = 100;

std::array<double, 8> tallies(const EnergyLedger<double>& l) {
  return {l.slip, l.rolling, l.damping, l.exchange, l.bond[0], l.bond[1], l.bond[2], l.bond[3]};
}
}  // namespace

TEMPLATE_LIST_TEST_CASE("Properties: limits, non-negative dissipation and no re-bonding on random paths",
                        "[properties][random]", law_test::AllCompositions<double>) {
  using Law = TestType;
  constexpr bool simplified = std::is_same_v<typename Law::RollingPart, SimplifiedRolling<double>>;
  Parameters<double> p;
  p.set(parameters::zeta_n, 0.2).set(parameters::zeta_s, 0.2);
  p.set(parameters::residual, 0.25);                          // Eq. 9 breaks inside these paths too
  p.set(parameters::gf_n, 0.12).set(parameters::gf_s, 0.12);  // and so do the softening bonds (w_f < 2 w_0)
  p.set(parameters::gf_r, 0.1);                               // in rolling, theta_f about 1.2 theta_0' at F_n = 0
  std::mt19937_64 rng(10);
  int broken = 0;
  for (int n = 0; n < paths; ++n) {
    DrivenContact<Law> c(p);
    c.step.rnb = rnb;
    bool was_bonded = Law::bonded(c.state);
    for (const auto& point : law_test::random_path<double>(rng, 5, 60)) {
      const auto before = tallies(c.ledger);
      const Response<double> r = c.move_to(point);
      const auto after = tallies(c.ledger);
      INFO("path " << n << ", law " << Law::name());
      for (std::size_t k = 0; k < after.size(); ++k) REQUIRE(after[k] >= before[k]);
      const double fn = c.law.normal_force(c.state), fs = c.law.shear_force(c.state), m = c.law.moment(c.state);
      const bool bonded = Law::bonded(c.state);
      REQUIRE(!(bonded && !was_bonded));
      was_bonded = bonded;
      if (!(bonded && Law::NormalPart::bonded)) {
        REQUIRE(fn >= 0.0);    // the divider
        REQUIRE(r.fn >= 0.0);  // damping_no_tension: the dashpot does not pull either
      } else {
        REQUIRE(-fn <= rnb);  // Eq. 1
      }
      if (!Law::TangentialPart::present) REQUIRE((fs == 0.0 && r.fs == 0.0));
      if (Law::TangentialPart::present && !(bonded && Law::TangentialPart::bonded)) {
        REQUIRE(std::abs(fs) <= mu * std::max(fn, 0.0));    // Coulomb: a clamp, exact
        REQUIRE(std::abs(r.fs) <= mu * std::max(fn, 0.0));  // the dashpot within it too
      }
      if (Law::TangentialPart::bonded && bonded) REQUIRE(std::abs(fs) <= rtb);  // Eq. 2
      if (!Law::RollingPart::present) REQUIRE(m == 0.0);
      if (Law::RollingPart::present && !(bonded && Law::RollingPart::bonded))
        REQUIRE(std::abs(m) <= width / 6 * std::max(fn, 0.0) * (1 + 1e-15));  // Eq. 8, to rounding of B/6
      if (simplified && bonded)
        REQUIRE(std::abs(m) <= (std::sqrt(3.0) * rnb + fn) * width / 6 * (1 + 1e-12));  // Eq. 11
    }
    if (Law::failure(c.state) != Failure::none) {
      ++broken;
      Law::install_bond(c.state);  // a broken bond never re-forms, even when the host asks
      REQUIRE_FALSE(Law::bonded(c.state));
    }
  }
  if (Law::has_bond) CHECK(broken > paths / 4);
}
