// The 3D parts a host offers (spatial/part_list.hpp): every bundled part of each slot by name, the parameters a
// composition reads, and the refusal of a parameter the chosen parts do not read.
#include <catch2/catch.hpp>
#include <stdexcept>
#include <string>

#include "microcontact/spatial.hpp"

namespace mc = microcontact;
namespace sp = microcontact::spatial;

TEST_CASE("Spatial part lists: each slot offers its bundled parts by name, the normal slot the planar one's") {
  CHECK(sp::TangentialParts::names() == "none|coulomb|bonded");
  CHECK(sp::RollingParts::names() == "none|plastic|simplified|nonlinear");
  CHECK(sp::TwistingParts::names() == "none|plastic|bonded");
  CHECK(sp::DampingParts::names() == "none|viscous|viscous_moments");
  CHECK(sp::NormalParts::names() == mc::NormalParts::names());
}

TEST_CASE("Spatial part lists: the parameters of the named parts are the composed law's") {
  const sp::PartNames paper{};  // bonded, bonded, simplified, bonded, none
  using Law = sp::ContactLaw<double, mc::BondedNormal, sp::BondedTangential, sp::SimplifiedRolling, sp::BondedTwisting>;
  const mc::ParameterList listed = sp::reads(paper);
  CHECK(listed.size() == Law::reads.size());
  for (const mc::ParameterDeclaration* d : Law::reads) CHECK(listed.contains(*d));
  CHECK(paper.law() == Law::name());
  CHECK_THROWS_WITH(sp::reads(sp::PartNames{"bonded", "bonded", "simplified", "hertzian"}),
                    "'hertzian' is not one of none|plastic|bonded");
}

TEST_CASE("Spatial part lists: a parameter the chosen parts do not read is refused, naming its readers") {
  const sp::PartNames frictionless{"linear", "none", "none", "none", "none"};
  CHECK_THROWS_WITH(sp::require_read(mc::parameters::mu, frictionless),
                    "parameter 'mu' is not read by the law normal=linear tangential=none rolling=none twisting=none "
                    "damping=none (it is read by tangential=coulomb|bonded, twisting=plastic|bonded)");
  CHECK_THROWS_WITH(sp::require_read(mc::parameters::width, sp::PartNames{}),
                    Catch::Contains("'width' is not read") && Catch::Contains("no offered part of its slots reads it"));
  CHECK_NOTHROW(sp::require_read(mc::parameters::bond_radius, sp::PartNames{}));
}
