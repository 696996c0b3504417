// Cundall's local damping (dem2d/local_damping.hpp): its declaration, and a falling disk that loses alpha of its
// weight while it moves with it.
#include <catch2/catch.hpp>
#include <cmath>
#include <limits>

#include "dem2d/world.hpp"

using Catch::Matchers::WithinRel;

TEST_CASE("Local damping: Settings take alpha's default from its declaration, which refuses what is out of range",
          "[damping][parameters]") {
  const auto& alpha = dem2d::parameters::local_damping;
  CHECK(dem2d::Settings<double>{}.local_damping == alpha.default_value);
  CHECK(dem2d::Settings<float>{}.local_damping == float(alpha.default_value));
  CHECK_NOTHROW(microcontact::require(alpha, alpha.default_value));
  CHECK_NOTHROW(microcontact::require(alpha, 0.0));  // no damping: the energy tests
  CHECK_NOTHROW(microcontact::require(alpha, 0.999));
  CHECK_THROWS_WITH(microcontact::require(alpha, 1.0), "invalid parameter 'damping' = 1: must be in [0, 1)");
  CHECK_THROWS_WITH(microcontact::require(alpha, -0.25), "invalid parameter 'damping' = -0.25: must be in [0, 1)");
  CHECK_THROWS(microcontact::require(alpha, std::numeric_limits<double>::quiet_NaN()));
}

// From rest, the first step's velocity is 0 (sign 0: no damping), so v_1 = -g dt; from then on the velocity is along
// the weight and the disk falls at (1 - alpha) g: v_n = -g dt (1 + (n - 1)(1 - alpha)).
TEST_CASE("Local damping: a disk falling from rest loses alpha of its weight (the default alpha)", "[damping]") {
  dem2d::World<microcontact::FrictionalContactd> world;
  world.settings().time_step = 1e-4;
  world.settings().gravity = {0.0, -10.0};
  world.add_disk(0.0, 0.0, 1e-3, 2650.0);
  const int steps = 50;
  world.run(steps);
  const double alpha = dem2d::parameters::local_damping.default_value, dt = 1e-4;
  CHECK_THAT(world.particles().vy[0], WithinRel(-10.0 * dt * (1.0 + (steps - 1) * (1.0 - alpha)), 1e-12));
  CHECK(world.particles().vx[0] == 0.0);
}
