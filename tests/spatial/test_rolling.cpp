// The 3D rolling (bending) parts: plastic rolling's limit F_n R / 4 at the rotation F_n / (K_n R), both signs,
// oblique bending axes; the simplified bonded law's break at (sqrt(2) R_nb + F_n) R / 4.
#include <catch2/catch.hpp>
#include <cmath>
#include <random>

#include "spatial_test_support.hpp"

using namespace microcontact;
using Catch::Matchers::WithinAbs;
using Catch::Matchers::WithinRel;
using spatial_test::zero;

namespace {
constexpr double kn = 6.2e8, radius = 2e-4;
constexpr double kr = kn * radius * radius / 4;
}  // namespace

TEST_CASE(
    "Spatial plastic rolling: elastic K_r theta up to F_n R / 4, reached at F_n / (K_n R), then plastic with "
    "limit times plastic rotation dissipated, both signs, oblique axes",
    "[spatial][rolling][energy]") {
  std::mt19937_64 rng(7);
  for (int axis = 0; axis < 4; ++axis) {
    spatial_test::DrivenContact<spatial::RollingFrictionContactd> c({}, false);
    c.normal = Eigen::Vector3d(1, 2, -2) / 3;  // an oblique normal, and oblique bending axes in its plane
    const Eigen::Vector3d e = spatial_test::random_tangent(rng, c.normal);
    const double overlap = 1e-5, fn = kn * overlap;
    const double limit = radius / 4 * fn;
    const double yield = fn / (kn * radius);
    CHECK_THAT(limit / kr, WithinRel(yield, 1e-15));
    const double delta = 1e-3;
    c.move_to({overlap, zero, 0.5 * yield * e, 0});
    CHECK_THAT(c.last.m_bending.norm(), WithinRel(0.5 * limit, 1e-14));
    c.move_to({overlap, zero, yield * e, 0});
    CHECK_THAT(c.last.m_bending.dot(e), WithinRel(limit, 1e-14));
    c.move_linearly({overlap, zero, (yield + 100 * delta) * e, 0}, 100);
    CHECK_THAT(c.last.m_bending.dot(e), WithinRel(limit, 1e-14));
    CHECK_THAT(c.ledger.rolling, WithinRel(limit * 100 * delta, 1e-12));
    // Unload and roll the other way.
    c.move_to({overlap, zero, c.at.bending - 0.25 * yield * e, 0});
    CHECK_THAT(c.last.m_bending.dot(e), WithinRel(0.75 * limit, 1e-12));
    c.move_to({overlap, zero, c.at.bending - 1.75 * yield * e, 0});
    CHECK_THAT(c.last.m_bending.dot(e), WithinRel(-limit, 1e-12));
    c.move_linearly({overlap, zero, c.at.bending - 50 * delta * e, 0}, 50);
    CHECK_THAT(c.last.m_bending.dot(e), WithinRel(-limit, 1e-12));
    CHECK_THAT((c.last.m_bending - c.last.m_bending.dot(e) * e).norm(), WithinAbs(0.0, 1e-12 * limit));
    CHECK_THAT(c.ledger.rolling, WithinRel(limit * 150 * delta, 1e-12));
    CHECK(c.ledger.slip == 0.0);
    CHECK(c.ledger.twisting == 0.0);
    CHECK_THAT(c.work, WithinRel(c.law.stored_energy(c.state) + c.ledger.total(), 1e-12));
  }
}

TEST_CASE(
    "Spatial simplified rolling: elastic until |M_b| > (sqrt(2) R_nb + F_n) R / 4, then a rolling failure that "
    "releases the stored energy above the plastic limit",
    "[spatial][rolling][bond]") {
  using Law = spatial::ContactLaw<double, BondedNormal, spatial::BondedTangential, spatial::SimplifiedRolling>;
  for (const double fn : {-2e3, 0.0, 5e3}) {
    spatial_test::DrivenContact<Law> c;
    const double rnb = c.step.rnb, overlap = fn / kn;
    const double m_break = (std::sqrt(2.0) * rnb + fn) * radius / 4;
    const Eigen::Vector3d e = Eigen::Vector3d(1, -1, 0).normalized();
    const double theta_break = m_break / kr;
    c.move_to({overlap, zero, 0.999 * theta_break * e, 0});
    REQUIRE(c.last.broke == spatial::Failure::none);
    CHECK_THAT(c.last.m_bending.norm(), WithinRel(0.999 * m_break, 1e-12));
    const double stored = c.law.rolling_energy(c.state);
    c.move_to({overlap, zero, 1.001 * theta_break * e, 0});
    REQUIRE(c.last.broke == spatial::Failure::rolling);
    CHECK(Law::failure(c.state) == spatial::Failure::rolling);
    const double plastic = std::max(fn, 0.0) * radius / 4;
    CHECK_THAT(c.last.m_bending.norm(), WithinAbs(plastic, 1e-12 * m_break));
    // The trial's stored rolling energy less what the roller keeps (and, in tension, the normal spring's).
    const double trial = 0.5 * std::pow(1.001 * m_break, 2) / kr;
    const double normal = fn < 0 ? 0.5 * fn * fn / kn : 0.0;
    CHECK_THAT(c.ledger.bond[std::size_t(spatial::Failure::rolling)],
               WithinRel(trial - 0.5 * plastic * plastic / kr + normal, 1e-9));
    CHECK(stored < trial);
  }
}
