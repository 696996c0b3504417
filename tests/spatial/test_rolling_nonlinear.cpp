// The 3D nonlinear bonded rolling law (the disc's Eq. 9): its envelope K_r theta, then
// (M_0 - M_0^r)(theta_0 / theta)^3 + M_0^r, continuous at theta_0; its energy to failure; secant loops.
#include <catch2/catch.hpp>
#include <cmath>
#include <string>

#include "spatial_test_support.hpp"

using namespace microcontact;
using Catch::Matchers::WithinAbs;
using Catch::Matchers::WithinRel;
using spatial_test::zero;

namespace {
constexpr double kn = 6.2e8, radius = 2e-4, rnb = 1e4;
constexpr double kr = kn * radius * radius / 4;
using Law = spatial::ContactLaw<double, BondedNormal, spatial::BondedTangential, spatial::NonlinearRolling>;

/// The closed forms at the normal force fn: theta_0, M_0, M_0^r and the envelope at |theta| = a.
struct Envelope {
  double fn;
  double theta0() const { return (rnb + fn) / (kn * radius); }
  double m0() const { return (rnb + fn) * radius / 4; }
  double mr() const { return std::max(fn, 0.0) * radius / 4; }
  double operator()(double a) const { return a < theta0() ? kr * a : (m0() - mr()) * std::pow(theta0() / a, 3) + mr(); }
  /// The work of monotonic loading to a >= theta_0: 1/2 M_0 theta_0 plus the cube branch's integral.
  double work(double a) const {
    const double t0 = theta0(), ratio = t0 / a;
    return 0.5 * m0() * t0 + (m0() - mr()) * t0 / 2 * (1 - ratio * ratio) + mr() * (a - t0);
  }
};

spatial_test::DrivenContact<Law> contact(double fn, double residual = parameters::residual.default_value) {
  Parameters<double> p;
  p.set(parameters::residual, residual).set(parameters::rtb, 1e30);
  spatial_test::DrivenContact<Law> c(p);
  c.step.rnb = rnb;
  c.normal = Eigen::Vector3d(2, -1, 2) / 3;
  c.move_to({fn / kn, zero, zero, 0});
  return c;
}
}  // namespace

TEST_CASE(
    "Spatial nonlinear rolling: monotonic loading follows K_r theta, then (M_0 - M_0^r)(theta_0 / theta)^3 + "
    "M_0^r with M_0 = (R_nb + F_n) R / 4, theta_0 = (R_nb + F_n) / (K_n R), along the bending vector",
    "[spatial][rolling][nonlinear]") {
  for (const double fn : {-2e3, 0.0, 5e3}) {
    auto c = contact(fn);
    const Envelope envelope{fn};
    std::mt19937_64 rng(3);
    const Eigen::Vector3d e = spatial_test::random_tangent(rng, c.normal);
    const int steps = 1000;
    for (int k = 1; k <= steps; ++k) {
      const double theta = 20 * envelope.theta0() * k / steps;
      c.move_to({c.at.overlap, zero, theta * e, 0});
      REQUIRE(c.last.broke == spatial::Failure::none);
      CHECK_THAT(c.last.m_bending.dot(e), WithinRel(envelope(theta), 1e-12));
      CHECK_THAT((c.last.m_bending - c.last.m_bending.dot(e) * e).norm(), WithinAbs(0.0, 1e-14 * envelope.m0()));
    }
    CHECK_THAT(c.ledger.exchange, WithinAbs(0.0, 1e-12 * c.gross_work));
  }
}

TEST_CASE("Spatial nonlinear rolling: the envelope is continuous at theta_0, where K_r theta_0 = M_0",
          "[spatial][rolling][nonlinear]") {
  for (const double fn : {-2e3, 0.0, 5e3}) {
    const Envelope envelope{fn};
    CHECK_THAT(kr * envelope.theta0(), WithinRel(envelope.m0(), 1e-15));
    const Eigen::Vector3d e = Eigen::Vector3d(1, 1, 1).normalized().cross(Eigen::Vector3d(2, -1, 2) / 3).normalized();
    for (const double side : {1 - 1e-9, 1 + 1e-9}) {
      auto c = contact(fn);
      c.move_linearly({c.at.overlap, zero, side * envelope.theta0() * e, 0}, 10);
      CHECK_THAT(c.last.m_bending.norm(), WithinRel(envelope.m0(), 4e-9));
    }
  }
}

TEST_CASE(
    "Spatial nonlinear rolling: the energy to failure is M_0 theta_0 (1 - residual^(2/3) / 2) without normal "
    "force (M_0 theta_0 as residual -> 0, the sqrt(2) of the simplified law), and the cube law's integral with one",
    "[spatial][rolling][nonlinear][energy]") {
  const double residual = 0.05;
  for (const double fn : {0.0, 3e3}) {
    auto c = contact(fn, residual);
    const Envelope envelope{fn};
    const Eigen::Vector3d e = Eigen::Vector3d(0.6, 0.8, 0).cross(c.normal).normalized();
    const double failure = envelope.theta0() / std::cbrt(residual), step = envelope.theta0() / 1e5;
    double theta = 0;
    while (c.last.broke == spatial::Failure::none && theta < 2 * failure) {
      theta += step;
      c.move_to({c.at.overlap, zero, theta * e, 0});
    }
    REQUIRE(c.last.broke == spatial::Failure::rolling);
    CHECK(theta > failure);
    CHECK(theta <= failure + step * (1 + 1e-9));
    CHECK_THAT(c.last.m_bending.norm(), WithinRel(envelope.mr(), 1e-12));
    // The work to failure less what the roller keeps, 1/2 (M_0^r)^2 / K_r; the last step overshoots the
    // failure by at most M(theta_f) times one step, 3e-6 of M_0 theta_0.
    const double bond = c.ledger.bond[std::size_t(spatial::Failure::rolling)];
    const double expected = envelope.work(failure) - 0.5 * envelope.mr() * envelope.mr() / kr;
    CHECK_THAT(bond, WithinAbs(expected, 3e-6 * envelope.m0() * envelope.theta0()));
    if (fn == 0.0)
      CHECK_THAT(expected, WithinRel(envelope.m0() * envelope.theta0() * (1 - std::pow(residual, 2.0 / 3) / 2), 1e-14));
    // The break releases the trial's energy, which the trapezoid rule of the work misses by half the trial's
    // excess over M_0^r times the step.
    CHECK_THAT(c.work, WithinAbs(c.law.stored_energy(c.state) + c.ledger.total(), 0.5 * envelope.m0() * step));
  }
}

TEST_CASE(
    "Spatial nonlinear rolling: secant unloading and reloading in any direction within theta_max dissipate "
    "nothing, and a closed loop returns its work",
    "[spatial][rolling][nonlinear][energy]") {
  const double fn = 2e3;
  auto c = contact(fn);
  const Envelope envelope{fn};
  const Eigen::Vector3d e1 = Eigen::Vector3d(1, 0, 0).cross(c.normal).normalized(), e2 = c.normal.cross(e1);
  const double top = 2 * envelope.theta0(), secant = envelope(top) / top;
  c.move_linearly({c.at.overlap, zero, top * e1, 0}, 2000);
  const double damaged = c.ledger.bond[std::size_t(spatial::Failure::rolling)], work = c.work;
  const double stored = c.law.stored_energy(c.state);
  CHECK(damaged > 0);
  c.move_linearly({c.at.overlap, zero, zero, 0}, 50);
  CHECK_THAT(c.last.m_bending.norm(), WithinAbs(0.0, 1e-12 * envelope.m0()));
  c.move_linearly({c.at.overlap, zero, -0.7 * top * e1, 0}, 50);
  CHECK_THAT(c.last.m_bending.dot(e1), WithinRel(-0.7 * top * secant, 1e-12));
  c.move_linearly({c.at.overlap, zero, 0.9 * top * e2, 0}, 50);
  CHECK_THAT(c.last.m_bending.dot(e2), WithinRel(0.9 * top * secant, 1e-12));
  c.move_linearly({c.at.overlap, zero, top * e1, 0}, 50);
  CHECK(c.ledger.bond[std::size_t(spatial::Failure::rolling)] == damaged);
  CHECK_THAT(c.work - work, WithinAbs(0.0, 1e-12 * c.gross_work));
  CHECK_THAT(c.law.stored_energy(c.state), WithinRel(stored, 1e-12));
  CHECK_THAT(c.ledger.exchange, WithinAbs(0.0, 1e-12 * c.gross_work));
  CHECK(Law::reads.contains(parameters::residual));
  CHECK(std::string(Law::name()).find("rolling=nonlinear") != std::string::npos);
}
