// The part contract (docs/laws/parts.md): a Hertz normal part written from the page alone, the
// rolling spring, Eq. 9 and the dashpot following its stiffness; mirror(), name(), memcpy of State.
#include <catch2/catch.hpp>
#include <cmath>
#include <cstring>
#include <random>
#include <tuple>

#include "hertz_normal.hpp"
#include "law_test_support.hpp"

using namespace microcontact;
using Catch::Matchers::WithinAbs;
using Catch::Matchers::WithinRel;
using law_test::HertzNormal;

namespace {
constexpr double kh = 2e11;     // N/m^(3/2): F_n = 2e11 (1e-5)^1.5 = 6325 N at u_n = 10 um (law_test::kh)
constexpr double width = 4e-4;  // B, m

Parameters<double> hertz_parameters() {
  Parameters<double> p;
  p.set(law_test::kh, kh);  // the part's own parameter
  p.set(parameters::zeta_n, 0.2);
  p.set(parameters::zeta_s, 0.1);
  return p;
}

double hertz_stiffness(double overlap) { return 1.5 * kh * std::sqrt(overlap); }

template <template <class> class R, template <class> class D>
using Hertz = ContactLaw<double, HertzNormal, CoulombTangential, R, D>;
using HertzCompositions =
    std::tuple<Hertz<NoRolling, NoDamping>, Hertz<PlasticRolling, NoDamping>, Hertz<SimplifiedRolling, NoDamping>,
               Hertz<NonlinearRolling, NoDamping>, Hertz<NoRolling, ViscousDamping>,
               Hertz<PlasticRolling, ViscousDamping>, Hertz<SimplifiedRolling, ViscousDamping>,
               Hertz<NonlinearRolling, ViscousDamping>,
               ContactLaw<double, HertzNormal, BondedTangential, NonlinearRolling, ViscousDamping>>;
}  // namespace

TEMPLATE_LIST_TEST_CASE(
    "Parts: a Hertz normal part written from the contract composes with every rolling and damping part", "[parts]",
    HertzCompositions) {
  law_test::DrivenContact<TestType> c(hertz_parameters());
  for (double overlap : {2e-6, 1e-5, 0.0, -1e-6, 4e-6}) {
    c.move_linearly({overlap, c.at.shear + 1e-7, c.at.rotation + 1e-4}, 20);
    const double expected = overlap > 0 ? kh * std::pow(overlap, 1.5) : 0.0;
    CHECK_THAT(c.law.normal_force(c.state), WithinRel(expected, 1e-14));
    CHECK_THAT(c.law.normal_stiffness(c.state), WithinRel(overlap > 0 ? hertz_stiffness(overlap) : 0.0, 1e-14));
    CHECK(std::isfinite(c.law.stored_energy(c.state)));
    CHECK(c.last.fn >= 0.0);
  }
  CHECK(TestType::name().rfind("normal=hertz ", 0) == 0);
}

TEST_CASE("Parts: the rolling spring follows the Hertz stiffness (K_r = 3/2 K_h sqrt(u_n) B^2 / 12)", "[parts]") {
  for (double overlap : {1e-6, 4e-6, 1.6e-5}) {
    law_test::DrivenContact<Hertz<PlasticRolling, NoDamping>> c(hertz_parameters(), false);
    c.move_to({overlap, 0, 0});
    const double kr = hertz_stiffness(overlap) * width * width / 12;
    CHECK_THAT(c.law.rolling_stiffness(c.state), WithinRel(kr, 1e-14));
    const double theta = 1e-3 * (kh * std::pow(overlap, 1.5) * width / 6) / kr;  // well inside the roller's limit
    c.move_to({overlap, 0, theta});
    CHECK_THAT(c.last.m, WithinRel(kr * theta, 1e-14));
    // The same rotation at four times the overlap: twice the stiffness (sqrt), twice the moment increment.
    c.move_to({4 * overlap, 0, 2 * theta});
    CHECK_THAT(c.last.m, WithinRel(kr * theta + 2 * kr * theta, 1e-13));
  }
}

TEST_CASE("Parts: the dashpot follows the Hertz stiffness (2 zeta sqrt(m* K_n(u_n)))", "[parts]") {
  for (double overlap : {1e-6, 9e-6}) {
    law_test::DrivenContact<Hertz<NoRolling, ViscousDamping>> c(hertz_parameters(), false);
    c.move_to({overlap * 0.999, 0, 0});
    const Response<double> r = c.move_to({overlap, 1e-9, 0});
    const double vn = overlap * 0.001 / c.step.dt, vs = 1e-9 / c.step.dt;
    const double dashpot_n = 2 * 0.2 * std::sqrt(c.effective_mass * hertz_stiffness(overlap)) * vn;
    const double dashpot_s = 2 * 0.1 * std::sqrt(c.effective_mass * 6.2e8) * vs;
    CHECK_THAT(r.fn - c.law.normal_force(c.state), WithinRel(dashpot_n, 1e-12));
    const double fs_total = std::min(c.law.shear_force(c.state) + dashpot_s, 0.3 * c.law.normal_force(c.state));
    CHECK_THAT(r.fs, WithinRel(fs_total, 1e-12));
  }
}

TEST_CASE("Parts: Eq. 9's theta_0 follows the Hertz stiffness", "[parts][eq9]") {
  using Law = ContactLaw<double, HertzNormal, BondedTangential, NonlinearRolling>;
  const double overlap = 1e-5, strength = 1e4;
  const double fn = kh * std::pow(overlap, 1.5), kn = hertz_stiffness(overlap);
  const double theta0 = 2 * (strength + fn) / (kn * width), m0 = width * (strength + fn) / 6, m0r = fn * width / 6;
  Parameters<double> p = hertz_parameters();
  p.set(parameters::residual, 1e-6);
  law_test::DrivenContact<Law> c(p);
  c.step.rnb = strength;
  c.move_to({overlap, 0, 0});
  c.move_linearly({overlap, 0, 0.5 * theta0}, 10);
  CHECK_THAT(c.last.m, WithinRel(kn * width * width / 12 * 0.5 * theta0, 1e-12));
  c.move_linearly({overlap, 0, 3 * theta0}, 100);
  CHECK_THAT(c.last.m, WithinRel((m0 - m0r) / 9 + m0r, 1e-12));
  CHECK(c.law.bonded(c.state));
}

TEMPLATE_LIST_TEST_CASE(
    "Parts: mirror() then the swapped geometry gives the same loads on each body, for every "
    "composition",
    "[parts][mirror]", law_test::AllCompositions<double>) {
  using V = Vector2<double>;
  const TestType law{};
  typename TestType::State as_ij{}, as_ji{};
  law.install_bond(as_ij);
  law.install_bond(as_ji);
  const StepContext<double> step{1e-7, 1e4};
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> u(-1, 1);
  Disk<double> i, j;
  i.radius = 1e-3, j.radius = 1.2e-3, i.mass = 1e-5, j.mass = 2e-5;
  i.position = V(0, 0);
  j.position = V(2.2e-3 - 5e-6, 0);
  for (int k = 0; k < 400; ++k) {
    // A random drift, slow enough that the contact lives through the whole run.
    i.velocity = V(u(rng), u(rng)) * 0.5, j.velocity = V(u(rng), u(rng)) * 0.5;
    i.spin = 500 * u(rng), j.spin = 500 * u(rng);
    i.position += i.velocity * step.dt, j.position += j.velocity * step.dt;
    if (k == 200) TestType::mirror(as_ji);  // the host swaps the pair half-way
    const auto g_ij = disk_disk(i, j, step.dt);
    const PairLoad<double> a = pair_load(g_ij, law.update(as_ij, g_ij.increment, step));
    if (k < 200) {
      law.update(as_ji, g_ij.increment, step);
      continue;
    }
    const auto g_ji = disk_disk(j, i, step.dt);
    const PairLoad<double> b = pair_load(g_ji, law.update(as_ji, g_ji.increment, step));
    const double scale = 1e-12 * (a.force_i.norm() + 1);
    CHECK_THAT((a.force_i + b.force_i).norm(), WithinAbs(0.0, scale));  // b's body i is j
    CHECK_THAT(a.torque_i - b.torque_j, WithinAbs(0.0, scale * 1e-3));
    CHECK_THAT(a.torque_j - b.torque_i, WithinAbs(0.0, scale * 1e-3));
  }
  CHECK(law.bonded(as_ij) == law.bonded(as_ji));
}

TEST_CASE("Parts: name() joins the parts' names", "[parts]") {
  CHECK(BondedContactd::name() == "normal=bonded tangential=bonded rolling=simplified damping=none");
  CHECK(BondedNonlinearContactd::name() == "normal=bonded tangential=bonded rolling=nonlinear damping=none");
  CHECK(ContactLaw<float, LinearNormal, NoTangential, PlasticRolling, ViscousDamping>::name() ==
        "normal=linear tangential=none rolling=plastic damping=viscous");
}

TEST_CASE("Parts: State can be copied with memcpy under -Wall -Werror", "[parts][state]") {
  // This file is built with -Wall -Wextra -Werror: a -Wclass-memaccess warning would stop the build.
  BondedNonlinearContactd law;
  BondedNonlinearContactd::State s{}, copy{};
  law.install_bond(s);
  law_test::DrivenContact<BondedNonlinearContactd> c;
  c.move_linearly({2e-6, 4e-6, 2e-2}, 50);
  std::memcpy(&copy, &c.state, sizeof copy);
  std::memcpy(&s, &copy, sizeof s);
  CHECK(std::memcmp(&s, &c.state, sizeof s) == 0);
  Increment<double> in;
  in.overlap = 2.1e-6;
  in.d_rotation = 1e-3;
  const Response<double> a = law.update(s, in, c.step), b = law.update(c.state, in, c.step);
  CHECK(a.fn == b.fn);
  CHECK(a.fs == b.fs);
  CHECK(a.m == b.m);
}

TEST_CASE("Parts: a part is chosen by its name (RollingParts), and an unknown name is refused", "[parts]") {
  CHECK(RollingParts::names() == "none|plastic|simplified|nonlinear|softening");
  CHECK(NormalParts::names() == "linear|bonded|softening");
  CHECK(TangentialParts::names() == "none|coulomb|bonded|softening");
  CHECK(DampingParts::names() == "none|viscous");
  CHECK(RollingParts::contains("nonlinear"));
  CHECK_FALSE(RollingParts::contains("Nonlinear"));
  for (const char* name : {"none", "plastic", "simplified", "nonlinear"}) {
    const std::string chosen = RollingParts::visit(name, [](auto part) {
      return ContactLaw<double, BondedNormal, BondedTangential, decltype(part)::template part>::name();
    });
    CHECK(chosen == std::string("normal=bonded tangential=bonded rolling=") + name + " damping=none");
  }
  CHECK_THROWS_WITH(RollingParts::visit("sideways", [](auto) { return 0; }),
                    "'sideways' is not one of none|plastic|simplified|nonlinear|softening");
}
