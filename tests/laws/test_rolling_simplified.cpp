// Eq. 11, the simplified bonded rolling law the paper runs: elastic to theta_0', break, then plastic.
#include <catch2/catch.hpp>
#include <cmath>

#include "law_test_support.hpp"

using namespace microcontact;
using Catch::Matchers::WithinRel;
using law_test::DrivenContact;

namespace {
constexpr double kn = 6.2e8, width = 4e-4, strength = 1e4;
constexpr double kr = kn * width * width / 12;  // Eq. 4
const double sqrt3 = std::sqrt(3.0);
}  // namespace

TEST_CASE(
    "Eq. 11: elastic K_r theta up to theta_0' = 2 (sqrt3 R_nb + F_n) / (K_n B), rolling failure beyond, then "
    "F_n B / 6",
    "[rolling][eq11][bond]") {
  for (double overlap : {0.0, 1e-5, -5e-6}) {
    for (double sign : {1.0, -1.0}) {
      const double fn = kn * overlap;
      const double theta_break = 2 * (sqrt3 * strength + fn) / (kn * width);  // Eq. 11
      DrivenContact<BondedContactd> c;
      c.step.rnb = strength;
      c.move_linearly({overlap, 0, sign * theta_break * (1 - 1e-9)}, 200);
      CHECK(c.law.bonded(c.state));
      CHECK_THAT(c.last.m, WithinRel(kr * c.at.rotation, 1e-12));
      CHECK_THAT(std::abs(c.last.m), WithinRel((sqrt3 * strength + fn) * width / 6, 1e-8));

      const double stored = c.law.stored_energy(c.state);
      c.move_to({overlap, 0, sign * theta_break * (1 + 1e-9)});
      CHECK(c.last.broke == Failure::rolling);
      CHECK(c.law.failure(c.state) == Failure::rolling);
      const double residual = std::max(fn, 0.0) * width / 6;  // Eq. 8 limit after the break
      CHECK_THAT(c.last.m, WithinRel(sign * residual, 1e-15));
      CHECK_THAT(c.ledger.bond[int(Failure::rolling)] + c.law.stored_energy(c.state), WithinRel(stored, 1e-7));

      if (residual == 0.0) continue;
      // After the break the law is PlasticRolling: elastic unloading with K_r, then the opposite limit.
      c.move_to({overlap, 0, c.at.rotation - sign * 0.01});
      CHECK_THAT(c.last.m, WithinRel(sign * (residual - 0.01 * kr), 1e-12));
      c.move_linearly({overlap, 0, -sign * theta_break}, 100);
      CHECK_THAT(c.last.m, WithinRel(-sign * residual, 1e-12));
    }
  }
}

TEST_CASE("Eq. 11: the rolling break needs |M| strictly above (sqrt3 R_nb + F_n) B / 6", "[rolling][eq11][bond]") {
  const double fn = 6200;
  const SimplifiedRolling<double> rolling{Parameters<double>{}};
  const double limit = (width / 6) * (sqrt3 * strength + fn);  // evaluated as the law does
  SimplifiedRolling<double>::State s{};
  CHECK_FALSE(rolling.breaks(s, limit, law_test::coupling(fn, strength)));
  CHECK_FALSE(rolling.breaks(s, -limit, law_test::coupling(fn, strength)));
  CHECK(rolling.breaks(s, std::nextafter(limit, 2 * limit), law_test::coupling(fn, strength)));
  CHECK(rolling.breaks(s, -std::nextafter(limit, 2 * limit), law_test::coupling(fn, strength)));
  const double plastic_limit = (width / 6) * fn;  // with R_nb = 0 the criterion is the Eq. 8 limit
  CHECK_FALSE(rolling.breaks(s, plastic_limit, law_test::coupling(fn, 0.0)));
  CHECK(rolling.breaks(s, std::nextafter(plastic_limit, 2 * plastic_limit), law_test::coupling(fn, 0.0)));
}
