#include <catch2/catch.hpp>
#include <cmath>

#include "dem2d/dem2d.hpp"

using namespace microcontact;
using Catch::Matchers::WithinAbs;
using Catch::Matchers::WithinRel;

namespace {
constexpr double radius = 1e-3, density = 2650, height = 0.1;

using Frictionless = FrictionlessContact<double>;
using SegmentWorld = dem2d::World<Frictionless, Frictionless, EnergyLedger<double>>;

/// Platens at y = 0 (wall 0) and y = height (wall 1), and a side segment x = 0 (wall 2) over the fractions
/// [lo, hi] of the gap between them; no damping, no gravity.
SegmentWorld segment_scene(double lo, double hi) {
  dem2d::Settings<double> s;
  s.local_damping = 0;
  SegmentWorld world{Frictionless{}, Frictionless{}, s};
  world.add_wall({0, 0}, {0, 1});
  world.add_wall({0, height}, {0, -1});
  world.add_wall({0, 0}, {1, 0});
  auto& w = world.walls()[2];
  w.segment = true;
  w.share[0] = lo, w.share[1] = hi;
  w.length_between[0] = 0, w.length_between[1] = 1;
  return world;
}
double kn() { return Frictionless{}.normal_stiffness(); }
}  // namespace

// A disk whose centre projects inside the segment meets its face, F = K_n u_n along the wall's normal; one
// whose centre projects beyond it and lies farther than its radius from the end meets nothing (an infinite
// wall would push it); one within its radius of the end meets the end point, F = K_n (r - |c - e|) along
// (c - e) / |c - e|; one behind it (come through the opening between two segments) meets its back,
// F = K_n (r - |gap|) away from the face. The segment's stress is over its own length, (hi - lo) x the gap.
TEST_CASE("segment: a disk inside, outside and at the end of its extent", "[wall][segment]") {
  SegmentWorld world = segment_scene(0.25, 0.5);
  const double overlap = 1e-6, gx = 0.6 * radius, gy = 0.5 * radius;  // the third disk: 0.78 r from the end
  world.add_disk(radius - overlap, 0.375 * height, radius, density);  // inside
  world.add_disk(radius - overlap, 0.75 * height, radius, density);   // beyond, far from the end
  world.add_disk(gx, 0.5 * height + gy, radius, density);             // beyond, near the end (0, height / 2)
  world.add_disk(-0.5 * radius, 0.3 * height, radius, density);       // behind, inside: meets the back
  world.step();
  const auto& p = world.particles();
  const double m = p.mass[0], dt = world.time_step();
  CHECK_THAT(p.vx[0] * m / dt, WithinRel(kn() * overlap, 1e-9));
  CHECK(p.vx[1] == 0);
  CHECK(p.vy[1] == 0);
  const double distance = std::hypot(gx, gy), force = kn() * (radius - distance);
  CHECK_THAT(p.vx[2] * m / dt, WithinRel(force * gx / distance, 1e-9));
  CHECK_THAT(p.vy[2] * m / dt, WithinRel(force * gy / distance, 1e-9));
  CHECK_THAT(p.vx[3] * m / dt, WithinRel(-kn() * 0.5 * radius, 1e-9));  // pushed back, K_n (r - |gap|)
  CHECK(p.vy[3] == 0);
  CHECK(world.walls()[2].contacts == 2);  // the back pulls the wall along its normal: not a compressive contact
  CHECK_THAT(world.wall_length(2), WithinRel(0.25 * height, 1e-12));
  CHECK_THAT(world.wall_stress(2),
             WithinRel(kn() * (overlap + (radius - distance) * gx / distance - 0.5 * radius) / (0.25 * height), 1e-9));
}

// A disk held in a channel between the segment and a fixed wall slides off the segment's end: the force
// neither jumps there (it turns about the end point and falls to zero continuously, each step's change
// within K_n times the step's displacement, far below K_n u_n), nor does the energy: with fixed walls, no
// damping and no friction, stored + kinetic energy is kept, and the books close. A face cut at the end
// would drop K_n u_n in one step and lose K_n u_n^2 / 2 from the books.
TEST_CASE("segment: a disk sliding off the end feels no force jump and the energy closes", "[wall][segment][energy]") {
  SegmentWorld world = segment_scene(0.0, 0.5);
  const double overlap = 2e-6, speed = 1;
  world.add_wall({2 * radius - 2 * overlap, 0}, {-1, 0});
  world.add_disk(radius - overlap, 0.5 * height - 0.02 * radius, radius, density);
  auto& p = world.particles();
  p.vy[0] = speed;
  world.step();
  world.reset_energy();  // from the first step's stored energy on
  const double initial = world.energy().initial;
  double previous = world.walls()[2].force.norm(), largest_change = 0, largest_ratio = 0;
  bool passed_end = false;
  while (p.y[0] < 0.5 * height + radius) {
    const double x0 = p.x[0], y0 = p.y[0];
    world.step();
    const double force = world.walls()[2].force.norm();
    const double moved = std::hypot(p.x[0] - x0, p.y[0] - y0);
    largest_change = std::max(largest_change, std::abs(force - previous));
    largest_ratio = std::max(largest_ratio, std::abs(force - previous) / (kn() * moved));
    previous = force;
    passed_end = passed_end || (p.y[0] > 0.5 * height && force > 0.5 * kn() * overlap);
  }
  REQUIRE(passed_end);   // still pressed when its centre passed the end
  CHECK(previous == 0);  // and free of the segment at the end
  CHECK(largest_ratio <= 1.0 + 1e-6);
  CHECK(largest_change < 0.2 * kn() * overlap);
  const dem2d::Energy e = world.energy();
  CHECK(e.boundary == 0);
  // The scheme's own error, that of a spring met at speed v (the wall tests' bound): K_n (v dt)^2 / 4, here an
  // eighth of the K_n u_n^2 / 2 a cut face would lose.
  const double scheme = kn() * std::pow(speed * world.time_step(), 2) / 4;
  CHECK_THAT(e.kinetic + e.strain, WithinAbs(initial, scheme));
  CHECK(std::abs(e.residual()) <= scheme);
}

// The segment's end follows the platens: with the top platen rising, the end of a segment over [0, 1/2] of the
// gap rises at half its speed and pushes a disk resting beyond it. Its work is the end's force times the end's
// velocity (World::surface), so the books close with the wall's work as the only input.
TEST_CASE("segment: an end moving with the platens does work that the books count", "[wall][segment][energy]") {
  SegmentWorld world = segment_scene(0.0, 0.5);
  world.add_disk(0.3 * radius, 0.5 * height + 0.98 * radius, radius, density);  // 0.024 r overlap with the end
  const double speed = 0.05;
  world.walls()[1].velocity = {0, speed};
  for (int k = 0; k < 3000; ++k) world.step();
  const dem2d::Energy e = world.energy();
  const auto& p = world.particles();
  REQUIRE(p.vy[0] > 0);  // pushed up by the end
  REQUIRE(e.boundary > 0);
  CHECK_THAT(e.boundary + e.initial, WithinRel(e.kinetic + e.strain, 1e-3));
  CHECK(std::abs(e.residual()) <= 1e-3 * e.boundary);
}

// A servo-held segment on one disk pressed against a fixed wall reaches its target: K_n u_n per wall in
// equilibrium, F = sigma (hi - lo) H thickness, so u_n = sigma (hi - lo) H / K_n on each side.
TEST_CASE("segment: a servo-held segment reaches its target stress over its own length", "[wall][segment][servo]") {
  SegmentWorld world = segment_scene(0.5, 0.75);
  world.settings().local_damping = 0.7;
  world.add_wall({2 * radius, 0}, {-1, 0});  // fixed, facing the segment
  world.add_disk(radius, 0.6 * height, radius, density);
  auto& servo = world.walls()[2].servo;
  const double sigma = 2e5;
  servo.active = true;
  servo.target_stress = sigma;
  servo.max_speed = 0.01 * radius / world.time_step();
  for (int k = 0; k < 20000; ++k) world.step();
  const double force = sigma * 0.25 * height, u = force / kn();
  CHECK_THAT(world.wall_stress(2), WithinRel(sigma, 1e-6));
  CHECK_THAT(world.walls()[2].point.x(), WithinAbs(2 * u, 1e-3 * u));
  CHECK_THAT(world.particles().x[0], WithinAbs(radius + u, 1e-3 * u));
}
