// The 3D dashpots: rolling and twisting ones of c_r = c_n R^2 / 4 and c_t = c_s R^2 / 2, their damping ratios in
// a free oscillation's logarithmic decrement, and the totals held within the rolling and twisting limits.
#include <catch2/catch.hpp>
#include <cmath>
#include <vector>

#include "spatial_test_support.hpp"

using namespace microcontact;
using Catch::Matchers::WithinAbs;
using Catch::Matchers::WithinRel;
using spatial_test::zero;

namespace {
constexpr double pi = 3.14159265358979323846;
constexpr double m = 1.1e-5, r = 1e-3, kn = 6.2e8, ks = 4.1e8, radius = 5e-4;
constexpr double inertia = 0.4 * m * r * r;

/// The logarithmic decrement of the sampled free oscillation `x`, from its first and last maxima.
double log_decrement(const std::vector<double>& x) {
  std::vector<double> peaks;
  for (std::size_t k = 1; k + 1 < x.size(); ++k)
    if (x[k] > x[k - 1] && x[k] >= x[k + 1]) peaks.push_back(x[k]);
  REQUIRE(peaks.size() >= 3);
  return std::log(peaks.front() / peaks.back()) / double(peaks.size() - 1);
}

/// The spring moment about the spin's axis of a sphere on a wall set spinning at `spin0`, over `periods` periods
/// of `omega` at 20000 steps each.
template <class Law>
std::vector<double> free_oscillation(const Parameters<double>& p, const Eigen::Vector3d& spin0, double omega,
                                     int periods) {
  const double dt = 2 * pi / omega / 20000;
  spatial_test::SphereOnWall<Law> s(p, m, r, dt, 1e30);
  s.sphere.spin = spin0;
  const Eigen::Vector3d axis = spin0.normalized(), n(0, 0, -1);
  std::vector<double> x;
  for (int k = 0; k < 20000 * periods; ++k) {
    s.advance();
    x.push_back((s.law.bending_moment(s.state) + s.law.twisting_moment(s.state) * n).dot(axis));
  }
  return x;
}

/// 2 pi zeta / sqrt(1 - zeta^2): the decrement of a linear oscillator of damping ratio zeta.
double decrement(double zeta) { return 2 * pi * zeta / std::sqrt(1 - zeta * zeta); }
}  // namespace

TEST_CASE(
    "Spatial moment dashpots: a sphere on a wall rolling (twisting) freely decays with the logarithmic decrement of "
    "the damping ratio zeta_n R sqrt(m / I) / 2 (zeta_s R sqrt(m / I) / sqrt(2)) that c_r = c_n R^2 / 4 "
    "(c_t = c_s R^2 / 2) give",
    "[spatial][damping]") {
  Parameters<double> p;
  p.set(parameters::kn, kn).set(parameters::ks, ks).set(parameters::bond_radius, radius).set(parameters::rtb, 1e30);
  p.set(parameters::zeta_n, 0.2).set(parameters::zeta_s, 0.15);
  SECTION("rolling") {
    using Law = spatial::ContactLaw<double, BondedNormal, spatial::NoTangential, spatial::SimplifiedRolling,
                                    spatial::NoTwisting, spatial::ViscousMomentDamping>;
    // c_r / (2 sqrt(I K_r)) with c_r = 2 zeta_n sqrt(m K_n) R^2 / 4 and K_r = K_n R^2 / 4.
    const double zeta = 0.2 * radius * std::sqrt(m / inertia) / 2;
    const double omega = std::sqrt(kn * radius * radius / 4 / inertia);
    const auto x = free_oscillation<Law>(p, Eigen::Vector3d(3, 4, 0) / 5 * 1e-2, omega, 4);
    CHECK_THAT(log_decrement(x), WithinRel(decrement(zeta), 1e-3));
    // Without the moment dashpots nothing decays.
    using Undamped = spatial::ContactLaw<double, BondedNormal, spatial::NoTangential, spatial::SimplifiedRolling,
                                         spatial::NoTwisting, spatial::ViscousDamping>;
    CHECK_THAT(log_decrement(free_oscillation<Undamped>(p, Eigen::Vector3d(1e-2, 0, 0), omega, 4)),
               WithinAbs(0.0, 1e-6));
  }
  SECTION("twisting") {
    using Law = spatial::ContactLaw<double, BondedNormal, spatial::BondedTangential, spatial::NoRolling,
                                    spatial::BondedTwisting, spatial::ViscousMomentDamping>;
    // c_t / (2 sqrt(I K_t)) with c_t = 2 zeta_s sqrt(m K_s) R^2 / 2 and K_t = K_s R^2 / 2.
    const double zeta = 0.15 * radius * std::sqrt(m / inertia) / std::sqrt(2.0);
    const double omega = std::sqrt(ks * radius * radius / 2 / inertia);
    const auto x = free_oscillation<Law>(p, Eigen::Vector3d(0, 0, 1e-2), omega, 4);
    CHECK_THAT(log_decrement(x), WithinRel(decrement(zeta), 1e-3));
  }
}

TEST_CASE(
    "Spatial moment dashpots: M_d = c_n R^2 / 4 dtheta_b / dt and c_s R^2 / 2 dtheta_t / dt while elastic, the "
    "totals held within F_n R / 4 and (2/3) mu F_n R, the work booked as damping",
    "[spatial][damping][energy]") {
  using Law = spatial::ContactLaw<double, LinearNormal, spatial::CoulombTangential, spatial::PlasticRolling,
                                  spatial::PlasticTwisting, spatial::ViscousMomentDamping>;
  Parameters<double> p;
  p.set(parameters::zeta_n, 0.3).set(parameters::zeta_s, 0.2).set(parameters::mu, 0.5);
  spatial_test::DrivenContact<Law> c(p, false);
  const double k = parameters::kn.default_value, overlap = 1e-5, fn = k * overlap, rb = 2e-4;
  REQUIRE(parameters::ks.default_value == k);
  const double cn = 2 * 0.3 * std::sqrt(c.effective_mass * k), cs = 2 * 0.2 * std::sqrt(c.effective_mass * k);
  c.move_to({overlap, zero, zero, 0});
  const Eigen::Vector3d e = Eigen::Vector3d(1, 1, 0).normalized();
  const double bend = 1e-3 * fn / (k * rb), twist = 1e-3 * (2.0 / 3 * 0.5 * fn * rb) / (k * rb * rb / 2);
  const double ledger0 = c.ledger.damping;
  c.move_to({overlap, zero, bend * e, twist});
  const Eigen::Vector3d dashpot = c.last.m_bending - c.law.bending_moment(c.state);
  CHECK_THAT((dashpot - cn * rb * rb / 4 * bend / c.step.dt * e).norm(), WithinAbs(0.0, 1e-12 * dashpot.norm()));
  const double twist_dashpot = c.last.m_twist - c.law.twisting_moment(c.state);
  CHECK_THAT(twist_dashpot, WithinRel(cs * rb * rb / 2 * twist / c.step.dt, 1e-12));
  // To the rounding of the ledger's 0.47 J of the first step's normal dashpot.
  CHECK_THAT(c.ledger.damping - ledger0, WithinRel(dashpot.dot(bend * e) + twist_dashpot * twist, 1e-8));
  // Fast enough that the dashpots alone exceed the limits: the totals stay on them.
  c.move_to({overlap, zero, 1e3 * bend * e, 1e3 * twist});
  CHECK_THAT(c.last.m_bending.norm(), WithinRel(fn * rb / 4, 1e-14));
  CHECK_THAT(c.last.m_twist, WithinRel(2.0 / 3 * 0.5 * fn * rb, 1e-14));
  CHECK_THAT(c.work, WithinRel(c.law.stored_energy(c.state) + c.ledger.total(), 1e-12));
  CHECK(std::string(Law::name()).find("damping=viscous_moments") != std::string::npos);
  CHECK(Law::reads.contains(parameters::bond_radius));
  CHECK(!spatial::ViscousDamping<double>::reads.contains(parameters::bond_radius));
}
