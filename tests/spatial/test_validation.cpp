// Validation: an invalid 3D parameter names itself, as the 2D laws' do.
#include <catch2/catch.hpp>
#include <cmath>
#include <limits>
#include <string>

#include "microcontact/rolling.hpp"
#include "spatial_test_support.hpp"

using namespace microcontact;

TEST_CASE("Spatial validation: an invalid bond_radius throws invalid_parameter naming it, where a part reads it",
          "[spatial][validation]") {
  for (const double bad : {0.0, -1e-4, std::numeric_limits<double>::infinity(), std::nan("")}) {
    Parameters<double> p;
    p.set(parameters::bond_radius, bad);
    try {
      spatial::RollingFrictionContactd law(p);
      FAIL("no invalid_parameter for bond_radius = " << bad);
    } catch (const invalid_parameter& e) {
      CHECK(e.name() == "bond_radius");
      CHECK(std::string(e.what()).find("'bond_radius'") != std::string::npos);
      CHECK(std::string(e.what()).find("finite and > 0") != std::string::npos);
    }
    CHECK_NOTHROW(spatial::FrictionalContactd(p));  // no part of it reads the radius
  }
  Parameters<double> tiny;
  tiny.set(parameters::bond_radius, 1e-170);  // R^2 / 4 underflows
  CHECK_THROWS_AS(spatial::RollingFrictionContactd(tiny), invalid_parameter);
  Parameters<double> ks;
  ks.set(parameters::ks, -1);
  CHECK_THROWS_AS(spatial::BondedContactd(ks), invalid_parameter);
}

TEST_CASE("Spatial validation: the laws' parameter lists are their parts' declarations", "[spatial][validation]") {
  constexpr auto bonded = spatial::BondedContactd::reads;
  CHECK(bonded.contains(parameters::bond_radius));
  CHECK(bonded.contains(parameters::kn));
  CHECK(bonded.contains(parameters::rtb));
  CHECK(bonded.contains(parameters::rnb));
  CHECK(!bonded.contains(parameters::width));
  CHECK(parameters::bond_radius.default_value == 0.5 * parameters::width.default_value);
  CHECK(spatial::BondedContactd::name() ==
        "normal=bonded tangential=bonded rolling=simplified twisting=bonded damping=none");
}
