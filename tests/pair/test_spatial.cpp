// 3D scenes of the pair host (docs/stability.md, 3D scenes): a sphere rolling, twisting and rocking on a plane
// against closed forms, the energy budget of an oblique impact, and bonded spheres at 0.9 of
// spatial::critical_time_step over long runs.
#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <vector>

#include "pair_scenes.hpp"
#include "sphere_scenes.hpp"

using namespace stability;

namespace {

/// Max |E - E_0| / E_0 over an oblique impact, from touching until the sphere has left the plane; its ledger.
template <class Scene>
double impact_energy_error(const Scene& scene, double fraction, microcontact::spatial::EnergyLedger<double>& ledger) {
  auto s = scene.stepper(fraction * scene.helper_step());
  const double e0 = s.total_energy();
  double worst = 0.0;
  bool touched = false;
  for (long n = 0; n < 100000; ++n) {
    s.step();
    worst = std::max(worst, std::abs(s.total_energy() - e0) / e0);
    if (s.overlap() > 0.0) {
      touched = true;
    } else if (touched) {
      break;
    }
  }
  CHECK(touched);
  CHECK(s.overlap() <= 0.0);
  ledger = s.ledger();
  return worst;
}

}  // namespace

TEST_CASE(
    "3D pair: an oblique spinning impact on a plane with every dashpot keeps kinetic + stored + ledger "
    "within (omega dt)^2 / 3 undamped and 2 zeta omega dt more damped",
    "[spatial]") {
  for (double zeta : {0.0, 0.1, 0.3}) {
    const ObliqueImpact<double> scene(zeta);
    std::vector<double> errors;
    for (double fraction : {0.2, 0.1, 0.05}) {
      const double h = fraction * scene.helper_step() * scene.normal_frequency();
      microcontact::spatial::EnergyLedger<double> ledger;
      errors.push_back(impact_energy_error(scene, fraction, ledger));
      INFO("zeta " << zeta << ", dt / spatial::critical_time_step = " << fraction << ", omega dt = " << h);
      // Kick-drift-kick conserves KE + stored + dt^2 |F|^2 / (8 m) + dt^2 |tau|^2 / (8 I) for linear springs: at
      // the peak normal force sqrt(K_n m) v the extra term is (omega dt)^2 / 4 of E_0; the overlap's jump at first
      // contact adds less. A dashpot sees the mid-step velocity, half a step behind its spring: first order.
      CHECK(errors.back() <= h * h / 3.0 + 2.0 * zeta * h);
      // It slid, rolled and twisted plastically, and the dashpots worked.
      CHECK(ledger.slip > 0.0);
      CHECK(ledger.rolling > 0.0);
      CHECK(ledger.twisting > 0.0);
      if (zeta > 0.0) CHECK(ledger.damping > 0.0);
    }
    const double order = std::log2(errors[1] / errors[2]);
    INFO("zeta " << zeta << ", order " << order);
    CHECK(order > (zeta > 0.0 ? 0.7 : 1.5));
    CHECK(order < (zeta > 0.0 ? 1.5 : 2.5));
  }
}

TEST_CASE(
    "3D pair: a sphere rolling on a plane stops after the rotation E_0 / (F_n R_b / 4), in the time "
    "(I + m a^2) omega_0 / (F_n R_b / 4), its energy booked as rolling dissipation",
    "[spatial]") {
  const RollingSphere<double> scene;
  const double fast_mode = std::sqrt(3.5 * scene.params[microcontact::parameters::ks] / scene.mass());
  for (double fraction : {0.5, 0.2}) {
    const double dt = fraction * scene.helper_step();
    auto s = scene.stepper(dt);
    const double e0 = s.total_energy(), kinetic = s.kinetic_energy(), x0 = s.a().position.x();
    double energy_error = 0.0;
    const auto rolling = [&](const auto& st) {
      energy_error = std::max(energy_error, std::abs(st.total_energy() - e0) / kinetic);
      return st.a().spin.y();
    };
    const double stop = first_zero(s, rolling, long(2.0 * scene.stopping_time() / dt));
    const double rotation = (s.a().position.x() - x0) / scene.arm();
    INFO("dt / spatial::critical_time_step = " << fraction);
    // The first half-kick runs before the rolling spring reaches its limit (in the first step: omega_0 dt is far
    // above F_n / (K_n R_b)): omega_0 dt / 2 of rotation more, dt / t_stop of theta = omega_0 t_stop / 2. Past it
    // the deceleration is constant, which leapfrog integrates exactly.
    CHECK(std::abs(rotation / scene.stopping_rotation() - 1.0) <= 1.5 * dt / scene.stopping_time());
    // The moment's onset also rings the slip mode (omega_f^2 = 3.5 K_s / m); its ripple in the spin moves the
    // stop by at most (5/2) / omega_f.
    CHECK(std::abs(stop - scene.stopping_time()) <= dt + 2.5 / fast_mode);
    CHECK(s.ledger().slip == 0.0);  // friction held: |F_s| <= 10/7 M_r / a < mu F_n
    CHECK(std::abs(s.ledger().rolling / kinetic - 1.0) <= 1e-6);
    CHECK(energy_error <= 1e-9);  // kinetic + potential + stored + ledger
  }
}

TEST_CASE("3D pair: a sphere spinning about the normal on a plane stops at t = I omega_0 / ((2/3) mu F_n R_b)",
          "[spatial]") {
  const TwistingSphere<double> scene;
  for (double fraction : {0.5, 0.2}) {
    const double dt = fraction * scene.helper_step();
    auto s = scene.stepper(dt);
    const double e0 = s.total_energy(), kinetic = s.kinetic_energy();
    double energy_error = 0.0;
    const auto spin = [&](const auto& st) {
      energy_error = std::max(energy_error, std::abs(st.total_energy() - e0) / kinetic);
      return st.a().spin.z();
    };
    const double stop = first_zero(s, spin, long(2.0 * scene.stopping_time() / dt));
    INFO("dt / spatial::critical_time_step = " << fraction);
    // The first half-kick spins freely (the twist spring reaches its limit in the first step); then the moment is
    // constant, integrated exactly, and the zero interpolated exactly: the stop is late by dt / 2.
    CHECK(std::abs(stop - scene.stopping_time()) <= dt);
    CHECK(s.ledger().slip == 0.0);
    CHECK(s.ledger().rolling == 0.0);
    CHECK(std::abs(s.ledger().twisting / kinetic - 1.0) <= 1e-6);
    CHECK(energy_error <= 1e-9);
  }
}

TEST_CASE(
    "3D pair: a sphere bonded to a plane rocks at sqrt(K_r / I), K_r = K_n R_b^2 / 4, at leapfrog's "
    "2 asin(Omega dt / 2) / dt",
    "[spatial]") {
  const RockingSphere<double> scene;
  constexpr int periods = 100;
  for (double fraction : {0.9, 0.5, 0.1}) {
    const double dt = fraction * scene.helper_step(), h = scene.frequency() * dt;
    const double measured = scene.measured_frequency(dt, periods);
    INFO("dt / spatial::critical_time_step = " << fraction << ", Omega dt = " << h);
    // Leapfrog samples a sine of frequency Omega_h exactly; the linear interpolation of each zero crossing
    // misplaces it by at most (Omega dt)^3 / 60 rad, two of them over 2 pi N.
    CHECK(std::abs(measured / scene.leapfrog_frequency(dt) - 1.0) <= h * h * h / (40.0 * pi * periods) + 1e-10);
    // Omega_h / Omega - 1 = (Omega dt)^2 / 24 + O((Omega dt)^4).
    CHECK(std::abs(measured / scene.frequency() - 1.0) <= h * h / 20.0);
  }
}

namespace {

/// Bonded sphere pairs: equal and 0.3 radius ratio, disc radius half and all of the smaller radius.
std::vector<BondedSpheres<double>> bonded_spheres() {
  std::vector<BondedSpheres<double>> scenes;
  for (double radius_ratio : {1.0, 0.3})
    for (double disc : {0.5, 1.0}) {
      BondedSpheres<double> s;
      s.radius_b = s.radius_a * radius_ratio;
      s.params.set(microcontact::parameters::bond_radius, disc * s.radius_b);
      scenes.push_back(s);
    }
  return scenes;
}

/// Velocity Verlet keeps a linear system's energy within 1 / (1 - q^2) of its start, q = omega_max dt / 2; the
/// helper's step is never above 2 / omega_max, so q <= 0.9.
void check_bounded(long steps) {
  for (const auto& scene : bonded_spheres()) {
    INFO("r_b / r_a " << scene.radius_b / scene.radius_a << ", R_b / r_b "
                      << scene.params[microcontact::parameters::bond_radius] / scene.radius_b << ", steps " << steps);
    CHECK(stays_bounded(scene.stepper(0.9 * scene.helper_step()), steps, 1.0 / (1.0 - 0.81) + 1e-9));
  }
}

}  // namespace

TEST_CASE("3D pair: bonded spheres at 0.9 of spatial::critical_time_step stay within Verlet's bound over 1e6 steps",
          "[spatial][time_step]") {
  check_bounded(1000000);
}

TEST_CASE("3D pair: bonded spheres at 0.9 of spatial::critical_time_step stay within Verlet's bound over 1e7 steps",
          "[spatial][time_step][long]") {
  check_bounded(10000000);
}
