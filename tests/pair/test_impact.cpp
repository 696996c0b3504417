// Head-on impacts of two disks, and of two spheres or a sphere on a wall (docs/stability.md, 3D scenes), against the
// closed forms of the linear spring-dashpot (docs/performance.md, Two-disk impacts):
// e = exp(-pi zeta / sqrt(1 - zeta^2)), t_c = pi / (omega sqrt(1 - zeta^2)), omega = sqrt(K_n / m*).
#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>

#include "dem2d/dem2d.hpp"
#include "pair_scenes.hpp"

using stability::Impact;

namespace {

struct Errors {
  double restitution = 0.0;
  double contact_time = 0.0;
};

/// Largest relative errors over eight phases of the first contact within a step.
template <class Scene>
Errors impact_errors(const Scene& impact, double fraction) {
  Errors worst;
  for (int k = 0; k < 8; ++k) {
    const auto r = impact.run(fraction * impact.helper_step(), (k + 0.5) / 8.0);
    worst.restitution = std::max(worst.restitution, std::abs(r.restitution / impact.restitution() - 1.0));
    worst.contact_time = std::max(worst.contact_time, std::abs(r.contact_time / impact.contact_time() - 1.0));
  }
  return worst;
}

template <class Scene>
double omega_dt(const Scene& impact, double fraction) {
  return fraction * impact.helper_step() * std::sqrt(impact.kn / impact.effective_mass());
}

}  // namespace

TEST_CASE("Impact, undamped: e = 1 and t_c = pi sqrt(m*/K_n) to second order in omega dt", "[impact]") {
  const Impact<double> impact;
  for (double fraction : {0.02, 0.1, 0.2}) {
    INFO("dt / critical_time_step = " << fraction);
    const double h2 = std::pow(omega_dt(impact, fraction), 2);
    const Errors e = impact_errors(impact, fraction);
    // Verlet's energy error over one contact is O((omega dt)^2); measured about (omega dt)^2 / 10.
    CHECK(e.restitution <= h2 / 4.0);
    CHECK(e.contact_time <= h2 / 4.0);
  }
  // Order of convergence between dt and dt / 2.
  const double order = std::log2(impact_errors(impact, 0.1).restitution / impact_errors(impact, 0.05).restitution);
  CHECK(order > 1.5);
  CHECK(order < 2.5);
}

TEST_CASE("Impact, damped without the no-tension clamp: e = exp(-pi zeta / sqrt(1 - zeta^2)), first order in dt",
          "[impact]") {
  for (double zeta : {0.1, 0.3}) {
    Impact<double> impact;
    impact.zeta = zeta;
    INFO("zeta = " << zeta);
    // The dashpot sees the mid-step velocity, half a step behind the spring: a force error of
    // relative size zeta omega dt, so the damped impact is first order in dt; the factor 2
    // covers the phase of the first contact within a step.
    for (double fraction : {0.02, 0.1}) {
      const double bound = 2.0 * zeta * omega_dt(impact, fraction);
      const Errors e = impact_errors(impact, fraction);
      CHECK(e.restitution <= bound);
      CHECK(e.contact_time <= bound);
    }
    const double order = std::log2(impact_errors(impact, 0.1).restitution / impact_errors(impact, 0.05).restitution);
    CHECK(order > 0.7);
    CHECK(order < 1.5);
  }
}

TEST_CASE("Impact: the reference integrator dem2d and the pair stepper run the same centred-difference scheme",
          "[impact][dem2d]") {
  // Both take the contact increments of step t from the mid-step velocities and apply F(t) in a
  // full kick; started from the same state, the two disks' motions agree to rounding.
  for (double zeta : {0.0, 0.1}) {
    Impact<double> impact;
    impact.zeta = zeta;
    const double dt = 0.1 * impact.helper_step(), phase = 0.3;
    const auto mine = impact.run(dt, phase);

    dem2d::Settings<double> settings;
    settings.local_damping = 0.0;
    settings.time_step = dt;
    dem2d::World<Impact<double>::Law> world(impact.law(), microcontact::FrictionlessContact<double>{}, settings);
    const double gap = phase * impact.speed * dt;
    world.add_disk(-impact.radius - 0.5 * gap, 0.0, impact.radius, impact.density);
    world.add_disk(impact.radius + 0.5 * gap, 0.0, impact.radius, impact.density);
    world.particles().vx[0] = 0.5 * impact.speed;
    world.particles().vx[1] = -0.5 * impact.speed;
    world.run(std::size_t(mine.steps));
    const double e = (world.particles().vx[1] - world.particles().vx[0]) / impact.speed;
    INFO("zeta = " << zeta);
    CHECK_THAT(e, Catch::Matchers::WithinRel(mine.restitution, 1e-9));
  }
}

TEST_CASE("3D impact, undamped: two spheres and a sphere on a wall, e = 1 and t_c = pi sqrt(m*/K_n) to second order",
          "[impact][spatial]") {
  for (bool wall : {false, true}) {
    Impact<double, stability::Spatial> impact;
    impact.wall = wall;
    for (double fraction : {0.02, 0.1, 0.2}) {
      INFO("wall " << wall << ", dt / spatial::critical_time_step = " << fraction);
      // The normal motion is the 2D one (m* = m / 2, or m on the wall): Verlet's O((omega dt)^2). The worst error
      // over the phases of first contact is not monotone enough in dt for a measured order (the step count of the
      // contact is an integer); the bounds at each step carry it.
      const double h2 = std::pow(omega_dt(impact, fraction), 2);
      const Errors e = impact_errors(impact, fraction);
      CHECK(e.restitution <= h2 / 4.0);
      CHECK(e.contact_time <= h2 / 4.0);
    }
  }
}

TEST_CASE("3D impact, damped without the no-tension clamp: e = exp(-pi zeta / sqrt(1 - zeta^2)), first order in dt",
          "[impact][spatial]") {
  for (bool wall : {false, true}) {
    for (double zeta : {0.1, 0.3}) {
      Impact<double, stability::Spatial> impact;
      impact.wall = wall;
      impact.zeta = zeta;
      INFO("wall " << wall << ", zeta = " << zeta);
      // As in 2D: the dashpot sees the mid-step velocity, a force error of relative size zeta omega dt; the
      // factor 2 covers the phase of the first contact (no measured order, as above).
      for (double fraction : {0.02, 0.1}) {
        const double bound = 2.0 * zeta * omega_dt(impact, fraction);
        const Errors e = impact_errors(impact, fraction);
        CHECK(e.restitution <= bound);
        CHECK(e.contact_time <= bound);
      }
    }
  }
}
