// The energy identity: work on the contact + exchange = stored energy + ledger.total(), on random paths of
// every composition; and the null ledger changes nothing (docs/laws/energy.md).
#include <catch2/catch.hpp>
#include <cmath>
#include <limits>
#include <random>
#include <type_traits>

#include "law_test_support.hpp"

using namespace microcontact;
using law_test::DrivenContact;

namespace {
constexpr double kn = 6.2e8, ks = 6.2e8, mu = 0.3, width = 4e-4;
constexpr double kr = kn * width * width / 12;
constexpr int paths = 300;

Parameters<double> damped() {
  Parameters<double> p;
  p.set(parameters::zeta_n, 0.2);
  p.set(parameters::zeta_s, 0.2);
  return p;
}

/// Rounding: a few operations per step and component, each within one epsilon of its magnitude.
template <class C>
double rounding(const C& c, int steps) {
  const double eps = std::numeric_limits<double>::epsilon();
  return 16 * steps * eps * (c.gross_work + c.law.stored_energy(c.state) + c.ledger.total());
}
}  // namespace

TEMPLATE_LIST_TEST_CASE("Energy identity: exact to rounding on random paths with constant F_n and no break",
                        "[energy][random]", law_test::AllCompositions<double>) {
  Parameters<double> p = damped();
  p.set(parameters::rtb, 1e9);
  p.set(parameters::residual, 1e-6);
  std::mt19937_64 rng(1);
  for (int n = 0; n < paths; ++n) {
    DrivenContact<TestType> c(p);
    c.step.rnb = 2e4;  // Eq. 9 softens on these paths, Eq. 11 does not break
    const auto path = law_test::random_path<double>(rng, 3, 100, 1e-5);
    for (const auto& point : path) c.move_to(point);
    REQUIRE(c.law.failure(c.state) == Failure::none);
    CHECK(std::abs(c.work + c.ledger.exchange - c.law.stored_energy(c.state) - c.ledger.total()) <=
          rounding(c, int(path.size())));
  }
}

TEMPLATE_LIST_TEST_CASE("Energy identity: within the step-size bound on random paths with breaks", "[energy][random]",
                        law_test::AllCompositions<double>) {
  using Law = TestType;
  constexpr bool shear = Law::TangentialPart::present, rolls = Law::RollingPart::present;
  // The rolling springs with secant damage (Eq. 9's, the softening one's).
  constexpr bool damaged =
      std::is_base_of_v<detail::DamagedRolling<double, typename Law::RollingPart>, typename Law::RollingPart>;
  Parameters<double> p = damped();
  p.set(parameters::residual, 0.25);  // Eq. 9 breaks at theta_max = 2 theta_0, inside these paths
  p.set(parameters::gf_n, 0.12).set(parameters::gf_s, 0.12);  // the softening bonds at w_f < 2 w_0
  p.set(parameters::gf_r, 0.1);  // the softening rolling bond at theta_f about 1.2 theta_0' (F_n = 0)
  std::mt19937_64 rng(2);
  int breaks = 0;
  for (int n = 0; n < paths; ++n) {
    DrivenContact<Law> c(p);
    // F_n varies: under a damaged Eq. 9 secant a rise of F_n lifts the moment with no work done,
    // which the ledger books as exchange (docs/laws/energy.md).
    const auto path = law_test::random_path<double>(rng, 5, 60);
    // The discretisation of each step (docs/laws/energy.md): the divider's kink (K_n du_n^2), the
    // slider's and roller's limits changing with F_n in a reversing step, Eq. 9's damage growing in
    // a step that crosses theta = 0, and at a break the trial forces against the forces after it.
    double bound = 0;
    for (const auto& point : path) {
      const double dn = std::abs(point.overlap - c.at.overlap), ds = std::abs(point.shear - c.at.shear);
      const double dr = std::abs(point.rotation - c.at.rotation);
      const double fs0 = std::abs(c.law.shear_force(c.state)), m0 = std::abs(c.law.moment(c.state));
      c.move_to(point);
      bound += 0.5 * kn * dn * dn;
      if (shear) bound += 0.5 * mu * kn * dn * ds;
      if (rolls) bound += 0.5 * width / 6 * kn * dn * dr;
      if (damaged) bound += 0.5 * kr * dr * dr;
      if (c.last.broke != Failure::none) {
        ++breaks;
        bound += 0.5 * (kn * std::abs(point.overlap) + std::abs(c.law.normal_force(c.state))) * dn;
        bound += 0.5 * (fs0 + ks * ds + std::abs(c.law.shear_force(c.state))) * ds;
        bound += 0.5 * (m0 + kr * dr + kr * std::abs(point.rotation) + std::abs(c.law.moment(c.state))) * dr;
      }
    }
    CHECK(std::abs(c.work + c.ledger.exchange - c.law.stored_energy(c.state) - c.ledger.total()) <=
          bound + rounding(c, int(path.size())));
  }
  if (Law::has_bond) CHECK(breaks > paths / 4);
}

TEMPLATE_LIST_TEST_CASE("Energy ledger: the null ledger gives bit-identical forces and state",
                        "[energy][ledger][random]", law_test::AllCompositions<double>) {
  std::mt19937_64 rng(3);
  for (int n = 0; n < 50; ++n) {
    DrivenContact<TestType> with(damped());
    DrivenContact<TestType, NullLedger> without(damped());
    for (const auto& point : law_test::random_path<double>(rng, 5, 60)) {
      const Response<double> a = with.move_to(point), b = without.move_to(point);
      CHECK(a.fn == b.fn);
      CHECK(a.fs == b.fs);
      CHECK(a.m == b.m);
      CHECK(a.broke == b.broke);
      CHECK(with.law.normal_force(with.state) == without.law.normal_force(without.state));
      CHECK(with.law.shear_force(with.state) == without.law.shear_force(without.state));
      CHECK(with.law.moment(with.state) == without.law.moment(without.state));
      CHECK(with.law.bonded(with.state) == without.law.bonded(without.state));
      CHECK(with.law.failure(with.state) == without.law.failure(without.state));
    }
  }
}

TEST_CASE("Energy ledger: total() is slip + rolling + damping + the bond tallies, and += adds every tally",
          "[energy][ledger]") {
  EnergyLedger<double> a;
  a.slip = 1;
  a.rolling = 2;
  a.damping = 4;
  a.bond = {1024, 8, 16, 32};  // bond[none] is never a bond energy
  CHECK(a.bond_total() == 56);
  CHECK(a.total() == 63);
  EnergyLedger<double> b = a;
  b += a;
  CHECK(b.slip == 2);
  CHECK(b.rolling == 4);
  CHECK(b.damping == 8);
  CHECK(b.bond[3] == 64);
  CHECK(b.total() == 126);
  static_assert(!NullLedger::enabled && EnergyLedger<float>::enabled);
}

TEMPLATE_LIST_TEST_CASE("Energy identity: holds across install_bond on a contact that already carries loads",
                        "[energy][bond]", law_test::AllCompositions<double>) {
  // The consolidation before bonding: compressed, sheared and rolled past the plastic limit F_n B / 6
  // unbonded, then bonded where it stands. Installing a bond moves nothing: the forces, the moment and
  // the stored energy are those of the moment before, and the identity holds through it.
  using Law = TestType;
  Parameters<double> p = damped();
  p.set(parameters::rtb, 1e9);
  DrivenContact<Law> c(p, false);
  c.step.rnb = 2e4;
  const double overlap = 1e-6;                                  // F_n = 620 N
  const double past_limit = 2 * overlap * kn * width / 6 / kr;  // twice the rotation to F_n B / 6
  c.move_linearly({overlap, 0, 0}, 10);
  c.move_linearly({overlap, 1e-7, past_limit}, 20);
  const double fn = c.law.normal_force(c.state), fs = c.law.shear_force(c.state), m = c.law.moment(c.state);
  const double stored = c.law.stored_energy(c.state);
  if (Law::RollingPart::present) REQUIRE(m == Approx(overlap * kn * width / 6));
  Law::install_bond(c.state);
  CHECK(c.law.normal_force(c.state) == fn);
  CHECK(c.law.shear_force(c.state) == fs);
  CHECK(c.law.moment(c.state) == m);
  CHECK(c.law.stored_energy(c.state) == Approx(stored).epsilon(1e-12));
  // A small unloading step: every spring goes on from where it was, elastically.
  const double d = -1e-9;
  c.move_to({overlap, 1e-7 + d * 1e-3, past_limit + d});
  if (Law::RollingPart::present) CHECK(c.law.moment(c.state) == Approx(m + kr * d).epsilon(1e-9));
  if (Law::TangentialPart::present) CHECK(c.law.shear_force(c.state) == Approx(fs + ks * d * 1e-3).epsilon(1e-9));
  c.move_linearly({overlap, 0.5e-7, 0.5 * past_limit}, 20);
  CHECK(std::abs(c.work + c.ledger.exchange - c.law.stored_energy(c.state) - c.ledger.total()) <= rounding(c, 71));
}

TEST_CASE("Energy ledger: a float law's tallies over 2e7 slip steps keep their total", "[energy][ledger]") {
  // Each step slides 1e-9 m at F_s = mu F_n = 186 N: 1.86e-7 J a step, 3.72 J in all; summed in float
  // the steps fall below the spacing of the total (2.4e-7 at 2 J) and most of them are lost.
  using Law = ContactLaw<float, BondedNormal, BondedTangential, NoRolling>;
  Parameters<float> p;
  p.set(parameters::mu, float(mu));
  Law law(p);
  Law::State s{};
  EnergyLedger<float> ledger;
  const StepContext<float> step{1e-7f, 1e4f};
  Increment<float> in;
  in.overlap = 1e-6f;  // F_n = 620 N
  law.update(s, in, step, ledger);
  in.d_shear = 1e-6f;  // to the Coulomb limit
  law.update(s, in, step, ledger);
  const double before = ledger.slip;
  in.d_shear = 1e-9f;
  constexpr int steps = 20000000;
  for (int k = 0; k < steps; ++k) law.update(s, in, step, ledger);
  const double fs = double(law.shear_force(s));
  CHECK(fs == Approx(mu * double(law.normal_force(s))).epsilon(1e-6));
  // Each step's slip is the float law's own: the trial force less the limit, within float rounding of
  // F_s against K_s ds (eps 186 N / 0.62 N = 3.6e-5).
  CHECK(ledger.slip - before == Approx(steps * fs * double(1e-9f)).epsilon(1e-4));
}
