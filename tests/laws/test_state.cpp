// The per-contact state: a part left out costs no byte; trivially copyable; update is noexcept.
#include <catch2/catch.hpp>
#include <cstddef>
#include <cstring>
#include <tuple>
#include <type_traits>

#include "law_test_support.hpp"

using namespace microcontact;

namespace {
/// Bytes of `scalars` scalars of T plus `flag` bytes, padded to the alignment of T.
template <class T>
constexpr std::size_t state_bytes(std::size_t scalars, std::size_t flag = 0) {
  const std::size_t raw = scalars * sizeof(T) + flag;
  return (raw + alignof(T) - 1) / alignof(T) * alignof(T);
}
constexpr std::size_t bond_flag = sizeof(BondState);

template <class... Laws>
constexpr bool all_trivially_copyable(std::tuple<Laws...>*) {
  return (std::is_trivially_copyable_v<typename Laws::State> && ...);
}

template <class Law>
constexpr bool update_is_noexcept() {
  const Law* law = nullptr;
  typename Law::State* s = nullptr;
  const Increment<typename Law::Scalar>* in = nullptr;
  const StepContext<typename Law::Scalar>* step = nullptr;
  EnergyLedger<typename Law::Scalar>* ledger = nullptr;
  NullLedger* none = nullptr;
  return noexcept(law->update(*s, *in, *step))&& noexcept(law->update(*s, *in, *step, *ledger))&& noexcept(
      law->update(*s, *in, *step, *none));
}
template <class... Laws>
constexpr bool all_noexcept(std::tuple<Laws...>*) {
  return (update_is_noexcept<Laws>() && ...);
}
}  // namespace

static_assert(sizeof(BondState) == 2, "the bond flag: bool + Failure (one byte each)");
// The minimal law: F_n and F_s.
static_assert(sizeof(FrictionalContact<double>::State) == 2 * sizeof(double));
static_assert(sizeof(FrictionalContact<float>::State) == 2 * sizeof(float));
// NoTangential and NoRolling add nothing; neither does a damping part (it has no state).
static_assert(sizeof(ContactLaw<double, LinearNormal, NoTangential>::State) == sizeof(double));
static_assert(sizeof(ContactLaw<double, LinearNormal, CoulombTangential, NoRolling, ViscousDamping>::State) ==
              2 * sizeof(double));
// SimplifiedRolling adds one scalar (M) and, being bonded, the 2-byte bond flag, padded.
static_assert(sizeof(ContactLaw<double, LinearNormal, CoulombTangential, SimplifiedRolling>::State) ==
              state_bytes<double>(3, bond_flag));
static_assert(sizeof(RollingFrictionContact<double>::State) == state_bytes<double>(3));
static_assert(sizeof(BondedContact<double>::State) == state_bytes<double>(3, bond_flag));
static_assert(sizeof(BondedContact<float>::State) == state_bytes<float>(3, bond_flag));
// NonlinearRolling keeps M, theta and theta_max.
static_assert(sizeof(BondedNonlinearContact<double>::State) == state_bytes<double>(5, bond_flag));
static_assert(sizeof(BondedNonlinearContact<float>::State) == state_bytes<float>(5, bond_flag));
static_assert(sizeof(BondedContact<double>::State) == 32 && sizeof(BondedContact<float>::State) == 16);

static_assert(all_trivially_copyable(static_cast<law_test::AllCompositions<double>*>(nullptr)));
static_assert(all_trivially_copyable(static_cast<law_test::AllCompositions<float>*>(nullptr)));
static_assert(all_noexcept(static_cast<law_test::AllCompositions<double>*>(nullptr)));
static_assert(all_noexcept(static_cast<law_test::AllCompositions<float>*>(nullptr)));

TEST_CASE("State: a copied state continues exactly like the original (trivially copyable history)", "[state]") {
  law_test::DrivenContact<BondedNonlinearContactd> a;
  a.move_linearly({1e-5, 1e-6, 0.3}, 50);
  law_test::DrivenContact<BondedNonlinearContactd> b = a;
  std::memcpy(static_cast<void*>(&b.state), &a.state, sizeof a.state);
  for (int k = 0; k < 50; ++k) {
    const law_test::PathPoint<double> next{1e-5, 1e-6 - 1e-8 * k, 0.3 - 0.01 * k};
    CHECK(a.move_to(next).m == b.move_to(next).m);
  }
}

TEST_CASE("State: a default state is unbonded, install_bond is a no-op without bonded parts", "[state][bond]") {
  BondedContactd::State s{};
  CHECK_FALSE(BondedContactd::bonded(s));
  CHECK(BondedContactd::failure(s) == Failure::none);
  BondedContactd::install_bond(s);
  CHECK(BondedContactd::bonded(s));
  FrictionalContactd::State f{};
  FrictionalContactd::install_bond(f);
  CHECK_FALSE(FrictionalContactd::bonded(f));
  static_assert(!FrictionalContactd::has_bond && BondedContactd::has_bond &&
                RollingFrictionContactd::has_bond == false);
}
