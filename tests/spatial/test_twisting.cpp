// The twisting parts: K_t = K_s R^2 / 2, plastic limit (2/3) mu F_n R, both signs, mirror.
#include <catch2/catch.hpp>
#include <cmath>

#include "spatial_test_support.hpp"

using namespace microcontact;
using Catch::Matchers::WithinRel;
using spatial_test::zero;

TEST_CASE(
    "Spatial plastic twisting: elastic K_t theta_t up to (2/3) mu F_n R, then plastic with limit times plastic "
    "twist dissipated, both signs",
    "[spatial][twisting][energy]") {
  const double kn = 6.2e8, ks = 6.2e8, mu = 0.3, radius = 2e-4, kt = ks * radius * radius / 2;
  spatial_test::DrivenContact<spatial::RollingFrictionContactd> c({}, false);
  const double overlap = 1e-5, fn = kn * overlap, limit = 2.0 / 3.0 * mu * fn * radius, yield = limit / kt;
  c.move_to({overlap, zero, zero, 0.5 * yield});
  CHECK_THAT(c.last.m_twist, WithinRel(0.5 * limit, 1e-14));
  c.move_to({overlap, zero, zero, yield});
  CHECK_THAT(c.last.m_twist, WithinRel(limit, 1e-14));
  c.move_linearly({overlap, zero, zero, yield + 0.2}, 100);
  CHECK_THAT(c.last.m_twist, WithinRel(limit, 1e-14));
  CHECK_THAT(c.ledger.twisting, WithinRel(limit * 0.2, 1e-12));
  c.move_to({overlap, zero, zero, c.at.twist - 2 * yield});
  CHECK_THAT(c.last.m_twist, WithinRel(-limit, 1e-12));
  c.move_linearly({overlap, zero, zero, c.at.twist - 0.1}, 50);
  CHECK_THAT(c.last.m_twist, WithinRel(-limit, 1e-12));
  CHECK_THAT(c.ledger.twisting, WithinRel(limit * 0.3, 1e-12));
  CHECK(c.ledger.rolling == 0.0);
  CHECK_THAT(c.work, WithinRel(c.law.stored_energy(c.state) + c.ledger.total(), 1e-12));
  // Swapping the bodies keeps the twist about the new normal: M_t n flips with n.
  auto mirrored = c.state;
  spatial::RollingFrictionContactd::mirror(mirrored);
  CHECK(c.law.twisting_moment(mirrored) == c.law.twisting_moment(c.state));
}
