// Per-contact update cost of each composition of parts, on a batch of 1e5 contacts in the
// steady state of a quasi-static DEM step (docs/performance.md, "Per-contact update cost").
// Names: BM_contact/<composition>/<scalar>[/grouped]/<contacts> and the same for the hand-written floors,
// BM_handwritten/minimal (2D) and BM_handwritten/spatial_bonded[_notwist] (3D, the compositions spatial_*);
// scalar double or float; contacts 100000 (the targets) or 10000, shuffled, or grouped by bond.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <limits>
#include <map>
#include <string>
#include <type_traits>
#include <vector>

#include "contact_batch.hpp"
#include "handwritten_minimal.hpp"
#include "handwritten_spatial.hpp"
#include "microcontact/contact_law.hpp"
#include "microcontact/spatial.hpp"
#include "spatial_batch.hpp"

namespace microcontact::bench {
namespace {

/// spatial::BondedContact without its twisting part.
template <class T>
using SpatialBondedNotwist =
    spatial::ContactLaw<T, BondedNormal, spatial::BondedTangential, spatial::SimplifiedRolling>;

template <class T>
Parameters<T> table3() {
  Parameters<T> p;  // Table 3 defaults, with dashpots for the compositions that have them
  p.set(microcontact::parameters::zeta_n, T(0.05));
  p.set(microcontact::parameters::zeta_s, T(0.05));
  return p;
}

/// One batch per kind (ContactBatch, SpatialBatch) and scalar, made once: every benchmark starts from the
/// same contacts, in their shuffled order or grouped by bond (the first n of them, bonded first).
template <template <class> class Batch, class T>
const Batch<T>& shared_batch(std::size_t n, bool grouped) {
  static const Batch<T> shuffled = [] {
    if constexpr (std::is_same_v<Batch<T>, SpatialBatch<T>>) {
      return make_spatial_batch<T>(table3<double>());
    } else {
      return make_batch<T>(table3<double>());
    }
  }();
  static std::map<std::size_t, Batch<T>> by_bond;
  if (!grouped) return shuffled;
  auto it = by_bond.find(n);
  if (it == by_bond.end()) it = by_bond.emplace(n, grouped_by_bond(shuffled, n)).first;
  return it->second;
}

/// A response stored field by field: g++ 12 copies a whole Response<float> (13 bytes of 16) through the
/// stack with overlapping 8-byte moves, a store-forwarding stall that costs more than the float law itself.
template <class T>
void store(Response<T>& out, const Response<T>& r) noexcept {
  out.fn = r.fn;
  out.fs = r.fs;
  out.m = r.m;
  out.broke = r.broke;
}
template <class T>
void store(spatial::Response<T>& out, const spatial::Response<T>& r) noexcept {
  out.fn = r.fn;
  out.fs = r.fs;
  out.m_bending = r.m_bending;
  out.m_twist = r.m_twist;
  out.broke = r.broke;
}

/// The timed kernel: one step of the first `n` contacts of the batch. Not inlined, so that its code
/// can be read alone (objdump -d -C microcontact_bench, look for `sweep<`), and flattened, so that the law
/// is inlined in it as in a host's loop, however often the setup calls the same update. The ledger is a
/// local copy, as a host would keep one per thread and sweep.
template <class Law, class Steps, class Ledger, class Out>
[[gnu::noinline, gnu::flatten]] void sweep(const Law& law, const Steps& steps,
                                           const StepContext<typename Law::Scalar>& context, std::size_t n,
                                           std::vector<typename Law::State>& states, std::vector<Out>& out,
                                           Ledger& ledger) {
  constexpr bool dashpots = Law::DampingPart::present;
  Ledger local = ledger;
  for (std::size_t i = 0; i < n; ++i)
    store(out[i], law.update(states[i], steps.template at<dashpots>(i), context, local));
  ledger = local;
}

template <class T>
T magnitude(T x) noexcept {
  return std::abs(x);
}
template <class T>
T magnitude(const spatial::Vector3<T>& v) noexcept {
  return v.norm();
}

template <class Law, class Ledger, template <class> class Batch>
void BM_law(benchmark::State& bm, bool grouped) {
  using T = typename Law::Scalar;
  const std::size_t n = std::min(std::size_t(bm.range(0)), shared_batch<Batch, T>(0, false).size());  // the first n
  const Batch<T>& batch = shared_batch<Batch, T>(n, grouped);
  const Law law(table3<T>());
  std::vector<typename Law::State> states(n);
  for (std::size_t i = 0; i < n; ++i) {
    if (batch.regime[i] == Regime::bonded) law.install_bond(states[i]);
    law.update(states[i], batch.preload[i], batch.context);
  }
  std::vector<typename Batch<T>::Response> out(n);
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
    else if (fn > T(0) && magnitude(law.shear_force(s)) >= mu * fn * (T(1) - 8 * std::numeric_limits<T>::epsilon()))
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
template <class Law, class Ledger, template <class> class Batch = ContactBatch>
void add(const std::string& name, const char* scalar) {
  const std::string full = name + "/" + scalar;
  benchmark::RegisterBenchmark(full.c_str(), &BM_law<Law, Ledger, Batch>, false)->Arg(100000)->Arg(10000);
  benchmark::RegisterBenchmark((full + "/grouped").c_str(), &BM_law<Law, Ledger, Batch>, true)->Arg(100000);
}

/// The compositions: minimal (against the hand-written floor), full with and without the ledger, nonlinear,
/// full_damped, softening (the softening bonds in place of the paper's) and softening_rolling (the rolling bond
/// softening too), and the steps between them for the
/// cost table (docs/performance.md); then the 3D ones on the 3D batch: the bonded law without and with its
/// ledger and without twisting, each against its hand-written floor, and the unbonded laws.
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
  add<HandwrittenSpatial<T, true>, NullLedger, SpatialBatch>("BM_handwritten/spatial_bonded", scalar);
  add<HandwrittenSpatial<T, false>, NullLedger, SpatialBatch>("BM_handwritten/spatial_bonded_notwist", scalar);
  add<spatial::BondedContact<T>, NullLedger, SpatialBatch>("BM_contact/spatial_bonded_noledger", scalar);
  add<spatial::BondedContact<T>, spatial::EnergyLedger<T>, SpatialBatch>("BM_contact/spatial_bonded", scalar);
  add<SpatialBondedNotwist<T>, NullLedger, SpatialBatch>("BM_contact/spatial_bonded_notwist", scalar);
  add<spatial::RollingFrictionContact<T>, NullLedger, SpatialBatch>("BM_contact/spatial_rolling_friction", scalar);
  add<spatial::FrictionalContact<T>, NullLedger, SpatialBatch>("BM_contact/spatial_frictional", scalar);
}

template <class T>
bool close(T a, T b, T tolerance) noexcept {
  return std::abs(a - b) <= tolerance * (std::abs(a) + std::abs(b));
}
template <class T>
bool close(const spatial::Vector3<T>& a, const spatial::Vector3<T>& b, T tolerance) noexcept {
  return (a - b).norm() <= tolerance * (a.norm() + b.norm());
}

/// The floor does the library law's work: the same responses on the whole 3D batch, from the preload through
/// two cycles of steps, to rounding. Checked before anything is timed; false (and a message) on a mismatch.
template <class Floor, class Law>
bool floor_matches(const std::string& name) {
  using T = typename Law::Scalar;
  const SpatialBatch<T>& batch = shared_batch<SpatialBatch, T>(0, false);
  const Floor floor(table3<T>());
  const Law law(table3<T>());
  std::vector<typename Floor::State> a(batch.size());
  std::vector<typename Law::State> b(batch.size());
  const T tolerance = 1000 * std::numeric_limits<T>::epsilon();
  for (int step = -1; step < 4; ++step) {
    for (std::size_t i = 0; i < batch.size(); ++i) {
      if (step < 0 && batch.regime[i] == Regime::bonded) {
        floor.install_bond(a[i]);
        law.install_bond(b[i]);
      }
      const spatial::Increment<T> in = step < 0 ? batch.preload[i] : batch.steps[step % 2].template at<false>(i);
      const spatial::Response<T> x = floor.update(a[i], in, batch.context), y = law.update(b[i], in, batch.context);
      if (!(close(x.fn, y.fn, tolerance) && close(x.fs, y.fs, tolerance) &&
            close(x.m_bending, y.m_bending, tolerance) && close(x.m_twist, y.m_twist, tolerance) &&
            x.broke == y.broke)) {
        std::fprintf(stderr, "%s: the floor's response differs from the law's at contact %zu, step %d\n", name.c_str(),
                     i, step);
        return false;
      }
    }
  }
  return true;
}

template <class T>
bool floors_match(const char* scalar) {
  return floor_matches<HandwrittenSpatial<T, true>, spatial::BondedContact<T>>(std::string("spatial_bonded/") +
                                                                               scalar) &&
         floor_matches<HandwrittenSpatial<T, false>, SpatialBondedNotwist<T>>(std::string("spatial_bonded_notwist/") +
                                                                              scalar);
}

}  // namespace
}  // namespace microcontact::bench

int main(int argc, char** argv) {
  if (!microcontact::bench::floors_match<double>("double") || !microcontact::bench::floors_match<float>("float"))
    return 1;
  microcontact::bench::add_all<double>("double");
  microcontact::bench::add_all<float>("float");
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
