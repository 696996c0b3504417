// The energy identity on random 3D paths, in every composition of the bundled parts.
#include <catch2/catch.hpp>
#include <cmath>
#include <random>

#include "spatial_test_support.hpp"

using namespace microcontact;
using Catch::Matchers::WithinAbs;

namespace {
constexpr double displacement = 1e4 / 6.2e8;  // the displacement at which a default spring carries 10 kN
constexpr double rotation =
    1e4 / (6.2e8 * 2e-4);  // the rotation at which the default bending spring carries R_nb R / 4

/// Drives `c` along `segments` random straight segments of `steps` steps each: overlap in [0.5, 3]
/// displacements, shear, bending and twist in [-3, 3] of theirs, n fixed.
template <class Contact>
void random_walk(Contact& c, std::mt19937_64& rng, int segments, int steps) {
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  const Eigen::Vector3d n = c.normal;
  for (int k = 0; k < segments; ++k) {
    spatial_test::PathPoint<double> to;
    to.overlap = (1.75 + 1.25 * unit(rng)) * displacement;
    to.shear = 3 * unit(rng) * displacement * spatial_test::random_tangent(rng, n);
    to.bending = 3 * unit(rng) * rotation * spatial_test::random_tangent(rng, n);
    to.twist = 3 * unit(rng) * rotation;
    c.move_linearly(to, steps);
  }
}
}  // namespace

TEMPLATE_LIST_TEST_CASE(
    "Spatial energy identity: work + exchange = stored energy + ledger to rounding on random paths without a "
    "break",
    "[spatial][energy][random]", spatial_test::AllCompositions<double>) {
  Parameters<double> p;
  p.set(parameters::rtb, 1e9).set(parameters::zeta_n, 0.3).set(parameters::zeta_s, 0.2);
  spatial_test::DrivenContact<TestType> c(p);
  c.step.rnb = 1e9;
  c.normal = Eigen::Vector3d(2, -1, 2) / 3;
  std::mt19937_64 rng(11);
  random_walk(c, rng, 20, 25);
  CHECK(TestType::failure(c.state) == spatial::Failure::none);
  CHECK_THAT(c.work + c.ledger.exchange - c.law.stored_energy(c.state) - c.ledger.total(),
             WithinAbs(0.0, 1e-9 * c.gross_work));
}

TEMPLATE_LIST_TEST_CASE("Spatial energy identity: within the step's bound on random paths with breaks",
                        "[spatial][energy][random]", spatial_test::AllCompositions<double>) {
  spatial_test::DrivenContact<TestType> c;
  c.normal = Eigen::Vector3d(2, -1, 2) / 3;
  std::mt19937_64 rng(5);
  random_walk(c, rng, 20, 400);
  // A break releases the trial's energy, which the trapezoid rule of the work misses by half a step's load
  // increment times the step: at most a few 1e-3 of one segment's work over 400 steps.
  CHECK_THAT(c.work + c.ledger.exchange - c.law.stored_energy(c.state) - c.ledger.total(),
             WithinAbs(0.0, 1e-4 * c.gross_work));
}
