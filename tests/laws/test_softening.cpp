// The softening bonds (softening.hpp, docs/laws/softening.md): the bilinear envelope, secant unloading
// and reloading, in tension, shear and rolling, and a bond pulled to failure dissipating exactly its
// fracture energy, in every composition a softening part joins.
#include <catch2/catch.hpp>
#include <cmath>
#include <tuple>
#include <type_traits>

#include "law_test_support.hpp"

using namespace microcontact;
using Catch::Matchers::WithinAbs;
using Catch::Matchers::WithinRel;

namespace {

constexpr double kn = 6.2e8, ks = 6.2e8, rnb = 1e4, rtb = 1e4;
constexpr double gf = 0.5;                          // J: w_f = 2 G_f / R = 1e-4 m, about 6 w_0
constexpr double w0 = rnb / kn, wf = 2 * gf / rnb;  // m
constexpr double s0 = rtb / ks, sf = 2 * gf / rtb;  // m
constexpr double width = 4e-4;                      // m: B, the default
constexpr double kr = kn * width * width / 12;      // N m / rad: Eq. 4
constexpr double sqrt3 = 1.7320508075688772935;

/// Eq. 11's strength M_p and the roller's limit M_r (Eq. 8) at the normal force fn, N m; the rotations
/// theta_p = M_p / K_r and theta_f = M_r / K_r + 2 G_f^r / (M_p - M_r) of the rolling envelope, rad.
struct RollingEnvelope {
  double mp, mr, tp, tf;
  explicit RollingEnvelope(double fn, double g = gf)
      : mp(width / 6 * (sqrt3 * rnb + fn)),
        mr(width / 6 * std::max(fn, 0.0)),
        tp(mp / kr),
        tf(mr / kr + 2 * g / (mp - mr)) {}
  double at(double a) const { return a <= tp ? kr * a : mr + (mp - mr) * std::max(tf - a, 0.0) / (tf - tp); }
};

Parameters<double> softening_parameters() {
  Parameters<double> p;
  p.set(parameters::kn, kn).set(parameters::ks, ks).set(parameters::rtb, rtb);
  p.set(parameters::gf_n, gf).set(parameters::gf_s, gf).set(parameters::gf_r, gf);
  return p;
}

/// The bilinear envelope: elastic to the peak, then linear to zero at the end.
double envelope(double a, double strength, double peak, double end) {
  if (a <= peak) return strength * a / peak;
  return a >= end ? 0.0 : strength * (end - a) / (end - peak);
}

/// The energy dissipated once the largest displacement is `a`: the envelope's area to a, less the
/// secant's triangle that unloading gives back.
double dissipated(double a, double strength, double peak, double end) {
  if (a <= peak) return 0.0;
  const double f = envelope(a, strength, peak, end);
  const double area = 0.5 * strength * peak + 0.5 * (strength + f) * (a - peak);
  return area - 0.5 * f * a;
}

Parameters<double> p_with(const ParameterDeclaration& d, double value = -1) {
  Parameters<double> p;
  p.set(d, value);
  return p;
}

template <class Law>
void close_energy(const law_test::DrivenContact<Law>& c) {
  CHECK_THAT(c.work + c.ledger.exchange - c.law.stored_energy(c.state) - c.ledger.total(),
             WithinAbs(0.0, 1e-12 * c.gross_work + 1e-300));
}

/// Moves to `target` in steps of `step`, from the current point (each slot on its own).
template <class Law>
void move(law_test::DrivenContact<Law>& c, const law_test::PathPoint<double>& target, int steps) {
  c.move_linearly(target, steps);
  close_energy(c);
}

template <class... L>
using Tuple = std::tuple<L...>;

/// Every composition with a softening normal part, or with a softening tangential part.
template <class Law>
inline constexpr bool softens_normal = std::is_same_v<typename Law::NormalPart, SofteningNormal<double>>;
template <class Law>
inline constexpr bool softens_shear = std::is_same_v<typename Law::TangentialPart, SofteningTangential<double>>;

template <class Law>
inline constexpr bool softens_rolling = std::is_same_v<typename Law::RollingPart, SofteningRolling<double>>;

template <class... Laws>
auto softening_laws(std::tuple<Laws...>)
    -> decltype(std::tuple_cat(std::conditional_t<softens_normal<Laws> || softens_shear<Laws> || softens_rolling<Laws>,
                                                  std::tuple<Laws>, std::tuple<>>{}...));
using SofteningCompositions = decltype(softening_laws(law_test::AllCompositions<double>{}));
static_assert(std::tuple_size_v<SofteningCompositions> > 0);

}  // namespace

TEST_CASE("Softening normal bond: the bilinear envelope, secant unloading and reloading", "[softening][eq1]") {
  using Law = ContactLaw<double, SofteningNormal, CoulombTangential>;
  law_test::DrivenContact<Law> c(softening_parameters());
  c.step.rnb = rnb;
  const double mid = 0.5 * (w0 + wf);
  move(c, {-w0, 0, 0}, 100);  // elastic to the peak: F_n = -R_nb
  CHECK_THAT(c.last.fn, WithinRel(-rnb, 1e-12));
  CHECK(c.ledger.bond_total() == 0.0);
  move(c, {-mid, 0, 0}, 200);  // half way down the softening branch
  CHECK_THAT(c.last.fn, WithinRel(-envelope(mid, rnb, w0, wf), 1e-12));
  CHECK_THAT(c.ledger.bond[std::size_t(Failure::tension)], WithinRel(dissipated(mid, rnb, w0, wf), 1e-9));
  const double damaged = c.ledger.bond_total();
  move(c, {-0.25 * mid, 0, 0}, 100);  // unloading along the secant to the origin
  CHECK_THAT(c.last.fn, WithinRel(-0.25 * envelope(mid, rnb, w0, wf), 1e-12));
  move(c, {2e-6, 0, 0}, 100);  // into compression: K_n, undamaged
  CHECK_THAT(c.last.fn, WithinRel(kn * 2e-6, 1e-12));
  move(c, {-mid, 0, 0}, 200);  // reloading along the same secant: nothing more dissipated
  // but for the trapezoid's error in the two steps that cross u_n = 0, the kink between the secant
  // and K_n: at most K_n du^2 each.
  const double du = (2e-6 + 0.25 * mid) / 100;
  CHECK_THAT(c.ledger.bond_total(), WithinAbs(damaged, 2 * kn * du * du));
  CHECK(Law::bonded(c.state));
  move(c, {-1.5 * wf, 0, 0}, 400);
  CHECK(Law::failure(c.state) == Failure::tension);
  CHECK(c.law.normal_force(c.state) == 0.0);
}

TEST_CASE("Softening tangential bond: the envelope either way, then the Coulomb slider", "[softening][eq2]") {
  using Law = ContactLaw<double, LinearNormal, SofteningTangential>;
  law_test::DrivenContact<Law> c(softening_parameters());
  const double mid = 0.5 * (s0 + sf);
  move(c, {1e-6, -mid, 0}, 300);  // the other sign: the envelope is symmetric
  CHECK_THAT(c.last.fs, WithinRel(-envelope(mid, rtb, s0, sf), 1e-9));
  // The step that crosses s_0 is the trapezoid's only error: at most K_s du^2.
  const double du = mid / 300;
  CHECK_THAT(c.ledger.bond[std::size_t(Failure::shear)], WithinAbs(dissipated(mid, rtb, s0, sf), ks * du * du));
  move(c, {1e-6, 0, 0}, 100);  // secant unloading to the origin
  CHECK_THAT(c.last.fs, WithinAbs(0.0, 1e-9 * rtb));
  move(c, {1e-6, 1.2 * sf, 0}, 600);
  CHECK(Law::failure(c.state) == Failure::shear);
  CHECK(std::abs(c.law.shear_force(c.state)) <= 0.3 * kn * 1e-6 * (1 + 1e-12));  // the slider
}

TEST_CASE("Softening rolling bond: Eq. 11's strength, the envelope to the roller's limit, secant unloading",
          "[softening][eq11]") {
  using Law = ContactLaw<double, BondedNormal, BondedTangential, SofteningRolling>;
  law_test::DrivenContact<Law> c(softening_parameters());
  c.step.rnb = rnb;
  const double un = 2e-6;  // compression: F_n = K_n u_n, so M_r > 0
  move(c, {un, 0, 0}, 10);
  const RollingEnvelope e(kn * un);
  REQUIRE(e.tf > e.tp);
  move(c, {un, 0, e.tp}, 100);  // elastic to Eq. 11's strength, theta_0'
  CHECK_THAT(c.last.m, WithinRel(e.mp, 1e-12));
  CHECK_THAT(c.ledger.bond_total(), WithinAbs(0.0, 1e-12 * e.mp * e.tp));  // landing on theta_p, but for rounding
  const double mid = 0.5 * (e.tp + e.tf);
  move(c, {un, 0, -mid}, 400);  // the other sign, half way down the softening branch
  CHECK_THAT(c.last.m, WithinRel(-e.at(mid), 1e-12));
  // The dissipation: the envelope's area to mid less the secant triangle unloading gives back, but
  // for the trapezoid's error in the step that crosses theta_p: at most K_r dtheta^2.
  const double area = 0.5 * e.mp * e.tp + 0.5 * (e.mp + e.at(mid)) * (mid - e.tp);
  const double dtheta = (mid + e.tp) / 400;
  CHECK_THAT(c.ledger.bond[std::size_t(Failure::rolling)],
             WithinAbs(area - 0.5 * e.at(mid) * mid, kr * dtheta * dtheta));
  const double damaged = c.ledger.bond_total();
  move(c, {un, 0, 0.25 * mid}, 100);  // unloading and reloading along the secant: nothing dissipated
  CHECK_THAT(c.last.m, WithinRel(0.25 * e.at(mid), 1e-12));
  CHECK_THAT(c.ledger.bond_total(), WithinAbs(damaged, 1e-12 * damaged));
  move(c, {un, 0, 1.2 * e.tf}, 400);
  CHECK(Law::failure(c.state) == Failure::rolling);
  CHECK_THAT(std::abs(c.last.m), WithinRel(e.mr, 1e-12));  // the roller at its limit (Eq. 8)
}

TEMPLATE_LIST_TEST_CASE("Softening: a bond pulled to failure dissipates exactly its fracture energy",
                        "[softening][energy]", SofteningCompositions) {
  using Law = TestType;
  // The steps land on the peak and on the end of the envelope, where the trapezoid is exact.
  if constexpr (softens_normal<Law>) {
    law_test::DrivenContact<Law> c(softening_parameters());
    c.step.rnb = rnb;
    move(c, {-w0, 0, 0}, 50);
    move(c, {-wf, 0, 0}, 500);
    move(c, {-1.1 * wf, 0, 0}, 10);
    CHECK(Law::failure(c.state) == Failure::tension);
    CHECK_THAT(c.ledger.bond[std::size_t(Failure::tension)], WithinRel(gf, 1e-9));
    CHECK(c.law.stored_energy(c.state) == 0.0);
  }
  if constexpr (softens_shear<Law>) {
    law_test::DrivenContact<Law> c(softening_parameters());
    c.step.rnb = 10 * rnb;  // the normal and rolling bonds hold while the shear bond softens
    move(c, {0, s0, 0}, 50);
    move(c, {0, sf, 0}, 500);
    move(c, {0, 1.1 * sf, 0}, 10);
    CHECK(Law::failure(c.state) == Failure::shear);
    CHECK_THAT(c.ledger.bond[std::size_t(Failure::shear)], WithinRel(gf, 1e-9));
  }
  if constexpr (softens_rolling<Law>) {
    // At F_n = 0 the roller holds nothing (M_r = 0): the whole G_f^r is the bond's. In compression the
    // bond takes G_f^r beyond the roller's M_r (theta_f - M_r / K_r) = 2 G_f^r M_r / (M_p - M_r).
    for (const double un : {0.0, 2e-6}) {
      law_test::DrivenContact<Law> c(softening_parameters());
      c.step.rnb = rnb;  // no tension, no shear: the normal and shear bonds hold
      move(c, {un, 0, 0}, 10);
      const double fn = kn * un;  // the spring's (every bundled normal part is K_n u_n in compression)
      const double mp = width / 6 * (sqrt3 * c.step.rnb + fn), mr = width / 6 * std::max(fn, 0.0);
      const double tp = mp / kr, tf = mr / kr + 2 * gf / (mp - mr);
      REQUIRE(tf > tp);
      const double before = c.ledger.bond_total();
      move(c, {un, 0, tp}, 50);
      move(c, {un, 0, tf}, 500);
      move(c, {un, 0, 1.1 * tf}, 10);
      CHECK(Law::failure(c.state) == Failure::rolling);
      CHECK_THAT(c.ledger.bond[std::size_t(Failure::rolling)] - before, WithinRel(gf * (1 + 2 * mr / (mp - mr)), 1e-9));
    }
  }
}

TEST_CASE("Softening: at or below the elastic energy of the peak, G_f gives the brittle bond", "[softening]") {
  Parameters<double> p = softening_parameters();
  p.set(parameters::gf_n, 0.5 * rnb * w0 * 0.9);  // w_f < w_0: no softening branch
  law_test::DrivenContact<ContactLaw<double, SofteningNormal, CoulombTangential>> soft(p);
  law_test::DrivenContact<ContactLaw<double, BondedNormal, CoulombTangential>> brittle(p);
  soft.step.rnb = brittle.step.rnb = rnb;
  for (int k = 1; k <= 120; ++k) {
    soft.move_to({-k * w0 / 100, 0, 0});
    brittle.move_to({-k * w0 / 100, 0, 0});
    CHECK(soft.last.fn == brittle.last.fn);
    CHECK(soft.last.broke == brittle.last.broke);
  }
  CHECK(ContactLaw<double, BondedNormal, CoulombTangential>::failure(brittle.state) == Failure::tension);
  // The energies differ only in how the break step is booked: the brittle bond releases the trial's
  // stored energy, the softening one closes the trapezoid exactly.
  close_energy(soft);
}

TEST_CASE("Softening: below the elastic energy of its strength, G_f^r gives Eq. 11's brittle bond",
          "[softening][eq11]") {
  Parameters<double> p = softening_parameters();
  const RollingEnvelope brittle_envelope(0.0, 1.0);
  const double bond = brittle_envelope.mp - brittle_envelope.mr;
  p.set(parameters::gf_r, 0.9 * bond * bond / (2 * kr));  // theta_f < theta_p: no softening branch
  law_test::DrivenContact<ContactLaw<double, BondedNormal, BondedTangential, SofteningRolling>> soft(p);
  law_test::DrivenContact<ContactLaw<double, BondedNormal, BondedTangential, SimplifiedRolling>> brittle(p);
  soft.step.rnb = brittle.step.rnb = rnb;
  for (int k = 1; k <= 120; ++k) {  // steps of 1/97 theta_p: none lands on the strength itself
    soft.move_to({0, 0, k * brittle_envelope.tp / 97});
    brittle.move_to({0, 0, k * brittle_envelope.tp / 97});
    // The same moment but for rounding: Eq. 11's spring is incremental, the softening one K_r theta.
    CHECK_THAT(soft.last.m, WithinAbs(brittle.last.m, 1e-12 * brittle_envelope.mp));
    CHECK(soft.last.broke == brittle.last.broke);
  }
  CHECK(ContactLaw<double, BondedNormal, BondedTangential, SimplifiedRolling>::failure(brittle.state) ==
        Failure::rolling);
  close_energy(soft);
}

TEST_CASE("Softening: G_f is declared by the parts and checked", "[softening][parameters]") {
  CHECK(SofteningNormal<double>::reads.contains(parameters::gf_n));
  CHECK(SofteningTangential<double>::reads.contains(parameters::gf_s));
  CHECK(SofteningRolling<double>::reads.contains(parameters::gf_r));
  CHECK_THROWS_WITH((ContactLaw<double, LinearNormal, CoulombTangential, SofteningRolling>(p_with(parameters::gf_r))),
                    "invalid parameter 'gf_r' = -1: must be finite and > 0");
  Parameters<double> p;
  p.set(parameters::gf_n, -1);
  CHECK_THROWS_WITH((ContactLaw<double, SofteningNormal, CoulombTangential>(p)),
                    "invalid parameter 'gf_n' = -1: must be finite and > 0");
  CHECK_NOTHROW((ContactLaw<double, BondedNormal, CoulombTangential>(p)));  // not read there
}
