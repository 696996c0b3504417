// The per-contact state: trivially copyable, and a part left out costs no byte.
#include <catch2/catch.hpp>
#include <string>
#include <type_traits>
#include <utility>

#include "spatial_test_support.hpp"

using namespace microcontact;
namespace s3 = microcontact::spatial;

static_assert(sizeof(s3::ContactLaw<double, LinearNormal, s3::NoTangential>::State) == 8);
static_assert(sizeof(s3::FrictionalContactd::State) == 32);
static_assert(sizeof(s3::RollingFrictionContactd::State) == 64);
static_assert(sizeof(s3::BondedContactd::State) == 72);
static_assert(sizeof(s3::BondedContactf::State) == 36);
static_assert(std::is_trivially_copyable_v<s3::BondedContactd::State>);
static_assert(noexcept(std::declval<const s3::BondedContactd&>().update(std::declval<s3::BondedContactd::State&>(),
                                                                        std::declval<const s3::Increment<double>&>(),
                                                                        std::declval<const StepContext<double>&>())));
static_assert(s3::failure_mode_count == 5 && microcontact::failure_mode_count == 4);

TEST_CASE("Spatial state: a copied state continues exactly like the original, and a default one is unbonded",
          "[spatial][state]") {
  spatial_test::DrivenContact<s3::BondedContactd> c;
  c.move_to({1e-5, Eigen::Vector3d(1e-6, 2e-6, 0), Eigen::Vector3d(1e-3, 0, 0), 1e-3});
  auto copy = c.state;
  s3::Increment<double> in;
  in.normal = c.normal;
  in.overlap = 1.1e-5;
  in.d_shear = Eigen::Vector3d(3e-7, 0, 0);
  in.frame_spin = 0.01;
  const auto a = c.law.update(c.state, in, c.step), b = c.law.update(copy, in, c.step);
  CHECK(a.fs == b.fs);
  CHECK(a.m_bending == b.m_bending);
  CHECK(a.m_twist == b.m_twist);
  CHECK(!s3::BondedContactd::bonded(s3::BondedContactd::State{}));
  CHECK(std::string(s3::to_string(s3::Failure::twisting)) == "twisting");
}
