// sphere_sphere, sphere_wall and pair_load: objective increments, rolling without slip, balance of momentum, power.
#include <catch2/catch.hpp>
#include <cmath>
#include <random>

#include "spatial_test_support.hpp"

using namespace microcontact;
using Catch::Matchers::WithinAbs;
using Catch::Matchers::WithinRel;

namespace {
Eigen::Vector3d random_vector(std::mt19937_64& rng, double scale) {
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  return scale * Eigen::Vector3d(unit(rng), unit(rng), unit(rng));
}
spatial::Sphere<double> sphere(const Eigen::Vector3d& x, double radius) {
  spatial::Sphere<double> s;
  s.position = x;
  s.radius = radius;
  s.mass = 1e-5;
  return s;
}
}  // namespace

TEST_CASE(
    "Spatial kinematics: a rigid motion of the pair (translation and rotation together) gives no shear, bending "
    "or twist, and turns the frame by the spin about n",
    "[spatial][kinematics]") {
  std::mt19937_64 rng(3);
  const double dt = 1e-6;
  for (int k = 0; k < 20; ++k) {
    auto i = sphere(random_vector(rng, 1e-3), 1e-3), j = sphere(Eigen::Vector3d::Zero(), 1.3e-3);
    const Eigen::Vector3d n = spatial_test::random_tangent(rng, random_vector(rng, 1).normalized());
    j.position = i.position + (i.radius + j.radius - 1e-6) * n;
    const Eigen::Vector3d translation = random_vector(rng, 0.1), omega = random_vector(rng, 100);
    i.velocity = translation + omega.cross(i.position);
    j.velocity = translation + omega.cross(j.position);
    i.spin = j.spin = omega;
    const auto g = spatial::sphere_sphere(i, j, dt);
    const double scale = 0.1 * dt + 100 * dt * 3e-3;
    CHECK_THAT(g.increment.d_shear.norm(), WithinAbs(0.0, 1e-14 * scale));
    CHECK(g.increment.d_bending.norm() == 0.0);
    CHECK(g.increment.d_twist == 0.0);
    CHECK_THAT(g.increment.frame_spin, WithinRel(omega.dot(n) * dt, 1e-12));
    CHECK_THAT(g.increment.overlap, WithinRel(1e-6, 1e-9));
    CHECK_THAT(g.arm_i + g.arm_j, WithinRel((j.position - i.position).norm(), 1e-15));
  }
}

TEST_CASE(
    "Spatial kinematics: a sphere rolling without slip on a wall or on a fixed sphere has no shear increment, and "
    "its bending is its spin",
    "[spatial][kinematics]") {
  const double dt = 1e-6, radius = 1e-3, overlap = 1e-6;
  spatial::Plane<double> wall;
  wall.normal = Eigen::Vector3d(0, 0.6, 0.8);
  auto ball = sphere((radius - overlap) * wall.normal, radius);
  ball.spin = Eigen::Vector3d(30, -20, 5);
  const double arm = radius - 0.5 * overlap;
  ball.velocity = ball.spin.cross(arm * wall.normal);  // the contact point is at rest
  const auto g = spatial::sphere_wall(ball, wall, dt);
  CHECK_THAT(g.increment.overlap, WithinRel(overlap, 1e-9));
  CHECK_THAT(g.increment.d_shear.norm(), WithinAbs(0.0, 1e-13 * ball.velocity.norm() * dt));
  const Eigen::Vector3d n = -wall.normal;  // from the ball to the wall
  CHECK_THAT((g.increment.d_bending - (ball.spin - ball.spin.dot(n) * n) * dt).norm(), WithinAbs(0.0, 1e-15));
  CHECK_THAT(g.increment.d_twist, WithinRel(ball.spin.dot(n) * dt, 1e-14));
  // On a fixed sphere: the same with j's lever arm.
  auto base = sphere(Eigen::Vector3d::Zero(), 2e-3);
  const Eigen::Vector3d m = Eigen::Vector3d(1, 2, 2) / 3;
  ball.position = (radius + 2e-3 - overlap) * m;
  ball.velocity = ball.spin.cross((radius - 0.5 * overlap) * m);  // its point at x_j - a_j m is at rest
  const auto h = spatial::sphere_sphere(base, ball, dt);
  CHECK_THAT(h.increment.d_shear.norm(), WithinAbs(0.0, 1e-13 * ball.velocity.norm() * dt));
}

TEST_CASE(
    "Spatial kinematics: pair_load conserves linear and angular momentum, and its power is minus the power of the "
    "contact loads on the increments",
    "[spatial][kinematics]") {
  std::mt19937_64 rng(9);
  const double dt = 1e-6;
  for (int k = 0; k < 20; ++k) {
    auto i = sphere(random_vector(rng, 1e-3), 1e-3), j = sphere(Eigen::Vector3d::Zero(), 0.7e-3);
    const Eigen::Vector3d n = random_vector(rng, 1).normalized();
    j.position = i.position + (i.radius + j.radius - 2e-6) * n;
    i.velocity = random_vector(rng, 0.1);
    j.velocity = random_vector(rng, 0.1);
    i.spin = random_vector(rng, 100);
    j.spin = random_vector(rng, 100);
    const auto g = spatial::sphere_sphere(i, j, dt);
    spatial::Response<double> r;
    r.fn = 3e3;
    r.fs = 800 * spatial_test::random_tangent(rng, g.normal);
    r.m_bending = 0.05 * spatial_test::random_tangent(rng, g.normal);
    r.m_twist = -0.02;
    const auto load = spatial::pair_load(g, r);
    const Eigen::Vector3d point = spatial::contact_point(i, g);
    // Moment about the contact point and about the origin: zero.
    const Eigen::Vector3d about_origin = i.position.cross(load.force_i) +
                                         j.position.cross(Eigen::Vector3d(-load.force_i)) + load.torque_i +
                                         load.torque_j;
    CHECK_THAT(about_origin.norm(), WithinAbs(0.0, 1e-15 * (3e3 * 2e-3 + 0.1)));
    CHECK_THAT((i.position - point).cross(load.force_i).norm(),
               WithinAbs((g.arm_i * g.normal).cross(load.force_i).norm(), 1e-12));
    const double power =
        load.force_i.dot(i.velocity - j.velocity) + load.torque_i.dot(i.spin) + load.torque_j.dot(j.spin);
    const auto& in = g.increment;
    const double contact = r.fn * in.normal_velocity + r.fs.dot(in.shear_velocity) +
                           (r.m_bending.dot(in.d_bending) + r.m_twist * in.d_twist) / dt;
    CHECK_THAT(power, WithinAbs(-contact, 1e-12 * (3e3 * 0.3 + 0.07 * 200)));
  }
}
