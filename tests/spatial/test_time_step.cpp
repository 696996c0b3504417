// The 3D critical time step: its closed forms for a sphere on a wall and for two spheres, and leapfrog runs of a
// sphere on a wall held by its rolling or its twisting spring alone (period, stability at the limit).
#include <Eigen/Dense>
#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <vector>

#include "spatial_test_support.hpp"

using namespace microcontact;
using Catch::Matchers::WithinRel;

namespace {
constexpr double pi = 3.14159265358979323846;
constexpr double m = 1.1e-5, r = 1e-3, kn = 6.2e8, ks = 4.1e8, radius = 2e-4;
constexpr double inertia = 0.4 * m * r * r;
constexpr double kr = kn * radius * radius / 4, kt = ks * radius * radius / 2;

/// The exact largest omega^2 of a sphere on a wall: normal, twisting, and the slip-spin-rolling pair of one
/// tangent direction (u_s = x + r w, theta = w).
double exact_wall_omega2() {
  Eigen::Vector2d g(1, r), h(0, 1);
  const Eigen::Matrix2d k = ks * g * g.transpose() + kr * h * h.transpose();
  const Eigen::Vector2d inv_sqrt_mass(1 / std::sqrt(m), 1 / std::sqrt(inertia));
  const Eigen::Matrix2d a = inv_sqrt_mass.asDiagonal() * k * inv_sqrt_mass.asDiagonal();
  const double tangential = Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d>(a).eigenvalues().maxCoeff();
  return std::max({kn / m, tangential, kt / inertia});
}

/// Parameters with the disc radius `bond_radius` and R_tb, R_nb (step) high enough that no bond breaks.
Parameters<double> unbreakable(double bond_radius, double shear_stiffness) {
  Parameters<double> p;
  p.set(parameters::kn, kn).set(parameters::ks, shear_stiffness).set(parameters::bond_radius, bond_radius);
  p.set(parameters::rtb, 1e30);
  return p;
}

/// Runs `steps` leapfrog steps from the spin `spin0`; returns the largest |spin| reached over |spin0|, and
/// appends the law's moment about `axis` after each step to `moments` if given.
template <class Law>
double run(spatial_test::SphereOnWall<Law>& s, const Eigen::Vector3d& spin0, int steps,
           std::vector<double>* moments = nullptr) {
  s.sphere.spin = spin0;
  const Eigen::Vector3d axis = spin0.normalized();
  double largest = 0;
  for (int k = 0; k < steps; ++k) {
    s.advance();
    largest = std::max(largest, s.sphere.spin.norm());
    if (moments) moments->push_back((s.last.m_bending + s.last.m_twist * Eigen::Vector3d(0, 0, -1)).dot(axis));
  }
  return largest / spin0.norm();
}

/// The mean period of a sampled oscillation, from its rising zero crossings (linear interpolation).
double period(const std::vector<double>& x, double dt) {
  std::vector<double> rising;
  for (std::size_t k = 1; k < x.size(); ++k)
    if (x[k - 1] < 0 && x[k] >= 0) rising.push_back((double(k) - x[k] / (x[k] - x[k - 1])) * dt);
  REQUIRE(rising.size() >= 3);
  return (rising.back() - rising.front()) / double(rising.size() - 1);
}
}  // namespace

TEST_CASE(
    "Spatial time step: a sphere on a wall, dt = 2 / sqrt(max(K_n/m, 3.5 K_s/m + K_r/I, K_t/I)) with I = 2/5 m "
    "r^2, K_r = K_n R^2 / 4, K_t = K_s R^2 / 2",
    "[spatial][time_step]") {
  const auto sphere = spatial::sphere_body(m, r);
  const auto wall = spatial::Body<double>::wall();
  CHECK_THAT(sphere.inertia, WithinRel(0.4 * m * r * r, 1e-15));
  const double expected = 2 / std::sqrt(std::max({kn / m, 3.5 * ks / m + kr / inertia, kt / inertia}));
  CHECK_THAT(spatial::critical_time_step(sphere, wall, kn, ks, kr, kt), WithinRel(expected, 1e-14));
  CHECK_THAT(spatial::critical_time_step(wall, sphere, kn, ks, kr, kt), WithinRel(expected, 1e-14));
  // Each mode alone where it dominates.
  CHECK_THAT(spatial::critical_time_step(sphere, wall, kn, 0.0, 0.0, 0.0), WithinRel(2 / std::sqrt(kn / m), 1e-14));
  CHECK_THAT(spatial::critical_time_step(sphere, wall, kn, 10 * kn, 0.0, 0.0),
             WithinRel(2 / std::sqrt(35 * kn / m), 1e-14));
  CHECK_THAT(spatial::critical_time_step(sphere, wall, kn, 0.0, 100 * kn * r * r, 0.0),
             WithinRel(2 / std::sqrt(100 * kn * r * r / inertia), 1e-14));
  CHECK_THAT(spatial::critical_time_step(sphere, wall, kn, 0.0, 0.0, 100 * kn * r * r),
             WithinRel(2 / std::sqrt(100 * kn * r * r / inertia), 1e-14));
  // Never above the exact limit, at most sqrt(2) below it.
  const double exact = 2 / std::sqrt(exact_wall_omega2());
  CHECK(spatial::critical_time_step(sphere, wall, kn, ks, kr, kt) <= exact * (1 + 1e-12));
  CHECK(spatial::critical_time_step(sphere, wall, kn, ks, kr, kt) * std::sqrt(2.0) >= exact);
  CHECK_THROWS_AS(spatial::critical_time_step(sphere, wall, kn, ks, kr, -1.0), invalid_parameter);
  CHECK_THROWS_AS(spatial::critical_time_step(wall, wall, kn, ks, kr, kt), invalid_parameter);
}

TEST_CASE(
    "Spatial time step: two free spheres use 1/m_i + 1/m_j and 1/I_i + 1/I_j, and the law overload reads K_n, K_s, "
    "K_r and K_t from the parts",
    "[spatial][time_step]") {
  const auto a = spatial::sphere_body(m, r), b = spatial::sphere_body(3 * m, 2 * r);
  const double inverse_mass = 1 / m + 1 / (3 * m);
  const double inverse_inertia = 1 / inertia + 1 / (0.4 * 3 * m * 4 * r * r);
  const double inverse_tangential = inverse_mass + r * r / inertia + 4 * r * r / (0.4 * 3 * m * 4 * r * r);
  const double expected =
      2 /
      std::sqrt(std::max({kn * inverse_mass, ks * inverse_tangential + kr * inverse_inertia, kt * inverse_inertia}));
  CHECK_THAT(spatial::critical_time_step(a, b, kn, ks, kr, kt), WithinRel(expected, 1e-14));
  CHECK_THAT(spatial::critical_time_step(a, a, kn, ks, kr, kt),
             WithinRel(2 / std::sqrt(std::max({2 * kn / m, 7 * ks / m + 2 * kr / inertia, 2 * kt / inertia})), 1e-14));
  Parameters<double> p;
  p.set(parameters::kn, kn).set(parameters::ks, ks).set(parameters::bond_radius, radius);
  CHECK_THAT(critical_time_step(a, b, spatial::BondedContactd(p)), WithinRel(expected, 1e-15));
  CHECK(spatial::critical_time_step(a, b, spatial::FrictionalContactd(p)) ==
        spatial::critical_time_step(a, b, kn, ks, 0.0, 0.0));
  CHECK(spatial::critical_time_step(a, b, spatial::ContactLaw<double, LinearNormal, spatial::NoTangential>(p)) ==
        spatial::critical_time_step(a, b, kn, 0.0, 0.0, 0.0));
}

TEST_CASE(
    "Spatial time step: a sphere on a wall held by its rolling spring alone oscillates at sqrt(K_r / I) under "
    "leapfrog, stable at 0.99 dt_crit and unstable at 1.01 dt_crit",
    "[spatial][time_step][rolling]") {
  using Law = spatial::ContactLaw<double, BondedNormal, spatial::NoTangential, spatial::SimplifiedRolling>;
  // A disc of 1.5 r makes rolling the stiffest mode: K_r / I = 5/8 (1.5)^2 K_n / m.
  const Parameters<double> p = unbreakable(1.5 * r, ks);
  const double rolling_kr = kn * 1.5 * r * 1.5 * r / 4, omega = std::sqrt(rolling_kr / inertia);
  const double dt_crit = critical_time_step(spatial::sphere_body(m, r), spatial::Body<double>::wall(), Law(p));
  REQUIRE_THAT(dt_crit, WithinRel(2 / omega, 1e-14));
  const Eigen::Vector3d spin0 = Eigen::Vector3d(3, 4, 0) / 5 * 1e-2;
  const double dt = 2 * pi / omega / 1000;
  spatial_test::SphereOnWall<Law> s(p, m, r, dt, 1e30);
  std::vector<double> moments;
  run(s, spin0, 10000, &moments);
  // Leapfrog's own frequency (2 / dt) asin(omega dt / 2) is 1.6e-6 above omega at 1000 steps a period.
  CHECK_THAT(period(moments, dt), WithinRel(2 * pi / omega, 1e-5));
  CHECK(s.sphere.velocity.norm() == 0.0);  // no tangential spring: rolling moves no centre
  spatial_test::SphereOnWall<Law> below(p, m, r, 0.99 * dt_crit, 1e30), above(p, m, r, 1.01 * dt_crit, 1e30);
  // Below the limit the spin stays within leapfrog's 1 / sqrt(1 - (omega dt / 2)^2) = 7.1; above it grows
  // by 1.33 a step.
  CHECK(run(below, spin0, 400) < 10);
  CHECK(run(above, spin0, 400) > 1e20);
}

TEST_CASE(
    "Spatial time step: a sphere on a wall held by its twisting spring alone oscillates at sqrt(K_t / I) under "
    "leapfrog, stable at 0.99 dt_crit and unstable at 1.01 dt_crit",
    "[spatial][time_step][twisting]") {
  using Law =
      spatial::ContactLaw<double, BondedNormal, spatial::BondedTangential, spatial::NoRolling, spatial::BondedTwisting>;
  // K_s = K_n and a disc of 2 r make twisting the stiffest mode: K_t / I = 5 K_s / m against 3.5 K_s / m.
  const Parameters<double> p = unbreakable(2 * r, kn);
  const double twisting_kt = kn * 2 * r * 2 * r / 2, omega = std::sqrt(twisting_kt / inertia);
  const double dt_crit = critical_time_step(spatial::sphere_body(m, r), spatial::Body<double>::wall(), Law(p));
  REQUIRE_THAT(dt_crit, WithinRel(2 / omega, 1e-14));
  const Eigen::Vector3d spin0(0, 0, 1e-2);  // about n: a twist and no shear
  const double dt = 2 * pi / omega / 1000;
  spatial_test::SphereOnWall<Law> s(p, m, r, dt, 1e30);
  std::vector<double> moments;
  run(s, spin0, 10000, &moments);
  CHECK_THAT(period(moments, dt), WithinRel(2 * pi / omega, 1e-5));
  CHECK(s.last.fs.norm() == 0.0);
  spatial_test::SphereOnWall<Law> below(p, m, r, 0.99 * dt_crit, 1e30), above(p, m, r, 1.01 * dt_crit, 1e30);
  CHECK(run(below, spin0, 400) < 10);
  CHECK(run(above, spin0, 400) > 1e20);
}
