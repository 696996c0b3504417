// The bonded 3D contact: pulled, sheared, twisted and combined, each break releasing what the springs held,
// booked by mode.
#include <catch2/catch.hpp>
#include <cmath>

#include "microcontact/softening.hpp"
#include "spatial_test_support.hpp"

using namespace microcontact;
using Catch::Matchers::WithinAbs;
using Catch::Matchers::WithinRel;
using spatial_test::zero;

namespace {
constexpr double kn = 6.2e8, ks = 6.2e8, mu = 0.3, radius = 2e-4, rtb = 1e4;
constexpr double kt = ks * radius * radius / 2;
using Bonded = spatial::BondedContactd;
double bond_energy(const spatial::EnergyLedger<double>& l, spatial::Failure f) { return l.bond[std::size_t(f)]; }
}  // namespace

TEST_CASE("Spatial bond: pulled, it breaks when -F_n exceeds R_nb and releases R_nb^2 / (2 K_n)", "[spatial][bond]") {
  spatial_test::DrivenContact<Bonded> c;
  const double rnb = c.step.rnb;
  c.move_to({-rnb / kn, zero, zero, 0});
  REQUIRE(c.last.broke == spatial::Failure::none);
  CHECK_THAT(c.last.fn, WithinRel(-rnb, 1e-15));
  c.move_to({-rnb / kn * (1 + 1e-9), zero, zero, 0});
  REQUIRE(c.last.broke == spatial::Failure::tension);
  CHECK(c.last.fn == 0.0);
  CHECK_THAT(bond_energy(c.ledger, spatial::Failure::tension), WithinRel(rnb * rnb / (2 * kn), 1e-8));
  CHECK(c.ledger.bond_total() == bond_energy(c.ledger, spatial::Failure::tension));
}

TEST_CASE(
    "Spatial bond: sheared in any direction, it breaks when |F_s| exceeds R_tb (Eq. 2) and F_s drops onto Coulomb",
    "[spatial][bond]") {
  spatial_test::DrivenContact<Bonded> c;
  const double overlap = 1e-5, fn = kn * overlap;
  const Eigen::Vector3d e = Eigen::Vector3d(2, 1, 0).normalized();
  c.move_to({overlap, rtb / ks * e, zero, 0});
  REQUIRE(c.last.broke == spatial::Failure::none);
  CHECK_THAT(c.last.fs.norm(), WithinRel(rtb, 1e-14));
  const double over = rtb * (1 + 1e-6);
  c.move_to({overlap, over / ks * e, zero, 0});
  REQUIRE(c.last.broke == spatial::Failure::shear);
  CHECK_THAT(c.last.fs.dot(e), WithinRel(mu * fn, 1e-14));
  CHECK_THAT(bond_energy(c.ledger, spatial::Failure::shear),
             WithinRel(0.5 * (over * over - mu * fn * mu * fn) / ks, 1e-12));
}

TEST_CASE(
    "Spatial bond: twisted, it breaks when sqrt(2) |M_t| / R exceeds R_tb (twisting failure) and M_t drops onto "
    "(2/3) mu F_n R",
    "[spatial][bond][twisting]") {
  for (const double sign : {1.0, -1.0}) {
    spatial_test::DrivenContact<Bonded> c;
    const double overlap = 1e-5, fn = kn * overlap;
    const double m_break = rtb * radius / std::sqrt(2.0);  // sqrt(2) times the edge-stress peak R_tb R / 2
    c.move_to({overlap, zero, zero, sign * 0.999 * m_break / kt});
    REQUIRE(c.last.broke == spatial::Failure::none);
    CHECK_THAT(c.last.m_twist, WithinRel(sign * 0.999 * m_break, 1e-14));
    c.move_to({overlap, zero, zero, sign * 1.001 * m_break / kt});
    REQUIRE(c.last.broke == spatial::Failure::twisting);
    CHECK(Bonded::failure(c.state) == spatial::Failure::twisting);
    const double plastic = 2.0 / 3.0 * mu * fn * radius;
    CHECK_THAT(c.last.m_twist, WithinRel(sign * plastic, 1e-14));
    CHECK_THAT(bond_energy(c.ledger, spatial::Failure::twisting),
               WithinRel(0.5 * (std::pow(1.001 * m_break, 2) - plastic * plastic) / kt, 1e-12));
  }
}

TEST_CASE(
    "Spatial bond: shear and twist share the edge criterion |F_s| + sqrt(2) |M_t| / R > R_tb, named by the "
    "larger share",
    "[spatial][bond][twisting]") {
  const double overlap = 1e-5;
  const Eigen::Vector3d e = Eigen::Vector3d::UnitX();
  for (const double share : {0.3, 0.7}) {  // the shear's share of R_tb at the break
    spatial_test::DrivenContact<Bonded> c;
    const double fs = share * rtb, mt = (1 - share) * rtb * radius / std::sqrt(2.0);
    c.move_to({overlap, 0.999 * fs / ks * e, zero, 0.999 * mt / kt});
    REQUIRE(c.last.broke == spatial::Failure::none);
    c.move_to({overlap, 1.001 * fs / ks * e, zero, 1.001 * mt / kt});
    CHECK(c.last.broke == (share > 0.5 ? spatial::Failure::shear : spatial::Failure::twisting));
    CHECK_THAT(c.ledger.bond_total(),
               WithinRel(0.5 * (std::pow(1.001 * fs, 2) - std::pow(mu * kn * overlap, 2)) / ks +
                             0.5 * (std::pow(1.001 * mt, 2) - std::pow(2.0 / 3.0 * mu * kn * overlap * radius, 2)) / kt,
                         1e-12));
  }
  // Either share alone below R_tb, their sum above it: the bond breaks.
  spatial_test::DrivenContact<Bonded> c;
  c.move_to({overlap, 0.6 * rtb / ks * e, zero, 0.65 * rtb * radius / std::sqrt(2.0) / kt});
  CHECK(c.last.broke == spatial::Failure::twisting);
  CHECK_THAT(c.last.fs.norm(), WithinRel(mu * kn * overlap, 1e-14));
}

TEST_CASE(
    "Spatial bond: the planar SofteningNormal in the 3D normal slot, pulled apart, dissipates exactly G_f^n as "
    "tension damage and then carries no tension",
    "[spatial][bond][softening]") {
  using Law = spatial::ContactLaw<double, SofteningNormal, spatial::BondedTangential, spatial::SimplifiedRolling,
                                  spatial::BondedTwisting>;
  const double gf = 0.8;
  Parameters<double> p;
  p.set(parameters::gf_n, gf);
  spatial_test::DrivenContact<Law> c(p);
  c.normal = Eigen::Vector3d(1, 2, 2) / 3;
  const double rnb = c.step.rnb, w0 = rnb / kn, wf = 2 * gf / rnb;
  // Steps of about w_0 / 100: the trapezoid follows the bilinear envelope but for the steps across its two
  // kinks, K_n h^2 / 8 each, 3e-6 of G_f.
  c.move_linearly({-1.2 * wf, zero, zero, 0}, int(1.2 * wf / (w0 / 100)));
  CHECK(Law::failure(c.state) == spatial::Failure::tension);
  CHECK(c.law.normal_force(c.state) == 0.0);
  CHECK_THAT(bond_energy(c.ledger, spatial::Failure::tension), WithinRel(gf, 1e-5));
  CHECK_THAT(c.work, WithinRel(c.law.stored_energy(c.state) + c.ledger.total(), 1e-12));
  CHECK(c.ledger.exchange == 0.0);
}
