// 2D kinematics: disk-disk and disk-wall overlap, normal, velocities from spins, and pair_load,
// checked against the rigid-body motion and the power identity.
#include <catch2/catch.hpp>
#include <cmath>
#include <random>

#include "law_test_support.hpp"

using namespace microcontact;
using Catch::Matchers::WithinAbs;
using Catch::Matchers::WithinRel;
using V = Vector2<double>;

namespace {
/// z x v in 2D: the velocity of a point at arm vector v on a body spinning at 1 rad/s.
V perp(const V& v) { return V(-v.y(), v.x()); }

Disk<double> disk(V x, V v, double spin, double r, double m) {
  Disk<double> d;
  d.position = x;
  d.velocity = v;
  d.spin = spin;
  d.radius = r;
  d.mass = m;
  return d;
}

/// Power of the loads on the two bodies: F_i . v_i + F_j . v_j + tau_i w_i + tau_j w_j.
double body_power(const PairLoad<double>& p, const V& vi, double wi, const V& vj, double wj) {
  return p.force_i.dot(vi) - p.force_i.dot(vj) + p.torque_i * wi + p.torque_j * wj;
}
}  // namespace

TEST_CASE("Kinematics: disk_disk overlap, normal, velocities and increments", "[kinematics]") {
  const double dt = 1e-6;
  const auto i = disk(V(0, 0), V(1, 0.5), 2, 1e-3, 2e-3);
  const auto j = disk(V(1.5e-3, 0), V(-1, 0.25), -3, 1e-3, 6e-3);
  const auto g = disk_disk(i, j, dt);
  CHECK_THAT(g.increment.overlap, WithinRel(0.5e-3, 1e-12));
  CHECK(g.normal == V(1, 0));
  CHECK(g.arm_i == 0.75e-3);  // r - u_n / 2: the contact point is the middle of the overlap
  CHECK(g.arm_j == 0.75e-3);
  CHECK_THAT(g.increment.normal_velocity, WithinRel(2.0, 1e-15));  // approach speed
  CHECK_THAT(g.increment.shear_velocity,
             WithinRel(0.25 + 1.5e-3 - 2.25e-3, 1e-12));  // (v_i - v_j).t + a_i w_i + a_j w_j
  CHECK_THAT(g.increment.d_shear, WithinRel(0.24925 * dt, 1e-12));
  CHECK_THAT(g.increment.d_rotation, WithinRel(5 * dt, 1e-15));
  CHECK_THAT(g.increment.effective_mass, WithinRel(2e-3 * 6e-3 / 8e-3, 1e-15));

  const auto same = disk_disk(i, disk(V(0, 0), V(0, 0), 0, 1e-3, 1e-3), dt);
  CHECK(same.normal == V(1, 0));  // coincident centres
  CHECK(same.increment.overlap == 2e-3);
}

TEST_CASE("Kinematics: disk_disk<false> is disk_disk without the effective mass, and reads no mass", "[kinematics]") {
  const double dt = 1e-6;
  const auto i = disk(V(0, 0), V(1, 0.5), 2, 1e-3, 2e-3);
  const auto j = disk(V(1.2e-3, 0.9e-3), V(-1, 0.25), -3, 1e-3, std::nan(""));  // a NaN mass is never read
  const auto with = disk_disk(i, disk(j.position, j.velocity, j.spin, j.radius, 6e-3), dt);
  const auto without = disk_disk<false>(i, j, dt);
  CHECK(without.increment.effective_mass == 0.0);
  CHECK(without.normal == with.normal);
  CHECK(without.arm_i == with.arm_i);
  CHECK(without.arm_j == with.arm_j);
  CHECK(without.increment.overlap == with.increment.overlap);
  CHECK(without.increment.normal_velocity == with.increment.normal_velocity);
  CHECK(without.increment.shear_velocity == with.increment.shear_velocity);
  CHECK(without.increment.d_shear == with.increment.d_shear);
  CHECK(without.increment.d_rotation == with.increment.d_rotation);
}

TEST_CASE("Kinematics: disk_disk in any orientation matches the rigid-body motion of the contact points",
          "[kinematics][random]") {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-1, 1);
  for (int n = 0; n < 200; ++n) {
    const double angle = 3.2 * u(rng), ri = 1e-3 * (1.5 + u(rng)), rj = 1e-3 * (1.5 + u(rng));
    const V n_true(std::cos(angle), std::sin(angle));
    const double distance = (ri + rj) * (1 - 0.05 * (1 + u(rng)));
    const V xi(u(rng), u(rng));
    const auto i = disk(xi, V(u(rng), u(rng)), 100 * u(rng), ri, 1e-3);
    const auto j = disk(xi + distance * n_true, V(u(rng), u(rng)), 100 * u(rng), rj, 2e-3);
    const auto g = disk_disk(i, j, 1e-6);
    CHECK_THAT((g.normal - n_true).norm(), WithinAbs(0.0, 1e-12));
    CHECK_THAT(g.increment.overlap, WithinAbs(ri + rj - distance, 1e-15));
    // du_n/dt by a centred difference of the overlap with the centres moving at their velocities.
    const double h = 1e-9;
    auto overlap_at = [&](double t) {
      return ri + rj - ((j.position + t * j.velocity) - (i.position + t * i.velocity)).norm();
    };
    CHECK_THAT(g.increment.normal_velocity, WithinAbs((overlap_at(h) - overlap_at(-h)) / (2 * h), 1e-6));
    // u_s: the velocity of i's material point at the contact point (the middle of the overlap)
    // relative to j's, along t = n turned by +90 degrees.
    const double half = 0.5 * (ri + rj - distance);
    const V vi_point = i.velocity + i.spin * perp((ri - half) * n_true);
    const V vj_point = j.velocity + j.spin * perp(-(rj - half) * n_true);
    CHECK_THAT(g.increment.shear_velocity, WithinAbs((vi_point - vj_point).dot(perp(n_true)), 1e-12));
    CHECK_THAT(g.increment.d_rotation, WithinRel((i.spin - j.spin) * 1e-6, 1e-15));
  }
}

TEST_CASE("Kinematics: disk_wall overlap, normal towards the wall, spin against the wall", "[kinematics]") {
  Wall<double> w;
  w.point = V(5, 0);
  w.normal = V(0, 1);
  w.velocity = V(0.5, 0.25);
  const auto i = disk(V(0.3, 0.8e-3), V(1, 0), 10, 1e-3, 3e-3);
  const auto g = disk_wall(i, w, 1e-6);
  CHECK_THAT(g.increment.overlap, WithinRel(0.2e-3, 1e-12));
  CHECK(g.normal == V(0, -1));
  CHECK_THAT(g.arm_i, WithinRel(0.9e-3, 1e-12));  // r - u_n / 2
  CHECK(g.arm_j == 0.0);
  CHECK_THAT((contact_point(i, g) - V(0.3, -0.1e-3)).norm(), WithinAbs(0.0, 1e-15));
  CHECK(g.increment.effective_mass == 3e-3);
  CHECK_THAT(g.increment.normal_velocity, WithinRel(0.25, 1e-15));                    // the wall moves up into the disk
  CHECK_THAT(g.increment.shear_velocity, WithinRel((1 - 0.5) + 0.9e-3 * 10, 1e-12));  // the contact point slides +x
  CHECK_THAT(g.increment.d_rotation, WithinRel(10e-6, 1e-15));
}

TEST_CASE("Kinematics: the power of pair_load on the bodies is -(F_n du_n/dt + F_s du_s/dt + M dtheta/dt)",
          "[kinematics][random][energy]") {
  std::mt19937_64 rng(8);
  std::uniform_real_distribution<double> u(-1, 1);
  for (int n = 0; n < 200; ++n) {
    const double dt = 1e-6;
    const auto i = disk(V(u(rng), u(rng)), V(u(rng), u(rng)), 100 * u(rng), 1e-3 * (1.5 + u(rng)), 1e-3);
    const V towards(std::cos(3.2 * u(rng)), std::sin(3.2 * u(rng)));
    const auto j =
        disk(i.position + 1.9e-3 * towards.normalized(), V(u(rng), u(rng)), 100 * u(rng), 1e-3 * (1.5 + u(rng)), 2e-3);
    const Response<double> r{1e3 * u(rng), 1e3 * u(rng), u(rng), Failure::none};
    for (int wall = 0; wall < 2; ++wall) {
      Wall<double> w;
      w.point = V(u(rng), u(rng));
      const double wall_angle = 3.2 * u(rng);
      w.normal = V(std::cos(wall_angle), std::sin(wall_angle));  // a unit normal
      w.velocity = V(u(rng), u(rng));
      const auto g = wall ? disk_wall(i, w, dt) : disk_disk(i, j, dt);
      const PairLoad<double> p = pair_load(g, r);
      const V vj = wall ? w.velocity : j.velocity;
      const double wj = wall ? 0.0 : j.spin;
      const double contact =
          r.fn * g.increment.normal_velocity + r.fs * g.increment.shear_velocity + r.m * g.increment.d_rotation / dt;
      const double scale = std::abs(r.fn) * 2 + std::abs(r.fs) * 2 + std::abs(r.m) * 200;
      CHECK_THAT(body_power(p, i.velocity, i.spin, vj, wj), WithinAbs(-contact, 1e-13 * scale));
      // The shear force acts at the contact point, a_i n from i's centre: torque (a_i n) x (-F_s t) - M.
      const V arm = g.arm_i * g.normal, shear_force = -r.fs * perp(g.normal);
      CHECK_THAT(p.torque_i, WithinAbs(arm.x() * shear_force.y() - arm.y() * shear_force.x() - r.m, 1e-15 * scale));
      CHECK_THAT(p.force_i.dot(g.normal), WithinAbs(-r.fn, 1e-12 * scale));
    }
  }
}

namespace {
/// Cross product z . (a x b) in 2D.
double cross(const V& a, const V& b) { return a.x() * b.y() - a.y() * b.x(); }
}  // namespace

TEST_CASE("Objectivity: a rigid quarter turn of an overlapped bonded pair leaves F_n, F_s and M unchanged",
          "[kinematics][objectivity]") {
  // Two disks pressed together (u_n = 4 um) and preloaded in shear and rolling, then turned
  // rigidly about their mid-point through pi/2 in 2000 steps: positions on the circle and
  // velocities omega x (x - c) at each step's end, spins omega. With lever arms of r each the
  // pair would gain shear u_n omega dt per step: F_s / F_n = pi / 2 after the turn.
  const double r = 1e-3, overlap = 4e-6, omega = 50, dt = 0.5 * 3.14159265358979323846 / omega / 2000;
  BondedContactd law;
  BondedContactd::State s{};
  law.install_bond(s);
  const StepContext<double> step{dt, 1e4};
  Increment<double> preload;
  preload.overlap = overlap;
  preload.d_shear = 5e-6;
  preload.d_rotation = 2e-3;
  law.update(s, preload, step);
  const double fn0 = law.normal_force(s), fs0 = law.shear_force(s), m0 = law.moment(s);
  REQUIRE(fn0 > 0);
  REQUIRE(std::abs(fs0) > 1e3);
  REQUIRE(std::abs(m0) > 1e-2);
  const double half = r - 0.5 * overlap;
  for (int k = 1; k <= 2000; ++k) {
    const double angle = omega * dt * k;
    const V n(std::cos(angle), std::sin(angle));
    const auto i = disk(-half * n, omega * perp(-half * n), omega, r, 1e-5);
    const auto j = disk(half * n, omega * perp(half * n), omega, r, 1e-5);
    law.update(s, disk_disk(i, j, dt).increment, step);
  }
  CHECK_THAT(law.normal_force(s), WithinRel(fn0, 1e-12));
  CHECK_THAT(law.shear_force(s), WithinAbs(fs0, 1e-9 * fn0));
  CHECK_THAT(law.moment(s), WithinAbs(m0, 1e-12 * std::abs(m0)));
  CHECK(law.bonded(s));
}

TEST_CASE("Objectivity: the loads of a pair, and of a disk on a wall, have no net moment",
          "[kinematics][objectivity]") {
  std::mt19937_64 rng(9);
  std::uniform_real_distribution<double> u(-1, 1);
  for (int n = 0; n < 200; ++n) {
    const auto i = disk(V(u(rng), u(rng)), V(u(rng), u(rng)), 100 * u(rng), 1e-3 * (1.5 + u(rng)), 1e-3);
    const V towards = V(u(rng), u(rng)).normalized();
    const double rj = 1e-3 * (1.5 + u(rng));
    const auto j =
        disk(i.position + (i.radius + rj) * (1 + 0.05 * u(rng)) * towards, V(u(rng), u(rng)), 100 * u(rng), rj, 2e-3);
    const Response<double> r{1e3 * u(rng), 1e3 * u(rng), u(rng), Failure::none};
    const double scale = (std::abs(r.fn) + std::abs(r.fs)) * (i.position.norm() + 1e-2) + std::abs(r.m);
    // Two disks: x_i x F_i + x_j x F_j + tau_i + tau_j = 0 about the origin.
    const auto g = disk_disk(i, j, 1e-6);
    const PairLoad<double> p = pair_load(g, r);
    const double pair = cross(i.position, p.force_i) + cross(j.position, V(-p.force_i)) + p.torque_i + p.torque_j;
    CHECK_THAT(pair, WithinAbs(0.0, 1e-15 * scale));
    // A wall takes -F_i at the contact point and the couple tau_j.
    Wall<double> w;
    w.point = i.position + 0.8 * i.radius * towards;
    w.normal = -towards;
    const auto gw = disk_wall(i, w, 1e-6);
    const PairLoad<double> pw = pair_load(gw, r);
    const double wall =
        cross(i.position, pw.force_i) + cross(contact_point(i, gw), V(-pw.force_i)) + pw.torque_i + pw.torque_j;
    CHECK_THAT(wall, WithinAbs(0.0, 1e-15 * scale));
  }
}
