// Per-contact update cost of each composition of parts, on a batch of 1e5 contacts in the
// steady state of a quasi-static DEM step (docs/performance.md, "Per-contact update cost").
// Names: BM_contact/<composition>/<scalar>[/grouped]/<contacts> and the same for BM_handwritten/minimal;
// scalar double or float; contacts 100000 (the targets) or 10000, shuffled, or grouped by bond.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <map>
#include <string>
#include <vector>

#include "contact_batch.hpp"
#include "handwritten_minimal.hpp"
#include "microcontact/contact_law.hpp"

namespace microcontact::bench {
namespace {

template <class T>
Parameters<T> table3() {
  Parameters<T> p;  // Table 3 defaults, with dashpots for the compositions that have them
  p.set(microcontact::parameters::zeta_n, T(0.05));
  p.set(microcontact::parameters::zeta_s, T(0.05));
  return p;
}

/// One batch per scalar, made once: every benchmark starts from the same contacts, in their
/// shuffled order or grouped by bond (the first n of them, bonded first).
template <class T>
const ContactBatch<T>& shared_batch(std::size_t n, bool grouped) {
  static const ContactBatch<T> shuffled = make_batch<T>(table3<double>());
  static std::map<std::size_t, ContactBatch<T>> by_bond;
  if (!grouped) return shuffled;
  auto it = by_bond.find(n);
  if (it == by_bond.end()) it = by_bond.emplace(n, grouped_by_bond(shuffled, n)).first;
  return it->second;
}

/// The timed kernel: one step of the first `n` contacts of the batch. Not inlined, so that its code
/// can be read alone (objdump -d -C microcontact_bench, look for `sweep<`). The ledger is a local
/// copy, as a host would keep one per thread and sweep. The response is stored field by field: g++ 12
/// copies a whole Response<float> (13 bytes of 16) through the stack with overlapping 8-byte moves,
/// a store-forwarding stall that costs more than the float law itself.
template <class Law, class Ledger>
[[gnu::noinline]] void sweep(const Law& law, const StepIncrements<typename Law::Scalar>& steps,
                             const StepContext<typename Law::Scalar>& context, std::size_t n,
                             std::vector<typename Law::State>& states, std::vector<Response<typename Law::Scalar>>& out,
                             Ledger& ledger) {
  constexpr bool dashpots = Law::DampingPart::present;
  Ledger local = ledger;
  for (std::size_t i = 0; i < n; ++i) {
    const Response<typename Law::Scalar> r = law.update(states[i], steps.template at<dashpots>(i), context, local);
    out[i].fn = r.fn;
    out[i].fs = r.fs;
    out[i].m = r.m;
    out[i].broke = r.broke;
  }
  ledger = local;
}

template <class Law, class Ledger>
void BM_law(benchmark::State& bm, bool grouped) {
  using T = typename Law::Scalar;
  const std::size_t n = std::min(std::size_t(bm.range(0)), shared_batch<T>(0, false).size());  // the first n
  const ContactBatch<T>& batch = shared_batch<T>(n, grouped);
  const Law law(table3<T>());
  std::vector<typename Law::State> states(n);
  for (std::size_t i = 0; i < n; ++i) {
    if (batch.regime[i] == Regime::bonded) law.install_bond(states[i]);
    law.update(states[i], batch.preload[i], batch.context);
  }
  std::vector<Response<T>> out(n);
  Ledger ledger{};
  int phase = 0;
  for (auto _ : bm) {
    sweep(law, batch.steps[phase], batch.context, n, states, out, ledger);
    benchmark::DoNotOptimize(out.data());
    benchmark::ClobberMemory();
    phase ^= 1;
  }
  benchmark::DoNotOptimize(ledger);

  // The mix after the run (untimed): the bonds still intact, and the unbonded contacts at the Coulomb limit.
  const T mu = table3<T>()[microcontact::parameters::mu];
  std::size_t bonded = 0, sliding = 0;
  for (const auto& s : states) {
    const T fn = law.normal_force(s);
    if (law.bonded(s))
      ++bonded;
    else if (fn > T(0) && std::abs(law.shear_force(s)) >= mu * fn * (T(1) - 8 * std::numeric_limits<T>::epsilon()))
      ++sliding;
  }
  bm.SetItemsProcessed(bm.iterations() * std::int64_t(n));
  bm.counters["per_contact"] =
      benchmark::Counter(double(n), benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
  bm.counters["state_bytes"] = double(sizeof(typename Law::State));
  bm.counters["bonded"] = double(bonded) / double(n);
  bm.counters["sliding"] = double(sliding) / double(n);
}

/// Registers <name>/<scalar>/<contacts>, the contacts in shuffled order: 1e5 (the targets; several MB,
/// beyond L2) and 1e4 (within L2); and <name>/<scalar>/grouped/<contacts>: 1e5 grouped by bond.
template <class Law, class Ledger>
void add(const std::string& name, const char* scalar) {
  const std::string full = name + "/" + scalar;
  benchmark::RegisterBenchmark(full.c_str(), &BM_law<Law, Ledger>, false)->Arg(100000)->Arg(10000);
  benchmark::RegisterBenchmark((full + "/grouped").c_str(), &BM_law<Law, Ledger>, true)->Arg(100000);
}

/// The compositions: minimal (against the hand-written floor), full with and without the ledger, nonlinear,
/// full_damped, softening (the softening bonds in place of the paper's) and softening_rolling (the rolling bond
/// softening too), and the steps between them for the
/// cost table (docs/performance.md).
template <class T>
void add_all(const char* scalar) {
  add<HandwrittenMinimal<T>, NullLedger>("BM_handwritten/minimal", scalar);
  add<ContactLaw<T, LinearNormal, CoulombTangential>, NullLedger>("BM_contact/minimal", scalar);
  add<ContactLaw<T, LinearNormal, CoulombTangential, PlasticRolling>, NullLedger>("BM_contact/plastic_rolling", scalar);
  add<ContactLaw<T, LinearNormal, CoulombTangential, SimplifiedRolling>, NullLedger>("BM_contact/bonded_rolling",
                                                                                     scalar);
  add<ContactLaw<T, BondedNormal, BondedTangential, SimplifiedRolling>, NullLedger>("BM_contact/full_noledger", scalar);
  add<ContactLaw<T, BondedNormal, BondedTangential, SimplifiedRolling>, EnergyLedger<T>>("BM_contact/full", scalar);
  add<ContactLaw<T, BondedNormal, BondedTangential, NonlinearRolling>, EnergyLedger<T>>("BM_contact/nonlinear", scalar);
  add<ContactLaw<T, BondedNormal, BondedTangential, SimplifiedRolling, ViscousDamping>, EnergyLedger<T>>(
      "BM_contact/full_damped", scalar);
  add<ContactLaw<T, SofteningNormal, SofteningTangential, SimplifiedRolling>, EnergyLedger<T>>("BM_contact/softening",
                                                                                               scalar);
  add<ContactLaw<T, SofteningNormal, SofteningTangential, SofteningRolling>, EnergyLedger<T>>(
      "BM_contact/softening_rolling", scalar);
}

}  // namespace
}  // namespace microcontact::bench

int main(int argc, char** argv) {
  microcontact::bench::add_all<double>("double");
  microcontact::bench::add_all<float>("float");
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
