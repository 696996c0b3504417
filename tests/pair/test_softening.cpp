// A softening bond's negative tangent (docs/laws/softening.md, "Validity and numerical stability"): two disks
// flung apart (or counter-rotated) through the softening branch by velocity Verlet at fractions of the
// contact's critical time step.
// Where G_f >= R_nb^2 / K_n the slope is at most K_n and the critical step resolves it; below, the bond snaps
// within a few steps, like the brittle one. Either way the energy closes and nothing blows up.
#include <catch2/catch.hpp>
#include <cmath>
#include <utility>

#include "microcontact/microcontact.hpp"
#include "pair_stepper.hpp"

namespace mc = microcontact;

namespace {

using Law = mc::ContactLaw<double, mc::SofteningNormal, mc::BondedTangential, mc::SimplifiedRolling>;
using RollingLaw = mc::ContactLaw<double, mc::BondedNormal, mc::BondedTangential, mc::SofteningRolling>;
constexpr double radius = 5e-4, density = 2650, rnb = 10410, kn = 6.2e8, width = 4e-4;
constexpr double peak_energy = rnb * rnb / (2 * kn);  // J: the elastic energy at the strength
// The rolling bond's at F_n = 0: M_p^2 / (2 K_r), M_p = sqrt(3) R_nb B / 6, K_r = K_n B^2 / 12.
constexpr double rolling_peak_energy = 3 * rnb * rnb * width * width / 36 / (2 * kn * width * width / 12);

struct Outcome {
  double fracture = 0;       ///< the ledger's entry of the mode, J
  double energy_error = 0;   ///< |total - initial| / initial
  long steps_softening = 0;  ///< steps in which the bond, still intact, booked damage
  bool broke = false;
};

/// Two touching disks bonded at rest, then given a kinetic energy of 2 G_f that drives the bond of `mode`
/// through its softening branch: flung apart (tension, G_f^n) or counter-rotated (rolling, G_f^r: pure
/// rolling, no shear, F_n = 0).
template <class L>
Outcome fling(double gf, double fraction, mc::Failure mode) {
  mc::Parameters<double> p;
  p.set(mode == mc::Failure::rolling ? mc::parameters::gf_r : mc::parameters::gf_n, gf);
  const L law(p);
  mc::Disk<double> a, b;
  a.radius = b.radius = radius;
  a.mass = b.mass = density * M_PI * radius * radius;
  a.position = {-radius, 0};
  b.position = {radius, 0};
  if (mode == mc::Failure::rolling) {
    const double spin = std::sqrt(2 * gf / (0.5 * a.mass * radius * radius));  // I spin^2 = 2 G_f
    a.spin = spin;
    b.spin = -spin;
  } else {
    const double speed = 2 * std::sqrt(2 * gf / a.mass);
    a.velocity = {-0.5 * speed, 0};
    b.velocity = {0.5 * speed, 0};
  }
  const double dt = fraction * mc::critical_time_step(mc::Body<double>::disk(a.mass, radius),
                                                      mc::Body<double>::disk(b.mass, radius), law);
  stability::PairStepper<L> s(law, a, b, dt, rnb, true);
  const double initial = s.total_energy();
  Outcome out;
  for (long k = 0; k < 1000000 && !out.broke; ++k) {
    const double booked = s.ledger().bond[std::size_t(mode)];
    s.step();
    out.broke = !L::bonded(s.state());
    out.steps_softening += s.ledger().bond[std::size_t(mode)] > booked && !out.broke;
    out.energy_error = std::max(out.energy_error, std::abs(s.total_energy() - initial) / initial);
  }
  CHECK(L::failure(s.state()) == mode);
  out.fracture = s.ledger().bond[std::size_t(mode)];
  return out;
}

/// Resolved: the branch takes steps, the energy closes, and G_f is booked ever closer as the step shrinks;
/// returns the relative errors of G_f at 0.2 and 0.05 of the critical step.
template <class L>
std::pair<double, double> check_resolved(double gf, mc::Failure mode) {
  CAPTURE(gf);
  const Outcome coarse = fling<L>(gf, 0.2, mode), fine = fling<L>(gf, 0.05, mode), finest = fling<L>(gf, 0.02, mode);
  for (const Outcome& o : {coarse, fine, finest}) {
    CHECK(o.broke);
    CHECK(o.steps_softening >= 3);  // the branch takes steps, not a snap
    CHECK(o.energy_error < 5e-3);
  }
  const auto error = [gf](const Outcome& o) { return std::abs(o.fracture / gf - 1); };
  CHECK(error(finest) < error(coarse));
  CHECK(error(finest) < 1e-3);
  return {error(coarse), error(fine)};
}

}  // namespace

TEST_CASE("Softening, resolved: G_f >= R_nb^2/K_n breaks with G_f dissipated, to second order in the step",
          "[stability][softening]") {
  // Flung apart with a kinetic energy of 2 G_f, the bond crosses its softening branch in a few dozen steps
  // at 0.2 of the critical step: the steps straddling w_0 and w_f are the trapezoid's error, O(dt^2).
  for (double gf : {2 * peak_energy, 10 * peak_energy, 100 * peak_energy})
    check_resolved<Law>(gf, mc::Failure::tension);
}

TEST_CASE("Softening, resolved in rolling: G_f^r >= M_p^2/K_r breaks with G_f^r dissipated within 1e-3",
          "[stability][softening][eq11]") {
  // Counter-rotated, the bond books G_f^r within 6e-4 already at 0.2 of the critical step; the error then
  // depends on where the break step lands more than on the step's order.
  for (double gf : {2 * rolling_peak_energy, 10 * rolling_peak_energy, 100 * rolling_peak_energy}) {
    const auto [coarse, fine] = check_resolved<RollingLaw>(gf, mc::Failure::rolling);
    CHECK(coarse < 1e-3);
    CHECK(fine < 1e-3);
  }
}

TEST_CASE("Softening, too steep: G_f just above the peak's energy snaps, and the energy still closes",
          "[stability][softening]") {
  const Outcome o = fling<Law>(1.05 * peak_energy, 0.2, mc::Failure::tension);  // slope about 20 K_n
  CHECK(o.broke);
  CHECK(o.steps_softening <= 3);
  CHECK(o.energy_error < 1e-2);
  CHECK(o.fracture <= 1.05 * peak_energy * 1.5);  // never more than the trapezoid's one-step error
}
