#include <catch2/catch.hpp>

#include "microcontact/microcontact.hpp"

using namespace microcontact;

TEST_CASE("Eq. 1: a bonded contact breaks in tension strictly beyond R_nb", "[normal][eq1]") {
  BondedContactd law;
  BondedContactd::State s{};
  law.install_bond(s);
  EnergyLedger<double> ledger;
  StepContext<double> step{1e-6, 1e4};
  Increment<double> in;
  in.overlap = -1e4 / 6.2e8 * 0.99;
  auto r = law.update(s, in, step, ledger);
  CHECK(r.broke == Failure::none);
  CHECK(r.fn == Approx(-0.99e4));
  in.overlap = -1e4 / 6.2e8 * 1.01;
  r = law.update(s, in, step, ledger);
  CHECK(r.broke == Failure::tension);
  CHECK(r.fn == 0.0);
  CHECK_FALSE(law.bonded(s));
}
