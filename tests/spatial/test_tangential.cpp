// The vector Coulomb slider: a sphere sliding on a plane, slip dissipation, directions.
#include <catch2/catch.hpp>
#include <cmath>

#include "spatial_test_support.hpp"

using namespace microcontact;
using Catch::Matchers::WithinAbs;
using Catch::Matchers::WithinRel;
using spatial_test::zero;

TEST_CASE(
    "Spatial Coulomb: a sphere sliding on a plane carries mu F_n against the slip and dissipates mu F_n times "
    "the slip length",
    "[spatial][tangential][energy]") {
  const double kn = 6.2e8, ks = 6.2e8, mu = 0.3, dt = 1e-6, radius = 1e-3;
  const spatial::FrictionalContactd law;
  spatial::FrictionalContactd::State state{};
  spatial::EnergyLedger<double> ledger;
  spatial::Plane<double> wall;  // z = 0, normal +z
  spatial::Sphere<double> ball;
  ball.radius = radius;
  ball.mass = 1e-5;
  const double overlap = 1e-6;
  ball.position = {0, 0, radius - overlap};
  const Eigen::Vector3d direction = Eigen::Vector3d(3, -4, 0) / 5;  // an oblique sliding direction
  ball.velocity = 0.02 * direction;
  const int steps = 2000;
  spatial::Response<double> r;
  for (int k = 0; k < steps; ++k) {
    ball.position += ball.velocity * dt;
    r = law.update(state, spatial::sphere_wall(ball, wall, dt).increment, {dt, 0}, ledger);
  }
  CHECK_THAT(r.fn, WithinRel(kn * overlap, 1e-9));  // the overlap as r - (x - p) . n gives it
  const double fn = r.fn, limit = mu * fn;
  CHECK_THAT(r.fs.norm(), WithinRel(limit, 1e-14));
  CHECK_THAT(r.fs.normalized().dot(direction), WithinRel(1.0, 1e-14));  // F_s is on the contact, along the slip
  // Slip = path length less the elastic displacement at which it started to slide.
  const double path = 0.02 * dt * steps, slip = path - limit / ks;
  CHECK_THAT(ledger.slip, WithinRel(limit * slip, 1e-6));  // the first slipping step's average force: one step
  CHECK_THAT(ledger.slip + law.stored_energy(state) - 0.5 * fn * fn / kn,
             WithinRel(limit * path - 0.5 * limit * limit / ks, 1e-6));
  // The force on the ball opposes its motion (pair_load).
  const auto load = spatial::pair_load(spatial::sphere_wall(ball, wall, dt), r);
  CHECK_THAT(load.force_i.dot(direction), WithinRel(-limit, 1e-14));
  CHECK_THAT(load.force_i.z(), WithinRel(fn, 1e-15));  // the wall pushes the ball up
}

TEST_CASE(
    "Spatial Coulomb: slip in a turning direction keeps |F_s| at the limit, unloading is elastic in any direction",
    "[spatial][tangential]") {
  spatial_test::DrivenContact<spatial::FrictionalContactd> c({}, false);
  const double kn = 6.2e8, ks = 6.2e8, mu = 0.3, overlap = 1e-5, limit = mu * kn * overlap, yield = limit / ks;
  const Eigen::Vector3d x = Eigen::Vector3d::UnitX(), y = Eigen::Vector3d::UnitY();
  c.move_to({overlap, 0.5 * yield * x, zero, 0});
  CHECK_THAT(c.last.fs.x(), WithinRel(0.5 * limit, 1e-15));
  c.move_linearly({overlap, 3 * yield * x, zero, 0}, 50);
  CHECK_THAT(c.last.fs.x(), WithinRel(limit, 1e-15));
  c.move_linearly({overlap, 3 * yield * x + 5 * yield * y, zero, 0}, 200);  // slide at right angles
  CHECK_THAT(c.last.fs.norm(), WithinRel(limit, 1e-14));
  CHECK(c.last.fs.y() > 0.99 * limit);  // turned into the new slip direction
  const Eigen::Vector3d before = c.last.fs;
  c.move_to({overlap, c.at.shear - 0.5 * yield * before.normalized(), zero, 0});  // back along the force
  CHECK_THAT((c.last.fs - 0.5 * before).norm(), WithinAbs(0.0, 1e-12 * limit));
  CHECK_THAT(c.work, WithinRel(c.law.stored_energy(c.state) + c.ledger.total(), 1e-12));
}
