// The planar restriction: a 3D path in one plane against the 2D law with R = B / 2.
#include <catch2/catch.hpp>
#include <cmath>

#include "law_test_support.hpp"
#include "spatial_test_support.hpp"

using namespace microcontact;
using Catch::Matchers::WithinRel;
using spatial_test::zero;

TEST_CASE(
    "Spatial planar restriction: normal and Coulomb shear equal the 2D law's, K_r and the lift-off moment are "
    "3/4 of the 2D values at the same lift-off rotation F_n / (K_n R) = 2 F_n / (K_n B)",
    "[spatial][planar]") {
  const double width = 4e-4, radius = width / 2, kn = 6.2e8;
  Parameters<double> p;
  p.set(parameters::width, width).set(parameters::bond_radius, radius);
  law_test::DrivenContact<RollingFrictionContactd> planar(p, false);
  spatial_test::DrivenContact<
      spatial::ContactLaw<double, LinearNormal, spatial::CoulombTangential, spatial::PlasticRolling>>
      solid(p, false);
  solid.normal = Eigen::Vector3d::UnitX();  // the 2D tangent is n turned by +90 degrees: y; the rotation axis z
  const Eigen::Vector3d t = Eigen::Vector3d::UnitY(), z = Eigen::Vector3d::UnitZ();
  const double overlap = 1e-5, fn = kn * overlap, lift_off = fn / (kn * radius);
  CHECK_THAT(lift_off, WithinRel(2 * fn / (kn * width), 1e-15));
  for (int k = 1; k <= 300; ++k) {
    const double u = overlap * (1 + 0.3 * std::sin(0.05 * k)), s = 4e-6 * std::sin(0.031 * k),
                 theta = 1.5 * lift_off * std::sin(0.043 * k);
    planar.move_to({u, s, theta});
    solid.move_to({u, s * t, theta * z, 0});
    REQUIRE(solid.last.fn == planar.last.fn);
    REQUIRE_THAT(solid.last.fs.dot(t), WithinRel(planar.last.fs, 1e-14));
    REQUIRE(solid.last.fs.z() == 0.0);
  }
  CHECK_THAT(solid.ledger.slip, WithinRel(planar.ledger.slip, 1e-12));
  CHECK_THAT(solid.law.rolling_stiffness(), WithinRel(0.75 * planar.law.rolling_stiffness(), 1e-15));
  // Lift-off: both laws reach their limits at the same rotation; the 3D limit is F_n R / 4 = 3/4 of F_n B / 6.
  law_test::DrivenContact<RollingFrictionContactd> p2(p, false);
  spatial_test::DrivenContact<
      spatial::ContactLaw<double, LinearNormal, spatial::CoulombTangential, spatial::PlasticRolling>>
      s3(p, false);
  s3.normal = Eigen::Vector3d::UnitX();
  p2.move_to({overlap, 0, 0.999 * lift_off});
  s3.move_to({overlap, zero, 0.999 * lift_off * z, 0});
  CHECK(s3.ledger.rolling == 0.0);
  CHECK(p2.ledger.rolling == 0.0);
  p2.move_to({overlap, 0, 2 * lift_off});
  s3.move_to({overlap, zero, 2 * lift_off * z, 0});
  CHECK_THAT(p2.last.m, WithinRel(fn * width / 6, 1e-14));
  CHECK_THAT(s3.last.m_bending.z(), WithinRel(0.75 * p2.last.m, 1e-14));
}

TEST_CASE(
    "Spatial planar restriction: the bonded rolling break rotation is (sqrt(2) R_nb + F_n) / (K_n R) against the "
    "2D (sqrt(3) R_nb + F_n) / (K_n R)",
    "[spatial][planar][bond]") {
  const double width = 4e-4, radius = width / 2, kn = 6.2e8, fn = 3e3;
  Parameters<double> p;
  p.set(parameters::width, width).set(parameters::bond_radius, radius);
  const double rnb = 1e4;
  const double step = 1e-3 * 4.0 * rnb / (kn * radius);
  const auto break_rotation = [&](auto& contact, auto at) {
    contact.step.rnb = rnb;
    for (int k = 1; k <= 4000; ++k) {
      contact.move_to(at(fn / kn, step * k));
      if (!contact.law.bonded(contact.state)) return step * k;
    }
    return 0.0;
  };
  law_test::DrivenContact<ContactLaw<double, BondedNormal, BondedTangential, SimplifiedRolling>> planar(p);
  spatial_test::DrivenContact<
      spatial::ContactLaw<double, BondedNormal, spatial::BondedTangential, spatial::SimplifiedRolling>>
      solid(p);
  const double planar_break = break_rotation(planar, [](double u, double th) {
    return law_test::PathPoint<double>{u, 0, th};
  });
  const double solid_break = break_rotation(solid, [](double u, double th) {
    return spatial_test::PathPoint<double>{u, zero, th * Eigen::Vector3d::UnitX(), 0};
  });
  CHECK(std::abs(planar_break - (std::sqrt(3.0) * rnb + fn) / (kn * radius)) <= step);
  CHECK(std::abs(solid_break - (std::sqrt(2.0) * rnb + fn) / (kn * radius)) <= step);
  CHECK(planar.last.broke == Failure::rolling);
  CHECK(solid.last.broke == spatial::Failure::rolling);
}
