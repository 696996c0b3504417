// The section of the contact disc: K_r = k_n I, K_t = k_s J, and the sqrt(2) of the disc's energy argument.
#include <catch2/catch.hpp>
#include <cmath>

#include "spatial_test_support.hpp"

using namespace microcontact;
using Catch::Matchers::WithinRel;

namespace {
constexpr double pi = 3.14159265358979323846;
}  // namespace

TEST_CASE("Spatial section: K_r = k_n I = K_n R^2 / 4 and K_t = k_s J = K_s R^2 / 2 for any disc radius",
          "[spatial][section]") {
  for (const double radius : {1e-5, 2e-4, 3.7e-2}) {
    Parameters<double> p;
    p.set(parameters::kn, 3.3e7).set(parameters::ks, 1.1e7).set(parameters::bond_radius, radius);
    const spatial::RollingFrictionContactd law(p);
    const double area = pi * radius * radius, inertia = pi * std::pow(radius, 4) / 4,
                 polar = pi * std::pow(radius, 4) / 2;
    CHECK_THAT(law.rolling_stiffness(), WithinRel(3.3e7 / area * inertia, 1e-14));
    CHECK_THAT(law.twisting_stiffness(), WithinRel(1.1e7 / area * polar, 1e-14));
    CHECK_THAT(law.rolling_stiffness(), WithinRel(3.3e7 * radius * radius / 4, 1e-15));
    CHECK_THAT(law.twisting_stiffness(), WithinRel(1.1e7 * radius * radius / 2, 1e-15));
  }
  CHECK(spatial::FrictionalContactd().rolling_stiffness() == 0.0);
  CHECK(spatial::FrictionalContactd().twisting_stiffness() == 0.0);
}

TEST_CASE(
    "Spatial section: a bonded disc softening as M_0 (theta_0 / theta)^3 holds the energy of an elastic-brittle "
    "spring broken at sqrt(2) theta_0",
    "[spatial][section][sqrt2]") {
  // The softening branch of a disc whose bonded radius shrinks as a = R theta_0 / theta: M = k theta pi a^4 / 4,
  // by quadrature over the shrinking disc, then its energy to a large rotation, then the tail in closed form.
  const double k = 2.3e12, radius = 2e-4, theta0 = 1.7e-3;
  const double m0 = k * theta0 * pi * std::pow(radius, 4) / 4;
  const auto moment = [&](double theta) {
    const double a = theta <= theta0 ? radius : radius * theta0 / theta;
    // dM = k theta y^2 dA over strips of the bonded disc, dA = 2 sqrt(a^2 - y^2) dy, with y = a sin(phi):
    // the midpoint rule on the smooth integrand in phi.
    const int n = 200;
    double sum = 0;
    for (int q = 0; q < n; ++q) {
      const double phi = -pi / 2 + (q + 0.5) * pi / n;
      const double y = a * std::sin(phi), c = a * std::cos(phi);
      sum += y * y * 2 * c * c * pi / n;
    }
    return k * theta * sum;
  };
  CHECK_THAT(moment(theta0), WithinRel(m0, 1e-12));
  CHECK_THAT(moment(3 * theta0), WithinRel(m0 / 27, 1e-12));
  // Energy: elastic triangle, then Simpson on theta in [theta0, 50 theta0], then the (theta_0/theta)^3 tail
  // (Simpson's error on the steep branch is about 1e-8 of the energy).
  const double top = 50 * theta0;
  const int steps = 4000;
  const double h = (top - theta0) / steps;
  double softening = moment(theta0) + moment(top);
  for (int q = 1; q < steps; ++q) softening += (q % 2 ? 4 : 2) * moment(theta0 + q * h);
  softening *= h / 3;
  const double tail = m0 * theta0 * theta0 * theta0 / (2 * top * top);
  const double energy = 0.5 * m0 * theta0 + softening + tail;
  CHECK_THAT(energy, WithinRel(m0 * theta0, 1e-7));
  // The elastic-brittle spring of slope M_0 / theta_0 holding it breaks at sqrt(2) theta_0 (the 3D Eq. 10).
  const double broken_at = std::sqrt(2 * energy * theta0 / m0);
  CHECK_THAT(broken_at, WithinRel(std::sqrt(2.0) * theta0, 1e-7));
  // The strip's (theta_0/theta)^2 would have given sqrt(3): the disc's is not it.
  CHECK(std::abs(broken_at - std::sqrt(3.0) * theta0) > 0.1 * theta0);
}
