// Objectivity: a loaded bonded pair rotated rigidly through sphere_sphere keeps every magnitude and its stored
// energy, and its loads turn with it.
#include <Eigen/Geometry>
#include <catch2/catch.hpp>
#include <cmath>

#include "spatial_test_support.hpp"

using namespace microcontact;
using Catch::Matchers::WithinAbs;
using Catch::Matchers::WithinRel;

TEST_CASE(
    "Spatial objectivity: a rigid rotation of a loaded bonded pair at three rates about oblique axes keeps "
    "|F_s|, |M_b|, M_t and the stored energy, and turns F_s and M_b with the pair",
    "[spatial][objectivity][frame]") {
  const spatial::BondedContactd law;
  const double radius = 1e-3, overlap = 2e-6, dt = 1e-6;
  const Eigen::Vector3d n0 = Eigen::Vector3d(1, -2, 2) / 3;
  // Loaded once in a fixed frame: compression, shear, bending and twist, all elastic and below the bond's strengths.
  spatial::BondedContactd::State loaded{};
  law.install_bond(loaded);
  spatial::Increment<double> in;
  in.normal = n0;
  in.overlap = overlap;
  in.d_shear = 4e-6 * Eigen::Vector3d(2, 1, 0).normalized();
  in.d_bending = 3e-3 * n0.cross(Eigen::Vector3d::UnitZ()).normalized();
  in.d_twist = 2e-3;
  law.update(loaded, in, {dt, 1e4});
  REQUIRE(law.bonded(loaded));
  const Eigen::Vector3d fs0 = law.shear_force(loaded), m0 = law.bending_moment(loaded);
  const double mt0 = law.twisting_moment(loaded), e0 = law.stored_energy(loaded);
  REQUIRE(fs0.norm() > 0);
  REQUIRE(m0.norm() > 0);
  const Eigen::Vector3d axes[] = {Eigen::Vector3d(1, 1, 1).normalized(), Eigen::Vector3d(-2, 0.5, 1).normalized(), n0};
  for (const double step_angle : {1e-4, 1e-3, 1e-2}) {
    for (const Eigen::Vector3d& axis : axes) {
      auto s = loaded;
      const Eigen::Vector3d omega = axis * (step_angle / dt);
      const int steps = int(std::lround(1.0 / step_angle));  // one radian in all
      spatial::Sphere<double> i, j;
      i.radius = j.radius = radius;
      i.mass = j.mass = 1e-5;
      i.spin = j.spin = omega;
      const double distance = 2 * radius - overlap;
      Eigen::Matrix3d turned = Eigen::Matrix3d::Identity();
      for (int k = 1; k <= steps; ++k) {
        turned = Eigen::AngleAxisd(k * step_angle, axis).toRotationMatrix();
        i.position = -0.5 * distance * (turned * n0);
        j.position = 0.5 * distance * (turned * n0);
        i.velocity = omega.cross(i.position);
        j.velocity = omega.cross(j.position);
        law.update(s, spatial::sphere_sphere(i, j, dt).increment, {dt, 1e4});
      }
      INFO("step angle " << step_angle << ", axis " << axis.transpose());
      CHECK(law.bonded(s));
      CHECK_THAT(law.shear_force(s).norm(), WithinRel(fs0.norm(), 1e-12));
      CHECK_THAT(law.bending_moment(s).norm(), WithinRel(m0.norm(), 1e-12));
      CHECK_THAT(law.twisting_moment(s), WithinRel(mt0, 1e-12));
      CHECK_THAT(law.stored_energy(s), WithinRel(e0, 1e-12));
      CHECK_THAT(law.shear_force(s).dot(turned * n0), WithinAbs(0.0, 1e-12 * fs0.norm()));  // in the new plane
      // Directions follow the pair to first order in the step's angle (the carrying is a first-order update of
      // the frame; its magnitudes are exact).
      CHECK((law.shear_force(s) - turned * fs0).norm() <= step_angle * fs0.norm());
      CHECK((law.bending_moment(s) - turned * m0).norm() <= step_angle * m0.norm());
    }
  }
}
