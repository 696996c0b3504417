#include <catch2/catch.hpp>
#include <cmath>

#include "dem2d/dem2d.hpp"

using namespace microcontact;
using Catch::Matchers::WithinAbs;
using Catch::Matchers::WithinRel;

TEST_CASE("Elastic normal impact of two disks: restitution 1, contact time pi sqrt(m*/K_n)", "[impact][eq1]") {
  Parameters<double> p;
  p.mu = 0;
  dem2d::Settings<double> s;
  s.local_damping = 0;
  dem2d::World<FrictionalContactd, dem2d::FrictionlessWall<double>, EnergyLedger<double>> world{
      FrictionalContactd(p), dem2d::FrictionlessWall<double>(p), s};
  const double r = 1e-3, rho = 2650, v = 0.1;
  world.add_disk(0, 0, r, rho);
  world.add_disk(2 * r + 1e-5, 0, r, rho);
  world.particles().vx[0] = v;
  world.particles().vx[1] = -v;
  const double m = world.particles().mass[0];
  const double contact_time = M_PI * std::sqrt(0.5 * m / p.kn);
  bool touching = false;
  double start = 0, end = 0;
  for (int k = 0; k < 200000 && !(touching && world.particles().fx[0] == 0); ++k) {
    world.step();
    if (!touching && world.particles().fx[0] != 0) touching = true, start = world.time();
    if (touching && world.particles().fx[0] == 0) end = world.time();
  }
  const double dt = world.time_step();
  CHECK_THAT(world.particles().vx[0], WithinRel(-v, 1e-2));
  CHECK_THAT(end - start, WithinAbs(contact_time, 2 * dt));
  const auto e = world.energy();
  CHECK_THAT(e.residual(), WithinAbs(0, 1e-3 * e.initial));
}
